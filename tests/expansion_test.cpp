// Tests of include/raykit/exact/{error_free,expansion,filtered,double_double}.hpp against GMP
// rationals (mpq_class): exactness of the error-free transforms and of expansion arithmetic,
// the expansion invariants, the accuracy of to_double_double and estimate, divide_rounded
// within one ulp of the correctly rounded quotient, the double-double sqrt, and Filtered's bound
// always containing the exact value.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/error_free.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/filtered.hpp"
#include "raykit/exact/filtered_double_double.hpp"
#include "support/exact_rational.hpp"
#include "support/rational.hpp"

namespace ea = raykit::exact_arithmetic;
using ea::DoubleDouble;
using ea::Expansion;
using ea::Filtered;
using raykit_test::RandomDoubles;
using raykit_test::rational;
using raykit_test::times_power_of_two;
using raykit_test::unbounded_rational;
using raykit_test::value;

namespace {

// Exponent of the highest and of the lowest set bit of a nonzero finite double.
int highest_bit(double x) { return std::ilogb(x); }
int lowest_bit(double x) {
  int exponent = 0;
  const double mantissa = std::frexp(std::abs(x), &exponent);  // [1/2, 1)
  auto bits = static_cast<std::uint64_t>(std::ldexp(mantissa, 53));
  int trailing = 0;
  while ((bits & 1) == 0) {
    bits >>= 1;
    ++trailing;
  }
  return exponent - 53 + trailing;
}

int highest_bit(const ea::UnboundedDouble& x) { return highest_bit(x.significand()) + x.exponent(); }
int lowest_bit(const ea::UnboundedDouble& x) { return lowest_bit(x.significand()) + x.exponent(); }

template <std::size_t N>
bool is_valid_expansion(const Expansion<N, ea::UnboundedDouble>& e) {
  if (e.size() > N || !e.is_exact()) return false;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double significand = e[i].significand();
    if (significand == 0 || !(std::abs(significand) >= 1 && std::abs(significand) < 2)) return false;
    if (i > 0 && !(lowest_bit(e[i]) > highest_bit(e[i - 1]))) return false;
  }
  return true;
}

// Nonzero components, strictly increasing magnitude, nonoverlapping.
template <std::size_t N>
bool is_valid_expansion(const Expansion<N>& e) {
  if (e.size() > N) return false;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] == 0 || !std::isfinite(e[i])) return false;
    if (i > 0 && !(lowest_bit(e[i]) > highest_bit(e[i - 1]))) return false;
  }
  return true;
}

// A random double of one of several shapes: spread exponents, values near a power of two,
// values with few significant bits (so that sums cancel exactly), and zero.
double random_component(RandomDoubles& random, int min_exponent, int max_exponent) {
  switch (random.integer(0, 5)) {
    case 0:
      return 0.0;
    case 1: {  // 2^k (1 +- 2^-j): near powers of two
      const double base = std::ldexp(1.0, random.integer(min_exponent, max_exponent));
      const double near = base * (1 + (random.coin() ? 1 : -1) * std::ldexp(1.0, -random.integer(1, 60)));
      return random.coin() ? near : -near;
    }
    case 2: {  // few significant bits
      const double small_integer = random.integer(-15, 15);
      return std::ldexp(small_integer, random.integer(min_exponent, max_exponent));
    }
    default:
      return random.with_exponent(min_exponent, max_exponent);
  }
}

// A random expansion of capacity N (a power of two), the sum of N random doubles, and its
// value.
template <std::size_t N>
std::pair<Expansion<N>, mpq_class> random_expansion(RandomDoubles& random, int min_exponent,
                                                    int max_exponent) {
  if constexpr (N == 1) {
    const double x = random_component(random, min_exponent, max_exponent);
    return {Expansion<1>(x), rational(x)};
  } else {
    auto [low, low_value] = random_expansion<N / 2>(random, min_exponent, max_exponent);
    auto [high, high_value] = random_expansion<N / 2>(random, min_exponent, max_exponent);
    if (random.integer(0, 3) == 0) {
      // heavy cancellation: low minus a double within an ulp of it
      const double near = low.estimate();
      return {low + Expansion<N / 2>(-near), low_value - rational(near)};
    }
    return {low + high, low_value + high_value};
  }
}

template <std::size_t N>
Expansion<N> make_expansion(RandomDoubles& random, int min_exponent, int max_exponent) {
  auto [e, e_value] = random_expansion<N>(random, min_exponent, max_exponent);
  REQUIRE(value(e) == e_value);
  return e;
}

}  // namespace

