// raykit — leaving a triangle hit: spawn_ray and spawn_ray_to.
//
//   spawn_ray(tri, hit, direction)    a new ray from the hit point (bounces)
//   spawn_ray_to(tri, hit, target)    toward a point, stopping short of it (shadow rays)
//
// The idea of pbrt-v4's OffsetRayOrigin (Pharr, Jakob & Humphreys, "Physically Based
// Rendering", 4th ed., section 6.8.6): compute the hit point p^ = b0 a + b1 b + b2 c in T with a
// proven per-component error bound, move it off the triangle's plane by more than that bound,
// to the side the new ray goes, then one ulp further. Decided exactly here: the side is the
// exact sign of n·direction (or of the target's orient3d), and the origin is provably strictly
// on that side of the exact plane of a, b, c, so exact and exact_half_open never re-hit the
// triangle it left. Proof: docs/proofs/spawn-ray.md
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "raykit/exact/predicates.hpp"
#include "raykit/offset.hpp"
#include "raykit/ray.hpp"
#include "raykit/rounding.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// The spawned origin: the hit point, offset strictly to `side` (+1: where n points) of the
// plane. Each coordinate moves by err_x = R M_x + 5 denorm, M_x = sum |b_i| |v_i,x|, toward
// side * sign(n_x) (exact; a zero component of n does not move), then one ulp further; R covers
// the rounding of p^ (gamma_3, within 4u) and the barycentrics' distance from summing to 1. A
// degenerate triangle (n = 0 exactly) has no plane: the origin is p^ itself.
// Proof: docs/proofs/spawn-ray.md#the-bound
template <class T>
[[nodiscard]] Vec3<T> offset_hit_point(const Triangle<T>& tri, const TriangleHit<T>& hit,
                                       int side) noexcept {
  const Vec3<T> p = hit.b0 * tri.a + hit.b1 * tri.b + hit.b2 * tri.c;
  const Vec3<double> a = convert<double>(tri.a), b = convert<double>(tri.b),
                     c = convert<double>(tri.c);
  constexpr T u = unit_roundoff<T>;
  static_assert(4 * u > gamma<T>(3), "4u covers the rounding of p^ (three products, two sums)");
  static_assert(4 * u > gamma<T>(2) / (1 - gamma<T>(2)), "D = 4u B^ covers the rounding of S^");
  const T sum = (hit.b0 + hit.b1) + hit.b2;
  const T abs_sum = (std::abs(hit.b0) + std::abs(hit.b1)) + std::abs(hit.b2);
  const T sum_error = 4 * u * abs_sum;  // D, above gamma_2 B
  const T relative = 4 * u + (std::abs(sum - 1) + sum_error) / (sum - sum_error) * (1 + 16 * u);
  const Vec3<T> magnitude = std::abs(hit.b0) * abs(tri.a) + std::abs(hit.b1) * abs(tri.b) +
                            std::abs(hit.b2) * abs(tri.c);
  const T underflow = 5 * std::numeric_limits<T>::denorm_min();
  std::array<T, 3> origin{p.x, p.y, p.z};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const int direction = side * exact_arithmetic::normal_component_sign(a, b, c, axis);
    if (direction == 0) continue;
    const T error = relative * magnitude[axis] + underflow;
    origin[axis] = moved_past(origin[axis], direction > 0 ? error : -error);
  }
  return {origin[0], origin[1], origin[2]};
}

}  // namespace detail

// A ray leaving the hit point of `tri` in `direction`: origin offset to the side of the plane
// that `direction` points to (either side when it is parallel), tmin = 0, tmax = inf. `hit` may
// come from any raykit triangle method (any finite barycentrics that sum to about 1).
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Triangle<T>& tri, const TriangleHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  const int side = exact_arithmetic::normal_dot_sign(
      convert<double>(tri.a), convert<double>(tri.b), convert<double>(tri.c),
      convert<double>(direction));
  return Ray<T>{detail::offset_hit_point(tri, hit, side != 0 ? side : 1), direction};
}

// The form every primitive has, spawn_ray(primitive, ray, hit, direction) (DESIGN.md section 2):
// the triangle's hit point comes from the barycentrics alone, so `ray` is not needed.
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Triangle<T>& tri, const Ray<T>&, const TriangleHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  return spawn_ray(tri, hit, direction);
}

// A ray from the hit point toward `target` (as pbrt's SpawnRayTo): the origin is offset to the
// target's side of the plane (orient3d, exact), dir = target - origin and
// tmax = 1 - shadow_epsilon, so the ray stops short of the target. It cannot re-hit the triangle
// when the rounded dir does not point back toward the plane, which holds unless the target is
// within the rounding of target - origin of the plane.
template <class T>
[[nodiscard]] Ray<T> spawn_ray_to(const Triangle<T>& tri, const TriangleHit<T>& hit,
                                  const Vec3<T>& target) noexcept {
  const int side = exact_arithmetic::orient3d(convert<double>(tri.a), convert<double>(tri.b),
                                              convert<double>(tri.c), convert<double>(target));
  const Vec3<T> origin = detail::offset_hit_point(tri, hit, side != 0 ? side : 1);
  return Ray<T>{origin, target - origin, T(0), T(1) - shadow_epsilon<T>};
}

}  // namespace raykit
