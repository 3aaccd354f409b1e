#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "raykit/polygon.hpp"
#include "support/ulp.hpp"

using raykit::intersect;
using raykit::PolygonView;
using raykit::Ray;
using raykit::Vec3;

namespace {

constexpr double pi = 3.141592653589793;

template <class T>
using Vertices = std::vector<Vec3<T>>;
using Outline = std::vector<std::pair<double, double>>;  // 2-D vertices, dyadic in the tests

template <class T>
PolygonView<T> view(const Vertices<T>& vertices) {
  return {vertices.data(), vertices.size()};
}

template <class T>
Vertices<T> reversed(Vertices<T> vertices) {
  std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

// The outline in a coordinate plane: `dropped` is the axis the polygon is perpendicular to, at
// height `level`, and (a, b) land on the two other axes in cyclic order, so the dominant
// projection maps them back to (a, b) exactly.
template <class T>
Vec3<T> embed(double a, double b, std::size_t dropped, double level = 0) {
  const T u = static_cast<T>(a), v = static_cast<T>(b), w = static_cast<T>(level);
  if (dropped == 0) return {w, u, v};
  if (dropped == 1) return {v, w, u};
  return {u, v, w};
}
template <class T>
Vertices<T> embed(const Outline& outline, std::size_t dropped = 2, double level = 0) {
  Vertices<T> vertices;
  for (const auto& [a, b] : outline) vertices.push_back(embed<T>(a, b, dropped, level));
  return vertices;
}

// The ray that comes down the dropped axis onto (a, b) from one unit above the plane at
// `level`: the hit point's kept coordinates are (a, b) exactly whatever t rounds to.
template <class T>
Ray<T> ray_onto(double a, double b, std::size_t dropped = 2, double level = 0) {
  Vec3<T> origin = embed<T>(a, b, dropped, level + 1);
  return {origin, embed<T>(0, 0, dropped, -1)};
}

template <class T, class Method>
bool hits(const Ray<T>& ray, const Vertices<T>& vertices, Method method) {
  return intersect(ray, view(vertices), method).has_value();
}

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// The polygons of the worked examples, in the z = 0 plane unless said.
const Outline square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
const Outline pentagon{{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}};
const Outline l_shape{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
const Outline four_point_star{{0, -4}, {1, -1}, {4, 0}, {1, 1}, {0, 4}, {-1, 1}, {-4, 0}, {-1, -1}};
// Asymmetric bow-tie: (0,0)-(4,4) crosses (4,0)-(0,2) at (4/3, 4/3); the left lobe (area 4/3,
// counter-clockwise) and the right lobe (area 16/3, clockwise) do not cancel.
const Outline bow_tie{{0, 0}, {4, 4}, {4, 0}, {0, 2}};
// Symmetric bow-tie: its lobes cancel exactly, so its Newell normal is zero.
const Outline symmetric_bow_tie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
// Pentagram: every second vertex of the convex pentagon (0,10), (10,3), (6,-8), (-6,-8),
// (-10,3). Its tips wind once, its central pentagon twice.
const Outline pentagram{{0, 10}, {6, -8}, {-10, 3}, {10, 3}, {-6, -8}};

// Sorted random angles whose gaps (the wrap-around included) are all below 0.9 pi: the
// polygon through them at any positive radii is star-shaped about the centre, hence simple.
// (A gap above pi would let the edge across it pass the centre on the wrong side and cross
// another edge.)
std::vector<double> star_angles(std::size_t count, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> angles(count);
  for (;;) {
    for (double& angle : angles) angle = 2 * pi * unit(random);
    std::sort(angles.begin(), angles.end());
    double widest = angles.front() + 2 * pi - angles.back();
    for (std::size_t i = 1; i < count; ++i) widest = std::max(widest, angles[i] - angles[i - 1]);
    if (widest < 0.9 * pi) return angles;
  }
}

// --- long double reference ------------------------------------------------------------------

struct Wide {
  long double x, y, z;
};
Wide operator+(Wide a, Wide b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Wide operator-(Wide a, Wide b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Wide operator*(long double s, Wide a) { return {s * a.x, s * a.y, s * a.z}; }
long double dot(Wide a, Wide b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Wide cross(Wide a, Wide b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
long double norm(Wide a) { return std::sqrt(dot(a, a)); }
long double component(Wide a, std::size_t axis) { return axis == 0 ? a.x : (axis == 1 ? a.y : a.z); }
template <class T>
Wide widen(const Vec3<T>& v) {
  return {v.x, v.y, v.z};
}
template <class T>
Vec3<T> narrow(Wide v) {
  return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}

// The plane the library means, computed wide: Newell's normal and the centroid of the given
// (already rounded) vertices.
struct WidePlane {
  Wide normal, centroid;
};
template <class T>
WidePlane wide_plane(const Vertices<T>& vertices) {
  const std::size_t n = vertices.size();
  Wide normal{0, 0, 0}, sum{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const Wide a = widen(vertices[i]), b = widen(vertices[(i + 1) % n]);
    normal = normal + cross(a, b);  // sum of v_i x v_j is Newell's normal
    sum = sum + a;
  }
  return {normal, (1.0L / n) * sum};
}

std::size_t wide_dominant_axis(Wide n) {
  const long double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

// The classic crossings test with the x-intersection division (a different formula from the
// library's), on the dominant projection of the wide plane.
template <class T>
bool wide_even_odd(const Vertices<T>& vertices, std::size_t dropped, Wide point) {
  const std::size_t u = (dropped + 1) % 3, v = (dropped + 2) % 3;
  const long double px = component(point, u), py = component(point, v);
  bool inside = false;
  for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const Wide a = widen(vertices[i]), b = widen(vertices[j]);
    const long double ay = component(a, v), by = component(b, v);
    if ((ay > py) != (by > py)) {
      const long double ax = component(a, u), bx = component(b, u);
      if (px < ax + (py - ay) * (bx - ax) / (by - ay)) inside = !inside;
    }
  }
  return inside;
}

long double distance_to_segment(Wide p, Wide a, Wide b) {
  const Wide ab = b - a;
  const long double length2 = dot(ab, ab);
  long double s = length2 > 0 ? dot(p - a, ab) / length2 : 0;
  s = std::clamp(s, 0.0L, 1.0L);
  return norm(p - (a + s * ab));
}

template <class T>
long double distance_to_boundary(const Vertices<T>& vertices, Wide point) {
  long double nearest = std::numeric_limits<long double>::infinity();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    nearest = std::min(nearest, distance_to_segment(point, widen(vertices[i]),
                                                    widen(vertices[(i + 1) % vertices.size()])));
  }
  return nearest;
}

// The t error bound documented in polygon.hpp ("Accuracy"), evaluated wide for one case.
template <class T>
long double documented_t_bound(const Vertices<T>& vertices, const Ray<T>& ray, long double t) {
  const long double u = std::numeric_limits<T>::epsilon() / 2;
  const WidePlane plane = wide_plane(vertices);
  const std::size_t m = vertices.size();
  const Wide origin = widen(ray.origin), dir = widen(ray.dir), first = widen(vertices[0]);
  long double reach = 0, newell_sum = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Wide a = widen(vertices[i]), b = widen(vertices[(i + 1) % m]);
    reach = std::max(reach, norm(a - first));
    newell_sum += norm(a - b) * (norm(a - first) + norm(b - first));
  }
  const long double newell_condition = (m + 4) * newell_sum / norm(plane.normal);
  const long double cosine = std::abs(dot(plane.normal, dir)) / norm(plane.normal);
  const Wide point = origin + t * dir;
  return u * (5 * (norm(origin) + norm(plane.centroid)) + 4 * std::abs(t) * norm(dir) +
              (m + 1) * reach + newell_condition * norm(point - plane.centroid)) /
             cosine +
         u * std::abs(t);
}

template <class T>
long double wide_t(const Vertices<T>& vertices, const Ray<T>& ray) {
  const WidePlane plane = wide_plane(vertices);
  return -dot(plane.normal, widen(ray.origin) - plane.centroid) / dot(plane.normal, widen(ray.dir));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [unit]

TEMPLATE_TEST_CASE("polygon: Newell normal is twice the vector area", "[unit]", float, double) {
  using T = TestType;
  const auto square_vertices = embed<T>(square);
  // Counter-clockwise 4 x 4 square: n = (0, 0, 2 * 16).
  CHECK(raykit::newell_normal(view(square_vertices)) == Vec3<T>{0, 0, 32});
  const auto clockwise = reversed(square_vertices);
  CHECK(raykit::newell_normal(view(clockwise)) == Vec3<T>{0, 0, -32});
  // The L-shape has area 16 - 4 = 12; a cross product at its reflex corner (2,2) would point
  // the other way: (2,4)-(2,2) x (4,2)-(2,2) = (0,2,0) x (2,0,0) = (0,0,-4).
  const auto l_vertices = embed<T>(l_shape);
  CHECK(raykit::newell_normal(view(l_vertices)) == Vec3<T>{0, 0, 24});
  // The same L in the x = 5 plane: the normal follows the cyclic (y, z) embedding, +x.
  const auto l_vertical = embed<T>(l_shape, 0, 5);
  CHECK(raykit::newell_normal(view(l_vertical)) == Vec3<T>{24, 0, 0});
  // Parallelogram in the plane 4x + y + 2z = 8 with sides 2u, 2v, u = (-1,0,2), v = (0,2,-1):
  // n = 2 * (2u x 2v) = 8 (u x v) = 8 (-4, -1, -2).
  const Vertices<T> parallelogram{{2, 0, 0}, {0, 0, 4}, {0, 4, 2}, {2, 4, -2}};
  CHECK(raykit::newell_normal(view(parallelogram)) == Vec3<T>{-32, -8, -16});
  // Its plane: through the centroid (1, 2, 1), d = -n·c = 32 + 16 + 16 = 64.
  const auto plane = raykit::polygon_plane(view(parallelogram));
  REQUIRE(plane);
  CHECK(plane->normal == Vec3<T>{-32, -8, -16});
  CHECK(plane->d == 64);
  // Degenerate: fewer than three vertices, collinear vertices, null pointer.
  CHECK(raykit::is_zero(raykit::newell_normal(PolygonView<T>{square_vertices.data(), 2})));
  CHECK(raykit::is_zero(raykit::newell_normal(PolygonView<T>{nullptr, 4})));
  const Vertices<T> collinear{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}};
  CHECK(raykit::is_zero(raykit::newell_normal(view(collinear))));
  CHECK_FALSE(raykit::polygon_plane(view(collinear)));
}

TEMPLATE_TEST_CASE("polygon: worked examples, both methods, both windings", "[unit]", float,
                   double) {
  using T = TestType;
  const auto check_both = [](const Vertices<T>& vertices, const Ray<T>& ray,
                             std::optional<double> expected_t) {
    for (const Vertices<T>& winding : {vertices, reversed(vertices)}) {
      const auto by_crossings = intersect(ray, view(winding), raykit::projected);
      const auto by_ears = intersect(ray, view(winding), raykit::triangulated);
      const auto by_default = intersect(ray, view(winding));
      REQUIRE(by_crossings.has_value() == expected_t.has_value());
      REQUIRE(by_ears.has_value() == expected_t.has_value());
      REQUIRE(by_default.has_value() == expected_t.has_value());
      if (expected_t) {
        CHECK(by_crossings->t == static_cast<T>(*expected_t));
        CHECK(by_ears->t == static_cast<T>(*expected_t));
        CHECK(by_default->t == static_cast<T>(*expected_t));
      }
    }
  };
  SECTION("convex square: straight down, unnormalised, oblique, outside, behind") {
    const auto vertices = embed<T>(square);
    // n = (0,0,32), centroid (2,2,0), d = 0: t = -(32*2 + 0)/(32*-1) = 2.
    check_both(vertices, Ray<T>{{1, 1, 2}, {0, 0, -1}}, 2.0);
    // Direction (0,0,-4): t = -(64)/(-128) = 0.5, in units of dir.
    check_both(vertices, Ray<T>{{1, 1, 2}, {0, 0, -4}}, 0.5);
    // From (3,-1,4) along (-1,1,-2): t = -(128)/(-64) = 2, point (1, 1, 0).
    check_both(vertices, Ray<T>{{3, -1, 4}, {-1, 1, -2}}, 2.0);
    // Through (5, 2, 0): on the plane, outside the square.
    check_both(vertices, Ray<T>{{5, 2, 2}, {0, 0, -1}}, std::nullopt);
    // From below, pointing away: the plane is at t = -2 < tmin.
    check_both(vertices, Ray<T>{{1, 1, -2}, {0, 0, -1}}, std::nullopt);
  }
  SECTION("convex pentagon in z = 1") {
    const auto vertices = embed<T>(pentagon, 2, 1);
    // Shoelace area 21: n = (0,0,42), centroid z = 1, d = -42; from (x, y, 3) down:
    // t = -(126 - 42)/(-42) = 2.
    check_both(vertices, Ray<T>{{2, 2, 3}, {0, 0, -1}}, 2.0);
    check_both(vertices, Ray<T>{{T(4.5), 3, 3}, {0, 0, -1}}, 2.0);  // near the (4,0)-(5,3) edge
    // Above the edge (5,3)-(2,5), whose height at x = 4.5 is 3 + 1/3.
    check_both(vertices, Ray<T>{{T(4.5), 4, 3}, {0, 0, -1}}, std::nullopt);
    // Left of the edge (-1,3)-(0,0), which passes x = -1/6 at y = 0.5.
    check_both(vertices, Ray<T>{{T(-0.75), T(0.5), 3}, {0, 0, -1}}, std::nullopt);
  }
  SECTION("concave L-shape: the notch misses, the arms hit") {
    const auto vertices = embed<T>(l_shape);
    check_both(vertices, ray_onto<T>(3, 3), std::nullopt);  // the notch [2,4] x [2,4]
    check_both(vertices, ray_onto<T>(1, 3), 1.0);           // upper arm
    check_both(vertices, ray_onto<T>(3, 1), 1.0);           // right arm
    check_both(vertices, ray_onto<T>(1, 1), 1.0);           // corner
    check_both(vertices, ray_onto<T>(T(2.5), T(2.5)), std::nullopt);
  }
  SECTION("concave four-pointed star") {
    const auto vertices = embed<T>(four_point_star);
    check_both(vertices, ray_onto<T>(2, 2), std::nullopt);  // between the right and top arms
    check_both(vertices, ray_onto<T>(-2, -2), std::nullopt);
    // The right arm spans y in [-0.5, 0.5] at x = 2.5; the top arm x in [-1/3, 1/3] at y = 3.
    check_both(vertices, ray_onto<T>(T(2.5), 0), 1.0);
    check_both(vertices, ray_onto<T>(0, 3), 1.0);
    check_both(vertices, ray_onto<T>(T(0.5), T(-0.5)), 1.0);  // the core
    check_both(vertices, ray_onto<T>(0, 0), 1.0);
  }
  SECTION("non-axis-aligned plane 4x + y + 2z = 8 (projected to (y, z))") {
    const Vertices<T> parallelogram{{2, 0, 0}, {0, 0, 4}, {0, 4, 2}, {2, 4, -2}};
    // Target q = c + u/2 + v/4 = (0.5, 2.5, 1.75) in the plane; a ray with origin q - dir has
    // n·(o - c) = -n·dir exactly (small dyadics), so t = 1 and the point is q.
    const Vec3<T> inside{T(0.5), T(2.5), T(1.75)};
    for (const Vec3<T> dir : {Vec3<T>{-4, -1, -2}, Vec3<T>{-3, -2, -1}, Vec3<T>{T(-0.5), 1, -4}}) {
      check_both(parallelogram, Ray<T>{inside - dir, dir}, 1.0);
    }
    // c + 1.5u = (-0.5, 2, 4): in the plane, beyond the edge (0,0,4)-(0,4,2).
    const Vec3<T> outside{T(-0.5), 2, 4};
    check_both(parallelogram, Ray<T>{outside - Vec3<T>{-4, -1, -2}, {-4, -1, -2}}, std::nullopt);
  }
}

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

// ---------------------------------------------------------------------------------------------
// [special]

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

TEMPLATE_TEST_CASE("polygon: degenerate polygons never hit", "[special]", float, double) {
  using T = TestType;
  const auto misses = [](const PolygonView<T>& polygon) {
    const Ray<T> ray{{1, 1, 2}, {0, 0, -1}};
    return !intersect(ray, polygon, raykit::projected) &&
           !intersect(ray, polygon, raykit::triangulated) && !intersect(ray, polygon);
  };
  const auto vertices = embed<T>(square);
  REQUIRE_FALSE(misses(view(vertices)));  // the same ray hits the intact square
  CHECK(misses(PolygonView<T>{vertices.data(), 0}));
  CHECK(misses(PolygonView<T>{vertices.data(), 1}));
  CHECK(misses(PolygonView<T>{vertices.data(), 2}));
  CHECK(misses(PolygonView<T>{nullptr, 4}));
  const Vertices<T> collinear{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 3, 0}};
  CHECK(misses(view(collinear)));
  const Vertices<T> coincident(5, Vec3<T>{1, 1, 0});
  CHECK(misses(view(coincident)));
  const Vertices<T> repeated_edge{{0, 0, 0}, {4, 0, 0}, {4, 0, 0}};
  CHECK(misses(view(repeated_edge)));
  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()}) {
    for (std::size_t corner = 0; corner < 4; ++corner) {
      auto broken = vertices;
      broken[corner].z = bad;
      CHECK(misses(view(broken)));
      broken = vertices;
      broken[corner].x = bad;
      CHECK(misses(view(broken)));
    }
  }
  // Coordinates whose Newell products overflow: the normal is not finite, a miss, not garbage.
  const T huge = std::numeric_limits<T>::max() / 2;
  const Vertices<T> enormous{{-huge, -huge, 0}, {huge, -huge, 0}, {huge, huge, 0}, {-huge, huge, 0}};
  CHECK(misses(view(enormous)));
}

TEMPLATE_TEST_CASE("polygon: rays that never hit, and closed t bounds", "[special]", float, double) {
  using T = TestType;
  const auto vertices = embed<T>(square);
  const auto both_miss = [&](const Ray<T>& ray) {
    return !hits(ray, vertices, raykit::projected) && !hits(ray, vertices, raykit::triangulated);
  };
  const auto both_hit = [&](const Ray<T>& ray) {
    return hits(ray, vertices, raykit::projected) && hits(ray, vertices, raykit::triangulated);
  };
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  REQUIRE(both_hit(Ray<T>{{1, 1, 2}, {0, 0, -1}}));
  SECTION("invalid rays") {
    CHECK(both_miss(Ray<T>{{nan, 1, 2}, {0, 0, -1}}));
    CHECK(both_miss(Ray<T>{{1, 1, inf}, {0, 0, -1}}));
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, 0, -inf}}));
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, nan, -1}}));
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, 0, 0}}));
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, 0, -1}, 3, 1}));    // tmin > tmax
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, 0, -1}, nan, 5}));  // NaN bound
    CHECK(both_miss(Ray<T>{{1, 1, 2}, {0, 0, -1}, 0, nan}));
    CHECK(both_hit(Ray<T>{{1, 1, 2}, {0, 0, -1}, T(-0.0)}));  // tmin = -0 is ordinary
  }
  SECTION("parallel to the plane, and lying in it") {
    CHECK(both_miss(Ray<T>{{-1, 2, 1}, {1, 0, 0}}));
    CHECK(both_miss(Ray<T>{{-1, 2, 0}, {1, 0, 0}}));  // crosses the square inside its plane
    CHECK(both_miss(Ray<T>{{2, 2, 0}, {1, 1, 0}}));   // starts inside it
  }
  SECTION("closed bounds: t == tmax and t == tmin hit, one ulp outside misses") {
    const Vec3<T> origin{1, 1, 2}, dir{0, 0, -1};  // t = 2
    CHECK(both_hit(Ray<T>{origin, dir, 0, 2}));
    CHECK(both_hit(Ray<T>{origin, dir, 2, 2}));
    CHECK(both_hit(Ray<T>{origin, dir, 2, inf}));
    CHECK(both_miss(Ray<T>{origin, dir, 0, std::nextafter(T(2), T(0))}));
    CHECK(both_miss(Ray<T>{origin, dir, std::nextafter(T(2), T(3)), inf}));
    CHECK(both_miss(Ray<T>{{1, 1, -2}, {0, 0, -1}}));                  // behind: t = -2
    CHECK(both_hit(Ray<T>{{1, 1, -2}, {0, 0, -1}, -inf, inf}));         // a line finds it
  }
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

