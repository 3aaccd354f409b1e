# raykit::image — RGB8 images and PNG files for raykit-cast and its tests (DESIGN.md section 1).
# The PNG codec is stb_image_write / stb_image from Debian's libstb-dev, whose libstb.so carries
# the compiled implementations; stb stays private (include/raykit/image.hpp shows no stb type).
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)

add_library(raykit_image STATIC src/image.cpp)
add_library(raykit::image ALIAS raykit_image)
target_include_directories(raykit_image PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(raykit_image PUBLIC cxx_std_17)
target_link_libraries(raykit_image PRIVATE PkgConfig::stb $<BUILD_INTERFACE:raykit_warnings>)
set_target_properties(raykit_image PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME image)
raykit_install_part(raykit_image ${CMAKE_CURRENT_SOURCE_DIR}/include)
