// Tests for include/raykit/sphere.hpp and sphere/types.hpp: the worked examples and special
// cases every method must get right (naive, stable and exact alike), the default method, the
// outward normal and is_valid. Each method's own tests: tests/sphere/*_test.cpp.
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/sphere.hpp"
#include "sphere/support.hpp"

namespace {

using namespace raykit_test;

// Runs `check(method, name)` for every method, so every worked example is checked for each.
template <class Check>
void for_each_method(Check&& check) {
  check(raykit::naive, "naive");
  check(raykit::stable, "stable");
  check(raykit::exact, "exact");
}

}  // namespace

TEMPLATE_TEST_CASE("sphere: generic hit along an axis", "[unit]", float, double) {
  using T = TestType;
  const Ray<T> ray{{0, 0, 0}, {0, 0, 1}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto hit = raykit::intersect(ray, unit_sphere_at_z5<T>(), method);
    REQUIRE(hit);
    CHECK(hit->t == 4);
    CHECK(hit->entering);
    const Vec3<T> point = raykit::point_at(ray, hit->t);
    CHECK(raykit::sphere_normal(unit_sphere_at_z5<T>(), point) == Vec3<T>{0, 0, -1});
  });
}

// An oblique ray with exact roots. d = (1,2,2), A = 9; e = (-6,0,3) is perpendicular to d
// (-6 + 0 + 6 = 0), |e|^2 = 45. Origin o = c - 5 d + e, so f = -5 d + e = (-11,-10,-7),
// |f|^2 = 270, and |f + t d|^2 = |e|^2 + 9 (t - 5)^2 = r^2 = 81 gives t = 5 -+ 2 = 3, 7.
// Naive: B = -90, C = 189, B^2 - 4AC = 8100 - 6804 = 1296 = 36^2, t = (90 -+ 36) / 18.
// Stable: b = -45, b/A = -5, l = e, discriminant = 9 (81 - 45) = 324 = 18^2, q = 63,
// q/A = 7, C/q = 189/63 = 3. All exact.
TEMPLATE_TEST_CASE("sphere: generic oblique hit", "[unit]", float, double) {
  using T = TestType;
  const Sphere<T> sphere{{1, -2, 3}, 9};
  const Ray<T> ray{{-10, -12, -4}, {1, 2, 2}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto hit = raykit::intersect(ray, sphere, method);
    REQUIRE(hit);
    CHECK(hit->t == 3);
    CHECK(hit->entering);
    // The hit point (-7,-6,2) is 9 from the centre: (-8,-4,-1) has length^2 81.
    CHECK(raykit::point_at(ray, hit->t) == Vec3<T>{-7, -6, 2});
    // From inside (tmin past the entry), the exit at 7.
    Ray<T> from_inside = ray;
    from_inside.tmin = 4;
    const auto exit = raykit::intersect(from_inside, sphere, method);
    REQUIRE(exit);
    CHECK(exit->t == 7);
    CHECK_FALSE(exit->entering);
  });
}

// t is in units of dir. dir = (0,0,2): A = 4, roots 4/2 = 2 and 6/2 = 3
// (naive: B = -20, C = 24, B^2 - 4AC = 16, t = (20 -+ 4)/8; stable: b = -10, l = 0,
// discriminant 4, q = 12, q/A = 3, C/q = 2). dir = (0,0,0.5): roots 8 and 12.
TEMPLATE_TEST_CASE("sphere: unnormalised directions", "[unit]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto long_dir = raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 2}}, unit_sphere_at_z5<T>(),
                                            method);
    REQUIRE(long_dir);
    CHECK(long_dir->t == 2);
    CHECK(long_dir->entering);
    const auto short_dir = raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, T(0.5)}},
                                             unit_sphere_at_z5<T>(), method);
    REQUIRE(short_dir);
    CHECK(short_dir->t == 8);
    CHECK(short_dir->entering);
  });
}

