// load_mesh: which reader reads a file, what is checked, and how faces become triangles.
//
// Who reads what (the README's "Meshes" section has the same in prose):
//   OBJ, OFF, PLY  raykit's strict readers (read_obj.cpp, read_off.cpp, read_ply.cpp) give the
//                  positions and faces; OpenMesh's reader reads the file too and gives the
//                  per-vertex normals and uvs. OpenMesh 9's text readers parse numbers as float
//                  and skip or misread what they cannot parse (an OBJ vertex line with a bad or
//                  beyond-float number is dropped, shifting every later index; an OFF comment
//                  line shifts all that follows, so OpenMesh gets raykit's canonical OFF text:
//                  off_for_openmesh)
//                  and drop faces they cannot parse. raykit's readers round numbers as strtod,
//                  and OpenMesh's vertices must be the same ones (same count, each coordinate
//                  within one float ulp of raykit's rounded to float: strtof rounds the decimal
//                  directly, which can differ by one), so that its attributes belong to raykit's
//                  vertices; a file the two read differently is a MeshError.
//                  OpenMesh reads a file only after raykit's reader and validate() have
//                  accepted it: its readers trust the header's counts and loop or allocate by
//                  them, and raykit's readers have checked each against the bytes that follow.
//   STL            raykit alone (read_stl.cpp says why).
//   OM             OpenMesh alone (its own format), after om_structure.cpp has checked the
//                  chunks; faces from its halfedges.
// Precision: text numbers and double data in double; binary STL, PLY float properties and float
// OM meshes in float, exactly. A float mesh is the double one rounded once to float (a
// coordinate beyond float's range is a MeshError).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "mesh_file.hpp"
#include "om_structure.hpp"
#include "openmesh_reader.hpp"
#include "raykit/polygon.hpp"
#include "raykit/triangle.hpp"

namespace raykit {

namespace {

using mesh_file::fail;
using mesh_file::MeshRecords;
using mesh_file::VertexAttributes;

// The format named by the path's extension, in lower case.
std::string format_of(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* format : {"obj", "off", "ply", "stl", "om"}) {
    if (extension == std::string(".") + format) return format;
  }
  fail(path, extension.empty() ? "no file extension to tell the format (.obj, .off, .ply, .stl, .om)"
                               : "unknown format \"" + extension + "\" (raykit reads .obj, .off, .ply, .stl, .om)");
}

// The text readers' positions and OpenMesh's must be the same vertices (see the top).
bool same_coordinate(double openmesh, double exact) {
  if (openmesh == exact) return true;
  const float rounded = static_cast<float>(exact), seen = static_cast<float>(openmesh);
  const float infinity = std::numeric_limits<float>::infinity();
  return seen == rounded || seen == std::nextafter(rounded, infinity) ||
         seen == std::nextafter(rounded, -infinity);
}

void require_same_vertices(const std::string& path, const std::string& format,
                           const MeshRecords& file, const MeshRecords& openmesh) {
  const std::string reader = "OpenMesh's " + format + " reader";
  if (openmesh.positions.size() != file.positions.size()) {
    fail(path, reader + " reads " + std::to_string(openmesh.positions.size()) +
                   " vertices, the file has " + std::to_string(file.positions.size()) +
                   " (it parses numbers as float and skips a vertex line it cannot parse, such "
                   "as one beyond float's range or behind a byte order mark); raykit loads a "
                   "file only when both read it alike");
  }
  for (std::size_t i = 0; i < file.positions.size(); ++i) {
    const Vec3<double>& exact = file.positions[i];
    const Vec3<double>& seen = openmesh.positions[i];
    if (!same_coordinate(seen.x, exact.x) || !same_coordinate(seen.y, exact.y) ||
        !same_coordinate(seen.z, exact.z)) {
      fail(path, file.where_vertex(i) + ": " + reader + " reads vertex " + std::to_string(i) +
                     " as " + mesh_file::describe(seen) + ", the file gives " +
                     mesh_file::describe(exact) + "; raykit loads a file only when both read it alike");
    }
  }
}

// What every format must satisfy, whoever read it.
void validate(const std::string& path, const MeshRecords& records) {
  const std::size_t vertices = records.positions.size();
  if (records.face_count() == 0) fail(path, "no faces (an empty mesh or a point cloud)");
  if (vertices > std::numeric_limits<std::uint32_t>::max()) {
    fail(path, "more vertices than 32-bit triangle indices can name");
  }
  for (std::size_t i = 0; i < vertices; ++i) {
    if (!is_finite(records.positions[i])) {
      fail(path, records.where_vertex(i) + ": a vertex coordinate is not finite");
    }
  }
  for (std::size_t f = 0; f < records.face_count(); ++f) {
    const std::size_t begin = records.face_begin(f), end = records.face_ends[f];
    if (end - begin < 3) fail(path, records.where_face(f) + ": a face needs at least three vertices");
    for (std::size_t k = begin; k < end; ++k) {
      const std::int64_t index = records.corners[k];
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertices) {
        fail(path, records.where_face(f) + ": vertex index " +
                       std::to_string(index + records.quoted_index_base) + " is out of range (" +
                       std::to_string(vertices) + " vertices)");
      }
    }
  }
}

