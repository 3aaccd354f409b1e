// raykit — planar polygons: the seed's "intersect the plane, then point-in-polygon in 2-D".
//
// A polygon is a view of count >= 3 vertices, planar, of any winding, simple or not. The two fast
// methods share one plane hit (Newell normal through the centroid, the seed's naive plane
// formula, the dominant projection) and differ only in the 2-D decision:
//
//   projected     the crossings (even-odd) test of Haines, "Point in Polygon Strategies",
//                 Graphics Gems IV (1994), with a half-open boundary rule: every point of an
//                 edge or vertex shared by polygons that tile a region belongs to exactly one.
//   triangulated  ear clipping (Meisters 1975; Eberly, "Triangulation by Ear Clipping"), a fan
//                 for convex input, closed triangles: the whole boundary and every internal
//                 diagonal are inside. Non-simple input is decided by the crossings test.
//
// The half-open rule of `projected`, in the 2-D coordinates (u, v) of the dominant projection
// (u, v = the two kept axes in cyclic order: (y,z), (z,x) or (x,y)): a point p is inside
// exactly when p + (e, e^2) is, for an infinitesimal e > 0. So a point on a non-horizontal
// edge belongs to the polygon on the edge's +u side, a point on a horizontal (constant-v) edge
// to the polygon on its +v side, and a vertex to the polygon that contains the points just
// past it in the +u direction, tilted infinitesimally towards +v. Each edge's contribution is
// a function of the unordered edge and p only, so for two polygons sharing an edge the two
// parities always add up to the parity of their union: a point on the shared edge is owned by
// exactly one of them. Around a vertex shared by a ring of polygons the owner is unique
// whenever the computed edge signs are right: they are exactly 0 for the edges through the
// point itself, and right for the others unless the point is within rounding distance of
// them; even then the number of owners stays odd.
// Neighbours decide consistently only if they compute the same projected hit point: the same
// dominant axis, and plane hits that round alike (e.g. coplanar neighbours with bit-identical
// shared vertices hit by rays whose hit point is exact, or with equal-magnitude normals);
// otherwise their points may differ by rounding. `exact` (a later issue) has no such proviso.
//
// Accuracy: both methods return the same t, the seed's plane formula (plane.hpp) on the
// Newell plane through the centroid. Against t* for the exact Newell normal N and exact
// centroid c of the given vertices (first order; u = epsilon / 2, m vertices, o and d the
// ray's origin and direction, x = o + t d, R = max |v_i - v_0|):
//   |t - t*| <= u (5 (|o| + |c|) + 4 |t||d| + (m + 1) R + K |x - c|) / |N.d / |N|| + u |t|,
//   K = (m + 4) sum_i |v_i - v_{i+1}| (|v_i - v_0| + |v_{i+1} - v_0|) / |N|,
// the terms being the rounding of n.o + D, of n.d and the division, of the centroid, and of
// the normal's direction, which tilts the plane about c. K is a few times m for a polygon
// that is not a sliver. Measured on the seeded family of tests/polygon_test.cpp
// ("[accuracy]", 4..32 vertices, oblique planes, slant cosine >= 0.3): median 0.7 ulp of t,
// worst 24 ulp (float) and 52 ulp (double), never more than 0.18 of this bound.
//
// Zero-area polygons never hit: fewer than 3 vertices, a null pointer, a non-finite vertex, or
// a zero / non-finite Newell normal (collinear or coincident vertices, and also a
// self-intersecting polygon whose oppositely wound lobes cancel exactly, such as a
// symmetric bow-tie).
//
// `exact` — what it decides, precisely (the CGAL oracle implements this same definition).
// With the vertices v_0 .. v_{m-1} (exact inputs, float widened to double), the ray o + t d and
// [tmin, tmax]:
//   1. N = sum_{i=1}^{m-2} (v_i - v_0) x (v_{i+1} - v_0), exactly: Newell's normal (equal to
//      his edge sum as a polynomial). Fewer than 3 vertices, a null pointer, a non-finite
//      vertex, or N == 0 exactly: a miss.
//   2. The polygon's plane P: N·(x - v_0) = 0 (through vertex 0; for planar input any vertex
//      gives the same plane, and so does the fast methods' centroid).
//   3. N·d != 0: t* = N·(v_0 - o) / N·d. A hit iff tmin <= t* <= tmax and the ray's line meets
//      the closed even-odd region of the polygon SEEN ALONG d: the line's point lies in the
//      closed even-odd region of the vertices projected along d onto any plane transverse to d
//      (boundary included: on a projected edge or vertex is a hit). For planar input this is
//      exactly "o + t* d lies in the closed polygon" (the projection along d is an affine
//      bijection between P and the image plane). For non-planar input it is the parity of the
//      line's crossings of the polygon's outline as seen along the ray, which needs no choice
//      of plane or projection axis and equals, off the boundary, the parity of the fan
//      triangles (v_0, v_i, v_{i+1}) the line passes through (their outlines sum, mod 2, to the
//      polygon's). Oracle recipe: with (a, b, c) cyclic and d_c != 0, the vertex images are
//      ((d x (v_i - o))_a, (d x (v_i - o))_b) (exact polynomials) and the point is (0, 0);
//      run an exact closed even-odd test there. Equivalently: move each v_i along d onto P,
//      v_i' = v_i + (N·(v_0 - v_i) / N·d) d, and test o + t* d against the v_i' in P.
//   4. N·d == 0 and N·(v_0 - o) != 0: parallel, off the plane: a miss.
//   5. N·d == 0 and N·(v_0 - o) == 0 (the ray lies in P): in the dominant projection of N
//      (drop the axis of the largest |N_k|, exactly, ties to the lower axis; keep the next two
//      axes in cyclic order) the answer is the smallest t in [tmin, tmax] at which the
//      projected ray point lies in the closed even-odd region of the projected polygon: tmin
//      if the point at tmin is in it, else the first contact with an edge; no such t: a miss.
//      tmin = -inf is fine here (the smallest contact over all t). For planar input this is
//      the 3-D answer (the projection is a bijection of P).
// t: within 2 ulp of the correctly rounded exact t* (case 3) or contact parameter (case 5); a
// bound when t* is exactly that bound; tmin itself when the coplanar ray starts inside.
// A t whose rounding overflows T is a miss. The fast methods' non-planar behaviour differs (they
// intersect their own rounded plane through the centroid and project along its dominant axis).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/expansion.hpp"
#include "raykit/exact/filtered.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"

#include "raykit/methods.hpp"
#include "raykit/plane.hpp"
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

// What splitting a polygon into triangles (`triangulated`, and triangulate() below) came to.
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

