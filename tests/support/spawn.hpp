// Test support for the spawn_ray tests of planes and polygons: exact rational vectors (GMP's
// mpq_class, independent of raykit's exact code) for deciding sides, and the directions a ray
// is spawned along from a hit.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raykit/ray.hpp"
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

}  // namespace raykit_test
