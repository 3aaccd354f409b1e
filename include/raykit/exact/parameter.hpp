// raykit — an exact rational hit parameter t* = N / D, decided against [tmin, tmax] and rounded
// into it: the last step of the triangle, plane and polygon exact methods.
//
//   value_tolerance<T>                the relative accuracy asked of N and D (scaled_value_of)
//   rounded_quotient<T>(N, D)         t* rounded to T, within 1 ulp of the correctly rounded t*
//   locate_parameter(tmin, tmax, cmp) where t* lies relative to the closed [tmin, tmax], exactly
//   returned_parameter(t, tmin, tmax) a rounded t clamped into the range; beyond T's range +-max
//   linear_root_in_range(ray, ...)    all of it for the root of a linear function of t
//
// The overflow rule (DESIGN.md section 3): an exact hit whose t* exceeds T's finite range is
// reported with t = +-numeric_limits<T>::max(), never as a miss; the decision stays exact.
// Proofs: docs/proofs/exact-parameter.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "raykit/exact/double_double.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit::exact_arithmetic {

// The relative error asked of scaled_value_of for the numerator and denominator of a returned
// quotient: 2^-30 for a float result, 2^-60 for a double one, far below half an ulp of T.
template <class T>
inline constexpr double value_tolerance = std::is_same_v<T, float> ? 0x1p-30 : 0x1p-60;

// -x, exactly.
[[nodiscard]] constexpr ScaledDoubleDouble negated(const ScaledDoubleDouble& x) noexcept {
  return {{-x.significand.hi, -x.significand.lo}, x.exponent};
}

// numerator / denominator rounded to T, for operands within relative value_tolerance<T> of exact
// values N and D: within 1 ulp of the correctly rounded N / D, at any magnitude. Double:
// divide_rounded<double>. Float, with both exponents 0 and both his normal (always so for float
// inputs): one double division instead of divide_rounded<float>'s double-double one; otherwise
// divide_rounded<float>. Overflow gives +-inf (returned_parameter turns it into +-max),
// underflow a subnormal or 0. Proof: docs/proofs/exact-parameter.md#rounded-quotient
template <class T>
[[nodiscard]] T rounded_quotient(const ScaledDoubleDouble& numerator,
                                 const ScaledDoubleDouble& denominator) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    const DoubleDouble& n = numerator.significand;
    const DoubleDouble& d = denominator.significand;
    if (numerator.exponent == 0 && denominator.exponent == 0 &&
        (n.hi == 0 || std::abs(n.hi) >= 0x1p-1022) && std::abs(d.hi) >= 0x1p-1022) {
      return static_cast<float>((n.hi + n.lo) / (d.hi + d.lo));
    }
  }
  return divide_rounded<T>(numerator, denominator);
}

// Where the exact t* lies relative to the closed range [tmin, tmax].
enum class ParameterPosition { outside, at_tmin, inside, at_tmax };

// The one range decision, from compare(t) = sign(t - t*) (exact) at the finite bounds; an
// infinite bound is compared as the limit it is (tmin = +inf lies after every t*, tmax = -inf
// before), so it needs no predicate. tmin is asked first, tmax only when tmin does not decide.
// compare may be a perturbed sign that is never 0 (exact_half_open); then the result is outside
// or inside. Proof: docs/proofs/exact-parameter.md#range-decision
template <class Compare>
[[nodiscard]] ParameterPosition locate_parameter(double tmin, double tmax,
                                                 const Compare& compare) {
  const auto at = [&](double t) { return std::isinf(t) ? (t > 0 ? 1 : -1) : compare(t); };
  const int from_tmin = at(tmin);
  if (from_tmin > 0) return ParameterPosition::outside;
  if (from_tmin == 0) return ParameterPosition::at_tmin;
  const int from_tmax = at(tmax);
  if (from_tmax < 0) return ParameterPosition::outside;
  if (from_tmax == 0) return ParameterPosition::at_tmax;
  return ParameterPosition::inside;
}

// The t returned for an exact hit whose t* lies in [tmin, tmax] and rounds to t: clamped into
// the range (the decision was exact, so this removes only rounding), +-max when t* exceeds T's
// range (the overflow rule above), never -0. Proof: docs/proofs/exact-parameter.md#overflow
template <class T>
[[nodiscard]] T returned_parameter(T t, T tmin, T tmax) noexcept {
  t = std::min(std::max(t, tmin), tmax);
  if (std::isinf(t)) t = std::copysign(std::numeric_limits<T>::max(), t);
  return positive_zero(t);
}

