// Tests for include/raykit/sphere/exact.hpp: exact decisions where rounding decides for the
// fast methods (non-dyadic tangents, roots at the bounds, the silhouette sweep to the last
// offset the long double truth can certify), invalid inputs and the accuracy of t. The worked
// examples it shares with every method: tests/sphere_test.cpp.
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/oracle.hpp"
#include "raykit/sphere/exact.hpp"
#include "raykit/sphere/stable.hpp"
#include "sphere/support.hpp"

using namespace raykit_test;

// An exactly tangent ray whose closest approach is not a dyadic parameter. o = 0,
// d = (1,2,2) (A = 9), c = (-40,-4,30), r = 50: f = -c, b = f·d = -(-40 - 8 + 60) = -12,
// C = 1600 + 16 + 900 - 2500 = 16, b^2 - AC = 144 - 144 = 0 exactly. The touching point is
// t = -b/A = 4/3, which no binary number is, so the Hearn-Baker discriminant of stable
// (l = f - (b/A) d with b/A rounded) is not exactly 0 and may fall either side.
TEMPLATE_TEST_CASE("sphere exact: a tangent at a non-dyadic parameter", "[unit][special]", float,
                   double) {
  using T = TestType;
  const Sphere<T> sphere{{-40, -4, 30}, 50};
  const Ray<T> ray{{0, 0, 0}, {1, 2, 2}};
  const auto hit = raykit::intersect(ray, sphere, raykit::exact);
  REQUIRE(hit);
  CHECK_FALSE(hit->entering);
  CHECK(hit->t == static_cast<T>(4.0L / 3));  // 4/3 correctly rounded
  // The touching point 4/3 lies strictly between two neighbouring T values: a range ending
  // at the lower or starting at the upper one misses.
  const bool rounded_up = static_cast<long double>(hit->t) > 4.0L / 3;
  const T above = rounded_up ? hit->t : next_up(hit->t);
  const T below = rounded_up ? next_down(hit->t) : hit->t;
  CHECK_FALSE(raykit::intersect(Ray<T>{ray.origin, ray.dir, above}, sphere, raykit::exact));
  CHECK_FALSE(raykit::intersect(Ray<T>{ray.origin, ray.dir, 0, below}, sphere, raykit::exact));
  CHECK(raykit::intersect(Ray<T>{ray.origin, ray.dir, below, above}, sphere, raykit::exact));
  // The radius one ulp smaller: the line passes outside, a miss; one ulp larger: a secant.
  CHECK_FALSE(raykit::intersect(ray, Sphere<T>{sphere.center, next_down(T(50))}, raykit::exact));
  const auto secant = raykit::intersect(ray, Sphere<T>{sphere.center, next_up(T(50))},
                                        raykit::exact);
  REQUIRE(secant);
  CHECK(secant->entering);
}

// Roots exactly at the bounds and segments inside, with an oblique ray (see "generic oblique
// hit": roots 3 and 7): the bound itself is returned, bit for bit.
TEMPLATE_TEST_CASE("sphere exact: roots at the bounds, segments inside", "[unit]", float, double) {
  using T = TestType;
  const Sphere<T> sphere{{1, -2, 3}, 9};
  const Vec3<T> origin{-10, -12, -4}, dir{1, 2, 2};
  const auto with = [&](T tmin, T tmax) {
    return raykit::intersect(Ray<T>{origin, dir, tmin, tmax}, sphere, raykit::exact);
  };
  CHECK(with(0, 3)->t == 3);
  CHECK(with(0, 3)->entering);
  CHECK(with(3, 3)->t == 3);
  CHECK(with(7, 100)->t == 7);
  CHECK_FALSE(with(7, 100)->entering);
  CHECK(with(4, 7)->t == 7);
  CHECK_FALSE(with(4, 6));                                // strictly inside
  CHECK_FALSE(with(next_up(T(3)), next_down(T(7))));  // strictly inside, to the ulp
  CHECK_FALSE(with(-10, next_down(T(3))));               // ends just before the entry
  CHECK(with(-10, 3)->t == 3);
  // Lines: tmin = -inf enters at 3; tmax = -inf or tmin = +inf has no finite point.
  CHECK(with(-inf<T>(), inf<T>())->t == 3);
  CHECK_FALSE(with(-inf<T>(), -inf<T>()));
  CHECK_FALSE(with(inf<T>(), inf<T>()));
  CHECK(with(-inf<T>(), 5)->t == 3);
  // The largest finite bounds are handled as beyond every root (no overflow of A t^2).
  const T big = std::numeric_limits<T>::max();
  CHECK(with(-big, big)->t == 3);
  CHECK(with(5, big)->t == 7);
  CHECK_FALSE(with(8, big));
}

