// Tests of include/raykit/polygon/projected.hpp: the crossings test's half-open boundary rule
// (against the closed boundary of `triangulated`), the even-odd rule for self-intersecting
// polygons, and ownership of shared edges and vertices exactly once ([watertight]).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "polygon/polygon_cases.hpp"
#include "raykit/polygon.hpp"  // the default method is `projected`
#include "raykit/polygon/projected.hpp"
#include "raykit/polygon/triangulated.hpp"

using raykit::intersect;
using namespace raykit_test::polygon_cases;  // with raykit::PolygonView, Ray and Vec3

TEMPLATE_TEST_CASE("polygon: boundary points, half-open (projected) and closed (triangulated)",
                   "[unit]", float, double) {
  using T = TestType;
  // projected: p is inside iff p + (e, e^2) is. Square [0,4]^2 in z = 0, (u, v) = (x, y).
  struct Case {
    double x, y;
    bool projected_hits;
  };
  const Case square_cases[] = {
      {0, 2, true},    // left edge: the square is on its +u side
      {4, 2, false},   // right edge
      {2, 0, true},    // bottom edge (horizontal): the square is on its +v side
      {2, 4, false},   // top edge
      {0, 0, true},    // lower-left vertex: (e, e^2) is inside
      {4, 0, false},   // lower-right vertex
      {4, 4, false},   // upper-right vertex
      {0, 4, false},   // upper-left vertex: (e, 4 + e^2) is outside
  };
  for (std::size_t dropped = 0; dropped < 3; ++dropped) {
    const auto vertices = embed<T>(square, dropped, 3);
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      for (const Case& c : square_cases) {
        INFO("dropped axis " << dropped << ", point (" << c.x << ", " << c.y << ")");
        const Ray<T> ray = ray_onto<T>(c.x, c.y, dropped, 3);
        CHECK(hits(ray, winding, raykit::projected) == c.projected_hits);
        CHECK(intersect(ray, view(winding)).has_value() == c.projected_hits);  // the default
        CHECK(hits(ray, winding, raykit::triangulated));  // closed: every boundary point hits
      }
    }
  }
  // Concave: the L-shape's boundary through ear clipping (not a fallback: the crossings test
  // would miss the +u-side and the top points).
  const auto l_vertices = embed<T>(l_shape);
  const Case l_cases[] = {{4, 1, false}, {3, 2, false}, {2, 3, false}, {1, 4, false},
                          {0, 1, true},  {1, 0, true},  {2, 2, false}, {4, 2, false}};
  for (const Vertices<T>& winding : {l_vertices, reversed(l_vertices)}) {
    for (const Case& c : l_cases) {
      INFO("L point (" << c.x << ", " << c.y << ")");
      CHECK(hits(ray_onto<T>(c.x, c.y), winding, raykit::projected) == c.projected_hits);
      CHECK(hits(ray_onto<T>(c.x, c.y), winding, raykit::triangulated));
    }
  }
  // Oblique plane: the parallelogram projects (dropping x) to (y, z) = (0,0), (0,4), (4,2),
  // (4,-2). Its edge (2,0,0)-(0,0,4) is the u = 0 edge, the polygon on its +u side: the
  // midpoint (1,0,2) is inside; the opposite edge's midpoint (1,4,0) is not. Rays as above,
  // t = 1 exactly.
  const Vertices<T> parallelogram{{2, 0, 0}, {0, 0, 4}, {0, 4, 2}, {2, 4, -2}};
  const Vec3<T> dir{-4, -1, -2};
  for (const Vertices<T>& winding : {parallelogram, reversed(parallelogram)}) {
    const Ray<T> near_edge{Vec3<T>{1, 0, 2} - dir, dir}, far_edge{Vec3<T>{1, 4, 0} - dir, dir};
    CHECK(hits(near_edge, winding, raykit::projected));
    CHECK_FALSE(hits(far_edge, winding, raykit::projected));
    CHECK(hits(near_edge, winding, raykit::triangulated));
    CHECK(hits(far_edge, winding, raykit::triangulated));
  }
}

