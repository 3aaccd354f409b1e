// raykit — spawn_ray(plane, ray, hit, direction) and spawn_ray_to(plane, ray, hit, target): a
// ray leaving a plane hit that provably does not meet the plane again (shadow and bounce rays).
//
// The idea of pbrt-v4's OffsetRayOrigin (Pharr, Jakob & Humphreys, "Physically Based
// Rendering", 4th ed., 6.8.6): the hit point p = o + t d computed in T, moved off the plane by
// more than a proven bound on its distance, to the side the new ray goes, then one ulp further.
// The bound is the plane value n·p + D as T evaluates it plus that evaluation's own rounding
// error (pbrt's error-bound style), so the t of any method (naive or exact) will do. The side is
// decided exactly. Proof: docs/proofs/spawn-ray.md#plane.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "raykit/exact/predicates.hpp"
#include "raykit/offset.hpp"
#include "raykit/plane/types.hpp"
#include "raykit/ray.hpp"
#include "raykit/rounding.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// How far `point` must move along `axis` (a nonzero component of the normal), to `side` (+1:
// where the normal points), so that the moved point q has
//   side (n·q + D) > gamma_4 (|n|·|q| + |D|) + 2 denorm,
// the rounding error bound of n·q + D evaluated in T: q is then strictly on `side` of the exact
// plane, and fl(n·q + D), the value naive computes, has the sign `side` too. Computed from the
// value at `point` and its own error bound (docs/proofs/spawn-ray.md#plane-offset).
// Finite inputs and results assumed (an overflow gives inf).
template <class T>
[[nodiscard]] T plane_offset(const Plane<T>& plane, const Vec3<T>& point, std::size_t axis,
                             int side) noexcept {
  const T tiny = std::numeric_limits<T>::denorm_min();
  const T value = dot(plane.normal, point) + plane.d;
  const T magnitude = dot(abs(plane.normal), abs(point)) + std::abs(plane.d);
  const T error = gamma<T>(6) * magnitude + 4 * tiny;
  const T wrong_side = std::max(T(0), side > 0 ? -value : value);
  return (1 + 16 * unit_roundoff<T>) * (2 * error + wrong_side) / std::abs(plane.normal[axis]) + tiny;
}

// `point` with coordinate `axis` moved strictly past point[axis] + offset (moved_past).
template <class T>
[[nodiscard]] Vec3<T> moved_along(const Vec3<T>& point, std::size_t axis, T offset) noexcept {
  return {axis == 0 ? moved_past(point.x, offset) : point.x,
          axis == 1 ? moved_past(point.y, offset) : point.y,
          axis == 2 ? moved_past(point.z, offset) : point.z};
}

// `point` moved along the normal's dominant axis by plane_offset, to `side` (+1 or -1) of the
// plane. An invalid plane (zero or non-finite normal, non-finite D) has no sides: `point`.
template <class T>
[[nodiscard]] Vec3<T> offset_from_plane(const Plane<T>& plane, const Vec3<T>& point, int side) noexcept {
  if (!is_valid(plane)) return point;
  const std::size_t axis = dominant_axis(plane.normal);
  const T offset = plane_offset(plane, point, axis, side);
  return moved_along(point, axis, (plane.normal[axis] > 0) == (side > 0) ? offset : -offset);
}

// The exact sign of n·v; +1 when it is 0 (v parallel to the plane), v is not finite or the
// plane is invalid.
template <class T>
[[nodiscard]] int plane_side_of_direction(const Plane<T>& plane, const Vec3<T>& v) noexcept {
  if (!is_valid(plane) || !is_finite(v)) return 1;
  const int side = exact_arithmetic::plane_dot_sign(convert<double>(plane.normal), convert<double>(v));
  return side != 0 ? side : 1;
}

}  // namespace detail

// A ray leaving the hit of `ray` on `plane` in `direction`: tmin = 0, tmax = inf, the origin
// strictly on the side of the plane that `direction` points to (the exact sign of n·direction;
// +n's side when it is parallel), so exact never meets the plane again; the plane value naive
// computes at the origin has that sign too. `hit` may come from any raykit plane method (or any
// t near the plane: only the computed point is used).
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Plane<T>& plane, const Ray<T>& ray, const PlaneHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  const int side = detail::plane_side_of_direction(plane, direction);
  return Ray<T>{detail::offset_from_plane(plane, point_at(ray, hit.t), side), direction};
}

// A ray from the hit toward `target` (a shadow ray, as pbrt's SpawnRayTo): the origin offset to
// the target's side of the plane (the exact sign of n·target + D; +n's side for a target in the
// plane), dir = target - origin and tmax = 1 - shadow_epsilon, so the ray stops short of the
// target. It cannot meet the plane when the rounded dir does not point back toward it, which
// holds unless the target is within the rounding of target - origin of the plane.
template <class T>
[[nodiscard]] Ray<T> spawn_ray_to(const Plane<T>& plane, const Ray<T>& ray, const PlaneHit<T>& hit,
                                  const Vec3<T>& target) noexcept {
  int side = 1;
  if (is_valid(plane) && is_finite(target)) {
    const int target_side = exact_arithmetic::plane_value_sign(
        convert<double>(plane.normal), static_cast<double>(plane.d), convert<double>(target));
    if (target_side != 0) side = target_side;
  }
  const Vec3<T> origin = detail::offset_from_plane(plane, point_at(ray, hit.t), side);
  return Ray<T>{origin, target - origin, T(0), T(1) - shadow_epsilon<T>};
}

}  // namespace raykit
