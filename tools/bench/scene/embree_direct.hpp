// Plain Embree used directly, the anchors of the scene benchmark, on float rays:
//   EmbreeDirect: the mesh as Embree's own triangle geometry (RTC_GEOMETRY_TYPE_TRIANGLE, float
//     vertices in world coordinates, no callbacks), queried with rtcIntersect1 / rtcIntersect16
//     and rtcOccluded1 / rtcOccluded16;
//   EmbreeUser: the mesh as one Embree user geometry with a primitive per triangle (the layout
//     raykit::Scene uses), whose callbacks test the triangle with a raykit method on Embree's
//     own ray (no mapping, no normals, no tie rule): the cost of Embree's user-geometry path
//     itself, between raw Embree and raykit::Scene.
#pragma once

#include <embree3/rtcore.h>

#include <optional>
#include <vector>

#include <raykit/ray.hpp>
#include <raykit/triangle.hpp>

#include "../obj_reader.hpp"
#include "tally.hpp"

namespace raykit_bench {

// What both anchors own: an Embree device and its scene of one geometry, released together
// (also when a constructor throws). Neither copyable nor movable: the user geometry's callbacks
// hold a pointer to their owner.
class EmbreeScene {
 public:
  EmbreeScene();  // a device and an empty scene; std::runtime_error when Embree fails
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  [[nodiscard]] RTCDevice device() const { return device_; }
  [[nodiscard]] RTCScene scene() const { return scene_; }
  // std::runtime_error naming `call` when Embree reports an error.
  void check(const char* call) const;
  // Commits the geometry, attaches it to the scene (which keeps it), releases this reference
  // and commits the scene.
  void commit(RTCGeometry geometry) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

class EmbreeDirect {
 public:
  // robust: RTC_SCENE_FLAG_ROBUST, as raykit::Scene sets it (embree_native included).
  EmbreeDirect(const ObjMesh& mesh, bool robust);

  [[nodiscard]] double build_seconds() const { return build_seconds_; }

  // Closest hit (tally: hits, sum of t) and any hit, one ray per call or 16 per call.
  Tally closest1(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally closest16(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally any1(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally any16(const raykit::Ray<float>* rays, std::size_t count) const;

 private:
  EmbreeScene embree_;
  double build_seconds_ = 0;
};

class EmbreeUser {
 public:
  enum class Method { moller_trumbore, exact };
  EmbreeUser(const ObjMesh& mesh, Method method);

  [[nodiscard]] double build_seconds() const { return build_seconds_; }
  Tally closest1(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally any1(const raykit::Ray<float>* rays, std::size_t count) const;

  // For the callbacks: triangle `index` decided on `ray` by the method.
  [[nodiscard]] std::optional<raykit::TriangleHit<float>> hit(const raykit::Ray<float>& ray, unsigned index) const;
  [[nodiscard]] const RTCBounds& bounds(unsigned index) const { return bounds_[index]; }

 private:
  std::vector<raykit::Triangle<float>> triangles_;
  std::vector<RTCBounds> bounds_;
  Method method_;
  EmbreeScene embree_;
  double build_seconds_ = 0;
};

}  // namespace raykit_bench
