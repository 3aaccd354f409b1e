// raykit::Scene (lib/scene, header raykit/scene.hpp): Embree finds the candidates, raykit's
// routines decide. Asserted:
//   - on a scene of meshes (cube, tetrahedra, an icosphere with vertex normals), spheres, planes
//     and polygons, in three layouts (compact; with a patch of tiny triangles far from the rest;
//     sparse: the cube, a sphere, a plane and the far patch), with thousands of seeded rays of
//     ten families (random, aimed at vertices, aimed at edges, grazing and coplanar, starting
//     inside, bounded and unbounded ranges, far-away origins, axis-aligned, at the far patch,
//     tangent to primitive boxes: in a box face's plane or along its edge, near and far):
//     with exact and exact_half_open, intersect equals a brute-force loop over every primitive
//     with the same raykit routine (the same t to the bit, the same geometry and primitive under
//     the tie rule, the same barycentrics), occluded is true iff the brute force finds a hit,
//     and all_hits equals the brute force's sorted crossings; with moller_trumbore and
//     watertight the header's weaker promise (every hit near its primitive is found, see
//     compare()), and the rays that differ at all are counted and reported;
//   - embree_native (Embree's own triangles) hits the same triangle as exact on clear interior
//     rays, with t and barycentrics close;
//   - the batch calls give the single-ray answers, deterministically; so do four threads
//     querying one scene at once (single rays and batches, every kernel) and four scenes built
//     and queried on four threads at once ([threads]); the tie rule; normals;
//     invalid rays, the empty scene, queries before commit and bad adds; coordinates near
//     double's range (answered by testing every primitive); Embree errors as exceptions;
//   - all_hits with exact_half_open crosses a closed mesh an odd number of times from inside and
//     an even number from outside, for rays aimed exactly at vertices and edges.
// Knobs: RAYKIT_SCENE_RAYS (rays per family, default 300), RAYKIT_ORACLE_SEED.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "embree_device.hpp"  // lib/scene/src: the Embree error handling, tested directly
#include "raykit/scene.hpp"
#include "raykit/triangle/closest_point.hpp"
#include "raykit/triangle/solid_angle.hpp"
#include "support/closed_meshes.hpp"
#include "support/hexfloat.hpp"
#include "support/off_reader.hpp"
#include "support/oracle_suite.hpp"
#include "support/scene_reference.hpp"

using raykit::Kernel;
using raykit::Ray;
using raykit::Scene;
using raykit::SceneHit;
using raykit::TriangleMesh;
using raykit::Vec3;
using raykit_test::hex;
using raykit_test::kernel_name;
using raykit_test::Random;

namespace {

constexpr Kernel decided_kernels[] = {Kernel::moller_trumbore, Kernel::watertight, Kernel::exact,
                                      Kernel::exact_half_open};
constexpr Kernel all_kernels[] = {Kernel::moller_trumbore, Kernel::watertight, Kernel::exact,
                                  Kernel::exact_half_open, Kernel::embree_native};


std::size_t rays_per_family() {
  static const std::size_t rays =
      static_cast<std::size_t>(raykit_test::environment_number("RAYKIT_SCENE_RAYS", 300));
  return rays;
}

// ---- the test scene ------------------------------------------------------------------------

template <class T>
TriangleMesh<T> cube(const Vec3<double>& center, double half) {
  TriangleMesh<T> mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.positions.push_back(raykit::convert<T>(
        center + Vec3<double>{(i & 1) ? half : -half, (i & 2) ? half : -half, (i & 4) ? half : -half}));
  }
  // outward, counter-clockwise seen from outside
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

template <class T>
TriangleMesh<T> tetrahedron(const std::array<Vec3<double>, 4>& corners) {
  TriangleMesh<T> mesh;
  for (const auto& corner : corners) mesh.positions.push_back(raykit::convert<T>(corner));
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

// The icosphere of closed_meshes.hpp around center, with its unit vertex normals.
template <class T>
TriangleMesh<T> ball_mesh(const Vec3<double>& center, double radius, int subdivisions) {
  const raykit_test::SourceMesh source = raykit_test::icosphere(subdivisions);
  TriangleMesh<T> mesh;
  for (const Vec3<double>& v : source.vertices) {
    mesh.positions.push_back(raykit::convert<T>(center + radius * v));
    mesh.normals.push_back(raykit::convert<T>(v));
  }
  mesh.triangles = source.triangles;
  return mesh;
}

// A grid of n x n cells of size h, two triangles each, in a tilted plane at `corner`.
template <class T>
TriangleMesh<T> patch(const Vec3<double>& corner, double h, int n) {
  TriangleMesh<T> mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.positions.push_back(raykit::convert<T>(corner + Vec3<double>{i * h, j * h, 0.3 * (i + j) * h}));
    }
  }
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return mesh;
}

template <class T>
std::vector<Vec3<T>> polygon(std::initializer_list<Vec3<double>> vertices) {
  std::vector<Vec3<T>> result;
  for (const auto& v : vertices) result.push_back(raykit::convert<T>(v));
  return result;
}

// The far patch: tiny triangles far from the rest, so that the scene's padding (relative to its
// size) dwarfs them and Embree's float ray is far from the caller's ray in absolute terms.
template <class T>
struct FarPatch {
  static Vec3<double> corner() { return std::is_same_v<T, float> ? Vec3<double>{3000, -2000, 1500} : Vec3<double>{1e6, -2e6, 5e5}; }
  static double cell() { return std::is_same_v<T, float> ? 1e-2 : 1e-6; }
};

// compact: the scene's primitives close together; spread: with the far patch; sparse: the cube,
// a sphere, a plane and the far patch.
enum class Layout { compact, spread, sparse };
const char* layout_name(Layout layout) {
  switch (layout) {
    case Layout::compact: return "compact";
    case Layout::spread: return "spread (with the far patch)";
    case Layout::sparse: return "sparse (cube, sphere, plane, far patch)";
  }
  return "?";
}

// The shapes of a layout in add order (their geometry ids 0, 1, 2, ...), each given to add.
template <class T, class Add>
void add_shapes(Layout layout, const Add& add) {
  add(cube<T>({0, 0, 0}, 1));
  if (layout == Layout::sparse) {
    // only the cube, a sphere, a plane and the far patch: Embree's leaves are small, so a
    // float ray that strayed from the caller's ray would miss the patch's triangles
    add(raykit::Sphere<T>{raykit::convert<T>(Vec3<double>{-3, 0, 0}), T(0.75)});
    add(raykit::Plane<T>{{0, 1, 0}, 4});
    add(patch<T>(FarPatch<T>::corner(), FarPatch<T>::cell(), 6));
    return;
  }
  add(tetrahedron<T>({Vec3<double>{3, 0, 0}, {4, 0, 0}, {3, 1.5, 0}, {3.2, 0.3, 1.2}}));
  add(tetrahedron<T>({Vec3<double>{0.5, 0.5, 0.5}, {1.8, 0.6, 0.4}, {0.6, 1.9, 0.5}, {0.7, 0.6, 1.7}}));
  add(ball_mesh<T>({0, 3.5, 0.5}, 1.2, 2));
  add(raykit::Sphere<T>{raykit::convert<T>(Vec3<double>{-3, 0, 0}), T(0.75)});
  add(raykit::Sphere<T>{raykit::convert<T>(Vec3<double>{0.2, -0.1, 0.1}), T(0.4)});
  add(raykit::Sphere<T>{raykit::convert<T>(Vec3<double>{-1.5, 2.5, 2}), T(0.5)});
  add(raykit::Plane<T>{{0, 1, 0}, 4});                      // y = -4
  add(raykit::Plane<T>{{3, 0, 3}, T(15)});                  // x + z = -5
  add(polygon<T>({{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}}));   // above the cube
  add(polygon<T>({{-4, -3, -2}, {-1, -3, -2}, {-1, -2, -2}, {-3, -2, -2}, {-3, 0, -2}, {-4, 0, -2}}));  // L
  add(polygon<T>({{2, -2, 1}, {3, -2.2, 1.5}, {3.3, -1.5, 2}, {2.5, -1, 2}, {1.8, -1.4, 1.3}}));  // tilted
  if (layout == Layout::spread) add(patch<T>(FarPatch<T>::corner(), FarPatch<T>::cell(), 6));
}

// A Scene<T> and its brute-force reference, built by the same adds; the aim points of the rays.
template <class T>
struct TestScene {
  explicit TestScene(Kernel kernel, Layout layout)
      : scene(kernel), reference(kernel == Kernel::embree_native ? Kernel::exact : kernel) {
    if (layout != Layout::compact) far_patch_id = layout == Layout::sparse ? 3 : 12;
    add_shapes<T>(layout, [this](const auto& shape) { this->add(shape); });
    scene.commit();
  }

  template <class Shape>
  void add(const Shape& shape) {
    const std::uint32_t id = scene.add(shape);
    REQUIRE(reference.add(shape) == id);
    collect(shape, id);
  }

  void collect(const TriangleMesh<T>& mesh, std::uint32_t id) {
    const bool far = id == far_patch_id;
    for (const auto& p : mesh.positions) (far ? far_vertices : vertices).push_back(p);
    for (const auto& t : mesh.triangles) {
      const raykit::Triangle<T> tri{mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
      (far ? far_triangles : triangles).push_back(tri);
    }
  }
  void collect(const std::vector<Vec3<T>>& vertices_, std::uint32_t) {
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      vertices.push_back(vertices_[i]);
      edges.push_back({vertices_[i], vertices_[(i + 1) % vertices_.size()]});
    }
    faces.push_back(vertices_);
  }
  void collect(const raykit::Sphere<T>& sphere, std::uint32_t) { spheres.push_back(sphere); }
  void collect(const raykit::Plane<T>&, std::uint32_t) {}

  std::uint32_t far_patch_id = ~0u;
  Scene<T> scene;
  raykit_test::ReferenceScene<T> reference;
  std::vector<Vec3<T>> vertices, far_vertices;
  std::vector<raykit::Triangle<T>> triangles, far_triangles;
  std::vector<std::array<Vec3<T>, 2>> edges;
  std::vector<std::vector<Vec3<T>>> faces;
  std::vector<raykit::Sphere<T>> spheres;
};

// ---- rays ------------------------------------------------------------------------------------

enum class Family { random, vertices, edges, grazing, inside, bounded, far_origin, axis_aligned, far_patch, box_tangent };
constexpr Family families[] = {Family::random,  Family::vertices,   Family::edges,
                               Family::grazing, Family::inside,     Family::bounded,
                               Family::far_origin, Family::axis_aligned, Family::far_patch,
                               Family::box_tangent};

const char* family_name(Family family) {
  switch (family) {
    case Family::random: return "random";
    case Family::vertices: return "aimed at vertices";
    case Family::edges: return "aimed at edges";
    case Family::grazing: return "grazing and coplanar";
    case Family::inside: return "starting inside";
    case Family::bounded: return "bounded and unbounded ranges";
    case Family::far_origin: return "far-away origins";
    case Family::axis_aligned: return "axis-aligned";
    case Family::far_patch: return "at the far patch";
    case Family::box_tangent: return "tangent to primitive boxes";
  }
  return "?";
}

template <class T>
Vec3<double> random_point(Random& random, double half) {
  return {random.uniform(-half, half), random.uniform(-half, half), random.uniform(-half, half)};
}

template <class T>
Vec3<T> pick(Random& random, const std::vector<Vec3<T>>& points) {
  return points[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(points.size()) - 1))];
}
template <class T>
raykit::Triangle<T> pick(Random& random, const std::vector<raykit::Triangle<T>>& triangles) {
  return triangles[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(triangles.size()) - 1))];
}

// A point of the triangle with barycentrics drawn uniformly.
template <class T>
Vec3<double> point_in(Random& random, const raykit::Triangle<T>& tri) {
  double u = random.unit(), v = random.unit();
  if (u + v > 1) {
    u = 1 - u;
    v = 1 - v;
  }
  const Vec3<double> a = raykit::convert<double>(tri.a);
  return a + u * (raykit::convert<double>(tri.b) - a) + v * (raykit::convert<double>(tri.c) - a);
}

