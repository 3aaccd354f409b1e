#include "leak_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "raykit/image.hpp"
#include "raykit/scene.hpp"
#include "support/closed_meshes.hpp"
#include "support/mesh_origins.hpp"
#include "support/off_reader.hpp"

namespace raykit_audit {

namespace {

using raykit::Ray;
using raykit::Vec3;
using T = float;  // the precision of the map: Möller–Trumbore leaks most there

constexpr double pi = 3.14159265358979323846;

struct Panorama {
  std::size_t width, height;

  Vec3<double> direction(std::size_t x, std::size_t y) const {
    const double longitude = 2 * pi * (double(x) + 0.5) / double(width) - pi;
    const double latitude = pi / 2 - pi * (double(y) + 0.5) / double(height);
    return {std::cos(latitude) * std::cos(longitude), std::cos(latitude) * std::sin(longitude), std::sin(latitude)};
  }
  std::pair<std::size_t, std::size_t> pixel(const Vec3<double>& d) const {
    const double length = std::sqrt(raykit::dot(d, d));
    const double longitude = std::atan2(d.y, d.x), latitude = std::asin(std::clamp(d.z / length, -1.0, 1.0));
    const auto x = static_cast<std::size_t>((longitude + pi) / (2 * pi) * double(width));
    const auto y = static_cast<std::size_t>((pi / 2 - latitude) / pi * double(height));
    return {std::min(x, width - 1), std::min(y, height - 1)};
  }
};

// A square of side 2 radius + 1 around (x, y), clipped to the image.
void mark(raykit::Image& image, std::size_t x, std::size_t y, int radius, raykit::Rgb8 colour) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const long px = long(x) + dx, py = long(y) + dy;
      if (px < 0 || py < 0 || px >= long(image.width()) || py >= long(image.height())) continue;
      image.set(std::size_t(px), std::size_t(py), colour);
    }
  }
}

// Points exactly on every edge (p + s (q - p), s = k / 2^lerp_bits) and every vertex.
std::vector<Vec3<T>> edge_and_vertex_targets(const raykit_test::TestMesh<T>& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  std::vector<Vec3<T>> targets(mesh.vertices);
  const int steps = 1 << raykit_test::Snap<T>::lerp_bits;
  for (const auto& [i, j] : edges) {
    const Vec3<T> p = mesh.vertices[i], q = mesh.vertices[j];
    for (int k = 1; k < steps; ++k) targets.push_back(p + (T(k) / T(steps)) * (q - p));
  }
  return targets;
}

}  // namespace

LeakMapResult render_leak_map(const std::string& off_path, const std::string& png_path, std::size_t width,
                              std::uint64_t seed) {
  if (width < 8) throw std::invalid_argument("leak map width " + std::to_string(width) + " is below 8 pixels");
  const raykit_test::OffMesh off = raykit_test::read_off(off_path);
  const std::string problem = raykit_test::closedness_problem(off.triangles);
  if (!problem.empty()) throw std::runtime_error(off_path + ": not a closed mesh: " + problem);
  raykit_test::SourceMesh source{off_path.substr(off_path.find_last_of('/') + 1), {}, off.triangles};
  for (const auto& v : off.vertices) source.vertices.push_back({v[0], v[1], v[2]});
  const raykit_test::TestMesh<T> mesh = raykit_test::snapped<T>(source);

  // the camera: a grid point the oracle classifies as inside
  const std::vector<raykit_test::Origin> inside =
      raykit_test::origins(mesh, false, 1, 0, raykit_test::family_id("audit/leak map/" + source.name) ^ seed);
  if (inside.empty()) throw std::runtime_error(off_path + ": found no interior point for the camera");
  const Vec3<T> camera = raykit::convert<T>(inside.front().point);

  raykit::TriangleMesh<T> triangles;
  triangles.positions = mesh.vertices;
  triangles.triangles = mesh.triangles;
  raykit::Scene<T> moller(raykit::Kernel::moller_trumbore), exact(raykit::Kernel::exact);
  moller.add(triangles);
  exact.add(triangles);
  moller.commit();
  exact.commit();

  // the view: exact closest hits, shaded by the angle to the surface
  const Panorama panorama{width, width / 2};
  std::vector<Ray<T>> view;
  for (std::size_t y = 0; y < panorama.height; ++y) {
    for (std::size_t x = 0; x < panorama.width; ++x) {
      view.push_back({camera, raykit::convert<T>(panorama.direction(x, y))});
    }
  }
  raykit::Image image(panorama.width, panorama.height, {20, 20, 80});
  const auto seen = exact.intersect(raykit::RayBatch<T>{view.data(), view.size()});
  for (std::size_t k = 0; k < view.size(); ++k) {
    if (!seen[k]) continue;  // the exact kernel never lets a view ray out: left dark blue
    const Vec3<double> d = raykit::normalize(raykit::convert<double>(view[k].dir));
    const double facing = std::abs(raykit::dot(d, raykit::convert<double>(seen[k]->geometric_normal)));
    const auto grey = static_cast<std::uint8_t>(120 + 110 * facing);
    image.set(k % panorama.width, k / panorama.width, {grey, grey, grey});
  }

  // the edge and vertex rays: exact targets on the surface, exact directions (closed_meshes.hpp)
  std::vector<Ray<T>> aimed;
  for (const Vec3<T>& target : edge_and_vertex_targets(mesh)) aimed.push_back({camera, target - camera});
  const raykit::RayBatch<T> batch{aimed.data(), aimed.size()};
  const std::vector<std::uint8_t> moller_hits = moller.occluded(batch), exact_hits = exact.occluded(batch);
  LeakMapResult result{source.name, png_path, panorama.width, panorama.height, aimed.size(), 0, 0, 0};
  for (const Ray<T>& ray : aimed) {
    const auto [x, y] = panorama.pixel(raykit::convert<double>(ray.dir));
    image.set(x, y, {60, 60, 60});
  }
  std::set<std::pair<std::size_t, std::size_t>> leaking;
  for (std::size_t k = 0; k < aimed.size(); ++k) {
    const auto [x, y] = panorama.pixel(raykit::convert<double>(aimed[k].dir));
    if (!moller_hits[k]) {
      ++result.moller_leaks;
      leaking.insert({x, y});
      mark(image, x, y, 1, {230, 20, 20});
    }
  }
  for (std::size_t k = 0; k < aimed.size(); ++k) {
    if (exact_hits[k]) continue;
    ++result.exact_leaks;
    const auto [x, y] = panorama.pixel(raykit::convert<double>(aimed[k].dir));
    mark(image, x, y, 2, {250, 230, 0});
  }
  result.leaking_pixels = leaking.size();
  raykit::write_png(png_path, image);
  return result;
}

}  // namespace raykit_audit
