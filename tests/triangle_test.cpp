#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "raykit/triangle.hpp"
#include "support/ulp.hpp"

using raykit::Cull;
using raykit::Ray;
using raykit::Triangle;
using raykit::TriangleHit;
using raykit::Vec3;

namespace {

template <class T>
using Hit = std::optional<TriangleHit<T>>;

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// Calls f(tag, name) for each of the three fast methods.
template <class F>
void for_each_method(F&& f) {
  f(raykit::moller_trumbore, "moller_trumbore");
  f(raykit::watertight, "watertight");
  f(raykit::projected, "projected");
}

// The six orders of a triangle's vertices, with where each original vertex went, so that the
// barycentrics of a permuted triangle can be mapped back to (a, b, c).
struct Permutation {
  std::array<int, 3> order;  // permuted vertex i is original vertex order[i]
};
constexpr std::array<Permutation, 6> permutations{{{{0, 1, 2}},
                                                   {{1, 2, 0}},
                                                   {{2, 0, 1}},
                                                   {{0, 2, 1}},
                                                   {{2, 1, 0}},
                                                   {{1, 0, 2}}}};

template <class T>
Triangle<T> permute(const Triangle<T>& tri, const Permutation& p) {
  const std::array<Vec3<T>, 3> v{tri.a, tri.b, tri.c};
  return {v[p.order[0]], v[p.order[1]], v[p.order[2]]};
}

// The barycentrics of a hit on a permuted triangle, in the original vertex order.
template <class T>
std::array<T, 3> unpermute(const TriangleHit<T>& hit, const Permutation& p) {
  std::array<T, 3> w{};
  w[p.order[0]] = hit.b0;
  w[p.order[1]] = hit.b1;
  w[p.order[2]] = hit.b2;
  return w;
}

using raykit_test::next_down;
using raykit_test::next_up;

// ---- long double reference ------------------------------------------------------------------

using L = long double;
struct L3 {
  L x, y, z;
};
template <class T>
L3 widen(const Vec3<T>& v) {
  return {v.x, v.y, v.z};
}
inline L3 sub(const L3& u, const L3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline L dot(const L3& u, const L3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline L3 cross(const L3& u, const L3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
inline L norm(const L3& v) { return std::sqrt(dot(v, v)); }

struct Reference {
  L t, b0, b1, b2;
};

// Cramer's rule for o + t d = a + u (b - a) + v (c - a) on the widened inputs, in long double
// (64-bit mantissa on x86: 11 bits beyond double, so its own error is far below the errors
// measured for double).
template <class T>
Reference reference(const Ray<T>& ray, const Triangle<T>& tri) {
  const L3 a = widen(tri.a), o = widen(ray.origin), d = widen(ray.dir);
  const L3 e1 = sub(widen(tri.b), a), e2 = sub(widen(tri.c), a);
  const L3 pvec = cross(d, e2);
  const L det = dot(e1, pvec);
  const L3 tvec = sub(o, a);
  const L3 qvec = cross(tvec, e1);
  const L u = dot(tvec, pvec) / det, v = dot(d, qvec) / det;
  return {dot(e2, qvec) / det, 1 - u - v, u, v};
}

// cos of the angle between the ray direction and the triangle normal, in long double.
template <class T>
L facing_cosine(const Vec3<T>& dir, const Triangle<T>& tri) {
  const L3 a = widen(tri.a);
  const L3 n = cross(sub(widen(tri.b), a), sub(widen(tri.c), a));
  const L3 d = widen(dir);
  return dot(d, n) / (norm(d) * norm(n));
}

// ---- random families ------------------------------------------------------------------------

template <class T>
struct Case {
  Triangle<T> tri;
  Ray<T> ray;
};

template <class T>
Vec3<T> random_unit(std::mt19937_64& random) {
  std::normal_distribution<T> gauss(0, 1);
  for (;;) {
    const Vec3<T> v{gauss(random), gauss(random), gauss(random)};
    const T len = raykit::length(v);
    if (len > T(1e-3)) return v / len;
  }
}

// The well-conditioned family: a well-shaped triangle in [-1,1]^3, a target point with every
// barycentric in [0.05, 0.95], an origin at distance 1..10 from it along a direction with
// |cos(dir, normal)| >= 0.1, and a direction of length 0.5..2 (t = distance / length).
template <class T>
Case<T> well_conditioned_case(std::mt19937_64& random) {
  std::uniform_real_distribution<T> coordinate(-1, 1), weight(0.05, 0.95), distance(1, 10),
      scale(0.5, 2);
  for (;;) {
    const Triangle<T> tri{{coordinate(random), coordinate(random), coordinate(random)},
                          {coordinate(random), coordinate(random), coordinate(random)},
                          {coordinate(random), coordinate(random), coordinate(random)}};
    const Vec3<T> n = raykit::cross(tri.b - tri.a, tri.c - tri.a);
    const T longest = std::max({raykit::length_squared(tri.b - tri.a),
                                raykit::length_squared(tri.c - tri.b),
                                raykit::length_squared(tri.a - tri.c)});
    if (raykit::length(n) < T(0.1) * longest) continue;
    const T w1 = weight(random), w2 = weight(random), w0 = 1 - w1 - w2;
    if (w0 < T(0.05) || w0 > T(0.95)) continue;
    const Vec3<T> p = w0 * tri.a + w1 * tri.b + w2 * tri.c;
    const Vec3<T> u = random_unit<T>(random);
    if (std::abs(raykit::dot(u, n)) < T(0.1) * raykit::length(n)) continue;
    const Ray<T> ray{p - distance(random) * u, scale(random) * u};
    return {tri, ray};
  }
}

template <class T>
std::array<T, 3> weights_of(const TriangleHit<T>& hit) {
  return {hit.b0, hit.b1, hit.b2};
}

// The worked-example triangle: (0,0,0), (4,0,0), (0,4,0), normal (0,0,16) (front face +z).
template <class T>
Triangle<T> example_triangle() {
  return {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
}

// Checks an exact expected hit on every vertex order of `tri` (the barycentrics mapped back).
template <class T, class Method>
void check_exact_hit(const Ray<T>& ray, const Triangle<T>& tri, Method method, T t,
                     std::array<T, 3> weights) {
  for (const Permutation& p : permutations) {
    INFO("vertex order " << p.order[0] << p.order[1] << p.order[2]);
    const Hit<T> hit = raykit::intersect(ray, permute(tri, p), method);
    REQUIRE(hit);
    CHECK(hit->t == t);
    CHECK(unpermute(*hit, p) == weights);
    // Zeros come back as +0.0 (an edge function of -0.0 must not print as "-0").
    for (const T value : {hit->t, hit->b0, hit->b1, hit->b2})
      CHECK_FALSE((value == 0 && std::signbit(value)));
  }
}

template <class T, class Method>
void check_miss(const Ray<T>& ray, const Triangle<T>& tri, Method method) {
  for (const Permutation& p : permutations) {
    INFO("vertex order " << p.order[0] << p.order[1] << p.order[2]);
    CHECK_FALSE(raykit::intersect(ray, permute(tri, p), method));
  }
}

// The bounds asserted by the accuracy test, per method and precision: the worst measured over
// 1.2e6 cases of the well-conditioned family (six seeds, see the header comments of
// triangle.hpp) with a margin of about 1.3 to 2: t in ulps, the barycentrics' absolute error,
// |b0 + b1 + b2 - 1|.
struct Bounds {
  double t_ulp, weight, sum;
};
template <class T>
Bounds bounds(const std::string& method) {
  const bool f = std::is_same_v<T, float>;
  if (method == "moller_trumbore") return {128, f ? 8e-5 : 1e-13, f ? 1.2e-7 : 2.3e-16};
  if (method == "watertight") return {16, f ? 3e-5 : 6e-14, f ? 2.4e-7 : 4.5e-16};
  // projected: its coordinates are normalised by their own sum, so |sum - 1| is a few ulp.
  return {40, f ? 7e-5 : 1e-13, f ? 2.4e-7 : 4.5e-16};
}

}  // namespace

// ---- [unit] worked examples -----------------------------------------------------------------

TEMPLATE_TEST_CASE("triangle: worked examples with exact values", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T inf = std::numeric_limits<T>::infinity();
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // Interior: from (1,1,5) along -z the ray meets z = 0 at t = 5 in (1,1) = 1/2 a + 1/4 b +
    // 1/4 c (twice the areas: 16 in all, 8 for (p,b,c), 4 for (a,p,c) and (a,b,p)). Every
    // intermediate of the three methods is a small integer or a power of two: exact.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0.25, 0.25});
    // On an edge: (2,0) is the midpoint of ab, (2,2) of bc, (0,2) of ca.
    check_exact_hit(Ray<T>{{2, 0, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0.5, 0});
    check_exact_hit(Ray<T>{{2, 2, 5}, {0, 0, -1}}, tri, method, T(5), {0, 0.5, 0.5});
    check_exact_hit(Ray<T>{{0, 2, 5}, {0, 0, -1}}, tri, method, T(5), {0.5, 0, 0.5});
    // On a vertex: the unit barycentric vector.
    check_exact_hit(Ray<T>{{0, 0, 5}, {0, 0, -1}}, tri, method, T(5), {1, 0, 0});
    check_exact_hit(Ray<T>{{4, 0, 5}, {0, 0, -1}}, tri, method, T(5), {0, 1, 0});
    check_exact_hit(Ray<T>{{0, 4, 5}, {0, 0, -1}}, tri, method, T(5), {0, 0, 1});
    // From below (the back face) the same point.
    check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, 1}}, tri, method, T(5), {0.5, 0.25, 0.25});
    // Outside: (3,3) is beyond bc (x + y = 6 > 4); (2, -1/1024) just beyond ab.
    check_miss(Ray<T>{{3, 3, 5}, {0, 0, -1}}, tri, method);
    check_miss(Ray<T>{{2, T(-1) / 1024, 5}, {0, 0, -1}}, tri, method);
    check_miss(Ray<T>{{-1, 1, 5}, {0, 0, -1}}, tri, method);
    // Behind the origin: from (1,1,-5) along -z the plane is at t = -5: a miss for the default
    // [0, inf), a hit when the bounds include it.
    check_miss(Ray<T>{{1, 1, -5}, {0, 0, -1}}, tri, method);
    check_exact_hit(Ray<T>{{1, 1, -5}, {0, 0, -1}, -inf, inf}, tri, method, T(-5),
                    {0.5, 0.25, 0.25});
    // Closed bounds: t = 5 exactly at tmin or tmax hits; one ulp inside the other way misses.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, inf}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 0, 5}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, 5, 5}, tri, method, T(5), {0.5, 0.25, 0.25});
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, next_up(T(5)), inf}, tri, method);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}, 0, next_down(T(5))}, tri, method);
    // Unnormalised directions: t is in units of dir.
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -2}}, tri, method, T(2.5), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -0.25}}, tri, method, T(20), {0.5, 0.25, 0.25});
    // Oblique: from (1,1,4) along (1,0,-4) the ray reaches (2,1,0) = 1/4 a + 1/2 b + 1/4 c at
    // t = 1 (watertight's shear factors are 0 and -1/4, MT's det is 64: still exact).
    check_exact_hit(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri, method, T(1), {0.25, 0.5, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 4}, {2, 0, -8}}, tri, method, T(0.5), {0.25, 0.5, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: the default method is watertight", "[unit]", float, double) {
  using T = TestType;
  std::mt19937_64 random(11);
  for (int i = 0; i < 2000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    Ray<T> ray = k.ray;
    ray.origin = ray.origin + T(0.3) * random_unit<T>(random);  // some of them miss
    const Hit<T> a = raykit::intersect(ray, k.tri);
    const Hit<T> b = raykit::intersect(ray, k.tri, raykit::watertight);
    REQUIRE(a.has_value() == b.has_value());
    if (a) {
      CHECK(a->t == b->t);
      CHECK(weights_of(*a) == weights_of(*b));
    }
    CHECK(raykit::intersect(ray, k.tri, Cull::back).has_value() ==
          raykit::intersect(ray, k.tri, raykit::watertight, Cull::back).has_value());
  }
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{})));
  static_assert(noexcept(raykit::intersect(Ray<T>{}, Triangle<T>{}, raykit::projected)));
}