TEMPLATE_TEST_CASE("polygon: self-intersecting polygons use the even-odd rule", "[special]",
                   float, double) {
  using T = TestType;
  const auto check_both = [](const Vertices<T>& vertices, double x, double y, bool expected) {
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      INFO("(" << x << ", " << y << ")");
      CHECK(hits(ray_onto<T>(x, y), winding, raykit::projected) == expected);
      CHECK(hits(ray_onto<T>(x, y), winding, raykit::triangulated) == expected);
    }
  };
  SECTION("bow-tie: both lobes, whatever their winding") {
    const auto vertices = embed<T>(bow_tie);
    check_both(vertices, 0.5, 1, true);  // left lobe: 0.5 < y < 1.75 at x = 0.5
    check_both(vertices, 3, 2, true);    // right lobe: 0.5 < y < 3 at x = 3
    check_both(vertices, 2, 3, false);   // above the diagonal
    check_both(vertices, 1, 0.25, false);
  }
  SECTION("pentagram: the centre winds twice and is outside") {
    const auto vertices = embed<T>(pentagram);
    check_both(vertices, 0, 0, false);   // central pentagon, winding number 2
    check_both(vertices, 1, 1, false);
    check_both(vertices, 0, 8, true);    // top tip (above y = 3)
    check_both(vertices, 4.5, -6, true);  // lower-right tip, x in (3.09, 5.33) at y = -6
    check_both(vertices, 0, -7, false);  // the notch between the two lower tips
    check_both(vertices, 8, 8, false);
  }
  SECTION("symmetric bow-tie: lobes cancel, zero Newell normal, treated as zero-area") {
    const auto vertices = embed<T>(symmetric_bow_tie);
    CHECK(raykit::is_zero(raykit::newell_normal(view(vertices))));
    check_both(vertices, 0.5, 1, false);
    check_both(vertices, 1.5, 1, false);
  }
  SECTION("on a grid, triangulated answers exactly as projected, and as a wide reference") {
    for (const Outline& outline : {bow_tie, pentagram}) {
      const auto vertices = embed<T>(outline);
      double low_x = 0, high_x = 0, low_y = 0, high_y = 0;
      for (const auto& [x, y] : outline) {
        low_x = std::min(low_x, x), high_x = std::max(high_x, x);
        low_y = std::min(low_y, y), high_y = std::max(high_y, y);
      }
      int inside = 0;  // of 65 x 65 grid points over the bounding box and a margin of 1
      for (int i = 0; i <= 64; ++i) {
        for (int j = 0; j <= 64; ++j) {
          const double x = low_x - 1 + (high_x - low_x + 2) * i / 64.0;
          const double y = low_y - 1 + (high_y - low_y + 2) * j / 64.0;
          const bool by_crossings = hits(ray_onto<T>(x, y), vertices, raykit::projected);
          REQUIRE(hits(ray_onto<T>(x, y), vertices, raykit::triangulated) == by_crossings);
          const Wide point{x, y, 0};
          if (distance_to_boundary(vertices, point) > 1e-3) {
            REQUIRE(wide_even_odd(vertices, 2, point) == by_crossings);
          }
          inside += by_crossings;
        }
      }
      CHECK(inside > 65 * 65 / 8);  // the lobes or tips cover well over an eighth of the box
    }
  }
}

// ---------------------------------------------------------------------------------------------
// [special][watertight]: half-open ownership of shared edges and vertices (projected)

