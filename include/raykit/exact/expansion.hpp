// raykit — exact arithmetic on expansions (Shewchuk 1997): sums and products of doubles, exact.
//
// An expansion is a sum of nonoverlapping doubles in increasing magnitude, zero components
// removed; its sign is the sign of its largest component. Sums (FAST-EXPANSION-SUM), products by
// a double (SCALE-EXPANSION), products of expansions and COMPRESS follow Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", Discrete Comput.
// Geom. 18(3), 1997 (theorems 13, 19, 23), over the error-free transforms of error_free.hpp.
// Expansion<N, Component> has fixed storage and the result types grow with the operations
// (M + N components for a sum, 2 M N for a product), so capacity is never exceeded. Component is
// double (the default, fast) or UnboundedDouble (unbounded_double.hpp), one algorithm for both.
// With double components a polynomial of degree <= 4 is exact when every nonzero input lies in
// 2^-216 <= |x| <= 2^250 (every float widened to double does); outside that, is_exact() reports
// every product that may have underflowed and every non-finite value, and sign.hpp re-runs with
// UnboundedDouble. Proof: docs/proofs/exact-arithmetic.md#expansions
#pragma once

#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

#include "raykit/exact/error_free.hpp"
#include "raykit/exact/unbounded_double.hpp"

namespace raykit::exact_arithmetic {

template <std::size_t N, class Component = double>
class Expansion;

namespace detail {

// What the algorithms need of a component type beyond the error-free transforms.
[[nodiscard]] inline bool is_nonzero(double x) noexcept { return x != 0; }
[[nodiscard]] inline bool is_nonzero(const UnboundedDouble& x) noexcept { return !x.is_zero(); }
[[nodiscard]] inline bool magnitude_less(double x, double y) noexcept { return std::abs(x) < std::abs(y); }
[[nodiscard]] inline int component_sign(double x) noexcept { return x > 0 ? 1 : (x < 0 ? -1 : 0); }
[[nodiscard]] inline int component_sign(const UnboundedDouble& x) noexcept { return x.sign(); }
[[nodiscard]] inline bool is_finite_component(double x) noexcept { return std::isfinite(x); }
[[nodiscard]] inline bool is_finite_component(const UnboundedDouble&) noexcept { return true; }
[[nodiscard]] inline double to_double(double x) noexcept { return x; }
[[nodiscard]] inline double to_double(const UnboundedDouble& x) noexcept { return x.to_double(); }
// A two_product that may not be exact: |hi| < 2^-968 or overflow
// (docs/proofs/exact-arithmetic.md#expansions).
[[nodiscard]] inline bool may_be_inexact(const DoubleDouble& product) noexcept {
  return !two_product_is_certainly_exact(product);
}
[[nodiscard]] inline bool may_be_inexact(const UnboundedPair&) noexcept { return false; }

// The raw algorithms on (pointer, length) arrays, shared by every capacity and component type.

// h = e + f, or e - f when subtract. e and f are zero-free expansions; h has room for
// e_length + f_length components and may not alias e or f. Returns the length.
// FAST-EXPANSION-SUM: merge the components by magnitude into h, then sweep once upwards with
// a running sum, emitting each rounding error (Shewchuk, theorem 13).
template <class C>
std::size_t sum_expansions(const C* e, std::size_t e_length, const C* f, std::size_t f_length,
                           bool subtract, C* h) noexcept {
  std::size_t i = 0;
  std::size_t j = 0;
  std::size_t merged = 0;
  while (i < e_length && j < f_length) {
    if (magnitude_less(f[j], e[i])) {
      h[merged++] = subtract ? -f[j] : f[j];
      ++j;
    } else {
      h[merged++] = e[i++];
    }
  }
  while (i < e_length) h[merged++] = e[i++];
  for (; j < f_length; ++j) h[merged++] = subtract ? -f[j] : f[j];
  if (merged < 2) return merged;
  // In place: the write index `out` stays below the read index, so no unread entry is
  // overwritten. |h[1]| >= |h[0]| by the merge, as fast_two_sum requires.
  std::size_t out = 0;
  auto running = fast_two_sum(h[1], h[0]);
  if (is_nonzero(running.lo)) h[out++] = running.lo;
  for (std::size_t k = 2; k < merged; ++k) {
    running = two_sum(running.hi, h[k]);
    if (is_nonzero(running.lo)) h[out++] = running.lo;
  }
  if (is_nonzero(running.hi)) h[out++] = running.hi;
  return out;
}

// h = b e. e is a zero-free expansion, h has room for 2 e_length components and may not alias
// e. SCALE-EXPANSION (Shewchuk, theorem 19): each component's exact product is folded into a
// running sum with one two_sum and one fast_two_sum. Sets inexact when a product may not have
// been exact.
template <class C>
std::size_t scale_expansion(const C* e, std::size_t e_length, const C& b, C* h,
                            bool& inexact) noexcept {
  if (e_length == 0 || !is_nonzero(b)) return 0;
  std::size_t out = 0;
  const auto first = two_product(e[0], b);
  inexact = inexact || may_be_inexact(first);
  if (is_nonzero(first.lo)) h[out++] = first.lo;
  C running = first.hi;
  for (std::size_t k = 1; k < e_length; ++k) {
    const auto product = two_product(e[k], b);
    inexact = inexact || may_be_inexact(product);
    const auto low = two_sum(running, product.lo);
    if (is_nonzero(low.lo)) h[out++] = low.lo;
    // |product.hi| >= |low.hi| (Shewchuk's proof of theorem 19), as fast_two_sum requires.
    const auto high = fast_two_sum(product.hi, low.hi);
    if (is_nonzero(high.lo)) h[out++] = high.lo;
    running = high.hi;
  }
  if (is_nonzero(running)) h[out++] = running;
  return out;
}

// COMPRESS, in place (Shewchuk, section 2.8): a downward sweep of fast_two_sum that keeps a
// component only when the running sum cannot absorb the next one, then an upward sweep that
// renormalises. Same value; afterwards the largest component approximates the value to better
// than one ulp of itself (theorem 23). Returns the new length.
template <class C>
std::size_t compress(C* e, std::size_t length) noexcept {
  if (length < 2) return length;
  std::size_t bottom = length - 1;
  C running = e[length - 1];
  for (std::size_t k = length - 1; k-- > 0;) {
    // |running| >= |e[k]| (Shewchuk's proof of theorem 23), as fast_two_sum requires.
    const auto sum = fast_two_sum(running, e[k]);
    if (is_nonzero(sum.lo)) {
      e[bottom--] = sum.hi;  // bottom > k here: the write never overtakes the read
      running = sum.lo;
    } else {
      running = sum.hi;
    }
  }
  e[bottom] = running;
  std::size_t top = 0;
  for (std::size_t k = bottom + 1; k < length; ++k) {
    const auto sum = fast_two_sum(e[k], running);
    if (is_nonzero(sum.lo)) e[top++] = sum.lo;  // top < k: the write stays below the read
    running = sum.hi;
  }
  if (!is_nonzero(running) && top == 0) return 0;
  e[top++] = running;
  return top;
}

// The product of two expansions: the sum over the components of the shorter one of the other
// scaled by that component. `result` and `spare` have room for 2 e_length f_length components,
// `term` for 2 max(e_length, f_length); none may alias e, f or each other. Returns the length;
// the product is left in `result`.
template <class C>
std::size_t multiply_expansions(const C* e, std::size_t e_length, const C* f,
                                std::size_t f_length, C* result, C* spare, C* term,
                                bool& inexact) noexcept {
  if (e_length > f_length) {
    const C* swap_pointer = e;
    e = f;
    f = swap_pointer;
    const std::size_t swap_length = e_length;
    e_length = f_length;
    f_length = swap_length;
  }
  if (e_length == 0) return 0;
  std::size_t length = scale_expansion(f, f_length, e[0], result, inexact);
  for (std::size_t k = 1; k < e_length; ++k) {
    const std::size_t term_length = scale_expansion(f, f_length, e[k], term, inexact);
    length = sum_expansions(result, length, term, term_length, false, spare);
    for (std::size_t i = 0; i < length; ++i) result[i] = spare[i];
  }
  return length;
}

// The access the operators need to the components of expansions of other capacities.
struct ExpansionAccess {
  template <std::size_t N, class C>
  static C* data(Expansion<N, C>& e) noexcept {
    return e.components_.data();
  }
  template <std::size_t N, class C>
  static void finish(Expansion<N, C>& e, std::size_t size, bool inexact) noexcept {
    e.size_ = size;
    e.inexact_ = inexact;
  }
  template <std::size_t N, class C>
  static bool inexact(const Expansion<N, C>& e) noexcept {
    return e.inexact_;
  }
};

}  // namespace detail

template <std::size_t N, class Component>
class Expansion {
  static_assert(N >= 1, "an expansion holds at least one component");
  static_assert(std::is_same_v<Component, double> || std::is_same_v<Component, UnboundedDouble>,
                "expansion components are double or UnboundedDouble");

