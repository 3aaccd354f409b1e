// raykit — the seed's projection from 3-D to 2-D: drop the axis where the normal is largest.
//
// "Project into the plane for which the perpendicular component of the normal vector is
// largest to maintain accuracy." Used by the projected triangle test, the barycentric
// area ratios and every polygon method, so they all see the same 2-D picture.
#pragma once

#include <cstddef>

#include "raykit/vec.hpp"

namespace raykit {

template <class T>
struct Vec2 {
  T x, y;
};

template <class T>
[[nodiscard]] constexpr bool operator==(const Vec2<T>& u, const Vec2<T>& v) noexcept {
  return u.x == v.x && u.y == v.y;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const Vec2<T>& u, const Vec2<T>& v) noexcept {
  return !(u == v);
}

// Drops axis `dropped` and keeps the next two in cyclic order (y,z | z,x | x,y), so a polygon
// that winds counter-clockwise about +normal stays counter-clockwise in 2-D exactly when
// normal[dropped] > 0. Dropping an axis only selects coordinates: no rounding happens.
struct DominantProjection {
  std::size_t dropped;

  template <class T>
  [[nodiscard]] static constexpr DominantProjection of_normal(const Vec3<T>& normal) noexcept {
    return {dominant_axis(normal)};
  }
  template <class T>
  [[nodiscard]] constexpr Vec2<T> operator()(const Vec3<T>& p) const noexcept {
    return {p[(dropped + 1) % 3], p[(dropped + 2) % 3]};
  }
};

// Twice the signed area of the 2-D triangle abc: the seed's short formula
// (b_x - a_x)(c_y - a_y) - (c_x - a_x)(b_y - a_y); positive when abc is counter-clockwise.
// Plain floating point; exact_arithmetic::orient2d (exact/predicates.hpp) is its exact sign.
template <class T>
[[nodiscard]] constexpr T orient2d(const Vec2<T>& a, const Vec2<T>& b, const Vec2<T>& c) noexcept {
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

// orient2d of the directed segment (a, b) and the point p, evaluated with the segment's
// endpoints in one canonical order (lexicographically smaller first) and the sign flipped
// back afterwards. Rounding then depends only on the unordered segment, so
// side_of_segment(a, b, p) == -side_of_segment(b, a, p) exactly: two polygons or two ears
// sharing an edge see a nearby point on opposite sides, never both outside.
template <class T>
[[nodiscard]] constexpr T side_of_segment(const Vec2<T>& a, const Vec2<T>& b,
                                          const Vec2<T>& p) noexcept {
  const bool a_first = a.x < b.x || (a.x == b.x && a.y <= b.y);
  return a_first ? orient2d(a, b, p) : -orient2d(b, a, p);
}

}  // namespace raykit
