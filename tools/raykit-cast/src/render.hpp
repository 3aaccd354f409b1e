// raykit-cast — the render loop (the seed's Raycast()): for each scanline, for each pixel, an
// eye ray, its closest hit, then the shaded colour or an AOV, or the background on a miss.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "aov.hpp"
#include "camera.hpp"
#include "raykit/image.hpp"
#include "raykit/scene.hpp"
#include "world.hpp"

namespace raykit::cast {

// Which primitive an eye ray hit first; geometry == miss for no hit.
struct PixelHit {
  static constexpr std::uint32_t miss = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t geometry = miss;
  std::uint32_t primitive = 0;
  [[nodiscard]] bool hit() const noexcept { return geometry != miss; }
};

[[nodiscard]] constexpr bool operator==(PixelHit first, PixelHit second) noexcept {
  return first.geometry == second.geometry && first.primitive == second.primitive;
}

struct RenderCounts {
  std::uint64_t eye_rays = 0, eye_hits = 0, shadow_rays = 0;
};

struct RenderSettings {
  Aov aov = Aov::shaded;
  std::size_t threads = 1;
  bool show_progress = false;
};

struct Render {
  Image image;
  std::vector<PixelHit> hits;  // row by row, as the image
  RenderCounts counts;
  double seconds = 0;          // wall-clock time of the loop
};

template <class T>
[[nodiscard]] Render render(const World<T>& world, const Scene<T>& scene, const Camera& camera,
                            const RenderSettings& settings);

// The eye rays alone, for comparing a second kernel on the same rays.
template <class T>
[[nodiscard]] std::vector<PixelHit> cast_eye_rays(const Scene<T>& scene, const Camera& camera,
                                                  const RenderSettings& settings);

}  // namespace raykit::cast
