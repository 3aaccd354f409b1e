// raykit — the exact geometric predicates of the exact methods.
//
// Each predicate is the sign (-1, 0, +1) of one polynomial in its double inputs, written once
// in namespace polynomials as a generic function object over Vec3<Number> / Number, and
// evaluated through sign_of (sign.hpp: floating-point filter, exact expansion fallback). The
// same function objects can be given to value_of for accurate values (t numerators and so on).
// Callers widen float inputs exactly (convert<double>, or pass Vec3<float>: sign_of widens).
//
// Each predicate below states its polynomial; ray_triangle_edge_signs gives the three edge
// functions of a ray and a triangle at once, behind a semi-static filter.
//
// Every predicate is exact for every finite input; the largest, the discriminant (degree 4),
// sets expansion.hpp's double range.
// Degrees and sizes: docs/proofs/exact-arithmetic.md#predicate-degrees
// Cost of each stage: docs/performance.md#cost-of-the-predicate-stages.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "raykit/exact/sign.hpp"
#include "raykit/projection.hpp"
#include "raykit/vec.hpp"

namespace raykit::exact_arithmetic {

namespace polynomials {

// d . ((p - o) x (q - o)): the ray-edge triple product (the edge function of edge pq),
// evaluated as (q - o) . (d x (p - o)) (the same real number, a cyclic permutation): as in
// ray_triangle_edge_signs, and so that a ray aimed exactly at p (d == p - o, both exact) gives
// d x (p - o) == 0 exactly, which the double-double filter certifies without the exact stage.
struct RayEdge {
  template <class P, class V>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& p, const Vec3<P>& q) const {
    return dot(q - o, cross(d, p - o));
  }
};
// The triangle normal (b - a) x (c - a), unnormalised.
struct TriangleNormal {
  template <class P>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    return cross(b - a, c - a);
  }
};
// ((b - a) x (c - a)) . (p - a)
struct Orient3d {
  template <class P>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c, const Vec3<P>& p) const {
    return dot(TriangleNormal{}(a, b, c), p - a);
  }
};
// ((b - a) x (c - a)) . v
struct NormalDot {
  template <class P, class V>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c, const Vec3<V>& v) const {
    return dot(TriangleNormal{}(a, b, c), v);
  }
};
// n . (a - o), n = (b - a) x (c - a): the numerator of the plane parameter t = n.(a-o) / n.d.
struct PlaneNumerator {
  template <class P>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c, const Vec3<P>& o) const {
    return dot(TriangleNormal{}(a, b, c), a - o);
  }
};
// n . (a - o) - t (n . d)
struct PlaneParameterCompare {
  template <class P, class V, class S>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c, const Vec3<P>& o,
                  const Vec3<V>& d, const S& t) const {
    const auto n = TriangleNormal{}(a, b, c);
    return dot(n, a - o) - t * dot(n, d);
  }
};
// (t1 - t2) (n1 . d) (n2 . d) = n1 . (a1 - o) (n2 . d) - n2 . (a2 - o) (n1 . d): the difference
// of two plane parameters without dividing (degree 6).
struct PlaneParameterDifference {
  template <class P, class V>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& a1, const Vec3<P>& b1, const Vec3<P>& c1,
                  const Vec3<P>& a2, const Vec3<P>& b2, const Vec3<P>& c2) const {
    return PlaneNumerator{}(a1, b1, c1, o) * NormalDot{}(a2, b2, c2, d) -
           PlaneNumerator{}(a2, b2, c2, o) * NormalDot{}(a1, b1, c1, d);
  }
};
// (b - a) x (c - a) in 2-D (twice the signed area of abc)
struct Orient2d {
  template <class P>
  auto operator()(const Vec2<P>& a, const Vec2<P>& b, const Vec2<P>& c) const {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  }
};
// Sphere terms, f = o - center: A = d . d, b = f . d, C = f . f - r r.
struct SphereC {
  template <class P, class S>
  auto operator()(const Vec3<P>& o, const Vec3<P>& center, const S& r) const {
    const auto f = o - center;
    return dot(f, f) - r * r;
  }
};
struct SphereB {
  template <class P, class V>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& center) const {
    return dot(o - center, d);
  }
};
// b b - A C (a quarter of the quadratic's discriminant)
struct SphereDiscriminant {
  template <class P, class V, class S>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& center, const S& r) const {
    const auto b = SphereB{}(o, d, center);
    return b * b - dot(d, d) * SphereC{}(o, center, r);
  }
};
// A t^2 + 2 b t + C = |o + t d - center|^2 - r^2
struct SphereValueAt {
  template <class P, class V, class S>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& center, const S& r,
                  const S& t) const {
    const auto b = SphereB{}(o, d, center);
    return dot(d, d) * t * t + (b + b) * t + SphereC{}(o, center, r);
  }
};
// t A + b (the derivative of the quadratic over 2: its sign says which side of the vertex
// -b / A the parameter t lies on)
struct SphereVertexCompare {
  template <class P, class V, class S>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& center, const S& t) const {
    return t * dot(d, d) + SphereB{}(o, d, center);
  }
};
// Planes n . x + D = 0.
struct PlaneDot {
  template <class N, class V>
  auto operator()(const Vec3<N>& n, const Vec3<V>& d) const {
    return dot(n, d);
  }
};
struct PlaneValue {
  template <class N, class S, class P>
  auto operator()(const Vec3<N>& n, const S& offset, const Vec3<P>& p) const {
    return dot(n, p) + offset;
  }
};
struct PlaneValueAt {
  template <class N, class S, class P, class V>
  auto operator()(const Vec3<N>& n, const S& offset, const Vec3<P>& o, const Vec3<V>& d,
                  const S& t) const {
    return dot(n, o) + offset + t * dot(n, d);
  }
};

