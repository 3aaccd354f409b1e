// raykit — barycentric coordinates as the seed defines them (ratios of triangle areas) and the
// interpolation of vertex attributes with them ("interpolated shading": Gouraud colours, Phong
// normals, texture coordinates).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "raykit/projection.hpp"
#include "raykit/vec.hpp"

namespace raykit {

namespace detail {

// The doubled signed areas behind the seed's area ratios, in a given projection: the numerators
// Area(p,b,c), Area(a,p,c), Area(a,b,p) and the whole Area(a,b,c). The one implementation behind
// barycentric() and the projected triangle test (which already holds the plane normal, so it
// passes its projection).
template <class T>
struct ProjectedAreas {
  T alpha, beta, gamma, whole;
};

template <class T>
[[nodiscard]] constexpr ProjectedAreas<T> projected_areas_in(const DominantProjection& projection,
                                                             const Vec3<T>& p, const Vec3<T>& a,
                                                             const Vec3<T>& b,
                                                             const Vec3<T>& c) noexcept {
  const Vec2<T> p2 = projection(p), a2 = projection(a), b2 = projection(b), c2 = projection(c);
  // The whole is, in the dominant projection, the dominant component of (b - a) x (c - a) bit
  // for bit (the same two products), so it is zero exactly when the computed normal is zero.
  // Each numerator is its own area (gamma = Area(a,b,p), not Whole - alpha - beta): the sign of
  // each is then decided by its own edge alone, and a point on edge bc gets alpha == 0 however
  // the other two round.
  return {orient2d(p2, b2, c2), orient2d(a2, p2, c2), orient2d(a2, b2, p2), orient2d(a2, b2, c2)};
}

template <class T>
[[nodiscard]] constexpr std::array<T, 3> barycentric_in(const DominantProjection& projection,
                                                        const Vec3<T>& p, const Vec3<T>& a,
                                                        const Vec3<T>& b,
                                                        const Vec3<T>& c) noexcept {
  const ProjectedAreas<T> areas = projected_areas_in(projection, p, a, b, c);
  if (areas.whole == 0) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan};
  }
  return {areas.alpha / areas.whole, areas.beta / areas.whole, areas.gamma / areas.whole};
}

template <class A, class W>
inline constexpr bool nothrow_interpolable_v =
    noexcept(std::declval<const W&>() * std::declval<const A&>() +
             std::declval<const W&>() * std::declval<const A&>()) &&
    std::is_nothrow_copy_constructible_v<A>;

}  // namespace detail

// Barycentric coordinates {alpha, beta, gamma} of p with respect to the triangle a, b, c, so
// that p = alpha a + beta b + gamma c when p lies in the triangle's plane: the seed's area
// ratios Area(p,b,c)/Area, Area(a,p,c)/Area, Area(a,b,p)/Area, each area by the short 2-D formula
// in the dominant projection of the normal (b - a) x (c - a) (projection.hpp); a point off the
// plane gets the coordinates of its projection. Signed: outside the triangle a coordinate is
// negative ("all three >= 0" is the closed test). A zero computed normal (coincident or
// collinear vertices, an underflowing area) gives three NaN, which "all >= 0" rejects.
// Each coordinate is computed independently: their sum is 1 only up to rounding.
// Error (no FMA): |alpha^ - alpha| <= 4u (M_alpha + |alpha| M_D) / |D| + u |alpha| to first
// order (M: an orient2d's product magnitudes, D the projected area). Asserted
// (tests/barycentric_test.cpp, well-shaped triangles, p inside): 1.2e-6 / 2.5e-15 (float /
// double), |sum - 1| <= 1.4e-6 / 2.4e-15. Proof: docs/proofs/exact-arithmetic.md#barycentric-error
template <class T>
[[nodiscard]] constexpr std::array<T, 3> barycentric(const Vec3<T>& p, const Vec3<T>& a,
                                                     const Vec3<T>& b,
                                                     const Vec3<T>& c) noexcept {
  return detail::barycentric_in(DominantProjection::of_normal(cross(b - a, c - a)), p, a, b, c);
}

// Interpolated shading: weights[0] v0 + weights[1] v1 + weights[2] v2 for any attribute type
// with scalar * attribute and attribute + attribute (Vec3 normals, scalars, ...).
template <class T, class A>
[[nodiscard]] constexpr A interpolate(const std::array<T, 3>& weights, const A& v0, const A& v1,
                                      const A& v2) noexcept(detail::nothrow_interpolable_v<A, T>) {
  return weights[0] * v0 + weights[1] * v1 + weights[2] * v2;
}

// std::array attributes (RGB colours, UVs, ...), interpolated component by component.
template <class T, class U, std::size_t N>
[[nodiscard]] constexpr std::array<U, N> interpolate(const std::array<T, 3>& weights,
                                                     const std::array<U, N>& v0,
                                                     const std::array<U, N>& v1,
                                                     const std::array<U, N>& v2) noexcept(
    noexcept(interpolate(weights, v0[0], v1[0], v2[0]))) {
  std::array<U, N> result{};
  for (std::size_t i = 0; i < N; ++i) result[i] = interpolate(weights, v0[i], v1[i], v2[i]);
  return result;
}

}  // namespace raykit
