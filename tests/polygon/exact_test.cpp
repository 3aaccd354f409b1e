// Tests of include/raykit/polygon/exact.hpp: the closed boundary, the even-odd rule, degenerate
// polygons, bounds and parallel rays, coplanar rays, the documented definition for non-planar
// polygons, t within 2 ulp, and fan sums beyond double's range.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "polygon/polygon_cases.hpp"
#include "raykit/polygon/exact.hpp"
#include "raykit/polygon/projected.hpp"
#include "support/ulp.hpp"

using raykit::intersect;
using namespace raykit_test::polygon_cases;  // with raykit::PolygonView, Ray and Vec3

namespace {

template <class T>
std::optional<T> exact_t(const Ray<T>& ray, const Vertices<T>& vertices) {
  const auto hit = intersect(ray, view(vertices), raykit::exact);
  if (!hit) return std::nullopt;
  return hit->t;
}

}  // namespace

TEMPLATE_TEST_CASE("polygon exact: closed boundary, both windings, every projection", "[unit]",
                   float, double) {
  using T = TestType;
  struct Case {
    double x, y;
    bool hits;
  };
  // Square [0,4]^2: every edge and vertex point hits, the interior too, outside misses.
  const Case square_cases[] = {{0, 2, true}, {4, 2, true},  {2, 0, true},  {2, 4, true},
                               {0, 0, true}, {4, 0, true},  {4, 4, true},  {0, 4, true},
                               {2, 2, true}, {1, 3, true},  {5, 2, false}, {-0.5, 2, false},
                               {2, 4.5, false}, {4.25, 4.25, false}};
  for (std::size_t dropped = 0; dropped < 3; ++dropped) {
    const auto vertices = embed<T>(square, dropped, 3);
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      for (const Case& c : square_cases) {
        INFO("dropped axis " << dropped << ", point (" << c.x << ", " << c.y << ")");
        const auto t = exact_t(ray_onto<T>(c.x, c.y, dropped, 3), winding);
        CHECK(t.has_value() == c.hits);
        if (t) CHECK(*t == 1);
      }
    }
  }
  // The concave L: its whole boundary, the reflex vertex (2,2) included; the notch misses.
  const auto l_vertices = embed<T>(l_shape);
  const Case l_cases[] = {{4, 1, true},  {3, 2, true},  {2, 3, true},    {1, 4, true},
                          {0, 1, true},  {1, 0, true},  {2, 2, true},    {4, 2, true},
                          {3, 3, false}, {2.5, 2.5, false}, {3, 2.25, false}, {1, 1, true}};
  for (const Vertices<T>& winding : {l_vertices, reversed(l_vertices)}) {
    for (const Case& c : l_cases) {
      INFO("L point (" << c.x << ", " << c.y << ")");
      CHECK(exact_t(ray_onto<T>(c.x, c.y), winding).has_value() == c.hits);
    }
  }
  // The oblique parallelogram in 4x + y + 2z = 8: both edge midpoints and a vertex hit at t = 1
  // exactly (the fast projected method misses the far edge by its half-open rule).
  const Vertices<T> parallelogram{{2, 0, 0}, {0, 0, 4}, {0, 4, 2}, {2, 4, -2}};
  const Vec3<T> dir{-4, -1, -2};
  for (const Vertices<T>& winding : {parallelogram, reversed(parallelogram)}) {
    for (const Vec3<T>& target : {Vec3<T>{1, 0, 2}, Vec3<T>{1, 4, 0}, Vec3<T>{2, 0, 0},
                                  Vec3<T>{0, 4, 2}, Vec3<T>{T(0.5), T(2.5), T(1.75)}}) {
      const auto t = exact_t(Ray<T>{target - dir, dir}, winding);
      REQUIRE(t);
      CHECK(*t == 1);
    }
    CHECK_FALSE(exact_t(Ray<T>{Vec3<T>{T(-0.5), 2, 4} - dir, dir}, winding));
  }
}

