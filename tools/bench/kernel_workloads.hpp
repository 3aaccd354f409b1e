// The kernel benchmarks' workloads, for every primitive: named lists of ray–primitive cases
// that look like use (rays of the bunny camera of workloads.hpp) and the hard families of the
// [oracle] suite (tests/support/oracle_families.hpp, included, not copied).
//
// triangles  camera           workloads.hpp's bunny camera (about a third hit)
//            edges            the same camera aimed at an edge midpoint of a bunny triangle
//            near_edges       one ray per bunny triangle, aimed at its plane: half well inside, half
//                             just outside an edge (every test crosses the plane in range)
//            oracle_edge      families::triangle_edge: on or within rounding of an edge
//            oracle_coplanar  families::triangle_coplanar: in or a few ulps off the plane
//            oracle_grazing   families::triangle_parallel: parallel or nearly parallel rays
// spheres    camera           a sphere per bunny triangle (centroid, radius = farthest vertex),
//                             the camera ray aimed at a point uniform in the ball of radius 2.05 r
//                             (a third of such lines pass within r of the centre)
//            oracle_far       families::sphere_far: distance/radius 10..1e9 (float 1e4), aimed
//                             near the silhouette
//            oracle_grazing   families::sphere_grazing: tangent rays, exactly and within ulps
// planes     camera           the plane of one bunny triangle against the camera ray of another
//            oracle_parallel  families::plane_parallel: in, parallel, or nearly parallel
// polygons   N/camera         a regular N-gon (N = 4, 8, 32) per bunny triangle, in its plane,
//                             centred at its centroid, circumradius = farthest vertex, random
//                             phase; the camera ray aimed uniformly in the disk of 1.7 R
//            N/edges          the same, aimed at a point of a random edge
//            mixed/oracle_edge      families::polygon_edges_vertices (3..12 vertices, convex,
//                                   star-shaped and self-intersecting; on edges and vertices)
//            mixed/oracle_coplanar  families::polygon_coplanar
//
// Every case has a valid ray and a primitive with area / a valid sphere / a nonzero normal:
// the few degenerate cases the families generate are dropped, since CGAL's Triangle_3
// predicates require non-degenerate triangles and the workloads measure hard, not invalid,
// input. Each list is reproducible from (count, seed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <raykit/raykit.hpp>

#include "support/oracle_families.hpp"
#include "support/oracle_suite.hpp"
#include "workloads.hpp"