template <class T>
T& component(Vec3<T>& v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}
template <class T>
T component(const Vec3<T>& v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

template <class T>
Ray<T> toward(const Vec3<double>& origin, const Vec3<T>& target) {
  const Vec3<T> o = raykit::convert<T>(origin);
  return Ray<T>{o, target - o};
}

template <class T>
Ray<T> make_ray(const TestScene<T>& test, Family family, Random& random) {
  const Vec3<double> outside = random_point<T>(random, 6);
  switch (family) {
    case Family::random:
      return Ray<T>{raykit::convert<T>(outside), raykit::convert<T>(random_point<T>(random, 1))};
    case Family::vertices:
      return toward(outside, pick(random, test.vertices));
    case Family::edges: {
      const bool polygon_edge = random.chance(0.2) && !test.edges.empty();
      Vec3<double> a, b;
      if (polygon_edge) {
        const auto& edge = test.edges[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(test.edges.size()) - 1))];
        a = raykit::convert<double>(edge[0]);
        b = raykit::convert<double>(edge[1]);
      } else {
        const raykit::Triangle<T> tri = pick(random, test.triangles);
        a = raykit::convert<double>(tri.a);
        b = raykit::convert<double>(tri.b);
      }
      return toward(outside, raykit::convert<T>(a + random.unit() * (b - a)));
    }
    case Family::grazing: {
      // through a point of a face, along the face's plane, tilted by nothing or by a tiny angle
      const raykit::Triangle<T> tri = pick(random, test.triangles);
      const Vec3<double> through = point_in(random, tri);
      const Vec3<double> a = raykit::convert<double>(tri.a), b = raykit::convert<double>(tri.b), c = raykit::convert<double>(tri.c);
      const Vec3<double> normal = raykit::normalize(raykit::cross(b - a, c - a));
      const Vec3<double> along = raykit::normalize((random.chance(0.5) ? b - a : c - b) + random.uniform(-0.3, 0.3) * (c - a));
      const double tilts[] = {0, 1e-3, 1e-6, 1e-9, 1e-14};
      const double tilt = tilts[random.integer(0, 4)] * random.sign();
      const Vec3<double> dir = along + tilt * normal;
      return Ray<T>{raykit::convert<T>(through - random.uniform(1, 4) * dir), raykit::convert<T>(dir)};
    }
    case Family::inside: {
      Vec3<double> origin;
      const double u = random.unit();
      if (u < 0.4) {
        origin = random_point<T>(random, 0.95);  // the cube (and maybe the small sphere)
      } else if (u < 0.7) {
        origin = Vec3<double>{0, 3.5, 0.5} + random_point<T>(random, 0.6);  // the icosphere
      } else {
        const raykit::Sphere<T>& sphere = test.spheres[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(test.spheres.size()) - 1))];
        origin = raykit::convert<double>(sphere.center) + random_point<T>(random, 0.5 * sphere.radius);
      }
      return Ray<T>{raykit::convert<T>(origin), raykit::convert<T>(random_point<T>(random, 1))};
    }
    case Family::bounded: {
      Ray<T> ray = random.chance(0.5) ? toward(outside, pick(random, test.vertices))
                                      : Ray<T>{raykit::convert<T>(outside), raykit::convert<T>(random_point<T>(random, 1))};
      const double u = random.unit();
      if (u < 0.15) {
        ray.tmin = -std::numeric_limits<T>::infinity();
        ray.tmax = std::numeric_limits<T>::infinity();
      } else if (u < 0.25) {
        ray.tmin = -std::numeric_limits<T>::infinity();
        ray.tmax = static_cast<T>(random.uniform(-2, 2));
      } else if (u < 0.35) {
        ray.tmin = ray.tmax = static_cast<T>(random.uniform(0, 2));
      } else {
        ray.tmin = static_cast<T>(random.uniform(-3, 1.5));
        ray.tmax = ray.tmin + static_cast<T>(random.uniform(0, 3));
      }
      return ray;
    }
    case Family::far_origin: {
      const double distance = std::is_same_v<T, float> ? random.log_uniform(1e3, 1e7) : random.log_uniform(1e6, 1e14);
      const Vec3<double> from = distance * raykit::normalize(random_point<T>(random, 1) + Vec3<double>{0, 0, 1e-3});
      const Vec3<T> target = random.chance(0.5) ? pick(random, test.vertices) : raykit::convert<T>(random_point<T>(random, 2));
      return toward(from, target);
    }
    case Family::axis_aligned: {
      Vec3<double> dir{0, 0, 0};
      const int axis = static_cast<int>(random.integer(0, 2));
      const double sign = random.sign();
      if (axis == 0) dir.x = sign;
      if (axis == 1) dir.y = sign;
      if (axis == 2) dir.z = sign;
      if (random.chance(0.3)) dir = dir + Vec3<double>{random.uniform(-1, 1), 0, 0};  // one zero component left
      Vec3<double> origin = random_point<T>(random, 3);
      if (random.chance(0.3)) origin = raykit::convert<double>(pick(random, test.vertices)) - 4.0 * dir;  // through a vertex
      return Ray<T>{raykit::convert<T>(origin), raykit::convert<T>(dir)};
    }
    case Family::far_patch: {
      if (test.far_triangles.empty()) return Ray<T>{raykit::convert<T>(outside), raykit::convert<T>(random_point<T>(random, 1))};
      const double h = FarPatch<T>::cell();
      const Vec3<T> target = random.chance(0.5) ? pick(random, test.far_vertices)
                                                : raykit::convert<T>(point_in(random, pick(random, test.far_triangles)));
      const Vec3<double> from = random.chance(0.7)
                                    ? raykit::convert<double>(target) + (20 * h) * (random_point<T>(random, 1) + Vec3<double>{0, 0, 1.5})
                                    : outside;
      return toward(from, target);
    }
    case Family::box_tangent: {
      // In the plane of a face of a primitive's bounding box (or along an edge of it), through a
      // corner of the box, a vertex on that face or the point where a sphere touches it, from
      // near and far: where Embree's box test has no room but the pad
      // (docs/proofs/embree-traversal.md#embrees-box-test).
      Vec3<T> lo, hi, target;
      const bool sphere = random.chance(0.2);
      const bool far = !sphere && random.chance(0.2) && !test.far_triangles.empty();
      if (sphere) {
        const raykit::Sphere<T>& ball = test.spheres[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(test.spheres.size()) - 1))];
        const Vec3<T> r{ball.radius, ball.radius, ball.radius};
        lo = ball.center - r;
        hi = ball.center + r;
        target = ball.center;
      } else {
        const raykit::Triangle<T> tri = pick(random, far ? test.far_triangles : test.triangles);
        for (int axis = 0; axis < 3; ++axis) {
          component(lo, axis) = std::min({component(tri.a, axis), component(tri.b, axis), component(tri.c, axis)});
          component(hi, axis) = std::max({component(tri.a, axis), component(tri.b, axis), component(tri.c, axis)});
        }
        target = random.chance(0.5) ? tri.a : random.chance(0.5) ? tri.b : tri.c;
      }
      Vec3<T> dir{static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1))};
      const int first = static_cast<int>(random.integer(0, 2));
      const int faces = random.chance(0.3) ? 2 : 1;  // a face's plane, or an edge's line
      const T slopes[] = {T(0), std::numeric_limits<T>::denorm_min(), T(1e-20), T(1e-6)};
      for (int k = 0; k < faces; ++k) {
        const int axis = (first + k) % 3;
        component(target, axis) = random.chance(0.5) ? component(hi, axis) : component(lo, axis);
        component(dir, axis) = slopes[random.integer(0, 3)] * static_cast<T>(random.sign());
      }
      if (!sphere && random.chance(0.3)) target = random.chance(0.5) ? lo : hi;  // a corner of the box
      T& free = component(dir, (first + faces) % 3);
      if (std::abs(free) < T(0.1)) free = T(1);
      const double distances[] = {0.5, 4, 1e3, std::is_same_v<T, float> ? 1e5 : 1e9};
      // a zero component of dir leaves the origin exactly in the face's plane
      return Ray<T>{target - static_cast<T>(distances[random.integer(0, 3)] * random.uniform(0.5, 1.5)) * dir, dir};
    }
  }
  return Ray<T>{};
}

// ---- comparisons -----------------------------------------------------------------------------

template <class T>
bool same(const SceneHit<T>& hit, const raykit_test::ReferenceHit<T>& reference) {
  return hit.t == reference.t && hit.geometry == reference.geometry && hit.primitive == reference.primitive &&
         hit.b0 == reference.b0 && hit.b1 == reference.b1 && hit.b2 == reference.b2;
}
template <class T>
std::string describe(const std::optional<SceneHit<T>>& hit) {
  if (!hit) return "miss";
  return "t " + hex(hit->t) + " geometry " + std::to_string(hit->geometry) + " primitive " + std::to_string(hit->primitive) +
         " b " + hex(hit->b0) + " " + hex(hit->b1) + " " + hex(hit->b2);
}
template <class T>
std::string describe(const std::optional<raykit_test::ReferenceHit<T>>& hit) {
  if (!hit) return "miss";
  return "t " + hex(hit->t) + " geometry " + std::to_string(hit->geometry) + " primitive " + std::to_string(hit->primitive) +
         " b " + hex(hit->b0) + " " + hex(hit->b1) + " " + hex(hit->b2);
}
template <class T>
bool same_hit(const SceneHit<T>& a, const SceneHit<T>& b) {
  return a.t == b.t && a.geometry == b.geometry && a.primitive == b.primitive && a.b0 == b.b0 && a.b1 == b.b1 &&
         a.b2 == b.b2 && a.geometric_normal == b.geometric_normal && a.shading_normal == b.shading_normal &&
         a.kind == b.kind;
}
template <class T>
bool same_hits(const std::vector<SceneHit<T>>& a, const std::vector<SceneHit<T>>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), same_hit<T>);
}

// Every query's answers on a list of rays, asked one ray at a time or by the batch calls; the
// point query at each ray's origin.
template <class T>
struct Answers {
  std::vector<std::optional<SceneHit<T>>> closest;
  std::vector<std::uint8_t> occluded;  // 1 = occluded
  std::vector<std::vector<SceneHit<T>>> all;
  std::vector<std::optional<raykit::ClosestPoint<T>>> nearest;  // closest_point(origin)
  std::vector<T> winding;                                        // winding_number(origin)
  std::vector<std::uint8_t> inside;                              // contains(origin, winding)
  std::vector<T> signed_distance;                                // signed_distance(origin, winding)
};
template <class T>
Answers<T> one_by_one(const Scene<T>& scene, const std::vector<Ray<T>>& rays) {
  Answers<T> answers;
  for (const Ray<T>& ray : rays) {
    answers.closest.push_back(scene.intersect(ray));
    answers.occluded.push_back(scene.occluded(ray) ? 1 : 0);
    answers.all.push_back(scene.all_hits(ray));
    answers.nearest.push_back(scene.closest_point(ray.origin));
    answers.winding.push_back(scene.winding_number(ray.origin));
    answers.inside.push_back(scene.contains(ray.origin, raykit::Containment::winding) ? 1 : 0);
    answers.signed_distance.push_back(scene.signed_distance(ray.origin, raykit::Containment::winding));
  }
  return answers;
}
template <class T>
Answers<T> in_batch(const Scene<T>& scene, const std::vector<Ray<T>>& rays) {
  const raykit::RayBatch<T> batch{rays.data(), rays.size()};
  std::vector<Vec3<T>> origins;
  for (const Ray<T>& ray : rays) origins.push_back(ray.origin);
  const raykit::PointBatch<T> points{origins.data(), origins.size()};
  return {scene.intersect(batch),
          scene.occluded(batch),
          scene.all_hits(batch),
          scene.closest_point(points),
          scene.winding_number(points),
          scene.contains(points, raykit::Containment::winding),
          scene.signed_distance(points, raykit::Containment::winding)};
}
// Two closest points: every field, bit for bit.
template <class T>
bool same_point(const std::optional<raykit::ClosestPoint<T>>& a, const std::optional<raykit::ClosestPoint<T>>& b) {
  if (!a || !b) return a.has_value() == b.has_value();
  return a->point == b->point && a->distance == b->distance && a->geometry == b->geometry && a->primitive == b->primitive &&
         a->b0 == b->b0 && a->b1 == b->b1 && a->b2 == b->b2;
}
// The number of answers (of every query) that differ, bit for bit, normals included.
template <class T>
std::size_t differences(const Answers<T>& a, const Answers<T>& b) {
  if (a.closest.size() != b.closest.size() || a.occluded.size() != b.occluded.size() || a.all.size() != b.all.size() ||
      a.nearest.size() != b.nearest.size() || a.winding.size() != b.winding.size() ||
      a.inside.size() != b.inside.size() || a.signed_distance.size() != b.signed_distance.size()) {
    return std::max({a.closest.size(), b.closest.size(), std::size_t{1}});
  }
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.closest.size(); ++i) {
    count += a.closest[i].has_value() != b.closest[i].has_value() || (a.closest[i] && !same_hit(*a.closest[i], *b.closest[i]));
    count += a.occluded[i] != b.occluded[i];
    count += !same_hits(a.all[i], b.all[i]);
    count += !same_point(a.nearest[i], b.nearest[i]);
    // equal (or both NaN: the answer for a non-finite origin)
    const auto same_number = [](T x, T y) { return x == y || (std::isnan(x) && std::isnan(y)); };
    count += !same_number(a.winding[i], b.winding[i]) + (a.inside[i] != b.inside[i]) +
             !same_number(a.signed_distance[i], b.signed_distance[i]);
  }
  return count;
}
template <class T>
std::size_t hit_count(const Answers<T>& answers) {
  return static_cast<std::size_t>(std::count_if(answers.closest.begin(), answers.closest.end(),
                                                [](const auto& hit) { return hit.has_value(); }));
}

