// raykit::oracle — the exact answers raykit's routines are tested against (DESIGN.md section 4).
//
// Compiled once into the static library raykit::oracle (lib/oracle), built only for tests,
// fuzzers and tools and never installed. Its .cpp files use CGAL's exact kernel
// (Exact_predicates_exact_constructions_kernel) and CGAL's exact number types (Mpzf, the exact
// field type of the kernel); this header shows raykit types only, so a test that includes it
// compiles no CGAL template.
//
// Every answer is computed twice where CGAL offers the operation: once by CGAL (do_intersect of
// Ray_3 / Segment_3 / Line_3 / Point_3 against Triangle_3, Sphere_3, Plane_3) and once by an
// exact evaluation of the defining polynomials (edge functions, plane and sphere equations)
// over CGAL's exact floating type Mpzf; a disagreement between the two is an oracle bug and
// throws std::logic_error with the inputs in hexadecimal floating point.
//
// Conventions shared by every function:
// - Float inputs are widened to double exactly; nothing is ever rounded before the answer is
//   decided. Returned t and barycentrics are the exact values rounded once, to nearest with
//   ties to even, to the input's type T (an exact value beyond T's range rounds to infinity as
//   IEEE 754 does); zero is returned as +0.
// - The ray is the point set { origin + t dir : tmin <= t <= tmax }, bounds inclusive. CGAL
//   sees it as a Ray_3 from origin + tmin dir for [tmin, +inf), a Ray_3 from origin + tmax dir
//   along -dir for (-inf, tmax], a Line_3 for (-inf, +inf), a Segment_3 for finite
//   tmin < tmax and a Point_3 for tmin == tmax, the end points constructed exactly.
// - An invalid ray (a NaN or infinite origin or direction component, a zero direction, a NaN
//   bound, tmin > tmax) and an empty range (tmin == tmax == +-inf) never hit (DESIGN.md
//   section 3).
// - "t_at_bound": the exact t of the returned point equals tmin or tmax exactly.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "raykit/plane.hpp"
#include "raykit/polygon.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"
#include "raykit/vec.hpp"