TEMPLATE_TEST_CASE("triangle: interpolate at a hit", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const Hit<T> hit = raykit::intersect(Ray<T>{{1, 1, 4}, {1, 0, -4}}, tri);  // (1/4, 1/2, 1/4)
  REQUIRE(hit);
  // The positions interpolate to the hit point (2,1,0); a scalar and a UV pair likewise.
  CHECK(raykit::interpolate(*hit, tri.a, tri.b, tri.c) == Vec3<T>{2, 1, 0});
  CHECK(raykit::interpolate(*hit, T(4), T(8), T(12)) == T(8));
  CHECK(raykit::interpolate(*hit, std::array<T, 2>{0, 0}, std::array<T, 2>{1, 0},
                            std::array<T, 2>{0, 1}) == std::array<T, 2>{0.5, 0.25});
}

// ---- [special] ------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("triangle: winding and culling", "[special]", float, double) {
  using T = TestType;
  const Triangle<T> ccw = example_triangle<T>();  // normal +z
  const Triangle<T> cw{ccw.a, ccw.c, ccw.b};      // normal -z
  const Ray<T> down{{1, 1, 5}, {0, 0, -1}};       // dot(dir, +z) < 0: sees the front of ccw
  const Ray<T> up{{1, 1, -5}, {0, 0, 1}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // No culling: both windings hit, at the same t, with the barycentrics in caller order.
    for (const Ray<T>& ray : {down, up}) {
      const Hit<T> h1 = raykit::intersect(ray, ccw, method);
      const Hit<T> h2 = raykit::intersect(ray, cw, method, Cull::none);
      REQUIRE(h1);
      REQUIRE(h2);
      CHECK(h1->t == h2->t);
      CHECK(h1->b0 == h2->b0);
      CHECK(h1->b1 == h2->b2);
      CHECK(h1->b2 == h2->b1);
    }
    // Cull::back keeps front-face hits only; Cull::front keeps back-face hits only.
    CHECK(raykit::intersect(down, ccw, method, Cull::back));
    CHECK_FALSE(raykit::intersect(down, ccw, method, Cull::front));
    CHECK_FALSE(raykit::intersect(down, cw, method, Cull::back));
    CHECK(raykit::intersect(down, cw, method, Cull::front));
    CHECK_FALSE(raykit::intersect(up, ccw, method, Cull::back));
    CHECK(raykit::intersect(up, ccw, method, Cull::front));
    CHECK(raykit::intersect(up, cw, method, Cull::back));
    CHECK_FALSE(raykit::intersect(up, cw, method, Cull::front));
  });
  // Every direction (so every kz and sign of dir[kz] of the watertight shear): the facing the
  // methods cull by is the sign of dot(dir, (b - a) x (c - a)).
  std::mt19937_64 random(5);
  for (int i = 0; i < 4000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    const bool front = facing_cosine(k.ray.dir, k.tri) < 0;
    for_each_method([&](auto method, const char* name) {
      INFO(name);
      REQUIRE(raykit::intersect(k.ray, k.tri, method));
      CHECK(raykit::intersect(k.ray, k.tri, method, Cull::back).has_value() == front);
      CHECK(raykit::intersect(k.ray, k.tri, method, Cull::front).has_value() == !front);
    });
  }
}

TEMPLATE_TEST_CASE("triangle: watertight hit/miss never depends on the vertex order",
                   "[special][watertight]", float, double) {
  using T = TestType;
  // Rays aimed at (rounded) points on the edges, where the decision is delicate. watertight's
  // edge functions are only permuted and negated by a vertex permutation, exactly, so the
  // decision is identical; watertight and projected are bit-identical under the reversal
  // (a, c, b). Under the other orders t and the barycentrics may differ by the rounding of the
  // sums det and T.
  std::mt19937_64 random(99);
  std::uniform_real_distribution<T> unit(0, 1);
  int hits = 0, misses = 0, mt_disagreements = 0;
  for (int i = 0; i < 5000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    const std::array<Vec3<T>, 3> v{k.tri.a, k.tri.b, k.tri.c};
    const int edge = static_cast<int>(random() % 3);
    const Vec3<T> p = v[edge] + unit(random) * (v[(edge + 1) % 3] - v[edge]);
    const Ray<T> ray{k.ray.origin, p - k.ray.origin};
    // For the t comparison: with every vertex ahead of the origin along the dominant axis kz,
    // the terms of det and of T all have one sign, each sum rounds within 2u relative in any
    // order, so t of two orders differ by at most (2 + 2 + 2 + 2 + 2)u t <= 10 ulp.
    const std::size_t kz = raykit::dominant_axis(ray.dir);
    bool ahead = true;
    for (const Vec3<T>& vertex : v) ahead = ahead && (vertex - ray.origin)[kz] * ray.dir[kz] > 0;
    const Hit<T> base = raykit::intersect(ray, k.tri, raykit::watertight);
    (base ? hits : misses)++;
    const Hit<T> base_mt = raykit::intersect(ray, k.tri, raykit::moller_trumbore);
    for (const Permutation& perm : permutations) {
      const Triangle<T> tri = permute(k.tri, perm);
      const Hit<T> hit = raykit::intersect(ray, tri, raykit::watertight);
      REQUIRE(hit.has_value() == base.has_value());
      if (hit) {
        if (ahead) CHECK(raykit_test::error_in_ulp(hit->t, L(base->t)) <= 10);
        // b = U/det with the same U and det within 4u: at most 3 eps apart.
        const std::array<T, 3> w = unpermute(*hit, perm);
        for (int m = 0; m < 3; ++m)
          CHECK(std::abs(w[m] - weights_of(*base)[m]) <= 3 * std::numeric_limits<T>::epsilon());
      }
      if (raykit::intersect(ray, tri, raykit::moller_trumbore).has_value() != base_mt.has_value())
        ++mt_disagreements;
    }
    // Both associate their sums so that the reversal computes exact negations.
    const auto bit_identical_under_reversal = [&](auto method) {
      const Hit<T> hit = raykit::intersect(ray, k.tri, method);
      const Hit<T> reversed =
          raykit::intersect(ray, Triangle<T>{k.tri.a, k.tri.c, k.tri.b}, method);
      REQUIRE(hit.has_value() == reversed.has_value());
      if (hit) {
        CHECK(hit->t == reversed->t);
        CHECK(hit->b0 == reversed->b0);
        CHECK(hit->b1 == reversed->b2);
        CHECK(hit->b2 == reversed->b1);
      }
    };
    bit_identical_under_reversal(raykit::watertight);
    bit_identical_under_reversal(raykit::projected);
  }
  // Shows the rays are on the edge: both outcomes occur.
  CHECK(hits > 100);
  CHECK(misses > 100);
  WARN(type_name<T>() << ": on 5000 near-edge rays x 6 vertex orders, moller_trumbore changed "
                      << "hit/miss with the vertex order " << mt_disagreements << " times");
}