// The exact kernels: the scene's answers are the brute force's, all of them. The fast kernels
// can "hit" a primitive the ray misses by far more than the scene's padding (their rounding
// grows with the distance of the origin and without bound for grazing rays); raykit/scene.hpp
// promises every hit whose point lies within 2^-22 of the scene's extent of its primitive's
// bounding box ("near" here), and only hits of the brute force. So for them: all_hits is a
// subsequence of the brute force's and holds every near hit; intersect is the brute force's
// closest when that one is near, else a brute-force hit between its closest and its first near
// one; occluded is true when a near hit exists and false when no hit does. The rays on which
// the fast kernels' answers differ from the brute force's at all are counted and reported.
template <class T>
std::string compare(const TestScene<T>& test, Kernel kernel, const Ray<T>& ray, bool& differs) {
  const bool exact = kernel == Kernel::exact || kernel == Kernel::exact_half_open;
  const auto expected = test.reference.closest(ray);
  const auto expected_all = test.reference.hits(ray);
  const auto hit = test.scene.intersect(ray);
  const bool occluded = test.scene.occluded(ray);
  const auto all = test.scene.all_hits(ray);
  const long double near = std::ldexp(static_cast<long double>(test.reference.extent()), -22);
  const auto is_near = [&](const raykit_test::ReferenceHit<T>& h) {
    return test.reference.distance_from_primitive(ray, h) <= near;
  };
  const auto index_in_expected = [&](const SceneHit<T>& h) -> std::ptrdiff_t {
    for (std::size_t i = 0; i < expected_all.size(); ++i) {
      if (same(h, expected_all[i])) return static_cast<std::ptrdiff_t>(i);
    }
    return -1;
  };
  bool all_same = all.size() == expected_all.size();
  for (std::size_t i = 0; all_same && i < all.size(); ++i) all_same = same(all[i], expected_all[i]);
  const bool closest_same = hit.has_value() == expected.has_value() && (!hit || same(*hit, *expected));
  differs = !all_same || !closest_same || occluded != expected.has_value();

  std::string problem;
  if (exact) {
    if (!closest_same) problem += " intersect " + describe(hit) + ", brute force " + describe(expected) + ";";
    if (occluded != expected.has_value()) problem += " occluded " + std::to_string(occluded) + ";";
    if (!all_same) problem += " all_hits: " + std::to_string(all.size()) + " hits, brute force " + std::to_string(expected_all.size()) + ";";
    return problem;
  }
  // all_hits: an increasing subsequence of the brute force's, with every near hit
  std::ptrdiff_t previous = -1;
  std::vector<bool> reported(expected_all.size(), false);
  for (const SceneHit<T>& h : all) {
    const std::ptrdiff_t at = index_in_expected(h);
    if (at <= previous) {
      problem += " all_hits: " + describe(std::optional<SceneHit<T>>(h)) + " is not a brute-force hit (or out of order);";
      break;
    }
    reported[static_cast<std::size_t>(at)] = true;
    previous = at;
  }
  std::optional<raykit_test::ReferenceHit<T>> first_near;
  for (std::size_t i = 0; i < expected_all.size(); ++i) {
    if (!is_near(expected_all[i])) continue;
    if (!first_near) first_near = expected_all[i];
    if (!reported[i]) problem += " all_hits misses the near hit " + describe(std::optional<raykit_test::ReferenceHit<T>>(expected_all[i])) + ";";
  }
  // intersect
  if (expected && is_near(*expected)) {
    if (!closest_same) problem += " intersect " + describe(hit) + ", brute force " + describe(expected) + " (near);";
  } else if (hit) {
    const std::ptrdiff_t at = index_in_expected(*hit);
    const auto as_reference = at >= 0 ? expected_all[static_cast<std::size_t>(at)] : raykit_test::ReferenceHit<T>{};
    if (at < 0 || !expected || raykit_test::reference_order(as_reference, *expected) ||
        (first_near && raykit_test::reference_order(*first_near, as_reference))) {
      problem += " intersect " + describe(hit) + " is not between the brute force's closest " + describe(expected) +
                 " and its first near hit;";
    }
  } else if (first_near) {
    problem += " intersect misses, the brute force has the near hit " + describe(first_near) + ";";
  }
  // occluded
  if (first_near && !occluded) problem += " occluded is false with a near hit;";
  if (occluded && !expected) problem += " occluded is true without any hit;";
  return problem;
}

template <class T>
void check_against_brute_force(Kernel kernel, Layout layout) {
  const std::string precision = raykit_test::precision_name<T>();
  INFO(precision << ", kernel " << kernel_name(kernel) << ", " << layout_name(layout));
  const TestScene<T> test(kernel, layout);
  std::size_t rays = 0, hit_rays = 0, crossings = 0, failures = 0, differing = 0;
  std::vector<std::string> examples;
  std::ostringstream differing_families;
  for (const Family family : families) {
    const std::uint64_t stream = raykit_test::family_id(std::string("scene/") + family_name(family) + "/" + precision);
    std::size_t differing_here = 0;
    for (std::size_t index = 0; index < rays_per_family(); ++index) {
      Random random(raykit_test::oracle_seed(), stream, index);
      const Ray<T> ray = make_ray(test, family, random);
      ++rays;
      hit_rays += test.reference.closest(ray).has_value();
      crossings += test.reference.hits(ray).size();
      bool differs = false;
      const std::string problem = compare(test, kernel, ray, differs);
      differing_here += differs;
      if (!problem.empty()) {
        ++failures;
        if (examples.size() < 8) {
          examples.push_back(std::string(family_name(family)) + " ray " + std::to_string(index) + " " + hex(ray) + ":" + problem);
        }
      }
    }
    if (differing_here != 0) differing_families << " " << family_name(family) << " " << differing_here << ";";
    differing += differing_here;
  }
  for (const std::string& example : examples) UNSCOPED_INFO(example);
  INFO(rays << " rays, " << hit_rays << " hitting, " << crossings << " crossings");
  CHECK(failures == 0);
  // the families reach the scene: most rays hit something
  CHECK(hit_rays * 2 > rays);
  if (differing != 0) {
    WARN("[scene] " << precision << " " << kernel_name(kernel) << ", " << layout_name(layout) << ": " << differing << " of "
                    << rays << " rays differ from the brute force (fast-kernel hits far from their primitive):"
                    << differing_families.str());
  }
  if (kernel == Kernel::exact || kernel == Kernel::exact_half_open) CHECK(differing == 0);
}

}  // namespace

TEMPLATE_TEST_CASE("scene: intersect, occluded and all_hits equal brute force", "[unit][special]", float, double) {
  for (const Kernel kernel : decided_kernels) {
    for (const Layout layout : {Layout::compact, Layout::spread, Layout::sparse}) {
      check_against_brute_force<TestType>(kernel, layout);
    }
  }
}

// embree_native decides with Embree's float triangles, so it is compared loosely: on rays aimed
// at a triangle's interior whose exact closest hit is clear (barycentrics >= 0.05, no other hit
// within 1e-3 of its t), it must hit the same triangle, with t and barycentrics close. Only the
// compact layout: Embree's float vertices have float's resolution relative to the whole scene,
// which the far patch makes a million times larger than the other triangles (raykit/scene.hpp).
TEMPLATE_TEST_CASE("scene: embree_native agrees with exact on clear interior rays", "[unit]", float, double) {
  using T = TestType;
  {
    const TestScene<T> native(Kernel::embree_native, Layout::compact);
    const TestScene<T> exact(Kernel::exact, Layout::compact);
    const std::uint64_t stream = raykit_test::family_id(std::string("scene/native/") + raykit_test::precision_name<T>());
    std::size_t clear = 0, agree = 0, rays = 0;
    std::vector<std::string> examples;
    for (std::size_t index = 0; index < 4 * rays_per_family(); ++index) {
      Random random(raykit_test::oracle_seed(), stream, index);
      const raykit::Triangle<T> tri = pick(random, exact.triangles);
      const Vec3<double> a = raykit::convert<double>(tri.a), b = raykit::convert<double>(tri.b), c = raykit::convert<double>(tri.c);
      const double u = random.uniform(0.2, 0.6), v = random.uniform(0.1, 0.8 - u);
      const Vec3<double> target = a + u * (b - a) + v * (c - a);
      const Ray<T> ray = toward(target + random_point<T>(random, 6), raykit::convert<T>(target));
      ++rays;
      const auto all = exact.scene.all_hits(ray);
      if (all.empty()) continue;
      const SceneHit<T>& first = all.front();
      const bool isolated = all.size() == 1 || all[1].t > first.t + 1e-3 * std::max<T>(1, first.t);
      if (first.kind != raykit::PrimitiveKind::triangle || std::min({first.b0, first.b1, first.b2}) < T(0.05) || !isolated) continue;
      ++clear;
      const auto hit = native.scene.intersect(ray);
      const double tolerance = std::is_same_v<T, float> ? 1e-4 : 1e-5;
      const bool same_triangle = hit && hit->geometry == first.geometry && hit->primitive == first.primitive;
      const bool close = hit && std::abs(hit->t - first.t) <= tolerance * std::max<T>(1, first.t) &&
                         std::abs(hit->b0 - first.b0) <= 1e-3 && std::abs(hit->b1 - first.b1) <= 1e-3 &&
                         std::abs(hit->b2 - first.b2) <= 1e-3;
      if (same_triangle && close && native.scene.occluded(ray)) {
        ++agree;
      } else if (examples.size() < 8) {
        examples.push_back(hex(ray) + ": embree_native " + describe(hit) + ", exact " + describe(std::optional<SceneHit<T>>(first)));
      }
    }
    for (const std::string& example : examples) UNSCOPED_INFO(example);
    INFO(rays << " rays, " << clear << " clear");
    CHECK(agree == clear);
    CHECK(clear * 2 > rays);
  }
}

namespace {

// `count` rays of every family, each family's from the stream "scene/<stream>/<family>".
template <class T>
std::vector<Ray<T>> family_rays(const TestScene<T>& test, const std::string& stream, std::size_t count) {
  std::vector<Ray<T>> rays;
  for (const Family family : families) {
    for (std::size_t index = 0; index < count; ++index) {
      Random random(raykit_test::oracle_seed(), raykit_test::family_id("scene/" + stream + "/" + family_name(family)), index);
      rays.push_back(make_ray(test, family, random));
    }
  }
  return rays;
}

}  // namespace

