// raykit — the ray/triangle intersection decided exactly: classify and the exact method.
//
//   classify(ray, tri)                        where the ray first meets the closed triangle
//   intersect(ray, tri, raykit::exact [, cull])   a hit iff CGAL's exact do_intersect says so
//   decide(ray, tri, raykit::exact [, cull]), finalize(ray, tri, candidate)
//                                             the same in two stages: the decision with an
//                                             enclosure of t, then the hit's t and barycentrics
//   has_zero_area(tri)                        zero area, decided exactly
//
// Every decision is the exact sign of a polynomial in the input coordinates (exact/predicates.hpp:
// a floating-point filter with a proven bound, expansion arithmetic (Shewchuk 1997) only when
// the filter cannot decide); float inputs are widened to double exactly first. For a ray o + t d
// and the triangle a, b, c (n = (b - a) x (c - a)) the quantities are the edge functions
//   U = d·((b - o) x (c - o)),  V = d·((c - o) x (a - o)),  W = d·((a - o) x (b - o))
// (U + V + W = n·d) and the plane parameter t* = n·(a - o) / (n·d).
// Proofs: docs/proofs/triangle-exact.md.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "raykit/coplanar.hpp"
#include "raykit/exact/parameter.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// Where a ray meets a triangle (classify): the first point of the intersection within
// [tmin, tmax] lies in the interior, on an edge (not a vertex), or on a vertex; coplanar: the
// ray lies in the triangle's plane and meets the closed triangle; miss: otherwise, for an
// invalid ray, a non-finite vertex or a degenerate (zero-area, exactly) triangle.
enum class TriangleRelation { miss, interior, edge, vertex, coplanar };

// Zero area, decided exactly: (b - a) x (c - a) is exactly the zero vector (coincident or
// collinear vertices), or a vertex is not finite. The exact methods never hit such a triangle;
// the fast methods' test (detail::is_hittable) is in floating point and can differ from this
// one only where the normal's components round to zero or away from it.
template <class T>
[[nodiscard]] bool has_zero_area(const Triangle<T>& tri) noexcept {
  if (!is_finite(tri.a) || !is_finite(tri.b) || !is_finite(tri.c)) return true;
  const Vec3<double> a = convert<double>(tri.a), b = convert<double>(tri.b),
                     c = convert<double>(tri.c);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (exact_arithmetic::normal_component_sign(a, b, c, axis) != 0) return false;
  }
  return true;
}

namespace detail {

// The inputs of an exact test, widened exactly to double (float -> double is exact).
struct ExactInput {
  Vec3<double> o, d, a, b, c;
  double tmin, tmax;
};

template <class T>
[[nodiscard]] ExactInput widen_exactly(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  return {convert<double>(ray.origin), convert<double>(ray.dir), convert<double>(tri.a),
          convert<double>(tri.b),      convert<double>(tri.c), ray.tmin,
          ray.tmax};
}

// The cheap rejections the exact methods start with: an invalid ray, a non-finite vertex, or
// bounds that hold no finite t (tmin = +inf or tmax = -inf, which is_valid accepts). Zero area
// is decided exactly later, and only when U = V = W = 0.
template <class T>
[[nodiscard]] bool exactly_testable(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  return is_valid(ray) && is_finite(tri.a) && is_finite(tri.b) && is_finite(tri.c) &&
         ray.tmin != infinity<T> && ray.tmax != -infinity<T>;
}

// Signs of the edge functions that cannot all be right for one side: some < 0 and some > 0.
[[nodiscard]] constexpr bool mixed_signs(int u, int v, int w) noexcept {
  return (u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0);
}

// sign(n·(a - o) - t n·d), n·d = U + V + W, at a bound t: from the semi-static filters' values
// (exact_arithmetic::plane_crossing_values, combined in Filtered arithmetic, which keeps their
// bounds) when they decide it, else exactly (plane_parameter_compare).
[[nodiscard]] inline int plane_parameter_compare(const ExactInput& in, const exact_arithmetic::PlaneCrossingValues& values,
                                                 double t) noexcept {
  using exact_arithmetic::Filtered;
  const auto bounded = [](const exact_arithmetic::BoundedValue& x) { return Filtered::with_error(x.value, x.error_bound); };
  const Filtered difference = bounded(values.N) - Filtered(t) * (bounded(values.U) + bounded(values.V) + bounded(values.W));
  if (const auto sign = difference.certain_sign()) return *sign;
  return exact_arithmetic::plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, t);
}

