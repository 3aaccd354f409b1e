// raykit — closest_point(p, tri): the point of the closed triangle nearest to a point, its
// distance and its barycentrics.
//
// The region of p is found as in Ericson, Real-Time Collision Detection (2005), section 5.1.5,
// ClosestPtPointTriangle: the dot products d1..d6 of the edges ab, ac with p - a, p - b, p - c
// decide the three vertex regions, the scalar triple products va, vb, vc (their 2x2 minors) the
// three edge regions, and what remains is the face. Every one of these signs is exact (sign_of,
// raykit/exact/sign.hpp: a filtered evaluation, expansions when the filter cannot decide), so
// the region is the exact closest feature of the triangle for every finite input; the divisions
// are deferred until it is known. The distance is then that feature's formula, evaluated to a
// small relative error at any magnitude (scaled_value_of) and rounded once to T:
//   vertex v   |p - v|
//   edge st    |(p - s) x (t - s)| / |t - s|
//   face       |n . (p - a)| / |n|,   n = (b - a) x (c - a)
// never |p - q| of a rounded point q, which loses all relative accuracy for p near the triangle.
// Proof of the bound: docs/proofs/closest-point.md
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/filtered.hpp"
#include "raykit/exact/parameter.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

template <class T>
struct TriangleClosestPoint {
  Vec3<T> point;  // the closest point of the closed triangle to p, = b0 a + b1 b + b2 c
  T distance;     // |p - point| of the exact closest point, rounded (accuracy: below)
  T b0, b1, b2;   // its barycentrics: >= 0, summing to 1 within rounding
};

// The contract (proof: docs/proofs/closest-point.md), for every finite p and triangle:
// - distance: the exact distance x from p to the closed triangle, rounded to T: within 1 ulp
//   of the correctly rounded x (RN_T(x) or a neighbour), and RN_T(x) itself unless x lies
//   within relative 2^-45 (float) / 2^-89 (double) of a midpoint between two T values. A
//   distance beyond T's range is +inf, one below it the correctly rounded subnormal or +0;
//   p on the triangle gives exactly 0. Measured against CGAL's exact distance (the [oracle]
//   families of tests/triangle/closest_point_test.cpp, 440,000 cases): correctly rounded in
//   every case.
// - b0, b1, b2: the exact closest point's barycentrics, each >= 0 and within 1 ulp of its
//   correctly rounded value (a vertex gives the unit vector exactly, an edge an exact 0 for the
//   opposite vertex); so |b0 + b1 + b2 - 1| <= 3 u (1 + 2u), u = 2^-24 (float) / 2^-53 (double).
// - point: b0 a + b1 b + b2 c evaluated in T from the returned barycentrics (a vertex exactly,
//   an edge from its two terms): each component within gamma_3 (b0 |a_i| + b1 |b_i| + b2 |c_i|)
//   of that expression's exact value, gamma_3 = 3u / (1 - 3u) (Higham, Accuracy and Stability
//   of Numerical Algorithms, 2nd ed., section 3.1), plus 2 denorm_min of T where the products
//   underflow.
// std::nullopt only when p or a vertex has a NaN or infinite coordinate. A degenerate triangle
// (zero area, decided exactly) is handled as the segment or point it is: the segment between
// its two farthest vertices, the third vertex's barycentric 0.
template <class T>
[[nodiscard]] std::optional<TriangleClosestPoint<T>> closest_point(const Vec3<T>& p,
                                                                   const Triangle<T>& tri) noexcept;

