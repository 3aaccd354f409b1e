// Tests of include/raykit/exact/predicates.hpp and sign.hpp: every predicate against the same
// polynomial evaluated in GMP rationals (transcribed here from the spec, independently of
// raykit's function objects), on random, exactly degenerate (dyadic constructions: points on
// edges and planes, rays through vertices, tangent spheres with discriminant exactly 0, roots
// exactly at t) and nearly degenerate (one coordinate moved by one ulp) inputs, in double and in
// float widened to double, at several scales; plus value_of's accuracy, the fast
// ray_triangle_edge_signs filter, and the fallback statistics.
//
// This translation unit counts fallbacks (the macro never changes a result).
#define RAYKIT_EXACT_STATISTICS 1

#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "raykit/exact/double_double.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"
#include "support/rational.hpp"

namespace ea = raykit::exact_arithmetic;
using raykit::Vec2;
using raykit::Vec3;
using raykit_test::RandomDoubles;
using raykit_test::rational;

namespace {

using V = Vec3<double>;

// ---- the reference: the spec's polynomials over mpq_class -------------------------------------

struct Q3 {
  mpq_class x, y, z;
};
Q3 q(const V& v) { return {rational(v.x), rational(v.y), rational(v.z)}; }
Q3 sub(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
mpq_class dotq(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Q3 crossq(const Q3& a, const Q3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Q3 normalq(const V& a, const V& b, const V& c) { return crossq(sub(q(b), q(a)), sub(q(c), q(a))); }

int ref_ray_edge(const V& o, const V& d, const V& p, const V& r) {
  return sgn(dotq(q(d), crossq(sub(q(p), q(o)), sub(q(r), q(o)))));
}
int ref_orient3d(const V& a, const V& b, const V& c, const V& p) {
  return sgn(dotq(normalq(a, b, c), sub(q(p), q(a))));
}
int ref_normal_dot(const V& a, const V& b, const V& c, const V& v) {
  return sgn(dotq(normalq(a, b, c), q(v)));
}
int ref_normal_component(const V& a, const V& b, const V& c, std::size_t axis) {
  const Q3 n = normalq(a, b, c);
  return sgn(axis == 0 ? n.x : (axis == 1 ? n.y : n.z));
}
int ref_plane_parameter(const V& a, const V& b, const V& c, const V& o, const V& d, double t) {
  const Q3 n = normalq(a, b, c);
  return sgn(dotq(n, sub(q(a), q(o))) - rational(t) * dotq(n, q(d)));
}
// sign(t1 - t2) of the two plane parameters t_i = n_i . (a_i - o) / (n_i . d), divided out in
// rationals (0 when a plane is parallel to the ray)
int ref_plane_parameters(const V& o, const V& d, const V& a1, const V& b1, const V& c1, const V& a2, const V& b2,
                         const V& c2) {
  const Q3 n1 = normalq(a1, b1, c1), n2 = normalq(a2, b2, c2);
  const mpq_class d1 = dotq(n1, q(d)), d2 = dotq(n2, q(d));
  if (d1 == 0 || d2 == 0) return 0;
  return sgn(mpq_class(dotq(n1, sub(q(a1), q(o))) / d1) - mpq_class(dotq(n2, sub(q(a2), q(o))) / d2));
}
int ref_orient2d(const Vec2<double>& a, const Vec2<double>& b, const Vec2<double>& c) {
  const mpq_class ax = rational(a.x), ay = rational(a.y);
  return sgn((rational(b.x) - ax) * (rational(c.y) - ay) - (rational(c.x) - ax) * (rational(b.y) - ay));
}
struct SphereTerms {
  mpq_class A, b, C;
};
SphereTerms sphere_terms(const V& o, const V& d, const V& center, double r) {
  const Q3 f = sub(q(o), q(center));
  return {dotq(q(d), q(d)), dotq(f, q(d)), dotq(f, f) - rational(r) * rational(r)};
}
int ref_sphere_origin_side(const V& o, const V& center, double r) {
  return sgn(sphere_terms(o, o, center, r).C);
}
int ref_sphere_b(const V& o, const V& d, const V& center) { return sgn(sphere_terms(o, d, center, 0).b); }
int ref_sphere_discriminant(const V& o, const V& d, const V& center, double r) {
  const SphereTerms s = sphere_terms(o, d, center, r);
  return sgn(s.b * s.b - s.A * s.C);
}
int ref_sphere_value_at(const V& o, const V& d, const V& center, double r, double t) {
  // |o + t d - center|^2 - r^2, computed from the point (a different form than A t^2 + 2bt + C)
  const mpq_class tq = rational(t);
  const Q3 p = {rational(o.x) + tq * rational(d.x) - rational(center.x),
                rational(o.y) + tq * rational(d.y) - rational(center.y),
                rational(o.z) + tq * rational(d.z) - rational(center.z)};
  return sgn(dotq(p, p) - rational(r) * rational(r));
}
int ref_sphere_vertex(const V& o, const V& d, const V& center, double t) {
  const SphereTerms s = sphere_terms(o, d, center, 0);
  return sgn(rational(t) * s.A + s.b);
}
int ref_plane_dot(const V& n, const V& d) { return sgn(dotq(q(n), q(d))); }
int ref_plane_value(const V& n, double D, const V& p) { return sgn(dotq(q(n), q(p)) + rational(D)); }
int ref_plane_value_at(const V& n, double D, const V& o, const V& d, double t) {
  return sgn(dotq(q(n), q(o)) + rational(D) + rational(t) * dotq(q(n), q(d)));
}

// ---- input generation -------------------------------------------------------------------------

// A scale family: magnitudes of the coordinates.
struct Scale {
  const char* name;
  int min_exponent, max_exponent;
};
// double inputs: the oracle's 1e-20 .. 1e20; float inputs: 1e-8 .. 1e8.
const Scale double_scales[] = {{"unit", -2, 2}, {"1e-20..1e20", -66, 66}, {"tiny", -66, -60},
                               {"huge", 60, 66}};
const Scale float_scales[] = {{"unit", -2, 2}, {"1e-8..1e8", -26, 26}, {"tiny", -26, -20},
                              {"huge", 20, 26}};

// Reproducible generator of the inputs of every family.
class Inputs {
 public:
  Inputs(std::uint64_t seed, Scale scale, bool as_float) : random_(seed), scale_(scale), as_float_(as_float) {}

  RandomDoubles& random() { return random_; }
  int exponent() { return random_.integer(scale_.min_exponent, scale_.max_exponent); }

  // A coordinate at this family's scale (rounded to float and widened when as_float).
  double coordinate() {
    double x = 0;
    switch (random_.integer(0, 9)) {
      case 0:
        x = 0;
        break;
      case 1:  // a dyadic with few bits (so that exact constructions stay exact)
        x = std::ldexp(static_cast<double>(random_.integer(-64, 64)), exponent() - 6);
        break;
      default:
        x = random_.with_exponent(scale_.min_exponent, scale_.max_exponent);
    }
    return narrow(x);
  }
  V point() { return {coordinate(), coordinate(), coordinate()}; }
  // A point near `base` (a common scale, so that differences are meaningful).
  V point_near(const V& base) {
    const double size = std::ldexp(1.0, exponent());
    return {narrow(base.x + size * random_.uniform(-1, 1)), narrow(base.y + size * random_.uniform(-1, 1)),
            narrow(base.z + size * random_.uniform(-1, 1))};
  }
  double narrow(double x) const { return as_float_ ? static_cast<double>(static_cast<float>(x)) : x; }
  V narrow(const V& v) const { return {narrow(v.x), narrow(v.y), narrow(v.z)}; }
  // Small integers times 2^(e - bits), e shared by a configuration: exact constructions out of
  // these stay exact (in float too).
  double dyadic(int bits, int e) {
    return narrow(std::ldexp(static_cast<double>(random_.integer(-(1 << bits), 1 << bits)), e - bits));
  }
  V dyadic_point(int bits, int e) { return {dyadic(bits, e), dyadic(bits, e), dyadic(bits, e)}; }
  // Move one coordinate by one ulp (of the input type).
  double nudge(double x) {
    const bool up = random_.coin();
    if (as_float_) {
      return static_cast<double>(std::nextafter(static_cast<float>(x), up ? INFINITY : -INFINITY));
    }
    return std::nextafter(x, up ? INFINITY : -INFINITY);
  }
  V nudge(V v) {
    switch (random_.integer(0, 2)) {
      case 0:
        v.x = nudge(v.x);
        break;
      case 1:
        v.y = nudge(v.y);
        break;
      default:
        v.z = nudge(v.z);
    }
    return v;
  }

 private:
  RandomDoubles random_;
  Scale scale_;
  bool as_float_;
};

struct Tally {
  long cases = 0, zeros = 0, disagreements = 0;
};

#define EXPECT_SIGN(tally, got, want, description)                  \
  do {                                                               \
    const int got_ = (got);                                          \
    const int want_ = (want);                                        \
    ++(tally).cases;                                                 \
    (tally).zeros += want_ == 0;                                     \
    if (got_ != want_) {                                             \
      ++(tally).disagreements;                                       \
      FAIL_CHECK(description << ": got " << got_ << ", want " << want_); \
    }                                                                \
  } while (0)

std::string hex(const V& v) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "(%a, %a, %a)", v.x, v.y, v.z);
  return buffer;
}

// One round of every predicate on inputs of one kind: `mode` 0 random, 1 exactly degenerate,
// 2 nearly degenerate.
void run_family(Inputs& in, int mode, Tally& tally) {
  const auto maybe_nudge = [&](const V& v) { return mode == 2 ? in.nudge(v) : v; };
  const auto maybe_nudge_scalar = [&](double x) { return mode == 2 ? in.nudge(x) : x; };
  // --- triangle / ray configurations
  V a, b, c, o, d, p;
  double t = 0;
  if (mode == 0) {
    a = in.point();
    b = in.point_near(a);
    c = in.point_near(a);
    o = in.point_near(a);
    d = in.point();
    p = in.point_near(a);
    t = in.coordinate();
  } else {
    // Dyadic vertices; p on the plane (barycentric dyadic weights, some on an edge or vertex);
    // the ray aimed exactly at p (d = p - o) or lying in the plane; t the exact plane parameter.
    const int e = in.exponent();
    a = in.dyadic_point(8, e);
    b = in.dyadic_point(8, e);
    c = in.dyadic_point(8, e);
    const int kind = in.random().integer(0, 3);
    const double s = kind == 0 ? 0.0 : std::ldexp(in.random().integer(0, 16), -4);
    const double r = kind <= 1 ? 0.0 : std::ldexp(in.random().integer(0, 16 - static_cast<int>(s * 16)), -4);
    p = {a.x + s * (b.x - a.x) + r * (c.x - a.x), a.y + s * (b.y - a.y) + r * (c.y - a.y),
         a.z + s * (b.z - a.z) + r * (c.z - a.z)};
    o = in.dyadic_point(8, e);
    const double scale_t = std::ldexp(1.0, in.random().integer(-3, 3));
    d = kind == 3 ? V{b.x - a.x, b.y - a.y, b.z - a.z}  // parallel to the plane
                  : V{(p.x - o.x) * (1 / scale_t), (p.y - o.y) * (1 / scale_t), (p.z - o.z) * (1 / scale_t)};
    t = scale_t;
    p = in.narrow(p);
    d = in.narrow(d);
    a = maybe_nudge(a);
    p = maybe_nudge(p);
    d = maybe_nudge(d);
    t = maybe_nudge_scalar(t);
  }
  const std::string where = "a=" + hex(a) + " b=" + hex(b) + " c=" + hex(c) + " o=" + hex(o) + " d=" + hex(d);
  EXPECT_SIGN(tally, ea::ray_edge_sign(o, d, a, b), ref_ray_edge(o, d, a, b), "ray_edge_sign " << where);
  EXPECT_SIGN(tally, ea::ray_edge_sign(o, d, p, c), ref_ray_edge(o, d, p, c), "ray_edge_sign(p) " << where);
  EXPECT_SIGN(tally, ea::orient3d(a, b, c, p), ref_orient3d(a, b, c, p), "orient3d " << where);
  EXPECT_SIGN(tally, ea::normal_dot_sign(a, b, c, d), ref_normal_dot(a, b, c, d), "normal_dot_sign " << where);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_SIGN(tally, ea::normal_component_sign(a, b, c, axis), ref_normal_component(a, b, c, axis),
                "normal_component_sign " << axis << " " << where);
  }
  EXPECT_SIGN(tally, ea::plane_parameter_compare(a, b, c, o, d, t), ref_plane_parameter(a, b, c, o, d, t),
              "plane_parameter_compare " << where << " t=" << t);
  {
    // A second triangle through the point p of the first one's plane: the ray aimed at p crosses
    // both planes at the same t (exactly in mode 1, within an ulp's nudge in mode 2).
    const V b2 = mode == 0 ? in.point_near(a) : in.dyadic_point(8, in.exponent());
    const V c2 = mode == 0 ? in.point_near(a) : in.dyadic_point(8, in.exponent());
    const V a2 = maybe_nudge(p);
    EXPECT_SIGN(tally, ea::plane_parameters_compare(o, d, a, b, c, a2, b2, c2),
                ref_plane_parameters(o, d, a, b, c, a2, b2, c2),
                "plane_parameters_compare " << where << " a2=" << hex(a2) << " b2=" << hex(b2) << " c2=" << hex(c2));
  }
  {
    const ea::EdgeSigns signs = ea::ray_triangle_edge_signs(o, d, a, b, c);
    EXPECT_SIGN(tally, signs.u, ref_ray_edge(o, d, b, c), "edge u " << where);
    EXPECT_SIGN(tally, signs.v, ref_ray_edge(o, d, c, a), "edge v " << where);
    EXPECT_SIGN(tally, signs.w, ref_ray_edge(o, d, a, b), "edge w " << where);
    // the ray aimed at the constructed point p: through triangle abp's vertex p
    const ea::EdgeSigns at_p = ea::ray_triangle_edge_signs(o, d, a, b, p);
    EXPECT_SIGN(tally, at_p.u, ref_ray_edge(o, d, b, p), "edge u(p) " << where);
    EXPECT_SIGN(tally, at_p.v, ref_ray_edge(o, d, p, a), "edge v(p) " << where);
    EXPECT_SIGN(tally, at_p.w, ref_ray_edge(o, d, a, b), "edge w(p) " << where);
  }
  // --- 2-D
  {
    const Vec2<double> a2{a.x, a.y}, b2{b.x, b.y}, p2{p.x, p.y};
    EXPECT_SIGN(tally, ea::orient2d(a2, b2, p2), ref_orient2d(a2, b2, p2), "orient2d " << where);
  }
  // --- spheres
  V center;
  double radius = 0;
  if (mode == 0) {
    center = in.point_near(o);
    radius = std::abs(in.coordinate());
  } else {
    // Tangent: center = o + s d + k (-d.y, d.x, 0)-ish with a Pythagorean direction: d = 2^e (3, 4, 0)
    // rotated among the axes, center = o + s d + k (4, -3, 0) 2^e', r = 5 k 2^e'.
    const int e = in.random().integer(-4, 4);
    const double s = std::ldexp(in.random().integer(-32, 32), -3);
    const double k = std::ldexp(in.random().integer(1, 32), in.random().integer(-4, 4));
    const int rotation = in.random().integer(0, 2);
    const auto rotate = [rotation](V v) {
      return rotation == 0 ? v : (rotation == 1 ? V{v.z, v.x, v.y} : V{v.y, v.z, v.x});
    };
    const double unit = std::ldexp(1.0, in.exponent() - 6);
    o = in.narrow(V{std::ldexp(in.random().integer(-64, 64), 0) * unit, std::ldexp(in.random().integer(-64, 64), 0) * unit,
                    std::ldexp(in.random().integer(-64, 64), 0) * unit});
    d = rotate(V{3 * std::ldexp(1.0, e), 4 * std::ldexp(1.0, e), 0});
    const V offset = rotate(V{4 * k * unit, -3 * k * unit, 0});
    center = in.narrow(V{o.x + s * d.x * unit + offset.x, o.y + s * d.y * unit + offset.y,
                         o.z + s * d.z * unit + offset.z});
    d = in.narrow(V{d.x * unit, d.y * unit, d.z * unit});
    radius = in.narrow(5 * k * unit);
    // a point exactly on the sphere: center + 5 k unit (0, 3/5, 4/5), rotated
    const V on_sphere = in.narrow(V{center.x, center.y, center.z});
    const V arm = rotate(V{0, 3 * k * unit, 4 * k * unit});
    const V surface_point = maybe_nudge(in.narrow(V{on_sphere.x + arm.x, on_sphere.y + arm.y, on_sphere.z + arm.z}));
    EXPECT_SIGN(tally, ea::sphere_origin_side(surface_point, center, radius),
                ref_sphere_origin_side(surface_point, center, radius), "sphere_origin_side(surface) " << hex(surface_point));
    o = maybe_nudge(o);
    center = maybe_nudge(center);
    radius = maybe_nudge_scalar(radius);
  }
  const std::string sphere = "o=" + hex(o) + " d=" + hex(d) + " c=" + hex(center) + " r=" + std::to_string(radius);
  EXPECT_SIGN(tally, ea::sphere_origin_side(o, center, radius), ref_sphere_origin_side(o, center, radius),
              "sphere_origin_side " << sphere);
  EXPECT_SIGN(tally, ea::sphere_b_sign(o, d, center), ref_sphere_b(o, d, center), "sphere_b_sign " << sphere);
  EXPECT_SIGN(tally, ea::sphere_discriminant_sign(o, d, center, radius),
              ref_sphere_discriminant(o, d, center, radius), "sphere_discriminant_sign " << sphere);
  {
    // t: random, or the tangent point's parameter s (exact root: value 0, vertex compare 0)
    double ts = mode == 0 ? in.coordinate() : 0.0;
    if (mode != 0) {
      // the closest approach is at t = -b / A; with d = 5 * 2^e * unit that is dyadic
      const mpq_class A = dotq(q(d), q(d));
      const mpq_class b_value = dotq(sub(q(o), q(center)), q(d));
      const mpq_class root = A == 0 ? mpq_class(0) : mpq_class(-b_value / A);  // A == 0: d underflowed
      ts = maybe_nudge_scalar(root.get_d());
    }
    EXPECT_SIGN(tally, ea::sphere_value_at(o, d, center, radius, ts), ref_sphere_value_at(o, d, center, radius, ts),
                "sphere_value_at " << sphere << " t=" << ts);
    EXPECT_SIGN(tally, ea::sphere_vertex_compare(o, d, center, ts), ref_sphere_vertex(o, d, center, ts),
                "sphere_vertex_compare " << sphere << " t=" << ts);
  }
  // --- planes n . x + D = 0
  {
    const int e = in.exponent();
    V n = mode == 0 ? in.point() : in.dyadic_point(6, e);
    const V on = mode == 0 ? in.point() : in.dyadic_point(6, e);
    double D = mode == 0 ? in.coordinate() : -(n.x * on.x + n.y * on.y + n.z * on.z);  // exact: few bits
    V dir = mode == 0 ? in.point() : in.narrow(V{n.y, -n.x, 0});  // in the plane's direction
    V origin = o;
    double tp = t;
    if (mode != 0) {
      // origin = on - tp dir', a point whose ray reaches `on` at tp
      const V dir2 = in.dyadic_point(6, e);
      tp = std::ldexp(1.0, in.random().integer(-3, 3));
      origin = in.narrow(V{on.x - tp * dir2.x, on.y - tp * dir2.y, on.z - tp * dir2.z});
      if (in.random().coin()) dir = dir2;
      n = maybe_nudge(n);
      D = maybe_nudge_scalar(D);
      tp = maybe_nudge_scalar(tp);
    }
    const std::string plane = "n=" + hex(n) + " D=" + std::to_string(D) + " o=" + hex(origin) + " d=" + hex(dir);
    EXPECT_SIGN(tally, ea::plane_dot_sign(n, dir), ref_plane_dot(n, dir), "plane_dot_sign " << plane);
    EXPECT_SIGN(tally, ea::plane_value_sign(n, D, on), ref_plane_value(n, D, on), "plane_value_sign " << plane);
    EXPECT_SIGN(tally, ea::plane_value_at(n, D, origin, dir, tp), ref_plane_value_at(n, D, origin, dir, tp),
                "plane_value_at " << plane << " t=" << tp);
  }
}

// The semi-static filters' error analysis in exact rationals (docs/proofs/edge-filter.md):
// u = 2^-53, gamma_n = n u / (1 - n u), and the smallest integer c whose computed bound
// fl(fl(fl(x y) z) * c u) >= c u (1 - u)^3 x y z exceeds K x y z plus the 0.9 u x y z that covers
// the products' underflow.
mpq_class unit_roundoff() { return rational(0x1p-53); }
mpq_class gamma_n(int n) {
  const mpq_class u = unit_roundoff();
  return n * u / (1 - n * u);
}
mpz_class smallest_filter_constant(const mpq_class& K) {
  const mpq_class u = unit_roundoff();
  const mpq_class needed = (K + mpq_class(9, 10) * u) / (u * (1 - u) * (1 - u) * (1 - u));
  return (needed.get_num() + needed.get_den() - 1) / needed.get_den();  // ceil
}

}  // namespace

