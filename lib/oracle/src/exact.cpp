// raykit::oracle — the exact evaluations: every defining polynomial (edge functions, plane and
// sphere equations, Newell normal, 2-D orientations) evaluated over CGAL::Mpzf, CGAL's exact
// floating-point number (an arbitrary-precision integer times a power of two; sums, differences
// and products of doubles are exact in it, and its sign is exact). The hit decisions made here
// are compared with CGAL's kernel (cgal_kernel.cpp) on every call; the t values and
// barycentrics are rounded by exact comparisons (internal.hpp, round_to_nearest) started from
// estimates in double, or in MPFR where double's exponent range cannot hold the exact values.
#include <CGAL/Gmpq.h>
#include <CGAL/Mpzf.h>
#include <mpfr.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "internal.hpp"
#include "raykit/oracle.hpp"

namespace raykit::oracle {

namespace detail {

std::string hex(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}
std::string hex(const Vec3<double>& v) { return "{" + hex(v.x) + ", " + hex(v.y) + ", " + hex(v.z) + "}"; }
std::string hex(const RayD& ray) {
  return "ray{origin " + hex(ray.o) + ", dir " + hex(ray.d) + ", tmin " + hex(ray.tmin) +
         ", tmax " + hex(ray.tmax) + "}";
}

}  // namespace detail

namespace {

using detail::RayD;
using detail::Span;
using NT = CGAL::Mpzf;

struct V3 {
  NT x, y, z;
};

V3 lift(const Vec3<double>& v) { return {NT(v.x), NT(v.y), NT(v.z)}; }
V3 operator-(const V3& u, const V3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
V3 operator+(const V3& u, const V3& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
V3 scaled(const NT& s, const V3& v) { return {s * v.x, s * v.y, s * v.z}; }
NT dot(const V3& u, const V3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
V3 cross(const V3& u, const V3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
int sign(const NT& x) { return static_cast<int>(x.sign()); }
bool is_zero(const V3& v) { return v.x.is_zero() && v.y.is_zero() && v.z.is_zero(); }
const NT& component(const V3& v, std::size_t axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

template <class T>
RayD widen(const Ray<T>& ray) {
  return {convert<double>(ray.origin), convert<double>(ray.dir), double(ray.tmin),
          double(ray.tmax)};
}

// sign(x - m) for x = numerator / denominator (denominator != 0).
struct QuotientSign {
  const NT& numerator;
  const NT& denominator;
  int operator()(const NT& m) const { return sign(numerator - m * denominator) * sign(denominator); }
};

// ---- starting points of the rounding searches -----------------------------------------------
//
// round_to_nearest is exact from any estimate, but a far one costs up to ~130 exact comparisons
// where one within a few ulps costs ~4. The doubles of the exact values give such estimates
// while each is zero or a normal double; beyond that (|o - c|^2 - r^2 for r near DBL_MAX is
// -inf in double, products of tiny numbers are 0, inf / inf is NaN) the same formula runs in
// MPFR, whose exponent range is practically unbounded, from the exact values.

// x's double when it carries x to double's full precision: x is zero or its double is normal.
std::optional<double> full_precision_double(const NT& x) {
  const double value = x.to_double();
  if (x.is_zero() || std::isnormal(value)) return value;
  return std::nullopt;
}

// An MPFR number of 64 bits with the operations the estimates use.
class Wide {
 public:
  explicit Wide(const NT& exact) : Wide() {
    mpq_t rational;
    mpq_init(rational);
    exact.export_to_mpq_t(rational);
    mpfr_set_q(value_, rational, MPFR_RNDN);
    mpq_clear(rational);
  }
  Wide(const Wide& other) : Wide() { mpfr_set(value_, other.value_, MPFR_RNDN); }
  Wide& operator=(const Wide&) = delete;
  ~Wide() { mpfr_clear(value_); }

  friend Wide operator+(const Wide& x, const Wide& y) { return apply(mpfr_add, x, y); }
  friend Wide operator/(const Wide& x, const Wide& y) { return apply(mpfr_div, x, y); }
  friend Wide operator-(const Wide& x) {
    Wide result;
    mpfr_neg(result.value_, x.value_, MPFR_RNDN);
    return result;
  }
  friend Wide sqrt(const Wide& x) {
    Wide result;
    mpfr_sqrt(result.value_, x.value_, MPFR_RNDN);
    return result;
  }
  friend Wide copysign(const Wide& magnitude, const Wide& sign_source) {
    return apply(mpfr_copysign, magnitude, sign_source);
  }
  friend bool operator<(const Wide& x, const Wide& y) {
    return mpfr_less_p(x.value_, y.value_) != 0;
  }
  friend bool is_zero(const Wide& x) { return mpfr_zero_p(x.value_) != 0; }
  friend double to_double(const Wide& x) { return mpfr_get_d(x.value_, MPFR_RNDN); }

 private:
  Wide() { mpfr_init2(value_, 64); }
  template <class Operation>
  static Wide apply(Operation operation, const Wide& x, const Wide& y) {
    Wide result;
    operation(result.value_, x.value_, y.value_, MPFR_RNDN);
    return result;
  }
  mpfr_t value_;
};
bool is_zero(double x) { return x == 0; }
double to_double(double x) { return x; }

// numerator / denominator (denominator != 0) to within a few ulps.
double quotient_estimate(const NT& numerator, const NT& denominator) {
  const std::optional<double> n = full_precision_double(numerator),
                              d = full_precision_double(denominator);
  if (n && d && std::isfinite(*n / *d)) return *n / *d;
  return to_double(Wide(numerator) / Wide(denominator));
}

template <class T>
T round_quotient(const NT& numerator, const NT& denominator) {
  return detail::round_to_nearest<T, NT>(quotient_estimate(numerator, denominator),
                                         QuotientSign{numerator, denominator});
}

// t = numerator / denominator within [tmin, tmax] (infinite bounds are no bounds).
bool quotient_in_range(const NT& numerator, const NT& denominator, double tmin, double tmax) {
  const int s = sign(denominator);
  if (std::isfinite(tmin) && sign(numerator - NT(tmin) * denominator) * s < 0) return false;
  if (std::isfinite(tmax) && sign(numerator - NT(tmax) * denominator) * s > 0) return false;
  return true;
}
bool quotient_at_bound(const NT& numerator, const NT& denominator, double tmin, double tmax) {
  return (std::isfinite(tmin) && (numerator - NT(tmin) * denominator).is_zero()) ||
         (std::isfinite(tmax) && (numerator - NT(tmax) * denominator).is_zero());
}

void require_finite(std::initializer_list<double> values) {
  for (const double x : values) {
    if (!std::isfinite(x)) throw std::domain_error("raykit::oracle: predicate input not finite");
  }
}
void require_finite(const Vec3<double>& v) { require_finite({v.x, v.y, v.z}); }

// ---- planar regions in 2-D (polygons, and triangles met by a coplanar ray) ----------------

struct P2 {
  NT x, y;
};
NT cross2(const P2& u, const P2& v) { return u.x * v.y - u.y * v.x; }
NT dot2(const P2& u, const P2& v) { return u.x * v.x + u.y * v.y; }
P2 minus2(const P2& u, const P2& v) { return {u.x - v.x, u.y - v.y}; }

// A point (x / w, y / w) with w > 0, so that no division is ever needed.
struct Homogeneous2 {
  NT x, y, w;
};

struct Containment {
  bool inside = false;
  bool on_boundary = false;
};

// Even-odd with the closed boundary, exactly. A point on an edge (orientation 0 and within
// the edge's bounding box) is inside; otherwise the parity of the edges crossing the
// horizontal half-line to its right, with vertices on that line counted as below it, so each
// crossing of the boundary through a vertex is counted once.
Containment contains(const std::vector<P2>& polygon, const Homogeneous2& p) {
  Containment result;
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const P2& a = polygon[i];
    const P2& b = polygon[(i + 1) % n];
    // orient(a, b, p) * w
    const NT side = (b.x - a.x) * (p.y - a.y * p.w) - (b.y - a.y) * (p.x - a.x * p.w);
    if (side.is_zero()) {
      const NT ax = a.x * p.w, bx = b.x * p.w, ay = a.y * p.w, by = b.y * p.w;
      const bool within_x = (ax <= p.x && p.x <= bx) || (bx <= p.x && p.x <= ax);
      const bool within_y = (ay <= p.y && p.y <= by) || (by <= p.y && p.y <= ay);
      if (within_x && within_y) {
        result.inside = true;
        result.on_boundary = true;
        return result;
      }
    }
    const bool a_above = a.y * p.w > p.y;
    const bool b_above = b.y * p.w > p.y;
    if (a_above != b_above) {
      // p strictly left of the edge directed upwards: the crossing is to p's right.
      const int upward_side = a_above ? -sign(side) : sign(side);
      if (upward_side > 0) inside = !inside;
    }
  }
  result.inside = inside;
  return result;
}

// A fraction numerator / denominator with denominator > 0.
struct Fraction {
  NT numerator, denominator;
};
bool less(const Fraction& p, const Fraction& q) {
  return p.numerator * q.denominator < q.numerator * p.denominator;
}
Fraction normalized(NT numerator, NT denominator) {
  if (sign(denominator) < 0) return {-numerator, -denominator};
  return {numerator, denominator};
}

// The first point of a coplanar ray in a closed planar region.
struct FirstContact {
  bool found = false;
  Fraction t{NT(), NT(1.0)};
  bool on_boundary = false;
};

// The smallest t in [tmin, tmax] at which o2 + t d2 (d2 != 0) lies in the closed region of
// `polygon` (even-odd, boundary inside): tmin itself when that point is inside, else the first
// boundary point met after it (the region is closed, so a ray entering it enters through its
// boundary). Every t is an exact fraction.
FirstContact first_contact(const std::vector<P2>& polygon, const P2& o2, const P2& d2, double tmin_bound,
                           double tmax_bound) {
  const bool low_open = !std::isfinite(tmin_bound), high_open = !std::isfinite(tmax_bound);
  const std::size_t m = polygon.size();
  FirstContact contact;
  if (!low_open) {
    const NT tmin(tmin_bound);
    const Containment at_tmin = contains(polygon, {o2.x + tmin * d2.x, o2.y + tmin * d2.y, NT(1.0)});
    if (at_tmin.inside) {
      contact.found = true;
      contact.t = {tmin, NT(1.0)};
      contact.on_boundary = at_tmin.on_boundary;
      return contact;
    }
  }
  const Fraction tmin_fraction{low_open ? NT() : NT(tmin_bound), NT(1.0)};
  const Fraction tmax_fraction{high_open ? NT() : NT(tmax_bound), NT(1.0)};
  const auto within_bounds = [&](const Fraction& t) {
    return (low_open || !less(t, tmin_fraction)) && (high_open || !less(tmax_fraction, t));
  };
  const auto consider = [&](const Fraction& t) {
    if (!within_bounds(t)) return;
    if (!contact.found || less(t, contact.t)) {
      contact.t = t;
      contact.found = true;
      contact.on_boundary = true;
    }
  };
  for (std::size_t i = 0; i < m; ++i) {
    const P2& a = polygon[i];
    const P2& b = polygon[(i + 1) % m];
    const P2 edge = minus2(b, a);
    const P2 to_a = minus2(a, o2);
    const NT crossing_denominator = cross2(d2, edge);
    if (!crossing_denominator.is_zero()) {
      // o + t d = a + s (b - a): t = (a - o) x e / (d x e), s = (a - o) x d / (d x e).
      const Fraction s = normalized(cross2(to_a, d2), crossing_denominator);
      if (sign(s.numerator) < 0 || s.numerator > s.denominator) continue;
      consider(normalized(cross2(to_a, edge), crossing_denominator));
    } else if (cross2(to_a, d2).is_zero()) {
      // Collinear with the ray: the edge covers the t between those of a and b.
      const NT dd = dot2(d2, d2);
      Fraction lo{dot2(to_a, d2), dd};
      Fraction hi{dot2(minus2(b, o2), d2), dd};
      if (less(hi, lo)) std::swap(lo, hi);
      Fraction entry = lo;
      if (!low_open && less(entry, tmin_fraction)) entry = tmin_fraction;
      if (!less(hi, entry)) consider(entry);
    }
  }
  return contact;
}

// The axis of the largest |component| (ties to the lower axis, as raykit::dominant_axis).
std::size_t dominant_axis_exact(const V3& v) {
  const auto magnitude = [](const NT& x) { return sign(x) < 0 ? -x : x; };
  const NT ax = magnitude(v.x), ay = magnitude(v.y), az = magnitude(v.z);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}
P2 project_dropping(const V3& p, std::size_t dropped) {
  return {component(p, (dropped + 1) % 3), component(p, (dropped + 2) % 3)};
}

// ---- triangles ------------------------------------------------------------------------------

// exact_t, when given, receives the exact t of the first point of a hit (unchanged on a miss).
template <class T>
TriangleAnswer<T> triangle_answer(const RayD& ray, const Vec3<double>& a, const Vec3<double>& b,
                                  const Vec3<double>& c, Fraction* exact_t = nullptr) {
  TriangleAnswer<T> answer;
  if (!detail::finite3(a) || !detail::finite3(b) || !detail::finite3(c)) {
    answer.degenerate = true;
    return answer;
  }
  const V3 A = lift(a), B = lift(b), C = lift(c);
  const V3 normal = cross(B - A, C - A);
  // Zero area exactly iff the vertices are collinear (or coincide).
  if (is_zero(normal)) {
    answer.degenerate = true;
    return answer;
  }
  if (!detail::valid(ray) || detail::span_of(ray.tmin, ray.tmax) == Span::empty) return answer;

  const V3 O = lift(ray.o), D = lift(ray.d);
  const NT normal_dot_dir = dot(normal, D);
  const NT t_numerator = dot(normal, A - O);  // t = t_numerator / normal_dot_dir
  const bool cgal = detail::cgal_do_intersect_triangle(ray, a, b, c);
  const auto disagree = [&](bool ours) {
    detail::oracle_bug("triangle: CGAL do_intersect " + std::string(cgal ? "true" : "false") +
                       ", exact evaluation " + (ours ? "true" : "false") + "; " +
                       detail::hex(ray) + " triangle " + detail::hex(a) + " " + detail::hex(b) +
                       " " + detail::hex(c));
  };

  if (normal_dot_dir.is_zero()) {
    if (!t_numerator.is_zero()) {  // parallel, off the plane
      if (cgal) disagree(false);
      return answer;
    }
    answer.coplanar = true;
    // The first point of the coplanar overlap, clipped exactly in the projection that drops
    // the normal's dominant axis (CGAL 5.5's intersection(Ray_3, Triangle_3) is not used
    // here: for a ray collinear with an edge and pointing away from it, it returns a segment
    // from the ray's source although do_intersect is false, e.g. the float ray origin
    // {-0x1.8eccp+4, -0x1.0f28p+4, -0x1.e524p+6} dir {-0x1.2p+1, -0x1.8p+0, -0x1.44p+5}
    // against {-0x1.4b4cp+4, -0x1.c45p+3, -0x1.6ac8p+5} {-0x1.394cp+4, -0x1.ac5p+3,
    // -0x1.7f2p+3} {-0x1.274cp+4, -0x1.945p+3, -0x1.364p+2}.)
    const std::size_t dropped = dominant_axis_exact(normal);
    const std::vector<P2> projected{project_dropping(A, dropped), project_dropping(B, dropped),
                                    project_dropping(C, dropped)};
    const FirstContact contact = first_contact(projected, project_dropping(O, dropped),
                                               project_dropping(D, dropped), ray.tmin, ray.tmax);
    if (contact.found != cgal) disagree(contact.found);
    if (!contact.found) return answer;
    answer.hit = true;
    answer.relation = Relation::coplanar;
    if (exact_t != nullptr) *exact_t = contact.t;
    const NT& w = contact.t.denominator;  // > 0
    answer.t = round_quotient<T>(contact.t.numerator, w);
    answer.t_at_bound = quotient_at_bound(contact.t.numerator, w, ray.tmin, ray.tmax);
    // Barycentrics of p = o + t d = P / w: b0 = n . ((b - p) x (c - p)) / (n . n) and
    // cyclically, i.e. n . ((b w - P) x (c w - P)) / (w^2 n . n).
    const V3 P = scaled(w, O) + scaled(contact.t.numerator, D);
    const V3 Aw = scaled(w, A) - P, Bw = scaled(w, B) - P, Cw = scaled(w, C) - P;
    const NT denominator = w * w * dot(normal, normal);
    answer.b0 = round_quotient<T>(dot(normal, cross(Bw, Cw)), denominator);
    answer.b1 = round_quotient<T>(dot(normal, cross(Cw, Aw)), denominator);
    answer.b2 = round_quotient<T>(dot(normal, cross(Aw, Bw)), denominator);
    return answer;
  }

  // The edge functions: U + V + W = normal . dir, and U / (normal . dir) is the barycentric of a.
  const V3 Ao = A - O, Bo = B - O, Co = C - O;
  const NT U = dot(D, cross(Bo, Co));
  const NT V = dot(D, cross(Co, Ao));
  const NT W = dot(D, cross(Ao, Bo));
  if (U + V + W != normal_dot_dir) detail::oracle_bug("triangle: U + V + W != n . d");
  const int su = sign(U), sv = sign(V), sw = sign(W);
  const bool mixed = (su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0);
  const bool hit = !mixed && quotient_in_range(t_numerator, normal_dot_dir, ray.tmin, ray.tmax);
  if (hit != cgal) disagree(hit);
  if (!hit) return answer;
  answer.hit = true;
  if (exact_t != nullptr) *exact_t = normalized(t_numerator, normal_dot_dir);
  const int zeros = (su == 0) + (sv == 0) + (sw == 0);
  answer.relation = zeros == 0 ? Relation::interior : (zeros == 1 ? Relation::edge : Relation::vertex);
  answer.t_at_bound = quotient_at_bound(t_numerator, normal_dot_dir, ray.tmin, ray.tmax);
  answer.t = round_quotient<T>(t_numerator, normal_dot_dir);
  answer.b0 = round_quotient<T>(U, normal_dot_dir);
  answer.b1 = round_quotient<T>(V, normal_dot_dir);
  answer.b2 = round_quotient<T>(W, normal_dot_dir);
  return answer;
}

template <class T>
TriangleAnswer<T> triangle_answer(const Ray<T>& ray, const Triangle<T>& triangle, Fraction* exact_t = nullptr) {
  return triangle_answer<T>(widen(ray), convert<double>(triangle.a), convert<double>(triangle.b),
                            convert<double>(triangle.c), exact_t);
}

template <class T>
int compare_first_points(const Ray<T>& ray, const Triangle<T>& first, const Triangle<T>& second) {
  Fraction t_first, t_second;
  if (!triangle_answer(ray, first, &t_first).hit || !triangle_answer(ray, second, &t_second).hit) {
    throw std::invalid_argument("raykit::oracle::compare_hit_parameters: the ray misses a triangle");
  }
  if (less(t_first, t_second)) return -1;
  return less(t_second, t_first) ? 1 : 0;
}

template <class T>
bool triangle_do_intersect(const Ray<T>& ray, const Triangle<T>& triangle) {
  const RayD r = widen(ray);
  const Vec3<double> a = convert<double>(triangle.a), b = convert<double>(triangle.b),
                     c = convert<double>(triangle.c);
  if (!detail::finite3(a) || !detail::finite3(b) || !detail::finite3(c)) return false;
  const V3 A = lift(a);
  if (is_zero(cross(lift(b) - A, lift(c) - A))) return false;
  if (!detail::valid(r) || detail::span_of(r.tmin, r.tmax) == Span::empty) return false;
  return detail::cgal_do_intersect_triangle(r, a, b, c);
}

// ---- spheres --------------------------------------------------------------------------------

// The quadratic q(t) = |o + t d - c|^2 - r^2 = A t^2 + 2 b t + C and the exact predicates that
// place a number relative to its roots near <= far (valid when the discriminant is >= 0). With
// v = -b / A the vertex: q decreases on (-inf, v] and increases on [v, inf), so
//   t >= near  iff  t >= v or q(t) <= 0        t <= near  iff  t <= v and q(t) >= 0
//   t >= far   iff  t >= v and q(t) >= 0       t <= far   iff  t <= v or q(t) <= 0
// and t >= v iff t A + b >= 0 (A > 0). Infinite t compares trivially.
struct SphereQuadratic {
  NT A, b, C, discriminant;

  int q_sign(double t) const {
    const NT tt(t);
    return sign((A * tt + NT(2.0) * b) * tt + C);
  }
  int q_sign(const NT& t) const { return sign((A * t + NT(2.0) * b) * t + C); }
  int vertex_side(const NT& t) const { return sign(t * A + b); }

  bool at_least_near(const NT& t) const { return vertex_side(t) >= 0 || q_sign(t) <= 0; }
  bool at_most_near(const NT& t) const { return vertex_side(t) <= 0 && q_sign(t) >= 0; }
  bool at_least_far(const NT& t) const { return vertex_side(t) >= 0 && q_sign(t) >= 0; }
  bool at_most_far(const NT& t) const { return vertex_side(t) <= 0 || q_sign(t) <= 0; }

  // sign(root - m) for the near (or far) root.
  int near_against(const NT& m) const {
    if (!at_least_near(m)) return 1;
    return (q_sign(m) == 0 && vertex_side(m) <= 0) ? 0 : -1;
  }
  int far_against(const NT& m) const {
    if (!at_most_far(m)) return -1;
    return (q_sign(m) == 0 && vertex_side(m) >= 0) ? 0 : 1;
  }
};

// The starting points of the searches for the two roots: Press et al.'s pair (no cancellation)
// from the exact coefficients rounded once each, in R = double or Wide (discriminant >= 0).
struct RootEstimates {
  double near, far;
};
template <class R>
RootEstimates root_estimates(const R& A, const R& b, const R& C, const R& discriminant) {
  using std::copysign, std::sqrt;
  const R q = -(b + copysign(sqrt(discriminant), b));
  if (is_zero(q)) {  // b = 0 and a double root at the vertex t = 0
    return {0.0, 0.0};
  }
  const R first = q / A, second = C / q;
  if (second < first) return {to_double(second), to_double(first)};
  return {to_double(first), to_double(second)};
}
RootEstimates root_estimates(const SphereQuadratic& quadratic) {
  const std::optional<double> A = full_precision_double(quadratic.A),
                              b = full_precision_double(quadratic.b),
                              C = full_precision_double(quadratic.C),
                              discriminant = full_precision_double(quadratic.discriminant);
  if (A && b && C && discriminant) {
    const RootEstimates estimates = root_estimates(*A, *b, *C, *discriminant);
    if (std::isfinite(estimates.near) && std::isfinite(estimates.far)) return estimates;
  }
  return root_estimates(Wide(quadratic.A), Wide(quadratic.b), Wide(quadratic.C),
                        Wide(quadratic.discriminant));
}

template <class T>
SphereAnswer<T> sphere_answer(const RayD& ray, const Vec3<double>& center, double radius) {
  SphereAnswer<T> answer;
  if (!detail::finite3(center) || !std::isfinite(radius) || !(radius > 0)) {
    answer.invalid = true;
    return answer;
  }
  if (!detail::valid(ray) || detail::span_of(ray.tmin, ray.tmax) == Span::empty) return answer;
  const V3 D = lift(ray.d);
  const V3 F = lift(ray.o) - lift(center);
  const NT R(radius);
  SphereQuadratic quadratic{dot(D, D), dot(F, D), dot(F, F) - R * R, NT()};
  quadratic.discriminant = quadratic.b * quadratic.b - quadratic.A * quadratic.C;
  const bool cgal = detail::cgal_do_intersect_sphere(ray, center, radius);
  const auto disagree = [&](bool ours) {
    detail::oracle_bug("sphere: CGAL do_intersect " + std::string(cgal ? "true" : "false") +
                       ", roots " + (ours ? "true" : "false") + "; " + detail::hex(ray) +
                       " center " + detail::hex(center) + " radius " + detail::hex(radius));
  };
  const int discriminant_sign = sign(quadratic.discriminant);
  answer.tangent = discriminant_sign == 0;
  if (discriminant_sign < 0) {
    if (cgal) disagree(false);
    return answer;
  }
  const bool low_open = !std::isfinite(ray.tmin), high_open = !std::isfinite(ray.tmax);
  const NT tmin = low_open ? NT() : NT(ray.tmin), tmax = high_open ? NT() : NT(ray.tmax);
  const bool near_in = (low_open || quadratic.at_most_near(tmin)) &&
                       (high_open || quadratic.at_least_near(tmax));
  const bool far_in = (low_open || quadratic.at_most_far(tmin)) &&
                      (high_open || quadratic.at_least_far(tmax));
  const bool hit = near_in || far_in;
  if (hit != cgal) disagree(hit);
  if (!hit) return answer;
  answer.hit = true;
  answer.entering = near_in && discriminant_sign > 0;
  const RootEstimates estimates = root_estimates(quadratic);
  if (near_in) {
    const auto against = [&](const NT& m) { return quadratic.near_against(m); };
    answer.t = detail::round_to_nearest<T, NT>(estimates.near, against);
    answer.t_at_bound = (!low_open && against(tmin) == 0) || (!high_open && against(tmax) == 0);
  } else {
    const auto against = [&](const NT& m) { return quadratic.far_against(m); };
    answer.t = detail::round_to_nearest<T, NT>(estimates.far, against);
    answer.t_at_bound = (!low_open && against(tmin) == 0) || (!high_open && against(tmax) == 0);
  }
  return answer;
}

// ---- planes ---------------------------------------------------------------------------------

template <class T>
PlaneAnswer<T> plane_answer(const RayD& ray, const Vec3<double>& normal, double offset) {
  PlaneAnswer<T> answer;
  if (!detail::finite3(normal) || !std::isfinite(offset) ||
      (normal.x == 0 && normal.y == 0 && normal.z == 0)) {
    answer.invalid = true;
    return answer;
  }
  if (!detail::valid(ray) || detail::span_of(ray.tmin, ray.tmax) == Span::empty) return answer;
  const V3 N = lift(normal);
  const NT normal_dot_dir = dot(N, lift(ray.d));
  const NT value_at_origin = dot(N, lift(ray.o)) + NT(offset);
  const bool cgal = detail::cgal_do_intersect_plane(ray, normal, offset);
  bool hit;
  if (normal_dot_dir.is_zero()) {
    answer.parallel = true;
    answer.in_plane = value_at_origin.is_zero();
    hit = answer.in_plane;
    if (hit) {
      answer.t = static_cast<T>(ray.tmin) + T(0);  // exact: tmin came from T
      answer.t_at_bound = true;
    }
  } else {
    const NT t_numerator = -value_at_origin;
    hit = quotient_in_range(t_numerator, normal_dot_dir, ray.tmin, ray.tmax);
    if (hit) {
      answer.t = round_quotient<T>(t_numerator, normal_dot_dir);
      answer.t_at_bound = quotient_at_bound(t_numerator, normal_dot_dir, ray.tmin, ray.tmax);
    }
  }
  if (hit != cgal) {
    detail::oracle_bug("plane: CGAL do_intersect " + std::string(cgal ? "true" : "false") + "; " +
                       detail::hex(ray) + " normal " + detail::hex(normal) + " d " +
                       detail::hex(offset));
  }
  answer.hit = hit;
  return answer;
}

// ---- polygons -------------------------------------------------------------------------------

template <class T>
PolygonAnswer<T> polygon_answer(const RayD& ray, const std::vector<Vec3<double>>& vertices) {
  PolygonAnswer<T> answer;
  const std::size_t m = vertices.size();
  if (m < 3) {
    answer.zero_area = true;
    return answer;
  }
  for (const Vec3<double>& v : vertices) {
    if (!detail::finite3(v)) {
      answer.zero_area = true;
      return answer;
    }
  }
  std::vector<V3> P;
  P.reserve(m);
  for (const Vec3<double>& v : vertices) P.push_back(lift(v));
  V3 normal{NT(), NT(), NT()};
  V3 sum{NT(), NT(), NT()};
  for (std::size_t i = 0; i < m; ++i) {
    const V3& p = P[i];
    const V3& q = P[(i + 1) % m];
    normal.x += (p.y - q.y) * (p.z + q.z);
    normal.y += (p.z - q.z) * (p.x + q.x);
    normal.z += (p.x - q.x) * (p.y + q.y);
    sum = sum + p;
  }
  if (is_zero(normal)) {
    answer.zero_area = true;
    return answer;
  }
  const NT count(static_cast<double>(m));
  answer.planar = true;
  for (const V3& p : P) {
    if (!dot(normal, scaled(count, p) - sum).is_zero()) answer.planar = false;
  }
  if (!detail::valid(ray) || detail::span_of(ray.tmin, ray.tmax) == Span::empty) return answer;

  // The projection: drop the axis of the largest |N| component (ties to the lower axis).
  const std::size_t dropped = dominant_axis_exact(normal);
  const auto project = [&](const V3& p) { return project_dropping(p, dropped); };
  std::vector<P2> polygon;
  polygon.reserve(m);
  for (const V3& p : P) polygon.push_back(project(p));

  const V3 O = lift(ray.o), D = lift(ray.d);
  // The plane along the ray: N . (m (o + t d) - S) = value_at_origin + t m (N . d).
  const NT value_at_origin = dot(normal, scaled(count, O) - sum);
  const NT denominator = count * dot(normal, D);

  if (!denominator.is_zero()) {
    const NT t_numerator = -value_at_origin;
    if (!quotient_in_range(t_numerator, denominator, ray.tmin, ray.tmax)) return answer;
    // The hit point o + (t_numerator / denominator) d, homogeneous with w = |denominator|.
    const Fraction t = normalized(t_numerator, denominator);
    const V3 point = scaled(t.denominator, O) + scaled(t.numerator, D);
    const P2 p2 = project(point);
    const Containment containment = contains(polygon, {p2.x, p2.y, t.denominator});
    if (!containment.inside) return answer;
    answer.hit = true;
    answer.on_boundary = containment.on_boundary;
    answer.t = round_quotient<T>(t.numerator, t.denominator);
    answer.t_at_bound = quotient_at_bound(t.numerator, t.denominator, ray.tmin, ray.tmax);
    return answer;
  }
  if (!value_at_origin.is_zero()) return answer;  // parallel, off the plane

  // The ray lies in the plane: the first t in [tmin, tmax] whose point is in the closed region.
  answer.coplanar = true;
  const FirstContact contact = first_contact(polygon, project(O), project(D), ray.tmin, ray.tmax);
  if (!contact.found) return answer;
  answer.hit = true;
  answer.on_boundary = contact.on_boundary;
  answer.t = round_quotient<T>(contact.t.numerator, contact.t.denominator);
  answer.t_at_bound = quotient_at_bound(contact.t.numerator, contact.t.denominator, ray.tmin, ray.tmax);
  return answer;
}

template <class T>
PolygonAnswer<T> polygon_answer(const Ray<T>& ray, const PolygonView<T>& polygon) {
  std::vector<Vec3<double>> vertices;
  if (polygon.vertices != nullptr) {
    vertices.reserve(polygon.count);
    for (std::size_t i = 0; i < polygon.count; ++i) {
      vertices.push_back(convert<double>(polygon.vertices[i]));
    }
  }
  return polygon_answer<T>(widen(ray), vertices);
}

// ---- explanations ---------------------------------------------------------------------------

template <class T>
std::string triangle_explanation(const Ray<T>& ray, const Triangle<T>& triangle) {
  std::ostringstream out;
  const RayD r = widen(ray);
  const Vec3<double> a = convert<double>(triangle.a), b = convert<double>(triangle.b),
                     c = convert<double>(triangle.c);
  out << (sizeof(T) == 4 ? "float " : "double ") << detail::hex(r) << "\n  triangle "
      << detail::hex(a) << " " << detail::hex(b) << " " << detail::hex(c) << "\n";
  try {
    const TriangleAnswer<T> answer = triangle_answer(ray, triangle);
    out << "  oracle: hit " << answer.hit << ", relation " << name(answer.relation)
        << ", degenerate " << answer.degenerate << ", coplanar " << answer.coplanar
        << ", t_at_bound " << answer.t_at_bound << ", t " << detail::hex(answer.t) << " ("
        << double(answer.t) << "), b " << double(answer.b0) << " " << double(answer.b1) << " "
        << double(answer.b2) << "\n";
    if (!answer.degenerate && detail::finite3(r.o) && detail::finite3(r.d)) {
      const V3 A = lift(a), B = lift(b), C = lift(c), O = lift(r.o), D = lift(r.d);
      const V3 n = cross(B - A, C - A);
      const NT nd = dot(n, D);
      const V3 Ao = A - O, Bo = B - O, Co = C - O;
      out << "  exact: n.d = " << CGAL::Gmpq(nd) << ", n.(a-o) = " << CGAL::Gmpq(dot(n, A - O))
          << ", U = " << CGAL::Gmpq(dot(D, cross(Bo, Co)))
          << ", V = " << CGAL::Gmpq(dot(D, cross(Co, Ao)))
          << ", W = " << CGAL::Gmpq(dot(D, cross(Ao, Bo))) << "  (t = n.(a-o) / n.d, b = U V W / n.d)\n";
    }
  } catch (const std::exception& error) {
    out << "  oracle threw: " << error.what() << "\n";
  }
  return out.str();
}

// The exact distance from p to the triangle (CGAL's squared distance), rounded to T.
template <class T>
T rounded_distance(const Vec3<T>& p, const Triangle<T>& triangle) {
  const Vec3<double> pd = convert<double>(p), a = convert<double>(triangle.a),
                     b = convert<double>(triangle.b), c = convert<double>(triangle.c);
  if (!(detail::finite3(pd) && detail::finite3(a) && detail::finite3(b) && detail::finite3(c))) {
    throw std::domain_error("raykit::oracle::distance: a non-finite input: p " + detail::hex(pd) +
                            ", triangle " + detail::hex(a) + " " + detail::hex(b) + " " + detail::hex(c));
  }
  mpq_t squared_value;
  mpq_init(squared_value);
  detail::cgal_squared_distance_triangle(pd, a, b, c, squared_value);
  const CGAL::Gmpq squared(squared_value);
  // The estimate only starts the search: MPFR's sqrt of the rational rounded to 64 bits.
  mpfr_t root;
  mpfr_init2(root, 64);
  mpfr_set_q(root, squared_value, MPFR_RNDN);
  mpfr_sqrt(root, root, MPFR_RNDN);
  const double estimate = mpfr_get_d(root, MPFR_RNDN);
  mpfr_clear(root);
  mpq_clear(squared_value);
  // sign(sqrt(squared) - m): +1 for m < 0, else sign(squared - m^2).
  return detail::round_to_nearest<T, CGAL::Gmpq>(estimate, [&](const CGAL::Gmpq& m) {
    if (m < 0) return 1;
    return mpq_sgn((squared - m * m).mpq());
  });
}

// The solid angle by Van Oosterom and Strackee in MPFR: the differences p - vertex exactly
// (2,200 bits hold the difference of any two doubles), everything after that at 320 bits.
class Multiple {
 public:
  explicit Multiple(mpfr_prec_t precision = 320) { mpfr_init2(value_, precision); }
  ~Multiple() { mpfr_clear(value_); }
  Multiple(const Multiple&) = delete;
  Multiple& operator=(const Multiple&) = delete;
  mpfr_ptr get() { return value_; }

 private:
  mpfr_t value_;
};

double multiple_precision_solid_angle(const Vec3<double>& p, const Triangle<double>& triangle) {
  const Vec3<double> vertices[3] = {triangle.a, triangle.b, triangle.c};
  Multiple coordinate[3][3];  // coordinate[vertex][axis] = vertex - p, exactly
  for (int v = 0; v < 3; ++v) {
    for (int axis = 0; axis < 3; ++axis) {
      Multiple exact_difference(2200);
      mpfr_set_d(exact_difference.get(), vertices[v][static_cast<std::size_t>(axis)], MPFR_RNDN);
      mpfr_sub_d(exact_difference.get(), exact_difference.get(), p[static_cast<std::size_t>(axis)], MPFR_RNDN);
      mpfr_set(coordinate[v][axis].get(), exact_difference.get(), MPFR_RNDN);
    }
  }
  Multiple term, sum;
  const auto dot_product = [&](int u, int v, mpfr_ptr out) {
    mpfr_set_zero(out, 1);
    for (int axis = 0; axis < 3; ++axis) {
      mpfr_mul(term.get(), coordinate[u][axis].get(), coordinate[v][axis].get(), MPFR_RNDN);
      mpfr_add(out, out, term.get(), MPFR_RNDN);
    }
  };
  Multiple lengths[3];
  for (int v = 0; v < 3; ++v) {
    dot_product(v, v, lengths[v].get());
    mpfr_sqrt(lengths[v].get(), lengths[v].get(), MPFR_RNDN);
  }
  // det = a . (b x c)
  Multiple det, cross_component;
  mpfr_set_zero(det.get(), 1);
  for (int axis = 0; axis < 3; ++axis) {
    const int next = (axis + 1) % 3, after = (axis + 2) % 3;
    mpfr_mul(cross_component.get(), coordinate[1][next].get(), coordinate[2][after].get(), MPFR_RNDN);
    mpfr_mul(term.get(), coordinate[1][after].get(), coordinate[2][next].get(), MPFR_RNDN);
    mpfr_sub(cross_component.get(), cross_component.get(), term.get(), MPFR_RNDN);
    mpfr_mul(cross_component.get(), cross_component.get(), coordinate[0][axis].get(), MPFR_RNDN);
    mpfr_add(det.get(), det.get(), cross_component.get(), MPFR_RNDN);
  }
  // D = |a||b||c| + (a . b)|c| + (b . c)|a| + (c . a)|b|
  Multiple denominator, pair;
  mpfr_mul(denominator.get(), lengths[0].get(), lengths[1].get(), MPFR_RNDN);
  mpfr_mul(denominator.get(), denominator.get(), lengths[2].get(), MPFR_RNDN);
  for (int v = 0; v < 3; ++v) {
    const int w = (v + 1) % 3, opposite = (v + 2) % 3;
    dot_product(v, w, pair.get());
    mpfr_mul(pair.get(), pair.get(), lengths[opposite].get(), MPFR_RNDN);
    mpfr_add(denominator.get(), denominator.get(), pair.get(), MPFR_RNDN);
  }
  Multiple angle;
  mpfr_atan2(angle.get(), det.get(), denominator.get(), MPFR_RNDN);
  mpfr_mul_2ui(angle.get(), angle.get(), 1, MPFR_RNDN);
  return mpfr_get_d(angle.get(), MPFR_RNDN);
}

}  // namespace

const char* name(Relation relation) noexcept {
  switch (relation) {
    case Relation::miss: return "miss";
    case Relation::interior: return "interior";
    case Relation::edge: return "edge";
    case Relation::vertex: return "vertex";
    case Relation::coplanar: return "coplanar";
  }
  return "?";
}

double distance(const Vec3<double>& p, const Triangle<double>& triangle) {
  return rounded_distance(p, triangle);
}
float distance(const Vec3<float>& p, const Triangle<float>& triangle) {
  return rounded_distance(p, triangle);
}

double solid_angle(const Vec3<double>& p, const Triangle<double>& triangle) {
  if (!(detail::finite3(p) && detail::finite3(triangle.a) && detail::finite3(triangle.b) &&
        detail::finite3(triangle.c))) {
    throw std::domain_error("raykit::oracle::solid_angle: a non-finite input: p " + detail::hex(p));
  }
  // In the triangle's plane (the exact triple product over Mpzf): 0, the principal value on the triangle.
  const V3 exact_p = lift(p);
  if (sign(dot(lift(triangle.a) - exact_p, cross(lift(triangle.b) - exact_p, lift(triangle.c) - exact_p))) == 0) {
    return 0.0;
  }
  return multiple_precision_solid_angle(p, triangle);
}
double solid_angle(const Vec3<float>& p, const Triangle<float>& triangle) {
  return solid_angle(convert<double>(p), Triangle<double>{convert<double>(triangle.a), convert<double>(triangle.b),
                                                          convert<double>(triangle.c)});
}

TriangleAnswer<float> intersect(const Ray<float>& ray, const Triangle<float>& triangle) {
  return triangle_answer(ray, triangle);
}
int compare_hit_parameters(const Ray<float>& ray, const Triangle<float>& first, const Triangle<float>& second) {
  return compare_first_points(ray, first, second);
}
int compare_hit_parameters(const Ray<double>& ray, const Triangle<double>& first, const Triangle<double>& second) {
  return compare_first_points(ray, first, second);
}
TriangleAnswer<double> intersect(const Ray<double>& ray, const Triangle<double>& triangle) {
  return triangle_answer(ray, triangle);
}
bool do_intersect(const Ray<float>& ray, const Triangle<float>& triangle) {
  return triangle_do_intersect(ray, triangle);
}
bool do_intersect(const Ray<double>& ray, const Triangle<double>& triangle) {
  return triangle_do_intersect(ray, triangle);
}

SphereAnswer<float> intersect(const Ray<float>& ray, const Sphere<float>& sphere) {
  return sphere_answer<float>(widen(ray), convert<double>(sphere.center), sphere.radius);
}
SphereAnswer<double> intersect(const Ray<double>& ray, const Sphere<double>& sphere) {
  return sphere_answer<double>(widen(ray), sphere.center, sphere.radius);
}
template <class T>
bool sphere_do_intersect(const Ray<T>& ray, const Sphere<T>& sphere) {
  const RayD r = widen(ray);
  const Vec3<double> center = convert<double>(sphere.center);
  if (!detail::finite3(center) || !std::isfinite(double(sphere.radius)) || !(sphere.radius > 0)) {
    return false;
  }
  if (!detail::valid(r) || detail::span_of(r.tmin, r.tmax) == Span::empty) return false;
  return detail::cgal_do_intersect_sphere(r, center, sphere.radius);
}
bool do_intersect(const Ray<float>& ray, const Sphere<float>& sphere) {
  return sphere_do_intersect(ray, sphere);
}
bool do_intersect(const Ray<double>& ray, const Sphere<double>& sphere) {
  return sphere_do_intersect(ray, sphere);
}

PlaneAnswer<float> intersect(const Ray<float>& ray, const Plane<float>& plane) {
  return plane_answer<float>(widen(ray), convert<double>(plane.normal), plane.d);
}
PlaneAnswer<double> intersect(const Ray<double>& ray, const Plane<double>& plane) {
  return plane_answer<double>(widen(ray), plane.normal, plane.d);
}
template <class T>
bool plane_do_intersect(const Ray<T>& ray, const Plane<T>& plane) {
  const RayD r = widen(ray);
  const Vec3<double> normal = convert<double>(plane.normal);
  if (!detail::finite3(normal) || !std::isfinite(double(plane.d)) ||
      (normal.x == 0 && normal.y == 0 && normal.z == 0)) {
    return false;
  }
  if (!detail::valid(r) || detail::span_of(r.tmin, r.tmax) == Span::empty) return false;
  return detail::cgal_do_intersect_plane(r, normal, plane.d);
}
bool do_intersect(const Ray<float>& ray, const Plane<float>& plane) {
  return plane_do_intersect(ray, plane);
}
bool do_intersect(const Ray<double>& ray, const Plane<double>& plane) {
  return plane_do_intersect(ray, plane);
}

PolygonAnswer<float> intersect(const Ray<float>& ray, const PolygonView<float>& polygon) {
  return polygon_answer(ray, polygon);
}
PolygonAnswer<double> intersect(const Ray<double>& ray, const PolygonView<double>& polygon) {
  return polygon_answer(ray, polygon);
}

std::string explain(const Ray<float>& ray, const Triangle<float>& triangle) {
  return triangle_explanation(ray, triangle);
}
std::string explain(const Ray<double>& ray, const Triangle<double>& triangle) {
  return triangle_explanation(ray, triangle);
}

// ---- predicate signs ------------------------------------------------------------------------

int ray_edge_sign(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& p,
                  const Vec3<double>& q) {
  require_finite(o), require_finite(d), require_finite(p), require_finite(q);
  const V3 O = lift(o);
  return sign(dot(lift(d), cross(lift(p) - O, lift(q) - O)));
}
int orient3d(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
             const Vec3<double>& p) {
  require_finite(a), require_finite(b), require_finite(c), require_finite(p);
  const V3 A = lift(a);
  return sign(dot(cross(lift(b) - A, lift(c) - A), lift(p) - A));
}
int normal_dot_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                    const Vec3<double>& v) {
  require_finite(a), require_finite(b), require_finite(c), require_finite(v);
  const V3 A = lift(a);
  return sign(dot(cross(lift(b) - A, lift(c) - A), lift(v)));
}
int normal_component_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                          std::size_t axis) {
  require_finite(a), require_finite(b), require_finite(c);
  if (axis > 2) throw std::domain_error("raykit::oracle: axis must be 0, 1 or 2");
  const V3 A = lift(a);
  return sign(component(cross(lift(b) - A, lift(c) - A), axis));
}
int plane_parameter_compare(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                            const Vec3<double>& o, const Vec3<double>& d, double t) {
  require_finite(a), require_finite(b), require_finite(c), require_finite(o), require_finite(d);
  require_finite({t});
  const V3 A = lift(a);
  const V3 n = cross(lift(b) - A, lift(c) - A);
  return sign(dot(n, A - lift(o)) - NT(t) * dot(n, lift(d)));
}
int orient2d(const Vec2<double>& a, const Vec2<double>& b, const Vec2<double>& c) {
  require_finite({a.x, a.y, b.x, b.y, c.x, c.y});
  const P2 A{NT(a.x), NT(a.y)};
  return sign(cross2(minus2(P2{NT(b.x), NT(b.y)}, A), minus2(P2{NT(c.x), NT(c.y)}, A)));
}
int sphere_origin_side(const Vec3<double>& o, const Vec3<double>& center, double r) {
  require_finite(o), require_finite(center), require_finite({r});
  const V3 F = lift(o) - lift(center);
  return sign(dot(F, F) - NT(r) * NT(r));
}
int sphere_b_sign(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& center) {
  require_finite(o), require_finite(d), require_finite(center);
  return sign(dot(lift(o) - lift(center), lift(d)));
}
int sphere_discriminant_sign(const Vec3<double>& o, const Vec3<double>& d,
                             const Vec3<double>& center, double r) {
  require_finite(o), require_finite(d), require_finite(center), require_finite({r});
  const V3 F = lift(o) - lift(center), D = lift(d);
  const NT b = dot(F, D);
  return sign(b * b - dot(D, D) * (dot(F, F) - NT(r) * NT(r)));
}
int sphere_value_at(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& center,
                    double r, double t) {
  require_finite(o), require_finite(d), require_finite(center), require_finite({r, t});
  const V3 F = lift(o) - lift(center), D = lift(d);
  const NT tt(t);
  return sign((dot(D, D) * tt + NT(2.0) * dot(F, D)) * tt + dot(F, F) - NT(r) * NT(r));
}
int sphere_vertex_compare(const Vec3<double>& o, const Vec3<double>& d,
                          const Vec3<double>& center, double t) {
  require_finite(o), require_finite(d), require_finite(center), require_finite({t});
  const V3 F = lift(o) - lift(center), D = lift(d);
  return sign(NT(t) * dot(D, D) + dot(F, D));
}
int plane_dot_sign(const Vec3<double>& n, const Vec3<double>& d) {
  require_finite(n), require_finite(d);
  return sign(dot(lift(n), lift(d)));
}
int plane_value_sign(const Vec3<double>& n, double D, const Vec3<double>& p) {
  require_finite(n), require_finite(p), require_finite({D});
  return sign(dot(lift(n), lift(p)) + NT(D));
}
int plane_value_at(const Vec3<double>& n, double D, const Vec3<double>& o, const Vec3<double>& d,
                   double t) {
  require_finite(n), require_finite(o), require_finite(d), require_finite({D, t});
  const V3 N = lift(n);
  return sign(dot(N, lift(o)) + NT(D) + NT(t) * dot(N, lift(d)));
}
std::array<int, 3> ray_triangle_edge_signs(const Vec3<double>& o, const Vec3<double>& d,
                                           const Vec3<double>& a, const Vec3<double>& b,
                                           const Vec3<double>& c) {
  return {ray_edge_sign(o, d, b, c), ray_edge_sign(o, d, c, a), ray_edge_sign(o, d, a, b)};
}

}  // namespace raykit::oracle
