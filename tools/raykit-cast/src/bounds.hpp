// raykit-cast — axis-aligned bounds of the bounded primitives (planes have none).
#pragma once

#include <algorithm>
#include <limits>

#include "raykit/vec.hpp"

namespace raykit::cast {

struct Bounds {
  Vec3<double> low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  Vec3<double> high{-std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};

  [[nodiscard]] bool empty() const noexcept { return !(low.x <= high.x); }
  void extend(const Vec3<double>& point) noexcept {
    low = {std::min(low.x, point.x), std::min(low.y, point.y), std::min(low.z, point.z)};
    high = {std::max(high.x, point.x), std::max(high.y, point.y), std::max(high.z, point.z)};
  }
  [[nodiscard]] Vec3<double> center() const noexcept { return 0.5 * (low + high); }
  [[nodiscard]] Vec3<double> diagonal() const noexcept { return high - low; }
};

}  // namespace raykit::cast
