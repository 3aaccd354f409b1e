// raykit — intersect(ray, sphere, raykit::stable), the default: Hearn & Baker's discriminant
// with Press et al.'s root selection (Haines, Günther & Akenine-Möller, "Precision Improvements
// for Ray/Sphere Intersection", Ray Tracing Gems ch. 7, 2019).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// With b = f·d (half the seed's B), the quarter discriminant b^2 - AC equals A (r^2 - l·l),
// where l = f - (b/A) d is the vector from the centre to the ray's closest point (Hearn & Baker,
// Computer Graphics with OpenGL, 3rd ed., 2004): l is computed to an absolute error of about
// eps |f|, so a far or small sphere loses eps D/r of the discriminant instead of naive's
// eps (D/r)^2. The roots: q = -(b + sign(b) sqrt(b^2 - AC)) adds two numbers of the same sign,
// so neither q / A nor C / q cancels (Press et al., Numerical Recipes, section 5.6).
// Overflow (|f|^2, r^2 or A r^2 beyond T's range) is a miss, never a wrong hit.
// Asserted (tests/sphere/stable_test.cpp): t within 8 ulp (origin outside, far spheres up to
// D/r = 1e3 in float and 1e6 in double) and 16 ulp (origin inside: rounding f = o - c costs a
// short exit t a few ulp); every offset more than 0.1% of r off the silhouette is classified
// right up to D/r = 1e3 (float) and 1e10 (double).
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                    stable_t) noexcept {
  if (!is_valid(ray) || !is_valid(sphere)) return std::nullopt;
  const Vec3<T> f = ray.origin - sphere.center;
  const T a = dot(ray.dir, ray.dir);
  const T b = dot(f, ray.dir);
  const T c = dot(f, f) - sphere.radius * sphere.radius;
  const Vec3<T> closest_offset = f - (b / a) * ray.dir;  // l: centre -> closest point on the line
  const T discriminant =
      a * (sphere.radius * sphere.radius - dot(closest_offset, closest_offset));
  if (!(discriminant >= 0)) return std::nullopt;  // also rejects NaN (overflowed inputs)
  if (discriminant == 0) {
    // Tangent: the double root -b / A is the closest point itself. This branch is also the only
    // way q can be 0 (q == 0 needs b == 0 and a zero discriminant), so C / q is never 0 / 0.
    const T touch = -b / a;
    return detail::first_root_in_range(ray, detail::SphereRoots<T>{touch, touch, true});
  }
  // Press et al.'s q; sign(b) of b == -0.0 is negative, which is as good as positive here.
  const T q = -(b + std::copysign(std::sqrt(discriminant), b));
  if (!std::isfinite(q)) return std::nullopt;  // overflow: C / q would be a spurious 0
  const T q_over_a = q / a;
  const T c_over_q = c / q;
  // q / A is the far root when b < 0 and the near one when b > 0; min/max also keeps the order
  // right if rounding swaps two nearly equal roots.
  return detail::first_root_in_range(
      ray, detail::SphereRoots<T>{std::min(q_over_a, c_over_q), std::max(q_over_a, c_over_q),
                                  false});
}

}  // namespace raykit
