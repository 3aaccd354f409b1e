// OBJ (Wavefront): the "v x y z ..." and "f v1 v2 v3 ..." lines; a face corner is
// v, v/vt, v//vn or v/vt/vn with 1-based indices, negative ones counting back from the last
// vertex read. Other lines (vt, vn, groups, materials, lines, points) are OpenMesh's or nobody's.
#include <filesystem>
#include <string>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

namespace {

// A corner's form: v, v/vt, v//vn or v/vt/vn, vt and vn integers when given. (OpenMesh's reader
// takes a corner apart in time quadratic in its slashes; it sees only corners of this form.)
bool is_corner(std::string_view corner) {
  std::size_t parts = 0;
  for (std::size_t start = 0;; ++parts) {
    const std::size_t slash = corner.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? corner.size() : slash;
    const std::string_view part = corner.substr(start, end - start);
    if (parts > 0 && !part.empty() && !parse_integer(part)) return false;
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return parts < 3;
}

// OpenMesh's reader opens a material library at the OBJ file's folder followed by the name,
// at every mtllib line, and reads it line by line into memory: a device or FIFO there
// (/dev/zero, a terminal) would be read without end, and a large regular file (a gigabyte of
// zeros is one line) whole. So the libraries must be regular files (or missing: OpenMesh then
// logs it), and hold material_library_bytes in all, counted at each mtllib line naming them.
void check_material_library(const std::string& path, const std::string& where, std::string_view line,
                            std::uintmax_t& library_bytes) {
  const std::size_t start = line.find_first_not_of(" \t\r\f\v", line.find("mtllib") + 6);
  if (start == std::string_view::npos) return;
  const std::string_view name = line.substr(start, line.find_last_not_of(" \t\r\f\v") + 1 - start);
  const std::string library = path.substr(0, path.rfind('/') + 1) + std::string(name);
  std::error_code error;
  const std::filesystem::file_type type = std::filesystem::status(library, error).type();
  if (type == std::filesystem::file_type::not_found || type == std::filesystem::file_type::none) return;
  if (type != std::filesystem::file_type::regular) {
    fail(path, where + ": the material library " + quoted(name) + " is not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(library, error);
  if (error) fail(path, where + ": the material library " + quoted(name) + " cannot be read: " + error.message());
  if (size > material_library_bytes - library_bytes) {
    fail(path, where + ": the material library " + quoted(name) + " (" + std::to_string(size) +
                   " bytes) takes the material libraries beyond " +
                   std::to_string(material_library_bytes >> 20) + " MiB in all");
  }
  library_bytes += size;
}

}  // namespace

MeshRecords read_obj(const std::string& path, std::string_view text) {
  MeshRecords records;
  records.quoted_index_base = 1;
  TextLines lines(text);
  std::string_view line;
  std::uintmax_t library_bytes = 0;  // of the material libraries named so far
  while (lines.next(line)) {
    const std::vector<std::string_view> tokens = tokens_of(line);
    const auto where = [&] { return "line " + std::to_string(lines.line_number()); };
    if (tokens[0] == "v") {
      if (tokens.size() < 4) fail(path, where() + ": a vertex needs three coordinates");
      records.positions.push_back(parse_position(path, where(), tokens[1], tokens[2], tokens[3]));
      records.vertex_lines.push_back(lines.line_number());
    } else if (tokens[0] == "f") {
      if (tokens.size() < 4) fail(path, where() + ": a face needs at least three vertices");
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        const std::optional<std::int64_t> index = parse_integer(tokens[i].substr(0, tokens[i].find('/')));
        if (!index || *index == 0 || !is_corner(tokens[i])) {
          fail(path, where() + ": " + quoted(tokens[i]) +
                         " is not a vertex reference (v, v/vt, v//vn or v/vt/vn, v a nonzero integer)");
        }
        const auto read_so_far = static_cast<std::int64_t>(records.positions.size());
        const std::int64_t resolved = *index > 0 ? *index - 1 : read_so_far + *index;
        if (resolved < 0) {
          fail(path, where() + ": vertex index " + std::to_string(*index) + " reaches back before the first vertex");
        }
        records.corners.push_back(resolved);
      }
      records.end_face();
      records.face_lines.push_back(lines.line_number());
    } else if (tokens[0] == "mtllib") {
      check_material_library(path, where(), line, library_bytes);
    }
  }
  return records;
}

}  // namespace raykit::mesh_file