// The part both methods share: the ray's hit on the polygon's plane, and that point in the
// dominant projection together with the polygon's winding there.
template <class T>
struct PlaneHitInProjection {
  T t;
  DominantProjection projection;
  Vec2<T> point;
  bool counter_clockwise;  // the polygon's winding in the projection (sign of normal[dropped])
};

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

// The crossings test (Haines, GG IV; the Jordan curve theorem: a ray from p crosses the
// boundary an odd number of times exactly when p is inside, which is the even-odd rule for
// self-intersecting polygons). The ray from p goes in +u. An edge straddles it when exactly
// one endpoint lies strictly above (v > p.v): vertices on the line count as below, so a
// vertex met by the line is counted once or not at all, never twice, and horizontal edges
// never count. The crossing is right of p when p is strictly left of the edge oriented
// upwards: a sign of side_of_segment, no division, and the same number for both polygons
// that share the edge. Points on the edge (sign 0) are not crossed: they belong to the +u side.
template <class T>
[[nodiscard]] bool crossings_contain(const PolygonView<T>& polygon, DominantProjection projection,
                                     const Vec2<T>& point) noexcept {
  bool inside = false;
  Vec2<T> start = projection(polygon.vertices[polygon.count - 1]);
  for (std::size_t i = 0; i < polygon.count; ++i) {
    const Vec2<T> end = projection(polygon.vertices[i]);
    const bool start_above = start.y > point.y;
    const bool end_above = end.y > point.y;
    if (start_above != end_above) {
      const Vec2<T>& lower = start_above ? end : start;
      const Vec2<T>& upper = start_above ? start : end;
      if (side_of_segment(lower, upper, point) > 0) inside = !inside;
    }
    start = end;
  }
  return inside;
}

// The closed triangle abc of the given winding: the three edge signs, zero counting as
// inside. Every edge goes through side_of_segment, so two triangles sharing a diagonal see a
// point on or near it with exactly opposite signs and one of them always takes it.
template <class T>
[[nodiscard]] bool closed_triangle_contains(const Vec2<T>& a, const Vec2<T>& b, const Vec2<T>& c,
                                            const Vec2<T>& p, bool counter_clockwise) noexcept {
  const T ab = side_of_segment(a, b, p);
  const T bc = side_of_segment(b, c, p);
  const T ca = side_of_segment(c, a, p);
  return counter_clockwise ? (ab >= 0 && bc >= 0 && ca >= 0) : (ab <= 0 && bc <= 0 && ca <= 0);
}

// The turn abc has the polygon's winding (strictly).
template <class T>
[[nodiscard]] bool turns_with_winding(const Vec2<T>& a, const Vec2<T>& b, const Vec2<T>& c,
                                      bool counter_clockwise) noexcept {
  const T turn = orient2d(a, b, c);
  return counter_clockwise ? turn > 0 : turn < 0;
}

// Convex (and therefore simple): every turn goes the polygon's way or straight on, and the
// boundary winds around once, i.e. the u and the v components of the edge directions change
// sign at most twice each (a pentagram turns the same way at every vertex but winds twice).
// Repeated consecutive vertices are skipped; a 180-degree fold back is not convex.
template <class T>
[[nodiscard]] bool is_convex(const PolygonView<T>& polygon, DominantProjection projection,
                             bool counter_clockwise) noexcept {
  const std::size_t n = polygon.count;
  // Walk the edges twice around and judge only the second lap, so that every junction between
  // consecutive non-zero edges, the wrap-around included, is seen with its predecessor.
  bool have_previous = false;
  Vec2<T> previous_start{0, 0}, previous_end{0, 0};
  int previous_u_sign = 0, previous_v_sign = 0;
  int u_sign_changes = 0, v_sign_changes = 0;
  for (std::size_t step = 0; step < 2 * n; ++step) {
    const std::size_t i = step % n;
    const Vec2<T> start = projection(polygon.vertices[i]);
    const Vec2<T> end = projection(polygon.vertices[i + 1 == n ? 0 : i + 1]);
    if (start == end) continue;
    const bool judged = step >= n;
    if (judged && have_previous) {
      const T turn = orient2d(previous_start, previous_end, end);
      if (turn == 0) {
        const T forward = (previous_end.x - previous_start.x) * (end.x - start.x) +
                          (previous_end.y - previous_start.y) * (end.y - start.y);
        if (!(forward > 0)) return false;
      } else if (!(counter_clockwise ? turn > 0 : turn < 0)) {
        return false;  // a turn against the winding (or NaN from overflow)
      }
    }
    const int u_sign = end.x > start.x ? 1 : (end.x < start.x ? -1 : 0);
    const int v_sign = end.y > start.y ? 1 : (end.y < start.y ? -1 : 0);
    if (u_sign != 0) {
      if (judged && previous_u_sign != 0 && u_sign != previous_u_sign) ++u_sign_changes;
      previous_u_sign = u_sign;
    }
    if (v_sign != 0) {
      if (judged && previous_v_sign != 0 && v_sign != previous_v_sign) ++v_sign_changes;
      previous_v_sign = v_sign;
    }
    previous_start = start;
    previous_end = end;
    have_previous = true;
  }
  return have_previous && u_sign_changes <= 2 && v_sign_changes <= 2;
}

// Triangles are handed one by one to a receiver, emit(i, j, k, has_area): i, j, k index the
// polygon's vertices, in the polygon's winding, and has_area says that the triangle turns the
// polygon's way in the projection (strictly). Triangles without area (a straight-on vertex,
// collinear fan corners, a fan triangle that rounding turned over) are handed over too, with
// has_area false: the point tests skip them, and a mesh made of the triangles keeps every
// polygon edge in exactly one triangle and every diagonal in two. emit returns true to stop.
template <class Emit>
inline constexpr bool emits_without_throwing =
    noexcept(std::declval<Emit&>()(std::size_t{}, std::size_t{}, std::size_t{}, true));

// The receiver of the point tests: stops at the first triangle with area that holds the point.
template <class T>
[[nodiscard]] auto point_in_triangle_receiver(const PolygonView<T>& polygon,
                                              DominantProjection projection, const Vec2<T>& point,
                                              bool counter_clockwise) noexcept {
  return [&polygon, projection, &point, counter_clockwise](std::size_t i, std::size_t j,
                                                           std::size_t k, bool has_area) noexcept {
    return has_area && closed_triangle_contains(projection(polygon.vertices[i]),
                                                projection(polygon.vertices[j]),
                                                projection(polygon.vertices[k]), point,
                                                counter_clockwise);
  };
}