 public:
  static constexpr std::size_t capacity = N;
  using component_type = Component;

  // Zero.
  Expansion() noexcept : size_(0), inexact_(false) {}
  // A double, exactly (a non-finite one makes is_exact() false).
  Expansion(double value) noexcept  // NOLINT: implicit by design
      : size_(value != 0 ? 1 : 0), inexact_(!std::isfinite(value)) {
    if constexpr (std::is_same_v<Component, double>) {
      components_[0] = value;
    } else {
      components_[0] = std::isfinite(value) ? UnboundedDouble(value) : UnboundedDouble();
    }
  }
  // Widening to a larger capacity (same value).
  template <std::size_t M, class = std::enable_if_t<(M < N)>>
  Expansion(const Expansion<M, Component>& other) noexcept  // NOLINT: implicit by design
      : size_(other.size()), inexact_(!other.is_exact()) {
    for (std::size_t i = 0; i < size_; ++i) components_[i] = other[i];
  }

  // The number of (nonzero) components, and the i-th in increasing magnitude.
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] const Component& operator[](std::size_t i) const noexcept { return components_[i]; }
  [[nodiscard]] const Component* data() const noexcept { return components_.data(); }

  // False when the value may be wrong: an operation overflowed, a product may have lost bits to
  // underflow, or a non-finite double was lifted (docs/proofs/exact-arithmetic.md#expansions).
  // Always true for UnboundedDouble components built from finite doubles.
  [[nodiscard]] bool is_exact() const noexcept {
    if (inexact_) return false;
    for (std::size_t i = 0; i < size_; ++i) {
      if (!detail::is_finite_component(components_[i])) return false;
    }
    return true;
  }

