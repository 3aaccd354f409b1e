// raykit — the seed's ray/triangle method: the plane hit, then area-ratio barycentrics.
//
//   intersect(ray, tri, raykit::projected [, cull])
//
// Intersect the plane of the triangle (plane_from_points and the naive t = -(n.p + D)/(n.d) of
// plane/naive.hpp), take the point x = p + t d, and accept it iff its three area-ratio
// barycentric coordinates (barycentric.hpp, dominant projection) are all >= 0. Not watertight:
// neighbours intersect their own planes, so they test different points x.
#pragma once

#include <cmath>
#include <optional>

#include "raykit/barycentric.hpp"
#include "raykit/methods.hpp"
#include "raykit/plane/naive.hpp"
#include "raykit/projection.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// The closed triangle in [tmin, tmax]; parallel and coplanar rays (n.d == 0) miss. t carries the
// rounding of the computed normal and of n.p + D (plane/naive.hpp); the barycentrics add that of
// x = p + t d and of the area ratios (barycentric.hpp). The reversal (a, c, b) is bit-identical.
// Asserted on the well-conditioned family (tests/triangle/projected_test.cpp): t within 40 ulp,
// barycentrics within 7e-5 / 1e-13 (float / double), |sum - 1| <= 2.4e-7 / 4.5e-16.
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
  // sliver the rounded sub-areas of x need not add up to the rounded whole (sums off by 1e-3
  // occur), while dividing by their own sum gives coordinates >= 0 that sum to 1 within 4 ulp.
  // Summed as alpha + (beta + gamma), which the reversal (a, c, b) maps to its exact negation,
  // so that reversal stays bit-identical. Sub-areas that overflow (coordinates beyond
  // sqrt(max)) give no finite coordinates: a miss.
  const T sum = areas.alpha + (areas.beta + areas.gamma);
  const T b0 = areas.alpha / sum, b1 = areas.beta / sum, b2 = areas.gamma / sum;
  if (!(std::isfinite(b0) && std::isfinite(b1) && std::isfinite(b2))) return std::nullopt;
  return detail::valid_hit(
      ray, tri,
      std::make_optional(TriangleHit<T>{plane_hit->t, positive_zero(b0), positive_zero(b1),
                                        positive_zero(b2)}));
}

}  // namespace raykit