TEST_CASE("error-free transforms are exact", "[unit]") {
  RandomDoubles random(1);
  for (int i = 0; i < 200000; ++i) {
    // Sums: any exponents, subnormals included (sums never lose bits to underflow).
    const int range = random.integer(0, 2);
    const int low = range == 0 ? -1074 : (range == 1 ? -100 : -1000);
    const int high = range == 0 ? -1000 : (range == 1 ? 100 : 1000);
    const double a = random_component(random, low, high);
    const double b = random_component(random, low, high);
    const DoubleDouble sum = ea::two_sum(a, b);
    REQUIRE(sum.hi == a + b);
    REQUIRE(value(sum) == rational(a) + rational(b));
    const DoubleDouble difference = ea::two_diff(a, b);
    REQUIRE(difference.hi == a - b);
    REQUIRE(value(difference) == rational(a) - rational(b));
    const double big = std::abs(a) >= std::abs(b) ? a : b;
    const double small = std::abs(a) >= std::abs(b) ? b : a;
    const DoubleDouble fast = ea::fast_two_sum(big, small);
    REQUIRE(fast.hi == big + small);
    REQUIRE(value(fast) == rational(a) + rational(b));
    // Products: inside the exact range (|x| >= 2^-485 keeps the error representable).
    const double c = random_component(random, -480, 480);
    const double d = random_component(random, -480, 480);
    const DoubleDouble product = ea::two_product(c, d);
    REQUIRE(product.hi == c * d);
    REQUIRE(value(product) == rational(c) * rational(d));
    if (product.hi != 0) REQUIRE(std::abs(product.lo) <= std::ldexp(std::abs(product.hi), -53));
  }
}

TEST_CASE("expansion basics", "[unit]") {
  const Expansion<1> zero(0.0);
  CHECK(zero.size() == 0);
  CHECK(zero.sign() == 0);
  CHECK(Expansion<3>().sign() == 0);
  const Expansion<1> three(3.0);
  CHECK(three.sign() == 1);
  CHECK((-three).sign() == -1);
  const Expansion<2> widened = three;
  CHECK(widened.size() == 1);
  CHECK(widened[0] == 3.0);
  // (1 + 2^-60) - 1 == 2^-60, exactly, in two components' worth of cancellation
  const auto tiny = (Expansion<1>(1.0) + Expansion<1>(0x1p-60)) - Expansion<1>(1.0);
  REQUIRE(tiny.size() == 1);
  CHECK(tiny[0] == 0x1p-60);
  // (x + y)(x - y) - (x^2 - y^2) == 0 exactly for x = 1 + 2^-52, y = 2^-60
  const Expansion<1> x(1 + 0x1p-52);
  const Expansion<1> y(0x1p-60);
  const auto zero_result = (x + y) * (x - y) - (x * x - y * y);
  CHECK(zero_result.size() == 0);
  CHECK(zero_result.sign() == 0);
  CHECK(zero_result.to_double_double().hi == 0);
  // double operands
  const auto mixed = 2.0 * (x + 1.0) - 4.0;  // 2 (2 + 2^-52) - 4 = 2^-51
  CHECK(mixed.estimate() == 0x1p-51);
  CHECK((1.0 - x).estimate() == -0x1p-52);
  CHECK((x * 3.0).estimate() == 3 * (1 + 0x1p-52));
  // capacities grow as documented
  static_assert(decltype(x + y)::capacity == 2);
  static_assert(decltype((x + y) * (x - y))::capacity == 8);
  static_assert(decltype((x + y) * 2.0)::capacity == 4);
  // a non-finite component is reported
  CHECK_FALSE(Expansion<1>(INFINITY).is_exact());
  CHECK_FALSE((Expansion<1>(1e300) * Expansion<1>(1e300)).is_exact());
  CHECK((Expansion<1>(1e150) * Expansion<1>(1e150)).is_exact());
}