namespace closest_point_polynomials {

// Ericson's dot products are all dot(to - from, p - at): d1 = ab.ap is Dot(p, a, b, a),
// d2 = ac.ap (p, a, c, a), d3 = ab.bp (p, a, b, b), d4 = ac.bp (p, a, c, b), d5 = ab.cp
// (p, a, b, c), d6 = ac.cp (p, a, c, c); d4 - d3 = bc.bp is (p, b, c, b), d5 - d6 = cb.cp (p, c, b, c).
struct Dot {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& from, const Vec3<P>& to, const Vec3<P>& at) const {
    return dot(to - from, p - at);
  }
};
// Ericson's vc = d1 d4 - d3 d2, vb = d5 d2 - d1 d6, va = d3 d6 - d5 d4: the numerators of the
// barycentrics of p's projection onto the plane (n . (bp x cp) and its rotations), degree 4.
struct Va {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    return Dot{}(p, a, b, b) * Dot{}(p, a, c, c) - Dot{}(p, a, b, c) * Dot{}(p, a, c, b);
  }
};
struct Vb {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    return Dot{}(p, a, b, c) * Dot{}(p, a, c, a) - Dot{}(p, a, b, a) * Dot{}(p, a, c, c);
  }
};
struct Vc {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    return Dot{}(p, a, b, a) * Dot{}(p, a, c, b) - Dot{}(p, a, b, b) * Dot{}(p, a, c, a);
  }
};
// |v - w|^2
struct SquaredDistance {
  template <class P>
  auto operator()(const Vec3<P>& v, const Vec3<P>& w) const {
    const auto difference = v - w;
    return dot(difference, difference);
  }
};
// |(p - s) x (t - s)|^2: the squared distance to the line st times |t - s|^2.
struct EdgeNumerator {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& s, const Vec3<P>& t) const {
    const auto area = cross(p - s, t - s);
    return dot(area, area);
  }
};
// (n . (p - a))^2, n = (b - a) x (c - a): the squared distance to the plane times |n|^2.
struct FaceNumerator {
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    const auto height = dot(cross(b - a, c - a), p - a);
    return height * height;
  }
};
// |n|^2 = va + vb + vc (Lagrange's identity), zero exactly for a degenerate triangle.
struct NormalSquared {
  template <class P>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    const auto n = cross(b - a, c - a);
    return dot(n, n);
  }
};

}  // namespace closest_point_polynomials

namespace detail {

// The relative accuracy asked of the distance's numerator and denominator (docs/proofs/
// closest-point.md#rounding): 2^-46 for float (within reach of the double filter), 2^-90 for
// double (the double-double filter's); the barycentrics use value_tolerance<T>.
template <class T>
inline constexpr double distance_tolerance = std::is_same_v<T, float> ? 0x1p-46 : 0x1p-90;

template <class T>
[[nodiscard]] T distance_from_squares(const exact_arithmetic::ScaledDoubleDouble& numerator,
                                      const exact_arithmetic::ScaledDoubleDouble& denominator) noexcept {
  return exact_arithmetic::square_root_of_quotient_rounded<T>(numerator, denominator);
}

// The closest point is vertex `index` of tri.
template <class T>
[[nodiscard]] TriangleClosestPoint<T> vertex_closest_point(const Vec3<T>& p, const Triangle<T>& tri,
                                                           std::size_t index) noexcept {
  namespace ea = exact_arithmetic;
  const std::array<const Vec3<T>*, 3> vertices{&tri.a, &tri.b, &tri.c};
  const Vec3<T>& v = *vertices[index];
  std::array<T, 3> weights{};
  weights[index] = 1;
  const T distance = distance_from_squares<T>(
      ea::scaled_value_of(distance_tolerance<T>, closest_point_polynomials::SquaredDistance{}, p, v),
      ea::ScaledDoubleDouble{{1, 0}, 0});
  return {v, distance, weights[0], weights[1], weights[2]};
}

// The closest point lies inside edge st (vertices `from`, `to`), an exact case of positive
// length: weight of t = ((p - s) . (t - s)) / |t - s|^2 (Ericson's v = d1 / (d1 - d3) for ab),
// weight of s = ((p - t) . (s - t)) / |t - s|^2, both >= 0 exactly, each rounded once.
template <class T>
[[nodiscard]] TriangleClosestPoint<T> edge_closest_point(const Vec3<T>& p, const Triangle<T>& tri,
                                                         std::size_t from, std::size_t to) noexcept {
  namespace ea = exact_arithmetic;
  namespace polynomials = closest_point_polynomials;
  constexpr double tolerance = ea::value_tolerance<T>;
  const std::array<const Vec3<T>*, 3> vertices{&tri.a, &tri.b, &tri.c};
  const Vec3<T>& s = *vertices[from];
  const Vec3<T>& t = *vertices[to];
  const ea::ScaledDoubleDouble length_squared =
      ea::scaled_value_of(distance_tolerance<T>, polynomials::SquaredDistance{}, t, s);
  std::array<T, 3> weights{};
  weights[to] = ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, polynomials::Dot{}, p, s, t, s),
                                        length_squared) + T(0);
  weights[from] = ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, polynomials::Dot{}, p, t, s, t),
                                          length_squared) + T(0);
  const T distance = distance_from_squares<T>(
      ea::scaled_value_of(distance_tolerance<T>, polynomials::EdgeNumerator{}, p, s, t), length_squared);
  return {weights[from] * s + weights[to] * t, distance, weights[0], weights[1], weights[2]};
}

