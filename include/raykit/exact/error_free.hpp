// raykit — error-free transformations: a sum or product of two doubles, exactly, as two doubles.
//
// Each returns the rounded result hi = fl(a op b) and the exact rounding error lo = (a op b) - hi
// (Knuth, TAOCP vol. 2, 4.2.2; Dekker, Numer. Math. 18, 1971; Shewchuk 1997 section 2). Exact:
// two_sum, fast_two_sum and two_diff whenever the result does not overflow; two_product when
// a*b does not overflow and a, b are multiples of 2^i, 2^j with i + j >= -1074 (true for all
// doubles of magnitude >= 2^-485). Assumes (all of exact/): IEEE 754 binary64, round to nearest
// even, no extended-precision intermediates (FLT_EVAL_METHOD 0), no -ffast-math, and
// -ffp-contract=off (the explicit std::fma is the only fused operation).
// Proof: docs/proofs/exact-arithmetic.md#error-free-transforms
#pragma once

#include <cfloat>
#include <cmath>
#include <limits>

namespace raykit::exact_arithmetic {

static_assert(std::numeric_limits<double>::is_iec559 && std::numeric_limits<double>::digits == 53,
              "raykit exact arithmetic needs IEEE 754 binary64 doubles");
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "raykit exact arithmetic needs FLT_EVAL_METHOD == 0 (no x87 extended-precision temporaries)"
#endif

// A value represented as the unevaluated sum hi + lo of two doubles. The error-free transforms
// return one (then hi = fl(hi + lo) and |lo| <= ulp(hi) / 2); expansion.hpp converts to one
// (Expansion::to_double_double, relative error < 2^-104 (1 + 2^-50)); double_double.hpp divides
// two of them. It is an aggregate: DoubleDouble{value, 0} is a double taken exactly.
struct DoubleDouble {
  double hi, lo;
};

// A value (significand.hi + significand.lo) * 2^exponent: a double-double with an exponent of
// its own, for values outside double's normal range, whose double-double would lose relative
// precision (a subnormal hi) or overflow. scaled_value_of (sign.hpp) returns one, with exponent
// 0 whenever the plain double-double is accurate; double_double.hpp divides and adds them,
// rounding once at the end.
// (Not an aggregate, so that a braced pair {hi, lo} always means a DoubleDouble.)
struct ScaledDoubleDouble {
  constexpr ScaledDoubleDouble() noexcept : significand{0.0, 0.0}, exponent(0) {}
  constexpr ScaledDoubleDouble(const DoubleDouble& significand_, int exponent_) noexcept
      : significand(significand_), exponent(exponent_) {}
  DoubleDouble significand;
  int exponent;
};

// Knuth's two-sum: hi + lo == a + b exactly, for any a, b (no magnitude condition), six flops.
[[nodiscard]] inline DoubleDouble two_sum(double a, double b) noexcept {
  const double sum = a + b;
  const double b_part = sum - a;           // the part of the sum that came from b (rounded)
  const double a_part = sum - b_part;      // ... and from a
  const double b_error = b - b_part;
  const double a_error = a - a_part;
  return {sum, a_error + b_error};
}

// Dekker's fast two-sum: hi + lo == a + b exactly provided |a| >= |b| (or, more generally,
// exponent(a) >= exponent(b); a == 0 forces b == 0 then). Three flops; callers state why the
// precondition holds.
[[nodiscard]] inline DoubleDouble fast_two_sum(double a, double b) noexcept {
  const double sum = a + b;
  const double b_part = sum - a;  // exact under the precondition (Dekker 1971, Shewchuk thm 6)
  return {sum, b - b_part};
}

// hi + lo == a - b exactly: two_sum of a and -b (negation is exact).
[[nodiscard]] inline DoubleDouble two_diff(double a, double b) noexcept { return two_sum(a, -b); }

// hi + lo == a * b exactly (under the conditions stated at the top). Why fma makes it exact:
// fma(a, b, -hi) computes a*b - hi exactly and rounds once. Both a*b (an integer multiple of
// 2^(i+j) below 2^106 of those units) and hi = fl(a*b) are multiples of 2^(i+j), so the true
// error a*b - hi is a multiple of 2^(i+j) with |a*b - hi| <= ulp(hi)/2, hence of at most 53
// significant bits: a representable double, which the single rounding returns unchanged.
// (Dekker's splitting achieves the same with 17 flops; std::fma is one instruction on hardware
// with FMA, a correctly rounded library call elsewhere, never contracted or reassociated.)
[[nodiscard]] inline DoubleDouble two_product(double a, double b) noexcept {
  const double product = a * b;
  return {product, std::fma(a, b, -product)};
}

// True when the result of two_product is certainly exact: |hi| >= 2^-968 and finite. (For
// |a b| >= 2^-969, lsb(a) lsb(b) >= 2^-1073 -- for normal a, b since lsb(x) >= 2^-52 |x|, and
// a subnormal factor forces the other above 2^53 -- so the error is a multiple of 2^-1073,
// representable. Smaller products may or may not be exact.)
[[nodiscard]] inline bool two_product_is_certainly_exact(const DoubleDouble& product) noexcept {
  const double magnitude = std::abs(product.hi);
  return magnitude >= 0x1p-968 && magnitude <= DBL_MAX;
}

}  // namespace raykit::exact_arithmetic
