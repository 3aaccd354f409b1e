// fuzz_oracle: differential fuzzing of every exact method against raykit::oracle (CGAL, exact):
// triangle exact, exact_half_open and classify, sphere, plane and polygon exact, float and
// double, on every family of fuzz_support.hpp. Required: the same hit/miss (exact_half_open:
// its hits are exact hits, and it hits every interior crossing strictly inside the range), t
// within 2 ulp of the oracle's correctly rounded t wherever the hit is not coplanar; a triangle or
// plane exact hit whose exact t exceeds T's range at t = +-max (DESIGN.md section 3). Inputs the
// oracle rejects (it throws std::exception) are skipped. The triangle cases also check
// closest_point at the ray's origin against the oracle's exact distance (within 1 ulp) and
// solid_angle there against the oracle's (within its error bound).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "raykit/oracle.hpp"

namespace {

using namespace raykit_fuzz;
namespace oracle = raykit::oracle;

template <class T>
void require_close(const char* what, T t, T oracle_t, const std::string& inputs) {
  const double error = raykit_test::ulp_error(t, oracle_t);
  require(error <= 2, what, inputs + "\n  t " + hex(t) + ", oracle " + hex(oracle_t) + " (" + std::to_string(error) + " ulp)");
}

// The oracle rounds an exact t beyond T's range to +-inf; the exact methods report such a hit at
// +-max (DESIGN.md section 3).
template <class T, class Hit>
void require_hit_at_max(const char* what, const std::optional<Hit>& hit, T oracle_t, const std::string& inputs) {
  const T expected = std::copysign(std::numeric_limits<T>::max(), oracle_t);
  require(hit && hit->t == expected, what, inputs + "\n  t " + (hit ? hex(hit->t) : std::string("miss")) + ", oracle " + hex(oracle_t));
}

template <class T>
void check(const families::TriangleCase<T>& c, const std::string& inputs) {
  const oracle::TriangleAnswer<T> o = oracle::intersect(c.ray, c.tri);
  const std::string where = inputs + "\n" + oracle::explain(c.ray, c.tri);
  if (o.hit && !std::isfinite(o.t)) {
    require_hit_at_max("triangle exact: a t beyond T's range is a hit at +-max",
                       raykit::intersect(c.ray, c.tri, raykit::exact), o.t, where);
    return;
  }
  const auto exact = raykit::intersect(c.ray, c.tri, raykit::exact);
  require(exact.has_value() == o.hit, "triangle exact agrees with the oracle", where);
  if (exact && !o.coplanar) {
    require_close("triangle exact t within 2 ulp", exact->t, o.t, where);
    require_close("triangle exact b0 within 2 ulp", exact->b0, o.b0, where);
    require_close("triangle exact b1 within 2 ulp", exact->b1, o.b1, where);
    require_close("triangle exact b2 within 2 ulp", exact->b2, o.b2, where);
  }
  require(static_cast<int>(raykit::classify(c.ray, c.tri)) == static_cast<int>(o.relation),
          "classify agrees with the oracle's relation", where);
  const auto half_open = raykit::intersect(c.ray, c.tri, raykit::exact_half_open);
  const bool must_hit = o.hit && o.relation == oracle::Relation::interior && !o.t_at_bound;
  require(!must_hit || half_open, "exact_half_open hits every interior crossing inside the range", where);
  require(!half_open || (o.hit && !o.coplanar), "exact_half_open hits only where exact hits off the plane", where);
  if (half_open) require_close("exact_half_open t within 2 ulp", half_open->t, o.t, where);
  // The closest point of the triangle to the ray's origin (raykit/triangle/closest_point.hpp):
  // its distance within 1 ulp of the oracle's correctly rounded one, barycentrics >= 0.
  const auto closest = raykit::closest_point(c.ray.origin, c.tri);
  const bool finite = raykit::is_finite(c.ray.origin) && raykit::is_finite(c.tri.a) && raykit::is_finite(c.tri.b) &&
                      raykit::is_finite(c.tri.c);
  require(closest.has_value() == finite, "closest_point answers exactly the finite points and triangles", where);
  if (!finite) return;
  const T distance = oracle::distance(c.ray.origin, c.tri);
  const double error = raykit_test::ulp_error(closest->distance, distance);
  require(error <= 1, "closest_point distance within 1 ulp",
          where + "\n  distance " + hex(closest->distance) + ", oracle " + hex(distance) + " (" + std::to_string(error) + " ulp)");
  require(closest->b0 >= 0 && closest->b1 >= 0 && closest->b2 >= 0, "closest_point barycentrics >= 0", where);
  // The solid angle at the ray's origin (raykit/triangle/solid_angle.hpp): within its own error
  // bound of the oracle's (MPFR from the exact differences; its own error is below 2^-52 of the
  // angle unless p is within about 2^-250 of an edge, where the bound is 4 pi anyway).
  const auto angle = raykit::solid_angle(c.ray.origin, c.tri);
  require(angle.has_value(), "solid_angle answers the finite points and triangles", where);
  const double exact_angle = oracle::solid_angle(c.ray.origin, c.tri);
  require(std::abs(angle->value - exact_angle) <= angle->error_bound + 0x1p-52 * std::abs(exact_angle),
          "solid_angle within its error bound",
          where + "\n  solid angle " + hex(angle->value) + ", oracle " + hex(exact_angle) + ", bound " +
              hex(angle->error_bound));
}

template <class T>
void check(const families::SphereCase<T>& c, const std::string& inputs) {
  const oracle::SphereAnswer<T> o = oracle::intersect(c.ray, c.sphere);
  const auto exact = raykit::intersect(c.ray, c.sphere, raykit::exact);
  if (o.hit && !std::isfinite(o.t)) {
    require_hit_at_max("sphere exact: a root beyond T's range is a hit at +-max", exact, o.t, inputs);
    return;
  }
  require(exact.has_value() == o.hit, "sphere exact agrees with the oracle", inputs);
  if (exact) require_close("sphere exact t within 2 ulp", exact->t, o.t, inputs);
}

template <class T>
void check(const families::PlaneCase<T>& c, const std::string& inputs) {
  const oracle::PlaneAnswer<T> o = oracle::intersect(c.ray, c.plane);
  const auto exact = raykit::intersect(c.ray, c.plane, raykit::exact);
  if (o.hit && !std::isfinite(o.t) && !o.in_plane) {
    require_hit_at_max("plane exact: a t beyond T's range is a hit at +-max", exact, o.t, inputs);
    return;
  }
  require(exact.has_value() == o.hit, "plane exact agrees with the oracle", inputs);
  if (exact && std::isfinite(o.t)) require_close("plane exact t within 2 ulp", exact->t, o.t, inputs);
}

template <class T>
void check(const families::PolygonCase<T>& c, const std::string& inputs) {
  const PolygonView<T> polygon{c.vertices.data(), c.vertices.size()};
  const oracle::PolygonAnswer<T> o = oracle::intersect(c.ray, polygon);
  if (!o.zero_area && !o.planar) return;  // not exactly coplanar: the oracle's own definition
  const auto exact = raykit::intersect(c.ray, polygon, raykit::exact);
  if (o.hit && !std::isfinite(o.t)) {
    require_hit_at_max("polygon exact: a t beyond T's range is a hit at +-max", exact, o.t, inputs);
    return;
  }
  require(exact.has_value() == o.hit, "polygon exact agrees with the oracle", inputs);
  if (exact && !o.coplanar) require_close("polygon exact t within 2 ulp", exact->t, o.t, inputs);
}

template <class Family, class T, class Make>
void run_one(int family, FuzzInput& in, Make make) {
  const auto f = static_cast<Family>(family % static_cast<int>(Family::count));
  const auto c = make(f, in);
  try {
    check<T>(c, describe(name(f), c));
  } catch (const std::exception&) {
    // the oracle rejects this input (or found its two evaluations disagreeing): not raykit's case
  }
}

template <class T>
void run(int selector, FuzzInput& in) {
  switch (selector % 4) {
    case 0: return run_one<TriangleFamily, T>(selector / 4, in, triangle_case<T>);
    case 1: return run_one<SphereFamily, T>(selector / 4, in, sphere_case<T>);
    case 2: return run_one<PlaneFamily, T>(selector / 4, in, plane_case<T>);
    default: return run_one<PolygonFamily, T>(selector / 4, in, polygon_case<T>);
  }
}

}  // namespace

// The first byte: bit 0 the precision, bits 1-2 the primitive, the rest the family.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const Header header = read_header(in, 128);
  if (header.use_double) {
    run<double>(header.family, in);
  } else {
    run<float>(header.family, in);
  }
  return 0;
}
