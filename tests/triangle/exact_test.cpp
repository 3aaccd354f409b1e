// Tests for include/raykit/triangle/exact.hpp: classify, the exact method (and exact_half_open
// where the two share a worked example), has_zero_area, t and barycentrics, decide and finalize.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <vector>
#include <type_traits>

#include "support/oracle_families.hpp"
#include "support/oracle_suite.hpp"
#include "support/rational.hpp"
#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

TEMPLATE_TEST_CASE("triangle: classify worked examples", "[unit]", float, double) {
  using T = TestType;
  using R = TriangleRelation;
  const Triangle<T> tri = example_triangle<T>();  // (0,0,0), (4,0,0), (0,4,0)
  const T inf = std::numeric_limits<T>::infinity();
  const Vec3<T> down{0, 0, -1};
  check_relation(Ray<T>{{1, 1, 5}, down}, tri, R::interior);
  check_relation(Ray<T>{{1, 1, -5}, {0, 0, 1}}, tri, R::interior);  // from the back
  check_relation(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri, R::interior);  // oblique, at (2, 1, 0)
  // Edge midpoints and vertices, from both sides.
  for (const T z : {T(5), T(-5)}) {
    const Vec3<T> dir{0, 0, -z};
    check_relation(Ray<T>{{2, 0, z}, dir}, tri, R::edge);
    check_relation(Ray<T>{{2, 2, z}, dir}, tri, R::edge);
    check_relation(Ray<T>{{0, 2, z}, dir}, tri, R::edge);
    check_relation(Ray<T>{{0, 0, z}, dir}, tri, R::vertex);
    check_relation(Ray<T>{{4, 0, z}, dir}, tri, R::vertex);
    check_relation(Ray<T>{{0, 4, z}, dir}, tri, R::vertex);
  }
  // Misses: beyond bc, just beyond ab, behind the origin.
  check_relation(Ray<T>{{3, 3, 5}, down}, tri, R::miss);
  check_relation(Ray<T>{{2, T(-1) / 1024, 5}, down}, tri, R::miss);
  check_relation(Ray<T>{{1, 1, -5}, down}, tri, R::miss);
  check_relation(Ray<T>{{1, 1, -5}, down, -inf, inf}, tri, R::interior);
  // The bounds are closed and decided exactly.
  check_relation(Ray<T>{{1, 1, 5}, down, 5, inf}, tri, R::interior);
  check_relation(Ray<T>{{1, 1, 5}, down, 0, 5}, tri, R::interior);
  check_relation(Ray<T>{{1, 1, 5}, down, 5, 5}, tri, R::interior);
  check_relation(Ray<T>{{1, 1, 5}, down, next_up(T(5)), inf}, tri, R::miss);
  check_relation(Ray<T>{{1, 1, 5}, down, 0, next_down(T(5))}, tri, R::miss);
  // In the plane z = 0: through the interior, starting inside, along an edge, touching a
  // vertex only, and missing; a segment that stops short or reaches the triangle exactly.
  check_relation(Ray<T>{{-1, 1, 0}, {1, 0, 0}}, tri, R::coplanar);
  check_relation(Ray<T>{{1, 1, 0}, {1, 0, 0}}, tri, R::coplanar);
  check_relation(Ray<T>{{-2, 0, 0}, {1, 0, 0}}, tri, R::coplanar);
  check_relation(Ray<T>{{-1, 3, 0}, {1, 1, 0}}, tri, R::coplanar);
  check_relation(Ray<T>{{-1, 5, 0}, {1, 0, 0}}, tri, R::miss);
  check_relation(Ray<T>{{-1, 1, 0}, {-1, 0, 0}}, tri, R::miss);
  check_relation(Ray<T>{{-4, 1, 0}, {1, 0, 0}, 0, next_down(T(4))}, tri, R::miss);
  check_relation(Ray<T>{{-4, 1, 0}, {1, 0, 0}, 0, 4}, tri, R::coplanar);
  // Parallel off the plane, a degenerate triangle, an invalid ray.
  check_relation(Ray<T>{{1, 1, 1}, {1, 0, 0}, -inf, inf}, tri, R::miss);
  check_relation(Ray<T>{{1, 1, 5}, down}, Triangle<T>{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}, R::miss);
  check_relation(Ray<T>{{1, 1, 5}, {0, 0, 0}}, tri, R::miss);
  static_assert(noexcept(raykit::classify(Ray<T>{}, Triangle<T>{})));
}

