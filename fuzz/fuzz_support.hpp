// Shared by the fuzz targets: a reader that turns fuzz bytes into the parameters of the
// [oracle] suite's exact constructions (tests/support/oracle_families.hpp), the case families
// per primitive, and the property checks that abort with a reproducer.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "property.hpp"
#include "raykit/raykit.hpp"
#include "support/hexfloat.hpp"
#include "support/oracle_families.hpp"

namespace raykit_fuzz {

using raykit::Plane;
using raykit::PolygonView;
using raykit::Ray;
using raykit::Sphere;
using raykit::Triangle;
using raykit::Vec3;
using raykit_test::hex;
namespace families = raykit_test::families;

// The byte reader. It offers the interface of raykit_test::Random, so the suite's families run
// on it unchanged, but each decision takes only the bytes it needs (one byte for a small range),
// which keeps libFuzzer's mutations structural. It never reads past the end: once the bytes
// are used up it continues with a SplitMix64 stream seeded by the input, because some
// constructions retry until they get, say, two non-parallel vectors, and all-zero answers would
// retry forever.
class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    for (std::size_t i = 0; i < size; ++i) fallback_ = (fallback_ ^ data[i]) * 1099511628211ULL;
  }

  std::uint8_t byte() {
    if (position_ < size_) return data_[position_++];
    fallback_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = fallback_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<std::uint8_t>(z ^ (z >> 31));
  }
  std::uint64_t bits(int byte_count) {
    std::uint64_t value = 0;
    for (int k = 0; k < byte_count; ++k) value = (value << 8) | byte();
    return value;
  }
  std::uint64_t next() { return bits(8); }

  // uniform integer in [lo, hi], from as few bytes as the range needs
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;
    int byte_count = 1;
    while (byte_count < 8 && (range >> (8 * byte_count)) != 0) ++byte_count;
    const std::uint64_t value = bits(byte_count);
    return lo + static_cast<std::int64_t>(range == 0 ? value : value % range);
  }
  double unit() { return static_cast<double>(bits(4)) * 0x1p-32; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double p) { return byte() < p * 256; }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  double sign() { return (byte() & 1) ? 1.0 : -1.0; }

  // The next sizeof(T) bytes as a T, bit for bit (any NaN payload, subnormal or infinity).
  template <class T>
  T raw() {
    using Bits = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
    const Bits value = static_cast<Bits>(bits(sizeof(T)));
    T x;
    std::memcpy(&x, &value, sizeof x);
    return x;
  }

  // The values where floating point misbehaves; each family can plant them anywhere.
  template <class T>
  T special() {
    using L = std::numeric_limits<T>;
    const T table[] = {T(0),          -T(0),         L::denorm_min(), -L::denorm_min(), L::min(),
                       -L::min(),     L::max(),      L::lowest(),     L::infinity(),    -L::infinity(),
                       L::quiet_NaN(), L::epsilon(), T(1),            -T(1),            L::min() / 3};
    return table[integer(0, sizeof table / sizeof table[0] - 1)];
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  std::uint64_t fallback_ = 1469598103934665603ULL;
};

// ---- the property check ---------------------------------------------------------------------

// require (property.hpp): the case is printed in hexadecimal floating point (printf's %a, exact).

