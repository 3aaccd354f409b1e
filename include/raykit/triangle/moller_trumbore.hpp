// raykit — Möller & Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1), 1997.
//
//   intersect(ray, tri, raykit::moller_trumbore [, cull])
//
// Cramer's rule on o + t d = a + u e1 + v e2 with e1 = b - a, e2 = c - a: det = e1 . (d x e2),
// u = (o - a) . pvec / det, v = d . qvec / det, t = e2 . qvec / det (pvec = d x e2,
// qvec = (o - a) x e1), the division deferred until a hit is accepted. b0 = 1 - u - v, b1 = u,
// b2 = v. Not watertight: u and v of two triangles sharing an edge come from different
// operands, so a ray through the shared edge can miss both.
#pragma once

#include <cmath>
#include <optional>

#include "raykit/methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle/types.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// The closed triangle in [tmin, tmax]; det == 0 (parallel or coplanar rays) misses. t is a
// triple product with the full |o - a|, so it loses accuracy as the origin moves away or the
// ray grazes. Asserted on the well-conditioned family (tests/triangle/moller_trumbore_test.cpp):
// t within 128 ulp, barycentrics within 8e-5 / 1e-13 (float / double), |sum - 1| <= 1.2e-7 /
// 2.3e-16.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri,
                                                      moller_trumbore_t,
                                                      Cull cull = Cull::none) noexcept {
  // is_valid(ray) and is_hittable(tri) are checked only for a hit about to be returned (see
  // detail::valid_hit).
  const Vec3<T> e1 = tri.b - tri.a;
  const Vec3<T> e2 = tri.c - tri.a;
  const Vec3<T> pvec = cross(ray.dir, e2);
  const T det = dot(e1, pvec);  // = -dot(dir, e1 x e2): positive on the front face
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  if (detail::culled(cull, det > 0)) return std::nullopt;
  // The numerators times sign(det) and |det|: the closed tests 0 <= u, 0 <= v, u + v <= 1 then
  // read as comparisons of the numerators with |det|. A product with +-1 is exact (the same
  // bits as a negation), so this is the same test as dividing first, and it has no branch on
  // the facing, which a camera's rays see at random.
  const T sign = std::copysign(T(1), det);
  const T abs_det = std::abs(det);
  const Vec3<T> tvec = ray.origin - tri.a;
  const T u_num = sign * dot(tvec, pvec);
  const Vec3<T> qvec = cross(tvec, e1);
  const T v_num = sign * dot(ray.dir, qvec);
  const T t_num = sign * dot(e2, qvec);
  // The inside test and the deferred range filter (a miss out of range costs no division) as
  // one branch. The filter also rejects a NaN t_num, which in_range() would.
  if (!detail::all_true(u_num >= 0, v_num >= 0, u_num + v_num <= abs_det, t_num >= abs_det * ray.tmin,
                        t_num <= abs_det * ray.tmax))
    return std::nullopt;
  const T t = t_num / abs_det;
  if (!in_range(ray, t)) return std::nullopt;
  const T u = u_num / abs_det;
  const T v = v_num / abs_det;
  return detail::valid_hit(ray, tri,
                           std::make_optional(TriangleHit<T>{positive_zero(t), positive_zero(1 - u - v),
                                                             positive_zero(u), positive_zero(v)}));
}

}  // namespace raykit
