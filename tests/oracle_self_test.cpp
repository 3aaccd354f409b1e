// The CGAL oracle (lib/oracle) tested on its own, before anything is compared against it:
// hand-derived exact answers, an independent re-derivation over GMP rationals (mpq_class)
// rounded by MPFR, the polygon oracle against CGAL's triangle test on fans of convex polygons,
// the fast methods on well-conditioned cases (where any correct oracle agrees with them), and
// the oracle's rounding search on its own.
#include <catch2/catch.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../lib/oracle/src/internal.hpp"  // the oracle's rounding search, tested on its own
#include "raykit/oracle.hpp"
#include "raykit/raykit.hpp"
#include "support/hexfloat.hpp"
#include "support/ulp.hpp"

using raykit::Plane;
using raykit::PolygonView;
using raykit::Ray;
using raykit::Sphere;
using raykit::Triangle;
using raykit::Vec3;
using raykit::oracle::Relation;
using raykit_test::hex;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// ---- the independent reference: mpq_class and MPFR -----------------------------------------

struct Q3 {
  mpq_class x, y, z;
};
Q3 q3(const Vec3<double>& v) { return {mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)}; }
Q3 sub(const Q3& u, const Q3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
mpq_class qdot(const Q3& u, const Q3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
Q3 qcross(const Q3& u, const Q3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

// q rounded to T by MPFR (to nearest, ties to even, subnormals and overflow as IEEE 754).
// MPFR's idiom: round to T's precision in the wide exponent range, then narrow the range to
// T's and let check_range (overflow, underflow) and subnormalize finish with the ternary value,
// so nothing is rounded twice (x_high itself may lie far outside T's range).
template <class T>
T mpfr_rounded(const mpfr_t x_high) {
  const mpfr_exp_t old_emin = mpfr_get_emin(), old_emax = mpfr_get_emax();
  const bool single = std::is_same_v<T, float>;
  mpfr_t x;
  mpfr_init2(x, std::numeric_limits<T>::digits);
  int inexact = mpfr_set(x, x_high, MPFR_RNDN);
  mpfr_set_emin(single ? -148 : -1073);
  mpfr_set_emax(single ? 128 : 1024);
  inexact = mpfr_check_range(x, inexact, MPFR_RNDN);
  inexact = mpfr_subnormalize(x, inexact, MPFR_RNDN);
  const T result = single ? mpfr_get_flt(x, MPFR_RNDN) : static_cast<T>(mpfr_get_d(x, MPFR_RNDN));
  mpfr_clear(x);
  mpfr_set_emin(old_emin);
  mpfr_set_emax(old_emax);
  return result + T(0);
}
template <class T>
T rounded(const mpq_class& q) {
  mpfr_t x;
  mpfr_init2(x, 2000);  // q's numerator and denominator here have far fewer bits: exact
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  const T result = mpfr_rounded<T>(x);
  mpfr_clear(x);
  return result;
}

template <class T>
Vec3<double> wide(const Vec3<T>& v) {
  return raykit::convert<double>(v);
}

struct TriangleReference {
  bool hit = false, coplanar = false, degenerate = false;
  Relation relation = Relation::miss;
  mpq_class t, b0, b1, b2;
};

// Cramer's rule over the rationals, for rays that are not parallel to the plane (the coplanar
// case is left to CGAL's constructions in the oracle, tested by hand below).
template <class T>
TriangleReference triangle_reference(const Ray<T>& ray, const Triangle<T>& tri) {
  TriangleReference r;
  const Q3 a = q3(wide(tri.a)), b = q3(wide(tri.b)), c = q3(wide(tri.c));
  const Q3 o = q3(wide(ray.origin)), d = q3(wide(ray.dir));
  const Q3 n = qcross(sub(b, a), sub(c, a));
  if (n.x == 0 && n.y == 0 && n.z == 0) {
    r.degenerate = true;
    return r;
  }
  const mpq_class nd = qdot(n, d);
  if (nd == 0) {
    r.coplanar = qdot(n, sub(a, o)) == 0;
    return r;
  }
  const mpq_class t = qdot(n, sub(a, o)) / nd;
  const mpq_class U = qdot(d, qcross(sub(b, o), sub(c, o))) / nd;
  const mpq_class V = qdot(d, qcross(sub(c, o), sub(a, o))) / nd;
  const mpq_class W = qdot(d, qcross(sub(a, o), sub(b, o))) / nd;
  const bool in_range = (!std::isfinite(double(ray.tmin)) || t >= mpq_class(double(ray.tmin))) &&
                        (!std::isfinite(double(ray.tmax)) || t <= mpq_class(double(ray.tmax)));
  if (U < 0 || V < 0 || W < 0 || !in_range) return r;
  r.hit = true;
  const int zeros = (U == 0) + (V == 0) + (W == 0);
  r.relation = zeros == 0 ? Relation::interior : zeros == 1 ? Relation::edge : Relation::vertex;
  r.t = t;
  r.b0 = U;
  r.b1 = V;
  r.b2 = W;
  return r;
}

template <class T>
Triangle<T> tri(Vec3<T> a, Vec3<T> b, Vec3<T> c) {
  return {a, b, c};
}

template <class T>
Ray<T> ray(Vec3<T> o, Vec3<T> d, T tmin = 0, T tmax = std::numeric_limits<T>::infinity()) {
  Ray<T> r;
  r.origin = o;
  r.dir = d;
  r.tmin = tmin;
  r.tmax = tmax;
  return r;
}

template <class T>
T uniform(std::mt19937_64& random, T lo, T hi) {
  return std::uniform_real_distribution<T>(lo, hi)(random);
}
template <class T>
Vec3<T> uniform3(std::mt19937_64& random, T lo, T hi) {
  return {uniform(random, lo, hi), uniform(random, lo, hi), uniform(random, lo, hi)};
}

template <class T>
Ray<T> random_bounds(std::mt19937_64& random, Ray<T> r) {
  const T tinf = std::numeric_limits<T>::infinity();
  switch (random() % 6) {
    case 0: r.tmin = uniform<T>(random, 0, 1); r.tmax = uniform<T>(random, 1, 3); break;
    case 1: r.tmin = -tinf; r.tmax = uniform<T>(random, 0, 2); break;
    case 2: r.tmin = -tinf; r.tmax = tinf; break;
    case 3: r.tmin = uniform<T>(random, -1, 1); break;
    default: break;  // [0, inf)
  }
  return r;
}

// An exact number for the search's own test: mpq_class behind operators that return the type
// itself (the search builds `k > 0 ? x * y : -(x * y)`, which gmpxx's expression templates
// cannot type).
struct Rational {
  mpq_class value;
  explicit Rational(double x) : value(x) {}
  explicit Rational(mpq_class x) : value(std::move(x)) {}
  friend Rational operator+(const Rational& x, const Rational& y) {
    return Rational(mpq_class(x.value + y.value));
  }
  friend Rational operator*(const Rational& x, const Rational& y) {
    return Rational(mpq_class(x.value * y.value));
  }
  friend Rational operator-(const Rational& x) { return Rational(mpq_class(-x.value)); }
};

}  // namespace

// ---- the rounding search --------------------------------------------------------------------

// round_to_nearest knows x only through exact comparisons; its estimate only says where to
// start. From any estimate (the wrong sign and the far end of the range among them: from -max
// to a positive x its gallop needs a step of 2^63, which once overflowed and never ended) it
// returns MPFR's rounding of x, within its stated budget of about 130 comparisons; from a
// close estimate within ~4.
TEMPLATE_TEST_CASE("oracle: the rounding search from any estimate", "[oracle][selftest]", float,
                   double) {
  using T = TestType;
  const double max = std::numeric_limits<double>::max();
  const mpq_class third = mpq_class(1) / 3;
  const std::vector<mpq_class> values{
      mpq_class(std::ldexp(1.5, 232)) + third,  // far from any estimate on the other side
      -mpq_class(std::ldexp(1.5, 232)) - third,
      mpq_class(std::ldexp(1.0, -1070)) * third,  // subnormal in double, zero in float
      mpq_class(1) + mpq_class(std::ldexp(1.0, -53)),  // a tie in double: to even, 1
      mpq_class(max) * 2,                              // beyond both ranges: infinity
      mpq_class(0),
      third};
  for (const mpq_class& x : values) {
    const T expected = rounded<T>(x);
    const double close = x.get_d();
    for (const double estimate : {-max, max, -inf, inf, std::nan(""), 0.0, -close, close}) {
      int comparisons = 0;
      const auto sign_against = [&](const Rational& m) {
        ++comparisons;
        return sgn(mpq_class(x - m.value));
      };
      const T result = raykit::oracle::detail::round_to_nearest<T, Rational>(estimate, sign_against);
      INFO("x " << x.get_d() << ", estimate " << estimate);
      CHECK(hex(result) == hex(expected));  // also tells -0 from +0
      CHECK(comparisons <= 130);
      const bool close_in_range = std::abs(close) <= double(std::numeric_limits<T>::max());
      if (estimate == close && close_in_range) CHECK(comparisons <= 4);
    }
  }
}

// ---- triangles ------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("oracle: triangles, hand-derived answers", "[oracle][selftest]", float, double) {
  using T = TestType;
  const T tinf = std::numeric_limits<T>::infinity();
  const Triangle<T> unit = tri<T>({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const Vec3<T> up{0, 0, 1};

  SECTION("interior, edge, vertex, miss") {
    auto a = raykit::oracle::intersect(ray<T>({T(0.25), T(0.25), -1}, up), unit);
    CHECK(a.hit);
    CHECK(a.relation == Relation::interior);
    CHECK(a.t == 1);
    CHECK(a.b0 == T(0.5));
    CHECK(a.b1 == T(0.25));
    CHECK(a.b2 == T(0.25));
    a = raykit::oracle::intersect(ray<T>({T(0.5), 0, -1}, up), unit);
    CHECK(a.relation == Relation::edge);
    CHECK((a.b0 == T(0.5) && a.b1 == T(0.5) && a.b2 == 0));
    a = raykit::oracle::intersect(ray<T>({T(0.5), T(0.5), -1}, up), unit);  // hypotenuse
    CHECK(a.relation == Relation::edge);
    CHECK(a.b0 == 0);
    a = raykit::oracle::intersect(ray<T>({0, 1, -1}, up), unit);
    CHECK(a.relation == Relation::vertex);
    CHECK((a.b0 == 0 && a.b1 == 0 && a.b2 == 1));
    a = raykit::oracle::intersect(ray<T>({T(0.5), T(0.5) + std::numeric_limits<T>::epsilon(), -1}, up), unit);
    CHECK_FALSE(a.hit);
    CHECK(a.relation == Relation::miss);
    CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({1, 1, -1}, up), unit));
    CHECK(raykit::oracle::do_intersect(ray<T>({0, 0, -1}, up), unit));
    // winding does not matter
    a = raykit::oracle::intersect(ray<T>({T(0.25), T(0.25), -1}, up), tri<T>(unit.a, unit.c, unit.b));
    CHECK((a.hit && a.b1 == T(0.25) && a.b2 == T(0.25)));
  }
  SECTION("t is the exact quotient rounded once, ties to even") {
    // t = 1/3
    auto a = raykit::oracle::intersect(ray<T>({T(0.25), T(0.25), -1}, {0, 0, 3}), unit);
    CHECK(a.t == static_cast<T>(1.0L / 3.0L));
    CHECK(a.t == rounded<T>(mpq_class(1, 3)));
    // t = 1 + 2^-p: exactly halfway between 1 and its successor: to even (1).
    const int p = std::numeric_limits<T>::digits;
    const T half_ulp = std::ldexp(T(1), -p);
    const Triangle<T> high = tri<T>({-1, -1, 1}, {4, -1, 1}, {-1, 4, 1});
    a = raykit::oracle::intersect(ray<T>({0, 0, -half_ulp}, up), high);
    CHECK(a.t == 1);
    // t = 1 + 3 * 2^-p: halfway between 1 + 2^(1-p) (odd) and 1 + 2^(2-p) (even): up.
    const Triangle<T> higher = tri<T>({-1, -1, 1 + 2 * half_ulp}, {4, -1, 1 + 2 * half_ulp},
                                      {-1, 4, 1 + 2 * half_ulp});
    a = raykit::oracle::intersect(ray<T>({0, 0, -half_ulp}, up), higher);
    CHECK(a.t == 1 + 4 * half_ulp);
    // just above the midpoint: up
    a = raykit::oracle::intersect(ray<T>({0, 0, -half_ulp * T(1.5)}, up), high);
    CHECK(a.t == 1 + 2 * half_ulp);
  }
  SECTION("subnormal t: ties to even at the bottom of the range") {
    const T tiny = std::numeric_limits<T>::denorm_min();
    const auto at_height = [&](T z, T dz) {
      const Triangle<T> flat = tri<T>({-1, -1, z}, {4, -1, z}, {-1, 4, z});
      return raykit::oracle::intersect(ray<T>({0, 0, 0}, {0, 0, dz}), flat).t;
    };
    CHECK(at_height(tiny, 2) == 0);             // tiny / 2: halfway between 0 and tiny, even 0
    CHECK(at_height(3 * tiny, 2) == 2 * tiny);  // 1.5 tiny: halfway, even 2 tiny
    CHECK(at_height(5 * tiny, 4) == tiny);      // 1.25 tiny
    CHECK(at_height(tiny, 1) == tiny);
    CHECK(at_height(std::numeric_limits<T>::min(), 3) ==
          rounded<T>(mpq_class(double(std::numeric_limits<T>::min())) / 3));
  }
  SECTION("the overflow threshold: max + half an ulp rounds to infinity, just below to max") {
    const int k = 10;
    const int e = std::numeric_limits<T>::max_exponent;  // 2^e: the first power beyond max
    const int p = std::numeric_limits<T>::digits;
    // t = (2^(e-k) - 2^(e-p-1-k)) / 2^-k = 2^e - 2^(e-p-1) = max + half an ulp of max
    const T c = std::ldexp(T(1), e - k), lift = std::ldexp(T(1), e - p - 1 - k);
    const Triangle<T> flat = tri<T>({-1, -1, c}, {4, -1, c}, {-1, 4, c});
    auto a = raykit::oracle::intersect(ray<T>({0, 0, lift}, {0, 0, std::ldexp(T(1), -k)}), flat);
    CHECK((a.hit && std::isinf(a.t)));
    a = raykit::oracle::intersect(ray<T>({0, 0, std::nextafter(lift, std::numeric_limits<T>::infinity())}, {0, 0, std::ldexp(T(1), -k)}), flat);
    CHECK((a.hit && a.t == std::numeric_limits<T>::max()));
  }
  SECTION("an exact t beyond T's range rounds to infinity") {
    const T big = std::numeric_limits<T>::max() / 2;
    const auto a = raykit::oracle::intersect(
        ray<T>({T(0.25), T(0.25), -big}, {0, 0, T(1) / 1024}), unit);
    CHECK(a.hit);
    CHECK(std::isinf(a.t));
    CHECK(a.t > 0);
  }
  SECTION("bounds: closed at both ends, exact at the bound") {
    const Vec3<T> o{T(0.25), T(0.25), -1};
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, 0, T(0.5)), unit).hit);
    auto a = raykit::oracle::intersect(ray<T>(o, up, 0, 1), unit);
    CHECK((a.hit && a.t_at_bound && a.t == 1));
    a = raykit::oracle::intersect(ray<T>(o, up, 1, 2), unit);
    CHECK((a.hit && a.t_at_bound));
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, std::nextafter(T(1), T(2)), 2), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, 0, std::nextafter(T(1), T(0))), unit).hit);
    a = raykit::oracle::intersect(ray<T>(o, up, 1, 1), unit);  // a single point, on the triangle
    CHECK((a.hit && a.t == 1));
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, 2, 2), unit).hit);
    // behind the origin: only with tmin < 0
    const Vec3<T> above{T(0.25), T(0.25), 1};
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(above, up), unit).hit);
    a = raykit::oracle::intersect(ray<T>(above, up, -tinf, 0), unit);
    CHECK((a.hit && a.t == -1));
    a = raykit::oracle::intersect(ray<T>(above, up, -tinf, tinf), unit);
    CHECK((a.hit && a.t == -1 && !a.t_at_bound));
    a = raykit::oracle::intersect(ray<T>(above, up, -2, tinf), unit);
    CHECK((a.hit && a.t == -1));
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(above, up, tinf, tinf), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(above, up, -tinf, -tinf), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(above, up, T(-0.5), tinf), unit).hit);
    a = raykit::oracle::intersect(ray<T>(above, up, T(-0.0), tinf), unit);
    CHECK_FALSE(a.hit);
  }
  SECTION("invalid rays never hit") {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const Vec3<T> o{T(0.25), T(0.25), -1};
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, {0, 0, 0}), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>({nan, 0, 0}, up), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, {0, 0, tinf}), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, nan, 1), unit).hit);
    CHECK_FALSE(raykit::oracle::intersect(ray<T>(o, up, 2, 1), unit).hit);
    CHECK_FALSE(raykit::oracle::do_intersect(ray<T>(o, up, 2, 1), unit));
  }
  SECTION("degenerate triangles never hit, decided exactly") {
    const Vec3<T> o{T(0.25), T(0.25), -1};
    auto a = raykit::oracle::intersect(ray<T>({1, 1, -1}, up), tri<T>({0, 0, 0}, {1, 1, 0}, {2, 2, 0}));
    CHECK((a.degenerate && !a.hit));
    a = raykit::oracle::intersect(ray<T>(o, up), tri<T>({0, 0, 0}, {1, 0, 0}, {1, 0, 0}));
    CHECK((a.degenerate && !a.hit));
    a = raykit::oracle::intersect(ray<T>({0, 0, -1}, up), tri<T>({0, 0, 0}, {0, 0, 0}, {0, 0, 0}));
    CHECK((a.degenerate && !a.hit));
    CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({0, 0, -1}, up), tri<T>({0, 0, 0}, {0, 0, 0}, {0, 0, 0})));
    // nearly collinear is not degenerate: (0,0,0), (1,1,0), (2, 2 + ulp, 0)
    const T two_up = std::nextafter(T(2), T(3));
    a = raykit::oracle::intersect(ray<T>({1, 1, -1}, up), tri<T>({0, 0, 0}, {1, 1, 0}, {2, two_up, 0}));
    CHECK_FALSE(a.degenerate);
    CHECK(a.hit);  // (1, 1) is the vertex b
    CHECK(a.relation == Relation::vertex);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    a = raykit::oracle::intersect(ray<T>(o, up), tri<T>({0, 0, 0}, {1, 0, 0}, {0, nan, 0}));
    CHECK((a.degenerate && !a.hit));
  }
  SECTION("coplanar rays: the smallest t of the overlap") {
    const Vec3<T> x{1, 0, 0};
    auto a = raykit::oracle::intersect(ray<T>({-1, T(0.25), 0}, x), unit);
    CHECK((a.hit && a.coplanar && a.relation == Relation::coplanar));
    CHECK(a.t == 1);
    CHECK((a.b0 == T(0.75) && a.b1 == 0 && a.b2 == T(0.25)));
    a = raykit::oracle::intersect(ray<T>({T(0.25), T(0.25), 0}, x), unit);  // starts inside
    CHECK((a.hit && a.t == 0 && a.t_at_bound));
    CHECK((a.b0 == T(0.5) && a.b1 == T(0.25) && a.b2 == T(0.25)));
    a = raykit::oracle::intersect(ray<T>({T(0.25), T(0.25), 0}, x, -tinf, tinf), unit);  // line
    CHECK((a.hit && a.t == T(-0.25) && !a.t_at_bound));
    a = raykit::oracle::intersect(ray<T>({-1, 2, 0}, x), unit);
    CHECK((!a.hit && a.coplanar && a.relation == Relation::miss));
    a = raykit::oracle::intersect(ray<T>({-1, 1, 0}, x), unit);  // touches the vertex c only
    CHECK((a.hit && a.relation == Relation::coplanar && a.t == 1 && a.b2 == 1));
    a = raykit::oracle::intersect(ray<T>({-1, 0, 0}, x), unit);  // along the edge ab
    CHECK((a.hit && a.t == 1 && a.b0 == 1));
    a = raykit::oracle::intersect(ray<T>({-1, T(0.25), 0}, x, 0, T(0.5)), unit);  // ends short
    CHECK_FALSE(a.hit);
    a = raykit::oracle::intersect(ray<T>({-1, T(0.25), 0}, x, 0, 1), unit);  // ends on the edge
    CHECK((a.hit && a.t == 1 && a.t_at_bound));
    // backward: the points for t in [-2, -1.25] are on the triangle; the smallest t is -2
    a = raykit::oracle::intersect(ray<T>({2, T(0.25), 0}, x, -tinf, 0), unit);
    CHECK((a.hit && a.t == -2));
    a = raykit::oracle::intersect(ray<T>({2, T(0.25), 0}, {T(-3), 0, 0}), unit);  // t = 1.25/3
    CHECK((a.hit && a.t == rounded<T>(mpq_class(5, 12))));
  }
  SECTION("nearly coplanar: one ulp off the plane") {
    const T tiny = std::numeric_limits<T>::denorm_min();
    auto a = raykit::oracle::intersect(ray<T>({-1, T(0.25), tiny}, {1, 0, 0}), unit);
    CHECK_FALSE(a.hit);
    CHECK_FALSE(a.coplanar);
    a = raykit::oracle::intersect(ray<T>({T(-0.875), T(0.25), tiny}, {1, 0, -tiny}), unit);
    CHECK((a.hit && a.relation == Relation::interior && a.t == 1));
    a = raykit::oracle::intersect(ray<T>({-1, T(0.25), tiny}, {1, 0, -tiny}), unit);
    CHECK((a.hit && a.relation == Relation::edge && a.t == 1));  // (0, 0.25) on the edge ca
    a = raykit::oracle::intersect(ray<T>({T(0.5), T(0.25), tiny}, {1, 0, -tiny}), unit);
    CHECK_FALSE(a.hit);  // crosses the plane at t = 1, (1.5, 0.25): outside
  }
}

