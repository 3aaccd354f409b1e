#include "arbitrate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "compare.hpp"
#include "progress.hpp"
#include "raykit/oracle.hpp"

namespace raykit::cast {

namespace {

struct Box {
  Vec3<double> low, high;
};

// Whether the ray's half-line t >= 0 can meet the box (slab test). The caller grows the boxes
// by a margin that dwarfs the rounding of the divisions, so a ray that meets the box is never
// rejected; rejecting means the ray certainly misses what the box holds.
bool may_cross(const Ray<double>& ray, const Box& box) {
  double near = 0, far = std::numeric_limits<double>::infinity();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double o = ray.origin[axis], d = ray.dir[axis];
    const double low = box.low[axis], high = box.high[axis];
    if (d == 0) {
      if (o < low || o > high) return false;
      continue;
    }
    double t0 = (low - o) / d, t1 = (high - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

// The nearest primitives of one ray, from the oracle's answers: those whose t, correctly
// rounded, is the smallest; among triangles at that t only the exactly nearest ones.
class Nearest {
 public:
  // triangle: the primitive's triangle, or nullptr for another kind.
  void offer(bool hit, double hit_t, PixelHit primitive, const Triangle<double>* triangle) {
    if (!hit) return;
    if (hit_t < t_) {
      t_ = hit_t;
      candidates_.clear();
    }
    if (hit_t == t_) candidates_.push_back({primitive, triangle});
  }

  // Equal rounded t does not mean equal t: oracle::compare_hit_parameters orders two triangles'
  // hits exactly, and the triangles beaten by another one leave the set. (It has no counterpart
  // for spheres, planes and polygons, which stay.)
  void keep_exactly_nearest_triangles(const Ray<double>& ray) {
    const Triangle<double>* nearest = nullptr;
    for (const Candidate& candidate : candidates_) {
      if (candidate.triangle == nullptr) continue;
      if (nearest == nullptr ||
          oracle::compare_hit_parameters(ray, *candidate.triangle, *nearest) < 0) {
        nearest = candidate.triangle;
      }
    }
    if (nearest == nullptr) return;
    const auto beaten = [&](const Candidate& candidate) {
      return candidate.triangle != nullptr &&
             oracle::compare_hit_parameters(ray, *candidate.triangle, *nearest) > 0;
    };
    candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(), beaten),
                      candidates_.end());
  }

  [[nodiscard]] bool accepts(PixelHit answer) const {
    if (candidates_.empty()) return !answer.hit();
    return std::any_of(candidates_.begin(), candidates_.end(),
                       [answer](const Candidate& candidate) { return candidate.id == answer; });
  }

 private:
  struct Candidate {
    PixelHit id;
    const Triangle<double>* triangle;
  };
  double t_ = std::numeric_limits<double>::infinity();
  std::vector<Candidate> candidates_;
};

// The world widened exactly to double, with grown triangle boxes.
class Referee {
 public:
  template <class T>
  Referee(const World<T>& world, const Vec3<double>& eye) {
    double extent = std::max({std::abs(eye.x), std::abs(eye.y), std::abs(eye.z)});
    if (!world.bounds.empty()) {
      for (const Vec3<double>& corner : {world.bounds.low, world.bounds.high}) {
        extent = std::max({extent, std::abs(corner.x), std::abs(corner.y), std::abs(corner.z)});
      }
    }
    // The slab test's divisions are off by a few ulp of |o| + |box|; 1e-9 of the extent is
    // ~10^6 times that, and only costs a few more oracle calls.
    const double margin = 1e-9 * extent + std::numeric_limits<double>::denorm_min();
    const Vec3<double> grow{margin, margin, margin};
    for (std::size_t id = 0; id < world.geometry.size(); ++id) {
      const GeometryRecord& record = world.geometry[id];
      const auto geometry = static_cast<std::uint32_t>(id);
      switch (record.kind) {
        case PrimitiveKind::triangle: {
          const TriangleMesh<T>& mesh = world.meshes[record.index].mesh;
          for (std::size_t p = 0; p < mesh.triangles.size(); ++p) {
            const Triangle<T> narrow = world.triangle(geometry, static_cast<std::uint32_t>(p));
            const Triangle<double> wide{convert<double>(narrow.a), convert<double>(narrow.b),
                                        convert<double>(narrow.c)};
            Bounds bounds;
            for (const Vec3<double>& vertex : {wide.a, wide.b, wide.c}) bounds.extend(vertex);
            triangles_.push_back({wide, {bounds.low - grow, bounds.high + grow},
                                  {geometry, static_cast<std::uint32_t>(p)}});
          }
          break;
        }
        case PrimitiveKind::sphere: {
          const Sphere<T>& sphere = world.spheres[record.index];
          spheres_.push_back({{convert<double>(sphere.center), sphere.radius}, {geometry, 0}});
          break;
        }
        case PrimitiveKind::plane: {
          const Plane<T>& plane = world.planes[record.index];
          planes_.push_back({{convert<double>(plane.normal), plane.d}, {geometry, 0}});
          break;
        }
        case PrimitiveKind::polygon: {
          std::vector<Vec3<double>> vertices;
          for (const Vec3<T>& vertex : world.polygons[record.index]) {
            vertices.push_back(convert<double>(vertex));
          }
          polygons_.push_back({std::move(vertices), {geometry, 0}});
          break;
        }
      }
    }
  }