TEMPLATE_TEST_CASE("sphere exact: invalid spheres and rays never hit", "[special]", float, double) {
  using T = TestType;
  const Ray<T> ray{{0, 0, 0}, {0, 0, 1}};
  for (const Sphere<T>& sphere :
       {Sphere<T>{{0, 0, 5}, 0}, Sphere<T>{{0, 0, 5}, -1}, Sphere<T>{{0, 0, 5}, nan<T>()},
        Sphere<T>{{0, 0, 5}, inf<T>()}, Sphere<T>{{0, 0, nan<T>()}, 1},
        Sphere<T>{{inf<T>(), 0, 5}, 1}}) {
    CHECK_FALSE(raykit::intersect(ray, sphere, raykit::exact));
  }
  for (const Ray<T>& bad : {Ray<T>{{nan<T>(), 0, 0}, {0, 0, 1}}, Ray<T>{{0, 0, 0}, {0, 0, 0}},
                            Ray<T>{{0, 0, 0}, {0, inf<T>(), 1}}, Ray<T>{{0, 0, 0}, {0, 0, 1}, 5, 4},
                            Ray<T>{{0, 0, 0}, {0, 0, 1}, nan<T>()}}) {
    CHECK_FALSE(raykit::intersect(bad, unit_sphere_at_z5<T>(), raykit::exact));
  }
  // A root beyond T's range is a hit at t = max (DESIGN.md section 3: the decision is CGAL's):
  // the unit sphere 5 away seen along a direction of length 2^-130 has t = 4 * 2^130 > FLT_MAX;
  // a finite tmax short of the root misses. (In double no root of inputs within the exact
  // range, 2^-216 .. 2^250, exceeds the double range.)
  if (std::is_same_v<T, float>) {
    const Ray<T> slow{{0, 0, 0}, {0, 0, std::ldexp(T(1), -130)}};
    const auto far_hit = raykit::intersect(slow, unit_sphere_at_z5<T>(), raykit::exact);
    REQUIRE(far_hit);
    CHECK(far_hit->t == std::numeric_limits<T>::max());
    CHECK(far_hit->entering);
    const raykit::oracle::SphereAnswer<T> truth = raykit::oracle::intersect(slow, unit_sphere_at_z5<T>());
    CHECK(truth.hit);
    CHECK(std::isinf(truth.t));
    CHECK_FALSE(raykit::intersect(Ray<T>{slow.origin, slow.dir, 0, std::numeric_limits<T>::max()},
                                  unit_sphere_at_z5<T>(), raykit::exact));
    CHECK_FALSE(raykit::intersect(slow, unit_sphere_at_z5<T>(), raykit::stable));
    CHECK(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, std::ldexp(T(1), -120)}},
                            unit_sphere_at_z5<T>(), raykit::exact)
              ->t == std::ldexp(T(1), 122));
  }
}

// The far/small sphere sweep of "[sweep]" for exact, on every offset: the regular sweep and
// offsets 1 +- 10^-k r from the silhouette, down to where the long double truth is still certain.
// The truth: the closest distance of the rounded ray, computed in long double with the
// Hearn-Baker formula, whose absolute error is below 8 LDBL_EPSILON |f| (the rounding of f, of
// b/A and of l, each a few units of LDBL_EPSILON |f|); offsets closer to the silhouette than
// 64 LDBL_EPSILON (D/r + 2) r are not counted. exact must classify every counted offset right;
// stable (eps D/r) is shown to fail near the silhouette at the largest ratios.
namespace {

struct ExactSweepResult {
  int counted = 0, exact_wrong = 0, stable_wrong = 0;
};

template <class T>
ExactSweepResult exact_sweep(long double ratio, std::uint64_t seed) {
  Random random(seed);
  ExactSweepResult result;
  std::vector<long double> relative_offsets;
  for (int i = 0; i < 2001; ++i) relative_offsets.push_back(0.5L + i / 2000.0L);
  for (int k = 1; k <= 12; ++k) {
    for (int repeat = 0; repeat < 40; ++repeat) {
      relative_offsets.push_back(1 + std::pow(10.0L, -k) * random.uniform(1, 2));
      relative_offsets.push_back(1 - std::pow(10.0L, -k) * random.uniform(1, 2));
    }
  }
  const long double margin = 64 * std::numeric_limits<long double>::epsilon() * (ratio + 2);
  for (const long double relative_offset : relative_offsets) {
    const FarSphereCase<T> sample = far_sphere_case<T>(random, ratio, relative_offset);
    const Sphere<T>& sphere = sample.sphere;
    const Ray<T>& ray = sample.ray;
    if (std::abs(sample.relative) <= margin) continue;
    ++result.counted;
    const bool hits = sample.relative < 0;
    if (raykit::intersect(ray, sphere, raykit::exact).has_value() != hits) ++result.exact_wrong;
    if (raykit::intersect(ray, sphere, raykit::stable).has_value() != hits) ++result.stable_wrong;
  }
  return result;
}

}  // namespace

