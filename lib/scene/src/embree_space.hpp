// raykit::scene internals — Embree's float world and the float ray that finds every candidate.
//
// Embree traverses its BVH in float. raykit decides every hit on the caller's own ray (float or
// double) in the callbacks, so Embree only has to *visit* every primitive the caller's ray can
// hit. The contract, proven in docs/proofs/embree-traversal.md:
//   - Embree space: a world point x maps to X = (x - c) 2^e, c the centre of the scene's box B, e
//     making its largest |X| lie in [1/2, 1); E and M are the largest extent and |coordinate| of
//     B there. Every primitive box is padded by pad = 2^-19 (E + M) + 2^-126 and rounded outward.
//   - For every point P = o + t d of a valid caller's ray within pad / 2 of a primitive's box, the
//     float ray (o_f, d_f; tnear 0, tfar from far_parameter) is within pad / 16 of P at Embree's
//     parameter s of t, and passes the box test Embree runs on user geometry (its non-robust
//     one, reciprocal direction included) for that box and every box containing it: Embree
//     visits the primitive.
//   - A ray for which the construction fails (coordinates near double's range) gets status
//     brute_force: the caller tests every primitive, with the same answers.
#pragma once

#include <embree3/rtcore.h>

#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit::scene_detail {

// An axis-aligned box in world coordinates (double). Empty: lo = +inf, hi = -inf.
struct Box {
  Vec3<double> lo, hi;
};
[[nodiscard]] Box empty_box() noexcept;
[[nodiscard]] bool is_empty(const Box& box) noexcept;
void extend(Box& box, const Vec3<double>& point) noexcept;
void extend(Box& box, const Box& other) noexcept;

// The float ray of one query (see the top of this file).
struct EmbreeRay {
  enum class Status { miss, traced, brute_force };
  Status status = Status::miss;
  Vec3<float> origin{0, 0, 0}, dir{0, 0, 0};
  float tfar = 0;                      // s(t_out), rounded up
  double start_hi = 0, start_lo = 0;   // t0 = start_hi + start_lo
  int parameter_exponent = 0;          // s = (t - t0) 2^parameter_exponent
  double pad = 0;                      // the space's pad, in Embree units

  // An Embree tfar that covers every caller parameter up to t: s(t) rounded up, plus a relative
  // 2^-20 and the pad (the rounding of the parameter mapping, and room for a hit point that lies
  // up to pad beyond its primitive). Never negative.
  [[nodiscard]] float far_parameter(double t) const noexcept;
  // The caller's parameter of Embree's s (for Embree's own triangle hits): t0 + s 2^-exponent.
  [[nodiscard]] double caller_parameter(float s) const noexcept;
};

// The float point of one point query (Scene::closest_point). Embree visits a primitive when
// the float distance it computes from `point` to the primitive's box (and to every box holding
// it) is at most the query's radius: clamp the point to the box, subtract, sum the squares
// (pointQuerySphereDistAndMask in Embree 3.13.5), all in float.
struct EmbreePoint {
  bool traced = false;               // false: too far for float: every primitive is tested
  Vec3<float> point{0, 0, 0};        // (p - c) 2^e, rounded
  int exponent = 0;                  // e
  double error = 0;                  // a bound on the distance from point to the exact (p - c) 2^e

  // An Embree radius under which Embree visits every primitive that has a point within world
  // distance r of the caller's p: (r 2^e + error) (1 + 2^-20), rounded up, at least 2^-60
  // (docs/proofs/embree-traversal.md#point-queries). +inf for an infinite or overflowing r.
  [[nodiscard]] float radius(double r) const noexcept;
};

class EmbreeSpace {
 public:
  EmbreeSpace() noexcept = default;
  // The space of a scene whose bounded primitives lie in `scene_box` (finite, not empty).
  explicit EmbreeSpace(const Box& scene_box) noexcept;

  // The padded float box Embree gets for a primitive whose world box is `box`.
  [[nodiscard]] RTCBounds bounds(const Box& box) const noexcept;
  // A world point in Embree space, rounded to nearest (Embree's own triangles).
  [[nodiscard]] Vec3<float> point(const Vec3<double>& world) const noexcept;
  // The float ray for a valid caller ray (converted exactly to double).
  [[nodiscard]] EmbreeRay ray(const Ray<double>& ray) const noexcept;
  // The float point of a point query at a finite world point.
  [[nodiscard]] EmbreePoint point_query(const Vec3<double>& p) const noexcept;

  [[nodiscard]] double pad() const noexcept { return pad_; }
  [[nodiscard]] int exponent() const noexcept { return exponent_; }  // e

 private:
  Vec3<double> center_{};  // c
  int exponent_ = 0;       // e
  Box local_{};            // L = (B - c) 2^e, rounded outward
  double pad_ = 0;
  double margin_ = 0;      // delta
  double tolerance_ = 0;   // 2^-30 (E + M): the error allowed in computing O before rounding
  Box region_{};           // R = B grown by the pad (world), rounded outward
  Box region_centred_{};   // R - c, rounded outward
  Box region_local_{};     // (R - c) 2^e
  // Per-query constants of ray(), computed once: (R - c) 2^e inflated by delta (where the float
  // origin must lie), and delta and the tolerance in world units.
  Box checked_{};
  double margin_in_world_ = 0;
  double tolerance_in_world_ = 0;
};

}  // namespace raykit::scene_detail
