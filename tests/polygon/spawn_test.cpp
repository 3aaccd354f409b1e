// Tests for include/raykit/polygon/spawn.hpp: spawn_ray and spawn_ray_to from projected,
// triangulated and exact polygon hits, both precisions, scales from 2^-30 to 2^30 (float) and
// 2^-300 to 2^300 (double), on exactly planar lattice polygons, rounded (nearly planar) and
// warped ones. Sides are decided with GMP rationals against the exact method's plane
// N·(x - v0) = 0 (N the exact Newell normal, support/spawn.hpp's Q3); re-hits with the exact
// method, with the CGAL oracle on the planar family, and with the fast methods when their
// computed n·dir has the side's sign.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/oracle.hpp"
#include "raykit/polygon/spawn.hpp"
#include "support/spawn.hpp"

namespace {

using raykit::Plane;
using raykit::PolygonHit;
using raykit::PolygonView;
using raykit::Ray;
using raykit::Vec3;
using namespace raykit_test;

// The exact Newell normal N = sum (v_i - v0) x (v_{i+1} - v0) and vertex 0.
struct ExactPlane {
  Q3 normal, v0;
};
template <class T>
ExactPlane exact_plane(const std::vector<Vec3<T>>& vertices) {
  ExactPlane plane{{0, 0, 0}, q3(vertices[0])};
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    plane.normal = plane.normal + qcross(q3(vertices[i]) - plane.v0, q3(vertices[i + 1]) - plane.v0);
  }
  return plane;
}
template <class T>
int exact_side(const ExactPlane& plane, const Vec3<T>& x) {
  return sgn(qdot(plane.normal, q3(x) - plane.v0));
}
template <class T>
int requested_side(const ExactPlane& plane, const Vec3<T>& direction) {
  const int side = sgn(qdot(plane.normal, q3(direction)));
  return side != 0 ? side : 1;
}

// The checks every spawned ray must pass (see the file comment).
template <class T>
void check_origin(const std::vector<Vec3<T>>& vertices, const ExactPlane& plane, bool planar,
                  const Ray<T>& spawned, int side) {
  const PolygonView<T> polygon{vertices.data(), vertices.size()};
  REQUIRE(raykit::is_valid(spawned));
  CHECK(exact_side(plane, spawned.origin) == side);
  const int dir_side = sgn(qdot(plane.normal, q3(spawned.dir)));
  if (dir_side == side || dir_side == 0) {
    CHECK_FALSE(raykit::intersect(spawned, polygon, raykit::exact));
    if (planar) CHECK_FALSE(raykit::oracle::intersect(spawned, polygon).hit);
  }
  const std::optional<Plane<T>> rounded = raykit::polygon_plane(polygon);
  if (!rounded) return;
  CHECK(computed_sign(dot(rounded->normal, spawned.origin) + rounded->d) == side);
  if (computed_sign(dot(rounded->normal, spawned.dir)) == side) {
    CHECK_FALSE(raykit::intersect(spawned, polygon, raykit::projected));
    CHECK_FALSE(raykit::intersect(spawned, polygon, raykit::triangulated));
  }
}

// One polygon of the three families, scaled by 2^exponent:
//   planar (i % 3 == 0): integer vertices of a star polygon around (cx, cy) on the lattice plane
//     z = e - a x - b y (a, b small integers), exactly planar at every scale; the directions
//     (1, 0, -a), (0, 1, -b), (b, -a, 0) are exactly parallel to it;
//   rounded (i % 3 == 1): a star polygon in a random plane, its vertices rounded to T;
//   warped (i % 3 == 2): the same with every vertex moved off the plane by up to 1e-4 of the
//     radius, so that the exact method's plane through v0 and the fast methods' plane through
//     the centroid are far apart compared with rounding.
// A ray from 1..10 radii away aimed at a point near the centre.
template <class T>
struct PolygonCase {
  std::vector<Vec3<T>> vertices;
  bool planar, warped;
  std::vector<Vec3<T>> parallel;
  Vec3<T> centre, normal;  // normal: approximately unit
  T radius;
};

