// raykit — the last step of every spawn_ray: a coordinate moved by an offset and then one ulp
// further, so that rounding cannot leave it short of the exact x + offset.
#pragma once

#include <cmath>

#include "raykit/ray.hpp"

namespace raykit::detail {

// fl(x + offset), then one step further in the offset's direction (nextafter): strictly beyond
// the exact x + offset (docs/proofs/spawn-ray.md#moved-past). A zero offset
// gives fl(x + offset) itself.
template <class T>
[[nodiscard]] T moved_past(T x, T offset) noexcept {
  const T moved = x + offset;
  if (offset > 0) return std::nextafter(moved, infinity<T>);
  if (offset < 0) return std::nextafter(moved, -infinity<T>);
  return moved;
}

}  // namespace raykit::detail
