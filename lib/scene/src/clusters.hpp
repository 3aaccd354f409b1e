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

#include "raykit/vec.hpp"

namespace raykit::scene_detail {

// Measured (raykit-scene-bench, tools/bench/scene/, 384^2 primary rays on the 69,666-triangle
// Stanford bunny, 1 thread, best of 3, on a loaded 2-core machine), Mrays/s for C = 1 / 2 / 4 / 8 / 16:
//   float  moller_trumbore 2.10 1.62 1.44 0.96 0.68   exact 1.59 1.14 0.76 0.53 0.34
//   double moller_trumbore 2.22 1.65 1.23 0.96 0.70   exact 1.06 0.80 0.61 0.45 0.31
// (watertight and exact_half_open alike; embree_native does not use clusters). One triangle
// per primitive is fastest: a callback costs less than a triangle test, and every triangle of a
// visited cluster must be tested on the caller's full ray (narrowing its tmax to the best hit
// could change the returned t, see scene.cpp), while Embree's vectorised box tests cull single
// triangles first. The clustering stays, with C = 1, so the choice is one constant.
inline constexpr std::size_t triangles_per_cluster = 1;

// The indices 0 .. centroids.size() - 1 sorted by the Morton code of each centroid within the
// centroids' bounding box (10 bits per axis; ties by index, so the order is deterministic).
[[nodiscard]] std::vector<std::uint32_t> morton_order(const std::vector<Vec3<double>>& centroids);

[[nodiscard]] constexpr std::size_t cluster_count(std::size_t triangles) noexcept {
  return (triangles + triangles_per_cluster - 1) / triangles_per_cluster;
}

}  // namespace raykit::scene_detail
