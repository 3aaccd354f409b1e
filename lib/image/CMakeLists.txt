# raykit::image — RGB8 images and PNG files for raykit-cast and its tests (DESIGN.md section 1).
# The PNG codec is stb_image_write / stb_image from Debian's libstb-dev, whose libstb.so carries
# the compiled implementations; stb stays private (include/raykit/image.hpp shows no stb type).
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)

add_library(raykit_image STATIC src/image.cpp)
add_library(raykit::image ALIAS raykit_image)
target_include_directories(raykit_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(raykit_image PUBLIC cxx_std_17)
target_link_libraries(raykit_image PRIVATE PkgConfig::stb raykit_warnings)