TEST_CASE("expansion sums and products and signs agree with GMP", "[oracle]") {
  RandomDoubles random(2);
  struct Family {
    const char* name;
    int min_exponent, max_exponent;
  };
  // generic; the oracle's 1e-20 .. 1e20 (2^-66 .. 2^66); the widest exact ranges for degree 4
  // (the squares below: 4 (216 + 52) <= 1074, 2^250 keeps 2^1000-ish away from overflow) and for
  // degree 2 (2 (485 + 52) <= 1074; squares not checked there).
  const Family families[] = {{"generic", -30, 30},
                             {"1e-20..1e20", -66, 66},
                             {"degree-4 range", -216, 240},
                             {"degree-2 range", -485, 480}};
  long checked = 0;
  for (const Family& family : families) {
    INFO(family.name);
    for (int i = 0; i < 6000; ++i) {
      const auto e = make_expansion<8>(random, family.min_exponent, family.max_exponent);
      const auto f = make_expansion<4>(random, family.min_exponent, family.max_exponent);
      REQUIRE(is_valid_expansion(e));
      REQUIRE(is_valid_expansion(f));
      const mpq_class ev = value(e);
      const mpq_class fv = value(f);
      const auto sum = e + f;
      const auto difference = f - e;
      const auto product = e * f;
      const double top_of_f = f.size() > 0 ? f[f.size() - 1] : 0.0;
      const auto scaled = e * top_of_f;
      const bool degree_4_exact = family.min_exponent >= -216;
      const auto square = product * product;  // degree 4 in the components
      REQUIRE(is_valid_expansion(sum));
      REQUIRE(is_valid_expansion(difference));
      REQUIRE(is_valid_expansion(product));
      REQUIRE(is_valid_expansion(scaled));
      if (degree_4_exact) REQUIRE(is_valid_expansion(square));
      REQUIRE(value(sum) == ev + fv);
      REQUIRE(value(difference) == fv - ev);
      REQUIRE(value(product) == ev * fv);
      REQUIRE(value(scaled) == ev * rational(top_of_f));
      const mpq_class pv = ev * fv;
      if (degree_4_exact) REQUIRE(value(square) == pv * pv);
      REQUIRE(sum.sign() == sgn(ev + fv));
      REQUIRE(difference.sign() == sgn(fv - ev));
      REQUIRE(product.sign() == sgn(pv));
      // an exactly zero polynomial: (e + f)(e - f) - (e e - f f)
      const auto zero = sum * (e - f) - (e * e - f * f);
      REQUIRE(zero.size() == 0);
      REQUIRE(zero.sign() == 0);
      // compress keeps the value and the invariants
      const auto compressed = product.compressed();
      REQUIRE(is_valid_expansion(compressed));
      REQUIRE(value(compressed) == pv);
      REQUIRE(compressed.size() <= product.size());
      auto in_place = product;
      in_place.compress();
      REQUIRE(in_place.size() == compressed.size());
      checked += 8;
    }
  }
  // Near-cancellation with spread components: (1 + 2^-k) products minus their rounded value.
  for (int i = 0; i < 20000; ++i) {
    const double a = 1 + std::ldexp(1.0, -random.integer(1, 52));
    const double b = 1 - std::ldexp(1.0, -random.integer(1, 53));
    const double c = std::ldexp(random.uniform(1, 2), random.integer(-66, 66));
    const auto exact = Expansion<1>(a) * Expansion<1>(b) * Expansion<1>(c) - (a * b * c);
    REQUIRE(is_valid_expansion(exact));
    REQUIRE(value(exact) == rational(a) * rational(b) * rational(c) - rational(a * b * c));
    REQUIRE(exact.sign() == sgn(value(exact)));
    ++checked;
  }
  INFO("checked " << checked);
  CHECK(checked > 100000);
}

TEST_CASE("to_double_double and estimate are accurate", "[oracle]") {
  RandomDoubles random(3);
  const mpq_class bound = mpq_class(1) / (mpz_class(1) << 104) * (1 + mpq_class(1) / (mpz_class(1) << 50));
  long cases = 0;
  auto check = [&](const auto& e) {
    const mpq_class exact = value(e);
    const DoubleDouble dd = e.to_double_double();
    if (exact == 0) {
      REQUIRE(dd.hi == 0);
      REQUIRE(dd.lo == 0);
      REQUIRE(e.estimate() == 0);
      return;
    }
    REQUIRE(abs(value(dd) - exact) <= bound * abs(exact));
    REQUIRE(dd.hi == dd.hi + dd.lo);
    REQUIRE(std::abs(dd.lo) <= std::ldexp(1.0, std::ilogb(dd.hi) - 53));
    // estimate: faithful (one of the two doubles around the exact value)
    const double estimate = e.estimate();
    const mpq_class estimate_value = rational(estimate);
    if (estimate_value != exact) {
      const double toward = estimate_value < exact ? INFINITY : -INFINITY;
      const mpq_class other = rational(std::nextafter(estimate, toward));
      REQUIRE(((estimate_value < exact) == (exact < other)));
    }
    ++cases;
  };
  for (int i = 0; i < 20000; ++i) {
    check(make_expansion<16>(random, -66, 66));
    const auto e = make_expansion<4>(random, -300, 300);
    check(e * e * e);
  }
  // Adversarial: the top component almost cancelled by the next one.
  for (int i = 0; i < 20000; ++i) {
    const int k = random.integer(-500, 500);
    const double top = std::ldexp(1.0, k);
    const double next = -std::ldexp(1.0 - std::ldexp(1.0, -random.integer(1, 52)), k - 1) * 2;
    const double tail = std::ldexp(random.uniform(-1, 1), k - 60 - random.integer(0, 100));
    check(Expansion<1>(top) + Expansion<1>(next) + Expansion<1>(tail));
    check((Expansion<1>(top) + Expansion<1>(next)) * (Expansion<1>(top) + Expansion<1>(tail)));
  }
  CHECK(cases > 50000);
}

