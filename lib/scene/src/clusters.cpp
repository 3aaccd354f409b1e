// raykit::scene internals — a mesh's clusters and the Morton order of triangle centroids (clusters.hpp).
#include "clusters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace raykit::scene_detail {

namespace {

// The 10 low bits of v spread to every third bit (bit i -> bit 3i).
[[nodiscard]] std::uint32_t spread_bits(std::uint32_t v) noexcept {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// x in [lo, lo + extent] quantised to 0 .. 1023 (a zero extent maps everything to 0).
[[nodiscard]] std::uint32_t quantise(double x, double lo, double extent) noexcept {
  if (!(extent > 0)) return 0;
  const double cell = std::floor((x - lo) / extent * 1024.0);
  if (!(cell > 0)) return 0;  // also NaN (an overflowed difference)
  return cell >= 1023 ? 1023u : static_cast<std::uint32_t>(cell);
}

}  // namespace

std::vector<std::uint32_t> morton_order(const std::vector<Vec3<double>>& centroids) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  Vec3<double> lo{infinity, infinity, infinity}, hi{-infinity, -infinity, -infinity};
  for (const Vec3<double>& p : centroids) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  // halves first, so that a box spanning most of double's range does not overflow
  const Vec3<double> extent = (hi * 0.5 - lo * 0.5) * 2.0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> keyed(centroids.size());
  for (std::size_t i = 0; i < centroids.size(); ++i) {
    const Vec3<double>& p = centroids[i];
    const std::uint32_t code = (spread_bits(quantise(p.x, lo.x, extent.x)) << 2) |
                               (spread_bits(quantise(p.y, lo.y, extent.y)) << 1) |
                               spread_bits(quantise(p.z, lo.z, extent.z));
    keyed[i] = {code, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

template <class T>
Clusters cluster_triangles(const TriangleMesh<T>& mesh) {
  std::vector<Vec3<double>> centroids;
  centroids.reserve(mesh.triangles.size());
  for (const std::array<std::uint32_t, 3>& corners : mesh.triangles) {
    const Vec3<double> a = convert<double>(mesh.positions[corners[0]]), b = convert<double>(mesh.positions[corners[1]]),
                       c = convert<double>(mesh.positions[corners[2]]);
    centroids.push_back((a + b + c) / 3.0);
  }
  return Clusters{morton_order(centroids)};
}

template <class T>
Box cluster_box(const TriangleMesh<T>& mesh, const Clusters& clusters, std::size_t k) noexcept {
  const std::vector<std::uint32_t>& order = clusters.order;
  Box box = empty_box();
  const std::size_t begin = k * triangles_per_cluster, end = std::min(begin + triangles_per_cluster, order.size());
  for (std::size_t slot = begin; slot < end; ++slot) {
    for (const std::uint32_t vertex : mesh.triangles[order[slot]]) extend(box, convert<double>(mesh.positions[vertex]));
  }
  return box;
}

template Clusters cluster_triangles(const TriangleMesh<float>&);
template Clusters cluster_triangles(const TriangleMesh<double>&);
template Box cluster_box(const TriangleMesh<float>&, const Clusters&, std::size_t) noexcept;
template Box cluster_box(const TriangleMesh<double>&, const Clusters&, std::size_t) noexcept;

}  // namespace raykit::scene_detail
