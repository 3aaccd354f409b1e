// OFF (Object File Format), ASCII: the header [ST][C][N]OFF, the line "vertices faces edges",
// one line per vertex (x y z, then the normal, colour and texture coordinates the header
// announces: exactly those numbers, a colour of 1 to 4), one line per face (n i_1 .. i_n, then
// an optional colour). '#' starts a comment.
// Not read: binary OFF, and the homogeneous (4OFF) and n-dimensional (nOFF) variants.
#include <algorithm>
#include <string>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

namespace {

// What the header keyword announces per vertex, after x y z: a normal (N: 3 numbers), a colour
// (C: 1 to 4 numbers, before the texture coordinates), texture coordinates (ST: 2 numbers).
struct VertexLayout {
  bool normal = false, colour = false, texture = false;
  [[nodiscard]] std::size_t fixed() const noexcept { return 3 + (normal ? 3 : 0) + (texture ? 2 : 0); }
};
VertexLayout layout_of(std::string_view keyword) noexcept {
  VertexLayout layout;
  if (keyword.substr(0, 2) == "ST") layout.texture = true, keyword.remove_prefix(2);
  if (keyword.substr(0, 1) == "C") layout.colour = true, keyword.remove_prefix(1);
  if (keyword.substr(0, 1) == "N") layout.normal = true;
  return layout;
}

// The header keyword: the letters OpenMesh's OFF reader knows, in its order, then "OFF".
bool is_off_keyword(std::string_view keyword, std::string& unsupported) {
  for (const std::string_view prefix : {"ST", "C", "N", "4", "n"}) {
    if (keyword.substr(0, prefix.size()) == prefix) {
      if (prefix == "4" || prefix == "n") unsupported = std::string(prefix) + "OFF";
      keyword.remove_prefix(prefix.size());
    }
  }
  return keyword == "OFF";
}

std::size_t count_of(const std::string& path, const std::string& where, std::string_view token,
                     const char* what) {
  const std::optional<std::int64_t> count = parse_integer(token);
  if (!count || *count < 0) {
    fail(path, where + ": the " + what + " count " + quoted(token) + " is not a count");
  }
  return static_cast<std::size_t>(*count);
}

}  // namespace

