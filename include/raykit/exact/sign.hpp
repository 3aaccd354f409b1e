// raykit — the exact sign and the accurate value of a polynomial in double inputs.
//
//   int sign_of(polynomial, inputs...)                       exact sign, -1 / 0 / +1
//   DoubleDouble value_of(relative_tolerance, polynomial, inputs...)
//
// The polynomial is any callable written once over generic numbers (usually a generic lambda
// over Vec3<Number>; write integer constants as doubles, 2.0 * b). Inputs: double, Vec2 or Vec3
// of double; float ones are widened exactly. Stages, each only when the previous cannot decide:
// Filtered, FilteredDoubleDouble, expansions of doubles, expansions of UnboundedDouble. sign_of
// is exact for every finite input, value_of's double-double whenever the value is within
// double's normal range; non-finite inputs give a defined but meaningless answer.
// With RAYKIT_EXACT_STATISTICS defined (alike in every translation unit), statistics() counts
// per thread which stage decided; it never changes a result.
// Details: docs/proofs/exact-arithmetic.md#sign-stages
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/error_free.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/filtered.hpp"
#include "raykit/exact/filtered_double_double.hpp"
#include "raykit/exact/unbounded_double.hpp"
#include "raykit/projection.hpp"
#include "raykit/vec.hpp"

