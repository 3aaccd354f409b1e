// raykit — the triangle and the fast ray/triangle intersection methods.
//
//   intersect(ray, tri, raykit::moller_trumbore [, cull])   Möller & Trumbore 1997
//   intersect(ray, tri, raykit::watertight      [, cull])   Woop, Benthin & Wald 2013 (default)
//   intersect(ray, tri, raykit::projected       [, cull])   the seed: plane hit + area ratios
//
// and the exact ones (section "The exact methods" below, issue "exact"):
//
//   classify(ray, tri)                                      where the ray meets it, exactly
//   intersect(ray, tri, raykit::exact           [, cull])   exact decision, closed triangle
//   intersect(ray, tri, raykit::exact_half_open [, cull])   exact, each surface point owned once
//   spawn_ray(tri, hit, direction), spawn_ray_to(tri, hit, target)   leaving a hit safely
//
// Semantics shared by the three (DESIGN.md section 3): the closed triangle (edges and vertices
// hit), the closed range tmin <= t <= tmax decided by in_range() on the returned t, invalid rays
// never hit, coplanar rays miss (det == 0), and a degenerate triangle never hits. Degenerate
// here means a non-finite vertex, or a zero vector for the computed normal (b - a) x (c - a) of
// the vertices taken in lexicographic order, so the decision depends on the vertex set only and
// never on winding or rotation; it is a floating-point decision (an area that underflows counts
// as zero). The exact methods (issue "exact") decide zero area exactly.
//
// Barycentrics come back in the caller's vertex order: point = b0 a + b1 b + b2 c. Without
// culling, the vertex order does not decide a hit: watertight's edge functions are only
// permuted and negated, exactly, by any vertex permutation, so its hit/miss never depends on it
// (short of a t within rounding of tmin or tmax, where the sums det and T round differently);
// watertight and projected give bit-identical t (and the same barycentrics, permuted) for
// (a, b, c) and (a, c, b), whose sums they associate symmetrically; moller_trumbore can change
// its answer for rays within rounding of an edge (triangle_test counts how often).
//
// Accuracy. Each method's comment gives its errors on triangle_test's well-conditioned family:
// a triangle in [-1,1]^3 with |n| >= 0.1 (longest edge)^2, a target with every barycentric in
// [0.05, 0.95], the origin 1..10 away, |cos(dir, n)| >= 0.1, |dir| in [0.5, 2]; errors against
// long double Cramer's rule on the same (widened) inputs. "test" is the test's 2e4 cases (fixed
// seed), "scan" the worst over 1.2e6 cases (six seeds); the test asserts the stated bounds.
// The error of t grows with the conditioning (grazing angle, thin triangle, distant origin),
// so the worst case is a tail, up to a hundred times the median.
//
// The library is compiled with -ffp-contract=off (CMakeLists.txt): every error bound below
// assumes each product is rounded on its own, and watertightness assumes fl(x - y) == -fl(y - x).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include "raykit/barycentric.hpp"
#include "raykit/exact/double_double.hpp"
#include "raykit/exact/predicates.hpp"
#include "raykit/exact/sign.hpp"
#include "raykit/methods.hpp"
#include "raykit/plane.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

template <class T>
struct Triangle {
  static_assert(is_supported_scalar_v<T>, "raykit: T must be float or double");
  Vec3<T> a, b, c;
};

// point = b0 a + b1 b + b2 c; b0 + b1 + b2 == 1 up to rounding (each method states how much).
template <class T>
struct TriangleHit {
  T t, b0, b1, b2;
};

// Face culling. The front face is the side toward which (b - a) x (c - a) points, i.e. the side
// from which a, b, c appear counter-clockwise: a ray hits the front face iff
// dot(dir, (b - a) x (c - a)) < 0. Cull::back discards hits on the back face (keeps front-face
// hits, as glCullFace(GL_BACK)); Cull::front discards hits on the front face. Each method reads
// the facing from the sign of its own determinant, which has the sign of -dot(dir, normal).
enum class Cull { none, back, front };

// Zero area, decided exactly: (b - a) x (c - a) is exactly the zero vector (coincident or
// collinear vertices), or a vertex is not finite. The exact methods never hit such a triangle;
// the fast methods' degeneracy test is in floating point (above) and can differ from this one
// only where the normal's components round to zero or away from it. lib/mesh counts these.
template <class T>
[[nodiscard]] bool has_zero_area(const Triangle<T>& tri) noexcept {
  if (!is_finite(tri.a) || !is_finite(tri.b) || !is_finite(tri.c)) return true;
  const Vec3<double> a = convert<double>(tri.a), b = convert<double>(tri.b),
                     c = convert<double>(tri.c);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (exact_arithmetic::normal_component_sign(a, b, c, axis) != 0) return false;
  }
  return true;
}

// The exact order of two hits on the ray: sign(t1 - t2) (-1, 0, +1) for the exact parameters
// t_i at which the ray's line crosses the planes of `first` and `second` -- for a hit that is not
// coplanar, its exact t. Use it when two hits round to the same (or nearly the same) t: the
// exact methods' t are accurate to a few ulp, not exactly ordered. 0 when the ray is parallel
// to either plane (a coplanar hit, a degenerate triangle). Not noexcept: the rare exact stage
// of this degree-6 predicate allocates.
template <class T>
[[nodiscard]] int compare_hit_parameters(const Ray<T>& ray, const Triangle<T>& first, const Triangle<T>& second) {
  return exact_arithmetic::plane_parameters_compare(convert<double>(ray.origin), convert<double>(ray.dir),
                                                    convert<double>(first.a), convert<double>(first.b),
                                                    convert<double>(first.c), convert<double>(second.a),
                                                    convert<double>(second.b), convert<double>(second.c));
}

// The order of two hits returned by the exact methods (exact, exact_half_open) that are not
// coplanar: -1, 0 or +1 as their exact parameters compare. Their t are within 1 ulp of the
// correctly rounded exact values, so t more than 8 ulp apart are already in exact order; only
// closer ones ask compare_hit_parameters.
template <class T>
[[nodiscard]] int compare_exact_hits(const Ray<T>& ray, T t_first, const Triangle<T>& first, T t_second,
                                     const Triangle<T>& second) {
  constexpr double eight_ulps = std::numeric_limits<T>::epsilon() * 8;  // 8 eps |t| >= 8 ulp(t)
  constexpr double eight_subnormal_ulps = 8.0 * std::numeric_limits<T>::denorm_min();
  const double first_t = t_first, second_t = t_second;
  const double window = eight_ulps * std::max(std::abs(first_t), std::abs(second_t)) + eight_subnormal_ulps;
  if (std::abs(first_t - second_t) > window) return first_t < second_t ? -1 : 1;
  return compare_hit_parameters(ray, first, second);
}

namespace detail {

// The type the watertight test falls back to when an edge function is exactly zero. float ->
// double as Woop et al. do: a product of two floats is exact in double, so the recomputed edge
// functions have exactly the sign of the sheared coordinates' 2x2 determinants. double -> long
// double: wider mantissa (64 bits on x86) and exponent range, so far fewer rounding-to-zero and
// no underflow of products, but not exact; on targets where long double is double the fallback
// changes nothing. Either way watertightness holds (see watertight_finish).
template <class T>
struct wider;
template <>
struct wider<float> {
  using type = double;
};
template <>
struct wider<double> {
  using type = long double;
};
template <class T>
using wider_t = typename wider<T>::type;

template <class T>
[[nodiscard]] constexpr bool lexicographically_less(const Vec3<T>& u, const Vec3<T>& v) noexcept {
  return u.x < v.x || (u.x == v.x && (u.y < v.y || (u.y == v.y && u.z < v.z)));
}

// The one degenerate-triangle rejection of the three fast methods. The normal is computed from
// the vertices in lexicographic order so the answer does not depend on how the caller ordered
// them: (b - a) x (c - a) of a rotated triangle rounds differently and could be zero for one
// rotation only.
template <class T>
[[nodiscard]] bool is_hittable(const Triangle<T>& tri) noexcept {
  if (!is_finite(tri.a) || !is_finite(tri.b) || !is_finite(tri.c)) return false;
  const Vec3<T>* p = &tri.a;
  const Vec3<T>* q = &tri.b;
  const Vec3<T>* r = &tri.c;
  if (lexicographically_less(*q, *p)) std::swap(p, q);
  if (lexicographically_less(*r, *q)) std::swap(q, r);
  if (lexicographically_less(*q, *p)) std::swap(p, q);
  return !is_zero(cross(*q - *p, *r - *p));
}

// Culling by the sign of a method's determinant (det > 0: front face, see Cull).
[[nodiscard]] constexpr bool culled(Cull cull, bool front_facing) noexcept {
  return (cull == Cull::back && !front_facing) || (cull == Cull::front && front_facing);
}

// The fast methods' last step: a hit survives only for a valid ray and a hittable triangle.
// Checking these last rather than first gives the same results (an invalid ray or a degenerate
// triangle never hits either way) and keeps the checks off the miss path, about two thirds of
// the tests in a typical scene. What runs before on such inputs is well defined: IEEE
// arithmetic on NaN and +-inf (and a division by a zero direction component, giving +-inf or
// NaN; the library requires IEC 559 floating point, see exact/error_free.hpp) yields
// values, never traps or undefined behaviour, and every index (dominant_axis) and branch stays
// in bounds whatever the comparisons with NaN return.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> valid_hit(const Ray<T>& ray, const Triangle<T>& tri,
                                                      const std::optional<TriangleHit<T>>& hit) noexcept {
  if (!hit || !is_valid(ray) || !is_hittable(tri)) return std::nullopt;
  return hit;
}