TEST_CASE("divide_rounded is within one ulp of the correctly rounded quotient", "[oracle]") {
  RandomDoubles random(4);
  long double_cases = 0, double_exact = 0, float_cases = 0, float_exact = 0;
  auto check = [&](const DoubleDouble& n, const DoubleDouble& d) {
    if (value(d) == 0) return;
    const mpq_class q = value(n) / value(d);
    const double got_double = ea::divide_rounded<double>(n, d);
    const double want_double = raykit_test::correctly_rounded<double>(q);
    INFO(std::hexfloat << n.hi << " + " << n.lo << " / " << d.hi << " + " << d.lo);
    REQUIRE(raykit_test::ulp_steps(got_double, want_double) <= 1);
    ++double_cases;
    double_exact += got_double == want_double;
    const float got_float = ea::divide_rounded<float>(n, d);
    const float want_float = raykit_test::correctly_rounded<float>(q);
    REQUIRE(raykit_test::ulp_steps(got_float, want_float) <= 1);
    ++float_cases;
    float_exact += got_float == want_float;
  };
  for (int i = 0; i < 100000; ++i) {
    const auto n = make_expansion<4>(random, -60, 60).to_double_double();
    const auto d = make_expansion<4>(random, -60, 60).to_double_double();
    check(n, d);
    // raw (unnormalised) double-doubles and plain doubles
    check({random.with_exponent(-200, 200), random.with_exponent(-260, 140)},
          {random.with_exponent(-200, 200), 0.0});
  }
  // Float midpoints: q exactly halfway between two floats, nudged by a tiny lo.
  for (int i = 0; i < 20000; ++i) {
    const float f = static_cast<float>(random.with_exponent(-120, 120));
    const double midpoint = (static_cast<double>(f) + static_cast<double>(std::nextafter(f, INFINITY))) / 2;
    const double nudge = random.integer(-1, 1) * std::ldexp(std::abs(midpoint), -80);
    const double divisor = std::ldexp(1.0, random.integer(-10, 10));
    check({midpoint * divisor, nudge * divisor}, {divisor, 0.0});
    check({-midpoint * divisor, nudge * divisor}, {divisor, 0.0});
  }
  // Double midpoints / near-halfway quotients: n = d * (x + ulp/2) exactly in double-double.
  for (int i = 0; i < 20000; ++i) {
    const double x = random.with_exponent(-100, 100);
    const double half_ulp = std::ldexp(1.0, std::ilogb(x) - 53);
    const DoubleDouble n = ea::two_sum(x, half_ulp * (random.integer(0, 2) == 0 ? 1 : 1 + 0x1p-40));
    check(n, {1.0, 0.0});
    check(n, {2.0, random.integer(-1, 1) * 0x1p-70});
  }
  // Results near the ends of float's and double's ranges.
  for (int i = 0; i < 20000; ++i) {
    const double n = random.with_exponent(-1000, 1000);
    const double d = random.with_exponent(-1000, 1000);
    check({n, n * 0x1p-60}, {d, 0.0});
    const double near_float_max = std::ldexp(random.uniform(1.99, 2.0), 127);
    check({near_float_max, random.uniform(-1, 1) * 0x1p70}, {1.0, 0.0});
    const double near_float_tiny = std::ldexp(random.uniform(1, 2), random.integer(-152, -120));
    check({near_float_tiny, 0}, {1.0, random.uniform(-1, 1) * 0x1p-60});
  }
  // Special values.
  CHECK(ea::divide_rounded<double>({0, 0}, {3, 0}) == 0);
  CHECK(std::isinf(ea::divide_rounded<double>({1, 0}, {0, 0})));
  CHECK(std::isnan(ea::divide_rounded<float>({0, 0}, {0, 0})));
  CHECK(ea::divide_rounded<float>({1e300, 0}, {1, 0}) == INFINITY);
  CHECK(ea::divide_rounded<double>({1e300, 0}, {1e-300, 0}) == INFINITY);
  CHECK(ea::divide_rounded<double>({1e-300, 0}, {1e300, 0}) == 0);
  CHECK(ea::divide_rounded<double>({1, 0}, {3, 0}) == 1.0 / 3);
  CHECK(ea::divide_rounded<float>({1, 0}, {3, 0}) == 1.0f / 3);
  INFO("double: " << double_exact << " / " << double_cases << " correctly rounded; float: "
                  << float_exact << " / " << float_cases);
  CHECK(double_exact >= double_cases - double_cases / 1000);
  CHECK(float_exact >= float_cases - float_cases / 1000);
}

