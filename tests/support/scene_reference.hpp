// Test support: a brute-force reference for raykit::Scene (lib/scene). Every primitive is
// tested with the raykit routine a Kernel names — the table of raykit/scene.hpp, restated here
// from the header's words rather than taken from lib/scene — and the answers are ordered as the
// header says: by t, then (geometry, primitive).
//
// ReferenceScene<T> mirrors the adds of a Scene<T> (same ids in the same order) and answers
//   closest(ray)  the smallest first hit over every primitive         (Scene::intersect)
//   hits(ray)     every crossing, sorted, repeats removed              (Scene::all_hits)
// for any kernel but embree_native, which only Embree can evaluate, and how far a hit's point
// lies from its primitive's bounding box (the fast methods' rounding can put it far off).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/raykit.hpp"
#include "raykit/scene.hpp"

namespace raykit_test {

inline const char* kernel_name(raykit::Kernel kernel) {
  switch (kernel) {
    case raykit::Kernel::moller_trumbore: return "moller_trumbore";
    case raykit::Kernel::watertight: return "watertight";
    case raykit::Kernel::exact: return "exact";
    case raykit::Kernel::exact_half_open: return "exact_half_open";
    case raykit::Kernel::embree_native: return "embree_native";
  }
  return "?";
}

template <class T>
struct ReferenceHit {
  T t;
  std::uint32_t geometry, primitive;
  T b0, b1, b2;
  const raykit::Triangle<T>* triangle = nullptr;  // a mesh hit's triangle
};

template <class T>
bool reference_order(const ReferenceHit<T>& a, const ReferenceHit<T>& b) {
  return std::tie(a.t, a.geometry, a.primitive) < std::tie(b.t, b.geometry, b.primitive);
}

template <class T>
class ReferenceScene {
 public:
  explicit ReferenceScene(raykit::Kernel kernel) : kernel_(kernel) {
    if (kernel == raykit::Kernel::embree_native) {
      throw std::invalid_argument("ReferenceScene: embree_native has no brute-force reference");
    }
  }

  std::uint32_t add(const raykit::TriangleMesh<T>& mesh) {
    const std::uint32_t id = next_id_++;
    first_triangle_.resize(id + 1, 0);
    first_triangle_[id] = triangles_.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& corners = mesh.triangles[i];
      triangles_.push_back({id, static_cast<std::uint32_t>(i),
                            {mesh.positions[corners[0]], mesh.positions[corners[1]], mesh.positions[corners[2]]}});
    }
    return id;
  }
  std::uint32_t add(const raykit::Sphere<T>& sphere) {
    spheres_.push_back({next_id_, sphere});
    return next_id_++;
  }
  std::uint32_t add(const raykit::Plane<T>& plane) {
    planes_.push_back({next_id_, plane});
    return next_id_++;
  }
  std::uint32_t add(const std::vector<raykit::Vec3<T>>& polygon) {
    polygons_.push_back({next_id_, polygon});
    return next_id_++;
  }

  // The header's closest hit. Exact kernels: the triangles the ray crosses (not coplanar) are
  // ordered by their exact parameters (compare_hit_parameters on every pair, no shortcut), ties
  // to the smaller id; their first competes with every other hit by (t, geometry, primitive).
  std::optional<ReferenceHit<T>> closest(const raykit::Ray<T>& ray) const {
    std::optional<ReferenceHit<T>> best, best_crossing;
    const auto offer = [&](const ReferenceHit<T>& hit) {
      if (exact() && hit.triangle != nullptr && raykit::classify(ray, *hit.triangle) != raykit::TriangleRelation::coplanar) {
        if (!best_crossing || exactly_before(ray, hit, *best_crossing)) best_crossing = hit;
      } else if (!best || reference_order(hit, *best)) {
        best = hit;
      }
    };
    visit(ray, offer, false);
    if (best_crossing && (!best || reference_order(*best_crossing, *best))) return best_crossing;
    return best;
  }

