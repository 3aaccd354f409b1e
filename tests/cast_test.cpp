// raykit-cast (tools/raykit-cast), run as a program on small scenes written here: properties of
// its PNGs (read back with raykit::image), of its --aov images and of its --stats JSON, its
// determinism across thread counts, and its error messages and exit statuses.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "raykit/image.hpp"
#include "support/address_sanitizer.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using raykit_test::Outcome;

Outcome cast(const std::vector<std::string>& arguments) {
  return raykit_test::run_program(RAYKIT_CAST_EXECUTABLE, arguments);
}

fs::path work_folder(const std::string& name) { return raykit_test::fresh_folder(RAYKIT_CAST_WORK_DIR, name); }

std::string write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

std::string read_bytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

bool is_black(raykit::Rgb8 p) { return p.r == 0 && p.g == 0 && p.b == 0; }
int luma(raykit::Rgb8 p) { return (p.r + p.g + p.b) / 3; }

// sRGB encoding of a linear value, as the tool does, for predicted pixel values.
int srgb_byte(double linear) {
  const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<int>(std::lround(255 * encoded));
}

const char* const octahedron_off =
    "OFF\n6 8 0\n"
    "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

// A mesh, a sphere, a ground plane with a checker, a polygon and two lights.
std::string mixed_scene(const fs::path& folder) {
  write_file(folder / "octahedron.off", octahedron_off);
  return write_file(folder / "scene.json", R"({
    "camera": {"eye": [0.5, 2.5, 6], "look_at": [0, 0.5, 0], "fov": 45},
    "meshes": [{"file": "octahedron.off",
                "transform": {"scale": 0.8, "rotate": {"axis": [0, 1, 0], "degrees": 30},
                              "translate": [-1.2, 0.8, 0]},
                "material": {"color": [0.9, 0.4, 0.2]}}],
    "spheres": [{"center": [1.1, 0.7, 0.3], "radius": 0.7,
                 "material": {"color": [0.3, 0.5, 0.9], "specular": 0.6, "shininess": 64}}],
    "planes": [{"normal": [0, 1, 0], "point": [0, 0, 0],
                "material": {"checker": {"color": [0.2, 0.2, 0.2], "scale": 1}}}],
    "polygons": [{"vertices": [[-2, 0, -2], [2, 0, -2], [2, 2, -2], [0, 3, -2], [-2, 2, -2]],
                  "material": {"color": [0.6, 0.8, 0.6]}}],
    "lights": [{"position": [4, 6, 4]}, {"position": [-5, 4, 2], "intensity": 0.4}]
  })");
}

}  // namespace

namespace Catch {
template <>
struct StringMaker<raykit::Rgb8> {
  static std::string convert(raykit::Rgb8 p) {
    return "(" + std::to_string(p.r) + ", " + std::to_string(p.g) + ", " + std::to_string(p.b) + ")";
  }
};
}  // namespace Catch

