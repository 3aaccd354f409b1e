// raykit — double-double arithmetic of the exact layer: the quotient of two double-doubles
// rounded to float or double, the sum of like-signed values, sqrt, and the square root of a
// quotient rounded once (square_root_of_quotient_rounded: the closest-point distances).
//
// The exact methods compute a numerator and a denominator (t, barycentrics) as double-doubles
// (sign.hpp: value_of) and divide once here:
//   template <class T> T divide_rounded(DoubleDouble numerator, DoubleDouble denominator)
// returns, for T = float or double, RN_T(Q~) where Q~ is a double-double within relative error
// 2^-100 of the exact quotient Q = (n.hi + n.lo) / (d.hi + d.lo) (proof below). Hence the
// result is within 1 ulp of the correctly rounded quotient RN_T(Q): RN_T is monotone and
// |Q~ - Q| is far below the spacing of T, so RN_T(Q~) and RN_T(Q) are equal or neighbours (they
// differ only when a rounding boundary of T lies between Q and Q~). Overflow gives +-inf and
// underflow the nearest subnormal or zero, as IEEE division does. A zero denominator, a zero
// numerator or a non-finite part is handed to the plain division n.hi / d.hi (so 0/0 is NaN,
// x/0 is +-inf, 0/x is +-0).
#pragma once

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <limits>
#include <type_traits>

#include "raykit/exact/error_free.hpp"

namespace raykit::exact_arithmetic {

namespace detail {

// hi + lo (|lo| <= ulp(hi) / 2, hi == fl(hi + lo)) rounded to the nearest float, ties to even,
// directly, never through an intermediate double rounding. f = float(hi) is RN_float(hi).
// hi + lo rounds differently from hi only when hi is exactly the midpoint m of f and its
// neighbour g on hi's side: otherwise |hi - m| is at least the spacing of doubles near hi,
// which is >= ulp(hi) / 2 >= |lo|, with equality only when hi is a power of two and m is the
// double just below it, which has 53 significant bits and so is no float midpoint (those have
// at most 25). At the midpoint, lo decides: towards g rounds to g, away stays at f, lo == 0 is
// the tie that float(hi) already broke to even.
inline float round_to_float(double hi, double lo) noexcept {
  const float f = static_cast<float>(hi);
  // Past FLT_MAX the rounding is to infinity; the virtual float 2^128 stands for it so that
  // the midpoint test below also decides the boundary between FLT_MAX and infinity.
  const double f_value = std::isinf(f) ? std::copysign(0x1p128, static_cast<double>(f)) : f;
  if (hi == f_value || !std::isfinite(hi)) return f;
  const float towards = hi > f_value ? std::numeric_limits<float>::infinity()
                                     : -std::numeric_limits<float>::infinity();
  const float g = std::isinf(f) ? std::copysign(std::numeric_limits<float>::max(), f)
                                : std::nextafter(f, towards);
  const double midpoint = (f_value + static_cast<double>(g)) / 2;  // exact: two floats
  if (hi != midpoint || lo == 0) return f;
  const bool lo_towards_g = (lo > 0) == (static_cast<double>(g) > f_value);
  return lo_towards_g ? g : f;
}

}  // namespace detail

namespace detail {

// The quotient of normalised double-doubles (|lo| <= ulp(hi) / 2) whose high parts both lie in
// [2^-400, 2^400] (so that no step underflows or overflows), as a double-double
// q1 + q2 with |q1 + q2 - Q| < 2^-101 |Q|, Q = (n.hi + n.lo) / (d.hi + d.lo).
// Proof: docs/proofs/exact-arithmetic.md#double-double-division
[[nodiscard]] inline DoubleDouble divide_in_range(const DoubleDouble& n, const DoubleDouble& d) noexcept {
  const double q1 = n.hi / d.hi;
  const DoubleDouble p = two_product(q1, d.hi);
  const double remainder = ((n.hi - p.hi) - p.lo + n.lo) - q1 * d.lo;
  return two_sum(q1, remainder / d.hi);
}

[[nodiscard]] inline bool in_division_range(double x) noexcept {
  const double magnitude = std::abs(x);
  return magnitude >= 0x1p-400 && magnitude <= 0x1p400;
}

}  // namespace detail

namespace detail {

// RN(X 2^exponent), X = x.hi + x.lo normalised (hi = fl(hi + lo), |lo| <= ulp(hi) / 2), finite,
// rounded to double once: overflow to +-inf, underflow to the correctly rounded subnormal.
// A subnormal result is hi rounded to the subnormal grid, moved to its neighbour when the exact
// remainder exceeds half a grid step (ties to even).
// Proof: docs/proofs/exact-arithmetic.md#scaled-rounding
[[nodiscard]] inline double scaled_to_double(const DoubleDouble& x, int exponent) noexcept {
  if (x.hi == 0 || !std::isfinite(x.hi)) return x.hi;
  if (std::ilogb(x.hi) + exponent >= -1022) return std::ldexp(x.hi, exponent);
  const double y = std::ldexp(x.hi, exponent);
  const double half_grid = std::ldexp(0.5, -1074 - exponent);  // G / 2 (inf: y is 0, r < G/2)
  const DoubleDouble r = two_sum(x.hi - std::ldexp(y, -exponent), x.lo);
  const auto beyond_half = [&](double sign) {  // sign * r compared with G / 2: -1, 0, +1
    const double hi = sign * r.hi, lo = sign * r.lo;
    if (hi != half_grid) return hi > half_grid ? 1 : -1;
    return lo > 0 ? 1 : (lo < 0 ? -1 : 0);
  };
  const bool y_odd = std::fmod(std::ldexp(y, 1074), 2.0) != 0;  // y / g, an integer < 2^53
  for (const double sign : {1.0, -1.0}) {
    const int side = beyond_half(sign);
    if (side > 0 || (side == 0 && y_odd)) return std::nextafter(y, sign * INFINITY);
  }
  return y;
}

// q 2^exponent rounded to T once (q as from divide_in_range: normalised).
template <class T>
[[nodiscard]] T round_scaled(const DoubleDouble& q, int exponent) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    if (exponent == 0) {
      const double sum = q.hi + q.lo;
      if (std::abs(sum) >= 0x1p-1022) return sum;  // normal: one rounding of an exact sum
    }
    return scaled_to_double(q, exponent);
  } else {
    if (exponent == 0) return round_to_float(q.hi, q.lo);
    // Scaling hi and lo back in double is exact while the result is in double's normal range,
    // which contains float's: beyond 2^200 the float is +-inf, below 2^-300 it is +-0 (the
    // scalings then overflow or underflow harmlessly: round_to_float returns float(hi)).
    return round_to_float(std::ldexp(q.hi, exponent), std::ldexp(q.lo, exponent));
  }
}