// Batches: each answer is the single-ray answer, bit for bit (normals included), in ray order,
// and running the batch again gives the same answers.
TEMPLATE_TEST_CASE("scene: the batch calls give the single-ray answers", "[unit]", float, double) {
  using T = TestType;
  for (const Kernel kernel : all_kernels) {
    INFO("kernel " << kernel_name(kernel));
    const TestScene<T> test(kernel, Layout::spread);
    std::vector<Ray<T>> rays = family_rays(test, "batch", 60);
    rays.push_back(Ray<T>{{0, 0, 0}, {0, 0, 0}});                                       // zero direction
    rays.push_back(Ray<T>{{std::numeric_limits<T>::quiet_NaN(), 0, 0}, {1, 0, 0}});      // NaN origin
    const Answers<T> batch = in_batch(test.scene, rays);
    REQUIRE(batch.closest.size() == rays.size());
    REQUIRE(batch.occluded.size() == rays.size());
    REQUIRE(batch.all.size() == rays.size());
    const Answers<T> single = one_by_one(test.scene, rays);
    CHECK(differences(single, batch) == 0);
    CHECK(hit_count(single) * 2 > rays.size());
    const auto again = in_batch(test.scene, rays);
    CHECK(differences(again, batch) == 0);
    CHECK(test.scene.intersect(raykit::RayBatch<T>{nullptr, 0}).empty());
  }
}

// HitNormals::skipped: every field but the normals is the computed answer's, bit for bit, and
// both normals are (0, 0, 0); single rays and batches alike.
TEMPLATE_TEST_CASE("scene: hits without normals are the same hits", "[unit]", float, double) {
  using T = TestType;
  const auto without_normals = [](SceneHit<T> hit) {
    hit.geometric_normal = hit.shading_normal = Vec3<T>{0, 0, 0};
    return hit;
  };
  for (const Kernel kernel : all_kernels) {
    INFO("kernel " << kernel_name(kernel));
    const TestScene<T> test(kernel, Layout::spread);
    const std::vector<Ray<T>> rays = family_rays(test, "normals", 40);
    const Answers<T> computed = one_by_one(test.scene, rays);
    Answers<T> expected = computed;
    for (auto& hit : expected.closest) {
      if (hit) hit = without_normals(*hit);
    }
    for (auto& hits : expected.all) {
      for (SceneHit<T>& hit : hits) hit = without_normals(hit);
    }
    Answers<T> skipped = computed;  // occluded has no normals to skip
    for (std::size_t i = 0; i < rays.size(); ++i) {
      skipped.closest[i] = test.scene.intersect(rays[i], raykit::HitNormals::skipped);
      skipped.all[i] = test.scene.all_hits(rays[i], raykit::HitNormals::skipped);
    }
    CHECK(differences(skipped, expected) == 0);
    const raykit::RayBatch<T> batch{rays.data(), rays.size()};
    skipped.closest = test.scene.intersect(batch, raykit::HitNormals::skipped);
    skipped.all = test.scene.all_hits(batch, raykit::HitNormals::skipped);
    CHECK(differences(skipped, expected) == 0);
    // the normals computed are unit vectors, so skipping them is visible
    CHECK(hit_count(computed) * 2 > rays.size());
    CHECK(differences(computed, expected) == hit_count(computed) + static_cast<std::size_t>(std::count_if(
        computed.all.begin(), computed.all.end(), [](const auto& hits) { return !hits.empty(); })));
  }
}

// ---- [threads]: several threads on one committed scene (ThreadSanitizer runs these,
// tools/test.sh --thread) ----------------------------------------------------------------------

