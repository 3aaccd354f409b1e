// raykit — the sphere |x - center| == radius and everything that intersects it.
//
// Substituting the seed's ray x(t) = p + t d into |x - c|^2 = r^2 gives the quadratic
// A t^2 + B t + C = 0 with f = p - c, A = d·d, B = 2 f·d, C = f·f - r^2. The two methods differ
// only in how they evaluate its discriminant and roots; both hand the roots to one shared rule
// (first_root_in_range below) that picks the smallest root in [tmin, tmax] and says whether the
// ray enters there.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/methods.hpp"
#include "raykit/plane.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// The sphere surface |x - center| == radius. Only a finite centre and a finite radius > 0
// describe a sphere (is_valid); anything else (radius 0, negative or NaN, a NaN or infinite
// centre, an infinite radius) is never hit.
template <class T>
struct Sphere {
  Vec3<T> center;
  T radius;
};

// t: the ray parameter of the hit, in units of dir.
// entering: the ray goes from outside to inside the ball at t (the near root of a secant).
// It is false at the exit root and at a tangent touch (discriminant exactly 0): a tangent ray
// never goes inside, so it does not enter. A ray whose origin lies exactly on the surface and
// that points inward enters at t = 0.
template <class T>
struct SphereHit {
  T t;
  bool entering;
};

template <class T>
[[nodiscard]] bool is_valid(const Sphere<T>& sphere) noexcept {
  return is_finite(sphere.center) && std::isfinite(sphere.radius) && sphere.radius > 0;
}

// The seed's outward normal N = (x - c) / r. Unit length only when `point` is on the sphere;
// any point is accepted (a point off the surface gives a correspondingly longer or shorter N).
template <class T>
[[nodiscard]] constexpr Vec3<T> sphere_normal(const Sphere<T>& sphere,
                                              const Vec3<T>& point) noexcept {
  return (point - sphere.center) / sphere.radius;
}

namespace detail {

// The real roots of the ray's quadratic, near_root <= far_root. tangent: the discriminant was
// exactly 0, so both roots are the single touching point (near_root == far_root).
template <class T>
struct SphereRoots {
  T near_root, far_root;
  bool tangent;
};

// The one root-selection rule of every sphere method (DESIGN.md section 3): the smallest root
// that in_range accepts. The near root of a secant is where the ray enters the ball; the far
// root is where it leaves, which is the answer when the origin is inside (near root < tmin).
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> first_root_in_range(const Ray<T>& ray,
                                                              const SphereRoots<T>& roots) noexcept {
  if (in_range(ray, roots.near_root)) return SphereHit<T>{positive_zero(roots.near_root), !roots.tangent};
  if (!roots.tangent && in_range(ray, roots.far_root))
    return SphereHit<T>{positive_zero(roots.far_root), false};
  return std::nullopt;
}

}  // namespace detail

// The seed's textbook quadratic, t = (-B ± sqrt(B^2 - 4AC)) / 2A, kept as the reference that
// fails. B^2 - 4AC cancels catastrophically when the sphere is small or far relative to the
// origin (B^2 ≈ 4AC ≈ 4A|f|^2 while their difference is about 4A r^2): it loses eps (D/r)^2 of
// its value, D = |f|, which misclassifies rays within about eps (D/r)^2 of the silhouette and
// costs a few times D/r ulp of t.
// Error of t, measured against a long double reference on the seeded families of
// tests/sphere_test.cpp "[accuracy]" (worst / median, ulp; float, double):
//   origin 2-10 r outside, closest approach <= 0.9 r:   33 / 2.6,    40 / 2.7
//   origin inside (within 0.9 r of the centre):          7.0 / 0.51, 9.9 / 0.50
//   far sphere, D/r up to 1e3 (float) / 1e6 (double):   2300 / 36,   2.0e6 / 1100
// Silhouette sweep ("[sweep]", offsets more than 0.1% of r off the silhouette): float gets 1 in
// 2e4 wrong at D/r = 1e2 and 4% at 1e3; double none up to 1e6, 41% at 1e8, half at 1e10.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                    naive_t) noexcept {
  if (!is_valid(ray) || !is_valid(sphere)) return std::nullopt;
  const Vec3<T> f = ray.origin - sphere.center;
  const T a = dot(ray.dir, ray.dir);
  const T b = 2 * dot(f, ray.dir);
  const T c = dot(f, f) - sphere.radius * sphere.radius;
  const T discriminant = b * b - 4 * a * c;
  if (!(discriminant >= 0)) return std::nullopt;  // also rejects NaN (overflowed inputs)
  const T sqrt_discriminant = std::sqrt(discriminant);
  const T near_root = (-b - sqrt_discriminant) / (2 * a);
  const T far_root = (-b + sqrt_discriminant) / (2 * a);
  return detail::first_root_in_range(ray, detail::SphereRoots<T>{near_root, far_root,
                                                                 discriminant == 0});
}

