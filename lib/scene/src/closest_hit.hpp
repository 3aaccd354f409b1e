// raykit::scene internals — the closest hit of a query, in the order of raykit/scene.hpp.
//
// The order. Every hit is a Candidate (t as the routine returned it, geometry, primitive); the
// fast kernels take the smallest by (t, geometry, primitive). The exact kernels' t are within an
// ulp of the correctly rounded exact value, not exactly ordered: two triangles' t can round
// equal, or swap, when their exact parameters differ. With them, the triangle hits the ray
// crosses (not coplanar) are ordered by their exact parameters (compare_exact_hits, triangle.hpp;
// exact ties to the smaller (geometry, primitive)), and the first of them competes with the first
// of every other hit (spheres, planes, polygons, coplanar triangle hits) by (t, geometry,
// primitive). Each of the two is a minimum under a total order, so the answer does not depend on
// the order in which Embree visits the primitives.
//
// Cost. That rule differs from the plain (t, geometry, primitive) minimum H only when another
// triangle hit lies within `near_window` of H's t: a crossing triangle H exact-precedes every
// crossing triangle more than the window (> 3 ulp, the two t's errors) behind it, and any other
// kind of H is beaten only by a triangle at its very t. (The rule applied to the hits within the
// window then gives the rule's answer over all hits: a crossing triangle beyond the window can
// be first among the crossing ones only when H is not a crossing triangle, and then it loses to
// H on t.) So the running plain minimum is all a query keeps up to date, plus the hits within the
// window of it, and the exact predicates run only when two triangles end up there: rarely (a ray
// through a shared edge or vertex, or a rounding tie).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <vector>

#include "raykit/exact/predicates.hpp"
#include "raykit/ray.hpp"
#include "raykit/triangle.hpp"

namespace raykit::scene_detail {

// A hit before its normals are computed.
template <class T>
struct Candidate {
  T t;
  std::uint32_t geometry, primitive;
  T b0, b1, b2;
};

// The order of the header: by t, then (geometry, primitive).
template <class T>
[[nodiscard]] bool precedes(const Candidate<T>& a, const Candidate<T>& b) noexcept {
  return std::tie(a.t, a.geometry, a.primitive) < std::tie(b.t, b.geometry, b.primitive);
}

// The end of the window after a best t: 16 ulp, twice compare_exact_hits' 8, so every pair that
// function would compare exactly is kept. search_bound (scene.cpp) visits beyond it.
template <class T>
[[nodiscard]] double near_window_end(T t) noexcept {
  constexpr double sixteen_ulps = 16.0 * std::numeric_limits<T>::epsilon();
  constexpr double sixteen_subnormal_ulps = 16.0 * std::numeric_limits<T>::denorm_min();
  const double wide = t;
  return wide + std::abs(wide) * sixteen_ulps + sixteen_subnormal_ulps;
}

template <class T>
class ClosestHit {
 public:
  ClosestHit(const Ray<T>& ray, bool orders_exactly) noexcept : ray_(ray), orders_exactly_(orders_exactly) {}

  // Records a hit (`triangle`: the triangle of a mesh hit, else nullptr); true when the plain
  // minimum changed (Embree's tfar follows it). Throws only std::bad_alloc (a long near list).
  bool offer(const Candidate<T>& candidate, const Triangle<T>* triangle) {
    if (orders_exactly_ && (!plain_ || candidate.t <= near_window_end(plain_->t))) keep_near(candidate, triangle);
    if (plain_ && !precedes(candidate, *plain_)) return false;
    plain_ = candidate;
    return true;
  }

  // The minimum by (t, geometry, primitive): what steers the traversal.
  [[nodiscard]] const std::optional<Candidate<T>>& plain() const noexcept { return plain_; }

  // The answer. Not noexcept: the exact predicates' rare exact stage allocates.
  [[nodiscard]] std::optional<Candidate<T>> answer() const {
    if (!orders_exactly_ || !plain_) return plain_;
    const double end = near_window_end(plain_->t);
    std::size_t near_triangles = 0;
    for_each_near(end, [&](const Near& hit) { near_triangles += hit.is_triangle; });
    if (near_triangles < 2) return plain_;
    const Near* first_crossing = nullptr;
    std::optional<Candidate<T>> first_other;
    for_each_near(end, [&](const Near& hit) {
      if (hit.is_triangle && crosses_plane(hit.triangle)) {
        if (first_crossing == nullptr || exactly_precedes(hit, *first_crossing)) first_crossing = &hit;
      } else if (!first_other || precedes(hit.candidate, *first_other)) {
        first_other = hit.candidate;
      }
    });
    if (first_crossing == nullptr) return first_other;
    if (!first_other || precedes(first_crossing->candidate, *first_other)) return first_crossing->candidate;
    return first_other;
  }

 private:
  struct Near {
    Candidate<T> candidate;
    Triangle<T> triangle;  // meaningful when is_triangle
    bool is_triangle;
  };

  void keep_near(const Candidate<T>& candidate, const Triangle<T>* triangle) {
    const Near hit{candidate, triangle != nullptr ? *triangle : Triangle<T>{}, triangle != nullptr};
    if (inline_count_ < inline_near_.size()) {
      inline_near_[inline_count_++] = hit;
    } else {
      more_near_.push_back(hit);
    }
  }
  template <class Visit>
  void for_each_near(double end, const Visit& visit) const {
    for (std::size_t i = 0; i < inline_count_; ++i) {
      if (inline_near_[i].candidate.t <= end) visit(inline_near_[i]);
    }
    for (const Near& hit : more_near_) {
      if (hit.candidate.t <= end) visit(hit);
    }
  }
  [[nodiscard]] bool crosses_plane(const Triangle<T>& triangle) const {
    return exact_arithmetic::normal_dot_sign(convert<double>(triangle.a), convert<double>(triangle.b),
                                             convert<double>(triangle.c), convert<double>(ray_.dir)) != 0;
  }
  [[nodiscard]] bool exactly_precedes(const Near& a, const Near& b) const {
    const int order = compare_exact_hits(ray_, a.candidate.t, a.triangle, b.candidate.t, b.triangle);
    if (order != 0) return order < 0;
    return std::tie(a.candidate.geometry, a.candidate.primitive) < std::tie(b.candidate.geometry, b.candidate.primitive);
  }

  const Ray<T>& ray_;
  bool orders_exactly_;
  std::optional<Candidate<T>> plain_;
  // The hits offered within the window of the plain minimum at the time (the window only
  // shrinks, so answer() filters again). Eight inline: more only at a vertex of high valence.
  std::array<Near, 8> inline_near_;  // left uninitialised: trivial types, filled before read
  std::size_t inline_count_ = 0;
  std::vector<Near> more_near_;
};

}  // namespace raykit::scene_detail
