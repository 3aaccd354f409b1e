cmake_minimum_required(VERSION 3.16...3.25)
project(raykit VERSION 0.1.0 DESCRIPTION "Exact ray-primitive intersection kernels" LANGUAGES CXX)

# Tests, tools and fuzzers are built by default only when raykit is the top-level project, so
# add_subdirectory / FetchContent consumers get the library alone.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(raykit_is_top_level ON)
else()
  set(raykit_is_top_level OFF)
endif()
option(RAYKIT_BUILD_TESTS "Build raykit's tests" ${raykit_is_top_level})
option(RAYKIT_BUILD_TOOLS "Build raykit's tools and examples" ${raykit_is_top_level})
# The benchmarks (tools/bench: Google Benchmark, the CGAL and Embree anchors) are tools, but the
# sanitizer build of CI leaves them out: they time code, and their anchors are slow to compile.
option(RAYKIT_BUILD_BENCH "Build raykit's benchmarks (with the tools)" ${raykit_is_top_level})
option(RAYKIT_BUILD_FUZZ "Build raykit's fuzz targets (libFuzzer needs clang++)" ${raykit_is_top_level})
option(RAYKIT_BUILD_LIBS
  "Build the compiled parts raykit::mesh (OpenMesh), raykit::scene (Embree, TBB), raykit::image"
  ${raykit_is_top_level})

include(GNUInstallDirs)

# The header-only kernel. Its only usage requirements are C++17 and no FMA contraction:
# contracting a*b - c*d into fma() breaks the sign symmetry fl(x - y) == -fl(y - x) that the
# watertight edge functions on a shared edge rely on (Woop et al. 2013, section 3), and the
# error bounds of the filtered predicates assume every product is rounded on its own.
add_library(raykit INTERFACE)
add_library(raykit::raykit ALIAS raykit)
target_include_directories(raykit INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(raykit INTERFACE cxx_std_17)
target_compile_options(raykit INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)

include(CMakePackageConfigHelpers)
set(raykit_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/raykit)
install(TARGETS raykit EXPORT raykitTargets COMPONENT raykit)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT raykit)
install(EXPORT raykitTargets NAMESPACE raykit:: DESTINATION ${raykit_cmake_dir} COMPONENT raykit)
configure_package_config_file(cmake/raykitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/raykitConfig.cmake INSTALL_DESTINATION ${raykit_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/raykitConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/raykitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/raykitConfigVersion.cmake DESTINATION ${raykit_cmake_dir}
  COMPONENT raykit)

# Warnings for raykit's own binaries only; never exported.
add_library(raykit_warnings INTERFACE)
target_compile_options(raykit_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Werror>)

if(RAYKIT_BUILD_TESTS)
  include(CTest)
endif()
# The CGAL exact oracle (lib/oracle, never installed) for the tests, tools and fuzzers. Added
# after include(CTest): CGAL's package config declares option(BUILD_TESTING ... OFF), which
# would otherwise create the cache entry first and switch ctest's tests off.
if(RAYKIT_BUILD_TESTS OR RAYKIT_BUILD_TOOLS OR RAYKIT_BUILD_FUZZ)
  add_subdirectory(lib/oracle)
endif()
# The compiled parts (lib/README.md), each its own target; tests and tools need them. A consumer
# may name fewer parts in RAYKIT_LIB_PARTS (python/ takes mesh and scene: no stb for image).
# Each is installed with the package in the export set raykitLibsTargets (raykit::mesh,
# raykit::scene, raykit::image), which raykitConfig.cmake loads when their private
# dependencies are found.
if(NOT DEFINED RAYKIT_LIB_PARTS)
  set(RAYKIT_LIB_PARTS mesh scene image)
endif()
function(raykit_install_part target include_dir)
  install(TARGETS ${target} EXPORT raykitLibsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT raykit)
  install(DIRECTORY ${include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT raykit)
endfunction()
if(RAYKIT_BUILD_LIBS OR RAYKIT_BUILD_TESTS OR RAYKIT_BUILD_TOOLS)
  foreach(part ${RAYKIT_LIB_PARTS})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/${part}/CMakeLists.txt)
      add_subdirectory(lib/${part})
    endif()
  endforeach()
  if(TARGET raykit_mesh OR TARGET raykit_scene OR TARGET raykit_image)
    install(EXPORT raykitLibsTargets NAMESPACE raykit:: DESTINATION ${raykit_cmake_dir} COMPONENT raykit)
  endif()
endif()
if(RAYKIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RAYKIT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(RAYKIT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
