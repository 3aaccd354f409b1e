#include "mesh_file.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

namespace raykit::mesh_file {

std::string MeshRecords::where_face(std::size_t face) const {
  if (face < face_lines.size()) return "line " + std::to_string(face_lines[face]);
  return "face " + std::to_string(face);
}

std::string MeshRecords::where_vertex(std::size_t vertex) const {
  if (vertex < vertex_lines.size()) return "line " + std::to_string(vertex_lines[vertex]);
  return "vertex " + std::to_string(vertex);
}

void fail(const std::string& path, const std::string& problem) { throw MeshError(path, problem); }

std::uintmax_t check_file(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) fail(path, "no such file");
  if (status.type() == std::filesystem::file_type::directory) {
    fail(path, "is a directory, not a mesh file");
  }
  if (error) fail(path, "cannot be read: " + error.message());
  // Not a FIFO or a device, which a read could wait on forever.
  if (status.type() != std::filesystem::file_type::regular) fail(path, "is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) fail(path, "cannot be read: " + error.message());
  if (size == 0) fail(path, "empty file");
  return size;
}

std::string read_file(const std::string& path) {
  errno = 0;
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, std::string("cannot be opened: ") + std::strerror(errno));
  std::string bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  if (file.bad()) fail(path, "cannot be read (an I/O error)");
  return bytes;
}

bool TextLines::next(std::string_view& line) {
  while (position_ < text_.size()) {
    std::size_t end = text_.find('\n', position_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(position_, end - position_);
    position_ = end + 1;
    ++line_number_;
    if (hash_comments_) line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r\f\v") != std::string_view::npos) return true;
  }
  return false;
}

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  constexpr std::string_view space = " \t\r\f\v\n";
  std::size_t start = line.find_first_not_of(space);
  while (start != std::string_view::npos) {
    const std::size_t end = line.find_first_of(space, start);
    tokens.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    start = end == std::string_view::npos ? end : line.find_first_not_of(space, end);
  }
  return tokens;
}

namespace {

// from_chars takes no '+'; a second sign after it is not a number.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    return token.substr(1);
  }
  return token;
}

// Whether the decimal number (a valid from_chars input, not inf or nan) is below 1 in
// magnitude: the power of ten of its leading nonzero digit is negative.
bool below_one(std::string_view token) {
  std::size_t i = token[0] == '-' ? 1 : 0;
  std::int64_t leading_power = 0;
  bool seen_digit = false, after_point = false;
  for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
    if (token[i] == '.') {
      after_point = true;
    } else if (!seen_digit && token[i] == '0') {
      if (after_point) --leading_power;
    } else if (!seen_digit) {
      seen_digit = true;
      if (after_point) --leading_power;
    } else if (!after_point) {
      ++leading_power;
    }
  }
  if (i < token.size()) {  // the exponent, saturated (beyond int64 it is all the same)
    const std::string_view exponent = token.substr(i + 1);
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(exponent.data() + (exponent[0] == '+'),
                                              exponent.data() + exponent.size(), value);
    static_cast<void>(end);
    if (error == std::errc::result_out_of_range) return exponent[0] == '-';
    if (value > 0 && leading_power > 0) return false;  // (and the sum cannot overflow)
    if (value < 0 && leading_power < 0) return true;
    leading_power += value;
  }
  return leading_power < 0;
}

}  // namespace

std::optional<double> parse_number(std::string_view token) {
  token = without_plus(token);
  const char* const end = token.data() + token.size();
  double value = 0;
  const std::from_chars_result result = std::from_chars(token.data(), end, value);
  if (result.ptr != end || token.empty()) return std::nullopt;
  if (result.ec == std::errc::result_out_of_range) {
    // Beyond double's range, far below or far above 1: strtod's value is a signed zero or
    // infinity, told apart by the decimal exponent of the leading digit.
    const bool negative = token[0] == '-';
    return below_one(token) ? (negative ? -0.0 : 0.0) : (negative ? -HUGE_VAL : HUGE_VAL);
  }
  if (result.ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  token = without_plus(token);
  const char* const end = token.data() + token.size();
  std::int64_t value = 0;
  const std::from_chars_result result = std::from_chars(token.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end || token.empty()) return std::nullopt;
  return value;
}

Vec3<double> parse_position(const std::string& path, const std::string& where, std::string_view x,
                            std::string_view y, std::string_view z) {
  std::array<double, 3> xyz{};
  const std::array<std::string_view, 3> tokens{x, y, z};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::optional<double> value = parse_number(tokens[k]);
    if (!value) {
      fail(path, where + ": vertex coordinate " + quoted(tokens[k]) + " is not a number");
    }
    if (!std::isfinite(*value)) {
      fail(path, where + ": vertex coordinate " + quoted(tokens[k]) + " is not finite");
    }
    xyz[k] = *value;
  }
  return {xyz[0], xyz[1], xyz[2]};
}

std::string cut(std::string_view token) {
  constexpr std::size_t longest = 60;
  if (token.size() <= longest) return std::string(token);
  return std::string(token.substr(0, longest)) + "...";
}

std::string quoted(std::string_view token) { return "\"" + cut(token) + "\""; }

std::string describe(const Vec3<double>& position) {
  std::ostringstream out;
  out.precision(17);
  out << '(' << position.x << ", " << position.y << ", " << position.z << ')';
  return out.str();
}

}  // namespace raykit::mesh_file