TEMPLATE_TEST_CASE("polygon exact: self-intersecting polygons, even-odd with closed boundary",
                   "[special]", float, double) {
  using T = TestType;
  const auto star = embed<T>(pentagram);
  for (const Vertices<T>& winding : {star, reversed(star)}) {
    CHECK_FALSE(exact_t(ray_onto<T>(0, 0), winding));  // the doubly wound centre: even
    CHECK(exact_t(ray_onto<T>(0, 8), winding));          // a tip: odd
    // The central pentagon's boundary lies on the star's edges: closed, it hits. The edge
    // (-10,3)-(10,3) runs through y = 3; (0, 3) is on it.
    CHECK(exact_t(ray_onto<T>(0, 3), winding));
    CHECK_FALSE(exact_t(ray_onto<T>(0, 2.5), winding));
    CHECK(exact_t(ray_onto<T>(0, 3.5), winding));
  }
  const auto tie = embed<T>(bow_tie);
  for (const Vertices<T>& winding : {tie, reversed(tie)}) {
    CHECK(exact_t(ray_onto<T>(0.5, 1), winding));   // left lobe
    CHECK(exact_t(ray_onto<T>(3.5, 2), winding));   // right lobe
    CHECK_FALSE(exact_t(ray_onto<T>(1, 2.5), winding));
    CHECK(exact_t(ray_onto<T>(2, 2), winding));     // on the edge (0,0)-(4,4)
  }
}

TEMPLATE_TEST_CASE("polygon exact: degenerate polygons never hit", "[special]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Ray<T> down = ray_onto<T>(1, 1);
  // Zero Newell normal exactly: collinear, coincident, the symmetric bow-tie (lobes cancel).
  for (const Vertices<T>& vertices :
       {embed<T>(Outline{{0, 0}, {1, 1}, {3, 3}}), embed<T>(Outline{{1, 1}, {1, 1}, {1, 1}, {1, 1}}),
        embed<T>(symmetric_bow_tie), Vertices<T>{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}, {2, 2, 2}}}) {
    CHECK_FALSE(intersect(down, view(vertices), raykit::exact));
    CHECK_FALSE(intersect(Ray<T>{{0, 0, 0}, {1, 1, 0}}, view(vertices), raykit::exact));
  }
  const auto square_vertices = embed<T>(square);
  CHECK_FALSE(intersect(down, PolygonView<T>{square_vertices.data(), 2}, raykit::exact));
  CHECK_FALSE(intersect(down, PolygonView<T>{nullptr, 4}, raykit::exact));
  Vertices<T> with_nan = square_vertices;
  with_nan[2].y = nan;
  CHECK_FALSE(intersect(down, view(with_nan), raykit::exact));
  CHECK_FALSE(intersect(Ray<T>{{1, 1, 1}, {0, 0, 0}}, view(square_vertices), raykit::exact));
  CHECK_FALSE(intersect(Ray<T>{{1, 1, 1}, {0, 0, -1}, 2, 1}, view(square_vertices), raykit::exact));
  // A tiny but exactly nonzero area is a polygon: the triangle (0,0), (1,0), (0, 2^-100).
  const Vertices<T> sliver{{0, 0, 0}, {1, 0, 0}, {0, std::ldexp(T(1), -100), 0}};
  CHECK(intersect(Ray<T>{{0, 0, 1}, {0, 0, -1}}, view(sliver), raykit::exact));
}