TEMPLATE_TEST_CASE("oracle: triangles against an mpq re-derivation", "[oracle][selftest]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 random(20240611);
  int hits = 0, compared = 0;
  for (int i = 0; i < 20000; ++i) {
    Triangle<T> t{uniform3<T>(random, -1, 1), uniform3<T>(random, -1, 1), uniform3<T>(random, -1, 1)};
    Vec3<T> origin = uniform3<T>(random, -3, 3);
    Vec3<T> target = uniform3<T>(random, T(-0.8), T(0.8));
    // some exactly through a vertex or along an axis-aligned edge grid
    if (i % 10 == 0) target = t.b;
    Ray<T> r = random_bounds(random, ray<T>(origin, target - origin));
    const auto answer = raykit::oracle::intersect(r, t);
    const TriangleReference reference = triangle_reference(r, t);
    if (reference.coplanar) continue;
    ++compared;
    INFO(hex(r) << " " << hex(t));
    REQUIRE(answer.hit == reference.hit);
    REQUIRE(raykit::oracle::do_intersect(r, t) == reference.hit);
    REQUIRE(answer.relation == reference.relation);
    if (!reference.hit) continue;
    ++hits;
    REQUIRE(answer.t == rounded<T>(reference.t));
    REQUIRE(answer.b0 == rounded<T>(reference.b0));
    REQUIRE(answer.b1 == rounded<T>(reference.b1));
    REQUIRE(answer.b2 == rounded<T>(reference.b2));
  }
  CHECK(compared > 19000);
  CHECK(hits > 2000);
}