namespace {

constexpr std::size_t query_threads = 4;

// A few rays of every family, and the rays of the Python bindings' contains() at a point: the
// zero-length ray [0, 0] (is the point on the surface) and the parity ray along (3, 5, 7).
template <class T>
std::vector<Ray<T>> thread_rays(const TestScene<T>& test) {
  std::vector<Ray<T>> rays = family_rays(test, "threads", 12);
  for (std::size_t index = 0; index < 12; ++index) {
    Random random(raykit_test::oracle_seed(), raykit_test::family_id("scene/threads/contains"), index);
    const Vec3<T> point = index % 2 == 0 ? pick(random, test.vertices) : raykit::convert<T>(random_point<T>(random, 1.5));
    rays.push_back(Ray<T>{point, {3, 5, 7}, 0, 0});
    rays.push_back(Ray<T>{point, {3, 5, 7}, 0, std::numeric_limits<T>::infinity()});
  }
  return rays;
}

// body(t) on query_threads std::threads at once (they start together); what each returns (the
// number of its answers that differ from the expected ones) per thread. An exception counts as
// one difference (Catch's assertions are not thread-safe, so the threads only count).
template <class Body>
std::vector<std::size_t> on_threads(const Body& body) {
  std::vector<std::size_t> differing(query_threads, 0);
  std::atomic<std::size_t> arrived{0};
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < query_threads; ++t) {
    threads.emplace_back([&, t] {
      arrived.fetch_add(1);
      while (arrived.load() < query_threads) std::this_thread::yield();
      try {
        differing[t] = body(t);
      } catch (...) {
        differing[t] = 1;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  return differing;
}

// For every kernel: body(kernel, the spread test scene, its thread rays, their answers one ray
// at a time on this thread).
template <class T, class Body>
void for_every_kernel(Body body) {
  for (const Kernel kernel : all_kernels) {
    INFO("kernel " << kernel_name(kernel));
    const TestScene<T> test(kernel, Layout::spread);
    const std::vector<Ray<T>> rays = thread_rays(test);
    body(kernel, test, rays, one_by_one(test.scene, rays));
  }
}

}  // namespace

// raykit/scene.hpp: after commit() the queries may run concurrently. Four threads query one
// scene at once, single rays and batches (TBB), and closest_point at the rays' origins, every
// kernel; each thread's answers equal the single-threaded ones, bit for bit.
TEMPLATE_TEST_CASE("scene: concurrent queries on one scene give the single-threaded answers", "[threads]", float, double) {
  using T = TestType;
  for_every_kernel<T>([](Kernel, const TestScene<T>& test, const std::vector<Ray<T>>& rays, const Answers<T>& expected) {
    CHECK(hit_count(expected) * 2 > rays.size());
    const std::vector<std::size_t> differing = on_threads([&](std::size_t t) {
      // half the threads ask the batch first, so single rays and batches overlap
      const Answers<T> first = t % 2 == 0 ? one_by_one(test.scene, rays) : in_batch(test.scene, rays);
      const Answers<T> second = t % 2 == 0 ? in_batch(test.scene, rays) : one_by_one(test.scene, rays);
      return differences(first, expected) + differences(second, expected);
    });
    CHECK(differing == std::vector<std::size_t>(query_threads, 0));
  });
}

// Scenes are independent (each owns its Embree device): four threads build and commit the same
// scene at once, each its own, and query it; every answer equals the scene built alone.
TEMPLATE_TEST_CASE("scene: concurrent builds of separate scenes answer as one built alone", "[threads]", float, double) {
  using T = TestType;
  for_every_kernel<T>([](Kernel kernel, const TestScene<T>&, const std::vector<Ray<T>>& rays, const Answers<T>& expected) {
    const std::vector<std::size_t> differing = on_threads([&](std::size_t) {
      Scene<T> own(kernel);
      add_shapes<T>(Layout::spread, [&own](const auto& shape) { own.add(shape); });
      own.commit();
      return differences(one_by_one(own, rays), expected) + differences(in_batch(own, rays), expected);
    });
    CHECK(differing == std::vector<std::size_t>(query_threads, 0));
  });
}

// Equal t: the smaller (geometry, primitive) wins, whatever order Embree visits them in.
TEMPLATE_TEST_CASE("scene: ties go to the smaller geometry, then the smaller primitive", "[unit][special]", float, double) {
  using T = TestType;
  // Triangles 0..3 fan around the shared vertex (1, 1, 0); 2 and 3 share the edge from it to
  // (2, 1, 0) with 0 and 1 listed after (so Morton order does not favour the lower index).
  TriangleMesh<T> fan;
  fan.positions = {{1, 1, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}, {1, 0, 0}};
  fan.triangles = {{0, 3, 4}, {0, 4, 1}, {0, 1, 2}, {0, 2, 3}};
  for (const Kernel kernel : {Kernel::exact, Kernel::watertight}) {
    INFO("kernel " << kernel_name(kernel));
    Scene<T> scene(kernel);
    const std::uint32_t plane = scene.add(raykit::Plane<T>{{0, 0, 2}, 0});  // z = 0: geometry 0
    const std::uint32_t first = scene.add(fan);
    const std::uint32_t second = scene.add(fan);  // a coincident copy: geometry 2
    scene.commit();
    REQUIRE((plane == 0 && first == 1 && second == 2));
    // through the shared edge (1.5, 1, 0) of triangles 1 and 2
    const Ray<T> edge_ray{{T(1.5), 1, 4}, {0, 0, -1}};
    const auto hit = scene.intersect(edge_ray);
    REQUIRE(hit);
    CHECK(hit->t == 4);
    CHECK(hit->geometry == 0);  // the plane
    const auto all = scene.all_hits(edge_ray);
    REQUIRE(all.size() == 5);  // the plane, triangles 1 and 2 of each mesh
    const std::array<std::array<std::uint32_t, 2>, 5> order{{{0, 0}, {1, 1}, {1, 2}, {2, 1}, {2, 2}}};
    for (std::size_t i = 0; i < 5; ++i) {
      CHECK(all[i].t == 4);
      CHECK(all[i].geometry == order[i][0]);
      CHECK(all[i].primitive == order[i][1]);
    }
    // without the plane: the smaller primitive of the first mesh; through the shared vertex,
    // every triangle of both meshes hits and primitive 0 of geometry 0 wins
    Scene<T> meshes(kernel);
    meshes.add(fan);
    meshes.add(fan);
    meshes.commit();
    const auto on_edge = meshes.intersect(edge_ray);
    REQUIRE(on_edge);
    CHECK((on_edge->geometry == 0 && on_edge->primitive == 1));
    const Ray<T> vertex_ray{{1, 1, 3}, {0, 0, -1}};
    const auto on_vertex = meshes.intersect(vertex_ray);
    REQUIRE(on_vertex);
    CHECK((on_vertex->geometry == 0 && on_vertex->primitive == 0 && on_vertex->t == 3));
    CHECK(meshes.all_hits(vertex_ray).size() == 8);
  }
}

TEMPLATE_TEST_CASE("scene: exact kernels order hits whose t round equal by their exact parameters", "[unit][special]", float, double) {
  using T = TestType;
  // Triangle 0 tilts from z = 1 down to z = 1 - e (the ray crosses it at t = 4 + e / 4, half an
  // ulp of 4), triangle 1 lies in z = 1 (t = 4): both t round to 4, and the rule by rounded t
  // and index would take 0. Exact order takes 1; the fast kernels keep the rounded order.
  const T e = std::numeric_limits<T>::epsilon() * 8;
  TriangleMesh<T> pair;
  pair.positions = {{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1 - e}, {-1, 3, 1}};
  pair.triangles = {{0, 1, 2}, {0, 1, 3}};
  const Ray<T> ray{{0, 0, 5}, {0, 0, -1}};
  for (const Kernel kernel : {Kernel::exact, Kernel::exact_half_open}) {
    INFO("kernel " << kernel_name(kernel));
    Scene<T> scene(kernel);
    scene.add(pair);
    scene.commit();
    const auto hit = scene.intersect(ray);
    REQUIRE(hit);
    CHECK(hit->primitive == 1);
    CHECK(hit->t == 4);
    // all_hits keeps the documented order: by t as returned, then index
    const auto all = scene.all_hits(ray);
    REQUIRE(all.size() == 2);
    CHECK(all[0].primitive == 0);
    // a sphere ending at z = 1 exactly ties with triangle 1 at t = 4: the smaller geometry wins
    Scene<T> with_sphere(kernel);
    const std::uint32_t sphere = with_sphere.add(raykit::Sphere<T>{{0, 0, 0}, 1});
    with_sphere.add(pair);
    with_sphere.commit();
    const auto first = with_sphere.intersect(ray);
    REQUIRE(first);
    CHECK((first->geometry == sphere && first->t == 4));
  }
  Scene<T> fast(Kernel::watertight);
  fast.add(pair);
  fast.commit();
  const auto rounded = fast.intersect(ray);
  REQUIRE(rounded);
  CHECK(rounded->t == 4);
}

TEMPLATE_TEST_CASE("scene: subnormal inputs are exact on every thread", "[unit][special]", float, double) {
  using T = TestType;
  // Embree's BVH build leaves flush-to-zero and denormals-are-zero set in its TBB worker threads;
  // a batch query then runs on them. The point o = (-denorm_min, 1, 1) (a ray with tmin = tmax
  // = 0) lies just off the plane x = 0 of the grid: a miss, unless the subnormal is read as 0.
  // 20,000 triangles so that the build runs in parallel.
  TriangleMesh<T> grid;
  constexpr std::uint32_t side = 100;
  for (std::uint32_t i = 0; i <= side; ++i) {
    for (std::uint32_t j = 0; j <= side; ++j) grid.positions.push_back({0, T(2) * T(i) / side, T(2) * T(j) / side});
  }
  for (std::uint32_t i = 0; i < side; ++i) {
    for (std::uint32_t j = 0; j < side; ++j) {
      const std::uint32_t corner = i * (side + 1) + j;
      grid.triangles.push_back({corner, corner + side + 1, corner + 1});
      grid.triangles.push_back({corner + 1, corner + side + 1, corner + side + 2});
    }
  }
  const Ray<T> point{{-std::numeric_limits<T>::denorm_min(), 1, 1}, {3, 5, 7}, 0, 0};
  const Ray<T> on_plane{{0, T(1.0078125), T(1.00390625)}, {3, 5, 7}, 0, 0};  // inside a triangle
  REQUIRE_FALSE(raykit::intersect(point, raykit::Triangle<T>{{0, 0, 0}, {0, 2, 0}, {0, 0, 2}}, raykit::exact));
  for (const Kernel kernel : {Kernel::exact, Kernel::exact_half_open, Kernel::watertight}) {
    INFO("kernel " << kernel_name(kernel));
    Scene<T> scene(kernel);
    scene.add(grid);
    scene.commit();
    // the answer on this thread (default environment); exact: a miss, as the routine says
    const bool expected = scene.intersect(point).has_value();
    if (kernel != Kernel::watertight) CHECK_FALSE(expected);
    if (kernel == Kernel::exact) CHECK(scene.intersect(on_plane));  // the grid is there (half-open: never at t == tmin)
    const std::vector<Ray<T>> rays(100000, point);
    const auto hits = scene.intersect(raykit::RayBatch<T>{rays.data(), rays.size()});
    const auto blocked = scene.occluded(raykit::RayBatch<T>{rays.data(), rays.size()});
    const auto crossings = scene.all_hits(raykit::RayBatch<T>{rays.data(), rays.size()});
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      wrong += hits[i].has_value() != expected || (blocked[i] != 0) != expected || crossings[i].empty() == expected;
    }
    CHECK(wrong == 0);
  }
}

TEMPLATE_TEST_CASE("scene: invalid rays miss", "[unit][special]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const Kernel kernel : all_kernels) {
    INFO("kernel " << kernel_name(kernel));
    const TestScene<T> test(kernel, Layout::compact);
    const Ray<T> valid{{5, 0.25, 0.5}, {-1, 0, 0}};
    REQUIRE(test.scene.intersect(valid));
    const Ray<T> invalid[] = {
        {{nan, 0.25, 0.5}, {-1, 0, 0}},    {{5, 0.25, 0.5}, {-1, nan, 0}},   {{inf, 0.25, 0.5}, {-1, 0, 0}},
        {{5, 0.25, 0.5}, {-inf, 0, 0}},    {{5, 0.25, 0.5}, {0, 0, 0}},      {{5, 0.25, 0.5}, {-1, 0, 0}, 2, 1},
        {{5, 0.25, 0.5}, {-1, 0, 0}, nan}, {{5, 0.25, 0.5}, {-1, 0, 0}, 0, nan}};
    for (const Ray<T>& ray : invalid) {
      INFO(hex(ray));
      CHECK_FALSE(test.scene.intersect(ray));
      CHECK_FALSE(test.scene.occluded(ray));
      CHECK(test.scene.all_hits(ray).empty());
    }
  }
}

TEMPLATE_TEST_CASE("scene: an empty scene, and a scene of planes only", "[unit]", float, double) {
  using T = TestType;
  for (const Kernel kernel : all_kernels) {
    Scene<T> empty(kernel);
    empty.commit();
    const Ray<T> ray{{0, 0, 5}, {0, 0, -1}};
    CHECK_FALSE(empty.intersect(ray));
    CHECK_FALSE(empty.occluded(ray));
    CHECK(empty.all_hits(ray).empty());
    CHECK(empty.intersect(raykit::RayBatch<T>{&ray, 1}).front() == std::nullopt);
    Scene<T> planes(kernel);
    planes.add(raykit::Plane<T>{{0, 0, 1}, 1});   // z = -1
    planes.add(raykit::Plane<T>{{0, 0, -2}, 2});  // z = 1
    planes.commit();
    const auto hit = planes.intersect(ray);
    REQUIRE(hit);
    CHECK(hit->t == 4);
    CHECK(hit->geometry == 1);
    CHECK(hit->kind == raykit::PrimitiveKind::plane);
    CHECK(planes.kind(0) == raykit::PrimitiveKind::plane);
    CHECK(planes.all_hits(ray).size() == 2);
    CHECK(planes.occluded(ray));
  }
}

TEMPLATE_TEST_CASE("scene: queries need a commit after every add", "[unit]", float, double) {
  using T = TestType;
  Scene<T> scene;
  CHECK(scene.kernel() == Kernel::exact);  // the default
  const Ray<T> ray{{0, 0, 5}, {0, 0, -1}};
  CHECK_THROWS_AS(scene.intersect(ray), std::logic_error);
  CHECK_THROWS_AS(scene.occluded(ray), std::logic_error);
  CHECK_THROWS_AS(scene.all_hits(ray), std::logic_error);
  CHECK_THROWS_AS(scene.intersect(raykit::RayBatch<T>{&ray, 1}), std::logic_error);
  scene.add(raykit::Sphere<T>{{0, 0, 0}, 1});
  scene.commit();
  REQUIRE(scene.intersect(ray));
  CHECK(scene.intersect(ray)->t == 4);
  scene.add(raykit::Sphere<T>{{0, 0, 2}, 1});
  CHECK_THROWS_WITH(scene.intersect(ray), Catch::Contains("commit"));
  CHECK_THROWS_AS(scene.occluded(raykit::RayBatch<T>{&ray, 1}), std::logic_error);
  scene.commit();
  CHECK(scene.intersect(ray)->t == 2);
  CHECK(scene.intersect(ray)->geometry == 1);
  // a moved-from scene refuses politely; the moved-to one works
  Scene<T> moved = std::move(scene);
  CHECK(moved.intersect(ray)->t == 2);
  CHECK_THROWS_AS(scene.intersect(ray), std::logic_error);  // NOLINT(bugprone-use-after-move): tested on purpose
  CHECK_THROWS_AS(scene.add(raykit::Sphere<T>{{0, 0, 0}, 1}), std::logic_error);
  CHECK_THROWS_AS(moved.kind(2), std::out_of_range);
}

TEMPLATE_TEST_CASE("scene: bad primitives are rejected by add", "[unit][special]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  Scene<T> scene;
  TriangleMesh<T> mesh = cube<T>({0, 0, 0}, 1);
  TriangleMesh<T> bad_index = mesh;
  bad_index.triangles[5][1] = 8;
  CHECK_THROWS_WITH(scene.add(bad_index), Catch::Contains("triangle 5 uses vertex 8") && Catch::Contains("8 positions"));
  CHECK_THROWS_AS(scene.add(bad_index), std::invalid_argument);
  TriangleMesh<T> bad_normals = mesh;
  bad_normals.normals.resize(7, Vec3<T>{0, 0, 1});
  CHECK_THROWS_WITH(scene.add(bad_normals), Catch::Contains("7 normals for 8 positions"));
  TriangleMesh<T> bad_uvs = mesh;
  bad_uvs.uvs.resize(9, {0, 0});
  CHECK_THROWS_WITH(scene.add(bad_uvs), Catch::Contains("9 uvs for 8 positions"));
  TriangleMesh<T> bad_position = mesh;
  bad_position.positions[3].y = nan;
  CHECK_THROWS_WITH(scene.add(bad_position), Catch::Contains("position 3"));
  TriangleMesh<T> bad_normal = mesh;
  bad_normal.normals.assign(8, Vec3<T>{0, 0, 1});
  bad_normal.normals[2].x = inf;
  CHECK_THROWS_WITH(scene.add(bad_normal), Catch::Contains("normal 2"));
  CHECK_THROWS_AS(scene.add(raykit::Sphere<T>{{0, 0, 0}, 0}), std::invalid_argument);
  CHECK_THROWS_AS(scene.add(raykit::Sphere<T>{{0, 0, 0}, -1}), std::invalid_argument);
  CHECK_THROWS_AS(scene.add(raykit::Sphere<T>{{0, nan, 0}, 1}), std::invalid_argument);
  CHECK_THROWS_AS(scene.add(raykit::Sphere<T>{{0, 0, 0}, inf}), std::invalid_argument);
  CHECK_THROWS_AS(scene.add(raykit::Plane<T>{{0, 0, 0}, 1}), std::invalid_argument);
  CHECK_THROWS_AS(scene.add(raykit::Plane<T>{{0, 0, 1}, nan}), std::invalid_argument);
  CHECK_THROWS_WITH(scene.add(std::vector<Vec3<T>>{{0, 0, 0}, {1, 0, 0}}), Catch::Contains("2 vertices"));
  CHECK_THROWS_AS(scene.add(std::vector<Vec3<T>>{{0, 0, 0}, {1, 0, 0}, {0, nan, 0}}), std::invalid_argument);
  // nothing was added: the first good add gets id 0
  CHECK(scene.add(mesh) == 0);
  // an empty mesh and a degenerate triangle are fine (they are never hit)
  CHECK(scene.add(TriangleMesh<T>{}) == 1);
  TriangleMesh<T> degenerate;
  degenerate.positions = {{0, 0, 3}, {1, 0, 3}, {2, 0, 3}};
  degenerate.triangles = {{0, 1, 2}};
  CHECK(scene.add(degenerate) == 2);
  scene.commit();
  CHECK(scene.all_hits(Ray<T>{{0.5, 0, 5}, {0, 0, -1}}).size() == 2);  // the cube's top and bottom
}

TEMPLATE_TEST_CASE("scene: hit normals and kinds", "[unit]", float, double) {
  using T = TestType;
  Scene<T> scene;
  TriangleMesh<T> triangle;
  triangle.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  triangle.triangles = {{0, 2, 1}};                          // clockwise seen from +z: normal -z
  triangle.normals = {{0, 0, 2}, {1, 0, 1}, {0, 1, 1}};      // not unit, interpolated then normalised
  const std::uint32_t mesh_id = scene.add(triangle);
  const std::uint32_t sphere_id = scene.add(raykit::Sphere<T>{{10, 0, 0}, 2});
  const std::uint32_t plane_id = scene.add(raykit::Plane<T>{{0, 0, 3}, 30});  // z = -10
  const std::uint32_t polygon_id = scene.add(std::vector<Vec3<T>>{{-10, -1, -1}, {-10, 1, -1}, {-10, 1, 1}, {-10, -1, 1}});
  scene.commit();
  const auto near = [](T x, T y) { return std::abs(x - y) <= 8 * std::numeric_limits<T>::epsilon(); };
  const auto unit = [&](const Vec3<T>& v) { return near(raykit::length(v), 1); };

  const auto on_triangle = scene.intersect(Ray<T>{{1, 1, 5}, {0, 0, -1}});
  REQUIRE(on_triangle);
  CHECK(on_triangle->geometry == mesh_id);
  CHECK(on_triangle->kind == raykit::PrimitiveKind::triangle);
  CHECK(on_triangle->geometric_normal == Vec3<T>{0, 0, -1});
  // barycentrics in the mesh's order (0, 2, 1): (1,1) = 0.5 a + 0.25 b + 0.25 c
  CHECK((on_triangle->b0 == T(0.5) && on_triangle->b1 == T(0.25) && on_triangle->b2 == T(0.25)));
  const Vec3<T> blend = raykit::normalize(Vec3<T>{0.25, 0.25, 1.5});  // 0.5 n0 + 0.25 n2 + 0.25 n1
  CHECK(unit(on_triangle->shading_normal));
  CHECK((near(on_triangle->shading_normal.x, blend.x) && near(on_triangle->shading_normal.y, blend.y) &&
         near(on_triangle->shading_normal.z, blend.z)));

  const auto on_sphere = scene.intersect(Ray<T>{{10, 0, 5}, {0, 0, -1}});
  REQUIRE(on_sphere);
  CHECK(on_sphere->geometry == sphere_id);
  CHECK(on_sphere->kind == raykit::PrimitiveKind::sphere);
  CHECK(on_sphere->geometric_normal == Vec3<T>{0, 0, 1});
  CHECK(on_sphere->shading_normal == on_sphere->geometric_normal);
  CHECK((on_sphere->b0 == 1 && on_sphere->b1 == 0 && on_sphere->b2 == 0 && on_sphere->primitive == 0));
  const auto inside = scene.intersect(Ray<T>{{10, 0, 0}, {0, 3, 0}});  // from the centre: exit, outward
  REQUIRE(inside);
  CHECK(near(inside->t, T(2) / 3));
  CHECK((near(inside->geometric_normal.y, 1) && unit(inside->geometric_normal)));

  const auto on_plane = scene.intersect(Ray<T>{{20, 20, 0}, {0, 0, -2}});
  REQUIRE(on_plane);
  CHECK(on_plane->geometry == plane_id);
  CHECK(on_plane->t == 5);
  CHECK(on_plane->geometric_normal == Vec3<T>{0, 0, 1});

  const auto on_polygon = scene.intersect(Ray<T>{{-5, 0, 0}, {-1, 0, 0}});
  REQUIRE(on_polygon);
  CHECK(on_polygon->geometry == polygon_id);
  CHECK(on_polygon->kind == raykit::PrimitiveKind::polygon);
  CHECK(on_polygon->geometric_normal == Vec3<T>{1, 0, 0});  // Newell: counter-clockwise in (y, z), about +x

  // all_hits: a sphere crossed twice gives both roots, entering first
  const auto through = scene.all_hits(Ray<T>{{10, 0, 5}, {0, 0, -1}});
  REQUIRE(through.size() == 3);
  CHECK((through[0].t == 3 && through[1].t == 7 && through[2].t == 15));
  CHECK(through[1].geometric_normal == Vec3<T>{0, 0, -1});
  CHECK(through[2].geometry == plane_id);
  CHECK(scene.kind(sphere_id) == raykit::PrimitiveKind::sphere);
}

// exact_half_open owns every surface point once: along any ray, a closed mesh is crossed an odd
// number of times from inside and an even number from outside, through vertices and edges too.
TEMPLATE_TEST_CASE("scene: exact_half_open all_hits has the right parity on closed meshes", "[watertight]", float, double) {
  using T = TestType;
  raykit_test::SourceMesh box{"cube", {}, {}};
  const TriangleMesh<double> cube_mesh = cube<double>({0, 0, 0}, 1);
  box.vertices = cube_mesh.positions;
  box.triangles = cube_mesh.triangles;
  for (const raykit_test::SourceMesh& source : {box, raykit_test::icosphere(2), raykit_test::perturbed_uv_sphere(8, 12, 7)}) {
    INFO(source.name);
    REQUIRE(raykit_test::closedness_problem(source.triangles).empty());
    const raykit_test::TestMesh<T> snapped = raykit_test::snapped<T>(source);
    TriangleMesh<T> mesh;
    mesh.positions = snapped.vertices;
    mesh.triangles = snapped.triangles;
    Scene<T> scene(Kernel::exact_half_open);
    scene.add(raykit::Sphere<T>{{0, 0, 0}, T(0.05)});  // another geometry, ignored by the count
    const std::uint32_t id = scene.add(mesh);
    scene.commit();
    std::size_t wrong = 0, inside_rays = 0, special = 0;
    std::vector<std::string> examples;
    const std::uint64_t stream = raykit_test::family_id("scene/parity/" + source.name + "/" + raykit_test::precision_name<T>());
    for (std::size_t index = 0; index < 2 * rays_per_family(); ++index) {
      Random random(raykit_test::oracle_seed(), stream, index);
      // star-shaped about 0 with radii in [0.7, 1] (cube: [1, 1.73]): inside within 0.5 of the
      // centre, outside beyond 1.8
      const bool inside = random.chance(0.5);
      const double radius = inside ? random.uniform(0.1, 0.5) : random.uniform(1.8, 3);
      const Vec3<double> direction = raykit::normalize(random_point<T>(random, 1) + Vec3<double>{1e-3, 0, 0});
      const Vec3<T> origin = raykit_test::grid_point(snapped, radius * direction);
      const raykit_test::SurfaceTarget<T> target = raykit_test::aim_at_surface(snapped, random);
      special += target.kind != raykit_test::TargetKind::interior;
      const Ray<T> ray{origin, target.point - origin};
      inside_rays += inside;
      std::size_t crossings = 0;
      for (const SceneHit<T>& hit : scene.all_hits(ray)) crossings += hit.geometry == id;
      if (crossings % 2 != (inside ? 1u : 0u)) {
        ++wrong;
        if (examples.size() < 8) examples.push_back(hex(ray) + (inside ? " from inside: " : " from outside: ") + std::to_string(crossings) + " crossings");
      }
    }
    for (const std::string& example : examples) UNSCOPED_INFO(example);
    CHECK(wrong == 0);
    CHECK(inside_rays > 0);
    CHECK(special > rays_per_family());
  }
}

// Embree's errors (the per-thread code and the callback's message) become std::runtime_error.
TEST_CASE("scene: Embree errors become std::runtime_error with Embree's message", "[unit]") {
  using raykit::scene_detail::EmbreeDevice;
  CHECK_THROWS_WITH(EmbreeDevice("threads=not-a-number"), Catch::Contains("rtcNewDevice") && Catch::Contains("RTC_ERROR"));
  const EmbreeDevice device;
  CHECK_NOTHROW(device.check("nothing"));
  raykit::scene_detail::EmbreeScene scene(rtcNewScene(device.get()));
  const raykit::scene_detail::EmbreeGeometry geometry(rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE));
  rtcAttachGeometryByID(scene.get(), geometry.get(), 0);
  CHECK_NOTHROW(device.check("rtcAttachGeometryByID"));
  rtcAttachGeometryByID(scene.get(), geometry.get(), 0);  // the id is taken: an Embree error
  CHECK_THROWS_WITH(device.check("rtcAttachGeometryByID"),
                    Catch::Contains("Embree error in rtcAttachGeometryByID") &&
                        Catch::Contains("RTC_ERROR_INVALID_OPERATION") && Catch::Contains("geometry ID"));
  CHECK_NOTHROW(device.check("after the error was reported"));  // reading the code clears it
}

