#include "run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "arbitrate.hpp"
#include "compare.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "raykit/image.hpp"
#include "render.hpp"
#include "report.hpp"
#include "scene_file.hpp"
#include "world.hpp"

namespace raykit::cast {

namespace {

// Fails early (before a long render) when an output file cannot be created: its folder is
// missing, is not a folder, or is not writable, or the path names a folder.
void check_destination(const std::string& path) {
  const std::filesystem::path file(path);
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw std::runtime_error(path + ": cannot write: it is a directory");
  }
  if (!std::filesystem::is_directory(folder, error)) {
    throw std::runtime_error(path + ": cannot write: the directory " + folder.string() +
                             " does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0) {
    throw std::runtime_error(path + ": cannot write: the directory " + folder.string() +
                             " is not writable");
  }
}

// Refuses, before reading it, a mesh file larger than the machine's memory: loading needs
// the file and its vertices and faces in memory, several times its size in all.
void check_mesh_size(const MeshDescription& mesh) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(mesh.path, error);
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGESIZE);
  if (error || pages <= 0 || page_size <= 0) return;  // load_mesh reports a missing file
  const auto memory = static_cast<std::uintmax_t>(pages) * static_cast<std::uintmax_t>(page_size);
  if (bytes > memory) {
    throw std::runtime_error(mesh.path + ": the mesh file (" + std::to_string(bytes >> 20) +
                             " MiB) is larger than this machine's memory (" +
                             std::to_string(memory >> 20) + " MiB)");
  }
}

SceneDescription describe(const Options& options) {
  SceneDescription description =
      options.scene_file ? read_scene_file(*options.scene_file) : SceneDescription{};
  for (const std::string& path : options.meshes) {
    MeshDescription mesh;
    mesh.path = path;
    mesh.origin = "command line mesh " + path;
    description.meshes.push_back(mesh);
  }
  for (const MeshDescription& mesh : description.meshes) check_mesh_size(mesh);
  // The command line's camera settings override the scene file's.
  CameraDescription& camera = description.camera;
  if (options.camera.eye) camera.eye = options.camera.eye;
  if (options.camera.look_at) camera.look_at = options.camera.look_at;
  if (options.camera.up) camera.up = options.camera.up;
  if (options.camera.fov_degrees) camera.fov_degrees = options.camera.fov_degrees;
  return description;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <class T>
int run_in(const Options& options, const SceneDescription& description) {
  const auto build_start = std::chrono::steady_clock::now();
  World<T> world = build_world<T>(description);
  const Camera camera = make_camera(description.camera, world.bounds, options.size);
  if (world.lights.empty()) {
    // A key light above and to the left of the eye, so that shadows fall visibly.
    const double offset = 0.5 * camera.distance_to_target;
    world.lights.push_back({camera.eye + offset * (camera.up - camera.right), {1, 1, 1}});
  }
  const Scene<T> scene = world.make_scene(options.kernel);

  RunReport report;
  report.build_seconds = seconds_since(build_start);
  report.triangles = world.triangle_count;
  report.size = options.size;
  report.kernel = options.kernel;
  report.precision = options.precision;
  report.threads = options.threads;
  report.output = options.output;

  const RenderSettings settings{options.aov, options.threads, stderr_is_terminal()};
  const Render rendered = render(world, scene, camera, settings);
  report.counts = rendered.counts;
  report.seconds = rendered.seconds;
  write_whole(options.output, [&](const std::string& path) { write_png(path, rendered.image); });

  if (options.compare) {
    const Scene<T> second_scene = world.make_scene(*options.compare);
    const std::vector<PixelHit> second = cast_eye_rays(second_scene, camera, settings);
    report.compare_kernel = options.compare;
    report.compare = count_differences(rendered.hits, second);
    report.diff_output = options.diff_output;
    const Image difference = difference_image(rendered.image, rendered.hits, second);
    write_whole(options.diff_output, [&](const std::string& path) { write_png(path, difference); });
    if (options.arbitrate) {
      report.arbitrate =
          arbitrate(world, camera, rendered.hits, second, settings.show_progress);
    }
  }
  std::fputs(summary(report).c_str(), stdout);
  if (options.stats_file) {
    write_whole(*options.stats_file, [&](const std::string& path) { write_stats(path, report); });
  }
  return 0;
}

}  // namespace

int run(const Options& options) {
  check_destination(options.output);
  if (options.compare) check_destination(options.diff_output);
  if (options.stats_file) check_destination(*options.stats_file);
  const SceneDescription description = describe(options);
  return options.precision == Precision::single_precision ? run_in<float>(options, description)
                                                          : run_in<double>(options, description);
}

}  // namespace raykit::cast