TEMPLATE_TEST_CASE("triangle: exact methods on the worked examples", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T inf = std::numeric_limits<T>::infinity();
  const Vec3<T> down{0, 0, -1};
  for_each_exact_method([&](auto method, const char* name) {
    INFO(name);
    // Interior hits: the same exact values as the fast methods' worked examples.
    check_exact_hit(Ray<T>{{1, 1, 5}, down}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, 1}}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, -5}, down, -inf, inf}, tri, method, T(-5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, down, T(-0.0), inf}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -2}}, tri, method, T(2.5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -0.25}}, tri, method, T(20), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri, method, T(1), {0.25, 0.5, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 4}, {2, 0, -8}}, tri, method, T(0.5), {0.25, 0.5, 0.25});
    // A non-dyadic t and barycentrics, correctly rounded: from (1, 1, 1) along (1, 1, -3) the
    // ray meets z = 0 at t = 1/3 in (4/3, 4/3) = 1/3 a + 1/3 b + 1/3 c.
    const T third = T(1) / 3;
    check_exact_hit(Ray<T>{{1, 1, 1}, {1, 1, -3}}, tri, method, third, {third, third, third});
    check_miss(Ray<T>{{3, 3, 5}, down}, tri, method);
    check_miss(Ray<T>{{2, T(-1) / 1024, 5}, down}, tri, method);
    check_miss(Ray<T>{{1, 1, -5}, down}, tri, method);
    check_miss(Ray<T>{{1, 1, 5}, down, next_up(T(5)), inf}, tri, method);
    check_miss(Ray<T>{{1, 1, 5}, down, 0, next_down(T(5))}, tri, method);
    // A ray starting on the triangle hits at t = 0 (closed bounds).
    check_exact_hit(Ray<T>{{1, 1, 0}, down}, tri, method, T(0), {0.5, 0.25, 0.25});
  });
  // exact: the closed triangle (the rays of the fast methods' edge and vertex examples).
  for (const T z : {T(5), T(-5)}) {
    const Vec3<T> dir{0, 0, z > 0 ? T(-1) : T(1)};
    check_exact_hit(Ray<T>{{2, 0, z}, dir}, tri, raykit::exact, T(5), {0.5, 0.5, 0});
    check_exact_hit(Ray<T>{{2, 2, z}, dir}, tri, raykit::exact, T(5), {0, 0.5, 0.5});
    check_exact_hit(Ray<T>{{0, 2, z}, dir}, tri, raykit::exact, T(5), {0.5, 0, 0.5});
    check_exact_hit(Ray<T>{{0, 0, z}, dir}, tri, raykit::exact, T(5), {1, 0, 0});
    check_exact_hit(Ray<T>{{4, 0, z}, dir}, tri, raykit::exact, T(5), {0, 1, 0});
    check_exact_hit(Ray<T>{{0, 4, z}, dir}, tri, raykit::exact, T(5), {0, 0, 1});
  }
  // exact_half_open: the perturbed ray crosses z = 0 at (x + eps, y + eps^2) (to first order,
  // whatever the ray's z direction), so a boundary point is owned iff that shifted point is
  // inside: (2, 0), (0, 2), (0, 0) are; (2, 2), (4, 0), (0, 4) (on x + y = 4) are not. Every
  // vertex order agrees, and the hits keep exact's values.
  for (const T z : {T(5), T(-5)}) {
    const Vec3<T> dir{0, 0, z > 0 ? T(-1) : T(1)};
    check_exact_hit(Ray<T>{{2, 0, z}, dir}, tri, raykit::exact_half_open, T(5), {0.5, 0.5, 0});
    check_exact_hit(Ray<T>{{0, 2, z}, dir}, tri, raykit::exact_half_open, T(5), {0.5, 0, 0.5});
    check_exact_hit(Ray<T>{{0, 0, z}, dir}, tri, raykit::exact_half_open, T(5), {1, 0, 0});
    check_miss(Ray<T>{{2, 2, z}, dir}, tri, raykit::exact_half_open);
    check_miss(Ray<T>{{4, 0, z}, dir}, tri, raykit::exact_half_open);
    check_miss(Ray<T>{{0, 4, z}, dir}, tri, raykit::exact_half_open);
  }
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{}, raykit::exact)));
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{}, raykit::exact_half_open)));
}