TEMPLATE_TEST_CASE("polygon exact: bounds and parallel rays", "[special]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const auto vertices = embed<T>(square);
  const Vec3<T> origin{1, 1, 2}, down{0, 0, -1};
  CHECK(exact_t(Ray<T>{origin, down, 0, 2}, vertices) == T(2));
  CHECK(exact_t(Ray<T>{origin, down, 2, 5}, vertices) == T(2));
  CHECK_FALSE(exact_t(Ray<T>{origin, down, 0, std::nextafter(T(2), T(0))}, vertices));
  CHECK_FALSE(exact_t(Ray<T>{origin, down, std::nextafter(T(2), T(5)), 5}, vertices));
  CHECK(exact_t(Ray<T>{origin, {0, 0, 1}, -inf, inf}, vertices) == T(-2));
  const T big = std::numeric_limits<T>::max();
  CHECK(exact_t(Ray<T>{origin, {0, 0, 1}, -big, big}, vertices) == T(-2));
  CHECK_FALSE(exact_t(Ray<T>{origin, {0, 0, 1}}, vertices));  // behind
  // Parallel, off the plane.
  CHECK_FALSE(exact_t(Ray<T>{{1, 1, 2}, {1, 0, 0}, -inf, inf}, vertices));
  // A non-planar ("skew") quad: (0,0,0), (2,0,0), (2,2,1), (0,2,0). N = (0,-2,4) + (-2,0,4) =
  // (-2,-2,8), the plane -2x - 2y + 8z = 0 through vertex 0. Down from (1,1,5):
  // t* = N·(v0 - o) / N·d = (2 + 2 - 40) / -8 = 4.5, and seen along d the quad is the square
  // [0,2]^2, which holds (1,1).
  const Vertices<T> skew{{0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 0}};
  CHECK(exact_t(Ray<T>{{1, 1, 5}, {0, 0, -1}}, skew) == T(4.5));
  CHECK(exact_t(Ray<T>{{2, 2, 5}, {0, 0, -1}}, skew));  // the raised vertex, seen along d
  CHECK_FALSE(exact_t(Ray<T>{{T(2.5), 1, 5}, {0, 0, -1}}, skew));
}

// Coplanar rays: the smallest t at which the ray touches the closed polygon. The fast methods
// miss every one of them.
TEMPLATE_TEST_CASE("polygon exact: coplanar rays hit at their first contact", "[special]", float,
                   double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const auto check = [](const Vertices<T>& vertices, const Ray<T>& ray, std::optional<double> t) {
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      const auto hit = exact_t(ray, winding);
      REQUIRE(hit.has_value() == t.has_value());
      if (t) CHECK(*hit == static_cast<T>(*t));
      CHECK_FALSE(intersect(ray, view(winding), raykit::projected));
    }
  };
  const auto sq = embed<T>(square);
  check(sq, Ray<T>{{-3, 1, 0}, {1, 0, 0}}, 3.0);            // enters through the edge x = 0
  check(sq, Ray<T>{{-3, 1, 0}, {2, 0, 0}}, 1.5);            // in units of dir
  check(sq, Ray<T>{{1, 1, 0}, {1, 0, 0}}, 0.0);             // starts inside: tmin
  check(sq, Ray<T>{{1, 1, 0}, {1, 0, 0}, -inf, inf}, -1.0);  // a line: its first contact
  check(sq, Ray<T>{{1, 1, 0}, {1, 0, 0}, -5, inf}, -1.0);
  check(sq, Ray<T>{{1, 1, 0}, {1, 0, 0}, T(-0.5), inf}, -0.5);
  check(sq, Ray<T>{{-3, 0, 0}, {1, 0, 0}}, 3.0);            // along the edge y = 0
  check(sq, Ray<T>{{-3, 4, 0}, {1, 0, 0}}, 3.0);            // along the edge y = 4
  check(sq, Ray<T>{{-4, 0, 0}, {1, 1, 0}}, 4.0);            // touches the vertex (0,4) only
  check(sq, Ray<T>{{-4, 0, 0}, {1, 2, 0}}, std::nullopt);   // passes beside
  check(sq, Ray<T>{{-3, 1, 0}, {1, 0, 0}, 0, T(2.5)}, std::nullopt);  // ends before
  check(sq, Ray<T>{{-3, 1, 0}, {1, 0, 0}, 0, 3}, 3.0);      // ends on the edge
  check(sq, Ray<T>{{-3, 1, 0}, {1, 0, 0}, 8, inf}, std::nullopt);     // starts past it
  check(sq, Ray<T>{{5, 1, 0}, {-1, 0, 0}}, 1.0);
  check(sq, Ray<T>{{1, 1, 0}, {0, 1, 0}, -inf, -4}, std::nullopt);    // the contact is at -1
  // The L: from the right along y = 3, the first contact is the notch's wall x = 2.
  const auto l_vertices = embed<T>(l_shape);
  check(l_vertices, Ray<T>{{5, 3, 0}, {-1, 0, 0}}, 3.0);
  check(l_vertices, Ray<T>{{5, 1, 0}, {-1, 0, 0}}, 1.0);
  check(l_vertices, Ray<T>{{3, 3, 0}, {0, -1, 0}}, 1.0);     // from the notch down onto y = 2
  check(l_vertices, Ray<T>{{3, 3, 0}, {1, 1, 0}}, std::nullopt);
  // The pentagram along y = 0 from x = -20: its outline meets y = 0 at x = -62/11 first
  // (edge (6,-8)-(-10,3)), so t = 20 - 62/11 = 158/11; from the centre (inside the even
  // pentagon) the first contact is the pentagon's edge at x = 10/3.
  const auto star = embed<T>(pentagram);
  check(star, Ray<T>{{-20, 0, 0}, {1, 0, 0}}, 158.0 / 11);
  check(star, Ray<T>{{0, 0, 0}, {1, 0, 0}}, 10.0 / 3);
  // An oblique plane: the parallelogram in 4x + y + 2z = 8, a ray in that plane
  // (n·d = 0 for d = (0,2,-1), origin (2,-6,3) on it) that runs onto the vertex (2,0,0) at
  // t = 3 and along the edge to (2,4,-2).
  const Vertices<T> parallelogram{{2, 0, 0}, {0, 0, 4}, {0, 4, 2}, {2, 4, -2}};
  check(parallelogram, Ray<T>{{2, -6, 3}, {0, 2, -1}}, 3.0);
  check(parallelogram, Ray<T>{{2, -6, 3}, {0, -2, 1}}, std::nullopt);
  check(parallelogram, Ray<T>{{2, -6, 3}, {0, -2, 1}, -inf, inf}, -5.0);
}

