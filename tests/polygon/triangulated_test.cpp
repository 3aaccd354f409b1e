// Tests of include/raykit/polygon/triangulated.hpp: closed triangles and internal diagonals,
// no gaps under rounding, the heap workspace of large polygons, and triangulate().
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "polygon/polygon_cases.hpp"
#include "raykit/polygon/projected.hpp"
#include "raykit/polygon/triangulated.hpp"

using raykit::intersect;
using namespace raykit_test::polygon_cases;  // with raykit::PolygonView, Ray and Vec3

TEMPLATE_TEST_CASE("polygon: points on internal diagonals are inside (triangulated)", "[special]",
                   float, double) {
  using T = TestType;
  SECTION("the convex square is a fan from vertex 0: both diagonals, both windings") {
    const auto vertices = embed<T>(square);
    // Counter-clockwise the fan diagonal is (0,0)-(4,4); clockwise (from (0,4)) it is
    // (0,4)-(4,0). Every point of either diagonal is interior, so all must hit.
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      for (double s : {0.125, 0.25, 0.5, 0.75, 0.875}) {
        CHECK(hits(ray_onto<T>(4 * s, 4 * s), winding, raykit::triangulated));
        CHECK(hits(ray_onto<T>(4 * s, 4 - 4 * s), winding, raykit::triangulated));
      }
    }
  }
  SECTION("the concave L-shape") {
    // Ear clipping from vertex 0: (0,0) is blocked by (2,2) on its would-be diagonal, so
    // (4,0) is clipped first, then (4,2), then (2,2), leaving the diagonals (0,0)-(4,2),
    // (0,0)-(2,2), (0,0)-(2,4). The other interior segments are checked too: the answer must
    // not depend on which triangulation was chosen.
    const auto vertices = embed<T>(l_shape);
    const Outline on_diagonals{{2, 1},  {1, 0.5}, {3, 1.5},  {1, 1}, {0.5, 0.5}, {1.5, 1.5},
                               {1, 2},  {0.5, 1}, {1.5, 3},  {1, 3}, {3, 1},     {0.5, 3.5}};
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      for (const auto& [x, y] : on_diagonals) {
        INFO("(" << x << ", " << y << ")");
        CHECK(hits(ray_onto<T>(x, y), winding, raykit::triangulated));
        CHECK(hits(ray_onto<T>(x, y), winding, raykit::projected));
      }
    }
  }
  SECTION("a convex polygon with collinear and repeated vertices") {
    // Degenerate fan triangles ((0,0),(2,0),(4,0) and the repeated (4,4)) are skipped without
    // opening a gap along the boundary or the diagonals.
    const auto vertices = embed<T>(Outline{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}});
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      for (const auto& [x, y] : Outline{{1, 0}, {3, 0}, {2, 2}, {3, 3}, {2, 1}, {4, 2}, {0, 2}}) {
        CHECK(hits(ray_onto<T>(x, y), winding, raykit::triangulated));
      }
      CHECK_FALSE(hits(ray_onto<T>(5, 2), winding, raykit::triangulated));
    }
  }
}

TEMPLATE_TEST_CASE("polygon: no gaps along internal diagonals under rounding (triangulated)",
                   "[special]", float, double) {
  using T = TestType;
  // Points on (as rounded) or a few ulps off segments between two vertices of random convex
  // and concave polygons with generic float coordinates. Where such a point is inside the
  // polygon and away from its boundary it must hit: if the segment is a diagonal of the
  // triangulation, the two triangles beside it evaluate it with exactly opposite signs
  // (side_of_segment), so at least one of them takes the point.
  std::mt19937_64 random(1975);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (int polygon_index = 0; polygon_index < 300; ++polygon_index) {
    const std::size_t count = 4 + polygon_index % 7;
    const bool convex = polygon_index % 2 == 0;
    Outline outline;
    for (const double angle : star_angles(count, random)) {
      const double radius = convex ? 1 : 0.3 + 0.7 * unit(random);
      outline.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
    }
    const auto forward = embed<T>(outline);
    for (const Vertices<T>& vertices : {forward, reversed(forward)}) {
      for (std::size_t i = 0; i < count; ++i) {
        for (std::size_t j = i + 2; j < count; ++j) {
          if (i == 0 && j == count - 1) continue;  // an edge
          const Vec3<T> a = vertices[i], b = vertices[j];
          for (int k = 0; k < 12; ++k) {
            const T s = static_cast<T>(unit(random));
            T x = a.x + s * (b.x - a.x), y = a.y + s * (b.y - a.y);
            const int nudge = static_cast<int>(unit(random) * 5) - 2;  // -2..2 ulps in x or y
            T& moved = k % 2 ? x : y;
            for (int step = 0; step < std::abs(nudge); ++step) moved = std::nextafter(moved, T(nudge));
            const Wide point{x, y, 0};
            if (distance_to_boundary(vertices, point) <= 1e-3L) continue;
            if (!wide_even_odd(vertices, 2, point)) continue;  // the segment left the polygon
            ++checked;
            INFO("polygon " << polygon_index << ", segment " << i << "-" << j);
            REQUIRE(hits(Ray<T>{{x, y, 1}, {0, 0, -1}}, vertices, raykit::triangulated));
          }
        }
      }
    }
  }
  CHECK(checked > 10000);
}