  // No component is non-finite (no overflow). Weaker than is_exact(), which also catches
  // products that may have lost bits to underflow; prefer is_exact().
  [[nodiscard]] bool is_finite() const noexcept {
    for (std::size_t i = 0; i < size_; ++i) {
      if (!detail::is_finite_component(components_[i])) return false;
    }
    return true;
  }

  // -1, 0 or +1: the sign of the value (the sign of the largest component), exact when
  // is_exact().
  [[nodiscard]] int sign() const noexcept {
    return size_ == 0 ? 0 : detail::component_sign(components_[size_ - 1]);
  }

  // The same value with fewer, renormalised components (Shewchuk's COMPRESS), in place or as a
  // copy: afterwards the largest component is within one of its ulps of the value.
  void compress() noexcept { size_ = detail::compress(components_.data(), size_); }
  [[nodiscard]] Expansion compressed() const noexcept {
    Expansion result = *this;
    result.size_ = detail::compress(result.components_.data(), result.size_);
    return result;
  }

  // hi + lo within relative error 2^-104 (1 + 2^-50) of the value, |lo| <= ulp(hi) / 2
  // (for UnboundedDouble components: as long as the value is within double's normal range).
  // Zero gives {0, 0}. Proof: docs/proofs/exact-arithmetic.md#expansion-to-double-double
  [[nodiscard]] DoubleDouble to_double_double() const noexcept {
    std::array<Component, N> work;
    for (std::size_t i = 0; i < size_; ++i) work[i] = components_[i];
    const std::size_t length = detail::compress(work.data(), size_);
    if (length == 0) return {0.0, 0.0};
    const double hi = detail::to_double(work[length - 1]);
    const std::size_t rest = detail::compress(work.data(), length - 1);
    const double lo = rest == 0 ? 0.0 : detail::to_double(work[rest - 1]);
    if (!std::isfinite(hi)) return {hi, 0.0};
    return fast_two_sum(hi, lo);
  }

