// raykit::scene internals — Embree's float world and the float ray (the argument is in
// docs/proofs/embree-traversal.md).
#include "embree_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "raykit/exact/expansion.hpp"

namespace raykit::scene_detail {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Refinements of the start t0 before a ray is answered by brute force; each one shrinks the
// start's distance from the scene by about 2^-48, and one suffices short of 2^75 scene sizes.
constexpr int max_refinements = 64;

[[nodiscard]] double step_down(double x, int steps) noexcept {
  for (int i = 0; i < steps; ++i) x = std::nextafter(x, -infinity);
  return x;
}
[[nodiscard]] double step_up(double x, int steps) noexcept {
  for (int i = 0; i < steps; ++i) x = std::nextafter(x, infinity);
  return x;
}
[[nodiscard]] float round_down_to_float(double x) noexcept {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
[[nodiscard]] float round_up_to_float(double x) noexcept {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}
[[nodiscard]] double largest_magnitude(const Vec3<double>& v) noexcept {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}
// x 2^exponent, the same double as std::ldexp (one correctly rounded result either way), but a
// multiplication by the power of two when that power is a normal double: ldexp is a libm call,
// and with several per query it cost about a fifth of an embree_native query (callgrind).
[[nodiscard]] double times_power_of_two(double x, int exponent) noexcept {
  if (exponent < -1022 || exponent > 1023) return std::ldexp(x, exponent);
  const std::uint64_t bits = static_cast<std::uint64_t>(exponent + 1023) << 52;
  double power;
  std::memcpy(&power, &bits, sizeof power);
  return x * power;
}
// std::ilogb(x) for a positive finite x, read from the exponent bits when x is normal: ilogb is
// a libm call, and the direction's exponent is needed in every query.
[[nodiscard]] int binary_exponent(double x) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff) return std::ilogb(x);
  return biased - 1023;
}
[[nodiscard]] Vec3<double> scaled(const Vec3<double>& v, int exponent) noexcept {
  return {times_power_of_two(v.x, exponent), times_power_of_two(v.y, exponent), times_power_of_two(v.z, exponent)};
}

// A lower bound of the exact quotient (b - o) / d from its computed value x = fl(fl(b - o) / d),
// which is within 2.0001 u |x| + 2^-1074 of it (two roundings; a subnormal quotient errs by at
// most half of 2^-1074). Subtracting 2^-50 |x| (8u |x|, exact: a power-of-two scaling) and
// 2^-1072, with one more rounding of at most u |result|, stays below. An overflowed quotient
// (+-inf) is kept: -inf is a lower bound, and +inf is the lower bound of a quotient beyond
// DBL_MAX, where no finite t can lie. (Cheaper than nextafter steps, which cost a libm call.)
[[nodiscard]] double widen_down(double x) noexcept {
  if (std::isinf(x)) return x;
  return x - (std::abs(x) * 0x1p-50 + 0x1p-1072);
}

// The parameters at which the line o + t d is inside the box, every bound rounded outward.
struct Interval {
  double lo = -infinity, hi = infinity;
  bool overflow = false;  // b - o overflowed: the bounds could not be computed
};
[[nodiscard]] Interval slab(const Vec3<double>& o, const Vec3<double>& d, const Box& box) noexcept {
  Interval interval;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0) {
      if (o[axis] < box.lo[axis] || o[axis] > box.hi[axis]) {
        interval.lo = infinity;
        interval.hi = -infinity;
      }
      continue;
    }
    const double to_lo = box.lo[axis] - o[axis], to_hi = box.hi[axis] - o[axis];
    if (!std::isfinite(to_lo) || !std::isfinite(to_hi)) {
      interval.overflow = true;
      return interval;
    }
    double enter = to_lo / d[axis], leave = to_hi / d[axis];
    if (d[axis] < 0) std::swap(enter, leave);
    interval.lo = std::max(interval.lo, widen_down(enter));
    interval.hi = std::min(interval.hi, -widen_down(-leave));
  }
  return interval;
}

// One nextafter step outward: covers one rounding of each bound.
[[nodiscard]] Box outward(const Box& box) noexcept {
  return {{step_down(box.lo.x, 1), step_down(box.lo.y, 1), step_down(box.lo.z, 1)},
          {step_up(box.hi.x, 1), step_up(box.hi.y, 1), step_up(box.hi.z, 1)}};
}
// box - c, each bound rounded once (use outward() for a box that contains the exact one).
[[nodiscard]] Box centred(const Box& box, const Vec3<double>& c) noexcept {
  return {box.lo - c, box.hi - c};
}
[[nodiscard]] Box inflated(const Box& box, double margin) noexcept {
  const Vec3<double> m{margin, margin, margin};
  return {box.lo - m, box.hi + m};
}