TEST_CASE("Filtered bounds always contain the exact value", "[oracle]") {
  RandomDoubles random(5);
  long decided = 0, undecided = 0, programs = 0;
  for (int program = 0; program < 20000; ++program) {
    // A random straight-line program over a pool of inputs; products limited to degree 8.
    struct Entry {
      Filtered approximate;
      mpq_class exact;
      int degree;
    };
    std::vector<Entry> pool;
    const int scale = random.integer(0, 3);
    const int low = scale == 0 ? -30 : (scale == 1 ? -66 : (scale == 2 ? -600 : -1074));
    const int high = scale == 0 ? 30 : (scale == 1 ? 66 : (scale == 2 ? -400 : -900));
    for (int i = 0; i < 6; ++i) {
      const double x = random_component(random, low, high);
      pool.push_back({Filtered(x), rational(x), 1});
    }
    // Near-degenerate pairs: y == x * (1 + tiny) so that x - y cancels.
    const double x = pool[0].approximate.value();
    const double y = std::nextafter(x, random.coin() ? INFINITY : -INFINITY);
    pool.push_back({Filtered(y), rational(y), 1});
    for (int step = 0; step < 24; ++step) {
      const Entry& p = pool[static_cast<std::size_t>(random.integer(0, static_cast<int>(pool.size()) - 1))];
      const Entry& q = pool[static_cast<std::size_t>(random.integer(0, static_cast<int>(pool.size()) - 1))];
      const int op = random.integer(0, 3);
      Entry next{Filtered(0.0), 0, 0};
      if (op == 0) {
        next = {p.approximate + q.approximate, p.exact + q.exact, std::max(p.degree, q.degree)};
      } else if (op == 1) {
        next = {p.approximate - q.approximate, p.exact - q.exact, std::max(p.degree, q.degree)};
      } else if (op == 2 && p.degree + q.degree <= 8) {
        next = {p.approximate * q.approximate, p.exact * q.exact, p.degree + q.degree};
      } else {
        next = {-p.approximate, -p.exact, p.degree};
      }
      const double v = next.approximate.value();
      const double e = next.approximate.error();
      if (std::isfinite(v) && std::isfinite(e)) {
        REQUIRE(e >= 0);
        REQUIRE(abs(next.exact - rational(v)) <= rational(e));
      }
      const auto sign = next.approximate.certain_sign();
      if (sign) {
        REQUIRE(*sign == sgn(next.exact));
        ++decided;
      } else {
        ++undecided;
      }
      pool.push_back(std::move(next));
    }
    ++programs;
  }
  // Near-degenerate 2x2 determinants a b - c d with c d within a few ulps of a b.
  for (int i = 0; i < 100000; ++i) {
    const double a = random.with_exponent(-66, 66);
    const double b = random.with_exponent(-66, 66);
    const double c = random.with_exponent(-66, 66);
    double d = a * b / c;
    for (int k = random.integer(-3, 3); k != 0; k += k > 0 ? -1 : 1) d = std::nextafter(d, k > 0 ? INFINITY : -INFINITY);
    const Filtered determinant = Filtered(a) * Filtered(b) - Filtered(c) * Filtered(d);
    const mpq_class exact = rational(a) * rational(b) - rational(c) * rational(d);
    REQUIRE(abs(exact - rational(determinant.value())) <= rational(determinant.error()));
    const auto sign = determinant.certain_sign();
    if (sign) REQUIRE(*sign == sgn(exact));
  }
  // Exact zeros stay decided: (x - x) * y and 0 * y with exact inputs.
  CHECK((Filtered(3.0) * Filtered(0.0)).certain_sign() == 0);
  CHECK((Filtered(0.0) * Filtered(1e-310)).certain_sign() == 0);
  CHECK(((Filtered(1.5) - Filtered(1.5)) * Filtered(7)).certain_sign() == 0);  // exact difference
  CHECK((Filtered(1.0) + Filtered(0x1p-60)).certain_sign() == 1);
  CHECK((Filtered(INFINITY) - Filtered(1)).certain_sign() == std::nullopt);
  CHECK((Filtered(1e300) * Filtered(1e300) - Filtered(1)).certain_sign() == std::nullopt);
  INFO("decided " << decided << ", undecided " << undecided);
  CHECK(decided > undecided);
  CHECK(programs == 20000);
}