TEMPLATE_TEST_CASE("sphere exact: far/small sweep, every offset right", "[sweep][special]", float,
                   double) {
  using T = TestType;
  const std::vector<long double> ratios =
      std::is_same_v<T, float>
          ? std::vector<long double>{1e1L, 1e2L, 1e3L, 1e4L}
          : std::vector<long double>{1e1L, 1e2L, 1e4L, 1e6L, 1e8L, 1e10L, 1e12L};
  std::uint64_t seed = 0xe8ac75eedULL;
  int stable_wrong_at_largest = 0;
  for (const long double ratio : ratios) {
    const ExactSweepResult result = exact_sweep<T>(ratio, seed++);
    CAPTURE(double(ratio), result.counted, result.exact_wrong, result.stable_wrong);
    CHECK(result.counted >= 2200);
    CHECK(result.exact_wrong == 0);
    WARN("exact sweep " << (std::is_same_v<T, float> ? "float" : "double") << " D/r = "
                        << double(ratio) << ": " << result.counted << " offsets, exact wrong "
                        << result.exact_wrong << ", stable wrong " << result.stable_wrong);
    stable_wrong_at_largest = result.stable_wrong;
  }
  // The sweep can fail: near the silhouette stable's eps D/r error decides wrongly.
  CHECK(stable_wrong_at_largest > 0);
}

// t of exact against the long double reference on the families of "[accuracy]": within 2 ulp of
// the correctly rounded root (the reference carries 11 (double) or 40 (float) more bits, so on
// these well-conditioned roots its own error is a small fraction of an ulp: the measured error
// against it may exceed the distance to the correctly rounded value by at most 0.5 ulp plus
// that fraction). The inside family, where every method that rounds f = o - c loses several
// ulp, is where exact gains most.
TEMPLATE_TEST_CASE("sphere exact: t within 2 ulp of the exact root", "[accuracy]", float, double) {
  using T = TestType;
  Random random(0xacc0e8ac7ULL);
  ErrorStats outside, inside, far;
  constexpr int cases = 6000;
  for (int i = 0; i < cases; ++i) {
    const int family = i % 3;
    const long double radius = random.uniform(0.5L, 2);
    Wide center, origin, dir;
    if (family == 0) {
      center = random.in_cube(10);
      origin = center + random.uniform(2, 10) * radius * random.unit_vector();
      dir = random.uniform(0.5L, 2) * normalized(center + random.in_ball(0.9L * radius) - origin);
    } else if (family == 1) {
      center = random.in_cube(10);
      origin = center + random.in_ball(0.9L * radius);
      dir = random.uniform(0.5L, 2) * random.unit_vector();
    } else {
      origin = random.in_cube(10);
      const Wide u = random.unit_vector();
      center = origin + radius * random.log_uniform(10, std::is_same_v<T, float> ? 1e3L : 1e6L) * u +
               random.uniform(0, 0.5L) * radius * random.perpendicular_unit(u);
      dir = random.uniform(0.5L, 2) * u;
    }
    const Sphere<T> sphere = narrow_sphere<T>(center, radius);
    const Ray<T> ray{narrow<T>(origin), narrow<T>(dir)};
    const ReferenceRoots roots = reference_roots(ray, sphere);
    REQUIRE(roots.real);
    const ExpectedRoot expected = expected_root(roots);
    const auto hit = raykit::intersect(ray, sphere, raykit::exact);
    REQUIRE(hit);
    REQUIRE(hit->entering == expected.entering);
    (family == 0 ? outside : family == 1 ? inside : far).add(ulp_error(hit->t, expected.t));
  }
  WARN("exact t error vs long double, " << (std::is_same_v<T, float> ? "float" : "double")
                                        << " (ulp, worst/median): outside "
                                        << double(outside.worst()) << "/" << double(outside.median())
                                        << ", inside " << double(inside.worst()) << "/"
                                        << double(inside.median()) << ", far "
                                        << double(far.worst()) << "/" << double(far.median()));
  CHECK(outside.worst() <= 1.5);
  CHECK(inside.worst() <= 1.5);
  CHECK(far.worst() <= 1.5);
}