TEST_CASE("every predicate agrees with GMP on random and exactly or nearly degenerate inputs", "[oracle]") {
  const char* mode_names[] = {"random", "exactly degenerate", "nearly degenerate"};
  std::uint64_t seed = 100;
  for (const bool as_float : {false, true}) {
    for (const Scale& used : as_float ? float_scales : double_scales) {
      for (int mode = 0; mode < 3; ++mode) {
        Inputs in(seed++, used, as_float);
        Tally tally;
        for (int i = 0; i < 1500; ++i) run_family(in, mode, tally);
        INFO((as_float ? "float " : "double ") << used.name << " " << mode_names[mode] << ": " << tally.cases
                                               << " signs, " << tally.zeros << " exact zeros");
        CHECK(tally.disagreements == 0);
        if (mode == 1) CHECK(tally.zeros > tally.cases / 10);
      }
    }
  }
}

TEST_CASE("every predicate is exact for extreme finite inputs such as subnormals and 2^480", "[special]") {
  // Outside the double-expansion range the unbounded-exponent stage decides; the answers are
  // still exact. Coordinates mix magnitudes 2^-1074 .. 2^480 (degree-4 values up to 2^1920 and
  // down to 2^-4296: far outside double; the filter overflows or underflows, the exact stages do not).
  const Scale extreme{"extreme", -1074, 480};  // constructions square coordinates: keep them finite
  Inputs in(11, extreme, false);
  Tally tally;
  ea::statistics() = ea::Statistics{};
  for (int i = 0; i < 300; ++i) {
    for (int mode = 0; mode < 3; ++mode) run_family(in, mode, tally);
  }
  // Huge and tiny configurations that are exactly degenerate: scaled copies of a unit one.
  Inputs unit(12, double_scales[0], false);
  for (int i = 0; i < 300; ++i) {
    const double scale = std::ldexp(1.0, unit.random().coin() ? unit.random().integer(900, 960)
                                                              : unit.random().integer(-1070, -1000));
    const V a = unit.dyadic_point(8, 0), b = unit.dyadic_point(8, 0), o = unit.dyadic_point(8, 0);
    const V p{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};  // on the edge ab
    const auto s = [scale](const V& v) { return V{v.x * scale, v.y * scale, v.z * scale}; };
    const V d{p.x - o.x, p.y - o.y, p.z - o.z};
    EXPECT_SIGN(tally, ea::ray_edge_sign(s(o), d, s(a), s(b)), ref_ray_edge(s(o), d, s(a), s(b)), "scaled edge");
    EXPECT_SIGN(tally, ea::ray_edge_sign(s(o), s(d), s(a), s(b)), ref_ray_edge(s(o), s(d), s(a), s(b)),
                "scaled edge, scaled d");
    EXPECT_SIGN(tally, ea::orient3d(s(a), s(b), s(o), s(p)), ref_orient3d(s(a), s(b), s(o), s(p)), "scaled orient3d");
    // two triangles through p (one with the edge ab): both planes are crossed at t = 1 exactly
    const V c1 = unit.dyadic_point(8, 0), b2 = unit.dyadic_point(8, 0), c2 = unit.dyadic_point(8, 0);
    EXPECT_SIGN(tally, ea::plane_parameters_compare(s(o), s(d), s(a), s(b), s(c1), s(p), s(b2), s(c2)),
                ref_plane_parameters(s(o), s(d), s(a), s(b), s(c1), s(p), s(b2), s(c2)), "scaled plane parameters");
  }
  INFO(tally.cases << " signs, " << tally.zeros << " zeros; unbounded stage runs: " << ea::statistics().unbounded);
  CHECK(tally.disagreements == 0);
  CHECK(ea::statistics().unbounded > 0);
}

