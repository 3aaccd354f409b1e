// lib/scene/src/embree_space.hpp: the float ray Embree traverses passes the box test Embree runs
// on user geometry (its non-robust one, docs/proofs/embree-traversal.md#embrees-box-test) for
// every box that holds a point of the caller's ray within pad / 2 of a primitive's box.
// Asserted, for seeded scenes (flat and thin ones, centred far from the world origin, from
// 10^-4 to 10^5 in size), primitive boxes in them (points and flat boxes among them) and caller
// rays through a point just outside a primitive box (by up to 0.9 pad / 2 per coordinate, on a
// face, an edge or a corner), in the face's plane or across it, with zero, subnormal and tiny
// direction components (below and above Embree's 10^-18 clamp), from the point itself to 10^7
// scene sizes away:
//   - EmbreeSpace::ray traces the ray (a relevant point exists, so "miss" is wrong, and these
//     coordinates are far from double's range, so brute_force is too) and Embree's parameter s
//     of that point lies in [0, tfar];
//   - for the primitive's padded box, a box holding it and another one (an inner node) and the
//     scene's padded box (the root), Embree's slab interval holds s on every axis, in both of
//     Embree's arithmetic forms (fl(fl(b - o) r) and fl(b r - fl(o r)) with one fma), with the
//     reciprocal r taken at both ends of its proven error (1 +- 4.3 u) / d', rounded outward,
//     and Embree's far bound stays a positive float (its integer comparison).
// Knob: RAYKIT_ORACLE_CASES (cases, default 100,000), RAYKIT_ORACLE_SEED.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "embree_space.hpp"  // lib/scene/src
#include "support/hexfloat.hpp"
#include "support/oracle_suite.hpp"

using raykit::Ray;
using raykit::Vec3;
using raykit::scene_detail::Box;
using raykit::scene_detail::EmbreeRay;
using raykit::scene_detail::EmbreeSpace;
using raykit_test::Random;