// x with its hi scaled into [1/2, 1) (frexp, exact) and the exponent adjusted; lo scaled by the
// same power of two, exact unless it underflows (an absolute error below 2^-1075 against
// |hi| >= 1/2). x must be normalised, finite and nonzero.
[[nodiscard]] inline ScaledDoubleDouble normalized(const ScaledDoubleDouble& x) noexcept {
  int shift = 0;
  const double hi = std::frexp(x.significand.hi, &shift);
  return {{hi, std::ldexp(x.significand.lo, -shift)}, x.exponent + shift};
}

}  // namespace detail

namespace detail {

// x with hi + lo renormalised by two_sum (hi = fl(hi + lo)), the exponent kept: exact.
[[nodiscard]] inline ScaledDoubleDouble renormalized(const ScaledDoubleDouble& x) noexcept {
  return {two_sum(x.significand.hi, x.significand.lo), x.exponent};
}

// Whether divide_rounded's double-double path applies: both parts finite, both his nonzero.
[[nodiscard]] inline bool divisible(const ScaledDoubleDouble& n, const ScaledDoubleDouble& d) noexcept {
  return n.significand.hi != 0 && d.significand.hi != 0 && std::isfinite(n.significand.hi) &&
         std::isfinite(d.significand.hi) && std::isfinite(n.significand.lo) &&
         std::isfinite(d.significand.lo);
}

// n / d within relative 2^-100 for normalised, divisible parts, as a normalised scaled
// double-double: divide_in_range directly when both his are in its range, else after
// normalising both into [1/2, 1) (see divide_rounded).
[[nodiscard]] inline ScaledDoubleDouble scaled_quotient(const ScaledDoubleDouble& n,
                                                        const ScaledDoubleDouble& d) noexcept {
  if (in_division_range(n.significand.hi) && in_division_range(d.significand.hi)) {
    return {divide_in_range(n.significand, d.significand), n.exponent - d.exponent};
  }
  const ScaledDoubleDouble n_unit = normalized(n);
  const ScaledDoubleDouble d_unit = normalized(d);
  return {divide_in_range(n_unit.significand, d_unit.significand), n_unit.exponent - d_unit.exponent};
}

}  // namespace detail

