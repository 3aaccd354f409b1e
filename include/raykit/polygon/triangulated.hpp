// raykit — polygon method `triangulated`: the fast methods' plane hit, then ear clipping in the
// dominant projection (Meisters 1975; Eberly, "Triangulation by Ear Clipping"), a fan for convex
// input, and closed triangles: the whole boundary and every internal diagonal are inside
// (non-simple input: the crossings test of `projected`). Also triangulate(), the same triangles
// as index triples.
#pragma once

#include <array>
#include <cstddef>
#include <new>
#include <optional>
#include <utility>
#include <vector>

#include "raykit/methods.hpp"
#include "raykit/polygon/projected.hpp"
#include "raykit/polygon/types.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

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
