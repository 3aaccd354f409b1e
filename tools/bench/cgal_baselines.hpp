// The CGAL anchors of the kernel benchmarks, compiled once in cgal_baselines.cpp (CGAL's
// templates are slow to compile and CGAL's usage requirements, -frounding-math among them,
// must not reach the raykit kernels being timed). A batch converts a workload to CGAL objects
// once; each call then runs the whole batch, so the call overhead is spread over thousands of
// tests and the timing is CGAL's.
//
//   epick_do_intersect()  Exact_predicates_inexact_constructions_kernel do_intersect(Ray_3, X)
//                         for X = Triangle_3, Sphere_3 (squared radius rounded to double),
//                         Plane_3; a polygon is its fan of Triangle_3 (0, i, i + 1), the
//                         degenerate fan triangles left out, stopping at the first hit.
//   epeck_intersection()  Exact_predicates_exact_constructions_kernel intersection(Ray_3,
//                         Triangle_3) (triangles only): the exact intersection object.
//
// CGAL sees the ray from its origin on, [0, inf): the workloads' other bounds (some oracle
// cases have them) are ignored, so hit counts can differ from raykit's there.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "kernel_workloads.hpp"

namespace raykit_bench {

class CgalBatch {
 public:
  template <class T>
  explicit CgalBatch(const std::vector<TriangleCase<T>>& cases);
  template <class T>
  explicit CgalBatch(const std::vector<SphereCase<T>>& cases);
  template <class T>
  explicit CgalBatch(const std::vector<PlaneCase<T>>& cases);
  template <class T>
  explicit CgalBatch(const std::vector<PolygonCase<T>>& cases);
  CgalBatch(CgalBatch&&) noexcept;
  CgalBatch& operator=(CgalBatch&&) noexcept;
  ~CgalBatch();

  [[nodiscard]] std::size_t size() const noexcept;
  // How many of the batch's rays hit.
  [[nodiscard]] std::size_t epick_do_intersect() const;
  [[nodiscard]] std::size_t epeck_intersection() const;  // triangle batches only, else 0
  [[nodiscard]] bool has_epeck() const noexcept;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace raykit_bench