// numerator / denominator rounded to T (float or double), within 1 ulp of the correctly rounded
// quotient, for values of any magnitude: the significands are divided by divide_in_range (when
// in its range, else first normalised into [1/2, 1) by exact powers of two, the scaling of a lo
// part costing at most 2^-1075 absolute against values >= 1/2, well inside the 2^-101 margin:
// < 2^-100 overall), the exponents combined, and the quotient Q~ (within relative 2^-100 of the
// exact Q) rounded once to T by detail::round_scaled (exactly RN_T(Q~): scaled_to_double for
// double, round_to_float for float). RN_T is monotone and |Q~ - Q| is far below T's spacing,
// so RN_T(Q~) is RN_T(Q) or a neighbour, subnormal and overflowing results included. A zero
// or non-finite part is handed to the plain division n.hi / d.hi (0/0 NaN, x/0 +-inf, 0/x +-0).
template <class T>
[[nodiscard]] T divide_rounded(const ScaledDoubleDouble& numerator,
                               const ScaledDoubleDouble& denominator) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "divide_rounded: T must be float or double");
  const ScaledDoubleDouble n{two_sum(numerator.significand.hi, numerator.significand.lo),
                             numerator.exponent};
  const ScaledDoubleDouble d{two_sum(denominator.significand.hi, denominator.significand.lo),
                             denominator.exponent};
  if (detail::in_division_range(n.significand.hi) && detail::in_division_range(d.significand.hi)) {
    return detail::round_scaled<T>(detail::divide_in_range(n.significand, d.significand),
                                   n.exponent - d.exponent);
  }
  if (n.significand.hi == 0 || d.significand.hi == 0 || !std::isfinite(n.significand.hi) ||
      !std::isfinite(d.significand.hi) || !std::isfinite(n.significand.lo) ||
      !std::isfinite(d.significand.lo)) {
    return static_cast<T>(n.significand.hi / d.significand.hi);
  }
  const ScaledDoubleDouble n_unit = detail::normalized(n);
  const ScaledDoubleDouble d_unit = detail::normalized(d);
  return detail::round_scaled<T>(detail::divide_in_range(n_unit.significand, d_unit.significand),
                                 n_unit.exponent - d_unit.exponent);
}

// sqrt(numerator / denominator) rounded to T (float or double), for a numerator >= 0 and a
// denominator > 0 of any magnitude: the quotient Q~ as in divide_rounded (relative error
// < 2^-100), its square root by sqrt below (relative error about 2^-100 plus half Q~'s), rounded
// once to T by detail::round_scaled. With the operands within relative e_N, e_D of exact
// values N, D, the value rounded is within relative (e_N + e_D) / 2 + 2^-98 of sqrt(N / D)
// (docs/proofs/closest-point.md#rounding): RN_T of it is RN_T(sqrt(N / D)) or a neighbour,
// and is RN_T(sqrt(N / D)) itself unless that lies within the error of a midpoint of T.
// Overflow gives +inf, underflow a subnormal or +0. A zero numerator gives +0; a zero or
// non-finite part otherwise the plain sqrt(n.hi / d.hi).
template <class T>
[[nodiscard]] T square_root_of_quotient_rounded(const ScaledDoubleDouble& numerator,
                                                const ScaledDoubleDouble& denominator) noexcept;

// The same for plain double-doubles (exponent 0).
template <class T>
[[nodiscard]] T divide_rounded(DoubleDouble numerator, DoubleDouble denominator) noexcept {
  return divide_rounded<T>(ScaledDoubleDouble{numerator, 0}, ScaledDoubleDouble{denominator, 0});
}

// The nearest double-double (hi rounded once; beyond double's range +-inf or a subnormal hi,
// whose relative precision is then lost): the form value_of returns.
[[nodiscard]] inline DoubleDouble to_double_double(const ScaledDoubleDouble& x) noexcept {
  if (x.exponent == 0) return x.significand;
  const double hi = std::ldexp(x.significand.hi, x.exponent);
  if (!std::isfinite(hi)) return {hi, 0.0};
  return two_sum(hi, std::ldexp(x.significand.lo, x.exponent));
}

// sqrt of a non-negative double-double, relative error about 2^-100 plus half the operand's:
// s = sqrt(hi) is within half an ulp, hi - s^2 is exactly representable and fma computes it
// exactly, and one Newton step s + (x - s^2) / 2s doubles the number of correct bits. A
// non-positive x gives 0.
[[nodiscard]] inline DoubleDouble sqrt(DoubleDouble x) noexcept {
  if (!(x.hi > 0)) return {0, 0};
  const double s = std::sqrt(x.hi);
  const double correction = (std::fma(-s, s, x.hi) + x.lo) / (2 * s);
  const double hi = s + correction;
  return {hi, correction - (hi - s)};
}

// The same for a scaled double-double of any magnitude: normalised first (hi in [1/2, 1),
// detail::normalized), an odd exponent made even by doubling the significand (exact), then the
// exponent halved exactly; the double-double sqrt is accurate for such a significand (s^2's
// error is representable). A non-positive or non-finite significand: the plain sqrt above.
[[nodiscard]] inline ScaledDoubleDouble sqrt(const ScaledDoubleDouble& x) noexcept {
  if (!(x.significand.hi > 0) || !std::isfinite(x.significand.hi)) return {sqrt(x.significand), 0};
  const ScaledDoubleDouble unit = detail::normalized(x);
  const bool odd = unit.exponent % 2 != 0;
  const DoubleDouble significand =
      odd ? DoubleDouble{2 * unit.significand.hi, 2 * unit.significand.lo} : unit.significand;
  return {sqrt(significand), (odd ? unit.exponent - 1 : unit.exponent) / 2};
}