TEMPLATE_TEST_CASE("triangle: coplanar and parallel rays miss", "[special]", float, double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  // Oblique triangle (0,0,0), (4,0,1), (0,4,1): the plane z = (x + y)/4.
  const Triangle<T> oblique{{0, 0, 0}, {4, 0, 1}, {0, 4, 1}};
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    // Coplanar rays through the interior: det == 0 (MT), U = V = W = 0 (watertight), n.d == 0
    // (projected).
    check_miss(Ray<T>{{-1, 1, 0}, {1, 0, 0}}, tri, method);
    check_miss(Ray<T>{{-1, -1, 0}, {1, 2, 0}}, tri, method);
    check_miss(Ray<T>{{1, 1, 0}, {1, 1, 0}}, tri, method);  // starting inside the triangle
    // In the oblique plane: from (-4, 1, -3/4) along b - a = (4, 0, 1).
    check_miss(Ray<T>{{-4, 1, -0.75}, {4, 0, 1}}, oblique, method);
    // Parallel, above and below the plane.
    for (const Vec3<T>& d : {Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}, Vec3<T>{1, 1, 0},
                             Vec3<T>{-3, 2, 0}}) {
      check_miss(Ray<T>{{1, 1, 5}, d}, tri, method);
      check_miss(Ray<T>{{-1, -1, -0.5}, d}, tri, method);
    }
  });
}

TEMPLATE_TEST_CASE("triangle: degenerate triangles never hit", "[special]", float, double) {
  using T = TestType;
  // Exactly collinear representable vertices, duplicates, a single point: (b - a) x (c - a) is
  // zero. Rays go exactly through points of the segment (P = a + s (c - a), s = k/8, and
  // origin = P - t0 w with small integer w: every coordinate exact) from random directions, so
  // the sheared or projected picture is not exactly collinear after rounding: without the
  // rejection a fast method could report a hit.
  const std::vector<Triangle<T>> degenerate{
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},  {{0, 0, 0}, {1, 2, 3}, {2, 4, 6}},
      {{0, 0, 0}, {4, 0, 0}, {4, 0, 0}},  {{0, 0, 0}, {0, 0, 0}, {0, 4, 0}},
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}},  {{-3, 1, 2}, {1, 3, 2}, {5, 5, 2}},
      {{0.5, 0.25, 0}, {0.5, 0.25, 0}, {0.5, 0.25, 0}}};
  std::mt19937_64 random(3);
  std::uniform_int_distribution<int> small(-8, 8), eighth(0, 8), steps(1, 4);
  for (const Triangle<T>& tri : degenerate) {
    const Vec3<T> a = tri.a;
    const bool b_farther =
        raykit::length_squared(tri.b - tri.a) > raykit::length_squared(tri.c - tri.a);
    const Vec3<T> far = b_farther ? tri.b : tri.c;
    for (int i = 0; i < 500; ++i) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (raykit::is_zero(w)) continue;
      const Vec3<T> p = a + (T(eighth(random)) / 8) * (far - a);
      const Ray<T> ray{p - T(steps(random)) * w, w};
      for_each_method([&](auto method, const char* name) {
        INFO(name << " ray dir " << w.x << " " << w.y << " " << w.z);
        check_miss(ray, tri, method);
      });
    }
  }
  // A non-finite vertex is no triangle either.
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}}, Triangle<T>{{0, 0, 0}, {4, 0, 0}, {0, nan, 0}},
               method);
    check_miss(Ray<T>{{1, 1, 5}, {0, 0, -1}}, Triangle<T>{{0, 0, 0}, {inf, 0, 0}, {0, 4, 0}},
               method);
    // A thin but not degenerate triangle still hits: (0,0,0), (1,0,0), (0, 2^-60, 0) hit at
    // (1/4, 2^-62) = 1/2 a + 1/4 b + 1/4 c, t = 1; every product is a power of two.
    const T tiny = std::ldexp(T(1), -60);
    check_exact_hit(Ray<T>{{0.25, tiny / 4, 1}, {0, 0, -1}},
                    Triangle<T>{{0, 0, 0}, {1, 0, 0}, {0, tiny, 0}}, method, T(1),
                    {0.5, 0.25, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: invalid rays never hit, -0.0 is ordinary", "[special]", float,
                   double) {
  using T = TestType;
  const Triangle<T> tri = example_triangle<T>();
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Ray<T> good{{1, 1, 5}, {0, 0, -1}};
  std::vector<Ray<T>> invalid;
  invalid.push_back({{nan, 1, 5}, {0, 0, -1}});
  invalid.push_back({{1, inf, 5}, {0, 0, -1}});
  invalid.push_back({{1, 1, -inf}, {0, 0, -1}});
  invalid.push_back({{1, 1, 5}, {0, 0, nan}});
  invalid.push_back({{1, 1, 5}, {nan, 0, -1}});
  invalid.push_back({{1, 1, 5}, {0, 0, -inf}});
  invalid.push_back({{1, 1, 5}, {0, 0, 0}});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, nan, inf});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 0, nan});
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 6, 4});  // tmin > tmax around t = 5
  invalid.push_back({{1, 1, 5}, {0, 0, -1}, 0, -inf});
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    REQUIRE(raykit::intersect(good, tri, method));  // each invalid ray is a broken `good`
    for (const Ray<T>& ray : invalid) check_miss(ray, tri, method);
    // tmin = -0.0 is an ordinary ray: the same hit at t = 5 ...
    check_exact_hit(Ray<T>{{1, 1, 5}, {0, 0, -1}, T(-0.0), inf}, tri, method, T(5),
                    {0.5, 0.25, 0.25});
    // ... and a ray starting on the triangle hits at t = 0 for tmin = 0, -0.0, and tmax = -0.0.
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, -1}}, tri, method, T(0), {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, -1}, T(-0.0), inf}, tri, method, T(0),
                    {0.5, 0.25, 0.25});
    check_exact_hit(Ray<T>{{1, 1, 0}, {0, 0, 1}, T(-0.0), T(-0.0)}, tri, method, T(0),
                    {0.5, 0.25, 0.25});
  });
}

TEMPLATE_TEST_CASE("triangle: extreme scale", "[special]", float, double) {
  using T = TestType;
  // Powers of two keep the worked example exact: t = 5 s, the same barycentrics.
  const int e = std::is_same_v<T, float> ? 26 : 66;  // 2^26 ~ 6.7e7, 2^66 ~ 7.4e19
  const Triangle<T> unit = example_triangle<T>();
  for (int sign : {-1, 1}) {
    const T s = std::ldexp(T(1), sign * e);
    const Triangle<T> tri{s * unit.a, s * unit.b, s * unit.c};
    for_each_method([&](auto method, const char* name) {
      INFO(name << " scale 2^" << sign * e);
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, {0, 0, -1}}, tri, method, 5 * s,
                      {0.5, 0.25, 0.25});
      check_exact_hit(Ray<T>{s * Vec3<T>{1, 1, 5}, s * Vec3<T>{0, 0, -1}}, tri, method, T(5),
                      {0.5, 0.25, 0.25});
      check_miss(Ray<T>{s * Vec3<T>{3, 3, 5}, {0, 0, -1}}, tri, method);
    });
  }
  // Decimal scales (1e-8 / 1e8 in float, 1e-20 / 1e20 in double) of a well-conditioned oblique
  // case, against the long double reference with the accuracy test's bounds.
  const T decimal = std::is_same_v<T, float> ? T(1e8) : T(1e20);
  const Triangle<T> base{{0.1, -0.2, 0.3}, {1.7, 0.1, -0.4}, {-0.3, 1.9, 0.2}};
  const Vec3<T> target = T(0.3) * base.a + T(0.45) * base.b + T(0.25) * base.c;
  const Vec3<T> origin = target + Vec3<T>{0.7, -1.3, 4.1};
  for (T s : {decimal, T(1) / decimal}) {
    const Triangle<T> tri{s * base.a, s * base.b, s * base.c};
    for (bool scale_dir : {false, true}) {
      const Vec3<T> o = s * origin;
      const Vec3<T> d = scale_dir ? s * (target - origin) : target - origin;
      const Ray<T> ray{o, d};
      const Reference ref = reference(ray, tri);
      for_each_method([&](auto method, const char* name) {
        INFO(name << " scale " << s << " dir scaled " << scale_dir);
        const Hit<T> hit = raykit::intersect(ray, tri, method);
        REQUIRE(hit);
        const Bounds bound = bounds<T>(name);
        CHECK(raykit_test::error_in_ulp(hit->t, ref.t) <= bound.t_ulp);
        CHECK(std::abs(L(hit->b0) - ref.b0) <= bound.weight);
        CHECK(std::abs(L(hit->b1) - ref.b1) <= bound.weight);
        CHECK(std::abs(L(hit->b2) - ref.b2) <= bound.weight);
      });
    }
  }
}

