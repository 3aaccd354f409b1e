// raykit — an 8-bit RGB image and its PNG file form (stb_image_write / stb_image, Debian libstb).
//
// The image lives in lib/image (target raykit::image); stb never appears in this header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace raykit {

struct Rgb8 {
  std::uint8_t r, g, b;
};

[[nodiscard]] constexpr bool operator==(Rgb8 p, Rgb8 q) noexcept {
  return p.r == q.r && p.g == q.g && p.b == q.b;
}
[[nodiscard]] constexpr bool operator!=(Rgb8 p, Rgb8 q) noexcept { return !(p == q); }

// width x height pixels, row 0 at the top (PNG order), stored row by row as r, g, b bytes.
class Image {
 public:
  // Throws std::invalid_argument when a side is zero or the byte count overflows size_t.
  Image(std::size_t width, std::size_t height, Rgb8 fill = {0, 0, 0});

  [[nodiscard]] std::size_t width() const noexcept { return width_; }
  [[nodiscard]] std::size_t height() const noexcept { return height_; }
  // x < width(), y < height() (unchecked, as std::vector::operator[]).
  [[nodiscard]] Rgb8 at(std::size_t x, std::size_t y) const noexcept;
  void set(std::size_t x, std::size_t y, Rgb8 colour) noexcept;
  // width() * height() * 3 bytes.
  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const noexcept { return bytes_; }

 private:
  std::size_t width_, height_;
  std::vector<std::uint8_t> bytes_;
};

[[nodiscard]] bool operator==(const Image& first, const Image& second) noexcept;

// Writes an RGB8 PNG. Throws std::runtime_error "<path>: cannot write PNG: <reason>" when the
// file cannot be created or written (missing or unwritable directory, disk full), or when a
// side exceeds the PNG encoder's int range.
void write_png(const std::string& path, const Image& image);

// Reads any PNG (or other format stb_image knows) as RGB8: grey is replicated, alpha dropped.
// Throws std::runtime_error "<path>: cannot read image: <reason>".
[[nodiscard]] Image read_png(const std::string& path);

}  // namespace raykit
