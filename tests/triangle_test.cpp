// Tests for include/raykit/triangle.hpp itself: the types, culling, the default method, interpolate,
// and what every fast method shares (worked examples, coplanar, degenerate and invalid inputs,
// extreme scale). Each method's own tests are in tests/triangle/.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

// ---- [unit] worked examples -----------------------------------------------------------------

TEMPLATE_TEST_CASE("triangle: worked examples with exact values", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T inf = std::numeric_limits<T>::infinity();
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // Interior: from (1,1,5) along -z the ray meets z = 0 at t = 5 in (1,1) = 1/2 a + 1/4 b +
    // 1/4 c (twice the areas: 16 in all, 8 for (p,b,c), 4 for (a,p,c) and (a,b,p)). Every
    // intermediate of the three methods is a small integer or a power of two: exact.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0.25, 0.25});
    // On an edge: (2,0) is the midpoint of ab, (2,2) of bc, (0,2) of ca.
    check_exact_hit(Ray<T>{{2, 0, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0.5, 0});
    check_exact_hit(Ray<T>{{2, 2, 5}, {0, 0, -1}}, tri, method, T(5), {0, 0.5, 0.5});
    check_exact_hit(Ray<T>{{0, 2, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0, 0.5});
    // On a vertex: the unit barycentric vector.
    check_exact_hit(Ray<T>{{0, 0, 5}, {0, 0, -1}}, tri, method, T(5), {1, 0, 0});
    check_exact_hit(Ray<T>{{4, 0, 5}, {0, 0, -1}}, tri, method, T(5), {0, 1, 0});
    check_exact_hit(Ray<T>{{0, 4, 5}, {0, 0, -1}}, tri, method, T(5), {0, 0, 1});
    // From below (the back face) the same point.
    check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, 1}}, tri, method, T(5), {0.5, 0.25, 0.25});
    // Outside: (3,3) is beyond bc (x + y = 6 > 4); (2, -1/1024) just beyond ab.
    check_miss(Ray<T>{{3, 3, 5}, {0, 0, -1}}, tri, method);
    check_miss(Ray<T>{{2, T(-1) / 1024, 5}, {0, 0, -1}}, tri, method);
    check_miss(Ray<T>{{-1, 1, 5}, {0, 0, -1}}, tri, method);
    // Behind the origin: from (1,1,-5) along -z the plane is at t = -5: a miss for the default
    // [0, inf), a hit when the bounds include it.
    check_miss(Ray<T>{{1, 1, -5}, {0, 0, -1}}, tri, method);
    check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, -1}, -inf, inf}, tri, method, T(-5),
                    {0.5, 0.25, 0.25});
    // Closed bounds: t = 5 exactly at tmin or tmax hits; one ulp inside the other way misses.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, inf}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 0, 5}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, 5}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, next_up(T(5)), inf}, tri, method);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, 0, next_down(T(5))}, tri, method);
    // Unnormalised directions: t is in units of dir.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -2}}, tri, method, T(2.5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -0.25}}, tri, method, T(20), {0.5, 0.25, 0.25});
    // Oblique: from (1,1,4) along (1,0,-4) the ray reaches (2,1,0) = 1/4 a + 1/2 b + 1/4 c at
    // t = 1 (watertight's shear factors are 0 and -1/4, MT's det is 64: still exact).
    check_exact_hit(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri, method, T(1), {0.25, 0.5, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 4}, {2, 0, -8}}, tri, method, T(0.5), {0.25, 0.5, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: the default method is watertight", "[unit]", float, double) {
  using T = TestType;
  std::mt19937_64 random(11);
  for (int i = 0; i < 2000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    Ray<T> ray = k.ray;
    ray.origin = ray.origin + T(0.3) * random_unit<T>(random);  // some of them miss
    const Hit<T> a = raykit::intersect(ray, k.tri);
    const Hit<T> b = raykit::intersect(ray, k.tri, raykit::watertight);
    REQUIRE(a.has_value() == b.has_value());
    if (a) {
      CHECK(a->t == b->t);
      CHECK(weights_of(*a) == weights_of(*b));
    }
    CHECK(raykit::intersect(ray, k.tri, Cull::back).has_value() ==
          raykit::intersect(ray, k.tri, raykit::watertight, Cull::back).has_value());
  }
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{})));
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{}, raykit::projected)));
}

TEMPLATE_TEST_CASE("triangle: interpolate at a hit", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const Hit<T> hit = raykit::intersect(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri);  // (1/4, 1/2, 1/4)
  REQUIRE(hit);
  // The positions interpolate to the hit point (2,1,0); a scalar and a UV pair likewise.
  CHECK(raykit::interpolate(*hit, tri.a, tri.b, tri.c) == Vec3<T>{2, 1, 0});
  CHECK(raykit::interpolate(*hit, T(4), T(8), T(12)) == T(8));
  CHECK(raykit::interpolate(*hit, std::array<T, 2>{0, 0}, std::array<T, 2>{1, 0},
                            std::array<T, 2>{0, 1}) == std::array<T, 2>{0.5, 0.25});
}

