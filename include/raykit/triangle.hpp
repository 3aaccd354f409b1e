// raykit — the triangle and every method that intersects it.
//
//   intersect(ray, tri [, cull])                            the default: watertight
//   intersect(ray, tri, raykit::moller_trumbore [, cull])   Möller & Trumbore 1997 (triangle/moller_trumbore.hpp)
//   intersect(ray, tri, raykit::watertight      [, cull])   Woop, Benthin & Wald 2013 (triangle/watertight.hpp)
//   intersect(ray, tri, raykit::projected       [, cull])   the seed: plane hit + area ratios (triangle/projected.hpp)
//   intersect(ray, tri, raykit::exact           [, cull])   exact, closed triangle (triangle/exact.hpp)
//   intersect(ray, tri, raykit::exact_half_open [, cull])   exact, each surface point owned once
//   classify(ray, tri), has_zero_area(tri)                  exact (triangle/exact.hpp)
//   spawn_ray(tri, hit, direction), spawn_ray_to(tri, hit, target)   triangle/spawn.hpp
//   compare_hit_parameters, compare_exact_hits              exact hit order (triangle/order.hpp)
//   interpolate(hit, v0, v1, v2)                            shading attributes at a hit
//   closest_point(p, tri)                                   nearest point, distance, barycentrics
//                                                           (Ericson 2005; triangle/closest_point.hpp)
//   solid_angle(p, tri)                                     signed solid angle and its error bound
//                                                           (Van Oosterom & Strackee 1983; triangle/solid_angle.hpp)
//
// Include a method's header alone to get that method only: the fast ones
// (moller_trumbore, watertight, projected) do not pull in the exact arithmetic.
#pragma once

#include <array>
#include <optional>

#include "raykit/barycentric.hpp"
#include "raykit/triangle/closest_point.hpp"
#include "raykit/triangle/exact.hpp"
#include "raykit/triangle/exact_half_open.hpp"
#include "raykit/triangle/moller_trumbore.hpp"
#include "raykit/triangle/order.hpp"
#include "raykit/triangle/projected.hpp"
#include "raykit/triangle/solid_angle.hpp"
#include "raykit/triangle/spawn.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/triangle/watertight.hpp"

namespace raykit {

// The default method is watertight.
// Semantics of every method (DESIGN.md section 3): the closed triangle (edges and vertices hit),
// the closed range tmin <= t <= tmax, invalid rays never hit. The fast methods miss coplanar
// rays (det == 0) and reject a triangle whose floating-point normal, from the vertices in
// lexicographic order, is zero (detail::is_hittable: the vertex set decides, never the
// winding); the exact methods decide zero area exactly. Barycentrics come back in the caller's
// vertex order: point = b0 a + b1 b + b2 c. Unculled, the vertex order never decides a hit for
// watertight (short of a t within rounding of a bound), and the reversal (a, c, b) is
// bit-identical for watertight and projected; moller_trumbore can change its answer for rays
// within rounding of an edge. Each method's header states its error bound as asserted on the
// tests' well-conditioned family; every bound assumes -ffp-contract=off (CMakeLists.txt).
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      Cull cull = Cull::none) noexcept {
  return intersect(ray, tri, watertight, cull);
}

// Interpolated shading at a hit: hit.b0 v0 + hit.b1 v1 + hit.b2 v2 (v0 at a, v1 at b, v2 at c).
template <class T, class A>
[[nodiscard]] constexpr auto interpolate(const TriangleHit<T>& hit, const A& v0, const A& v1,
                                         const A& v2) noexcept(noexcept(interpolate(
    std::array<T, 3>{hit.b0, hit.b1, hit.b2}, v0, v1, v2))) {
  return interpolate(std::array<T, 3>{hit.b0, hit.b1, hit.b2}, v0, v1, v2);
}

}  // namespace raykit
