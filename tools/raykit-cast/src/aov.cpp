#include "aov.hpp"

#include <algorithm>
#include <cmath>

namespace raykit::cast {

namespace {

std::uint8_t unit_to_byte(double x) {
  const double clamped = x > 0 ? std::min(x, 1.0) : 0.0;
  return static_cast<std::uint8_t>(std::lround(255 * clamped));
}

// A 32-bit mix (the finaliser of MurmurHash3) so that neighbouring ids get unrelated colours.
std::uint32_t mix(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

}  // namespace

template <class T>
Rgb8 aov_colour(Aov aov, const SceneHit<T>& hit) noexcept {
  switch (aov) {
    case Aov::normal: {
      const Vec3<T>& n = hit.geometric_normal;
      return {unit_to_byte((n.x + 1) / 2), unit_to_byte((n.y + 1) / 2),
              unit_to_byte((n.z + 1) / 2)};
    }
    case Aov::id: {
      const std::uint32_t h = mix(mix(hit.geometry) ^ (hit.primitive * 0x9e3779b9u));
      // Components in [64, 255]: never black.
      return {static_cast<std::uint8_t>(64 + (h & 0xff) % 192),
              static_cast<std::uint8_t>(64 + ((h >> 8) & 0xff) % 192),
              static_cast<std::uint8_t>(64 + ((h >> 16) & 0xff) % 192)};
    }
    case Aov::barycentric:
      return {unit_to_byte(hit.b0), unit_to_byte(hit.b1), unit_to_byte(hit.b2)};
    case Aov::shaded:
    case Aov::depth:
      break;
  }
  return {0, 0, 0};
}

Rgb8 depth_grey(double depth, double nearest, double farthest) noexcept {
  const double range = farthest - nearest;
  const double fraction = range > 0 ? (depth - nearest) / range : 0;
  const double level = 255 - 223 * std::clamp(fraction, 0.0, 1.0);
  const auto grey = static_cast<std::uint8_t>(std::lround(level));
  return {grey, grey, grey};
}

template Rgb8 aov_colour(Aov, const SceneHit<float>&) noexcept;
template Rgb8 aov_colour(Aov, const SceneHit<double>&) noexcept;

}  // namespace raykit::cast
