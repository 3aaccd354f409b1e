// fuzz_triangle: every triangle method (moller_trumbore, watertight, projected, exact,
// exact_half_open) and classify, float and double, on the case families of fuzz_support.hpp,
// plus a family of two triangles sharing an edge that the ray crosses.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "fuzz_support.hpp"

namespace {

using namespace raykit_fuzz;

// The asserted barycentric bounds of README "Accuracy" (float; double). The fast methods test
// their own barycentrics, so a returned weight below -bound or a sum off 1 by more than it is
// a wrong answer whatever the conditioning.
template <class T>
T barycentric_bound(const char* method) {
  const bool is_float = std::is_same_v<T, float>;
  if (std::string(method) == "moller_trumbore") return is_float ? T(8e-5) : T(1e-13);
  if (std::string(method) == "watertight") return is_float ? T(3e-5) : T(6e-14);
  if (std::string(method) == "projected") return is_float ? T(7e-5) : T(1e-13);
  return 4 * std::numeric_limits<T>::epsilon();  // exact methods: a few ulp of the sum
}

template <class T>
void require_barycentrics(const char* method, const std::optional<raykit::TriangleHit<T>>& hit,
                          const std::string& inputs) {
  if (!hit) return;
  const std::string where = std::string(method) + "\n" + inputs + "\n  hit b " + hex(hit->b0) + " " +
                            hex(hit->b1) + " " + hex(hit->b2);
  const T bound = barycentric_bound<T>(method);
  const bool exact_method = std::string(method).rfind("exact", 0) == 0;
  require(std::isfinite(hit->b0) && std::isfinite(hit->b1) && std::isfinite(hit->b2), "barycentrics are finite",
          where);
  const T lowest = exact_method ? T(0) : -bound;
  require(hit->b0 >= lowest && hit->b1 >= lowest && hit->b2 >= lowest,
          "each barycentric >= -(documented bound); >= 0 for the exact methods", where);
  const double sum = double(hit->b0) + double(hit->b1) + double(hit->b2);
  require(std::abs(sum - 1) <= double(bound), "barycentrics sum to 1 within the documented bound", where);
}

template <class T, class Method>
std::optional<raykit::TriangleHit<T>> checked(const char* method, const families::TriangleCase<T>& c, Method tag,
                                              const std::string& inputs) {
  const auto hit = raykit::intersect(c.ray, c.tri, tag);
  require_valid_hit(method, hit, c.ray, inputs);
  require_barycentrics<T>(method, hit, inputs);
  return hit;
}

// Whether the exact plane parameter t* = n·(a - o) / n·d of the ray's line lies within
// watertight's rounding of a finite tmin or tmax, the one place triangle/watertight.hpp allows its hit/miss
// to depend on the winding (the sums det = U + V + W and T = U Az + V Bz + W Cz round
// differently for (a, b, c) and (a, c, b)). T/det is a weighted mean of the sheared z
// coordinates Az, Bz, Cz = (vertex - o)[kz] / d[kz], so its rounding error is relative to
// their largest magnitude, not to t (a ray starting on the triangle has t* = 0 with an error of
// the vertices' scale). Window: 16 epsilon times scale = max(|t*| bound, max |vertex z|), i.e.
// 16 to 32 ulp of that scale, the asserted worst t error of watertight (16 ulp, README
// "Accuracy"). Decided exactly: sign(t* - x) by plane_parameter_compare and the exact sign of
// n·d (a ray parallel to the plane has no t*: no exemption).
template <class T>
bool exact_t_within_watertight_rounding_of_bounds(const families::TriangleCase<T>& c) {
  namespace exact = raykit::exact_arithmetic;
  const raykit::detail::ExactInput in = raykit::detail::widen_exactly(c.ray, c.tri);
  const int den_sign = exact::normal_dot_sign(in.a, in.b, in.c, in.d);
  if (den_sign == 0) return false;
  const auto compare_t = [&](double x) {  // sign(t* - x)
    return den_sign * exact::plane_parameter_compare(in.a, in.b, in.c, in.o, in.d, x);
  };
  const std::size_t kz = raykit::dominant_axis(in.d);
  double vertex_scale = 0;
  for (const Vec3<double>* v : {&in.a, &in.b, &in.c})
    vertex_scale = std::max(vertex_scale, std::abs(((*v)[kz] - in.o[kz]) / in.d[kz]));
  const auto within_window = [&](double bound) {
    if (!std::isfinite(bound)) return false;
    const double window = 16 * double(std::numeric_limits<T>::epsilon()) * std::max(vertex_scale, std::abs(bound));
    return compare_t(bound - window) >= 0 && compare_t(bound + window) <= 0;
  };
  return within_window(in.tmin) || within_window(in.tmax);
}

template <class T>
void check_triangle(const families::TriangleCase<T>& c, const std::string& inputs) {
  checked("moller_trumbore", c, raykit::moller_trumbore, inputs);
  const auto watertight = checked("watertight", c, raykit::watertight, inputs);
  checked("projected", c, raykit::projected, inputs);
  const auto exact = checked("exact", c, raykit::exact, inputs);
  const auto half_open = checked("exact_half_open", c, raykit::exact_half_open, inputs);
  const raykit::TriangleRelation relation = raykit::classify(c.ray, c.tri);

  require(!half_open || (exact && exact->t == half_open->t), "every exact_half_open hit is an exact hit, same t",
          inputs);
  require((relation != raykit::TriangleRelation::miss) == exact.has_value(), "classify hits iff exact hits",
          inputs);

  // Winding never changes a no-cull hit (README "Semantics"); Möller–Trumbore is documented to
  // flip within rounding near edges, so it is not held to this; watertight only for a t within
  // rounding of tmin or tmax (triangle/watertight.hpp), decided from the exact t.
  const families::TriangleCase<T> swapped{c.ray, {c.tri.a, c.tri.c, c.tri.b}};
  require(raykit::intersect(swapped.ray, swapped.tri, raykit::watertight).has_value() == watertight.has_value() ||
              exact_t_within_watertight_rounding_of_bounds(c),
          "swapping b and c never changes watertight's hit/miss (short of a t within rounding of tmin or tmax)",
          inputs);
  require(raykit::intersect(swapped.ray, swapped.tri, raykit::exact).has_value() == exact.has_value(),
          "swapping b and c never changes exact's hit/miss", inputs);
}

// Two triangles (p, q, r) and (q, p, s) sharing the edge pq, the ray aimed at an exact interior
// point of the edge. Small integer coordinates (scaled by a power of two) keep every product
// below exact in double, so the transversality test is exact: both normals, consistently
// oriented, have the same non-zero sign against the direction iff the two triangles project
// along the ray to opposite sides of the edge, i.e. the ray crosses the pair there, whether the
// pair is coplanar (s mirrors r through the edge) or folded.
template <class T>
void check_shared_edge(FuzzInput& in) {
  const Vec3<T> p = families::integer3<T>(in, -8, 8), q = families::integer3<T>(in, -8, 8),
                r = families::integer3<T>(in, -8, 8);
  Vec3<T> s = p + q - r;  // coplanar mirror of r
  if (in.chance(0.6)) s = s + families::integer3<T>(in, -4, 4);  // folded (or still coplanar)
  const Vec3<T> origin = families::integer3<T>(in, -16, 16);
  const Vec3<T> target = families::lerp(p, q, static_cast<T>(in.integer(1, 63)) / 64);
  const T scale = static_cast<T>(std::ldexp(1.0, static_cast<int>(in.integer(-16, 16))));
  Ray<T> ray = families::make_ray<T>(origin * scale, (target - origin) * scale);
  const Triangle<T> first{p * scale, q * scale, r * scale}, second{q * scale, p * scale, s * scale};

  const auto exact_dot = [](const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
    const Vec3<double> n = raykit::cross(raykit::convert<double>(b - a), raykit::convert<double>(c - a));
    return raykit::dot(n, raykit::convert<double>(d));
  };
  const double first_side = exact_dot(p, q, r, target - origin), second_side = exact_dot(q, p, s, target - origin);
  if (first_side == 0 || second_side == 0 || (first_side > 0) != (second_side > 0)) return;  // not transversal

  const std::string inputs = std::string("  ") + precision_name<T>() + ", family shared-edge pair\n  " + hex(ray) +
                             "\n  " + hex(first) + "\n  " + hex(second);
  const bool half_open_first = raykit::intersect(ray, first, raykit::exact_half_open).has_value();
  const bool half_open_second = raykit::intersect(ray, second, raykit::exact_half_open).has_value();
  require(half_open_first != half_open_second, "exact_half_open hits exactly one of two triangles sharing a crossed edge",
          inputs);
  require(raykit::intersect(ray, first, raykit::watertight) || raykit::intersect(ray, second, raykit::watertight),
          "watertight never misses both triangles sharing a crossed edge", inputs);
  require(raykit::intersect(ray, first, raykit::exact) && raykit::intersect(ray, second, raykit::exact),
          "exact hits both closed triangles at their shared edge", inputs);
}

template <class T>
void run(int family, FuzzInput& in) {
  constexpr int pair_family = static_cast<int>(TriangleFamily::count);
  if (family == pair_family) return check_shared_edge<T>(in);
  const auto f = static_cast<TriangleFamily>(family);
  const families::TriangleCase<T> c = triangle_case<T>(f, in);
  check_triangle(c, describe(name(f), c));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const Header header = read_header(in, static_cast<int>(TriangleFamily::count) + 1);
  if (header.use_double) {
    run<double>(header.family, in);
  } else {
    run<float>(header.family, in);
  }
  return 0;
}
