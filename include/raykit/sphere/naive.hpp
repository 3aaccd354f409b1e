// raykit — intersect(ray, sphere, raykit::naive): the seed's textbook quadratic, kept as the
// reference that fails.
#pragma once

#include <cmath>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// t = (-B ± sqrt(B^2 - 4AC)) / 2A (A, B, C as in sphere/types.hpp). B^2 - 4AC cancels
// catastrophically when the sphere is small or far relative to the origin (B^2 ≈ 4AC ≈ 4A|f|^2
// while their difference is about 4A r^2): it loses eps (D/r)^2 of its value, D = |f|, which
// misclassifies rays within about eps (D/r)^2 of the silhouette and costs a few times D/r ulp
// of t. Asserted (tests/sphere/naive_test.cpp): t within 64 ulp (origin 2-10 r outside) and
// 32 ulp (origin inside) on the well-conditioned families; far spheres and the silhouette sweep
// show the collapse.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                    naive_t) noexcept {
  if (!is_valid(ray) || !is_valid(sphere)) return std::nullopt;
  const Vec3<T> f = ray.origin - sphere.center;
  const T a = dot(ray.dir, ray.dir);
  const T b = 2 * dot(f, ray.dir);
  const T c = dot(f, f) - sphere.radius * sphere.radius;
  const T discriminant = b * b - 4 * a * c;
  if (!(discriminant >= 0)) return std::nullopt;  // also rejects NaN (overflowed inputs)
  const T sqrt_discriminant = std::sqrt(discriminant);
  const T near_root = (-b - sqrt_discriminant) / (2 * a);
  const T far_root = (-b + sqrt_discriminant) / (2 * a);
  return detail::first_root_in_range(ray, detail::SphereRoots<T>{near_root, far_root,
                                                                 discriminant == 0});
}

}  // namespace raykit
