// raykit — a ray lying in the plane of a planar polygon (a triangle is one), decided exactly:
// the one solver of the exact triangle and the exact polygon for that case.
//
// In the projection that drops an axis k with N_k != 0 (N the exact normal) the problem is 2-D:
// the smallest t in [tmin, tmax] at which o2 + t d2 lies in the closed even-odd polygon. It is
// tmin when that point is inside; otherwise the first point of the closed region on the ray lies
// on the boundary, at the first contact of the ray's line with an edge crossing it or a vertex
// on it. Every contact is the meeting of the line with the line through two vertices,
// t = ((p - o2) x (q - p)) / (d2 x (q - p)); contacts and bounds are compared exactly (degree 3
// and 4 signs, exact_arithmetic::sign_of). Proof: docs/proofs/polygon-exact.md#coplanar-rays
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "raykit/exact/parameter.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/polygon/even_odd.hpp"
#include "raykit/projection.hpp"
#include "raykit/vec.hpp"

namespace raykit::detail {

// Where the ray first meets the closed polygon: not at all, at tmin, or on the line through
// vertices `from` and `to` (an edge, or a vertex on the ray's line joined to a vertex off it).
struct CoplanarContact {
  enum class Kind { miss, at_tmin, on_line };
  Kind kind = Kind::miss;
  std::size_t from = 0, to = 0;
};

// The contact line's parameter t = numerator / denominator in the projection.
namespace coplanar_polynomials {
struct ContactNumerator {  // (p - o2) x (q - p)
  template <class P, class O>
  auto operator()(const P& p, const P& q, const O& origin) const {
    return (p.x - origin.x) * (q.y - p.y) - (p.y - origin.y) * (q.x - p.x);
  }
};
struct ContactDenominator {  // d2 x (q - p)
  template <class P, class D>
  auto operator()(const P& p, const P& q, const D& direction) const {
    return direction.x * (q.y - p.y) - direction.y * (q.x - p.x);
  }
};
}  // namespace coplanar_polynomials

// The first contact of the ray o + t d, t in [tmin, tmax], lying in the plane of the polygon
// vertex(0) .. vertex(count - 1) (exact doubles), in the projection dropping axis `dropped`,
// whose normal component must be exactly nonzero. Bounds beyond `reach` (no point of the
// polygon's bounding box is that far along the line) compare by their sign.
template <class Vertex>
[[nodiscard]] CoplanarContact coplanar_first_contact(const Vertex& vertex3, std::size_t count,
                                                     const Vec3<double>& origin, const Vec3<double>& direction,
                                                     double tmin, double tmax, std::size_t dropped) noexcept {
  using exact_arithmetic::sign_of;
  using Kind = CoplanarContact::Kind;
  const DominantProjection projection{dropped};
  const auto vertex = [&](std::size_t i) { return projection(vertex3(i)); };
  const Vec2<double> o = projection(origin);
  const Vec2<double> d = projection(direction);

  double largest_coordinate = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2<double> p = vertex(i);
    largest_coordinate = std::max({largest_coordinate, std::abs(p.x), std::abs(p.y)});
  }
  const double reach = 2 * (largest_coordinate + std::max(std::abs(o.x), std::abs(o.y))) /
                       std::max(std::abs(d.x), std::abs(d.y));
  // An infinite bound is always beyond, also when reach itself overflowed to infinity (a vertex
  // near DBL_MAX): the point at t = -inf is in no bounded polygon.
  const auto beyond = [&](double t) { return std::isinf(t) || !(std::abs(t) <= reach); };

  const coplanar_polynomials::ContactNumerator numerator;
  const coplanar_polynomials::ContactDenominator denominator;
  const auto numerator_minus_t_denominator = [&](const auto& p, const auto& q, const auto& o2,
                                                 const auto& d2, const auto& t) {
    return numerator(p, q, o2) - t * denominator(p, q, d2);
  };
  struct Contact {
    std::size_t from, to;
    int denominator_sign;
  };
  // sign(t - contact) for a bound t.
  const auto bound_versus = [&](double t, const Contact& contact) {
    if (beyond(t)) return t > 0 ? 1 : -1;
    return -contact.denominator_sign *
           sign_of(numerator_minus_t_denominator, vertex(contact.from), vertex(contact.to), o, d, t);
  };