TEST_CASE("cast: a sphere's silhouette covers its projected disc", "[cast]") {
  // A sphere of radius r at distance D on the optical axis projects to a disc of angular
  // radius asin(r / D), i.e. of R = tan(asin(r / D)) / tan(fov / 2) * (H / 2) pixels. Counting
  // the pixels whose centre ray hits: every pixel centre within R - h of the disc's centre
  // hits and none beyond R + h (h = sqrt(2)/2, half a pixel diagonal), so the count lies in
  // [pi (R - h)^2, pi (R + h)^2]: within pi (sqrt(2) R + 1/2) of pi R^2. The image is not square,
  // so a field of view taken horizontally instead of vertically would be caught (R 33% off).
  const fs::path folder = work_folder("silhouette");
  const std::string scene = write_file(folder / "sphere.json", R"({
    "camera": {"eye": [0, 0, 10], "look_at": [0, 0, 0], "fov": 30},
    "spheres": [{"center": [0, 0, 0], "radius": 1}]
  })");
  const std::size_t width = 401, height = 301;
  for (const char* precision : {"float", "double"}) {
    const std::string png = (folder / (std::string("id_") + precision + ".png")).string();
    const Outcome outcome = cast({"--scene", scene, "--size", "401x301", "--aov", "id", "--precision",
                                  precision, "-o", png});
    REQUIRE(outcome.status == 0);
    const raykit::Image image = raykit::read_png(png);
    REQUIRE(image.width() == width);
    REQUIRE(image.height() == height);
    double count = 0, sum_x = 0, sum_y = 0;
    for (std::size_t y = 0; y < height; ++y) {
      for (std::size_t x = 0; x < width; ++x) {
        if (is_black(image.at(x, y))) continue;
        ++count;
        sum_x += static_cast<double>(x);
        sum_y += static_cast<double>(y);
      }
    }
    const double pi = std::acos(-1.0);
    const double radius = std::tan(std::asin(0.1)) / std::tan(15 * pi / 180) * (height / 2.0);
    const double area = pi * radius * radius;
    INFO(precision << ": " << count << " pixels, disc area " << area << ", R = " << radius);
    CHECK(std::abs(count - area) <= pi * (std::sqrt(2.0) * radius + 0.5));
    // Centred on the middle pixel (200, 150), up to the same discretisation.
    CHECK(std::abs(sum_x / count - 200) < 0.5);
    CHECK(std::abs(sum_y / count - 150) < 0.5);
  }
  // The depth AOV: the nearest hit (the sphere's front at the image centre) is the brightest.
  const std::string depth = (folder / "depth.png").string();
  REQUIRE(cast({"--scene", scene, "--size", "401x301", "--aov", "depth", "-o", depth}).status == 0);
  const raykit::Image depth_image = raykit::read_png(depth);
  CHECK(depth_image.at(200, 150) == raykit::Rgb8{255, 255, 255});
  CHECK(is_black(depth_image.at(0, 0)));
  CHECK(luma(depth_image.at(200 + 40, 150)) < 255);
}

TEST_CASE("cast: shadows, lit plane and background, the Phong values", "[cast]") {
  // Light straight above the plane point at the image centre (0, 0, 0); a sphere between them
  // shadows it. Material defaults: colour 0.8, ambient 0.1, diffuse 0.8 (specular negligible:
  // R.V = 0.447, ^32). Lit: 0.1 * 0.8 + 0.8 * 0.8 * (N.L = 1) = 0.72; shadowed: 0.08 (linear).
  const fs::path folder = work_folder("shadow");
  const auto scene_with_sphere_at = [&](const std::string& name, const std::string& center) {
    return write_file(folder / name, R"({
      "camera": {"eye": [0, 3, 6], "look_at": [0, 0, 0], "fov": 60},
      "background": [1, 0, 1],
      "spheres": [{"center": )" + center + R"(, "radius": 0.5}],
      "planes": [{"normal": [0, 1, 0], "point": [0, 0, 0]}],
      "lights": [{"position": [0, 5, 0]}]
    })");
  };
  const std::string blocked = scene_with_sphere_at("blocked.json", "[0, 1, 0]");
  const std::string clear = scene_with_sphere_at("clear.json", "[100, 1, 0]");
  for (const char* kernel : {"exact", "watertight", "moller_trumbore", "embree_native"}) {
    for (const char* precision : {"float", "double"}) {
      INFO(kernel << "/" << precision);
      const std::string shadowed_png = (folder / "shadowed.png").string();
      const std::string lit_png = (folder / "lit.png").string();
      const std::vector<std::string> common{"--size", "201x151", "--kernel", kernel, "--precision", precision};
      std::vector<std::string> arguments = common;
      arguments.insert(arguments.end(), {"--scene", blocked, "-o", shadowed_png});
      REQUIRE(cast(arguments).status == 0);
      arguments = common;
      arguments.insert(arguments.end(), {"--scene", clear, "-o", lit_png});
      REQUIRE(cast(arguments).status == 0);
      const raykit::Image shadowed = raykit::read_png(shadowed_png), lit = raykit::read_png(lit_png);
      const raykit::Rgb8 under = shadowed.at(100, 75), open = lit.at(100, 75);
      CHECK(std::abs(under.r - srgb_byte(0.08)) <= 1);
      CHECK(std::abs(open.r - srgb_byte(0.72)) <= 1);
      CHECK(under.r == under.g);
      CHECK(under.g == under.b);
      // The top row looks above the horizon: the background (magenta).
      CHECK(shadowed.at(0, 0) == raykit::Rgb8{255, 0, 255});
      CHECK(lit.at(200, 0) == raykit::Rgb8{255, 0, 255});
      // No shadow acne: the lit plane around the centre is lit at every pixel (a shadow ray
      // re-hitting the plane would leave ambient-only pixels).
      for (std::size_t y = 65; y <= 85; ++y) {
        for (std::size_t x = 90; x <= 110; ++x) CHECK(luma(lit.at(x, y)) > srgb_byte(0.5));
      }
    }
  }
}