  // The value as a ScaledDoubleDouble, to relative error < 2^-104 (1 + 2^-50) + 2^-1072
  // whatever its magnitude; the significand's hi is 0 or at least 2^-900 in magnitude.
  // Proof (both component types): docs/proofs/exact-arithmetic.md#scaled-double-double
  [[nodiscard]] ScaledDoubleDouble to_scaled_double_double() const noexcept {
    if constexpr (std::is_same_v<Component, double>) {
      // A tiny hi is moved into the normal range (frexp, and lo scaled up: exact), so that
      // callers can divide or take roots of the significands without underflow.
      const DoubleDouble value = to_double_double();
      if (value.hi == 0 || std::abs(value.hi) >= 0x1p-900) return {value, 0};
      int shift = 0;
      const double hi = std::frexp(value.hi, &shift);
      return {{hi, std::ldexp(value.lo, -shift)}, shift};
    } else {
      std::array<Component, N> work;
      for (std::size_t i = 0; i < size_; ++i) work[i] = components_[i];
      const std::size_t length = detail::compress(work.data(), size_);
      if (length == 0) return {{0.0, 0.0}, 0};
      const UnboundedDouble& top = work[length - 1];
      const std::size_t rest = detail::compress(work.data(), length - 1);
      const double lo = rest == 0 ? 0.0
                                  : std::ldexp(work[rest - 1].significand(),
                                               work[rest - 1].exponent() - top.exponent());
      return {fast_two_sum(top.significand(), lo), top.exponent()};
    }
  }

  // A double within one ulp of the value (faithful): hi + lo of to_double_double, rounded once
  // (error <= ulp/2 + 2^-104 (1 + 2^-50) |X|).
  [[nodiscard]] double estimate() const noexcept {
    const DoubleDouble value = to_double_double();
    return value.hi + value.lo;
  }

  [[nodiscard]] Expansion operator-() const noexcept {
    Expansion result;
    result.size_ = size_;
    result.inexact_ = inexact_;
    for (std::size_t i = 0; i < size_; ++i) result.components_[i] = -components_[i];
    return result;
  }

 private:
  friend struct detail::ExpansionAccess;
  // Only components_[0, size_) are meaningful (the rest is left uninitialised on purpose: an
  // Expansion<600> is never zero-filled).
  std::array<Component, N> components_;
  std::size_t size_;
  bool inexact_;
};

namespace detail {
template <std::size_t M, std::size_t N, class C>
Expansion<M + N, C> add_or_subtract(const Expansion<M, C>& e, const Expansion<N, C>& f,
                                    bool subtract) noexcept {
  Expansion<M + N, C> result;
  const std::size_t length = sum_expansions(e.data(), e.size(), f.data(), f.size(), subtract,
                                            ExpansionAccess::data(result));
  ExpansionAccess::finish(result, length, ExpansionAccess::inexact(e) || ExpansionAccess::inexact(f));
  return result;
}
}  // namespace detail