TEST_CASE("the semi-static bound of ray_triangle_edge_signs holds with margin", "[oracle]") {
  // The filter's claim: |W~ - W| <= 43 u max|d| m^2. Measure the worst observed ratio on
  // inputs chosen for cancellation (far origins, slivers, mixed magnitudes, float inputs).
  RandomDoubles random(13);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const double far = std::ldexp(1.0, random.integer(-20, 40));
    const double size = std::ldexp(1.0, random.integer(-30, 5));
    const V a{random.uniform(-1, 1) * far, random.uniform(-1, 1) * far, random.uniform(-1, 1) * far};
    const V b{a.x + random.uniform(-1, 1) * size, a.y + random.uniform(-1, 1) * size, a.z + random.uniform(-1, 1) * size};
    const V o{random.uniform(-1, 1) * far, random.uniform(-1, 1) * far, random.uniform(-1, 1) * far};
    // d aimed within rounding of a point on edge ab: W nearly zero
    const double s = random.uniform(0, 1);
    V d{a.x + s * (b.x - a.x) - o.x, a.y + s * (b.y - a.y) - o.y, a.z + s * (b.z - a.z) - o.z};
    if (random.coin()) d = {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)};
    const V c{a.x + size, a.y, a.z};
    const ea::EdgeSigns signs = ea::ray_triangle_edge_signs(o, d, a, b, c);
    const mpq_class exact = dotq(q(d), crossq(sub(q(a), q(o)), sub(q(b), q(o))));
    const auto max_abs = [](const V& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); };
    const V A{a.x - o.x, a.y - o.y, a.z - o.z}, B{b.x - o.x, b.y - o.y, b.z - o.z}, C{c.x - o.x, c.y - o.y, c.z - o.z};
    const double m = std::max({max_abs(A), max_abs(B), max_abs(C)});
    const double scale = max_abs(d) * m * m;
    const double ratio = std::abs(mpq_class(rational(signs.W) - exact).get_d()) / scale / 0x1p-53;
    worst = std::max(worst, ratio);
    REQUIRE(signs.w == sgn(exact));
  }
  INFO("worst |W~ - W| / (u max|d| m^2) = " << worst << " (the filter assumes <= 43)");
  CHECK(worst < 43);
  WARN("semi-static bound: worst observed error " << worst << " u max|d| m^2 (bound 43)");
}