// t* in [tmin, tmax], given den_sign = sign(n·d) != 0: sign(t - t*) is
// -den_sign sign(n·(a - o) - t n·d), decided by the one range rule
// (exact_arithmetic::locate_parameter). `sign` maps each exact sign to the sign used: the
// identity for exact, the perturbed sign for exact_half_open.
template <class Sign>
[[nodiscard]] bool plane_parameter_in_range(const ExactInput& in, const exact_arithmetic::PlaneCrossingValues& values,
                                            int den_sign, const Sign& sign) noexcept {
  const auto compare = [&](double t) { return -den_sign * sign(plane_parameter_compare(in, values, t)); };
  return exact_arithmetic::locate_parameter(in.tmin, in.tmax, compare) !=
         exact_arithmetic::ParameterPosition::outside;
}

// The edges of a triangle in the order of U, V, W: edge e is opposite vertex e (bc, ca, ab).
struct TriangleEdges {
  std::array<const Vec3<double>*, 3> from, to;
  explicit TriangleEdges(const ExactInput& in) noexcept
      : from{&in.b, &in.c, &in.a}, to{&in.c, &in.a, &in.b} {}
};

// A coplanar ray's overlap with the triangle, from coplanar_overlap.
struct CoplanarEntry {
  bool hit = false;
  int edge = -1;            // the edge whose line holds the smallest t; -1: the smallest t is tmin
  std::size_t dropped = 0;  // the projection's dropped axis k
};

// U = V = W = 0: a degenerate triangle (n = 0, decided exactly: a miss) or a coplanar ray, which
// the coplanar solver (raykit/coplanar.hpp, shared with the exact polygon) decides in the
// projection dropping the largest exactly nonzero component of n. Its first contact lies on
// the line of two vertices, which for a triangle is always an edge.
// Proof that nothing else gives U = V = W = 0: docs/proofs/triangle-exact.md#zero-edge-functions
[[nodiscard]] inline CoplanarEntry coplanar_overlap(const ExactInput& in) noexcept {
  std::array<int, 3> normal_sign{};
  for (std::size_t k = 0; k < 3; ++k)
    normal_sign[k] = exact_arithmetic::normal_component_sign(in.a, in.b, in.c, k);
  if (normal_sign[0] == 0 && normal_sign[1] == 0 && normal_sign[2] == 0) return {};
  const Vec3<double> approximate = cross(in.b - in.a, in.c - in.a);  // only to pick the axis
  std::size_t dropped = 3;
  for (std::size_t k = 0; k < 3; ++k)
    if (normal_sign[k] != 0 &&
        (dropped == 3 || std::abs(approximate[k]) > std::abs(approximate[dropped])))
      dropped = k;
  const std::array<const Vec3<double>*, 3> vertices{&in.a, &in.b, &in.c};
  const CoplanarContact contact = coplanar_first_contact(
      [&vertices](std::size_t i) { return *vertices[i]; }, 3, in.o, in.d, in.tmin, in.tmax, dropped);
  switch (contact.kind) {
    case CoplanarContact::Kind::miss:
      return {};
    case CoplanarContact::Kind::at_tmin:
      return {true, -1, dropped};
    case CoplanarContact::Kind::on_line:
      break;
  }
  // Edge e is opposite vertex e (TriangleEdges): the edge of vertices i and j is 3 - i - j.
  return {true, static_cast<int>(3 - contact.from - contact.to), dropped};
}

// The exact decision shared by classify and intersect(..., exact): mixed edge signs miss
// before any t work; U = V = W = 0 is coplanar or degenerate; otherwise a hit iff t* lies in
// [tmin, tmax] (then n·d != 0: same-signed terms cannot cancel). Culling reads the facing from
// the exact sign of n·d; a coplanar hit has no facing and is never culled.
// Proof: docs/proofs/triangle-exact.md#the-decision
struct ExactDecision {
  TriangleRelation relation = TriangleRelation::miss;
  exact_arithmetic::EdgeSigns signs{};
  exact_arithmetic::PlaneCrossingValues values{};  // of a plane crossing: U, V, W, n·(a - o), filtered
  CoplanarEntry coplanar{};
};