TEST_CASE("cast: the PNG is byte-identical for 1, 2 and 3 threads", "[cast]") {
  const fs::path folder = work_folder("threads");
  const std::string scene = mixed_scene(folder);
  std::vector<std::string> images;
  for (const char* threads : {"1", "2", "3"}) {
    const std::string png = (folder / (std::string("threads_") + threads + ".png")).string();
    REQUIRE(cast({"--scene", scene, "--size", "160x120", "--threads", threads, "-o", png}).status == 0);
    images.push_back(read_bytes(png));
  }
  REQUIRE(images[0].size() > 0);
  CHECK(images[0] == images[1]);
  CHECK(images[0] == images[2]);
  // The scene is not trivial: several distinct colours.
  const raykit::Image image = raykit::read_png((folder / "threads_1.png").string());
  std::vector<int> lumas;
  for (std::size_t x = 0; x < image.width(); x += 8) lumas.push_back(luma(image.at(x, image.height() / 2)));
  std::sort(lumas.begin(), lumas.end());
  CHECK(std::unique(lumas.begin(), lumas.end()) - lumas.begin() > 4);
}

TEST_CASE("cast: --stats keys and their consistency, with --compare and --arbitrate", "[cast]") {
  const fs::path folder = work_folder("stats");
  const std::string scene = mixed_scene(folder);
  const std::string stats_path = (folder / "stats.json").string();
  const std::string png = (folder / "out.png").string();
  const Outcome outcome = cast({"--scene", scene, "--size", "120x90", "--kernel", "exact", "--compare",
                                "moller_trumbore", "--arbitrate", "--stats", stats_path, "-o", png});
  REQUIRE(outcome.status == 0);
  CHECK_THAT(outcome.output, Catch::Contains("rays") && Catch::Contains("Mrays/s") &&
                                 Catch::Contains("triangles") && Catch::Contains(png));
  CHECK(fs::exists(folder / "out.diff.png"));  // the default difference image beside the output
  const nlohmann::json stats = read_json(stats_path);
  for (const char* key : {"triangles", "eye_rays", "eye_hits", "shadow_rays", "seconds", "rays_per_second",
                          "compare", "arbitrate"}) {
    INFO(key);
    CHECK(stats.contains(key));
  }
  CHECK(stats["triangles"] == 8);
  CHECK(stats["eye_rays"] == 120 * 90);
  CHECK(stats["eye_hits"] <= stats["eye_rays"]);
  CHECK(stats["eye_hits"] > 0);
  // Two lights: at most two shadow rays per hit (none toward a light behind the surface).
  CHECK(stats["shadow_rays"] <= 2 * stats["eye_hits"].get<long long>());
  CHECK(stats["shadow_rays"] > 0);
  CHECK(stats["seconds"] > 0);
  const double rays = stats["eye_rays"].get<double>() + stats["shadow_rays"].get<double>();
  CHECK(stats["rays_per_second"].get<double>() == Approx(rays / stats["seconds"].get<double>()).epsilon(1e-9));
  const nlohmann::json& compare = stats["compare"];
  for (const char* key : {"pixels", "differ", "hit_miss", "primitive"}) CHECK(compare.contains(key));
  CHECK(compare["pixels"] == 120 * 90);
  CHECK(compare["differ"].get<long long>() == compare["hit_miss"].get<long long>() + compare["primitive"].get<long long>());
  const nlohmann::json& arbitrate = stats["arbitrate"];
  for (const char* key : {"first_right", "second_right", "both_wrong"}) CHECK(arbitrate.contains(key));
  CHECK(arbitrate["first_right"].get<long long>() + arbitrate["second_right"].get<long long>() -
            arbitrate["both_right"].get<long long>() + arbitrate["both_wrong"].get<long long>() ==
        compare["differ"].get<long long>());
  // Without --compare there is no compare object.
  const std::string plain_stats = (folder / "plain.json").string();
  REQUIRE(cast({"--scene", scene, "--size", "40x30", "--stats", plain_stats, "-o", png}).status == 0);
  CHECK_FALSE(read_json(plain_stats).contains("compare"));
}