// The smallest parameter of [tmin, tmax] at which every point qualifies (a ray lying in a plane):
// tmin, or for tmin = -inf, which has no smallest point, the origin (t = 0) when the range holds
// it and tmax otherwise. None when the range holds no finite number ([inf, inf], [-inf, -inf]).
template <class T>
[[nodiscard]] std::optional<T> first_finite_parameter(const Ray<T>& ray) noexcept {
  if (std::isfinite(ray.tmin)) return positive_zero(ray.tmin);
  if (ray.tmin > 0 || !(ray.tmax > -raykit::detail::infinity<T>)) return std::nullopt;
  return positive_zero(std::min(T(0), ray.tmax));
}

// t* = numerator / denominator, each a scaled double-double within value_tolerance<T> of the
// exact polynomial (scaled_value_of: any magnitude, so a subnormal direction component costs no
// accuracy).
struct RationalParameter {
  ScaledDoubleDouble numerator, denominator;
};

// The root t* of a linear function L(t) = slope (t - t*) of the inputs (a plane's
// n·o + D + t n·d, a polygon's N·(v0 - o) - t N·d), whose exact sign at a finite t is given:
//   sign_at(t): the exact sign of L(t) for a finite double t;
//   root(): t* as a RationalParameter, computed once and only when needed.
// compare(t) = sign(t - t*) = sign(L(t)) sign(slope). A finite t more than twice as large as an
// approximation of t* lies beyond t* on its own side and is decided without evaluating
// t·slope, which near the top of the double range would overflow into the slow exact stage.
// Proof: docs/proofs/exact-parameter.md#linear-root
template <class SignAt, class Root>
class LinearRoot {
 public:
  LinearRoot(int slope_sign, const SignAt& sign_at, const Root& root) noexcept
      : slope_sign_(slope_sign), sign_at_(sign_at), root_(root) {}

  // sign(t - t*), exactly, for a finite t.
  [[nodiscard]] int compare(double t) noexcept {
    if (t != 0 && std::abs(t) > 2 * std::abs(approximate_root())) return t > 0 ? 1 : -1;
    return sign_at_(t) * slope_sign_;
  }

  // t* rounded to T by rounded_quotient.
  template <class T>
  [[nodiscard]] T rounded() noexcept {
    const RationalParameter& parts = root();
    return rounded_quotient<T>(parts.numerator, parts.denominator);
  }

 private:
  const RationalParameter& root() noexcept {
    if (!parts_) parts_ = root_();
    return *parts_;
  }
  double approximate_root() noexcept {
    const RationalParameter& parts = root();
    return std::ldexp(parts.numerator.significand.hi / parts.denominator.significand.hi,
                      parts.numerator.exponent - parts.denominator.exponent);
  }

  int slope_sign_;
  const SignAt& sign_at_;
  const Root& root_;
  std::optional<RationalParameter> parts_;
};

// The hit parameter of a linear root within the closed [tmin, tmax], decided exactly
// (locate_parameter): none when t* lies outside; the bound itself when t* is exactly that bound;
// otherwise t* rounded (rounded_quotient, within 1 ulp of the correctly rounded t*) and
// returned_parameter (clamped; +-max beyond T's range).
template <class T, class SignAt, class Root>
[[nodiscard]] std::optional<T> linear_root_in_range(const Ray<T>& ray, int slope_sign,
                                                    const SignAt& sign_at,
                                                    const Root& root) noexcept {
  LinearRoot<SignAt, Root> linear(slope_sign, sign_at, root);
  switch (locate_parameter(ray.tmin, ray.tmax, [&](double t) { return linear.compare(t); })) {
    case ParameterPosition::outside:
      return std::nullopt;
    case ParameterPosition::at_tmin:
      return positive_zero(ray.tmin);
    case ParameterPosition::at_tmax:
      return positive_zero(ray.tmax);
    case ParameterPosition::inside:
      break;
  }
  return returned_parameter(linear.template rounded<T>(), ray.tmin, ray.tmax);
}

}  // namespace raykit::exact_arithmetic
