// raykit — spawn_ray(sphere, ray, hit, direction): a ray leaving a sphere hit that cannot find
// the surface it leaves again at t ~ 0 (shadow and bounce rays).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "raykit/offset.hpp"
#include "raykit/ray.hpp"
#include "raykit/rounding.hpp"
#include "raykit/sphere/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// A ray leaving the sphere at a hit of `ray`, towards `direction`, whose origin lies strictly
// on the side of the surface that `direction` points to (pbrt-v4's reprojection and
// OffsetRayOrigin: Pharr, Jakob & Humphreys, Physically Based Rendering, 4th ed., 6.8.6). The
// sphere hit holds only t, so the ray that produced it is an argument. Returns
// {origin, direction, 0, inf}.
// The side: outward (away from the centre) when dot(direction, n) >= 0, n the computed outward
// normal at the hit, inward otherwise (pbrt's rule).
// The point: x = o + t d reprojected onto the sphere, p = c + r f/|f|, f = x - c (scaled by a
// power of two first, against under- and overflow), so any method's t will do; each p_i is
// within err_i = gamma_8 |g_i| + gamma_3 |p_i| + 2 denorm (g = r f/|f| as computed) of the
// exact surface point in f's direction (docs/proofs/sphere.md#spawn-point-error).
// The offset: along n by (1 + 32 u) sum_i |n_i| err_i outward, then one ulp further; the origin
// is then strictly outside, with no condition on sizes short of under- and overflow
// (docs/proofs/sphere.md#spawn-outward). Inward the offset is twice that plus a curvature term
// 32 E^2 / r, E = sum_i err_i, capped at r; strictly inside whenever E <= r / 64
// (docs/proofs/sphere.md#spawn-inward).
// Precondition: `hit` came from intersecting `ray` with `sphere` (any method). A hit point at the
// centre itself (no direction to reproject along) returns the unreprojected point x.
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Sphere<T>& sphere, const Ray<T>& ray, const SphereHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  const Vec3<T> x = point_at(ray, hit.t);
  Vec3<T> f = x - sphere.center;
  const T largest = std::max({std::abs(f.x), std::abs(f.y), std::abs(f.z)});
  if (!(largest > 0) || !std::isfinite(largest)) {
    return Ray<T>{x, direction, 0, detail::infinity<T>};
  }
  const int exponent = std::ilogb(largest);
  f = {std::ldexp(f.x, -exponent), std::ldexp(f.y, -exponent), std::ldexp(f.z, -exponent)};
  const T scale = sphere.radius / std::sqrt(dot(f, f));
  const Vec3<T> from_center = scale * f;  // g
  const Vec3<T> point = sphere.center + from_center;
  const Vec3<T> normal = from_center / sphere.radius;
  const auto error_of = [](T g, T p) {
    return gamma<T>(8) * std::abs(g) + gamma<T>(3) * std::abs(p) +
           2 * std::numeric_limits<T>::denorm_min();
  };
  const Vec3<T> error{error_of(from_center.x, point.x), error_of(from_center.y, point.y),
                      error_of(from_center.z, point.z)};
  const T normal_error = dot(abs(normal), error);
  const bool outward = !(dot(direction, normal) < 0);
  T distance = (1 + 32 * unit_roundoff<T>) * normal_error;
  if (!outward) {
    const T total_error = error.x + error.y + error.z;
    distance = std::min(2 * distance + 32 * (total_error / sphere.radius) * total_error,
                        sphere.radius);
    distance = -distance;
  }
  const Vec3<T> offset = distance * normal;
  const Vec3<T> origin{detail::moved_past(point.x, offset.x), detail::moved_past(point.y, offset.y),
                       detail::moved_past(point.z, offset.z)};
  return Ray<T>{origin, direction, 0, detail::infinity<T>};
}

}  // namespace raykit
