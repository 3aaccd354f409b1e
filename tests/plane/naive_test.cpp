// Tests for include/raykit/plane/naive.hpp, the default method.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "plane/plane_cases.hpp"

using namespace plane_cases;

TEMPLATE_TEST_CASE("plane naive: worked examples", "[unit]", float, double) {
  using T = TestType;
  const Plane<T> z_is_3{{0, 0, 2}, -6};  // 2z - 6 = 0
  SECTION("straight on: t = -(n·p + D)/(n·d) = -(0 - 6)/2 = 3") {
    const auto hit = intersect(Ray<T>{{5, -7, 0}, {0, 0, 1}}, z_is_3);
    REQUIRE(hit);
    CHECK(hit->t == 3);
  }
  SECTION("oblique, unnormalised direction: t is in units of dir") {
    // p = (0,0,1), d = (3,4,0.5): n·p + D = 2 - 6 = -4, n·d = 1, t = 4; point (12,16,3).
    const auto hit = intersect(Ray<T>{{0, 0, 1}, {3, 4, T(0.5)}}, z_is_3);
    REQUIRE(hit);
    CHECK(hit->t == 4);
  }
  SECTION("from the other side: n·d < 0 still hits") {
    // p = (0,0,11), d = (0,0,-2): n·p + D = 16, n·d = -4, t = 4.
    const auto hit = intersect(Ray<T>{{0, 0, 11}, {0, 0, -2}}, z_is_3);
    REQUIRE(hit);
    CHECK(hit->t == 4);
  }
  SECTION("behind the origin: t = -3 < tmin = 0 is rejected") {
    CHECK_FALSE(intersect(Ray<T>{{0, 0, 6}, {0, 0, 1}}, z_is_3));
    // ... unless the ray's bounds include it.
    const auto line_hit = intersect(Ray<T>{{0, 0, 6}, {0, 0, 1}, -10, 10}, z_is_3);
    REQUIRE(line_hit);
    CHECK(line_hit->t == -3);
  }
  SECTION("parallel rays miss: n·d == 0") {
    CHECK_FALSE(intersect(Ray<T>{{0, 0, 0}, {1, 1, 0}}, z_is_3));
  }
  SECTION("a ray lying in the plane misses (naive is the seed's formula: parallel rejects)") {
    CHECK_FALSE(intersect(Ray<T>{{0, 0, 3}, {1, 0, 0}}, z_is_3));
  }
  SECTION("origin on the plane: t = 0 is a hit at tmin = 0") {
    const auto hit = intersect(Ray<T>{{1, 2, 3}, {0, 1, 1}}, z_is_3);
    REQUIRE(hit);
    CHECK(hit->t == 0);
    CHECK_FALSE(std::signbit(hit->t));  // -(0 + 0)/1 is -0.0; hits report +0.0
  }
  SECTION("the bounds are closed: t == tmax and t == tmin hit, just outside misses") {
    const Vec3<T> origin{0, 0, 0}, dir{0, 0, 1};
    CHECK(intersect(Ray<T>{origin, dir, 0, 3}, z_is_3));
    CHECK(intersect(Ray<T>{origin, dir, 3, 5}, z_is_3));
    CHECK_FALSE(intersect(Ray<T>{origin, dir, 0, std::nextafter(T(3), T(0))}, z_is_3));
    CHECK_FALSE(intersect(Ray<T>{origin, dir, std::nextafter(T(3), T(5)), 5}, z_is_3));
  }
  SECTION("the default method is naive") {
    const Ray<T> ray{{0, 0, 1}, {3, 4, T(0.5)}};
    CHECK(intersect(ray, z_is_3)->t == intersect(ray, z_is_3, raykit::naive)->t);
  }
}

TEMPLATE_TEST_CASE("plane naive: degenerate planes and invalid rays never hit", "[special]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Plane<T> z_is_3{{0, 0, 1}, -3};
  const Vec3<T> origin{0, 0, 0}, up{0, 0, 1};

  CHECK_FALSE(intersect(Ray<T>{origin, up}, Plane<T>{{0, 0, 0}, -3}));   // zero normal
  CHECK_FALSE(intersect(Ray<T>{origin, up}, Plane<T>{{0, 0, 0}, 0}));    // zero normal, D = 0
  CHECK_FALSE(intersect(Ray<T>{origin, up}, Plane<T>{{0, 0, nan}, -3}));
  CHECK_FALSE(intersect(Ray<T>{origin, up}, Plane<T>{{0, 0, 1}, nan}));
  CHECK_FALSE(intersect(Ray<T>{origin, up}, Plane<T>{{0, 0, inf}, -3}));

  CHECK_FALSE(intersect(Ray<T>{{nan, 0, 0}, up}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{{0, inf, 0}, up}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, {0, 0, nan}}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, {inf, 0, 1}}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, {0, 0, 0}}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, up, nan, 10}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, up, 0, nan}, z_is_3));
  CHECK_FALSE(intersect(Ray<T>{origin, up, 5, 1}, z_is_3));  // tmin > tmax
  // tmin = -0.0 is an ordinary ray.
  CHECK(intersect(Ray<T>{origin, up, T(-0.0)}, z_is_3));
  // A t that overflows to infinity is not a hit: (n·p + D) / (n·d) = 1e30 / 1e-30 in float,
  // 1e300 / 1e-300 in double.
  const T huge = std::numeric_limits<T>::max() / 4;
  const T tiny = std::numeric_limits<T>::min() * 4;
  CHECK_FALSE(intersect(Ray<T>{{0, 0, -huge}, {1, 0, tiny}}, Plane<T>{{0, 0, 1}, 0}));
}

TEMPLATE_TEST_CASE("plane naive: extreme scale", "[special]", float, double) {
  using T = TestType;
  // Powers of two keep everything exact: the plane z = s at scale s, ray from z = -s along +z
  // with |dir| = s: t = 2 exactly, whatever s is.
  for (const int exponent : {-60, -20, 0, 20, 60}) {
    const T s = std::ldexp(T(1), exponent);
    const auto hit = intersect(Ray<T>{{s, -s, -s}, {0, 0, s}},
                               raykit::plane_from_point_normal(Vec3<T>{0, 0, s}, Vec3<T>{0, 0, s}));
    REQUIRE(hit);
    CHECK(hit->t == 2);
  }
}

// naive: each dot product carries at most 3 eps relative to its magnitude sum, so the error
// stays within a few ulp.
TEMPLATE_TEST_CASE("plane naive: accuracy of t against long double", "[accuracy]", float,
                   double) {
  const auto summary = plane_t_errors<TestType>(raykit::naive, 20261214);
  WARN("plane naive t error: worst " << summary.worst << " ulp, median " << summary.median);
  CHECK(summary.worst <= 16);
}