  [[nodiscard]] Nearest nearest(const Ray<double>& ray) const {
    Nearest nearest;
    for (const auto& triangle : triangles_) {
      if (!may_cross(ray, triangle.box)) continue;
      const auto answer = oracle::intersect(ray, triangle.shape);
      nearest.offer(answer.hit, answer.t, triangle.id, &triangle.shape);
    }
    for (const auto& sphere : spheres_) {
      const auto answer = oracle::intersect(ray, sphere.shape);
      nearest.offer(answer.hit, answer.t, sphere.id, nullptr);
    }
    for (const auto& plane : planes_) {
      const auto answer = oracle::intersect(ray, plane.shape);
      nearest.offer(answer.hit, answer.t, plane.id, nullptr);
    }
    for (const auto& polygon : polygons_) {
      const PolygonView<double> view{polygon.shape.data(), polygon.shape.size()};
      const auto answer = oracle::intersect(ray, view);
      nearest.offer(answer.hit, answer.t, polygon.id, nullptr);
    }
    nearest.keep_exactly_nearest_triangles(ray);
    return nearest;
  }

 private:
  template <class Shape>
  struct Entry {
    Shape shape;
    PixelHit id;
  };
  struct BoxedTriangle {
    Triangle<double> shape;
    Box box;
    PixelHit id;
  };
  std::vector<BoxedTriangle> triangles_;
  std::vector<Entry<Sphere<double>>> spheres_;
  std::vector<Entry<Plane<double>>> planes_;
  std::vector<Entry<std::vector<Vec3<double>>>> polygons_;
};

}  // namespace

template <class T>
ArbitrateCounts arbitrate(const World<T>& world, const Camera& camera,
                          const std::vector<PixelHit>& first,
                          const std::vector<PixelHit>& second, bool show_progress) {
  const Referee referee(world, convert<double>(convert<T>(camera.eye)));
  std::vector<std::size_t> differing;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (difference(first[i], second[i]) != Difference::none) differing.push_back(i);
  }
  ProgressBar progress("raykit-cast: arbitrating", differing.size(), "pixels", show_progress);
  ArbitrateCounts counts;
  const std::size_t width = camera.size.width;
  for (const std::size_t i : differing) {
    progress.advance();
    const Ray<T> ray = camera.eye_ray<T>(i % width, i / width);
    const Nearest nearest = referee.nearest(
        Ray<double>{convert<double>(ray.origin), convert<double>(ray.dir), ray.tmin, ray.tmax});
    const bool first_right = nearest.accepts(first[i]);
    const bool second_right = nearest.accepts(second[i]);
    counts.first_right += first_right;
    counts.second_right += second_right;
    counts.both_right += first_right && second_right;
    counts.both_wrong += !first_right && !second_right;
  }
  return counts;
}

template ArbitrateCounts arbitrate(const World<float>&, const Camera&,
                                   const std::vector<PixelHit>&, const std::vector<PixelHit>&,
                                   bool);
template ArbitrateCounts arbitrate(const World<double>&, const Camera&,
                                   const std::vector<PixelHit>&, const std::vector<PixelHit>&,
                                   bool);

}  // namespace raykit::cast
