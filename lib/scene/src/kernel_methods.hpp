// raykit::scene internals — which raykit routine a Kernel means for each kind of primitive
// (the table in raykit/scene.hpp), and the crossings all_hits reports.
#pragma once

#include <array>
#include <optional>

#include "raykit/plane.hpp"
#include "raykit/polygon.hpp"
#include "raykit/scene.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"

namespace raykit::scene_detail {

[[nodiscard]] constexpr bool is_exact(Kernel kernel) noexcept {
  return kernel == Kernel::exact || kernel == Kernel::exact_half_open;
}

// Embree's own triangle test (embree_native) runs inside Embree; this function is reached with
// it only for a ray Embree cannot be given (EmbreeRay::Status::brute_force), and then uses
// watertight, the family of the watertight Plücker test Embree runs in robust mode. `shear` is
// detail::watertight_shear(ray.dir), computed once per query (read by watertight only):
// intersect(ray, triangle, watertight) is exactly watertight_sheared with that shear.
template <class T>
[[nodiscard]] std::optional<TriangleHit<T>> triangle_hit(Kernel kernel, const Ray<T>& ray,
                                                         const detail::WatertightShear<T>& shear,
                                                         const Triangle<T>& triangle) noexcept {
  switch (kernel) {
    case Kernel::moller_trumbore: return intersect(ray, triangle, moller_trumbore);
    case Kernel::exact: return intersect(ray, triangle, exact);
    case Kernel::exact_half_open: return intersect(ray, triangle, exact_half_open);
    case Kernel::watertight:
    case Kernel::embree_native: break;
  }
  return detail::watertight_sheared(ray, shear, triangle, Cull::none);
}

// Whether triangle_hit would return a hit, for queries that need no t (occluded): the same
// answer, but with exact the decision alone (classify, which intersect(..., exact) decides
// with), skipping the accurate t and barycentrics that cost most of an exact test
// (docs/performance.md). exact_half_open has no decision-only form.
template <class T>
[[nodiscard]] bool triangle_hits(Kernel kernel, const Ray<T>& ray, const detail::WatertightShear<T>& shear,
                                 const Triangle<T>& triangle) noexcept {
  if (kernel == Kernel::exact) return classify(ray, triangle) != TriangleRelation::miss;
  return triangle_hit(kernel, ray, shear, triangle).has_value();
}

template <class T>
[[nodiscard]] std::optional<SphereHit<T>> sphere_hit(Kernel kernel, const Ray<T>& ray,
                                                     const Sphere<T>& sphere) noexcept {
  return is_exact(kernel) ? intersect(ray, sphere, exact) : intersect(ray, sphere, stable);
}

// Every crossing of the sphere in [tmin, tmax], in increasing t: the first hit, and, when that
// one enters the ball (the near root of a secant), the exit root if it is in range too. The
// exit is the entering hit of the reversed ray o + t' (-d), t' in [-tmax, -tmin]: the largest
// root of the original in range, decided by the same routine (no t is nudged by hand).
template <class T>
[[nodiscard]] std::array<std::optional<T>, 2> sphere_crossings(Kernel kernel, const Ray<T>& ray,
                                                               const Sphere<T>& sphere) noexcept {
  std::array<std::optional<T>, 2> crossings{};
  const std::optional<SphereHit<T>> first = sphere_hit(kernel, ray, sphere);
  if (!first) return crossings;
  crossings[0] = first->t;
  if (!first->entering) return crossings;
  const Ray<T> reversed{ray.origin, -ray.dir, -ray.tmax, -ray.tmin};
  const std::optional<SphereHit<T>> last = sphere_hit(kernel, reversed, sphere);
  if (last && last->entering && -last->t != first->t) crossings[1] = positive_zero(-last->t);
  return crossings;
}

template <class T>
[[nodiscard]] std::optional<T> plane_hit(Kernel kernel, const Ray<T>& ray, const Plane<T>& plane) noexcept {
  const std::optional<PlaneHit<T>> hit = is_exact(kernel) ? intersect(ray, plane, exact)
                                                          : intersect(ray, plane, naive);
  if (!hit) return std::nullopt;
  return hit->t;
}

// exact_half_open has no polygon method: polygons use exact (closed) with it.
template <class T>
[[nodiscard]] std::optional<T> polygon_hit(Kernel kernel, const Ray<T>& ray,
                                           const PolygonView<T>& polygon) noexcept {
  const std::optional<PolygonHit<T>> hit = is_exact(kernel) ? intersect(ray, polygon, exact)
                                                            : intersect(ray, polygon, projected);
  if (!hit) return std::nullopt;
  return hit->t;
}

}  // namespace raykit::scene_detail
