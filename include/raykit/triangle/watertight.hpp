// raykit — Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013.
//
//   intersect(ray, tri, raykit::watertight [, cull])      (the default method, triangle.hpp)
//
// The ray is mapped to the +z axis by a permutation and a shear (kz = dominant axis of |dir|,
// kx, ky the next two, swapped when dir[kz] < 0 so the winding survives the mirror); the
// vertices relative to the origin are sheared the same way, and the 2-D edge functions U, V, W
// of the sheared triangle about the origin decide the hit. Every ray-dependent quantity of a
// vertex depends on that vertex only, so neighbours sharing an edge see bit-identical sheared
// vertices and exactly opposite edge functions: no ray through a shared edge or vertex slips
// between triangles. An exactly zero edge function is recomputed in a wider type (the paper's
// double fallback). Requires -ffp-contract=off and fl(x - y) == -fl(y - x).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// The type the watertight test falls back to when an edge function is exactly zero. float ->
// double as Woop et al. do: a product of two floats is exact in double, so the recomputed edge
// functions have exactly the sign of the sheared coordinates' 2x2 determinants. double -> long
// double: a wider mantissa (64 bits on x86) and exponent range, so far fewer roundings to zero
// and no underflow of products, but not exact; where long double is double it changes nothing.
// Either way watertightness holds (see watertight_finish).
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

// The closed triangle's rejection: some edge function negative and some positive, decided with
// one branch (| rather than ||, and all_true).
template <class Wide>
[[nodiscard]] bool mixed_signs(Wide U, Wide V, Wide W) noexcept {
  const bool negative = (U < 0) | (V < 0) | (W < 0);
  const bool positive = (U > 0) | (V > 0) | (W > 0);
  return all_true(negative, positive);
}

// The part after the edge functions, in the type Wide they were computed in (T, or wider_t<T>
// after the zero fallback). Az, Bz, Cz are the scaled z coordinates (in T).
template <class T, class Wide>
[[nodiscard]] std::optional<TriangleHit<T>> watertight_finish(const Ray<T>& ray, Cull cull,
                                                              Wide U, Wide V, Wide W, T Az, T Bz,
                                                              T Cz) noexcept {
  // The closed triangle: reject only when the signs are mixed, so a zero edge function (the
  // ray through an edge or vertex) is accepted whatever the other signs. Two triangles sharing
  // an edge compute that edge's function from bit-identical sheared vertices with the operands
  // swapped, i.e. exactly negated values: they can never both see the ray outside it.
  if (mixed_signs(U, V, W)) return std::nullopt;
  // Same-signed terms cannot cancel, so det == 0 only when U = V = W = 0: a ray in the plane
  // (coplanar) misses. An overflowed det would turn every ratio below into 0 or NaN: miss.
  // Summed as U + (V + W), and T below likewise: the reversal (a, c, b) maps U, V, W to
  // -U, -W, -V, so it computes the exact negations and the reversal never changes a hit, not
  // even where a sum overflows in one order only.
  Wide det = U + (V + W);
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  // det = -dot(dir, n) / |dir[kz]| (the kx/ky swap keeps this sign for dir[kz] < 0).
  if (culled(cull, det > 0)) return std::nullopt;
  Wide T_scaled =
      U * static_cast<Wide>(Az) + (V * static_cast<Wide>(Bz) + W * static_cast<Wide>(Cz));
  // Make det positive so that the ratios below keep their signs and the range filter reads as
  // plain comparisons: a product with sign(det) = +-1 is exact (the bits of a negation) and
  // costs no branch on the facing.
  const Wide sign = std::copysign(Wide(1), det);
  det *= sign;
  T_scaled *= sign;
  U *= sign;
  V *= sign;
  W *= sign;
  // Deferred division (paper, section 3): compare the scaled distance T with det*tmin and
  // det*tmax, so a miss out of range costs no division. This early-out is only a filter (it
  // also drops a NaN T_scaled, which in_range() would); the returned t must still pass
  // in_range() below.
  if (!all_true(T_scaled >= det * static_cast<Wide>(ray.tmin), T_scaled <= det * static_cast<Wide>(ray.tmax)))
    return std::nullopt;
  const T t = static_cast<T>(T_scaled / det);
  if (!in_range(ray, t)) return std::nullopt;
  // U is the weight of a (twice the area of the sheared triangle o b c), V of b, W of c.
  return TriangleHit<T>{positive_zero(t), positive_zero(static_cast<T>(U / det)),
                        positive_zero(static_cast<T>(V / det)),
                        positive_zero(static_cast<T>(W / det))};
}