// Woop et al. 2013, the part after the edge functions, in the type Wide they were computed in
// (T, or wider_t<T> after the zero fallback). Az, Bz, Cz are the scaled z coordinates (in T).
template <class T, class Wide>
[[nodiscard]] std::optional<TriangleHit<T>> watertight_finish(const Ray<T>& ray, Cull cull,
                                                              Wide U, Wide V, Wide W, T Az, T Bz,
                                                              T Cz) noexcept {
  // The closed triangle: reject only when the signs are mixed, so a zero edge function (the
  // ray through an edge or vertex) is accepted whatever the other signs. Two triangles sharing
  // an edge compute that edge's function from bit-identical sheared vertices with the operands
  // swapped, i.e. exactly negated values: they can never both see the ray outside it.
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return std::nullopt;
  // Same-signed terms cannot cancel, so det == 0 only when U = V = W = 0: a ray in the plane
  // (coplanar) misses. An overflowed det would turn every ratio below into 0 or NaN: miss.
  // Summed as U + (V + W), and T below likewise: the reversal (a, c, b) maps U, V, W to
  // -U, -W, -V, so it computes the exact negations and the reversal never changes a hit, not
  // even where a sum overflows in one order only (fuzz_triangle found that).
  Wide det = U + (V + W);
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  // det = -dot(dir, n) / |dir[kz]| (the kx/ky swap keeps this sign for dir[kz] < 0).
  if (culled(cull, det > 0)) return std::nullopt;
  Wide T_scaled =
      U * static_cast<Wide>(Az) + (V * static_cast<Wide>(Bz) + W * static_cast<Wide>(Cz));
  // Make det positive (negation is exact) so that the ratios below keep their signs and the
  // range filter reads as plain comparisons.
  if (det < 0) {
    det = -det;
    T_scaled = -T_scaled;
    U = -U;
    V = -V;
    W = -W;
  }
  // Deferred division (paper, section 3): compare the scaled distance T with det*tmin and
  // det*tmax, so a miss out of range costs no division. This early-out is only a filter; the
  // returned t must still pass in_range() below.
  if (T_scaled < det * static_cast<Wide>(ray.tmin) || T_scaled > det * static_cast<Wide>(ray.tmax))
    return std::nullopt;
  const T t = static_cast<T>(T_scaled / det);
  if (!in_range(ray, t)) return std::nullopt;
  // U is the weight of a (twice the area of the sheared triangle o b c), V of b, W of c.
  return TriangleHit<T>{positive_zero(t), positive_zero(static_cast<T>(U / det)),
                        positive_zero(static_cast<T>(V / det)),
                        positive_zero(static_cast<T>(W / det))};
}

}  // namespace detail

// Möller & Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1), 1997.
// Cramer's rule on o + t d = a + u e1 + v e2 with e1 = b - a, e2 = c - a: det = e1 . (d x e2),
// u = (o - a) . pvec / det, v = d . qvec / det, t = e2 . qvec / det (pvec = d x e2,
// qvec = (o - a) x e1). The division is deferred: the edge tests compare the numerators with det
// after a sign flip, and only an accepted hit divides. b0 = 1 - u - v, b1 = u, b2 = v.
// Not watertight: u and v of two triangles sharing an edge are computed from different operands,
// so a ray through the shared edge can be rejected by both (triangle_test counts how often).
// t = e2 . qvec / det is a triple product with the full |o - a|, so t loses accuracy as the
// origin moves away or the ray grazes; b0 = 1 - u - v sums to 1 within an ulp.
// Error (float / double): t median 0.85 / 0.84 ulp, worst 43 / 29 ulp (test), 94 / 85 (scan);
// barycentrics absolute worst 2.7e-5 / 3.6e-14 (test), 6.0e-5 / 7.0e-14 (scan); |sum - 1|
// worst 6.0e-8 / 1.1e-16. Asserted: t <= 128 ulp, barycentrics <= 8e-5 / 1e-13, |sum - 1| <=
// 1.2e-7 / 2.3e-16.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      moller_trumbore_t,
                                                      Cull cull = Cull::none) noexcept {
  // is_valid(ray) and is_hittable(tri) are checked only for a hit about to be returned (see
  // detail::valid_hit).
  const Vec3<T> e1 = tri.b - tri.a;
  const Vec3<T> e2 = tri.c - tri.a;
  const Vec3<T> pvec = cross(ray.dir, e2);
  T det = dot(e1, pvec);  // = -dot(dir, e1 x e2): positive on the front face
  // det == 0: the ray is parallel to the plane (coplanar rays included): miss.
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  if (detail::culled(cull, det > 0)) return std::nullopt;
  const Vec3<T> tvec = ray.origin - tri.a;
  T u_num = dot(tvec, pvec);
  const Vec3<T> qvec = cross(tvec, e1);
  T v_num = dot(ray.dir, qvec);
  T t_num = dot(e2, qvec);
  // Make det positive so the closed tests 0 <= u, 0 <= v, u + v <= 1 read as comparisons of the
  // numerators with det (negation is exact, so this is the same test as dividing first).
  if (det < 0) {
    det = -det;
    u_num = -u_num;
    v_num = -v_num;
    t_num = -t_num;
  }
  if (!(u_num >= 0 && v_num >= 0 && u_num + v_num <= det)) return std::nullopt;
  // Deferred range filter (as in watertight_finish); in_range() on the returned t decides.
  if (t_num < det * ray.tmin || t_num > det * ray.tmax) return std::nullopt;
  const T t = t_num / det;
  if (!in_range(ray, t)) return std::nullopt;
  const T u = u_num / det;
  const T v = v_num / det;
  return detail::valid_hit(ray, tri,
                           std::make_optional(TriangleHit<T>{positive_zero(t), positive_zero(1 - u - v),
                                                             positive_zero(u), positive_zero(v)}));
}

