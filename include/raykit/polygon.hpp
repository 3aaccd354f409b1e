// raykit — planar polygons: the seed's "intersect the plane, then point-in-polygon in 2-D".
//
// A polygon is a view of count >= 3 vertices (polygon/types.hpp), planar, of any winding,
// simple or not; self-intersecting polygons use the even-odd rule. One header per method:
//   projected     (the default) the plane hit, the dominant projection and the crossings test
//                 with the half-open rule: a point on an edge or vertex shared by polygons that
//                 tile a region belongs to exactly one (polygon/projected.hpp);
//   triangulated  the same plane hit and t, ear clipping (a fan for convex input), closed
//                 triangles: the boundary and every internal diagonal are inside; non-simple
//                 input gets the crossings test (polygon/triangulated.hpp, also triangulate());
//   exact         exact decisions, boundary included, t within 1 ulp (polygon/exact.hpp).
// spawn_ray and spawn_ray_to leave a hit without re-hitting the polygon (polygon/spawn.hpp).
// `projected` and `exact` share one even-odd traversal with a boundary policy (polygon/even_odd.hpp).
// Zero-area polygons never hit: fewer than 3 vertices, a null pointer, a non-finite vertex, or
// a zero (exactly, for `exact`) or non-finite Newell normal (collinear or coincident vertices,
// and a self-intersecting polygon whose oppositely wound lobes cancel, such as a symmetric
// bow-tie). On non-planar input the fast methods intersect their own rounded plane through the
// centroid; `exact` follows its definition (docs/proofs/polygon-exact.md#definition).
#pragma once

#include <optional>

#include "raykit/polygon/types.hpp"
#include "raykit/polygon/projected.hpp"
#include "raykit/polygon/triangulated.hpp"
#include "raykit/polygon/exact.hpp"
#include "raykit/polygon/spawn.hpp"
#include "raykit/ray.hpp"

namespace raykit {

template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon) noexcept {
  return intersect(ray, polygon, projected);
}

}  // namespace raykit