namespace raykit::exact_arithmetic {

struct Statistics {
  std::uint64_t filtered = 0;  // evaluations decided by the floating-point filter
  std::uint64_t exact = 0;     // evaluations that ran the exact expansion stage
  std::uint64_t unbounded = 0; // ... of which also needed the unbounded-exponent stage
};

// This thread's counters (reset them by assigning Statistics{}).
[[nodiscard]] inline Statistics& statistics() noexcept {
  thread_local Statistics counters;
  return counters;
}

namespace detail {

inline void count_filtered(std::uint64_t how_many = 1) noexcept {
#ifdef RAYKIT_EXACT_STATISTICS
  statistics().filtered += how_many;
#else
  (void)how_many;
#endif
}
inline void count_exact(std::uint64_t how_many = 1) noexcept {
#ifdef RAYKIT_EXACT_STATISTICS
  statistics().exact += how_many;
#else
  (void)how_many;
#endif
}
inline void count_unbounded() noexcept {
#ifdef RAYKIT_EXACT_STATISTICS
  ++statistics().unbounded;
#endif
}

template <class Scalar>
inline constexpr bool is_input_scalar_v = std::is_same_v<Scalar, double> || std::is_same_v<Scalar, float>;

// An input lifted to Number, component by component (float widened exactly first).
template <class Number, class Scalar, class = std::enable_if_t<is_input_scalar_v<Scalar>>>
[[nodiscard]] Number lift(Scalar x) noexcept {
  return Number(static_cast<double>(x));
}
template <class Number, class Scalar>
[[nodiscard]] Vec3<Number> lift(const Vec3<Scalar>& v) noexcept {
  static_assert(is_input_scalar_v<Scalar>, "sign_of: inputs are double or float vectors");
  return {Number(static_cast<double>(v.x)), Number(static_cast<double>(v.y)),
          Number(static_cast<double>(v.z))};
}
template <class Number, class Scalar>
[[nodiscard]] Vec2<Number> lift(const Vec2<Scalar>& v) noexcept {
  static_assert(is_input_scalar_v<Scalar>, "sign_of: inputs are double or float vectors");
  return {Number(static_cast<double>(v.x)), Number(static_cast<double>(v.y))};
}

// A filter stage: the polynomial evaluated with every input lifted to Number (Filtered or
// FilteredDoubleDouble), every operation inlined into this one function (gnu::flatten): the
// stages run on every test of the exact methods, and the generic Vec3 operations over these
// number types are otherwise left as calls.
template <class Number, class Polynomial, class... Inputs>
[[gnu::flatten]] [[nodiscard]] Number filter_stage(const Polynomial& polynomial, const Inputs&... inputs) noexcept {
  return polynomial(lift<Number>(inputs)...);
}

}  // namespace detail

// sign_of's two filter stages alone: the sign when Filtered or FilteredDoubleDouble certifies it,
// nothing otherwise (for predicates whose exact stage is not a plain polynomial evaluation).
template <class Polynomial, class... Inputs>
[[nodiscard]] std::optional<int> filtered_sign_of(const Polynomial& polynomial, const Inputs&... inputs) noexcept {
  const Filtered approximate = detail::filter_stage<Filtered>(polynomial, inputs...);
  if (const auto sign = approximate.certain_sign()) {
    detail::count_filtered();
    return sign;
  }
  const FilteredDoubleDouble compensated = detail::filter_stage<FilteredDoubleDouble>(polynomial, inputs...);
  if (const auto sign = compensated.certain_sign()) {
    detail::count_filtered();
    return sign;
  }
  return std::nullopt;
}

// Evaluates polynomial(inputs...) with every input lifted to Filtered; if the bound decides the
// sign, returns it; otherwise tries FilteredDoubleDouble (a double-double evaluation with its
// own proven bound, which decides nearly degenerate cases at a fraction of the exact cost);
// otherwise lifts the inputs to Expansion<1> (and, if that reports a possible underflow or
// overflow, to Expansion<1, UnboundedDouble>) and returns the exact sign. statistics(): the two
// filters count as filtered, the expansion stages as exact.
template <class Polynomial, class... Inputs>
[[nodiscard]] int sign_of(const Polynomial& polynomial, const Inputs&... inputs) noexcept {
  if (const auto sign = filtered_sign_of(polynomial, inputs...)) return *sign;
  detail::count_exact();
  const auto exact = polynomial(detail::lift<Expansion<1>>(inputs)...);
  if (exact.is_exact()) return exact.sign();
  detail::count_unbounded();
  return polynomial(detail::lift<Expansion<1, UnboundedDouble>>(inputs)...).sign();
}

// The one filter-acceptance rule: whether a filtered value v (its hi part, or a plain double),
// known to satisfy |x - v| <= error for the exact x, may stand for x at relative accuracy
// tolerance <= 1. Yes when error == 0, or when error <= fl(tolerance |v.hi| / 4) and that
// threshold is normal; never for a non-finite value or error (an overflowed value and bound would
// otherwise pass). Then |v - x| < tolerance |x|.
// Proof: docs/proofs/exact-parameter.md#filter-acceptance
[[nodiscard]] inline bool meets_tolerance(double value_hi, double error, double tolerance) noexcept {
  if (!(std::isfinite(value_hi) && std::isfinite(error))) return false;
  const double threshold = 0.25 * tolerance * std::abs(value_hi);
  return error == 0 || (threshold >= 0x1p-1022 && error <= threshold);
}

// The value of the polynomial to relative error <= max(relative_tolerance, 2^-103), whatever
// its magnitude (subnormal or beyond double's range included), as a ScaledDoubleDouble. Stages:
// Filtered (only when the tolerance is >= 2^-50, which a double can meet), then
// FilteredDoubleDouble (filtered_double_double.hpp: double-double arithmetic with a proven
// bound, typically 2^-100 relative), each accepted by meets_tolerance (which accepts
// only values in double's normal range, or exact ones) with exponent 0; else the exact
// expansion rounded by Expansion::to_scaled_double_double (relative error
// < 2^-104 (1 + 2^-50) + 2^-1072 < 2^-103, expansion.hpp; exponent 0 for double components,
// whose double-double is accurate at any magnitude, the unbounded-exponent components' own
// exponent otherwise). A zero value is exact. statistics(): an accepted filter stage counts as
// filtered, the expansion stage as exact. Divide two of them with divide_rounded
// (double_double.hpp), which combines the exponents and rounds once.
template <class Polynomial, class... Inputs>
[[nodiscard]] ScaledDoubleDouble scaled_value_of(double relative_tolerance,
                                                 const Polynomial& polynomial,
                                                 const Inputs&... inputs) noexcept {
  const double tolerance = relative_tolerance < 1 ? relative_tolerance : 1.0;
  if (tolerance >= 0x1p-50) {
    const Filtered approximate = detail::filter_stage<Filtered>(polynomial, inputs...);
    if (meets_tolerance(approximate.value(), approximate.error(), tolerance)) {
      detail::count_filtered();
      return {{approximate.value(), 0.0}, 0};
    }
  }
  const FilteredDoubleDouble compensated = detail::filter_stage<FilteredDoubleDouble>(polynomial, inputs...);
  if (meets_tolerance(compensated.value().hi, compensated.error(), tolerance)) {
    detail::count_filtered();
    return {compensated.value(), 0};
  }
  detail::count_exact();
  const auto exact = polynomial(detail::lift<Expansion<1>>(inputs)...);
  if (exact.is_exact()) return exact.to_scaled_double_double();
  detail::count_unbounded();
  return polynomial(detail::lift<Expansion<1, UnboundedDouble>>(inputs)...).to_scaled_double_double();
}

// The same value as a plain double-double (to_double_double of scaled_value_of): relative error
// <= max(relative_tolerance, 2^-103) while the value is within double's normal range; beyond it
// the nearest representable (a subnormal hi keeps only absolute accuracy 2^-1074). For
// quotients of values that may be tiny or huge, use scaled_value_of and divide_rounded.
template <class Polynomial, class... Inputs>
[[nodiscard]] DoubleDouble value_of(double relative_tolerance, const Polynomial& polynomial,
                                    const Inputs&... inputs) noexcept {
  return to_double_double(scaled_value_of(relative_tolerance, polynomial, inputs...));
}

}  // namespace raykit::exact_arithmetic
