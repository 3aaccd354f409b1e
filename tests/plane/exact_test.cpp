// Tests for include/raykit/plane/exact.hpp: worked examples, invalid inputs, near-parallel rays
// against integer truth, t beyond T's range (against the CGAL oracle), accuracy.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "plane/plane_cases.hpp"
#include "raykit/oracle.hpp"

using namespace plane_cases;

TEMPLATE_TEST_CASE("plane exact: worked examples", "[unit]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const Plane<T> z_is_3{{0, 0, 2}, -6};  // 2z - 6 = 0
  const auto hit = [&](const Ray<T>& ray) { return intersect(ray, z_is_3, raykit::exact); };
  CHECK(hit(Ray<T>{{5, -7, 0}, {0, 0, 1}})->t == 3);
  CHECK(hit(Ray<T>{{0, 0, 1}, {3, 4, T(0.5)}})->t == 4);
  CHECK(hit(Ray<T>{{0, 0, 11}, {0, 0, -2}})->t == 4);
  CHECK_FALSE(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}}));         // behind
  CHECK(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}, -10, 10})->t == -3);
  CHECK_FALSE(hit(Ray<T>{{0, 0, 0}, {1, 1, 0}}));         // parallel, off the plane
  // Closed bounds, to the ulp.
  CHECK(hit(Ray<T>{{0, 0, 0}, {0, 0, 1}, 0, 3})->t == 3);
  CHECK(hit(Ray<T>{{0, 0, 0}, {0, 0, 1}, 3, 5})->t == 3);
  CHECK_FALSE(hit(Ray<T>{{0, 0, 0}, {0, 0, 1}, 0, std::nextafter(T(3), T(0))}));
  CHECK_FALSE(hit(Ray<T>{{0, 0, 0}, {0, 0, 1}, std::nextafter(T(3), T(5)), 5}));
  // Origin on the plane: t = +0.
  const auto on_plane = hit(Ray<T>{{1, 2, 3}, {0, 1, 1}});
  REQUIRE(on_plane);
  CHECK(on_plane->t == 0);
  CHECK_FALSE(std::signbit(on_plane->t));
  // The ray lies in the plane: a hit at tmin (naive misses it).
  const Vec3<T> in_plane{1, 2, 3}, along{1, -1, 0};
  CHECK_FALSE(intersect(Ray<T>{in_plane, along}, z_is_3, raykit::naive));
  CHECK(hit(Ray<T>{in_plane, along})->t == 0);
  CHECK(hit(Ray<T>{in_plane, along, 2, 7})->t == 2);
  CHECK(hit(Ray<T>{in_plane, along, -5, 7})->t == -5);
  // ... with tmin = -inf: no smallest point, the origin (t = 0), or tmax when tmax < 0.
  CHECK(hit(Ray<T>{in_plane, along, -inf, inf})->t == 0);
  CHECK(hit(Ray<T>{in_plane, along, -inf, -2})->t == -2);
  CHECK_FALSE(hit(Ray<T>{in_plane, along, -inf, -inf}));
  CHECK_FALSE(hit(Ray<T>{in_plane, along, inf, inf}));
  // Lines through the plane and the largest finite bounds (no overflow of t (n·d)).
  const T big = std::numeric_limits<T>::max();
  CHECK(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}, -inf, inf})->t == -3);
  CHECK(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}, -big, big})->t == -3);
  CHECK(hit(Ray<T>{{0, 0, 6}, {0, 0, 1000}, -big, big})->t == T(-0.003));
  CHECK_FALSE(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}, -big, -4}));
  CHECK_FALSE(hit(Ray<T>{{0, 0, 6}, {0, 0, 1}, -2, big}));
}