// o - c + (start_hi + start_lo) d, within `tolerance` of the exact value per component plus a
// faithful rounding (1 ulp). In double with two fma when their rounding errors are provably
// below the tolerance (|error| <= u (|a| + |b|) (1 + 3u) beyond the last rounding, a = fl(o - c),
// b = fl(a + hi d)), else evaluated exactly as an expansion.
[[nodiscard]] Vec3<double> start_point(const Vec3<double>& o, const Vec3<double>& d,
                                       const Vec3<double>& c, double start_hi, double start_lo,
                                       double tolerance) noexcept {
  using exact_arithmetic::Expansion;
  const auto component = [&](std::size_t axis) {
    const double a = o[axis] - c[axis];
    const double b = std::fma(start_hi, d[axis], a);
    if ((std::abs(a) + std::abs(b)) * 0x1p-52 <= tolerance) return std::fma(start_lo, d[axis], b);
    const auto sum = (Expansion<1>(o[axis]) - c[axis]) + Expansion<1>(start_hi) * d[axis] +
                     Expansion<1>(start_lo) * d[axis];
    return sum.estimate();
  };
  return {component(0), component(1), component(2)};
}

}  // namespace

Box empty_box() noexcept {
  return {{infinity, infinity, infinity}, {-infinity, -infinity, -infinity}};
}
bool is_empty(const Box& box) noexcept {
  return !(box.lo.x <= box.hi.x && box.lo.y <= box.hi.y && box.lo.z <= box.hi.z);
}
void extend(Box& box, const Vec3<double>& point) noexcept {
  box.lo = {std::min(box.lo.x, point.x), std::min(box.lo.y, point.y), std::min(box.lo.z, point.z)};
  box.hi = {std::max(box.hi.x, point.x), std::max(box.hi.y, point.y), std::max(box.hi.z, point.z)};
}
void extend(Box& box, const Box& other) noexcept {
  if (is_empty(other)) return;
  extend(box, other.lo);
  extend(box, other.hi);
}

float EmbreeRay::far_parameter(double t) const noexcept {
  const double s = times_power_of_two((t - start_hi) - start_lo, parameter_exponent);
  // (t - hi) - lo errs by at most u |t - hi| + u |result| <= 2u |result| + u |lo|: the relative
  // 2^-20 covers the first, the last term the second.
  const double margin = std::abs(s) * 0x1p-20 + pad +
                        std::abs(times_power_of_two(start_lo, parameter_exponent)) * 0x1p-50;
  const double bound = s + margin;
  if (!(bound > 0)) return 0.0f;
  return round_up_to_float(bound);
}

double EmbreeRay::caller_parameter(float s) const noexcept {
  return start_hi + (start_lo + times_power_of_two(static_cast<double>(s), -parameter_exponent));
}

EmbreeSpace::EmbreeSpace(const Box& scene_box) noexcept {
  center_ = scene_box.lo * 0.5 + scene_box.hi * 0.5;  // halves first: no overflow
  const double half_extent = step_up(
      std::max(largest_magnitude(scene_box.lo - center_), largest_magnitude(scene_box.hi - center_)), 1);
  exponent_ = half_extent > 0 ? -(std::ilogb(half_extent) + 1) : 0;
  local_ = outward(centred(scene_box, center_));
  local_ = {scaled(local_.lo, exponent_), scaled(local_.hi, exponent_)};
  const Vec3<double> extent = local_.hi - local_.lo;
  const double size = largest_magnitude(extent) + std::max(largest_magnitude(local_.lo),
                                                           largest_magnitude(local_.hi));  // E + M
  pad_ = 0x1p-19 * size + 0x1p-126;
  margin_ = 0x1p-22 * size + 0x1p-126;
  tolerance_ = 0x1p-30 * size;
  // The region a relevant point can lie in: the scene box grown by the pad (a hit point up to
  // pad / 2 beyond its primitive counts, docs/proofs/embree-traversal.md#relevant-points).
  region_ = outward(inflated(scene_box, times_power_of_two(pad_, -exponent_)));
  region_centred_ = outward(centred(region_, center_));
  region_local_ = {scaled(region_centred_.lo, exponent_), scaled(region_centred_.hi, exponent_)};
  checked_ = inflated(region_local_, margin_);
  margin_in_world_ = times_power_of_two(margin_, -exponent_);
  tolerance_in_world_ = times_power_of_two(tolerance_, -exponent_);
}

