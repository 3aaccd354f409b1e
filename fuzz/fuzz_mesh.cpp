// fuzz_mesh: raykit::load_mesh_with_report<float> and <double> over every format. Byte 0 picks
// the format (its value modulo 5: obj, off, ply, stl, om), the rest is the file's contents,
// written to a file of that extension (load_mesh reads paths). Properties:
//   - each load returns a mesh or throws raykit::MeshError naming the path; nothing else
//     escapes (a bad_alloc, a std::length_error, OpenMesh's exceptions are findings);
//   - a loaded mesh's triangles index its positions, every position, normal and uv is finite,
//     and normals and uvs are absent or one per vertex;
//   - float and double agree: both load with the same vertex, face and triangle counts, or both
//     throw, or only float throws because a coordinate overflows float.
// Time and memory proportional to the input are the run's limits (-timeout, -rss_limit_mb,
// -malloc_limit_mb: tools/fuzz-smoke.sh, fuzz/campaign.sh).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>

#include "input_file.hpp"
#include "property.hpp"
#include "raykit/mesh.hpp"

namespace {

using raykit_fuzz::require;

constexpr const char* formats[] = {"obj", "off", "ply", "stl", "om"};

// The loaded mesh, or nullopt with the MeshError's message in `problem`.
template <class T>
std::optional<raykit::LoadedMesh<T>> load(const std::string& path, std::string& problem) {
  try {
    return raykit::load_mesh_with_report<T>(path);
  } catch (const raykit::MeshError& error) {
    problem = error.what();
    require(problem.rfind(path + ": ", 0) == 0 && error.path() == path,
            "a MeshError's message begins with the path", problem);
  } catch (const std::exception& error) {
    require(false, "load_mesh throws nothing but MeshError", error.what());
  } catch (...) {
    require(false, "load_mesh throws nothing but MeshError", "(not a std::exception)");
  }
  return std::nullopt;
}

template <class T>
void check_mesh(const raykit::LoadedMesh<T>& loaded, const std::string& path) {
  const raykit::TriangleMesh<T>& mesh = loaded.mesh;
  const std::size_t vertices = mesh.positions.size();
  require(vertices == loaded.report.vertices, "the report counts the mesh's vertices", path);
  require(!mesh.triangles.empty(), "a loaded mesh has triangles", path);
  for (const auto& triangle : mesh.triangles) {
    for (const std::uint32_t index : triangle) require(index < vertices, "every index in range", path);
  }
  for (const auto& position : mesh.positions) require(raykit::is_finite(position), "positions finite", path);
  require(mesh.normals.empty() || mesh.normals.size() == vertices, "normals: none or one per vertex", path);
  for (const auto& normal : mesh.normals) require(raykit::is_finite(normal), "normals finite", path);
  require(mesh.uvs.empty() || mesh.uvs.size() == vertices, "uvs: none or one per vertex", path);
  for (const auto& uv : mesh.uvs) {
    require(std::isfinite(uv[0]) && std::isfinite(uv[1]), "uvs finite", path);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string name = std::string("input.") + formats[data[0] % 5];
  const std::string path = raykit_fuzz::input_directory().write(name, data + 1, size - 1);
  std::string float_problem, double_problem;
  const auto as_float = load<float>(path, float_problem);
  const auto as_double = load<double>(path, double_problem);
  if (as_float) check_mesh(*as_float, path);
  if (as_double) check_mesh(*as_double, path);
  if (as_float && as_double) {
    require(as_float->report.vertices == as_double->report.vertices &&
                as_float->report.faces == as_double->report.faces &&
                as_float->mesh.triangles.size() == as_double->mesh.triangles.size(),
            "float and double loads agree on the counts", path);
  } else if (as_double) {
    require(float_problem.find("overflows float") != std::string::npos,
            "only float's range refuses a file double loads", float_problem);
  } else {
    require(!as_float, "a file float loads, double loads", double_problem);
  }
  return 0;
}