template <class T>
PolygonCase<T> polygon_case(std::mt19937_64& random, int i, int exponent) {
  std::uniform_real_distribution<T> unit(-1, 1), fraction(0, 1);
  std::uniform_int_distribution<int> count(3, 12), coefficient(-6, 6);
  const int m = count(random);
  std::vector<T> angles(static_cast<std::size_t>(m));
  for (T& angle : angles) angle = T(6.283185307179586) * fraction(random);
  std::sort(angles.begin(), angles.end());
  const T s = std::ldexp(T(1), exponent);
  PolygonCase<T> c;
  c.planar = i % 3 == 0;
  c.warped = i % 3 == 2;
  if (c.planar) {
    const T a = T(coefficient(random)), b = T(coefficient(random)), e = T(coefficient(random) * 100);
    const T cx = std::round(300 * unit(random)), cy = std::round(300 * unit(random));
    const T radius = 1000;
    for (const T angle : angles) {
      const T r = radius * (T(0.3) + T(0.7) * fraction(random));
      const T x = std::round(cx + r * std::cos(angle)), y = std::round(cy + r * std::sin(angle));
      c.vertices.push_back(s * Vec3<T>{x, y, e - a * x - b * y});
    }
    c.centre = s * Vec3<T>{cx, cy, e - a * cx - b * cy};
    c.normal = raykit::normalize(Vec3<T>{a, b, 1});
    c.radius = s * radius;
    c.parallel = {Vec3<T>{1, 0, -a}, Vec3<T>{0, 1, -b}, Vec3<T>{b, -a, 0}};
    if (a == 0 && b == 0) c.parallel.pop_back();
  } else {
    c.normal = random_unit<T>(random);
    const Vec3<T> u = raykit::normalize(raykit::cross(c.normal, random_unit<T>(random)));
    const Vec3<T> v = raykit::cross(c.normal, u);
    c.centre = T(4) * s * Vec3<T>{unit(random), unit(random), unit(random)};
    c.radius = s;
    for (const T angle : angles) {
      const T r = s * (T(0.3) + T(0.7) * fraction(random));
      const T warp = c.warped ? T(1e-4) * s * unit(random) : T(0);
      c.vertices.push_back(c.centre + (r * std::cos(angle)) * u + (r * std::sin(angle)) * v + warp * c.normal);
    }
  }
  return c;
}

}  // namespace

