// Plain Embree used directly, the first anchor: the mesh as Embree's own triangle geometry
// (RTC_GEOMETRY_TYPE_TRIANGLE, float vertices in world coordinates, no callbacks), queried with
// rtcIntersect1 / rtcIntersect16 and rtcOccluded1 / rtcOccluded16 on float rays.
#pragma once

#include <embree3/rtcore.h>

#include <raykit/ray.hpp>

#include "../obj_reader.hpp"
#include "tally.hpp"

namespace raykit_bench {

class EmbreeDirect {
 public:
  // robust: RTC_SCENE_FLAG_ROBUST, as raykit::Scene sets it (embree_native included).
  EmbreeDirect(const ObjMesh& mesh, bool robust);
  ~EmbreeDirect();
  EmbreeDirect(const EmbreeDirect&) = delete;
  EmbreeDirect& operator=(const EmbreeDirect&) = delete;

  [[nodiscard]] double build_seconds() const { return build_seconds_; }

  // Closest hit (tally: hits, sum of t) and any hit, one ray per call or 16 per call.
  Tally closest1(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally closest16(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally any1(const raykit::Ray<float>* rays, std::size_t count) const;
  Tally any16(const raykit::Ray<float>* rays, std::size_t count) const;

 private:
  void check(const char* call) const;

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double build_seconds_ = 0;
};

}  // namespace raykit_bench