// Hearn & Baker's discriminant with Press et al.'s root selection (Haines, Günther & Akenine-
// Möller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7, 2019).
// With b = f·d (half the seed's B), the quarter discriminant b^2 - AC equals A (r^2 - l·l),
// where l = f - (b/A) d is the vector from the centre to the ray's closest point (Hearn &
// Baker, Computer Graphics with OpenGL, 3rd ed., 2004, as cited there): l is computed to an absolute error of about eps |f|, so a
// far or small sphere loses eps D/r of the discriminant instead of naive's eps (D/r)^2.
// The roots: q = -(b + sign(b) sqrt(b^2 - AC)) adds two numbers of the same sign, so neither
// q / A nor C / q cancels (Press et al., Numerical Recipes, section 5.6).
// Overflow (|f|^2, r^2 or A r^2 beyond T's range) is a miss, never a wrong hit.
// Error of t, measured as for naive (worst / median, ulp; float, double):
//   origin 2-10 r outside, closest approach <= 0.9 r:   3.9 / 0.58,  3.6 / 0.58
//   origin inside (within 0.9 r of the centre):          7.2 / 0.49,  8.6 / 0.48
//   far sphere, D/r up to 1e3 (float) / 1e6 (double):   4.9 / 0.58,  4.5 / 0.58
// (10x more cases with other seeds: at most 5.9, 11.5 and 5.3.) The inside family's larger
// error is not the method's: f = origin - center is rounded to an absolute eps |center|, which
// is large next to a short exit t; any method that forms f inherits it.
// Silhouette sweep: every offset more than 0.1% of r off the silhouette is classified right up
// to D/r = 1e4 in float and 1e12 in double (the widest misclassified offsets were 2.5e-4 r and
// 1.8e-5 r there, i.e. about eps D/r); the test asserts it up to 1e3 and 1e10.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                    stable_t) noexcept {
  if (!is_valid(ray) || !is_valid(sphere)) return std::nullopt;
  const Vec3<T> f = ray.origin - sphere.center;
  const T a = dot(ray.dir, ray.dir);
  const T b = dot(f, ray.dir);
  const T c = dot(f, f) - sphere.radius * sphere.radius;
  const Vec3<T> closest_offset = f - (b / a) * ray.dir;  // l: centre -> closest point on the line
  const T discriminant =
      a * (sphere.radius * sphere.radius - dot(closest_offset, closest_offset));
  if (!(discriminant >= 0)) return std::nullopt;  // also rejects NaN (overflowed inputs)
  if (discriminant == 0) {
    // Tangent: the double root -b / A is the closest point itself. This branch is also the only
    // way q can be 0 (q == 0 needs b == 0 and a zero discriminant), so C / q is never 0 / 0.
    const T touch = -b / a;
    return detail::first_root_in_range(ray, detail::SphereRoots<T>{touch, touch, true});
  }
  // Press et al.'s q; sign(b) of b == -0.0 is negative, which is as good as positive here.
  const T q = -(b + std::copysign(std::sqrt(discriminant), b));
  if (!std::isfinite(q)) return std::nullopt;  // overflow: C / q would be a spurious 0
  const T q_over_a = q / a;
  const T c_over_q = c / q;
  // q / A is the far root when b < 0 and the near one when b > 0; min/max also keeps the order
  // right if rounding swaps two nearly equal roots.
  return detail::first_root_in_range(
      ray, detail::SphereRoots<T>{std::min(q_over_a, c_over_q), std::max(q_over_a, c_over_q),
                                  false});
}

// ---- exact ------------------------------------------------------------------------------------
//
// Every decision of intersect(ray, sphere, exact) is the exact sign of a polynomial in the
// inputs (float widened exactly to double), through the filtered predicates of raykit/exact
// (Shewchuk 1997: a floating-point evaluation with a proven error bound, expansion arithmetic
// when the bound cannot decide). With f = o - c the ray's quadratic is
// q(t) = A t^2 + 2 b t + C, A = d·d, b = f·d, C = f·f - r*r; r*r is part of the polynomial,
// never rounded, so the sphere is exactly |x - c|^2 = r^2 for the given T radius.