template <class T>
const char* precision_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// DESIGN.md section 3: such a ray never hits.
template <class T>
bool invalid_ray(const Ray<T>& ray) {
  const auto finite = [](const Vec3<T>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  return !finite(ray.origin) || !finite(ray.dir) || raykit::is_zero(ray.dir) || std::isnan(ray.tmin) ||
         std::isnan(ray.tmax) || ray.tmin > ray.tmax;
}

// Every hit of every method: the ray is valid, t is finite and within [tmin, tmax].
template <class T, class Hit>
void require_valid_hit(const char* method, const std::optional<Hit>& hit, const Ray<T>& ray,
                       const std::string& inputs) {
  if (!hit) return;
  const std::string where = std::string(method) + "\n" + inputs + "\n  hit t " + hex(hit->t);
  require(!invalid_ray(ray), "an invalid ray never hits", where);
  require(std::isfinite(hit->t), "a hit has a finite t", where);
  require(ray.tmin <= hit->t && hit->t <= ray.tmax, "a hit has tmin <= t <= tmax", where);
}

// ---- the cases ------------------------------------------------------------------------------

// Every scalar of a case, so the raw and special-value families can write any of them.
template <class T>
std::vector<T*> scalars(Ray<T>& ray) {
  return {&ray.origin.x, &ray.origin.y, &ray.origin.z, &ray.dir.x, &ray.dir.y, &ray.dir.z, &ray.tmin, &ray.tmax};
}
template <class T>
void add(std::vector<T*>& to, Vec3<T>& v) {
  to.insert(to.end(), {&v.x, &v.y, &v.z});
}
template <class T>
std::vector<T*> scalars(families::TriangleCase<T>& c) {
  std::vector<T*> s = scalars(c.ray);
  add(s, c.tri.a), add(s, c.tri.b), add(s, c.tri.c);
  return s;
}
template <class T>
std::vector<T*> scalars(families::SphereCase<T>& c) {
  std::vector<T*> s = scalars(c.ray);
  add(s, c.sphere.center);
  s.push_back(&c.sphere.radius);
  return s;
}
template <class T>
std::vector<T*> scalars(families::PlaneCase<T>& c) {
  std::vector<T*> s = scalars(c.ray);
  add(s, c.plane.normal);
  s.push_back(&c.plane.d);
  return s;
}
template <class T>
std::vector<T*> scalars(families::PolygonCase<T>& c) {
  std::vector<T*> s = scalars(c.ray);
  for (Vec3<T>& v : c.vertices) add(s, v);
  return s;
}

// "raw": every scalar straight from the bytes (the tests' reproducers are stored this way).
template <class T, class Case>
Case& fill_raw(FuzzInput& in, Case& c) {
  for (T* x : scalars(c)) *x = in.raw<T>();
  return c;
}
// "special values": one to three scalars of a well-formed case replaced by ±0, subnormals,
// FLT_MAX/DBL_MAX, ±Inf or NaN.
template <class T, class Case>
Case& plant_specials(FuzzInput& in, Case& c) {
  std::vector<T*> s = scalars(c);
  for (std::int64_t k = in.integer(1, 3); k > 0; --k) {
    *s[static_cast<std::size_t>(in.integer(0, static_cast<std::int64_t>(s.size()) - 1))] = in.special<T>();
  }
  return c;
}

// Behind the origin: the same line reversed, so the crossing lies at negative t; sometimes with
// tmin = -inf (the crossing is then in range again) to cover both answers.
template <class T>
void reverse(FuzzInput& in, Ray<T>& ray) {
  ray.dir = -ray.dir;
  ray.tmin = in.chance(0.25) ? -std::numeric_limits<T>::infinity() : T(0);
  ray.tmax = std::numeric_limits<T>::infinity();
}

enum class TriangleFamily {
  raw, generic, grazing_coplanar, parallel, behind_origin, edge, vertex, origin_on_surface,
  degenerate, extreme, special, count
};
inline const char* name(TriangleFamily f) {
  constexpr const char* names[] = {"raw",  "generic", "grazing/coplanar", "parallel", "behind-origin", "edge",
                                   "vertex", "origin-on-surface", "degenerate", "extreme", "special"};
  return names[static_cast<int>(f)];
}

template <class T>
families::TriangleCase<T> triangle_case(TriangleFamily family, FuzzInput& in) {
  using families::Grid;
  families::TriangleCase<T> c{};
  switch (family) {
    case TriangleFamily::raw: return fill_raw<T>(in, c);
    case TriangleFamily::generic: return families::triangle_generic<T>(in);
    case TriangleFamily::grazing_coplanar: return families::triangle_coplanar<T>(in);
    case TriangleFamily::parallel: return families::triangle_parallel<T>(in);
    case TriangleFamily::behind_origin: {
      c = families::triangle_bounds<T>(in);
      if (in.chance(0.5)) reverse(in, c.ray);
      return c;
    }
    case TriangleFamily::edge: return families::triangle_edge<T>(in);
    case TriangleFamily::vertex: return families::triangle_vertex<T>(in);
    case TriangleFamily::origin_on_surface: {
      // an exact point of the closed triangle (dyadic barycentrics on the grid) as the origin
      c = families::triangle_bounds<T>(in);
      const int half = Grid<T>::lerp_bits / 2;
      const T s = in.chance(0.3) ? T(0) : families::dyadic_fraction<T>(in, half);
      const T r = in.chance(0.3) ? T(0) : families::dyadic_fraction<T>(in, half) * (1 - s);
      c.ray.origin = c.tri.a + s * (c.tri.b - c.tri.a) + r * (c.tri.c - c.tri.a);
      c.ray.tmin = in.chance(0.3) ? -T(0) : T(0);
      c.ray.tmax = std::numeric_limits<T>::infinity();
      return c;
    }
    case TriangleFamily::degenerate: return families::triangle_degenerate<T>(in);
    case TriangleFamily::extreme: return families::triangle_extreme_scale<T>(in);
    default: c = families::triangle_generic<T>(in); return plant_specials<T>(in, c);
  }
}

enum class SphereFamily { raw, generic, tangent, behind_origin, origin_on_surface, far, extreme_degenerate, special, count };
inline const char* name(SphereFamily f) {
  constexpr const char* names[] = {"raw", "generic", "grazing/tangent", "behind-origin", "origin-on-surface",
                                   "far (nearly tangent)", "extreme/degenerate", "special"};
  return names[static_cast<int>(f)];
}

template <class T>
families::SphereCase<T> sphere_case(SphereFamily family, FuzzInput& in) {
  families::SphereCase<T> c{};
  switch (family) {
    case SphereFamily::raw: return fill_raw<T>(in, c);
    case SphereFamily::generic: return families::sphere_generic<T>(in);
    case SphereFamily::tangent: return families::sphere_grazing<T>(in);
    case SphereFamily::behind_origin: {
      c = families::sphere_bounds<T>(in);
      if (in.chance(0.5)) reverse(in, c.ray);
      return c;
    }
    case SphereFamily::origin_on_surface: {
      // centre + P with |P| = r exactly (a Pythagorean quadruple) lies on the sphere
      const families::Quadruple<T> quad = families::quadruple<T>(in);
      const Vec3<T> center = families::grid3<T>(in, 0, families::Grid<T>::vertex_fraction);
      c.sphere = {center, quad.r};
      c.ray = families::make_ray<T>(center + quad.P, families::nonzero_integer3<T>(in, -5, 5));
      if (in.chance(0.3)) c.ray.tmin = -std::numeric_limits<T>::infinity();
      return c;
    }
    case SphereFamily::far: return families::sphere_far<T>(in);
    case SphereFamily::extreme_degenerate: return families::sphere_extreme_and_degenerate<T>(in);
    default: c = families::sphere_generic<T>(in); return plant_specials<T>(in, c);
  }
}

enum class PlaneFamily { raw, generic, parallel_in_plane, behind_origin, origin_on_surface, extreme, special, count };
inline const char* name(PlaneFamily f) {
  constexpr const char* names[] = {"raw", "generic", "parallel/in-plane", "behind-origin", "origin-on-surface",
                                   "extreme", "special (zero normal, NaN, Inf)"};
  return names[static_cast<int>(f)];
}

template <class T>
families::PlaneCase<T> plane_case(PlaneFamily family, FuzzInput& in) {
  families::PlaneCase<T> c{};
  switch (family) {
    case PlaneFamily::raw: return fill_raw<T>(in, c);
    case PlaneFamily::generic: return families::plane_generic<T>(in);
    case PlaneFamily::parallel_in_plane: return families::plane_parallel<T>(in);
    case PlaneFamily::behind_origin: {
      c = families::plane_bounds<T>(in);
      if (in.chance(0.5)) reverse(in, c.ray);
      return c;
    }
    case PlaneFamily::origin_on_surface: {
      const Vec3<T> p = families::grid3<T>(in, 2, families::Grid<T>::vertex_fraction);
      c.plane = families::grid_plane<T>(in, p);  // D = -n.p exactly
      c.ray = families::make_ray<T>(p, families::nonzero_integer3<T>(in, -5, 5));
      return c;
    }
    case PlaneFamily::extreme: return families::plane_extreme_scale<T>(in);
    default: {
      c = families::plane_generic<T>(in);
      if (in.chance(0.3)) c.plane.normal = {T(0), T(0), T(0)};
      return plant_specials<T>(in, c);
    }
  }
}

enum class PolygonFamily { raw, generic, edge_vertex, coplanar, behind_origin, degenerate, special, count };
inline const char* name(PolygonFamily f) {
  constexpr const char* names[] = {"raw", "generic (and extreme scale)", "edge/vertex", "grazing/coplanar",
                                   "behind-origin", "degenerate", "special"};
  return names[static_cast<int>(f)];
}

template <class T>
families::PolygonCase<T> polygon_case(PolygonFamily family, FuzzInput& in) {
  families::PolygonCase<T> c{};
  switch (family) {
    case PolygonFamily::raw:
      c.vertices.resize(static_cast<std::size_t>(in.integer(0, 8)));
      return fill_raw<T>(in, c);
    case PolygonFamily::generic: return families::polygon_generic<T>(in);
    case PolygonFamily::edge_vertex: return families::polygon_edges_vertices<T>(in);
    case PolygonFamily::coplanar: return families::polygon_coplanar<T>(in);
    case PolygonFamily::behind_origin: {
      c = families::polygon_generic<T>(in);
      reverse(in, c.ray);
      return c;
    }
    case PolygonFamily::degenerate: return families::polygon_degenerate<T>(in);
    default: c = families::polygon_generic<T>(in); return plant_specials<T>(in, c);
  }
}

// The first byte: bit 0 the precision, the rest the family (modulo the family count).
struct Header {
  bool use_double;
  int family;
};
inline Header read_header(FuzzInput& in, int family_count) {
  const std::uint8_t first = in.byte();
  return {(first & 1) != 0, (first >> 1) % family_count};
}

template <class T>
std::string describe(const char* family, const families::TriangleCase<T>& c) {
  return std::string("  ") + precision_name<T>() + ", family " + family + "\n  " + hex(c.ray) + "\n  " + hex(c.tri);
}
template <class T>
std::string describe(const char* family, const families::SphereCase<T>& c) {
  return std::string("  ") + precision_name<T>() + ", family " + family + "\n  " + hex(c.ray) + "\n  " + hex(c.sphere);
}
template <class T>
std::string describe(const char* family, const families::PlaneCase<T>& c) {
  return std::string("  ") + precision_name<T>() + ", family " + family + "\n  " + hex(c.ray) + "\n  " + hex(c.plane);
}
template <class T>
std::string describe(const char* family, const families::PolygonCase<T>& c) {
  const PolygonView<T> polygon{c.vertices.data(), c.vertices.size()};
  return std::string("  ") + precision_name<T>() + ", family " + family + "\n  " + hex(c.ray) + "\n  " + hex(polygon);
}

}  // namespace raykit_fuzz