TEMPLATE_TEST_CASE("triangle: exact coplanar overlaps return their smallest t", "[special]", float,
                   double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T inf = std::numeric_limits<T>::infinity();
  const Vec3<T> x{1, 0, 0};
  struct Example {
    Ray<T> ray;
    T t;
    std::array<T, 3> weights;
  };
  const std::vector<Example> hits{
      // Entering through ca at (0, 1): 3/4 a + 1/4 c.
      {{{-1, 1, 0}, x}, 1, {0.75, 0, 0.25}},
      {{{-1, 1, 0}, {4, 0, 0}}, 0.25, {0.75, 0, 0.25}},
      // Starting inside: t = tmin, the barycentrics of the origin.
      {{{1, 1, 0}, x}, 0, {0.5, 0.25, 0.25}},
      {{{-1, 1, 0}, x, 2, 3}, 2, {0.5, 0.25, 0.25}},
      {{{-1, 1, 0}, x, 2, 2}, 2, {0.5, 0.25, 0.25}},
      // A line through the interior: the first point is where it enters.
      {{{1, 1, 0}, x, -inf, inf}, -1, {0.75, 0, 0.25}},
      {{{-1, 1, 0}, {-1, 0, 0}, -inf, inf}, -4, {0, 0.75, 0.25}},
      // Along the edge ab from outside: enters at the vertex a; along ba from beyond b.
      {{{-2, 0, 0}, x}, 2, {1, 0, 0}},
      {{{5, 0, 0}, {-1, 0, 0}}, 1, {0, 1, 0}},
      // Touching only the vertex c = (0, 4).
      {{{-1, 3, 0}, {1, 1, 0}}, 1, {0, 0, 1}},
      // A segment that ends exactly on the edge ca.
      {{{-4, 1, 0}, x, 0, 4}, 4, {0.75, 0, 0.25}},
  };
  for (const Example& e : hits) {
    INFO("origin " << e.ray.origin.x << " " << e.ray.origin.y << " dir " << e.ray.dir.x << " "
                   << e.ray.dir.y << " [" << e.ray.tmin << ", " << e.ray.tmax << "]");
    check_exact_hit(e.ray, tri, raykit::exact, e.t, e.weights);
    check_relation(e.ray, tri, TriangleRelation::coplanar);
    // Coplanar hits have no facing: never culled.
    CHECK(raykit::intersect(e.ray, tri, raykit::exact, Cull::back));
    CHECK(raykit::intersect(e.ray, tri, raykit::exact, Cull::front));
    // Simulation of simplicity: a ray in the plane never hits.
    check_miss(e.ray, tri, raykit::exact_half_open);
  }
  // Misses in the plane: a parallel line outside, a ray leaving, a segment stopping short.
  for (const Ray<T>& ray :
       {Ray<T>{{-1, 5, 0}, x, -inf, inf}, Ray<T>{{-1, 1, 0}, {-1, 0, 0}},
        Ray<T>{{-4, 1, 0}, x, 0, next_down(T(4))}, Ray<T>{{5, 0, 0}, x},
        Ray<T>{{-1, 3, 0}, {1, 1, 0}, next_up(T(1)), inf}}) {
    check_miss(ray, tri, raykit::exact);
    check_relation(ray, tri, TriangleRelation::miss);
  }
  // A non-dyadic entry: from (-1, 1) along (3, 0) the ray enters at t = 1/3 (correctly
  // rounded), at the exact point (0, 1).
  check_exact_hit(Ray<T>{{-1, 1, 0}, {3, 0, 0}}, tri, raykit::exact, T(1) / 3, {0.75, 0, 0.25});
  // An oblique plane z = (x + y)/4: from (-4, 1, -3/4) along (4, 0, 1) the ray enters through
  // ca at (0, 1, 1/4) = 3/4 a + 1/4 c, t = 1.
  const Triangle<T> oblique{{0, 0, 0}, {4, 0, 1}, {0, 4, 1}};
  check_exact_hit(Ray<T>{{-4, 1, -0.75}, {4, 0, 1}}, oblique, raykit::exact, T(1),
                  {0.75, 0, 0.25});
  check_miss(Ray<T>{{-4, 1, -0.75}, {4, 0, 1}}, oblique, raykit::exact_half_open);
}