// A convex polygon is the fan of triangles (0, i, i + 1); the diagonals from vertex 0 are
// shared by consecutive triangles. A zero-area (or rounding-inverted) triangle covers nothing
// its neighbours do not.
template <class T, class Emit>
[[nodiscard]] TriangulationOutcome emit_fan(const PolygonView<T>& polygon,
                                            DominantProjection projection, bool counter_clockwise,
                                            Emit& emit) noexcept(emits_without_throwing<Emit>) {
  const Vec2<T> apex = projection(polygon.vertices[0]);
  for (std::size_t i = 1; i + 1 < polygon.count; ++i) {
    const Vec2<T> b = projection(polygon.vertices[i]);
    const Vec2<T> c = projection(polygon.vertices[i + 1]);
    if (emit(std::size_t{0}, i, i + 1, turns_with_winding(apex, b, c, counter_clockwise))) {
      return TriangulationOutcome::stopped;
    }
  }
  return TriangulationOutcome::complete;
}

template <class T>
[[nodiscard]] bool fan_contains(const PolygonView<T>& polygon, DominantProjection projection,
                                const Vec2<T>& point, bool counter_clockwise) noexcept {
  auto contains = point_in_triangle_receiver(polygon, projection, point, counter_clockwise);
  return emit_fan(polygon, projection, counter_clockwise, contains) ==
         TriangulationOutcome::stopped;
}

// The closed segments pq and rs meet (cross, touch or overlap).
template <class T>
[[nodiscard]] bool closed_segments_meet(const Vec2<T>& p, const Vec2<T>& q, const Vec2<T>& r,
                                        const Vec2<T>& s) noexcept {
  const auto opposite = [](T x, T y) { return (x > 0 && y < 0) || (x < 0 && y > 0); };
  const auto within_box = [](const Vec2<T>& a, const Vec2<T>& b, const Vec2<T>& c) {
    return (a.x <= b.x ? a.x <= c.x && c.x <= b.x : b.x <= c.x && c.x <= a.x) &&
           (a.y <= b.y ? a.y <= c.y && c.y <= b.y : b.y <= c.y && c.y <= a.y);
  };
  const T r_side = side_of_segment(p, q, r);
  const T s_side = side_of_segment(p, q, s);
  const T p_side = side_of_segment(r, s, p);
  const T q_side = side_of_segment(r, s, q);
  if (opposite(r_side, s_side) && opposite(p_side, q_side)) return true;
  return (r_side == 0 && within_box(p, q, r)) || (s_side == 0 && within_box(p, q, s)) ||
         (p_side == 0 && within_box(r, s, p)) || (q_side == 0 && within_box(r, s, q));
}

// Ear clipping over the polygon with consecutive repeated vertices removed (they get no
// triangle, so a polygon with such vertices gets fewer than count - 2). `workspace` holds
// 4 * polygon.count indices. A polygon that is not simple emits nothing (not_simple); one in
// which rounding leaves no ear stops with no_ear after the ears it did clip.
template <class T, class Emit>
[[nodiscard]] TriangulationOutcome emit_ears(const PolygonView<T>& polygon,
                                             DominantProjection projection, bool counter_clockwise,
                                             std::size_t* workspace,
                                             Emit& emit) noexcept(emits_without_throwing<Emit>) {
  const std::size_t n = polygon.count;
  std::size_t* const vertex = workspace;        // polygon index of each kept vertex
  std::size_t* const previous = workspace + n;  // the remaining polygon as a doubly linked ring
  std::size_t* const next = workspace + 2 * n;
  std::size_t* const state = workspace + 3 * n;  // ear state of each kept vertex
  const auto at = [&](std::size_t k) { return projection(polygon.vertices[vertex[k]]); };

  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (m == 0 || projection(polygon.vertices[i]) != at(m - 1)) vertex[m++] = i;
  }
  while (m > 1 && at(m - 1) == at(0)) --m;
  if (m < 3) return TriangulationOutcome::degenerate;

  // Simple: no two non-adjacent edges meet and no two adjacent edges fold onto each other.
  // O(m^2), the order of the clipping itself. Meisters' two-ears theorem guarantees an ear
  // in every simple polygon; without simplicity, clipping could cover regions even-odd leaves
  // out (a pentagram's centre), so such input is refused.
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2<T> p = at(k), q = at(k + 1 == m ? 0 : k + 1);
    const Vec2<T> after = at(k + 2 >= m ? k + 2 - m : k + 2);
    if (orient2d(p, q, after) == 0 &&
        (p.x - q.x) * (after.x - q.x) + (p.y - q.y) * (after.y - q.y) > 0) {
      return TriangulationOutcome::not_simple;  // the edge after q doubles back along pq
    }
    for (std::size_t l = k + 2; l < m; ++l) {
      if (k == 0 && l == m - 1) continue;  // adjacent through vertex 0
      if (closed_segments_meet(p, q, at(l), at(l + 1 == m ? 0 : l + 1))) {
        return TriangulationOutcome::not_simple;
      }
    }
  }

  constexpr std::size_t not_an_ear = 0, ear = 1, straight = 2;
  // Vertex k is an ear when it turns the polygon's way and no other remaining vertex lies in
  // the closed triangle (previous, k, next); a straight-on vertex is clipped with a zero-area
  // triangle. Closed, so a vertex touching the would-be diagonal blocks it.
  const auto ear_state = [&](std::size_t k) -> std::size_t {
    const Vec2<T> a = at(previous[k]), b = at(k), c = at(next[k]);
    const T turn = orient2d(a, b, c);
    if (turn == 0) return straight;
    if (counter_clockwise ? !(turn > 0) : !(turn < 0)) return not_an_ear;
    for (std::size_t j = next[next[k]]; j != previous[k]; j = next[j]) {
      if (closed_triangle_contains(a, b, c, at(j), counter_clockwise)) return not_an_ear;
    }
    return ear;
  };
  for (std::size_t k = 0; k < m; ++k) {
    previous[k] = k == 0 ? m - 1 : k - 1;
    next[k] = k + 1 == m ? 0 : k + 1;
  }
  for (std::size_t k = 0; k < m; ++k) state[k] = ear_state(k);

  // Clipping an ear changes only its neighbours' triangles, so only they are re-judged
  // (Eberly). Another vertex can only have gained ear status (a blocking vertex is gone), so a
  // stale "not an ear" merely delays: should a full lap find no ear, every vertex is re-judged
  // once before giving up.
  std::size_t remaining = m, k = 0, steps_without_ear = 0;
  bool rejudged = false;
  while (remaining > 3) {
    if (state[k] != not_an_ear) {
      if (emit(vertex[previous[k]], vertex[k], vertex[next[k]], state[k] == ear)) {
        return TriangulationOutcome::stopped;
      }
      const std::size_t before = previous[k], after = next[k];
      next[before] = after;
      previous[after] = before;
      --remaining;
      state[before] = ear_state(before);
      state[after] = ear_state(after);
      k = after;
      steps_without_ear = 0;
      rejudged = false;
    } else if (++steps_without_ear <= remaining) {
      k = next[k];
    } else if (!rejudged) {
      for (std::size_t j = next[k]; ; j = next[j]) {
        state[j] = ear_state(j);
        if (j == k) break;
      }
      steps_without_ear = 0;
      rejudged = true;
    } else {
      return TriangulationOutcome::no_ear;  // only rounding in a nearly degenerate polygon
    }
  }
  const bool has_area = turns_with_winding(at(previous[k]), at(k), at(next[k]), counter_clockwise);
  return emit(vertex[previous[k]], vertex[k], vertex[next[k]], has_area)
             ? TriangulationOutcome::stopped
             : TriangulationOutcome::complete;
}