// compare_hit_parameters: the exact order of two triangles' first points, against mpq t's
// (the pairs come from the family above: one ray, two random triangles it hits), and by hand
// for t's one ulp cannot separate and for a coplanar first point.
TEMPLATE_TEST_CASE("oracle: compare_hit_parameters orders first points exactly", "[oracle][selftest]", float,
                   double) {
  using T = TestType;
  using raykit::oracle::compare_hit_parameters;
  std::mt19937_64 random(20240612);
  int pairs = 0;
  for (int i = 0; i < 60000 && pairs < 2000; ++i) {
    const Vec3<T> origin = uniform3<T>(random, -3, 3);
    const Vec3<T> target = uniform3<T>(random, T(-0.3), T(0.3));
    const Ray<T> r = ray<T>(origin, target - origin);
    // two triangles around the target, a vertex sometimes shared
    const Vec3<T> shared = target + uniform3<T>(random, T(-0.5), T(0.5));
    const Triangle<T> first{shared, target + uniform3<T>(random, -1, 1), target + uniform3<T>(random, -1, 1)};
    const Triangle<T> second{i % 3 == 0 ? shared : target + uniform3<T>(random, -1, 1), target + uniform3<T>(random, -1, 1),
                             target + uniform3<T>(random, -1, 1)};
    const TriangleReference a = triangle_reference(r, first), b = triangle_reference(r, second);
    if (!a.hit || !b.hit) {
      if (!raykit::oracle::intersect(r, first).hit) CHECK_THROWS_AS(compare_hit_parameters(r, first, second), std::invalid_argument);
      continue;
    }
    ++pairs;
    INFO(hex(r) << " " << hex(first) << " " << hex(second));
    const int expected = a.t < b.t ? -1 : (a.t > b.t ? 1 : 0);
    REQUIRE(compare_hit_parameters(r, first, second) == expected);
    REQUIRE(compare_hit_parameters(r, second, first) == -expected);
    REQUIRE(compare_hit_parameters(r, first, first) == 0);
  }
  CHECK(pairs >= 2000);
  // t = 4 on the plane z = 1; t = 4 - 0.75 eps on the plane z = 1 + eps (3 - y) / 4 (eps = ulp
  // of 1): both round to 4, and the exact order is still strict
  const T eps = std::numeric_limits<T>::epsilon();
  const Ray<T> down = ray<T>({0, 0, 5}, {0, 0, -1});
  const Triangle<T> flat = tri<T>({-1, -1, 1}, {3, -1, 1}, {-1, 3, 1});
  const Triangle<T> tilted = tri<T>({-1, -1, 1 + eps}, {3, -1, 1 + eps}, {-1, 3, 1});
  REQUIRE(raykit::oracle::intersect(down, flat).t == raykit::oracle::intersect(down, tilted).t);
  CHECK(compare_hit_parameters(down, flat, tilted) == 1);
  CHECK(compare_hit_parameters(down, tilted, flat) == -1);
  // a ray in the plane z = 1 meets `flat` first at x = -1 (t = 1), a crossing triangle at x = 0
  const Ray<T> along = ray<T>({-2, 0, 1}, {1, 0, 0});
  const Triangle<T> crossing = tri<T>({0, -1, 0}, {0, 1, 0}, {0, 0, 2});
  CHECK(compare_hit_parameters(along, flat, crossing) == -1);
  CHECK(compare_hit_parameters(along, crossing, flat) == 1);
}

