// raykit — polygon method `exact`: every decision an exact sign, the closed boundary.
//
// With the exact inputs (float widened to double) v_0 .. v_{m-1}, o + t d and [tmin, tmax], and
// N = sum_{i=1}^{m-2} (v_i - v_0) x (v_{i+1} - v_0) exactly (Newell's normal):
//   N == 0, fewer than 3 vertices, a null pointer or a non-finite vertex: a miss;
//   N·d != 0: a hit iff t* = N·(v_0 - o) / N·d lies in [tmin, tmax] and the ray's line meets
//     the closed even-odd region of the polygon seen along d (for planar input: o + t* d lies
//     in the closed polygon);
//   N·d == 0, N·(v_0 - o) != 0: parallel, off the plane: a miss;
//   N·d == 0, N·(v_0 - o) == 0 (the ray lies in the plane): the smallest t in [tmin, tmax] at
//     which the ray meets the closed even-odd polygon in the exact dominant projection of N
//     (the coplanar solver of raykit/coplanar.hpp, shared with the exact triangle).
// t: within 1 ulp of the correctly rounded exact t* or contact parameter (exact/parameter.hpp);
// a bound when t* is exactly that bound; tmin when the coplanar ray starts inside; an exact t
// beyond T's range is returned as +-max. The CGAL oracle (lib/oracle) implements the same
// definition.
// Proof: docs/proofs/polygon-exact.md#definition
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "raykit/coplanar.hpp"
#include "raykit/exact/double_double.hpp"
#include "raykit/exact/fan_sum.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"

#include "raykit/methods.hpp"
#include "raykit/exact/parameter.hpp"
#include "raykit/polygon/even_odd.hpp"
#include "raykit/polygon/types.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// The fan sum over the polygon's vertices of polynomial(v_0, v_i, v_{i+1}, extra...)
// (exact_arithmetic::FanSum; the extras are referenced, not copied).
template <class T, class Polynomial, class... Extra>
[[nodiscard]] auto fan_sum(const PolygonView<T>& polygon, const Polynomial& polynomial,
                           const Extra&... extra) noexcept {
  return exact_arithmetic::FanSum<T, Polynomial, Extra...>(polygon.vertices, polygon.count,
                                                           polynomial, extra...);
}

// Component `axis` of the exact Newell normal N = sum (v_i - v_0) x (v_{i+1} - v_0), as a fan
// sum (its exact sign, or its value to a given relative tolerance).
template <class T>
[[nodiscard]] auto newell_component_sum(const PolygonView<T>& polygon, std::size_t axis) noexcept {
  const auto component = [axis](const auto& v0, const auto& vi, const auto& vj) {
    return exact_arithmetic::polynomials::TriangleNormal{}(v0, vi, vj)[axis];
  };
  return fan_sum(polygon, component);  // the polynomial is held by value
}

// The coordinate of v - o across the direction, (d x (v - o))[axis] = d_{axis+1} (v - o)_{axis+2}
// - d_{axis+2} (v - o)_{axis+1}: with axis running over the two axes other than one where d is
// nonzero, the two coordinates of the projection along d (the plane of the ray's line seen
// end-on, the line itself at the origin).
struct AcrossDirection {
  template <class N>
  auto operator()(const N& o1, const N& o2, const N& v1, const N& v2, const N& d1,
                  const N& d2) const {
    return d1 * (v2 - o2) - d2 * (v1 - o1);
  }
};

// Whether the line o + s d meets the closed even-odd region of the polygon seen along d: the
// closed even-odd test of the origin among the vertex images ((d x (v - o))[a], (d x (v - o))[b]),
// (a, b, c) cyclic, d_c != 0. The turns are sign(d_c) times the ray-edge triple products
// (ray_edge_sign), the vertical and along signs degree-2 minors (AcrossDirection).
// Proof: docs/proofs/polygon-exact.md#containment-along-the-ray
template <class T>
[[nodiscard]] bool line_passes_through(const PolygonView<T>& polygon, const Vec3<double>& o,
                                       const Vec3<double>& d) noexcept {
  const std::size_t c = dominant_axis(d);
  const std::size_t a = (c + 1) % 3, b = (c + 2) % 3;
  const int d_c_sign = d[c] > 0 ? 1 : -1;
  const auto across = [&](std::size_t i, std::size_t axis) {
    const Vec3<double> v = convert<double>(polygon.vertices[i]);
    const std::size_t next = (axis + 1) % 3, after = (axis + 2) % 3;
    return exact_arithmetic::sign_of(AcrossDirection{}, o[next], o[after], v[next], v[after],
                                     d[next], d[after]);
  };
  return even_odd_contains(
      polygon.count, [&](std::size_t i) { return across(i, b); },
      [&](std::size_t i, std::size_t j) {
        return d_c_sign * exact_arithmetic::ray_edge_sign(o, d, convert<double>(polygon.vertices[i]),
                                                          convert<double>(polygon.vertices[j]));
      },
      [&](std::size_t i) { return across(i, a); }, closed);
}

