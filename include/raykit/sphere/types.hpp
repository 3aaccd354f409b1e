// raykit — the sphere |x - center| == radius, its hit, and the root-selection rule that every
// sphere method (sphere/naive.hpp, sphere/stable.hpp, sphere/exact.hpp) shares.
//
// Substituting the seed's ray x(t) = p + t d into |x - c|^2 = r^2 gives the quadratic
// A t^2 + B t + C = 0 with f = p - c, A = d·d, B = 2 f·d, C = f·f - r^2. The methods differ only
// in how they evaluate its discriminant and roots; all hand the roots to first_root_in_range.
#pragma once

#include <cmath>
#include <optional>

#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// The sphere surface |x - center| == radius. Only a finite centre and a finite radius > 0
// describe a sphere (is_valid); anything else (radius 0, negative or NaN, a NaN or infinite
// centre, an infinite radius) is never hit.
template <class T>
struct Sphere {
  Vec3<T> center;
  T radius;
};

// t: the ray parameter of the hit, in units of dir.
// entering: the ray goes from outside to inside the ball at t (the near root of a secant).
// It is false at the exit root and at a tangent touch (discriminant exactly 0): a tangent ray
// never goes inside, so it does not enter. A ray whose origin lies exactly on the surface and
// that points inward enters at t = 0.
template <class T>
struct SphereHit {
  T t;
  bool entering;
};

template <class T>
[[nodiscard]] bool is_valid(const Sphere<T>& sphere) noexcept {
  return is_finite(sphere.center) && std::isfinite(sphere.radius) && sphere.radius > 0;
}

// The seed's outward normal N = (x - c) / r. Unit length only when `point` is on the sphere;
// any point is accepted (a point off the surface gives a correspondingly longer or shorter N).
template <class T>
[[nodiscard]] constexpr Vec3<T> sphere_normal(const Sphere<T>& sphere,
                                              const Vec3<T>& point) noexcept {
  return (point - sphere.center) / sphere.radius;
}

namespace detail {

// The real roots of the ray's quadratic, near_root <= far_root. tangent: the discriminant was
// exactly 0, so both roots are the single touching point (near_root == far_root).
template <class T>
struct SphereRoots {
  T near_root, far_root;
  bool tangent;
};

// The one root-selection rule of every sphere method (DESIGN.md section 3): the smallest root
// that in_range accepts. The near root of a secant is where the ray enters the ball; the far
// root is where it leaves, which is the answer when the origin is inside (near root < tmin).
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> first_root_in_range(const Ray<T>& ray,
                                                              const SphereRoots<T>& roots) noexcept {
  if (in_range(ray, roots.near_root)) return SphereHit<T>{positive_zero(roots.near_root), !roots.tangent};
  if (!roots.tangent && in_range(ray, roots.far_root))
    return SphereHit<T>{positive_zero(roots.far_root), false};
  return std::nullopt;
}

}  // namespace detail

}  // namespace raykit
