// Tests for include/raykit/triangle/spawn.hpp: spawn_ray and spawn_ray_to never re-hit the
// triangle they leave, from the hits of every method.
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

// ---- spawn_ray ----------------------------------------------------------------------------------

namespace {

// The units in the last place of T at |x|.
template <class T>
T ulp_of(T x) {
  x = std::abs(x);
  return std::nextafter(x, std::numeric_limits<T>::infinity()) - x;
}

// Checks spawn_ray from `hit` on `tri` in direction `dir`: the origin strictly on the side of
// the plane dir points to, no exact re-hit, and a small offset (in ulps of the coordinates).
// Returns the offset in ulps.
template <class T>
T check_spawn(const Triangle<T>& tri, const TriangleHit<T>& hit, const Vec3<T>& dir) {
  const Ray<T> ray = raykit::spawn_ray(tri, hit, dir);
  // The primitive-generic form (the ray it came from is not needed) gives the same ray.
  const Ray<T> generic = raykit::spawn_ray(tri, Ray<T>{{0, 0, 0}, {1, 0, 0}}, hit, dir);
  CHECK((generic.origin == ray.origin && generic.dir == ray.dir && generic.tmax == ray.tmax));
  const int side = facing(tri, dir);
  const int origin_side = orient(tri, ray.origin);
  CHECK(origin_side != 0);
  if (side != 0) CHECK(origin_side == side);
  CHECK(ray.dir == dir);
  CHECK(ray.tmin == 0);
  CHECK(ray.tmax == std::numeric_limits<T>::infinity());
  CHECK_FALSE(raykit::intersect(ray, tri, raykit::exact));
  CHECK_FALSE(raykit::intersect(ray, tri, raykit::exact_half_open));
  const Vec3<T> p = hit.b0 * tri.a + hit.b1 * tri.b + hit.b2 * tri.c;
  T worst = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const T scale = std::max({std::abs(tri.a[k]), std::abs(tri.b[k]), std::abs(tri.c[k])});
    worst = std::max(worst, std::abs(ray.origin[k] - p[k]) / ulp_of(scale));
  }
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: spawn_ray leaves the triangle for good", "[special]", float, double) {
  using T = TestType;
  std::mt19937_64 random(668);
  std::uniform_real_distribution<T> exponent(-4, 4), unit(-1, 1), weight(0, 1);
  T worst_offset = 0;
  int spawned = 0;
  for (int i = 0; i < 3000; ++i) {
    // A triangle of size s around a centre up to 8 s away (coordinates ~ s), some of them
    // slivers; a hit of exact (and of watertight, moller_trumbore, projected: the bound covers
    // any method) at a random point, an edge point or a vertex.
    const T s = std::pow(T(10), exponent(random));
    const Vec3<T> centre = T(8) * s * Vec3<T>{unit(random), unit(random), unit(random)};
    Triangle<T> tri{centre + s * Vec3<T>{unit(random), unit(random), unit(random)},
                    centre + s * Vec3<T>{unit(random), unit(random), unit(random)},
                    centre + s * Vec3<T>{unit(random), unit(random), unit(random)}};
    if (i % 5 == 0) tri.c = tri.a + T(0.5) * (tri.b - tri.a) + T(1e-3) * s * random_unit<T>(random);
    const T w1 = weight(random), w2 = weight(random) * (1 - w1);
    Vec3<T> target = (1 - w1 - w2) * tri.a + w1 * tri.b + w2 * tri.c;
    if (i % 7 == 1) target = tri.b;
    const Vec3<T> dir = random_unit<T>(random);
    const Ray<T> ray{target - T(3) * s * dir, s * dir};
    for (int m = 0; m < 4; ++m) {
      const Hit<T> hit = m == 0   ? raykit::intersect(ray, tri, raykit::exact)
                         : m == 1 ? raykit::intersect(ray, tri, raykit::watertight)
                         : m == 2 ? raykit::intersect(ray, tri, raykit::moller_trumbore)
                                  : raykit::intersect(ray, tri, raykit::projected);
      if (!hit) continue;
      for (int r = 0; r < 6; ++r) {
        Vec3<T> out = random_unit<T>(random);
        if (r == 0) out = ray.dir;   // straight through
        if (r == 1) out = -ray.dir;  // straight back
        if (r == 2) {                // nearly tangent to the plane
          const Vec3<T> n = raykit::normalize(raykit::cross(tri.b - tri.a, tri.c - tri.a));
          out = raykit::cross(n, out) + T(1e-6) * n;
        }
        INFO("case " << i << " method " << m << " direction " << r);
        const T offset = check_spawn(tri, *hit, out);
        if (m == 0) worst_offset = std::max(worst_offset, offset);
        ++spawned;
      }
    }
  }
  WARN(type_name<T>() << ": spawn_ray offset from exact hits, worst " << worst_offset
                      << " ulp of the largest vertex coordinate");
  CHECK(spawned > 20000);
  CHECK(worst_offset <= 16);
  // An exactly hit vertex and an edge midpoint of the worked example, and spawn_ray_to: a target
  // on either side, the origin on the target's side, stopping short of it.
  const Triangle<T> tri = example_triangle<T>();
  for (const Ray<T>& ray : {Ray<T>{{0, 0, 5}, {0, 0, -1}}, Ray<T>{{2, 0, 5}, {0, 0, -1}},
                            Ray<T>{{1, 1, 1}, {1, 1, -3}}}) {
    const Hit<T> hit = raykit::intersect(ray, tri, raykit::exact);
    REQUIRE(hit);
    check_spawn(tri, *hit, Vec3<T>{1, 2, 3});
    check_spawn(tri, *hit, Vec3<T>{1, 2, -3});
    check_spawn(tri, *hit, Vec3<T>{1, 2, 0});  // parallel: either side, never a hit
    for (const Vec3<T>& target : {Vec3<T>{5, 6, 7}, Vec3<T>{-3, 1, -2}, Vec3<T>{1, 1, T(1e-3)}}) {
      const Ray<T> shadow = raykit::spawn_ray_to(tri, *hit, target);
      CHECK(orient(tri, shadow.origin) == orient(tri, target));
      CHECK(shadow.tmax < 1);
      CHECK(shadow.tmax > T(0.999));
      CHECK_FALSE(raykit::intersect(shadow, tri, raykit::exact));
      const Vec3<T> end = raykit::point_at(shadow, T(1));
      CHECK(raykit::length(end - target) <= 4 * std::numeric_limits<T>::epsilon() * 10);
    }
  }
  static_assert(noexcept(raykit::spawn_ray(Triangle<T>{}, TriangleHit<T>{}, Vec3<T>{})));
  static_assert(noexcept(raykit::spawn_ray_to(Triangle<T>{}, TriangleHit<T>{}, Vec3<T>{})));
}