// Embree running out of memory is a std::bad_alloc (raykit-cast's exit status 3, Python's
// MemoryError) with Embree's message: a memory monitor that refuses every allocation makes
// Embree fail the commit with RTC_ERROR_OUT_OF_MEMORY.
TEST_CASE("scene: Embree running out of memory becomes std::bad_alloc with Embree's message", "[unit]") {
  using raykit::scene_detail::EmbreeDevice;
  const EmbreeDevice device;
  rtcSetDeviceMemoryMonitorFunction(device.get(), [](void*, ssize_t bytes, bool) { return bytes <= 0; }, nullptr);
  raykit::scene_detail::EmbreeScene scene(rtcNewScene(device.get()));
  const raykit::scene_detail::EmbreeGeometry geometry(rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE));
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1));
  bool refused = vertices == nullptr || indices == nullptr;  // the buffers may be refused already
  if (!refused) {
    const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::copy(corners, corners + 9, vertices);
    indices[0] = 0;
    indices[1] = 1;
    indices[2] = 2;
    rtcCommitGeometry(geometry.get());
    rtcAttachGeometry(scene.get(), geometry.get());
    rtcCommitScene(scene.get());
  }
  try {
    device.check("rtcCommitScene");
    FAIL("no error although Embree could allocate nothing");
  } catch (const std::bad_alloc& error) {
    CHECK_THAT(error.what(), Catch::Contains("RTC_ERROR_OUT_OF_MEMORY"));
  }
}

// Coordinates near double's range: the float ray cannot be built (b - o overflows), so the scene
// tests every primitive; its answers are still the brute force's.
TEST_CASE("scene: coordinates near double's range agree with brute force", "[unit][special]") {
  using T = double;
  const double big = 1e308;
  TriangleMesh<T> triangle;
  triangle.positions = {{-big, -big, 0}, {big, -big, 0}, {0, big, 0}};
  triangle.triangles = {{0, 1, 2}};
  for (const Kernel kernel : decided_kernels) {
    INFO("kernel " << kernel_name(kernel));
    Scene<T> scene(kernel);
    raykit_test::ReferenceScene<T> reference(kernel);
    REQUIRE(scene.add(triangle) == reference.add(triangle));
    const raykit::Sphere<T> sphere{{-big, 0, big}, 1e307};
    REQUIRE(scene.add(sphere) == reference.add(sphere));
    scene.commit();
    const Ray<T> rays[] = {{{1.7e308, 0, 1e308}, {-1.7e308, 0, -1e308}},     // x: -1e308 - 1.7e308 overflows
                           {{1.7e308, 1, 1e308}, {-1.3e308, 0, 0}},
                           {{1.7e308, 0, 1e308}, {-1e308, 0, 0}, 0, 2},
                           {{0.5, 0.25, 3}, {0, 0, -1}}};
    for (const Ray<T>& ray : rays) {
      INFO(hex(ray));
      const auto expected = reference.closest(ray);
      const auto hit = scene.intersect(ray);
      CHECK(hit.has_value() == expected.has_value());
      if (hit && expected) CHECK(same(*hit, *expected));
      CHECK(scene.occluded(ray) == expected.has_value());
      const auto all = scene.all_hits(ray);
      const auto expected_all = reference.hits(ray);
      REQUIRE(all.size() == expected_all.size());
      for (std::size_t i = 0; i < all.size(); ++i) CHECK(same(all[i], expected_all[i]));
    }
    // the first ray ends exactly at (0, 0, 0), inside the triangle: the exact kernels hit it
    if (kernel == Kernel::exact || kernel == Kernel::exact_half_open) {
      REQUIRE(scene.intersect(rays[0]));
      CHECK((scene.intersect(rays[0])->t == 1 && scene.intersect(rays[0])->geometry == 0));
    }
  }
}

// ---- closest_point -----------------------------------------------------------------------------

namespace {

// The query points of the closest_point tests, `count` per family: on and near random triangles
// (offsets from 2^-40 to 1 of the scene's size, along and across the surface), exactly at
// vertices, anywhere in the scene's box, and far away (10^3 to 10^30 scene sizes, and beyond
// 2^100, where the scene tests every primitive).
template <class T>
std::vector<Vec3<T>> query_points(const std::vector<raykit::Triangle<T>>& triangles, const std::vector<Vec3<T>>& vertices,
                                  std::size_t count) {
  std::vector<Vec3<T>> points;
  for (std::size_t index = 0; index < count; ++index) {
    Random random(raykit_test::oracle_seed(), raykit_test::family_id("scene/closest_point"), index);
    const Vec3<double> on = point_in(random, pick(random, triangles));
    const double offset = std::ldexp(1.0, -static_cast<int>(random.integer(0, 40)));
    points.push_back(raykit::convert<T>(on));
    points.push_back(raykit::convert<T>(on + offset * random_point<T>(random, 1)));
    points.push_back(pick(random, vertices));
    points.push_back(raykit::convert<T>(random_point<T>(random, 6)));
    const double far = std::pow(10.0, random.uniform(3, 30));
    points.push_back(raykit::convert<T>(far * random_point<T>(random, 1)));
  }
  points.push_back(raykit::convert<T>(Vec3<double>{1e35, -2e35, 3e34}));  // beyond 2^100 scene sizes
  if constexpr (std::is_same_v<T, double>) points.push_back({1e300, 1e300, -1e300});
  return points;
}

template <class T>
std::string describe(const std::optional<raykit::ClosestPoint<T>>& c) {
  if (!c) return "none";
  return "distance " + hex(c->distance) + " geometry " + std::to_string(c->geometry) + " primitive " +
         std::to_string(c->primitive) + " b " + hex(c->b0) + " " + hex(c->b1) + " " + hex(c->b2);
}

// The meshes of a layout (its other shapes left out), with ids 0, 1, ... in add order.
template <class T>
std::vector<TriangleMesh<T>> layout_meshes(Layout layout) {
  std::vector<TriangleMesh<T>> meshes;
  add_shapes<T>(layout, [&meshes](const auto& shape) {
    if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, TriangleMesh<T>>) meshes.push_back(shape);
  });
  return meshes;
}