namespace {

// How many of the polygons the ray down onto (a, b) hits.
template <class T, class Method>
int owners(const std::vector<Vertices<T>>& polygons, double a, double b, std::size_t dropped,
           Method method) {
  int count = 0;
  for (const auto& polygon : polygons) count += hits(ray_onto<T>(a, b, dropped, 0), polygon, method);
  return count;
}

// Every combination of windings of the outlines, embedded perpendicular to `dropped`.
template <class T>
std::vector<std::vector<Vertices<T>>> all_windings(const std::vector<Outline>& outlines,
                                                   std::size_t dropped) {
  std::vector<std::vector<Vertices<T>>> result;
  for (std::size_t mask = 0; mask < (std::size_t{1} << outlines.size()); ++mask) {
    std::vector<Vertices<T>> polygons;
    for (std::size_t i = 0; i < outlines.size(); ++i) {
      const auto vertices = embed<T>(outlines[i], dropped);
      polygons.push_back((mask >> i) & 1 ? reversed(vertices) : vertices);
    }
    result.push_back(polygons);
  }
  return result;
}

}  // namespace

TEMPLATE_TEST_CASE("polygon: a shared edge belongs to exactly one polygon", "[special][watertight]",
                   float, double) {
  using T = TestType;
  struct Pair {
    const char* name;
    Outline first, second;            // sharing the edge from `from` to `to`
    std::pair<double, double> from, to;
    std::size_t owner;                // the polygon on the edge's +u side (+v if horizontal)
  };
  const Pair pairs[] = {
      {"vertical", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{2, 0}, {4, 0}, {4, 2}, {2, 2}}, {2, 0},
       {2, 2}, 1},
      {"horizontal", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{0, 2}, {2, 2}, {2, 4}, {0, 4}}, {0, 2},
       {2, 2}, 1},
      {"diagonal", {{0, 0}, {1, 1}, {0, 2}, {-1, 1}}, {{1, 1}, {2, 2}, {1, 3}, {0, 2}}, {1, 1},
       {0, 2}, 1},
      {"slope -2", {{0, 0}, {2, 1}, {1, 3}, {-1, 2}}, {{2, 1}, {4, 2}, {3, 4}, {1, 3}}, {2, 1},
       {1, 3}, 1},
      {"slope 1/2 (the first on the +u side)", {{1, -2}, {3, -1}, {2, 1}, {0, 0}},
       {{0, 0}, {2, 1}, {1, 3}, {-1, 2}}, {0, 0}, {2, 1}, 0},
  };
  for (std::size_t dropped = 0; dropped < 3; ++dropped) {
    for (const Pair& pair : pairs) {
      for (const auto& polygons : all_windings<T>({pair.first, pair.second}, dropped)) {
        for (double s : {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875}) {
          const double a = pair.from.first + s * (pair.to.first - pair.from.first);
          const double b = pair.from.second + s * (pair.to.second - pair.from.second);
          INFO(pair.name << " edge, dropped axis " << dropped << ", s = " << s);
          CHECK(owners(polygons, a, b, dropped, raykit::projected) == 1);
          CHECK(hits(ray_onto<T>(a, b, dropped, 0), polygons[pair.owner], raykit::projected));
          CHECK(owners(polygons, a, b, dropped, raykit::triangulated) == 2);  // closed: both
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("polygon: a shared vertex belongs to exactly one polygon of its ring",
                   "[special][watertight]", float, double) {
  using T = TestType;
  // Four squares around (0,0); the owner is the one containing (e, e^2): [0,1] x [0,1].
  const std::vector<Outline> squares{{{-1, -1}, {0, -1}, {0, 0}, {-1, 0}},
                                     {{0, -1}, {1, -1}, {1, 0}, {0, 0}},
                                     {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                                     {{-1, 0}, {0, 0}, {0, 1}, {-1, 1}}};
  // Six triangles around (0,0) with slanted spokes; the owner is (0,0),(2,0),(1,2).
  const Outline ring{{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
  std::vector<Outline> fan;
  for (std::size_t i = 0; i < ring.size(); ++i) fan.push_back({{0, 0}, ring[i], ring[(i + 1) % 6]});
  for (std::size_t dropped = 0; dropped < 3; ++dropped) {
    for (const auto& polygons : all_windings<T>(squares, dropped)) {
      INFO("squares, dropped axis " << dropped);
      CHECK(owners(polygons, 0, 0, dropped, raykit::projected) == 1);
      CHECK(hits(ray_onto<T>(0, 0, dropped, 0), polygons[2], raykit::projected));
      CHECK(owners(polygons, 0, 0, dropped, raykit::triangulated) == 4);
      for (const auto& [a, b] : Outline{{0.5, 0}, {-0.5, 0}, {0, 0.5}, {0, -0.5}, {0.25, 0.75}}) {
        CHECK(owners(polygons, a, b, dropped, raykit::projected) == 1);
      }
    }
    for (const auto& polygons : all_windings<T>(fan, dropped)) {
      INFO("fan, dropped axis " << dropped);
      CHECK(owners(polygons, 0, 0, dropped, raykit::projected) == 1);
      CHECK(hits(ray_onto<T>(0, 0, dropped, 0), polygons[0], raykit::projected));
      for (const auto& [a, b] : ring) {  // midpoints of the six spokes
        CHECK(owners(polygons, a / 2, b / 2, dropped, raykit::projected) == 1);
      }
    }
  }
}

TEMPLATE_TEST_CASE("polygon: a jittered grid of quads is covered exactly once", "[special][watertight]",
                   float, double) {
  using T = TestType;
  // 8 x 8 quads over [0,8]^2 with the interior grid points moved at random (the outer ones
  // stay, so the union is the square), each quad in a random winding. Every point well inside
  // the union (grid vertices, points on or next to shared edges, random points) has one owner.
  constexpr int cells = 8;
  std::mt19937_64 random(42);
  std::uniform_real_distribution<T> jitter(T(-0.3), T(0.3));
  std::uniform_real_distribution<T> unit(0, 1);
  std::vector<std::vector<std::pair<T, T>>> grid(cells + 1, std::vector<std::pair<T, T>>(cells + 1));
  for (int i = 0; i <= cells; ++i) {
    for (int j = 0; j <= cells; ++j) {
      const bool interior = i > 0 && i < cells && j > 0 && j < cells;
      grid[i][j] = {T(i) + (interior ? jitter(random) : T(0)), T(j) + (interior ? jitter(random) : T(0))};
    }
  }
  const auto corner = [&](int i, int j) { return Vec3<T>{grid[i][j].first, grid[i][j].second, 0}; };
  std::vector<Vertices<T>> quads;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      Vertices<T> quad{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)};
      quads.push_back(unit(random) < T(0.5) ? quad : reversed(quad));
    }
  }
  const auto count_owners = [&](T x, T y) {
    int count = 0;
    for (const auto& quad : quads) count += hits(Ray<T>{{x, y, 1}, {0, 0, -1}}, quad, raykit::projected);
    return count;
  };
  for (int i = 1; i < cells; ++i) {
    for (int j = 1; j < cells; ++j) {
      INFO("grid vertex " << i << ", " << j);
      CHECK(count_owners(grid[i][j].first, grid[i][j].second) == 1);
    }
  }
  int failures = 0;
  for (int k = 0; k < 4000; ++k) {
    // A point on (as rounded) a random interior edge, or nudged a few ulps off it.
    const int i = 1 + static_cast<int>(unit(random) * (cells - 1)) % (cells - 1);
    const int j = static_cast<int>(unit(random) * cells) % cells;
    const bool along_x = unit(random) < T(0.5);
    const auto [x0, y0] = along_x ? grid[j][i] : grid[i][j];
    const auto [x1, y1] = along_x ? grid[j + 1][i] : grid[i][j + 1];
    const T s = unit(random);
    T x = x0 + s * (x1 - x0), y = y0 + s * (y1 - y0);
    for (int nudge = static_cast<int>(unit(random) * 7) - 3; nudge != 0; nudge += nudge > 0 ? -1 : 1) {
      x = std::nextafter(x, nudge > 0 ? T(10) : T(-10));
    }
    failures += count_owners(x, y) != 1;
    failures += count_owners(T(0.25) + T(7.5) * unit(random), T(0.25) + T(7.5) * unit(random)) != 1;
  }
  CHECK(failures == 0);
}
