// raykit::Scene as a benchmark engine: one mesh, one kernel, one precision.
#pragma once

#include <raykit/scene.hpp>

#include "../obj_reader.hpp"
#include "tally.hpp"

namespace raykit_bench {

template <class T>
class SceneEngine {
 public:
  // Build = Scene::add (validation, Morton order of the clusters) + Scene::commit (the BVH).
  SceneEngine(const ObjMesh& obj, raykit::Kernel kernel, raykit::HitNormals normals = raykit::HitNormals::computed)
      : scene_(kernel), normals_(normals) {
    raykit::TriangleMesh<T> mesh;
    for (const auto& p : obj.positions) mesh.positions.push_back(raykit::convert<T>(p));
    mesh.triangles = obj.triangles;
    const auto start = Clock::now();
    scene_.add(mesh);
    const auto commit_start = Clock::now();
    scene_.commit();
    build_seconds_ = seconds_since(start);
    commit_seconds_ = seconds_since(commit_start);
  }

  [[nodiscard]] double build_seconds() const { return build_seconds_; }
  [[nodiscard]] double commit_seconds() const { return commit_seconds_; }

  Tally closest(const raykit::Ray<T>* rays, std::size_t count) const {
    Tally tally;
    for (std::size_t i = 0; i < count; ++i) {
      if (const auto hit = scene_.intersect(rays[i], normals_)) tally = tally + Tally{1, hit->t};
    }
    return tally;
  }
  Tally any(const raykit::Ray<T>* rays, std::size_t count) const {
    Tally tally;
    for (std::size_t i = 0; i < count; ++i) tally.hits += scene_.occluded(rays[i]);
    return tally;
  }

 private:
  raykit::Scene<T> scene_;
  raykit::HitNormals normals_;  // of closest()
  double build_seconds_ = 0, commit_seconds_ = 0;
};

}  // namespace raykit_bench
