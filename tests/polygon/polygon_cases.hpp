// Test support for the polygon tests (tests/polygon_test.cpp, tests/polygon/*_test.cpp): vertex
// lists embedded in a coordinate plane, rays straight down onto a point of it, the polygons of
// the worked examples, random star-shaped outlines, and a long double reference (the classic
// crossings test with the x-intersection division, distances to the boundary).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "raykit/polygon/types.hpp"

namespace raykit_test::polygon_cases {

using raykit::PolygonView;
using raykit::Ray;
using raykit::Vec3;

inline constexpr double pi = 3.141592653589793;

template <class T>
using Vertices = std::vector<Vec3<T>>;
using Outline = std::vector<std::pair<double, double>>;  // 2-D vertices, dyadic in the tests

template <class T>
PolygonView<T> view(const Vertices<T>& vertices) {
  return {vertices.data(), vertices.size()};
}

template <class T>
Vertices<T> reversed(Vertices<T> vertices) {
  std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

// The outline in a coordinate plane: `dropped` is the axis the polygon is perpendicular to, at
// height `level`, and (a, b) land on the two other axes in cyclic order, so the dominant
// projection maps them back to (a, b) exactly.
template <class T>
Vec3<T> embed(double a, double b, std::size_t dropped, double level = 0) {
  const T u = static_cast<T>(a), v = static_cast<T>(b), w = static_cast<T>(level);
  if (dropped == 0) return {w, u, v};
  if (dropped == 1) return {v, w, u};
  return {u, v, w};
}
template <class T>
Vertices<T> embed(const Outline& outline, std::size_t dropped = 2, double level = 0) {
  Vertices<T> vertices;
  for (const auto& [a, b] : outline) vertices.push_back(embed<T>(a, b, dropped, level));
  return vertices;
}

// The ray that comes down the dropped axis onto (a, b) from one unit above the plane at
// `level`: the hit point's kept coordinates are (a, b) exactly whatever t rounds to.
template <class T>
Ray<T> ray_onto(double a, double b, std::size_t dropped = 2, double level = 0) {
  Vec3<T> origin = embed<T>(a, b, dropped, level + 1);
  return {origin, embed<T>(0, 0, dropped, -1)};
}

// Whether the method hits (intersect found by argument-dependent lookup: include the method's header).
template <class T, class Method>
bool hits(const Ray<T>& ray, const Vertices<T>& vertices, Method method) {
  return intersect(ray, view(vertices), method).has_value();
}

// The polygons of the worked examples, in the z = 0 plane unless said.
inline const Outline square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
inline const Outline pentagon{{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}};
inline const Outline l_shape{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
inline const Outline four_point_star{{0, -4}, {1, -1}, {4, 0}, {1, 1}, {0, 4}, {-1, 1}, {-4, 0}, {-1, -1}};
// Asymmetric bow-tie: (0,0)-(4,4) crosses (4,0)-(0,2) at (4/3, 4/3); the left lobe (area 4/3,
// counter-clockwise) and the right lobe (area 16/3, clockwise) do not cancel.
inline const Outline bow_tie{{0, 0}, {4, 4}, {4, 0}, {0, 2}};
// Symmetric bow-tie: its lobes cancel exactly, so its Newell normal is zero.
inline const Outline symmetric_bow_tie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
// Pentagram: every second vertex of the convex pentagon (0,10), (10,3), (6,-8), (-6,-8),
// (-10,3). Its tips wind once, its central pentagon twice.
inline const Outline pentagram{{0, 10}, {6, -8}, {-10, 3}, {10, 3}, {-6, -8}};

// Sorted random angles whose gaps (the wrap-around included) are all below 0.9 pi: the
// polygon through them at any positive radii is star-shaped about the centre, hence simple.
// (A gap above pi would let the edge across it pass the centre on the wrong side and cross
// another edge.)
inline std::vector<double> star_angles(std::size_t count, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> angles(count);
  for (;;) {
    for (double& angle : angles) angle = 2 * pi * unit(random);
    std::sort(angles.begin(), angles.end());
    double widest = angles.front() + 2 * pi - angles.back();
    for (std::size_t i = 1; i < count; ++i) widest = std::max(widest, angles[i] - angles[i - 1]);
    if (widest < 0.9 * pi) return angles;
  }
}

// --- long double reference ------------------------------------------------------------------

struct Wide {
  long double x, y, z;
};
inline Wide operator+(Wide a, Wide b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Wide operator-(Wide a, Wide b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Wide operator*(long double s, Wide a) { return {s * a.x, s * a.y, s * a.z}; }
inline long double dot(Wide a, Wide b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Wide cross(Wide a, Wide b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline long double norm(Wide a) { return std::sqrt(dot(a, a)); }
inline long double component(Wide a, std::size_t axis) { return axis == 0 ? a.x : (axis == 1 ? a.y : a.z); }
template <class T>
Wide widen(const Vec3<T>& v) {
  return {v.x, v.y, v.z};
}
template <class T>
Vec3<T> narrow(Wide v) {
  return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}

inline std::size_t wide_dominant_axis(Wide n) {
  const long double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

// The classic crossings test with the x-intersection division (a different formula from the
// library's), on the projection that drops axis `dropped`.
template <class T>
bool wide_even_odd(const Vertices<T>& vertices, std::size_t dropped, Wide point) {
  const std::size_t u = (dropped + 1) % 3, v = (dropped + 2) % 3;
  const long double px = component(point, u), py = component(point, v);
  bool inside = false;
  for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const Wide a = widen(vertices[i]), b = widen(vertices[j]);
    const long double ay = component(a, v), by = component(b, v);
    if ((ay > py) != (by > py)) {
      const long double ax = component(a, u), bx = component(b, u);
      if (px < ax + (py - ay) * (bx - ax) / (by - ay)) inside = !inside;
    }
  }
  return inside;
}

inline long double distance_to_segment(Wide p, Wide a, Wide b) {
  const Wide ab = b - a;
  const long double length2 = dot(ab, ab);
  long double s = length2 > 0 ? dot(p - a, ab) / length2 : 0;
  s = std::clamp(s, 0.0L, 1.0L);
  return norm(p - (a + s * ab));
}

template <class T>
long double distance_to_boundary(const Vertices<T>& vertices, Wide point) {
  long double nearest = std::numeric_limits<long double>::infinity();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    nearest = std::min(nearest, distance_to_segment(point, widen(vertices[i]),
                                                    widen(vertices[(i + 1) % vertices.size()])));
  }
  return nearest;
}

}  // namespace raykit_test::polygon_cases
