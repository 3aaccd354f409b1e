#include "world.hpp"

#include <stdexcept>
#include <string>

#include "raykit/polygon.hpp"
#include "vertex_normals.hpp"

namespace raykit::cast {

namespace {

template <class T>
WorldMesh<T> load_world_mesh(const MeshDescription& description) {
  const TriangleMesh<double> loaded = load_mesh<double>(description.path);
  const Transform& transform = description.transform;
  // Without a transform the positions and normals stay exactly the file's (rounded to T).
  const bool transformed = !transform.is_identity();
  WorldMesh<T> world_mesh;
  TriangleMesh<T>& mesh = world_mesh.mesh;
  mesh.triangles = loaded.triangles;
  mesh.positions.reserve(loaded.positions.size());
  for (const Vec3<double>& position : loaded.positions) {
    mesh.positions.push_back(
        convert<T>(transformed ? transform.apply_to_point(position) : position));
  }
  for (const Vec3<double>& normal : loaded.normals) {
    // A zero normal stays zero (the scene then falls back to the geometric normal).
    const Vec3<double> moved = transformed ? transform.apply_to_normal(normal) : normal;
    mesh.normals.push_back(convert<T>(transformed && !is_zero(moved) ? normalize(moved) : moved));
  }
  if (mesh.normals.empty()) mesh.normals = area_weighted_vertex_normals(mesh);
  for (const auto& uv : loaded.uvs) {
    mesh.uvs.push_back({static_cast<T>(uv[0]), static_cast<T>(uv[1])});
  }
  if (!description.vertex_colours.empty() &&
      description.vertex_colours.size() != mesh.positions.size()) {
    throw std::runtime_error(description.origin + ".vertex_colors: " +
                             std::to_string(description.vertex_colours.size()) +
                             " colours for the " + std::to_string(mesh.positions.size()) +
                             " vertices of " + description.path);
  }
  if (description.material.checker && mesh.uvs.empty()) {
    throw std::runtime_error(description.origin + ".material.checker: " + description.path +
                             " has no texture coordinates to put a checker on");
  }
  world_mesh.vertex_colours = description.vertex_colours;
  return world_mesh;
}

// The scene file's names for the kinds, indexed by PrimitiveKind.
const char* const kind_names[] = {"meshes", "spheres", "planes", "polygons"};

}  // namespace

template <class T>
Triangle<T> World<T>::triangle(std::uint32_t geometry_id, std::uint32_t primitive) const {
  const TriangleMesh<T>& mesh = meshes[geometry[geometry_id].index].mesh;
  const auto& corners = mesh.triangles[primitive];
  return {mesh.positions[corners[0]], mesh.positions[corners[1]], mesh.positions[corners[2]]};
}

template <class T>
Scene<T> World<T>::make_scene(Kernel kernel) const {
  Scene<T> scene(kernel);
  for (std::size_t id = 0; id < geometry.size(); ++id) {
    const GeometryRecord& record = geometry[id];
    std::uint32_t added = 0;
    try {
      switch (record.kind) {
        case PrimitiveKind::triangle: added = scene.add(meshes[record.index].mesh); break;
        case PrimitiveKind::sphere: added = scene.add(spheres[record.index]); break;
        case PrimitiveKind::plane: added = scene.add(planes[record.index]); break;
        case PrimitiveKind::polygon: added = scene.add(polygons[record.index]); break;
      }
    } catch (const std::invalid_argument& error) {
      // What the scene refuses after rounding to T (a radius that underflows in float, ...).
      throw std::runtime_error(kind_names[static_cast<int>(record.kind)] + std::string("[") +
                               std::to_string(record.index) + "] cannot be added to the scene: " +
                               error.what());
    }
    if (added != id) throw std::logic_error("raykit::Scene numbered the geometry unexpectedly");
  }
  scene.commit();
  return scene;
}

template <class T>
World<T> build_world(const SceneDescription& description) {
  World<T> world;
  world.lights = description.lights;
  world.background = description.background;
  world.ambient_light = description.ambient_light;
  const auto record = [&world](PrimitiveKind kind, std::size_t index, const Material& material) {
    world.geometry.push_back({kind, index, material});
  };
  for (const MeshDescription& mesh : description.meshes) {
    record(PrimitiveKind::triangle, world.meshes.size(), mesh.material);
    world.meshes.push_back(load_world_mesh<T>(mesh));
    const TriangleMesh<T>& loaded = world.meshes.back().mesh;
    world.triangle_count += loaded.triangles.size();
    for (const Vec3<T>& position : loaded.positions) world.bounds.extend(convert<double>(position));
  }
  for (const SphereDescription& sphere : description.spheres) {
    record(PrimitiveKind::sphere, world.spheres.size(), sphere.material);
    world.spheres.push_back({convert<T>(sphere.center), static_cast<T>(sphere.radius)});
    const Vec3<double> center = convert<double>(world.spheres.back().center);
    const double radius = world.spheres.back().radius;
    world.bounds.extend(center - Vec3<double>{radius, radius, radius});
    world.bounds.extend(center + Vec3<double>{radius, radius, radius});
  }
  for (const PlaneDescription& plane : description.planes) {
    record(PrimitiveKind::plane, world.planes.size(), plane.material);
    world.planes.push_back({convert<T>(plane.normal), static_cast<T>(plane.d)});
  }
  for (const PolygonDescription& polygon : description.polygons) {
    record(PrimitiveKind::polygon, world.polygons.size(), polygon.material);
    std::vector<Vec3<T>>& vertices = world.polygons.emplace_back();
    for (const Vec3<double>& vertex : polygon.vertices) {
      vertices.push_back(convert<T>(vertex));
      world.bounds.extend(convert<double>(vertices.back()));
    }
  }
  return world;
}

template struct World<float>;
template struct World<double>;
template World<float> build_world<float>(const SceneDescription&);
template World<double> build_world<double>(const SceneDescription&);

}  // namespace raykit::cast