// ---- spheres --------------------------------------------------------------------------------

namespace {

// |o + t d - c|^2 - r^2 = A t^2 + 2 b t + C, exactly.
struct SphereQuadratic {
  mpq_class A, b, C;
  int sign_at(const mpq_class& t) const { return sgn(mpq_class((A * t + 2 * b) * t + C)); }
};
template <class T>
SphereQuadratic sphere_quadratic(const Ray<T>& r, const Sphere<T>& s) {
  const Q3 d = q3(wide(r.dir)), f = sub(q3(wide(r.origin)), q3(wide(s.center)));
  const mpq_class radius(double(s.radius));
  return {qdot(d, d), qdot(f, d), qdot(f, f) - radius * radius};
}

// The smallest root of |o + t d - c|^2 = r^2 in [tmin, tmax], at 600 bits (exact coefficients,
// Press's cancellation-free pair), rounded by MPFR. nullopt: no root in range.
template <class T>
std::optional<T> sphere_reference(const Ray<T>& r, const Sphere<T>& s, bool* entering) {
  const auto [A, b, C] = sphere_quadratic(r, s);
  const mpq_class disc = b * b - A * C;
  if (disc < 0) return std::nullopt;
  mpfr_t sq, q, r1, r2, tmp;
  for (mpfr_t* x : {&sq, &q, &r1, &r2, &tmp}) mpfr_init2(*x, 600);
  mpfr_set_q(tmp, disc.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(sq, tmp, MPFR_RNDN);
  mpfr_set_q(tmp, b.get_mpq_t(), MPFR_RNDN);
  // q = -(b + sign(b) sqrt(disc))
  if (b < 0) mpfr_neg(sq, sq, MPFR_RNDN);
  mpfr_add(q, tmp, sq, MPFR_RNDN);
  mpfr_neg(q, q, MPFR_RNDN);
  if (mpfr_zero_p(q)) {
    mpfr_set_q(r1, mpq_class(-b / A).get_mpq_t(), MPFR_RNDN);
    mpfr_set(r2, r1, MPFR_RNDN);
  } else {
    mpfr_set_q(tmp, A.get_mpq_t(), MPFR_RNDN);
    mpfr_div(r1, q, tmp, MPFR_RNDN);
    mpfr_set_q(tmp, C.get_mpq_t(), MPFR_RNDN);
    mpfr_div(r2, tmp, q, MPFR_RNDN);
    if (mpfr_cmp(r1, r2) > 0) mpfr_swap(r1, r2);
  }
  const auto in_range = [&](const mpfr_t x) {
    return (!std::isfinite(double(r.tmin)) || mpfr_cmp_d(x, double(r.tmin)) >= 0) &&
           (!std::isfinite(double(r.tmax)) || mpfr_cmp_d(x, double(r.tmax)) <= 0);
  };
  std::optional<T> result;
  if (in_range(r1)) {
    result = mpfr_rounded<T>(r1);
    *entering = disc > 0;
  } else if (in_range(r2)) {
    result = mpfr_rounded<T>(r2);
    *entering = false;
  }
  for (mpfr_t* x : {&sq, &q, &r1, &r2, &tmp}) mpfr_clear(*x);
  return result;
}

}  // namespace

TEMPLATE_TEST_CASE("oracle: spheres, hand-derived answers", "[oracle][selftest]", float, double) {
  using T = TestType;
  const T tinf = std::numeric_limits<T>::infinity();
  const Sphere<T> unit{{0, 0, 0}, 1};
  const Vec3<T> up{0, 0, 1};
  auto a = raykit::oracle::intersect(ray<T>({0, 0, -5}, up), unit);
  CHECK((a.hit && a.t == 4 && a.entering && !a.tangent));
  a = raykit::oracle::intersect(ray<T>({0, 0, 0}, up), unit);
  CHECK((a.hit && a.t == 1 && !a.entering));
  a = raykit::oracle::intersect(ray<T>({1, 0, -5}, up), unit);  // tangent
  CHECK((a.hit && a.tangent && a.t == 5 && !a.entering));
  a = raykit::oracle::intersect(ray<T>({std::nextafter(T(1), T(2)), 0, -5}, up), unit);
  CHECK((!a.hit && !a.tangent));
  a = raykit::oracle::intersect(ray<T>({0, 0, 5}, up), unit);  // behind
  CHECK_FALSE(a.hit);
  CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({0, 0, 5}, up), unit));
  a = raykit::oracle::intersect(ray<T>({0, 0, 5}, up, -tinf, tinf), unit);
  CHECK((a.hit && a.t == -6 && a.entering));
  a = raykit::oracle::intersect(ray<T>({0, 0, 5}, up, -tinf, 0), unit);
  CHECK((a.hit && a.t == -6));
  a = raykit::oracle::intersect(ray<T>({0, 0, 5}, up, -5, 0), unit);  // only the far root -4
  CHECK((a.hit && a.t == -4 && !a.entering));
  // a segment strictly inside the ball misses the surface; CGAL agrees
  a = raykit::oracle::intersect(ray<T>({0, 0, T(-0.5)}, up, 0, 1), unit);
  CHECK_FALSE(a.hit);
  CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({0, 0, T(-0.5)}, up, 0, 1), unit));
  a = raykit::oracle::intersect(ray<T>({0, 0, T(-0.5)}, up, 0, T(1.5)), unit);
  CHECK((a.hit && a.t == T(1.5) && a.t_at_bound && !a.entering));
  // the origin on the surface
  a = raykit::oracle::intersect(ray<T>({0, 0, -1}, up), unit);
  CHECK((a.hit && a.t == 0 && a.entering && a.t_at_bound));
  a = raykit::oracle::intersect(ray<T>({0, 0, 1}, up), unit);
  CHECK((a.hit && a.t == 0 && !a.entering));
  a = raykit::oracle::intersect(ray<T>({0, 0, 1}, up, 0, 0), unit);  // a point on the surface
  CHECK((a.hit && a.t == 0));
  CHECK_FALSE(raykit::oracle::intersect(ray<T>({0, 0, T(0.5)}, up, 0, 0), unit).hit);
  // irrational root: (0, 0.5, -5) + t (0, 0, 1): z = -sqrt(3)/2 -> t = 5 - sqrt(3)/2
  a = raykit::oracle::intersect(ray<T>({0, T(0.5), -5}, up), unit);
  CHECK(a.t == static_cast<T>(5.0L - std::sqrt(3.0L) / 2));
  // invalid spheres
  CHECK(raykit::oracle::intersect(ray<T>({0, 0, -5}, up), Sphere<T>{{0, 0, 0}, 0}).invalid);
  CHECK(raykit::oracle::intersect(ray<T>({0, 0, -5}, up), Sphere<T>{{0, 0, 0}, -1}).invalid);
  CHECK_FALSE(raykit::oracle::intersect(ray<T>({0, 0, -5}, up), Sphere<T>{{0, 0, 0}, tinf}).hit);
  CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({0, 0, -5}, up), Sphere<T>{{0, 0, 0}, 0}));
}