// Whether the point is in one of the closed ears; a polygon that is not simple, or in which
// rounding leaves no ear, is decided by the crossings test instead (the even-odd rule, exactly
// what `projected` answers).
template <class T>
[[nodiscard]] bool ear_clipping_contains(const PolygonView<T>& polygon, DominantProjection projection,
                                         const Vec2<T>& point, bool counter_clockwise,
                                         std::size_t* workspace) noexcept {
  auto contains = point_in_triangle_receiver(polygon, projection, point, counter_clockwise);
  switch (emit_ears(polygon, projection, counter_clockwise, workspace, contains)) {
    case TriangulationOutcome::stopped:
      return true;
    case TriangulationOutcome::not_simple:
    case TriangulationOutcome::no_ear:
      return crossings_contain(polygon, projection, point);
    case TriangulationOutcome::complete:
    case TriangulationOutcome::degenerate:
      break;
  }
  return false;
}

// Up to this many vertices the ear-clipping indices live on the stack (4 * 64 indices, 2 KiB).
inline constexpr std::size_t stack_polygon_vertices = 64;

template <class T>
[[nodiscard]] bool triangulation_contains(const PolygonView<T>& polygon,
                                          const PlaneHitInProjection<T>& hit) noexcept {
  if (is_convex(polygon, hit.projection, hit.counter_clockwise)) {
    return fan_contains(polygon, hit.projection, hit.point, hit.counter_clockwise);
  }
  if (polygon.count <= stack_polygon_vertices) {
    std::array<std::size_t, 4 * stack_polygon_vertices> workspace;
    return ear_clipping_contains(polygon, hit.projection, hit.point, hit.counter_clockwise,
                                 workspace.data());
  }
  // Larger polygons borrow the indices from the heap; a polygon whose workspace cannot be
  // had (std::bad_alloc, or a count too large for a vector to size) is a miss, keeping noexcept.
  if (polygon.count > std::vector<std::size_t>().max_size() / 4) return false;
  try {
    std::vector<std::size_t> workspace(4 * polygon.count);
    return ear_clipping_contains(polygon, hit.projection, hit.point, hit.counter_clockwise,
                                 workspace.data());
  } catch (const std::bad_alloc&) {
    return false;
  }
}

}  // namespace detail

// ---- exact ------------------------------------------------------------------------------------

namespace detail {

// An exact accumulator for sums of any number of binary floating-point values (Kulisch's long
// accumulator): a fixed-point integer whose units are 2^LowestExponent, held as DigitCount
// base-2^32 digits in int64 words (carry-save: an addition changes at most three digits by less
// than 2^33 each, and the carries are propagated every 2^28 additions and before every read, so
// no word overflows). A polygon's exact sums have a term count only known at run time, which
// the fixed-capacity Expansion<N> types cannot hold; every exact term is an Expansion and its
// components go in here. sign() is exact and to_scaled_double_double() within relative 2^-95.
// No allocation. Two ranges (see ExactAccumulator and UnboundedAccumulator below).
template <int LowestExponent, std::size_t DigitCount>
class LongAccumulator {
 public:
  // x = +-mantissa 2^exponent, mantissa < 2^53 an integer; the caller's range guarantees
  // 0 <= position and digit + 2 < DigitCount.
  void add(double x) noexcept {
    if (x == 0) return;
    int exponent = 0;
    const double fraction = std::frexp(std::abs(x), &exponent);  // |x| = fraction 2^exponent
    add_integer(x > 0, static_cast<std::uint64_t>(std::ldexp(fraction, 53)), exponent - 53);
  }
  void add(const exact_arithmetic::UnboundedDouble& x) noexcept {
    if (x.is_zero()) return;
    // |significand| in [1, 2): times 2^52 an integer < 2^53, exactly
    add_integer(x.sign() > 0, static_cast<std::uint64_t>(std::ldexp(std::abs(x.significand()), 52)),
                x.exponent() - 52);
  }

  template <std::size_t N, class Component>
  void add(const exact_arithmetic::Expansion<N, Component>& value) noexcept {
    for (std::size_t i = 0; i < value.size(); ++i) add(value[i]);
  }

  // The exact sign of the sum.
  [[nodiscard]] int sign() noexcept {
    normalise();
    const std::int64_t top = digits_[DigitCount - 1];
    if (top != 0) return top > 0 ? 1 : -1;
    for (std::size_t k = DigitCount - 1; k-- > 0;) {
      if (digits_[k] != 0) return 1;
    }
    return 0;
  }

  // The sum within relative error 2^-95, as significand 2^exponent: the four leading digits
  // (128 bits) of the magnitude, scaled relative to the top digit's weight (exact: within
  // 2^-96 .. 2^32), summed exactly as an expansion and rounded to a double-double (2^-104); the
  // digits below them are less than 2^-96 of the leading digit's weight. Any magnitude.
  [[nodiscard]] exact_arithmetic::ScaledDoubleDouble to_scaled_double_double() noexcept {
    const int sum_sign = sign();
    if (sum_sign == 0) return {{0, 0}, 0};
    if (sum_sign < 0) negate();
    std::size_t top = DigitCount - 1;
    while (digits_[top] == 0) --top;
    const auto relative = [&](std::size_t below) {  // digit top - below, in units of top's weight
      return below > top ? 0.0 : std::ldexp(static_cast<double>(digits_[top - below]), -32 * static_cast<int>(below));
    };
    using exact_arithmetic::Expansion;
    const auto leading = Expansion<1>(relative(0)) + Expansion<1>(relative(1)) + Expansion<1>(relative(2)) +
                         Expansion<1>(relative(3));
    const exact_arithmetic::DoubleDouble value = leading.to_double_double();
    if (sum_sign < 0) negate();
    const int exponent = 32 * static_cast<int>(top) + LowestExponent;
    return {sum_sign < 0 ? exact_arithmetic::DoubleDouble{-value.hi, -value.lo} : value, exponent};
  }