namespace detail {

// sqrt of a non-negative double-double, relative error about 2^-100 plus half the operand's:
// s = sqrt(hi) is within half an ulp, hi - s^2 is exactly representable and fma computes it
// exactly, and one Newton step s + (x - s^2) / 2s doubles the number of correct bits.
[[nodiscard]] inline exact_arithmetic::DoubleDouble sqrt(exact_arithmetic::DoubleDouble x) noexcept {
  if (!(x.hi > 0)) return {0, 0};
  const double s = std::sqrt(x.hi);
  const double correction = (std::fma(-s, s, x.hi) + x.lo) / (2 * s);
  const double hi = s + correction;
  return {hi, correction - (hi - s)};
}

// The same for a scaled double-double of any magnitude: normalised first (hi in [1/2, 1), exact
// but for an underflowing lo, see exact_arithmetic::detail::normalized), an odd exponent made
// even by doubling the significand (exact), then the exponent halved exactly; the double-double
// sqrt above is accurate for such a significand (s^2's error is representable).
[[nodiscard]] inline exact_arithmetic::ScaledDoubleDouble sqrt(
    const exact_arithmetic::ScaledDoubleDouble& x) noexcept {
  if (!(x.significand.hi > 0) || !std::isfinite(x.significand.hi)) return {sqrt(x.significand), 0};
  const exact_arithmetic::ScaledDoubleDouble unit = exact_arithmetic::detail::normalized(x);
  const bool odd = unit.exponent % 2 != 0;
  const exact_arithmetic::DoubleDouble significand =
      odd ? exact_arithmetic::DoubleDouble{2 * unit.significand.hi, 2 * unit.significand.lo}
          : unit.significand;
  return {sqrt(significand), (odd ? unit.exponent - 1 : unit.exponent) / 2};
}

// A = d·d; b, C and the discriminant b^2 - AC are exact_arithmetic::polynomials' SphereB,
// SphereC and SphereDiscriminant, the very polynomials whose signs the predicates decide.
inline constexpr auto squared_length = [](const auto& v) { return dot(v, v); };

// Which root the exact decision picked.
enum class SphereRoot { near_root, far_root, tangent };

// That root of the exact quadratic, rounded to T within 2 ulp of the correctly rounded value.
// b, C, A and the discriminant b^2 - AC are the exact polynomials' values to relative error
// exact_value_tolerance<T> at any magnitude (scaled_value_of: a subnormal direction component
// costs no accuracy), and the root is formed in scaled double-double with Press et al.'s
// selection (Numerical Recipes, section 5.6): q = -(b + sign(b) sqrt(b^2 - AC)) adds two numbers
// of one sign (like_signed_sum), so the near and far roots q/A and C/q (in the order sign(b)
// gives) carry only the inputs' relative errors, about 2^-58 (double) / 2^-28 (float) in all,
// and divide_rounded rounds the quotient once. The tangent root -b/A is one quotient. Overflow
// of the rounded root (a root beyond T's range) gives inf, which the caller rejects.
template <class T>
[[nodiscard]] T rounded_sphere_root(const Vec3<double>& o, const Vec3<double>& d,
                                    const Vec3<double>& c, double r, SphereRoot which) noexcept {
  namespace ea = exact_arithmetic;
  constexpr double tolerance = exact_value_tolerance<T>;
  const ea::ScaledDoubleDouble a = ea::scaled_value_of(tolerance, squared_length, d);
  const ea::ScaledDoubleDouble b = ea::scaled_value_of(tolerance, ea::polynomials::SphereB{}, o, d, c);
  const auto negated = [](const ea::ScaledDoubleDouble& x) {
    return ea::ScaledDoubleDouble{{-x.significand.hi, -x.significand.lo}, x.exponent};
  };
  if (which == SphereRoot::tangent) return ea::divide_rounded<T>(negated(b), a);
  // The relative bound makes b's sign exact, so b.hi's sign is sign(b); b == 0 takes the
  // positive branch (q = -sqrt(discriminant), q/A the near root, C/q the far one).
  const ea::ScaledDoubleDouble root_of_discriminant =
      sqrt(ea::scaled_value_of(tolerance, ea::polynomials::SphereDiscriminant{}, o, d, c, r));
  const bool b_negative = b.significand.hi < 0;
  const ea::ScaledDoubleDouble q = negated(ea::like_signed_sum(
      b, b_negative ? negated(root_of_discriminant) : root_of_discriminant, {}));
  // b >= 0: q < 0, q/A <= C/q. b < 0: q > 0, C/q <= q/A.
  const bool over_a = (which == SphereRoot::near_root) != b_negative;
  if (over_a) return ea::divide_rounded<T>(q, a);
  return ea::divide_rounded<T>(ea::scaled_value_of(tolerance, ea::polynomials::SphereC{}, o, c, r), q);
}

// Every root of the quadratic and its vertex -b/A lie within [-reach, reach]: with
// |b| <= |f||d|, |C| <= |f|^2 + r^2, a root is at most (|b| + sqrt(b^2 + A|C|)) / A
// <= ((1 + sqrt 2)|f| + r) / |d|, and |f| <= sqrt 3 (max|o_i| + max|c_i|), |d| >= max|d_i|;
// 8 (max|o_i| + max|c_i| + r) / max|d_i| exceeds that with room for its own rounding. An
// infinite reach (overflow) disables the shortcut it serves.
[[nodiscard]] inline double sphere_root_reach(const Vec3<double>& o, const Vec3<double>& d,
                                              const Vec3<double>& c, double r) noexcept {
  const auto largest = [](const Vec3<double>& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  };
  return 8 * (largest(o) + largest(c) + r) / largest(d);
}

// Where a bound t lies relative to the roots r1 <= r2 and the vertex v = -b/A, exactly:
//   value = sign q(t): < 0 strictly between the roots, 0 on a root, > 0 outside them (or no
//   real roots at all); vertex = sign(t - v).
// An infinite bound is the limit (value +1, vertex sign(t)), also when reach itself overflowed
// (a radius near DBL_MAX: fuzz_oracle found tmax = inf sent to the predicates then), and so is
// a finite bound beyond `reach`, which no root and no vertex reaches: exact, and it keeps A t^2
// from overflowing.
// A tiny bound (0 < |t| < 2^-200): t^2 A can fall below the subnormals, where the predicates
// need their slow unbounded-exponent stage (raykit/exact/sign.hpp). There q(t) = C + t (2b + A t)
// and t A + b are decided from the accurate values of A, b, C (value_of, relative 2^-60) when
// one term dominates with room to spare: |C| > 4 |t| (2|b| + A|t|) gives sign C, and the vertex
// sign is sign(b) when |b| > 2 A |t|, provided A, b and C are all normal enough for value_of's
// accuracy (Terms::normal). Every other bound goes to the predicates, exact at every magnitude.
// The vertex sign is computed only when asked for.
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
    // value_of has that accuracy only for values in double's normal range: with inputs near
    // 2^-590 (fuzz_oracle) C underflows to 0 or loses its relative accuracy, and the dominance
    // rules would misjudge (a zero may be an underflow). Unless all three are at least 2^-900
    // the rules defer to the predicates, which are exact at every magnitude.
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
      // The margins (factors 4 and 2 and one-sided comparisons) cover the 2^-52 relative
      // errors of the hi parts and the rounding of these few products, which cannot underflow
      // below the 2^-1074 granularity that decides: a product that underflows is far below the
      // term it is compared with.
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
// exactly 0) hit; `entering` as SphereHit documents it.
// Decision (sphere.hpp's fast methods share the root-selection rule, here made exact): with
// s = sign q(bound) and w = sign(bound - vertex) at both bounds (detail::SphereBound),
//   s_lo < 0: inside at tmin, the far root r2 is next; a hit iff s_hi >= 0 (r2 <= tmax).
//   s_lo == 0: tmin itself is a root — r1 (entering) if w_lo < 0, r2 (leaving) if w_lo > 0,
//              the tangent point if w_lo == 0.
//   s_lo > 0 and s_hi < 0: r1 lies inside (tmin, tmax), entering.
//   s_lo > 0 and s_hi == 0: tmax is a root; r1 < tmax if tmax is r2 (w_hi > 0) and then r1 is
//              the answer (tmin < r1 as tmin is outside [r1, r2] and below tmax), else tmax.
//   both > 0: both bounds outside the root interval; a hit iff tmin < v < tmax (w_lo < 0 < w_hi)
//              and the discriminant b^2 - AC >= 0; then r1, a tangent touch when it is 0.
// So the discriminant's sign is needed only in the last case, and the degree-4 evaluations of
// q at a finite bound only when the bound lies within sphere_root_reach.
// t: a bound that is itself a root is returned as it is; otherwise the root computed by
// detail::rounded_sphere_root, within 2 ulp of the correctly rounded exact root, clamped into
// [tmin, tmax] (which can only bring it closer). A root whose rounding overflows T (beyond
// T's largest finite value) is a miss: hits have finite t.
// Measured against a long double reference (tests/sphere_test.cpp "[accuracy]", outside,
// inside and far families): worst 0.50 ulp in float and double, i.e. correctly rounded in
// practice; stable's inside-family error (7-9 ulp, from rounding f = o - c) is gone.
// Invalid rays and spheres (radius <= 0, NaN or inf, non-finite centre) never hit. Range: every
// finite input (the predicates fall back to unbounded exponents outside 2^-216 .. 2^250, see
// raykit/exact/sign.hpp); fuzz_oracle checks radii up to DBL_MAX and inputs near 2^-1022.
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
  if (!std::isfinite(t)) return std::nullopt;
  return SphereHit<T>{positive_zero(std::clamp(t, ray.tmin, ray.tmax)), choice->entering};
}

