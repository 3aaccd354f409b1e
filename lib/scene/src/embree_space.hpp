// raykit::scene internals — Embree's float world and the float ray that finds every candidate.
//
// Embree traverses its BVH in float. raykit decides every hit on the caller's own ray (float or
// double) in the callbacks, so Embree only has to *visit* every primitive the caller's ray can
// hit. This file makes that provable: the boxes Embree sees are padded, and the float ray Embree
// traverses stays within a fraction of that padding of the caller's ray wherever the caller's
// ray is inside the scene.
//
// Embree space. A world point x (double; a float scene widened exactly) maps to
// X = (x - c) 2^e, with c the centre of the scene's bounding box B (any double: it is a chosen
// origin, not a computed quantity) and e chosen so that the largest |X| over B lies in
// [1/2, 1). Write L for B in Embree space, E for L's largest extent and M for its largest
// |coordinate| (E <= 2M, both about 1). Translating first makes M about the scene's size rather
// than its distance from the world origin, so the padding is relative to the scene's own size.
//
// The padding. Every primitive box (double, exact or rounded outward) is converted to Embree
// space, padded by  pad = 2^-20 (E + M) + 2^-126  and rounded outward to float (the double
// roundings of x - c and of the padding, relative 2^-52, only eat into the margins below).
//
// Relevant points. The scene must visit a primitive for every point P = o + t d of the caller's
// ray, t in [tmin, tmax], that lies within pad / 2 of the primitive's box (in Embree space):
// points inside it (the exact methods' hits) and a little beyond (the fast methods' hits that
// rounding put just outside their primitive). All lie in the region R = B grown by the pad.
//
// The float ray. For a caller's ray o + t d, t in [tmin, tmax] (valid, converted exactly to
// double):
//  1. Clip: [t_in, t_out] = the slab interval of the line and R, intersected with [tmin, tmax].
//     Each slab bound x = fl(fl(b - o) / d) is within 2.0001 u |x| + 2^-1075 of (b - o) / d
//     (u = 2^-53); widen_down moves it outward by 8u |x| + 2^-1072, so every t with o + t d in R
//     lies in [t_in, t_out]. An empty interval: no relevant point, only planes can be hit.
//  2. Start: t0 = t_in, held as an unevaluated double pair (hi + lo). O = (o + t0 d - c) 2^e is
//     computed to within 2^-30 (E + M) plus one rounding to double (two fma, or an exact
//     expansion, raykit/exact/expansion.hpp, when the fma's error bound is larger), then
//     rounded to float: the Embree origin o_f, with, per component,
//         |o_f - O| <= eps_o = 2^-24 |o_f| (1 + 2^-28) + 2^-30 (E + M) + 2^-149.
//     o_f is accepted when it lies in R (in Embree space) inflated by delta = 2^-22 (E + M). It
//     is not when o is so far away (about 2^28 scene sizes) that t_in's rounding moves
//     o + t_in d farther than delta: then t0.lo grows by the entry parameter (rounded down) of
//     the line from that rounded point into R inflated by delta/2 plus twice the point's
//     rounding, which shrinks the distance by about 2^-48 per step and never passes a point of
//     R (the inflation exceeds the rounding), so t >= t0 still holds for every relevant t.
//  3. Direction: D = d 2^k (exact), k making max |D| lie in [1, 2); the Embree direction is
//     d_f = float(D), |d_f - D| <= 2^-24 |D| + 2^-150.  Embree's parameter is
//         s = (t - t0) 2^(e - k),   so that   O + s D = (o + t d - c) 2^e   exactly.
//     tnear = 0 (s >= 0 for every relevant t, by steps 1-2), tfar = the float rounded up from
//     s(t_out), later from s of the best hit so far (EmbreeRay::far_parameter, with margins).
//  The bound. Let P = (o + t d - c) 2^e be relevant, t in [t0, t_out]. P and o_f both lie in R
//  inflated by delta, so |s D_x| = |P_x - O_x| <= E + 2 pad + delta + eps_o for every axis, and
//  |s| <= the same (max |D| >= 1); the float ray's point at the same s satisfies, per component,
//     |o_f + s d_f - P| <= eps_o + 2^-24 |s D_x| + 2^-150 |s|
//                       <= 2^-24 (M + pad + delta) + 2^-30 (E + M) + 2^-24 (E + 2 pad + delta)
//                          + 2^-146
//                       <= 2^-24 (E + M) (1 + 2^-5) + 2^-146  <  pad / 8
//  (|o_f| <= M + pad + delta). So at parameter s the float ray is within pad / 2 + pad / 8 of
//  the primitive's box, inside the padded box with a margin of 3/8 pad for Embree's own
//  rounding in its (robust, RTC_SCENE_FLAG_ROBUST) box tests, and s lies in [tnear, tfar]:
//  Embree visits the box, and so every ancestor of it.
//  A ray for which the construction fails (an overflow in the slab or in O: only for
//  coordinates near double's range, or no convergence) is answered by testing every primitive
//  (status brute_force), which is slower and gives the same answers.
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

  [[nodiscard]] double pad() const noexcept { return pad_; }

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
