// STL (stereolithography), binary and ASCII, read by raykit itself: OpenMesh's STL reader
// drops every facet two of whose corners coincide (the zero-area triangles raykit keeps and
// counts), merges corners within FLT_MIN of each other, parses ASCII numbers as float, and
// reads a truncated binary file as ASCII (OpenMesh 9, _STLReader_::read_stla / read_stlb).
//
// Binary: an 80-byte header, a little-endian uint32 triangle count n, then n records of 50
// bytes (normal and three corners as little-endian float32, a uint16 attribute); the file is
// binary exactly when its size is 84 + 50 n. ASCII: solid, then facets "facet normal nx ny nz /
// outer loop / vertex x y z (three times) / endloop / endfacet", endsolid (several solids may
// follow each other). Keywords in any case.
//
// STL stores each triangle's corners on their own, so shared vertices are recovered by merging
// corners with equal coordinates: equal values exactly (+0 and -0 are the same point), no
// tolerance; each vertex keeps the first corner's numbers, and vertices are numbered in the
// order they first appear.
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <unordered_map>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

namespace {

// Corners to vertices, by exact coordinate value.
class CornerMerger {
 public:
  explicit CornerMerger(MeshRecords& records) : records_(records) {}

  void add(const Vec3<double>& corner, std::size_t line) {
    // + 0.0 turns -0 into +0, so that the two zeros compare (and hash) alike.
    const Key key{bits(corner.x + 0.0), bits(corner.y + 0.0), bits(corner.z + 0.0)};
    const auto [found, added] = index_.try_emplace(key, records_.positions.size());
    if (added) {
      records_.positions.push_back(corner);
      if (line != 0) records_.vertex_lines.push_back(line);
    }
    records_.corners.push_back(static_cast<std::int64_t>(found->second));
  }

 private:
  struct Key {
    std::uint64_t x, y, z;
    bool operator==(const Key& other) const noexcept {
      return x == other.x && y == other.y && z == other.z;
    }
  };
  struct Hash {
    std::size_t operator()(const Key& key) const noexcept {
      const std::hash<std::uint64_t> hash;
      return hash(key.x) ^ (hash(key.y) * 0x9e3779b97f4a7c15ull) ^ (hash(key.z) * 0xc2b2ae3d27d4eb4full);
    }
  };
  static std::uint64_t bits(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  }

  MeshRecords& records_;
  std::unordered_map<Key, std::size_t, Hash> index_;
};

std::uint32_t little_endian_uint32(const unsigned char* bytes) {
  return std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
         std::uint32_t(bytes[3]) << 24;
}

float little_endian_float(const unsigned char* bytes) {
  const std::uint32_t bits = little_endian_uint32(bytes);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

MeshRecords read_binary(const std::string& path, std::string_view bytes, std::size_t triangles) {
  MeshRecords records;
  CornerMerger merger(records);
  const auto* record = reinterpret_cast<const unsigned char*>(bytes.data()) + 84;
  for (std::size_t t = 0; t < triangles; ++t, record += 50) {
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const unsigned char* xyz = record + 12 * (corner + 1);
      const Vec3<double> position{little_endian_float(xyz), little_endian_float(xyz + 4),
                                  little_endian_float(xyz + 8)};
      if (!is_finite(position)) {
        fail(path, "triangle " + std::to_string(t) + ": a vertex coordinate is not finite");
      }
      merger.add(position, 0);
    }
    records.end_face();
  }
  return records;
}

// ASCII STL as a stream of whitespace-separated words, with the line of each.
class Words {
 public:
  Words(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  // The next word; "" at the end of the text.
  std::string_view next() {
    constexpr std::string_view space = " \t\r\f\v\n";
    while (position_ < text_.size() && space.find(text_[position_]) != std::string_view::npos) {
      if (text_[position_] == '\n') ++line_;
      ++position_;
    }
    const std::size_t end = std::min(text_.find_first_of(space, position_), text_.size());
    const std::string_view word = text_.substr(position_, end - position_);
    position_ = end;
    return word;
  }
  void skip_line() {
    const std::size_t end = text_.find('\n', position_);
    position_ = end == std::string_view::npos ? text_.size() : end;
  }
  void expect(std::string_view keyword) {
    const std::string_view word = next();
    if (!same_keyword(word, keyword)) {
      problem(word.empty() ? "the file ends where \"" + std::string(keyword) + "\" should follow"
                           : "expected \"" + std::string(keyword) + "\", found " + quoted(word));
    }
  }
  [[noreturn]] void problem(const std::string& what) const { fail(path_, where() + ": " + what); }
  [[nodiscard]] std::string where() const { return "line " + std::to_string(line_); }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }

  static bool same_keyword(std::string_view word, std::string_view keyword) {
    if (word.size() != keyword.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
    }
    return true;
  }

 private:
  const std::string& path_;
  std::string_view text_;
  std::size_t position_ = 0, line_ = 1;
};

MeshRecords read_ascii(const std::string& path, std::string_view text) {
  MeshRecords records;
  CornerMerger merger(records);
  Words words(path, text);
  words.expect("solid");
  words.skip_line();  // the solid's name
  for (;;) {
    const std::string_view word = words.next();
    if (word.empty()) words.problem("the file ends without \"endsolid\"");
    if (Words::same_keyword(word, "endsolid")) {
      words.skip_line();
      const std::string_view after = words.next();
      if (after.empty()) break;
      if (!Words::same_keyword(after, "solid")) {
        words.problem("expected \"solid\" or the end of the file, found " + quoted(after));
      }
      words.skip_line();
      continue;
    }
    if (!Words::same_keyword(word, "facet")) {
      words.problem("expected \"facet\" or \"endsolid\", found " + quoted(word));
    }
    records.face_lines.push_back(words.line());
    words.expect("normal");
    for (int k = 0; k < 3; ++k) {
      if (!parse_number(words.next())) words.problem("the facet normal needs three numbers");
    }
    words.expect("outer");
    words.expect("loop");
    for (int corner = 0; corner < 3; ++corner) {
      words.expect("vertex");
      const std::string_view x = words.next(), y = words.next(), z = words.next();
      merger.add(parse_position(path, words.where(), x, y, z), words.line());
    }
    records.end_face();
    words.expect("endloop");
    words.expect("endfacet");
  }
  return records;
}

}  // namespace

MeshRecords read_stl(const std::string& path, std::string_view bytes) {
  if (bytes.size() >= 84) {
    const std::size_t triangles =
        little_endian_uint32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
    if (bytes.size() - 84 == 50 * triangles) return read_binary(path, bytes, triangles);
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && Words::same_keyword(bytes.substr(start, 5), "solid")) {
    return read_ascii(path, bytes);
  }
  if (bytes.size() < 84) {
    fail(path, "neither ASCII STL (it does not begin with \"solid\") nor binary STL (" +
                   std::to_string(bytes.size()) + " bytes, shorter than the 84-byte header)");
  }
  const std::size_t triangles =
      little_endian_uint32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
  fail(path, "neither ASCII STL (it does not begin with \"solid\") nor binary STL: the header "
             "announces " + std::to_string(triangles) + " triangles, 84 + 50 * " +
             std::to_string(triangles) + " bytes, but the file has " +
             std::to_string(bytes.size()) + " (truncated?)");
}

}  // namespace raykit::mesh_file