namespace detail {

// The ray-only part of the watertight test: the permutation kx, ky, kz and the shear Sx, Sy, Sz.
// A traversal that tests many triangles per ray may compute it once per ray (as Embree's ray
// precalculation does) and call watertight_sheared for each triangle.
template <class T>
struct WatertightShear {
  std::size_t kx, ky, kz;
  T Sx, Sy, Sz;
};

template <class T>
[[nodiscard]] WatertightShear<T> watertight_shear(const Vec3<T>& d) noexcept {
  const std::size_t kz = dominant_axis(d);  // largest |d| component: the shear never divides by 0
  std::size_t kx = (kz + 1) % 3;
  std::size_t ky = (kx + 1) % 3;
  if (d[kz] < 0) std::swap(kx, ky);  // a mirror (dir[kz] < 0) would flip the winding: undo it
  return {kx, ky, kz, d[kx] / d[kz], d[ky] / d[kz], T(1) / d[kz]};
}

// The per-triangle part, for a shear computed from ray.dir.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> watertight_sheared(const Ray<T>& ray, const WatertightShear<T>& shear,
                                                               const Triangle<T>& tri, Cull cull) noexcept {
  const std::size_t kx = shear.kx, ky = shear.ky, kz = shear.kz;
  const T Sx = shear.Sx, Sy = shear.Sy, Sz = shear.Sz;
  // The vertices relative to the origin as arrays: the permuted components are indexed loads,
  // where Vec3::operator[] with run-time indices compiles to compare-and-branch chains.
  const auto relative = [&ray](const Vec3<T>& p) {
    return std::array<T, 3>{p.x - ray.origin.x, p.y - ray.origin.y, p.z - ray.origin.z};
  };
  const std::array<T, 3> A = relative(tri.a), B = relative(tri.b), C = relative(tri.c);
  // Shear so the ray becomes the +z axis through (0, 0): its hit is decided in the xy plane.
  const T Ax = A[kx] - Sx * A[kz], Ay = A[ky] - Sy * A[kz];
  const T Bx = B[kx] - Sx * B[kz], By = B[ky] - Sy * B[kz];
  const T Cx = C[kx] - Sx * C[kz], Cy = C[ky] - Sy * C[kz];
  // Edge functions: twice the signed areas of the sheared triangles (o,b,c), (o,c,a), (o,a,b).
  const T U = Cx * By - Cy * Bx;
  const T V = Ax * Cy - Ay * Cx;
  const T W = Bx * Ay - By * Ax;
  const T Az = Sz * A[kz], Bz = Sz * B[kz], Cz = Sz * C[kz];
  if (U == 0 || V == 0 || W == 0) {
    // A zero may be the rounding of a tiny nonzero determinant (the products rounded to the
    // same value, or underflowed); recompute all three wider so the signs used together come
    // from one precision. A nonzero result in either precision has the true sign of the
    // determinant of the rounded sheared coordinates (rounding is monotone), and a zero is
    // accepted as on the edge, so a neighbour that did not fall back still agrees.
    using Wide = wider_t<T>;
    const Wide wAx = Ax, wAy = Ay, wBx = Bx, wBy = By, wCx = Cx, wCy = Cy;
    return valid_hit(ray, tri,
                     watertight_finish<T, Wide>(ray, cull, wCx * wBy - wCy * wBx, wAx * wCy - wAy * wCx,
                                                wBx * wAy - wBy * wAx, Az, Bz, Cz));
  }
  return valid_hit(ray, tri, watertight_finish<T, T>(ray, cull, U, V, W, Az, Bz, Cz));
}

}  // namespace detail

// Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013. The ray is
// mapped to the +z axis by a permutation and a shear (kz = dominant axis of |dir|, kx, ky the
// next two, swapped when dir[kz] < 0 so the winding survives the mirror); the vertices relative
// to the origin are sheared the same way, and the 2-D edge functions U, V, W of the sheared
// triangle about the origin decide the hit. Every ray-dependent quantity of a vertex depends on
// that vertex only, so neighbours sharing an edge see bit-identical sheared vertices and exactly
// opposite edge functions: no ray through a shared edge or vertex slips between triangles.
// When an edge function is exactly zero the three are recomputed in wider_t<T> (the paper's
// double fallback), so "on the edge" is decided from more than the product roundings.
// t = T/det, b0 = U/det, b1 = V/det, b2 = W/det, each its own ratio.
// Error (float / double): t median 0.58 / 0.58 ulp, worst 8.5 / 6.1 ulp (test), 11.5 / 8.9
// (scan); barycentrics absolute worst 1.5e-5 / 2.1e-14 (test), 2.0e-5 / 4.3e-14 (scan);
// |sum - 1| worst 1.5e-7 / 2.8e-16. Asserted: t <= 16 ulp, barycentrics <= 3e-5 / 6e-14,
// |sum - 1| <= 2.4e-7 / 4.5e-16.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      watertight_t,
                                                      Cull cull = Cull::none) noexcept {
  // is_valid(ray) and is_hittable(tri) are checked only for a hit about to be returned (see
  // detail::valid_hit).
  return detail::watertight_sheared(ray, detail::watertight_shear(ray.dir), tri, cull);
}

// The seed's method: intersect the plane of the triangle (plane_from_points and the naive
// t = -(n.p + D)/(n.d) of plane.hpp), take the point x = p + t d, and accept it iff its three
// area-ratio barycentric coordinates (barycentric.hpp, dominant projection) are all >= 0.
// Not watertight: neighbours intersect their own planes, so they test different points x.
// t carries the rounding of the computed normal and of n.p + D (plane.hpp); the barycentrics
// add that of x = p + t d and of the area ratios (barycentric.hpp).
// Error (float / double): t median 0.63 / 0.62 ulp, worst 8.7 / 10.4 ulp (test), 17.5 / 27.8
// (scan); barycentrics absolute worst 2.0e-5 / 2.6e-14 (test), 4.8e-5 / 7.3e-14 (scan);
// |sum - 1| worst 1.3e-7 / 2.5e-16 (test). Asserted: t <= 40 ulp, barycentrics <= 7e-5 / 1e-13,
// |sum - 1| <= 2.4e-7 / 4.5e-16.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      projected_t,
                                                      Cull cull = Cull::none) noexcept {
  // intersect(ray, plane, naive) rejects invalid rays; is_hittable(tri) is checked only for a
  // hit about to be returned (see detail::valid_hit).
  const Plane<T> plane = plane_from_points(tri.a, tri.b, tri.c);
  const std::optional<PlaneHit<T>> plane_hit = intersect(ray, plane, naive);
  if (!plane_hit) return std::nullopt;  // parallel or coplanar (n.d == 0), or t out of range
  // The plane's denominator n.d is nonzero here; its sign is the facing (n.d < 0: front).
  if (detail::culled(cull, dot(plane.normal, ray.dir) < 0)) return std::nullopt;
  const Vec3<T> x = point_at(ray, plane_hit->t);
  // The projection of the plane normal: the same one barycentric(x, a, b, c) would choose.
  const detail::ProjectedAreas<T> areas = detail::projected_areas_in(
      DominantProjection::of_normal(plane.normal), x, tri.a, tri.b, tri.c);
  // Inside (closed) iff every sub-area has the sign of the whole or is zero, the seed's
  // "alpha, beta, gamma >= 0"; a zero whole (degenerate projection) and NaN miss.
  const bool inside =
      (areas.whole > 0 && areas.alpha >= 0 && areas.beta >= 0 && areas.gamma >= 0) ||
      (areas.whole < 0 && areas.alpha <= 0 && areas.beta <= 0 && areas.gamma <= 0);
  if (!inside) return std::nullopt;
  // Normalised by the sum of the sub-areas, not by the whole: exactly they are equal, but on a
  // sliver the rounded sub-areas of x need not add up to the rounded whole (fuzz_triangle found
  // sums off by 1e-3), while dividing by their own sum gives coordinates >= 0 that sum to 1
  // within 4 ulp. Summed as alpha + (beta + gamma), which the reversal (a, c, b) maps to its
  // exact negation, so that reversal stays bit-identical. Sub-areas that overflow (coordinates
  // beyond sqrt(max)) give no finite coordinates: a miss.
  const T sum = areas.alpha + (areas.beta + areas.gamma);
  const T b0 = areas.alpha / sum, b1 = areas.beta / sum, b2 = areas.gamma / sum;
  if (!(std::isfinite(b0) && std::isfinite(b1) && std::isfinite(b2))) return std::nullopt;
  return detail::valid_hit(
      ray, tri,
      std::make_optional(TriangleHit<T>{plane_hit->t, positive_zero(b0), positive_zero(b1),
                                        positive_zero(b2)}));
}

// The default method is watertight.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      Cull cull = Cull::none) noexcept {
  return intersect(ray, tri, watertight, cull);
}

// Interpolated shading at a hit: hit.b0 v0 + hit.b1 v1 + hit.b2 v2 (v0 at a, v1 at b, v2 at c).
template <class T, class A>
[[nodiscard]] constexpr auto interpolate(const TriangleHit<T>& hit, const A& v0, const A& v1,
                                         const A& v2) noexcept(noexcept(interpolate(
    std::array<T, 3>{hit.b0, hit.b1, hit.b2}, v0, v1, v2))) {
  return interpolate(std::array<T, 3>{hit.b0, hit.b1, hit.b2}, v0, v1, v2);
}

