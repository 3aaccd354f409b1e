#include "raykit/image.hpp"

#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>

// Debian's libstb ships the implementations compiled (libstb.so); the headers only declare.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace raykit {

namespace {

constexpr std::size_t channels = 3;

std::size_t byte_count(std::size_t width, std::size_t height) {
  if (width == 0 || height == 0) {
    throw std::invalid_argument("raykit::Image: zero width or height");
  }
  if (width > std::numeric_limits<std::size_t>::max() / channels / height) {
    throw std::invalid_argument("raykit::Image: width * height overflows");
  }
  return width * height * channels;
}

// stb's encoder calls this with consecutive chunks of the PNG file.
void append_chunk(void* context, void* data, int size) {
  auto* file = static_cast<std::vector<unsigned char>*>(context);
  const auto* chunk = static_cast<const unsigned char*>(data);
  file->insert(file->end(), chunk, chunk + size);
}

[[noreturn]] void fail_writing(const std::string& path, const std::string& reason) {
  throw std::runtime_error(path + ": cannot write PNG: " + reason);
}

}  // namespace

Image::Image(std::size_t width, std::size_t height, Rgb8 fill)
    : width_(width), height_(height), bytes_(byte_count(width, height)) {
  for (std::size_t i = 0; i < bytes_.size(); i += channels) {
    bytes_[i] = fill.r;
    bytes_[i + 1] = fill.g;
    bytes_[i + 2] = fill.b;
  }
}

Rgb8 Image::at(std::size_t x, std::size_t y) const noexcept {
  const std::size_t i = (y * width_ + x) * channels;
  return {bytes_[i], bytes_[i + 1], bytes_[i + 2]};
}

void Image::set(std::size_t x, std::size_t y, Rgb8 colour) noexcept {
  const std::size_t i = (y * width_ + x) * channels;
  bytes_[i] = colour.r;
  bytes_[i + 1] = colour.g;
  bytes_[i + 2] = colour.b;
}

bool operator==(const Image& first, const Image& second) noexcept {
  return first.width() == second.width() && first.height() == second.height() &&
         first.bytes() == second.bytes();
}

void write_png(const std::string& path, const Image& image) {
  // Encoded in memory first, then written with checked stream operations, so a failed or
  // short write (stb's own file writer ignores fwrite/fclose errors) is reported.
  const std::size_t stride = image.width() * channels;
  if (image.height() > static_cast<std::size_t>(INT_MAX) ||
      stride > static_cast<std::size_t>(INT_MAX)) {
    fail_writing(path, "image too large for the PNG encoder");
  }
  std::vector<unsigned char> file;
  if (stbi_write_png_to_func(append_chunk, &file, static_cast<int>(image.width()),
                             static_cast<int>(image.height()), static_cast<int>(channels),
                             image.bytes().data(), static_cast<int>(stride)) == 0) {
    fail_writing(path, "the PNG encoder failed");
  }
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail_writing(path, errno != 0 ? std::strerror(errno) : "cannot open the file");
  out.write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  out.close();
  if (!out) fail_writing(path, errno != 0 ? std::strerror(errno) : "write failed");
}

Image read_png(const std::string& path) {
  int width = 0, height = 0, channels_in_file = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load(path.c_str(), &width, &height, &channels_in_file, static_cast<int>(channels)),
      stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    throw std::runtime_error(path + ": cannot read image: " +
                             (reason != nullptr ? reason : "unknown error"));
  }
  Image image(static_cast<std::size_t>(width), static_cast<std::size_t>(height));
  const stbi_uc* source = pixels.get();
  for (std::size_t y = 0; y < image.height(); ++y) {
    for (std::size_t x = 0; x < image.width(); ++x, source += channels) {
      image.set(x, y, {source[0], source[1], source[2]});
    }
  }
  return image;
}

}  // namespace raykit
