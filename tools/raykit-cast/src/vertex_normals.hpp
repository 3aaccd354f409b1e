// raykit-cast — per-vertex normals for meshes whose file has none.
#pragma once

#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit::cast {

// Area-weighted vertex normals: each vertex gets the normalised sum of (b - a) x (c - a) over
// its triangles (the cross product's length is twice the area, so large faces weigh more),
// summed in double. A vertex whose sum is zero (no non-degenerate triangle, or faces that
// cancel) gets the normal of its first non-degenerate triangle, else (0, 0, 1); such a vertex
// is never the only support of a hit.
template <class T>
[[nodiscard]] std::vector<Vec3<T>> area_weighted_vertex_normals(const TriangleMesh<T>& mesh);

}  // namespace raykit::cast
