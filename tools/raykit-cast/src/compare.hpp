// raykit-cast — two kernels on the same eye rays, pixel by pixel (--compare).
#pragma once

#include <cstdint>
#include <vector>

#include "raykit/image.hpp"
#include "render.hpp"

namespace raykit::cast {

enum class Difference {
  none,
  first_only,   // hit/miss: the first kernel hits, the second misses
  second_only,  // hit/miss: the second kernel hits, the first misses
  primitive     // both hit, different (geometry, primitive)
};

[[nodiscard]] Difference difference(PixelHit first, PixelHit second) noexcept;

struct CompareCounts {
  std::uint64_t pixels = 0, differ = 0, hit_miss = 0, primitive = 0;
};

[[nodiscard]] CompareCounts count_differences(const std::vector<PixelHit>& first,
                                              const std::vector<PixelHit>& second);

// The first kernel's image dimmed to a third of its grey level where the kernels agree, and
// where they differ: red = only the first hits, blue = only the second hits, yellow =
// different primitives.
[[nodiscard]] Image difference_image(const Image& first_image, const std::vector<PixelHit>& first,
                                     const std::vector<PixelHit>& second);

}  // namespace raykit::cast