TEMPLATE_TEST_CASE("triangle: exact bounds, parallel rays and culling", "[special]", float,
                   double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T inf = std::numeric_limits<T>::infinity();
  // t* = 1/3 exactly (from (1, 1, 1) along (1, 1, -3)); a bound of T(1)/3 (rounded) is below or
  // above the exact t*, and the exact methods decide by the exact comparison where the fast
  // methods, comparing the rounded t, accept both.
  const T third = T(1) / 3;
  const bool third_rounds_down = L(third) * 3 < 1;  // exact in long double
  const Ray<T> ray{{1, 1, 1}, {1, 1, -3}};
  for_each_exact_method([&](auto method, const char* name) {
    INFO(name);
    Ray<T> from_third = ray;
    from_third.tmin = third;
    Ray<T> to_third = ray;
    to_third.tmax = third;
    const Hit<T> after = raykit::intersect(from_third, tri, method);
    const Hit<T> before = raykit::intersect(to_third, tri, method);
    CHECK(after.has_value() == third_rounds_down);
    CHECK(before.has_value() == !third_rounds_down);
    // The returned t is clamped into the bounds.
    if (after) CHECK(after->t == third);
    if (before) CHECK(before->t == third);
    // Parallel rays off the plane miss on every line.
    for (const Vec3<T>& d : {Vec3<T>{1, 0, 0}, Vec3<T>{1, 1, 0}, Vec3<T>{-3, 2, 0}})
      for (const Vec3<T>& o : {Vec3<T>{1, 1, 5}, Vec3<T>{-1, -1, -0.5}, Vec3<T>{1, 1, T(1e-30)}})
        check_miss(Ray<T>{o, d, -inf, inf}, tri, method);
    // Nearly parallel: from (1, 1, 1) along (0, 0, -2^-40) the plane is at t = 2^40.
    const T far = std::ldexp(T(1), 40);
    check_exact_hit(Ray<T>{{1, 1, 1}, {0, 0, -1 / far}}, tri, method, far, {0.5, 0.25, 0.25});
    // Culling by the exact facing (down sees the front of the counter-clockwise tri).
    const Ray<T> down{{1, 1, 5}, {0, 0, -1}};
    const Triangle<T> cw{tri.a, tri.c, tri.b};
    CHECK(raykit::intersect(down, tri, method, Cull::back));
    CHECK_FALSE(raykit::intersect(down, tri, method, Cull::front));
    CHECK_FALSE(raykit::intersect(down, cw, method, Cull::back));
    CHECK(raykit::intersect(down, cw, method, Cull::front));
    // Invalid rays, bounds holding no finite t, non-finite vertices.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const Ray<T>& bad :
         {Ray<T>{{nan, 1, 5}, {0, 0, -1}}, Ray<T>{{1, 1, 5}, {0, 0, 0}},
          Ray<T>{{1, 1, 5}, {0, 0, -1}, 6, 4}, Ray<T>{{1, 1, 5}, {0, 0, -1}, inf, inf},
          Ray<T>{{1, 1, 5}, {0, 0, -1}, -inf, -inf}})
      check_miss(bad, tri, method);
    check_miss(down, Triangle<T>{{0, 0, 0}, {inf, 0, 0}, {0, 4, 0}}, method);
  });
  // exact_half_open at t = tmin exactly: the perturbed start point (1 + eps, 1 + eps^2, eps^4)
  // is above z = 0 (n_z > 0 is the first nonzero normal component), so a ray starting on the
  // triangle is hit going down (it starts above) and not going up.
  check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, -1}}, tri, raykit::exact_half_open, T(0),
                  {0.5, 0.25, 0.25});
  check_miss(Ray<T>{{1, 1, 0}, {0, 0, 1}}, tri, raykit::exact_half_open);
  // ... and at t = tmax exactly the perturbed end point is above as well: hit coming up, missed
  // coming down; a segment of zero length on the triangle is never hit.
  check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, 1}, 0, 5}, tri, raykit::exact_half_open, T(5),
                  {0.5, 0.25, 0.25});
  check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, 0, 5}, tri, raykit::exact_half_open);
  check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, 5}, tri, raykit::exact_half_open);
  check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, 5}, tri, raykit::exact, T(5), {0.5, 0.25, 0.25});
  // An exact t beyond the range of T comes back as max(): from (1, 1, 1) along
  // (0, 0, -2^-(max_exponent + 10)) (subnormal in T; in double n·d is then subnormal too,
  // which scaled_value_of evaluates at full relative precision).
  {
    const T tiny = std::ldexp(T(1), -(std::numeric_limits<T>::max_exponent + 10));
    const Hit<T> hit = raykit::intersect(Ray<T>{{1, 1, 1}, {0, 0, -tiny}}, tri, raykit::exact);
    REQUIRE(hit);
    CHECK(hit->t == std::numeric_limits<T>::max());
  }
}