// The documented definition for non-planar polygons, against an independent long double
// implementation of its second recipe: move each vertex along d onto the plane through v_0
// with Newell's normal, then the classic crossings test (with the division) in the dominant
// projection, at o + t* d. Random star-shaped polygons whose vertices are lifted off a random
// plane by up to 20% of their size; cases within 1e-9 (relative) of the moved outline, or with
// a grazing ray, are left out, and so is t* outside [0, inf). Every other case must agree.
TEMPLATE_TEST_CASE("polygon exact: non-planar polygons follow the documented definition",
                   "[special]", float, double) {
  using T = TestType;
  std::mt19937_64 random(0xe8ac7b01ULL);
  std::uniform_real_distribution<double> unit(-1, 1);
  int counted = 0, disagreements = 0, hits_counted = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::size_t m = 4 + static_cast<std::size_t>(i % 5);
    const std::vector<double> angles = star_angles(m, random);
    const Wide normal_direction{unit(random), unit(random), unit(random)};
    const Wide e1 = (1 / norm(cross(normal_direction, Wide{1, 0.3L, 0.1L}))) *
                    cross(normal_direction, Wide{1, 0.3L, 0.1L});
    const Wide e3 = (1 / norm(normal_direction)) * normal_direction;
    const Wide e2 = cross(e3, e1);
    Vertices<T> vertices;
    for (const double angle : angles) {
      const long double radius = 1 + 0.5 * unit(random);
      vertices.push_back(narrow<T>(radius * std::cos(angle) * e1 + radius * std::sin(angle) * e2 +
                                   0.2L * unit(random) * e3));
    }
    const Wide target = 0.8L * unit(random) * e1 + 0.8L * unit(random) * e2;
    const Wide dir{unit(random), unit(random), unit(random)};
    const Ray<T> ray{narrow<T>(target - 3.0L * dir), narrow<T>(dir)};

    // The reference.
    Wide normal{0, 0, 0};
    const Wide v0 = widen(vertices[0]);
    for (std::size_t k = 1; k + 1 < m; ++k) {
      normal = normal + cross(widen(vertices[k]) - v0, widen(vertices[k + 1]) - v0);
    }
    const Wide o = widen(ray.origin), d = widen(ray.dir);
    const long double denominator = dot(normal, d);
    if (std::abs(denominator) < 0.05L * norm(normal) * norm(d)) continue;
    const long double t = dot(normal, v0 - o) / denominator;
    if (t < 1e-6L) continue;
    std::vector<Wide> moved;
    for (const Vec3<T>& vertex : vertices) {
      const Wide v = widen(vertex);
      moved.push_back(v + (dot(normal, v0 - v) / denominator) * d);
    }
    const Wide point = o + t * d;
    const std::size_t dropped = wide_dominant_axis(normal);
    const std::size_t u = (dropped + 1) % 3, w = (dropped + 2) % 3;
    bool inside = false;
    long double nearest = std::numeric_limits<long double>::infinity();
    for (std::size_t a = 0, b = m - 1; a < m; b = a++) {
      const long double ay = component(moved[a], w), by = component(moved[b], w);
      const long double ax = component(moved[a], u), bx = component(moved[b], u);
      const long double py = component(point, w), px = component(point, u);
      if ((ay > py) != (by > py) && px < ax + (py - ay) * (bx - ax) / (by - ay)) inside = !inside;
      nearest = std::min(nearest, distance_to_segment(point, moved[a], moved[b]));
    }
    if (nearest < 1e-9L) continue;
    ++counted;
    if (inside) ++hits_counted;
    const bool exact_hits = intersect(ray, view(vertices), raykit::exact).has_value();
    if (exact_hits != inside) ++disagreements;
  }
  WARN("non-planar polygons: " << counted << " cases (" << hits_counted << " hits), "
                                << disagreements << " disagreements with the definition");
  CHECK(counted > 2000);
  CHECK(hits_counted > 500);
  CHECK(disagreements == 0);
}

