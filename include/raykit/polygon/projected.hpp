// raykit — polygon method `projected` (the default): the seed's plane hit, the dominant
// projection, and the crossings test (Haines, "Point in Polygon Strategies", Graphics Gems IV,
// 1994) with the half-open boundary rule, in floating point.
#pragma once

#include <cstddef>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/polygon/even_odd.hpp"
#include "raykit/polygon/types.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"

namespace raykit {

namespace detail {

// The even-odd test of `point` against the polygon's projection, with the half-open rule:
// `point` is inside exactly when point + (e, e^2) is, so a point on an edge or vertex shared by
// polygons that tile a region belongs to exactly one of them (when they project it alike:
// docs/proofs/polygon-crossings.md#rounding). The turns are signs of side_of_segment, whose
// rounding depends only on the unordered edge: both polygons sharing an edge see the same number.
template <class T>
[[nodiscard]] bool crossings_contain(const PolygonView<T>& polygon, DominantProjection projection,
                                     const Vec2<T>& point) noexcept {
  const auto at = [&](std::size_t i) { return projection(polygon.vertices[i]); };
  const auto sign = [](T x) { return (x > 0) - (x < 0); };  // NaN: 0
  return even_odd_contains(
      polygon.count, [&](std::size_t i) { return (at(i).y > point.y) - (at(i).y < point.y); },
      [&](std::size_t i, std::size_t j) { return sign(side_of_segment(at(i), at(j), point)); },
      [&](std::size_t i) { return (at(i).x > point.x) - (at(i).x < point.x); }, half_open);
}

}  // namespace detail

// The plane hit of detail::hit_plane_in_projection (its t, to the bit, and its error bound),
// then detail::crossings_contain in the dominant projection: the even-odd rule with the
// half-open boundary. O(count); no allocation.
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

}  // namespace raykit
