// raykit — Ray, the seed's x(t) = p + t d, with the bounds every routine honours.
//
// t is in units of dir, which is never normalised for you. A hit needs tmin <= t <= tmax
// (closed) and a finite t. A ray with a NaN or infinite origin/direction component, a zero
// direction, a NaN bound or tmin > tmax is invalid and never hits (DESIGN.md section 3).
#pragma once

#include <cmath>
#include <limits>

#include "raykit/vec.hpp"

namespace raykit {

namespace detail {
// The default tmax. A constant rather than numeric_limits<T>::infinity() in the member
// initialiser: GCC 12 has an internal compiler error (cp/call.cc build_call_a) on the latter
// when Rays are brace-initialised inside a std::initializer_list; ray_test.cpp keeps that case.
template <class T>
inline constexpr T infinity = std::numeric_limits<T>::infinity();
}  // namespace detail

template <class T>
struct Ray {
  static_assert(is_supported_scalar_v<T>, "raykit: T must be float or double");
  Vec3<T> origin, dir;
  T tmin = 0;
  T tmax = detail::infinity<T>;
};

// Every routine starts with this test, so an invalid ray is a miss everywhere.
// (tmin <= tmax is false for a NaN bound, so NaN bounds are rejected here too.) Forced inline:
// the fast triangle methods call it on their hit path (see detail::valid_hit).
template <class T>
[[gnu::always_inline]] [[nodiscard]] inline bool is_valid(const Ray<T>& ray) noexcept {
  return is_finite(ray.origin) && is_finite(ray.dir) && !is_zero(ray.dir) && ray.tmin <= ray.tmax;
}

// The closed-interval acceptance of a computed (rounded) t; the one place the rule lives.
template <class T>
[[nodiscard]] bool in_range(const Ray<T>& ray, T t) noexcept {
  return std::isfinite(t) && ray.tmin <= t && t <= ray.tmax;
}

template <class T>
[[nodiscard]] constexpr Vec3<T> point_at(const Ray<T>& ray, T t) noexcept {
  return ray.origin + t * ray.dir;
}

}  // namespace raykit
