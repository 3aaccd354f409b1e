// Test support for the sphere tests (tests/sphere_test.cpp and tests/sphere/*_test.cpp): the
// long double reference roots, ulp errors, the seeded random geometry and the case families
// (well-conditioned, far, silhouette sweep) that the method tests share.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "raykit/sphere/types.hpp"
#include "support/ulp.hpp"
#include "support/wide.hpp"

namespace raykit_test {

using raykit::Ray;
using raykit::Sphere;
using raykit::Vec3;

template <class T>
T inf() {
  return std::numeric_limits<T>::infinity();
}
template <class T>
T nan() {
  return std::numeric_limits<T>::quiet_NaN();
}

// ---- long double reference (support/wide.hpp: the vector type) ---------------------------

template <class T>
Sphere<T> narrow_sphere(const Wide& center, long double radius) {
  return {narrow<T>(center), static_cast<T>(radius)};
}

// The quadratic's roots from the widened inputs, in long double, with the well-conditioned
// formulas (Hearn-Baker discriminant, Press root); 11 (double) or 40 (float) bits more than T.
struct ReferenceRoots {
  bool real;
  long double near_root, far_root;
  long double closest_distance;  // |l|: distance from the centre to the ray's line
  long double closest_t;         // -b / A: where the line comes closest to the centre
  long double origin_distance;   // |f|: distance from the centre to the origin
};

template <class T>
ReferenceRoots reference_roots(const Ray<T>& ray, const Sphere<T>& sphere) {
  const Wide f = widen(ray.origin) - widen(sphere.center);
  const Wide d = widen(ray.dir);
  const long double r = sphere.radius;
  const long double a = dot(d, d);
  const long double b = dot(f, d);
  const long double c = dot(f, f) - r * r;
  const Wide l = f - (b / a) * d;
  const long double discriminant = a * (r * r - dot(l, l));
  ReferenceRoots roots{discriminant >= 0, 0, 0, std::sqrt(dot(l, l)), -b / a,
                       std::sqrt(dot(f, f))};
  if (roots.real) {
    const long double q = -(b + std::copysign(std::sqrt(discriminant), b));
    roots.near_root = std::min(q / a, c / q);
    roots.far_root = std::max(q / a, c / q);
  }
  return roots;
}

// The reference root this ray should report (tmin = 0, tmax = inf): the near root if it is
// ahead, else the far one, and whether it is the entry.
struct ExpectedRoot {
  long double t;
  bool entering;
};
inline ExpectedRoot expected_root(const ReferenceRoots& roots) {
  if (roots.near_root >= 0) return {roots.near_root, true};
  return {roots.far_root, false};
}

// The spacing of T's floating-point numbers at |x| (x normal in T).
template <class T>
long double ulp_of(long double x) {
  return std::ldexp(1.0L, std::ilogb(x) - (std::numeric_limits<T>::digits - 1));
}

template <class T>
long double ulp_error(T t, long double reference) {
  return std::abs(static_cast<long double>(t) - reference) / ulp_of<T>(reference);
}

struct ErrorStats {
  std::vector<long double> errors;
  void add(long double e) { errors.push_back(e); }
  long double worst() const { return *std::max_element(errors.begin(), errors.end()); }
  long double median() {
    auto middle = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
    std::nth_element(errors.begin(), middle, errors.end());
    return *middle;
  }
};

// Random geometry for the seeded families.
struct Random {
  std::mt19937_64 engine;
  explicit Random(std::uint64_t seed) : engine(seed) {}
  long double uniform(long double lo, long double hi) {
    return std::uniform_real_distribution<long double>(lo, hi)(engine);
  }
  long double log_uniform(long double lo, long double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
  Wide unit_vector() {
    std::normal_distribution<long double> gauss;
    return normalized(Wide{gauss(engine), gauss(engine), gauss(engine)});
  }
  Wide perpendicular_unit(const Wide& u) { return normalized(cross(u, unit_vector())); }
  Wide in_cube(long double half) {
    return {uniform(-half, half), uniform(-half, half), uniform(-half, half)};
  }
  Wide in_ball(long double radius) {  // uniform direction, radius uniform in [0, radius]
    return uniform(0, radius) * unit_vector();
  }
};

// ---- worked examples --------------------------------------------------------------------------

// The unit sphere at (0,0,5) and a ray from the origin along +z: f = (0,0,-5), A = 1,
// B = 2 f·d = -10, C = 25 - 1 = 24, B^2 - 4AC = 100 - 96 = 4, t = (10 -+ 2) / 2 = 4, 6.
// Stable: b = -5, l = f - (b/A) d = 0, discriminant = 1 (1 - 0) = 1, q = -(-5 - 1) = 6,
// roots q/A = 6 and C/q = 24/6 = 4. Every step is exact in float.
template <class T>
Sphere<T> unit_sphere_at_z5() {
  return {{0, 0, 5}, 1};
}

// ---- accuracy families ------------------------------------------------------------------------
// Error of t in ulps of T against the long double reference computed from the same (widened)
// inputs. The bounds the method tests assert are the measured worst cases rounded up to a power
// of two.

// Well-conditioned hits: centre in [-10,10]^3, radius in [0.5,2], |dir| in [0.5, 2]. Two
// families, measured separately because different errors dominate them:
//  - outside: the origin 2 to 10 radii from the centre, aimed at a point within 0.9 r of it (the
//    entry root). Naive's discriminant cancellation (about D / 2r ulp) dominates.
//  - inside: the origin within 0.9 r of the centre, a random direction (the exit root, t down to
//    0.025). Rounding f = origin - center (absolute eps |center|, shared by every method that
//    forms f) is large relative to a short t and dominates both methods.
//
// The errors of `method` on 20000 cases of the seeded sequence (seed 0x5eed5fe7e1: odd cases
// inside, even ones outside); every case must hit, entering as the reference says.
struct FamilyErrors {
  ErrorStats outside, inside;
};

template <class T, class Method>
FamilyErrors well_conditioned_errors(Method method) {
  Random random(0x5eed5fe7e1ULL);
  FamilyErrors errors;
  for (int i = 0; i < 20000; ++i) {
    const bool inside = i % 2 == 1;
    const Wide center = random.in_cube(10);
    const long double radius = random.uniform(0.5L, 2);
    const Sphere<T> sphere = narrow_sphere<T>(center, radius);
    Wide origin, dir;
    if (!inside) {
      origin = center + random.uniform(2, 10) * radius * random.unit_vector();
      const Wide target = center + random.in_ball(0.9L * radius);
      dir = random.uniform(0.5L, 2) * normalized(target - origin);
    } else {
      origin = center + random.in_ball(0.9L * radius);
      dir = random.uniform(0.5L, 2) * random.unit_vector();
    }
    const Ray<T> ray{narrow<T>(origin), narrow<T>(dir)};
    const ReferenceRoots roots = reference_roots(ray, sphere);
    REQUIRE(roots.real);
    const ExpectedRoot expected = expected_root(roots);
    CAPTURE(i, expected.t, expected.entering);
    REQUIRE(expected.entering == !inside);
    const auto hit = raykit::intersect(ray, sphere, method);
    REQUIRE(hit);
    REQUIRE(hit->entering == expected.entering);
    (inside ? errors.inside : errors.outside).add(ulp_error(hit->t, expected.t));
  }
  return errors;
}

// Far spheres: D / r log-uniform in [10, far_ratio<T>], closest approach <= 0.5 r, so every hit
// is well-conditioned (t ≈ D changes by eps D when the inputs change by eps D). Naive's
// discriminant B^2 - 4AC loses eps (D/r)^2 of its value, which costs about D / (2r) ulp of t;
// stable's stays at a few ulp.
template <class T>
inline constexpr long double far_ratio = std::is_same_v<T, float> ? 1e3L : 1e6L;

constexpr int far_cases = 20000;

// The errors of `method`'s entering hits on the far family (seed 0xfa75fe7e2), and its misses;
// with `must_hit` every case must be an entering hit.
struct FarErrors {
  ErrorStats errors;
  int misses = 0;
};

template <class T, class Method>
FarErrors far_errors(Method method, bool must_hit) {
  Random random(0xfa75fe7e2ULL);
  FarErrors result;
  for (int i = 0; i < far_cases; ++i) {
    const long double radius = random.uniform(0.5L, 2);
    const long double distance = radius * random.log_uniform(10, far_ratio<T>);
    const Wide origin = random.in_cube(10);
    const Wide u = random.unit_vector();
    const Wide center =
        origin + distance * u + random.uniform(0, 0.5L) * radius * random.perpendicular_unit(u);
    const Sphere<T> sphere = narrow_sphere<T>(center, radius);
    const Ray<T> ray{narrow<T>(origin), narrow<T>(random.uniform(0.5L, 2) * u)};
    const ReferenceRoots roots = reference_roots(ray, sphere);
    REQUIRE(roots.real);
    REQUIRE(roots.near_root > 0);
    CAPTURE(i, distance / radius, roots.near_root);
    const auto hit = raykit::intersect(ray, sphere, method);
    if (must_hit) {
      REQUIRE(hit);
      REQUIRE(hit->entering);
    }
    if (hit) {
      result.errors.add(ulp_error(hit->t, roots.near_root));
    } else {
      ++result.misses;
    }
  }
  return result;
}

// ---- far/small sphere sweep --------------------------------------------------------------------
// Oblique rays toward a sphere of radius r at distance D, the closest approach swept across the
// silhouette from 0.5 r to 1.5 r. The truth is the closest-approach distance of the rounded ray
// (long double, from the actual T inputs); only offsets with |offset / r - 1| > 1e-3 by that
// truth are counted.

// One far/small case: a sphere of random radius r in [0.5, 2] at distance ratio * r along a
// random unit direction u from a random origin, offset sideways by relative_offset * r, and the
// ray from that origin along u, both rounded to T. `relative` is the rounded ray's true closest
// approach (long double) over r, minus 1: negative means a hit. The sphere is ahead and the
// origin outside, so a hit is exactly closest distance <= r.
template <class T>
struct FarSphereCase {
  Sphere<T> sphere;
  Ray<T> ray;
  long double relative;
};

template <class T>
FarSphereCase<T> far_sphere_case(Random& random, long double ratio, long double relative_offset) {
  const long double radius = random.uniform(0.5L, 2);
  const Wide origin = random.in_cube(10);
  const Wide u = random.unit_vector();
  const Wide center =
      origin + ratio * radius * u + (radius * relative_offset) * random.perpendicular_unit(u);
  const Sphere<T> sphere = narrow_sphere<T>(center, radius);
  const Ray<T> ray{narrow<T>(origin), narrow<T>(u)};
  const ReferenceRoots truth = reference_roots(ray, sphere);
  REQUIRE(truth.closest_t > 0);
  REQUIRE(truth.origin_distance > sphere.radius);
  return {sphere, ray, truth.closest_distance / sphere.radius - 1};
}

struct SweepResult {
  int counted = 0;
  int wrong = 0;
};

// The sweep of 2001 offsets at one ratio (the same cases for every method of one seed): how many
// are counted and how many `method` classifies wrong.
template <class T, class Method>
SweepResult sweep(long double ratio, std::uint64_t seed, Method method) {
  constexpr int offsets = 2001;
  constexpr long double band = 1e-3L;
  Random random(seed);
  SweepResult result;
  for (int i = 0; i < offsets; ++i) {
    const FarSphereCase<T> sample =
        far_sphere_case<T>(random, ratio, 0.5L + static_cast<long double>(i) / (offsets - 1));
    if (std::abs(sample.relative) <= band) continue;
    ++result.counted;
    const bool hits = sample.relative < 0;
    if (raykit::intersect(sample.ray, sample.sphere, method).has_value() != hits) ++result.wrong;
  }
  return result;
}

// The ratios D / r of the sweep and their seeds (0x5eed50, 0x5eed51, ...).
template <class T>
std::vector<long double> sweep_ratios() {
  return std::is_same_v<T, float> ? std::vector<long double>{1e1L, 1e2L, 1e3L}
                                  : std::vector<long double>{1e1L, 1e2L, 1e3L, 1e4L, 1e6L, 1e8L, 1e10L};
}
constexpr std::uint64_t sweep_seed = 0x5eed50;

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// The well-conditioned accuracy families of `method` (named `name` in the report): prints the
// worst and median errors and checks the worst against the asserted bounds.
template <class T, class Method>
void check_well_conditioned(Method method, const char* name, long double outside_bound,
                            long double inside_bound) {
  FamilyErrors errors = well_conditioned_errors<T>(method);
  WARN(name << " well-conditioned, " << type_name<T>() << " (ulp, worst/median): outside "
            << double(errors.outside.worst()) << "/" << double(errors.outside.median()) << "; inside "
            << double(errors.inside.worst()) << "/" << double(errors.inside.median()));
  CHECK(errors.outside.worst() <= outside_bound);
  CHECK(errors.inside.worst() <= inside_bound);
}

}  // namespace raykit_test