TEST_CASE("the semi-static constant 43 covers the gamma_7 bound", "[unit]") {
  // Rederives the constant of ray_triangle_edge_signs' bound (predicates.hpp) from its error
  // analysis (docs/proofs/edge-filter.md), in exact rationals: each of the 6 monomials of an edge function carries at most 7
  // roundings (two differences, a product, the cross product's subtraction, a product, two
  // additions), so |W~ - W| <= 6 gamma_7 max|d| max|A| max|B|, and with the computed differences
  // (|A| <= |A~| / (1 - u)) K = 6 gamma_7 / (1 - u)^2 in units of m_d m^2. The computed bound
  // fl(fl(fl(m_d m) m) * c u) is at least c u (1 - u)^3 m_d m^2; it must exceed K m_d m^2 plus
  // the 0.9 u m_d m^2 that covers the products' underflow.
  const mpq_class u = unit_roundoff();
  const mpq_class K = 6 * gamma_n(7) / ((1 - u) * (1 - u));
  CHECK(K < 42 * u * (1 + 10 * u));
  const mpz_class smallest = smallest_filter_constant(K);
  INFO("smallest integer constant: " << smallest.get_str());
  CHECK(smallest <= 43);
  CHECK(ea::edge_filter_constant >= smallest.get_d());
  // The underflow slack: with m_d m, m_d m^2 >= 2^-900 (the filter's range test), 0.9 u m_d m^2
  // >= 0.9 2^-953 max(m, 1), and the products' total underflow error (3m + 2) 2^-1074 (1 + 8u)
  // is at most 5 max(m, 1) 2^-1074 (1 + 8u).
  CHECK(mpq_class(9, 10) * rational(0x1p-953) > 5 * rational(0x1p-1074) * (1 + 8 * u));
  // And the smallest finite bound, c u 2^-900 rounded, is normal, so the filter-acceptance rule
  // (meets_tolerance) compares it with a normal threshold.
  CHECK(ea::edge_filter_constant * 0x1p-53 * 0x1p-900 > 0x1p-948);
}