// A loop over every triangle of every mesh with raykit::closest_point, the smallest by
// (distance, geometry, triangle): what Scene::closest_point promises.
template <class T>
std::optional<raykit::ClosestPoint<T>> brute_force_closest(const std::vector<TriangleMesh<T>>& meshes, const Vec3<T>& p) {
  std::optional<raykit::ClosestPoint<T>> best;
  for (std::uint32_t geometry = 0; geometry < meshes.size(); ++geometry) {
    const TriangleMesh<T>& mesh = meshes[geometry];
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      const auto c = raykit::closest_point(p, raykit::Triangle<T>{mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]});
      if (!c) continue;
      if (best && !(std::tie(c->distance, geometry, i) < std::tie(best->distance, best->geometry, best->primitive))) continue;
      best = raykit::ClosestPoint<T>{c->point, c->distance, geometry, i, c->b0, c->b1, c->b2};
    }
  }
  return best;
}

}  // namespace

// Meshes only: the scene's answer is the brute-force loop's, bit for bit, for the Embree user
// geometry (exact) and Embree's own triangles (embree_native), single points and batches.
TEMPLATE_TEST_CASE("scene: closest_point equals a loop over every triangle", "[unit]", float, double) {
  using T = TestType;
  for (const Layout layout : {Layout::compact, Layout::spread, Layout::sparse}) {
    const std::vector<TriangleMesh<T>> meshes = layout_meshes<T>(layout);
    std::vector<raykit::Triangle<T>> triangles;
    std::vector<Vec3<T>> vertices;
    for (const TriangleMesh<T>& mesh : meshes) {
      for (const auto& t : mesh.triangles) triangles.push_back({mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]});
      vertices.insert(vertices.end(), mesh.positions.begin(), mesh.positions.end());
    }
    const std::vector<Vec3<T>> points = query_points(triangles, vertices, 300);
    std::vector<std::optional<raykit::ClosestPoint<T>>> expected;
    for (const Vec3<T>& p : points) expected.push_back(brute_force_closest(meshes, p));
    for (const Kernel kernel : {Kernel::exact, Kernel::embree_native}) {
      INFO(layout_name(layout) << ", kernel " << kernel_name(kernel));
      Scene<T> scene(kernel);
      for (const TriangleMesh<T>& mesh : meshes) scene.add(mesh);
      scene.commit();
      std::size_t differing = 0, on_surface = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const auto answer = scene.closest_point(points[i]);
        REQUIRE(expected[i].has_value());
        on_surface += expected[i]->distance == 0;
        if (!same_point(answer, expected[i])) {
          if (differing++ < 8) UNSCOPED_INFO(hex(points[i]) << ": scene " << describe(answer) << ", loop " << describe(expected[i]));
        }
      }
      CHECK(differing == 0);
      CHECK(on_surface * 10 > points.size());  // the family of vertices and points on triangles reaches distance 0
      const auto batch = scene.closest_point(raykit::PointBatch<T>{points.data(), points.size()});
      REQUIRE(batch.size() == points.size());
      std::size_t batch_differing = 0;
      for (std::size_t i = 0; i < points.size(); ++i) batch_differing += !same_point(batch[i], expected[i]);
      CHECK(batch_differing == 0);
    }
  }
}

// Every kind: the answer is at most every primitive's distance computed here independently
// (triangles by raykit::closest_point, spheres | |p - c| - r |, planes |n.p + d| / |n|, polygons
// at least their plane's distance), its point lies on the primitive it names and at the distance
// it gives from p.
TEMPLATE_TEST_CASE("scene: closest_point over spheres, planes and polygons", "[unit]", float, double) {
  using T = TestType;
  using Wide = long double;
  const Wide tolerance = std::is_same_v<T, float> ? 1e-5L : 1e-13L;
  const TestScene<T> test(Kernel::exact, Layout::compact);
  std::vector<std::pair<std::uint32_t, raykit::Plane<T>>> planes;  // with their ids (add order)
  std::uint32_t next_id = 0;
  add_shapes<T>(Layout::compact, [&](const auto& shape) {
    if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, raykit::Plane<T>>) planes.push_back({next_id, shape});
    ++next_id;
  });
  const auto near = [&](Wide a, Wide b) { return std::abs(a - b) <= tolerance * std::max<Wide>(1, std::abs(b)); };
  std::size_t checked = 0, on_named_sphere = 0, kinds_seen[4] = {0, 0, 0, 0};
  for (const Vec3<T>& p : query_points(test.triangles, test.vertices, 200)) {
    const auto answer = test.scene.closest_point(p);
    REQUIRE(answer.has_value());
    const Vec3<Wide> wp = raykit::convert<Wide>(p);
    const Wide distance = answer->distance;
    // the point is at that distance from p
    const Vec3<Wide> gap = raykit::convert<Wide>(answer->point) - wp;
    // (within T's rounding of the point: a foot far from the origin rounds by ulp(|p|))
    const Wide magnitude = std::max<Wide>({distance, std::abs(wp.x), std::abs(wp.y), std::abs(wp.z)});
    INFO("p " << hex(p) << ": " << describe(answer));
    CHECK(std::abs(std::sqrt(raykit::dot(gap, gap)) - distance) <= tolerance * std::max<Wide>(1, magnitude));
    // no primitive is nearer
    for (const raykit::Triangle<T>& tri : test.triangles) CHECK(raykit::closest_point(p, tri)->distance >= answer->distance);
    for (const raykit::Sphere<T>& sphere : test.spheres) {
      const Vec3<Wide> offset = wp - raykit::convert<Wide>(sphere.center);
      CHECK(distance <= std::abs(std::sqrt(raykit::dot(offset, offset)) - sphere.radius) * (1 + tolerance));
    }
    for (const auto& [id, plane] : planes) {
      const Vec3<Wide> n = raykit::convert<Wide>(plane.normal);
      CHECK(distance <= std::abs(raykit::dot(n, wp) + plane.d) / std::sqrt(raykit::dot(n, n)) * (1 + tolerance) + tolerance);
    }
    // the point lies on the kind it names
    const raykit::PrimitiveKind kind = test.scene.kind(answer->geometry);
    ++kinds_seen[static_cast<int>(kind)];
    ++checked;
    for (const auto& [id, plane] : planes) {
      if (id != answer->geometry) continue;
      const Vec3<Wide> n = raykit::convert<Wide>(plane.normal);
      const Wide scale = std::max<Wide>({1, std::abs(plane.d), std::abs(wp.x), std::abs(wp.y), std::abs(wp.z)});
      CHECK(std::abs(raykit::dot(n, raykit::convert<Wide>(answer->point)) + plane.d) <= tolerance * scale * 16);
    }
    if (kind == raykit::PrimitiveKind::sphere) {
      for (const raykit::Sphere<T>& sphere : test.spheres) {
        const Vec3<Wide> offset = raykit::convert<Wide>(answer->point) - raykit::convert<Wide>(sphere.center);
        if (near(std::sqrt(raykit::dot(offset, offset)), sphere.radius)) ++on_named_sphere;
      }
    }
  }
  INFO(checked << " points; triangle, sphere, plane, polygon answers " << kinds_seen[0] << " " << kinds_seen[1] << " "
               << kinds_seen[2] << " " << kinds_seen[3]);
  for (const std::size_t seen : kinds_seen) CHECK(seen > 0);  // every kind is the answer somewhere
  CHECK(on_named_sphere >= kinds_seen[1]);                  // a sphere answer's point is on a sphere
}

// Worked examples: a polygon's inside and outside (the L's concave corner), a sphere from its
// inside and its centre, a plane; invalid points; an empty scene; a query before commit.
TEMPLATE_TEST_CASE("scene: closest_point worked examples and bad input", "[unit][special]", float, double) {
  using T = TestType;
  Scene<T> scene(Kernel::exact);
  CHECK_THROWS_AS(scene.closest_point(Vec3<T>{0, 0, 0}), std::logic_error);
  scene.commit();
  CHECK_FALSE(scene.closest_point(Vec3<T>{0, 0, 0}).has_value());  // nothing to be near
  // the L in z = 0: (0,0)-(3,0)-(3,1)-(1,1)-(1,3)-(0,3)
  const std::uint32_t l = scene.add(std::vector<Vec3<T>>{{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}});
  const std::uint32_t ball = scene.add(raykit::Sphere<T>{{10, 0, 0}, 2});
  const std::uint32_t floor = scene.add(raykit::Plane<T>{{0, 0, 2}, 40});  // z = -20
  scene.commit();
  const auto above_inside = scene.closest_point(Vec3<T>{0.5, 2, 3});
  REQUIRE(above_inside.has_value());
  CHECK(above_inside->geometry == l);
  CHECK(above_inside->point == Vec3<T>{0.5, 2, 0});
  CHECK(above_inside->distance == 3);
  // above the notch at (2, 1.5): outside the L, nearest to the edge (3, 1)-(1, 1) at (2, 1)
  const auto above_notch = scene.closest_point(Vec3<T>{2, T(1.5), 1});
  REQUIRE(above_notch.has_value());
  CHECK(above_notch->geometry == l);
  CHECK(above_notch->point.x == Approx(2));
  CHECK(above_notch->point.y == Approx(1));
  CHECK(above_notch->point.z == Approx(0).margin(1e-6));
  CHECK(above_notch->distance == Approx(std::sqrt(1.25)));
  // inside the ball: its surface, 0.5 away
  const auto in_ball = scene.closest_point(Vec3<T>{11.5, 0, 0});
  REQUIRE(in_ball.has_value());
  CHECK(in_ball->geometry == ball);
  CHECK(in_ball->point == Vec3<T>{12, 0, 0});
  CHECK(in_ball->distance == T(0.5));
  const auto at_centre = scene.closest_point(Vec3<T>{10, 0, 0});
  REQUIRE(at_centre.has_value());
  CHECK(at_centre->geometry == ball);
  CHECK(at_centre->distance == 2);
  // below everything: the floor
  const auto low = scene.closest_point(Vec3<T>{1, 2, -15});
  REQUIRE(low.has_value());
  CHECK(low->geometry == floor);
  CHECK(low->point == Vec3<T>{1, 2, -20});
  CHECK(low->distance == 5);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK_FALSE(scene.closest_point(Vec3<T>{nan, 0, 0}).has_value());
  CHECK_FALSE(scene.closest_point(Vec3<T>{0, inf, 0}).has_value());
  const std::vector<Vec3<T>> bad{{nan, 0, 0}, {0.5, 2, 3}};
  const auto batch = scene.closest_point(raykit::PointBatch<T>{bad.data(), bad.size()});
  REQUIRE(batch.size() == 2);
  CHECK_FALSE(batch[0].has_value());
  CHECK(batch[1].has_value());
  CHECK_THROWS_AS(scene.closest_point(raykit::PointBatch<T>{nullptr, 1}), std::invalid_argument);
}

// ---- winding numbers, contains, signed_distance (DESIGN.md section 8) ---------------------

namespace {

template <class T>
TriangleMesh<T> reversed(TriangleMesh<T> mesh) {
  for (auto& corners : mesh.triangles) std::swap(corners[1], corners[2]);
  return mesh;
}

// Points of a 9 x 9 x 9 grid over [-1.3, 1.3]^3 plus a small shift (so that few lie on a plane
// of the mesh), and points just inside and outside each of the first vertices.
template <class T>
std::vector<Vec3<T>> containment_points(const TriangleMesh<T>& mesh) {
  std::vector<Vec3<T>> points;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) {
      for (int k = 0; k < 9; ++k) {
        points.push_back(raykit::convert<T>(Vec3<double>{-1.3 + 0.325 * i + 0.0123, -1.3 + 0.325 * j + 0.0071,
                                                         -1.3 + 0.325 * k + 0.0037}));
      }
    }
  }
  for (std::size_t v = 0; v < std::min<std::size_t>(mesh.positions.size(), 60); ++v) {
    const Vec3<double> vertex = raykit::convert<double>(mesh.positions[v]);
    points.push_back(raykit::convert<T>(vertex * 0.999));
    points.push_back(raykit::convert<T>(vertex * 1.001));
  }
  return points;
}

}  // namespace