TEMPLATE_TEST_CASE("triangle: watertight decides a zero edge function in the wider type",
                   "[special]", float, double) {
  using T = TestType;
  // With e = 2^-k, k = (digits + 1)/2, (1 + e)^2 = 1 + 2e + e^2 rounds to 1 + 2e in T (e^2 is
  // at most half an ulp of 1). Seen along +z from the xy origin (so the sheared coordinates are
  // the x, y coordinates, exactly), the edge function of bc is U = Cx By - Cy Bx = +-e^2 but
  // rounds to 0 in T. The wider recomputation is exact (float -> double always; double -> long
  // double when long double has >= 55 bits) and decides the side.
  if (std::is_same_v<T, double> && std::numeric_limits<long double>::digits < 55) {
    WARN("long double is not wider than double here: the double fallback cannot help");
    return;
  }
  const int k = (std::numeric_limits<T>::digits + 1) / 2;
  const T e = std::ldexp(T(1), -k);
  const T one = 1;
  REQUIRE((one + e) * (one + e) == one + 2 * e);  // the premise: the product rounds
  const Ray<T> ray{{0, 0, -1}, {0, 0, 1}};
  // Outside by e^2: U = (1 + e)^2 - (1 + 2e) = +e^2 while V, W < 0. Without the fallback the
  // closed test would accept U == 0.
  const Triangle<T> outside{{-1, 1, 0}, {-(one + e), -1, 0}, {one + 2 * e, one + e, 0}};
  CHECK_FALSE(raykit::intersect(ray, outside, raykit::watertight));
  // Inside by e^2: U = -e^2 with V, W < 0: a hit whose weight of a is tiny but positive.
  const Triangle<T> inside{{-1, 1, 0}, {-1, -(one + e), 0}, {one + e, one + 2 * e, 0}};
  const Hit<T> hit = raykit::intersect(ray, inside, raykit::watertight);
  REQUIRE(hit);
  CHECK(hit->t == 1);
  CHECK(hit->b0 > 0);
  CHECK(hit->b0 < 4 * e * e);
}

// ---- [watertight] shared edges and vertices -------------------------------------------------

namespace {

// A coordinate on the 2^-8 grid in [-1, 1]: sums and small multiples stay exact in float.
template <class T>
T grid(std::mt19937_64& random) {
  return T(std::uniform_int_distribution<int>(-256, 256)(random)) / 256;
}
template <class T>
Vec3<T> grid_point(std::mt19937_64& random) {
  return {grid<T>(random), grid<T>(random), grid<T>(random)};
}

struct Tally {
  int rays = 0, watertight_none = 0, mt_none = 0, projected_none = 0;
};

// Counts, for one ray and a set of triangles that the ray must cross, whether each method
// found no hit at all.
template <class T>
void tally(Tally& tally, const Ray<T>& ray, const std::vector<Triangle<T>>& tris) {
  auto none = [&](auto method) {
    for (const Triangle<T>& tri : tris)
      if (raykit::intersect(ray, tri, method)) return false;
    return true;
  };
  ++tally.rays;
  if (none(raykit::watertight)) ++tally.watertight_none;
  if (none(raykit::moller_trumbore)) ++tally.mt_none;
  if (none(raykit::projected)) ++tally.projected_none;
}

// True when every triangle faces dir the same way, none within |cos| < 0.1 of grazing: the
// projection along dir is then a proper disc, so a ray through it must hit.
template <class T>
bool crosses_cleanly(const Vec3<T>& dir, const std::vector<Triangle<T>>& tris) {
  int front = 0, back = 0;
  for (const Triangle<T>& tri : tris) {
    const L c = facing_cosine(dir, tri);
    if (std::abs(c) < 0.1L) return false;
    (c < 0 ? front : back)++;
  }
  return front == 0 || back == 0;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: watertight never misses both triangles at a shared edge",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(2013);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), along(16, 240);
  std::uniform_real_distribution<T> box(-4, 4);
  Tally exact_rays, rounded_rays;
  for (int pair = 0; pair < 400; ++pair) {
    const Vec3<T> a = grid_point<T>(random), b = grid_point<T>(random);
    const Vec3<T> c = grid_point<T>(random), d = grid_point<T>(random);
    // tri1 = (a, b, c), tri2 = (b, a, d): the shared edge with bit-identical vertices,
    // consistently oriented; the second pair takes (a, b, d) (inconsistent winding).
    const std::vector<Triangle<T>> consistent{{a, b, c}, {b, a, d}};
    const std::vector<Triangle<T>> inconsistent{{a, b, c}, {a, b, d}};
    bool well_shaped = true;
    for (const Triangle<T>& tri : consistent) {
      const T longest = std::max({raykit::length_squared(tri.b - tri.a),
                                  raykit::length_squared(tri.c - tri.b),
                                  raykit::length_squared(tri.a - tri.c)});
      well_shaped = well_shaped &&
                    raykit::length(raykit::cross(tri.b - tri.a, tri.c - tri.a)) >= T(0.1) * longest;
    }
    if (!well_shaped) continue;
    for (int r = 0; r < 50; ++r) {
      // P = a + s (b - a), s = k/256: on the 2^-16 grid, exact.
      const Vec3<T> p = a + (T(along(random)) / 256) * (b - a);
      // Exact rays through P: origin P - t0 w, direction w (small integers).
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (!raykit::is_zero(w) && crosses_cleanly(w, consistent)) {
        const Ray<T> ray{p - T(steps(random)) * w, w};
        tally(exact_rays, ray, consistent);
        tally(exact_rays, ray, inconsistent);
      }
      // Random origins, direction P - origin rounded: through P up to rounding.
      const Vec3<T> o{box(random), box(random), box(random)};
      const Vec3<T> dir = p - o;
      if (crosses_cleanly(dir, consistent)) {
        const Ray<T> ray{o, dir};
        tally(rounded_rays, ray, consistent);
        tally(rounded_rays, ray, inconsistent);
      }
    }
  }
  REQUIRE(exact_rays.rays > 5000);
  REQUIRE(rounded_rays.rays > 5000);
  CHECK(exact_rays.watertight_none == 0);
  CHECK(rounded_rays.watertight_none == 0);
  // Each ray is tried on both windings of the pair: the counts are of (ray, winding) tests.
  WARN(type_name<T>() << " shared edge, (ray, winding) tests missing both triangles: exact-ray "
                      << exact_rays.rays << ": watertight " << exact_rays.watertight_none
                      << ", moller_trumbore " << exact_rays.mt_none << ", projected "
                      << exact_rays.projected_none << "; rounded-ray " << rounded_rays.rays
                      << ": watertight " << rounded_rays.watertight_none << ", moller_trumbore "
                      << rounded_rays.mt_none << ", projected " << rounded_rays.projected_none);
}

TEMPLATE_TEST_CASE("triangle: watertight never misses a fan at its shared vertex",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(1997);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), count(5, 10), axis_turns(0, 2);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), radius(0.3, 1.0);
  std::uniform_real_distribution<T> box(-4, 4);
  const double pi = 3.14159265358979323846;
  Tally exact_rays, rounded_rays;
  for (int fan = 0; fan < 300; ++fan) {
    // A ring around v in a local frame, heights up to 0.3 r, snapped to the 2^-8 grid, then
    // turned to another axis and mirrored (both exact).
    const int n = count(random), turns = axis_turns(random);
    const T flip = random() % 2 ? T(1) : T(-1);
    auto place = [&](double x, double y, double z) {
      Vec3<T> q{T(std::round(x * 256) / 256), T(std::round(y * 256) / 256),
                T(std::round(z * 256) / 256)};
      for (int i = 0; i < turns; ++i) q = Vec3<T>{q.y, q.z, q.x};
      return Vec3<T>{flip * q.x, q.y, q.z};
    };
    const Vec3<T> v = place(grid<T>(random), grid<T>(random), grid<T>(random));
    std::vector<Vec3<T>> ring;
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * pi * (i + jitter(random)) / n, r = radius(random);
      const Vec3<T> offset = place(r * std::cos(angle), r * std::sin(angle), jitter(random) * r);
      ring.push_back(v + offset);
    }
    std::vector<Triangle<T>> tris;
    for (int i = 0; i < n; ++i) {
      // The shared vertex in every position of the vertex order.
      const Triangle<T> tri{v, ring[i], ring[(i + 1) % n]};
      tris.push_back(permute(tri, permutations[i % 3]));
    }
    for (int r = 0; r < 40; ++r) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (!raykit::is_zero(w) && crosses_cleanly(w, tris))
        tally(exact_rays, Ray<T>{v - T(steps(random)) * w, w}, tris);
      const Vec3<T> o{box(random), box(random), box(random)};
      if (crosses_cleanly(v - o, tris)) tally(rounded_rays, Ray<T>{o, v - o}, tris);
    }
  }
  REQUIRE(exact_rays.rays > 1000);
  REQUIRE(rounded_rays.rays > 1000);
  CHECK(exact_rays.watertight_none == 0);
  CHECK(rounded_rays.watertight_none == 0);
  WARN(type_name<T>() << " fan, rays through the shared vertex hitting no triangle: exact rays "
                      << exact_rays.rays << ": watertight " << exact_rays.watertight_none
                      << ", moller_trumbore " << exact_rays.mt_none << ", projected "
                      << exact_rays.projected_none << "; rounded rays " << rounded_rays.rays
                      << ": watertight " << rounded_rays.watertight_none << ", moller_trumbore "
                      << rounded_rays.mt_none << ", projected " << rounded_rays.projected_none);
}

// ---- [accuracy] -----------------------------------------------------------------------------