struct FileData {
  MeshRecords records;
  VertexAttributes attributes;
};

FileData read_file_data(const std::string& path, const std::string& format) {
  const std::string bytes = mesh_file::read_file(path);
  if (format == "stl") {
    FileData data{mesh_file::read_stl(path, bytes), {}};
    validate(path, data.records);
    return data;
  }
  if (format == "om") {
    mesh_file::check_om_structure(path, bytes);
    mesh_file::OpenMeshRead read = mesh_file::read_with_openmesh(path, format, &bytes);
    validate(path, read.records);
    return {std::move(read.records), std::move(read.attributes)};
  }
  // A UTF-8 byte order mark is no part of the first line (else that line's keyword, "v" or
  // "OFF", would go unrecognised; OpenMesh's readers, which see it, then disagree loudly).
  std::string_view text = bytes;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  FileData data;
  mesh_file::OpenMeshRead openmesh;
  if (format == "off") {
    data.records = mesh_file::read_off(path, text);
    validate(path, data.records);
    // OpenMesh's OFF reader misreads comment lines (it reads no vertex after one) and takes its
    // numbers from the stream whatever the lines, so it reads raykit's canonical text of them.
    const std::string canonical = mesh_file::off_for_openmesh(text);
    openmesh = mesh_file::read_with_openmesh(path, format, &canonical);
  } else {
    data.records = format == "obj" ? mesh_file::read_obj(path, text) : mesh_file::read_ply(path, bytes);
    validate(path, data.records);
    openmesh = mesh_file::read_with_openmesh(path, format);
  }
  require_same_vertices(path, format, data.records, openmesh.records);
  data.attributes = std::move(openmesh.attributes);
  return data;
}

template <class T>
std::vector<Vec3<T>> rounded_vectors(const std::string& path, const MeshRecords& records,
                                     const std::vector<Vec3<double>>& vectors, const char* what) {
  std::vector<Vec3<T>> result;
  result.reserve(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    result.push_back(convert<T>(vectors[i]));
    if (!is_finite(result.back())) {
      fail(path, records.where_vertex(i) + ": the " + what + " " + mesh_file::describe(vectors[i]) +
                     " overflows float");
    }
  }
  return result;
}

