// raykit-cast — the command line (CLI11).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "aov.hpp"
#include "camera.hpp"
#include "description.hpp"
#include "raykit/scene.hpp"

namespace raykit::cast {

enum class Precision { single_precision, double_precision };

// The refused image sizes: a side beyond max_image_side or more than max_image_pixels in all
// (8192 x 8192; the render then needs about 1 GB for the image and the per-pixel hits).
inline constexpr std::size_t max_image_side = 16384;
inline constexpr std::size_t max_image_pixels = std::size_t{64} << 20;
inline constexpr std::size_t max_threads = 1024;

struct Options {
  std::vector<std::string> meshes;
  std::optional<std::string> scene_file;
  std::string output;
  ImageSize size{800, 600};
  CameraDescription camera;  // what the command line sets; it overrides the scene file's
  Kernel kernel = Kernel::exact;
  Precision precision = Precision::single_precision;
  std::size_t threads = 0;  // resolved to all cores when not given
  Aov aov = Aov::shaded;
  std::optional<Kernel> compare;
  std::string diff_output;  // resolved to <output without .png>.diff.png when not given
  bool arbitrate = false;
  std::optional<std::string> stats_file;
};

// The exit status of a usage error (bad option or value); 1 is a failure at run time (a bad
// mesh or scene file, an unwritable output), 0 success (and --help, --version).
inline constexpr int usage_error_status = 2;
// The exit status when memory runs out (std::bad_alloc: meshes too large for the machine).
inline constexpr int out_of_memory_status = 3;

// The options, or the exit status when parsing ended the program (--help, --version, a usage
// error; the message has been printed).
[[nodiscard]] std::variant<Options, int> parse_command_line(int argc, const char* const* argv);

[[nodiscard]] const char* kernel_name(Kernel kernel) noexcept;
[[nodiscard]] const char* precision_name(Precision precision) noexcept;

}  // namespace raykit::cast