TEMPLATE_TEST_CASE("triangle: accuracy on well-conditioned hits", "[accuracy]", float, double) {
  using T = TestType;
  constexpr int cases = 20000;
  std::mt19937_64 random(0x5eed);
  std::vector<Case<T>> family;
  for (int i = 0; i < cases; ++i) family.push_back(well_conditioned_case<T>(random));
  for_each_method([&](auto method, const char* name) {
    INFO(name);
    std::vector<double> t_errors, weight_errors, sum_errors;
    for (const Case<T>& k : family) {
      const Hit<T> hit = raykit::intersect(k.ray, k.tri, method);
      REQUIRE(hit);
      const Reference ref = reference(k.ray, k.tri);
      t_errors.push_back(raykit_test::error_in_ulp(hit->t, ref.t));
      weight_errors.push_back(static_cast<double>(std::max(
          {std::abs(L(hit->b0) - ref.b0), std::abs(L(hit->b1) - ref.b1),
           std::abs(L(hit->b2) - ref.b2)})));
      sum_errors.push_back(
          static_cast<double>(std::abs(L(hit->b0) + L(hit->b1) + L(hit->b2) - 1)));
    }
    const auto t = raykit_test::summarize(t_errors);
    const auto w = raykit_test::summarize(weight_errors);
    const auto s = raykit_test::summarize(sum_errors);
    WARN(name << "<" << type_name<T>() << ">: t error worst " << t.worst << " ulp, median "
              << t.median << " ulp; barycentric abs error worst " << w.worst << ", median "
              << w.median << "; |sum - 1| worst " << s.worst);
    const Bounds bound = bounds<T>(name);
    CHECK(t.worst <= bound.t_ulp);
    CHECK(w.worst <= bound.weight);
    CHECK(s.worst <= bound.sum);
  });
}

// ==== The exact methods: classify, exact, exact_half_open, spawn_ray ============================

namespace {

using raykit::TriangleRelation;

// Calls f(tag, name) for each exact method.
template <class F>
void for_each_exact_method(F&& f) {
  f(raykit::exact, "exact");
  f(raykit::exact_half_open, "exact_half_open");
}

template <class T>
Vec3<double> wide(const Vec3<T>& v) {
  return raykit::convert<double>(v);
}

// Exact signs from raykit's predicates (already tested against GMP in predicates_test).
template <class T>
int orient(const Triangle<T>& tri, const Vec3<T>& p) {
  return raykit::exact_arithmetic::orient3d(wide(tri.a), wide(tri.b), wide(tri.c), wide(p));
}
template <class T>
int facing(const Triangle<T>& tri, const Vec3<T>& dir) {
  return raykit::exact_arithmetic::normal_dot_sign(wide(tri.a), wide(tri.b), wide(tri.c),
                                                   wide(dir));
}

template <class T>
bool degenerate(const Triangle<T>& tri) {
  for (std::size_t k = 0; k < 3; ++k)
    if (raykit::exact_arithmetic::normal_component_sign(wide(tri.a), wide(tri.b), wide(tri.c), k))
      return false;
  return true;
}

// classify on every vertex order.
template <class T>
void check_relation(const Ray<T>& ray, const Triangle<T>& tri, TriangleRelation expected) {
  for (const Permutation& p : permutations) {
    INFO("vertex order " << p.order[0] << p.order[1] << p.order[2]);
    CHECK(raykit::classify(ray, permute(tri, p)) == expected);
  }
}

}  // namespace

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

TEMPLATE_TEST_CASE("triangle: compare_hit_parameters orders hits whose t round equal", "[special]", float, double) {
  using T = TestType;
  const Ray<T> ray{{0, 0, 5}, {0, 0, -1}};
  // A lies in z = 1 (exact t = 4); B tilts from z = 1 down to z = 1 - e, so the ray crosses it at
  // z = 1 - e / 4, t = 4 + e / 4: half an ulp of 4 for e = 8 eps, so both t round to 4.
  const T e = std::numeric_limits<T>::epsilon() * 8;
  const Triangle<T> flat{{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1}};
  const Triangle<T> tilted{{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1 - e}};
  const auto first = raykit::intersect(ray, flat, raykit::exact), second = raykit::intersect(ray, tilted, raykit::exact);
  REQUIRE(first);
  REQUIRE(second);
  CHECK(first->t == T(4));
  CHECK(second->t == T(4));  // the rounding tie
  CHECK(raykit::compare_hit_parameters(ray, flat, tilted) == -1);
  CHECK(raykit::compare_hit_parameters(ray, tilted, flat) == 1);
  CHECK(raykit::compare_exact_hits(ray, first->t, flat, second->t, tilted) == -1);
  CHECK(raykit::compare_exact_hits(ray, second->t, tilted, first->t, flat) == 1);
  // Far apart: decided by t alone, the same answer.
  const Triangle<T> lower{{-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}};
  CHECK(raykit::compare_hit_parameters(ray, lower, flat) == 1);
  CHECK(raykit::compare_exact_hits(ray, T(5), lower, T(4), flat) == 1);
  // Through a shared edge (x = y), and through a shared vertex: the same exact t.
  const Triangle<T> left{{-2, -2, 1}, {2, 2, 1}, {-2, 2, 3}}, right{{-2, -2, 1}, {2, -2, -1}, {2, 2, 1}};
  CHECK(raykit::compare_hit_parameters(ray, left, right) == 0);
  CHECK(raykit::compare_exact_hits(ray, T(4), left, T(4), right) == 0);
  const Triangle<T> fan{{0, 0, 1}, {1, 0, 2}, {0, 1, 0}};
  CHECK(raykit::compare_hit_parameters(ray, fan, flat) == 0);
  // A plane parallel to the ray has no crossing parameter: 0.
  const Triangle<T> vertical{{0, -1, 0}, {0, 1, 0}, {0, 0, 4}};
  CHECK(raykit::compare_hit_parameters(ray, vertical, flat) == 0);
  // Far from the origin, where the t are huge, and float inputs widened exactly.
  const T far = std::is_same_v<T, float> ? T(1e30) : T(1e300);
  const Ray<T> distant{{0, 0, far}, {0, 0, -1}};
  CHECK(raykit::compare_hit_parameters(distant, flat, tilted) == -1);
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
  // Decimal scales (1e-8 / 1e8 float, 1e-20 / 1e20 double) of a well-conditioned oblique case
  // against the long double reference: within 2 ulp (plus the reference's own tiny error).
  const T decimal = std::is_same_v<T, float> ? T(1e8) : T(1e20);
  const Triangle<T> base{{0.1, -0.2, 0.3}, {1.7, 0.1, -0.4}, {-0.3, 1.9, 0.2}};
  const Vec3<T> target = T(0.3) * base.a + T(0.45) * base.b + T(0.25) * base.c;
  const Vec3<T> origin = target + Vec3<T>{0.7, -1.3, 4.1};
  for (T s : {decimal, T(1) / decimal}) {
    const Triangle<T> tri{s * base.a, s * base.b, s * base.c};
    for (bool scale_dir : {false, true}) {
      const Ray<T> ray{s * origin, scale_dir ? s * (target - origin) : target - origin};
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
    }
  }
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

// ---- exact_half_open: every surface point owned once ------------------------------------------

namespace {

// A closed triangle mesh with bit-identical shared vertices, faces oriented outward.
template <class T>
struct Mesh {
  std::vector<Vec3<T>> vertices;
  std::vector<std::array<int, 3>> faces;

  Triangle<T> triangle(std::size_t f) const {
    return {vertices[faces[f][0]], vertices[faces[f][1]], vertices[faces[f][2]]};
  }
  // Orients every face so that `inside` is behind it (orient3d < 0); inside must be strictly
  // inside the convex hull of each face's neighbourhood (true for the star-shaped meshes here).
  void orient_away_from(const Vec3<T>& inside) {
    for (auto& f : faces)
      if (orient(triangle_of(f), inside) > 0) std::swap(f[1], f[2]);
  }
  Triangle<T> triangle_of(const std::array<int, 3>& f) const {
    return {vertices[f[0]], vertices[f[1]], vertices[f[2]]};
  }
};

template <class T>
Mesh<T> octahedron() {
  Mesh<T> m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int x : {0, 1})
    for (int y : {2, 3})
      for (int z : {4, 5}) m.faces.push_back({x, y, z});
  m.orient_away_from({0, 0, 0});
  return m;
}

// The octahedron with its top vertex pushed down to (0, 0, -1/4): a closed, non-convex solid
// (a pyramid with a pyramidal dent), so rays can cross it 3 or 4 times.
template <class T>
Mesh<T> dented_octahedron() {
  Mesh<T> m = octahedron<T>();
  m.vertices[4] = {0, 0, T(-0.25)};
  return m;  // the orientation of the faces, a property of the manifold, is kept
}

template <class T>
Mesh<T> cube() {
  Mesh<T> m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({T(i & 1 ? 1 : -1), T(i & 2 ? 1 : -1), T(i & 4 ? 1 : -1)});
  // Each face of the cube (fixed axis value) as two triangles over its diagonal.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      std::vector<int> corners;
      for (int i = 0; i < 8; ++i)
        if (((i >> axis) & 1) == side) corners.push_back(i);
      // corners in binary order form the quad (0, 1, 3, 2)
      m.faces.push_back({corners[0], corners[1], corners[3]});
      m.faces.push_back({corners[0], corners[3], corners[2]});
    }
  m.orient_away_from({0, 0, 0});
  return m;
}

