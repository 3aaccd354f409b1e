// lib/mesh internals: what a mesh file holds as read, before validation and triangulation, and
// the pieces its readers share (the file's bytes, lines, tokens, numbers).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit::mesh_file {

// A file's vertices and faces as read. Positions are the file's numbers rounded once to double
// (exact for binary float and double data); faces are lists of 0-based indices into them, not
// yet checked against the vertex count.
struct MeshRecords {
  std::vector<Vec3<double>> positions;
  std::vector<std::int64_t> corners;     // every face's vertex indices, face after face
  std::vector<std::size_t> face_ends;    // face f ends at corners[face_ends[f]]
  std::vector<std::size_t> vertex_lines;  // text files: the line of each vertex (for messages)
  std::vector<std::size_t> face_lines;    // text files: the line of each face
  std::int64_t quoted_index_base = 0;     // added to an index quoted in a message (OBJ: 1)

  [[nodiscard]] std::size_t face_count() const noexcept { return face_ends.size(); }
  [[nodiscard]] std::size_t face_begin(std::size_t face) const noexcept {
    return face == 0 ? 0 : face_ends[face - 1];
  }
  void end_face() { face_ends.push_back(corners.size()); }
  // "line 12" for a text file, "face 3" otherwise.
  [[nodiscard]] std::string where_face(std::size_t face) const;
  [[nodiscard]] std::string where_vertex(std::size_t vertex) const;
};

// Per-vertex data OpenMesh's readers deliver: each list empty, or one entry per vertex.
struct VertexAttributes {
  std::vector<Vec3<double>> normals;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::string> warnings;  // what could not be kept (MeshReport::warnings)
};

[[noreturn]] void fail(const std::string& path, const std::string& problem);

// The file's size; MeshError for a missing path, a directory or other non-regular file, an
// empty file, or one whose status cannot be read.
std::uintmax_t check_file(const std::string& path);
// The whole file (after check_file). MeshError when it cannot be opened or read.
[[nodiscard]] std::string read_file(const std::string& path);

// A text file line by line, '#' comments removed (to the end of the line), blank lines skipped.
class TextLines {
 public:
  explicit TextLines(std::string_view text, bool hash_comments = true) noexcept
      : text_(text), hash_comments_(hash_comments) {}
  // The next line with content; false at the end of the text.
  bool next(std::string_view& line);
  [[nodiscard]] std::size_t line_number() const noexcept { return line_number_; }
  // The text after the current line.
  [[nodiscard]] std::string_view rest() const noexcept {
    // (position_ is one past the end after a last line without a newline)
    return position_ < text_.size() ? text_.substr(position_) : std::string_view();
  }

 private:
  std::string_view text_;
  bool hash_comments_;
  std::size_t position_ = 0, line_number_ = 0;
};

// Whitespace-separated tokens of a line.
[[nodiscard]] std::vector<std::string_view> tokens_of(std::string_view line);

// A whole token as a number, rounded as strtod rounds (correctly, to nearest even; a value
// below the subnormal range is a signed zero), locale-independent. Also accepts a leading '+',
// "inf" and "nan" (so that the caller can reject them by name). nullopt: not a number.
[[nodiscard]] std::optional<double> parse_number(std::string_view token);
// A whole token as a decimal integer (an optional sign, digits). nullopt: not an integer.
[[nodiscard]] std::optional<std::int64_t> parse_integer(std::string_view token);

// The token as the three coordinates of a vertex; fail()s naming `where` unless finite.
[[nodiscard]] Vec3<double> parse_position(const std::string& path, const std::string& where,
                                          std::string_view x, std::string_view y,
                                          std::string_view z);

// A token of the file for a message, cut to its first 60 characters and "..." when longer (a
// hostile file's token can be megabytes); quoted() puts it between double quotes.
[[nodiscard]] std::string cut(std::string_view token);
[[nodiscard]] std::string quoted(std::string_view token);

// "(x, y, z)" with every digit needed to tell the double apart.
[[nodiscard]] std::string describe(const Vec3<double>& position);

// The format readers (one file each). They check what the format itself says: syntax,
// truncation, finite coordinates, the counts a header promises; load_mesh checks the rest.
[[nodiscard]] MeshRecords read_obj(const std::string& path, std::string_view text);
[[nodiscard]] MeshRecords read_off(const std::string& path, std::string_view text);
// The OFF text that OpenMesh's reader is given, of a text read_off accepted: one line per vertex
// and per face with exactly the numbers OpenMesh takes from its stream (no comments, no colours,
// no face colours; the header without C), so that it reads the very vertices and faces raykit
// read, with their normals and texture coordinates.
[[nodiscard]] std::string off_for_openmesh(std::string_view text);
[[nodiscard]] MeshRecords read_ply(const std::string& path, std::string_view bytes);
[[nodiscard]] MeshRecords read_stl(const std::string& path, std::string_view bytes);

}  // namespace raykit::mesh_file
