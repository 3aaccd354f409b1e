// Test support: closed meshes for the [watertight] suites (tests/watertight_test.cpp and the
// scene's suites): generated icospheres and UV spheres with randomly perturbed radii (as
// pbrt-v3's watertight test builds them), meshes snapped to a grid in T so that rays aimed at
// their edges and vertices are exact, and those rays' targets.
//
// Exactness: the mesh vertices are snapped to a grid of 2^-14 (float) or 2^-36 (double) times
// the mesh's power-of-two size, origins lie on that grid (grid_point), and edge points use s
// with 6 (float) or 12 (double) bits, so every target and every direction target - origin is
// exact in T (watertight_test verifies it with GMP rationals for each ray). Snapping keeps the
// connectivity, hence closedness.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "raykit/ray.hpp"
#include "raykit/triangle.hpp"
#include "raykit/vec.hpp"
#include "support/oracle_suite.hpp"

namespace raykit_test {

using raykit::Ray;
using raykit::Triangle;
using raykit::Vec3;

template <class T>
struct Snap;
template <>
struct Snap<float> {
  static constexpr int grid_bits = 14;
  static constexpr int lerp_bits = 6;
};
template <>
struct Snap<double> {
  static constexpr int grid_bits = 36;
  static constexpr int lerp_bits = 12;
};

struct SourceMesh {
  std::string name;
  std::vector<Vec3<double>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// ---- generated meshes -----------------------------------------------------------------------

inline SourceMesh icosphere(int subdivisions) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  SourceMesh mesh{"icosphere (" + std::to_string(subdivisions) + " subdivisions)", {}, {}};
  mesh.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::vector<std::array<std::uint32_t, 3>> finer;
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>> midpoints;
    const auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      for (const auto& [k, index] : midpoints) {
        if (k == key) return index;
      }
      const Vec3<double> m = (mesh.vertices[i] + mesh.vertices[j]) * 0.5;
      mesh.vertices.push_back(m);
      const auto index = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
      midpoints.push_back({key, index});
      return index;
    };
    for (const auto& t : mesh.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = finer;
  }
  for (Vec3<double>& v : mesh.vertices) v = raykit::normalize(v);
  return mesh;
}

// pbrt-v3's watertight test: a sphere whose vertex radii are perturbed at random. Rings of
// constant latitude between two poles, fans at the poles.
inline SourceMesh perturbed_uv_sphere(int rings, int segments, std::uint64_t seed) {
  SourceMesh mesh{"UV sphere, perturbed radii (" + std::to_string(rings) + "x" + std::to_string(segments) + ")",
                  {},
                  {}};
  Random random(seed);
  const double pi = 3.14159265358979323846;
  const auto radius = [&] { return random.uniform(0.7, 1.0); };
  mesh.vertices.push_back({0, 0, radius()});
  for (int i = 1; i < rings; ++i) {
    const double theta = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * pi * j / segments;
      const double r = radius();
      mesh.vertices.push_back({r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                               r * std::cos(theta)});
    }
  }
  mesh.vertices.push_back({0, 0, -radius()});
  const auto ring_vertex = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments));
  };
  const auto south = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring_vertex(1, j), ring_vertex(1, j + 1)});
    mesh.triangles.push_back({south, ring_vertex(rings - 1, j + 1), ring_vertex(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i + 1, j), ring_vertex(i + 1, j + 1)});
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i + 1, j + 1), ring_vertex(i, j + 1)});
    }
  }
  return mesh;
}

// ---- the mesh in T, snapped ------------------------------------------------------------------

struct Box {
  Vec3<double> lo, hi;
};

template <class T>
struct TestMesh {
  std::string name;
  std::vector<Vec3<T>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Box> boxes;  // per triangle, padded
  Box bounds;
  int exponent = 0;  // every |coordinate| < 2^exponent
  double step = 0;   // the grid: 2^(exponent - grid_bits)

  Triangle<T> triangle(std::size_t i) const {
    return {vertices[triangles[i][0]], vertices[triangles[i][1]], vertices[triangles[i][2]]};
  }
};

