// Tests for include/raykit/sphere/stable.hpp (the default method): its accuracy on the
// well-conditioned and far families, the silhouette sweep it must get right, and overflow. The
// worked examples it shares with every method: tests/sphere_test.cpp.
#include <cmath>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/sphere/stable.hpp"
#include "sphere/support.hpp"

namespace {

using namespace raykit_test;

// The asserted bounds (ulps of T) are the measured worst cases rounded up to a power of two.
// Measured on these seeds (worst / median, ulp; float, double):
//   origin 2-10 r outside, closest approach <= 0.9 r:   3.9 / 0.58,  3.6 / 0.58
//   origin inside (within 0.9 r of the centre):          7.2 / 0.49,  8.6 / 0.48
//   far sphere, D/r up to 1e3 (float) / 1e6 (double):   4.9 / 0.58,  4.5 / 0.58
// Ten times as many cases with five other seeds reached 5.9, 11.5 and 5.3. The inside family's
// larger error is not the method's: f = o - c is rounded to an absolute eps |center|, which is
// large next to a short exit t; any method that forms f inherits it.
constexpr long double stable_outside_bound = 8;
constexpr long double stable_inside_bound = 16;
constexpr long double stable_far_bound = 8;

}  // namespace

TEMPLATE_TEST_CASE("sphere stable: accuracy on well-conditioned hits", "[accuracy]", float, double) {
  using T = TestType;
  check_well_conditioned<T>(raykit::stable, "stable", stable_outside_bound, stable_inside_bound);
}

TEMPLATE_TEST_CASE("sphere stable: accuracy on far spheres", "[accuracy]", float, double) {
  using T = TestType;
  FarErrors far = far_errors<T>(raykit::stable, true);
  WARN("stable far spheres, " << type_name<T>() << ", D/r in [10, " << double(far_ratio<T>)
                              << "], " << far_cases << " cases: worst " << double(far.errors.worst())
                              << " ulp, median " << double(far.errors.median()));
  CHECK(far.errors.worst() <= stable_far_bound);
}

// stable must classify every counted offset for every ratio. Measured: right up to D/r = 1e4
// in float and 1e12 in double (the widest misclassified offsets were 2.5e-4 r and 1.8e-5 r
// there, i.e. about eps D/r); asserted up to 1e3 and 1e10.
TEMPLATE_TEST_CASE("sphere stable: far/small sphere sweep across the silhouette", "[sweep]", float,
                   double) {
  using T = TestType;
  std::uint64_t seed = sweep_seed;
  for (const long double ratio : sweep_ratios<T>()) {
    const SweepResult result = sweep<T>(ratio, seed++, raykit::stable);
    CAPTURE(double(ratio), result.counted, result.wrong);
    // The band removes about 0.2% of the swept offsets; the rest must be counted.
    CHECK(result.counted >= 1990);
    CHECK(result.wrong == 0);
  }
}

// Beyond the representable range (r^2 or d·d overflows) stable reports a miss, as documented,
// never a spurious hit such as C / q = finite / inf = 0.
TEMPLATE_TEST_CASE("sphere stable: overflow is a miss", "[special]", float, double) {
  using T = TestType;
  const T s = std::ldexp(T(1), std::is_same_v<T, float> ? 70 : 520);
  const Sphere<T> sphere{{0, 0, 5 * s}, s};
  CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}}, sphere, raykit::stable));
  CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, -1}}, sphere, raykit::stable));
  // A direction so long that A = d·d overflows, from the centre of the unit sphere: b/A = 0,
  // l = 0, the discriminant is inf * 1 and q = -inf, so C / q = -1 / -inf would be a spurious
  // t = 0 (the true exit is 1/s). The q guard makes it the documented miss.
  const Ray<T> overlong{{0, 0, 5}, {0, 0, s}};
  CHECK_FALSE(raykit::intersect(overlong, unit_sphere_at_z5<T>(), raykit::stable));
  // Finite A and r^2 whose product overflows: radius 2^60 (float) / 2^500 (double) and
  // |dir| = 2^8 / 2^20, from the centre. The discriminant A r^2 is inf, q = -inf, q/A = -inf
  // and C / q = -r^2 / -inf = 0 would be a spurious exit at t = 0.
  const bool is_float = std::is_same_v<T, float>;
  const Sphere<T> big{{0, 0, 0}, std::ldexp(T(1), is_float ? 60 : 500)};
  const Ray<T> from_centre{{0, 0, 0}, {0, 0, std::ldexp(T(1), is_float ? 8 : 20)}};
  CHECK_FALSE(raykit::intersect(from_centre, big, raykit::stable));
}