namespace {

double& at(Vec3<double>& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
double at(const Vec3<double>& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
float at(const Vec3<float>& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

constexpr float clamp_input = 1e-18f;  // Embree's min_rcp_input (zero_fix)

// Embree's reciprocal at one end of its proven error: (1 + sign 4.3 u) / d', rounded away from
// the reciprocal in that direction (docs/proofs/embree-traversal.md#embrees-box-test).
float reciprocal(float d, double sign) {
  const float clamped = std::abs(d) < clamp_input ? clamp_input : d;
  const double exact = (1.0 + sign * 4.3 * 0x1p-24) / static_cast<double>(clamped);
  float r = static_cast<float>(exact);
  const double toward = sign * (exact > 0 ? 1.0 : -1.0);  // away from 1/d' by the error's sign
  if (toward > 0 && std::abs(static_cast<double>(r)) < std::abs(exact)) r = std::nextafter(r, r > 0 ? INFINITY : -INFINITY);
  if (toward < 0 && std::abs(static_cast<double>(r)) > std::abs(exact)) r = std::nextafter(r, 0.0f);
  return r;
}

// One slab bound in Embree's two forms.
float slab_bound(float face, float origin, float r, bool fused) {
  if (fused) return std::fma(face, r, -(origin * r));
  const float difference = face - origin;
  return difference * r;
}

// The ways Embree's box test could fail for `box` at parameter s; empty when it passes.
std::string box_test_failures(const RTCBounds& box, const EmbreeRay& ray, long double s) {
  const std::array<float, 3> lower{box.lower_x, box.lower_y, box.lower_z};
  const std::array<float, 3> upper{box.upper_x, box.upper_y, box.upper_z};
  std::string failures;
  for (int axis = 0; axis < 3; ++axis) {
    const float o = at(ray.origin, axis), d = at(ray.dir, axis);
    for (const double sign : {-1.0, 1.0}) {
      const float r = reciprocal(d, sign);
      const float near_face = r >= 0 ? lower[static_cast<std::size_t>(axis)] : upper[static_cast<std::size_t>(axis)];
      const float far_face = r >= 0 ? upper[static_cast<std::size_t>(axis)] : lower[static_cast<std::size_t>(axis)];
      for (const bool fused : {false, true}) {
        const float t_near = slab_bound(near_face, o, r, fused);
        const float t_far = slab_bound(far_face, o, r, fused);
        if (!(t_near <= s) || !(t_far >= s) || std::signbit(t_far)) {
          failures += " axis " + std::to_string(axis) + (fused ? " fma" : " plain") + " r " + raykit_test::hex(r) +
                      ": [" + raykit_test::hex(t_near) + ", " + raykit_test::hex(t_far) + "];";
        }
      }
    }
  }
  return failures;
}

RTCBounds hull(const RTCBounds& a, const RTCBounds& b) {
  RTCBounds h{};
  h.lower_x = std::min(a.lower_x, b.lower_x);
  h.lower_y = std::min(a.lower_y, b.lower_y);
  h.lower_z = std::min(a.lower_z, b.lower_z);
  h.upper_x = std::max(a.upper_x, b.upper_x);
  h.upper_y = std::max(a.upper_y, b.upper_y);
  h.upper_z = std::max(a.upper_z, b.upper_z);
  return h;
}

Box sub_box(Random& random, const Box& scene) {
  Box box;
  for (int axis = 0; axis < 3; ++axis) {
    double a = random.uniform(at(scene.lo, axis), at(scene.hi, axis));
    double b = random.chance(0.2) ? a : random.uniform(at(scene.lo, axis), at(scene.hi, axis));
    if (a > b) std::swap(a, b);
    at(box.lo, axis) = a;
    at(box.hi, axis) = b;
  }
  return box;
}

struct Case {
  Box scene, primitive;
  Ray<double> ray;
  double t = 0;  // the caller's parameter of the relevant point
};

Case make_case(Random& random) {
  Case c;
  const double size = random.log_uniform(1e-4, 1e5);
  const Vec3<double> centre = random.chance(0.5) ? Vec3<double>{0, 0, 0}
                                                 : Vec3<double>{random.uniform(-1e3, 1e3) * size, random.uniform(-1e3, 1e3) * size,
                                                                random.uniform(-1e3, 1e3) * size};
  const int thick_axis = static_cast<int>(random.integer(0, 2));
  for (int axis = 0; axis < 3; ++axis) {
    const double half = axis != thick_axis && random.chance(0.2) ? 0.0 : size * random.uniform(0.05, 1.0);
    at(c.scene.lo, axis) = at(centre, axis) - half;
    at(c.scene.hi, axis) = at(centre, axis) + half;
  }
  c.primitive = sub_box(random, c.scene);
  return c;
}

// The point and the ray, once the space's pad (in world units) is known.
void aim(Random& random, Case& c, double world_pad) {
  Vec3<double> point;
  Vec3<double> dir{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
  const int faces = static_cast<int>(random.integer(1, 3));  // a face, an edge or a corner
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = at(c.primitive.lo, axis), hi = at(c.primitive.hi, axis);
    if (axis < faces) {
      const bool upper = random.chance(0.5);
      const double outside = random.chance(0.3) ? 0.0 : random.unit() * 0.45 * world_pad;
      at(point, axis) = upper ? hi + outside : lo - outside;
      // in the face's plane, or across it at a tiny or ordinary slope
      const double slopes[] = {0.0, std::numeric_limits<double>::denorm_min(), 1e-30, 5e-19, 2e-18, 1e-9, 1.0};
      const double slope = slopes[random.integer(0, 6)] * random.sign();
      if (slope != 1.0 && slope != -1.0) at(dir, axis) = slope;
    } else {
      at(point, axis) = random.uniform(lo, hi);
    }
  }
  double length = std::max({std::abs(dir.x), std::abs(dir.y), std::abs(dir.z)});
  if (length < 1e-3) {  // every component tiny: one of them ordinary, so the ray gets somewhere
    at(dir, static_cast<int>(random.integer(0, 2))) = random.sign();
    length = 1;
  }
  const double distances[] = {0.0, 1e-2, 1.0, 1e2, 1e4, 1e7};
  c.t = distances[random.integer(0, 5)] * random.uniform(0.5, 2.0) *
        std::max({c.scene.hi.x - c.scene.lo.x, c.scene.hi.y - c.scene.lo.y, c.scene.hi.z - c.scene.lo.z}) / length;
  c.ray = Ray<double>{point - c.t * dir, dir};
}

}  // namespace

TEST_CASE("embree space: the float ray passes Embree's non-robust box test of every box on the way", "[unit][special]") {
  const std::size_t cases = raykit_test::oracle_cases();
  const std::uint64_t stream = raykit_test::family_id("embree_space/box test");
  std::size_t traced = 0, failures = 0;
  std::string examples;
  for (std::size_t index = 0; index < cases; ++index) {
    Random random(raykit_test::oracle_seed(), stream, index);
    Case c = make_case(random);
    const EmbreeSpace space(c.scene);
    aim(random, c, std::ldexp(space.pad(), -space.exponent()));
    const EmbreeRay ray = space.ray(c.ray);
    std::string failure;
    if (ray.status != EmbreeRay::Status::traced) {
      failure = ray.status == EmbreeRay::Status::miss ? " a miss with a relevant point;" : " brute force;";
    } else {
      ++traced;
      const long double s = std::ldexp((static_cast<long double>(c.t) - ray.start_hi) - ray.start_lo, ray.parameter_exponent);
      if (!(s >= 0 && s <= ray.tfar)) failure += " s outside [0, tfar];";
      const RTCBounds primitive = space.bounds(c.primitive);
      const RTCBounds inner = hull(primitive, space.bounds(sub_box(random, c.scene)));
      const RTCBounds root = space.bounds(c.scene);
      for (const RTCBounds& box : {primitive, inner, root}) failure += box_test_failures(box, ray, s);
    }
    if (!failure.empty()) {
      ++failures;
      if (failures <= 5) examples += "case " + std::to_string(index) + " ray " + raykit_test::hex(c.ray) + ":" + failure + "\n";
    }
  }
  INFO(examples);
  INFO(traced << " of " << cases << " traced");
  CHECK(failures == 0);
  CHECK(traced == cases);
}
