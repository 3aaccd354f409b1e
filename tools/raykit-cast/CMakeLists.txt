# raykit-cast, the scanline ray-cast tool (issue "cast", DESIGN.md section 7). Small sources,
# one concept each (src/*.hpp); the scene, mesh and image libraries do the heavy lifting.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)

add_executable(raykit-cast
  src/main.cpp
  src/options.cpp
  src/run.cpp
  src/output_file.cpp
  src/scene_file.cpp
  src/json_reader.cpp
  src/transform.cpp
  src/camera.cpp
  src/world.cpp
  src/vertex_normals.cpp
  src/surface.cpp
  src/shadow_ray.cpp
  src/shading.cpp
  src/aov.cpp
  src/progress.cpp
  src/scanlines.cpp
  src/render.cpp
  src/compare.cpp
  src/arbitrate.cpp
  src/report.cpp)
target_link_libraries(raykit-cast PRIVATE
  raykit::raykit raykit::mesh raykit::scene raykit::image raykit::oracle
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb raykit_warnings)
target_compile_definitions(raykit-cast PRIVATE RAYKIT_VERSION="${PROJECT_VERSION}")
