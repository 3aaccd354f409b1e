#include "shadow_ray.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "raykit/exact/predicates.hpp"
#include "raykit/polygon.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"

namespace raykit::cast {

namespace {

// pbrt's ShadowEpsilon, the same stop short of the target as raykit::spawn_ray_to.
template <class T>
constexpr T shadow_ray_end = T(1) - T(1e-4);

// Higham's gamma_n = n u / (1 - n u), u = epsilon / 2.
template <class T>
constexpr T gamma(int n) {
  constexpr T u = std::numeric_limits<T>::epsilon() / 2;
  return n * u / (1 - n * u);
}

template <class T>
int exact_plane_side(const Plane<T>& plane, const Vec3<T>& x) {
  return exact_arithmetic::plane_value_sign(convert<double>(plane.normal),
                                            static_cast<double>(plane.d), convert<double>(x));
}

// The origin of a ray leaving the rounded plane (normal, d) at `point` toward `target`: point
// moved along the normal toward the target's side, the step doubled until
//   1. exact_side(origin) == exact_side(target), exact_side being the exact kernels' plane
//      decided with raykit's exact predicates, and
//   2. the rounded value fl(normal . origin + d) has the target's sign and exceeds twice the
//      bound gamma_8 (|normal| . |origin| + |d|) of its own rounding error,
// so both the exact and the fast (naive, projected) plane tests see the origin strictly on the
// target's side: a ray from it toward the target moves away from the plane and cannot re-hit
// it. The first step is already the error bound, so the loop ends after a few doublings.
template <class T, class ExactSide>
Vec3<T> offset_from_plane(const Plane<T>& plane, const Vec3<T>& point, const Vec3<T>& target,
                          ExactSide exact_side) {
  const int target_side = exact_side(target);
  const int direction = exact_plane_side(plane, target);  // along +normal or -normal
  if (target_side == 0 || direction == 0) return point;   // a light in the plane lights nothing
  const auto margin = [&plane](const Vec3<T>& x) {
    return 2 * gamma<T>(8) * (dot(abs(plane.normal), abs(x)) + std::abs(plane.d));
  };
  // At least the smallest normal number: at a point with zero coordinates on a plane through
  // the origin the error bound, and so the first step, is zero.
  T step = std::max((std::abs(dot(plane.normal, point) + plane.d) + margin(point)) /
                        dot(plane.normal, plane.normal),
                    std::numeric_limits<T>::min());
  for (int attempt = 0; attempt < 64; ++attempt, step *= 2) {
    const Vec3<T> origin = point + (direction * step) * plane.normal;
    const T value = dot(plane.normal, origin) + plane.d;
    if (exact_side(origin) == target_side && direction * value > margin(origin)) return origin;
  }
  return point;
}

// The exact polygon method's plane is the exact Newell normal through vertex 0; for a planar
// polygon every non-degenerate triangle of its vertices spans it. The one with the largest
// computed area is the best conditioned; its orientation sign is compared with the target's,
// so its winding does not matter.
template <class T>
Triangle<T> spanning_triangle(const std::vector<Vec3<T>>& polygon) {
  Triangle<T> best{polygon[0], polygon[1], polygon[2]};
  T best_area = 0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    for (std::size_t j = i + 1; j < polygon.size(); ++j) {
      const T area = length_squared(cross(polygon[i] - polygon[0], polygon[j] - polygon[0]));
      if (area > best_area) {
        best_area = area;
        best = {polygon[0], polygon[i], polygon[j]};
      }
    }
  }
  return best;
}

template <class T>
Ray<T> ray_to(const Vec3<T>& origin, const Vec3<T>& target) {
  return Ray<T>{origin, target - origin, T(0), shadow_ray_end<T>};
}

}  // namespace

template <class T>
Ray<T> shadow_ray(const World<T>& world, const Ray<T>& eye_ray, const SceneHit<T>& hit,
                  const Vec3<T>& light) {
  const GeometryRecord& record = world.geometry[hit.geometry];
  const Vec3<T> point = point_at(eye_ray, hit.t);
  switch (record.kind) {
    case PrimitiveKind::triangle:
      return spawn_ray_to(world.triangle(hit.geometry, hit.primitive),
                          TriangleHit<T>{hit.t, hit.b0, hit.b1, hit.b2}, light);
    case PrimitiveKind::sphere: {
      Ray<T> ray = spawn_ray(world.spheres[record.index], eye_ray, SphereHit<T>{hit.t, true},
                             light - point);
      ray.tmax = shadow_ray_end<T>;
      return ray;
    }
    case PrimitiveKind::plane: {
      const Plane<T>& plane = world.planes[record.index];
      return ray_to(offset_from_plane(plane, point, light,
                                      [&plane](const Vec3<T>& x) {
                                        return exact_plane_side(plane, x);
                                      }),
                    light);
    }
    case PrimitiveKind::polygon: {
      const std::vector<Vec3<T>>& vertices = world.polygons[record.index];
      const std::optional<Plane<T>> plane =
          polygon_plane(PolygonView<T>{vertices.data(), vertices.size()});
      if (!plane) return ray_to(point, light);  // a polygon without a plane is never hit
      const Triangle<T> span = spanning_triangle(vertices);
      const auto side = [&span](const Vec3<T>& x) {
        return exact_arithmetic::orient3d(convert<double>(span.a), convert<double>(span.b),
                                          convert<double>(span.c), convert<double>(x));
      };
      return ray_to(offset_from_plane(*plane, point, light, side), light);
    }
  }
  return ray_to(point, light);
}

template Ray<float> shadow_ray(const World<float>&, const Ray<float>&, const SceneHit<float>&,
                               const Vec3<float>&);
template Ray<double> shadow_ray(const World<double>&, const Ray<double>&,
                                const SceneHit<double>&, const Vec3<double>&);

}  // namespace raykit::cast