TEMPLATE_TEST_CASE("oracle: spheres against an MPFR re-derivation", "[oracle][selftest]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 random(7);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Sphere<T> s{uniform3<T>(random, -2, 2), uniform<T>(random, T(0.1), 2)};
    const Vec3<T> origin = uniform3<T>(random, -5, 5);
    const Vec3<T> target = s.center + uniform3<T>(random, -s.radius * T(1.2), s.radius * T(1.2));
    const Ray<T> r = random_bounds(random, ray<T>(origin, target - origin));
    bool entering = false;
    const std::optional<T> reference = sphere_reference(r, s, &entering);
    const auto answer = raykit::oracle::intersect(r, s);
    INFO(hex(r) << " " << hex(s));
    REQUIRE(answer.hit == reference.has_value());
    REQUIRE(raykit::oracle::do_intersect(r, s) == reference.has_value());
    if (!reference) continue;
    ++hits;
    REQUIRE(answer.t == *reference);
    REQUIRE(answer.entering == entering);
  }
  CHECK(hits > 5000);
}

// Rays and spheres whose coefficients leave double's range (|o - c|^2 - r^2 near -2^1315 or
// -2^2048, products of components 2^-800 apart), so the oracle's root estimates in double are
// inf or NaN; from such estimates its search once looped forever (fuzz_oracle timeouts, now
// fuzz/corpus/fuzz_oracle/regression-oracle-sphere-extreme-spread-*). Each answer is checked
// twice, independently of the oracle: against the 600-bit MPFR root, and exactly, by q changing
// sign between the midpoints of t and its neighbours (so t is that root correctly rounded).
TEST_CASE("oracle: spheres of extreme exponent spread", "[oracle][selftest]") {
  struct Case {
    Ray<double> ray;
    Sphere<double> sphere;
    double t;  // the answer, as derived from the two checks below
    bool entering;
  };
  const double max = std::numeric_limits<double>::max();
  const std::vector<Case> cases{
      // the far root, from inside a ball of radius 2^657 whose centre is 2^-165 from the origin
      {ray<double>({-0x1.d000000c3a9c3p-364, -0x1.d000000c3a93dp-364, 0x1.0008f73b58effp-399},
                   {-0x1.1854eba9f1507p-711, -0x1.4091001ed82cep+425, 0x1.c41fe755914c8p-827},
                   0x1.f04616a44edd8p-178, 0x1.538b1a7ca0eacp+677),
       {{0x1.c580d5b699bp-165, -0x1.13944ad2cd5dap-545, -0x1.40db1a0cf24f3p-831}, 0x1.ef4c661c38576p+657},
       0x1.8b89e3db9a3bbp+232, false},
      // a line through a ball of radius DBL_MAX: the near root near -2^1021
      {ray<double>({-0x1.7eeefa96p+2, -0x1.3754129ap+2, 0x1.010e6f8p+1},
                   {0x1.83011f2148f82p+2, 0x1.b60e57cce9acbp+1, -0x1p+0}, -inf, inf),
       {{-0x0p+0, -0x1.ffffffa8p+0, -0x1.fc004p+0}, max}, -0x1.23bee8a7e10e2p+1021, true},
      // a ball of radius DBL_MAX centred at z = -DBL_MAX: its top, a hair from z = 0, at t = o.z
      {ray<double>({-0x1.7ffffffdp+2, 0x1.ac69ebcp-1, -0x1.48059aecp+1},
                   {0x1.d4478e3e12994p+0, -0x1.25fd5a2622a94p-1, -0x1p+0}, -inf, inf),
       {{-0x1.fp-1, -0x1.f9b89904p+0, -max}, max}, -0x1.48059aecp+1, true},
  };
  const auto start = std::chrono::steady_clock::now();
  for (const Case& c : cases) {
    INFO(hex(c.ray) << " " << hex(c.sphere));
    const auto answer = raykit::oracle::intersect(c.ray, c.sphere);
    bool entering = false;
    const std::optional<double> reference = sphere_reference(c.ray, c.sphere, &entering);
    REQUIRE(reference.has_value());
    CHECK(hex(*reference) == hex(c.t));
    const SphereQuadratic q = sphere_quadratic(c.ray, c.sphere);
    const mpq_class t(c.t);
    const mpq_class below = (t + mpq_class(std::nextafter(c.t, -inf))) / 2;
    const mpq_class above = (t + mpq_class(std::nextafter(c.t, inf))) / 2;
    CHECK(q.sign_at(below) * q.sign_at(above) < 0);
    CHECK(entering == c.entering);
    REQUIRE(answer.hit);
    CHECK(hex(answer.t) == hex(c.t));
    CHECK(answer.entering == c.entering);
    CHECK(raykit::oracle::do_intersect(c.ray, c.sphere));
  }
  // A budget, not a timing assertion (tests never fail on timing; ctest's timeout stops a hang):
  // each case costs about a millisecond, where the search used to run for minutes.
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (seconds > 1) WARN("the extreme-spread spheres took " << seconds << " s (budget 1 s)");
}

