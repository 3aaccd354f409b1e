// lib/image: the RGB8 image and its PNG round trip through stb (raykit::image).
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "raykit/image.hpp"

namespace {

std::string temporary_path(const std::string& name) {
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder != nullptr && *folder != '\0' ? folder : "/tmp") + "/raykit_image_test_" + name;
}

}  // namespace

TEST_CASE("image: construction, pixels, equality", "[unit]") {
  raykit::Image image(3, 2, {10, 20, 30});
  CHECK(image.width() == 3);
  CHECK(image.height() == 2);
  CHECK(image.bytes().size() == 18);
  CHECK(image.at(2, 1) == raykit::Rgb8{10, 20, 30});
  image.set(2, 1, {1, 2, 3});
  CHECK(image.at(2, 1) == raykit::Rgb8{1, 2, 3});
  CHECK(image.at(1, 1) == raykit::Rgb8{10, 20, 30});
  // Row-major, r g b: pixel (2, 1) starts at byte (1 * 3 + 2) * 3.
  CHECK(image.bytes()[15] == 1);
  CHECK(image.bytes()[16] == 2);
  CHECK(image.bytes()[17] == 3);
  raykit::Image other(3, 2, {10, 20, 30});
  CHECK_FALSE(image == other);
  other.set(2, 1, {1, 2, 3});
  CHECK(image == other);
  CHECK_THROWS_AS(raykit::Image(0, 5), std::invalid_argument);
  CHECK_THROWS_AS(raykit::Image(5, 0), std::invalid_argument);
  CHECK_THROWS_AS(raykit::Image(std::size_t(1) << 62, std::size_t(1) << 62), std::invalid_argument);
}

TEST_CASE("image: PNG round trip is lossless", "[unit]") {
  raykit::Image image(17, 5);
  for (std::size_t y = 0; y < image.height(); ++y) {
    for (std::size_t x = 0; x < image.width(); ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(x * 15), static_cast<std::uint8_t>(y * 50),
                       static_cast<std::uint8_t>((x * 7 + y * 13) % 256)});
    }
  }
  const std::string path = temporary_path("round_trip.png");
  raykit::write_png(path, image);
  std::ifstream file(path, std::ios::binary);
  char signature[8] = {};
  file.read(signature, 8);
  CHECK(std::string(signature + 1, 3) == "PNG");
  CHECK(raykit::read_png(path) == image);
  std::remove(path.c_str());
}

TEST_CASE("image: unwritable and unreadable paths throw with the path", "[unit]") {
  const raykit::Image image(2, 2);
  const std::string missing_folder = "/nonexistent-raykit-folder/out.png";
  try {
    raykit::write_png(missing_folder, image);
    FAIL("write_png into a missing folder did not throw");
  } catch (const std::runtime_error& error) {
    CHECK_THAT(error.what(), Catch::Contains(missing_folder) && Catch::Contains("cannot write PNG"));
  }
  try {
    (void)raykit::read_png("/nonexistent-raykit-folder/in.png");
    FAIL("read_png of a missing file did not throw");
  } catch (const std::runtime_error& error) {
    CHECK_THAT(error.what(), Catch::Contains("/nonexistent-raykit-folder/in.png") &&
                                 Catch::Contains("cannot read image"));
  }
  const std::string not_png = temporary_path("not_a.png");
  std::ofstream(not_png) << "this is not an image";
  CHECK_THROWS_WITH(raykit::read_png(not_png), Catch::Contains(not_png));
  std::remove(not_png.c_str());
}
