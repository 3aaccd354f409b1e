# raykit::mesh — triangle meshes from OBJ, OFF, PLY, STL and OM files, validated (DESIGN.md
# section 6, header <raykit/mesh.hpp>). OpenMesh is a private dependency: its types never
# appear in raykit's headers. Static and position independent, so that shared objects (the
# Python extension) can link it too. Installed with the package (raykit::mesh).
find_package(OpenMesh CONFIG REQUIRED)

add_library(raykit_mesh STATIC
  src/load_mesh.cpp
  src/mesh_file.cpp
  src/om_structure.cpp
  src/openmesh_reader.cpp
  src/read_obj.cpp
  src/read_off.cpp
  src/read_ply.cpp
  src/read_stl.cpp)
add_library(raykit::mesh ALIAS raykit_mesh)
target_include_directories(raykit_mesh PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(raykit_mesh PUBLIC raykit::raykit PRIVATE OpenMeshCore $<BUILD_INTERFACE:raykit_warnings>)
set_target_properties(raykit_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME mesh)
raykit_install_part(raykit_mesh ${CMAKE_CURRENT_SOURCE_DIR}/include)
# GCC 12 reports -Wmaybe-uninitialized inside OpenMesh's own headers (PropertyT<Vec3d>::push_back
# value-initialises an OpenMesh vector, whose default constructor leaves it uninitialised); the
# warning is about OpenMesh's code, and -Werror would turn it into a build failure.
set_source_files_properties(src/openmesh_reader.cpp PROPERTIES COMPILE_OPTIONS
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
