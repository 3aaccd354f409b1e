// raykit-cast — what the shading needs to know about a hit point: position, the normals turned
// toward the viewer, and the surface colour (material, per-vertex colours, checker texture).
#pragma once

#include "description.hpp"
#include "raykit/ray.hpp"
#include "raykit/scene.hpp"
#include "world.hpp"

namespace raykit::cast {

struct SurfacePoint {
  Vec3<double> position;
  Vec3<double> geometric_normal;  // unit, on the viewer's side of the surface
  Vec3<double> shading_normal;    // unit, flipped together with the geometric normal
  Colour albedo;                  // the diffuse colour at the point
};

// Normals: SceneHit's (a triangle's vertex normals interpolated with the barycentrics, the
// seed's "Phong shading (normal interpolation)"; a sphere's N = ((x - l)/r, (y - m)/r,
// (z - n)/r), the seed's formula; a plane's or polygon's normal), both negated when the
// geometric normal faces away from the eye: surfaces are two-sided, so a camera inside a
// closed mesh or a sphere sees lit insides. A shading normal that interpolated to zero falls
// back to the geometric one.
// Colour: the material's, or the vertex colours interpolated with the barycentrics (Gouraud,
// raykit::interpolate), then the checker: the mesh's texture coordinates interpolated with the
// barycentrics; spheres use longitude/latitude; planes and polygons the coordinates along two
// unit vectors spanning the plane (per unit length).
template <class T>
[[nodiscard]] SurfacePoint surface_at(const World<T>& world, const Ray<T>& ray,
                                      const SceneHit<T>& hit);

}  // namespace raykit::cast
