// raykit — triangle meshes read from files (OBJ, OFF, PLY, STL, OM) through OpenMesh, validated.
//
// OpenMesh types never appear here: the loader lives in lib/mesh (target raykit::mesh), which
// links OpenMeshCore privately.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "raykit/vec.hpp"

namespace raykit {

// An indexed triangle mesh. Triangles index positions; a vertex shared by several triangles is
// stored once, so neighbours see bit-identical coordinates (what watertight tests need).
// normals and uvs are per vertex: empty, or exactly positions.size() entries.
template <class T>
struct TriangleMesh {
  std::vector<Vec3<T>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Vec3<T>> normals;
  std::vector<std::array<T, 2>> uvs;
};

// Every loading failure: missing or unreadable file, unknown format, parse failure, NaN/Inf
// vertex, index out of range, zero faces. what() is "<path>: <problem>".
class MeshError : public std::runtime_error {
 public:
  MeshError(std::string path, std::string problem);
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string path_, problem_;
};

// What loading found, beside the mesh itself.
struct MeshReport {
  std::string format;                     // "obj", "off", "ply", "stl", "om"
  std::size_t vertices = 0;               // as read
  std::size_t faces = 0;                  // as read (before triangulation)
  std::size_t polygons_triangulated = 0;  // faces with more than three vertices
  std::size_t degenerate_triangles = 0;   // zero area, decided exactly; kept in the mesh
};

template <class T>
struct LoadedMesh {
  TriangleMesh<T> mesh;
  MeshReport report;
};

// T is float or double (explicitly instantiated in lib/mesh). Throws MeshError.
template <class T>
[[nodiscard]] LoadedMesh<T> load_mesh_with_report(const std::string& path);

template <class T>
[[nodiscard]] TriangleMesh<T> load_mesh(const std::string& path) {
  return load_mesh_with_report<T>(path).mesh;
}

}  // namespace raykit
