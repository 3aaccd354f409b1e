#include "compare.hpp"

namespace raykit::cast {

Difference difference(PixelHit first, PixelHit second) noexcept {
  if (first == second) return Difference::none;
  if (first.hit() && !second.hit()) return Difference::first_only;
  if (!first.hit() && second.hit()) return Difference::second_only;
  return Difference::primitive;
}

CompareCounts count_differences(const std::vector<PixelHit>& first,
                                const std::vector<PixelHit>& second) {
  CompareCounts counts;
  counts.pixels = first.size();
  for (std::size_t i = 0; i < first.size(); ++i) {
    const Difference kind = difference(first[i], second[i]);
    if (kind == Difference::none) continue;
    ++counts.differ;
    ++(kind == Difference::primitive ? counts.primitive : counts.hit_miss);
  }
  return counts;
}

Image difference_image(const Image& first_image, const std::vector<PixelHit>& first,
                       const std::vector<PixelHit>& second) {
  Image image(first_image.width(), first_image.height());
  for (std::size_t y = 0; y < image.height(); ++y) {
    for (std::size_t x = 0; x < image.width(); ++x) {
      const std::size_t i = y * image.width() + x;
      switch (difference(first[i], second[i])) {
        case Difference::none: {
          const Rgb8 p = first_image.at(x, y);
          const auto grey = static_cast<std::uint8_t>((p.r + p.g + p.b) / 9);
          image.set(x, y, {grey, grey, grey});
          break;
        }
        case Difference::first_only: image.set(x, y, {255, 0, 0}); break;
        case Difference::second_only: image.set(x, y, {0, 96, 255}); break;
        case Difference::primitive: image.set(x, y, {255, 230, 0}); break;
      }
    }
  }
  return image;
}

}  // namespace raykit::cast
