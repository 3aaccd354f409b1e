// raykit — the even-odd crossings traversal of a polygon about a point, with a boundary policy:
// the one point-in-polygon engine of the polygon methods (`projected` with floating-point signs
// and the half-open rule, `exact` with exact signs and the closed boundary).
//
// The crossings test (Haines, "Point in Polygon Strategies", Graphics Gems IV, 1994): the ray
// from p in +u crosses the boundary an odd number of times exactly when p lies in the polygon's
// even-odd region (the Jordan curve theorem; the even-odd rule for self-intersecting polygons).
// The engine sees the polygon in the 2-D coordinates (u, v) only through three sign providers:
//   vertical(i)  sign(v_i - p_v): vertex i above (+1), on (0) or below (-1) p's line;
//   turn(i, j)   sign(orient2d(P_i, P_j, p)), asked only of edges the policy examines;
//   along(i)     sign(u_i - p_u), asked only of edges lying along p's line (closed only).
// A vertex on p's line counts as below it, so an edge is crossed when exactly one endpoint is
// strictly above, a vertex met by the line is crossed once or not at all, and an edge along the
// line is never crossed. The crossing lies on p's +u side when p is strictly left of the edge
// oriented upwards: one sign, no division. Proof: docs/proofs/polygon-crossings.md#the-traversal
#pragma once

#include <cstddef>

namespace raykit::detail {

// p is inside exactly when p + (e, e^2) is, for an infinitesimal e > 0; the perturbed point lies
// on no edge. So only edges that cross p's line matter, and one through p (turn 0) passes on the
// -u side of the perturbed point: not crossed. Of polygons that tile a region, every boundary
// point belongs to exactly one. Proof: docs/proofs/polygon-crossings.md#half-open-rule
struct half_open_boundary {
  [[nodiscard]] static constexpr bool examines(int side_i, int side_j) noexcept {
    return (side_i > 0) != (side_j > 0);
  }
  template <class Along>
  [[nodiscard]] static constexpr bool holds(int, int, const Along&, std::size_t, std::size_t) noexcept {
    return false;
  }
};

// A point on an edge or a vertex is inside. Every edge that meets p's line is examined; one
// whose line passes through p (turn 0) holds p when its endpoints lie strictly on opposite sides
// of p's line, when exactly one of them lies on it (p is that vertex), or, for an edge along the
// line, when their u signs are not alike. Proof: docs/proofs/polygon-crossings.md#closed-boundary
struct closed_boundary {
  [[nodiscard]] static constexpr bool examines(int side_i, int side_j) noexcept {
    return side_i * side_j <= 0;
  }
  template <class Along>
  [[nodiscard]] static bool holds(int side_i, int side_j, const Along& along, std::size_t i,
                                  std::size_t j) noexcept {
    if (side_i * side_j < 0 || (side_i == 0) != (side_j == 0)) return true;
    return along(i) * along(j) <= 0;
  }
};

inline constexpr half_open_boundary half_open{};
inline constexpr closed_boundary closed{};

// Whether p lies in the even-odd region of the count-vertex polygon under the boundary policy.
template <class Boundary, class Vertical, class Turn, class Along>
[[nodiscard]] bool even_odd_contains(std::size_t count, const Vertical& vertical, const Turn& turn,
                                     const Along& along, Boundary) noexcept {
  bool inside = false;
  int start_side = vertical(count - 1);
  for (std::size_t j = 0, i = count - 1; j < count; i = j++) {
    const int side_i = start_side;
    const int side_j = vertical(j);
    start_side = side_j;
    if (!Boundary::examines(side_i, side_j)) continue;
    const int orientation = turn(i, j);
    if (orientation == 0) {  // p on the edge's line
      if (Boundary::holds(side_i, side_j, along, i, j)) return true;
      continue;
    }
    // orient2d(lower, upper, p) > 0: the edge passes on the +u side of p.
    const bool crosses_line = (side_i > 0) != (side_j > 0);
    const int point_left_of_upward_edge = side_i > 0 ? -orientation : orientation;
    if (crosses_line && point_left_of_upward_edge > 0) inside = !inside;
  }
  return inside;
}

}  // namespace raykit::detail
