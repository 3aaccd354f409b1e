// Tests of include/raykit/exact/long_accumulator.hpp against GMP rationals (mpq_class): the sign
// is exact and to_scaled_double_double within relative 2^-95, for random terms spread over
// double's whole range (subnormals included), for sums that cancel exactly or down to a tiny
// residual, for expansion components, for the unbounded-exponent components of degree-4
// products (UnboundedAccumulator), and across the periodic carry propagation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "raykit/exact/expansion.hpp"
#include "raykit/exact/long_accumulator.hpp"
#include "raykit/exact/unbounded_double.hpp"
#include "support/exact_rational.hpp"
#include "support/rational.hpp"

namespace ea = raykit::exact_arithmetic;
using raykit_test::RandomDoubles;
using raykit_test::rational;
using raykit_test::times_power_of_two;
using raykit_test::value;

namespace {

// The accumulator's sign is the exact sum's, and its rounded value is within relative 2^-95.
template <class Accumulator>
void check_against(Accumulator& accumulator, const mpq_class& exact) {
  REQUIRE(accumulator.sign() == sgn(exact));
  const ea::ScaledDoubleDouble rounded = accumulator.to_scaled_double_double();
  if (exact == 0) {
    CHECK(rounded.significand.hi == 0);
    CHECK(rounded.significand.lo == 0);
    return;
  }
  REQUIRE(abs(value(rounded) - exact) <= times_power_of_two(abs(exact), -95));
  // Reading does not disturb the sum.
  REQUIRE(accumulator.sign() == sgn(exact));
  REQUIRE(value(accumulator.to_scaled_double_double()) == value(rounded));
}

// A double anywhere in the finite range: subnormal, tiny, ordinary or huge, or a power of two.
double any_double(RandomDoubles& random) {
  switch (random.integer(0, 4)) {
    case 0: return std::ldexp(static_cast<double>(random.integer(-1000, 1000)), -1074);  // subnormal
    case 1: return random.with_exponent(-1022, -900);
    case 2: return random.with_exponent(-30, 30);
    case 3: return random.with_exponent(900, 1023);
    default: return std::ldexp(random.coin() ? 1.0 : -1.0, random.integer(-1074, 1023));
  }
}

}  // namespace

TEST_CASE("long accumulator: random sums over double's whole range", "[oracle]") {
  RandomDoubles random(541);
  for (int trial = 0; trial < 3000; ++trial) {
    ea::ExactAccumulator accumulator;
    mpq_class exact = 0;
    const int terms = random.integer(1, 200);
    for (int k = 0; k < terms; ++k) {
      const double x = any_double(random);
      accumulator.add(x);
      exact += rational(x);
    }
    INFO("trial " << trial);
    check_against(accumulator, exact);
  }
}

TEST_CASE("long accumulator: cancellation, exact and down to a tiny residual", "[oracle]") {
  RandomDoubles random(542);
  const double max = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> terms;
    const int count = random.integer(1, 60);
    for (int k = 0; k < count; ++k) terms.push_back(any_double(random));
    std::vector<double> all = terms;
    for (const double x : terms) all.push_back(-x);
    const int residual_kind = trial % 4;  // none, the smallest subnormal, a random one, DBL_MAX
    const double residual = residual_kind == 0 ? 0.0
                            : residual_kind == 1 ? (random.coin() ? tiny : -tiny)
                            : residual_kind == 2 ? any_double(random)
                                                 : (random.coin() ? max : -max);
    all.push_back(residual);
    std::shuffle(all.begin(), all.end(), random.engine());
    ea::ExactAccumulator accumulator;
    for (const double x : all) accumulator.add(x);
    INFO("trial " << trial << ", residual " << residual);
    check_against(accumulator, rational(residual));
  }
  // Carries through every digit: DBL_MAX + DBL_MAX - DBL_MAX ... and the smallest subnormal
  // against the largest values.
  ea::ExactAccumulator spread;
  spread.add(max);
  spread.add(tiny);
  spread.add(-max);
  check_against(spread, rational(tiny));
  spread.add(-tiny);
  spread.add(-tiny);
  check_against(spread, -rational(tiny));
}

TEST_CASE("long accumulator: expansion components", "[oracle]") {
  // Products of two doubles as exact two-component expansions, and their sums.
  RandomDoubles random(543);
  for (int trial = 0; trial < 2000; ++trial) {
    ea::ExactAccumulator accumulator;
    mpq_class exact = 0;
    for (int k = random.integer(1, 30); k > 0; --k) {
      const double a = random.with_exponent(-400, 400), b = random.with_exponent(-400, 400);
      const auto product = ea::Expansion<1>(a) * ea::Expansion<1>(b);
      REQUIRE(product.is_exact());
      accumulator.add(product);
      exact += value(product);
      if (random.integer(0, 3) == 0) {  // cancel it again
        accumulator.add(-product);
        exact -= value(product);
      }
    }
    INFO("trial " << trial);
    check_against(accumulator, exact);
  }
}

TEST_CASE("long accumulator: unbounded components of degree-4 products", "[oracle]") {
  // a b c d over UnboundedDouble for doubles of any magnitude: exact values from 2^-4296 to
  // 2^4096, beyond any double, summed (with cancelling pairs) in the wide accumulator.
  using Unbounded = ea::Expansion<1, ea::UnboundedDouble>;
  RandomDoubles random(544);
  for (int trial = 0; trial < 1000; ++trial) {
    ea::UnboundedAccumulator accumulator;
    mpq_class exact = 0;
    for (int k = random.integer(1, 20); k > 0; --k) {
      const double a = any_double(random), b = any_double(random), c = any_double(random),
                   d = any_double(random);
      const auto product = Unbounded(a) * Unbounded(b) * Unbounded(c) * Unbounded(d);
      REQUIRE(product.is_exact());
      REQUIRE(value(product) == rational(a) * rational(b) * rational(c) * rational(d));
      accumulator.add(product);
      exact += value(product);
      if (random.integer(0, 2) == 0) {
        accumulator.add(-product);
        exact -= value(product);
      }
    }
    INFO("trial " << trial);
    check_against(accumulator, exact);
  }
  // The ends of the range: (2^-1074)^4 and DBL_MAX^4 in one sum.
  const double max = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  ea::UnboundedAccumulator ends;
  const auto smallest = Unbounded(tiny) * Unbounded(tiny) * Unbounded(tiny) * Unbounded(tiny);
  const auto largest = Unbounded(max) * Unbounded(max) * Unbounded(max) * Unbounded(-max);
  ends.add(smallest);
  ends.add(largest);
  check_against(ends, value(smallest) + value(largest));
  ends.add(-largest);
  check_against(ends, value(smallest));
}

TEST_CASE("long accumulator: more additions than one carry period", "[special]") {
  // The carries are propagated every 2^28 additions: 2^28 + 3 times -DBL_MAX, then the smallest
  // subnormal, is exact (a word would overflow without the propagation).
  const double max = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  constexpr std::uint64_t count = (std::uint64_t{1} << 28) + 3;
  ea::ExactAccumulator accumulator;
  for (std::uint64_t k = 0; k < count; ++k) accumulator.add(-max);
  accumulator.add(tiny);
  check_against(accumulator, -rational(max) * mpq_class(static_cast<unsigned long>(count)) + rational(tiny));
}
