// raykit-cast — shadow rays: from a hit toward a light, starting strictly on the light's side
// of the surface that was hit, so that the ray cannot find that surface again at t ~ 0 (no
// "shadow acne"), and stopping just short of the light.
#pragma once

#include "raykit/ray.hpp"
#include "raykit/scene.hpp"
#include "world.hpp"

namespace raykit::cast {

// Triangles, planes and polygons: raykit::spawn_ray_to (pbrt-v4's offset with a proven error
// bound and exact side decisions; for planes and polygons the plane value the fast kernels
// compute at the origin has the light's sign too). Spheres: raykit::spawn_ray (sphere/spawn.hpp;
// reprojection + offset) toward light - hit point, tmax 1 - shadow_epsilon as spawn_ray_to.
template <class T>
[[nodiscard]] Ray<T> shadow_ray(const World<T>& world, const Ray<T>& eye_ray,
                                const SceneHit<T>& hit, const Vec3<T>& light);

}  // namespace raykit::cast