// ==== The exact methods ========================================================================
//
// classify, intersect(..., exact) and intersect(..., exact_half_open) decide every hit from the
// exact signs of polynomials in the input coordinates (raykit/exact/: a floating-point filter
// with a proven error bound, expansion arithmetic (Shewchuk 1997) only when the filter cannot
// decide). Float inputs are first widened to double, exactly, so float and double share one
// code path. The decisions are exact for all finite inputs (sign.hpp's stages); t and the
// barycentrics are as accurate as stated below for all finite inputs (their polynomials are
// evaluated as ScaledDoubleDoubles, exact_arithmetic::scaled_value_of).
//
// The quantities, for a ray o + t d and the triangle a, b, c (n = (b - a) x (c - a)):
//   U = d·((b - o) x (c - o)),  V = d·((c - o) x (a - o)),  W = d·((a - o) x (b - o)),
//   the edge functions (Plücker form: U is the side of edge bc the ray line passes, and the
//   weight of a), with U + V + W = n·d identically; and the plane parameter
//   t* = n·(a - o) / (n·d).
//
// exact: the ray meets the closed triangle iff some t in [tmin, tmax] has o + t d in it, i.e.
// what CGAL's do_intersect says with an exact kernel for Ray_3 (tmin = 0, tmax = inf), Segment_3
// (finite bounds) or Line_3 (infinite both ways). Three cases:
//   - U, V, W not all zero: a hit iff their signs are not mixed (all >= 0 or all <= 0) and
//     t* lies in [tmin, tmax] (exact comparisons; then n·d != 0 because same-signed terms
//     cannot cancel). Mixed signs are rejected before any t work.
//   - U = V = W = 0: happens exactly when the triangle is degenerate (n = 0: collinear or
//     coincident vertices; a miss) or the ray lies in the triangle's plane (coplanar). Proof of
//     "only then": U = V = W = 0 with n != 0 gives n·d = 0, a ray parallel to the plane; off the
//     plane it could meet no edge line, so U = 0 would need d parallel to c - b, and likewise to
//     a - c and b - a: impossible for n != 0. So the zero-area test runs only here, where it
//     costs nothing on the common path, and a parallel ray off the plane is always rejected by
//     mixed signs (U + V + W = 0 with not all zero).
//   - Coplanar: a 2-D problem in the projection that drops an axis k with n[k] != 0 (the
//     largest, decided exactly). Each edge function along the ray is E(t) = alpha + t beta
//     (alpha, beta of degree 2), the closed triangle is {orientation * E_e(t) >= 0 for e = 0, 1,
//     2}, and the parameter interval [tmin, tmax] is clipped by each edge bound -alpha/beta,
//     compared exactly (degree-4 signs); a hit iff the clipped interval is non-empty
//     (coplanar_clip). The hit is its smallest point.
// Culling (Cull, above) reads the facing from the exact sign of n·d. A coplanar hit has no
// facing and is never culled.
// Degenerate triangles (exact zero area, so also those collinear triangles whose float normal
// is not zero and that the fast methods would accept) never hit, nor do non-finite vertices.
//
// t and barycentrics. Non-coplanar hits: t = n·(a - o) / (n·d) and b0 = U / (n·d),
// b1 = V / (n·d), b2 = W / (n·d): U, V, W and n·(a - o) evaluated by scaled_value_of to a
// relative error of 2^-30 (float T) or 2^-60 (double T) at any magnitude (a subnormal direction
// component makes them smaller than double's normal range; a ScaledDoubleDouble keeps their
// relative precision), n·d as U + V + W, and each quotient rounded once to T (divide_rounded,
// or one double division for float; rounded_quotient): within 1 ulp
// of the correctly rounded exact value (in practice nearly always correctly rounded). An
// exactly zero edge function gives an exactly zero barycentric. t is then clamped into
// [tmin, tmax] (the decision is exact; clamping removes only rounding) and, should the exact t
// exceed the range of T (float only, for rays nearly parallel to the plane), it is returned as
// +-numeric_limits<T>::max().
// Coplanar hits: t is tmin exactly when the ray starts inside the triangle, otherwise the edge
// bound -alpha/beta of the entering edge (the exact rational, evaluated and rounded the same
// way: within 1 ulp of its correctly rounded value). The barycentrics are those of that exact
// point, as exact rationals rounded the same way: E_f(t) / n[k] for each edge f (the weight of
// the vertex opposite f); exactly 0 for the entering edge, so a ray entering through a vertex
// gets the unit vector.
//
// exact_half_open: simulation of simplicity (Edelsbrunner & Mücke, "Simulation of Simplicity",
// ACM TOG 9(1), 1990). Every decision is made for the symbolically perturbed ray
//     o' = o + (eps, eps^2, eps^4),    d' = d + (eps^8, eps^16, eps^32),
// for an infinitesimal eps > 0, i.e. for a ray in general position. The perturbation depends on
// the ray and the world axes only (never on a triangle or its vertex order), so all triangles
// of a mesh are tested against one and the same perturbed ray: a ray through a shared edge or
// vertex of an edge-manifold mesh (bit-identical shared vertices) crosses the surface there
// exactly once, through exactly one of the triangles around that point, and the number of hits
// along a ray has the parity of the (perturbed) endpoints' inside/outside status. That is what
// "every surface point is owned once" means here: each point of a closed surface belongs to
// exactly one of the triangles around it, as seen from a given ray.
// The perturbed edge function of edge (p, q) (with P = p - o, Q = q - o, E = q - p) is
// U'(eps) = d'·((p - o') x (q - o')) = d·(P x Q) + eps (d x E)_x + eps^2 (d x E)_y
//     + eps^4 (d x E)_z + eps^8 (P x Q)_x - eps^10 E_z + eps^12 E_y + eps^16 (P x Q)_y
//     + eps^17 E_z - eps^20 E_x + eps^32 (P x Q)_z - eps^33 E_y + eps^34 E_x
// (from (P - do) x (Q - do) = P x Q + E x do with do = o' - o, and dd = d' - d: every term has
// its own exponent). Its sign is that of the first nonzero coefficient; an edge with p != q
// always has one (E_z, E_y or E_x by eps^20), and the reversed edge (q, p), as the neighbour
// across it sees it, has every coefficient exactly negated. The hit rule is then the closed
// rule applied to the perturbed signs, which are never zero: a hit iff U', V', W' have one sign
// and t' = n·(a - o') / (n·d') lies in [tmin, tmax], with
//     n·(a - o') - t n·d' = [n·(a - o) - t n·d] - eps n_x - eps^2 n_y - eps^4 n_z
//                            - eps^8 t n_x - ...
// (t = tmin or tmax; the sign is that of the first nonzero of the bracket, -n_x, -n_y, -n_z) and
// n·d' = n·d + eps^8 n_x + eps^16 n_y + eps^32 n_z = U' + V' + W'. Only exact zeros are resolved
// by further coefficients, so when no exact sign is zero (the common case) exact_half_open
// costs what exact costs and answers the same. Consequences (proved here, checked by
// triangle_test):
//   - A ray lying in the triangle's plane never hits, whatever its bounds: its leading
//     perturbed coefficients are (d x E_e)·(eps, eps^2, eps^4) = kappa_e n·(eps, eps^2, eps^4)
//     with d x E_e = kappa_e n and kappa_0 + kappa_1 + kappa_2 = 0, so its signs are mixed
//     (geometrically: the perturbed crossing point runs off to infinity, outside). A ray
//     parallel to the plane off it is mixed already. Since this holds for every triangle, the
//     parity along such rays stays right: they simply cross the mesh elsewhere.
//   - A degenerate triangle never hits: U' + V' + W' = n·d' = 0 forces mixed signs, and a
//     repeated vertex gives an identically zero U'.
//   - Every hit therefore has n·d != 0, and is an exact hit (the exact signs are the perturbed
//     ones or zero, t* in [tmin, tmax] closed) with the same t = t* and barycentrics as exact
//     (so an edge or vertex hit has exactly zero weights there). Conversely every exact hit with
//     U, V, W nonzero and tmin < t* < tmax is an exact_half_open hit.
//   - At t* = tmin (a ray starting on the surface) the perturbed start point o' + tmin d' is off
//     the plane, on the side of sign(n_x), else sign(n_y), else sign(n_z): the same point for
//     every direction, so from a surface point the parity of hits is the same in all directions.
//   - Only the origin's shift (eps, eps^2, eps^4) can change a result: an edge sign reaches
//     eps^8 only when U = 0 and d x E = 0, i.e. the ray is parallel to that edge in a common
//     plane, hence parallel to the triangle's plane, and such rays always miss; the range test
//     is decided by -n_x, -n_y, -n_z. The direction's shift only makes every perturbed sign
//     nonzero (so perturbed_edge_sign is a true sign for any use).
//   - tmin == tmax: the perturbed segment is a point off the plane: never a hit.
//   - Reversing the direction perturbs a different ray (d' = -d + dd), so a ray and its
//     reverse may pick different owners of an edge point; each of them is consistent.
// Culling reads the facing from the sign of n·d (nonzero for every hit).

