// raykit — the plane dot(normal, x) + d == 0 and every method that intersects it.
//
//   intersect(ray, plane [, raykit::naive])   the seed's formula (plane/naive.hpp), the default
//   intersect(ray, plane, raykit::exact)      exact decisions (plane/exact.hpp)
//   spawn_ray, spawn_ray_to                   leaving a hit without re-hitting (plane/spawn.hpp)
//
// Include plane/naive.hpp alone for the naive method without the exact arithmetic.
#pragma once

#include <optional>

#include "raykit/plane/exact.hpp"
#include "raykit/plane/naive.hpp"
#include "raykit/plane/spawn.hpp"
#include "raykit/plane/types.hpp"

namespace raykit {

// The default method is naive.
template <class T>
[[nodiscard]] std::optional<PlaneHit<T>> intersect(const Ray<T>& ray,
                                                   const Plane<T>& plane) noexcept {
  return intersect(ray, plane, naive);
}

}  // namespace raykit