// Radius 1 at (0,1,5); the z axis touches it at (0,0,5). f = (0,-1,-5), A = 1, C = 26 - 1 = 25.
// Naive: B = -10, B^2 - 4AC = 100 - 100 = 0 exactly, t = 10/2 = 5. Stable: b = -5,
// l = (0,-1,0), discriminant = 1 (1 - 1) = 0 exactly, t = -b/A = 5. A tangent ray touches but
// never goes inside: entering == false (sphere/types.hpp, SphereHit).
TEMPLATE_TEST_CASE("sphere: tangent ray touches exactly once", "[unit][special]", float, double) {
  using T = TestType;
  const Sphere<T> sphere{{0, 1, 5}, 1};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const Ray<T> ray{{0, 0, 0}, {0, 0, 1}};
    const auto hit = raykit::intersect(ray, sphere, method);
    REQUIRE(hit);
    CHECK(hit->t == 5);
    CHECK_FALSE(hit->entering);
    // Closed bounds hold at the touching point, and nothing lies beyond it.
    CHECK(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, 5, 5}, sphere, method));
    CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, next_up(T(5))}, sphere, method));
    CHECK_FALSE(
        raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, 0, next_down(T(5))}, sphere, method));
    // Moved 2^-10 away from the centre it misses: l = (0, -1 - 2^-10, 0), l·l = 1 + 2^-9 + 2^-20
    // (exact in float), discriminant -(2^-9 + 2^-20) < 0.
    CHECK_FALSE(raykit::intersect(Ray<T>{{0, -T(1) / 1024, 0}, {0, 0, 1}}, sphere, method));
  });
}

// q == 0: the origin is on the surface and the ray is tangent there (b = 0 and a zero
// discriminant). Unit sphere at (0,0,5), origin (0,0,4), dir +x: f = (0,0,-1), b = 0,
// l = f, discriminant = 1 (1 - 1) = 0, the touching point is t = 0. No 0/0 anywhere.
TEMPLATE_TEST_CASE("sphere: tangent at the origin (q == 0)", "[unit][special]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto hit = raykit::intersect(Ray<T>{{0, 0, 4}, {1, 0, 0}}, unit_sphere_at_z5<T>(), method);
    REQUIRE(hit);
    CHECK(hit->t == 0);
    CHECK_FALSE(hit->entering);
    CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 4}, {1, 0, 0}, next_up(T(0))},
                                  unit_sphere_at_z5<T>(), method));
  });
}

// Origin inside: the exit root. From the centre (0,0,5): f = 0, roots -1 and 1 (stable: b = 0,
// discriminant 1, q = -copysign(1, 0) = -1, q/A = -1, C/q = -1/-1 = 1). From (0,0,5.5):
// f = (0,0,0.5), b = 0.5 > 0, roots -1.5 and 0.5 (q = -1.5, q/A = -1.5, C/q = -0.75/-1.5 = 0.5).
// From (0,0,4.5), b = -0.5 < 0: roots -0.5 and 1.5 (q = 1.5, C/q = -0.75/1.5 = -0.5).
TEMPLATE_TEST_CASE("sphere: origin inside returns the exit", "[unit]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto from_centre = raykit::intersect(Ray<T>{{0, 0, 5}, {0, 0, 1}}, unit_sphere_at_z5<T>(),
                                               method);
    REQUIRE(from_centre);
    CHECK(from_centre->t == 1);
    CHECK_FALSE(from_centre->entering);
    const auto past_centre = raykit::intersect(Ray<T>{{0, 0, T(5.5)}, {0, 0, 1}},
                                               unit_sphere_at_z5<T>(), method);
    REQUIRE(past_centre);
    CHECK(past_centre->t == T(0.5));
    CHECK_FALSE(past_centre->entering);
    const auto before_centre = raykit::intersect(Ray<T>{{0, 0, T(4.5)}, {0, 0, 1}},
                                                 unit_sphere_at_z5<T>(), method);
    REQUIRE(before_centre);
    CHECK(before_centre->t == T(1.5));
    CHECK_FALSE(before_centre->entering);
  });
}