// Where a ray meets a triangle (classify): the first point of the intersection within
// [tmin, tmax] lies in the interior, on an edge (not a vertex), or on a vertex; coplanar: the
// ray lies in the triangle's plane and meets the closed triangle; miss: otherwise, for an
// invalid ray, a non-finite vertex or a degenerate (zero-area, exactly) triangle.
enum class TriangleRelation { miss, interior, edge, vertex, coplanar };

namespace detail {

// The inputs of an exact test, widened exactly to double (float -> double is exact).
struct ExactInput {
  Vec3<double> o, d, a, b, c;
  double tmin, tmax;
};

template <class T>
[[nodiscard]] ExactInput widen_exactly(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  return {convert<double>(ray.origin), convert<double>(ray.dir), convert<double>(tri.a),
          convert<double>(tri.b),      convert<double>(tri.c), ray.tmin,
          ray.tmax};
}

// The cheap rejections the exact methods start with: an invalid ray, a non-finite vertex, or
// bounds that hold no finite t (tmin = +inf or tmax = -inf, which is_valid accepts). Zero area
// is decided exactly later, and only when U = V = W = 0 (see above).
template <class T>
[[nodiscard]] bool exactly_testable(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  return is_valid(ray) && is_finite(tri.a) && is_finite(tri.b) && is_finite(tri.c) &&
         ray.tmin != infinity<T> && ray.tmax != -infinity<T>;
}

// Signs of the edge functions that cannot all be right for one side: some < 0 and some > 0.
[[nodiscard]] constexpr bool mixed_signs(int u, int v, int w) noexcept {
  return (u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0);
}

// sign(x - y) of two doubles: exact.
[[nodiscard]] constexpr int compare(double x, double y) noexcept { return (x > y) - (x < y); }

// (u x v)[axis], for vectors of any number type (double, or the exact types of sign_of).
template <class U, class V>
[[nodiscard]] constexpr auto cross_component(const Vec3<U>& u, const Vec3<V>& v,
                                             std::size_t axis) noexcept {
  const std::size_t i = (axis + 1) % 3, j = (axis + 2) % 3;
  return u[i] * v[j] - u[j] * v[i];
}

// The polynomials whose values become t and the barycentrics, each written once.
// n·(a - o): the numerator of t* = n·(a - o) / (n·d).
inline constexpr auto plane_numerator = [](const auto& a, const auto& b, const auto& c,
                                           const auto& o) {
  return dot(cross(b - a, c - a), a - o);
};
// d·((p - o) x (q - o)): the edge function of edge pq (U for bc, V for ca, W for ab),
// evaluated as d·((p - o) x (q - p)), the same polynomial ((p - o) x (p - o) = 0). For a small
// triangle far from the origin the two long vectors p - o and q - o are nearly parallel and
// their cross product cancels, so a floating-point evaluation carries an error of order
// u |d| |p - o|^2 against a value of order |d| |p - o| |q - p|; with the short edge q - p (exact
// for float inputs) the error is of the order of the value's own scale, and the Filtered stage
// of value_of meets float's tolerance instead of falling through to double-double.
inline constexpr auto edge_function = [](const auto& o, const auto& d, const auto& p,
                                         const auto& q) { return dot(d, cross(p - o, q - p)); };

// value_of's relative tolerance: far below half an ulp of T, so that the rounded quotient of two
// such values is within 1 ulp of the correctly rounded one (rounded_quotient).
template <class T>
inline constexpr double value_tolerance = std::is_same_v<T, float> ? 0x1p-30 : 0x1p-60;

using exact_arithmetic::DoubleDouble;
using exact_arithmetic::ScaledDoubleDouble;

// numerator / denominator rounded to T, for operands within relative error value_tolerance<T>
// of exact values N and D (scaled_value_of: any magnitude): within 1 ulp of the correctly
// rounded N / D. Double: divide_rounded<double> (within 1 ulp of the correctly rounded quotient
// of its operands, which are within 2^-59 of N / D, relatively: less than half an ulp, so at
// most one rounding boundary of double lies in between). Float, both exponents 0 and both his
// normal (always so for float inputs, whose polynomials stay far inside double's range): one
// double division suffices and is five times cheaper than divide_rounded<float>:
// n = fl(hi + lo) and d likewise are within 2^-30 + 2^-53 of N and D, q = fl(n / d) within
// 2^-28.9 of N / D (a q below double's normal range is below float's range too), and float's
// rounding boundaries are at least 2^-25 |N / D| apart, so float(q) is RN(N / D) or a
// neighbour. Otherwise divide_rounded<float>. Overflow gives +-inf (returned_parameter turns it
// into +-max), underflow a subnormal or 0.
template <class T>
[[nodiscard]] T rounded_quotient(const ScaledDoubleDouble& numerator,
                                 const ScaledDoubleDouble& denominator) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    const DoubleDouble& n = numerator.significand;
    const DoubleDouble& d = denominator.significand;
    if (numerator.exponent == 0 && denominator.exponent == 0 &&
        (n.hi == 0 || std::abs(n.hi) >= 0x1p-1022) && std::abs(d.hi) >= 0x1p-1022) {
      return static_cast<float>((n.hi + n.lo) / (d.hi + d.lo));
    }
  }
  return exact_arithmetic::divide_rounded<T>(numerator, denominator);
}

// The returned t: clamped into [tmin, tmax] (the decision was exact, so this removes only
// rounding), kept finite (an exact t beyond the range of T becomes +-max), never -0.
template <class T>
[[nodiscard]] T returned_parameter(T t, const ExactInput& in) noexcept {
  t = std::min(std::max(t, static_cast<T>(in.tmin)), static_cast<T>(in.tmax));
  if (std::isinf(t)) t = std::copysign(std::numeric_limits<T>::max(), t);
  return positive_zero(t);
}

// t* in [tmin, tmax], exactly, given den_sign = sign(n·d) != 0: sign(t* - t) is
// sign(n·(a - o) - t n·d) * den_sign (plane_parameter_compare). Infinite bounds need no test
// (exactly_testable already rejected tmin = +inf and tmax = -inf).
[[nodiscard]] inline bool plane_parameter_in_range(const ExactInput& in, int den_sign) noexcept {
  using exact_arithmetic::plane_parameter_compare;
  if (in.tmin != -infinity<double> &&
      den_sign * plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, in.tmin) < 0)
    return false;
  if (in.tmax != infinity<double> &&
      den_sign * plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, in.tmax) > 0)
    return false;
  return true;
}

// The edges of a triangle in the order of U, V, W: edge e is opposite vertex e (bc, ca, ab).
struct TriangleEdges {
  std::array<const Vec3<double>*, 3> from, to;
  explicit TriangleEdges(const ExactInput& in) noexcept
      : from{&in.b, &in.c, &in.a}, to{&in.c, &in.a, &in.b} {}
};

// The edge functions of a coplanar ray in the projection that drops axis k (n[k] != 0): for
// edge (p, q), E(t) = ((q - p) x (o + t d - p))[k] = alpha + t beta with
// alpha = ((q - p) x (o - p))[k] and beta = ((q - p) x d)[k], both of degree 2. Inside the
// closed triangle: orientation * E_e(t) >= 0 for the three edges, orientation = sign(n[k])
// (E_e of the opposite vertex is n[k]).
inline constexpr auto coplanar_alpha = [](const auto& p, const auto& q, const auto& o,
                                          std::size_t k) {
  return cross_component(q - p, o - p, k);
};
inline constexpr auto coplanar_beta = [](const auto& p, const auto& q, const auto& d,
                                         std::size_t k) { return cross_component(q - p, d, k); };