// The closest point is p's projection into the face: barycentrics va, vb, vc over |n|^2
// (Ericson's v = vb / (va + vb + vc), w = vc / (va + vb + vc)), all > 0 here.
template <class T>
[[nodiscard]] TriangleClosestPoint<T> face_closest_point(const Vec3<T>& p, const Triangle<T>& tri) noexcept {
  namespace ea = exact_arithmetic;
  namespace polynomials = closest_point_polynomials;
  constexpr double tolerance = ea::value_tolerance<T>;
  const Vec3<T>&a = tri.a, &b = tri.b, &c = tri.c;
  const ea::ScaledDoubleDouble normal_squared =
      ea::scaled_value_of(distance_tolerance<T>, polynomials::NormalSquared{}, a, b, c);
  const T b0 = ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, polynomials::Va{}, p, a, b, c), normal_squared);
  const T b1 = ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, polynomials::Vb{}, p, a, b, c), normal_squared);
  const T b2 = ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, polynomials::Vc{}, p, a, b, c), normal_squared);
  const T distance = distance_from_squares<T>(
      ea::scaled_value_of(distance_tolerance<T>, polynomials::FaceNumerator{}, p, a, b, c), normal_squared);
  return {b0 * a + b1 * b + b2 * c, distance, b0, b1, b2};
}

// A degenerate triangle (n == 0 exactly: collinear or coincident vertices) is the segment
// between its two farthest vertices (the longest edge, by exact comparisons of squared lengths),
// or a point when all three coincide; on the segment, the vertex regions are those of
// Ericson's ClosestPtPointSegment (section 5.1.2).
template <class T>
[[nodiscard]] TriangleClosestPoint<T> degenerate_closest_point(const Vec3<T>& p, const Triangle<T>& tri) noexcept {
  namespace polynomials = closest_point_polynomials;
  using exact_arithmetic::sign_of;
  const std::array<const Vec3<T>*, 3> vertices{&tri.a, &tri.b, &tri.c};
  // Edges as (from, to); the longest wins, ties to the first.
  const std::array<std::array<std::size_t, 2>, 3> edges{{{0, 1}, {0, 2}, {1, 2}}};
  const auto longer = [&](const std::array<std::size_t, 2>& e, const std::array<std::size_t, 2>& f) {
    const auto difference = [](const auto& s, const auto& t, const auto& u, const auto& v) {
      return polynomials::SquaredDistance{}(t, s) - polynomials::SquaredDistance{}(v, u);
    };
    return sign_of(difference, *vertices[e[0]], *vertices[e[1]], *vertices[f[0]], *vertices[f[1]]) > 0;
  };
  std::array<std::size_t, 2> longest = edges[0];
  for (std::size_t i = 1; i < 3; ++i) {
    if (longer(edges[i], longest)) longest = edges[i];
  }
  const std::size_t from = longest[0], to = longest[1];
  const Vec3<T>& s = *vertices[from];
  const Vec3<T>& t = *vertices[to];
  if (sign_of(polynomials::SquaredDistance{}, t, s) == 0) return vertex_closest_point(p, tri, from);
  if (sign_of(polynomials::Dot{}, p, s, t, s) <= 0) return vertex_closest_point(p, tri, from);
  if (sign_of(polynomials::Dot{}, p, t, s, t) <= 0) return vertex_closest_point(p, tri, to);
  return edge_closest_point(p, tri, from, to);
}

}  // namespace detail