// A sphere behind the origin: along -z the roots are -6 and -4, both below tmin = 0. With
// tmin = -10 the same line enters at -6: behind-origin roots are rejected by tmin alone.
TEMPLATE_TEST_CASE("sphere: behind the origin", "[unit][special]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    CHECK_FALSE(
        raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, -1}}, unit_sphere_at_z5<T>(), method));
    const auto with_negative_tmin =
        raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, -1}, -10}, unit_sphere_at_z5<T>(), method);
    REQUIRE(with_negative_tmin);
    CHECK(with_negative_tmin->t == -6);
    CHECK(with_negative_tmin->entering);
  });
}

// Origin exactly on the surface, (0,0,4): f = (0,0,-1), C = 0. Inward (+z): roots 0 and 2, the
// ray enters at t = 0 (naive: B = -2, discriminant 4, t = (2 -+ 2)/2; stable: q = 2, q/A = 2,
// C/q = 0). Outward (-z): roots -2 and 0, it leaves at t = 0 (stable: q = -2, C/q = -0, which
// the hit reports as +0).
TEMPLATE_TEST_CASE("sphere: origin on the surface", "[unit][special]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto inward = raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, 1}}, unit_sphere_at_z5<T>(),
                                          method);
    REQUIRE(inward);
    CHECK(inward->t == 0);
    CHECK(inward->entering);
    const auto outward = raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, -1}}, unit_sphere_at_z5<T>(),
                                           method);
    REQUIRE(outward);
    CHECK(outward->t == 0);
    CHECK_FALSE(std::signbit(outward->t));
    CHECK_FALSE(outward->entering);
    // Excluding t = 0: inward the exit at 2, outward nothing.
    const auto inward_later = raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, 1}, next_up(T(0))},
                                                unit_sphere_at_z5<T>(), method);
    REQUIRE(inward_later);
    CHECK(inward_later->t == 2);
    CHECK_FALSE(inward_later->entering);
    CHECK_FALSE(raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, -1}, next_up(T(0))},
                                  unit_sphere_at_z5<T>(), method));
  });
}

// [tmin, tmax] is closed; roots 4 and 6 (see unit_sphere_at_z5).
TEMPLATE_TEST_CASE("sphere: closed bounds", "[unit]", float, double) {
  using T = TestType;
  const auto hit_with = [](T tmin, T tmax, auto method) {
    return raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, tmin, tmax}, unit_sphere_at_z5<T>(),
                             method);
  };
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // A hit exactly at tmax counts.
    const auto at_tmax = hit_with(0, 4, method);
    REQUIRE(at_tmax);
    CHECK(at_tmax->t == 4);
    CHECK(at_tmax->entering);
    // tmax just below the near root: the far root 6 is beyond tmax too, so a miss.
    CHECK_FALSE(hit_with(0, next_down(T(4)), method));
    // A hit exactly at tmin counts.
    const auto at_tmin = hit_with(4, inf<T>(), method);
    REQUIRE(at_tmin);
    CHECK(at_tmin->t == 4);
    CHECK(at_tmin->entering);
    // tmin just past the near root: the exit at 6.
    const auto past_entry = hit_with(next_up(T(4)), inf<T>(), method);
    REQUIRE(past_entry);
    CHECK(past_entry->t == 6);
    CHECK_FALSE(past_entry->entering);
    // The degenerate interval [6, 6] and [4, 4].
    const auto only_six = hit_with(6, 6, method);
    REQUIRE(only_six);
    CHECK(only_six->t == 6);
    CHECK(hit_with(4, 4, method));
    // Past the exit, and a segment strictly inside the ball: no surface point in range.
    CHECK_FALSE(hit_with(next_up(T(6)), inf<T>(), method));
    CHECK_FALSE(hit_with(T(4.5), T(5.5), method));
    // A segment that ends exactly on the exit.
    const auto ends_on_exit = hit_with(5, 6, method);
    REQUIRE(ends_on_exit);
    CHECK(ends_on_exit->t == 6);
  });
}

