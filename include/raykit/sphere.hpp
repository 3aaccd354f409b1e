// raykit — the sphere |x - center| == radius and everything that intersects it.
//
//   intersect(ray, sphere, raykit::naive)    the seed's textbook quadratic      sphere/naive.hpp
//   intersect(ray, sphere, raykit::stable)   Hearn-Baker + Press (the default)  sphere/stable.hpp
//   intersect(ray, sphere, raykit::exact)    exact decisions, as CGAL           sphere/exact.hpp
//   spawn_ray(sphere, ray, hit, direction)   leaving a hit safely               sphere/spawn.hpp
//
// The types (Sphere, SphereHit, is_valid, sphere_normal) and the one root-selection rule every
// method shares (detail::first_root_in_range) are in sphere/types.hpp.
#pragma once

#include <optional>

#include "raykit/ray.hpp"
#include "raykit/sphere/exact.hpp"
#include "raykit/sphere/naive.hpp"
#include "raykit/sphere/spawn.hpp"
#include "raykit/sphere/stable.hpp"
#include "raykit/sphere/types.hpp"

namespace raykit {

// The default method: stable.
template <class T>
[[nodiscard]] std::optional<SphereHit<T>> intersect(const Ray<T>& ray,
                                                    const Sphere<T>& sphere) noexcept {
  return intersect(ray, sphere, stable);
}

}  // namespace raykit