 private:
  static constexpr std::uint64_t digit_mask = 0xffffffffu;
  static constexpr std::uint32_t normalise_every = 1u << 28;

  void add_integer(bool positive, std::uint64_t mantissa, int exponent) noexcept {
    const int position = exponent - LowestExponent;
    const std::size_t digit = static_cast<std::size_t>(position) / 32;
    const int shift = position % 32;
    const std::uint64_t low = (mantissa & digit_mask) << shift;  // < 2^63
    const std::uint64_t high = (mantissa >> 32) << shift;         // < 2^52
    const auto part0 = static_cast<std::int64_t>(low & digit_mask);
    const auto part1 = static_cast<std::int64_t>((low >> 32) + (high & digit_mask));
    const auto part2 = static_cast<std::int64_t>(high >> 32);
    if (positive) {
      digits_[digit] += part0;
      digits_[digit + 1] += part1;
      digits_[digit + 2] += part2;
    } else {
      digits_[digit] -= part0;
      digits_[digit + 1] -= part1;
      digits_[digit + 2] -= part2;
    }
    if (++pending_ == normalise_every) normalise();
  }

  void negate() noexcept {
    for (std::int64_t& digit : digits_) digit = -digit;
    normalise();
  }

  // Every digit but the top one into [0, 2^32), the carries moved up (exact integer steps).
  void normalise() noexcept {
    for (std::size_t k = 0; k + 1 < DigitCount; ++k) {
      const std::int64_t low = static_cast<std::int64_t>(static_cast<std::uint64_t>(digits_[k]) & digit_mask);
      digits_[k + 1] += (digits_[k] - low) / (std::int64_t{1} << 32);
      digits_[k] = low;
    }
    pending_ = 0;
  }

  std::array<std::int64_t, DigitCount> digits_{};
  std::uint32_t pending_ = 0;
};

// Components of Expansion<N> of double inputs whose is_exact() holds: multiples of 2^-1074
// below 2^1024, 2^89 of them: units 2^-1126, 70 digits (2240 bits, up to 2^1113).
using ExactAccumulator = LongAccumulator<-1126, 70>;
// Components of Expansion<N, UnboundedDouble> of the fan polynomials (degree <= 4 in finite
// double inputs, a few dozen products): exact products are multiples of 2^(-4 * 1074), and so
// are their error-free components; magnitudes stay below 2^(4 * 1025 + 8) per term, 2^64 terms.
// Units 2^-4352, 272 digits (8704 bits, up to 2^4351).
using UnboundedAccumulator = LongAccumulator<-4352, 272>;

// The exact sign and an accurate value of a sum over the polygon's fan,
//   S = sum_{i = 1}^{m - 2} polynomial(v_0, v_i, v_{i+1}, extra...),
// the same two stages as sign_of / value_of (raykit/exact/sign.hpp) for a term count known only
// at run time: the terms evaluated over Filtered and added as Filtered (filtered.hpp proves the
// bound of every + and *), and only when that cannot decide, every term evaluated exactly over
// Expansion<1> inputs and its components accumulated in an ExactAccumulator. The fan of v_0
// turns Newell's normal into such a sum: N = sum (v_i - v_0) x (v_{i+1} - v_0) exactly.
template <class T, class Polynomial, class... Extra>
class FanSum {
 public:
  FanSum(const PolygonView<T>& polygon, const Polynomial& polynomial, const Extra&... extra) noexcept
      : polygon_(polygon), polynomial_(polynomial), extra_(extra...) {}

  [[nodiscard]] int sign() noexcept {
    if (const auto certain = filtered().certain_sign()) {
      exact_arithmetic::detail::count_filtered();
      return *certain;
    }
    run_exact();
    return unbounded_ ? unbounded_->sign() : accumulator_.sign();
  }

  // S to relative error <= tolerance (a zero S is exact), at any magnitude: the Filtered sum
  // when its bound allows it (the rule of value_of), else the exact sum rounded (relative
  // 2^-95).
  [[nodiscard]] exact_arithmetic::ScaledDoubleDouble value(double tolerance) noexcept {
    const exact_arithmetic::Filtered& sum = filtered();
    const double threshold = 0.25 * tolerance * std::abs(sum.value());
    if (std::isfinite(sum.value()) && std::isfinite(sum.error()) &&
        (sum.error() == 0 || (threshold >= 0x1p-1022 && sum.error() <= threshold))) {
      return {{sum.value(), 0}, 0};
    }
    run_exact();
    return unbounded_ ? unbounded_->to_scaled_double_double() : accumulator_.to_scaled_double_double();
  }

 private:
  template <class Number>
  [[nodiscard]] auto term(std::size_t i) const noexcept {
    using exact_arithmetic::detail::lift;
    const Vec3<T>* v = polygon_.vertices;
    return std::apply(
        [&](const auto&... extra) {
          return polynomial_(lift<Number>(v[0]), lift<Number>(v[i]), lift<Number>(v[i + 1]),
                             lift<Number>(extra)...);
        },
        extra_);
  }

  const exact_arithmetic::Filtered& filtered() noexcept {
    if (!filtered_) {
      exact_arithmetic::Filtered sum(0.0);
      for (std::size_t i = 1; i + 1 < polygon_.count; ++i) sum = sum + term<exact_arithmetic::Filtered>(i);
      filtered_ = sum;
    }
    return *filtered_;
  }

  // The exact stages of sign_of, run once: the terms over Expansion<1> into the double-range
  // accumulator; if any term is not certainly exact (is_exact(): a product may have underflowed
  // or something overflowed), the whole sum again over Expansion<1, UnboundedDouble>, exact for
  // every finite input, into the wide accumulator (constructed only then: 2 KiB).
  void run_exact() noexcept {
    if (exact_done_) return;
    exact_done_ = true;
    exact_arithmetic::detail::count_exact();
    for (std::size_t i = 1; i + 1 < polygon_.count; ++i) {
      const auto value = term<exact_arithmetic::Expansion<1>>(i);
      if (!value.is_exact()) {
        exact_arithmetic::detail::count_unbounded();
        unbounded_.emplace();
        for (std::size_t k = 1; k + 1 < polygon_.count; ++k)
          unbounded_->add(term<exact_arithmetic::Expansion<1, exact_arithmetic::UnboundedDouble>>(k));
        return;
      }
      accumulator_.add(value);
    }
  }

