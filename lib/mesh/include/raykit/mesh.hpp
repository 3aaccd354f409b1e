// raykit — triangle meshes read from files (OBJ, OFF, PLY, STL, OM), validated.
//
// The loader lives in lib/mesh (target raykit::mesh): OpenMesh's readers, cross-checked by
// raykit's own (lib/mesh/src/load_mesh.cpp says which reads what; the README's "Meshes" section
// sums it up). OpenMesh types never appear here: raykit::mesh links OpenMeshCore privately.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "raykit/triangle_mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// TriangleMesh<T> (include/raykit/triangle_mesh.hpp): positions, triangles indexing them, and
// optional per-vertex normals and uvs.

// Every loading failure: missing or unreadable file, unknown format, parse failure or
// truncation, NaN/Inf vertex, index out of range, a face of fewer than three vertices, zero
// faces, a file OpenMesh's reader reads differently from raykit's, a header count beyond the
// bytes that follow it, material libraries beyond material_library_bytes. what() is
// "<path>: <problem>".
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
  std::size_t polygons_triangulated = 0;  // faces with more than three (distinct) corners
  std::size_t degenerate_triangles = 0;   // zero area, decided exactly; kept in the mesh
  // Polygons raykit's ear clipping could not split (self-intersecting or self-touching, zero
  // Newell normal, or no ear left under rounding): each became the fan from its first vertex.
  std::size_t nonsimple_polygons = 0;
  // Data the file holds that the mesh does not keep, in words: normals or uvs given for some
  // vertices only, corners of one vertex naming different normals or uvs (the last is kept),
  // and what OpenMesh's reader logged (e.g. a missing material file).
  std::vector<std::string> warnings;
};

// The most an OBJ file's material libraries (mtllib) may hold in all, each counted at every
// mtllib line naming it: OpenMesh's reader reads them whole into memory, once per line. A
// file naming more is a MeshError (before anything is read), as is one naming a device, FIFO
// or folder.
inline constexpr std::uintmax_t material_library_bytes = std::uintmax_t{16} << 20;

template <class T>
struct LoadedMesh {
  TriangleMesh<T> mesh;
  MeshReport report;
};

// Loads a mesh file; the format is the extension's (case-insensitive). Polygons are split by
// raykit::triangulate (polygon.hpp), the triangles `triangulated` tests; triangles index the
// file's own vertex array, so shared vertices stay shared and bit-identical (none are
// duplicated, none welded; STL's per-facet corners are merged by exact value). Positions are
// the file's numbers rounded to double as strtod rounds them (binary data exactly), and for
// T = float that double rounded to float (which can differ from strtof's rounding by an ulp).
// Thread-safe: OpenMesh's readers and log streams are process-global, so the OpenMesh part of
// concurrent loads is serialised by a mutex (other OpenMesh use in the process is not).
// T is float or double (explicitly instantiated in lib/mesh). Throws MeshError.
template <class T>
[[nodiscard]] LoadedMesh<T> load_mesh_with_report(const std::string& path);

template <class T>
[[nodiscard]] TriangleMesh<T> load_mesh(const std::string& path) {
  return load_mesh_with_report<T>(path).mesh;
}

// The triangles of zero area, decided exactly (raykit::has_zero_area): what
// MeshReport::degenerate_triangles counts, for meshes built or changed after loading.
// T is float or double. Throws std::out_of_range for a vertex index beyond positions.
template <class T>
[[nodiscard]] std::size_t count_degenerate_triangles(const TriangleMesh<T>& mesh);

}  // namespace raykit
