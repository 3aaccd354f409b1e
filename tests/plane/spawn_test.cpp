// Tests for include/raykit/plane/spawn.hpp: spawn_ray and spawn_ray_to from naive and exact
// plane hits, both precisions, scales from 2^-60 to 2^60 (float) and 2^-300 to 2^300 (double).
// Sides are decided with GMP rationals (support/spawn.hpp) and re-hits with the exact method and
// the CGAL oracle: the origin is strictly on the requested side, exact never meets the plane
// again, and the plane value naive computes at the origin has the side's sign.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/oracle.hpp"
#include "raykit/plane/spawn.hpp"
#include "support/spawn.hpp"

namespace {

using raykit::Plane;
using raykit::PlaneHit;
using raykit::Ray;
using raykit::Vec3;
using namespace raykit_test;

// The exact sign of n·x + D.
template <class T>
int exact_side(const Plane<T>& plane, const Vec3<T>& x) {
  return sgn(qdot(q3(plane.normal), q3(x)) + rational(plane.d));
}

// The side spawn_ray must choose for `direction`: the exact sign of n·direction, +1 if parallel.
template <class T>
int requested_side(const Plane<T>& plane, const Vec3<T>& direction) {
  const int side = sgn(qdot(q3(plane.normal), q3(direction)));
  return side != 0 ? side : 1;
}

// The checks every spawned ray must pass: the origin strictly on `side` (exactly, and as naive
// computes the plane value), no exact re-hit (raykit's exact method and the CGAL oracle) when
// the direction does not point back, and no naive re-hit when its computed n·dir has the side's
// sign too.
template <class T>
void check_origin(const Plane<T>& plane, const Ray<T>& spawned, int side) {
  REQUIRE(raykit::is_valid(spawned));
  CHECK(exact_side(plane, spawned.origin) == side);
  CHECK(computed_sign(dot(plane.normal, spawned.origin) + plane.d) == side);
  const int dir_side = sgn(qdot(q3(plane.normal), q3(spawned.dir)));
  if (dir_side == side || dir_side == 0) {
    CHECK_FALSE(raykit::intersect(spawned, plane, raykit::exact));
    CHECK_FALSE(raykit::oracle::intersect(spawned, plane).hit);
  }
  if (computed_sign(dot(plane.normal, spawned.dir)) == side) {
    CHECK_FALSE(raykit::intersect(spawned, plane, raykit::naive));
  }
}

// Directions exactly parallel to the plane (n·d == 0 in exact arithmetic).
template <class T>
std::vector<Vec3<T>> parallel_directions(const Vec3<T>& n) {
  std::vector<Vec3<T>> directions;
  for (const Vec3<T>& d : {Vec3<T>{n.y, -n.x, 0}, Vec3<T>{0, n.z, -n.y}, Vec3<T>{-n.z, 0, n.x}}) {
    if (!raykit::is_zero(d)) directions.push_back(d);
  }
  return directions;
}

}  // namespace