// ---- planes ---------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("oracle: planes", "[oracle][selftest]", float, double) {
  using T = TestType;
  const T tinf = std::numeric_limits<T>::infinity();
  const Plane<T> floor{{0, 0, 2}, -2};  // z = 1
  auto a = raykit::oracle::intersect(ray<T>({5, 5, -2}, {0, 0, 3}), floor);
  CHECK((a.hit && a.t == 1));
  a = raykit::oracle::intersect(ray<T>({5, 5, 0}, {0, 0, 3}), floor);
  CHECK((a.hit && a.t == rounded<T>(mpq_class(1, 3))));
  CHECK_FALSE(raykit::oracle::intersect(ray<T>({5, 5, 2}, {0, 0, 3}), floor).hit);
  a = raykit::oracle::intersect(ray<T>({5, 5, 2}, {0, 0, 3}, -tinf, tinf), floor);
  CHECK((a.hit && a.t == rounded<T>(mpq_class(-1, 3))));
  a = raykit::oracle::intersect(ray<T>({5, 5, 2}, {1, 0, 0}), floor);  // parallel
  CHECK((!a.hit && a.parallel && !a.in_plane));
  a = raykit::oracle::intersect(ray<T>({5, 5, 1}, {1, 0, 0}, T(0.5), 2), floor);  // in the plane
  CHECK((a.hit && a.in_plane && a.t == T(0.5) && a.t_at_bound));
  CHECK(raykit::oracle::do_intersect(ray<T>({5, 5, 1}, {1, 0, 0}), floor));
  a = raykit::oracle::intersect(ray<T>({5, 5, -2}, {0, 0, 3}, 0, 1), floor);
  CHECK((a.hit && a.t_at_bound));
  CHECK_FALSE(raykit::oracle::intersect(ray<T>({5, 5, -2}, {0, 0, 3}, 0, std::nextafter(T(1), T(0))), floor).hit);
  CHECK(raykit::oracle::intersect(ray<T>({5, 5, -2}, {0, 0, 3}), Plane<T>{{0, 0, 0}, 1}).invalid);
  CHECK_FALSE(raykit::oracle::do_intersect(ray<T>({5, 5, -2}, {0, 0, 3}), Plane<T>{{0, 0, 0}, 1}));

  std::mt19937_64 random(11);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Plane<T> p{uniform3<T>(random, -1, 1), uniform<T>(random, -1, 1)};
    const Ray<T> r = random_bounds(random, ray<T>(uniform3<T>(random, -3, 3), uniform3<T>(random, -1, 1)));
    const Q3 n = q3(wide(p.normal));
    const mpq_class nd = qdot(n, q3(wide(r.dir)));
    const mpq_class t = -(qdot(n, q3(wide(r.origin))) + mpq_class(double(p.d))) / nd;
    const bool reference = (!std::isfinite(double(r.tmin)) || t >= mpq_class(double(r.tmin))) &&
                           (!std::isfinite(double(r.tmax)) || t <= mpq_class(double(r.tmax)));
    const auto answer = raykit::oracle::intersect(r, p);
    INFO(hex(r) << " " << hex(p));
    REQUIRE(answer.hit == reference);
    if (!reference) continue;
    ++hits;
    REQUIRE(answer.t == rounded<T>(t));
  }
  CHECK(hits > 5000);
}