  // The largest side of the bounding box of every bounded primitive.
  double extent() const {
    Bounds all = empty();
    for (const MeshTriangle& tri : triangles_) all = join(all, bounds(tri.triangle));
    for (const auto& sphere : spheres_) all = join(all, bounds(sphere.shape));
    for (const auto& polygon : polygons_) all = join(all, bounds(polygon.shape));
    return std::max({all.hi.x - all.lo.x, all.hi.y - all.lo.y, all.hi.z - all.lo.z});
  }

  // How far the hit's point o + t d (in long double) lies from the bounding box of its primitive
  // (largest coordinate difference; 0 inside, and for planes).
  long double distance_from_primitive(const raykit::Ray<T>& ray, const ReferenceHit<T>& hit) const {
    Bounds box{};
    if (hit.geometry < first_triangle_.size() && is_mesh(hit.geometry)) {
      box = bounds(triangles_[first_triangle_[hit.geometry] + hit.primitive].triangle);
    } else if (const auto* sphere = find(spheres_, hit.geometry)) {
      box = bounds(sphere->shape);
    } else if (const auto* polygon = find(polygons_, hit.geometry)) {
      box = bounds(polygon->shape);
    } else {
      return 0;  // a plane
    }
    using Wide = long double;
    const raykit::Vec3<Wide> point = raykit::convert<Wide>(ray.origin) + static_cast<Wide>(hit.t) * raykit::convert<Wide>(ray.dir);
    Wide distance = 0;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      distance = std::max({distance, static_cast<Wide>(box.lo[axis]) - point[axis], point[axis] - static_cast<Wide>(box.hi[axis])});
    }
    return distance;
  }

  std::vector<ReferenceHit<T>> hits(const raykit::Ray<T>& ray) const {
    std::vector<ReferenceHit<T>> all;
    visit(ray, [&](const ReferenceHit<T>& hit) { all.push_back(hit); }, true);
    std::sort(all.begin(), all.end(), reference_order<T>);
    const auto same = [](const ReferenceHit<T>& a, const ReferenceHit<T>& b) {
      return a.t == b.t && a.geometry == b.geometry && a.primitive == b.primitive;
    };
    all.erase(std::unique(all.begin(), all.end(), same), all.end());
    return all;
  }

 private:
  struct MeshTriangle {
    std::uint32_t geometry, index;
    raykit::Triangle<T> triangle;
  };
  template <class Shape>
  struct Tagged {
    std::uint32_t geometry;
    Shape shape;
  };

  struct Bounds {
    raykit::Vec3<double> lo, hi;
  };
  static Bounds empty() {
    const double inf = std::numeric_limits<double>::infinity();
    return {{inf, inf, inf}, {-inf, -inf, -inf}};
  }
  static Bounds join(const Bounds& a, const Bounds& b) {
    return {{std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)},
            {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)}};
  }
  static Bounds bounds(const raykit::Vec3<T>& p) {
    const raykit::Vec3<double> q = raykit::convert<double>(p);
    return {q, q};
  }
  static Bounds bounds(const raykit::Triangle<T>& tri) { return join(join(bounds(tri.a), bounds(tri.b)), bounds(tri.c)); }
  static Bounds bounds(const raykit::Sphere<T>& sphere) {
    const raykit::Vec3<double> c = raykit::convert<double>(sphere.center), r{sphere.radius, sphere.radius, sphere.radius};
    return {c - r, c + r};
  }
  static Bounds bounds(const std::vector<raykit::Vec3<T>>& polygon) {
    Bounds box = empty();
    for (const auto& v : polygon) box = join(box, bounds(v));
    return box;
  }
  template <class Shape>
  static const Tagged<Shape>* find(const std::vector<Tagged<Shape>>& shapes, std::uint32_t geometry) {
    for (const auto& shape : shapes) {
      if (shape.geometry == geometry) return &shape;
    }
    return nullptr;
  }
  bool is_mesh(std::uint32_t geometry) const {
    return find(spheres_, geometry) == nullptr && find(planes_, geometry) == nullptr && find(polygons_, geometry) == nullptr;
  }

  bool exact() const { return kernel_ == raykit::Kernel::exact || kernel_ == raykit::Kernel::exact_half_open; }
  static bool exactly_before(const raykit::Ray<T>& ray, const ReferenceHit<T>& a, const ReferenceHit<T>& b) {
    const int order = raykit::compare_hit_parameters(ray, *a.triangle, *b.triangle);
    if (order != 0) return order < 0;
    return std::tie(a.geometry, a.primitive) < std::tie(b.geometry, b.primitive);
  }

  std::optional<raykit::TriangleHit<T>> triangle_hit(const raykit::Ray<T>& ray, const raykit::Triangle<T>& tri) const {
    switch (kernel_) {
      case raykit::Kernel::moller_trumbore: return raykit::intersect(ray, tri, raykit::moller_trumbore);
      case raykit::Kernel::watertight: return raykit::intersect(ray, tri, raykit::watertight);
      case raykit::Kernel::exact: return raykit::intersect(ray, tri, raykit::exact);
      case raykit::Kernel::exact_half_open: return raykit::intersect(ray, tri, raykit::exact_half_open);
      case raykit::Kernel::embree_native: break;
    }
    throw std::logic_error("ReferenceScene: no routine for this kernel");
  }
  std::optional<raykit::SphereHit<T>> sphere_hit(const raykit::Ray<T>& ray, const raykit::Sphere<T>& sphere) const {
    return exact() ? raykit::intersect(ray, sphere, raykit::exact) : raykit::intersect(ray, sphere, raykit::stable);
  }

  // Calls offer(hit) for each primitive's first hit, and with crossings also for a sphere's exit
  // (the header: the entering hit of the reversed ray, when the first hit enters the ball).
  template <class Offer>
  void visit(const raykit::Ray<T>& ray, const Offer& offer, bool crossings) const {
    for (const MeshTriangle& tri : triangles_) {
      if (const auto hit = triangle_hit(ray, tri.triangle)) {
        offer({hit->t, tri.geometry, tri.index, hit->b0, hit->b1, hit->b2, &tri.triangle});
      }
    }
    for (const auto& sphere : spheres_) {
      const auto hit = sphere_hit(ray, sphere.shape);
      if (!hit) continue;
      offer({hit->t, sphere.geometry, 0, 1, 0, 0});
      if (!crossings || !hit->entering) continue;
      const raykit::Ray<T> reversed{ray.origin, -ray.dir, -ray.tmax, -ray.tmin};
      const auto exit = sphere_hit(reversed, sphere.shape);
      if (exit && exit->entering && -exit->t != hit->t) offer({raykit::positive_zero(-exit->t), sphere.geometry, 0, 1, 0, 0});
    }
    for (const auto& plane : planes_) {
      const auto hit = exact() ? raykit::intersect(ray, plane.shape, raykit::exact)
                               : raykit::intersect(ray, plane.shape, raykit::naive);
      if (hit) offer({hit->t, plane.geometry, 0, 1, 0, 0});
    }
    for (const auto& polygon : polygons_) {
      const raykit::PolygonView<T> view{polygon.shape.data(), polygon.shape.size()};
      const auto hit = exact() ? raykit::intersect(ray, view, raykit::exact) : raykit::intersect(ray, view, raykit::projected);
      if (hit) offer({hit->t, polygon.geometry, 0, 1, 0, 0});
    }
  }

  raykit::Kernel kernel_;
  std::uint32_t next_id_ = 0;
  std::vector<std::size_t> first_triangle_;  // per geometry id: its first entry in triangles_
  std::vector<MeshTriangle> triangles_;
  std::vector<Tagged<raykit::Sphere<T>>> spheres_;
  std::vector<Tagged<raykit::Plane<T>>> planes_;
  std::vector<Tagged<std::vector<raykit::Vec3<T>>>> polygons_;
};

}  // namespace raykit_test