TEST_CASE("expansions flag possible underflow or overflow and unbounded components are exact everywhere", "[oracle]") {
  // Flags: a product below 2^-968 may have lost bits; overflow is non-finite.
  const auto tiny_square = Expansion<1>(0x1.0000000000001p-540) * Expansion<1>(0x1.0000000000001p-540);
  CHECK_FALSE(tiny_square.is_exact());
  CHECK((Expansion<1>(0x1p-400) * Expansion<1>(0x1p-500)).is_exact());
  CHECK_FALSE((Expansion<1>(1e200) * Expansion<1>(1e200)).is_exact());
  CHECK_FALSE((Expansion<1>(1e200) * Expansion<1>(1e200) - Expansion<1>(1e300)).is_exact());
  // The unbounded type: exact for any finite doubles, degree 4, subnormals and 1e300 mixed.
  using U = ea::UnboundedDouble;
  RandomDoubles random(6);
  long checked = 0;
  for (int i = 0; i < 20000; ++i) {
    std::array<double, 8> x{};
    for (double& component : x) {
      switch (random.integer(0, 4)) {
        case 0: component = random.with_exponent(-1074, -1023) ; break;  // subnormal range (rounded by ldexp)
        case 1: component = random.with_exponent(900, 1023); break;
        case 2: component = 0; break;
        default: component = random.with_exponent(-1074, 1023);
      }
    }
    const Expansion<1, U> a(x[0]), b(x[1]), c(x[2]), d(x[3]), e(x[4]), f(x[5]), g(x[6]), h(x[7]);
    const mpq_class qa = rational(x[0]), qb = rational(x[1]), qc = rational(x[2]), qd = rational(x[3]),
                    qe = rational(x[4]), qf = rational(x[5]), qg = rational(x[6]), qh = rational(x[7]);
    const auto left = (a * b - c * d) * (e + f);
    const auto right = (g - h) * (a - e) * (b * c);
    const auto total = left * (g + h) - right;
    const mpq_class total_value = (qa * qb - qc * qd) * (qe + qf) * (qg + qh) - (qg - qh) * (qa - qe) * (qb * qc);
    REQUIRE(is_valid_expansion(left));
    REQUIRE(is_valid_expansion(right));
    REQUIRE(is_valid_expansion(total));
    REQUIRE(value(total) == total_value);
    REQUIRE(total.sign() == sgn(total_value));
    const auto zero = (a + b) * (a - b) - (a * a - b * b);
    REQUIRE(zero.size() == 0);
    // to_double_double where the value is in double's normal range
    const DoubleDouble dd = total.to_double_double();
    if (total_value != 0 && abs(total_value) > rational(0x1p-960) && abs(total_value) < rational(0x1p1000)) {
      const mpq_class bound = mpq_class(1) / (mpz_class(1) << 103);
      REQUIRE(abs(value(dd) - total_value) <= bound * abs(total_value));
    }
    ++checked;
  }
  CHECK(checked == 20000);
}

TEST_CASE("FilteredDoubleDouble bounds always contain the exact value and are tight", "[oracle]") {
  using ea::FilteredDoubleDouble;
  RandomDoubles random(8);
  long tight = 0, finite = 0;
  for (int program = 0; program < 20000; ++program) {
    struct Entry {
      FilteredDoubleDouble approximate;
      mpq_class exact;
      int degree;
    };
    std::vector<Entry> pool;
    const int scale = random.integer(0, 3);
    const int low = scale == 0 ? -30 : (scale == 1 ? -66 : (scale == 2 ? -600 : -1074));
    const int high = scale == 0 ? 30 : (scale == 1 ? 66 : (scale == 2 ? -400 : -900));
    for (int i = 0; i < 6; ++i) {
      const double x = random_component(random, low, high);
      pool.push_back({FilteredDoubleDouble(x), rational(x), 1});
    }
    const double x = pool[0].approximate.value().hi;
    pool.push_back({FilteredDoubleDouble(std::nextafter(x, INFINITY)), rational(std::nextafter(x, INFINITY)), 1});
    for (int step = 0; step < 24; ++step) {
      const Entry& p = pool[static_cast<std::size_t>(random.integer(0, static_cast<int>(pool.size()) - 1))];
      const Entry& q = pool[static_cast<std::size_t>(random.integer(0, static_cast<int>(pool.size()) - 1))];
      const int op = random.integer(0, 3);
      Entry next{FilteredDoubleDouble(0.0), 0, 0};
      if (op == 0) {
        next = {p.approximate + q.approximate, p.exact + q.exact, std::max(p.degree, q.degree)};
      } else if (op == 1) {
        next = {p.approximate - q.approximate, p.exact - q.exact, std::max(p.degree, q.degree)};
      } else if (op == 2 && p.degree + q.degree <= 8) {
        next = {p.approximate * q.approximate, p.exact * q.exact, p.degree + q.degree};
      } else {
        next = {-p.approximate, -p.exact, p.degree};
      }
      const DoubleDouble v = next.approximate.value();
      const double e = next.approximate.error();
      if (std::isfinite(v.hi) && std::isfinite(v.lo) && std::isfinite(e)) {
        REQUIRE(e >= 0);
        REQUIRE(abs(next.exact - value(v)) <= rational(e));
        ++finite;
        if (const auto sign = next.approximate.certain_sign()) REQUIRE(*sign == sgn(next.exact));
        // relative accuracy of the bound itself where the value is ordinary
        if (next.exact != 0 && abs(next.exact) > rational(0x1p-900) &&
            rational(e) <= abs(next.exact) * rational(0x1p-90)) {
          ++tight;
        }
      }
      pool.push_back(std::move(next));
    }
  }
  INFO(tight << " of " << finite << " values with a bound below 2^-90 relative");
  CHECK(tight > finite / 4);
  // Exact operations keep bound 0.
  CHECK((FilteredDoubleDouble(1.5) - FilteredDoubleDouble(0x1p-80)).error() == 0);
  CHECK((FilteredDoubleDouble(0.0) * FilteredDoubleDouble(3.0)).error() == 0);
}