RTCBounds EmbreeSpace::bounds(const Box& box) const noexcept {
  const Vec3<double> lo = scaled(box.lo - center_, exponent_);
  const Vec3<double> hi = scaled(box.hi - center_, exponent_);
  RTCBounds result{};
  result.lower_x = round_down_to_float(lo.x - pad_);
  result.lower_y = round_down_to_float(lo.y - pad_);
  result.lower_z = round_down_to_float(lo.z - pad_);
  result.upper_x = round_up_to_float(hi.x + pad_);
  result.upper_y = round_up_to_float(hi.y + pad_);
  result.upper_z = round_up_to_float(hi.z + pad_);
  return result;
}

Vec3<float> EmbreeSpace::point(const Vec3<double>& world) const noexcept {
  return convert<float>(scaled(world - center_, exponent_));
}

EmbreePoint EmbreeSpace::point_query(const Vec3<double>& p) const noexcept {
  EmbreePoint result;
  result.exponent = exponent_;
  const Vec3<double> local = scaled(p - center_, exponent_);
  // Beyond 2^100 Embree units (2^100 scene sizes away) float's squares would overflow: every
  // primitive is tested instead. Also catches an overflowed p - c.
  if (!(largest_magnitude(local) <= 0x1p100)) return result;
  result.traced = true;
  result.point = convert<float>(local);
  // p - c rounds by 2^-53 relative and the float by 2^-24, per coordinate (the scaling is exact
  // or, for a subnormal result, off by less than 2^-1074 2^e, far below 2^-126); the Euclidean
  // error is at most the sum over the coordinates.
  result.error = (std::abs(local.x) + std::abs(local.y) + std::abs(local.z)) * 0x1p-23 + 0x1p-126;
  return result;
}

float EmbreePoint::radius(double r) const noexcept {
  const double embree_units = times_power_of_two(r, exponent);
  if (!(embree_units < infinity)) return std::numeric_limits<float>::infinity();
  return std::max(round_up_to_float((embree_units + error) * (1 + 0x1p-20)), 0x1p-60f);
}

EmbreeRay EmbreeSpace::ray(const Ray<double>& ray) const noexcept {
  EmbreeRay result;
  result.pad = pad_;
  const Interval clip = slab(ray.origin, ray.dir, region_);
  if (clip.overflow) {
    result.status = EmbreeRay::Status::brute_force;
    return result;
  }
  const double t_in = std::max(clip.lo, ray.tmin), t_out = std::min(clip.hi, ray.tmax);
  if (!(t_in <= t_out)) return result;  // miss

  const int direction_exponent = -binary_exponent(largest_magnitude(ray.dir));
  result.dir = convert<float>(scaled(ray.dir, direction_exponent));
  result.parameter_exponent = exponent_ - direction_exponent;
  result.start_hi = t_in;
  result.start_lo = 0;

  for (int refinement = 0; refinement < max_refinements; ++refinement) {
    const Vec3<double> start = start_point(ray.origin, ray.dir, center_, result.start_hi,
                                           result.start_lo, tolerance_in_world_);
    if (!is_finite(start)) break;
    const Vec3<float> origin = convert<float>(scaled(start, exponent_));
    const Vec3<double> wide = convert<double>(origin);
    if (checked_.lo.x <= wide.x && wide.x <= checked_.hi.x && checked_.lo.y <= wide.y &&
        wide.y <= checked_.hi.y && checked_.lo.z <= wide.z && wide.z <= checked_.hi.z) {
      result.origin = origin;
      result.tfar = result.far_parameter(t_out);
      result.status = EmbreeRay::Status::traced;
      return result;
    }
    // Too far from the region: move the start along the line from the rounded point to the
    // region inflated by delta/2 plus twice that point's rounding (so no point of it is passed).
    const double spread = margin_in_world_ / 2 + 0x1p-51 * largest_magnitude(start);
    const Interval step = slab(start, ray.dir, inflated(region_centred_, step_up(spread, 1)));
    if (step.overflow) break;
    if (!(step.lo <= step.hi)) return result;  // the line misses the box: miss
    result.start_lo = std::nextafter(result.start_lo + step.lo, -infinity);
  }
  result.status = EmbreeRay::Status::brute_force;
  return result;
}

}  // namespace raykit::scene_detail