namespace raykit_bench {

namespace families = raykit_test::families;
template <class T>
using TriangleCase = families::TriangleCase<T>;
template <class T>
using SphereCase = families::SphereCase<T>;
template <class T>
using PlaneCase = families::PlaneCase<T>;
template <class T>
using PolygonCase = families::PolygonCase<T>;

template <class Case>
struct NamedWorkload {
  std::string name;
  std::vector<Case> cases;
};

// The polygon sizes of the n-gon workloads.
inline constexpr int polygon_sizes[] = {4, 8, 32};

namespace detail {

template <class T>
bool is_usable(const TriangleCase<T>& c) {
  return raykit::is_valid(c.ray) && !raykit::has_zero_area(c.tri);
}
template <class T>
bool is_usable(const SphereCase<T>& c) {
  return raykit::is_valid(c.ray) && raykit::is_valid(c.sphere);
}
template <class T>
bool is_usable(const PlaneCase<T>& c) {
  return raykit::is_valid(c.ray) && raykit::is_finite(c.plane.normal) && !raykit::is_zero(c.plane.normal) &&
         std::isfinite(c.plane.d);
}
template <class T>
bool is_usable(const PolygonCase<T>& c) {
  return raykit::is_valid(c.ray) &&
         raykit::polygon_plane(raykit::PolygonView<T>{c.vertices.data(), c.vertices.size()}).has_value();
}

// `count` usable cases of an oracle family, case i from raykit_test::Random(seed, family, i)
// as the [oracle] suite draws them.
template <class T, class Case, class Generate>
NamedWorkload<Case> family_workload(const std::string& name, Generate generate, std::size_t count,
                                    std::uint64_t seed) {
  const std::uint64_t family = raykit_test::family_id("bench/" + name + "/" + raykit_test::precision_name<T>());
  NamedWorkload<Case> workload{name, {}};
  workload.cases.reserve(count);
  for (std::uint64_t index = 0; workload.cases.size() < count; ++index) {
    raykit_test::Random random(seed, family, index);
    Case c = generate(random);
    if (is_usable(c)) workload.cases.push_back(std::move(c));
  }
  return workload;
}

template <class T>
std::vector<TriangleCase<T>> as_cases(const std::vector<RayTrianglePair<T>>& pairs) {
  std::vector<TriangleCase<T>> cases;
  cases.reserve(pairs.size());
  for (const auto& pair : pairs) cases.push_back({pair.ray, pair.triangle});
  return cases;
}

template <class T>
raykit::Vec3<T> centroid(const raykit::Triangle<T>& tri) {
  return (tri.a + tri.b + tri.c) / T(3);
}
template <class T>
T farthest_vertex(const raykit::Triangle<T>& tri, const raykit::Vec3<T>& centre) {
  return std::max({raykit::length(tri.a - centre), raykit::length(tri.b - centre), raykit::length(tri.c - centre)});
}

// An orthonormal pair spanning the plane with normal n (in double: the placement, not the
// test, is what these vectors decide).
struct PlaneBasis {
  raykit::Vec3<double> u, v;
};
inline PlaneBasis plane_basis(const raykit::Vec3<double>& normal) {
  const raykit::Vec3<double> n = raykit::normalize(normal);
  const raykit::Vec3<double> helper = std::abs(n.x) < 0.6 ? raykit::Vec3<double>{1, 0, 0} : raykit::Vec3<double>{0, 1, 0};
  const raykit::Vec3<double> u = raykit::normalize(raykit::cross(n, helper));
  return {u, raykit::cross(n, u)};
}

// The camera rays of the bunny workload: their eyes and triangles place the other primitives.
template <class T>
std::vector<RayTrianglePair<T>> camera_pairs(const ObjMesh& bunny, std::size_t count, std::uint64_t seed) {
  return make_pairs<T>(bunny, Workload::camera, count, seed);
}

}  // namespace detail

template <class T>
std::vector<NamedWorkload<TriangleCase<T>>> triangle_workloads(const ObjMesh& bunny, std::size_t count,
                                                               std::uint64_t seed = 1) {
  using Random = raykit_test::Random;
  std::vector<NamedWorkload<TriangleCase<T>>> workloads;
  workloads.push_back({"camera", detail::as_cases(make_pairs<T>(bunny, Workload::camera, count, seed))});
  workloads.push_back({"edges", detail::as_cases(make_pairs<T>(bunny, Workload::edges, count, seed))});
  workloads.push_back({"near_edges", detail::as_cases(make_pairs<T>(bunny, Workload::near_edges, count, seed))});
  workloads.push_back(detail::family_workload<T, TriangleCase<T>>(
      "oracle_edge", families::triangle_edge<T, Random>, count, seed));
  workloads.push_back(detail::family_workload<T, TriangleCase<T>>(
      "oracle_coplanar", families::triangle_coplanar<T, Random>, count, seed));
  workloads.push_back(detail::family_workload<T, TriangleCase<T>>(
      "oracle_grazing", families::triangle_parallel<T, Random>, count, seed));
  return workloads;
}

template <class T>
std::vector<NamedWorkload<SphereCase<T>>> sphere_workloads(const ObjMesh& bunny, std::size_t count,
                                                           std::uint64_t seed = 1) {
  using Random = raykit_test::Random;
  std::vector<NamedWorkload<SphereCase<T>>> workloads;
  NamedWorkload<SphereCase<T>> camera{"camera", {}};
  // Its own stream: seeded like make_pairs, the offsets would repeat the camera's own draws.
  std::mt19937_64 random(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& pair : detail::camera_pairs<T>(bunny, count, seed)) {
    const raykit::Vec3<T> centre = detail::centroid(pair.triangle);
    const T radius = detail::farthest_vertex(pair.triangle, centre);
    raykit::Vec3<double> offset;
    do offset = {unit(random), unit(random), unit(random)};
    while (raykit::length_squared(offset) > 1);
    const raykit::Vec3<T> target = centre + raykit::convert<T>((2.05 * radius) * offset);
    camera.cases.push_back({{pair.ray.origin, target - pair.ray.origin}, {centre, radius}});
  }
  workloads.push_back(std::move(camera));
  workloads.push_back(detail::family_workload<T, SphereCase<T>>("oracle_far", families::sphere_far<T, Random>,
                                                                count, seed));
  workloads.push_back(detail::family_workload<T, SphereCase<T>>(
      "oracle_grazing", families::sphere_grazing<T, Random>, count, seed));
  return workloads;
}

template <class T>
std::vector<NamedWorkload<PlaneCase<T>>> plane_workloads(const ObjMesh& bunny, std::size_t count,
                                                         std::uint64_t seed = 1) {
  using Random = raykit_test::Random;
  std::vector<NamedWorkload<PlaneCase<T>>> workloads;
  NamedWorkload<PlaneCase<T>> camera{"camera", {}};
  const auto pairs = detail::camera_pairs<T>(bunny, count + 1, seed);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& tri = pairs[i + 1].triangle;
    camera.cases.push_back({pairs[i].ray, raykit::plane_from_points(tri.a, tri.b, tri.c)});
  }
  workloads.push_back(std::move(camera));
  workloads.push_back(detail::family_workload<T, PlaneCase<T>>(
      "oracle_parallel", families::plane_parallel<T, Random>, count, seed));
  return workloads;
}

