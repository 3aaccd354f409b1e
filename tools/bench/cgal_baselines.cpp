// The CGAL anchors (cgal_baselines.hpp): the only translation unit of the benchmarks that
// compiles CGAL.
#include "cgal_baselines.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace raykit_bench {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <class Kernel, class T>
typename Kernel::Point_3 point(const raykit::Vec3<T>& p) {
  return {static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z)};
}
template <class Kernel, class T>
typename Kernel::Ray_3 ray(const raykit::Ray<T>& r) {
  const auto& d = r.dir;
  return {point<Kernel>(r.origin),
          typename Kernel::Vector_3(static_cast<double>(d.x), static_cast<double>(d.y), static_cast<double>(d.z))};
}
template <class Kernel, class T>
typename Kernel::Triangle_3 triangle(const raykit::Vec3<T>& a, const raykit::Vec3<T>& b, const raykit::Vec3<T>& c) {
  return {point<Kernel>(a), point<Kernel>(b), point<Kernel>(c)};
}

}  // namespace

struct CgalBatch::Data {
  std::vector<Epick::Ray_3> rays;
  std::vector<Epick::Triangle_3> triangles;
  std::vector<Epick::Sphere_3> spheres;
  std::vector<Epick::Plane_3> planes;
  std::vector<std::vector<Epick::Triangle_3>> fans;
  std::vector<Epeck::Ray_3> exact_rays;
  std::vector<Epeck::Triangle_3> exact_triangles;
};

template <class T>
CgalBatch::CgalBatch(const std::vector<TriangleCase<T>>& cases) : data_(std::make_unique<Data>()) {
  for (const auto& c : cases) {
    data_->rays.push_back(ray<Epick>(c.ray));
    data_->triangles.push_back(triangle<Epick>(c.tri.a, c.tri.b, c.tri.c));
    data_->exact_rays.push_back(ray<Epeck>(c.ray));
    data_->exact_triangles.push_back(triangle<Epeck>(c.tri.a, c.tri.b, c.tri.c));
  }
}

template <class T>
CgalBatch::CgalBatch(const std::vector<SphereCase<T>>& cases) : data_(std::make_unique<Data>()) {
  for (const auto& c : cases) {
    const double radius = c.sphere.radius;
    data_->rays.push_back(ray<Epick>(c.ray));
    data_->spheres.push_back({point<Epick>(c.sphere.center), radius * radius});
  }
}

template <class T>
CgalBatch::CgalBatch(const std::vector<PlaneCase<T>>& cases) : data_(std::make_unique<Data>()) {
  for (const auto& c : cases) {
    const auto& n = c.plane.normal;
    data_->rays.push_back(ray<Epick>(c.ray));
    data_->planes.push_back({static_cast<double>(n.x), static_cast<double>(n.y), static_cast<double>(n.z),
                             static_cast<double>(c.plane.d)});
  }
}

template <class T>
CgalBatch::CgalBatch(const std::vector<PolygonCase<T>>& cases) : data_(std::make_unique<Data>()) {
  for (const auto& c : cases) {
    data_->rays.push_back(ray<Epick>(c.ray));
    std::vector<Epick::Triangle_3> fan;
    for (std::size_t i = 1; i + 1 < c.vertices.size(); ++i) {
      const Epick::Triangle_3 t = triangle<Epick>(c.vertices[0], c.vertices[i], c.vertices[i + 1]);
      if (!t.is_degenerate()) fan.push_back(t);
    }
    data_->fans.push_back(std::move(fan));
  }
}

CgalBatch::CgalBatch(CgalBatch&&) noexcept = default;
CgalBatch& CgalBatch::operator=(CgalBatch&&) noexcept = default;
CgalBatch::~CgalBatch() = default;

std::size_t CgalBatch::size() const noexcept { return data_->rays.size(); }
bool CgalBatch::has_epeck() const noexcept { return !data_->exact_rays.empty(); }

std::size_t CgalBatch::epick_do_intersect() const {
  const Data& data = *data_;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < data.rays.size(); ++i) {
    const Epick::Ray_3& r = data.rays[i];
    if (!data.triangles.empty()) {
      hits += CGAL::do_intersect(r, data.triangles[i]);
    } else if (!data.spheres.empty()) {
      hits += CGAL::do_intersect(r, data.spheres[i]);
    } else if (!data.planes.empty()) {
      hits += CGAL::do_intersect(r, data.planes[i]);
    } else {
      for (const Epick::Triangle_3& t : data.fans[i]) {
        if (CGAL::do_intersect(r, t)) {
          ++hits;
          break;
        }
      }
    }
  }
  return hits;
}

std::size_t CgalBatch::epeck_intersection() const {
  const Data& data = *data_;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < data.exact_rays.size(); ++i) {
    hits += static_cast<bool>(CGAL::intersection(data.exact_rays[i], data.exact_triangles[i]));
  }
  return hits;
}

template CgalBatch::CgalBatch(const std::vector<TriangleCase<float>>&);
template CgalBatch::CgalBatch(const std::vector<TriangleCase<double>>&);
template CgalBatch::CgalBatch(const std::vector<SphereCase<float>>&);
template CgalBatch::CgalBatch(const std::vector<SphereCase<double>>&);
template CgalBatch::CgalBatch(const std::vector<PlaneCase<float>>&);
template CgalBatch::CgalBatch(const std::vector<PlaneCase<double>>&);
template CgalBatch::CgalBatch(const std::vector<PolygonCase<float>>&);
template CgalBatch::CgalBatch(const std::vector<PolygonCase<double>>&);

}  // namespace raykit_bench