TEMPLATE_TEST_CASE("sphere: default method is stable", "[unit]", float, double) {
  using T = TestType;
  const Sphere<T> sphere{{1, -2, 3}, 9};
  const Ray<T> rays[] = {{{-10, -12, -4}, {1, 2, 2}},
                         {{0, 0, 0}, {T(0.3), T(-0.2), T(0.9)}},
                         {{T(0.1), T(0.7), T(-20)}, {0, 0, 1}, T(0.5), T(30)}};
  for (const Ray<T>& ray : rays) {
    const auto by_default = raykit::intersect(ray, sphere);
    const auto by_stable = raykit::intersect(ray, sphere, raykit::stable);
    REQUIRE(by_default.has_value() == by_stable.has_value());
    REQUIRE(by_default);
    CHECK(by_default->t == by_stable->t);
    CHECK(by_default->entering == by_stable->entering);
  }
}

TEMPLATE_TEST_CASE("sphere: outward normal", "[unit]", float, double) {
  using T = TestType;
  const Sphere<T> sphere{{1, 2, 3}, 2};
  CHECK(raykit::sphere_normal(sphere, Vec3<T>{3, 2, 3}) == Vec3<T>{1, 0, 0});
  CHECK(raykit::sphere_normal(sphere, Vec3<T>{1, 0, 3}) == Vec3<T>{0, -1, 0});
  CHECK(raykit::sphere_normal(sphere, Vec3<T>{1, 2, 5}) == Vec3<T>{0, 0, 1});
  // Off the surface the same formula, no longer unit: (x - c) / r = (0, 0, 3) / 2.
  CHECK(raykit::sphere_normal(sphere, Vec3<T>{1, 2, 6}) == Vec3<T>{0, 0, T(1.5)});
  // On the oblique example's hit point, unit length up to rounding.
  const Vec3<T> n = raykit::sphere_normal(Sphere<T>{{1, -2, 3}, 9}, Vec3<T>{-7, -6, 2});
  CHECK(raykit::length(n) == Approx(1).epsilon(4 * std::numeric_limits<T>::epsilon()));
  CHECK(n.x < 0);
}

// ---- special cases -----------------------------------------------------------------------------

TEMPLATE_TEST_CASE("sphere: invalid rays never hit", "[special]", float, double) {
  using T = TestType;
  const Vec3<T> origin{0, 0, 0};
  const Vec3<T> dir{0, 0, 1};
  std::vector<Ray<T>> invalid;
  for (const T bad : {nan<T>(), inf<T>(), -inf<T>()}) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<T> bad_origin = origin;
      Vec3<T> bad_dir = dir;
      (axis == 0 ? bad_origin.x : axis == 1 ? bad_origin.y : bad_origin.z) = bad;
      (axis == 0 ? bad_dir.x : axis == 1 ? bad_dir.y : bad_dir.z) = bad;
      invalid.push_back({bad_origin, dir});
      invalid.push_back({origin, bad_dir});
    }
  }
  invalid.push_back({origin, {0, 0, 0}});
  invalid.push_back({origin, {-T(0), T(0), -T(0)}});
  invalid.push_back({origin, dir, nan<T>()});
  invalid.push_back({origin, dir, 0, nan<T>()});
  invalid.push_back({origin, dir, nan<T>(), nan<T>()});
  invalid.push_back({origin, dir, 5, 4});  // tmin > tmax, although 4 and 5 are near the roots
  for (const Ray<T>& ray : invalid) {
    CAPTURE(ray.origin.x, ray.origin.y, ray.origin.z, ray.dir.x, ray.dir.y, ray.dir.z, ray.tmin,
            ray.tmax);
    CHECK_FALSE(raykit::intersect(ray, unit_sphere_at_z5<T>(), raykit::naive));
    CHECK_FALSE(raykit::intersect(ray, unit_sphere_at_z5<T>(), raykit::stable));
    CHECK_FALSE(raykit::intersect(ray, unit_sphere_at_z5<T>()));
  }
  // The same ray with valid values hits, so the misses above are the invalid parts' doing.
  CHECK(raykit::intersect(Ray<T>{origin, dir}, unit_sphere_at_z5<T>()));
}

