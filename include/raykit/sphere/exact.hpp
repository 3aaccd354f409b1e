// raykit — intersect(ray, sphere, raykit::exact): every decision the exact sign of a polynomial
// in the inputs (float widened exactly to double), through the filtered predicates of
// raykit/exact (Shewchuk 1997: a floating-point evaluation with a proven error bound, expansion
// arithmetic when the bound cannot decide). With f = o - c the ray's quadratic is
// q(t) = A t^2 + 2 b t + C, A = d·d, b = f·d, C = f·f - r*r; r*r is part of the polynomial,
// never rounded, so the sphere is exactly |x - c|^2 = r^2 for the given T radius.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/methods.hpp"
#include "raykit/exact/parameter.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// A = d·d; b, C and the discriminant b^2 - AC are exact_arithmetic::polynomials' SphereB,
// SphereC and SphereDiscriminant, the very polynomials whose signs the predicates decide.
inline constexpr auto squared_length = [](const auto& v) { return dot(v, v); };

// Which root the exact decision picked.
enum class SphereRoot { near_root, far_root, tangent };

// That root of the exact quadratic, rounded to T within 2 ulp of the correctly rounded value:
// A, b, C and b^2 - AC from scaled_value_of (relative value_tolerance<T> at any
// magnitude), the root formed in scaled double-double with Press et al.'s selection (Numerical
// Recipes, section 5.6), q = -(b + sign(b) sqrt(b^2 - AC)), near and far root q/A and C/q in
// the order sign(b) gives, the tangent root -b/A, each rounded once by rounded_quotient.
// Proof: docs/proofs/sphere.md#exact-root. A root beyond T's range rounds to +-inf.
template <class T>
[[nodiscard]] T rounded_sphere_root(const Vec3<double>& o, const Vec3<double>& d,
                                    const Vec3<double>& c, double r, SphereRoot which) noexcept {
  namespace ea = exact_arithmetic;
  constexpr double tolerance = ea::value_tolerance<T>;
  const ea::ScaledDoubleDouble a = ea::scaled_value_of(tolerance, squared_length, d);
  const ea::ScaledDoubleDouble b = ea::scaled_value_of(tolerance, ea::polynomials::SphereB{}, o, d, c);
  if (which == SphereRoot::tangent) return ea::rounded_quotient<T>(ea::negated(b), a);
  // The relative bound makes b's sign exact, so b.hi's sign is sign(b); b == 0 takes the
  // positive branch (q = -sqrt(discriminant), q/A the near root, C/q the far one).
  const ea::ScaledDoubleDouble root_of_discriminant =
      ea::sqrt(ea::scaled_value_of(tolerance, ea::polynomials::SphereDiscriminant{}, o, d, c, r));
  const bool b_negative = b.significand.hi < 0;
  const ea::ScaledDoubleDouble q = ea::negated(ea::like_signed_sum(
      b, b_negative ? ea::negated(root_of_discriminant) : root_of_discriminant, {}));
  // b >= 0: q < 0, q/A <= C/q. b < 0: q > 0, C/q <= q/A.
  const bool over_a = (which == SphereRoot::near_root) != b_negative;
  if (over_a) return ea::rounded_quotient<T>(q, a);
  return ea::rounded_quotient<T>(ea::scaled_value_of(tolerance, ea::polynomials::SphereC{}, o, c, r), q);
}

// A bound on |t| for every root of the quadratic and its vertex -b/A: 8 (max|o_i| + max|c_i| + r)
// / max|d_i| (proof: docs/proofs/sphere.md#root-reach). An infinite reach (overflow) disables
// the shortcut it serves.
[[nodiscard]] inline double sphere_root_reach(const Vec3<double>& o, const Vec3<double>& d,
                                              const Vec3<double>& c, double r) noexcept {
  const auto largest = [](const Vec3<double>& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  };
  return 8 * (largest(o) + largest(c) + r) / largest(d);
}

// Where a bound t lies relative to the roots r1 <= r2 and the vertex v = -b/A, exactly:
//   value = sign q(t): < 0 strictly between the roots, 0 on a root, > 0 outside them (or no
//   real roots at all); vertex = sign(t - v), computed only when asked for.
// An infinite bound, or a finite one beyond `reach`, is the limit (value +1, vertex sign(t)):
// exact, and it keeps A t^2 from overflowing. A tiny bound (0 < |t| < 2^-200) is decided from
// A, b and C when one term dominates with room to spare, sparing the predicates their slow
// unbounded-exponent stage (docs/proofs/sphere.md#tiny-bounds); every other bound goes to the
// predicates, exact at every magnitude.
class SphereBound {
 public:
  SphereBound(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& c, double r,
              double reach, double t) noexcept
      : o_(o), d_(d), c_(c), r_(r), t_(t), beyond_(std::isinf(t) || !(std::abs(t) <= reach)),
        tiny_(t != 0 && std::abs(t) < 0x1p-200), value_(classify_value()) {}
  [[nodiscard]] int value() const noexcept { return value_; }
  [[nodiscard]] int vertex() const noexcept {
    if (beyond_) return t_ > 0 ? 1 : -1;
    if (tiny_) {
      const Terms terms = tiny_terms();
      if (terms.normal() && std::abs(terms.b) > 2 * terms.a * std::abs(t_)) return terms.b > 0 ? 1 : -1;
    }
    return exact_arithmetic::sphere_vertex_compare(o_, d_, c_, t_);
  }

