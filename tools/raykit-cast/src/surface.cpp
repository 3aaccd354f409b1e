#include "surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "raykit/barycentric.hpp"

namespace raykit::cast {

namespace {

// Two unit vectors spanning the plane of `normal` (a unit vector).
std::array<Vec3<double>, 2> plane_basis(const Vec3<double>& normal) {
  const Vec3<double> helper =
      std::abs(normal.x) < 0.9 ? Vec3<double>{1, 0, 0} : Vec3<double>{0, 1, 0};
  const Vec3<double> first = normalize(cross(helper, normal));
  return {first, cross(normal, first)};
}

// Whether (u, v) lies in an odd square of the checker; in floating point throughout (no
// conversion to an integer type, which would overflow for far-away points).
bool is_odd_square(const std::array<double, 2>& uv, double scale) {
  const double sum = std::floor(uv[0] * scale) + std::floor(uv[1] * scale);
  return std::isfinite(sum) && std::fmod(sum, 2.0) != 0;
}

template <class T>
std::array<double, 2> texture_coordinates(const World<T>& world, const SceneHit<T>& hit,
                                          const GeometryRecord& record,
                                          const Vec3<double>& position) {
  const std::array<T, 3> weights{hit.b0, hit.b1, hit.b2};
  switch (record.kind) {
    case PrimitiveKind::triangle: {
      const TriangleMesh<T>& mesh = world.meshes[record.index].mesh;
      const auto& corners = mesh.triangles[hit.primitive];
      const std::array<T, 2> uv = interpolate(weights, mesh.uvs[corners[0]], mesh.uvs[corners[1]],
                                              mesh.uvs[corners[2]]);
      return {uv[0], uv[1]};
    }
    case PrimitiveKind::sphere: {
      const Vec3<double> n = convert<double>(hit.geometric_normal);
      return {0.5 + std::atan2(n.z, n.x) / (2 * M_PI),
              std::acos(std::clamp(n.y, -1.0, 1.0)) / M_PI};
    }
    case PrimitiveKind::plane:
    case PrimitiveKind::polygon: {
      const auto basis = plane_basis(convert<double>(hit.geometric_normal));
      return {dot(position, basis[0]), dot(position, basis[1])};
    }
  }
  return {0, 0};
}

template <class T>
Colour base_colour(const World<T>& world, const SceneHit<T>& hit, const GeometryRecord& record) {
  if (record.kind == PrimitiveKind::triangle) {
    const WorldMesh<T>& mesh = world.meshes[record.index];
    if (!mesh.vertex_colours.empty()) {
      const auto& corners = mesh.mesh.triangles[hit.primitive];
      const std::array<double, 3> weights{hit.b0, hit.b1, hit.b2};
      return interpolate(weights, mesh.vertex_colours[corners[0]],
                         mesh.vertex_colours[corners[1]], mesh.vertex_colours[corners[2]]);
    }
  }
  return record.material.colour;
}

}  // namespace

template <class T>
SurfacePoint surface_at(const World<T>& world, const Ray<T>& ray, const SceneHit<T>& hit) {
  const GeometryRecord& record = world.geometry[hit.geometry];
  SurfacePoint surface;
  surface.position = convert<double>(point_at(ray, hit.t));
  surface.geometric_normal = normalize(convert<double>(hit.geometric_normal));
  const Vec3<double> shading = convert<double>(hit.shading_normal);
  surface.shading_normal = is_finite(shading) && !is_zero(shading) ? normalize(shading)
                                                                    : surface.geometric_normal;
  if (dot(surface.geometric_normal, convert<double>(ray.dir)) > 0) {
    surface.geometric_normal = -surface.geometric_normal;
    surface.shading_normal = -surface.shading_normal;
  }
  surface.albedo = base_colour(world, hit, record);
  if (const auto& checker = record.material.checker) {
    const std::array<double, 2> uv = texture_coordinates(world, hit, record, surface.position);
    if (is_odd_square(uv, checker->scale)) surface.albedo = checker->colour;
  }
  return surface;
}

template SurfacePoint surface_at(const World<float>&, const Ray<float>&, const SceneHit<float>&);
template SurfacePoint surface_at(const World<double>&, const Ray<double>&,
                                 const SceneHit<double>&);

}  // namespace raykit::cast