// The icosahedron (0, +-1, +-phi) and cyclic, with phi = 13/8 (dyadic, so that aimed rays stay
// exact; still strictly convex with the icosahedron's faces).
template <class T>
Mesh<T> icosahedron() {
  Mesh<T> m;
  const T phi = T(13) / 8;
  for (T s : {T(-1), T(1)})
    for (T t : {-phi, phi}) {
      m.vertices.push_back({0, s, t});
      m.vertices.push_back({s, t, 0});
      m.vertices.push_back({t, 0, s});
    }
  const int n = static_cast<int>(m.vertices.size());
  auto adjacent = [&](int i, int j) {
    return raykit::length_squared(m.vertices[i] - m.vertices[j]) < 5;  // edges: 4 to 4.03
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k)) m.faces.push_back({i, j, k});
  m.orient_away_from({0, 0, 0});
  return m;
}

// A random point on the 2^-6 grid, in the box [-r, r]^3.
template <class T>
Vec3<T> grid_point_in(std::mt19937_64& random, int r64) {
  std::uniform_int_distribution<int> g(-r64, r64);
  return {T(g(random)) / 64, T(g(random)) / 64, T(g(random)) / 64};
}

// The number of hits of `method` along `ray` over the mesh, each face in a random vertex order.
template <class T, class Method>
int count_hits(const Mesh<T>& mesh, const Ray<T>& ray, Method method, std::mt19937_64& random) {
  int hits = 0;
  for (const auto& f : mesh.faces) {
    const Triangle<T> tri = permute(mesh.triangle_of(f), permutations[random() % 6]);
    if (raykit::intersect(ray, tri, method)) ++hits;
  }
  return hits;
}

// Inside/outside of a point off the surface, independently of the half-open rule: the parity of
// exact hits along a ray in a generic direction whose every hit is interior (classify).
template <class T>
bool inside(const Mesh<T>& mesh, const Vec3<T>& p, std::mt19937_64& random) {
  for (;;) {
    const Ray<T> ray{p, random_unit<T>(random)};
    int crossings = 0;
    bool generic = true;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const TriangleRelation r = raykit::classify(ray, mesh.triangle(f));
      if (r == TriangleRelation::interior) ++crossings;
      else if (r != TriangleRelation::miss) generic = false;
    }
    if (generic) return crossings % 2 == 1;
  }
}

// The points rays are aimed at exactly: vertices, points a + s (b - a) of the edges
// (s = k/16), and points of the faces (a + s (b - a) + r (c - a) on the 2^-4 grid of weights).
template <class T>
std::vector<Vec3<T>> aim_points(const Mesh<T>& mesh) {
  std::vector<Vec3<T>> points = mesh.vertices;
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) {
      const Vec3<T> a = mesh.vertices[f[e]], b = mesh.vertices[f[(e + 1) % 3]];
      for (int k : {1, 5, 8, 13}) points.push_back(a + (T(k) / 16) * (b - a));
    }
  for (const auto& f : mesh.faces) {
    const Vec3<T> a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    points.push_back(a + T(0.25) * (b - a) + T(0.5) * (c - a));
  }
  return points;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: exact_half_open owns a shared edge once", "[special][watertight]",
                   float, double) {
  using T = TestType;
  // Two triangles on the 2^-8 grid sharing the edge ab with bit-identical vertices, each in all
  // six vertex orders (so both windings, consistent or not, and the edge in every position).
  // Rays exactly through points of the edge: a ray that crosses the two-triangle surface there
  // (both triangles face it the same way, with consistent orientation) must hit exactly one
  // triangle, and the same one for every vertex order; a ray that grazes the ridge (opposite
  // facings) hits neither or both. exact hits both in every case.
  std::mt19937_64 random(1990);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), along(1, 255);
  int crossing = 0, grazing = 0, along_edge = 0;
  for (int pair = 0; pair < 300; ++pair) {
    const Vec3<T> a = grid_point<T>(random), b = grid_point<T>(random);
    const Vec3<T> c = grid_point<T>(random);
    // Every fourth pair is flat (d in the plane of abc: a split quad) for the coplanar case.
    const Vec3<T> d = pair % 4 == 0 ? a + b - c : grid_point<T>(random);
    const Triangle<T> first{a, b, c}, second{b, a, d};
    if (degenerate(first) || degenerate(second)) continue;
    for (int r = 0; r < 40; ++r) {
      // P = a + (k/256) (b - a), 0 < k < 256 (inside the edge; vertices are the fan test's),
      // exact on the grid.
      const Vec3<T> p = a + (T(along(random)) / 256) * (b - a);
      Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (r % 8 == 0) w = b - a;                    // along the edge's own line
      if (r % 8 == 1 && pair % 4 == 0) w = p - c;   // in the plane of a flat pair
      if (raykit::is_zero(w)) continue;
      const Ray<T> ray{p - T(steps(random)) * w, w};
      const int f1 = facing(first, w), f2 = facing(second, w);
      INFO("pair " << pair << " ray " << r);
      int owner = -1;  // which triangle the first vertex orders chose
      for (const Permutation& p1 : permutations)
        for (const Permutation& p2 : permutations) {
          const Hit<T> h1 = raykit::intersect(ray, permute(first, p1), raykit::exact_half_open);
          const Hit<T> h2 = raykit::intersect(ray, permute(second, p2), raykit::exact_half_open);
          CHECK(raykit::intersect(ray, permute(first, p1), raykit::exact));
          CHECK(raykit::intersect(ray, permute(second, p2), raykit::exact));
          const int hits = int(h1.has_value()) + int(h2.has_value());
          if (f1 == 0 && f2 == 0) {
            CHECK(hits == 0);  // in both planes (along the edge, or in a flat pair): no hit
          } else if (f1 == 0 || f2 == 0) {
            // In one triangle's plane: that one is never hit; the other may be, consistently.
            CHECK_FALSE((f1 == 0 ? h1 : h2));
            const int who = hits;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          } else if (f1 == f2) {
            REQUIRE(hits == 1);
            const int who = h1 ? 1 : 2;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          } else {
            CHECK(hits % 2 == 0);
            const int who = hits == 0 ? 0 : 3;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          }
        }
      if (f1 == 0 || f2 == 0) ++along_edge;
      else (f1 == f2 ? crossing : grazing)++;
    }
  }
  CHECK(crossing > 3000);
  CHECK(grazing > 1000);
  CHECK(along_edge > 500);
}

TEMPLATE_TEST_CASE("triangle: exact_half_open on closed meshes: one owner, right parity",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(2024);
  const T inf = std::numeric_limits<T>::infinity();
  struct Named {
    const char* name;
    Mesh<T> mesh;
    bool convex;
    Vec3<T> centre;  // where half of the ray origins are drawn around
  };
  const std::vector<Named> meshes{{"octahedron", octahedron<T>(), true, {0, 0, 0}},
                                  {"cube", cube<T>(), true, {0, 0, 0}},
                                  {"icosahedron", icosahedron<T>(), true, {0, 0, 0}},
                                  {"dented octahedron", dented_octahedron<T>(), false,
                                   {0, 0, T(-0.5)}}};
  for (const Named& named : meshes) {
    INFO(named.name);
    const Mesh<T>& mesh = named.mesh;
    // Closed: every edge is used once in each direction.
    for (const auto& f : mesh.faces)
      for (int e = 0; e < 3; ++e) {
        int opposite = 0;
        for (const auto& g : mesh.faces)
          for (int h = 0; h < 3; ++h)
            opposite += g[h] == f[(e + 1) % 3] && g[(h + 1) % 3] == f[e];
        REQUIRE(opposite == 1);
      }
    const std::vector<Vec3<T>> targets = aim_points(mesh);
    int rays = 0, from_inside = 0;
    for (int i = 0; i < 120; ++i) {
      // Origins on the 2^-6 grid, off the surface (classify of a zero-length segment).
      // Half of them near the centre (mostly inside), half in [-2, 2]^3.
      const Vec3<T> o = i % 2 ? grid_point_in<T>(random, 128)
                              : named.centre + T(0.5) * grid_point_in<T>(random, 40);
      bool on_surface = false;
      for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        on_surface = on_surface ||
                     raykit::classify(Ray<T>{o, {1, 0, 0}, 0, 0}, mesh.triangle(f)) !=
                         TriangleRelation::miss;
      if (on_surface) continue;
      const bool in = inside(mesh, o, random);
      from_inside += in;
      for (const Vec3<T>& target : targets) {
        const Vec3<T> w = target - o;  // exact: both on the 2^-6 grid
        if (raykit::is_zero(w)) continue;
        for (const Vec3<T>& dir : {w, -w}) {
          ++rays;
          const int hits = count_hits(mesh, Ray<T>{o, dir}, raykit::exact_half_open, random);
          INFO("origin " << o.x << " " << o.y << " " << o.z << " dir " << dir.x << " " << dir.y
                         << " " << dir.z << (in ? " inside" : " outside"));
          CHECK(hits % 2 == (in ? 1 : 0));
          if (named.convex) CHECK(hits == (in ? 1 : (hits == 0 ? 0 : 2)));
          // The whole line through o crosses a closed surface an even number of times.
          CHECK(count_hits(mesh, Ray<T>{o, dir, -inf, inf}, raykit::exact_half_open, random) % 2 ==
                0);
        }
      }
    }
    CHECK(from_inside > 20);
    CHECK(rays > 5000);
    // Rays starting exactly on the surface (a vertex, an edge point, a face point): the
    // perturbed origin is one fixed point off the surface, so the parity of the hits is the
    // same in every direction.
    for (std::size_t i = 0; i < targets.size(); i += 3) {
      int parity = -1;
      for (int r = 0; r < 60; ++r) {
        const Vec3<T> dir = grid_point_in<T>(random, 64);
        if (raykit::is_zero(dir)) continue;
        const int hits = count_hits(mesh, Ray<T>{targets[i], dir}, raykit::exact_half_open, random);
        if (parity == -1) parity = hits % 2;
        CHECK(hits % 2 == parity);
      }
    }
  }
}

