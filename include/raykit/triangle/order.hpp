// raykit — the exact order of two triangle hits along a ray.
//
//   compare_hit_parameters(ray, first, second)                      sign(t1 - t2), exact
//   compare_exact_hits(ray, t_first, first, t_second, second)       the same, cheap when t differ
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "raykit/exact/predicates.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// The exact order of two hits on the ray: sign(t1 - t2) (-1, 0, +1) for the exact parameters
// t_i at which the ray's line crosses the planes of `first` and `second` -- for a hit that is not
// coplanar, its exact t. Use it when two hits round to the same (or nearly the same) t: the
// exact methods' t are accurate to an ulp, not exactly ordered. 0 when the ray is parallel to
// either plane (a coplanar hit, a degenerate triangle). Not noexcept: the rare exact stage of
// this degree-6 predicate allocates.
template <class T>
[[nodiscard]] int compare_hit_parameters(const Ray<T>& ray, const Triangle<T>& first, const Triangle<T>& second) {
  return exact_arithmetic::plane_parameters_compare(convert<double>(ray.origin), convert<double>(ray.dir),
                                                    convert<double>(first.a), convert<double>(first.b),
                                                    convert<double>(first.c), convert<double>(second.a),
                                                    convert<double>(second.b), convert<double>(second.c));
}

// The order of two hits returned by the exact methods (exact, exact_half_open) that are not
// coplanar: -1, 0 or +1 as their exact parameters compare. Their t are within 1 ulp of the
// correctly rounded exact values, so t more than 8 ulp apart are already in exact order; only
// closer ones ask compare_hit_parameters.
template <class T>
[[nodiscard]] int compare_exact_hits(const Ray<T>& ray, T t_first, const Triangle<T>& first, T t_second,
                                     const Triangle<T>& second) {
  constexpr double eight_ulps = std::numeric_limits<T>::epsilon() * 8;  // 8 eps |t| >= 8 ulp(t)
  constexpr double eight_subnormal_ulps = 8.0 * std::numeric_limits<T>::denorm_min();
  const double first_t = t_first, second_t = t_second;
  const double window = eight_ulps * std::max(std::abs(first_t), std::abs(second_t)) + eight_subnormal_ulps;
  if (std::abs(first_t - second_t) > window) return first_t < second_t ? -1 : 1;
  return compare_hit_parameters(ray, first, second);
}

}  // namespace raykit
