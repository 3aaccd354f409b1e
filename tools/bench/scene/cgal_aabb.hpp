// CGAL's AABB tree on Epick, the second anchor: CGAL::AABB_tree of AABB_triangle_primitive over
// the mesh's Triangle_3s; closest hit = first_intersection, any hit = do_intersect (a Ray_3, or
// a Segment_3 for a ray with a finite tmax). Double rays only (Epick is double). CGAL's types
// stay in cgal_aabb.cpp, the one translation unit that compiles them.
#pragma once

#include <memory>

#include <raykit/ray.hpp>

#include "../obj_reader.hpp"
#include "tally.hpp"

namespace raykit_bench {

class CgalAabbTree {
 public:
  // Build = the Triangle_3s, the tree and its build() (done here: the tree is otherwise built
  // lazily by the first query, which concurrent queries would race on).
  explicit CgalAabbTree(const ObjMesh& mesh);
  ~CgalAabbTree();
  CgalAabbTree(const CgalAabbTree&) = delete;
  CgalAabbTree& operator=(const CgalAabbTree&) = delete;

  [[nodiscard]] double build_seconds() const { return build_seconds_; }

  Tally closest(const raykit::Ray<double>* rays, std::size_t count) const;
  Tally any(const raykit::Ray<double>* rays, std::size_t count) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double build_seconds_ = 0;
};

}  // namespace raykit_bench