// t of exact against the long double value of the documented t* = N·(v0 - o) / N·d on the
// accuracy family's kind of polygons (planar up to rounding, oblique): within 2 ulp where the
// reference (11 / 40 more bits) is itself far more accurate than that.
TEMPLATE_TEST_CASE("polygon exact: t within 2 ulp of the exact t*", "[accuracy]", float, double) {
  using T = TestType;
  std::mt19937_64 random(0xacc7e8acULL);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> errors;
  for (int i = 0; i < 4000; ++i) {
    const std::size_t m = 3 + static_cast<std::size_t>(i % 10);
    const std::vector<double> angles = star_angles(m, random);
    const Wide normal_direction{unit(random), unit(random), unit(random)};
    const Wide e1 = (1 / norm(cross(normal_direction, Wide{0.2L, 1, 0.1L}))) *
                    cross(normal_direction, Wide{0.2L, 1, 0.1L});
    const Wide e2 = (1 / norm(cross(normal_direction, e1))) * cross(normal_direction, e1);
    const Wide center{4 * unit(random), 4 * unit(random), 4 * unit(random)};
    Vertices<T> vertices;
    for (const double angle : angles) {
      const long double radius = 1 + 0.5 * unit(random);
      vertices.push_back(narrow<T>(center + radius * std::cos(angle) * e1 + radius * std::sin(angle) * e2));
    }
    // Within 0.05 of the centre: inside (the star's edges pass at least 0.5 cos(0.45 pi) away).
    const Wide target = center + 0.05L * unit(random) * e1 + 0.05L * unit(random) * e2;
    const Wide dir{unit(random), unit(random), unit(random)};
    const Ray<T> ray{narrow<T>(target - (2 + unit(random)) * dir), narrow<T>(dir)};
    Wide normal{0, 0, 0};
    const Wide v0 = widen(vertices[0]);
    for (std::size_t k = 1; k + 1 < m; ++k) {
      normal = normal + cross(widen(vertices[k]) - v0, widen(vertices[k + 1]) - v0);
    }
    const Wide o = widen(ray.origin), d = widen(ray.dir);
    if (std::abs(dot(normal, d)) < 0.3L * norm(normal) * norm(d)) continue;
    const long double reference = dot(normal, v0 - o) / dot(normal, d);
    const auto hit = intersect(ray, view(vertices), raykit::exact);
    REQUIRE(hit);
    errors.push_back(raykit_test::error_in_ulp(hit->t, reference));
  }
  REQUIRE(errors.size() > 1000);
  const auto summary = raykit_test::summarize(errors);
  WARN("polygon exact t error: worst " << summary.worst << " ulp, median " << summary.median
                                       << " (" << errors.size() << " cases)");
  CHECK(summary.worst <= 2);
}