// ---- polygons -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("oracle: polygons, hand-derived answers", "[oracle][selftest]", float, double) {
  using T = TestType;
  const Vec3<T> down{0, 0, -1};
  const auto hit_at = [&](const std::vector<Vec3<T>>& vertices, T x, T y) {
    const auto answer = raykit::oracle::intersect(ray<T>({x, y, 2}, down),
                                                  PolygonView<T>{vertices.data(), vertices.size()});
    return answer;
  };
  // an L shape in z = 1
  const std::vector<Vec3<T>> ell{{0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}};
  auto a = hit_at(ell, T(0.5), T(0.5));
  CHECK((a.hit && a.t == 1 && a.planar && !a.on_boundary));
  CHECK_FALSE(hit_at(ell, T(1.5), T(1.5)).hit);  // the notch
  a = hit_at(ell, T(1.5), 1);                     // on the edge (2,1)-(1,1)
  CHECK((a.hit && a.on_boundary));
  a = hit_at(ell, 1, 1);  // the reflex vertex
  CHECK((a.hit && a.on_boundary));
  a = hit_at(ell, 2, 0);  // a convex vertex
  CHECK((a.hit && a.on_boundary));
  CHECK_FALSE(hit_at(ell, std::nextafter(T(2), T(3)), 0).hit);
  CHECK_FALSE(hit_at(ell, T(0.5), -std::numeric_limits<T>::denorm_min()).hit);
  // reversed winding, same answers
  const std::vector<Vec3<T>> lle(ell.rbegin(), ell.rend());
  CHECK(hit_at(lle, T(0.5), T(0.5)).hit);
  CHECK_FALSE(hit_at(lle, T(1.5), T(1.5)).hit);
  // a pentagram (self-intersecting): its centre is outside under the even-odd rule
  std::vector<Vec3<T>> star;
  for (int k = 0; k < 5; ++k) {
    const double angle = 2 * 3.14159265358979323846 * (2 * k) / 5;
    star.push_back({static_cast<T>(std::cos(angle)), static_cast<T>(std::sin(angle)), 1});
  }
  a = hit_at(star, 0, 0);
  CHECK((!a.hit && !a.zero_area));
  CHECK(a.planar);
  CHECK(hit_at(star, T(0.7), T(0.05)).hit);  // in the tip at (1, 0)
  // zero area: collinear, fewer than 3, a symmetric bow-tie (opposite lobes cancel)
  CHECK(hit_at({{0, 0, 1}, {1, 1, 1}, {2, 2, 1}}, 1, 1).zero_area);
  CHECK(hit_at({{0, 0, 1}, {1, 1, 1}}, 1, 1).zero_area);
  a = hit_at({{0, 0, 1}, {1, 1, 1}, {1, 0, 1}, {0, 1, 1}}, T(0.5), T(0.2));
  CHECK((a.zero_area && !a.hit));
  // an asymmetric bow-tie is not zero-area; both lobes are inside
  const std::vector<Vec3<T>> bow{{0, 0, 1}, {2, 2, 1}, {2, 0, 1}, {0, 1, 1}};
  CHECK(hit_at(bow, T(1.9), T(0.5)).hit);
  CHECK(hit_at(bow, T(0.1), T(0.5)).hit);
  CHECK_FALSE(hit_at(bow, T(1), T(1.9)).hit);
  // a coplanar ray: first boundary point, or tmin inside
  const PolygonView<T> view{ell.data(), ell.size()};
  a = raykit::oracle::intersect(ray<T>({-1, T(0.5), 1}, {1, 0, 0}), view);
  CHECK((a.hit && a.coplanar && a.t == 1 && a.on_boundary));
  a = raykit::oracle::intersect(ray<T>({T(0.5), T(0.5), 1}, {1, 0, 0}), view);
  CHECK((a.hit && a.t == 0 && !a.on_boundary));
  a = raykit::oracle::intersect(ray<T>({-1, T(1.5), 1}, {2, 0, 0}), view);
  CHECK((a.hit && a.t == T(0.5)));
  a = raykit::oracle::intersect(ray<T>({3, 1, 1}, {-1, 0, 0}), view);  // along the edge y = 1
  CHECK((a.hit && a.t == 1));
  a = raykit::oracle::intersect(ray<T>({3, 3, 1}, {-1, 0, 0}), view);
  CHECK((!a.hit && a.coplanar));
  a = raykit::oracle::intersect(ray<T>({3, T(1.5), 1}, {-1, 0, 0}), view);  // enters at x = 1
  CHECK((a.hit && a.t == 2));
  // non-planar vertices are flagged
  const std::vector<Vec3<T>> bent{{0, 0, 1}, {1, 0, 1}, {1, 1, T(1.5)}, {0, 1, 1}};
  CHECK_FALSE(hit_at(bent, T(0.5), T(0.5)).planar);
}

TEMPLATE_TEST_CASE("oracle: convex polygons agree with CGAL on their fans", "[oracle][selftest]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 random(3);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    // a convex polygon: points on an ellipse in a plane spanned by two exact lattice
    // directions, so that every vertex is exactly coplanar
    const Vec3<T> u{T(int(random() % 5) - 2), T(int(random() % 5) - 2), 1};
    const Vec3<T> v{1, T(int(random() % 3) - 1), T(int(random() % 5) - 2)};
    // a base point on a coarse grid keeps base + s u + t v exact (every vertex coplanar)
    const Vec3<T> base{std::round(uniform<T>(random, -64, 64)) / 64,
                       std::round(uniform<T>(random, -64, 64)) / 64,
                       std::round(uniform<T>(random, -64, 64)) / 64};
    const T q = T(1) / 1024;
    const int count = 3 + int(random() % 6);
    std::vector<Vec3<T>> vertices;
    for (int k = 0; k < count; ++k) {
      const double angle = 2 * 3.14159265358979323846 * (k + 0.3 * (random() % 3)) / count;
      const T s = std::round(T(std::cos(angle)) * 512) * q, t = std::round(T(std::sin(angle)) * 512) * q;
      vertices.push_back(Vec3<T>{base.x + s * u.x + t * v.x, base.y + s * u.y + t * v.y,
                                 base.z + s * u.z + t * v.z});
    }
    const PolygonView<T> polygon{vertices.data(), vertices.size()};
    Ray<T> r = random_bounds(random, ray<T>(uniform3<T>(random, -3, 3), {0, 0, 0}));
    r.dir = base + uniform3<T>(random, T(-1.5), T(1.5)) - r.origin;
    const auto answer = raykit::oracle::intersect(r, polygon);
    INFO(hex(r) << " " << hex(polygon));
    bool fan_hit = false;
    for (int k = 1; k + 1 < count; ++k) {
      fan_hit = fan_hit || raykit::oracle::do_intersect(r, Triangle<T>{vertices[0], vertices[k], vertices[k + 1]});
    }
    if (answer.zero_area || !answer.planar) continue;  // rounding may make a vertex non-convex
    REQUIRE(answer.hit == fan_hit);
    hits += answer.hit;
  }
  CHECK(hits > 500);
}

// ---- predicates -----------------------------------------------------------------------------

