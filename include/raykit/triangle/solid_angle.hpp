// raykit — solid_angle(p, tri): the signed solid angle a triangle subtends at a point, with a
// bound on its rounding error. Summed over a mesh and divided by 4 pi it is the generalized
// winding number (Jacobson, Kavan and Sorkine-Hornung, "Robust inside-outside segmentation
// using generalized winding numbers", SIGGRAPH 2013).
//
// With a = A - p, b = B - p, c = C - p, Van Oosterom and Strackee ("The solid angle of a plane
// triangle", IEEE Trans. Biomed. Eng. 30, 1983) give
//   tan(omega / 2) = det / D,   det = a . (b x c),
//                               D   = |a||b||c| + (a . b)|c| + (b . c)|a| + (c . a)|b|,
// so omega = 2 atan2(det, D), in (-2 pi, 2 pi): positive when p lies behind the triangle, on the
// side away from which (B - A) x (C - A) points (a closed mesh wound outward then gives 4 pi
// inside). The point (D, det) lies at distance rho = sqrt(2 (|a||b| + a.b)(|b||c| + b.c)
// (|c||a| + c.a)) from the origin: rho vanishes exactly when p lies on an edge, where the angle
// is undefined, and the error bound grows as 1 / rho there.
//
// The sign of det is decided exactly (by the computed det when it exceeds its error bound, else
// by orient3d, Shewchuk 1997), so a point in the triangle's plane gets omega = 0 exactly
// (outside the triangle the solid angle is 0; on the closed triangle we take the principal
// value 0, the mean of the two sides' limits +-2 pi) and a point near the plane is never put on
// the wrong side of the branch cut at omega = +-2 pi.
// Proof of the error bound: docs/proofs/winding-number.md#solid-angle.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "raykit/exact/predicates.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

struct TriangleSolidAngle {
  double value;        // omega, in steradians, in [-2 pi, 2 pi]
  double error_bound;  // |value - exact omega| <= error_bound (4 pi when nothing is known)
};

namespace detail {

// The relative error of the computed a, b, c, det and D, as a multiple of u = 2^-53 applied to
// |a||b||c| (docs/proofs/winding-number.md#solid-angle: 98 u is proved; 128 u leaves slack).
inline constexpr double solid_angle_error_units = 128.0;
// Underflow: each of the few dozen operations can lose at most 2^-1074 absolutely.
inline constexpr double solid_angle_underflow = 0x1p-1000;

// The solid angle of the triangle (o + a, o + b, o + c) at o; sign_of_det() is the exact sign of
// det, asked only when the computed det cannot certify it.
template <class ExactSign>
[[nodiscard]] TriangleSolidAngle solid_angle_of_differences(Vec3<double> a, Vec3<double> b, Vec3<double> c,
                                                            const ExactSign& sign_of_det) noexcept {
  constexpr double pi = 3.141592653589793238462643383279502884;
  constexpr double u = 0x1p-53;
  // Scale invariance: bring the largest coordinate near 1 (a power of two, exact but for
  // underflow of much smaller ones) so that |a||b||c| and the squares of det and D neither
  // overflow nor underflow.
  const double largest = std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z), std::abs(b.x), std::abs(b.y),
                                   std::abs(b.z), std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  if (largest == 0) return {0.0, 0.0};  // every vertex at p: nothing is subtended
  if (largest > 0x1p100 || largest < 0x1p-100) {
    const int exponent = -std::ilogb(largest);  // up to 1074: 2^exponent itself may overflow
    const auto scale = [exponent](const Vec3<double>& v) {
      return Vec3<double>{std::ldexp(v.x, exponent), std::ldexp(v.y, exponent), std::ldexp(v.z, exponent)};
    };
    a = scale(a);
    b = scale(b);
    c = scale(c);
  }
  const double length_a = length(a), length_b = length(b), length_c = length(c);
  const double product = length_a * length_b * length_c;
  const double det = dot(a, cross(b, c));
  // |computed det - det| <= 42 u |a||b||c| (docs/proofs/winding-number.md#solid-angle): beyond
  // 64 u of the computed product the computed sign is the exact one.
  const double perturbation = solid_angle_error_units * u * product + solid_angle_underflow;
  const int det_sign = std::abs(det) > perturbation / 2 ? (det > 0 ? 1 : -1) : sign_of_det();
  if (det_sign == 0) return {0.0, 0.0};
  const double denominator = product + dot(a, b) * length_c + dot(b, c) * length_a + dot(c, a) * length_b;
  // On the exact side of the cut: the exact det has det_sign, so (D, det_sign |det|) is at
  // least as close to the exact point (D, det) as the computed one.
  const double numerator = det_sign > 0 ? std::abs(det) : -std::abs(det);
  const double value = 2.0 * std::atan2(numerator, denominator);
  // A disc of radius E around a point at distance rho > E subtends at most asin(E / rho) <=
  // (pi / 2) E / rho; omega is twice the angle; atan2 adds at most 2 ulp of pi. The squares
  // cannot overflow (the coordinates are below 2^100); an underflowed rho only widens the bound.
  const double rho = std::sqrt(numerator * numerator + denominator * denominator) * (1.0 - 0x1p-50);
  if (!(rho > perturbation)) return {value, 4.0 * pi};
  return {value, (pi * perturbation / rho + 0x1p-49) * (1.0 + 0x1p-40)};
}

}  // namespace detail

// The contract (docs/proofs/winding-number.md#solid-angle), for every finite p and triangle,
// float and double alike (computed in double): |value - omega| <= error_bound, where omega is
// the exact signed solid angle (0 for p in the triangle's plane, decided exactly). The bound is
// about 1e-13 / (rho / |a||b||c|) + 2^-49: tight away from the edges, large (at most 4 pi) for
// p within a relative 1e-13 or so of an edge. std::nullopt when p or a vertex is not finite.
// A degenerate triangle subtends 0.
template <class T>
[[nodiscard]] std::optional<TriangleSolidAngle> solid_angle(const Vec3<T>& p, const Triangle<T>& tri) noexcept {
  const Vec3<double> q = convert<double>(p), a = convert<double>(tri.a), b = convert<double>(tri.b),
                     c = convert<double>(tri.c);
  if (!is_finite(q) || !is_finite(a) || !is_finite(b) || !is_finite(c)) return std::nullopt;
  // orient3d is the sign of ((b - a) x (c - a)) . (q - a), = -det: q behind the triangle gives a
  // negative orientation and a positive solid angle.
  const auto det_sign = [&] { return -exact_arithmetic::orient3d(a, b, c, q); };
  if (is_finite(a - q) && is_finite(b - q) && is_finite(c - q)) {
    return detail::solid_angle_of_differences(a - q, b - q, c - q, det_sign);
  }
  // Differences beyond double's range: a quarter of everything (exact, the angle is the same).
  return detail::solid_angle_of_differences(a * 0.25 - q * 0.25, b * 0.25 - q * 0.25, c * 0.25 - q * 0.25, det_sign);
}

}  // namespace raykit