TEMPLATE_TEST_CASE("sphere: invalid spheres never hit", "[special]", float, double) {
  using T = TestType;
  const Ray<T> ray{{0, 0, 0}, {0, 0, 1}};  // passes through every centre below
  const Sphere<T> invalid[] = {
      {{0, 0, 5}, 0},         {{0, 0, 5}, -T(0)},        {{0, 0, 5}, -1},
      {{0, 0, 5}, nan<T>()},  {{0, 0, 5}, inf<T>()},     {{0, 0, 5}, -inf<T>()},
      {{0, 0, nan<T>()}, 1},  {{nan<T>(), 0, 5}, 1},     {{0, inf<T>(), 5}, 1},
      {{0, 0, -inf<T>()}, 1}, {{0, 0, 0}, 0},  // radius 0 at the origin itself: still no sphere
  };
  for (const Sphere<T>& sphere : invalid) {
    CAPTURE(sphere.center.x, sphere.center.y, sphere.center.z, sphere.radius);
    CHECK_FALSE(raykit::is_valid(sphere));
    CHECK_FALSE(raykit::intersect(ray, sphere, raykit::naive));
    CHECK_FALSE(raykit::intersect(ray, sphere, raykit::stable));
  }
  // The smallest positive radius is a sphere; a ray through its centre hits it.
  const Sphere<T> tiny{{0, 0, 5}, std::numeric_limits<T>::denorm_min()};
  CHECK(raykit::is_valid(tiny));
  CHECK(raykit::intersect(ray, tiny, raykit::stable));
}

TEMPLATE_TEST_CASE("sphere: tmin = -0.0 is an ordinary ray", "[special]", float, double) {
  using T = TestType;
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    const auto hit = raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, -T(0)}, unit_sphere_at_z5<T>(),
                                       method);
    REQUIRE(hit);
    CHECK(hit->t == 4);
    // The on-surface origin hits at t = 0 (which is >= -0.0).
    const auto on_surface = raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, 1}, -T(0)},
                                              unit_sphere_at_z5<T>(), method);
    REQUIRE(on_surface);
    CHECK(on_surface->t == 0);
    CHECK(on_surface->entering);
    // [-0.0, -0.0] still contains the t = 0 touch.
    CHECK(raykit::intersect(Ray<T>{{0, 0, 4}, {0, 0, -1}, -T(0), -T(0)}, unit_sphere_at_z5<T>(),
                            method));
  });
}

// Scaling every position and the radius by a power of two s scales every intermediate exactly
// (squares by s^2), so the roots of the unit example become exactly 4s and 6s. Scaling only the
// direction by s divides t by s. The scales are chosen so that no square over- or underflows:
// float squares of 6 * 2^50 are about 2^105 < 2^128, of 2^-50 about 2^-100 > 2^-126.
TEMPLATE_TEST_CASE("sphere: huge and tiny scales", "[special]", float, double) {
  using T = TestType;
  const int exponent = std::is_same_v<T, float> ? 50 : 400;
  for (const int e : {exponent, -exponent}) {
    const T s = std::ldexp(T(1), e);
    CAPTURE(e);
    for_each_method([&](auto method, const char* name) {
      INFO(name);
      const Sphere<T> scaled_sphere{{0, 0, 5 * s}, s};
      const auto hit = raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}}, scaled_sphere, method);
      REQUIRE(hit);
      CHECK(hit->t == 4 * s);
      CHECK(hit->entering);
      const auto exit =
          raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, 1}, 5 * s}, scaled_sphere, method);
      REQUIRE(exit);
      CHECK(exit->t == 6 * s);
      // Oblique example, scaled: roots 3s and 7s.
      const auto oblique = raykit::intersect(
          Ray<T>{{-10 * s, -12 * s, -4 * s}, {1, 2, 2}}, Sphere<T>{{s, -2 * s, 3 * s}, 9 * s},
          method);
      REQUIRE(oblique);
      CHECK(oblique->t == 3 * s);
      // Only the direction scaled: t in units of dir.
      const auto scaled_dir =
          raykit::intersect(Ray<T>{{0, 0, 0}, {0, 0, s}}, unit_sphere_at_z5<T>(), method);
      REQUIRE(scaled_dir);
      CHECK(scaled_dir->t == 4 / s);
    });
  }
}