  const PolygonView<T>& polygon_;
  Polynomial polynomial_;  // by value: the polynomials are empty function objects
  std::tuple<const Extra&...> extra_;
  std::optional<exact_arithmetic::Filtered> filtered_;
  ExactAccumulator accumulator_;
  std::optional<UnboundedAccumulator> unbounded_;
  bool exact_done_ = false;
};

template <class T, class Polynomial, class... Extra>
FanSum(const PolygonView<T>&, const Polynomial&, const Extra&...) -> FanSum<T, Polynomial, Extra...>;

// The closed even-odd test of a point against a polygon in 2-D, from exact signs only, with the
// point at the origin of the coordinates (X, Y):
//   vertical(i) = sign Y_i, horizontal(i) = sign X_i (asked for only on edges along Y = 0),
//   turn(i, j) = sign of orient2d(point, P_i, P_j) (asked for only on edges that touch Y = 0).
// The crossings test (Haines, "Point in Polygon Strategies", Graphics Gems IV, 1994) along +X,
// with vertices on the line Y = 0 counted as below (every vertex crossed once or not at all),
// decides the open even-odd region; the boundary is caught on the way: an edge that touches the
// line and is collinear with the point (turn 0) holds the point when its endpoints lie on
// opposite sides of the line, when exactly one of them lies on it (the line meets the edge's
// line only there), or, for an edge along the line, when their X signs are not alike. An edge
// strictly on one side of the line neither crosses it nor holds the point. Closed: a point on
// an edge is inside whatever the parity.
template <class Vertical, class Horizontal, class Turn>
[[nodiscard]] bool closed_even_odd_contains(std::size_t count, const Vertical& vertical,
                                            const Horizontal& horizontal, const Turn& turn) noexcept {
  bool inside = false;
  int start_side = vertical(count - 1);
  for (std::size_t j = 0, i = count - 1; j < count; i = j++) {
    const int end_side = vertical(j);
    const int side_i = start_side;
    start_side = end_side;
    if (side_i * end_side > 0) continue;
    const int orientation = turn(i, j);
    if (orientation == 0) {
      if (side_i * end_side < 0 || (side_i == 0) != (end_side == 0)) return true;
      if (horizontal(i) * horizontal(j) <= 0) return true;
      continue;  // along the line, beside the point: no crossing
    }
    if ((side_i > 0) != (end_side > 0)) {
      // orient2d(lower, upper, point) > 0: the edge passes on the +X side of the point.
      const int point_left_of_upward_edge = side_i > 0 ? -orientation : orientation;
      if (point_left_of_upward_edge > 0) inside = !inside;
    }
  }
  return inside;
}

// The coordinate of v - o across the direction, (d x (v - o))[axis] = d_{axis+1} (v - o)_{axis+2}
// - d_{axis+2} (v - o)_{axis+1}: with axis running over the two axes other than one where d is
// nonzero, the two coordinates of the projection along d (the plane of the ray's line seen
// end-on, the line itself at the origin).
struct AcrossDirection {
  template <class N>
  auto operator()(const N& o1, const N& o2, const N& v1, const N& v2, const N& d1,
                  const N& d2) const {
    return d1 * (v2 - o2) - d2 * (v1 - o1);
  }
};

// The line o + s d against the polygon seen along d: the closed even-odd test of the line's
// point (the origin of the coordinates (d x (v - o))[a], (d x (v - o))[b], (a, b, c) cyclic,
// d_c != 0). orient2d(origin, P(p), P(q)) = ((d x (p - o)) x (d x (q - o)))[c]
// = d_c (d · ((p - o) x (q - o))) (the identity (d x u) x (d x w) = (d · (u x w)) d), so the
// turns are sign(d_c) times the ray-edge triple products (ray_edge_sign), and the vertical and
// horizontal signs are degree-2 minors (AcrossDirection).
template <class T>
[[nodiscard]] bool line_passes_through(const PolygonView<T>& polygon, const Vec3<double>& o,
                                       const Vec3<double>& d) noexcept {
  const std::size_t c = dominant_axis(d);
  const std::size_t a = (c + 1) % 3, b = (c + 2) % 3;
  const int d_c_sign = d[c] > 0 ? 1 : -1;
  const auto across = [&](std::size_t i, std::size_t axis) {
    const Vec3<double> v = convert<double>(polygon.vertices[i]);
    const std::size_t next = (axis + 1) % 3, after = (axis + 2) % 3;
    return exact_arithmetic::sign_of(AcrossDirection{}, o[next], o[after], v[next], v[after],
                                     d[next], d[after]);
  };
  return closed_even_odd_contains(
      polygon.count, [&](std::size_t i) { return across(i, b); },
      [&](std::size_t i) { return across(i, a); },
      [&](std::size_t i, std::size_t j) {
        return d_c_sign * exact_arithmetic::ray_edge_sign(o, d, convert<double>(polygon.vertices[i]),
                                                          convert<double>(polygon.vertices[j]));
      });
}

// The exact dominant axis of the exact Newell normal N (largest |N_k|, ties to the lower axis,
// as dominant_axis), given the exact signs of its components; |N_a| vs |N_b| is the sign of the
// fan sum of sign(N_a) n_i[a] - sign(N_b) n_i[b].
template <class T>
[[nodiscard]] std::size_t exact_dominant_axis(const PolygonView<T>& polygon,
                                              const std::array<int, 3>& component_signs) noexcept {
  const auto at_least = [&](std::size_t a, std::size_t b) {  // |N_a| >= |N_b|
    if (component_signs[b] == 0) return true;
    if (component_signs[a] == 0) return false;
    const double sign_a = component_signs[a], sign_b = component_signs[b];
    const auto difference = [a, b, sign_a, sign_b](const auto& v0, const auto& vi, const auto& vj) {
      const auto n = exact_arithmetic::polynomials::TriangleNormal{}(v0, vi, vj);
      return sign_a * n[a] - sign_b * n[b];
    };
    return FanSum(polygon, difference).sign() >= 0;
  };
  if (at_least(0, 1) && at_least(0, 2)) return 0;
  return at_least(1, 2) ? 1 : 2;
}

// The coplanar case: the ray lies in the polygon's plane. In the dominant projection of the
// exact Newell normal (axis k dropped, (u, v) = the next two axes) the problem is 2-D: the
// smallest t in [tmin, tmax] at which o2 + t d2 lies in the closed even-odd polygon (d2 != 0:
// d is parallel to the plane and N_k != 0). Exactly:
//  - the point at tmin (finite) is tested with closed_even_odd_contains on the rational point
//    X = o2 + tmin d2 (signs of p - X and orient2d(p, q, X) = cross(q - p, o2 - p)
//    + tmin cross(q - p, d2), degree 3); inside gives t = tmin;
//  - otherwise the first point of the closed region on the ray is on an edge (the region is
//    closed; just before its first point the ray is outside and off every edge, and an open
//    odd cell is not entered without crossing its boundary), so t is the smallest contact
//    parameter > tmin over the edges: each edge whose endpoints lie strictly on opposite sides
//    of the ray's line, and each vertex on the line (which covers edges touching or lying
//    along the line). Every contact is the meeting of the line with a line pq,
//    t = cross(p - o2, q - p) / cross(d2, q - p) (q another vertex off the ray's line for a
//    vertex contact p), compared exactly: against a bound, sign(num - t den) sign(den), degree
//    3; against each other, sign(num1 den2 - num2 den1) sign(den1 den2), degree 4;
//  - a hit iff that smallest contact is <= tmax.
// Bounds beyond `reach` (no point of the polygon's bounding box is that far along the line)
// compare by their sign, without evaluating t·d2.
// t: tmin, or the contact's quotient from value_of and divide_rounded, clamped.
template <class T>
[[nodiscard]] std::optional<T> coplanar_first_contact(const Ray<T>& ray,
                                                      const PolygonView<T>& polygon,
                                                      std::size_t dropped) noexcept {
  const DominantProjection projection{dropped};
  const std::size_t m = polygon.count;
  const auto vertex = [&](std::size_t i) { return projection(convert<double>(polygon.vertices[i])); };
  const Vec2<double> o = projection(convert<double>(ray.origin));
  const Vec2<double> d = projection(convert<double>(ray.dir));

  double largest_coordinate = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2<double> p = vertex(i);
    largest_coordinate = std::max({largest_coordinate, std::abs(p.x), std::abs(p.y)});
  }
  const double reach = 2 * (largest_coordinate + std::max(std::abs(o.x), std::abs(o.y))) /
                       std::max(std::abs(d.x), std::abs(d.y));
  // An infinite bound is always beyond, also when reach itself overflowed to infinity (a vertex
  // near DBL_MAX): the point at t = -inf is in no bounded polygon.
  const auto beyond = [&](double t) { return std::isinf(t) || !(std::abs(t) <= reach); };

