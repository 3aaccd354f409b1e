// The rays of the scene benchmark, made in double and converted to each engine's precision.
//
//   camera  primary rays of a pinhole camera 2.5 mesh sizes away looking at the mesh's centre,
//           one per pixel of a side x side image (tmax infinite): closest hit and any hit;
//   inside  rays from random points of the mesh's bounding box in random directions, of length
//           a tenth of the box diagonal (shadow-ray-like): any hit.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <raykit/ray.hpp>

#include "../obj_reader.hpp"
#include "../workloads.hpp"

namespace raykit_bench {

inline std::vector<raykit::Ray<double>> camera_rays(const ObjMesh& mesh, int side) {
  using raykit::Vec3;
  const auto [centre, size] = frame_of(mesh);
  const Vec3<double> eye = centre + Vec3<double>{0.3 * size, 0.4 * size, 2.5 * size};
  const Vec3<double> forward = raykit::normalize(centre - eye);
  const Vec3<double> right = raykit::normalize(raykit::cross(forward, Vec3<double>{0, 1, 0}));
  const Vec3<double> up = raykit::cross(right, forward);
  std::vector<raykit::Ray<double>> rays;
  rays.reserve(static_cast<std::size_t>(side) * side);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const double u = ((x + 0.5) / side - 0.5) * 0.3, v = ((y + 0.5) / side - 0.5) * 0.3;
      rays.push_back({eye, forward + u * right + v * up});
    }
  }
  return rays;
}

inline std::vector<raykit::Ray<double>> inside_rays(const ObjMesh& mesh, std::size_t count,
                                                    std::uint64_t seed = 7) {
  using raykit::Vec3;
  Vec3<double> low = mesh.positions[0], high = mesh.positions[0];
  for (const auto& p : mesh.positions) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  const double length = 0.1 * raykit::length(high - low);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;  // a normalised Gaussian vector is uniform on the sphere
  std::vector<raykit::Ray<double>> rays;
  rays.reserve(count);
  while (rays.size() < count) {
    const Vec3<double> direction{gauss(random), gauss(random), gauss(random)};
    if (raykit::length(direction) < 1e-3) continue;
    const Vec3<double> origin{low.x + unit(random) * (high.x - low.x), low.y + unit(random) * (high.y - low.y),
                              low.z + unit(random) * (high.z - low.z)};
    rays.push_back({origin, raykit::normalize(direction), 0.0, length});
  }
  return rays;
}

template <class T>
std::vector<raykit::Ray<T>> converted(const std::vector<raykit::Ray<double>>& rays) {
  std::vector<raykit::Ray<T>> result;
  result.reserve(rays.size());
  for (const auto& ray : rays) {
    result.push_back({raykit::convert<T>(ray.origin), raykit::convert<T>(ray.dir), static_cast<T>(ray.tmin),
                      static_cast<T>(ray.tmax)});
  }
  return result;
}

}  // namespace raykit_bench
