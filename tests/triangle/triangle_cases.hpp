// The shared helpers of the triangle tests (tests/triangle_test.cpp and tests/triangle/*_test.cpp):
// vertex permutations, the long double reference, the well-conditioned family, the worked-example
// triangle and the checks built on them, and the exact signs the exact methods' tests use.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "raykit/triangle.hpp"
#include "support/ulp.hpp"

namespace triangle_cases {

using raykit::Cull;
using raykit::Ray;
using raykit::Triangle;
using raykit::TriangleHit;
using raykit::Vec3;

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
inline constexpr std::array<Permutation, 6> permutations{{{{0, 1, 2}},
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

// A well-conditioned oblique case at decimal scales (1e-8 / 1e8 in float, 1e-20 / 1e20 in
// double), the direction scaled with the coordinates or not: f(ray, tri, scale, dir_scaled).
template <class T, class F>
void for_each_decimal_scale(F&& f) {
  const T decimal = std::is_same_v<T, float> ? T(1e8) : T(1e20);
  const Triangle<T> base{{0.1, -0.2, 0.3}, {1.7, 0.1, -0.4}, {-0.3, 1.9, 0.2}};
  const Vec3<T> target = T(0.3) * base.a + T(0.45) * base.b + T(0.25) * base.c;
  const Vec3<T> origin = target + Vec3<T>{0.7, -1.3, 4.1};
  for (T s : {decimal, T(1) / decimal}) {
    const Triangle<T> tri{s * base.a, s * base.b, s * base.c};
    for (bool scale_dir : {false, true})
      f(Ray<T>{s * origin, scale_dir ? s * (target - origin) : target - origin}, tri, s, scale_dir);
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

// The bounds asserted by the accuracy tests (and stated in each method's header), per method
// and precision: the worst measured over 1.2e6 cases of the well-conditioned family (six seeds)
// with a margin of about 1.3 to 2: t in ulps, the barycentrics' absolute error,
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

// The accuracy test of one fast method on the well-conditioned family (2e4 cases, fixed seed)
// against the long double reference, with the bounds above.
template <class T, class Method>
void check_accuracy(Method method, const char* name) {
  constexpr int cases = 20000;
  std::mt19937_64 random(0x5eed);
  std::vector<Case<T>> family;
  for (int i = 0; i < cases; ++i) family.push_back(well_conditioned_case<T>(random));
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
}

// ---- [watertight] shared edges and vertices -------------------------------------------------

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

// ---- the exact methods ------------------------------------------------------------------------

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

}  // namespace triangle_cases