namespace raykit::oracle {

// ---- triangles ------------------------------------------------------------------------------

// Where the first point of the ray on the closed triangle lies; the same enumerators, in the same
// order, as raykit::TriangleRelation (classify): miss, interior, edge, vertex, coplanar.
enum class Relation { miss, interior, edge, vertex, coplanar };
const char* name(Relation relation) noexcept;

template <class T>
struct TriangleAnswer {
  bool hit = false;
  // miss; interior / edge / vertex for a ray that crosses the plane (the number of the three
  // edge functions that are exactly zero: none, one, two); coplanar when the ray lies in the
  // triangle's plane and meets the triangle (whatever point it meets first).
  Relation relation = Relation::miss;
  // Zero area: the three vertices are collinear or coincide, decided exactly. Never hits
  // (DESIGN.md section 3; CGAL's Triangle_3 predicates require non-degenerate triangles, so
  // the oracle answers these cases itself). A triangle with a non-finite vertex is degenerate.
  bool degenerate = false;
  // The ray's supporting line lies in the plane of the (non-degenerate) triangle, hit or not.
  bool coplanar = false;
  bool t_at_bound = false;
  // When hit: the exact t of the first point (the smallest t of a coplanar overlap) and its
  // exact barycentrics (point = b0 a + b1 b + b2 c), each correctly rounded to T.
  T t = 0, b0 = 0, b1 = 0, b2 = 0;
};

// The full exact answer; hit agrees with CGAL do_intersect (checked on every call).
TriangleAnswer<float> intersect(const Ray<float>& ray, const Triangle<float>& triangle);
TriangleAnswer<double> intersect(const Ray<double>& ray, const Triangle<double>& triangle);

// The order along the ray of two triangles' first points (the exact t intersect() rounds):
// -1 when the first one's exact t is smaller, 0 when they are equal, +1 when it is larger,
// decided exactly (for a scene's nearest hit between t values that round alike). Both triangles
// must be hit; std::invalid_argument otherwise.
int compare_hit_parameters(const Ray<float>& ray, const Triangle<float>& first, const Triangle<float>& second);
int compare_hit_parameters(const Ray<double>& ray, const Triangle<double>& first, const Triangle<double>& second);

// CGAL's do_intersect alone (Epeck; a degenerate triangle is answered false without asking CGAL).
bool do_intersect(const Ray<float>& ray, const Triangle<float>& triangle);
bool do_intersect(const Ray<double>& ray, const Triangle<double>& triangle);

// The exact distance from p to the closed triangle: CGAL's squared_distance(Point_3, Triangle_3)
// over Epeck (degenerate triangles included: CGAL measures them as their segments), its exact
// rational's square root correctly rounded to T (nearest, ties to even; beyond T's range +inf)
// by exact comparisons m^2 <=> d^2 started from an MPFR estimate. A non-finite input throws
// std::domain_error.
double distance(const Vec3<double>& p, const Triangle<double>& triangle);
float distance(const Vec3<float>& p, const Triangle<float>& triangle);

// The exact signed solid angle the triangle subtends at p (Van Oosterom and Strackee's formula,
// raykit/triangle/solid_angle.hpp), rounded to double: 0 exactly when p lies in the triangle's
// plane (decided over CGAL::Mpzf), else 2 atan2(det, D) evaluated in MPFR from the exact
// differences vertex - p at 320 bits, which is within a few ulp of the exact angle unless the
// angle is ill-conditioned (p within about 2^-250 relative of an edge). A non-finite input
// throws std::domain_error.
double solid_angle(const Vec3<double>& p, const Triangle<double>& triangle);
double solid_angle(const Vec3<float>& p, const Triangle<float>& triangle);

// ---- spheres --------------------------------------------------------------------------------

template <class T>
struct SphereAnswer {
  bool hit = false;
  // A sphere with a non-finite centre or radius, or radius <= 0 (it never hits).
  bool invalid = false;
  // The ray's line touches the sphere: discriminant exactly zero (hit or not).
  bool tangent = false;
  // The returned root is the near root of a secant (outside -> inside), as SphereHit::entering.
  bool entering = false;
  bool t_at_bound = false;
  // When hit: the smallest root of |o + t d - c|^2 = r^2 in [tmin, tmax], correctly rounded.
  T t = 0;
};

// The sphere surface (DESIGN.md section 3). For an unbounded range this is CGAL
// do_intersect(Ray_3 / Line_3, Sphere_3(c, r*r)) (a ray that meets the ball meets its surface);
// for finite bounds, whether the surface is met within [tmin, tmax] (CGAL's Segment_3 /
// Sphere_3 test has exactly this meaning: a segment strictly inside the ball misses; a
// Point_3 hits when it lies on the surface). Both checked against the exact root test.
SphereAnswer<float> intersect(const Ray<float>& ray, const Sphere<float>& sphere);
SphereAnswer<double> intersect(const Ray<double>& ray, const Sphere<double>& sphere);
bool do_intersect(const Ray<float>& ray, const Sphere<float>& sphere);
bool do_intersect(const Ray<double>& ray, const Sphere<double>& sphere);

// ---- planes ---------------------------------------------------------------------------------

template <class T>
struct PlaneAnswer {
  bool hit = false;
  bool invalid = false;   // zero or non-finite normal, or non-finite offset: never hits
  bool parallel = false;  // normal . dir == 0 exactly
  bool in_plane = false;  // parallel and the origin lies on the plane: hits at tmin
  bool t_at_bound = false;
  // When hit: -(n.o + D) / (n.d) correctly rounded, or tmin for a ray lying in the plane
  // (-inf when tmin is -inf: the line lies in the plane; hit is true, t is not finite).
  T t = 0;
};

PlaneAnswer<float> intersect(const Ray<float>& ray, const Plane<float>& plane);
PlaneAnswer<double> intersect(const Ray<double>& ray, const Plane<double>& plane);
bool do_intersect(const Ray<float>& ray, const Plane<float>& plane);
bool do_intersect(const Ray<double>& ray, const Plane<double>& plane);

// ---- polygons -------------------------------------------------------------------------------

// The polygon's plane is N . (x - c) = 0 with N its exact Newell normal (twice the vector area)
// and c the exact vertex average — the plane raykit's polygon_plane() rounds. For exactly
// planar vertices (planar == true) this is the plane they lie in, and no choice below matters;
// for vertices that are only nearly coplanar it is the oracle's definition.
// Inside is decided in the projection that drops the axis of N's largest exact magnitude
// (ties to the lower axis, as dominant_axis): even-odd rule (crossing parity), every point of
// the boundary (edges and vertices) inside. Fewer than 3 vertices, a null pointer, a
// non-finite vertex or N == 0 exactly (collinear or coincident vertices, or lobes of opposite
// winding whose areas cancel, such as a symmetric bow-tie) is zero_area and never hits.
// A ray lying in the plane hits at the smallest t of [tmin, tmax] whose point is inside
// (tmin itself if that point is inside, else the first boundary point met), as for triangles.
template <class T>
struct PolygonAnswer {
  bool hit = false;
  bool zero_area = false;
  bool planar = false;       // every vertex lies exactly on the plane N . (x - c) = 0
  bool coplanar = false;     // the ray's line lies in that plane
  bool on_boundary = false;  // when hit: the point lies on an edge or a vertex (projected)
  bool t_at_bound = false;
  T t = 0;
};

PolygonAnswer<float> intersect(const Ray<float>& ray, const PolygonView<float>& polygon);
PolygonAnswer<double> intersect(const Ray<double>& ray, const PolygonView<double>& polygon);

// ---- exact signs of the predicates of include/raykit/exact/predicates.hpp -------------------
// Each returns -1, 0 or +1, the sign of the exact value of the stated polynomial in the (finite)
// double inputs; a non-finite input throws std::domain_error.

int ray_edge_sign(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& p,
                  const Vec3<double>& q);  // d . ((p - o) x (q - o))
int orient3d(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
             const Vec3<double>& p);  // ((b - a) x (c - a)) . (p - a)
int normal_dot_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                    const Vec3<double>& v);  // ((b - a) x (c - a)) . v
int normal_component_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                          std::size_t axis);  // ((b - a) x (c - a))[axis]
// n . (a - o) - t (n . d), n = (b - a) x (c - a)
int plane_parameter_compare(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                            const Vec3<double>& o, const Vec3<double>& d, double t);
int orient2d(const Vec2<double>& a, const Vec2<double>& b,
             const Vec2<double>& c);  // (b - a) x (c - a)
