// raykit — the seed's ray/plane formula t = -(n·p + D) / (n·d).
//
//   intersect(ray, plane, raykit::naive)      (the default method, plane.hpp)
#pragma once

#include <optional>

#include "raykit/methods.hpp"
#include "raykit/plane/types.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// Parallel rays (n·d == 0, which includes rays lying in the plane and the zero normal) are
// rejected, and so is every t outside [tmin, tmax] ("if t < 0 the intersection is behind the
// ray origin: REJECT"). Error: n·p + D cancels when the origin is close to the plane relative to
// |n||p|, so the absolute error of t is about 2 eps (|n||p| + |D|) / |n·d| (README, "Accuracy").
template <class T>
[[nodiscard]] std::optional<PlaneHit<T>> intersect(const Ray<T>& ray, const Plane<T>& plane,
                                                   naive_t) noexcept {
  if (!is_valid(ray)) return std::nullopt;
  const T denominator = dot(plane.normal, ray.dir);
  if (denominator == 0) return std::nullopt;
  const T t = -(dot(plane.normal, ray.origin) + plane.d) / denominator;
  if (!in_range(ray, t)) return std::nullopt;
  return PlaneHit<T>{positive_zero(t)};
}

}  // namespace raykit