// E(t) = alpha + t beta of edge (p, q).
inline constexpr auto coplanar_edge_at = [](const auto& p, const auto& q, const auto& o,
                                            const auto& d, const auto& t, std::size_t k) {
  return coplanar_alpha(p, q, o, k) + t * coplanar_beta(p, q, d, k);
};
// alpha_f beta_e - alpha_e beta_f for edges e = (pe, qe), f = (pf, qf): beta_e beta_f times
// the difference -alpha_e/beta_e - (-alpha_f/beta_f) of their bounds, and beta_e times E_f at
// the bound of e.
inline constexpr auto coplanar_bound_difference = [](const auto& pe, const auto& qe,
                                                     const auto& pf, const auto& qf,
                                                     const auto& o, const auto& d,
                                                     std::size_t k) {
  return coplanar_alpha(pf, qf, o, k) * coplanar_beta(pe, qe, d, k) -
         coplanar_alpha(pe, qe, o, k) * coplanar_beta(pf, qf, d, k);
};
// n[k] = ((b - a) x (c - a))[k], the projected triangle's doubled signed area.
inline constexpr auto projected_area = [](const auto& a, const auto& b, const auto& c,
                                          std::size_t k) {
  return cross_component(b - a, c - a, k);
};

// A projection polynomial with its axis bound, in the form sign_of and value_of take.
template <class Polynomial>
[[nodiscard]] constexpr auto in_projection(Polynomial polynomial, std::size_t k) noexcept {
  return [polynomial, k](const auto&... inputs) { return polynomial(inputs..., k); };
}

// A coplanar ray's overlap with the triangle, from coplanar_clip.
struct CoplanarEntry {
  bool hit = false;
  int edge = -1;            // the edge whose bound is the smallest t; -1: the smallest t is tmin
  std::size_t dropped = 0;  // the projection's dropped axis k
};

// Clips [tmin, tmax] against the three edges of a coplanar ray (the one helper behind exact and
// classify). Edge e constrains t by orientation * (alpha_e + t beta_e) >= 0: t >= -alpha_e/beta_e
// when orientation * beta_e > 0 (the ray enters through e), t <= -alpha_e/beta_e when it is < 0
// (leaves), and for beta_e = 0 (parallel to e) all t or none, by the sign of alpha_e. The
// bounds are compared exactly: sign(r_e - r_f) = sign(alpha_f beta_e - alpha_e beta_f)
// sign(beta_e) sign(beta_f) (degree 4) and sign(r_e - t) = -sign(alpha_e + t beta_e)
// sign(beta_e). The betas sum to zero and are not all zero (d is a nonzero direction of the
// plane), so there is always an entering and a leaving edge and the smallest t is finite.
[[nodiscard]] inline CoplanarEntry coplanar_clip(const ExactInput& in, std::size_t k,
                                                 int orientation) noexcept {
  using exact_arithmetic::sign_of;
  const TriangleEdges edges(in);
  std::array<int, 3> beta_sign{};
  for (int e = 0; e < 3; ++e) {
    const Vec3<double>& p = *edges.from[e];
    const Vec3<double>& q = *edges.to[e];
    beta_sign[e] = sign_of(in_projection(coplanar_beta, k), p, q, in.d);
    if (beta_sign[e] == 0 &&
        orientation * sign_of(in_projection(coplanar_alpha, k), p, q, in.o) < 0)
      return {};  // parallel to the edge's line, on its outer side
  }
  const auto edge_versus_edge = [&](int e, int f) {  // sign(r_e - r_f)
    return sign_of(in_projection(coplanar_bound_difference, k), *edges.from[e], *edges.to[e],
                   *edges.from[f], *edges.to[f], in.o, in.d) *
           beta_sign[e] * beta_sign[f];
  };
  const auto edge_versus_bound = [&](int e, double t) {  // sign(r_e - t), t finite
    return -sign_of(in_projection(coplanar_edge_at, k), *edges.from[e], *edges.to[e], in.o, in.d,
                    t) *
           beta_sign[e];
  };
  // The largest lower bound (entry) and the smallest upper bound (exit); -1 stands for the
  // ray's own bound. Ties keep tmin, so a ray starting on the entering edge returns t = tmin.
  int entry = -1, exit = -1;
  for (int e = 0; e < 3; ++e) {
    const int side = orientation * beta_sign[e];
    if (side > 0) {
      if (entry == -1 ? in.tmin == -infinity<double> || edge_versus_bound(e, in.tmin) > 0
                      : edge_versus_edge(e, entry) > 0)
        entry = e;
    } else if (side < 0) {
      if (exit == -1 ? in.tmax == infinity<double> || edge_versus_bound(e, in.tmax) < 0
                     : edge_versus_edge(e, exit) < 0)
        exit = e;
    }
  }
  bool hit;
  if (entry == -1 && exit == -1) hit = true;  // [tmin, tmax] inside the overlap (tmin <= tmax)
  else if (entry == -1)
    hit = in.tmin == -infinity<double> || edge_versus_bound(exit, in.tmin) >= 0;
  else if (exit == -1)
    hit = in.tmax == infinity<double> || edge_versus_bound(entry, in.tmax) <= 0;
  else
    hit = edge_versus_edge(entry, exit) <= 0;
  return {hit, entry, k};
}

// U = V = W = 0: a degenerate triangle (n = 0, decided exactly: a miss) or a coplanar ray, which
// is clipped in the projection dropping the largest exactly nonzero component of n.
[[nodiscard]] inline CoplanarEntry coplanar_overlap(const ExactInput& in) noexcept {
  std::array<int, 3> normal_sign{};
  for (std::size_t k = 0; k < 3; ++k)
    normal_sign[k] = exact_arithmetic::normal_component_sign(in.a, in.b, in.c, k);
  if (normal_sign[0] == 0 && normal_sign[1] == 0 && normal_sign[2] == 0) return {};
  const Vec3<double> approximate = cross(in.b - in.a, in.c - in.a);  // only to pick the axis
  std::size_t dropped = 3;
  for (std::size_t k = 0; k < 3; ++k)
    if (normal_sign[k] != 0 &&
        (dropped == 3 || std::abs(approximate[k]) > std::abs(approximate[dropped])))
      dropped = k;
  return coplanar_clip(in, dropped, normal_sign[dropped]);
}

// The exact decision shared by classify and intersect(..., exact).
struct ExactDecision {
  TriangleRelation relation = TriangleRelation::miss;
  exact_arithmetic::EdgeSigns signs{};
  CoplanarEntry coplanar{};
};

[[nodiscard]] inline ExactDecision decide_exact(const ExactInput& in, Cull cull) noexcept {
  ExactDecision decision;
  decision.signs = exact_arithmetic::ray_triangle_edge_signs(in.o, in.d, in.a, in.b, in.c);
  const int u = decision.signs.u, v = decision.signs.v, w = decision.signs.w;
  if (mixed_signs(u, v, w)) return decision;
  if (u == 0 && v == 0 && w == 0) {
    decision.coplanar = coplanar_overlap(in);
    if (decision.coplanar.hit) decision.relation = TriangleRelation::coplanar;
    return decision;
  }
  const int den_sign = u + v + w > 0 ? 1 : -1;  // the common sign: n·d = U + V + W
  if (culled(cull, den_sign < 0)) return decision;
  if (!plane_parameter_in_range(in, den_sign)) return decision;
  const int zeros = (u == 0) + (v == 0) + (w == 0);
  decision.relation = zeros == 0   ? TriangleRelation::interior
                      : zeros == 1 ? TriangleRelation::edge
                                   : TriangleRelation::vertex;
  return decision;
}

// Whether the semi-static filter's double value X~ of an edge function (ray_triangle_edge_signs:
// |X~ - X| <= error_bound) may stand for scaled_value_of(tolerance, ...) of the exact X: yes
// when the sign is exactly zero (the value is then taken as exact 0, not X~), or when
// error_bound <= (tolerance / 2) |X~|. Proof: then |X| >= |X~| (1 - tolerance / 2), so
// |X~ - X| <= (tolerance / 2) |X~| <= (tolerance / 2) / (1 - tolerance / 2) |X| < tolerance |X|
// (tolerance <= 1). The computed product tolerance / 2 * |X~| is exact wherever the test can
// pass (tolerance is a power of two; a finite bound is at least 43u 2^-900 > 2^-948 by the
// filter's range test, so a passing product is normal; an infinite bound or a NaN never
// passes: the test requires both finite, since inf <= 0.5 tolerance inf would hold for an
// overflowed value and bound). So the double values serve exactly when
// they meet value_of's contract; the bound is about 43u m_d m^2 against |X| of the order of
// m_d m^2, so float's 2^-30 is met unless an edge function is 2^-20 of its operands' scale
// (nearly through an edge), and double's 2^-60 never is. Like signs carry the relative error
// over to n·d = U + V + W (like_signed_sum adds at most 2^-99).
[[nodiscard]] inline bool filtered_edge_value_suffices(int sign, double filtered, double error_bound,
                                                       double tolerance) noexcept {
  if (sign == 0) return true;
  return std::isfinite(filtered) && std::isfinite(error_bound) &&
         error_bound <= 0.5 * tolerance * std::abs(filtered);
}

