// raykit-cast — what a run reports: the summary on stdout and the --stats JSON file.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "arbitrate.hpp"
#include "compare.hpp"
#include "options.hpp"
#include "render.hpp"

namespace raykit::cast {

struct RunReport {
  std::size_t triangles = 0;
  ImageSize size{0, 0};
  Kernel kernel = Kernel::exact;
  Precision precision = Precision::single_precision;
  std::size_t threads = 1;
  RenderCounts counts;
  double seconds = 0;        // the render loop (eye + shadow rays, shading)
  double build_seconds = 0;  // loading the meshes and building the BVH
  std::string output;
  std::optional<Kernel> compare_kernel;
  CompareCounts compare;
  std::string diff_output;
  std::optional<ArbitrateCounts> arbitrate;

  [[nodiscard]] std::uint64_t rays() const noexcept { return counts.eye_rays + counts.shadow_rays; }
  [[nodiscard]] double rays_per_second() const noexcept;
};

// The summary lines (the last one: triangles, rays cast, time, rays per second).
[[nodiscard]] std::string summary(const RunReport& report);

// --stats: {"triangles", "eye_rays", "eye_hits", "shadow_rays", "seconds", "rays_per_second",
// "width", "height", "kernel", "precision", "threads", "build_seconds"} and, with --compare,
// "compare": {"kernel", "pixels", "differ", "hit_miss", "primitive"}, with --arbitrate
// "arbitrate": {"first_right", "second_right", "both_right", "both_wrong"}.
// Throws std::runtime_error "<path>: cannot write the statistics: <reason>".
void write_stats(const std::string& path, const RunReport& report);

}  // namespace raykit::cast