TEMPLATE_TEST_CASE("triangle: exact_half_open gives a closed fan one hit at its vertex",
                   "[special][watertight]", float, double) {
  using T = TestType;
  // Random fans (as the watertight fan test builds them, on the 2^-8 grid) around v, rays
  // exactly through v that cross every triangle's plane the same way (a proper crossing of the
  // fan): exactly one hit, for every assignment of vertex orders.
  std::mt19937_64 random(1997);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), count(5, 10);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), radius(0.3, 1.0);
  const double pi = 3.14159265358979323846;
  int rays = 0;
  for (int fan = 0; fan < 200; ++fan) {
    const int n = count(random);
    auto snap = [](double x) { return T(std::round(x * 256) / 256); };
    const Vec3<T> v = grid_point<T>(random);
    std::vector<Vec3<T>> ring;
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * pi * (i + jitter(random)) / n, r = radius(random);
      ring.push_back(v + Vec3<T>{snap(r * std::cos(angle)), snap(r * std::sin(angle)),
                                 snap(jitter(random) * r)});
    }
    std::vector<Triangle<T>> tris;
    bool proper = true;
    for (int i = 0; i < n; ++i) {
      tris.push_back({v, ring[i], ring[(i + 1) % n]});
      proper = proper && !degenerate(tris.back());
    }
    if (!proper) continue;
    for (int r = 0; r < 30; ++r) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      // A proper crossing of the fan: every triangle faces w the same way, none grazing.
      if (raykit::is_zero(w) || !crosses_cleanly(w, tris)) continue;
      const Ray<T> ray{v - T(steps(random)) * w, w};
      for (int orders = 0; orders < 8; ++orders) {
        int hits = 0;
        for (const Triangle<T>& tri : tris)
          hits += raykit::intersect(ray, permute(tri, permutations[random() % 6]),
                                    raykit::exact_half_open)
                      .has_value();
        CHECK(hits == 1);
      }
      ++rays;
    }
  }
  CHECK(rays > 1000);
}

