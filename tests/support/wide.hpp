// Test support: a long double vector for references computed in a wider type. Vec3 only
// admits float and double, so the reference has its own small vector type. Widening float or
// double to long double is exact, so the reference sees exactly the tested inputs.
#pragma once

#include <cmath>

#include "raykit/vec.hpp"

namespace raykit_test {

struct Wide {
  long double x, y, z;
};
inline Wide operator+(const Wide& u, const Wide& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
inline Wide operator-(const Wide& u, const Wide& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline Wide operator*(long double s, const Wide& v) { return {s * v.x, s * v.y, s * v.z}; }
inline long double dot(const Wide& u, const Wide& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline Wide cross(const Wide& u, const Wide& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
inline Wide normalized(const Wide& v) { return (1 / std::sqrt(dot(v, v))) * v; }
template <class T>
Wide widen(const raykit::Vec3<T>& v) {
  return {v.x, v.y, v.z};
}
template <class T>
raykit::Vec3<T> narrow(const Wide& v) {
  return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}

}  // namespace raykit_test