// The triangle's values. (u x v)[axis], for vectors of any number type.
template <class U, class V>
[[nodiscard]] constexpr auto cross_component(const Vec3<U>& u, const Vec3<V>& v, std::size_t axis) noexcept {
  const std::size_t i = (axis + 1) % 3, j = (axis + 2) % 3;
  return u[i] * v[j] - u[j] * v[i];
}
// RayEdge's polynomial d . ((p - o) x (q - o)) evaluated as d . ((p - o) x (q - p)), for its
// value: for a small triangle far from the origin p - o and q - o are long and nearly parallel
// and their cross product cancels (error ~ u |d| |p - o|^2), while with the short edge q - p
// the error is of the order of the value's own scale |d| |p - o| |q - p|, so the Filtered stage
// meets float's tolerance.
struct RayEdgeValue {
  template <class P, class V>
  auto operator()(const Vec3<P>& o, const Vec3<V>& d, const Vec3<P>& p, const Vec3<P>& q) const {
    return dot(d, cross(p - o, q - p));
  }
};
// A ray lying in a triangle's plane, in the projection that drops `axis`: for edge (p, q) the
// edge function along the ray is E(t) = ((q - p) x (o + t d - p))[axis] = alpha + t beta.
struct CoplanarAlpha {  // alpha = ((q - p) x (o - p))[axis]
  std::size_t axis;
  template <class P>
  auto operator()(const Vec3<P>& p, const Vec3<P>& q, const Vec3<P>& o) const {
    return cross_component(q - p, o - p, axis);
  }
};
struct CoplanarBeta {  // beta = ((q - p) x d)[axis]
  std::size_t axis;
  template <class P, class V>
  auto operator()(const Vec3<P>& p, const Vec3<P>& q, const Vec3<V>& d) const {
    return cross_component(q - p, d, axis);
  }
};
struct CoplanarEdgeAt {  // E(t) = alpha + t beta
  std::size_t axis;
  template <class P, class V, class S>
  auto operator()(const Vec3<P>& p, const Vec3<P>& q, const Vec3<P>& o, const Vec3<V>& d, const S& t) const {
    return CoplanarAlpha{axis}(p, q, o) + t * CoplanarBeta{axis}(p, q, d);
  }
};
// alpha_f beta_e - alpha_e beta_f for edges e = (pe, qe), f = (pf, qf): beta_e beta_f times the
// difference of their bounds -alpha_e/beta_e - (-alpha_f/beta_f), and beta_e times E_f at the
// bound of e.
struct CoplanarBoundDifference {
  std::size_t axis;
  template <class P, class V>
  auto operator()(const Vec3<P>& pe, const Vec3<P>& qe, const Vec3<P>& pf, const Vec3<P>& qf, const Vec3<P>& o,
                  const Vec3<V>& d) const {
    return CoplanarAlpha{axis}(pf, qf, o) * CoplanarBeta{axis}(pe, qe, d) -
           CoplanarAlpha{axis}(pe, qe, o) * CoplanarBeta{axis}(pf, qf, d);
  }
};
// ((b - a) x (c - a))[axis]: the projected triangle's doubled signed area.
struct ProjectedArea {
  std::size_t axis;
  template <class P>
  auto operator()(const Vec3<P>& a, const Vec3<P>& b, const Vec3<P>& c) const {
    return cross_component(b - a, c - a, axis);
  }
};
// beta of edge (p, q) times the projected area of abc.
struct CoplanarBetaTimesArea {
  std::size_t axis;
  template <class P, class V>
  auto operator()(const Vec3<P>& p, const Vec3<P>& q, const Vec3<V>& d, const Vec3<P>& a, const Vec3<P>& b,
                  const Vec3<P>& c) const {
    return CoplanarBeta{axis}(p, q, d) * ProjectedArea{axis}(a, b, c);
  }
};
// The coefficients of the symbolically perturbed edge function (triangle/exact_half_open.hpp):
// (d x (q - p))[axis] and ((p - o) x (q - o))[axis].
struct DirectionCrossEdge {
  std::size_t axis;
  template <class P, class V>
  auto operator()(const Vec3<V>& d, const Vec3<P>& p, const Vec3<P>& q) const {
    return cross_component(d, q - p, axis);
  }
};
struct EdgeMoment {
  std::size_t axis;
  template <class P>
  auto operator()(const Vec3<P>& o, const Vec3<P>& p, const Vec3<P>& q) const {
    return cross_component(p - o, q - o, axis);
  }
};

}  // namespace polynomials