namespace {

// A double of any magnitude: subnormal, tiny, ordinary or huge.
double any_magnitude(RandomDoubles& random) {
  switch (random.integer(0, 3)) {
    case 0: return std::ldexp(random.uniform(-1, 1), -1022) * std::ldexp(1.0, -random.integer(0, 52));
    case 1: return random.with_exponent(-1022, -900);
    case 2: return random.with_exponent(-20, 20);
    default: return random.with_exponent(900, 1023);
  }
}

// a b c - d e f over unbounded-exponent components: values far outside double's range.
Expansion<16, ea::UnboundedDouble> any_magnitude_polynomial(RandomDoubles& random) {
  using E = Expansion<1, ea::UnboundedDouble>;
  std::array<double, 6> x{};
  for (double& xi : x) xi = any_magnitude(random);
  return E(x[0]) * E(x[1]) * E(x[2]) - E(x[3]) * E(x[4]) * E(x[5]);
}

}  // namespace

TEST_CASE("scaled values: to_scaled_double_double, divide_rounded and like_signed_sum at any magnitude",
          "[oracle]") {
  RandomDoubles random(11);
  const mpq_class relative_2_103 = times_power_of_two(mpq_class(1), -103);
  long quotients = 0, correctly_rounded_double = 0, correctly_rounded_float = 0;
  for (int i = 0; i < 30000; ++i) {
    const auto n_exact = any_magnitude_polynomial(random);
    const auto d_exact = any_magnitude_polynomial(random);
    const mpq_class n = value(n_exact), d = value(d_exact);
    const ea::ScaledDoubleDouble n_scaled = n_exact.to_scaled_double_double();
    const ea::ScaledDoubleDouble d_scaled = d_exact.to_scaled_double_double();
    REQUIRE(abs(value(n_scaled) - n) <= relative_2_103 * abs(n));
    REQUIRE(abs(value(d_scaled) - d) <= relative_2_103 * abs(d));
    if (d == 0) continue;
    const mpq_class q = value(n_scaled) / value(d_scaled);
    INFO(std::hexfloat << n_scaled.significand.hi << " + " << n_scaled.significand.lo << " * 2^"
                       << n_scaled.exponent << " / " << d_scaled.significand.hi << " + "
                       << d_scaled.significand.lo << " * 2^" << d_scaled.exponent);
    const double got_double = ea::divide_rounded<double>(n_scaled, d_scaled);
    const double want_double = raykit_test::correctly_rounded<double>(q);
    REQUIRE(raykit_test::ulp_steps(got_double, want_double) <= 1);
    const float got_float = ea::divide_rounded<float>(n_scaled, d_scaled);
    const float want_float = raykit_test::correctly_rounded<float>(q);
    REQUIRE(raykit_test::ulp_steps(got_float, want_float) <= 1);
    ++quotients;
    correctly_rounded_double += got_double == want_double;
    correctly_rounded_float += got_float == want_float;
    // Like-signed sums of terms with unrelated exponents (zeros included).
    const auto term = [&](const ea::ScaledDoubleDouble& x) {
      if (random.integer(0, 5) == 0) return ea::ScaledDoubleDouble{{0, 0}, 0};
      return x.significand.hi < 0 ? ea::ScaledDoubleDouble{{-x.significand.hi, -x.significand.lo}, x.exponent} : x;
    };
    const ea::ScaledDoubleDouble x = term(n_scaled), y = term(d_scaled),
                                 z = term({{random.with_exponent(-2, 2), 0}, random.integer(-3000, 3000)});
    const mpq_class exact_sum = value(x) + value(y) + value(z);
    REQUIRE(abs(value(ea::like_signed_sum(x, y, z)) - exact_sum) <=
            times_power_of_two(abs(exact_sum), -99));
  }
  INFO("double: " << correctly_rounded_double << " / " << quotients << ", float: "
                  << correctly_rounded_float << " / " << quotients << " correctly rounded");
  CHECK(correctly_rounded_double >= quotients - quotients / 1000);
  CHECK(correctly_rounded_float >= quotients - quotients / 1000);

  // Subnormal results exactly at, or nudged off, a midpoint of the subnormal grid: one rounding
  // (ties to even), never a double rounding through a 53-bit intermediate.
  for (int i = 0; i < 20000; ++i) {
    const double odd = 2.0 * random.integer(0, 1 << 30) + 1;  // (odd / 2) * 2^-1074: a midpoint
    const int extra = random.integer(0, 40);                   // the same, with a wider significand
    const double nudge = random.integer(-1, 1) * std::ldexp(odd, -70);
    const ea::ScaledDoubleDouble n{ea::two_sum(std::ldexp(odd, extra), std::ldexp(nudge, extra)), -1075 - extra};
    const ea::ScaledDoubleDouble d{{std::ldexp(1.0, random.integer(-3, 3)), 0}, random.integer(-5, 5)};
    const mpq_class q = value(n) / value(d);
    REQUIRE(ea::divide_rounded<double>(n, d) == raykit_test::correctly_rounded<double>(q));
  }
  // Overflow and the ends of the ranges.
  CHECK(ea::divide_rounded<double>(ea::ScaledDoubleDouble{{1.5, 0}, 1023}, {{0.5, 0}, -2}) == INFINITY);
  CHECK(ea::divide_rounded<double>(ea::ScaledDoubleDouble{{-1.5, 0}, -1000}, {{1, 0}, 100}) == -0.0);
  CHECK(ea::divide_rounded<double>(ea::ScaledDoubleDouble{{1, 0}, -1074}, {{1, 0}, 0}) == 0x1p-1074);
  CHECK(ea::divide_rounded<double>(ea::ScaledDoubleDouble{{1, 0}, -1075}, {{1, 0}, 0}) == 0);
  CHECK(ea::divide_rounded<double>(ea::ScaledDoubleDouble{{1, 0x1p-60}, -1075}, {{1, 0}, 0}) == 0x1p-1074);
  CHECK(ea::divide_rounded<float>(ea::ScaledDoubleDouble{{1, 0}, 5000}, {{3, 0}, 4000}) == INFINITY);
  CHECK(ea::divide_rounded<float>(ea::ScaledDoubleDouble{{1, 0}, -5000}, {{3, 0}, -4990}) ==
        static_cast<float>(std::ldexp(1.0 / 3, -10)));
  CHECK(ea::to_double_double(ea::ScaledDoubleDouble{{1.5, 0}, -1074}).hi == 0x1p-1073);
  CHECK(ea::to_double_double(ea::ScaledDoubleDouble{{1.5, 0}, 1024}).hi == INFINITY);
}

