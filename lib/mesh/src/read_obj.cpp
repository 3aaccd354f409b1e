// OBJ (Wavefront): the "v x y z ..." and "f v1 v2 v3 ..." lines; a face corner is
// v, v/vt, v//vn or v/vt/vn with 1-based indices, negative ones counting back from the last
// vertex read. Other lines (vt, vn, groups, materials, lines, points) are OpenMesh's or nobody's.
#include <string>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

MeshRecords read_obj(const std::string& path, std::string_view text) {
  MeshRecords records;
  records.quoted_index_base = 1;
  TextLines lines(text);
  std::string_view line;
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
        if (!index || *index == 0) {
          fail(path, where() + ": \"" + std::string(tokens[i]) +
                         "\" is not a vertex reference (v, v/vt, v//vn or v/vt/vn, v a nonzero integer)");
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
    }
  }
  return records;
}

}  // namespace raykit::mesh_file