namespace {

// A polynomial in the infinitesimal eps with integer coefficients (sparse: exponent ->
// coefficient), to multiply the symbolically perturbed ray out by brute force.
struct EpsPolynomial {
  std::map<int, long long> terms;
  EpsPolynomial(long long constant = 0) {  // NOLINT: implicit, like a number
    if (constant != 0) terms[0] = constant;
  }
  static EpsPolynomial power(int k) {
    EpsPolynomial p;
    p.terms[k] = 1;
    return p;
  }
  // The sign for every small enough eps > 0: that of the lowest-order nonzero coefficient.
  int sign() const {
    for (const auto& term : terms)
      if (term.second != 0) return term.second > 0 ? 1 : -1;
    return 0;
  }
};
EpsPolynomial operator+(const EpsPolynomial& p, const EpsPolynomial& q) {
  EpsPolynomial r = p;
  for (const auto& term : q.terms) r.terms[term.first] += term.second;
  return r;
}
EpsPolynomial operator-(const EpsPolynomial& p) {
  EpsPolynomial r = p;
  for (auto& term : r.terms) term.second = -term.second;
  return r;
}
EpsPolynomial operator-(const EpsPolynomial& p, const EpsPolynomial& q) { return p + -q; }
EpsPolynomial operator*(const EpsPolynomial& p, const EpsPolynomial& q) {
  EpsPolynomial r;
  for (const auto& s : p.terms)
    for (const auto& t : q.terms) r.terms[s.first + t.first] += s.second * t.second;
  return r;
}

template <class T>
Vec3<EpsPolynomial> constant(const Vec3<T>& v) {
  return {static_cast<long long>(v.x), static_cast<long long>(v.y), static_cast<long long>(v.z)};
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: exact_half_open is the closed test of the perturbed ray",
                   "[special]", float, double) {
  using T = TestType;
  // The rule as stated: decide with o' = o + (eps, eps^2, eps^4), d' = d + (eps^8, eps^16,
  // eps^32). Here U', V', W', n·(a - o') - t n·d' and n·d' are multiplied out as polynomials in
  // eps (integer inputs: integer coefficients), independently of the header's hand expansion,
  // and the closed test is applied to their signs for tiny eps. Small integer inputs make
  // nearly every configuration degenerate in some way (edges, vertices, coplanar, parallel,
  // t* = tmin / tmax, repeated vertices).
  std::mt19937_64 random(1990);
  std::uniform_int_distribution<int> small(-3, 3), kind(0, 5);
  const T inf = std::numeric_limits<T>::infinity();
  const EpsPolynomial eps = EpsPolynomial::power(1);
  const Vec3<EpsPolynomial> origin_shift{eps, EpsPolynomial::power(2), EpsPolynomial::power(4)};
  const Vec3<EpsPolynomial> dir_shift{EpsPolynomial::power(8), EpsPolynomial::power(16),
                                      EpsPolynomial::power(32)};
  int hits = 0, boundary = 0;
  for (int i = 0; i < 30000; ++i) {
    auto v = [&] { return Vec3<T>{T(small(random)), T(small(random)), T(small(random))}; };
    const Triangle<T> tri{v(), v(), v()};
    Ray<T> ray{v(), v()};
    switch (kind(random)) {
      case 1: ray.tmin = -inf; break;
      case 2: ray.tmax = T(small(random) + 3); break;
      case 3: ray.tmin = T(small(random)); ray.tmax = ray.tmin + T(kind(random)); break;
      case 4: ray.tmin = -inf; ray.tmax = T(small(random)); break;
      default: break;
    }
    if (!raykit::is_valid(ray)) continue;
    const Vec3<EpsPolynomial> o = constant(ray.origin) + origin_shift;
    const Vec3<EpsPolynomial> d = constant(ray.dir) + dir_shift;
    const Vec3<EpsPolynomial> a = constant(tri.a), b = constant(tri.b), c = constant(tri.c);
    const int u = raykit::dot(d, raykit::cross(b - o, c - o)).sign();
    const int w_ = raykit::dot(d, raykit::cross(a - o, b - o)).sign();
    const int v_ = raykit::dot(d, raykit::cross(c - o, a - o)).sign();
    const Vec3<EpsPolynomial> n = raykit::cross(b - a, c - a);
    const EpsPolynomial num = raykit::dot(n, a - o), den = raykit::dot(n, d);
    bool expected = u != 0 && u == v_ && v_ == w_;
    if (expected) {
      REQUIRE(den.sign() == u);  // U' + V' + W' = n·d'
      const auto side = [&](T t) {
        return (num - EpsPolynomial(static_cast<long long>(t)) * den).sign();
      };
      if (ray.tmin != -inf) expected = expected && side(ray.tmin) * u > 0;
      if (ray.tmax != inf) expected = expected && side(ray.tmax) * u < 0;
    }
    const Hit<T> hit = raykit::intersect(ray, tri, raykit::exact_half_open);
    INFO("case " << i);
    CHECK(hit.has_value() == expected);
    hits += expected;
    boundary += expected && raykit::classify(ray, tri) != TriangleRelation::interior;
  }
  CHECK(hits > 1000);
  CHECK(boundary > 200);
}

TEMPLATE_TEST_CASE("triangle: the perturbed edge sign is a sign, antisymmetric in the edge",
                   "[special]", float, double) {
  using T = TestType;
  // The neighbour across an edge sees it reversed: exactly the negated sign, never zero for a
  // proper edge, and the exact sign whenever that is nonzero.
  std::mt19937_64 random(77);
  std::uniform_int_distribution<int> small(-2, 2);
  int resolved = 0;
  for (int i = 0; i < 20000; ++i) {
    auto v = [&] { return wide(Vec3<T>{T(small(random)), T(small(random)), T(small(random))}); };
    const Vec3<double> p = v(), q = v(), o = v(), d = v();
    if (raykit::is_zero(d)) continue;
    const raykit::detail::ExactInput in{o, d, p, q, p, 0, std::numeric_limits<double>::infinity()};
    const int exact_sign = raykit::exact_arithmetic::ray_edge_sign(o, d, p, q);
    const int forward =
        exact_sign != 0 ? exact_sign : raykit::detail::perturbed_edge_sign(in, p, q);
    const int backward = raykit::exact_arithmetic::ray_edge_sign(o, d, q, p) != 0
                             ? raykit::exact_arithmetic::ray_edge_sign(o, d, q, p)
                             : raykit::detail::perturbed_edge_sign(in, q, p);
    CHECK(forward == -backward);
    CHECK((forward != 0) == (p != q));
    resolved += exact_sign == 0 && p != q;
  }
  CHECK(resolved > 1500);
}

TEMPLATE_TEST_CASE("triangle: exact_half_open hits are exact hits", "[special]", float, double) {
  using T = TestType;
  // On small-integer inputs (many edge, vertex and coplanar cases): a half-open hit is an exact
  // hit with the same t and barycentrics, never coplanar; an exact interior hit with tmin < t* <
  // tmax is a half-open hit.
  std::mt19937_64 random(8);
  std::uniform_int_distribution<int> small(-3, 3), bounds(0, 5);
  const T inf = std::numeric_limits<T>::infinity();
  int half_open_hits = 0, boundary_hits = 0;
  for (int i = 0; i < 40000; ++i) {
    auto v = [&] { return Vec3<T>{T(small(random)), T(small(random)), T(small(random))}; };
    const Triangle<T> tri{v(), v(), v()};
    Ray<T> ray{v(), v()};
    const int kind = bounds(random);
    if (kind == 1) ray.tmin = -inf;
    if (kind == 2) ray.tmax = T(small(random) + 4) / 2;
    if (kind == 3) ray = Ray<T>{ray.origin, ray.dir, -inf, inf};
    if (!raykit::is_valid(ray)) continue;
    const Hit<T> closed = raykit::intersect(ray, tri, raykit::exact);
    const Hit<T> half_open = raykit::intersect(ray, tri, raykit::exact_half_open);
    const TriangleRelation relation = raykit::classify(ray, tri);
    CHECK(closed.has_value() == (relation != TriangleRelation::miss));
    if (half_open) {
      ++half_open_hits;
      REQUIRE(closed);
      CHECK(relation != TriangleRelation::coplanar);
      CHECK(half_open->t == closed->t);
      CHECK(weights_of(*half_open) == weights_of(*closed));
      boundary_hits += relation != TriangleRelation::interior;
    } else if (relation == TriangleRelation::interior) {
      // Missed only at t* == tmin or tmax exactly.
      const auto compare = [&](T t) {
        return raykit::exact_arithmetic::plane_parameter_compare(wide(tri.a), wide(tri.b),
                                                                 wide(tri.c), wide(ray.origin),
                                                                 wide(ray.dir), t);
      };
      CHECK(((ray.tmin != -inf && compare(ray.tmin) == 0) ||
             (ray.tmax != inf && compare(ray.tmax) == 0)));
    }
    // Culling follows the facing for both methods.
    if (closed && relation != TriangleRelation::coplanar) {
      const bool front = facing(tri, ray.dir) < 0;
      CHECK(raykit::intersect(ray, tri, raykit::exact, Cull::back).has_value() == front);
      if (half_open)
        CHECK(raykit::intersect(ray, tri, raykit::exact_half_open, Cull::back).has_value() ==
              front);
    }
  }
  CHECK(half_open_hits > 1000);
  CHECK(boundary_hits > 100);
}

// ---- spawn_ray ----------------------------------------------------------------------------------

namespace {

// The units in the last place of T at |x|.
template <class T>
T ulp_of(T x) {
  x = std::abs(x);
  return std::nextafter(x, std::numeric_limits<T>::infinity()) - x;
}

// Checks spawn_ray from `hit` on `tri` in direction `dir`: the origin strictly on the side of
// the plane dir points to, no exact re-hit, and a small offset (in ulps of the coordinates).
// Returns the offset in ulps.
template <class T>
T check_spawn(const Triangle<T>& tri, const TriangleHit<T>& hit, const Vec3<T>& dir) {
  const Ray<T> ray = raykit::spawn_ray(tri, hit, dir);
  const int side = facing(tri, dir);
  const int origin_side = orient(tri, ray.origin);
  CHECK(origin_side != 0);
  if (side != 0) CHECK(origin_side == side);
  CHECK(ray.dir == dir);
  CHECK(ray.tmin == 0);
  CHECK(ray.tmax == std::numeric_limits<T>::infinity());
  CHECK_FALSE(raykit::intersect(ray, tri, raykit::exact));
  CHECK_FALSE(raykit::intersect(ray, tri, raykit::exact_half_open));
  const Vec3<T> p = hit.b0 * tri.a + hit.b1 * tri.b + hit.b2 * tri.c;
  T worst = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const T scale = std::max({std::abs(tri.a[k]), std::abs(tri.b[k]), std::abs(tri.c[k])});
    worst = std::max(worst, std::abs(ray.origin[k] - p[k]) / ulp_of(scale));
  }
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: spawn_ray leaves the triangle for good", "[special]", float, double) {
  using T = TestType;
  std::mt19937_64 random(668);
  std::uniform_real_distribution<T> exponent(-4, 4), unit(-1, 1), weight(0, 1);
  T worst_offset = 0;
  int spawned = 0;
  for (int i = 0; i < 3000; ++i) {
    // A triangle of size s around a centre up to 8 s away (coordinates ~ s), some of them
    // slivers; a hit of exact (and of watertight, moller_trumbore, projected: the bound covers
    // any method) at a random point, an edge point or a vertex.
    const T s = std::pow(T(10), exponent(random));
    const Vec3<T> centre = T(8) * s * Vec3<T>{unit(random), unit(random), unit(random)};
    Triangle<T> tri{centre + s * Vec3<T>{unit(random), unit(random), unit(random)},
                    centre + s * Vec3<T>{unit(random), unit(random), unit(random)},
                    centre + s * Vec3<T>{unit(random), unit(random), unit(random)}};
    if (i % 5 == 0) tri.c = tri.a + T(0.5) * (tri.b - tri.a) + T(1e-3) * s * random_unit<T>(random);
    const T w1 = weight(random), w2 = weight(random) * (1 - w1);
    Vec3<T> target = (1 - w1 - w2) * tri.a + w1 * tri.b + w2 * tri.c;
    if (i % 7 == 1) target = tri.b;
    const Vec3<T> dir = random_unit<T>(random);
    const Ray<T> ray{target - T(3) * s * dir, s * dir};
    for (int m = 0; m < 4; ++m) {
      const Hit<T> hit = m == 0   ? raykit::intersect(ray, tri, raykit::exact)
                         : m == 1 ? raykit::intersect(ray, tri, raykit::watertight)
                         : m == 2 ? raykit::intersect(ray, tri, raykit::moller_trumbore)
                                  : raykit::intersect(ray, tri, raykit::projected);
      if (!hit) continue;
      for (int r = 0; r < 6; ++r) {
        Vec3<T> out = random_unit<T>(random);
        if (r == 0) out = ray.dir;   // straight through
        if (r == 1) out = -ray.dir;  // straight back
        if (r == 2) {                // nearly tangent to the plane
          const Vec3<T> n = raykit::normalize(raykit::cross(tri.b - tri.a, tri.c - tri.a));
          out = raykit::cross(n, out) + T(1e-6) * n;
        }
        INFO("case " << i << " method " << m << " direction " << r);
        const T offset = check_spawn(tri, *hit, out);
        if (m == 0) worst_offset = std::max(worst_offset, offset);
        ++spawned;
      }
    }
  }
  WARN(type_name<T>() << ": spawn_ray offset from exact hits, worst " << worst_offset
                      << " ulp of the largest vertex coordinate");
  CHECK(spawned > 20000);
  CHECK(worst_offset <= 16);
  // An exactly hit vertex and an edge midpoint of the worked example, and spawn_ray_to: a target
  // on either side, the origin on the target's side, stopping short of it.
  const Triangle<T> tri = example_triangle<T>();
  for (const Ray<T>& ray : {Ray<T>{{0, 0, 5}, {0, 0, -1}}, Ray<T>{{2, 0, 5}, {0, 0, -1}},
                            Ray<T>{{1, 1, 1}, {1, 1, -3}}}) {
    const Hit<T> hit = raykit::intersect(ray, tri, raykit::exact);
    REQUIRE(hit);
    check_spawn(tri, *hit, Vec3<T>{1, 2, 3});
    check_spawn(tri, *hit, Vec3<T>{1, 2, -3});
    check_spawn(tri, *hit, Vec3<T>{1, 2, 0});  // parallel: either side, never a hit
    for (const Vec3<T>& target : {Vec3<T>{5, 6, 7}, Vec3<T>{-3, 1, -2}, Vec3<T>{1, 1, T(1e-3)}}) {
      const Ray<T> shadow = raykit::spawn_ray_to(tri, *hit, target);
      CHECK(orient(tri, shadow.origin) == orient(tri, target));
      CHECK(shadow.tmax < 1);
      CHECK(shadow.tmax > T(0.999));
      CHECK_FALSE(raykit::intersect(shadow, tri, raykit::exact));
      const Vec3<T> end = raykit::point_at(shadow, T(1));
      CHECK(raykit::length(end - target) <= 4 * std::numeric_limits<T>::epsilon() * 10);
    }
  }
  static_assert(noexcept(raykit::spawn_ray(Triangle<T>{}, TriangleHit<T>{}, Vec3<T>{})));
  static_assert(noexcept(raykit::spawn_ray_to(Triangle<T>{}, TriangleHit<T>{}, Vec3<T>{})));
}

// Regressions from the CGAL oracle ("coplanar and nearly coplanar", "parallel and nearly
// parallel", double): a subnormal direction component makes U, V, W and n·d smaller than
// double's normal range, where a plain double-double keeps only absolute precision; the
// barycentrics came back wrong by up to 1e15 ulp. Expected values: the exact rationals rounded
// to nearest (CGAL's oracle and Python's fractions agree); t = 0 exactly (the origin lies in
// the plane).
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

// fuzz_oracle finding: at these magnitudes the semi-static filter's edge-function values and
// their error bound overflow to inf, and "bound <= tolerance/2 |value|" (inf <= inf) used to
// accept them as accurate, so t = inf/inf = NaN. The oracle (CGAL) gives an interior hit at
// t = 0x1.f0bd58a03370bp-377; the exact methods must return it (within their 1 ulp; this is the
// correctly rounded value) with finite barycentrics in [0, 1].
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