 private:
  struct Terms {
    double a, b, c;  // A, b, C to relative 2^-60 (hi parts: relative 2^-52), signs exact
    // value_of has that accuracy only in double's normal range (C may underflow): unless all
    // three are at least 2^-900 the rules defer to the predicates.
    [[nodiscard]] bool normal() const noexcept {
      const auto safe = [](double x) { return std::abs(x) >= 0x1p-900; };
      return safe(a) && safe(b) && safe(c);
    }
  };
  [[nodiscard]] Terms tiny_terms() const noexcept {
    namespace polynomials = exact_arithmetic::polynomials;
    return {exact_arithmetic::value_of(0x1p-60, squared_length, d_).hi,
            exact_arithmetic::value_of(0x1p-60, polynomials::SphereB{}, o_, d_, c_).hi,
            exact_arithmetic::value_of(0x1p-60, polynomials::SphereC{}, o_, c_, r_).hi};
  }
  [[nodiscard]] int classify_value() const noexcept {
    if (beyond_) return 1;
    if (tiny_) {
      // q(t) = C + t (2b + A t): |C| > 4 |t| (2|b| + A|t|) gives sign C (margins: see
      // docs/proofs/sphere.md#tiny-bounds).
      const Terms terms = tiny_terms();
      const double magnitude_t = std::abs(t_);
      if (terms.normal() &&
          std::abs(terms.c) > 4 * magnitude_t * (2 * std::abs(terms.b) + terms.a * magnitude_t)) {
        return terms.c > 0 ? 1 : -1;
      }
    }
    return exact_arithmetic::sphere_value_at(o_, d_, c_, r_, t_);
  }

  const Vec3<double>& o_;
  const Vec3<double>& d_;
  const Vec3<double>& c_;
  double r_;
  double t_;
  bool beyond_;
  bool tiny_;
  int value_;
};

}  // namespace detail

// Exact: for the ray (tmin = 0, tmax = inf) the hit/miss of CGAL's
// do_intersect(Ray_3, Sphere_3(center, r*r)) (for a ray from 0 on, meeting the ball and meeting
// its surface are the same thing), and for any bounds whether the surface is met within the
// closed [tmin, tmax] — a segment strictly inside the ball misses. Tangent rays (discriminant
// exactly 0) hit; `entering` as SphereHit documents it. The root is chosen from the exact signs
// of q and of t - (-b/A) at both bounds (detail::SphereBound), the discriminant's sign only when
// both bounds lie outside the root interval (docs/proofs/sphere.md#exact-decision).
// t: a bound that is itself a root is returned as it is; otherwise detail::rounded_sphere_root,
// within 2 ulp of the correctly rounded exact root, then exact_arithmetic::returned_parameter:
// clamped into [tmin, tmax] (which can only bring it closer), +-max for a root beyond T's range
// (DESIGN.md section 3: the hit stands, as CGAL decides it).
// Asserted (tests/sphere/exact_test.cpp): t within 1.5 ulp of a long double reference on the
// outside, inside and far families.
// Invalid rays and spheres (radius <= 0, NaN or inf, non-finite centre) never hit. Range: every
// finite input (the predicates fall back to unbounded exponents outside 2^-216 .. 2^250, see
// raykit/exact/sign.hpp); fuzz_oracle exercises radii up to DBL_MAX and inputs near 2^-1022.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                    exact_t) noexcept {
  if (!is_valid(ray) || !is_valid(sphere)) return std::nullopt;
  const Vec3<double> o = convert<double>(ray.origin);
  const Vec3<double> d = convert<double>(ray.dir);
  const Vec3<double> c = convert<double>(sphere.center);
  const double r = sphere.radius;
  const double reach = detail::sphere_root_reach(o, d, c, r);
  using detail::SphereRoot;

  struct Choice {
    SphereRoot root;
    std::optional<T> at_bound;  // the bound that is this root, if any
    bool entering;
  };
  // s = sign q(bound), w = sign(bound - vertex); the cases: docs/proofs/sphere.md#exact-decision
  const auto choose = [&]() -> std::optional<Choice> {
    const detail::SphereBound lo(o, d, c, r, reach, ray.tmin);
    if (lo.value() == 0) {
      const int w = lo.vertex();
      return Choice{w < 0 ? SphereRoot::near_root : (w > 0 ? SphereRoot::far_root : SphereRoot::tangent),
                    ray.tmin, w < 0};
    }
    const detail::SphereBound hi(o, d, c, r, reach, ray.tmax);
    if (lo.value() < 0) {
      if (hi.value() < 0) return std::nullopt;  // the whole range inside the ball
      return Choice{SphereRoot::far_root, hi.value() == 0 ? std::optional<T>(ray.tmax) : std::nullopt,
                    false};
    }
    if (hi.value() < 0) return Choice{SphereRoot::near_root, std::nullopt, true};
    if (hi.value() == 0) {
      const int w = hi.vertex();
      if (w > 0) return Choice{SphereRoot::near_root, std::nullopt, true};
      return Choice{w < 0 ? SphereRoot::near_root : SphereRoot::tangent, ray.tmax, w < 0};
    }
    if (!(lo.vertex() < 0 && hi.vertex() > 0)) return std::nullopt;
    const int discriminant = exact_arithmetic::sphere_discriminant_sign(o, d, c, r);
    if (discriminant < 0) return std::nullopt;
    return Choice{discriminant > 0 ? SphereRoot::near_root : SphereRoot::tangent, std::nullopt,
                  discriminant > 0};
  };
  const std::optional<Choice> choice = choose();
  if (!choice) return std::nullopt;
  if (choice->at_bound) return SphereHit<T>{positive_zero(*choice->at_bound), choice->entering};
  const T t = detail::rounded_sphere_root<T>(o, d, c, r, choice->root);
  return SphereHit<T>{exact_arithmetic::returned_parameter(t, ray.tmin, ray.tmax), choice->entering};
}

}  // namespace raykit