TEMPLATE_TEST_CASE("plane exact: degenerate planes and invalid rays never hit", "[special]", float,
                   double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Vec3<T> origin{0, 0, 0}, up{0, 0, 1};
  for (const Plane<T>& plane : {Plane<T>{{0, 0, 0}, -3}, Plane<T>{{0, 0, 0}, 0},
                                Plane<T>{{0, 0, nan}, -3}, Plane<T>{{0, 0, 1}, nan},
                                Plane<T>{{0, 0, inf}, -3}, Plane<T>{{0, 0, 1}, -inf}}) {
    CHECK_FALSE(raykit::is_valid(plane));
    CHECK_FALSE(intersect(Ray<T>{origin, up}, plane, raykit::exact));
  }
  const Plane<T> z_is_3{{0, 0, 1}, -3};
  CHECK(raykit::is_valid(z_is_3));
  for (const Ray<T>& ray : {Ray<T>{{nan, 0, 0}, up}, Ray<T>{origin, {0, 0, 0}},
                            Ray<T>{origin, {inf, 0, 1}}, Ray<T>{origin, up, 5, 1},
                            Ray<T>{origin, up, 0, nan}}) {
    CHECK_FALSE(intersect(ray, z_is_3, raykit::exact));
  }
}

// DESIGN.md section 3: an exact hit whose t* exceeds T's range (only possible with an infinite
// bound) is reported at t = +-max, and CGAL agrees it is a hit; a finite bound below t* misses.
TEMPLATE_TEST_CASE("plane exact: a t beyond T's range is a hit at +-max", "[special]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const T max = std::numeric_limits<T>::max();
  const Plane<T> z_is_0{{0, 0, 1}, 0};
  // Nearly parallel: t* = (max / 2) / 2^-10 = 2^9 max; a subnormal slope: t* = 1 / 2^-(e + 10)
  // with 2^e beyond max; and a huge normal against a tiny one. Each the other way round too.
  const T huge = max / 2;
  const T subnormal = std::ldexp(T(1), -(std::numeric_limits<T>::max_exponent + 10));
  const std::vector<Ray<T>> beyond{
      Ray<T>{{0, 0, -huge}, {1, 0, std::ldexp(T(1), -10)}},
      Ray<T>{{0, 0, -1}, {1, 2, subnormal}},
      Ray<T>{{3, -1, -2}, {-1, 0, 4 * subnormal}},
  };
  for (const Ray<T>& forward : beyond) {
    const Ray<T> backward{forward.origin, -forward.dir, -inf, 0};
    const Ray<T> line{forward.origin, -forward.dir, -inf, inf};
    for (const auto& [ray, t] : {std::pair{forward, max}, std::pair{backward, -max}, std::pair{line, -max}}) {
      INFO("origin z " << ray.origin.z << " dir z " << ray.dir.z << " [" << ray.tmin << ", " << ray.tmax << "]");
      const raykit::oracle::PlaneAnswer<T> oracle = raykit::oracle::intersect(ray, z_is_0);
      REQUIRE(oracle.hit);
      CHECK(std::isinf(oracle.t));  // the exact t rounds beyond T's range
      const auto hit = intersect(ray, z_is_0, raykit::exact);
      REQUIRE(hit);
      CHECK(hit->t == t);
      CHECK_FALSE(intersect(ray, z_is_0, raykit::naive));  // the fast rule: its t overflowed
    }
    // Finite bounds below the exact t*, however large, decide a miss exactly.
    for (const Ray<T>& bounded : {Ray<T>{forward.origin, forward.dir, 0, max},
                                  Ray<T>{forward.origin, -forward.dir, -max, 0}}) {
      CHECK_FALSE(raykit::oracle::intersect(bounded, z_is_0).hit);
      CHECK_FALSE(intersect(bounded, z_is_0, raykit::exact));
    }
  }
}

