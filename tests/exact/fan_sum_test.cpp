// Tests of include/raykit/exact/fan_sum.hpp against GMP rationals (mpq_class): the sign of a
// polynomial summed over a fan is exact and its value within the asked tolerance, for random
// vertices (float and double), for sums that cancel exactly (planar polygons, a ray direction in
// their plane, a symmetric bow-tie) or nearly (one vertex moved by an ulp), and for vertices at
// the ends of double's range (the unbounded-exponent stage). The statistics confirm which stage
// decided.
#define RAYKIT_EXACT_STATISTICS
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "raykit/exact/fan_sum.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/vec.hpp"
#include "support/exact_rational.hpp"
#include "support/rational.hpp"

namespace ea = raykit::exact_arithmetic;
namespace polynomials = ea::polynomials;
using raykit::Vec3;
using raykit_test::RandomDoubles;
using raykit_test::rational;
using raykit_test::times_power_of_two;
using raykit_test::value;

namespace {

struct Q3 {
  mpq_class x, y, z;
};
template <class T>
Q3 to_rational(const Vec3<T>& v) {
  return {rational(v.x), rational(v.y), rational(v.z)};
}
Q3 operator-(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
mpq_class dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Q3 cross(const Q3& a, const Q3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The fan triangles' normals n_i = (v_i - v_0) x (v_{i+1} - v_0), exactly.
template <class T>
std::vector<Q3> fan_normals(const std::vector<Vec3<T>>& vertices) {
  std::vector<Q3> normals;
  const Q3 v0 = to_rational(vertices[0]);
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    normals.push_back(cross(to_rational(vertices[i]) - v0, to_rational(vertices[i + 1]) - v0));
  }
  return normals;
}

// The four fan sums of the exact polygon method and their exact values: N_z, N·d, N·(v_0 - o)
// and N·(v_0 - o) - t N·d.
struct Sums {
  mpq_class normal_z, normal_dot, numerator, parameter_compare;
};
template <class T>
Sums exact_sums(const std::vector<Vec3<T>>& vertices, const Vec3<double>& o, const Vec3<double>& d,
                double t) {
  Sums sums{0, 0, 0, 0};
  const Q3 v0_minus_o = to_rational(vertices[0]) - to_rational(o), direction = to_rational(d);
  for (const Q3& n : fan_normals(vertices)) {
    sums.normal_z += n.z;
    sums.normal_dot += dot(n, direction);
    sums.numerator += dot(n, v0_minus_o);
    sums.parameter_compare += dot(n, v0_minus_o) - rational(t) * dot(n, direction);
  }
  return sums;
}

// sign() is exact; value(tolerance) is within the tolerance (exact for a zero sum).
template <class Fan>
void check_fan(Fan fan, const mpq_class& exact, double tolerance) {
  REQUIRE(fan.sign() == sgn(exact));
  const mpq_class got = value(fan.value(tolerance));
  if (exact == 0) {
    REQUIRE(got == 0);
  } else {
    REQUIRE(abs(got - exact) <= rational(tolerance) * abs(exact));
  }
}

template <class T>
void check_all(const std::vector<Vec3<T>>& vertices, const Vec3<double>& o, const Vec3<double>& d,
               double t) {
  const Sums sums = exact_sums(vertices, o, d, t);
  const Vec3<T>* v = vertices.data();
  const std::size_t m = vertices.size();
  const auto normal_z = [](const auto& v0, const auto& vi, const auto& vj) {
    return polynomials::TriangleNormal{}(v0, vi, vj).z;
  };
  for (const double tolerance : {0x1p-30, 0x1p-60}) {
    check_fan(ea::FanSum(v, m, normal_z), sums.normal_z, tolerance);
    check_fan(ea::FanSum(v, m, polynomials::NormalDot{}, d), sums.normal_dot, tolerance);
    check_fan(ea::FanSum(v, m, polynomials::PlaneNumerator{}, o), sums.numerator, tolerance);
    check_fan(ea::FanSum(v, m, polynomials::PlaneParameterCompare{}, o, d, t), sums.parameter_compare,
              tolerance);
  }
}

template <class T>
Vec3<T> random_point(RandomDoubles& random, int min_exponent, int max_exponent) {
  return {static_cast<T>(random.with_exponent(min_exponent, max_exponent)),
          static_cast<T>(random.with_exponent(min_exponent, max_exponent)),
          static_cast<T>(random.with_exponent(min_exponent, max_exponent))};
}

}  // namespace

TEMPLATE_TEST_CASE("fan sum: random fans against GMP", "[oracle]", float, double) {
  using T = TestType;
  RandomDoubles random(661);
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<Vec3<T>> vertices;
    const std::size_t m = 3 + static_cast<std::size_t>(random.integer(0, 30));
    const int low = random.integer(-40, 0), high = low + random.integer(0, 40);
    for (std::size_t i = 0; i < m; ++i) vertices.push_back(random_point<T>(random, low, high));
    const Vec3<double> o = random_point<double>(random, low, high);
    const Vec3<double> d = random_point<double>(random, -5, 5);
    INFO("trial " << trial);
    check_all(vertices, o, d, random.with_exponent(-5, 5));
  }
}