// The faces as triangles on the file's vertex indices. Repeated consecutive corners (one vertex
// named twice in a row, also across the wrap-around) are one corner. A face left with three
// corners is that triangle; with fewer (a face of one or two distinct vertices), the triangle
// of its first three corners, zero area. A polygon is split by raykit::triangulate in T, the
// triangles the `triangulated` polygon test uses; when that cannot split it (not simple, no
// area, no ear under rounding, or two corners coincide in the projection so that the split
// would leave a vertex out), it becomes the fan from its first corner, counted in
// nonsimple_polygons.
template <class T>
void triangulate_faces(const MeshRecords& records, TriangleMesh<T>& mesh, MeshReport& report) {
  std::vector<std::uint32_t> face;
  std::vector<Vec3<T>> polygon;
  std::vector<std::array<std::size_t, 3>> pieces;
  mesh.triangles.reserve(records.corners.size() - 2 * records.face_count());
  for (std::size_t f = 0; f < records.face_count(); ++f) {
    const std::size_t begin = records.face_begin(f), end = records.face_ends[f];
    face.clear();
    for (std::size_t k = begin; k < end; ++k) {
      const auto index = static_cast<std::uint32_t>(records.corners[k]);
      if (face.empty() || face.back() != index) face.push_back(index);
    }
    while (face.size() > 1 && face.back() == face.front()) face.pop_back();
    if (face.size() < 3) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(records.corners[begin]),
                                static_cast<std::uint32_t>(records.corners[begin + 1]),
                                static_cast<std::uint32_t>(records.corners[begin + 2])});
      continue;
    }
    if (face.size() == 3) {
      mesh.triangles.push_back({face[0], face[1], face[2]});
      continue;
    }
    ++report.polygons_triangulated;
    polygon.clear();
    for (const std::uint32_t index : face) polygon.push_back(mesh.positions[index]);
    pieces.clear();
    const TriangulationOutcome outcome = triangulate(PolygonView<T>{polygon.data(), polygon.size()}, pieces);
    if (outcome == TriangulationOutcome::complete && pieces.size() == face.size() - 2) {
      for (const auto& piece : pieces) mesh.triangles.push_back({face[piece[0]], face[piece[1]], face[piece[2]]});
      continue;
    }
    ++report.nonsimple_polygons;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      mesh.triangles.push_back({face[0], face[i], face[i + 1]});
    }
  }
}

template <class T>
LoadedMesh<T> build(const std::string& path, const std::string& format, const FileData& data) {
  const MeshRecords& records = data.records;
  LoadedMesh<T> loaded;
  TriangleMesh<T>& mesh = loaded.mesh;
  MeshReport& report = loaded.report;
  report.format = format;
  report.vertices = records.positions.size();
  report.faces = records.face_count();
  mesh.positions = rounded_vectors<T>(path, records, records.positions, "vertex");
  triangulate_faces(records, mesh, report);
  report.degenerate_triangles = count_degenerate_triangles(mesh);
  mesh.normals = rounded_vectors<T>(path, records, data.attributes.normals, "normal");
  for (const auto& uv : data.attributes.uvs) {
    mesh.uvs.push_back({static_cast<T>(uv[0]), static_cast<T>(uv[1])});
  }
  report.warnings = data.attributes.warnings;
  return loaded;
}

}  // namespace

MeshError::MeshError(std::string path, std::string problem)
    : std::runtime_error(path + ": " + problem), path_(std::move(path)), problem_(std::move(problem)) {}

template <class T>
LoadedMesh<T> load_mesh_with_report(const std::string& path) {
  mesh_file::check_file(path);  // missing, a directory or empty, before the format is asked
  const std::string format = format_of(path);
  const FileData data = read_file_data(path, format);
  return build<T>(path, format, data);
}

template <class T>
std::size_t count_degenerate_triangles(const TriangleMesh<T>& mesh) {
  std::size_t count = 0;
  for (const auto& [a, b, c] : mesh.triangles) {
    if (std::max({a, b, c}) >= mesh.positions.size()) {
      throw std::out_of_range("raykit::count_degenerate_triangles: vertex index " +
                              std::to_string(std::max({a, b, c})) + " out of range");
    }
    count += has_zero_area(Triangle<T>{mesh.positions[a], mesh.positions[b], mesh.positions[c]});
  }
  return count;
}

template LoadedMesh<float> load_mesh_with_report<float>(const std::string&);
template LoadedMesh<double> load_mesh_with_report<double>(const std::string&);
template std::size_t count_degenerate_triangles<float>(const TriangleMesh<float>&);
template std::size_t count_degenerate_triangles<double>(const TriangleMesh<double>&);

}  // namespace raykit
