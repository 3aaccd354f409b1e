// Point-and-triangle cases for the oracle families of the point queries (closest_point in
// tests/triangle/closest_point_test.cpp, solid_angle in tests/triangle/solid_angle_test.cpp):
// well-shaped triangles at scales 2^-10 .. 2^10 and points near their face, edges and vertices
// at relative distances 2^-40 .. 2^10, far away, exactly on the surface, near needles and
// slivers, near degenerate triangles and at the limits of T's range.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "raykit/triangle.hpp"
#include "support/oracle_suite.hpp"
#include "support/wide.hpp"

namespace raykit_test {

using raykit::Triangle;
using raykit::Vec3;

Wide random_direction(Random& random) {
  for (;;) {
    const Wide v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const long double length = dot(v, v);
    if (length > 0.01 && length <= 1) return normalized(v);
  }
}

template <class T>
struct Case {
  Vec3<T> p;
  Triangle<T> tri;
};


// A random well-shaped triangle of size ~scale around centre (vertices rounded to T).
template <class T>
Triangle<T> random_triangle(Random& random, long double scale, const Wide& centre) {
  for (;;) {
    const Wide a = centre + scale * random_direction(random), b = centre + scale * random_direction(random),
                  c = centre + scale * random_direction(random);
    const Wide n = cross(b - a, c - a);
    if (std::sqrt(dot(n, n)) > 0.2L * scale * scale) return {narrow<T>(a), narrow<T>(b), narrow<T>(c)};
  }
}

// A distance 2^k times the triangle's size, k uniform in [-40, 10] (the brief's span).
long double relative_distance(Random& random) { return std::ldexp(1.0L, static_cast<int>(random.integer(-40, 10))); }

template <class T>
Case<T> near_face(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const Wide a = widen(tri.a), b = widen(tri.b), c = widen(tri.c);
  long double u = random.uniform(0.05, 0.9), v = random.uniform(0.05, 0.9);
  if (u + v > 0.95) u = 0.95 - u, v = 0.95 - v;
  if (u < 0.02 || v < 0.02) u = v = 0.3L;
  const Wide q = a + u * (b - a) + v * (c - a);
  const Wide n = normalized(cross(b - a, c - a));
  return {narrow<T>(q + (random.sign() * scale * relative_distance(random)) * n), tri};
}

// Near edge `edge` (0: ab, 1: bc, 2: ca), outside it: the direction mixes the outward in-plane
// normal of the edge with the plane normal.
template <class T>
Case<T> near_edge(Random& random, int edge) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const std::array<Wide, 3> v{widen(tri.a), widen(tri.b), widen(tri.c)};
  const Wide s = v[edge], t = v[(edge + 1) % 3], other = v[(edge + 2) % 3];
  const Wide n = normalized(cross(v[1] - v[0], v[2] - v[0]));
  Wide outward = normalized(cross(t - s, n));
  if (dot(outward, other - s) > 0) outward = -1 * outward;
  const long double angle = random.uniform(-1.5, 1.5);
  const Wide direction = std::cos(angle) * outward + std::sin(angle) * n;
  const Wide q = s + static_cast<long double>(random.uniform(0.05, 0.95)) * (t - s);
  return {narrow<T>(q + (scale * relative_distance(random)) * direction), tri};
}

// Near vertex `vertex`, away from the triangle (inside the vertex's Voronoi cone when the
// direction is within it, which the two edge directions bound).
template <class T>
Case<T> near_vertex(Random& random, int vertex) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const std::array<Wide, 3> v{widen(tri.a), widen(tri.b), widen(tri.c)};
  const Wide corner = v[vertex];
  const Wide away = normalized((corner - v[(vertex + 1) % 3]) + (corner - v[(vertex + 2) % 3]));
  const Wide direction = normalized(away + static_cast<long double>(0.3) * random_direction(random));
  return {narrow<T>(corner + (scale * relative_distance(random)) * direction), tri};
}

template <class T>
Case<T> far_away(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const long double distance = scale * std::ldexp(1.0L, static_cast<int>(random.integer(2, 20)));
  return {narrow<T>(distance * random_direction(random)), tri};
}

