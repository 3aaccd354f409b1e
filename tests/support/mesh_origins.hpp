// Test support: points inside and outside a closed mesh, classified by the CGAL oracle
// (lib/oracle; tests that include this link raykit::oracle), for the [watertight] suites.
#pragma once

#include <cstdint>
#include <vector>

#include "raykit/oracle.hpp"
#include "support/closed_meshes.hpp"
#include "support/oracle_suite.hpp"

namespace raykit_test {

// Inside (1) or outside (0) by the oracle, or -1 when the point lies on the surface or no
// generic direction was found.
template <class T>
int oracle_parity(const TestMesh<T>& mesh, const Vec3<T>& point, Random& random) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    Vec3<T> dir{static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1)),
                static_cast<T>(random.uniform(-1, 1))};
    if (raykit::is_zero(dir)) continue;
    Ray<T> ray;
    ray.origin = point;
    ray.dir = dir;
    int hits = 0;
    bool generic = true;
    for (const std::size_t i : candidates(mesh, ray)) {
      const auto answer = raykit::oracle::intersect(ray, mesh.triangle(i));
      if (!answer.hit) continue;
      if (answer.t_at_bound) return -1;  // the point is on the surface
      if (answer.relation != raykit::oracle::Relation::interior) {
        generic = false;
        break;
      }
      ++hits;
    }
    if (generic) return hits % 2;
  }
  return -1;
}

struct Origin {
  Vec3<double> point;  // exactly a T value
  bool inside;
};

// Origins: for the generated spheres (star-shaped about 0, radii >= 0.7) interior points near
// the centre and exterior points beyond the bounding ball; for real meshes random points of the
// enlarged bounding box. Every one classified by the oracle.
template <class T>
std::vector<Origin> origins(const TestMesh<T>& mesh, bool sphere_like, std::size_t inside_wanted,
                            std::size_t outside_wanted, std::uint64_t stream) {
  std::vector<Origin> result;
  std::size_t inside = 0, outside = 0;
  const Vec3<double> center = (mesh.bounds.lo + mesh.bounds.hi) * 0.5;
  const Vec3<double> half = (mesh.bounds.hi - mesh.bounds.lo) * 0.55;
  for (std::uint64_t attempt = 0; attempt < 200000 && (inside < inside_wanted || outside < outside_wanted);
       ++attempt) {
    Random random(raykit_test::oracle_seed(), stream, attempt);
    Vec3<double> p;
    if (sphere_like) {
      const bool want_inside = inside < inside_wanted && (outside >= outside_wanted || random.chance(0.6));
      const double r = want_inside ? random.uniform(0, 0.3) : random.uniform(1.3, 2.5);
      Vec3<double> u{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
      const double length = std::sqrt(raykit::dot(u, u));
      if (length < 1e-3 || length > 1) continue;
      p = u * (r / length);
    } else {
      p = {center.x + half.x * random.uniform(-1, 1), center.y + half.y * random.uniform(-1, 1),
           center.z + half.z * random.uniform(-1, 1)};
    }
    const Vec3<T> point = grid_point(mesh, p);
    const int parity = oracle_parity(mesh, point, random);
    if (parity < 0) continue;
    if (parity == 1 && inside < inside_wanted) {
      result.push_back({raykit::convert<double>(point), true});
      ++inside;
    } else if (parity == 0 && outside < outside_wanted) {
      result.push_back({raykit::convert<double>(point), false});
      ++outside;
    }
  }
  return result;
}

}  // namespace raykit_test