// sphere: f = o - center, A = d . d, b = f . d, C = f . f - r^2
int sphere_origin_side(const Vec3<double>& o, const Vec3<double>& center, double r);  // C
int sphere_b_sign(const Vec3<double>& o, const Vec3<double>& d,
                  const Vec3<double>& center);  // b
int sphere_discriminant_sign(const Vec3<double>& o, const Vec3<double>& d,
                             const Vec3<double>& center, double r);  // b^2 - A C
int sphere_value_at(const Vec3<double>& o, const Vec3<double>& d, const Vec3<double>& center,
                    double r, double t);  // A t^2 + 2 b t + C
int sphere_vertex_compare(const Vec3<double>& o, const Vec3<double>& d,
                          const Vec3<double>& center, double t);  // t A + b
int plane_dot_sign(const Vec3<double>& n, const Vec3<double>& d);                    // n . d
int plane_value_sign(const Vec3<double>& n, double D, const Vec3<double>& p);        // n . p + D
int plane_value_at(const Vec3<double>& n, double D, const Vec3<double>& o, const Vec3<double>& d,
                   double t);  // n . o + D + t (n . d)
// The signs of U = d.((b-o)x(c-o)), V = d.((c-o)x(a-o)), W = d.((a-o)x(b-o)).
std::array<int, 3> ray_triangle_edge_signs(const Vec3<double>& o, const Vec3<double>& d,
                                           const Vec3<double>& a, const Vec3<double>& b,
                                           const Vec3<double>& c);

// ---- reports --------------------------------------------------------------------------------

// A multi-line description of the exact answer, for failure messages: the inputs in
// hexadecimal floating point, the oracle's answer, and the exact rationals n.d, n.(a - o) and
// the edge functions U, V, W (t = n.(a - o) / n.d, barycentrics U, V, W / n.d).
std::string explain(const Ray<float>& ray, const Triangle<float>& triangle);
std::string explain(const Ray<double>& ray, const Triangle<double>& triangle);

}  // namespace raykit::oracle