namespace {

// Zero-area triangles: collinear or coincident vertices; from index 6 on, exactly collinear
// vertices (found by a search, checked below) whose rounded differences are not collinear.
template <class T>
std::vector<Triangle<T>> zero_area_triangles() {
  std::vector<Triangle<T>> degenerate{
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},  {{0, 0, 0}, {1, 2, 3}, {2, 4, 6}},
      {{0, 0, 0}, {4, 0, 0}, {4, 0, 0}},  {{0, 0, 0}, {0, 0, 0}, {0, 4, 0}},
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}},  {{-3, 1, 2}, {1, 3, 2}, {5, 5, 2}}};
  if constexpr (std::is_same_v<T, float>) {
    degenerate.push_back({{-0x1.55fbp-2f, -0x1.8f0b8p-5f, 0x1.3b712p+0f},
                          {-0x1.43c2ep+1f, 0x1.99f1p-10f, -0x1.8eee6p-2f},
                          {0x1.7ac5ep+1f, -0x1.fc6a06p-4f, 0x1.d51a1ap+1f}});
    degenerate.push_back({{0x1.5166cp+3f, -0x1.fafcp-3f, -0x1.2808ep-1f},
                          {-0x1.fe084p+7f, -0x1.86f8cp-6f, 0x1.3744p+1f},
                          {0x1.1ea5c2p+7f, -0x1.70053ap-2f, -0x1.0aa554p+1f}});
    degenerate.push_back({{0x1.25648p+7f, 0x1.01234p+2f, 0x1.a5dfcp-7f},
                          {-0x1.72eep+4f, 0x1.135c4p+7f, 0x1.e6dfp-3f},
                          {0x1.cf45ap+7f, -0x1.f681e4p+5f, -0x1.97c50cp-4f}});
  } else {
    degenerate.push_back({{-0x1.3f29c8635f5p-3, -0x1.73dd2f3648a7p-1, 0x1.4e87ce7ec454p+1},
                          {0x1.b97911da82fcp-8, 0x1.2d0df80e8103p+2, 0x1.c53e39694532p-2},
                          {-0x1.e5a490dc7903fp-3, -0x1.b880e9c2dc41ap+1, 0x1.d977d227922aep+1}});
    degenerate.push_back({{0x1.9f96523b169p-10, -0x1.9505d2345cdap+1, -0x1.e13968c9cefp-3},
                          {-0x1.58654c89d70cp-8, -0x1.5ba441c94bf8p+4, -0x1.2a8b76fcd1a9p+5},
                          {0x1.480b051b13fcp-8, 0x1.878425eb524c8p+2, 0x1.24e7cac2743c3p+4}});
    degenerate.push_back({{-0x1.cbbb18a405b6p-8, 0x1.a1079cb2e94ap+3, 0x1.909fd820b61p+2},
                          {-0x1.244d2caa853p-3, -0x1.eca9933d2accp+4, -0x1.3f61f948a59ep+5},
                          {0x1.f26744b6494dep-5, 0x1.178d3f92622ecp+5, 0x1.d59dea54e9e4p+4}});
  }
  return degenerate;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: exact degenerate triangles never hit", "[special]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  // From index 6 on the fast methods' floating-point zero-area test accepts them, the exact
  // methods see zero area.
  const std::vector<Triangle<T>> degenerate = zero_area_triangles<T>();
  for (std::size_t i = 6; i < degenerate.size(); ++i) {
    const Triangle<T>& tri = degenerate[i];
    for (std::size_t k = 0; k < 3; ++k)
      REQUIRE(raykit::exact_arithmetic::normal_component_sign(wide(tri.a), wide(tri.b),
                                                              wide(tri.c), k) == 0);
    CHECK(raykit::detail::is_hittable(tri));  // the floating-point test sees a nonzero area
  }
  // Rays exactly through the vertices (the origin on one, any bounds around t = 0), from
  // random directions, and rays in random directions through the middle of the segment.
  std::mt19937_64 random(31);
  int fast_hits = 0;
  for (const Triangle<T>& tri : degenerate) {
    for (int i = 0; i < 300; ++i) {
      const std::array<Vec3<T>, 3> v{tri.a, tri.b, tri.c};
      const Vec3<T> dir = random_unit<T>(random);
      const Vec3<T> through = i % 4 == 3 ? T(0.5) * (tri.a + tri.b) : v[i % 3];
      const Ray<T> ray = i % 4 == 3 ? Ray<T>{through - T(3) * dir, dir}
                                    : Ray<T>{through, dir, i % 2 ? -inf : T(0), inf};
      INFO("triangle " << &tri - degenerate.data() << " ray " << i);
      check_relation(ray, tri, TriangleRelation::miss);
      for_each_exact_method([&](auto method, const char* name) {
        INFO(name);
        check_miss(ray, tri, method);
      });
      for_each_method([&](auto method, const char*) {
        if (raykit::intersect(ray, tri, method)) ++fast_hits;
      });
    }
  }
  WARN(type_name<T>() << ": rays through degenerate triangles hit by a fast method: " << fast_hits);
}

