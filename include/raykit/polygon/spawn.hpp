// raykit — spawn_ray(polygon, ray, hit, direction) and spawn_ray_to(polygon, ray, hit, target):
// a ray leaving a polygon hit that provably does not meet the polygon again.
//
// As for the plane (plane/spawn.hpp, after pbrt-v4's OffsetRayOrigin): the hit point
// p = o + t d computed in T is moved along one axis, to the side the new ray goes, by more than
// its distance from the polygon's plane, then one ulp further. Two planes count:
//   the exact method's, N·(x - v0) = 0 with N the exact Newell normal (polygon.hpp): the
//     distance is N·(v0 - p) / N_k from accurate fan sums, the side the exact sign of N·direction,
//     so the exact method never meets the polygon again;
//   the fast methods' rounded plane polygon_plane(polygon): plane_offset, so the plane value
//     projected and triangulated compute at the origin has that side's sign too (whenever the
//     rounded normal's component along the axis has N's sign).
// Proof: docs/proofs/spawn-ray.md#polygon.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/fan_sum.hpp"
#include "raykit/exact/parameter.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/offset.hpp"
#include "raykit/plane/spawn.hpp"
#include "raykit/polygon/exact.hpp"
#include "raykit/polygon/types.hpp"
#include "raykit/ray.hpp"
#include "raykit/rounding.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// Whether the exact method can hit the polygon at all: a vertex array of count >= 3 finite
// vertices (a zero exact Newell normal is found later).
template <class T>
[[nodiscard]] bool has_finite_vertices(const PolygonView<T>& polygon) noexcept {
  if (polygon.vertices == nullptr || polygon.count < 3) return false;
  return std::all_of(polygon.vertices, polygon.vertices + polygon.count,
                     [](const Vec3<T>& v) { return is_finite(v); });
}

// The exact Newell normal's component `axis` to relative exact_arithmetic::value_tolerance<T> (exactly 0
// when it is 0): a fan sum of the triangle normals (v_i - v0) x (v_{i+1} - v0).
template <class T>
[[nodiscard]] exact_arithmetic::ScaledDoubleDouble newell_component(const PolygonView<T>& polygon,
                                                                    std::size_t axis) noexcept {
  return detail::newell_component_sum(polygon, axis).value(exact_arithmetic::value_tolerance<T>);
}

// |x|, x a scaled double-double.
[[nodiscard]] inline exact_arithmetic::ScaledDoubleDouble magnitude_of(
    const exact_arithmetic::ScaledDoubleDouble& x) noexcept {
  if (x.significand.hi >= 0) return x;
  return {{-x.significand.hi, -x.significand.lo}, x.exponent};
}

// `point` moved along one axis k to `side` (+1: where N points) of both planes: past the exact
// plane by more than |N·(v0 - point)| / |N_k| (when point is not strictly on `side` already),
// and past the rounded plane by plane_offset (when the rounded normal's component k has N_k's
// sign). k is the dominant axis of the rounded Newell normal, or the first axis after it where
// N_k != 0. A polygon the exact method never hits (no finite vertices, N == 0): `point`.
template <class T>
[[nodiscard]] Vec3<T> offset_from_polygon(const PolygonView<T>& polygon, const Vec3<T>& point,
                                          int side) noexcept {
  namespace ea = exact_arithmetic;
  if (!has_finite_vertices(polygon) || !is_finite(point)) return point;
  const std::size_t dominant = dominant_axis(newell_normal(polygon));
  std::size_t axis = dominant;
  ea::ScaledDoubleDouble normal_component = newell_component(polygon, axis);
  for (std::size_t step = 1; step < 3 && normal_component.significand.hi == 0; ++step) {
    axis = (dominant + step) % 3;
    normal_component = newell_component(polygon, axis);
  }
  if (normal_component.significand.hi == 0) return point;  // N == 0: no plane
  const int normal_sign = normal_component.significand.hi > 0 ? 1 : -1;
  const T tiny = std::numeric_limits<T>::denorm_min();
  T offset = 0;
  // The exact plane: numerator = N·(v0 - point), so side N·(point - v0) = -side numerator.
  const Vec3<double> at = convert<double>(point);
  const ea::ScaledDoubleDouble numerator =
      detail::fan_sum(polygon, ea::polynomials::PlaneNumerator{}, at).value(exact_arithmetic::value_tolerance<T>);
  if (side * numerator.significand.hi >= 0) {
    const T ratio = ea::divide_rounded<T>(magnitude_of(numerator), magnitude_of(normal_component));
    offset = (1 + 8 * unit_roundoff<T>) * ratio + 4 * tiny;
  }
  // The rounded plane of the fast methods.
  const std::optional<Plane<T>> rounded = polygon_plane(polygon);
  if (rounded && (rounded->normal[axis] > 0 ? 1 : (rounded->normal[axis] < 0 ? -1 : 0)) == normal_sign) {
    offset = std::max(offset, plane_offset(*rounded, point, axis, side));
  }
  return moved_along(point, axis, normal_sign == side ? offset : -offset);
}

// The exact sign of N·(v0 - x) for a finite x (a fan sum); 0 otherwise.
template <class T>
[[nodiscard]] int polygon_numerator_sign(const PolygonView<T>& polygon, const Vec3<T>& x) noexcept {
  if (!has_finite_vertices(polygon) || !is_finite(x)) return 0;
  const Vec3<double> at = convert<double>(x);
  return detail::fan_sum(polygon, exact_arithmetic::polynomials::PlaneNumerator{}, at).sign();
}

}  // namespace detail

// A ray leaving the hit of `ray` on `polygon` in `direction`: tmin = 0, tmax = inf, the origin
// strictly on the side of the exact method's plane that `direction` points to (the exact sign
// of N·direction, N the exact Newell normal; +N's side when it is parallel), so exact never
// meets the polygon again; the plane value the fast methods compute at the origin has that sign
// too (see the header comment). `hit` may come from any raykit polygon method.
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const PolygonView<T>& polygon, const Ray<T>& ray,
                               const PolygonHit<T>& hit, const Vec3<T>& direction) noexcept {
  int side = 1;
  if (detail::has_finite_vertices(polygon) && is_finite(direction)) {
    const Vec3<double> along = convert<double>(direction);
    const int direction_side =
        detail::fan_sum(polygon, exact_arithmetic::polynomials::NormalDot{}, along).sign();
    if (direction_side != 0) side = direction_side;
  }
  return Ray<T>{detail::offset_from_polygon(polygon, point_at(ray, hit.t), side), direction};
}

// A ray from the hit toward `target` (a shadow ray): the origin offset to the target's side of
// the exact method's plane (the exact sign of N·(target - v0); +N's side for a target in the
// plane), dir = target - origin, tmax = 1 - shadow_epsilon, as the plane's spawn_ray_to.
template <class T>
[[nodiscard]] Ray<T> spawn_ray_to(const PolygonView<T>& polygon, const Ray<T>& ray,
                                  const PolygonHit<T>& hit, const Vec3<T>& target) noexcept {
  const int target_side = -detail::polygon_numerator_sign(polygon, target);
  const Vec3<T> origin =
      detail::offset_from_polygon(polygon, point_at(ray, hit.t), target_side != 0 ? target_side : 1);
  return Ray<T>{origin, target - origin, T(0), T(1) - shadow_epsilon<T>};
}

}  // namespace raykit