[[nodiscard]] inline ExactDecision decide_exact(const ExactInput& in, Cull cull) noexcept {
  ExactDecision decision;
  decision.signs = exact_arithmetic::ray_triangle_edge_signs(in.o, in.d, in.a, in.b, in.c);
  const int u = decision.signs.u, v = decision.signs.v, w = decision.signs.w;
  if (mixed_signs(u, v, w)) return decision;
  if (u == 0 && v == 0 && w == 0) {
    decision.coplanar = coplanar_overlap(in);
    if (decision.coplanar.hit) decision.relation = TriangleRelation::coplanar;
    return decision;
  }
  const int den_sign = u + v + w > 0 ? 1 : -1;  // the common sign: n·d = U + V + W
  if (culled(cull, den_sign < 0)) return decision;
  decision.values = exact_arithmetic::plane_crossing_values(in.o, in.d, in.a, in.b, in.c);
  if (!plane_parameter_in_range(in, decision.values, den_sign, [](int sign) { return sign; })) return decision;
  const int zeros = (u == 0) + (v == 0) + (w == 0);
  decision.relation = zeros == 0   ? TriangleRelation::interior
                      : zeros == 1 ? TriangleRelation::edge
                                   : TriangleRelation::vertex;
  return decision;
}

// t and barycentrics of a hit with n·d != 0 (exact and exact_half_open): t = n·(a - o) / (n·d),
// b0 = U / (n·d), b1 = V / (n·d), b2 = W / (n·d), each within 1 ulp of its correctly rounded
// value (rounded_quotient); an exactly zero edge function gives an exactly zero barycentric.
// U, V, W and n·(a - o) are plane_crossing_values' doubles when their bounds meet
// value_tolerance (meets_tolerance: for float T, wherever the values are not tiny against the
// filters' scales), else scaled_value_of; n·d = U + V + W (like signs: as accurate as they are).
// Proof: docs/proofs/triangle-exact.md#t-and-barycentrics
template <class T>
[[nodiscard]] TriangleHit<T> plane_crossing_hit(const ExactInput& in, const exact_arithmetic::EdgeSigns& signs,
                                                const exact_arithmetic::PlaneCrossingValues& values) noexcept {
  namespace ea = exact_arithmetic;
  using ea::ScaledDoubleDouble;
  constexpr double tolerance = ea::value_tolerance<T>;
  // The filter's value when its bound meets the tolerance, else the value to that tolerance.
  const auto value = [&](const ea::BoundedValue& filtered, const auto& polynomial, const auto&... inputs) {
    if (ea::meets_tolerance(filtered.value, filtered.error_bound, tolerance)) return ScaledDoubleDouble{{filtered.value, 0}, 0};
    return ea::scaled_value_of(tolerance, polynomial, inputs...);
  };
  const auto edge_value = [&](int sign, const ea::BoundedValue& filtered, const Vec3<double>& p, const Vec3<double>& q) {
    if (sign == 0) return ScaledDoubleDouble{{0, 0}, 0};
    return value(filtered, ea::polynomials::RayEdgeValue{}, in.o, in.d, p, q);
  };
  const ScaledDoubleDouble U = edge_value(signs.u, values.U, in.b, in.c);
  const ScaledDoubleDouble V = edge_value(signs.v, values.V, in.c, in.a);
  const ScaledDoubleDouble W = edge_value(signs.w, values.W, in.a, in.b);
  const ScaledDoubleDouble den = ea::like_signed_sum(U, V, W);
  const ScaledDoubleDouble num = value(values.N, ea::polynomials::PlaneNumerator{}, in.a, in.b, in.c, in.o);
  return {ea::returned_parameter(ea::rounded_quotient<T>(num, den), static_cast<T>(in.tmin), static_cast<T>(in.tmax)),
          positive_zero(ea::rounded_quotient<T>(U, den)), positive_zero(ea::rounded_quotient<T>(V, den)),
          positive_zero(ea::rounded_quotient<T>(W, den))};
}