// sqrt of a double-double (used for the sphere's exact roots): (s.hi + s.lo)^2 within relative
// 2^-98 of x (a relative error of about 2^-100 in s), s normalised, at any magnitude through the
// scaled form; zero and negative operands give 0.
TEST_CASE("double-double sqrt is accurate at any magnitude", "[oracle]") {
  RandomDoubles random(17);
  for (int i = 0; i < 20000; ++i) {
    const double hi = std::abs(random.with_exponent(-900, 1000));  // s^2 exact above 2^-970
    const double lo = std::ldexp(random.uniform(-0.5, 0.5), std::ilogb(hi) - 52);
    const DoubleDouble x = ea::two_sum(hi, lo);
    const DoubleDouble s = ea::sqrt(x);
    INFO(std::hexfloat << x.hi << " + " << x.lo);
    REQUIRE(s.hi == s.hi + s.lo);
    REQUIRE(abs(value(s) * value(s) - value(x)) <= times_power_of_two(value(x), -98));
    const int exponent = random.integer(-4000, 4000);
    const ea::ScaledDoubleDouble scaled = ea::sqrt(ea::ScaledDoubleDouble{x, exponent});
    const mpq_class square = times_power_of_two(value(scaled.significand) * value(scaled.significand),
                                                2 * scaled.exponent);
    const mpq_class operand = times_power_of_two(value(x), exponent);
    REQUIRE(abs(square - operand) <= times_power_of_two(operand, -98));
  }
  CHECK(ea::sqrt(DoubleDouble{0, 0}).hi == 0);
  CHECK(ea::sqrt(DoubleDouble{-1, 0}).hi == 0);
  CHECK(ea::sqrt(ea::ScaledDoubleDouble{{-4, 0}, 10}).significand.hi == 0);
  CHECK(value(ea::sqrt(DoubleDouble{4, 0})) == 2);
  const ea::ScaledDoubleDouble root = ea::sqrt(ea::ScaledDoubleDouble{{0.5, 0}, 3});  // sqrt(4)
  CHECK(times_power_of_two(value(root.significand), root.exponent) == 2);
}
