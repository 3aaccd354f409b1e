// raykit-cast — the scene in the working precision T: every primitive as raykit::Scene sees it
// (after transforms and rounding to T), its material, and the geometry-id bookkeeping that the
// shading, the shadow rays and the oracle need.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bounds.hpp"
#include "description.hpp"
#include "raykit/mesh.hpp"
#include "raykit/plane.hpp"
#include "raykit/scene.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"

namespace raykit::cast {

template <class T>
struct WorldMesh {
  TriangleMesh<T> mesh;                // normals always present (from the file or computed)
  std::vector<Colour> vertex_colours;  // empty, or one per vertex
};

// What geometry id g is: kind and index into the World's array of that kind, and its material.
struct GeometryRecord {
  PrimitiveKind kind;
  std::size_t index;
  Material material;
};

template <class T>
struct World {
  std::vector<WorldMesh<T>> meshes;
  std::vector<Sphere<T>> spheres;
  std::vector<Plane<T>> planes;
  std::vector<std::vector<Vec3<T>>> polygons;
  std::vector<GeometryRecord> geometry;  // by geometry id: meshes, spheres, planes, polygons
  std::vector<LightDescription> lights;
  Colour background, ambient_light;
  Bounds bounds;  // of meshes, spheres and polygons (planes are unbounded)
  std::size_t triangle_count = 0;

  [[nodiscard]] Triangle<T> triangle(std::uint32_t geometry_id, std::uint32_t primitive) const;
  // A committed raykit::Scene holding every primitive, with geometry ids as in `geometry`.
  [[nodiscard]] Scene<T> make_scene(Kernel kernel) const;
};

// Loads the meshes (raykit::MeshError on a bad file), applies the transforms, computes missing
// vertex normals and rounds everything to T. Throws std::runtime_error for vertex colours of
// the wrong count or a checker on a mesh without texture coordinates.
template <class T>
[[nodiscard]] World<T> build_world(const SceneDescription& description);

}  // namespace raykit::cast