TEMPLATE_TEST_CASE("plane spawn_ray: the origin on the requested side, never a re-hit", "[special]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 random(0x5ba3e91a7eULL);
  const int max_exponent = std::is_same_v<T, float> ? 60 : 300;
  std::uniform_int_distribution<int> exponent(-max_exponent, max_exponent);
  std::uniform_int_distribution<int> normal_exponent(-20, 20);
  std::uniform_real_distribution<T> unit(-1, 1), distance(1, 10);
  SpawnTally<T> tally;
  for (int i = 0; i < 1500; ++i) {
    // A plane through a point of the cube [-8s, 8s]^3 with a random normal of any length, one in
    // five axis-aligned and one in five with a zero component; a ray from 1..10 s away aimed at
    // a point of the plane, one in four grazing (direction within 1e-3 of the plane).
    const T s = std::ldexp(T(1), exponent(random));
    Vec3<T> n = std::ldexp(T(1), normal_exponent(random)) * random_unit<T>(random);
    if (i % 5 == 1) n = Vec3<T>{0, n.y, 0};
    if (i % 5 == 2) n = Vec3<T>{n.x, 0, n.z};
    const Vec3<T> point = T(8) * s * Vec3<T>{unit(random), unit(random), unit(random)};
    const Plane<T> plane = raykit::plane_from_point_normal(point, n);
    const Vec3<T> unit_normal = raykit::normalize(n);
    const Vec3<T> in_plane = raykit::normalize(raykit::cross(unit_normal, random_unit<T>(random)));
    const Vec3<T> aim = point + s * unit(random) * in_plane;
    Vec3<T> toward = random_unit<T>(random);
    if (i % 4 == 3) toward = raykit::cross(unit_normal, toward) + T(1e-3) * unit_normal;
    const Ray<T> ray{aim - distance(random) * s * toward, toward};
    // Targets on either side and far along the plane.
    std::vector<Vec3<T>> targets;
    for (const T height : {T(1), T(-1), T(1e-3), T(-1e-3)})
      targets.push_back(aim + (T(4) * s) * in_plane + (height * s) * unit_normal);
    const auto requested = [&plane](const Vec3<T>& direction) { return requested_side(plane, direction); };
    const auto point_side = [&plane](const Vec3<T>& x) { return exact_side(plane, x); };
    const auto check = [&plane](const Ray<T>& out, int side) { check_origin(plane, out, side); };
    for (int method = 0; method < 2; ++method) {
      const auto hit = method == 0 ? raykit::intersect(ray, plane, raykit::naive)
                                   : raykit::intersect(ray, plane, raykit::exact);
      if (!hit) continue;
      INFO("case " << i << " method " << method);
      // Offsets measured from exact hits, in ulps of the largest coordinate.
      const Vec3<T> p = raykit::point_at(ray, hit->t);
      const T scale = method == 1 ? std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), std::abs(point.x),
                                              std::abs(point.y), std::abs(point.z)})
                                  : T(0);
      spawn_and_check(plane, ray, *hit, n, parallel_directions(n), targets, scale, random,
                      requested, point_side, check, tally);
    }
  }
  check_tally(tally, "plane", 3000);
  static_assert(noexcept(raykit::spawn_ray(Plane<T>{}, Ray<T>{}, PlaneHit<T>{}, Vec3<T>{})));
  static_assert(noexcept(raykit::spawn_ray_to(Plane<T>{}, Ray<T>{}, PlaneHit<T>{}, Vec3<T>{})));
}

// Worked example: the plane y = 0 hit exactly at (1, 0, 2) (the cast tool's ground). The origin
// moves along y only, by a few ulps of the point's coordinates, to the side asked for; a target
// in the plane gets the +n side.
TEMPLATE_TEST_CASE("plane spawn_ray: a worked example on y = 0", "[unit]", float, double) {
  using T = TestType;
  const Plane<T> plane{{0, 1, 0}, 0};
  const Ray<T> ray{{1, 5, 2}, {0, -1, 0}};
  const auto hit = raykit::intersect(ray, plane, raykit::exact);
  REQUIRE(hit);
  REQUIRE(hit->t == 5);
  const Ray<T> up = raykit::spawn_ray(plane, ray, *hit, Vec3<T>{1, 1, 0});
  CHECK(up.origin.x == 1);
  CHECK(up.origin.z == 2);
  CHECK(up.origin.y > 0);
  CHECK(up.origin.y < 64 * std::numeric_limits<T>::epsilon());
  const Ray<T> down = raykit::spawn_ray(plane, ray, *hit, Vec3<T>{1, -1, 0});
  CHECK(down.origin.y < 0);
  CHECK(down.origin.y == -up.origin.y);
  CHECK(raykit::spawn_ray(plane, ray, *hit, Vec3<T>{1, 0, 0}).origin.y > 0);
  const Ray<T> shadow = raykit::spawn_ray_to(plane, ray, *hit, Vec3<T>{3, -2, 1});
  CHECK(shadow.origin.y < 0);
  CHECK(raykit::spawn_ray_to(plane, ray, *hit, Vec3<T>{3, 0, 1}).origin.y > 0);
  // An invalid plane has no sides: the hit point itself.
  const Plane<T> zero{{0, 0, 0}, 1};
  CHECK(raykit::spawn_ray(zero, ray, PlaneHit<T>{5}, Vec3<T>{0, 1, 0}).origin == Vec3<T>{1, 0, 2});
}