// sign(d . ((p - o) x (q - o)))
[[nodiscard]] inline int ray_edge_sign(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& p,
                                       const Vec3<double>& q) noexcept {
  return sign_of(polynomials::RayEdge{}, o, d, p, q);
}
// sign(((b - a) x (c - a)) . (p - a))
[[nodiscard]] inline int orient3d(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                                  const Vec3<double>& p) noexcept {
  return sign_of(polynomials::Orient3d{}, a, b, c, p);
}
// sign(((b - a) x (c - a)) . v)
[[nodiscard]] inline int normal_dot_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                                         const Vec3<double>& v) noexcept {
  return sign_of(polynomials::NormalDot{}, a, b, c, v);
}
// sign(((b - a) x (c - a))[axis])
[[nodiscard]] inline int normal_component_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                                               std::size_t axis) noexcept {
  const auto component = [axis](const auto& p, const auto& q, const auto& r) {
    const auto n = polynomials::TriangleNormal{}(p, q, r);
    // Not n[axis]: Vec3::operator[] returns the component type, and the three components of
    // an exact normal have one type, so select by axis without copying through a ternary.
    return axis == 0 ? n.x : (axis == 1 ? n.y : n.z);
  };
  return sign_of(component, a, b, c);
}
// sign(n . (a - o) - t (n . d)), n = (b - a) x (c - a)
[[nodiscard]] inline int plane_parameter_compare(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                                                 const Vec3<double>& o, const Vec3<double>& d,
                                                 double t) noexcept {
  return sign_of(polynomials::PlaneParameterCompare{}, a, b, c, o, d, t);
}
namespace detail {
// The exact stage of plane_parameters_compare over components C: the four degree-3 factors are
// plain expansions, their products are formed by product_difference_sign (expansion.hpp), whose
// buffers are sized at run time (static capacities for degree 6 would not fit a stack).
template <class C>
[[nodiscard]] std::optional<int> plane_parameter_difference_exact_sign(
    const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& a1, const Vec3<double>& b1,
    const Vec3<double>& c1, const Vec3<double>& a2, const Vec3<double>& b2, const Vec3<double>& c2) {
  using Exact = Expansion<1, C>;
  const auto O = lift<Exact>(o), D = lift<Exact>(d);
  const auto A1 = lift<Exact>(a1), B1 = lift<Exact>(b1), C1 = lift<Exact>(c1);
  const auto A2 = lift<Exact>(a2), B2 = lift<Exact>(b2), C2 = lift<Exact>(c2);
  return product_difference_sign(polynomials::PlaneNumerator{}(A1, B1, C1, O), polynomials::NormalDot{}(A2, B2, C2, D),
                                 polynomials::PlaneNumerator{}(A2, B2, C2, O), polynomials::NormalDot{}(A1, B1, C1, D));
}
}  // namespace detail

