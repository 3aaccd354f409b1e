// Tests for include/raykit/sphere/naive.hpp: the seed's textbook quadratic, its accuracy on the
// well-conditioned families, and the families where it fails (far spheres, the silhouette
// sweep, overflow). The worked examples it shares with every method: tests/sphere_test.cpp.
#include <cmath>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/sphere/naive.hpp"
#include "sphere/support.hpp"

namespace {

using namespace raykit_test;

// The asserted bounds (ulps of T) are the measured worst cases rounded up to a power of two.
// Measured on these seeds (worst / median, ulp; float, double):
//   origin 2-10 r outside, closest approach <= 0.9 r:   33 / 2.6,    40 / 2.7
//   origin inside (within 0.9 r of the centre):          7.0 / 0.51, 9.9 / 0.50
//   far sphere, D/r up to 1e3 (float) / 1e6 (double):   2300 / 36,   2.0e6 / 1100
// Ten times as many cases with five other seeds reached 53 (outside) and 15 (inside).
constexpr long double naive_outside_bound = 64;
constexpr long double naive_inside_bound = 32;

}  // namespace

TEMPLATE_TEST_CASE("sphere naive: accuracy on well-conditioned hits", "[accuracy]", float, double) {
  using T = TestType;
  check_well_conditioned<T>(raykit::naive, "naive", naive_outside_bound, naive_inside_bound);
}

// The far family shows the collapse: naive's worst error grows like D/r, far beyond stable's
// bound (tests/sphere/stable_test.cpp).
TEMPLATE_TEST_CASE("sphere naive: accuracy on far spheres collapses", "[accuracy]", float, double) {
  using T = TestType;
  FarErrors far = far_errors<T>(raykit::naive, false);
  WARN("naive far spheres, " << type_name<T>() << ", D/r in [10, " << double(far_ratio<T>)
                             << "], " << far_cases << " cases: worst " << double(far.errors.worst())
                             << " ulp, median " << double(far.errors.median()) << ", " << far.misses
                             << " misses");
  CHECK(far.errors.worst() > far_ratio<T> / 4);
}

// The sweep can fail: naive is right where its eps (D/r)^2 error is far inside the band
// (D/r = 10) and wrong at the largest ratio (measured: float 1 in 2e4 wrong at D/r = 1e2 and
// about 4% at 1e3; double none up to 1e6, 41% at 1e8, half at 1e10).
TEMPLATE_TEST_CASE("sphere naive: far/small sphere sweep fails at the largest ratio", "[sweep]",
                   float, double) {
  using T = TestType;
  const std::vector<long double> ratios = sweep_ratios<T>();
  std::vector<SweepResult> results;
  std::uint64_t seed = sweep_seed;
  for (const long double ratio : ratios) {
    const SweepResult result = sweep<T>(ratio, seed++, raykit::naive);
    CAPTURE(double(ratio), result.counted, result.wrong);
    CHECK(result.counted >= 1990);
    results.push_back(result);
  }
  CAPTURE(results.front().wrong, results.back().counted, results.back().wrong);
  CHECK(results.front().wrong == 0);
  CHECK(results.back().wrong > 0);
}

// Beyond the representable range naive reports a miss, never a spurious hit (the cases of
// "sphere stable: overflow is a miss", tests/sphere/stable_test.cpp).
TEMPLATE_TEST_CASE("sphere naive: overflow is a miss", "[special]", float, double) {
  using T = TestType;
  const T s = std::ldexp(T(1), std::is_same_v<T, float> ? 70 : 520);
  const Sphere<T> sphere{{0, 0, 5 * s}, s};
  // C = inf - inf is NaN, and so is the discriminant.
  CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}}, sphere, raykit::naive));
  // A = d·d overflows, from the centre of the unit sphere.
  const Ray<T> overlong{{0, 0, 5}, {0, 0, s}};
  CHECK_FALSE(raykit::intersect(overlong, unit_sphere_at_z5<T>(), raykit::naive));
  // Finite A and r^2 whose product overflows.
  const bool is_float = std::is_same_v<T, float>;
  const Sphere<T> big{{0, 0, 0}, std::ldexp(T(1), is_float ? 60 : 500)};
  const Ray<T> from_centre{{0, 0, 0}, {0, 0, std::ldexp(T(1), is_float ? 8 : 20)}};
  CHECK_FALSE(raykit::intersect(from_centre, big, raykit::naive));
}