  // The contact of the ray's line with line pq: numerator, denominator and comparisons.
  const auto numerator = [](const auto& p, const auto& q, const auto& origin) {
    return (p.x - origin.x) * (q.y - p.y) - (p.y - origin.y) * (q.x - p.x);
  };
  const auto denominator = [](const auto& p, const auto& q, const auto& direction) {
    return direction.x * (q.y - p.y) - direction.y * (q.x - p.x);
  };
  const auto numerator_minus_t_denominator = [&](const auto& p, const auto& q, const auto& origin,
                                                 const auto& direction, const auto& t) {
    return numerator(p, q, origin) - t * denominator(p, q, direction);
  };
  struct Contact {
    Vec2<double> p, q;
    int denominator_sign;
  };
  // sign(t - contact) for a bound t.
  const auto bound_versus = [&](double t, const Contact& contact) {
    if (beyond(t)) return t > 0 ? 1 : -1;
    return -contact.denominator_sign *
           exact_arithmetic::sign_of(numerator_minus_t_denominator, contact.p, contact.q, o, d, t);
  };

  // Is the point at tmin in the closed polygon?
  if (!beyond(ray.tmin)) {
    const double t = ray.tmin;
    const auto coordinate_minus_point = [](const auto& p, const auto& origin, const auto& direction,
                                           const auto& parameter) {
      return p - origin - parameter * direction;
    };
    const bool inside = closed_even_odd_contains(
        m,
        [&](std::size_t i) {
          return exact_arithmetic::sign_of(coordinate_minus_point, vertex(i).y, o.y, d.y, t);
        },
        [&](std::size_t i) {
          return exact_arithmetic::sign_of(coordinate_minus_point, vertex(i).x, o.x, d.x, t);
        },
        [&](std::size_t i, std::size_t j) {
          // orient2d(X, p_i, p_j) = orient2d(p_i, p_j, X) = cross(p_j - p_i, X - p_i).
          const auto orientation = [](const auto& p, const auto& q, const auto& origin,
                                      const auto& direction, const auto& parameter) {
            return (q.x - p.x) * (origin.y - p.y) - (q.y - p.y) * (origin.x - p.x) +
                   parameter * ((q.x - p.x) * direction.y - (q.y - p.y) * direction.x);
          };
          return exact_arithmetic::sign_of(orientation, vertex(i), vertex(j), o, d, t);
        });
    if (inside) return positive_zero(ray.tmin);
  }

  // The line's side of each vertex: sign(cross(d2, p - o2)).
  const auto side = [&](std::size_t i) {
    const auto cross_direction = [](const auto& p, const auto& origin, const auto& direction) {
      return direction.x * (p.y - origin.y) - direction.y * (p.x - origin.x);
    };
    return exact_arithmetic::sign_of(cross_direction, vertex(i), o, d);
  };
  std::optional<Vec2<double>> off_line;  // a vertex off the ray's line (exists: N_k != 0)
  for (std::size_t i = 0; i < m && !off_line; ++i) {
    if (side(i) != 0) off_line = vertex(i);
  }
  if (!off_line) return std::nullopt;

  std::optional<Contact> first;
  const auto consider = [&](const Vec2<double>& p, const Vec2<double>& q) {
    const Contact contact{p, q, exact_arithmetic::sign_of(denominator, p, q, d)};
    if (bound_versus(ray.tmin, contact) >= 0) return;  // not after tmin
    if (first) {
      const auto earlier = [&](const auto& p1, const auto& q1, const auto& p2, const auto& q2,
                               const auto& origin, const auto& direction) {
        return numerator(p1, q1, origin) * denominator(p2, q2, direction) -
               numerator(p2, q2, origin) * denominator(p1, q1, direction);
      };
      const int order = contact.denominator_sign * first->denominator_sign *
                        exact_arithmetic::sign_of(earlier, contact.p, contact.q, first->p,
                                                  first->q, o, d);
      if (order >= 0) return;
    }
    first = contact;
  };
  int previous_side = side(m - 1);
  Vec2<double> previous = vertex(m - 1);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2<double> current = vertex(i);
    const int current_side = side(i);
    if (current_side == 0) consider(current, *off_line);
    if (previous_side * current_side < 0) consider(previous, current);
    previous_side = current_side;
    previous = current;
  }
  if (!first || bound_versus(ray.tmax, *first) < 0) return std::nullopt;
  constexpr double tolerance = exact_value_tolerance<T>;
  const T t = exact_arithmetic::divide_rounded<T>(
      exact_arithmetic::scaled_value_of(tolerance, numerator, first->p, first->q, o),
      exact_arithmetic::scaled_value_of(tolerance, denominator, first->p, first->q, d));
  if (!std::isfinite(t)) return std::nullopt;
  return positive_zero(std::clamp(t, ray.tmin, ray.tmax));
}

}  // namespace detail