  // Is the point at tmin, X = o2 + tmin d2, in the closed polygon?
  if (!beyond(tmin)) {
    const auto coordinate_minus_point = [](const auto& p, const auto& o2, const auto& d2, const auto& t) {
      return p - o2 - t * d2;
    };
    const auto orientation = [](const auto& p, const auto& q, const auto& o2, const auto& d2,
                                const auto& t) {  // orient2d(p, q, X) = cross(q - p, X - p)
      return (q.x - p.x) * (o2.y - p.y) - (q.y - p.y) * (o2.x - p.x) +
             t * ((q.x - p.x) * d2.y - (q.y - p.y) * d2.x);
    };
    const bool inside = even_odd_contains(
        count, [&](std::size_t i) { return sign_of(coordinate_minus_point, vertex(i).y, o.y, d.y, tmin); },
        [&](std::size_t i, std::size_t j) { return sign_of(orientation, vertex(i), vertex(j), o, d, tmin); },
        [&](std::size_t i) { return sign_of(coordinate_minus_point, vertex(i).x, o.x, d.x, tmin); }, closed);
    if (inside) return {Kind::at_tmin};
  }

  // The line's side of each vertex: sign(d2 x (p - o2)).
  const auto side = [&](std::size_t i) {
    const auto cross_direction = [](const auto& p, const auto& o2, const auto& d2) {
      return d2.x * (p.y - o2.y) - d2.y * (p.x - o2.x);
    };
    return sign_of(cross_direction, vertex(i), o, d);
  };
  std::optional<std::size_t> off_line;  // a vertex off the ray's line (exists: N_k != 0)
  for (std::size_t i = 0; i < count && !off_line; ++i) {
    if (side(i) != 0) off_line = i;
  }
  if (!off_line) return {};

  std::optional<Contact> first;
  const auto consider = [&](std::size_t from, std::size_t to) {
    const Contact contact{from, to, sign_of(denominator, vertex(from), vertex(to), d)};
    if (bound_versus(tmin, contact) >= 0) return;  // not after tmin
    if (first) {
      const auto earlier = [&](const auto& p1, const auto& q1, const auto& p2, const auto& q2,
                               const auto& o2, const auto& d2) {
        return numerator(p1, q1, o2) * denominator(p2, q2, d2) - numerator(p2, q2, o2) * denominator(p1, q1, d2);
      };
      const int order = contact.denominator_sign * first->denominator_sign *
                        sign_of(earlier, vertex(contact.from), vertex(contact.to), vertex(first->from),
                                vertex(first->to), o, d);
      if (order >= 0) return;
    }
    first = contact;
  };
  std::size_t previous = count - 1;
  int previous_side = side(previous);
  for (std::size_t i = 0; i < count; ++i) {
    const int current_side = side(i);
    if (current_side == 0) consider(i, *off_line);
    if (previous_side * current_side < 0) consider(previous, i);
    previous_side = current_side;
    previous = i;
  }
  if (!first || bound_versus(tmax, *first) < 0) return {};
  return {Kind::on_line, first->from, first->to};
}

// The t of an on_line contact: numerator / denominator by rounded_quotient, then
// returned_parameter (clamped into [tmin, tmax]; +-max beyond T's range).
template <class T, class Vertex>
[[nodiscard]] T coplanar_contact_parameter(const Vertex& vertex3, const CoplanarContact& contact,
                                           const Vec3<double>& origin, const Vec3<double>& direction,
                                           T tmin, T tmax, std::size_t dropped) noexcept {
  namespace ea = exact_arithmetic;
  constexpr double tolerance = ea::value_tolerance<T>;
  const DominantProjection projection{dropped};
  const Vec2<double> p = projection(vertex3(contact.from)), q = projection(vertex3(contact.to));
  const T t = ea::rounded_quotient<T>(
      ea::scaled_value_of(tolerance, coplanar_polynomials::ContactNumerator{}, p, q, projection(origin)),
      ea::scaled_value_of(tolerance, coplanar_polynomials::ContactDenominator{}, p, q, projection(direction)));
  return ea::returned_parameter(t, tmin, tmax);
}

}  // namespace raykit::detail
