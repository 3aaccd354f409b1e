# The Python package raykit: nanobind extension modules over raykit::scene and raykit::mesh,
# built by scikit-build-core (pyproject.toml). Release, never -march=native. nanobind's headers
# are system headers (NB_SUPPRESS_WARNINGS): raykit_warnings (-Werror) is for our code only.
cmake_minimum_required(VERSION 3.18...3.25)
project(raykit_python LANGUAGES CXX)

option(RAYKIT_PYTHON_ORACLE "Build raykit._oracle, the CGAL arbiter of the cross-check tests" OFF)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

# The repository's own targets: the root project with its libraries mesh and scene only (no
# tests, tools or fuzzers; those options default to OFF below the top level). EXCLUDE_FROM_ALL
# builds just what the modules link, and installs nothing of the C++ project into the wheel.
# Every static library linked into the modules (mesh, scene, oracle) must be position
# independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
get_filename_component(raykit_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(RAYKIT_BUILD_LIBS ON)
set(RAYKIT_LIB_PARTS mesh scene)
add_subdirectory(${raykit_root} raykit EXCLUDE_FROM_ALL)
find_package(TBB REQUIRED CONFIG)

nanobind_add_module(_raykit NOMINSIZE NB_SUPPRESS_WARNINGS
  src/bindings/module.cpp
  src/bindings/mesh_queries.cpp)
target_link_libraries(_raykit PRIVATE raykit::scene raykit::mesh TBB::tbb raykit_warnings)
install(TARGETS _raykit LIBRARY DESTINATION raykit COMPONENT python)

if(RAYKIT_PYTHON_ORACLE)
  add_subdirectory(${raykit_root}/lib/oracle oracle EXCLUDE_FROM_ALL)
  nanobind_add_module(_oracle NOMINSIZE NB_SUPPRESS_WARNINGS src/bindings/oracle_module.cpp)
  target_link_libraries(_oracle PRIVATE raykit::oracle raykit_warnings)
  install(TARGETS _oracle LIBRARY DESTINATION raykit COMPONENT python)
endif()