// The exact order of the parameters at which the line o + t d crosses the planes of triangles
// a1 b1 c1 and a2 b2 c2: sign(t1 - t2). It orders two hits that round to the same t (or nearly);
// for a ray parallel to either plane (n_i . d == 0, a degenerate triangle included) there is no
// such parameter and the answer is 0. Not noexcept: the rare exact stage allocates.
[[nodiscard]] inline int plane_parameters_compare(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& a1,
                                                  const Vec3<double>& b1, const Vec3<double>& c1,
                                                  const Vec3<double>& a2, const Vec3<double>& b2,
                                                  const Vec3<double>& c2) {
  // sign(t1 - t2) = sign(difference) sign(n1 . d) sign(n2 . d)
  const int denominator_signs = normal_dot_sign(a1, b1, c1, d) * normal_dot_sign(a2, b2, c2, d);
  if (denominator_signs == 0) return 0;
  if (const auto sign = filtered_sign_of(polynomials::PlaneParameterDifference{}, o, d, a1, b1, c1, a2, b2, c2)) {
    return *sign * denominator_signs;
  }
  detail::count_exact();
  if (const auto sign = detail::plane_parameter_difference_exact_sign<double>(o, d, a1, b1, c1, a2, b2, c2)) {
    return *sign * denominator_signs;
  }
  detail::count_unbounded();
  return *detail::plane_parameter_difference_exact_sign<UnboundedDouble>(o, d, a1, b1, c1, a2, b2, c2) *
         denominator_signs;
}
// sign((b - a) x (c - a)), 2-D
[[nodiscard]] inline int orient2d(const Vec2<double>& a, const Vec2<double>& b,
                                  const Vec2<double>& c) noexcept {
  return sign_of(polynomials::Orient2d{}, a, b, c);
}
// Sphere predicates: f = o - center, A = d.d, b = f.d, C = f.f - r r.
// sign(C): -1 inside, 0 on, +1 outside
[[nodiscard]] inline int sphere_origin_side(const Vec3<double>& o, const Vec3<double>& center,
                                            double r) noexcept {
  return sign_of(polynomials::SphereC{}, o, center, r);
}
// sign(b)
[[nodiscard]] inline int sphere_b_sign(const Vec3<double>& o, const Vec3<double>& d,
                                       const Vec3<double>& center) noexcept {
  return sign_of(polynomials::SphereB{}, o, d, center);
}
// sign(b b - A C)
[[nodiscard]] inline int sphere_discriminant_sign(const Vec3<double>& o, const Vec3<double>& d,
                                                  const Vec3<double>& center, double r) noexcept {
  return sign_of(polynomials::SphereDiscriminant{}, o, d, center, r);
}
// sign(A t^2 + 2 b t + C) = sign(|o + t d - c|^2 - r^2)
[[nodiscard]] inline int sphere_value_at(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& center,
                                         double r, double t) noexcept {
  return sign_of(polynomials::SphereValueAt{}, o, d, center, r, t);
}
// sign(t A + b)
[[nodiscard]] inline int sphere_vertex_compare(const Vec3<double>& o, const Vec3<double>& d,
                                               const Vec3<double>& center, double t) noexcept {
  return sign_of(polynomials::SphereVertexCompare{}, o, d, center, t);
}
// Plane predicates: the plane n . x + D = 0 (normal n, offset D).
// sign(n . d)
[[nodiscard]] inline int plane_dot_sign(const Vec3<double>& n, const Vec3<double>& d) noexcept {
  return sign_of(polynomials::PlaneDot{}, n, d);
}
// sign(n . p + D)
[[nodiscard]] inline int plane_value_sign(const Vec3<double>& n, double D, const Vec3<double>& p) noexcept {
  return sign_of(polynomials::PlaneValue{}, n, D, p);
}
// sign(n . o + D + t (n . d))
[[nodiscard]] inline int plane_value_at(const Vec3<double>& n, double D, const Vec3<double>& o, const Vec3<double>& d,
                                        double t) noexcept {
  return sign_of(polynomials::PlaneValueAt{}, n, D, o, d, t);
}