template <class T>
[[nodiscard]] std::optional<TriangleClosestPoint<T>> closest_point(const Vec3<T>& p,
                                                                   const Triangle<T>& tri) noexcept {
  namespace polynomials = closest_point_polynomials;
  using exact_arithmetic::sign_of;
  if (!(is_finite(p) && is_finite(tri.a) && is_finite(tri.b) && is_finite(tri.c))) return std::nullopt;
  const Vec3<T>&a = tri.a, &b = tri.b, &c = tri.c;
  if (sign_of(polynomials::NormalSquared{}, a, b, c) == 0) return detail::degenerate_closest_point(p, tri);
  // Ericson's d1..d6 and va, vb, vc evaluated once with a rigorous error bound (Filtered, the
  // first stage of sign_of); a sign the bound cannot decide is recomputed exactly by sign_of
  // from the same polynomial (d4 - d3 is bc . bp, d5 - d6 is cb . cp).
  using exact_arithmetic::Filtered;
  const auto filtered = [](const Vec3<T>& v) {
    return Vec3<Filtered>{double(v.x), double(v.y), double(v.z)};
  };
  const Vec3<Filtered> fp = filtered(p), fa = filtered(a), fb = filtered(b), fc = filtered(c);
  const polynomials::Dot dot_product;
  const Filtered d1 = dot_product(fp, fa, fb, fa), d2 = dot_product(fp, fa, fc, fa),
                 d3 = dot_product(fp, fa, fb, fb), d4 = dot_product(fp, fa, fc, fb),
                 d5 = dot_product(fp, fa, fb, fc), d6 = dot_product(fp, fa, fc, fc);
  const auto sign = [](const Filtered& value, const auto& polynomial, const auto&... inputs) {
    if (const auto certain = value.certain_sign()) return *certain;
    return sign_of(polynomial, inputs...);
  };
  const auto d = [&](const Filtered& value, const Vec3<T>& from, const Vec3<T>& to, const Vec3<T>& at) {
    return sign(value, dot_product, p, from, to, at);
  };
  // Vertex region a: d1 <= 0 and d2 <= 0.
  if (d(d1, a, b, a) <= 0 && d(d2, a, c, a) <= 0) return detail::vertex_closest_point(p, tri, 0);
  // Vertex region b: d3 >= 0 and d4 <= d3.
  if (d(d3, a, b, b) >= 0 && d(d4 - d3, b, c, b) <= 0) return detail::vertex_closest_point(p, tri, 1);
  // Edge region ab: vc <= 0, d1 >= 0, d3 <= 0.
  if (sign(d1 * d4 - d3 * d2, polynomials::Vc{}, p, a, b, c) <= 0 && d(d1, a, b, a) >= 0 && d(d3, a, b, b) <= 0) {
    return detail::edge_closest_point(p, tri, 0, 1);
  }
  // Vertex region c: d6 >= 0 and d5 <= d6.
  if (d(d6, a, c, c) >= 0 && d(d5 - d6, c, b, c) <= 0) return detail::vertex_closest_point(p, tri, 2);
  // Edge region ac: vb <= 0, d2 >= 0, d6 <= 0.
  if (sign(d5 * d2 - d1 * d6, polynomials::Vb{}, p, a, b, c) <= 0 && d(d2, a, c, a) >= 0 && d(d6, a, c, c) <= 0) {
    return detail::edge_closest_point(p, tri, 0, 2);
  }
  // Edge region bc: va <= 0, d4 - d3 >= 0, d5 - d6 >= 0.
  if (sign(d3 * d6 - d5 * d4, polynomials::Va{}, p, a, b, c) <= 0 && d(d4 - d3, b, c, b) >= 0 &&
      d(d5 - d6, c, b, c) >= 0) {
    return detail::edge_closest_point(p, tri, 1, 2);
  }
  return detail::face_closest_point(p, tri);
}

}  // namespace raykit
