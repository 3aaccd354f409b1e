// Test support for the spawn_ray tests of planes and polygons: exact rational vectors (GMP's
// mpq_class, independent of raykit's exact code) for deciding sides, the directions a ray is
// spawned along from a hit, and the driver that spawns and checks them.
#pragma once

#include <gmpxx.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "raykit/ray.hpp"
#include "raykit/rounding.hpp"
#include "raykit/vec.hpp"
#include "support/rational.hpp"

namespace raykit_test {

struct Q3 {
  mpq_class x, y, z;
};
template <class T>
Q3 q3(const raykit::Vec3<T>& v) {
  return {rational(v.x), rational(v.y), rational(v.z)};
}
inline Q3 operator-(const Q3& u, const Q3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline Q3 operator+(const Q3& u, const Q3& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
inline mpq_class qdot(const Q3& u, const Q3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline Q3 qcross(const Q3& u, const Q3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

// The sign of a computed (rounded) value.
template <class T>
int computed_sign(T x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

// A random unit vector in T.
template <class T>
raykit::Vec3<T> random_unit(std::mt19937_64& random) {
  std::normal_distribution<T> gauss;
  return raykit::normalize(raykit::Vec3<T>{gauss(random), gauss(random), gauss(random)});
}

// The directions to spawn along from a hit of `ray` on a surface with (approximate) normal
// `normal`: straight through, straight back, two random ones, and one within 1e-6 of the
// surface (nearly tangent).
template <class T>
std::vector<raykit::Vec3<T>> spawn_directions(const raykit::Ray<T>& ray, const raykit::Vec3<T>& normal,
                                              std::mt19937_64& random) {
  const raykit::Vec3<T> n = raykit::normalize(normal);
  return {ray.dir, -ray.dir, random_unit<T>(random), random_unit<T>(random),
          raykit::cross(n, random_unit<T>(random)) + T(1e-6) * n};
}

// |a - b| in units in the last place of T at |scale|.
template <class T>
T ulps_apart(T a, T b, T scale) {
  scale = std::abs(scale);
  return std::abs(a - b) / (std::nextafter(scale, std::numeric_limits<T>::infinity()) - scale);
}

template <class T>
struct SpawnTally {
  int spawned = 0, parallel = 0, targets = 0;
  T worst_offset = 0;  // ulps of the scale
};

// Spawns from `hit` of `ray` on `surface` and checks every new ray with check_origin(ray, side):
// spawn_ray along spawn_directions (side: requested_side(direction)) and along every direction
// of `parallel` (exactly parallel to the surface: side +1), spawn_ray_to toward every target
// (side: point_side(target), +1 for a target on the surface), dir, tmin and tmax as documented.
// With scale > 0 the largest coordinate offset of spawn_ray's origins from the hit point, in ulps
// of `scale`, goes into the tally.
template <class T, class Surface, class Hit, class RequestedSide, class PointSide, class CheckOrigin>
void spawn_and_check(const Surface& surface, const raykit::Ray<T>& ray, const Hit& hit,
                     const raykit::Vec3<T>& normal, const std::vector<raykit::Vec3<T>>& parallel,
                     const std::vector<raykit::Vec3<T>>& targets, T scale, std::mt19937_64& random,
                     const RequestedSide& requested_side, const PointSide& point_side,
                     const CheckOrigin& check_origin, SpawnTally<T>& tally) {
  const raykit::Vec3<T> p = raykit::point_at(ray, hit.t);
  for (const raykit::Vec3<T>& direction : spawn_directions(ray, normal, random)) {
    const raykit::Ray<T> out = raykit::spawn_ray(surface, ray, hit, direction);
    CHECK(out.dir == direction);
    CHECK(out.tmin == 0);
    CHECK(out.tmax == std::numeric_limits<T>::infinity());
    check_origin(out, requested_side(direction));
    if (scale > 0) {
      for (std::size_t k = 0; k < 3; ++k)
        tally.worst_offset = std::max(tally.worst_offset, ulps_apart(out.origin[k], p[k], scale));
    }
    ++tally.spawned;
  }
  for (const raykit::Vec3<T>& direction : parallel) {
    REQUIRE(requested_side(direction) == 1);
    check_origin(raykit::spawn_ray(surface, ray, hit, direction), 1);
    ++tally.parallel;
  }
  for (const raykit::Vec3<T>& target : targets) {
    const int side = point_side(target);
    const raykit::Ray<T> shadow = raykit::spawn_ray_to(surface, ray, hit, target);
    CHECK(shadow.dir == target - shadow.origin);
    CHECK(shadow.tmin == 0);
    CHECK(shadow.tmax == T(1) - raykit::shadow_epsilon<T>);
    check_origin(shadow, side != 0 ? side : 1);
    ++tally.targets;
  }
}

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// The tally of a family: enough spawns of every kind, and spawn_ray's origins from exact hits at
// most 128 ulps of the largest coordinate from the hit point.
template <class T>
void check_tally(const SpawnTally<T>& tally, const char* surface, int least_parallel) {
  WARN(type_name<T>() << ": " << surface << " spawn_ray offset from exact hits, worst "
                      << tally.worst_offset << " ulp of the largest coordinate");
  CHECK(tally.spawned > 10000);
  CHECK(tally.parallel > least_parallel);
  CHECK(tally.targets > 8000);
  CHECK(tally.worst_offset <= 128);
}

}  // namespace raykit_test