// ---- spawning rays from a hit --------------------------------------------------------------

namespace detail {

// Higham's gamma_n = n u / (1 - n u), u = epsilon / 2: the relative error bound of n roundings.
template <class T>
[[nodiscard]] constexpr T rounding_gamma(int n) noexcept {
  constexpr T unit_roundoff = std::numeric_limits<T>::epsilon() / 2;
  return n * unit_roundoff / (1 - n * unit_roundoff);
}

}  // namespace detail

// A ray leaving the sphere at a hit of `ray`, towards `direction`, whose origin lies strictly
// on the side of the surface that `direction` points to (pbrt-v4's reprojection and
// OffsetRayOrigin: Pharr, Jakob & Humphreys, Physically Based Rendering, 4th ed., 6.8.6), so
// the new ray cannot find the surface it leaves again at t ~ 0. The sphere hit holds only t,
// so the ray that produced it is an argument. Returns {origin, direction, 0, inf}.
//
// The side: outward (away from the centre) when dot(direction, n) >= 0, n the computed outward
// normal at the hit, inward otherwise (pbrt's rule).
//
// The point. x = o + t d is computed and reprojected onto the sphere,
//   p = c + r f / |f|,  f = x - c  (f scaled first by a power of two to a largest component
//   in [1, 2), which changes nothing but keeps |f|^2 clear of under- and overflow),
// so its accuracy does not depend on x's: only f's direction is used, and x can be any point
// near the surface (the hit's t from any method). Error bound, with s* = c + r f/|f| the exact
// surface point in f's direction, u = epsilon / 2 and gamma_n = n u / (1 - n u):
//   |f|^2 rounds with relative error <= gamma_3 (three squares and two sums of nonnegative
//   terms), its sqrt adds u: L = |f| (1 + e1), |e1| <= gamma_3;  s = fl(r / L) = (r / |f|)(1 + e2),
//   |e2| <= gamma_5;  g_i = fl(s f_i) = r nu_i (1 + e3), |e3| <= gamma_6 (nu = f / |f|);
//   p_i = fl(c_i + g_i) = (c_i + g_i)(1 + e4), |e4| <= u. Hence
//   |p_i - s*_i| <= gamma_6 |r nu_i| + u |c_i + g_i| <= gamma_7 |g_i| + gamma_2 |p_i| =: err_i.
// pbrt's bound for its object-space sphere (c = 0) is gamma_5 |p|; with a centre the rounding
// of c + g adds the |p_i| term. The code computes err_i as gamma_8 |g_i| + gamma_3 |p_i| (one
// spare gamma step absorbs the rounding of the bound's own arithmetic) plus 2 denorm_min.
// The normal n = g / r: n_i = nu_i (1 + e5), |e5| <= gamma_7, so n and nu agree in sign.
//
// The offset. Outward: p + delta n with delta = (1 + 32 u) sum_i |n_i| err_i (rounded as
// computed), each component then moved one ulp further in the direction of the offset
// (nextafter), so rounding cannot pull it back. Proof that the origin q is strictly outside:
// write q = s* + w. Then |q - c|^2 = r^2 + 2 r nu·w + |w|^2 since s* - c = r nu, so nu·w > 0
// suffices (convexity: the ball lies behind the tangent plane at s*).
// nu·w = nu·(p - s*) + nu·(offset) + nu·(nextafter step), and
//   nu·(p - s*) >= -sum |nu_i| err_i >= -sum |n_i| err_i / (1 - gamma_7),
//   nu·offset = delta sum nu_i n_i (1 + e_i) >= delta (1 - gamma_8) (sum nu_i^2 = 1),
//   nu·step >= 0 (each step has the sign of n_i, hence of nu_i, or is zero),
// and (1 + 32 u)(1 - u)(1 - gamma_8)(1 - gamma_7)(1 - gamma_3) > 1 (the last factor covers the
// rounding of the sum), so nu·w > 0. No condition on the sizes involved (short of under- and
// overflow).
// Inward: p - delta n with delta = 2 (1 + 32 u) sum_i |n_i| err_i + 32 E^2 / r,
// E = sum_i err_i, the curvature term paying for the tangential error. Strictly inside whenever
// E <= r / 64 (the point's error small against the sphere, e.g. |c| u <= r / 2000): then
// -nu·w >= delta (1 - gamma_8) - sum |n_i| err_i / (1 - gamma_7) >= 32 E^2 / r (1 - 12 u), and
// |w| <= E (1 + gamma_2) + 1.74 delta + 1.01 E <= 6.5 E (delta <= 2.52 E; the nextafter steps
// and the rounding of p + offset are within 3.01 u |q_i| <= 1.01 err_i + ...), so
// |q - c|^2 - r^2 = 2 r nu·w + |w|^2 <= -62 E^2 + 42.3 E^2 < 0. Beyond E = r / 64 no offset
// is guaranteed; delta is then capped at r, which keeps the origin near the centre rather
// than across the ball.
// Precondition: `hit` came from intersecting `ray` with `sphere` (any method). A hit point at the
// centre itself (no direction to reproject along) returns the unreprojected point x.
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Sphere<T>& sphere, const Ray<T>& ray, const SphereHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  constexpr T unit_roundoff = std::numeric_limits<T>::epsilon() / 2;
  const Vec3<T> x = point_at(ray, hit.t);
  Vec3<T> f = x - sphere.center;
  const T largest = std::max({std::abs(f.x), std::abs(f.y), std::abs(f.z)});
  if (!(largest > 0) || !std::isfinite(largest)) {
    return Ray<T>{x, direction, 0, detail::infinity<T>};
  }
  const int exponent = std::ilogb(largest);
  f = {std::ldexp(f.x, -exponent), std::ldexp(f.y, -exponent), std::ldexp(f.z, -exponent)};
  const T scale = sphere.radius / std::sqrt(dot(f, f));
  const Vec3<T> from_center = scale * f;  // g
  const Vec3<T> point = sphere.center + from_center;
  const Vec3<T> normal = from_center / sphere.radius;
  const T tiny = std::numeric_limits<T>::denorm_min();
  const Vec3<T> error{
      detail::rounding_gamma<T>(8) * std::abs(from_center.x) +
          detail::rounding_gamma<T>(3) * std::abs(point.x) + 2 * tiny,
      detail::rounding_gamma<T>(8) * std::abs(from_center.y) +
          detail::rounding_gamma<T>(3) * std::abs(point.y) + 2 * tiny,
      detail::rounding_gamma<T>(8) * std::abs(from_center.z) +
          detail::rounding_gamma<T>(3) * std::abs(point.z) + 2 * tiny};
  const T normal_error = dot(abs(normal), error);
  const bool outward = !(dot(direction, normal) < 0);
  T distance = (1 + 32 * unit_roundoff) * normal_error;
  if (!outward) {
    const T total_error = error.x + error.y + error.z;
    distance = std::min(2 * distance + 32 * (total_error / sphere.radius) * total_error,
                        sphere.radius);
    distance = -distance;
  }
  const Vec3<T> offset = distance * normal;
  Vec3<T> origin = point + offset;
  const auto push = [](T& coordinate, T step) {
    if (step > 0) coordinate = std::nextafter(coordinate, detail::infinity<T>);
    if (step < 0) coordinate = std::nextafter(coordinate, -detail::infinity<T>);
  };
  push(origin.x, offset.x);
  push(origin.y, offset.y);
  push(origin.z, offset.z);
  return Ray<T>{origin, direction, 0, detail::infinity<T>};
}

// The default method: stable.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray,
                                                    const Sphere<T>& sphere) noexcept {
  return intersect(ray, sphere, stable);
}

}  // namespace raykit
