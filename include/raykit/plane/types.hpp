// raykit — the plane dot(normal, x) + d == 0, its hit, and its constructors.
#pragma once

#include <cmath>

#include "raykit/vec.hpp"

namespace raykit {

// Points x with dot(normal, x) + d == 0. The normal need not be unit length (the seed: "some
// assume ||n|| = 1; we won't"); a zero normal describes no plane and is never hit.
template <class T>
struct Plane {
  Vec3<T> normal;
  T d;
};

template <class T>
struct PlaneHit {
  T t;
};

// The plane through `point` with normal `normal`: D = -q·n (the seed's rewrite x·n + D = 0).
template <class T>
[[nodiscard]] constexpr Plane<T> plane_from_point_normal(const Vec3<T>& point,
                                                         const Vec3<T>& normal) noexcept {
  return {normal, -dot(normal, point)};
}

// The plane through a, b, c with normal (b - a) x (c - a): counter-clockwise seen from the side
// the normal points to. Collinear points give the zero normal, which never hits.
template <class T>
[[nodiscard]] constexpr Plane<T> plane_from_points(const Vec3<T>& a, const Vec3<T>& b,
                                                   const Vec3<T>& c) noexcept {
  return plane_from_point_normal(a, cross(b - a, c - a));
}

// A plane is valid (describes a plane) when its coefficients are finite and its normal is not
// exactly zero. The exact method never hits an invalid plane; naive rejects the same planes
// through its arithmetic (n·d == 0 or NaN).
template <class T>
[[nodiscard]] bool is_valid(const Plane<T>& plane) noexcept {
  return is_finite(plane.normal) && std::isfinite(plane.d) && !is_zero(plane.normal);
}

}  // namespace raykit