// Exact: the definition at the top of this header, decided with exact signs only.
//   den = N·d and L(t) = N·(v0 - o) - t N·d are fan sums (detail::FanSum of the predicates'
//   NormalDot, PlaneNumerator and PlaneParameterCompare polynomials over the fan of v0);
//   den != 0: the containment along d (detail::line_passes_through), then t* = N·(v0 - o) / den
//     in [tmin, tmax] through the plane's detail::linear_root_in_range (L has slope -den);
//   den == 0: a miss unless N·(v0 - o) == 0 and N != 0 (exact component signs), then the
//     coplanar first contact in the exact dominant projection (detail::coplanar_first_contact).
// t: within 2 ulp of the correctly rounded exact t* (value_of-accurate fan sums, then
// divide_rounded), clamped; a bound when t* is exactly that bound; tmin when the coplanar ray
// starts inside. O(m) predicates (O(m) more for a coplanar ray, whose contacts are compared
// one by one); no allocation. Measured t error against long double: worst 0.50 ulp
// (tests/polygon_test.cpp "[accuracy]").
template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon,
                                                     exact_t) noexcept {
  if (!is_valid(ray) || polygon.vertices == nullptr || polygon.count < 3) return std::nullopt;
  for (std::size_t i = 0; i < polygon.count; ++i) {
    if (!is_finite(polygon.vertices[i])) return std::nullopt;
  }
  namespace polynomials = exact_arithmetic::polynomials;
  const Vec3<double> o = convert<double>(ray.origin);
  const Vec3<double> d = convert<double>(ray.dir);
  detail::FanSum denominator(polygon, polynomials::NormalDot{}, d);
  detail::FanSum numerator(polygon, polynomials::PlaneNumerator{}, o);
  const int denominator_sign = denominator.sign();
  if (denominator_sign == 0) {
    if (numerator.sign() != 0) return std::nullopt;  // parallel, off the plane
    std::array<int, 3> component_signs{};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const auto component = [axis](const auto& v0, const auto& vi, const auto& vj) {
        return polynomials::TriangleNormal{}(v0, vi, vj)[axis];
      };
      component_signs[axis] = detail::FanSum(polygon, component).sign();
    }
    if (component_signs == std::array<int, 3>{0, 0, 0}) return std::nullopt;  // zero area
    const std::optional<T> t = detail::coplanar_first_contact(
        ray, polygon, detail::exact_dominant_axis(polygon, component_signs));
    if (!t) return std::nullopt;
    return PolygonHit<T>{*t};
  }
  if (!detail::line_passes_through(polygon, o, d)) return std::nullopt;
  const auto sign_at = [&](double t) {
    if (t == 0) return numerator.sign();
    return detail::FanSum(polygon, polynomials::PlaneParameterCompare{}, o, d, t).sign();
  };
  const auto root = [&] {
    constexpr double tolerance = detail::exact_value_tolerance<T>;
    return detail::RationalParameter{numerator.value(tolerance), denominator.value(tolerance)};
  };
  const std::optional<T> t = detail::linear_root_in_range(ray, -denominator_sign, sign_at, root);
  if (!t) return std::nullopt;
  return PolygonHit<T>{*t};
}

// The seed's method: plane hit, dominant projection, crossings test with the half-open
// boundary rule described at the top of this header. t as the plane hit computes it.
template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon,
                                                     projected_t) noexcept {
  const auto hit = detail::hit_plane_in_projection(ray, polygon);
  if (!hit || !detail::crossings_contain(polygon, hit->projection, hit->point)) {
    return std::nullopt;
  }
  return PolygonHit<T>{hit->t};
}

// Ear clipping in the dominant projection (a fan for convex input), closed triangles: the
// boundary and internal diagonals hit. Simple polygons only; a self-intersecting polygon (or
// one so nearly degenerate that rounding leaves no ear) gets the crossings test of
// `projected` on the same plane hit, i.e. the even-odd rule and the half-open boundary.
// O(n^2) per call; above 64 vertices the index buffer is allocated, and allocation failure
// is a miss. The same t, to the bit, as `projected`.
template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon,
                                                     triangulated_t) noexcept {
  const auto hit = detail::hit_plane_in_projection(ray, polygon);
  if (!hit || !detail::triangulation_contains(polygon, *hit)) return std::nullopt;
  return PolygonHit<T>{hit->t};
}

template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon) noexcept {
  return intersect(ray, polygon, projected);
}

// The triangles `triangulated` tests the point against, for callers that need them (lib/mesh
// splits a file's polygons with them): in the dominant projection of the Newell normal, the fan
// (0, i, i + 1) for convex input, else ear clipping. Appended to `triangles` as indices into
// the polygon's vertices, in the polygon's winding, only when the outcome is complete; then
// count - 2 of them, fewer only when consecutive vertices coincide in the projection (they get
// none). Zero-area triangles are included (a straight-on vertex, collinear fan corners), so
// every polygon edge lies in exactly one triangle and every diagonal in two. O(count^2);
// allocates the ear-clipping indices for a non-convex polygon (std::bad_alloc propagates).
template <class T>
[[nodiscard]] TriangulationOutcome triangulate(const PolygonView<T>& polygon,
                                               std::vector<std::array<std::size_t, 3>>& triangles) {
  if (polygon.vertices == nullptr || polygon.count < 3) return TriangulationOutcome::degenerate;
  for (std::size_t i = 0; i < polygon.count; ++i) {
    if (!is_finite(polygon.vertices[i])) return TriangulationOutcome::degenerate;
  }
  const Vec3<T> normal = newell_normal(polygon);
  if (!is_finite(normal) || is_zero(normal)) return TriangulationOutcome::degenerate;
  const detail::PolygonProjection in_projection = detail::polygon_projection(normal);
  const std::size_t kept = triangles.size();
  const auto append = [&triangles](std::size_t i, std::size_t j, std::size_t k, bool) {
    triangles.push_back({i, j, k});
    return false;
  };
  TriangulationOutcome outcome;
  if (detail::is_convex(polygon, in_projection.projection, in_projection.counter_clockwise)) {
    outcome = detail::emit_fan(polygon, in_projection.projection, in_projection.counter_clockwise,
                               append);
  } else {
    std::vector<std::size_t> workspace(4 * polygon.count);
    outcome = detail::emit_ears(polygon, in_projection.projection, in_projection.counter_clockwise,
                                workspace.data(), append);
  }
  if (outcome != TriangulationOutcome::complete) triangles.resize(kept);
  return outcome;
}

}  // namespace raykit
