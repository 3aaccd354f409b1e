// raykit::oracle — every use of CGAL's geometric kernel, in one translation unit so its templates
// are compiled once: Exact_predicates_exact_constructions_kernel (Epeck), whose points built
// from doubles and from the exact sums o + t d are exact, and whose predicates are exact.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <cmath>

#include "internal.hpp"

namespace raykit::oracle::detail {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

// The kernel's exact field type as an mpq_t: gmpxx's mpq_class or CGAL::Gmpq, as CGAL was
// configured (CGAL_USE_GMPXX here).
[[maybe_unused]] void store(const mpq_class& exact, mpq_t result) { mpq_set(result, exact.get_mpq_t()); }
[[maybe_unused]] void store(const CGAL::Gmpq& exact, mpq_t result) { mpq_set(result, exact.mpq()); }

Point point(const Vec3<double>& p) { return Point(p.x, p.y, p.z); }
Vector vector(const Vec3<double>& v) { return Vector(v.x, v.y, v.z); }

// o + t d, exactly (t == 0 is o itself, without a construction).
Point point_at(const RayD& ray, double t) {
  if (t == 0) return point(ray.o);
  return point(ray.o) + FT(t) * vector(ray.d);
}

// Calls f with the CGAL object of the ray's span: Point_3, Segment_3, Ray_3 or Line_3.
template <class F>
auto with_span(const RayD& ray, F&& f) {
  switch (span_of(ray.tmin, ray.tmax)) {
    case Span::point:
      return f(point_at(ray, ray.tmin));
    case Span::segment:
      return f(Kernel::Segment_3(point_at(ray, ray.tmin), point_at(ray, ray.tmax)));
    case Span::forward_ray:
      return f(Kernel::Ray_3(point_at(ray, ray.tmin), vector(ray.d)));
    case Span::backward_ray:
      return f(Kernel::Ray_3(point_at(ray, ray.tmax), -vector(ray.d)));
    case Span::line:
      return f(Kernel::Line_3(point(ray.o), vector(ray.d)));
    case Span::empty:
      break;
  }
  oracle_bug("with_span called on an empty span");
}

}  // namespace

void cgal_squared_distance_triangle(const Vec3<double>& p, const Vec3<double>& a,
                                    const Vec3<double>& b, const Vec3<double>& c, mpq_t result) {
  const FT squared = CGAL::squared_distance(point(p), Kernel::Triangle_3(point(a), point(b), point(c)));
  store(CGAL::exact(squared), result);
}

bool cgal_do_intersect_triangle(const RayD& ray, const Vec3<double>& a, const Vec3<double>& b,
                                const Vec3<double>& c) {
  const Kernel::Triangle_3 triangle(point(a), point(b), point(c));
  return with_span(ray, [&](const auto& object) -> bool {
    using Object = std::decay_t<decltype(object)>;
    if constexpr (std::is_same_v<Object, Point>) {
      return triangle.has_on(object);
    } else {
      return CGAL::do_intersect(object, triangle);
    }
  });
}

bool cgal_do_intersect_sphere(const RayD& ray, const Vec3<double>& center, double radius) {
  const FT r(radius);
  const Kernel::Sphere_3 sphere(point(center), r * r);
  return with_span(ray, [&](const auto& object) -> bool {
    using Object = std::decay_t<decltype(object)>;
    if constexpr (std::is_same_v<Object, Point>) {
      return sphere.has_on_boundary(object);
    } else {
      return CGAL::do_intersect(object, sphere);
    }
  });
}

bool cgal_do_intersect_plane(const RayD& ray, const Vec3<double>& normal, double offset) {
  const Kernel::Plane_3 plane(normal.x, normal.y, normal.z, offset);
  return with_span(ray, [&](const auto& object) -> bool {
    using Object = std::decay_t<decltype(object)>;
    if constexpr (std::is_same_v<Object, Point>) {
      return plane.has_on(object);
    } else {
      return CGAL::do_intersect(object, plane);
    }
  });
}

}  // namespace raykit::oracle::detail
