// Benchmark workloads: ray–triangle pairs that look like use, not one repeated case.
//
//   camera  rays from a camera 3 bunny-sizes away, each aimed at a point drawn near one
//           triangle of the mesh (barycentrics uniform in [-0.25, 1]^2, so about a third of
//           the tests hit), as the triangles of a BVH leaf see them;
//   edges   the same camera, aimed at the midpoint of an edge: the case the exact methods'
//           filters find hardest and that the fast methods get wrong;
//   near_edges  the same camera, one ray per triangle in mesh order, aimed at a point of the
//           triangle's plane: by a fair coin well inside (barycentrics >= 0.1) or just outside
//           an edge (by 2^-12 of the triangle's size), so every test crosses the plane in range
//           and half of them are hits, half misses decided at an edge.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <raykit/ray.hpp>
#include <raykit/triangle.hpp>

#include "obj_reader.hpp"

namespace raykit_bench {

template <class T>
struct RayTrianglePair {
  raykit::Ray<T> ray;
  raykit::Triangle<T> triangle;
};

enum class Workload { camera, edges, near_edges };

// The bunny from Debian's glmark2-data (tools/fetch-bench-data.sh puts it in the cache);
// RAYKIT_BUNNY overrides the path.
inline std::string bunny_path() {
  if (const char* path = std::getenv("RAYKIT_BUNNY")) return path;
  const char* cache = std::getenv("RAYKIT_TEST_DATA");
  const char* home = std::getenv("HOME");
  const std::string root = cache ? cache : std::string(home ? home : "/tmp") + "/.cache/raykit-test-data";
  return root + "/glmark2/bunny.obj";
}

// The mesh's bounding box: its centre and the length of its diagonal.
struct MeshFrame {
  raykit::Vec3<double> centre;
  double size;
};
inline MeshFrame frame_of(const ObjMesh& mesh) {
  using raykit::Vec3;
  Vec3<double> low = mesh.positions[0], high = mesh.positions[0];
  for (const auto& p : mesh.positions) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  return {0.5 * (low + high), raykit::length(high - low)};
}

template <class T>
std::vector<RayTrianglePair<T>> make_pairs(const ObjMesh& mesh, Workload workload,
                                           std::size_t count, std::uint64_t seed = 1) {
  using raykit::Vec3;
  const auto [centre, size] = frame_of(mesh);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> barycentric(-0.25, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangles.size() - 1);
  std::vector<RayTrianglePair<T>> pairs;
  pairs.reserve(count);
  while (pairs.size() < count) {
    const std::size_t index = workload == Workload::near_edges ? pairs.size() % mesh.triangles.size() : pick(random);
    const auto& indices = mesh.triangles[index];
    const raykit::Triangle<T> triangle{raykit::convert<T>(mesh.positions[indices[0]]),
                                       raykit::convert<T>(mesh.positions[indices[1]]),
                                       raykit::convert<T>(mesh.positions[indices[2]])};
    // A camera position on a sphere of radius 3 sizes around the mesh.
    Vec3<double> view{unit(random), unit(random), unit(random)};
    if (raykit::length(view) < 0.1) continue;
    const Vec3<T> eye = raykit::convert<T>(centre + (3 * size / raykit::length(view)) * view);
    Vec3<T> target;
    if (workload == Workload::camera) {
      const T u = static_cast<T>(barycentric(random)), v = static_cast<T>(barycentric(random));
      target = triangle.a + u * (triangle.b - triangle.a) + v * (triangle.c - triangle.a);
    } else if (workload == Workload::edges) {
      target = triangle.a + T(0.5) * (triangle.b - triangle.a);
    } else if (std::bernoulli_distribution(0.5)(random)) {
      std::uniform_real_distribution<double> inside(0.1, 0.8);
      const double u = inside(random), v = inside(random) * (0.9 - u) / 0.8;
      target = triangle.a + static_cast<T>(u) * (triangle.b - triangle.a) + static_cast<T>(v) * (triangle.c - triangle.a);
    } else {
      // Just beyond edge ab, away from c: u along ab, v = -2^-12 (barycentric of c).
      std::uniform_real_distribution<double> along(0.1, 0.9);
      const double u = along(random), v = -0x1p-12;
      target = triangle.a + static_cast<T>(u) * (triangle.b - triangle.a) + static_cast<T>(v) * (triangle.c - triangle.a);
    }
    pairs.push_back({raykit::Ray<T>{eye, target - eye}, triangle});
  }
  return pairs;
}

}  // namespace raykit_bench
