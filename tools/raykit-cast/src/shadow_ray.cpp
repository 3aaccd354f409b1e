#include "shadow_ray.hpp"

#include <vector>

#include "raykit/plane/spawn.hpp"
#include "raykit/polygon/spawn.hpp"
#include "raykit/rounding.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"

namespace raykit::cast {

template <class T>
Ray<T> shadow_ray(const World<T>& world, const Ray<T>& eye_ray, const SceneHit<T>& hit,
                  const Vec3<T>& light) {
  const GeometryRecord& record = world.geometry[hit.geometry];
  switch (record.kind) {
    case PrimitiveKind::triangle:
      return spawn_ray_to(world.triangle(hit.geometry, hit.primitive),
                          TriangleHit<T>{hit.t, hit.b0, hit.b1, hit.b2}, light);
    case PrimitiveKind::sphere: {
      // The sphere has spawn_ray only: toward the light, stopping where spawn_ray_to would.
      Ray<T> ray = spawn_ray(world.spheres[record.index], eye_ray, SphereHit<T>{hit.t, true},
                             light - point_at(eye_ray, hit.t));
      ray.tmax = T(1) - shadow_epsilon<T>;
      return ray;
    }
    case PrimitiveKind::plane:
      return spawn_ray_to(world.planes[record.index], eye_ray, PlaneHit<T>{hit.t}, light);
    case PrimitiveKind::polygon: {
      const std::vector<Vec3<T>>& vertices = world.polygons[record.index];
      return spawn_ray_to(PolygonView<T>{vertices.data(), vertices.size()}, eye_ray,
                          PolygonHit<T>{hit.t}, light);
    }
  }
  const Vec3<T> point = point_at(eye_ray, hit.t);
  return Ray<T>{point, light - point, T(0), T(1) - shadow_epsilon<T>};
}

template Ray<float> shadow_ray(const World<float>&, const Ray<float>&, const SceneHit<float>&,
                               const Vec3<float>&);
template Ray<double> shadow_ray(const World<double>&, const Ray<double>&,
                                const SceneHit<double>&, const Vec3<double>&);

}  // namespace raykit::cast