// The ray-only part: the permutation kx, ky, kz and the shear Sx, Sy, Sz. A traversal that
// tests many triangles per ray may compute it once per ray (as Embree's ray precalculation
// does) and call watertight_sheared for each triangle.
template <class T>
struct WatertightShear {
  std::size_t kx, ky, kz;
  T Sx, Sy, Sz;
};

template <class T>
[[nodiscard]] WatertightShear<T> watertight_shear(const Vec3<T>& d) noexcept {
  const std::array<T, 3> dir{d.x, d.y, d.z};  // indexed loads, see watertight_sheared
  const std::size_t kz = dominant_axis(d);  // largest |d| component: the shear never divides by 0
  // kx, ky = kz + 1, kz + 2 (mod 3), swapped when dir[kz] < 0: a mirror would flip the winding.
  // Index arithmetic rather than a branch, as rays change axis and sign from one to the next.
  const std::size_t mirrored = dir[kz] < 0;
  const std::size_t kx = (kz + 1 + mirrored) % 3;
  const std::size_t ky = (kz + 2 - mirrored) % 3;
  // The paper's quotients, each correctly rounded: Sx = dir[kx] * (1 / dir[kz]) would save two
  // divisions but round twice, and a ray aimed exactly at a vertex would then land a rounding
  // away from it far more often (a quarter of raykit-hash's vertex-family hits).
  return {kx, ky, kz, dir[kx] / dir[kz], dir[ky] / dir[kz], T(1) / dir[kz]};
}

// The edge functions recomputed in wider_t<T>, after one of them came out exactly zero. A zero
// may be the rounding of a tiny nonzero determinant (the products rounded to the same value, or
// underflowed); all three are recomputed so the signs used together come from one precision. A
// nonzero result in either precision has the true sign of the determinant of the rounded
// sheared coordinates (rounding is monotone), and a zero is accepted as on the edge, so a
// neighbour that did not fall back still agrees. Kept out of line (rare): the common path
// stays small enough to inline into a traversal.
template <class T>
[[gnu::noinline]] [[nodiscard]] std::optional<TriangleHit<T>> watertight_wide(
    const Ray<T>& ray, Cull cull, const std::array<T, 6>& sheared, T Az, T Bz, T Cz) noexcept {
  using Wide = wider_t<T>;
  const Wide Ax = sheared[0], Ay = sheared[1], Bx = sheared[2], By = sheared[3], Cx = sheared[4],
             Cy = sheared[5];
  return watertight_finish<T, Wide>(ray, cull, Cx * By - Cy * Bx, Ax * Cy - Ay * Cx, Bx * Ay - By * Ax, Az, Bz,
                                    Cz);
}

// The per-triangle part, for a shear computed from ray.dir. Forced inline (the fast path is
// short; see detail::valid_hit for what a call costs).
template <class T>
[[gnu::always_inline]] [[nodiscard]] inline std::optional<TriangleHit<T>> watertight_sheared(const Ray<T>& ray, const WatertightShear<T>& shear,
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
  // Mixed signs reject before the zero test. A nonzero edge function has the sign of the exact
  // 2x2 determinant of the rounded sheared coordinates (rounding is monotone), so the decision
  // keeps the rule watertightness rests on: every sign it uses is the true sign or zero. For
  // float the wider recomputation is exact and would see the same mixed signs; for double it
  // could round one of them to zero.
  if (mixed_signs(U, V, W)) return std::nullopt;
  const T Az = Sz * A[kz], Bz = Sz * B[kz], Cz = Sz * C[kz];
  if ((U == 0) | (V == 0) | (W == 0))
    return valid_hit(ray, tri, watertight_wide<T>(ray, cull, {Ax, Ay, Bx, By, Cx, Cy}, Az, Bz, Cz));
  return valid_hit(ray, tri, watertight_finish<T, T>(ray, cull, U, V, W, Az, Bz, Cz));
}

}  // namespace detail

// The closed triangle in [tmin, tmax]; coplanar rays (U = V = W = 0) miss. t = T/det,
// b0 = U/det, b1 = V/det, b2 = W/det, each its own ratio. Hit/miss never depends on the vertex
// order (the edge functions are only permuted and negated), short of a t within rounding of a
// bound; the reversal (a, c, b) is bit-identical. Asserted on the well-conditioned family
// (tests/triangle/watertight_test.cpp): t within 16 ulp, barycentrics within 3e-5 / 6e-14
// (float / double), |sum - 1| <= 2.4e-7 / 4.5e-16.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      watertight_t,
                                                      Cull cull = Cull::none) noexcept {
  // is_valid(ray) and is_hittable(tri) are checked only for a hit about to be returned (see
  // detail::valid_hit).
  return detail::watertight_sheared(ray, detail::watertight_shear(ray.dir), tri, cull);
}

}  // namespace raykit
