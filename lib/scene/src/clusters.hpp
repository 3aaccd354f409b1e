// raykit::scene internals — grouping a mesh's triangles into Embree primitives.
//
// Each Embree user primitive of a mesh is a cluster of up to triangles_per_cluster triangles
// that are neighbours in Morton (Z-order) of their centroids, so one callback tests a compact
// group and its bounding box stays tight. The permutation maps a cluster slot back to the
// triangle's index in the caller's mesh (SceneHit::primitive).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "embree_space.hpp"
#include "raykit/triangle_mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit::scene_detail {

// Triangles per cluster: 1, the fastest of 1, 2, 4, 8 and 16 (docs/performance.md#cluster-size).
inline constexpr std::size_t triangles_per_cluster = 1;

[[nodiscard]] constexpr std::size_t cluster_count(std::size_t triangles) noexcept {
  return (triangles + triangles_per_cluster - 1) / triangles_per_cluster;
}

// A mesh's triangles in clusters: cluster k holds the triangles order[k C .. (k + 1) C)
// (C = triangles_per_cluster; the last cluster may hold fewer). No box is stored: cluster_box
// computes one when Embree's build or the scene's bounding box asks (a stored double box and
// Embree float bounds cost 80 bytes per triangle, more than the mesh itself).
struct Clusters {
  std::vector<std::uint32_t> order;  // a permutation of the mesh's triangle indices
};

// The clusters of a mesh whose indices are valid: its triangles in the Morton order of their
// centroids (morton_order), cut into runs of triangles_per_cluster. T is float or double.
template <class T>
[[nodiscard]] Clusters cluster_triangles(const TriangleMesh<T>& mesh);

// The box of cluster k's vertices, in world coordinates, exact (the coordinates widened to double).
template <class T>
[[nodiscard]] Box cluster_box(const TriangleMesh<T>& mesh, const Clusters& clusters, std::size_t k) noexcept;

// The indices 0 .. centroids.size() - 1 sorted by the Morton code of each centroid within the
// centroids' bounding box (10 bits per axis; ties by index, so the order is deterministic).
[[nodiscard]] std::vector<std::uint32_t> morton_order(const std::vector<Vec3<double>>& centroids);

}  // namespace raykit::scene_detail
