// Test support: the exact rational values (GMP's mpq_class) of raykit's exact number types, for
// the tests that check them against GMP (tests/expansion_test.cpp, tests/exact/*_test.cpp).
#pragma once

#include <gmpxx.h>

#include <cstddef>

#include "raykit/exact/error_free.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/unbounded_double.hpp"
#include "support/rational.hpp"

namespace raykit_test {

// x 2^exponent, exactly.
inline mpq_class times_power_of_two(mpq_class x, int exponent) {
  if (exponent >= 0) {
    mpq_mul_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<unsigned long>(exponent));
  } else {
    mpq_div_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<unsigned long>(-exponent));
  }
  return x;
}

inline mpq_class unbounded_rational(const raykit::exact_arithmetic::UnboundedDouble& x) {
  return times_power_of_two(rational(x.significand()), x.exponent());
}

template <std::size_t N>
mpq_class value(const raykit::exact_arithmetic::Expansion<N>& e) {
  mpq_class sum = 0;
  for (std::size_t i = 0; i < e.size(); ++i) sum += rational(e[i]);
  return sum;
}

template <std::size_t N>
mpq_class value(const raykit::exact_arithmetic::Expansion<N, raykit::exact_arithmetic::UnboundedDouble>& e) {
  mpq_class sum = 0;
  for (std::size_t i = 0; i < e.size(); ++i) sum += unbounded_rational(e[i]);
  return sum;
}

inline mpq_class value(const raykit::exact_arithmetic::DoubleDouble& x) {
  return rational(x.hi) + rational(x.lo);
}

inline mpq_class value(const raykit::exact_arithmetic::ScaledDoubleDouble& x) {
  return times_power_of_two(value(x.significand), x.exponent);
}

}  // namespace raykit_test
