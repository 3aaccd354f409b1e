# raykit::scene — Embree-accelerated scenes of raykit primitives (DESIGN.md section 7).
# Embree and TBB are private: the public header (include/raykit/scene.hpp) shows raykit types
# only, so a consumer needs neither's headers.
find_package(embree 3.13 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)

add_library(raykit_scene STATIC
  src/scene.cpp
  src/embree_space.cpp
  src/clusters.cpp
  src/winding_tree.cpp)
add_library(raykit::scene ALIAS raykit_scene)
target_include_directories(raykit_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# TriangleMesh<T> comes from lib/mesh: its target when lib/mesh is built (the top level adds it
# first), else just its header.
if(TARGET raykit::mesh)
  target_link_libraries(raykit_scene PUBLIC raykit::mesh)
else()
  target_include_directories(raykit_scene PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib/mesh/include>)
endif()
target_link_libraries(raykit_scene PUBLIC raykit::raykit PRIVATE embree TBB::tbb $<BUILD_INTERFACE:raykit_warnings>)
set_target_properties(raykit_scene PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME scene)
raykit_install_part(raykit_scene ${CMAKE_CURRENT_SOURCE_DIR}/include)