// t and barycentrics of a coplanar hit: the smallest point of the overlap, tmin (entry.edge ==
// -1) or the entering edge's bound -alpha_e/beta_e; the weight of the vertex opposite edge f is
// E_f(t) / n[k], i.e. (alpha_f + tmin beta_f) / n[k] or (alpha_f beta_e - alpha_e beta_f) /
// (beta_e n[k]), each an exact rational rounded by rounded_quotient; exactly 0 for the entering
// edge, so a ray entering through a vertex gets the unit vector.
template <class T>
[[nodiscard]] TriangleHit<T> coplanar_hit(const ExactInput& in,
                                          const CoplanarEntry& entry) noexcept {
  namespace ea = exact_arithmetic;
  namespace polynomials = ea::polynomials;
  using ea::rounded_quotient;
  using ea::scaled_value_of;
  constexpr double tolerance = ea::value_tolerance<T>;
  const std::size_t k = entry.dropped;
  const TriangleEdges edges(in);
  std::array<T, 3> weights{};
  T t;
  if (entry.edge < 0) {
    t = static_cast<T>(in.tmin);
    const ea::ScaledDoubleDouble area = scaled_value_of(tolerance, polynomials::ProjectedArea{k}, in.a, in.b, in.c);
    for (int f = 0; f < 3; ++f)
      weights[f] = rounded_quotient<T>(
          scaled_value_of(tolerance, polynomials::CoplanarEdgeAt{k}, *edges.from[f], *edges.to[f], in.o, in.d, in.tmin),
          area);
  } else {
    const int e = entry.edge;
    const Vec3<double>& pe = *edges.from[e];
    const Vec3<double>& qe = *edges.to[e];
    t = rounded_quotient<T>(ea::negated(scaled_value_of(tolerance, polynomials::CoplanarAlpha{k}, pe, qe, in.o)),
                            scaled_value_of(tolerance, polynomials::CoplanarBeta{k}, pe, qe, in.d));
    const ea::ScaledDoubleDouble denominator =
        scaled_value_of(tolerance, polynomials::CoplanarBetaTimesArea{k}, pe, qe, in.d, in.a, in.b, in.c);
    for (int f = 0; f < 3; ++f) {
      if (f == e) continue;  // on edge e's line: exactly 0
      weights[f] = rounded_quotient<T>(scaled_value_of(tolerance, polynomials::CoplanarBoundDifference{k}, pe, qe,
                                                       *edges.from[f], *edges.to[f], in.o, in.d),
                                       denominator);
    }
  }
  return {ea::returned_parameter(t, static_cast<T>(in.tmin), static_cast<T>(in.tmax)), positive_zero(weights[0]),
          positive_zero(weights[1]), positive_zero(weights[2])};
}

// The enclosure [lower, upper] of a plane crossing's exact t* = N / (U + V + W) from the filtered
// values and their bounds, widened outward to T and by one more ulp on each side (so that it also
// holds the t that plane_crossing_hit returns, which is within 1 ulp of RN(t*)), clamped into
// [tmin, tmax] (which holds t*); [tmin, tmax] itself when the bounds give none.
// Proof: docs/proofs/triangle-exact.md#two-stages
template <class T>
[[nodiscard]] std::array<T, 2> parameter_enclosure(const ExactInput& in, const exact_arithmetic::PlaneCrossingValues& values) noexcept {
  using exact_arithmetic::Filtered;
  const T tmin = static_cast<T>(in.tmin), tmax = static_cast<T>(in.tmax);
  const auto bounded = [](const exact_arithmetic::BoundedValue& x) { return Filtered::with_error(x.value, x.error_bound); };
  Filtered numerator = bounded(values.N);
  Filtered denominator = bounded(values.U) + bounded(values.V) + bounded(values.W);
  if (denominator.value() < 0) numerator = -numerator, denominator = -denominator;
  const double N = numerator.value(), eN = numerator.error(), D = denominator.value(), eD = denominator.error();
  if (!(std::isfinite(N) && std::isfinite(eN) && std::isfinite(D) && std::isfinite(eD) && D - eD > 0)) return {tmin, tmax};
  // The extreme quotients of N in [N - eN, N + eN] over D in [D - eD, D + eD] (D - eD > 0), each
  // computed with at most three roundings (relative 3u each way) and so moved outward by 8u
  // relative plus the smallest subnormal.
  const double low_numerator = N - eN, high_numerator = N + eN;
  const double low = low_numerator / (low_numerator >= 0 ? D + eD : D - eD);
  const double high = high_numerator / (high_numerator >= 0 ? D - eD : D + eD);
  constexpr double margin = 8 * 0x1p-53;
  const double lower = low - std::abs(low) * margin - 0x1p-1074, upper = high + std::abs(high) * margin + 0x1p-1074;
  constexpr T infinity = std::numeric_limits<T>::infinity();
  T lower_t = static_cast<T>(lower), upper_t = static_cast<T>(upper);
  if (static_cast<double>(lower_t) > lower) lower_t = std::nextafter(lower_t, -infinity);
  if (static_cast<double>(upper_t) < upper) upper_t = std::nextafter(upper_t, infinity);
  lower_t = std::nextafter(lower_t, -infinity);
  upper_t = std::nextafter(upper_t, infinity);
  return {std::max(lower_t, tmin), std::min(upper_t, tmax)};
}