TEST_CASE("cast: per-vertex colours and the UV checker are interpolated with barycentrics", "[cast]") {
  // Ambient-only materials (ambient 1, no diffuse or specular) make a pixel the sRGB encoding
  // of the interpolated colour itself.
  const fs::path folder = work_folder("interpolation");
  write_file(folder / "triangle.off", "OFF\n3 1 0\n-1 -1 0\n1 -1 0\n0 2 0\n3 0 1 2\n");
  write_file(folder / "quad.obj",
             "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
             "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
  const std::string flat = R"("ambient": 1, "diffuse": 0, "specular": 0)";
  const std::string scene = write_file(folder / "scene.json", R"({
    "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "fov": 50},
    "meshes": [{"file": "triangle.off", "vertex_colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                "material": {)" + flat + R"(}},
               {"file": "quad.obj", "transform": {"translate": [4, 0, -10]},
                "material": {)" + flat + R"(, "color": [1, 1, 1],
                             "checker": {"color": [0, 0, 0], "scale": 2}}}]
  })");
  const std::string png = (folder / "out.png").string();
  REQUIRE(cast({"--scene", scene, "--size", "201x201", "-o", png}).status == 0);
  const raykit::Image image = raykit::read_png(png);
  // The centre ray meets the triangle at its centroid: one third of each vertex colour.
  const raykit::Rgb8 centroid = image.at(100, 100);
  CHECK(std::abs(centroid.r - srgb_byte(1.0 / 3)) <= 2);
  CHECK(std::abs(centroid.g - srgb_byte(1.0 / 3)) <= 2);
  CHECK(std::abs(centroid.b - srgb_byte(1.0 / 3)) <= 2);
  // Near the top vertex (0, 2): mostly blue. The pixel row of y = 1.6 at distance 5 and fov 50.
  const double pixels_per_unit = 100.5 / (5 * std::tan(25 * std::acos(-1.0) / 180));
  const auto row = static_cast<std::size_t>(std::lround(100 - 1.6 * pixels_per_unit));
  CHECK(image.at(100, row).b > 200);
  CHECK(image.at(100, row).r < 150);

  // The quad, right of the triangle at distance 15: u, v in [0, 1] over its [-1, 1]^2, two
  // squares per unit: the quadrant of (u, v) = (0.25, 0.75) is black, (0.75, 0.75) white.
  const double quad_pixels = 100.5 / (15 * std::tan(25 * std::acos(-1.0) / 180));
  const auto column = [&](double x) { return static_cast<std::size_t>(std::lround(100 + (4 + x) * quad_pixels)); };
  const auto line = [&](double y) { return static_cast<std::size_t>(std::lround(100 - y * quad_pixels)); };
  CHECK(image.at(column(-0.5), line(0.5)) == raykit::Rgb8{0, 0, 0});      // u 0.25, v 0.75: odd
  CHECK(image.at(column(0.5), line(0.5)) == raykit::Rgb8{255, 255, 255});  // u 0.75, v 0.75: even
  CHECK(image.at(column(0.7), line(-0.7)) == raykit::Rgb8{0, 0, 0});       // u 0.85, v 0.15: odd
}

TEST_CASE("cast: a camera inside geometry renders", "[cast]") {
  const fs::path folder = work_folder("inside");
  const std::string scene = write_file(folder / "scene.json", R"({
    "camera": {"eye": [0.1, 0.2, 0.3], "look_at": [1, 0, 0]},
    "spheres": [{"center": [0, 0, 0], "radius": 2}],
    "lights": [{"position": [0, 1, 0]}]
  })");
  const std::string stats = (folder / "stats.json").string();
  const std::string png = (folder / "out.png").string();
  for (const char* kernel : {"exact", "watertight", "embree_native"}) {
    INFO(kernel);
    REQUIRE(cast({"--scene", scene, "--size", "64x48", "--kernel", kernel, "--stats", stats, "-o", png}).status == 0);
    const nlohmann::json counts = read_json(stats);
    CHECK(counts["eye_hits"] == counts["eye_rays"]);  // every eye ray meets the sphere from inside
    // The inside is lit by the light inside it: the centre pixel is brighter than ambient.
    CHECK(luma(raykit::read_png(png).at(32, 24)) > srgb_byte(0.1));
  }
}

