// raykit::scene internals — the state of one query: the caller's ray, the kernel, and the answer
// the callbacks build (the closest hit, any hit, or every hit).
//
// QueryContext extends RTCIntersectContext: Embree hands the very pointer given to
// rtcIntersect1 / rtcOccluded1 to every callback, so the callbacks decide on the caller's ray,
// never on Embree's float copy.
#pragma once

#include <embree3/rtcore.h>

#include <new>
#include <vector>

#include "closest_hit.hpp"
#include "embree_space.hpp"
#include "kernel_methods.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle.hpp"

namespace raykit::scene_detail {

enum class Mode { closest, any, all };

template <class T>
struct QueryContext : RTCIntersectContext {
  QueryContext(const Ray<T>& ray_, Kernel kernel_, Mode mode_) noexcept
      : RTCIntersectContext{}, ray(ray_), kernel(kernel_), mode(mode_), closest(ray_, is_exact(kernel_)) {
    rtcInitIntersectContext(this);
    if (kernel == Kernel::watertight) shear = detail::watertight_shear(ray.dir);
  }

  // Records a hit (`triangle`: the triangle it is on, for a mesh hit); true when it changed the
  // answer (a new best, the first hit, any hit for all_hits).
  bool offer(const Candidate<T>& candidate, const Triangle<T>* triangle = nullptr) noexcept {
    switch (mode) {
      case Mode::closest:
        try {
          return closest.offer(candidate, triangle);
        } catch (const std::bad_alloc&) {
          out_of_memory = true;  // rethrown after the query: never through Embree's C frames
          return false;
        }
      case Mode::any:
        found = true;
        return true;
      case Mode::all:
        try {
          hits.push_back(candidate);
        } catch (const std::bad_alloc&) {
          out_of_memory = true;  // rethrown after the query: never through Embree's C frames
        }
        return true;
    }
    return false;
  }
  [[nodiscard]] bool done() const noexcept { return mode == Mode::any && found; }

  const Ray<T>& ray;
  Kernel kernel;
  Mode mode;
  // The ray-only part of watertight (Woop et al.'s permutation and shear), once per query as
  // in Embree's ray precalculation, for every triangle the query tests (triangle_hit); with
  // embree_native only for a brute-force query (Scene<T>::Impl::brute_force).
  detail::WatertightShear<T> shear{};
  EmbreeRay embree;
  ClosestHit<T> closest;  // the closest mode's answer (closest_hit.hpp)
  bool found = false;
  std::vector<Candidate<T>> hits;
  bool out_of_memory = false;
};

}  // namespace raykit::scene_detail