TEMPLATE_TEST_CASE("fan sum: exact and near cancellation", "[oracle]", float, double) {
  using T = TestType;
  RandomDoubles random(662);
  ea::statistics() = {};
  for (int trial = 0; trial < 1000; ++trial) {
    // A polygon in the plane z = c (small dyadic coordinates), a ray direction in that plane
    // (N·d == 0 exactly) and an origin on it (N·(v_0 - o) == 0): every sum but N_z is zero.
    std::vector<Vec3<T>> vertices;
    const std::size_t m = 3 + static_cast<std::size_t>(random.integer(0, 12));
    const T level = static_cast<T>(random.integer(-64, 64)) / 8;
    for (std::size_t i = 0; i < m; ++i) {
      vertices.push_back({static_cast<T>(random.integer(-1000, 1000)) / 16,
                          static_cast<T>(random.integer(-1000, 1000)) / 16, level});
    }
    Vec3<double> o{random.uniform(-10, 10), random.uniform(-10, 10), static_cast<double>(level)};
    const Vec3<double> d{random.uniform(-1, 1), random.uniform(-1, 1), 0};
    INFO("trial " << trial);
    check_all(vertices, o, d, random.uniform(-5, 5));
    // One vertex moved off the plane by an ulp: the sums are tiny and nonzero, and the filter
    // cannot always tell them from zero.
    const std::size_t moved = static_cast<std::size_t>(random.integer(0, static_cast<int>(m) - 1));
    vertices[moved].z = std::nextafter(vertices[moved].z, random.coin() ? T(100) : T(-100));
    o.z = std::nextafter(o.z, random.coin() ? 100.0 : -100.0);
    check_all(vertices, o, d, random.uniform(-5, 5));
  }
  // The symmetric bow-tie: its lobes cancel, N == 0 exactly.
  const std::vector<Vec3<T>> bow_tie{{0, 0, 1}, {2, 2, 1}, {2, 0, 1}, {0, 2, 1}};
  check_all(bow_tie, Vec3<double>{1, 1, 5}, Vec3<double>{0.25, -0.5, -1}, 3);
  CHECK(ea::statistics().exact > 0);  // the exact stage decided some of them
}

TEST_CASE("fan sum: vertices at the ends of double's range", "[oracle]") {
  // DBL_MAX and smallest-subnormal coordinates make the terms overflow or underflow in
  // Expansion<1>; the whole sum is then taken over UnboundedDouble, exactly.
  const double max = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  RandomDoubles random(663);
  ea::statistics() = {};
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec3<double>> vertices;
    const std::size_t m = 3 + static_cast<std::size_t>(random.integer(0, 9));
    for (std::size_t i = 0; i < m; ++i) vertices.push_back(random_point<double>(random, -20, 20));
    const auto extreme = [&] {
      switch (random.integer(0, 3)) {
        case 0: return random.coin() ? max : -max;
        case 1: return random.coin() ? tiny : -tiny;
        case 2: return random.with_exponent(900, 1023);
        default: return std::ldexp(static_cast<double>(random.integer(-50, 50)), -1074);
      }
    };
    for (int k = random.integer(1, 3); k > 0; --k) {
      Vec3<double>& v = vertices[static_cast<std::size_t>(random.integer(0, static_cast<int>(m) - 1))];
      (random.coin() ? v.x : (random.coin() ? v.y : v.z)) = extreme();
    }
    const Vec3<double> o = random_point<double>(random, -20, 20);
    const Vec3<double> d = random_point<double>(random, -5, 5);
    INFO("trial " << trial);
    check_all(vertices, o, d, random.with_exponent(-5, 5));
  }
  CHECK(ea::statistics().unbounded > 0);
}