template <class T>
TestMesh<T> snapped(const SourceMesh& source) {
  TestMesh<T> mesh;
  mesh.name = source.name;
  mesh.triangles = source.triangles;
  double largest = 0;
  for (const Vec3<double>& v : source.vertices) {
    largest = std::max({largest, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  }
  // room for origins 10% outside the bounding box
  mesh.exponent = static_cast<int>(std::ceil(std::log2(largest * 1.5)));
  mesh.step = std::ldexp(1.0, mesh.exponent - Snap<T>::grid_bits);
  for (const Vec3<double>& v : source.vertices) {
    mesh.vertices.push_back({static_cast<T>(std::round(v.x / mesh.step) * mesh.step),
                             static_cast<T>(std::round(v.y / mesh.step) * mesh.step),
                             static_cast<T>(std::round(v.z / mesh.step) * mesh.step)});
  }
  const double inf = std::numeric_limits<double>::infinity();
  mesh.bounds = {{inf, inf, inf}, {-inf, -inf, -inf}};
  const double pad = std::ldexp(1.0, mesh.exponent - 12);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    Box box{{inf, inf, inf}, {-inf, -inf, -inf}};
    for (const std::uint32_t k : mesh.triangles[i]) {
      const Vec3<double> p = raykit::convert<double>(mesh.vertices[k]);
      box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z)};
      box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z)};
    }
    mesh.bounds.lo = {std::min(mesh.bounds.lo.x, box.lo.x), std::min(mesh.bounds.lo.y, box.lo.y),
                      std::min(mesh.bounds.lo.z, box.lo.z)};
    mesh.bounds.hi = {std::max(mesh.bounds.hi.x, box.hi.x), std::max(mesh.bounds.hi.y, box.hi.y),
                      std::max(mesh.bounds.hi.z, box.hi.z)};
    box.lo = box.lo - Vec3<double>{pad, pad, pad};
    box.hi = box.hi + Vec3<double>{pad, pad, pad};
    mesh.boxes.push_back(box);
  }
  return mesh;
}

// The ray [0, inf) can meet the box (padded far beyond the rounding of this test).
inline bool may_meet(const Vec3<double>& o, const Vec3<double>& d, const Box& box) {
  double near = 0, far = std::numeric_limits<double>::infinity();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double lo = box.lo[axis], hi = box.hi[axis], origin = o[axis], direction = d[axis];
    if (direction == 0) {
      if (origin < lo || origin > hi) return false;
      continue;
    }
    double t0 = (lo - origin) / direction, t1 = (hi - origin) / direction;
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

template <class T>
std::vector<std::size_t> candidates(const TestMesh<T>& mesh, const Ray<T>& ray, bool filter = true) {
  std::vector<std::size_t> result;
  const Vec3<double> o = raykit::convert<double>(ray.origin), d = raykit::convert<double>(ray.dir);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (!filter || may_meet(o, d, mesh.boxes[i])) result.push_back(i);
  }
  return result;
}

template <class T>
Vec3<T> grid_point(const TestMesh<T>& mesh, const Vec3<double>& p) {
  return {static_cast<T>(std::round(p.x / mesh.step) * mesh.step), static_cast<T>(std::round(p.y / mesh.step) * mesh.step),
          static_cast<T>(std::round(p.z / mesh.step) * mesh.step)};
}

// ---- targets on the surface ------------------------------------------------------------------

enum class TargetKind { edge, vertex, interior };

// A point of the mesh's surface, exactly: point = p + s (q - p) + w (r - p) with p, q, r the
// corners of one triangle (in a rotated order) and s, w dyadic with Snap<T>::lerp_bits bits.
template <class T>
struct SurfaceTarget {
  Vec3<T> point;
  TargetKind kind;
  Vec3<T> p, q, r;
  T s = 0, w = 0;
};

// A random target: a point on an edge (45%), a vertex (40%) or inside a triangle (15%).
template <class T>
SurfaceTarget<T> aim_at_surface(const TestMesh<T>& mesh, Random& random) {
  const std::size_t which =
      static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(mesh.triangles.size()) - 1));
  const Triangle<T> t = mesh.triangle(which);
  const std::array<Vec3<T>, 3> corner{t.a, t.b, t.c};
  const int e = static_cast<int>(random.integer(0, 2));
  SurfaceTarget<T> target{corner[e], TargetKind::vertex, corner[e], corner[(e + 1) % 3], corner[(e + 2) % 3]};
  const int m = Snap<T>::lerp_bits;
  const double u = random.unit();
  if (u < 0.45) {
    target.kind = TargetKind::edge;
    target.s = static_cast<T>(std::ldexp(double(random.integer(1, (std::int64_t(1) << m) - 1)), -m));
    target.point = target.p + target.s * (target.q - target.p);
  } else if (u >= 0.85) {
    target.kind = TargetKind::interior;
    const std::int64_t half = std::int64_t(1) << (m / 2);
    const std::int64_t k1 = random.integer(1, half - 2), k2 = random.integer(1, half - 1 - k1);
    target.s = static_cast<T>(std::ldexp(double(k1), -(m / 2)));
    target.w = static_cast<T>(std::ldexp(double(k2), -(m / 2)));
    target.point = target.p + target.s * (target.q - target.p) + target.w * (target.r - target.p);
  }
  return target;
}

}  // namespace raykit_test