namespace detail {
// The largest |component| of the vectors, for the semi-static filters' bounds (NaN in, NaN or a
// component out: the filters' range tests then fail).
[[nodiscard]] inline double largest_magnitude(const Vec3<double>& v) noexcept {
  const double x = std::abs(v.x);
  const double y = std::abs(v.y);
  const double z = std::abs(v.z);
  const double xy = x > y ? x : y;
  return xy > z ? xy : z;
}
[[nodiscard]] inline double largest_magnitude(const Vec3<double>& A, const Vec3<double>& B,
                                              const Vec3<double>& C) noexcept {
  const double A_max = largest_magnitude(A);
  const double B_max = largest_magnitude(B);
  const double C_max = largest_magnitude(C);
  const double AB_max = A_max > B_max ? A_max : B_max;
  return AB_max > C_max ? AB_max : C_max;
}
// A = a - o, B = b - o, C = c - o (each rounded once) and m, the largest |component| of the three:
// what both semi-static triangle filters start from.
struct RelativeVertices {
  Vec3<double> A, B, C;
  double m;
  [[gnu::always_inline]] RelativeVertices(const Vec3<double>& o, const Vec3<double>& a, const Vec3<double>& b,
                                          const Vec3<double>& c) noexcept
      : A(a - o), B(b - o), C(c - o), m(largest_magnitude(A, B, C)) {}
};
}  // namespace detail

// The three edge functions of the ray (o, d) against triangle abc:
//   U = d . ((b - o) x (c - o)),  V = d . ((c - o) x (a - o)),  W = d . ((a - o) x (b - o)).
// (As real numbers U + V + W = d . ((b - a) x (c - a)).) The signs u, v, w are exact; U, V, W
// are the plain double values the filter computed, and error_bound bounds |U~ - U|, |V~ - V|
// and |W~ - W| for all three (the semi-static bound below; +inf when the filter's range
// conditions fail, and then U, V, W mean nothing).
struct EdgeSigns {
  int u, v, w;
  double U, V, W;
  double error_bound;
};

// A semi-static filter (Meyer & Pion 2008; Shewchuk 1997 section 4.2 for the style of bound):
// one error bound from the magnitudes of the inputs, shared by the three signs, with the exact
// predicate ray_edge_sign run only for a sign the bound cannot decide. In double, each
// operation rounded once (-ffp-contract=off): A = a - o, B = b - o, C = c - o; P = d x A,
// Q = d x B; W = B . P, V = -(C . P), U = C . Q (two cross products serve all three, as
// Moller-Trumbore shares its pvec and qvec). With m = the largest component of |A~|, |B~|, |C~|
// and m_d = max |d_j|: |X~ - X| <= fl(fl(fl(m_d m) m) * 43u) for X = U, V, W when
// m_d m, m_d m^2 lie in [2^-900, 2^1000]; outside (or for non-finite inputs) the bound is +inf
// and every sign comes from ray_edge_sign (exact for every finite input). |X~| > bound implies
// sign(X) = sign(X~). Proof: docs/proofs/edge-filter.md; the constant 43 is rederived by
// tests/predicates_test.cpp ("the semi-static constant 43 covers the gamma_7 bound").
inline constexpr double edge_filter_constant = 43;

[[gnu::always_inline]] [[nodiscard]] inline EdgeSigns ray_triangle_edge_signs(const Vec3<double>& o, const Vec3<double>& d,
                                                       const Vec3<double>& a, const Vec3<double>& b,
                                                       const Vec3<double>& c) noexcept {
  const detail::RelativeVertices relative(o, a, b, c);
  const Vec3<double>& A = relative.A;
  const Vec3<double>& B = relative.B;
  const Vec3<double>& C = relative.C;
  const double m = relative.m;
  const Vec3<double> P = cross(d, A);
  const Vec3<double> Q = cross(d, B);
  const double W = dot(B, P);
  const double V = -dot(C, P);
  const double U = dot(C, Q);
  const double d_m = detail::largest_magnitude(d) * m;
  const double d_m_m = d_m * m;
  // False for NaN too (every comparison with NaN is false).
  const bool in_range = d_m >= 0x1p-900 && d_m_m >= 0x1p-900 && d_m <= 0x1p1000 && d_m_m <= 0x1p1000;
  const double bound = in_range ? edge_filter_constant * 0x1p-53 * d_m_m : INFINITY;
  // The certain signs without branches (random signs would mispredict), 0 where the bound does
  // not decide; then the exact predicate for those only (rare off edges and vertices).
  const auto certain_sign = [bound](double X) { return (X > bound) - (X < -bound); };
  EdgeSigns result{certain_sign(U), certain_sign(V), certain_sign(W), U, V, W, bound};
  const int decided = (result.u != 0) + (result.v != 0) + (result.w != 0);
  if (result.u == 0) result.u = ray_edge_sign(o, d, b, c);
  if (result.v == 0) result.v = ray_edge_sign(o, d, c, a);
  if (result.w == 0) result.w = ray_edge_sign(o, d, a, b);
  detail::count_filtered(static_cast<std::uint64_t>(decided));
  return result;
}