template <std::size_t M, std::size_t N, class C>
[[nodiscard]] Expansion<M + N, C> operator+(const Expansion<M, C>& e, const Expansion<N, C>& f) noexcept {
  return detail::add_or_subtract(e, f, false);
}
template <std::size_t M, std::size_t N, class C>
[[nodiscard]] Expansion<M + N, C> operator-(const Expansion<M, C>& e, const Expansion<N, C>& f) noexcept {
  return detail::add_or_subtract(e, f, true);
}
template <std::size_t M, std::size_t N, class C>
[[nodiscard]] Expansion<2 * M * N, C> operator*(const Expansion<M, C>& e, const Expansion<N, C>& f) noexcept {
  Expansion<2 * M * N, C> result;
  std::array<C, 2 * M * N> spare;
  std::array<C, 2 * (M > N ? M : N)> term;
  bool inexact = detail::ExpansionAccess::inexact(e) || detail::ExpansionAccess::inexact(f);
  const std::size_t length =
      detail::multiply_expansions(e.data(), e.size(), f.data(), f.size(),
                                  detail::ExpansionAccess::data(result), spare.data(), term.data(), inexact);
  detail::ExpansionAccess::finish(result, length, inexact);
  return result;
}

// A double operand counts as an Expansion<1>.
template <std::size_t N, class C>
[[nodiscard]] Expansion<N + 1, C> operator+(const Expansion<N, C>& e, double x) noexcept {
  return e + Expansion<1, C>(x);
}
template <std::size_t N, class C>
[[nodiscard]] Expansion<N + 1, C> operator+(double x, const Expansion<N, C>& e) noexcept {
  return Expansion<1, C>(x) + e;
}
template <std::size_t N, class C>
[[nodiscard]] Expansion<N + 1, C> operator-(const Expansion<N, C>& e, double x) noexcept {
  return e - Expansion<1, C>(x);
}
template <std::size_t N, class C>
[[nodiscard]] Expansion<N + 1, C> operator-(double x, const Expansion<N, C>& e) noexcept {
  return Expansion<1, C>(x) - e;
}
template <std::size_t N, class C>
[[nodiscard]] Expansion<2 * N, C> operator*(const Expansion<N, C>& e, double x) noexcept {
  return e * Expansion<1, C>(x);
}
template <std::size_t N, class C>
[[nodiscard]] Expansion<2 * N, C> operator*(double x, const Expansion<N, C>& e) noexcept {
  return e * Expansion<1, C>(x);
}

// The exact sign of p q - r s, or nothing when an input or a product may be inexact
// (docs/proofs/exact-arithmetic.md#expansions). For factors of degree 3 the product's static
// capacity 2 M N would be tens of thousands of components (hundreds of KB on the stack), so
// the two products and their difference live in heap buffers sized by the factors' actual
// lengths instead; this is the rare exact stage of a degree-6 predicate, where an allocation
// costs nothing that matters.
template <std::size_t M, std::size_t N, class C>
[[nodiscard]] std::optional<int> product_difference_sign(const Expansion<M, C>& p, const Expansion<N, C>& q,
                                                         const Expansion<M, C>& r, const Expansion<N, C>& s) {
  bool inexact = !(p.is_exact() && q.is_exact() && r.is_exact() && s.is_exact());
  const auto multiply = [&inexact](const auto& e, const auto& f) {
    const std::size_t room = 2 * e.size() * f.size();
    std::vector<C> result(room), spare(room), term(2 * (e.size() > f.size() ? e.size() : f.size()));
    result.resize(detail::multiply_expansions(e.data(), e.size(), f.data(), f.size(), result.data(),
                                              spare.data(), term.data(), inexact));
    return result;
  };
  const std::vector<C> pq = multiply(p, q), rs = multiply(r, s);
  std::vector<C> difference(pq.size() + rs.size());
  const std::size_t length =
      detail::sum_expansions(pq.data(), pq.size(), rs.data(), rs.size(), true, difference.data());
  for (std::size_t i = 0; i < length; ++i) inexact = inexact || !detail::is_finite_component(difference[i]);
  if (inexact) return std::nullopt;
  return length == 0 ? 0 : detail::component_sign(difference[length - 1]);
}

}  // namespace raykit::exact_arithmetic