// Aim of the n-gon workloads: uniformly in a disk around the centre, or at an edge point.
enum class PolygonAim { disk, edge };

template <class T>
NamedWorkload<PolygonCase<T>> regular_polygon_workload(const ObjMesh& bunny, int sides, PolygonAim aim,
                                                       std::size_t count, std::uint64_t seed) {
  using raykit::Vec3;
  constexpr double two_pi = 6.283185307179586;
  NamedWorkload<PolygonCase<T>> workload{std::to_string(sides) + (aim == PolygonAim::disk ? "/camera" : "/edges"),
                                         {}};
  std::mt19937_64 random(seed * 1000 + static_cast<std::uint64_t>(sides));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& pair : detail::camera_pairs<T>(bunny, count, seed)) {
    const Vec3<T> centre = detail::centroid(pair.triangle);
    const double radius = detail::farthest_vertex(pair.triangle, centre);
    const detail::PlaneBasis basis = detail::plane_basis(raykit::convert<double>(
        raykit::cross(pair.triangle.b - pair.triangle.a, pair.triangle.c - pair.triangle.a)));
    const auto in_plane = [&](double angle, double distance) {
      return centre + raykit::convert<T>(distance * std::cos(angle) * basis.u + distance * std::sin(angle) * basis.v);
    };
    PolygonCase<T> c;
    const double phase = two_pi * unit(random);
    for (int k = 0; k < sides; ++k) c.vertices.push_back(in_plane(phase + two_pi * k / sides, radius));
    Vec3<T> target;
    if (aim == PolygonAim::disk) {
      target = in_plane(two_pi * unit(random), 1.7 * radius * std::sqrt(unit(random)));
    } else {
      const std::size_t edge = static_cast<std::size_t>(unit(random) * sides) % static_cast<std::size_t>(sides);
      const Vec3<T>& p = c.vertices[edge];
      const Vec3<T>& q = c.vertices[(edge + 1) % c.vertices.size()];
      target = p + static_cast<T>(unit(random)) * (q - p);
    }
    c.ray = {pair.ray.origin, target - pair.ray.origin};
    workload.cases.push_back(std::move(c));
  }
  return workload;
}

template <class T>
std::vector<NamedWorkload<PolygonCase<T>>> polygon_workloads(const ObjMesh& bunny, std::size_t count,
                                                             std::uint64_t seed = 1) {
  using Random = raykit_test::Random;
  std::vector<NamedWorkload<PolygonCase<T>>> workloads;
  for (const int sides : polygon_sizes) {
    workloads.push_back(regular_polygon_workload<T>(bunny, sides, PolygonAim::disk, count, seed));
    workloads.push_back(regular_polygon_workload<T>(bunny, sides, PolygonAim::edge, count, seed));
  }
  workloads.push_back(detail::family_workload<T, PolygonCase<T>>(
      "mixed/oracle_edge", families::polygon_edges_vertices<T, Random>, count, seed));
  workloads.push_back(detail::family_workload<T, PolygonCase<T>>(
      "mixed/oracle_coplanar", families::polygon_coplanar<T, Random>, count, seed));
  return workloads;
}

// The bunny, or a message naming the file and the fetch script.
inline ObjMesh load_bunny(const char* program) {
  try {
    return read_obj(bunny_path());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s (run tools/fetch-bench-data.sh)\n", program, error.what());
    std::exit(2);
  }
}

}  // namespace raykit_bench
