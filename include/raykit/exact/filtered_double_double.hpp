// raykit — FilteredDoubleDouble: a double-double value with a proven absolute error bound, the
// middle stage of value_of (sign.hpp) at double precision.
//
// Invariant: the represented real x satisfies |x - (hi + lo)| <= error. + - * are the usual
// double-double sequences over error_free.hpp (Dekker 1971; Joldes, Muller & Popescu, ACM TOMS
// 44(2), 2017), and the bound is built from the roundings they actually made, so a polynomial of
// raykit's size comes out with relative error around 2^-100 unless it cancels by more than 2^40.
// A nonzero product's bound is never below 2^-1022; exact operands with an exact result keep
// error 0, so certain_sign() can certify an exact zero.
// Proof: docs/proofs/exact-arithmetic.md#filtered-double-double
#pragma once

#include <cmath>
#include <optional>

#include "raykit/exact/error_free.hpp"

namespace raykit::exact_arithmetic {

class FilteredDoubleDouble {
 public:
  // An exact input.
  constexpr FilteredDoubleDouble(double exact_value) noexcept  // NOLINT: implicit by design
      : hi_(exact_value), lo_(0.0), error_(0.0) {}

  [[nodiscard]] constexpr DoubleDouble value() const noexcept { return {hi_, lo_}; }
  [[nodiscard]] constexpr double error() const noexcept { return error_; }

  // The sign of the exact value when the bound decides it (as Filtered::certain_sign). hi and
  // lo come normalised from every operation (|lo| <= u |hi|), so |hi + lo| >= (1 - u) |hi|, and
  // the computed fl(|hi| (1 - 2^-52)) <= (1 - 2^-52)(1 + u) |hi| < (1 - u) |hi|: when it
  // exceeds the bound, the value has the sign of hi.
  [[nodiscard]] std::optional<int> certain_sign() const noexcept {
    if (!(std::isfinite(hi_) && std::isfinite(lo_) && std::isfinite(error_))) return std::nullopt;
    if (std::abs(hi_) * (1 - 0x1p-52) > error_) return hi_ > 0 ? 1 : -1;
    if (hi_ == 0 && error_ == 0) return 0;
    return std::nullopt;
  }

  [[nodiscard]] friend FilteredDoubleDouble operator+(const FilteredDoubleDouble& x,
                                                      const FilteredDoubleDouble& y) noexcept {
    return sum(x, y.hi_, y.lo_, y.error_);
  }
  [[nodiscard]] friend FilteredDoubleDouble operator-(const FilteredDoubleDouble& x,
                                                      const FilteredDoubleDouble& y) noexcept {
    return sum(x, -y.hi_, -y.lo_, y.error_);
  }
  [[nodiscard]] friend FilteredDoubleDouble operator-(const FilteredDoubleDouble& x) noexcept {
    return {-x.hi_, -x.lo_, x.error_};
  }
  [[nodiscard]] friend FilteredDoubleDouble operator*(const FilteredDoubleDouble& x,
                                                      const FilteredDoubleDouble& y) noexcept {
    const bool x_zero = x.hi_ == 0 && x.lo_ == 0;
    const bool y_zero = y.hi_ == 0 && y.lo_ == 0;
    if (x.error_ == 0 && y.error_ == 0 && (x_zero || y_zero)) return {0.0, 0.0, 0.0};
    const DoubleDouble p = two_product(x.hi_, y.hi_);
    // Two exact doubles: two_product is the exact product (when certainly exact), and the
    // general sequence below would return the same value p (m1 = m2 = k = 0, t = p.lo).
    if (x.lo_ == 0 && y.lo_ == 0 && x.error_ == 0 && y.error_ == 0 &&
        two_product_is_certainly_exact(p)) {
      return {p.hi, p.lo, 0.0};
    }
    const double m1 = x.hi_ * y.lo_;
    const double m2 = x.lo_ * y.hi_;
    const double k = m1 + m2;
    const double t = p.lo + k;
    const DoubleDouble z = two_sum(p.hi, t);
    const double bound =
        x.error_ * std::abs(y.hi_) + x.error_ * std::abs(y.lo_) + y.error_ * std::abs(x.hi_) +
        y.error_ * std::abs(x.lo_) + x.error_ * y.error_ + std::abs(x.lo_) * std::abs(y.lo_) +
        u * std::abs(m1) + u * std::abs(m2) + rounding(k, m1, m2) + rounding(t, p.lo, k) +
        smallest_normal;
    return {z.hi, z.lo, bound * (1 + 14 * u)};
  }

 private:
  static constexpr double u = 0x1p-53;
  static constexpr double smallest_normal = 0x1p-1022;

  constexpr FilteredDoubleDouble(double hi, double lo, double error) noexcept
      : hi_(hi), lo_(lo), error_(error) {}

  // A bound on the rounding error of result = fl(a + b): 0 when the sum was exact because an
  // operand is zero, else fl(u |result|).
  [[nodiscard]] static double rounding(double result, double a, double b) noexcept {
    return (a == 0 || b == 0) ? 0.0 : u * std::abs(result);
  }

  [[nodiscard]] static FilteredDoubleDouble sum(const FilteredDoubleDouble& x, double y_hi,
                                                double y_lo, double y_error) noexcept {
    const DoubleDouble s = two_sum(x.hi_, y_hi);
    if (x.lo_ == 0 && y_lo == 0) {
      // The general sequence below with t = 0, c = s.lo, v = w... = s: the same result, cheaper
      // (the common case: differences of the inputs).
      return {s.hi, s.lo, (x.error_ + y_error) * (1 + 5 * u)};
    }
    const DoubleDouble t = two_sum(x.lo_, y_lo);
    const double c = s.lo + t.hi;
    const DoubleDouble v = two_sum(s.hi, c);
    const double w = t.lo + v.lo;
    const DoubleDouble z = two_sum(v.hi, w);
    const double bound = x.error_ + y_error + rounding(c, s.lo, t.hi) + rounding(w, t.lo, v.lo);
    return {z.hi, z.lo, bound * (1 + 5 * u)};
  }

  double hi_, lo_, error_;
};

}  // namespace raykit::exact_arithmetic
