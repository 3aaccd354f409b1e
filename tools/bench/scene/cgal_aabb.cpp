#include "cgal_aabb.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <vector>

namespace raykit_bench {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const raykit::Vec3<double>& p) { return {p.x, p.y, p.z}; }

// The ray parameter of a point on the ray.
double parameter(const raykit::Ray<double>& ray, const Point& p) {
  const raykit::Vec3<double> offset{p.x() - ray.origin.x, p.y() - ray.origin.y, p.z() - ray.origin.z};
  return raykit::dot(offset, ray.dir) / raykit::dot(ray.dir, ray.dir);
}

}  // namespace

struct CgalAabbTree::Impl {
  Triangles triangles;
  Tree tree;
};

CgalAabbTree::CgalAabbTree(const ObjMesh& mesh) : impl_(std::make_unique<Impl>()) {
  const auto start = Clock::now();
  impl_->triangles.reserve(mesh.triangles.size());
  for (const auto& [a, b, c] : mesh.triangles) {
    impl_->triangles.emplace_back(point(mesh.positions[a]), point(mesh.positions[b]), point(mesh.positions[c]));
  }
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  build_seconds_ = seconds_since(start);
}

CgalAabbTree::~CgalAabbTree() = default;

Tally CgalAabbTree::closest(const raykit::Ray<double>* rays, std::size_t count) const {
  Tally tally;
  for (std::size_t i = 0; i < count; ++i) {
    const raykit::Ray<double>& ray = rays[i];
    const Kernel::Ray_3 query(point(ray.origin), Kernel::Vector_3(ray.dir.x, ray.dir.y, ray.dir.z));
    const auto hit = impl_->tree.first_intersection(query);
    if (!hit) continue;
    // A point, or a segment when the ray runs in the triangle's plane: its end nearer the origin.
    double t = 0;
    if (const Point* p = boost::get<Point>(&hit->first)) {
      t = parameter(ray, *p);
    } else if (const auto* segment = boost::get<Kernel::Segment_3>(&hit->first)) {
      t = std::min(parameter(ray, segment->source()), parameter(ray, segment->target()));
    }
    tally = tally + Tally{1, t};
  }
  return tally;
}

Tally CgalAabbTree::any(const raykit::Ray<double>* rays, std::size_t count) const {
  Tally tally;
  for (std::size_t i = 0; i < count; ++i) {
    const raykit::Ray<double>& ray = rays[i];
    const raykit::Vec3<double> start = ray.origin + ray.tmin * ray.dir;
    if (std::isinf(ray.tmax)) {
      tally.hits += impl_->tree.do_intersect(Kernel::Ray_3(point(start), Kernel::Vector_3(ray.dir.x, ray.dir.y, ray.dir.z)));
    } else {
      tally.hits += impl_->tree.do_intersect(Kernel::Segment_3(point(start), point(ray.origin + ray.tmax * ray.dir)));
    }
  }
  return tally;
}

}  // namespace raykit_bench
