// Tests of include/raykit/polygon.hpp and polygon/types.hpp: Newell's normal, the polygon's
// plane, the default method, what the fast methods share (worked examples, degenerate polygons,
// invalid rays and closed bounds), and the plane hit's t accuracy against its documented bound.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "polygon/polygon_cases.hpp"
#include "raykit/polygon.hpp"
#include "support/ulp.hpp"

using raykit::intersect;
using namespace raykit_test::polygon_cases;  // with raykit::PolygonView, Ray and Vec3

namespace {

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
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

// The t error bound of detail::hit_plane_in_projection (polygon/types.hpp;
// docs/proofs/polygon-plane-hit.md#t-error-bound), evaluated wide for one case.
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

// ---------------------------------------------------------------------------------------------
// [special]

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
  // Recorded for the README's accuracy table.
  WARN("t error vs long double: worst " << summary.worst << " ulp, median " << summary.median
                                        << " ulp, worst error/bound " << static_cast<double>(worst_bound_ratio));
  CHECK(worst_bound_ratio <= 1);
}