// Near-parallel rays with integer inputs, so that the truth is exact integer arithmetic: the
// direction is n x w with its z component perturbed by at most 2 and n_z in -3..3, so n·d is a
// small integer (often 0) while the products in it are about 2^32 (float) / 2^57 (double), where naive's
// rounding decides; the origin is within 3 of the plane (n·o + D small). The truth in int64:
// a hit iff n·d != 0 and t* = -(n·o + D)/(n·d) in [0, tmax], or n·d == 0 == n·o + D (at 0).
// exact must agree on every case and return t within 1 ulp of the exact quotient (here the
// long double quotient of the exact integers, itself within 2^-64 of it); naive is shown to
// disagree on some.
TEMPLATE_TEST_CASE("plane exact: near-parallel rays against integer truth", "[special]", float,
                   double) {
  using T = TestType;
  const bool is_float = std::is_same_v<T, float>;
  const std::int64_t normal_range = is_float ? 2000 : 30000000;   // products ~2^24 / 2^52
  const std::int64_t w_range = is_float ? 500 : 50;  // d ~ 2^21 / 2^32, n_i d_i ~ 2^32 / 2^57
  std::mt19937_64 random(0x9a7a11e1ULL);
  const auto uniform = [&](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(random);
  };
  int naive_wrong = 0, exact_wrong = 0, hits = 0, in_plane = 0;
  double worst_ulp = 0;
  constexpr int cases = 20000;
  for (int i = 0; i < cases; ++i) {
    // n_z in {-3..3}: a perturbation of d_z alone changes n·d by n_z times it, a few units.
    const std::int64_t n[3] = {uniform(-normal_range, normal_range), uniform(-normal_range, normal_range),
                               uniform(-3, 3)};
    const std::int64_t w[3] = {uniform(-w_range, w_range), uniform(-w_range, w_range),
                               uniform(1, w_range + 1)};
    std::int64_t d[3] = {n[1] * w[2] - n[2] * w[1], n[2] * w[0] - n[0] * w[2],
                         n[0] * w[1] - n[1] * w[0]};
    d[2] += uniform(-2, 2);
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    const std::int64_t o[3] = {uniform(-1000, 1000), uniform(-1000, 1000), uniform(-1000, 1000)};
    const std::int64_t offset = -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]) + uniform(-3, 3);
    const std::int64_t tmax = i % 2 == 0 ? 0 : uniform(1, 4);  // 0: unbounded
    const std::int64_t slope = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const std::int64_t value = n[0] * o[0] + n[1] * o[1] + n[2] * o[2] + offset;
    bool truth;
    if (slope == 0) {
      truth = value == 0;
    } else {
      // t* = -value / slope >= 0 and (unbounded or t* <= tmax), in integers.
      const std::int64_t numerator = slope > 0 ? -value : value;
      const std::int64_t denominator = slope > 0 ? slope : -slope;
      truth = numerator >= 0 && (tmax == 0 || numerator <= tmax * denominator);
    }
    const auto as_t = [](std::int64_t x) { return static_cast<T>(x); };  // all exact in T
    const Plane<T> plane{{as_t(n[0]), as_t(n[1]), as_t(n[2])}, as_t(offset)};
    REQUIRE(static_cast<std::int64_t>(plane.d) == offset);
    const Ray<T> ray{{as_t(o[0]), as_t(o[1]), as_t(o[2])}, {as_t(d[0]), as_t(d[1]), as_t(d[2])}, 0,
                     tmax == 0 ? std::numeric_limits<T>::infinity() : as_t(tmax)};
    const auto exact_hit = intersect(ray, plane, raykit::exact);
    const auto naive_hit = intersect(ray, plane, raykit::naive);
    CAPTURE(i, slope, value, tmax);
    if (exact_hit.has_value() != truth) ++exact_wrong;
    if (naive_hit.has_value() != truth) ++naive_wrong;
    if (!truth || !exact_hit) continue;
    ++hits;
    if (slope == 0) {
      ++in_plane;
      CHECK(exact_hit->t == 0);
      continue;
    }
    const long double reference = -static_cast<long double>(value) / static_cast<long double>(slope);
    if (reference == 0) {
      CHECK(exact_hit->t == 0);
    } else {
      worst_ulp = std::max(worst_ulp, raykit_test::error_in_ulp(exact_hit->t, reference));
    }
  }
  WARN("plane near-parallel, " << (is_float ? "float" : "double") << ": " << cases << " cases, "
                               << hits << " hits (" << in_plane << " in the plane); exact wrong "
                               << exact_wrong << ", naive wrong " << naive_wrong
                               << "; exact worst t error " << worst_ulp << " ulp");
  CHECK(exact_wrong == 0);
  CHECK(naive_wrong > 0);
  CHECK(in_plane > 0);
  CHECK(worst_ulp <= 1);
}

// t of exact on the same accuracy family: within 2 ulp.
TEMPLATE_TEST_CASE("plane exact: accuracy of t against long double", "[accuracy]", float,
                   double) {
  const auto summary = plane_t_errors<TestType>(raykit::exact, 20261215);
  WARN("plane exact t error: worst " << summary.worst << " ulp, median " << summary.median);
  CHECK(summary.worst <= 2);
}
