// Tests of include/raykit/polygon/even_odd.hpp: the one even-odd traversal with its two boundary
// policies, on hand-made polygons with exact (small integer) coordinates: points inside, outside,
// on an edge, on a vertex, on a horizontal edge and on an edge's line beyond the edge; shared
// edges and vertices owned exactly once under the half-open rule (and by every neighbour under
// the closed one); which signs the traversal asks for; and, on random integer polygons, the
// half-open answer against the rule's definition (the point moved by (e, e^2)) and the closed
// answer against an independent boundary test.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "raykit/polygon/even_odd.hpp"

namespace {

struct Point {
  double x, y;
};
using Polygon = std::vector<Point>;

int sign(double x) { return (x > 0) - (x < 0); }

// Exact for the coordinates used here (small integers, or such a point moved by (2^-20, 2^-40)).
double orient2d(const Point& a, const Point& b, const Point& c) {
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

struct Calls {
  int vertical = 0, turn = 0, along = 0;
};

template <class Boundary>
bool contains(const Polygon& polygon, const Point& p, Boundary boundary, Calls* calls = nullptr) {
  Calls ignored;
  Calls& count = calls ? *calls : ignored;
  return raykit::detail::even_odd_contains(
      polygon.size(),
      [&](std::size_t i) {
        ++count.vertical;
        return sign(polygon[i].y - p.y);
      },
      [&](std::size_t i, std::size_t j) {
        ++count.turn;
        return sign(orient2d(polygon[i], polygon[j], p));
      },
      [&](std::size_t i) {
        ++count.along;
        return sign(polygon[i].x - p.x);
      },
      boundary);
}

bool half_open(const Polygon& polygon, const Point& p) {
  return contains(polygon, p, raykit::detail::half_open);
}
bool closed(const Polygon& polygon, const Point& p) {
  return contains(polygon, p, raykit::detail::closed);
}

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// p on the closed segment ab (exact for integer coordinates).
bool on_segment(const Point& a, const Point& b, const Point& p) {
  return orient2d(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}
bool on_boundary(const Polygon& polygon, const Point& p) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (on_segment(polygon[i], polygon[(i + 1) % polygon.size()], p)) return true;
  }
  return false;
}

const Polygon square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};

}  // namespace

TEST_CASE("even-odd: interior, exterior and boundary points of a square, both policies", "[unit]") {
  struct Case {
    Point p;
    bool half_open;
    const char* where;
  };
  const Case cases[] = {
      {{2, 2}, true, "interior"},
      {{1, 3}, true, "interior"},
      {{5, 2}, false, "right of it"},
      {{-1, 2}, false, "left of it"},
      {{2, 5}, false, "above it"},
      {{0, 2}, true, "left edge: the square is on its +u side"},
      {{4, 2}, false, "right edge"},
      {{2, 0}, true, "bottom edge (horizontal): the square is on its +v side"},
      {{2, 4}, false, "top edge (horizontal)"},
      {{0, 0}, true, "lower-left vertex: p + (e, e^2) is inside"},
      {{4, 0}, false, "lower-right vertex"},
      {{4, 4}, false, "upper-right vertex"},
      {{0, 4}, false, "upper-left vertex: p + (e, 4 + e^2) is outside"},
  };
  for (const Polygon& polygon : {square, reversed(square)}) {
    for (const Case& c : cases) {
      INFO(c.where << ": (" << c.p.x << ", " << c.p.y << ")");
      CHECK(half_open(polygon, c.p) == c.half_open);
      CHECK(closed(polygon, c.p) == (on_boundary(polygon, c.p) || c.half_open));
    }
  }
  // On the line of an edge but beyond it: outside under both rules (for the closed rule, the
  // horizontal edge's u signs are alike, and the vertical edge's line meets p's line beside p).
  for (const Polygon& polygon : {square, reversed(square)}) {
    for (const Point p : {Point{6, 0}, Point{-2, 0}, Point{6, 4}, Point{0, 5}, Point{0, -1}, Point{4, 6}}) {
      INFO("(" << p.x << ", " << p.y << ")");
      CHECK_FALSE(half_open(polygon, p));
      CHECK_FALSE(closed(polygon, p));
    }
  }
}