// The exact dominant axis of the exact Newell normal N (largest |N_k|, ties to the lower axis,
// as dominant_axis), given the exact signs of its components; |N_a| vs |N_b| is the sign of the
// fan sum of sign(N_a) n_i[a] - sign(N_b) n_i[b].
template <class T>
[[nodiscard]] std::size_t exact_dominant_axis(const PolygonView<T>& polygon,
                                              const std::array<int, 3>& component_signs) noexcept {
  const auto at_least = [&](std::size_t a, std::size_t b) {  // |N_a| >= |N_b|
    if (component_signs[b] == 0) return true;
    if (component_signs[a] == 0) return false;
    const double sign_a = component_signs[a], sign_b = component_signs[b];
    const auto difference = [a, b, sign_a, sign_b](const auto& v0, const auto& vi, const auto& vj) {
      const auto n = exact_arithmetic::polynomials::TriangleNormal{}(v0, vi, vj);
      return sign_a * n[a] - sign_b * n[b];
    };
    return fan_sum(polygon, difference).sign() >= 0;
  };
  if (at_least(0, 1) && at_least(0, 2)) return 0;
  return at_least(1, 2) ? 1 : 2;
}

}  // namespace detail

// The definition at the top of this header, decided with exact signs only: N·d and
// L(t) = N·(v_0 - o) - t N·d are fan sums over the fan of v_0 (exact_arithmetic::FanSum of the
// predicates' NormalDot, PlaneNumerator and PlaneParameterCompare); t* is placed in [tmin, tmax]
// by exact_arithmetic::linear_root_in_range (L has slope -N·d). O(count) predicates (O(count)
// more for a coplanar ray); no allocation. Proof: docs/proofs/polygon-exact.md#decision
template <class T>
[[nodiscard]] std::optional<PolygonHit<T>> intersect(const Ray<T>& ray,
                                                     const PolygonView<T>& polygon,
                                                     exact_t) noexcept {
  if (!is_valid(ray) || polygon.vertices == nullptr || polygon.count < 3) return std::nullopt;
  for (std::size_t i = 0; i < polygon.count; ++i) {
    if (!is_finite(polygon.vertices[i])) return std::nullopt;
  }
  namespace polynomials = exact_arithmetic::polynomials;
  const Vec3<double> o = convert<double>(ray.origin);
  const Vec3<double> d = convert<double>(ray.dir);
  auto denominator = detail::fan_sum(polygon, polynomials::NormalDot{}, d);
  auto numerator = detail::fan_sum(polygon, polynomials::PlaneNumerator{}, o);
  const int denominator_sign = denominator.sign();
  if (denominator_sign == 0) {
    if (numerator.sign() != 0) return std::nullopt;  // parallel, off the plane
    std::array<int, 3> component_signs{};
    for (std::size_t axis = 0; axis < 3; ++axis)
      component_signs[axis] = detail::newell_component_sum(polygon, axis).sign();
    if (component_signs == std::array<int, 3>{0, 0, 0}) return std::nullopt;  // zero area
    // The ray lies in the plane: the coplanar solver in the exact dominant projection.
    const std::size_t dropped = detail::exact_dominant_axis(polygon, component_signs);
    const auto vertex = [&polygon](std::size_t i) { return convert<double>(polygon.vertices[i]); };
    const detail::CoplanarContact contact =
        detail::coplanar_first_contact(vertex, polygon.count, o, d, ray.tmin, ray.tmax, dropped);
    switch (contact.kind) {
      case detail::CoplanarContact::Kind::miss:
        return std::nullopt;
      case detail::CoplanarContact::Kind::at_tmin:
        return PolygonHit<T>{positive_zero(ray.tmin)};
      case detail::CoplanarContact::Kind::on_line:
        break;
    }
    return PolygonHit<T>{detail::coplanar_contact_parameter<T>(vertex, contact, o, d, ray.tmin, ray.tmax, dropped)};
  }
  if (!detail::line_passes_through(polygon, o, d)) return std::nullopt;
  const auto sign_at = [&](double t) {
    if (t == 0) return numerator.sign();
    return detail::fan_sum(polygon, polynomials::PlaneParameterCompare{}, o, d, t).sign();
  };
  const auto root = [&] {
    constexpr double tolerance = exact_arithmetic::value_tolerance<T>;
    return exact_arithmetic::RationalParameter{numerator.value(tolerance), denominator.value(tolerance)};
  };
  const std::optional<T> t = exact_arithmetic::linear_root_in_range(ray, -denominator_sign, sign_at, root);
  if (!t) return std::nullopt;
  return PolygonHit<T>{*t};
}

}  // namespace raykit
