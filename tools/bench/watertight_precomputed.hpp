// A proposed variant of raykit's watertight test, benchmarked only (never in include/raykit):
// the ray-only part of Woop, Benthin & Wald 2013 (the axis permutation kx, ky, kz and the
// shear Sx, Sy, Sz: three divisions and the dominant-axis branches) computed once per ray, as
// Embree does in its ray precalculation, so a BVH traversal that tests k triangles per ray
// pays it once instead of k times. The per-triangle part is raykit's own code path:
// the same sheared coordinates, edge functions, wider fallback and detail::watertight_finish,
// so hits are bit-identical to intersect(ray, tri, raykit::watertight). One change: the
// permuted components are read by indexed loads (see intersect_sheared).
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
  std::size_t kx, ky, kz;
  T Sx, Sy, Sz;
};

template <class T>
ShearedRay<T> shear(const raykit::Ray<T>& ray) {
  const raykit::Vec3<T>& d = ray.dir;
  const std::size_t kz = raykit::dominant_axis(d);
  std::size_t kx = (kz + 1) % 3;
  std::size_t ky = (kx + 1) % 3;
  if (d[kz] < 0) std::swap(kx, ky);
  return {ray, kx, ky, kz, d[kx] / d[kz], d[ky] / d[kz], T(1) / d[kz]};
}

template <class T>
std::optional<raykit::TriangleHit<T>> intersect_sheared(const ShearedRay<T>& sheared,
                                                        const raykit::Triangle<T>& tri) noexcept {
  const raykit::Ray<T>& ray = sheared.ray;
  const std::size_t kx = sheared.kx, ky = sheared.ky, kz = sheared.kz;
  const T Sx = sheared.Sx, Sy = sheared.Sy, Sz = sheared.Sz;
  // Arrays indexed by the permutation: an indexed load, where Vec3::operator[] compiles to a
  // chain of compare-and-branch that mispredicts whenever consecutive rays differ in kz.
  const auto relative = [&](const raykit::Vec3<T>& p) {
    return std::array<T, 3>{p.x - ray.origin.x, p.y - ray.origin.y, p.z - ray.origin.z};
  };
  const std::array<T, 3> A = relative(tri.a), B = relative(tri.b), C = relative(tri.c);
  const T Ax = A[kx] - Sx * A[kz], Ay = A[ky] - Sy * A[kz];
  const T Bx = B[kx] - Sx * B[kz], By = B[ky] - Sy * B[kz];
  const T Cx = C[kx] - Sx * C[kz], Cy = C[ky] - Sy * C[kz];
  const T U = Cx * By - Cy * Bx;
  const T V = Ax * Cy - Ay * Cx;
  const T W = Bx * Ay - By * Ax;
  const T Az = Sz * A[kz], Bz = Sz * B[kz], Cz = Sz * C[kz];
  namespace detail = raykit::detail;
  if (U == 0 || V == 0 || W == 0) {
    using Wide = detail::wider_t<T>;
    const Wide wAx = Ax, wAy = Ay, wBx = Bx, wBy = By, wCx = Cx, wCy = Cy;
    return detail::valid_hit(ray, tri,
                             detail::watertight_finish<T, Wide>(ray, raykit::Cull::none, wCx * wBy - wCy * wBx,
                                                                wAx * wCy - wAy * wCx, wBx * wAy - wBy * wAx, Az,
                                                                Bz, Cz));
  }
  return detail::valid_hit(ray, tri, detail::watertight_finish<T, T>(ray, raykit::Cull::none, U, V, W, Az, Bz, Cz));
}

}  // namespace raykit_bench