// t and barycentrics of a hit with n·d != 0 (exact and exact_half_open): U, V, W and n·(a - o)
// by scaled_value_of, n·d as U + V + W (exactly equal as polynomials, and of one sign here, so their
// sum is as accurate as they are: one polynomial evaluation saved). A zero edge sign gives an
// exactly zero barycentric without evaluating anything.
template <class T>
[[nodiscard]] TriangleHit<T> plane_crossing_hit(const ExactInput& in,
                                                const exact_arithmetic::EdgeSigns& signs) noexcept {
  using exact_arithmetic::scaled_value_of;
  constexpr double tolerance = value_tolerance<T>;
  // The filter's own double values, when its bound makes them accurate enough (see
  // filtered_edge_value_suffices): float T on nearly every hit, never double T.
  const bool filtered_suffice = filtered_edge_value_suffices(signs.u, signs.U, signs.error_bound, tolerance) &&
                                filtered_edge_value_suffices(signs.v, signs.V, signs.error_bound, tolerance) &&
                                filtered_edge_value_suffices(signs.w, signs.W, signs.error_bound, tolerance);
  const auto edge_value = [&](int sign, double filtered, const Vec3<double>& p, const Vec3<double>& q) {
    if (sign == 0) return ScaledDoubleDouble{{0, 0}, 0};
    if (filtered_suffice) return ScaledDoubleDouble{{filtered, 0}, 0};
    return scaled_value_of(tolerance, edge_function, in.o, in.d, p, q);
  };
  const ScaledDoubleDouble U = edge_value(signs.u, signs.U, in.b, in.c);
  const ScaledDoubleDouble V = edge_value(signs.v, signs.V, in.c, in.a);
  const ScaledDoubleDouble W = edge_value(signs.w, signs.W, in.a, in.b);
  const ScaledDoubleDouble den = exact_arithmetic::like_signed_sum(U, V, W);
  const ScaledDoubleDouble num = scaled_value_of(tolerance, plane_numerator, in.a, in.b, in.c, in.o);
  return {returned_parameter(rounded_quotient<T>(num, den), in),
          positive_zero(rounded_quotient<T>(U, den)), positive_zero(rounded_quotient<T>(V, den)),
          positive_zero(rounded_quotient<T>(W, den))};
}

// t and barycentrics of a coplanar hit: the smallest point of the overlap, either tmin (entry
// == -1) or the entering edge's bound -alpha_e/beta_e; the weight of the vertex opposite edge f
// is E_f(t) / n[k], i.e. (alpha_f + tmin beta_f) / n[k] or
// (alpha_f beta_e - alpha_e beta_f) / (beta_e n[k]), each an exact rational rounded like t.
template <class T>
[[nodiscard]] TriangleHit<T> coplanar_hit(const ExactInput& in,
                                          const CoplanarEntry& entry) noexcept {
  using exact_arithmetic::scaled_value_of;
  constexpr double tolerance = value_tolerance<T>;
  const std::size_t k = entry.dropped;
  const TriangleEdges edges(in);
  std::array<T, 3> weights{};
  T t;
  if (entry.edge < 0) {
    t = static_cast<T>(in.tmin);
    const ScaledDoubleDouble area = scaled_value_of(tolerance, in_projection(projected_area, k), in.a, in.b,
                                       in.c);
    for (int f = 0; f < 3; ++f)
      weights[f] = rounded_quotient<T>(scaled_value_of(tolerance, in_projection(coplanar_edge_at, k),
                                                *edges.from[f], *edges.to[f], in.o, in.d,
                                                in.tmin),
                                       area);
  } else {
    const int e = entry.edge;
    const Vec3<double>& pe = *edges.from[e];
    const Vec3<double>& qe = *edges.to[e];
    const auto minus_alpha = [k](const auto& p, const auto& q, const auto& o) {
      return -coplanar_alpha(p, q, o, k);
    };
    const auto beta_times_area = [k](const auto& p, const auto& q, const auto& d, const auto& a,
                                     const auto& b, const auto& c) {
      return coplanar_beta(p, q, d, k) * projected_area(a, b, c, k);
    };
    t = rounded_quotient<T>(scaled_value_of(tolerance, minus_alpha, pe, qe, in.o),
                            scaled_value_of(tolerance, in_projection(coplanar_beta, k), pe, qe, in.d));
    const ScaledDoubleDouble denominator =
        scaled_value_of(tolerance, beta_times_area, pe, qe, in.d, in.a, in.b, in.c);
    for (int f = 0; f < 3; ++f) {
      if (f == e) continue;  // on edge e's line: exactly 0
      weights[f] = rounded_quotient<T>(
          scaled_value_of(tolerance, in_projection(coplanar_bound_difference, k), pe, qe,
                   *edges.from[f], *edges.to[f], in.o, in.d),
          denominator);
    }
  }
  return {returned_parameter(t, in), positive_zero(weights[0]), positive_zero(weights[1]),
          positive_zero(weights[2])};
}

// ---- simulation of simplicity (exact_half_open) ----

// The sign of the perturbed edge function U'(eps) of edge (p, q), called when the exact
// d·((p - o) x (q - o)) is zero: the first nonzero coefficient after it, in the order of the
// exponents (see the expansion above). The eps^17 coefficient E_z is skipped (zero whenever it
// would be reached, since -E_z at eps^10 was), and so is everything after eps^20 (E != 0
// decides by then). 0 only for p == q.
[[nodiscard]] inline int perturbed_edge_sign(const ExactInput& in, const Vec3<double>& p,
                                             const Vec3<double>& q) noexcept {
  using exact_arithmetic::sign_of;
  const auto d_cross_edge = [&](std::size_t axis) {  // (d x E)[axis]: eps^1, eps^2, eps^4
    return sign_of([axis](const auto& d, const auto& p_, const auto& q_) {
      return cross_component(d, q_ - p_, axis);
    }, in.d, p, q);
  };
  const auto moment = [&](std::size_t axis) {  // ((p - o) x (q - o))[axis]: eps^8, eps^16
    return sign_of([axis](const auto& o, const auto& p_, const auto& q_) {
      return cross_component(p_ - o, q_ - o, axis);
    }, in.o, p, q);
  };
  for (std::size_t axis = 0; axis < 3; ++axis)
    if (const int s = d_cross_edge(axis)) return s;
  if (const int s = moment(0)) return s;
  if (const int s = compare(p.z, q.z)) return s;  // eps^10: -E_z
  if (const int s = compare(q.y, p.y)) return s;  // eps^12: +E_y
  if (const int s = moment(1)) return s;           // eps^16
  return compare(p.x, q.x);                        // eps^20: -E_x
}

// The perturbed range test: as plane_parameter_in_range, but a zero comparison (t* == tmin or
// tmax exactly) is decided by the next coefficients -n_x, -n_y, -n_z of n·(a - o') - t n·d'.
// den_sign = sign(n·d') = the common sign of the perturbed edge functions.
[[nodiscard]] inline bool perturbed_plane_parameter_in_range(const ExactInput& in,
                                                             int den_sign) noexcept {
  using exact_arithmetic::plane_parameter_compare;
  const auto perturbed = [&](int exact_sign) {
    if (exact_sign != 0) return exact_sign;
    for (std::size_t k = 0; k < 3; ++k)
      if (const int s = exact_arithmetic::normal_component_sign(in.a, in.b, in.c, k)) return -s;
    return 0;  // n = 0: unreachable, the perturbed edge signs of a degenerate triangle are mixed
  };
  if (in.tmin != -infinity<double> &&
      den_sign * perturbed(plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, in.tmin)) <= 0)
    return false;
  if (in.tmax != infinity<double> &&
      den_sign * perturbed(plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, in.tmax)) >= 0)
    return false;
  return true;
}

}  // namespace detail

// Where the ray first meets the triangle within [tmin, tmax], decided exactly (see
// TriangleRelation and the section comment). No culling.
template <class T>
[[nodiscard]] TriangleRelation classify(const Ray<T>& ray, const Triangle<T>& tri) noexcept {
  if (!detail::exactly_testable(ray, tri)) return TriangleRelation::miss;
  return detail::decide_exact(detail::widen_exactly(ray, tri), Cull::none).relation;
}