// ---- [special] ------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("triangle: winding and culling", "[special]", float, double) {
  using T = TestType;
  const Triangle<T> ccw = example_triangle<T>();  // normal +z
  const Triangle<T> cw{ccw.a, ccw.c, ccw.b};      // normal -z
  const Ray<T> down{{1, 1, 5}, {0, 0, -1}};       // dot(dir, +z) < 0: sees the front of ccw
  const Ray<T> up{{1, 1, -5}, {0, 0, 1}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // No culling: both windings hit, at the same t, with the barycentrics in caller order.
    for (const Ray<T>& ray : {down, up}) {
      const Hit<T> h1 = raykit::intersect(ray, ccw, method);
      const Hit<T> h2 = raykit::intersect(ray, cw, method, Cull::none);
      REQUIRE(h1);
      REQUIRE(h2);
      CHECK(h1->t == h2->t);
      CHECK(h1->b0 == h2->b0);
      CHECK(h1->b1 == h2->b2);
      CHECK(h1->b2 == h2->b1);
    }
    // Cull::back keeps front-face hits only; Cull::front keeps back-face hits only.
    CHECK(raykit::intersect(down, ccw, method, Cull::back));
    CHECK_FALSE(raykit::intersect(down, ccw, method, Cull::front));
    CHECK_FALSE(raykit::intersect(down, cw, method, Cull::back));
    CHECK(raykit::intersect(down, cw, method, Cull::front));
    CHECK_FALSE(raykit::intersect(up, ccw, method, Cull::back));
    CHECK(raykit::intersect(up, ccw, method, Cull::front));
    CHECK(raykit::intersect(up, cw, method, Cull::back));
    CHECK_FALSE(raykit::intersect(up, cw, method, Cull::front));
  });
  // Every direction (so every kz and sign of dir[kz] of the watertight shear): the facing the
  // methods cull by is the sign of dot(dir, (b - a) x (c - a)).
  std::mt19937_64 random(5);
  for (int i = 0; i < 4000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    const bool front = facing_cosine(k.ray.dir, k.tri) < 0;
    for_each_method([&](auto method, const char* name) {
      INFO(name);
      REQUIRE(raykit::intersect(k.ray, k.tri, method));
      CHECK(raykit::intersect(k.ray, k.tri, method, Cull::back).has_value() == front);
      CHECK(raykit::intersect(k.ray, k.tri, method, Cull::front).has_value() == !front);
    });
  }
}

TEMPLATE_TEST_CASE("triangle: coplanar and parallel rays miss", "[special]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  // Oblique triangle (0,0,0), (4,0,1), (0,4,1): the plane z = (x + y)/4.
  const Triangle<T> oblique{{0, 0, 0}, {4, 0, 1}, {0, 4, 1}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // Coplanar rays through the interior: det == 0 (MT), U = V = W = 0 (watertight), n.d == 0
    // (projected).
    check_miss(Ray<T>{{-1, 1, 0}, {1, 0, 0}}, tri, method);
    check_miss(Ray<T>{{-1, -1, 0}, {1, 2, 0}}, tri, method);
    check_miss(Ray<T>{{1, 1, 0}, {1, 1, 0}}, tri, method);  // starting inside the triangle
    // In the oblique plane: from (-4, 1, -3/4) along b - a = (4, 0, 1).
    check_miss(Ray<T>{{-4, 1, -0.75}, {4, 0, 1}}, oblique, method);
    // Parallel, above and below the plane.
    for (const Vec3<T>& d : {Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}, Vec3<T>{1, 1, 0},
                             Vec3<T>{-3, 2, 0}}) {
      check_miss(Ray<T>{{1, 1, 5}, d}, tri, method);
      check_miss(Ray<T>{{-1, -1, -0.5}, d}, tri, method);
    }
  });
}

