// raykit — the ray/plane intersection decided exactly.
//
//   intersect(ray, plane, raykit::exact)
#pragma once

#include <optional>

#include "raykit/exact/parameter.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/methods.hpp"
#include "raykit/plane/types.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// n, D and the ray are the exact inputs (float widened exactly to double); each decision is an
// exact sign (exact/predicates.hpp).
//   n·d != 0: a hit iff t* = -(n·o + D) / (n·d) lies in [tmin, tmax], decided by the sign of
//     L(t) = n·o + D + t (n·d) at the bounds (exact_arithmetic::linear_root_in_range). t: the
//     bound when t* is exactly a bound, else t* within 1 ulp of its correctly rounded value,
//     clamped into [tmin, tmax]; +-max when t* exceeds T's range (DESIGN.md section 3).
//   n·d == 0 and n·o + D == 0: the ray lies in the plane, and every point of it is a hit (CGAL's
//     do_intersect agrees); the hit is at tmin, or for tmin = -inf at t = 0 when tmax >= 0 and
//     at tmax otherwise (first_finite_parameter); a range holding no finite t misses.
//   n·d == 0 otherwise: parallel and off the plane, a miss.
// An invalid plane (zero normal, non-finite coefficient) or ray never hits. Exact for every
// finite input; a tiny bound (|t| < 2^-200) next to an equally tiny t* may need the slow
// unbounded-exponent stage of the predicates.
template <class T>
[[nodiscard]] std::optional<PlaneHit<T>> intersect(const Ray<T>& ray, const Plane<T>& plane,
                                                   exact_t) noexcept {
  namespace ea = exact_arithmetic;
  if (!is_valid(ray) || !is_valid(plane)) return std::nullopt;
  const Vec3<double> n = convert<double>(plane.normal);
  const double offset = plane.d;
  const Vec3<double> o = convert<double>(ray.origin);
  const Vec3<double> d = convert<double>(ray.dir);
  const int slope_sign = ea::plane_dot_sign(n, d);
  if (slope_sign == 0) {
    if (ea::plane_value_sign(n, offset, o) != 0) return std::nullopt;
    const std::optional<T> t = ea::first_finite_parameter(ray);
    if (!t) return std::nullopt;
    return PlaneHit<T>{*t};
  }
  const auto sign_at = [&](double t) {
    return t == 0 ? ea::plane_value_sign(n, offset, o) : ea::plane_value_at(n, offset, o, d, t);
  };
  const auto root = [&] {
    constexpr double tolerance = ea::value_tolerance<T>;
    return ea::RationalParameter{ea::negated(ea::scaled_value_of(tolerance, ea::polynomials::PlaneValue{}, n, offset, o)),
                                 ea::scaled_value_of(tolerance, ea::polynomials::PlaneDot{}, n, d)};
  };
  const std::optional<T> t = ea::linear_root_in_range(ray, slope_sign, sign_at, root);
  if (!t) return std::nullopt;
  return PlaneHit<T>{*t};
}

}  // namespace raykit
