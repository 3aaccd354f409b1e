// raykit — the polygon's types and the parts its methods share: PolygonView, PolygonHit,
// Newell's normal, the polygon's plane, the outcome of a triangulation, and the fast methods'
// plane hit in the dominant projection.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/plane/naive.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// count vertices at `vertices`, the last joined back to the first. Not owned; not copied.
template <class T>
struct PolygonView {
  const Vec3<T>* vertices;
  std::size_t count;
};

template <class T>
struct PolygonHit {
  T t;
};

// Newell's normal (Newell, via Sutherland, Sproull & Schumacker 1974; Tampieri, "Newell's
// Method for Computing the Plane Equation of a Polygon", Graphics Gems III): for each edge
// (i, j), n.x += (y_i - y_j)(z_i + z_j) and cyclically. It is twice the vector area, so it is
// right for non-convex polygons, where the cross product of two edges may point the wrong
// way, and the polygon winds counter-clockwise about it. The sums use coordinates relative to
// vertex 0, which changes nothing exactly but keeps the terms the size of the polygon rather
// than of its distance from the origin. Fewer than 3 vertices or a null pointer give zero.
template <class T>
[[nodiscard]] Vec3<T> newell_normal(const PolygonView<T>& polygon) noexcept {
  if (polygon.vertices == nullptr || polygon.count < 3) return {0, 0, 0};
  const Vec3<T>* vertex = polygon.vertices;
  const Vec3<T> origin = vertex[0];
  Vec3<T> normal{0, 0, 0};
  for (std::size_t i = 0; i < polygon.count; ++i) {
    const std::size_t j = i + 1 == polygon.count ? 0 : i + 1;
    const Vec3<T> difference = vertex[i] - vertex[j];
    const Vec3<T> sum = (vertex[i] - origin) + (vertex[j] - origin);
    normal.x += difference.y * sum.z;
    normal.y += difference.z * sum.x;
    normal.z += difference.x * sum.y;
  }
  return normal;
}

// The plane of the polygon: the Newell normal through the centroid (the vertex average,
// computed as vertex 0 plus the mean offset from it). Real vertex data is planar only up to
// rounding; Newell's normal with the centroid is the plane that spreads that deviation
// evenly (Tampieri, GG III), where a plane through one vertex would pivot about an arbitrary
// corner, and it does not depend on which vertex is listed first. No plane (a miss) for a
// null pointer, fewer than 3 vertices, a non-finite vertex, or a zero or non-finite normal.
template <class T>
[[nodiscard]] std::optional<Plane<T>> polygon_plane(const PolygonView<T>& polygon) noexcept {
  if (polygon.vertices == nullptr || polygon.count < 3) return std::nullopt;
  const Vec3<T>* vertex = polygon.vertices;
  Vec3<T> offset_sum{0, 0, 0};
  for (std::size_t i = 0; i < polygon.count; ++i) {
    if (!is_finite(vertex[i])) return std::nullopt;
    offset_sum = offset_sum + (vertex[i] - vertex[0]);
  }
  const Vec3<T> normal = newell_normal(polygon);
  if (!is_finite(normal) || is_zero(normal)) return std::nullopt;
  const Vec3<T> centroid = vertex[0] + offset_sum / static_cast<T>(polygon.count);
  const Plane<T> plane = plane_from_point_normal(centroid, normal);
  if (!std::isfinite(plane.d)) return std::nullopt;
  return plane;
}

// What splitting a polygon into triangles (`triangulated`, and triangulate()) came to.
enum class TriangulationOutcome {
  complete,    // the triangles cover the polygon
  stopped,     // the receiver of the triangles asked to stop (internal; triangulate() never)
  degenerate,  // no area: fewer than 3 vertices, a non-finite vertex, a zero or non-finite
               // Newell normal, or fewer than 3 distinct vertices in the projection
  not_simple,  // two edges cross, touch or fold back onto each other
  no_ear,      // rounding left no ear (only a nearly degenerate polygon)
};

namespace detail {

// The dominant projection of a polygon with (Newell) normal `normal`, and its winding there:
// the projection keeps counter-clockwise polygons counter-clockwise exactly when
// normal[dropped] > 0 (projection.hpp), and Newell's normal sees the polygon counter-clockwise.
struct PolygonProjection {
  DominantProjection projection;
  bool counter_clockwise;
};

template <class T>
[[nodiscard]] PolygonProjection polygon_projection(const Vec3<T>& normal) noexcept {
  const DominantProjection projection = DominantProjection::of_normal(normal);
  return {projection, normal[projection.dropped] > 0};
}

// The fast methods' shared part: the ray's hit on the polygon's plane, and that point in the
// dominant projection together with the polygon's winding there.
template <class T>
struct PlaneHitInProjection {
  T t;
  DominantProjection projection;
  Vec2<T> point;
  bool counter_clockwise;  // the polygon's winding in the projection (sign of normal[dropped])
};

// The seed's plane formula (plane.hpp, naive) on polygon_plane. Its t, against t* for the exact
// Newell normal N and centroid c of the given vertices (first order; u = epsilon / 2, m vertices,
// o, d the ray, x = o + t d, R = max |v_i - v_0|, K = (m + 4) sum_i |v_i - v_{i+1}|
// (|v_i - v_0| + |v_{i+1} - v_0|) / |N|):
//   |t - t*| <= u (5 (|o| + |c|) + 4 |t||d| + (m + 1) R + K |x - c|) / |N.d / |N|| + u |t|,
// asserted on random polygons in tests/polygon_test.cpp ("[accuracy]").
// Proof: docs/proofs/polygon-plane-hit.md#t-error-bound
template <class T>
[[nodiscard]] std::optional<PlaneHitInProjection<T>> hit_plane_in_projection(
    const Ray<T>& ray, const PolygonView<T>& polygon) noexcept {
  if (!is_valid(ray)) return std::nullopt;
  const std::optional<Plane<T>> plane = polygon_plane(polygon);
  if (!plane) return std::nullopt;
  const std::optional<PlaneHit<T>> hit = intersect(ray, *plane, naive);
  if (!hit) return std::nullopt;
  const Vec3<T> point = point_at(ray, hit->t);
  if (!is_finite(point)) return std::nullopt;  // t * dir overflowed
  const PolygonProjection in_projection = polygon_projection(plane->normal);
  return PlaneHitInProjection<T>{hit->t, in_projection.projection,
                                 in_projection.projection(point), in_projection.counter_clockwise};
}

}  // namespace detail

}  // namespace raykit