TEMPLATE_TEST_CASE("triangle: has_zero_area decides zero area exactly", "[special]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T tiny = std::numeric_limits<T>::denorm_min();
  for (const Triangle<T>& tri : zero_area_triangles<T>()) {
    CHECK(raykit::has_zero_area(tri));
    CHECK(raykit::has_zero_area(Triangle<T>{tri.c, tri.a, tri.b}));
  }
  CHECK_FALSE(raykit::has_zero_area(Triangle<T>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  // Off the line by one ulp: a real, if thin, triangle.
  CHECK_FALSE(raykit::has_zero_area(Triangle<T>{{0, 0, 0}, {1, 1, 1}, {2, 2, next_up(T(2))}}));
  // The fast test's products underflow to zero here; the exact decision sees the area.
  const Triangle<T> minute{{0, 0, 0}, {tiny, 0, 0}, {0, tiny, 0}};
  CHECK_FALSE(raykit::detail::is_hittable(minute));
  CHECK_FALSE(raykit::has_zero_area(minute));
  CHECK(raykit::has_zero_area(Triangle<T>{{0, 0, 0}, {1, 0, 0}, {0, inf, 0}}));
  CHECK(raykit::has_zero_area(Triangle<T>{{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

TEMPLATE_TEST_CASE("triangle: exact at extreme scales", "[special]", float, double) {
  using T = TestType;
  // Powers of two keep the worked examples exact, coplanar ones included; float coordinates
  // up to 2^+-100 (the predicates work in double), double up to 2^+-200 (inside the exact
  // arithmetic's range for products of four).
  const int e = std::is_same_v<T, float> ? 100 : 200;
  const Triangle<T> unit = example_triangle<T>();
  for (int sign : {-1, 1}) {
    const T s = std::ldexp(T(1), sign * e);
    const Triangle<T> tri{s * unit.a, s * unit.b, s * unit.c};
    INFO("scale 2^" << sign * e);
    for_each_exact_method([&](auto method, const char* name) {
      INFO(name);
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, {0, 0, -1}}, tri, method, 5 * s,
                      {0.5, 0.25, 0.25});
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, s * Vec3<T>{0, 0, -1}}, tri, method, T(5),
                      {0.5, 0.25, 0.25});
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 1}, s * Vec3<T>{1, 1, -3}}, tri, method,
                      T(1) / 3, {T(1) / 3, T(1) / 3, T(1) / 3});
      check_miss(Ray<T>{s * Vec3<T>{3, 3, 5}, {0, 0, -1}}, tri, method);
      check_miss(Ray<T>{s * Vec3<T>{2, -std::ldexp(T(1), -20), 5}, {0, 0, -1}}, tri, method);
    });
    check_exact_hit(Ray<T>{s * Vec3<T>{2, 0, 5}, {0, 0, -1}}, tri, raykit::exact, 5 * s,
                    {0.5, 0.5, 0});
    check_exact_hit(Ray<T>{s * Vec3<T>{-1, 1, 0}, s * Vec3<T>{1, 0, 0}}, tri, raykit::exact,
                    T(1), {0.75, 0, 0.25});
    check_relation(Ray<T>{s * Vec3<T>{0, 4, 5}, {0, 0, -1}}, tri, TriangleRelation::vertex);
  }
  // Decimal scales against the long double reference: within 2 ulp (plus the reference's own
  // tiny error).
  for_each_decimal_scale<T>([&](const Ray<T>& ray, const Triangle<T>& tri, T s, bool scale_dir) {
    const Reference ref = reference(ray, tri);
    for_each_exact_method([&](auto method, const char* name) {
      INFO(name << " scale " << s << " dir scaled " << scale_dir);
      const Hit<T> hit = raykit::intersect(ray, tri, method);
      REQUIRE(hit);
      CHECK(raykit_test::error_in_ulp(hit->t, ref.t) <= 2);
      CHECK(raykit_test::error_in_ulp(hit->b0, ref.b0) <= 2);
      CHECK(raykit_test::error_in_ulp(hit->b1, ref.b1) <= 2);
      CHECK(raykit_test::error_in_ulp(hit->b2, ref.b2) <= 2);
    });
  });
}

TEMPLATE_TEST_CASE("triangle: exact t and barycentrics against long double", "[special]", float,
                   double) {
  using T = TestType;
  // A quick self-check (the oracle suite checks against CGAL's exact rationals): on the
  // well-conditioned family the long double reference is accurate to far below an ulp of T,
  // so the exact methods' "within 2 ulp of the correctly rounded value" shows as <= 2.5 ulp.
  std::mt19937_64 random(0x5eed);
  std::vector<double> t_errors, weight_errors;
  for (int i = 0; i < 5000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    const Reference ref = reference(k.ray, k.tri);
    const Hit<T> hit = raykit::intersect(k.ray, k.tri, raykit::exact);
    REQUIRE(hit);
    const Hit<T> half_open = raykit::intersect(k.ray, k.tri, raykit::exact_half_open);
    REQUIRE(half_open);  // every hit is interior with t* > 0 here
    CHECK(half_open->t == hit->t);
    CHECK(weights_of(*half_open) == weights_of(*hit));
    CHECK(raykit::classify(k.ray, k.tri) == TriangleRelation::interior);
    t_errors.push_back(raykit_test::error_in_ulp(hit->t, ref.t));
    weight_errors.push_back(std::max({raykit_test::error_in_ulp(hit->b0, ref.b0),
                                      raykit_test::error_in_ulp(hit->b1, ref.b1),
                                      raykit_test::error_in_ulp(hit->b2, ref.b2)}));
  }
  const auto t = raykit_test::summarize(t_errors);
  const auto w = raykit_test::summarize(weight_errors);
  WARN("exact<" << type_name<T>() << ">: t error worst " << t.worst << " ulp, median " << t.median
                << "; barycentric error worst " << w.worst << " ulp, median " << w.median);
  CHECK(t.worst <= 2.5);
  CHECK(w.worst <= 2.5);
}