// A closed icosphere: winding agrees with parity at every point off the surface, w is 1 inside
// and 0 outside within its bound (-1 for the mesh wound inward, which winding still counts as
// inside); an open one makes parity an error that names winding.
TEMPLATE_TEST_CASE("scene: winding numbers of closed, inward and open meshes", "[unit]", float, double) {
  using T = TestType;
  const TriangleMesh<T> ball = ball_mesh<T>({0, 0, 0}, 1, 3);
  const std::vector<Vec3<T>> points = containment_points(ball);
  for (const bool inward : {false, true}) {
    INFO((inward ? "inward" : "outward"));
    Scene<T> scene(Kernel::exact);
    scene.add(inward ? reversed(ball) : ball);
    scene.commit();
    CHECK(scene.odd_edge_count() == 0);
    std::size_t inside = 0, off_surface = 0;
    for (const Vec3<T>& p : points) {
      INFO("p " << hex(p.x) << " " << hex(p.y) << " " << hex(p.z));
      const bool parity = scene.contains(p, raykit::Containment::parity);
      CHECK(scene.contains(p, raykit::Containment::winding) == parity);
      if (scene.on_surface(p)) continue;
      ++off_surface;
      inside += parity;
      const T expected = parity ? (inward ? -1 : 1) : 0;
      const raykit::BoundedWindingNumber<T> exact = scene.bounded_winding_number(p, 0);
      CHECK(std::abs(exact.value - expected) <= exact.error_bound);
      CHECK(exact.error_bound < 1e-6);
      const raykit::BoundedWindingNumber<T> fast = scene.bounded_winding_number(p, 0.05);
      CHECK(std::abs(fast.value - expected) <= fast.error_bound);
      CHECK(fast.error_bound <= 0.05 + 1e-6);
      CHECK(std::abs(scene.winding_number(p) - expected) <= 1e-6 + exact.error_bound + 1e-6);
    }
    CHECK(off_surface * 10 > points.size() * 9);
    CHECK(inside * 5 > off_surface);  // both answers are well represented
    CHECK((off_surface - inside) * 5 > off_surface);
  }
  TriangleMesh<T> open = ball;
  open.triangles.erase(open.triangles.begin() + 5);
  Scene<T> scene(Kernel::exact);
  scene.add(open);
  scene.commit();
  CHECK(scene.odd_edge_count() == 3);
  CHECK_THROWS_WITH(scene.contains(Vec3<T>{0, 0, 0}, raykit::Containment::parity),
                    Catch::Contains("3 edges") && Catch::Contains("Containment::winding"));
  CHECK_THROWS_AS(scene.signed_distance(Vec3<T>{0, 0, 0}), std::invalid_argument);
  const std::vector<Vec3<T>> some{{0, 0, 0}};
  CHECK_THROWS_AS(scene.contains(raykit::PointBatch<T>{some.data(), some.size()}), std::invalid_argument);
  CHECK(scene.contains(Vec3<T>{0, 0, 0}, raykit::Containment::winding));
  CHECK_FALSE(scene.contains(Vec3<T>{2, 0, 0}, raykit::Containment::winding));
  // Open meshes with few holes are answered through their boundary fill (the closed whole's
  // signed crossings minus the fill's solid angle), with many through the tree: both against
  // the direct sum of every triangle's solid_angle.
  for (const std::size_t every : {std::size_t{97}, std::size_t{2}}) {
    TriangleMesh<T> holed = ball;
    for (std::size_t i = 0; i < holed.triangles.size(); i += every - 1) holed.triangles.erase(holed.triangles.begin() + static_cast<std::ptrdiff_t>(i));
    Scene<T> holed_scene(Kernel::exact);
    holed_scene.add(holed);
    holed_scene.commit();
    INFO("every " << every << "th triangle removed");
    for (const Vec3<T>& p : points) {
      if (holed_scene.on_surface(p)) continue;
      long double direct = 0, direct_bound = 0;
      for (const auto& corners : holed.triangles) {
        const auto angle = raykit::solid_angle(p, raykit::Triangle<T>{holed.positions[corners[0]], holed.positions[corners[1]],
                                                                      holed.positions[corners[2]]});
        REQUIRE(angle.has_value());
        direct += angle->value;
        direct_bound += angle->error_bound + 1e-16 * std::abs(angle->value);
      }
      constexpr long double four_pi = 4 * 3.141592653589793238462643383279502884L;
      const raykit::BoundedWindingNumber<T> w = holed_scene.bounded_winding_number(p, 0);
      INFO("p " << hex(p.x) << " " << hex(p.y) << " " << hex(p.z) << ": " << w.value << " +- " << w.error_bound
                << ", direct " << static_cast<double>(direct / four_pi));
      CHECK(std::abs(static_cast<long double>(w.value) - direct / four_pi) <= w.error_bound + direct_bound / four_pi + 1e-15L);
    }
  }
  CHECK(scene.winding_number(Vec3<T>{0, 0, 0}) < T(0.9995));  // the hole shows: about 1 / 1280
  CHECK(scene.winding_number(Vec3<T>{0, 0, 0}) > T(0.998));
}

// Spheres and planes are exact solids, polygons open surfaces; parity refuses planes and
// polygons by name.
TEMPLATE_TEST_CASE("scene: winding over spheres, planes and polygons", "[unit]", float, double) {
  using T = TestType;
  constexpr double pi = 3.141592653589793238462643383279502884;
  Scene<T> scene(Kernel::exact);
  scene.add(raykit::Sphere<T>{{10, 0, 0}, 2});
  scene.add(cube<T>({0, 0, 0}, 1));
  scene.commit();
  CHECK(scene.winding_number(Vec3<T>{10, 1, 0}) == Approx(1).margin(1e-12));
  CHECK(scene.winding_number(Vec3<T>{10, 2, 0}) == Approx(0.5).margin(1e-12));  // on the sphere
  CHECK(scene.contains(Vec3<T>{10, 2, 0}, raykit::Containment::parity));
  CHECK(scene.contains(Vec3<T>{11, 1, 1}, raykit::Containment::parity));
  CHECK(scene.contains(Vec3<T>{T(0.5), T(0.25), 0}, raykit::Containment::parity));
  CHECK_FALSE(scene.contains(Vec3<T>{7, 0, 0}, raykit::Containment::parity));
  CHECK_FALSE(scene.contains(Vec3<T>{10, 0, T(2.5)}, raykit::Containment::parity));
  // Below the ball, the parity ray (3, 5, 7) from here passes through it: counted by the exact
  // inside test, not by its two crossings.
  CHECK_FALSE(scene.contains(Vec3<T>{9, -3, -2}, raykit::Containment::parity));
  CHECK(scene.contains(Vec3<T>{9, -1, -1}, raykit::Containment::parity));
  // A square of side 2 at height h above its centre: 4 asin(1 / (1 + h^2)) steradians.
  Scene<T> square(Kernel::exact);
  square.add(std::vector<Vec3<T>>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  square.commit();
  for (const double h : {0.5, 1.0, 3.0}) {
    const double omega = 4 * std::asin(1 / (1 + h * h));
    CHECK(square.winding_number(Vec3<T>{0, 0, static_cast<T>(-h)}) == Approx(omega / (4 * pi)).epsilon(1e-6));
    CHECK(square.winding_number(Vec3<T>{0, 0, static_cast<T>(h)}) == Approx(-omega / (4 * pi)).epsilon(1e-6));
  }
  CHECK(square.contains(Vec3<T>{0, 0, 0}, raykit::Containment::winding));  // on it
  CHECK_FALSE(square.contains(Vec3<T>{0, 0, T(0.1)}, raykit::Containment::winding));
  CHECK_THROWS_WITH(square.contains(Vec3<T>{0, 0, 1}), Catch::Contains("polygon"));
  Scene<T> ground(Kernel::exact);
  ground.add(raykit::Plane<T>{{0, 0, 1}, 0});
  ground.commit();
  CHECK(ground.winding_number(Vec3<T>{0, 0, -1}) == 1);
  CHECK(ground.winding_number(Vec3<T>{0, 0, 1}) == 0);
  CHECK(ground.contains(Vec3<T>{5, 5, -1}, raykit::Containment::winding));
  CHECK_THROWS_WITH(ground.contains(Vec3<T>{0, 0, 1}), Catch::Contains("plane"));
}

// signed_distance: closest_point's distance, negative inside, +0 on the surface; the special
// values; bad tolerances; queries before commit; every kernel gives the same answers (an
// embree_native scene's exact ray queries test every primitive).
TEMPLATE_TEST_CASE("scene: signed_distance and the point queries' special cases", "[unit][special]", float, double) {
  using T = TestType;
  const TriangleMesh<T> box = cube<T>({0, 0, 0}, 1);
  Scene<T> unready(Kernel::exact);
  CHECK_THROWS_AS(unready.winding_number(Vec3<T>{0, 0, 0}), std::logic_error);
  CHECK_THROWS_AS(unready.contains(Vec3<T>{0, 0, 0}), std::logic_error);
  unready.commit();
  CHECK(unready.signed_distance(Vec3<T>{0, 0, 0}) == std::numeric_limits<T>::infinity());
  CHECK(unready.winding_number(Vec3<T>{0, 0, 0}) == 0);
  CHECK_FALSE(unready.contains(Vec3<T>{0, 0, 0}));
  const std::vector<Vec3<T>> points = containment_points(box);
  std::vector<std::uint8_t> reference;
  std::vector<T> reference_distance;
  for (const Kernel kernel : all_kernels) {
    INFO("kernel " << kernel_name(kernel));
    Scene<T> scene(kernel);
    scene.add(box);
    scene.commit();
    CHECK(scene.signed_distance(Vec3<T>{T(0.5), 0, 0}) == T(-0.5));
    CHECK(scene.signed_distance(Vec3<T>{3, 0, 0}) == 2);
    CHECK(scene.signed_distance(Vec3<T>{1, T(0.5), T(0.25)}) == 0);
    CHECK_FALSE(std::signbit(scene.signed_distance(Vec3<T>{1, 1, 1})));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(std::isnan(scene.signed_distance(Vec3<T>{nan, 0, 0})));
    CHECK(std::isnan(scene.winding_number(Vec3<T>{0, nan, 0})));
    CHECK(scene.bounded_winding_number(Vec3<T>{0, nan, 0}, 0).error_bound == std::numeric_limits<T>::infinity());
    CHECK_FALSE(scene.contains(Vec3<T>{0, 0, nan}));
    CHECK_FALSE(scene.on_surface(Vec3<T>{0, 0, nan}));
    CHECK_THROWS_AS(scene.bounded_winding_number(Vec3<T>{0, 0, 0}, -1), std::invalid_argument);
    CHECK_THROWS_AS(scene.bounded_winding_number(Vec3<T>{0, 0, 0}, nan), std::invalid_argument);
    CHECK_THROWS_AS(scene.contains(raykit::PointBatch<T>{nullptr, 2}), std::invalid_argument);
    const raykit::PointBatch<T> batch{points.data(), points.size()};
    const std::vector<std::uint8_t> inside = scene.contains(batch);
    const std::vector<T> distance = scene.signed_distance(batch);
    CHECK(scene.contains(batch, raykit::Containment::winding) == inside);
    CHECK(scene.signed_distance(batch, raykit::Containment::winding) == distance);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto closest = scene.closest_point(points[i]);
      REQUIRE(closest.has_value());
      CHECK(std::abs(distance[i]) == closest->distance);
      CHECK((distance[i] < 0) == (inside[i] == 1 && closest->distance > 0));
    }
    if (reference.empty()) {
      reference = inside;
      reference_distance = distance;
    }
    CHECK(inside == reference);
    CHECK(distance == reference_distance);
  }
}