TEST_CASE("cast: help and version", "[cast]") {
  const Outcome help = cast({"--help"});
  CHECK(help.status == 0);
  for (const char* option : {"--scene", "--size", "--eye", "--look-at", "--up", "--fov", "--kernel", "--precision",
                             "--threads", "--aov", "--compare", "--arbitrate", "--diff", "--stats", "--version"}) {
    CHECK_THAT(help.output, Catch::Contains(option));
  }
  const Outcome version = cast({"--version"});
  CHECK(version.status == 0);
  CHECK_THAT(version.output, Catch::Contains(std::string("raykit-cast ") + RAYKIT_VERSION));
}

TEST_CASE("cast: bad input gets a message and a non-zero status, never a crash", "[cast]") {
  const fs::path folder = work_folder("errors");
  const std::string out = (folder / "out.png").string();
  const std::string mesh = write_file(folder / "octahedron.off", octahedron_off);
  const std::string broken_mesh = write_file(folder / "broken.off", "OFF\n3 1 0\n0 0 0\n1 0\n");
  const auto scene = [&](const std::string& name, const std::string& text) {
    return write_file(folder / name, text);
  };
  struct Case {
    std::vector<std::string> arguments;
    int status;
    std::vector<std::string> message;  // substrings
  };
  const std::vector<Case> cases{
      {{}, 2, {"--output"}},
      {{"-o", out}, 2, {"nothing to render"}},
      {{"/nonexistent/mesh.off", "-o", out}, 1, {"cannot load mesh", "/nonexistent/mesh.off"}},
      {{broken_mesh, "-o", out}, 1, {"cannot load mesh", broken_mesh}},
      {{"--scene", (folder / "missing.json").string(), "-o", out}, 1, {"missing.json", "cannot open the scene file"}},
      {{"--scene", scene("malformed.json", "{\"spheres\": [ {\"center\": [0,0,0], }"), "-o", out}, 1,
       {"malformed.json", "malformed JSON"}},
      {{"--scene", scene("unknown.json", R"({"spheres": [{"center": [0, 0, 0], "radius": 1, "colour": [1, 0, 0]}]})"),
        "-o", out},
       1,
       {"unknown.json", "spheres[0]", "unknown key \"colour\""}},
      {{"--scene", scene("type.json", R"({"spheres": [{"center": [0, 0, 0], "radius": "big"}]})"), "-o", out}, 1,
       {"spheres[0].radius", "expected a number"}},
      {{"--scene", scene("vector.json", R"({"lights": [{"position": [0, 1]}], "spheres": []})"), "-o", out}, 1,
       {"lights[0].position", "3 numbers"}},
      {{"--scene", scene("negative.json", R"({"spheres": [{"center": [0, 0, 0], "radius": -1}]})"), "-o", out}, 1,
       {"spheres[0].radius", "positive"}},
      {{"--scene", scene("top.json", R"([1, 2, 3])"), "-o", out}, 1, {"top level", "expected an object"}},
      {{"--scene", scene("polygon.json", R"({"polygons": [{"vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}]})"), "-o",
        out},
       1,
       {"polygons[0].vertices", "zero area"}},
      {{"--scene", scene("planes.json", R"({"planes": [{"normal": [0, 1, 0], "d": 0}]})"), "-o", out}, 1,
       {"nothing to frame"}},
      {{"--scene", scene("colours.json", R"({"meshes": [{"file": "octahedron.off", "vertex_colors": [[1, 0, 0]]}]})"),
        "-o", out},
       1,
       {"meshes[0].vertex_colors", "6 vertices"}},
      {{"--scene",
        scene("checker.json", R"({"meshes": [{"file": "octahedron.off", "material": {"checker": {"scale": 2}}}]})"),
        "-o", out},
       1,
       {"meshes[0].material.checker", "texture coordinates"}},
      {{"--scene", scene("mesh.json", R"({"meshes": [{"file": "absent.off"}]})"), "-o", out}, 1,
       {"cannot load mesh", "absent.off"}},
      {{mesh, "--frobnicate", "-o", out}, 2, {"frobnicate"}},
      {{mesh, "--kernel", "fast", "-o", out}, 2, {"--kernel", "fast"}},
      {{mesh, "--compare", "slow", "-o", out}, 2, {"--compare", "slow"}},
      {{mesh, "--precision", "half", "-o", out}, 2, {"--precision"}},
      {{mesh, "--aov", "colour", "-o", out}, 2, {"--aov"}},
      {{mesh, "--size", "0x10", "-o", out}, 2, {"--size", "at least 1"}},
      {{mesh, "--size", "800", "-o", out}, 2, {"--size", "WIDTHxHEIGHT"}},
      {{mesh, "--size", "20000x10", "-o", out}, 2, {"--size", "too large"}},
      {{mesh, "--size", "9000x9000", "-o", out}, 2, {"--size", "too large"}},
      {{mesh, "--threads", "0", "-o", out}, 2, {"--threads"}},
      {{mesh, "--eye", "1,2", "-o", out}, 2, {"--eye", "X,Y,Z"}},
      {{mesh, "--fov", "180", "-o", out}, 2, {"--fov"}},
      {{mesh, "--arbitrate", "-o", out}, 2, {"--arbitrate", "--compare"}},
      {{mesh, "--eye", "0,0,0", "--look-at", "0,0,0", "-o", out}, 1, {"coincide"}},
      {{mesh, "--eye", "0,5,0", "--look-at", "0,0,0", "-o", out}, 1, {"parallel"}},
      {{mesh, "-o", "/nonexistent-raykit-folder/out.png"}, 1, {"/nonexistent-raykit-folder", "does not exist"}},
      {{mesh, "-o", folder.string()}, 1, {"is a directory"}},
      {{mesh, "--stats", "/nonexistent-raykit-folder/s.json", "-o", out}, 1, {"/nonexistent-raykit-folder/s.json"}},
  };
  for (const Case& test : cases) {
    std::string shown;
    for (const std::string& argument : test.arguments) shown += " " + argument;
    const Outcome outcome = cast(test.arguments);
    INFO("raykit-cast" << shown << "\n" << outcome.output);
    CHECK(outcome.status == test.status);
    for (const std::string& part : test.message) CHECK_THAT(outcome.output, Catch::Contains(part));
  }
}

