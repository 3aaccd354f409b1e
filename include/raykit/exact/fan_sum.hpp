// raykit — FanSum: the exact sign and an accurate value of a polynomial summed over a fan,
//   S = sum_{i = 1}^{m - 2} polynomial(v_0, v_i, v_{i+1}, extra...),
// for vertices v_0 .. v_{m-1} whose count m is known only at run time. The fan of v_0 turns
// Newell's normal of a polygon into such a sum: N = sum (v_i - v_0) x (v_{i+1} - v_0) exactly.
//
// The same two stages as sign_of / scaled_value_of (sign.hpp): the terms evaluated over Filtered
// and added as Filtered (filtered.hpp proves the bound of every + and *), and only when that
// cannot decide, every term evaluated exactly over Expansion<1> inputs and its components summed
// in an ExactAccumulator (long_accumulator.hpp); a term that is not certainly exact there
// (is_exact(): a product may have underflowed or something overflowed) sends the whole sum over
// Expansion<1, UnboundedDouble> into an UnboundedAccumulator, exact for every finite input.
// Inputs are float or double (widened exactly) vertices and extras; no allocation.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <tuple>

#include "raykit/exact/error_free.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/filtered.hpp"
#include "raykit/exact/long_accumulator.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/exact/unbounded_double.hpp"
#include "raykit/vec.hpp"

namespace raykit::exact_arithmetic {

template <class T, class Polynomial, class... Extra>
class FanSum {
 public:
  // The fan of vertices[0 .. count - 1]; the vertices and extras are referenced, not copied.
  FanSum(const Vec3<T>* vertices, std::size_t count, const Polynomial& polynomial,
         const Extra&... extra) noexcept
      : vertices_(vertices), count_(count), polynomial_(polynomial), extra_(extra...) {}

  // The exact sign of S.
  [[nodiscard]] int sign() noexcept {
    if (const auto certain = filtered().certain_sign()) {
      detail::count_filtered();
      return *certain;
    }
    run_exact();
    return unbounded_ ? unbounded_->sign() : accumulator_.sign();
  }

  // S to relative error <= tolerance (a zero S is exact), at any magnitude: the Filtered sum
  // when its bound meets the tolerance (meets_tolerance, sign.hpp: the one acceptance rule), else the exact
  // sum rounded (relative 2^-95).
  [[nodiscard]] ScaledDoubleDouble value(double tolerance) noexcept {
    const Filtered& sum = filtered();
    if (meets_tolerance(sum.value(), sum.error(), tolerance)) return {{sum.value(), 0}, 0};
    run_exact();
    return unbounded_ ? unbounded_->to_scaled_double_double() : accumulator_.to_scaled_double_double();
  }

 private:
  template <class Number>
  [[nodiscard]] auto term(std::size_t i) const noexcept {
    using detail::lift;
    const Vec3<T>* v = vertices_;
    return std::apply(
        [&](const auto&... extra) {
          return polynomial_(lift<Number>(v[0]), lift<Number>(v[i]), lift<Number>(v[i + 1]),
                             lift<Number>(extra)...);
        },
        extra_);
  }

  const Filtered& filtered() noexcept {
    if (!filtered_) {
      Filtered sum(0.0);
      for (std::size_t i = 1; i + 1 < count_; ++i) sum = sum + term<Filtered>(i);
      filtered_ = sum;
    }
    return *filtered_;
  }

  // The exact stages, run once; the UnboundedAccumulator (2 KiB) is constructed only when needed.
  void run_exact() noexcept {
    if (exact_done_) return;
    exact_done_ = true;
    detail::count_exact();
    for (std::size_t i = 1; i + 1 < count_; ++i) {
      const auto value = term<Expansion<1>>(i);
      if (!value.is_exact()) {
        detail::count_unbounded();
        unbounded_.emplace();
        for (std::size_t k = 1; k + 1 < count_; ++k)
          unbounded_->add(term<Expansion<1, UnboundedDouble>>(k));
        return;
      }
      accumulator_.add(value);
    }
  }

  const Vec3<T>* vertices_;
  std::size_t count_;
  Polynomial polynomial_;  // by value: the polynomials are empty function objects
  std::tuple<const Extra&...> extra_;
  std::optional<Filtered> filtered_;
  ExactAccumulator accumulator_;
  std::optional<UnboundedAccumulator> unbounded_;
  bool exact_done_ = false;
};

template <class T, class Polynomial, class... Extra>
FanSum(const Vec3<T>*, std::size_t, const Polynomial&, const Extra&...) -> FanSum<T, Polynomial, Extra...>;

}  // namespace raykit::exact_arithmetic