TEST_CASE("even-odd: a concave polygon's reflex vertex and a vertex met by the line", "[unit]") {
  // The L: the reflex vertex (2,2), the notch [2,4] x [2,4], and (1, 2), where p's line passes
  // through the reflex vertex and along the edge (4,2)-(2,2).
  const Polygon l_shape{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  for (const Polygon& polygon : {l_shape, reversed(l_shape)}) {
    CHECK_FALSE(half_open(polygon, {2, 2}));  // (2 + e, 2 + e^2) is in the notch
    CHECK(closed(polygon, {2, 2}));
    CHECK(half_open(polygon, {1, 2}));  // crossed once on the +u side, at x = 2
    CHECK(closed(polygon, {1, 2}));
    CHECK(half_open(polygon, {3, 1}));
    CHECK_FALSE(half_open(polygon, {3, 3}));
    CHECK_FALSE(closed(polygon, {3, 3}));
    CHECK(closed(polygon, {3, 2}));            // on the edge (4,2)-(2,2)
    CHECK_FALSE(half_open(polygon, {3, 2}));   // its +v side is the notch
    CHECK(closed(polygon, {2, 3}));            // on the edge (2,2)-(2,4)
    CHECK_FALSE(half_open(polygon, {2, 3}));   // the polygon is on its -u side
  }
}

TEST_CASE("even-odd: self-intersecting polygons", "[unit]") {
  // The pentagram (tips wind once, the centre twice) and an asymmetric bow-tie.
  const Polygon pentagram{{0, 10}, {6, -8}, {-10, 3}, {10, 3}, {-6, -8}};
  for (const Polygon& polygon : {pentagram, reversed(pentagram)}) {
    CHECK_FALSE(half_open(polygon, {0, 0}));
    CHECK_FALSE(closed(polygon, {0, 0}));
    CHECK(half_open(polygon, {0, 8}));
    CHECK(closed(polygon, {0, 8}));
    // On the edge (-10,3)-(10,3), between the centre (below, even) and the top tip (above, odd).
    CHECK(closed(polygon, {0, 3}));
    CHECK(half_open(polygon, {0, 3}));  // the +v side is the tip
  }
  const Polygon bow_tie{{0, 0}, {4, 4}, {4, 0}, {0, 2}};
  for (const Polygon& polygon : {bow_tie, reversed(bow_tie)}) {
    CHECK(half_open(polygon, {3, 2}));
    CHECK(closed(polygon, {2, 2}));  // on the edge (0,0)-(4,4)
    CHECK_FALSE(half_open(polygon, {1, 3}));
  }
}

TEST_CASE("even-odd: half-open owns shared edges and vertices exactly once, closed owns them twice",
          "[unit][watertight]") {
  const auto owners = [](const std::vector<Polygon>& polygons, const Point& p, auto boundary) {
    int count = 0;
    for (const Polygon& polygon : polygons) count += contains(polygon, p, boundary);
    return count;
  };
  const auto every_winding = [](const std::vector<Polygon>& polygons) {
    std::vector<std::vector<Polygon>> result;
    for (std::size_t mask = 0; mask < (std::size_t{1} << polygons.size()); ++mask) {
      std::vector<Polygon> wound;
      for (std::size_t i = 0; i < polygons.size(); ++i) {
        wound.push_back((mask >> i) & 1 ? reversed(polygons[i]) : polygons[i]);
      }
      result.push_back(wound);
    }
    return result;
  };
  struct Shared {
    const char* name;
    std::vector<Polygon> polygons;
    std::vector<Point> points;  // on the shared edges or at the shared vertex
    std::size_t owner;          // the polygon containing p + (e, e^2)
  };
  const Shared cases[] = {
      {"vertical edge", {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{2, 0}, {4, 0}, {4, 2}, {2, 2}}},
       {{2, 1}, {2, 0.5}, {2, 1.75}}, 1},
      {"horizontal edge", {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{0, 2}, {2, 2}, {2, 4}, {0, 4}}},
       {{1, 2}, {0.5, 2}, {1.75, 2}}, 1},
      {"diagonal edge", {{{0, 0}, {4, 0}, {4, 4}}, {{0, 0}, {4, 4}, {0, 4}}}, {{1, 1}, {2, 2}, {3, 3}}, 0},
      {"vertex of four squares",
       {{{-1, -1}, {0, -1}, {0, 0}, {-1, 0}},
        {{0, -1}, {1, -1}, {1, 0}, {0, 0}},
        {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
        {{-1, 0}, {0, 0}, {0, 1}, {-1, 1}}},
       {{0, 0}},
       2},
      {"vertex of a fan of six triangles",
       {{{0, 0}, {2, 0}, {1, 2}},
        {{0, 0}, {1, 2}, {-1, 2}},
        {{0, 0}, {-1, 2}, {-2, 0}},
        {{0, 0}, {-2, 0}, {-1, -2}},
        {{0, 0}, {-1, -2}, {1, -2}},
        {{0, 0}, {1, -2}, {2, 0}}},
       {{0, 0}},
       0},
  };
  for (const Shared& shared : cases) {
    for (const auto& polygons : every_winding(shared.polygons)) {
      for (const Point& p : shared.points) {
        INFO(shared.name << ": (" << p.x << ", " << p.y << ")");
        CHECK(owners(polygons, p, raykit::detail::half_open) == 1);
        CHECK(half_open(polygons[shared.owner], p));
        CHECK(owners(polygons, p, raykit::detail::closed) == static_cast<int>(polygons.size()));
      }
    }
  }
}