TEST_CASE("cast: a mesh larger than memory is refused unread, memory running out is status 3", "[cast]") {
  const fs::path folder = work_folder("memory");
  // A sparse file one byte larger than the machine's memory: no disk and no memory unless read.
  const auto memory = static_cast<std::uintmax_t>(sysconf(_SC_PHYS_PAGES)) *
                      static_cast<std::uintmax_t>(sysconf(_SC_PAGESIZE));
  const std::string huge = write_file(folder / "huge.off", "OFF\n");
  fs::resize_file(huge, memory + 1);
  const std::string out = (folder / "out.png").string();
  const Outcome refused = cast({huge, "-o", out});
  INFO(refused.output);
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output, Catch::Contains(huge + ": the mesh file (" + std::to_string((memory + 1) >> 20) +
                                             " MiB) is larger than this machine's memory"));
  fs::remove(huge);
  if (raykit_test::address_sanitizer) return;  // (no address-space limit under it)
  // The largest image raykit-cast takes (64 Mpixel) in an address space of 400 MB, which holds
  // the program, Embree and TBB (about 200 MB) but not the image's buffers.
  const std::string mesh = write_file(folder / "octahedron.off", octahedron_off);
  const Outcome starved = raykit_test::run_program(
      "sh", {"-c", "ulimit -v 400000 && exec \"$0\" \"$@\"", RAYKIT_CAST_EXECUTABLE, mesh, "--size",
             "8192x8192", "--threads", "1", "-o", out});
  INFO(starved.output);
  CHECK(starved.status == 3);
  CHECK_THAT(starved.output, Catch::Contains("raykit-cast: error: out of memory"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("cast: an interrupted render leaves no output file, partial or not", "[cast]") {
  const fs::path folder = work_folder("interrupt");
  const std::string mesh = write_file(folder / "octahedron.off", octahedron_off);
  const std::string out = (folder / "out.png").string();
  // A render of several seconds on one thread, interrupted after half a second.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    execl(RAYKIT_CAST_EXECUTABLE, RAYKIT_CAST_EXECUTABLE, mesh.c_str(), "--size", "3000x3000", "--threads",
          "1", "--stats", (folder / "stats.json").c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(child, SIGINT);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(folder)) left.push_back(entry.path().filename().string());
  CHECK(left == std::vector<std::string>{"octahedron.off"});
}

TEST_CASE("cast: on the bunny, exact is right wherever embree_native differs", "[cast][mesh]") {
  // The 69,666-triangle glmark2 bunny (tools/fetch-bench-data.sh, the ctest fixture
  // mesh.fetch_bench_data). Every pixel where the two kernels disagree is decided by the CGAL
  // oracle: exact must be right at every one (arbitrate.first_right == compare.differ).
  // RAYKIT_CAST_BUNNY_SIZE (default 200x150) renders it larger.
  std::string cache;
  if (const char* configured = std::getenv("RAYKIT_TEST_DATA"); configured != nullptr && *configured != '\0') {
    cache = configured;
  } else {
    const char* home = std::getenv("HOME");
    cache = std::string(home != nullptr && *home != '\0' ? home : "/tmp") + "/.cache/raykit-test-data";
  }
  const fs::path bunny = fs::path(cache) / "glmark2" / "bunny.obj";
  if (!fs::exists(bunny)) {
    WARN("*** SKIPPED: " << bunny << " is missing (tools/fetch-bench-data.sh could not fetch Debian's "
                         "glmark2-data). The real-mesh raykit-cast case did not run. ***");
    return;
  }
  const char* size_variable = std::getenv("RAYKIT_CAST_BUNNY_SIZE");
  const std::string size = size_variable != nullptr && *size_variable != '\0' ? size_variable : "200x150";
  const fs::path folder = work_folder("bunny");
  // Alone, the kernels rarely disagree (rays within float rounding of an edge). With a small
  // sphere 10^4 away, Embree's float space (the whole scene's box scaled to ~1) rounds the
  // bunny's vertices to about 10^-3 of its size, so embree_native gets pixels wrong along
  // many edges: there the oracle must side with exact and against embree_native.
  const std::string far_scene = write_file(folder / "far.json", R"({
    "camera": {"eye": [0.6, 0.4, 4], "look_at": [0, 0, 0], "fov": 40},
    "meshes": [{"file": )" + nlohmann::json(bunny.string()).dump() + R"(}],
    "spheres": [{"center": [1e4, 0, 0], "radius": 1}]
  })");
  for (const bool far : {false, true}) {
    for (const char* precision : {"float", "double"}) {
      const std::string name = std::string(far ? "far_" : "alone_") + precision;
      const std::string stats_path = (folder / (name + ".json")).string();
      std::vector<std::string> arguments{"--size", size, "--precision", precision, "--kernel", "exact",
                                         "--compare", "embree_native", "--arbitrate", "--stats", stats_path,
                                         "-o", (folder / (name + ".png")).string()};
      const std::vector<std::string> input =
          far ? std::vector<std::string>{"--scene", far_scene} : std::vector<std::string>{bunny.string()};
      arguments.insert(arguments.begin(), input.begin(), input.end());
      REQUIRE(cast(arguments).status == 0);
      const nlohmann::json stats = read_json(stats_path);
      const nlohmann::json& compare = stats["compare"];
      const nlohmann::json& arbitrate = stats["arbitrate"];
      WARN(name << ": exact vs embree_native differ at " << compare["differ"] << " of " << compare["pixels"]
                << " pixels (hit/miss " << compare["hit_miss"] << ", primitive " << compare["primitive"]
                << "); oracle: exact right " << arbitrate["first_right"] << ", embree_native right "
                << arbitrate["second_right"] << ", both wrong " << arbitrate["both_wrong"]);
      CHECK(stats["triangles"] == 69666);
      CHECK(stats["eye_hits"] > 0);
      CHECK(arbitrate["first_right"] == compare["differ"]);
      if (far) {
        CHECK(compare["differ"] > 0);
        CHECK(arbitrate["second_right"] < compare["differ"]);
      }
    }
  }
}