template <class T>
[[nodiscard]] T square_root_of_quotient_rounded(const ScaledDoubleDouble& numerator,
                                                const ScaledDoubleDouble& denominator) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "square_root_of_quotient_rounded: T must be float or double");
  const ScaledDoubleDouble n = detail::renormalized(numerator), d = detail::renormalized(denominator);
  if (n.significand.hi == 0) return T(0);
  if (!detail::divisible(n, d)) return static_cast<T>(std::sqrt(n.significand.hi / d.significand.hi));
  const bool plain = n.exponent == 0 && d.exponent == 0 && detail::in_division_range(n.significand.hi) &&
                     detail::in_division_range(d.significand.hi);
  if constexpr (std::is_same_v<T, float>) {
    // Float: the quotient and root in double (relative error below 2^-52 more) are accurate
    // enough for one rounding to float, while the quotient is a normal double.
    if (plain) {
      const double quotient = (n.significand.hi + n.significand.lo) / (d.significand.hi + d.significand.lo);
      if (std::isnormal(quotient)) return static_cast<float>(std::sqrt(quotient));
    }
  } else {
    // Double, the common case: no scaling needed while the quotient stays far from the limits.
    if (plain) {
      const DoubleDouble quotient = detail::divide_in_range(n.significand, d.significand);
      if (detail::in_division_range(quotient.hi)) {
        const DoubleDouble root = sqrt(quotient);
        return detail::round_scaled<T>(root, 0);
      }
    }
  }
  const ScaledDoubleDouble root = sqrt(detail::scaled_quotient(n, d));
  return detail::round_scaled<T>(root.significand, root.exponent);
}

// x + y + z for scaled double-doubles of one sign (or exactly zero), each within relative error
// e of its exact value: within e + 2^-99 of the exact sum, relatively. Like signs mean no
// cancellation, so the inputs' relative errors carry over. Common case (equal exponents, his in
// [2^-900, 2^900] or zero): the three his are summed exactly (two_sum); the five remaining terms
// (the two rounding errors and the three los, each at most 2^-52 of the total) are added in
// double, an error below 12 * 2^-106 of the total. Otherwise the nonzero terms are normalised
// (detail::normalized) and aligned to the largest exponent first; the scalings lose at most
// 2^-1074 absolute per part against a total >= 1/2 (2^-1071 relative in all), and the aligned
// sum is then the common case (his below 2, no underflow that matters).
[[nodiscard]] inline ScaledDoubleDouble like_signed_sum(const ScaledDoubleDouble& x,
                                                        const ScaledDoubleDouble& y,
                                                        const ScaledDoubleDouble& z) noexcept {
  const auto sum_in_range = [](const DoubleDouble& a, const DoubleDouble& b, const DoubleDouble& c) {
    const DoubleDouble ab = two_sum(a.hi, b.hi);
    const DoubleDouble abc = two_sum(ab.hi, c.hi);
    const double rest = ((ab.lo + abc.lo) + (a.lo + b.lo)) + c.lo;
    return fast_two_sum(abc.hi, rest);  // |abc.hi| >= |rest|: like signs
  };
  const auto plain = [&](const ScaledDoubleDouble& v) {
    const double magnitude = std::abs(v.significand.hi);
    return v.exponent == x.exponent && (magnitude == 0 || (magnitude >= 0x1p-900 && magnitude <= 0x1p900));
  };
  if (plain(x) && plain(y) && plain(z)) {
    return {sum_in_range(x.significand, y.significand, z.significand), x.exponent};
  }
  std::array<ScaledDoubleDouble, 3> terms{x, y, z};
  int largest = INT_MIN;
  for (ScaledDoubleDouble& term : terms) {
    if (term.significand.hi == 0) continue;
    term = detail::normalized(term);
    largest = std::max(largest, term.exponent);
  }
  if (largest == INT_MIN) return {{0.0, 0.0}, 0};
  for (ScaledDoubleDouble& term : terms) {
    if (term.significand.hi == 0) continue;
    const int shift = term.exponent - largest;  // <= 0
    term.significand = {std::ldexp(term.significand.hi, shift), std::ldexp(term.significand.lo, shift)};
  }
  return {sum_in_range(terms[0].significand, terms[1].significand, terms[2].significand), largest};
}

}  // namespace raykit::exact_arithmetic
