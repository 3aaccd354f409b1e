// raykit — the exact ray/triangle intersection under simulation of simplicity.
//
//   intersect(ray, tri, raykit::exact_half_open [, cull])
//
// Edelsbrunner & Mücke, "Simulation of Simplicity", ACM TOG 9(1), 1990. Every decision is made
// for the symbolically perturbed ray
//     o' = o + (eps, eps^2, eps^4),    d' = d + (eps^8, eps^16, eps^32)
// for an infinitesimal eps > 0: a ray in general position. The perturbation depends on the ray
// and the world axes only, never on a triangle or its vertex order, so all triangles of a mesh
// are tested against one perturbed ray, and a ray through a shared edge or vertex of an
// edge-manifold mesh (bit-identical shared vertices) crosses the surface there through exactly
// one of the triangles around that point. Only exact zeros are resolved by the perturbation:
// when no exact sign is zero, exact_half_open costs what exact costs and answers the same.
// Proofs: docs/proofs/triangle-exact.md#simulation-of-simplicity
#pragma once

#include <cstddef>
#include <optional>

#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/exact.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// sign(x - y) of two doubles: exact.
[[nodiscard]] constexpr int compare(double x, double y) noexcept { return (x > y) - (x < y); }

// The sign of the perturbed edge function U'(eps) of edge (p, q), called when the exact
// d·((p - o) x (q - o)) is zero: the first nonzero coefficient after it, in the order of the
// exponents (docs/proofs/triangle-exact.md#perturbed-edge-function). The eps^17 coefficient E_z
// is skipped (zero whenever it would be reached, since -E_z at eps^10 was), and so is
// everything after eps^20 (E != 0 decides by then). 0 only for p == q.
[[nodiscard]] inline int perturbed_edge_sign(const ExactInput& in, const Vec3<double>& p,
                                             const Vec3<double>& q) noexcept {
  using exact_arithmetic::sign_of;
  namespace polynomials = exact_arithmetic::polynomials;
  for (std::size_t axis = 0; axis < 3; ++axis)  // (d x E)[axis]: eps^1, eps^2, eps^4
    if (const int s = sign_of(polynomials::DirectionCrossEdge{axis}, in.d, p, q)) return s;
  if (const int s = sign_of(polynomials::EdgeMoment{0}, in.o, p, q)) return s;  // eps^8
  if (const int s = compare(p.z, q.z)) return s;                                 // eps^10: -E_z
  if (const int s = compare(q.y, p.y)) return s;                                 // eps^12: +E_y
  if (const int s = sign_of(polynomials::EdgeMoment{1}, in.o, p, q)) return s;  // eps^16
  return compare(p.x, q.x);                                                      // eps^20: -E_x
}

// The perturbed sign of n·(a - o') - t n·d' at a bound: the exact sign, or when it is zero
// (t* == t exactly) the next coefficients -n_x, -n_y, -n_z.
// Proof: docs/proofs/triangle-exact.md#perturbed-range-test
[[nodiscard]] inline int perturbed_parameter_sign(const ExactInput& in, int exact_sign) noexcept {
  if (exact_sign != 0) return exact_sign;
  for (std::size_t k = 0; k < 3; ++k)
    if (const int s = exact_arithmetic::normal_component_sign(in.a, in.b, in.c, k)) return -s;
  return 0;  // n = 0: unreachable, the perturbed edge signs of a degenerate triangle are mixed
}

}  // namespace detail

// Every point of a closed edge-manifold surface is owned by exactly one triangle for a given
// ray. Hits are a subset of exact's, with the same t and barycentrics; a ray lying in the
// triangle's plane never hits, nor does a degenerate triangle or a segment with tmin == tmax;
// from a point of the surface the parity of hits is the same in every direction. Culling reads
// the facing from the sign of n·d (nonzero for every hit).
// Proof: docs/proofs/triangle-exact.md#consequences
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      exact_half_open_t,
                                                      Cull cull = Cull::none) noexcept {
  if (!detail::exactly_testable(ray, tri)) return std::nullopt;
  const detail::ExactInput in = detail::widen_exactly(ray, tri);
  const auto signs = exact_arithmetic::ray_triangle_edge_signs(in.o, in.d, in.a, in.b, in.c);
  // A nonzero sign is its own perturbed sign: mixed nonzero signs stay mixed.
  if (detail::mixed_signs(signs.u, signs.v, signs.w)) return std::nullopt;
  const int u = signs.u != 0 ? signs.u : detail::perturbed_edge_sign(in, in.b, in.c);
  if (u == 0) return std::nullopt;  // b == c
  const int v = signs.v != 0 ? signs.v : detail::perturbed_edge_sign(in, in.c, in.a);
  if (v != u) return std::nullopt;
  const int w = signs.w != 0 ? signs.w : detail::perturbed_edge_sign(in, in.a, in.b);
  if (w != u) return std::nullopt;
  if (detail::culled(cull, u < 0)) return std::nullopt;  // u = sign(n·d') = sign(n·d)
  const auto perturbed = [&in](int sign) { return detail::perturbed_parameter_sign(in, sign); };
  const auto values = exact_arithmetic::plane_crossing_values(in.o, in.d, in.a, in.b, in.c);
  if (!detail::plane_parameter_in_range(in, values, u, perturbed)) return std::nullopt;
  return detail::plane_crossing_hit<T>(in, signs, values);
}

}  // namespace raykit