TEMPLATE_TEST_CASE("polygon: large polygons (heap workspace) and triangles", "[special]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const std::size_t count : {std::size_t{3}, std::size_t{64}, std::size_t{65},
                                  std::size_t{150}, std::size_t{300}}) {
    for (const bool convex : {true, false}) {
      // Star-shaped about the origin: sorted random angles, radius 8 (convex) or 2..8.
      const std::vector<double> angles = star_angles(count, random);
      Outline outline;
      for (const double angle : angles) {
        const double radius = convex ? 8 : 2 + 6 * unit(random);
        outline.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
      }
      const auto vertices = embed<T>(outline, 1, 0.5);  // in y = 0.5, projected to (z, x)
      INFO("count " << count << (convex ? " convex" : " concave"));
      int hit_count = 0;
      const int rays = count > 100 ? 150 : 400;
      for (int i = 0; i < rays; ++i) {
        const double a = -9 + 18 * unit(random), b = -9 + 18 * unit(random);
        const Ray<T> ray = ray_onto<T>(a, b, 1, 0.5);
        const Wide point = widen(embed<T>(a, b, 1, 0.5));
        const bool by_crossings = hits(ray, vertices, raykit::projected);
        if (distance_to_boundary(vertices, point) > 1e-3) {
          REQUIRE(hits(ray, vertices, raykit::triangulated) == by_crossings);
          REQUIRE(wide_even_odd(vertices, 1, point) == by_crossings);
        }
        hit_count += by_crossings;
      }
      CHECK(hit_count > 0);
      CHECK(hit_count < rays);
      // Closed boundary: the vertex of largest u (here z) is outside by the half-open rule and
      // inside a closed ear, which tells the triangulation ran rather than its fallback.
      const auto rightmost = std::max_element(outline.begin(), outline.end());
      const Ray<T> at_vertex = ray_onto<T>(rightmost->first, rightmost->second, 1, 0.5);
      CHECK(hits(at_vertex, vertices, raykit::triangulated));
      CHECK_FALSE(hits(at_vertex, vertices, raykit::projected));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// triangulate(): the triangles of `triangulated`, as index triples

namespace {

using Triangles = std::vector<std::array<std::size_t, 3>>;

// Twice the signed area of the outline (shoelace) and of the triangles over its vertices; exact
// for the small dyadic outlines used here.
double twice_area(const Outline& outline) {
  double sum = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const auto& [ax, ay] = outline[i];
    const auto& [bx, by] = outline[(i + 1) % outline.size()];
    sum += ax * by - bx * ay;
  }
  return sum;
}
double twice_area(const Outline& outline, const std::array<std::size_t, 3>& triangle) {
  return twice_area(Outline{outline[triangle[0]], outline[triangle[1]], outline[triangle[2]]});
}

// A topological triangulation of the n-gon: n - 2 triangles of distinct polygon vertices whose
// directed edges are every polygon edge once (so the winding is the polygon's) and every other
// edge once in each direction (a diagonal shared by two triangles). "" or the problem.
std::string triangulation_problem(std::size_t n, const Triangles& triangles) {
  if (triangles.size() != n - 2) return std::to_string(triangles.size()) + " triangles";
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || std::max({t[0], t[1], t[2]}) >= n) {
      return "a triangle of repeated or foreign vertices";
    }
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (directed[{i, (i + 1) % n}] != 1) return "polygon edge " + std::to_string(i) + " not once";
  }
  for (const auto& [edge, uses] : directed) {
    const bool polygon_edge = edge.second == (edge.first + 1) % n;
    if (!polygon_edge && (uses != 1 || directed[{edge.second, edge.first}] != 1)) {
      return "diagonal " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
             " not shared by two triangles";
    }
  }
  return "";
}

}  // namespace

