// raykit — scenes of meshes, spheres, planes and polygons: Embree (robust BVH traversal) finds
// the candidates, raykit's routines decide the hits (DESIGN.md section 7).
//
// Embree types never appear here: the scene lives in lib/scene (target raykit::scene), which
// links embree and TBB privately.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/plane.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// Which routine decides a ray against a primitive. Mesh triangles: the raykit method of the
// same name, or with embree_native Embree's own triangle test (kept for comparison; a double
// mesh is rounded to float for it). Spheres, planes and polygons: exact and exact_half_open use
// the exact methods, the other kernels the default fast ones (sphere stable, plane naive,
// polygon projected).
enum class Kernel { moller_trumbore, watertight, exact, exact_half_open, embree_native };

enum class PrimitiveKind : std::uint8_t { triangle, sphere, plane, polygon };

template <class T>
struct SceneHit {
  T t;
  std::uint32_t geometry;   // what add() returned
  std::uint32_t primitive;  // the triangle's index in its mesh; 0 for the other kinds
  T b0, b1, b2;             // barycentrics for a triangle; 1, 0, 0 otherwise
  // Unit length, never flipped toward the ray: a triangle's (b - a) x (c - a) in the mesh's
  // winding, a sphere's outward normal, a plane's normal, a polygon's Newell normal.
  Vec3<T> geometric_normal;
  // The mesh's vertex normals interpolated with the barycentrics and normalised (the seed's
  // Phong normal) when the mesh has normals, else the geometric normal.
  Vec3<T> shading_normal;
  PrimitiveKind kind;
};

// A ray batch without copying: count rays starting at rays.
template <class T>
struct RayBatch {
  const Ray<T>* rays;
  std::size_t count;
};

template <class T>
class Scene {
 public:
  explicit Scene(Kernel kernel = Kernel::exact);
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Each add returns the geometry id (0, 1, 2, ... in call order) and copies its argument.
  // add after commit() requires another commit() before the next query.
  std::uint32_t add(const TriangleMesh<T>& mesh);
  std::uint32_t add(const Sphere<T>& sphere);
  std::uint32_t add(const Plane<T>& plane);          // unbounded: tested outside the BVH
  std::uint32_t add(std::vector<Vec3<T>> polygon);   // planar, >= 3 vertices
  void commit();                                     // builds the Embree BVH

  [[nodiscard]] Kernel kernel() const noexcept;
  [[nodiscard]] PrimitiveKind kind(std::uint32_t geometry) const;

  // Closest hit in [tmin, tmax]; equal t: the smaller (geometry, primitive).
  [[nodiscard]] std::optional<SceneHit<T>> intersect(const Ray<T>& ray) const;
  // Any hit in [tmin, tmax].
  [[nodiscard]] bool occluded(const Ray<T>& ray) const;
  // Every crossing in [tmin, tmax], sorted by t then (geometry, primitive). With
  // exact_half_open each crossing of a closed surface is reported exactly once.
  [[nodiscard]] std::vector<SceneHit<T>> all_hits(const Ray<T>& ray) const;

  // Batches: the same answers as the single-ray calls, in ray order, on all cores (TBB).
  [[nodiscard]] std::vector<std::optional<SceneHit<T>>> intersect(RayBatch<T> rays) const;
  [[nodiscard]] std::vector<std::uint8_t> occluded(RayBatch<T> rays) const;  // 1 = occluded
  [[nodiscard]] std::vector<std::vector<SceneHit<T>>> all_hits(RayBatch<T> rays) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace raykit