MeshRecords read_off(const std::string& path, std::string_view text) {
  MeshRecords records;
  TextLines lines(text);
  std::string_view line;
  const auto where = [&] { return "line " + std::to_string(lines.line_number()); };
  if (!lines.next(line)) fail(path, "empty file (no OFF header)");
  std::vector<std::string_view> tokens = tokens_of(line);
  const std::string keyword(tokens[0]);
  std::string unsupported;
  if (!is_off_keyword(tokens[0], unsupported)) {
    fail(path, where() + ": " + quoted(tokens[0]) + " is not an OFF header (OFF, COFF, NOFF, STOFF, ...)");
  }
  if (!unsupported.empty()) fail(path, unsupported + " (homogeneous or n-dimensional) is not supported");
  if (tokens.size() > 1 && tokens[1] == "BINARY") fail(path, "binary OFF is not supported");
  // OpenMesh's OFF reader takes its counts from the line after the header keyword only (with
  // them on the keyword's line it reads the counts from the data, and on "OFF 0 0 0" it loops
  // without end), so the two readers agree only when they have their own line.
  if (tokens.size() > 1) {
    fail(path, where() + ": the vertex, face and edge counts must have their own line, after \"" +
                   std::string(tokens[0]) + "\"");
  }
  if (!lines.next(line)) fail(path, "the file ends before the vertex and face counts");
  tokens = tokens_of(line);
  if (tokens.size() != 3) {
    fail(path, where() + ": expected the counts \"vertices faces edges\", found " +
                   std::to_string(tokens.size()) + " numbers");
  }
  const std::size_t vertex_count = count_of(path, where(), tokens[0], "vertex");
  const std::size_t face_count = count_of(path, where(), tokens[1], "face");
  static_cast<void>(count_of(path, where(), tokens[2], "edge"));
  // Every vertex and face takes a line of its own, two bytes at least (a character and the
  // newline, the last one's optional), so counts the bytes after them cannot hold are refused
  // before the loops below run on them, and before OpenMesh's reader reserves by them.
  const std::size_t lines_possible = (lines.rest().size() + 1) / 2;
  if (vertex_count > lines_possible || face_count > lines_possible - vertex_count) {
    fail(path, "the file ends before its " + std::to_string(vertex_count) + " vertices and " +
                   std::to_string(face_count) + " faces: each needs a line of at least 2 bytes, and " +
                   std::to_string(lines.rest().size()) + " bytes follow the counts");
  }

  // Exactly the numbers the header announces on each vertex line: OpenMesh's reader takes them
  // from the stream, whatever the lines, so a line with fewer or more would shift every number
  // after it (and a face count it then misreads can make it loop billions of times).
  const VertexLayout layout = layout_of(keyword);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    if (!lines.next(line)) {
      fail(path, "the file ends after " + std::to_string(i) + " of " +
                     std::to_string(vertex_count) + " vertices");
    }
    tokens = tokens_of(line);
    const std::size_t numbers = tokens.size(), fixed = layout.fixed();
    if (layout.colour ? (numbers < fixed + 1 || numbers > fixed + 4) : numbers != fixed) {
      fail(path, where() + ": a vertex of " + std::string(keyword) + " has " +
                     (layout.colour ? std::to_string(fixed + 1) + " to " + std::to_string(fixed + 4)
                                    : std::to_string(fixed)) +
                     " numbers, this line " + std::to_string(numbers));
    }
    records.positions.push_back(parse_position(path, where(), tokens[0], tokens[1], tokens[2]));
    records.vertex_lines.push_back(lines.line_number());
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    if (!lines.next(line)) {
      fail(path, "the file ends after " + std::to_string(f) + " of " +
                     std::to_string(face_count) + " faces");
    }
    tokens = tokens_of(line);
    const std::size_t corners = count_of(path, where(), tokens[0], "face's vertex");
    if (corners < 3) fail(path, where() + ": a face needs at least three vertices");
    if (tokens.size() < corners + 1) {
      fail(path, where() + ": the face lists " + std::to_string(corners) + " vertices but gives " +
                     std::to_string(tokens.size() - 1));
    }
    for (std::size_t k = 1; k <= corners; ++k) {
      const std::optional<std::int64_t> index = parse_integer(tokens[k]);
      if (!index || *index < 0) {
        fail(path, where() + ": " + quoted(tokens[k]) + " is not a vertex index");
      }
      records.corners.push_back(*index);
    }
    records.end_face();
    records.face_lines.push_back(lines.line_number());
  }
  return records;
}

std::string off_for_openmesh(std::string_view text) {
  TextLines lines(text);
  std::string_view line;
  lines.next(line);
  const VertexLayout layout = layout_of(tokens_of(line)[0]);
  std::string out = std::string(layout.texture ? "ST" : "") + (layout.normal ? "N" : "") + "OFF\n";
  lines.next(line);
  const std::vector<std::string_view> counts = tokens_of(line);
  const auto join = [&out](const std::vector<std::string_view>& tokens, std::size_t first, std::size_t count) {
    for (std::size_t k = first; k < first + count; ++k) {
      out += tokens[k];
      out += k + 1 < first + count ? ' ' : '\n';
    }
  };
  join(counts, 0, 3);
  const std::size_t vertex_count = static_cast<std::size_t>(*parse_integer(counts[0]));
  const std::size_t face_count = static_cast<std::size_t>(*parse_integer(counts[1]));
  for (std::size_t i = 0; i < vertex_count && lines.next(line); ++i) {
    std::vector<std::string_view> tokens = tokens_of(line);
    if (layout.colour) {  // without the colour: x y z [normal] [s t], the texture last
      const std::size_t kept = 3 + (layout.normal ? 3 : 0);
      if (layout.texture) std::copy(tokens.end() - 2, tokens.end(), tokens.begin() + static_cast<std::ptrdiff_t>(kept));
      tokens.resize(layout.fixed());
    }
    join(tokens, 0, tokens.size());
  }
  for (std::size_t f = 0; f < face_count && lines.next(line); ++f) {
    const std::vector<std::string_view> tokens = tokens_of(line);
    join(tokens, 0, static_cast<std::size_t>(*parse_integer(tokens[0])) + 1);  // without a face colour
  }
  return out;
}

}  // namespace raykit::mesh_file
