#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <tbb/info.h>

#ifndef RAYKIT_VERSION
#error "RAYKIT_VERSION must be defined by the build (the project version)"
#endif

namespace raykit::cast {

namespace {

const std::map<std::string, Kernel> kernels{{"moller_trumbore", Kernel::moller_trumbore},
                                            {"watertight", Kernel::watertight},
                                            {"exact", Kernel::exact},
                                            {"exact_half_open", Kernel::exact_half_open},
                                            {"embree_native", Kernel::embree_native}};
const std::map<std::string, Precision> precisions{{"float", Precision::single_precision},
                                                  {"double", Precision::double_precision}};
const std::map<std::string, Aov> aovs{{"depth", Aov::depth},
                                      {"normal", Aov::normal},
                                      {"id", Aov::id},
                                      {"barycentric", Aov::barycentric}};

// "x,y,z" -> a vector; the message names the option.
Vec3<double> parse_vec3(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  double x = 0, y = 0, z = 0;
  char comma1 = 0, comma2 = 0;
  if (!(in >> x >> comma1 >> y >> comma2 >> z) || comma1 != ',' || comma2 != ',' ||
      !(in >> std::ws).eof() || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    throw CLI::ValidationError(option, "expected three finite numbers X,Y,Z, got \"" + text + "\"");
  }
  return {x, y, z};
}

// "WxH" -> an image size within the documented limits.
ImageSize parse_size(const std::string& text) {
  std::istringstream in(text);
  long long width = 0, height = 0;
  char times = 0;
  if (!(in >> width >> times >> height) || times != 'x' || !(in >> std::ws).eof()) {
    throw CLI::ValidationError("--size",
                               "expected WIDTHxHEIGHT such as 800x600, got \"" + text + "\"");
  }
  if (width <= 0 || height <= 0) {
    throw CLI::ValidationError("--size", "the width and the height must be at least 1, got \"" +
                                             text + "\"");
  }
  const auto w = static_cast<unsigned long long>(width);
  const auto h = static_cast<unsigned long long>(height);
  if (w > max_image_side || h > max_image_side || w * h > max_image_pixels) {
    throw CLI::ValidationError(
        "--size", "\"" + text + "\" is too large: at most " + std::to_string(max_image_side) +
                      " pixels per side and " + std::to_string(max_image_pixels) +
                      " pixels in all (64 Mpixel, e.g. 8192x8192)");
  }
  return {static_cast<std::size_t>(w), static_cast<std::size_t>(h)};
}

std::string diff_path_for(const std::string& output) {
  const std::string extension = ".png";
  const bool has_extension = output.size() > extension.size() &&
                             output.compare(output.size() - extension.size(), extension.size(),
                                            extension) == 0;
  return (has_extension ? output.substr(0, output.size() - extension.size()) : output) +
         ".diff.png";
}

std::string choices(const std::map<std::string, Kernel>& map) {
  std::string list;
  for (const auto& entry : map) list += (list.empty() ? "" : "|") + entry.first;
  return list;
}

}  // namespace

const char* kernel_name(Kernel kernel) noexcept {
  for (const auto& entry : kernels) {
    if (entry.second == kernel) return entry.first.c_str();
  }
  return "unknown";
}

const char* precision_name(Precision precision) noexcept {
  return precision == Precision::single_precision ? "float" : "double";
}

std::variant<Options, int> parse_command_line(int argc, const char* const* argv) {
  CLI::App app{
      "raykit-cast " RAYKIT_VERSION " - the seed's scanline ray caster on raykit's kernels: an "
      "eye ray per pixel, its closest hit, Phong shading with shadow rays, PNG output.",
      "raykit-cast"};
  app.set_version_flag("--version", "raykit-cast " RAYKIT_VERSION);
  app.footer(
      "Exit status: 0 success, 1 bad input file or unwritable output, 2 usage error.\n"
      "Scene file schema and examples: tools/raykit-cast/README.md.");
  Options options;
  std::string size_text, eye_text, look_at_text, up_text;
  std::string kernel_text, precision_text, aov_text, compare_text, diff_text, stats_text;
  std::string scene_text;
  double fov = 0;
  long long threads = 0;

  app.add_option("meshes", options.meshes, "Mesh files (OBJ, OFF, PLY, STL, OM) to render")
      ->type_name("MESH");
  app.add_option("--scene", scene_text, "Scene file (JSON): meshes, spheres, planes, polygons, "
                                        "lights, camera, background")
      ->type_name("FILE");
  app.add_option("-o,--output", options.output, "The PNG to write")->required()->type_name("FILE");
  app.add_option("--size", size_text, "Image size (default 800x600; at most 16384 per side, "
                                      "64 Mpixel in all)")
      ->type_name("WxH");
  app.add_option("--eye", eye_text, "Eye position (default: framing the scene's bounds)")
      ->type_name("X,Y,Z");
  app.add_option("--look-at", look_at_text, "Point looked at (default: the bounds' centre)")
      ->type_name("X,Y,Z");
  app.add_option("--up", up_text, "Up direction (default 0,1,0)")->type_name("X,Y,Z");
  app.add_option("--fov", fov, "Vertical field of view in degrees (default 40)")
      ->check(CLI::Range(0.01, 179.0))
      ->type_name("DEGREES");
  app.add_option("--kernel", kernel_text, "Intersection kernel (default exact)")
      ->check(CLI::IsMember(kernels).description(""))
      ->type_name(choices(kernels));
  app.add_option("--precision", precision_text, "Scalar type of the geometry and rays "
                                                "(default float)")
      ->check(CLI::IsMember(precisions).description(""))
      ->type_name("float|double");
  app.add_option("--threads", threads, "Threads (default: all cores); the image is the same "
                                       "for every count")
      ->check(CLI::Range(1LL, static_cast<long long>(max_threads)))
      ->type_name("N");
  app.add_option("--aov", aov_text, "Write a debugging image instead of the shaded one")
      ->check(CLI::IsMember(aovs).description(""))
      ->type_name("depth|normal|id|barycentric");
  app.add_option("--compare", compare_text, "Second kernel on the same eye rays: count the "
                                            "pixels whose hit/miss or primitive differ and "
                                            "write a difference image")
      ->check(CLI::IsMember(kernels).description(""))
      ->type_name(choices(kernels));
  app.add_option("--diff", diff_text, "Where --compare writes the difference image "
                                      "(default: OUTPUT with .png replaced by .diff.png)")
      ->type_name("FILE");
  CLI::Option* arbitrate = app.add_flag("--arbitrate", options.arbitrate,
                                        "Decide each differing pixel with the exact CGAL oracle");
  app.add_option("--stats", stats_text, "Write the counts and timings as JSON")
      ->type_name("FILE");
  arbitrate->needs(app.get_option("--compare"));
  app.get_option("--diff")->needs(app.get_option("--compare"));

  try {
    app.parse(argc, argv);
    if (!scene_text.empty()) options.scene_file = scene_text;
    if (options.meshes.empty() && !options.scene_file) {
      throw CLI::ValidationError("MESH", "nothing to render: give mesh files or --scene FILE");
    }
    if (!size_text.empty()) options.size = parse_size(size_text);
    if (!eye_text.empty()) options.camera.eye = parse_vec3("--eye", eye_text);
    if (!look_at_text.empty()) options.camera.look_at = parse_vec3("--look-at", look_at_text);
    if (!up_text.empty()) {
      options.camera.up = parse_vec3("--up", up_text);
      if (is_zero(*options.camera.up)) throw CLI::ValidationError("--up", "must not be zero");
    }
    if (app.count("--fov") > 0) options.camera.fov_degrees = fov;
    if (!kernel_text.empty()) options.kernel = kernels.at(kernel_text);
    if (!precision_text.empty()) options.precision = precisions.at(precision_text);
    if (!aov_text.empty()) options.aov = aovs.at(aov_text);
    if (!compare_text.empty()) options.compare = kernels.at(compare_text);
    options.threads = threads > 0 ? static_cast<std::size_t>(threads)
                                  : static_cast<std::size_t>(tbb::info::default_concurrency());
    options.diff_output = diff_text.empty() ? diff_path_for(options.output) : diff_text;
    if (!stats_text.empty()) options.stats_file = stats_text;
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    std::fprintf(stderr, "raykit-cast: error: %s\nRun raykit-cast --help for the options.\n",
                 error.what());
    return usage_error_status;
  }
  return options;
}

}  // namespace raykit::cast