// A double with a proven absolute error bound from a semi-static filter: |value - x| <=
// error_bound for the exact x; error_bound = +inf when the filter's range conditions fail (then
// value means nothing).
struct BoundedValue {
  double value;
  double error_bound;
};

// The numerators of a plane crossing's t and barycentrics, for their values rather than their
// signs: the edge functions as RayEdgeValue evaluates them, U = (c - b) . (d x B), V = (a - c) .
// (d x C), W = (b - a) . (d x A) (with A = a - o, B = b - o, C = c - o; the same real numbers
// as in ray_triangle_edge_signs), and the plane numerator N = n . (a - o) as A . ((a - c) x
// (b - a)) (n = (b - a) x (c - a) = (a - c) x (b - a)). Far from the origin these keep an error
// of the order of their own scale, where ray_triangle_edge_signs' forms cancel. With m, e, m_d
// the largest components of |A~|, |B~|, |C~|, of the three edges and of |d|:
//   |U~ - U|, |V~ - V|, |W~ - W| <= fl(fl(fl(m_d m) e) * 43u) when m_d m, m_d m e lie in [2^-900, 2^1000];
//   |N~ - N| <= fl(fl(fl(e e) m) * 49u) when e e, e e m lie in [2^-900, 2^1000];
// each bound +inf otherwise. Proof: docs/proofs/edge-filter.md#the-values-of-a-hit; the constant 49
// is rederived by tests/predicates_test.cpp ("the semi-static constant 49 covers the gamma_8 bound").
inline constexpr double plane_numerator_filter_constant = 49;

struct PlaneCrossingValues {
  BoundedValue U, V, W, N;
};

[[gnu::always_inline]] [[nodiscard]] inline PlaneCrossingValues plane_crossing_values(const Vec3<double>& o, const Vec3<double>& d,
                                                               const Vec3<double>& a, const Vec3<double>& b,
                                                               const Vec3<double>& c) noexcept {
  const detail::RelativeVertices relative(o, a, b, c);
  const Vec3<double>& A = relative.A;
  const Vec3<double>& B = relative.B;
  const Vec3<double>& C = relative.C;
  const double m = relative.m;
  const Vec3<double> edge_bc = c - b;
  const Vec3<double> edge_ca = a - c;
  const Vec3<double> edge_ab = b - a;
  const double e = detail::largest_magnitude(edge_bc, edge_ca, edge_ab);
  const double d_m = detail::largest_magnitude(d) * m;
  const double d_m_e = d_m * e;
  const double e_e = e * e;
  const double e_e_m = e_e * m;
  // False for NaN too.
  const auto in_range = [](double x) { return x >= 0x1p-900 && x <= 0x1p1000; };
  const double edge_bound =
      in_range(d_m) && in_range(d_m_e) ? edge_filter_constant * 0x1p-53 * d_m_e : INFINITY;
  const double numerator_bound =
      in_range(e_e) && in_range(e_e_m) ? plane_numerator_filter_constant * 0x1p-53 * e_e_m : INFINITY;
  return {{dot(edge_bc, cross(d, B)), edge_bound},
          {dot(edge_ca, cross(d, C)), edge_bound},
          {dot(edge_ab, cross(d, A)), edge_bound},
          {dot(A, cross(edge_ca, edge_ab)), numerator_bound}};
}

}  // namespace raykit::exact_arithmetic