TEST_CASE("the semi-static constant 49 covers the gamma_8 bound", "[unit]") {
  // Rederives plane_crossing_values' numerator constant (predicates.hpp) from its error analysis
  // (docs/proofs/edge-filter.md#the-values-of-a-hit), in exact rationals: each of the 6
  // monomials of A . (E_ca x E_ab) carries at most 8 roundings (three differences, a product,
  // the cross product's subtraction, a product, two additions), so with the computed
  // differences K = 6 gamma_8 / (1 - u)^3 in units of e^2 m; the computed bound
  // fl(fl(fl(e e) m) * c u) >= c u (1 - u)^3 e^2 m must exceed K e^2 m + 0.9 u e^2 m.
  const mpq_class u = unit_roundoff();
  const mpq_class K = 6 * gamma_n(8) / ((1 - u) * (1 - u) * (1 - u));
  CHECK(K < 48 * u * (1 + 12 * u));
  const mpz_class smallest = smallest_filter_constant(K);
  INFO("smallest integer constant: " << smallest.get_str());
  CHECK(smallest <= 49);
  CHECK(ea::plane_numerator_filter_constant >= smallest.get_d());
}

TEST_CASE("the bounds of plane_crossing_values hold, and meet float's tolerance far from the origin", "[oracle]") {
  // The claims: |X~ - X| <= bound for U, V, W and N = n . (a - o), on inputs chosen for
  // cancellation (far origins, small and sliver triangles, rays aimed near an edge, float
  // inputs); and for a triangle 2^6 .. 2^10 times smaller than its distance and a ray aimed well
  // inside it, the bounds meet float's value tolerance (what makes the exact float method's hit
  // path cheap; relative error about 43u m / e of U against 2^-32).
  RandomDoubles random(14);
  int met = 0, far_cases = 0;
  for (int i = 0; i < 50000; ++i) {
    const bool as_float = random.coin();
    const auto input = [as_float](const V& v) {
      return as_float ? V{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)} : v;
    };
    const double far = std::ldexp(1.0, random.integer(-20, 40));
    const int size_exponent = random.integer(-12, 0);
    const double size = far * std::ldexp(1.0, size_exponent);
    const auto near = [&](const V& p) {
      return input(V{p.x + random.uniform(-1, 1) * size, p.y + random.uniform(-1, 1) * size,
                     p.z + random.uniform(-1, 1) * size});
    };
    const V a = input(V{random.uniform(-1, 1) * far, random.uniform(-1, 1) * far, random.uniform(-1, 1) * far});
    const bool sliver = random.coin();
    const V b = near(a);
    const V c = !sliver ? near(a) : input(V{a.x + (b.x - a.x) * 0.5, a.y + (b.y - a.y) * 0.5 + size * 1e-9, a.z});
    const V o = input(V{random.uniform(-1, 1) * far, random.uniform(-1, 1) * far, random.uniform(-1, 1) * far});
    // d aimed at a point of the triangle's plane near (or on the line of) an edge
    const double s = random.uniform(-0.1, 1.1), r = random.coin() ? random.uniform(-1e-6, 1e-6) : random.uniform(0, 1);
    const V d = input(V{a.x + s * (b.x - a.x) + r * (c.x - a.x) - o.x, a.y + s * (b.y - a.y) + r * (c.y - a.y) - o.y,
                        a.z + s * (b.z - a.z) + r * (c.z - a.z) - o.z});
    const ea::PlaneCrossingValues values = ea::plane_crossing_values(o, d, a, b, c);
    const Q3 A = sub(q(a), q(o)), B = sub(q(b), q(o)), C = sub(q(c), q(o));
    const mpq_class exact_U = dotq(q(d), crossq(B, C)), exact_V = dotq(q(d), crossq(C, A)),
                    exact_W = dotq(q(d), crossq(A, B)), exact_N = dotq(normalq(a, b, c), A);
    const auto holds = [](const ea::BoundedValue& x, const mpq_class& exact) {
      return std::isfinite(x.error_bound) && abs(rational(x.value) - exact) <= rational(x.error_bound);
    };
    REQUIRE(holds(values.U, exact_U));
    REQUIRE(holds(values.V, exact_V));
    REQUIRE(holds(values.W, exact_W));
    REQUIRE(holds(values.N, exact_N));
    if (!sliver && size_exponent >= -10 && size_exponent <= -6 && r > 0.1 && s > 0.1 && s + r < 0.9) {
      ++far_cases;
      met += ea::meets_tolerance(values.U.value, values.U.error_bound, 0x1p-30) &&
             ea::meets_tolerance(values.N.value, values.N.error_bound, 0x1p-30);
    }
  }
  INFO(met << " of " << far_cases << " interior hits of far small triangles met float's tolerance");
  CHECK(far_cases > 500);
  CHECK(met > 0.9 * far_cases);
}