TEMPLATE_TEST_CASE("polygon spawn_ray: the origin on the requested side, never a re-hit",
                   "[special]", float, double) {
  using T = TestType;
  std::mt19937_64 random(0x5ba3e9017aULL);
  const int max_exponent = std::is_same_v<T, float> ? 30 : 300;
  std::uniform_int_distribution<int> exponent(-max_exponent, max_exponent);
  std::uniform_real_distribution<T> unit(-1, 1), distance(1, 10);
  SpawnTally<T> tally;
  int fast_hits = 0;
  for (int i = 0; i < 1200; ++i) {
    const PolygonCase<T> c = polygon_case<T>(random, i, exponent(random));
    const PolygonView<T> polygon{c.vertices.data(), c.vertices.size()};
    const ExactPlane plane = exact_plane(c.vertices);
    const Vec3<T> aim = c.centre + (T(0.1) * c.radius) * Vec3<T>{unit(random), unit(random), unit(random)};
    Vec3<T> toward = random_unit<T>(random);
    if (std::abs(dot(toward, c.normal)) < T(0.05)) toward = toward + T(0.1) * c.normal;
    const Ray<T> ray{aim - (distance(random) * c.radius) * toward, toward};
    std::vector<Vec3<T>> targets;
    for (const T height : {T(1), T(-1), T(1e-3), T(-1e-3)})
      targets.push_back(aim + (T(3) * c.radius) * random_unit<T>(random) + (height * c.radius) * c.normal);
    const auto requested = [&plane](const Vec3<T>& direction) { return requested_side(plane, direction); };
    const auto point_side = [&plane](const Vec3<T>& x) { return exact_side(plane, x); };
    const auto check = [&](const Ray<T>& out, int side) { check_origin(c.vertices, plane, c.planar, out, side); };
    for (int method = 0; method < 3; ++method) {
      const auto hit = method == 0   ? raykit::intersect(ray, polygon, raykit::projected)
                       : method == 1 ? raykit::intersect(ray, polygon, raykit::triangulated)
                                     : raykit::intersect(ray, polygon, raykit::exact);
      if (!hit) continue;
      if (method < 2) ++fast_hits;
      INFO("case " << i << " method " << method << " planar " << c.planar);
      // Offsets measured from exact hits, in ulps of the largest coordinate (not on a warped
      // polygon, whose two planes are far apart).
      const Vec3<T> p = raykit::point_at(ray, hit->t);
      const T scale = method == 2 && !c.warped
                          ? std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), std::abs(c.centre.x),
                                      std::abs(c.centre.y), std::abs(c.centre.z), c.radius})
                          : T(0);
      spawn_and_check(polygon, ray, *hit, c.normal, c.parallel, targets, scale, random, requested,
                      point_side, check, tally);
    }
  }
  check_tally(tally, "polygon", 2000);
  CHECK(fast_hits > 1000);
  static_assert(noexcept(raykit::spawn_ray(PolygonView<T>{}, Ray<T>{}, PolygonHit<T>{}, Vec3<T>{})));
  static_assert(noexcept(raykit::spawn_ray_to(PolygonView<T>{}, Ray<T>{}, PolygonHit<T>{}, Vec3<T>{})));
}

// Worked example: the square [0,2]^2 at z = 1, hit at (1, 1, 1) from above. The origin moves along
// z only, to the side asked for; a polygon without area (collinear vertices) has no sides.
TEMPLATE_TEST_CASE("polygon spawn_ray: a worked example", "[unit]", float, double) {
  using T = TestType;
  const std::vector<Vec3<T>> square{{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}};
  const PolygonView<T> polygon{square.data(), square.size()};
  const Ray<T> ray{{1, 1, 4}, {0, 0, -1}};
  const auto hit = raykit::intersect(ray, polygon, raykit::exact);
  REQUIRE(hit);
  REQUIRE(hit->t == 3);
  const Ray<T> up = raykit::spawn_ray(polygon, ray, *hit, Vec3<T>{0, 1, 1});
  CHECK(up.origin.x == 1);
  CHECK(up.origin.y == 1);
  CHECK(up.origin.z > 1);
  CHECK(up.origin.z < 1 + 64 * std::numeric_limits<T>::epsilon());
  CHECK(raykit::spawn_ray(polygon, ray, *hit, Vec3<T>{0, 1, -1}).origin.z < 1);
  CHECK(raykit::spawn_ray(polygon, ray, *hit, Vec3<T>{0, 1, 0}).origin.z > 1);  // parallel: +N
  CHECK(raykit::spawn_ray_to(polygon, ray, *hit, Vec3<T>{5, 5, -3}).origin.z < 1);
  CHECK(raykit::spawn_ray_to(polygon, ray, *hit, Vec3<T>{5, 5, 1}).origin.z > 1);  // in the plane
  // Wound the other way, N points down: "parallel" now gets the -z side.
  const std::vector<Vec3<T>> reversed(square.rbegin(), square.rend());
  CHECK(raykit::spawn_ray(PolygonView<T>{reversed.data(), reversed.size()}, ray, *hit, Vec3<T>{0, 1, 0})
            .origin.z < 1);
  const std::vector<Vec3<T>> collinear{{0, 0, 1}, {1, 1, 1}, {2, 2, 1}};
  CHECK(raykit::spawn_ray(PolygonView<T>{collinear.data(), collinear.size()}, ray, *hit, Vec3<T>{0, 0, 1})
            .origin == Vec3<T>{1, 1, 1});
}