// Exactly on the surface: triangles with integer vertices below 2^10 and the points
// (i a + j b + k c) / 256, i + j + k = 256 (exact in T: the sums stay below 2^18), inside the
// face (i, j, k > 0), on an edge (one of them 0) or at a vertex; or points in the plane z = k of
// an axis-aligned triangle, inside or outside it, on a 1/256 grid.
template <class T>
Case<T> on_surface(Random& random) {
  const auto integer = [&](int bound) { return static_cast<T>(random.integer(-bound, bound)); };
  if (random.chance(0.2)) {
    const T z = integer(64);
    const Triangle<T> tri{{integer(64), integer(64), z}, {integer(64), integer(64), z}, {integer(64), integer(64), z}};
    const Vec3<T> p{static_cast<T>(random.integer(-64 * 256, 64 * 256)) / 256,
                    static_cast<T>(random.integer(-64 * 256, 64 * 256)) / 256, z};
    return {p, tri};
  }
  const Triangle<T> tri{{integer(1023), integer(1023), integer(1023)},
                        {integer(1023), integer(1023), integer(1023)},
                        {integer(1023), integer(1023), integer(1023)}};
  std::array<std::int64_t, 3> weights{};
  const double kind = random.unit();
  if (kind < 0.6) {  // inside the face
    weights[0] = random.integer(1, 254);
    weights[1] = random.integer(1, 255 - weights[0]);
  } else if (kind < 0.9) {  // on an edge
    weights[0] = random.integer(1, 255);
  } else {  // a vertex
    weights[0] = 256;
  }
  weights[2] = 256 - weights[0] - weights[1];
  std::shuffle(weights.begin(), weights.end(), std::mt19937_64(random.next()));
  const auto combination = [&](T a, T b, T c) {
    return static_cast<T>(weights[0] * std::int64_t(a) + weights[1] * std::int64_t(b) + weights[2] * std::int64_t(c)) / 256;
  };
  return {{combination(tri.a.x, tri.b.x, tri.c.x), combination(tri.a.y, tri.b.y, tri.c.y),
           combination(tri.a.z, tri.b.z, tri.c.z)},
          tri};
}

// Needles and slivers: a long edge and a third vertex at relative height 2^-k, k in [5, 40].
template <class T>
Case<T> thin(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Wide a = scale * random_direction(random);
  const Wide b = a + (2 * scale) * random_direction(random);
  const Wide side = normalized(cross(b - a, random_direction(random)));
  const long double height = 2 * scale * std::ldexp(1.0L, -static_cast<int>(random.integer(5, 40)));
  const long double along = random.chance(0.3) ? random.uniform(-0.5, 1.5) : random.uniform(0, 1);
  const Wide c = a + along * (b - a) + height * side;
  const Triangle<T> tri{narrow<T>(a), narrow<T>(b), narrow<T>(c)};
  const Wide centre = a + static_cast<long double>(random.unit()) * (b - a);
  return {narrow<T>(centre + (scale * relative_distance(random)) * random_direction(random)), tri};
}

// Zero area, exactly: collinear vertices c = a + s (b - a) on an integer grid with s a multiple
// of 1/16 in [-1, 2], or coincident vertices.
template <class T>
Case<T> degenerate(Random& random) {
  const auto integer = [&](int bound) { return static_cast<T>(random.integer(-bound, bound)); };
  const Vec3<T> a{integer(1024), integer(1024), integer(1024)};
  const Vec3<T> b{integer(1024), integer(1024), integer(1024)};
  Triangle<T> tri;
  switch (random.integer(0, 3)) {
    case 0: {
      const T s = static_cast<T>(random.integer(-16, 32)) / 16;
      tri = {a, b, a + s * (b - a)};
      break;
    }
    case 1: tri = {a, a, b}; break;
    case 2: tri = {b, a, a}; break;
    default: tri = {a, a, a}; break;
  }
  const long double reach = std::ldexp(2048.0L, -static_cast<int>(random.integer(0, 40)));
  const Wide centre = widen(a) + static_cast<long double>(random.uniform(-0.5, 1.5)) * (widen(b) - widen(a));
  return {narrow<T>(centre + reach * random_direction(random)), tri};
}

// Coordinates near T's range limits: a well-shaped triangle scaled by 2^e, e within 8 of the
// largest finite exponent or among the subnormals, p near it or far from it.
template <class T>
Case<T> extreme_scale(Random& random) {
  const int top = std::numeric_limits<T>::max_exponent, bottom = std::numeric_limits<T>::min_exponent -
                                                                  std::numeric_limits<T>::digits;
  const bool huge = random.chance(0.5);
  const int exponent = huge ? static_cast<int>(random.integer(top - 8, top - 2))
                            : static_cast<int>(random.integer(bottom + 4, bottom + 30));
  const long double scale = std::ldexp(1.0L, exponent);
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const long double reach = scale * std::ldexp(1.0L, static_cast<int>(random.integer(huge ? -20 : -3, 1)));
  const Wide p = reach * random_direction(random);
  return {narrow<T>(p), tri};
}

}  // namespace raykit_test