TEST_CASE("value_of meets its relative tolerance", "[oracle]") {
  Inputs in(7, double_scales[1], false);
  const mpq_class tolerances[] = {mpq_class(1, 1 << 30), mpq_class(1) / (mpz_class(1) << 60)};
  const double tolerance_doubles[] = {0x1p-30, 0x1p-60};
  for (int i = 0; i < 20000; ++i) {
    const V a = in.point();
    const V b = in.point_near(a);
    const V c = in.point_near(a);
    const V o = in.point_near(a);
    const V d = i % 2 == 0 ? in.point() : in.nudge(V{b.x - a.x, b.y - a.y, b.z - a.z});  // nearly parallel
    const mpq_class numerator = dotq(normalq(a, b, c), sub(q(a), q(o)));
    const mpq_class denominator = dotq(normalq(a, b, c), q(d));
    for (int k = 0; k < 2; ++k) {
      const ea::DoubleDouble n = ea::value_of(tolerance_doubles[k], ea::polynomials::PlaneNumerator{}, a, b, c, o);
      const ea::DoubleDouble m = ea::value_of(tolerance_doubles[k], ea::polynomials::NormalDot{}, a, b, c, d);
      // (accuracy is promised while the value is within double's normal range)
      const auto representable = [](const mpq_class& x) {
        return x == 0 || (abs(x) >= rational(0x1p-960) && abs(x) <= rational(0x1p1000));
      };
      if (!representable(numerator) || !representable(denominator)) continue;
      REQUIRE(abs(rational(n.hi) + rational(n.lo) - numerator) <= tolerances[k] * abs(numerator));
      REQUIRE(abs(rational(m.hi) + rational(m.lo) - denominator) <= tolerances[k] * abs(denominator));
      if (denominator != 0) {
        // t = n / m within 2 ulp of the correctly rounded t (the exact methods' requirement)
        const mpq_class exact_t = numerator / denominator;
        if (k == 1) {
          REQUIRE(raykit_test::ulp_steps(ea::divide_rounded<double>(n, m),
                                         raykit_test::correctly_rounded<double>(exact_t)) <= 2);
        }
        REQUIRE(raykit_test::ulp_steps(ea::divide_rounded<float>(n, m),
                                       raykit_test::correctly_rounded<float>(exact_t)) <= 2);
      }
    }
  }
}