TEST_CASE("even-odd: the traversal asks only for the signs its policy needs", "[unit]") {
  Calls calls;
  // Above the square: no edge meets p's line, so only vertical signs are asked for.
  CHECK_FALSE(contains(square, {2, 6}, raykit::detail::closed, &calls));
  CHECK(calls.vertical >= 4);
  CHECK(calls.turn == 0);
  CHECK(calls.along == 0);
  // On the bottom edge's line: the edges meeting it are examined by the closed policy (three),
  // and the one along the line asks for its u signs; half-open examines the two crossed edges
  // and never asks for u signs.
  calls = {};
  CHECK(closed(square, {2, 0}));
  CHECK_FALSE(contains(square, {6, 0}, raykit::detail::closed, &calls));
  CHECK(calls.turn == 3);
  CHECK(calls.along == 2);
  calls = {};
  CHECK_FALSE(contains(square, {6, 0}, raykit::detail::half_open, &calls));
  CHECK(calls.turn == 2);
  CHECK(calls.along == 0);
  // Through the interior: the two crossed edges under either policy.
  for (const auto boundary : {0, 1}) {
    calls = {};
    const bool inside = boundary == 0 ? contains(square, {2, 2}, raykit::detail::half_open, &calls)
                                      : contains(square, {2, 2}, raykit::detail::closed, &calls);
    CHECK(inside);
    CHECK(calls.turn == 2);
    CHECK(calls.along == 0);
  }
}

TEST_CASE("even-odd: random integer polygons against the rules' definitions", "[special]") {
  // Random vertex lists (simple or not, repeated and collinear vertices included) on the integer
  // grid [-8, 8]^2 and every grid point of [-9, 9]^2. The half-open answer at p is the plain
  // even-odd answer at p* = p + (e, e^2), e = 2^-20, which lies on no edge and at no vertex's
  // height for these coordinates (and is represented, and its signs computed, exactly). The
  // closed answer is "on the boundary, or inside": off the boundary p and p* agree.
  std::mt19937_64 random(20250101);
  std::uniform_int_distribution<int> coordinate(-8, 8);
  const double e = 0x1p-20;
  int boundary_points = 0, inside_points = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Polygon polygon(3 + trial % 8);
    for (Point& vertex : polygon) vertex = {double(coordinate(random)), double(coordinate(random))};
    for (int x = -9; x <= 9; ++x) {
      for (int y = -9; y <= 9; ++y) {
        const Point p{double(x), double(y)}, moved{x + e, y + e * e};
        const bool expected = closed(polygon, moved);
        INFO("trial " << trial << ", p = (" << x << ", " << y << ")");
        REQUIRE_FALSE(on_boundary(polygon, moved));
        REQUIRE(half_open(polygon, moved) == expected);
        REQUIRE(half_open(polygon, p) == expected);
        const bool on = on_boundary(polygon, p);
        REQUIRE(closed(polygon, p) == (on || expected));
        boundary_points += on;
        inside_points += expected;
      }
    }
  }
  CHECK(boundary_points > 1000);
  CHECK(inside_points > 1000);
}
