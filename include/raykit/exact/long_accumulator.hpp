// raykit — LongAccumulator: the exact sum of any number of binary floating-point values
// (Kulisch's long accumulator, as in Kulisch, "Computer Arithmetic and Validity", 2nd ed., 2013).
//
// A fixed-point integer whose units are 2^LowestExponent, held as DigitCount base-2^32 digits in
// int64 words (carry-save: an addition changes at most three digits by less than 2^33 each, and
// the carries are propagated every 2^28 additions and before every read, so no word overflows).
// It holds sums whose term count is known only at run time, which the fixed-capacity
// Expansion<N> types cannot: every exact term is an Expansion, and its components go in here.
// sign() is exact; to_scaled_double_double() is within relative 2^-95. No allocation. Two ranges:
// ExactAccumulator (double components) and UnboundedAccumulator (the fan polynomials' unbounded
// components), below.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "raykit/exact/error_free.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/unbounded_double.hpp"

namespace raykit::exact_arithmetic {

template <int LowestExponent, std::size_t DigitCount>
class LongAccumulator {
 public:
  // x = +-mantissa 2^exponent, mantissa < 2^53 an integer; the caller's range guarantees
  // 0 <= position and digit + 2 < DigitCount.
  void add(double x) noexcept {
    if (x == 0) return;
    int exponent = 0;
    const double fraction = std::frexp(std::abs(x), &exponent);  // |x| = fraction 2^exponent
    add_integer(x > 0, static_cast<std::uint64_t>(std::ldexp(fraction, 53)), exponent - 53);
  }
  void add(const UnboundedDouble& x) noexcept {
    if (x.is_zero()) return;
    // |significand| in [1, 2): times 2^52 an integer < 2^53, exactly
    add_integer(x.sign() > 0, static_cast<std::uint64_t>(std::ldexp(std::abs(x.significand()), 52)),
                x.exponent() - 52);
  }

  template <std::size_t N, class Component>
  void add(const Expansion<N, Component>& value) noexcept {
    for (std::size_t i = 0; i < value.size(); ++i) add(value[i]);
  }

  // The exact sign of the sum.
  [[nodiscard]] int sign() noexcept {
    normalise();
    const std::int64_t top = digits_[DigitCount - 1];
    if (top != 0) return top > 0 ? 1 : -1;
    for (std::size_t k = DigitCount - 1; k-- > 0;) {
      if (digits_[k] != 0) return 1;
    }
    return 0;
  }

  // The sum within relative error 2^-95, as significand 2^exponent: the four leading digits
  // (128 bits) of the magnitude, scaled relative to the top digit's weight (exact: within
  // 2^-96 .. 2^32), summed exactly as an expansion and rounded to a double-double (2^-104); the
  // digits below them are less than 2^-96 of the leading digit's weight. Any magnitude.
  [[nodiscard]] ScaledDoubleDouble to_scaled_double_double() noexcept {
    const int sum_sign = sign();
    if (sum_sign == 0) return {{0, 0}, 0};
    if (sum_sign < 0) negate();
    std::size_t top = DigitCount - 1;
    while (digits_[top] == 0) --top;
    const auto relative = [&](std::size_t below) {  // digit top - below, in units of top's weight
      return below > top ? 0.0 : std::ldexp(static_cast<double>(digits_[top - below]), -32 * static_cast<int>(below));
    };
    const auto leading = Expansion<1>(relative(0)) + Expansion<1>(relative(1)) + Expansion<1>(relative(2)) +
                         Expansion<1>(relative(3));
    const DoubleDouble value = leading.to_double_double();
    if (sum_sign < 0) negate();
    const int exponent = 32 * static_cast<int>(top) + LowestExponent;
    return {sum_sign < 0 ? DoubleDouble{-value.hi, -value.lo} : value, exponent};
  }

 private:
  static constexpr std::uint64_t digit_mask = 0xffffffffu;
  static constexpr std::uint32_t normalise_every = 1u << 28;

  void add_integer(bool positive, std::uint64_t mantissa, int exponent) noexcept {
    const int position = exponent - LowestExponent;
    const std::size_t digit = static_cast<std::size_t>(position) / 32;
    const int shift = position % 32;
    const std::uint64_t low = (mantissa & digit_mask) << shift;  // < 2^63
    const std::uint64_t high = (mantissa >> 32) << shift;         // < 2^52
    const auto part0 = static_cast<std::int64_t>(low & digit_mask);
    const auto part1 = static_cast<std::int64_t>((low >> 32) + (high & digit_mask));
    const auto part2 = static_cast<std::int64_t>(high >> 32);
    if (positive) {
      digits_[digit] += part0;
      digits_[digit + 1] += part1;
      digits_[digit + 2] += part2;
    } else {
      digits_[digit] -= part0;
      digits_[digit + 1] -= part1;
      digits_[digit + 2] -= part2;
    }
    if (++pending_ == normalise_every) normalise();
  }

  void negate() noexcept {
    for (std::int64_t& digit : digits_) digit = -digit;
    normalise();
  }

  // Every digit but the top one into [0, 2^32), the carries moved up (exact integer steps).
  void normalise() noexcept {
    for (std::size_t k = 0; k + 1 < DigitCount; ++k) {
      const std::int64_t low = static_cast<std::int64_t>(static_cast<std::uint64_t>(digits_[k]) & digit_mask);
      digits_[k + 1] += (digits_[k] - low) / (std::int64_t{1} << 32);
      digits_[k] = low;
    }
    pending_ = 0;
  }

  std::array<std::int64_t, DigitCount> digits_{};
  std::uint32_t pending_ = 0;
};

// Components of Expansion<N> of double inputs whose is_exact() holds: multiples of 2^-1074
// below 2^1024, 2^89 of them: units 2^-1126, 70 digits (2240 bits, up to 2^1113).
using ExactAccumulator = LongAccumulator<-1126, 70>;
// Components of Expansion<N, UnboundedDouble> of polynomials of degree <= 4 in finite double
// inputs (a few dozen products per term): exact products are multiples of 2^(-4 * 1074), and so
// are their error-free components; magnitudes stay below 2^(4 * 1025 + 8) per term, 2^64 terms.
// Units 2^-4352, 272 digits (8704 bits, up to 2^4351).
using UnboundedAccumulator = LongAccumulator<-4352, 272>;

}  // namespace raykit::exact_arithmetic