// A DBL_MAX and a smallest-subnormal vertex make the fan sums' terms overflow (or underflow) in
// Expansion<1>: the exact stage must re-run over UnboundedDouble (exact/fan_sum.hpp), never fall
// back to the Filtered value (an infinite t, or a wrong sign).
TEST_CASE("polygon: exact fan sums beyond double's range", "[special]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double max = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  {
    const Ray<double> ray{{0x1.4e69518p+21, 0x1.e7cc808p+19, 0x1.966ef1ap+21},
                          {-0x1.f55cc0d42p+21, 0x1.97497436p+20, -0x1.0217b04bep+21}, -inf, inf};
    const std::vector<Vec3<double>> vertices{
        {-0x1.412e32p+18, 0x1.49dbf6p+17, 0x1.589984p+17},   {-0x1.1825c64p+21, -0x1.2b6240ap+21, 0x1.0589984p+21},
        {-0x1.404b8c8p+20, 0x1.f276fd8p+19, 0x1.1b13308p+20}, {-0x1.704b8c8p+20, 0x1.c13b7ecp+20, 0x1.4b13308p+20},
        {0x1p+0, 0x1.093b7ecp+20, 0x1.313308p+16},            {max, -0x1.2d89028p+19, -0x1.93b33ep+18},
        {0x1.3da39cp+17, -0x1.036240ap+21, -0x1.33b33ep+18},  {-0x1.6c25c64p+21, -0x1.86c4814p+20, 0x1.5989984p+21},
        {0x1.3f68e7p+19, 0x1.b13b7ecp+20, -0x1.89d99fp+19},   {tiny, -0x1.4f6240ap+21, 0x1.313308p+16}};
    const auto hit = intersect(ray, PolygonView<double>{vertices.data(), vertices.size()}, raykit::exact);
    if (hit) CHECK(std::isfinite(hit->t));
    CHECK_FALSE(hit);
  }
  {
    // planar (the oracle's own test): an interior hit at t = 1 exactly
    const Ray<double> ray{{-0x1.971e1c6p+3, -0x1.f8ee814p+2, -0x1.d5d1c72p+3},
                          {0x1.9fa06ff32p+3, 0x1.b09d3019cp+2, 0x1.19a0f8e0cp+2}, -inf, inf};
    const std::vector<Vec3<double>> vertices{
        {0x1.62b523p+2, -0x1.9a01cdp+2, 0x1.2c01766p+3},     {0x1.aab523p+2, -0x1.e201cdp+2, 0x1.5005d98p+1},
        {0x1.5ab523p+2, -0x1.9201cdp+2, -max},               {-0x1.2a56e8p-1, -0x1.201cdp-2, -tiny},
        {0x1.55a918p-1, -0x1.880734p+0, -0x1.dffd134p+2},    {0x1.356a46p+1, -0x1.a4039ap+1, 0x1.e00bb3p+0},
        {-0x1.16a56e8p+3, 0x1.f5fe33p+2, 0x1.802eccp-2},     {-0x1.152b74p+0, 0x1.bfc66p-3, 0x1.6802eccp+2},
        {0x1.15a918p-1, -0x1.680734p+0, -0x1.7ff44dp+0}};
    const auto hit = intersect(ray, PolygonView<double>{vertices.data(), vertices.size()}, raykit::exact);
    REQUIRE(hit);
    CHECK(hit->t == 1);
  }
}