TEMPLATE_TEST_CASE("polygon: triangulate covers simple polygons with their own vertices", "[unit]",
                   float, double) {
  using T = TestType;
  using raykit::TriangulationOutcome;
  // Collinear corners give zero-area triangles, which are kept so that the topology is whole.
  const Outline square_with_midpoint{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}};
  const Outline l_with_midpoint{{0, 0}, {2, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  for (const Outline& outline :
       {square, pentagon, l_shape, four_point_star, square_with_midpoint, l_with_midpoint}) {
    for (const bool backwards : {false, true}) {
      Outline ordered = outline;
      if (backwards) std::reverse(ordered.begin(), ordered.end());
      for (const std::size_t dropped : {0, 1, 2}) {
        INFO("outline of " << ordered.size() << (backwards ? " clockwise" : "") << ", dropped "
                           << dropped);
        const auto vertices = embed<T>(ordered, dropped, 0.75);
        Triangles triangles{{7, 7, 7}};  // kept: triangulate appends
        REQUIRE(raykit::triangulate(view(vertices), triangles) == TriangulationOutcome::complete);
        REQUIRE(triangles.front() == std::array<std::size_t, 3>{7, 7, 7});
        triangles.erase(triangles.begin());
        CHECK(triangulation_problem(ordered.size(), triangles) == "");
        double sum = 0;
        for (const auto& triangle : triangles) {
          const double area = twice_area(ordered, triangle);
          CHECK(area * twice_area(ordered) >= 0);  // none against the polygon's winding
          sum += area;
        }
        CHECK(sum == twice_area(ordered));
      }
    }
  }
  // A convex polygon is the fan from vertex 0, exactly the triangles `triangulated` tests.
  Triangles fan;
  REQUIRE(raykit::triangulate(view(embed<T>(pentagon)), fan) == TriangulationOutcome::complete);
  CHECK(fan == Triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
}

TEMPLATE_TEST_CASE("polygon: triangulate refuses what ear clipping cannot split", "[special]",
                   float, double) {
  using T = TestType;
  using raykit::TriangulationOutcome;
  const T inf = std::numeric_limits<T>::infinity();
  const auto outcome = [](const Vertices<T>& vertices) {
    Triangles triangles;
    const TriangulationOutcome result = raykit::triangulate(view(vertices), triangles);
    CHECK(triangles.empty());  // nothing appended unless complete
    return result;
  };
  CHECK(outcome(embed<T>(bow_tie)) == TriangulationOutcome::not_simple);
  CHECK(outcome(embed<T>(pentagram)) == TriangulationOutcome::not_simple);
  // Touching itself at a vertex (two squares sharing the corner (2, 2)): not simple either.
  CHECK(outcome(embed<T>(Outline{{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 2}, {0, 2}})) ==
        TriangulationOutcome::not_simple);
  CHECK(outcome(embed<T>(symmetric_bow_tie)) == TriangulationOutcome::degenerate);
  CHECK(outcome(embed<T>(Outline{{0, 0}, {1, 1}, {3, 3}, {2, 2}})) ==
        TriangulationOutcome::degenerate);
  CHECK(outcome(embed<T>(Outline{{0, 0}, {1, 0}})) == TriangulationOutcome::degenerate);
  CHECK(outcome(Vertices<T>{{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}}) == TriangulationOutcome::degenerate);
  Triangles untouched;
  CHECK(raykit::triangulate(PolygonView<T>{nullptr, 5}, untouched) == TriangulationOutcome::degenerate);
}

TEMPLATE_TEST_CASE("polygon: triangulate on random star-shaped polygons", "[special]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 random(20240917);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t count = 4 + trial % 70;
    Outline outline;
    for (const double angle : star_angles(count, random)) {
      const double radius = 1 + 7 * unit(random);
      outline.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
    }
    const auto vertices = embed<T>(outline, trial % 3);
    Outline rounded;  // the coordinates the triangulation saw
    for (const auto& v : vertices) {
      const auto projected = raykit::DominantProjection{std::size_t(trial % 3)}(v);
      rounded.emplace_back(projected.x, projected.y);
    }
    INFO("trial " << trial << ", " << count << " vertices");
    Triangles triangles;
    REQUIRE(raykit::triangulate(view(vertices), triangles) == raykit::TriangulationOutcome::complete);
    CHECK(triangulation_problem(count, triangles) == "");
    double sum = 0, magnitude = 0;
    for (const auto& triangle : triangles) {
      const double area = twice_area(rounded, triangle);
      sum += area;
      magnitude += std::abs(area);
    }
    // The triangles tile the polygon: no overlap (the absolute areas add up too) and no gap.
    CHECK(sum == Approx(twice_area(rounded)).epsilon(1e-12));
    CHECK(magnitude == Approx(twice_area(rounded)).epsilon(1e-12));
  }
}
