// raykit — Filtered: a double with a proven absolute error bound, the cheap stage of every
// exact predicate (a dynamic filter in the sense of Shewchuk 1997 section 4 and of CGAL's
// interval/static filters, Meyer & Pion, "FPG: A code generator for fast and certified
// geometric predicates", RNC 2008).
//
// A Filtered f stands for an unknown real number x with |x - f.value()| <= f.error(). Inputs
// lifted from doubles are exact (error 0); + - * and unary - return a value and a bound that
// again contain the exact result of the same operation on the real numbers (a nonzero product's
// bound is never below 2^-1022). certain_sign() gives the sign of x when the bound decides it,
// and nothing otherwise (then sign.hpp runs the exact expansion stage). A non-finite value or
// bound is never decided, so no overflow can produce a wrong certain sign.
// Proof: docs/proofs/exact-arithmetic.md#filtered
#pragma once

#include <cmath>
#include <optional>

namespace raykit::exact_arithmetic {

class Filtered {
 public:
  // An exact input (bound 0).
  constexpr Filtered(double exact_value) noexcept  // NOLINT: implicit by design
      : value_(exact_value), error_(0.0) {}

  // A value known to lie within error of the exact number it stands for, by a bound proven
  // elsewhere (a semi-static filter's, predicates.hpp); error may be +inf (then nothing is decided).
  [[nodiscard]] static constexpr Filtered with_error(double value, double error) noexcept {
    return Filtered(value, error);
  }

  [[nodiscard]] constexpr double value() const noexcept { return value_; }
  [[nodiscard]] constexpr double error() const noexcept { return error_; }

  // The sign of the exact value when the bound decides it: +1 if value > error, -1 if
  // value < -error, 0 if value == error == 0 (the value is exactly zero); nothing otherwise, or
  // when the value or the bound is not finite.
  [[nodiscard]] std::optional<int> certain_sign() const noexcept {
    if (!(std::isfinite(value_) && std::isfinite(error_))) return std::nullopt;
    if (value_ > error_) return 1;
    if (-value_ > error_) return -1;
    if (error_ == 0) return 0;  // here |value| <= 0
    return std::nullopt;
  }

  [[nodiscard]] friend Filtered operator+(const Filtered& x, const Filtered& y) noexcept {
    return sum(x, y.value_, y.error_);
  }
  [[nodiscard]] friend Filtered operator-(const Filtered& x, const Filtered& y) noexcept {
    return sum(x, -y.value_, y.error_);
  }
  [[nodiscard]] friend Filtered operator-(const Filtered& x) noexcept {
    return Filtered(-x.value_, x.error_);
  }
  [[nodiscard]] friend Filtered operator*(const Filtered& x, const Filtered& y) noexcept {
    const double product = x.value_ * y.value_;
    if (x.error_ == 0 && y.error_ == 0 && (x.value_ == 0 || y.value_ == 0)) {
      return Filtered(product, 0.0);
    }
    const double bound = x.error_ * std::abs(y.value_) + y.error_ * std::abs(x.value_) +
                         x.error_ * y.error_ + unit_roundoff * std::abs(product) +
                         smallest_normal;
    return Filtered(product, bound * (1 + 8 * unit_roundoff));
  }

 private:
  static constexpr double unit_roundoff = 0x1p-53;
  static constexpr double smallest_normal = 0x1p-1022;

  constexpr Filtered(double value, double error) noexcept : value_(value), error_(error) {}

  // x + (y_value +- y_error); the bound of docs/proofs/exact-arithmetic.md#filtered
  [[nodiscard]] static Filtered sum(const Filtered& x, double y_value, double y_error) noexcept {
    const double value = x.value_ + y_value;
    const double bound = (x.error_ + y_error) + unit_roundoff * std::abs(value);
    return Filtered(value, bound * (1 + 4 * unit_roundoff));
  }

  double value_;
  double error_;
};

}  // namespace raykit::exact_arithmetic