TEST_CASE("oracle: predicate signs against mpq", "[oracle][selftest]") {
  std::mt19937_64 random(5);
  for (int i = 0; i < 20000; ++i) {
    const Vec3<double> o = uniform3<double>(random, -1, 1), d = uniform3<double>(random, -1, 1);
    Vec3<double> a = uniform3<double>(random, -1, 1), b = uniform3<double>(random, -1, 1),
                 c = uniform3<double>(random, -1, 1), p = uniform3<double>(random, -1, 1);
    if (i % 4 == 0) p = a + (b - a) * 0.5;  // often exactly on lines and planes
    if (i % 8 == 1) c = a + (b - a) * 0.25;
    const double t = uniform<double>(random, -2, 2), r = uniform<double>(random, 0.1, 1);
    const Q3 O = q3(o), D = q3(d), A = q3(a), B = q3(b), C = q3(c), P = q3(p);
    const Q3 n = qcross(sub(B, A), sub(C, A));
    const mpq_class T(t), R(r);
    using namespace raykit::oracle;
    REQUIRE(ray_edge_sign(o, d, p, c) == sgn(qdot(D, qcross(sub(P, O), sub(C, O)))));
    REQUIRE(orient3d(a, b, c, p) == sgn(qdot(n, sub(P, A))));
    REQUIRE(normal_dot_sign(a, b, c, d) == sgn(qdot(n, D)));
    REQUIRE(normal_component_sign(a, b, c, i % 3) == sgn(i % 3 == 0 ? n.x : i % 3 == 1 ? n.y : n.z));
    REQUIRE(plane_parameter_compare(a, b, c, o, d, t) == sgn(qdot(n, sub(A, O)) - T * qdot(n, D)));
    REQUIRE(orient2d({a.x, a.y}, {b.x, b.y}, {p.x, p.y}) ==
            sgn((B.x - A.x) * (P.y - A.y) - (P.x - A.x) * (B.y - A.y)));
    const Q3 f = sub(O, C);
    const mpq_class qa = qdot(D, D), qb = qdot(f, D), qc = qdot(f, f) - R * R;
    REQUIRE(sphere_origin_side(o, c, r) == sgn(qc));
    REQUIRE(sphere_b_sign(o, d, c) == sgn(qb));
    REQUIRE(sphere_discriminant_sign(o, d, c, r) == sgn(qb * qb - qa * qc));
    REQUIRE(sphere_value_at(o, d, c, r, t) == sgn(qa * T * T + 2 * qb * T + qc));
    REQUIRE(sphere_vertex_compare(o, d, c, t) == sgn(T * qa + qb));
    REQUIRE(plane_dot_sign(a, d) == sgn(qdot(A, D)));
    REQUIRE(plane_value_sign(a, t, p) == sgn(qdot(A, P) + T));
    REQUIRE(plane_value_at(a, t, o, d, r) == sgn(qdot(A, O) + T + R * qdot(A, D)));
    const auto edges = ray_triangle_edge_signs(o, d, a, b, c);
    REQUIRE(edges[0] == sgn(qdot(D, qcross(sub(B, O), sub(C, O)))));
    REQUIRE(edges[1] == sgn(qdot(D, qcross(sub(C, O), sub(A, O)))));
    REQUIRE(edges[2] == sgn(qdot(D, qcross(sub(A, O), sub(B, O)))));
  }
  CHECK_THROWS_AS(raykit::oracle::orient3d({inf, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}),
                  std::domain_error);
}

// ---- the fast methods on well-conditioned cases ---------------------------------------------

TEMPLATE_TEST_CASE("oracle: well-conditioned cases agree with the fast methods",
                   "[oracle][selftest]", float, double) {
  using T = TestType;
  std::mt19937_64 random(13);
  int compared = 0, disagreements = 0;
  double worst_ulp = 0;
  for (int i = 0; i < 20000; ++i) {
    const Triangle<T> t{{-1, -1, 0}, {1, -1, T(0.1)}, {0, 1, T(-0.1)}};
    const Vec3<T> origin{uniform<T>(random, -1, 1), uniform<T>(random, -1, 1), uniform<T>(random, 2, 4)};
    // targets well inside or well outside (margin 0.05 in barycentric terms)
    const T b1 = uniform<T>(random, T(-0.5), T(1)), b2 = uniform<T>(random, T(-0.5), T(1));
    const T b0 = 1 - b1 - b2;
    if (std::abs(b0) < T(0.05) || std::abs(b1) < T(0.05) || std::abs(b2) < T(0.05)) continue;
    const Vec3<T> target = b0 * t.a + b1 * t.b + b2 * t.c;
    const Ray<T> r = ray<T>(origin, target - origin);
    const auto answer = raykit::oracle::intersect(r, t);
    const auto fast = raykit::intersect(r, t, raykit::watertight);
    ++compared;
    if (fast.has_value() != answer.hit) ++disagreements;
    if (fast && answer.hit) {
      worst_ulp = std::max(worst_ulp, raykit_test::error_in_ulp(fast->t, static_cast<long double>(answer.t)));
    }
  }
  CHECK(compared > 10000);
  CHECK(disagreements == 0);
  CHECK(worst_ulp < 16);
}

// ---- cost (hidden: run with [.oracle-cost]) -------------------------------------------------

TEMPLATE_TEST_CASE("oracle: cost per call", "[.oracle-cost]", float, double) {
  using T = TestType;
  std::mt19937_64 random(17);
  const int n = 100000;
  std::vector<Triangle<T>> triangles;
  std::vector<Ray<T>> rays;
  for (int i = 0; i < n; ++i) {
    triangles.push_back({uniform3<T>(random, -1, 1), uniform3<T>(random, -1, 1), uniform3<T>(random, -1, 1)});
    const Vec3<T> o = uniform3<T>(random, -3, 3);
    rays.push_back(ray<T>(o, uniform3<T>(random, T(-0.5), T(0.5)) - o));
  }
  const auto time = [&](const char* what, auto&& f) {
    const auto start = std::chrono::steady_clock::now();
    int hits = 0;
    for (int i = 0; i < n; ++i) hits += f(i);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / n;
    WARN(what << " (" << (sizeof(T) == 4 ? "float" : "double") << "): " << ns << " ns per call, "
              << hits << " hits of " << n);
  };
  time("oracle::intersect(ray, triangle)", [&](int i) { return int(raykit::oracle::intersect(rays[i], triangles[i]).hit); });
  time("oracle::do_intersect(ray, triangle)", [&](int i) { return int(raykit::oracle::do_intersect(rays[i], triangles[i])); });
  time("watertight", [&](int i) { return int(raykit::intersect(rays[i], triangles[i], raykit::watertight).has_value()); });
  time("oracle::intersect(ray, sphere)", [&](int i) {
    return int(raykit::oracle::intersect(rays[i], Sphere<T>{triangles[i].a, T(0.5)}).hit);
  });
  time("oracle::intersect(ray, plane)", [&](int i) {
    return int(raykit::oracle::intersect(rays[i], Plane<T>{triangles[i].a, T(0.25)}).hit);
  });
  std::vector<Vec3<T>> hexagon;
  for (int k = 0; k < 6; ++k) hexagon.push_back({T(std::cos(k * 1.047)), T(std::sin(k * 1.047)), T(0.125)});
  time("oracle::intersect(ray, hexagon)", [&](int i) {
    return int(raykit::oracle::intersect(rays[i], PolygonView<T>{hexagon.data(), hexagon.size()}).hit);
  });
}
