#include "render.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "scanlines.hpp"
#include "shading.hpp"

namespace raykit::cast {

namespace {

template <class T>
PixelHit pixel_hit(const std::optional<SceneHit<T>>& hit) {
  return hit ? PixelHit{hit->geometry, hit->primitive} : PixelHit{};
}

}  // namespace

template <class T>
Render render(const World<T>& world, const Scene<T>& scene, const Camera& camera,
              const RenderSettings& settings) {
  const std::size_t width = camera.size.width, height = camera.size.height;
  // A miss shows the background, or black in an AOV.
  const Rgb8 miss = settings.aov == Aov::shaded ? to_srgb8(world.background) : Rgb8{0, 0, 0};
  Render result{Image(width, height, miss), std::vector<PixelHit>(width * height), {}, 0};
  std::vector<RenderCounts> row_counts(height);
  // depth: the distances first, the grey levels once the image's range is known.
  std::vector<double> depth(settings.aov == Aov::depth ? width * height : 0,
                            std::numeric_limits<double>::quiet_NaN());

  const auto start = std::chrono::steady_clock::now();
  ProgressBar progress("raykit-cast: rendering", height, "rows", settings.show_progress);
  for_each_scanline(height, settings.threads, progress, [&](std::size_t y) {
    RenderCounts& counts = row_counts[y];
    for (std::size_t x = 0; x < width; ++x) {
      const Ray<T> ray = camera.eye_ray<T>(x, y);
      const std::optional<SceneHit<T>> hit = scene.intersect(ray);
      ++counts.eye_rays;
      result.hits[y * width + x] = pixel_hit(hit);
      if (!hit) continue;
      ++counts.eye_hits;
      switch (settings.aov) {
        case Aov::shaded:
          result.image.set(x, y, to_srgb8(shade(world, scene, ray, *hit, counts.shadow_rays)));
          break;
        case Aov::depth: depth[y * width + x] = static_cast<double>(hit->t); break;
        default: result.image.set(x, y, aov_colour(settings.aov, *hit)); break;
      }
    }
  });
  if (settings.aov == Aov::depth) {
    double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
    for (const double d : depth) {
      if (std::isnan(d)) continue;  // a miss
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    }
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (std::isnan(depth[i])) continue;
      result.image.set(i % width, i / width, depth_grey(depth[i], nearest, farthest));
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const RenderCounts& counts : row_counts) {
    result.counts.eye_rays += counts.eye_rays;
    result.counts.eye_hits += counts.eye_hits;
    result.counts.shadow_rays += counts.shadow_rays;
  }
  return result;
}

template <class T>
std::vector<PixelHit> cast_eye_rays(const Scene<T>& scene, const Camera& camera,
                                    const RenderSettings& settings) {
  const std::size_t width = camera.size.width, height = camera.size.height;
  std::vector<PixelHit> hits(width * height);
  ProgressBar progress("raykit-cast: comparing", height, "rows", settings.show_progress);
  for_each_scanline(height, settings.threads, progress, [&](std::size_t y) {
    for (std::size_t x = 0; x < width; ++x) {
      hits[y * width + x] = pixel_hit(scene.intersect(camera.eye_ray<T>(x, y)));
    }
  });
  return hits;
}

template Render render(const World<float>&, const Scene<float>&, const Camera&,
                       const RenderSettings&);
template Render render(const World<double>&, const Scene<double>&, const Camera&,
                       const RenderSettings&);
template std::vector<PixelHit> cast_eye_rays(const Scene<float>&, const Camera&,
                                             const RenderSettings&);
template std::vector<PixelHit> cast_eye_rays(const Scene<double>&, const Camera&,
                                             const RenderSettings&);

}  // namespace raykit::cast
