// A proposed variant of raykit's watertight test, benchmarked only (never in include/raykit):
// the ray-only part of Woop, Benthin & Wald 2013 (the axis permutation kx, ky, kz and the
// shear Sx, Sy, Sz: three divisions and the dominant-axis selection) computed once per ray, as
// Embree does in its ray precalculation, so a BVH traversal that tests k triangles per ray
// pays it once instead of k times. Both parts are raykit's own (detail::watertight_shear and
// detail::watertight_sheared, which intersect(ray, tri, raykit::watertight) calls in turn), so
// the hits are bit-identical; only where the shear is computed differs.
//
// The benchmark precomputes the sheared ray outside the timed loop, so its ns per test is the
// per-triangle cost with the per-ray setup fully amortised (a lower bound; with k triangles per
// ray add (setup cost) / k).
#pragma once

#include <array>
#include <optional>
#include <utility>

#include <raykit/raykit.hpp>

namespace raykit_bench {

template <class T>
struct ShearedRay {
  raykit::Ray<T> ray;
  raykit::detail::WatertightShear<T> shear;
};

template <class T>
ShearedRay<T> shear(const raykit::Ray<T>& ray) {
  return {ray, raykit::detail::watertight_shear(ray.dir)};
}

template <class T>
std::optional<raykit::TriangleHit<T>> intersect_sheared(const ShearedRay<T>& sheared,
                                                        const raykit::Triangle<T>& tri) noexcept {
  return raykit::detail::watertight_sheared(sheared.ray, sheared.shear, tri, raykit::Cull::none);
}

}  // namespace raykit_bench