// ---------------------------------------------------------------------------------------------
// [accuracy]: seeded random simple polygons in oblique planes

TEMPLATE_TEST_CASE("polygon: projected and triangulated agree on random polygons; t accuracy",
                   "[accuracy]", float, double) {
  using T = TestType;
  static_assert(std::numeric_limits<long double>::digits >= 64, "the reference needs long double");
  std::mt19937_64 random(0x5eed'9017'9017ULL);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> gaussian(0, 1);
  const auto random_unit_vector = [&] {
    const Wide w{gaussian(random), gaussian(random), gaussian(random)};
    return (1 / norm(w)) * w;
  };

  constexpr int cases = 20000;
  int hit_count = 0, miss_count = 0, vertex_checks = 0;
  std::vector<double> t_errors_ulp;
  long double worst_bound_ratio = 0;
  for (int c = 0; c < cases; ++c) {
    const std::size_t count = 4 + static_cast<std::size_t>(unit(random) * 29);  // 4..32
    const bool convex = unit(random) < 0.25;
    const bool axis_aligned = c % 8 == 0;  // exact hit points: the boundary checks below
    const double size = 0.5 + 3.5 * unit(random);
    // The polygon's plane: a random orthonormal frame (or a coordinate plane) and centre.
    const Wide centre{8 * unit(random) - 4, 8 * unit(random) - 4, 8 * unit(random) - 4};
    Wide normal = random_unit_vector(), e1{}, e2{};
    if (axis_aligned) normal = {0, 0, 1};
    const Wide helper = std::abs(normal.x) < 0.5L ? Wide{1, 0, 0} : Wide{0, 1, 0};
    e1 = cross(normal, helper);
    e1 = (1 / norm(e1)) * e1;
    e2 = cross(normal, e1);
    // Star-shaped outline: sorted random angles, radius `size` (convex) or 0.25..1 of it.
    // Simple by construction (star_angles), so triangulated really triangulates.
    const std::vector<double> angles = star_angles(count, random);
    Vertices<T> vertices;
    for (const double angle : angles) {
      const double radius = size * (convex ? 1 : 0.25 + 0.75 * unit(random));
      const long double a = radius * std::cos(angle), b = radius * std::sin(angle);
      Wide vertex = centre + a * e1 + b * e2;
      if (axis_aligned) vertex.z = static_cast<T>(centre.z);
      vertices.push_back(narrow<T>(vertex));
    }
    const WidePlane plane = wide_plane(vertices);
    long double reach = 0;
    for (const auto& v : vertices) reach = std::max(reach, norm(widen(v) - plane.centroid));

    // A ray aimed at a random point of the disc, from 0.5..4 sizes away at a slant whose
    // cosine with the normal is at least 0.3, with a direction length of 0.25..4.
    Ray<T> ray{};
    long double t_reference = 0;
    bool expected = false;
    for (int attempt = 0;; ++attempt) {
      REQUIRE(attempt < 1000);
      const double radius = size * std::sqrt(unit(random)), angle = 2 * pi * unit(random);
      const Wide target = plane.centroid + (radius * std::cos(angle)) * e1 + (radius * std::sin(angle)) * e2;
      Wide away = random_unit_vector();
      if (std::abs(dot(away, normal)) < 0.3L) continue;
      if (axis_aligned) away = {0, 0, 1};
      const Wide origin = target + (size * (0.5 + 3.5 * unit(random))) * away;
      const long double scale = 0.25 + 3.75 * unit(random);
      ray = Ray<T>{narrow<T>(origin), narrow<T>(scale * (target - origin))};
      if (axis_aligned) ray.dir = Vec3<T>{0, 0, static_cast<T>(scale * (target.z - origin.z))};
      t_reference = wide_t(vertices, ray);
      const Wide point = widen(ray.origin) + t_reference * widen(ray.dir);
      if (distance_to_boundary(vertices, point) <= 1e-3L * reach) continue;
      expected = wide_even_odd(vertices, wide_dominant_axis(plane.normal), point);
      break;
    }

    const auto by_crossings = intersect(ray, view(vertices), raykit::projected);
    const auto by_ears = intersect(ray, view(vertices), raykit::triangulated);
    INFO("case " << c << ", " << count << " vertices");
    REQUIRE(by_crossings.has_value() == by_ears.has_value());
    REQUIRE(by_crossings.has_value() == expected);
    if (by_crossings) {
      ++hit_count;
      REQUIRE(same_bits(by_crossings->t, by_ears->t));
      const long double error = std::abs(static_cast<long double>(by_crossings->t) - t_reference);
      const long double bound = documented_t_bound(vertices, ray, t_reference);
      REQUIRE(error <= bound);
      worst_bound_ratio = std::max(worst_bound_ratio, error / bound);
      t_errors_ulp.push_back(raykit_test::error_in_ulp(by_crossings->t, t_reference));
    } else {
      ++miss_count;
    }
    if (axis_aligned) {
      // The rightmost vertex (largest u = x): outside by the half-open rule, inside a closed
      // ear or fan triangle. Tells that the triangulation itself decided these polygons.
      std::size_t right = 0;
      for (std::size_t i = 1; i < count; ++i) {
        if (vertices[i].x > vertices[right].x) right = i;
      }
      const Ray<T> at_vertex{{vertices[right].x, vertices[right].y, vertices[right].z + 1}, {0, 0, -1}};
      CHECK(intersect(at_vertex, view(vertices), raykit::triangulated));
      CHECK_FALSE(intersect(at_vertex, view(vertices), raykit::projected));
      ++vertex_checks;
    }
  }
  CHECK(hit_count > cases / 5);
  CHECK(miss_count > cases / 5);
  CHECK(vertex_checks == cases / 8);
  const auto summary = raykit_test::summarize(t_errors_ulp);
  // Recorded for the README's accuracy table (see polygon.hpp, "Accuracy").
  WARN("t error vs long double: worst " << summary.worst << " ulp, median " << summary.median
                                        << " ulp, worst error/bound " << static_cast<double>(worst_bound_ratio));
  CHECK(worst_bound_ratio <= 1);
}

// ---------------------------------------------------------------------------------------------
// exact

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

// fuzz_polygon / fuzz_oracle findings: a DBL_MAX and a smallest-subnormal vertex make the fan
// sums' terms overflow (or underflow) in Expansion<1>. The exact stage used to fall back to the
// Filtered value (inf: t = -inf returned as a hit; a wrong sign: a miss where the oracle hits);
// it now re-runs over UnboundedDouble as sign_of does, into a wide accumulator.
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