// Inputs from the CGAL oracle ("coplanar and nearly coplanar", "parallel and nearly parallel",
// double): a subnormal direction component makes U, V, W and n·d smaller than double's normal
// range, where a plain double-double keeps only absolute precision (scaled_value_of keeps the
// relative one). Expected values: the exact rationals rounded to nearest (CGAL's oracle and
// Python's fractions agree); t = 0 exactly (the origin lies in the plane).
TEST_CASE("triangle: exact barycentrics with subnormal edge functions", "[special]") {
  struct Case {
    Ray<double> ray;
    Triangle<double> tri;
    std::array<double, 3> b;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::array<Case, 2> cases{{
      {Ray<double>{{0x1.619b41ffffffdp+3, 0x1.d74b4dcp+2, 0x1.31d4aap-1},
                   {-0x1.8p-1, -0x1p-1, 0x0.0000000000006p-1022}, 0, 0x1.c7fe2777b10e6p-2},
       Triangle<double>{{-0x1.3992f8p+1, -0x1.a2d2c9p+0, 0x1.31d4aap-1},
                        {0x1.16cda1p+4, 0x1.0fd2d37p+4, 0x1.31d4aap-1},
                        {0x1.3d9b42p+3, 0x1.e969b8p-3, 0x1.31d4aap-1}},
       {0x1.6eac283e9a466p-3, 0x1.c81ad466d8dfap-2, 0x1.808f1779d9fd3p-2}},
      {Ray<double>{{0x1.72793p-1, 0x1.488878p-3, 0x1.bf00928p+1},
                   {-0x0.0000000000003p-1022, 0, -0x1.ep+1}, -inf, inf},
       Triangle<double>{{-0x1.20d86dp+3, -0x1.32ddde2p+3, -0x1.1c3fdb6p+3},
                        {0x1.5c9e4cp+1, 0x1.1488878p+1, 0x1.cf80494p+2},
                        {0x1.4e4f26p+2, 0x1.2a4443cp+2, 0x1.4f80494p+2}},
       {0x1.ad41f17517d1ep-3, 0x1.35e86e52be0e9p-1, 0x1.7b1c553feff3fp-3}},
  }};
  for (const Case& c : cases) {
    const Hit<double> hit = raykit::intersect(c.ray, c.tri, raykit::exact);
    REQUIRE(hit);
    INFO(std::hexfloat << hit->b0 << " " << hit->b1 << " " << hit->b2);
    CHECK(hit->t == 0);
    CHECK(hit->b0 == c.b[0]);
    CHECK(hit->b1 == c.b[1]);
    CHECK(hit->b2 == c.b[2]);
  }
}

// At these magnitudes the semi-static filter's edge-function values and their error bound
// overflow to inf, which the filter-acceptance rule must refuse (inf <= inf would accept them,
// and t = inf/inf = NaN). The oracle (CGAL) gives an interior hit at t = 0x1.f0bd58a03370bp-377;
// the exact methods must return it (within their 1 ulp; this is the correctly rounded value)
// with finite barycentrics in [0, 1].
TEST_CASE("triangle: exact t when the edge-function filter overflows", "[special]") {
  const Ray<double> ray{{0x1.61953e0000002p+3, -0x1.28bb4dcp-1, 0x1.31d4aap-1},
                        {-0x1.82995d83e6076p-1, -0x1.4117cc3ebd96dp+869, -0x1.a8a639f4e442ap-726},
                        -0x1.8e463bf32644ep+230,
                        0x1.751a424738eb6p+303};
  const Triangle<double> tri{{0x1.b8bc55d412326p+972, 0x1.0d21b0be4708cp+826, 0x1.2e161dae2b802p-615},
                             {-0x1.ca59911a2116ep-616, -0x1.fff365b91952ap+782, 0x1.f698c441ea081p+288},
                             {0x1.8c3db99354d2cp-598, -0x1.efe3fe31d4aap+352, 0x0.0e2e2e2006023p-1022}};
  for_each_exact_method([&](auto method, const char* name) {
    INFO(name);
    const Hit<double> hit = raykit::intersect(ray, tri, method);
    REQUIRE(hit);
    INFO(std::hexfloat << hit->t << " " << hit->b0 << " " << hit->b1 << " " << hit->b2);
    CHECK(raykit_test::error_in_ulp(hit->t, 0x1.f0bd58a03370bp-377) <= 1);
    for (const double b : {hit->b0, hit->b1, hit->b2}) {
      CHECK(std::isfinite(b));
      CHECK(b >= 0);
      CHECK(b <= 1);
    }
  });
  CHECK(raykit::classify(ray, tri) == TriangleRelation::interior);
}

TEMPLATE_TEST_CASE("triangle: decide and finalize are intersect(exact) in two stages, t* inside the enclosure",
                   "[special]", float, double) {
  // Over the oracle families (generic, edges, vertices, coplanar, parallel, bounds) and with
  // culling: decide gives a candidate iff intersect gives a hit, finalize gives that hit bit for
  // bit, and the exact t* = n.(a - o) / n.d (GMP) and the returned t lie in [t_lower, t_upper] within
  // [tmin, tmax]. For the generic family in float most enclosures are a few ulp wide.
  using T = TestType;
  namespace families = raykit_test::families;
  using raykit_test::rational;
  using Random = raykit_test::Random;
  using Family = families::TriangleCase<T> (*)(Random&);
  const std::array<Family, 6> family_list{families::triangle_generic<T, Random>, families::triangle_edge<T, Random>,
                                          families::triangle_vertex<T, Random>, families::triangle_coplanar<T, Random>,
                                          families::triangle_parallel<T, Random>, families::triangle_bounds<T, Random>};
  const auto q3 = [](const Vec3<T>& v) { return std::array<mpq_class, 3>{rational(v.x), rational(v.y), rational(v.z)}; };
  const auto sub = [](const std::array<mpq_class, 3>& x, const std::array<mpq_class, 3>& y) {
    return std::array<mpq_class, 3>{x[0] - y[0], x[1] - y[1], x[2] - y[2]};
  };
  const auto cross = [](const std::array<mpq_class, 3>& x, const std::array<mpq_class, 3>& y) {
    return std::array<mpq_class, 3>{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  };
  const auto dot = [](const std::array<mpq_class, 3>& x, const std::array<mpq_class, 3>& y) {
    return mpq_class(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
  };
  const auto bits = [](const TriangleHit<T>& hit) { return std::array<T, 4>{hit.t, hit.b0, hit.b1, hit.b2}; };
  const auto same_bits = [](T x, T y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  int candidates = 0, narrow = 0, generic_crossings = 0;
  for (std::size_t family = 0; family < family_list.size(); ++family) {
    for (std::uint64_t index = 0; index < 6000; ++index) {
      Random random(14, family, index);
      const families::TriangleCase<T> c = family_list[family](random);
      const Cull cull = index % 3 == 0 ? Cull::back : (index % 3 == 1 ? Cull::front : Cull::none);
      const std::optional<TriangleHit<T>> hit = intersect(c.ray, c.tri, raykit::exact, cull);
      const std::optional<raykit::ExactCandidate<T>> candidate = decide(c.ray, c.tri, raykit::exact, cull);
      REQUIRE(candidate.has_value() == hit.has_value());
      if (!candidate) continue;
      ++candidates;
      const TriangleHit<T> finalized = finalize(c.ray, c.tri, *candidate);
      for (int k = 0; k < 4; ++k) REQUIRE(same_bits(bits(finalized)[k], bits(*hit)[k]));
      REQUIRE(c.ray.tmin <= candidate->t_lower);
      REQUIRE(candidate->t_lower <= hit->t);
      REQUIRE(hit->t <= candidate->t_upper);
      REQUIRE(candidate->t_upper <= c.ray.tmax);
      const auto n = cross(sub(q3(c.tri.b), q3(c.tri.a)), sub(q3(c.tri.c), q3(c.tri.a)));
      const mpq_class n_dot_d = dot(n, q3(c.ray.dir));
      if (n_dot_d == 0) continue;  // coplanar: t is not a plane crossing
      const mpq_class exact_t = dot(n, sub(q3(c.tri.a), q3(c.ray.origin))) / n_dot_d;
      INFO("family " << family << " case " << index);
      REQUIRE((candidate->t_lower == -INFINITY || rational(candidate->t_lower) <= exact_t));
      REQUIRE((candidate->t_upper == INFINITY || exact_t <= rational(candidate->t_upper)));
      if (family == 0) {
        ++generic_crossings;
        narrow += std::isfinite(candidate->t_upper) &&
                  std::nextafter(std::nextafter(std::nextafter(std::nextafter(candidate->t_lower, T(INFINITY)), T(INFINITY)),
                                                T(INFINITY)), T(INFINITY)) >= candidate->t_upper;
      }
    }
  }
  INFO(candidates << " candidates; " << narrow << " of " << generic_crossings
                  << " generic crossings enclosed within 4 ulp");
  CHECK(candidates > 5000);
  if (std::is_same_v<T, float>) CHECK(narrow > generic_crossings / 2);
}