TEMPLATE_TEST_CASE("triangle: degenerate triangles never hit", "[special]", float, double) {
  using T = TestType;
  // Exactly collinear representable vertices, duplicates, a single point: (b - a) x (c - a) is
  // zero. Rays go exactly through points of the segment (P = a + s (c - a), s = k/8, and
  // origin = P - t0 w with small integer w: every coordinate exact) from random directions, so
  // the sheared or projected picture is not exactly collinear after rounding: without the
  // rejection a fast method could report a hit.
  const std::vector<Triangle<T>> degenerate{
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},  {{0, 0, 0}, {1, 2, 3}, {2, 4, 6}},
      {{0, 0, 0}, {4, 0, 0}, {4, 0, 0}},  {{0, 0, 0}, {0, 0, 0}, {0, 4, 0}},
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}},  {{-3, 1, 2}, {1, 3, 2}, {5, 5, 2}},
      {{0.5, 0.25, 0}, {0.5, 0.25, 0}, {0.5, 0.25, 0}}};
  std::mt19937_64 random(3);
  std::uniform_int_distribution<int> small(-8, 8), eighth(0, 8), steps(1, 4);
  for (const Triangle<T>& tri : degenerate) {
    const Vec3<T> a = tri.a;
    const bool b_farther =
        raykit::length_squared(tri.b - tri.a) > raykit::length_squared(tri.c - tri.a);
    const Vec3<T> far = b_farther ? tri.b : tri.c;
    for (int i = 0; i < 500; ++i) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (raykit::is_zero(w)) continue;
      const Vec3<T> p = a + (T(eighth(random)) / 8) * (far - a);
      const Ray<T> ray{p - T(steps(random)) * w, w};
      for_each_method([&](auto method, const char* name) {
        INFO(name << " ray dir " << w.x << " " << w.y << " " << w.z);
        check_miss(ray, tri, method);
      });
    }
  }
  // A non-finite vertex is no triangle either.
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}}, Triangle<T>{{0, 0, 0}, {4, 0, 0}, {0, nan, 0}},
               method);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}}, Triangle<T>{{0, 0, 0}, {inf, 0, 0}, {0, 4, 0}},
               method);
    // A thin but not degenerate triangle still hits: (0,0,0), (1,0,0), (0, 2^-60, 0) hit at
    // (1/4, 2^-62) = 1/2 a + 1/4 b + 1/4 c, t = 1; every product is a power of two.
    const T tiny = std::ldexp(T(1), -60);
    check_exact_hit(Ray<T>{{0.25, tiny / 4, 1}, {0, 0, -1}},
                    Triangle<T>{{0, 0, 0}, {1, 0, 0}, {0, tiny, 0}}, method, T(1),
                    {0.5, 0.25, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: invalid rays never hit, -0.0 is ordinary", "[special]", float,
                   double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Ray<T> good{{1, 1, 5}, {0, 0, -1}};
  std::vector<Ray<T>> invalid;
  invalid.push_back({{nan, 1, 5}, {0, 0, -1}});
  invalid.push_back({{1, inf, 5}, {0, 0, -1}});
  invalid.push_back({{1, 1, -inf}, {0, 0, -1}});
  invalid.push_back({{1, 1, 5}, {0, 0, nan}});
  invalid.push_back({{1, 1, 5}, {nan, 0, -1}});
  invalid.push_back({{1, 1, 5}, {0, 0, -inf}});
  invalid.push_back({{1, 1, 5}, {0, 0, 0}});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, nan, inf});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 0, nan});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 6, 4});  // tmin > tmax around t = 5
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 0, -inf});
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    REQUIRE(raykit::intersect(good, tri, method));  // each invalid ray is a broken `good`
    for (const Ray<T>& ray : invalid) check_miss(ray, tri, method);
    // tmin = -0.0 is an ordinary ray: the same hit at t = 5 ...
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, T(-0.0), inf}, tri, method, T(5),
                    {0.5, 0.25, 0.25});
    // ... and a ray starting on the triangle hits at t = 0 for tmin = 0, -0.0, and tmax = -0.0.
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, -1}}, tri, method, T(0), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, -1}, T(-0.0), inf}, tri, method, T(0),
                    {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, 1}, T(-0.0), T(-0.0)}, tri, method, T(0),
                    {0.5, 0.25, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: extreme scale", "[special]", float, double) {
  using T = TestType;
  // Powers of two keep the worked example exact: t = 5 s, the same barycentrics.
  const int e = std::is_same_v<T, float> ? 26 : 66;  // 2^26 ~ 6.7e7, 2^66 ~ 7.4e19
  const Triangle<T> unit = example_triangle<T>();
  for (int sign : {-1, 1}) {
    const T s = std::ldexp(T(1), sign * e);
    const Triangle<T> tri{s * unit.a, s * unit.b, s * unit.c};
    for_each_method([&](auto method, const char* name) {
      INFO(name << " scale 2^" << sign * e);
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, {0, 0, -1}}, tri, method, 5 * s,
                      {0.5, 0.25, 0.25});
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, s * Vec3<T>{0, 0, -1}}, tri, method, T(5),
                      {0.5, 0.25, 0.25});
      check_miss(Ray<T>{s * Vec3<T>{3, 3, 5}, {0, 0, -1}}, tri, method);
    });
  }
  // Decimal scales against the long double reference with the accuracy test's bounds.
  for_each_decimal_scale<T>([&](const Ray<T>& ray, const Triangle<T>& tri, T s, bool scale_dir) {
    const Reference ref = reference(ray, tri);
    for_each_method([&](auto method, const char* name) {
      INFO(name << " scale " << s << " dir scaled " << scale_dir);
      const Hit<T> hit = raykit::intersect(ray, tri, method);
      REQUIRE(hit);
      const Bounds bound = bounds<T>(name);
      CHECK(raykit_test::error_in_ulp(hit->t, ref.t) <= bound.t_ulp);
      CHECK(std::abs(L(hit->b0) - ref.b0) <= bound.weight);
      CHECK(std::abs(L(hit->b1) - ref.b1) <= bound.weight);
      CHECK(std::abs(L(hit->b2) - ref.b2) <= bound.weight);
    });
  });
}