// The two stages every exact-method entry point runs. decided_hit: the decision of a hit (none
// for a miss) with the widened inputs it was made on; constructed_hit: its t and barycentrics.
struct DecidedHit {
  ExactInput in;
  ExactDecision decision;
};

template <class T>
[[nodiscard]] std::optional<DecidedHit> decided_hit(const Ray<T>& ray, const Triangle<T>& tri, Cull cull) noexcept {
  if (!exactly_testable(ray, tri)) return std::nullopt;
  const ExactInput in = widen_exactly(ray, tri);
  const ExactDecision decision = decide_exact(in, cull);
  if (decision.relation == TriangleRelation::miss) return std::nullopt;
  return DecidedHit{in, decision};
}

template <class T>
[[nodiscard]] TriangleHit<T> constructed_hit(const ExactInput& in, const ExactDecision& decision) noexcept {
  if (decision.relation == TriangleRelation::coplanar) return coplanar_hit<T>(in, decision.coplanar);
  return plane_crossing_hit<T>(in, decision.signs, decision.values);
}

}  // namespace detail

// A hit of the exact method, decided but not yet constructed: its exact t* and the t that
// finalize returns both lie in [t_lower, t_upper], a part of [tmin, tmax] (for float inputs
// away from edges typically a few ulp wide; the whole range when the filters give no bound, and
// for a coplanar ray). The decision is the one intersect(..., exact) makes. For a traversal of
// one's own BVH: shrink tmax to t_upper, drop candidates whose t_lower is beyond it, and
// construct only the nearest (finalize; compare_exact_hits orders two final hits exactly), as
// Embree defers its finalize and pbrt bounds the error of t.
template <class T>
struct ExactCandidate {
  T t_lower, t_upper;
  detail::ExactDecision decision;  // what finalize constructs from
};

// The decision of intersect(ray, tri, exact, cull) with an enclosure of t: a candidate iff
// intersect would return a hit.
template <class T>
[[nodiscard]] std::optional<ExactCandidate<T>> decide(const Ray<T>& ray, const Triangle<T>& tri, exact_t,
                                                      Cull cull = Cull::none) noexcept {
  const std::optional<detail::DecidedHit> hit = detail::decided_hit(ray, tri, cull);
  if (!hit) return std::nullopt;
  if (hit->decision.relation == TriangleRelation::coplanar) return ExactCandidate<T>{ray.tmin, ray.tmax, hit->decision};
  const std::array<T, 2> enclosure = detail::parameter_enclosure<T>(hit->in, hit->decision.values);
  return ExactCandidate<T>{enclosure[0], enclosure[1], hit->decision};
}

// The hit intersect(ray, tri, exact) returns, bit for bit, for a candidate decide gave for the
// same ray and triangle.
template <class T>
[[nodiscard]] TriangleHit<T> finalize(const Ray<T>& ray, const Triangle<T>& tri,
                                      const ExactCandidate<T>& candidate) noexcept {
  return detail::constructed_hit<T>(detail::widen_exactly(ray, tri), candidate.decision);
}

// Where the ray first meets the triangle within [tmin, tmax], decided exactly (TriangleRelation).
// No culling.
template <class T>
[[nodiscard]] TriangleRelation classify(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  if (!detail::exactly_testable(ray, tri)) return TriangleRelation::miss;
  return detail::decide_exact(detail::widen_exactly(ray, tri), Cull::none).relation;
}

// A hit iff some t in [tmin, tmax] has o + t d in the closed triangle: what CGAL's do_intersect
// says with an exact kernel for Ray_3 (tmin = 0, tmax = inf), Segment_3 (finite bounds) or Line_3
// (infinite both ways); coplanar overlaps included (t = their smallest point). Degenerate
// triangles (exactly zero area) and non-finite vertices never hit. t and barycentrics within
// 1 ulp of the correctly rounded exact values (plane_crossing_hit, coplanar_hit); t clamped into
// [tmin, tmax], +-max when the exact t exceeds T's range (DESIGN.md section 3).
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      exact_t, Cull cull = Cull::none) noexcept {
  const std::optional<detail::DecidedHit> hit = detail::decided_hit(ray, tri, cull);
  if (!hit) return std::nullopt;
  return detail::constructed_hit<T>(hit->in, hit->decision);
}

}  // namespace raykit