TEST_CASE("statistics count the fallbacks and the edge-sign fallback rate is tiny on random rays", "[unit]") {
  ea::statistics() = ea::Statistics{};
  // An exact zero that the filters cannot certify: the differences p - o, q - o are inexact,
  // and W = d . ((p - o) x (q - o)) = 0 by the symmetry q = p with x and y swapped, d = (1, -1, 0).
  const V o{0.1, 0.1, 0.1}, d{1, -1, 0};
  CHECK(ea::ray_edge_sign(o, d, V{1.3, 0.7, 2.9}, V{0.7, 1.3, 2.9}) == 0);
  CHECK(ea::statistics().exact == 1);
  CHECK(ea::statistics().filtered == 0);
  // An exact zero the double-double filter certifies: exact differences, exactly equal products.
  CHECK(ea::ray_edge_sign(V{0, 0, 0}, V{0, 0, 1}, V{0.1, 0.1, 1}, V{0.3, 0.3, 1}) == 0);
  CHECK(ea::statistics().filtered == 1);
  CHECK(ea::statistics().exact == 1);
  ea::statistics() = ea::Statistics{};
  CHECK(ea::orient3d(V{0, 0, 0}, V{1, 0, 0}, V{0, 1, 0}, V{0.25, 0.25, 1}) == 1);
  CHECK(ea::statistics().filtered == 1);
  CHECK(ea::statistics().exact == 0);

  // Generic random rays against random triangles.
  ea::statistics() = ea::Statistics{};
  RandomDoubles random(9);
  long hits = 0;
  const long rays = 200000;
  for (long i = 0; i < rays; ++i) {
    const V a{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const V b{a.x + random.uniform(-0.1, 0.1), a.y + random.uniform(-0.1, 0.1), a.z + random.uniform(-0.1, 0.1)};
    const V c{a.x + random.uniform(-0.1, 0.1), a.y + random.uniform(-0.1, 0.1), a.z + random.uniform(-0.1, 0.1)};
    const V origin{random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5)};
    const V target{a.x + random.uniform(-0.1, 0.1), a.y + random.uniform(-0.1, 0.1), a.z + random.uniform(-0.1, 0.1)};
    const V dir{target.x - origin.x, target.y - origin.y, target.z - origin.z};
    const ea::EdgeSigns s = ea::ray_triangle_edge_signs(origin, dir, a, b, c);
    hits += (s.u >= 0 && s.v >= 0 && s.w >= 0) || (s.u <= 0 && s.v <= 0 && s.w <= 0);
  }
  const ea::Statistics counted = ea::statistics();
  const double rate = static_cast<double>(counted.exact) / static_cast<double>(counted.filtered + counted.exact);
  INFO("edge signs: " << counted.filtered << " filtered, " << counted.exact << " exact, fallback rate " << rate
                      << ", hits " << hits);
  CHECK(counted.filtered + counted.exact == 3 * rays);
  CHECK(rate < 1e-4);
  CHECK(hits > rays / 40);
}
