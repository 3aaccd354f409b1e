// raykit — UnboundedDouble: a binary64 significand with an unbounded (int) exponent, and its
// error-free transforms; the component type of the expansions that never overflow or underflow.
//
// sign.hpp re-runs the exact stage with Expansion<N, UnboundedDouble> when expansions of doubles
// may be inexact (inputs such as {1e300, 1e-300} or subnormal coordinates). The arithmetic is
// binary64's with the exponent range removed (53-bit significands, round to nearest with ties to
// even), which is all that Shewchuk 1997's theorems assume, so the results are exact for every
// finite double input. Representation: value = significand * 2^exponent with significand == 0
// or 1 <= |significand| < 2.
// Proof: docs/proofs/exact-arithmetic.md#unbounded-double
#pragma once

#include <cmath>

#include "raykit/exact/error_free.hpp"

namespace raykit::exact_arithmetic {

class UnboundedDouble {
 public:
  constexpr UnboundedDouble() noexcept = default;  // zero
  // A finite double, exactly (frexp splits subnormals correctly too).
  explicit UnboundedDouble(double x) noexcept { *this = scaled(x, 0); }

  // x * 2^exponent, normalised; exact.
  [[nodiscard]] static UnboundedDouble scaled(double x, int exponent) noexcept {
    UnboundedDouble result;
    if (x == 0) return result;
    int shift = 0;
    const double fraction = std::frexp(x, &shift);  // [1/2, 1)
    result.significand_ = 2 * fraction;
    result.exponent_ = exponent + shift - 1;
    return result;
  }

  [[nodiscard]] double significand() const noexcept { return significand_; }
  [[nodiscard]] int exponent() const noexcept { return exponent_; }
  [[nodiscard]] bool is_zero() const noexcept { return significand_ == 0; }
  [[nodiscard]] int sign() const noexcept { return significand_ > 0 ? 1 : (significand_ < 0 ? -1 : 0); }
  // The nearest double (overflow to +-inf, underflow to subnormals or zero, as ldexp rounds).
  [[nodiscard]] double to_double() const noexcept { return std::ldexp(significand_, exponent_); }

  [[nodiscard]] UnboundedDouble operator-() const noexcept {
    UnboundedDouble result = *this;
    result.significand_ = -significand_;
    return result;
  }

  // |x| < |y|
  [[nodiscard]] friend bool magnitude_less(const UnboundedDouble& x, const UnboundedDouble& y) noexcept {
    if (y.is_zero()) return false;
    if (x.is_zero()) return true;
    if (x.exponent_ != y.exponent_) return x.exponent_ < y.exponent_;
    return std::abs(x.significand_) < std::abs(y.significand_);
  }

 private:
  double significand_ = 0;
  int exponent_ = 0;
};

struct UnboundedPair {
  UnboundedDouble hi, lo;
};

[[nodiscard]] inline UnboundedPair two_sum(const UnboundedDouble& a, const UnboundedDouble& b) noexcept {
  if (b.is_zero()) return {a, UnboundedDouble()};
  if (a.is_zero()) return {b, UnboundedDouble()};
  const bool a_larger = a.exponent() >= b.exponent();
  const UnboundedDouble& larger = a_larger ? a : b;
  const UnboundedDouble& smaller = a_larger ? b : a;
  const int gap = larger.exponent() - smaller.exponent();
  if (gap > 1000) return {larger, smaller};
  const DoubleDouble sum = two_sum(larger.significand(), std::ldexp(smaller.significand(), -gap));
  return {UnboundedDouble::scaled(sum.hi, larger.exponent()),
          UnboundedDouble::scaled(sum.lo, larger.exponent())};
}
// No magnitude precondition is needed here; the name keeps the expansion algorithms generic.
[[nodiscard]] inline UnboundedPair fast_two_sum(const UnboundedDouble& a, const UnboundedDouble& b) noexcept {
  return two_sum(a, b);
}
[[nodiscard]] inline UnboundedPair two_product(const UnboundedDouble& a, const UnboundedDouble& b) noexcept {
  if (a.is_zero() || b.is_zero()) return {UnboundedDouble(), UnboundedDouble()};
  const DoubleDouble product = two_product(a.significand(), b.significand());
  const int exponent = a.exponent() + b.exponent();
  return {UnboundedDouble::scaled(product.hi, exponent), UnboundedDouble::scaled(product.lo, exponent)};
}

}  // namespace raykit::exact_arithmetic