// Exact: a hit iff the ray (segment, line) meets the closed triangle within [tmin, tmax], as
// CGAL's exact do_intersect would say; coplanar overlaps included (t = their smallest point).
// t and barycentrics within 1 ulp of the correctly rounded exact values (section comment).
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      exact_t, Cull cull = Cull::none) noexcept {
  if (!detail::exactly_testable(ray, tri)) return std::nullopt;
  const detail::ExactInput in = detail::widen_exactly(ray, tri);
  const detail::ExactDecision decision = detail::decide_exact(in, cull);
  switch (decision.relation) {
    case TriangleRelation::miss:
      return std::nullopt;
    case TriangleRelation::coplanar:
      return detail::coplanar_hit<T>(in, decision.coplanar);
    default:
      return detail::plane_crossing_hit<T>(in, decision.signs);
  }
}

// Exact under simulation of simplicity: every point of a closed edge-manifold surface is owned
// by exactly one triangle for a given ray (section comment). Hits are a subset of exact's, with
// the same t and barycentrics; coplanar rays never hit.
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
  if (!detail::perturbed_plane_parameter_in_range(in, u)) return std::nullopt;
  return detail::plane_crossing_hit<T>(in, signs);
}

// ---- leaving a hit: spawn_ray, spawn_ray_to ----
//
// The idea of pbrt-v4's OffsetRayOrigin (Pharr, Jakob & Humphreys, "Physically Based Rendering",
// 4th ed., section 6.8.6): compute the hit point p^ = b0 a + b1 b + b2 c in T with a proven
// per-component error bound, move it off the triangle's plane by more than that bound, to the
// side the new ray goes, then one ulp further. Decided here exactly: the side is the exact sign
// of n·direction (or of the target's orient3d), and the origin is provably strictly on that side
// of the exact plane of a, b, c; a ray that starts strictly on one side and does not turn toward
// the plane can never meet it, so exact and exact_half_open never re-hit the triangle it left.
//
// The bound (u = epsilon/2 of T, gamma_n = n u / (1 - n u), denorm = the smallest subnormal):
// let S = b0 + b1 + b2 and q = sum (b_i / S) v_i, a point of the plane (an affine combination
// of the vertices). With M_x = sum |b_i| |v_i,x|:
//   |p^_x - sum b_i v_i,x| <= gamma_3 M_x + 2 denorm   (three products, two sums; Higham 2002,
//                                                       eq. 3.5, plus the products' underflow)
//   |sum b_i v_i,x - q_x| = |1 - 1/S| |sum b_i v_i,x| <= (|S - 1| / S) M_x,
// and, with S^ = fl((b0 + b1) + b2) and B^ = fl((|b0| + |b1|) + |b2|), |S^ - S| <= gamma_2 B
// <= 2.0001 u B^ < D = 4 u B^, so S >= S^ - D > 0 and |S - 1| <= |S^ - 1| + D. Hence
//   |p^_x - q_x| <= err_x = (4u + (|S^ - 1| + D) / (S^ - D)) M^_x + 5 denorm,
// computed in T as R = 4u + ((|S^ - 1| + D) / (S^ - D)) (1 + 16u), err_x = R M^_x + 5 denorm
// (every operation rounded; M^_x = fl(sum |b_i| |v_i,x|) >= M_x (1 - gamma_3)): the factor
// 1 + 16u outweighs the rounding of the ratio, of the sum with 4u, of M^_x and of the product
// (about 6u relative in all), 4u outweighs gamma_3 with u M_x to spare for the final sum, and
// 5 denorm the products' underflow. Then
// |n·(p^ - q)| <= sum |n_x| err_x. The origin moves each coordinate by err_x in the direction
// side * sign(n_x) (exact signs; a zero component of n does not move) and then one ulp further
// (nextafter): rounding p^_x + offset_x to nearest and stepping once more lands strictly beyond
// the exact p^_x + offset_x, so side * n·(origin - p^) > sum |n_x| err_x >= |n·(p^ - q)|: the
// origin is strictly on `side`. The displacement across the plane is the same
// dot(|n^|, err) as pbrt's offset along the unit normal n^, but it needs only the exact signs of
// n's components, not the computed normal, whose direction is unreliable for slivers.
// Which hits: any finite barycentrics with S^ > D, i.e. nonnegative up to rounding (others get
// an origin but no guarantee). Every raykit
// triangle method (exact, exact_half_open, watertight, moller_trumbore, projected) returns such
// hits, so the bound covers them all; the point is then off the plane by more than its error,
// whatever the method's barycentric error (which only moves p^ within the plane). For the exact
// methods (barycentrics within 1 ulp, |S^ - 1| within a few u) err_x is about 10 u M_x: the
// origin is a few ulp of the coordinates away from p^.
// A degenerate triangle (n = 0 exactly) has no plane: the origin is p^ itself.

namespace detail {

// pbrt's ShadowEpsilon: spawn_ray_to stops at 1 - shadow_epsilon, short of the target.
template <class T>
inline constexpr T shadow_epsilon = T(1e-4);

// The spawned origin: the hit point, offset strictly to `side` (+1: where n points) of the plane.
template <class T>
[[nodiscard]] Vec3<T> offset_hit_point(const Triangle<T>& tri, const TriangleHit<T>& hit,
                                       int side) noexcept {
  const Vec3<T> p = hit.b0 * tri.a + hit.b1 * tri.b + hit.b2 * tri.c;
  const Vec3<double> a = convert<double>(tri.a), b = convert<double>(tri.b),
                     c = convert<double>(tri.c);
  constexpr T u = std::numeric_limits<T>::epsilon() / 2;
  const T sum = (hit.b0 + hit.b1) + hit.b2;
  const T abs_sum = (std::abs(hit.b0) + std::abs(hit.b1)) + std::abs(hit.b2);
  const T sum_error = 4 * u * abs_sum;  // D
  const T relative = 4 * u + (std::abs(sum - 1) + sum_error) / (sum - sum_error) * (1 + 16 * u);
  const Vec3<T> magnitude = std::abs(hit.b0) * abs(tri.a) + std::abs(hit.b1) * abs(tri.b) +
                            std::abs(hit.b2) * abs(tri.c);
  const T underflow = 5 * std::numeric_limits<T>::denorm_min();
  std::array<T, 3> origin{p.x, p.y, p.z};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const int direction = side * exact_arithmetic::normal_component_sign(a, b, c, axis);
    if (direction == 0) continue;
    const T error = relative * magnitude[axis] + underflow;
    const T moved = origin[axis] + (direction > 0 ? error : -error);
    origin[axis] = std::nextafter(moved, direction > 0 ? infinity<T> : -infinity<T>);
  }
  return {origin[0], origin[1], origin[2]};
}

}  // namespace detail

// A ray leaving the hit point of `tri` in `direction`: origin offset to the side of the plane
// that `direction` points to (either side when it is parallel), tmin = 0, tmax = inf. See the
// section comment for the bound; `hit` may come from any raykit triangle method.
template <class T>
[[nodiscard]] Ray<T> spawn_ray(const Triangle<T>& tri, const TriangleHit<T>& hit,
                               const Vec3<T>& direction) noexcept {
  const int side = exact_arithmetic::normal_dot_sign(
      convert<double>(tri.a), convert<double>(tri.b), convert<double>(tri.c),
      convert<double>(direction));
  return Ray<T>{detail::offset_hit_point(tri, hit, side != 0 ? side : 1), direction};
}

// A ray from the hit point toward `target` (a shadow ray, as pbrt's SpawnRayTo): the origin is
// offset to the target's side of the plane (orient3d, exact), dir = target - origin and
// tmax = 1 - 1e-4, so the ray stops short of the target. It cannot re-hit the triangle when the
// rounded dir does not point back toward the plane, which holds unless the target is within the
// rounding of target - origin of the plane.
template <class T>
[[nodiscard]] Ray<T> spawn_ray_to(const Triangle<T>& tri, const TriangleHit<T>& hit,
                                  const Vec3<T>& target) noexcept {
  const int side = exact_arithmetic::orient3d(convert<double>(tri.a), convert<double>(tri.b),
                                              convert<double>(tri.c), convert<double>(target));
  const Vec3<T> origin = detail::offset_hit_point(tri, hit, side != 0 ? side : 1);
  return Ray<T>{origin, target - origin, T(0), T(1) - detail::shadow_epsilon<T>};
}

}  // namespace raykit
