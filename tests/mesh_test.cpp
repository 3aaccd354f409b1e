// lib/mesh (raykit::load_mesh): every format on small files whose contents are known (committed
// under tests/data/mesh, or written here byte by byte), the triangulation of polygons, the
// numbers' rounding, malformed files of every kind, concurrent loads, and real meshes (the CGAL
// demo meshes, the glmark2 bunny, the assimp-testmodels corpus; fetched by tools/fetch-*.sh).
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "raykit/mesh.hpp"
#include "support/address_sanitizer.hpp"
#include "support/off_reader.hpp"
#include "support/test_data.hpp"

using raykit::LoadedMesh;
using raykit::MeshError;
using raykit::TriangleMesh;
using raykit::Vec3;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

namespace {

const std::string data_directory = std::string(RAYKIT_TEST_SOURCE_DIR) + "/data/mesh/";

// The files a test writes, in a directory of this run's own, removed at exit: in $TMPDIR if
// set, else in /dev/shm when there is one (the corruption sweeps write thousands of small
// files, which a RAM file system takes a thousand times faster than some disks), else in the
// system's temporary directory.
class Scratch {
 public:
  Scratch() : directory_(base() / ("raykit_mesh_test_" + std::to_string(std::random_device{}()))) {
    std::filesystem::create_directories(directory_);
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  [[nodiscard]] std::string path(const std::string& name) const { return (directory_ / name).string(); }
  static std::filesystem::path base() {
    std::error_code error;
    const char* configured = std::getenv("TMPDIR");
    if ((configured == nullptr || *configured == '\0') && std::filesystem::is_directory("/dev/shm", error)) {
      return "/dev/shm";
    }
    return std::filesystem::temp_directory_path();
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

 private:
  std::filesystem::path directory_;
};
const Scratch& scratch() {
  static const Scratch instance;
  return instance;
}

// Little-endian bytes, built value by value (binary STL and PLY; big-endian PLY reverses).
class Bytes {
 public:
  Bytes& text(const std::string& s) {
    bytes_ += s;
    return *this;
  }
  Bytes& unsigned_integer(std::uint64_t value, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t shift = big_endian_ ? 8 * (size - 1 - i) : 8 * i;
      bytes_ += static_cast<char>(value >> shift & 0xff);
    }
    return *this;
  }
  Bytes& u8(std::uint64_t value) { return unsigned_integer(value, 1); }
  Bytes& u16(std::uint64_t value) { return unsigned_integer(value, 2); }
  Bytes& u32(std::uint64_t value) { return unsigned_integer(value, 4); }
  Bytes& f32(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return u32(bits);
  }
  Bytes& f64(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return unsigned_integer(bits, 8);
  }
  Bytes& big_endian() {
    big_endian_ = true;
    return *this;
  }
  [[nodiscard]] const std::string& str() const { return bytes_; }

 private:
  std::string bytes_;
  bool big_endian_ = false;
};

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <class T>
bool same_bits(const Vec3<T>& a, const Vec3<T>& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
template <class T>
Vec3<T> rounded(const Vec3<double>& v) {
  return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}

// The problem of the MeshError loading `path` throws, after checking the error names the file
// exactly as the contract says ("<path>: <problem>"); "(loaded)" when there is none.
template <class T = double>
std::string load_problem(const std::string& path) {
  try {
    (void)raykit::load_mesh_with_report<T>(path);
  } catch (const MeshError& error) {
    CHECK(error.path() == path);
    CHECK(std::string(error.what()) == path + ": " + error.problem());
    return error.problem();
  }
  return "(loaded)";
}

// Whatever a loaded mesh must satisfy; "" or the problem.
template <class T>
std::string invariant_problem(const LoadedMesh<T>& loaded) {
  const TriangleMesh<T>& mesh = loaded.mesh;
  if (mesh.triangles.empty()) return "no triangles";
  if (mesh.positions.size() != loaded.report.vertices) return "vertex count differs from the report";
  if (mesh.triangles.size() < loaded.report.faces) return "fewer triangles than faces";
  for (const auto& p : mesh.positions) {
    if (!raykit::is_finite(p)) return "a non-finite position";
  }
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t index : t) {
      if (index >= mesh.positions.size()) return "an index out of range";
    }
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) return "normals per vertex";
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) return "uvs per vertex";
  if (raykit::count_degenerate_triangles(mesh) != loaded.report.degenerate_triangles) {
    return "degenerate count";
  }
  return "";
}

// Twice the area of a triangle and of a planar polygon (Newell), in long double.
template <class T>
long double twice_area(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
  const long double ux = b.x - (long double)a.x, uy = b.y - (long double)a.y, uz = b.z - (long double)a.z;
  const long double vx = c.x - (long double)a.x, vy = c.y - (long double)a.y, vz = c.z - (long double)a.z;
  const long double x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
  return std::sqrt(x * x + y * y + z * z);
}
template <class T>
long double twice_polygon_area(const std::vector<Vec3<T>>& vertices) {
  long double x = 0, y = 0, z = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3<T>& p = vertices[i];
    const Vec3<T>& q = vertices[(i + 1) % vertices.size()];
    x += ((long double)p.y - q.y) * ((long double)p.z + q.z);
    y += ((long double)p.z - q.z) * ((long double)p.x + q.x);
    z += ((long double)p.x - q.x) * ((long double)p.y + q.y);
  }
  return std::sqrt(x * x + y * y + z * z);
}

// The tetrahedron of tetrahedron.stl, outward-facing: corners and faces.
const std::array<Vec3<double>, 4> tetrahedron_corners{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const Triangles tetrahedron_faces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string binary_stl(const std::string& header, const Triangles& faces,
                       const std::vector<Vec3<double>>& corners) {
  Bytes bytes;
  bytes.text(header + std::string(80 - header.size(), ' ')).u32(faces.size());
  for (const auto& face : faces) {
    bytes.f32(0).f32(0).f32(0);  // the facet normal, not read
    for (const std::uint32_t corner : face) {
      bytes.f32(float(corners[corner].x)).f32(float(corners[corner].y)).f32(float(corners[corner].z));
    }
    bytes.u16(0xbeef);  // the attribute word, not read
  }
  return bytes.str();
}

// A binary PLY of the tetrahedron: double x y z, a float per-vertex normal, an int property to
// step over, a uchar-counted face list.
std::string binary_ply(bool big_endian, const std::array<Vec3<double>, 4>& corners) {
  Bytes bytes;
  bytes.text(std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
             " 1.0\ncomment written by mesh_test\nelement vertex 4\nproperty double x\n"
             "property double y\nproperty double z\nproperty int quality\nproperty float nx\n"
             "property float ny\nproperty float nz\nelement face 4\n"
             "property list uchar int vertex_indices\nend_header\n");
  if (big_endian) bytes.big_endian();
  for (const auto& corner : corners) {
    bytes.f64(corner.x).f64(corner.y).f64(corner.z).u32(7);
    bytes.f32(0).f32(0).f32(1);
  }
  for (const auto& face : tetrahedron_faces) bytes.u8(3).u32(face[0]).u32(face[1]).u32(face[2]);
  return bytes.str();
}

// A double OpenMesh mesh written by OpenMesh's OM writer: the cube of cube.obj as quads, with a
// coordinate that float cannot hold, normals and texture coordinates.
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
};
using OpenMeshPolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

std::string openmesh_om_file(const std::string& name, bool with_faces, double first_x = 0.1) {
  OpenMeshPolyMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_texcoords2D();
  std::vector<OpenMeshPolyMesh::VertexHandle> v;
  for (int i = 0; i < 8; ++i) {
    v.push_back(mesh.add_vertex({i == 0 ? first_x : double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)}));
    mesh.set_normal(v.back(), {0.25 * i, 0.5, 1e-300});
    mesh.set_texcoord2D(v.back(), {0.125 * i, 0.3});
  }
  if (with_faces) {
    for (const std::array<int, 4>& quad :
         {std::array<int, 4>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}}) {
      mesh.add_face({v[quad[0]], v[quad[1]], v[quad[2]], v[quad[3]]});
    }
  }
  const std::string path = scratch().path(name);
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::VertexNormal |
                                  OpenMesh::IO::Options::VertexTexCoord;
  omlog().disable();  // the writer logs "#bytes written"
  const bool written = OpenMesh::IO::write_mesh(mesh, path, options);
  omlog().enable();
  REQUIRE(written);
  return path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// [unit]: the formats

TEMPLATE_TEST_CASE("mesh: the cube in OBJ, OFF and PLY loads alike", "[unit]", float, double) {
  using T = TestType;
  const LoadedMesh<T> obj = raykit::load_mesh_with_report<T>(data_directory + "cube.obj");
  const LoadedMesh<T> off = raykit::load_mesh_with_report<T>(data_directory + "cube.off");
  const LoadedMesh<T> ply = raykit::load_mesh_with_report<T>(data_directory + "cube.ply");
  for (const LoadedMesh<T>* loaded : {&obj, &off, &ply}) {
    INFO(loaded->report.format);
    CHECK(invariant_problem(*loaded) == "");
    CHECK(loaded->report.vertices == 8);
    CHECK(loaded->report.faces == 6);
    CHECK(loaded->report.polygons_triangulated == 6);
    CHECK(loaded->report.degenerate_triangles == 0);
    CHECK(loaded->report.nonsimple_polygons == 0);
    CHECK(loaded->mesh.triangles.size() == 12);
    // Closed and consistently oriented: the quads' split keeps every edge and the winding.
    CHECK(raykit_test::closedness_problem(loaded->mesh.triangles) == "");
    for (std::size_t i = 0; i < 8; ++i) {
      CHECK(same_bits(loaded->mesh.positions[i], obj.mesh.positions[i]));
    }
    long double area = 0;
    for (const auto& t : loaded->mesh.triangles) {
      area += twice_area(loaded->mesh.positions[t[0]], loaded->mesh.positions[t[1]], loaded->mesh.positions[t[2]]);
    }
    CHECK(area == Approx(12).epsilon(1e-15));  // twice the surface area
  }
  CHECK(obj.report.warnings.empty());
  CHECK(off.report.warnings.empty());  // its comments are no data, and not OpenMesh's business
  // OpenMesh's PLY reader logs what it steps over (cube.ply has a face property before the
  // vertex list and an edge element); its log lines come back as warnings.
  REQUIRE(ply.report.warnings.size() == 2);
  CHECK(contains(ply.report.warnings[0], "OpenMesh: Custom face Properties defined"));
  CHECK(contains(ply.report.warnings[1], "OpenMesh: PLY header unsupported element type: edge"));
  CHECK(obj.report.format == "obj");
  CHECK(off.report.format == "off");
  CHECK(ply.report.format == "ply");
  CHECK(off.mesh.triangles == obj.mesh.triangles);  // the same corner order, the same split
  CHECK(ply.mesh.triangles == obj.mesh.triangles);
  CHECK((off.mesh.normals.empty() && off.mesh.uvs.empty()));
  // Per-vertex normals and uvs where the file has them: vertex i names vn i and vt i.
  REQUIRE(obj.mesh.normals.size() == 8);
  REQUIRE(obj.mesh.uvs.size() == 8);
  REQUIRE(ply.mesh.normals.size() == 8);
  REQUIRE(ply.mesh.uvs.size() == 8);
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec3<T>& p = obj.mesh.positions[i];
    const Vec3<T>& n = obj.mesh.normals[i];
    // OpenMesh reads normals and uvs as float: normals are (2p - 1) / sqrt(3) to float precision.
    CHECK(n.x == Approx((2 * p.x - 1) / std::sqrt(3.0)).epsilon(1e-7));
    CHECK(n.z == Approx((2 * p.z - 1) / std::sqrt(3.0)).epsilon(1e-7));
    CHECK(ply.mesh.normals[i].y == Approx(n.y).epsilon(1e-7));
    CHECK(obj.mesh.uvs[i][0] == T(float(0.25 * (i % 4))));
    CHECK(obj.mesh.uvs[i][1] == T(i / 4));
    CHECK(ply.mesh.uvs[i] == obj.mesh.uvs[i]);
  }
}

TEMPLATE_TEST_CASE("mesh: STL, ASCII and binary, merges equal corners", "[unit]", float, double) {
  using T = TestType;
  const LoadedMesh<T> ascii = raykit::load_mesh_with_report<T>(data_directory + "tetrahedron.stl");
  // The binary file's header begins with "solid", as some exporters write it: the size decides.
  std::vector<Vec3<double>> corners(tetrahedron_corners.begin(), tetrahedron_corners.end());
  corners.push_back({-0.0, 0, 1});  // -0 and +0 are one point
  Triangles faces = tetrahedron_faces;
  faces[1][2] = 4;
  const std::string binary_path = scratch().write("tetrahedron.stl", binary_stl("solid binary", faces, corners));
  const LoadedMesh<T> binary = raykit::load_mesh_with_report<T>(binary_path);
  for (const LoadedMesh<T>* loaded : {&ascii, &binary}) {
    CHECK(invariant_problem(*loaded) == "");
    CHECK(loaded->report.format == "stl");
    CHECK(loaded->report.vertices == 4);
    CHECK(loaded->report.faces == 4);
    CHECK(raykit_test::closedness_problem(loaded->mesh.triangles) == "");
    // Vertices in the order they first appear: the first facet's corners 0, 2, 1, then 3.
    CHECK(loaded->mesh.triangles == Triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {2, 1, 3}});
  }
  // Each vertex keeps its first corner's numbers: +0 in the ASCII file, -0 in the binary one.
  CHECK(same_bits(ascii.mesh.positions[3], Vec3<T>{0, 0, 1}));
  CHECK(same_bits(binary.mesh.positions[3], Vec3<T>{-T(0), 0, 1}));
  // A degenerate facet (two equal corners) is kept and counted, which OpenMesh's reader drops.
  const std::string sliver = scratch().write(
      "sliver.stl", binary_stl("sliver", {{0, 1, 2}, {0, 1, 1}},
                               {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  const LoadedMesh<T> kept = raykit::load_mesh_with_report<T>(sliver);
  CHECK(kept.mesh.triangles == Triangles{{0, 1, 2}, {0, 1, 1}});
  CHECK(kept.report.degenerate_triangles == 1);
}

TEMPLATE_TEST_CASE("mesh: binary PLY, little- and big-endian, double properties", "[unit]", float,
                   double) {
  using T = TestType;
  std::array<Vec3<double>, 4> corners = tetrahedron_corners;
  corners[1].x = 0.1;  // not a float: the double mesh holds it exactly
  corners[2].y = 1e-310;
  for (const bool big_endian : {false, true}) {
    INFO((big_endian ? "big-endian" : "little-endian"));
    const std::string path = scratch().write(big_endian ? "big.ply" : "little.ply", binary_ply(big_endian, corners));
    const LoadedMesh<T> loaded = raykit::load_mesh_with_report<T>(path);
    CHECK(invariant_problem(loaded) == "");
    CHECK(loaded.mesh.triangles == tetrahedron_faces);
    for (std::size_t i = 0; i < 4; ++i) CHECK(same_bits(loaded.mesh.positions[i], rounded<T>(corners[i])));
    REQUIRE(loaded.mesh.normals.size() == 4);
    CHECK(same_bits(loaded.mesh.normals[3], Vec3<T>{0, 0, 1}));
    CHECK(raykit_test::closedness_problem(loaded.mesh.triangles) == "");
  }
}

TEMPLATE_TEST_CASE("mesh: OM files written by OpenMesh", "[unit]", float, double) {
  using T = TestType;
  const std::string path = openmesh_om_file("cube.om", true);
  const LoadedMesh<T> loaded = raykit::load_mesh_with_report<T>(path);
  CHECK(invariant_problem(loaded) == "");
  CHECK(loaded.report.format == "om");
  CHECK(loaded.report.vertices == 8);
  CHECK(loaded.report.faces == 6);
  CHECK(loaded.report.polygons_triangulated == 6);
  CHECK(raykit_test::closedness_problem(loaded.mesh.triangles) == "");
  // OM stores a double mesh's points and normals in double; texture coordinates as float.
  CHECK(same_bits(loaded.mesh.positions[0], Vec3<T>{T(0.1), 0, 0}));
  CHECK(same_bits(loaded.mesh.positions[7], Vec3<T>{1, 1, 1}));
  REQUIRE(loaded.mesh.normals.size() == 8);
  CHECK(same_bits(loaded.mesh.normals[4], Vec3<T>{1, T(0.5), T(1e-300)}));
  REQUIRE(loaded.mesh.uvs.size() == 8);
  CHECK(loaded.mesh.uvs[3][0] == T(0.375));
  CHECK(loaded.mesh.uvs[3][1] == T(0.3f));
  // The first quad (0, 2, 3, 1) is split into (0, 2, 3) and (0, 3, 1).
  CHECK(loaded.mesh.triangles[0] == std::array<std::uint32_t, 3>{0, 2, 3});
  CHECK(loaded.mesh.triangles[1] == std::array<std::uint32_t, 3>{0, 3, 1});
}

// ---------------------------------------------------------------------------------------------
// [special]: numbers, polygons, shared vertices

TEMPLATE_TEST_CASE("mesh: coordinates are strtod's, rounded once more for float", "[special]",
                   float, double) {
  using T = TestType;
  // The tokens of precision.obj/.off, parsed here with strtod (the reference; raykit uses
  // from_chars): the double mesh holds strtod's double, the float mesh that double rounded.
  const std::vector<std::array<const char*, 3>> tokens{
      {"0.1", "1e-310", "0.30000000000000004"},
      {"1.00000005960464477550", "-2.5e-320", "123456789.123456789"},
      {"0.333333333333333314829616256247", "1e-45", "16777217"}};
  const std::string ply = scratch().write(
      "precision.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0.1 1e-310 0.30000000000000004\n1.00000005960464477550 -2.5e-320 123456789.123456789\n"
      "0.333333333333333314829616256247 1e-45 16777217\n3 0 1 2\n");
  for (const std::string& path : {data_directory + "precision.obj", data_directory + "precision.off", ply}) {
    INFO(path);
    const TriangleMesh<T> mesh = raykit::load_mesh<T>(path);
    REQUIRE(mesh.positions.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
      const Vec3<double> exact{std::strtod(tokens[i][0], nullptr), std::strtod(tokens[i][1], nullptr),
                               std::strtod(tokens[i][2], nullptr)};
      CHECK(same_bits(mesh.positions[i], rounded<T>(exact)));
    }
  }
  // 1.00000005960464477550 lies just above the float midpoint 1 + 2^-24, within half a double
  // ulp of it: strtod rounds to the midpoint, and the midpoint to float ties to even, 1; a
  // decimal-to-float parse (strtof, OpenMesh's) gives 1 + 2^-23. The float mesh is the double
  // rounded once: 1.
  if constexpr (std::is_same_v<T, float>) {
    CHECK(raykit::load_mesh<float>(data_directory + "precision.obj").positions[1].x == 1.0f);
    CHECK(std::strtof("1.00000005960464477550", nullptr) == 1.00000012f);
  }
  // A PLY float property holds a float: its digits are rounded to it (then exactly widened).
  const std::string float_ply = scratch().write(
      "float_precision.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0.1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(raykit::load_mesh<double>(float_ply).positions[0].x == double(0.1f));
}

TEMPLATE_TEST_CASE("mesh: polygons are split by raykit's ear clipping", "[special]", float, double) {
  using T = TestType;
  const LoadedMesh<T> loaded = raykit::load_mesh_with_report<T>(data_directory + "polygons.off");
  CHECK(invariant_problem(loaded) == "");
  CHECK(loaded.report.faces == 5);
  CHECK(loaded.report.polygons_triangulated == 5);
  CHECK(loaded.report.nonsimple_polygons == 1);     // the bow-tie
  CHECK(loaded.report.degenerate_triangles == 1);  // the straight-on vertex's
  // The polygons' vertex ranges in polygons.off, and their corners in file order.
  struct Polygon {
    std::vector<std::uint32_t> corners;
    bool simple;
  };
  const std::vector<Polygon> polygons{{{0, 1, 2, 3, 4}, true},
                                      {{5, 6, 7, 8, 9, 10}, true},
                                      {{11, 12, 13, 14, 15, 16, 17, 18}, true},
                                      {{19, 23, 22, 21, 20}, true},
                                      {{24, 25, 26, 27}, false}};
  const auto& mesh = loaded.mesh;
  for (const Polygon& polygon : polygons) {
    const std::set<std::uint32_t> own(polygon.corners.begin(), polygon.corners.end());
    INFO("polygon from vertex " << polygon.corners.front());
    std::size_t count = 0;
    long double area = 0;
    for (const auto& t : mesh.triangles) {
      const std::size_t inside = own.count(t[0]) + own.count(t[1]) + own.count(t[2]);
      if (inside == 0) continue;
      CHECK(inside == 3);  // a triangle's corners are the polygon's own vertices
      ++count;
      area += twice_area(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    }
    CHECK(count == polygon.corners.size() - 2);
    std::vector<Vec3<T>> outline;
    for (const std::uint32_t corner : polygon.corners) outline.push_back(mesh.positions[corner]);
    // The triangles tile the polygon: their areas add up to its area (no overlap, no gap).
    if (polygon.simple) CHECK(area == Approx(twice_polygon_area(outline)).epsilon(1e-6));
  }
  // The bow-tie is the fan from its first corner.
  CHECK(mesh.triangles[mesh.triangles.size() - 2] == std::array<std::uint32_t, 3>{24, 25, 26});
  CHECK(mesh.triangles.back() == std::array<std::uint32_t, 3>{24, 26, 27});
}

TEMPLATE_TEST_CASE("mesh: triangles index the file's vertices, none duplicated or welded",
                   "[special]", float, double) {
  using T = TestType;
  // Three triangles on one edge, faces with repeated vertices (nonmanifold.obj explains).
  const LoadedMesh<T> obj = raykit::load_mesh_with_report<T>(data_directory + "nonmanifold.obj");
  const std::string off = scratch().write(
      "nonmanifold.off",
      "OFF\n7 6 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n2 1 0\n2 0 0\n"
      "3 0 1 2\n3 1 0 3\n3 0 1 4\n4 0 1 1 2\n3 0 1 1\n6 0 2 5 0 6 3\n");
  const LoadedMesh<T> from_off = raykit::load_mesh_with_report<T>(off);
  for (const LoadedMesh<T>* loaded : {&obj, &from_off}) {
    INFO(loaded->report.format);
    CHECK(invariant_problem(*loaded) == "");
    CHECK(loaded->report.vertices == 7);
    CHECK(loaded->report.faces == 6);
    CHECK(loaded->mesh.triangles == Triangles{{0, 1, 2}, {1, 0, 3}, {0, 1, 4},  // the three on edge 0-1
                                              {0, 1, 2},                        // 1 2 2 3: one corner
                                              {0, 1, 1},                        // two vertices: zero area
                                              {0, 2, 5}, {0, 5, 0}, {0, 0, 6}, {0, 6, 3}});  // the fan
    CHECK(loaded->report.polygons_triangulated == 1);
    CHECK(loaded->report.nonsimple_polygons == 1);
    CHECK(loaded->report.degenerate_triangles == 3);
  }
  // Two vertices at the same point stay two (no welding).
  const std::string twins = scratch().write("twins.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 4 5 3\n");
  const TriangleMesh<T> mesh = raykit::load_mesh<T>(twins);
  CHECK(mesh.positions.size() == 5);
  CHECK(mesh.triangles == Triangles{{0, 1, 2}, {3, 4, 2}});
}

TEMPLATE_TEST_CASE("mesh: per-vertex normals and uvs, and what is not kept", "[special]", float,
                   double) {
  using T = TestType;
  const std::string noff = scratch().write("normals.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0.5 1\n3 0 1 2\n");
  const TriangleMesh<T> with_normals = raykit::load_mesh<T>(noff);
  REQUIRE(with_normals.normals.size() == 3);
  CHECK(same_bits(with_normals.normals[2], Vec3<T>{0, T(0.5), 1}));
  CHECK(with_normals.uvs.empty());
  const std::string stoff = scratch().write("uvs.off", "STOFF\n3 1 0\n0 0 0 0.5 0.25\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n");
  const TriangleMesh<T> with_uvs = raykit::load_mesh<T>(stoff);
  REQUIRE(with_uvs.uvs.size() == 3);
  CHECK(with_uvs.uvs[0] == std::array<T, 2>{T(0.5), T(0.25)});
  // A uv seam: vertex 2 has uv 2 in the first face and uv 3 in the second. OpenMesh assigns
  // per corner, so the last one read stays; the report says so.
  const std::string seam = scratch().write(
      "seam.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvt 1 1\n"
                  "f 1/1 2/2 3/3\nf 2/2 4/5 3/4\n");
  const LoadedMesh<T> seamed = raykit::load_mesh_with_report<T>(seam);
  REQUIRE(seamed.mesh.uvs.size() == 4);
  CHECK(seamed.mesh.uvs[2] == std::array<T, 2>{T(0.5), T(0.5)});
  REQUIRE(seamed.report.warnings.size() == 1);
  CHECK(contains(seamed.report.warnings[0], "1 vertices have face corners with different uvs"));
  // Normals for some vertices only cannot be per-vertex normals: none are kept, and the report
  // says so.
  const std::string partial = scratch().write(
      "partial.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2 4 3\n");
  const LoadedMesh<T> some = raykit::load_mesh_with_report<T>(partial);
  CHECK(some.mesh.normals.empty());
  REQUIRE(some.report.warnings.size() == 1);
  CHECK(contains(some.report.warnings[0], "normals of 3 of 4 vertices only: none kept"));
  // What OpenMesh's reader logs goes into the report, not to the standard streams.
  const std::string material = scratch().write("material.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::ostringstream stderr_text, stdout_text;
  std::streambuf* const saved_cerr = std::cerr.rdbuf(stderr_text.rdbuf());
  std::streambuf* const saved_clog = std::clog.rdbuf(stderr_text.rdbuf());
  std::streambuf* const saved_cout = std::cout.rdbuf(stdout_text.rdbuf());
  const LoadedMesh<T> logged = raykit::load_mesh_with_report<T>(material);
  std::cerr.rdbuf(saved_cerr);
  std::clog.rdbuf(saved_clog);
  std::cout.rdbuf(saved_cout);
  CHECK(stderr_text.str().empty());
  CHECK(stdout_text.str().empty());
  REQUIRE(logged.report.warnings.size() == 1);
  CHECK(contains(logged.report.warnings[0], "OpenMesh:"));
  CHECK(contains(logged.report.warnings[0], "missing.mtl"));
}

TEST_CASE("mesh: count_degenerate_triangles decides zero area exactly", "[unit]") {
  TriangleMesh<double> mesh;
  mesh.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 1, 0}, {1e-200, 0, 0}, {0, 1e-200, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 4, 5}, {3, 3, 1}};
  CHECK(raykit::count_degenerate_triangles(mesh) == 2);  // collinear, and a repeated vertex
  mesh.triangles.push_back({0, 1, 6});
  CHECK_THROWS_AS(raykit::count_degenerate_triangles(mesh), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------
// [special]: malformed files

TEST_CASE("mesh: paths that are no mesh file", "[special]") {
  CHECK(load_problem(scratch().path("missing.obj")) == "no such file");
  std::filesystem::create_directories(scratch().path("folder.obj"));
  CHECK(load_problem(scratch().path("folder.obj")) == "is a directory, not a mesh file");
  CHECK(contains(load_problem(scratch().write("mesh.xyz", "v 0 0 0\n")), "unknown format \".xyz\""));
  CHECK(contains(load_problem(scratch().write("mesh", "v 0 0 0\n")), "no file extension"));
  for (const char* extension : {"obj", "off", "ply", "stl", "om"}) {
    CHECK(load_problem(scratch().write(std::string("empty.") + extension, "")) == "empty file");
  }
  // Extensions in any case; a byte order mark before a comment.
  CHECK(load_problem(scratch().write("upper.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")) == "(loaded)");
  CHECK(load_problem(scratch().write("bom.off", "\xEF\xBB\xBF# c\nOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")) ==
        "OpenMesh's OFF reader does not take the header (it must be the first line)");
  CHECK(load_problem(scratch().write("bom.obj", "\xEF\xBB\xBF# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")) == "(loaded)");
}

TEST_CASE("mesh: malformed text files", "[special]") {
  struct Case {
    const char* name;
    std::string text;
    std::string problem;
  };
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string off_head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string stl_facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  const std::vector<Case> cases{
      {"truncated.obj", triangle + "v 1 1", "line 4: a vertex needs three coordinates"},
      {"nan.obj", "v 0 0 nan\n", "line 1: vertex coordinate \"nan\" is not finite"},
      {"inf.obj", "v -inf 0 0\n", "is not finite"},
      {"overflow.obj", "v 1e999 0 0\n", "\"1e999\" is not finite"},
      {"letters.obj", "v 0 0 zero\n", "\"zero\" is not a number"},
      {"range.obj", triangle + "f 1 2 4\n", "line 4: vertex index 4 is out of range (3 vertices)"},
      {"zero_index.obj", triangle + "f 0 1 2\n", "\"0\" is not a vertex reference"},
      {"back.obj", triangle + "f -4 1 2\n", "vertex index -4 reaches back before the first vertex"},
      {"short_face.obj", triangle + "f 1 2\n", "a face needs at least three vertices"},
      {"points.obj", triangle, "no faces"},
      {"garbage.obj", std::string("\x01\x7f\xfe garbage \x00\xff", 15), "no faces"},
      // Beyond float: a valid double, but OpenMesh's reader (float) skips the vertex.
      {"float_range.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "parses numbers as float"},
      // A byte order mark hides the first line's keyword from OpenMesh (not from raykit).
      {"bom.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "reads 2 vertices, the file has 3"},
      {"header.off", "OFX\n", "\"OFX\" is not an OFF header"},
      {"binary.off", "OFF BINARY\n", "binary OFF is not supported"},
      {"homogeneous.off", "4OFF\n", "4OFF (homogeneous or n-dimensional) is not supported"},
      {"counts.off", "OFF\n3 1\n", "expected the counts \"vertices faces edges\", found 2 numbers"},
      {"vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "the file ends after 2 of 3 vertices"},
      {"faces.off", off_head, "the file ends after 0 of 1 faces"},
      // Counts beyond the lines the bytes can hold: refused before any loop or allocation.
      {"huge.off", "OFF\n353535235358 6 0\n0 0 0\n",
       "the file ends before its 353535235358 vertices and 6 faces: each needs a line of at least 2 "
       "bytes, and 6 bytes follow the counts"},
      {"faces_beyond.off", "OFF\n3 9223372036854775807 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "the file ends before its 3 vertices and 9223372036854775807 faces"},
      {"last_line.off", "OFF\n1 0 0", "the file ends before its 1 vertices and 0 faces"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "line 4: vertex coordinate \"nan\" is not finite"},
      {"range.off", off_head + "3 0 1 5\n", "line 6: vertex index 5 is out of range (3 vertices)"},
      {"short.off", off_head + "3 0 1\n", "the face lists 3 vertices but gives 2"},
      {"two.off", off_head + "2 0 1\n", "a face needs at least three vertices"},
      {"none.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
      // OpenMesh's OFF reader takes the header from the first line only.
      {"comment.off", "# a comment\nOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "must be the first line"},
      // The counts on the header's line: refused (OpenMesh's reader reads them from the data).
      {"one_line.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "line 1: the vertex, face and edge counts must have their own line"},
      {"magic.ply", "plx\n", "not a PLY file"},
      {"unended.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "no end_header"},
      {"type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n", "unknown property type \"float128\""},
      {"truncated.ply", ply_head + "0 0 0\n1 0 0\n0 1\n", "the file ends in vertex 2 of 3"},
      {"nan.ply", ply_head + "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", "vertex 1: a vertex coordinate is not finite"},
      {"range.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "face 0: vertex index 7 is out of range (3 vertices)"},
      {"fraction.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n", "\"1.5\" in face 0 of 1 is not an integer"},
      {"short.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "face 0: a face needs at least three vertices"},
      {"cloud.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n", "no face element"},
      {"stl.stl", "solid s\n" + stl_facet, "the file ends without \"endsolid\""},
      {"cut.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "the file ends where \"vertex\" should follow"},
      {"quad.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid s\n", "expected \"endloop\", found \"vertex\""},
      {"nan.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 nan 0\nendloop\nendfacet\nendsolid s\n", "line 6: vertex coordinate \"nan\" is not finite"},
      {"nothing.stl", "solid s\nendsolid s\n", "no faces"},
      {"garbage.stl", "\x01\x02\x03 not an stl", "neither ASCII STL"},
      // A token of the file is quoted cut to 60 characters, whatever its length.
      {"long_word.stl", "solid s\n" + std::string(100000, 'w') + "\n", "found \"" + std::string(60, 'w') + "...\""},
      {"long_keyword.stl", "solid s\n" + stl_facet.substr(0, 30) + std::string(100000, 'x') + "\n",
       "expected \"vertex\", found \"" + std::string(60, 'x') + "...\""},
      {"long_types.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty list " + std::string(100000, 't') +
       " int x\nend_header\n", "unknown or unusable list types \"" + std::string(60, 't') + "...\" \"int\""},
      {"long_element.ply", "ply\nformat ascii 1.0\nelement " + std::string(100000, 'e') +
       " 1\nproperty int i\nproperty int j\nend_header\n5\n", "the file ends in " + std::string(60, 'e') + "... 0 of 1"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK(contains(load_problem(scratch().write(c.name, c.text)), c.problem));
  }
}

TEST_CASE("mesh: malformed binary files", "[special]") {
  // Binary STL: the size must be 84 + 50 n; a file of another size that does not begin with
  // "solid" is neither format.
  std::vector<Vec3<double>> corners(tetrahedron_corners.begin(), tetrahedron_corners.end());
  const std::string stl = binary_stl("binary", tetrahedron_faces, corners);
  for (std::size_t size = 1; size < stl.size(); size += 7) {
    INFO("STL of " << size << " bytes");
    CHECK(contains(load_problem(scratch().write("cut.stl", stl.substr(0, size))), "neither ASCII STL"));
  }
  CHECK(contains(load_problem(scratch().write("zero.stl", binary_stl("none", {}, corners))), "no faces"));
  corners[3].y = std::nan("");
  CHECK(contains(load_problem(scratch().write("nan_binary.stl", binary_stl("binary", tetrahedron_faces, corners))),
                 "triangle 1: a vertex coordinate is not finite"));
  // Binary PLY: every cut inside the body ends in a record; NaN and an index out of range.
  const std::string ply = binary_ply(false, tetrahedron_corners);
  const std::size_t body = ply.find("end_header\n") + 11;
  for (std::size_t size = body; size < ply.size(); ++size) {
    INFO("PLY of " << size << " bytes");
    CHECK(contains(load_problem(scratch().write("cut.ply", ply.substr(0, size))), "the file ends in"));
  }
  std::array<Vec3<double>, 4> bad_corners = tetrahedron_corners;
  bad_corners[2].z = std::numeric_limits<double>::infinity();
  CHECK(contains(load_problem(scratch().write("inf.ply", binary_ply(true, bad_corners))),
                 "vertex 2: a vertex coordinate is not finite"));
  std::string out_of_range = ply;
  out_of_range[out_of_range.size() - 4] = 9;  // the last face's last index, little-endian
  CHECK(contains(load_problem(scratch().write("range.ply", out_of_range)),
                 "face 3: vertex index 9 is out of range (4 vertices)"));
}

TEST_CASE("mesh: malformed OM files never reach OpenMesh's assertions", "[special]") {
  const std::string om = read_bytes(openmesh_om_file("whole.om", true));
  const TriangleMesh<double> whole = raykit::load_mesh<double>(scratch().path("whole.om"));
  CHECK(contains(load_problem(openmesh_om_file("points.om", false)), "no faces"));
  CHECK(contains(load_problem(openmesh_om_file("nan.om", true, std::nan(""))), "vertex 0: a vertex coordinate is not finite"));
  CHECK(contains(load_problem(scratch().write("magic.om", "OMX" + std::string(40, '\0'))), "not an OM file"));
  const auto same_as_whole = [&](const std::string& path) {
    const TriangleMesh<double> mesh = raykit::load_mesh<double>(path);
    return mesh.triangles == whole.triangles && mesh.positions.size() == whole.positions.size();
  };
  // Every cut: an error, or (cut only at the end sentinel) the whole mesh.
  std::size_t cut_errors = 0;
  for (std::size_t size = 1; size < om.size(); ++size) {
    INFO("OM of " << size << " bytes");
    const std::string path = scratch().write("cut.om", om.substr(0, size));
    const std::string problem = load_problem(path);
    if (problem == "(loaded)") {
      CHECK(same_as_whole(path));
    } else {
      ++cut_errors;
    }
  }
  CHECK(cut_errors >= om.size() - 3);
  // Every byte set to 0 and 255 and with its lowest and highest bit flipped: an error or a valid
  // mesh, never an abort.
  std::map<std::string, int> outcomes;
  for (std::size_t at = 0; at < om.size(); ++at) {
    const auto original = static_cast<unsigned char>(om[at]);
    for (const unsigned char value : {0x00, 0xff, original ^ 0x01, original ^ 0x80}) {
      std::string corrupt = om;
      corrupt[at] = static_cast<char>(value);
      const std::string path = scratch().write("corrupt.om", corrupt);
      try {
        const LoadedMesh<double> loaded = raykit::load_mesh_with_report<double>(path);
        INFO("byte " << at << " = " << int(value));
        CHECK(invariant_problem(loaded) == "");
        ++outcomes["loaded"];
      } catch (const MeshError& error) {
        ++outcomes[error.problem().substr(0, 24)];
      }
    }
  }
  std::ostringstream summary;
  for (const auto& [outcome, count] : outcomes) summary << "\n  " << count << "  " << outcome;
  WARN("single-byte corruptions of a " << om.size() << "-byte OM file:" << summary.str());
  CHECK(outcomes["loaded"] > 0);
  CHECK(outcomes.size() > 3);
}

// ---------------------------------------------------------------------------------------------
// [special]: hostile files, bounded in time and memory

namespace {

struct BoundedLoad {
  std::string problem;  // as load_problem, for float and double alike ("float: ..." otherwise)
  double seconds = 0;   // the CPU time of both loads
};

// Loads each file as float and double in a child process whose address space may grow by
// 512 MiB at most (not under AddressSanitizer, whose shadow memory needs terabytes of it) and
// which a 60 s alarm ends: a regression to an unbounded reader fails here instead of swapping
// or hanging. The time bound is on the child's CPU time (std::clock), so that other work on a
// busy machine does not count; a reader that blocks instead meets the alarm. "" in `failure`
// unless the child ended abnormally.
std::vector<BoundedLoad> load_bounded(const std::vector<std::string>& paths, std::string& failure) {
  int channel[2];
  REQUIRE(pipe(channel) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    close(channel[0]);
    if (!raykit_test::address_sanitizer) {
      std::ifstream statm("/proc/self/statm");
      std::size_t pages = 0;
      statm >> pages;
      const rlim_t page = static_cast<rlim_t>(sysconf(_SC_PAGESIZE));
      const rlim_t bytes = static_cast<rlim_t>(pages) * page + (rlim_t{512} << 20);
      const rlimit limit{bytes, bytes};
      setrlimit(RLIMIT_AS, &limit);
    }
    alarm(60);
    std::string report;
    for (const std::string& path : paths) {
      const std::clock_t start = std::clock();
      const auto problem = [&](auto precision) {
        try {
          (void)raykit::load_mesh_with_report<decltype(precision)>(path);
          return std::string("(loaded)");
        } catch (const MeshError& error) {
          return error.problem();
        } catch (const std::exception& error) {
          return std::string("not a MeshError: ") + error.what();
        }
      };
      const std::string as_double = problem(0.0), as_float = problem(0.0f);
      const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
      report += as_float == as_double ? as_double : "float: " + as_float;
      report += '\t' + std::to_string(seconds) + '\n';
    }
    for (std::size_t written = 0; written < report.size();) {
      const ssize_t n = write(channel[1], report.data() + written, report.size() - written);
      if (n <= 0) _exit(2);
      written += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(channel[1]);
  std::string report;
  char buffer[4096];
  for (ssize_t n; (n = read(channel[0], buffer, sizeof buffer)) > 0;) {
    report.append(buffer, static_cast<std::size_t>(n));
  }
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    failure = "the loading process was killed by signal " + std::to_string(WTERMSIG(status));
  } else if (WEXITSTATUS(status) != 0) {
    failure = "the loading process exited with " + std::to_string(WEXITSTATUS(status));
  }
  std::vector<BoundedLoad> loads;
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t tab = line.rfind('\t');
    loads.push_back({line.substr(0, tab), std::stod(line.substr(tab + 1))});
  }
  return loads;
}

}  // namespace

// The hostile files of tests/data/hostile (tests/data/README.md): each announces far more than
// it holds, or makes a reader loop or read without end; each must be refused with its message
// within milliseconds and megabytes. The rest are written here, too large to commit (or sparse
// material libraries, which cost neither disk nor memory unless a reader reads them).
TEST_CASE("mesh: hostile files end in a MeshError, in bounded time and memory", "[special]") {
  struct Case {
    std::string path;
    std::string problem;
    double seconds;  // the bound on CPU seconds (generous: sanitizer builds)
  };
  const std::string hostile = std::string(RAYKIT_TEST_SOURCE_DIR) + "/data/hostile/";
  // Material libraries as sparse files (no disk, no memory): a gigabyte of zeros, which
  // OpenMesh's reader would read as one line; 1 MiB named at 16 mtllib lines (the limit, read)
  // and at 17 (beyond it).
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(scratch().path("gigabyte.mtl")).close();
  std::filesystem::resize_file(scratch().path("gigabyte.mtl"), std::uintmax_t{1} << 30);
  std::ofstream(scratch().path("mebibyte.mtl")).close();
  std::filesystem::resize_file(scratch().path("mebibyte.mtl"), std::uintmax_t{1} << 20);
  REQUIRE(raykit::material_library_bytes == std::uintmax_t{16} << 20);
  std::string sixteen_libraries, seventeen_libraries;
  for (int i = 0; i < 16; ++i) sixteen_libraries += "mtllib mebibyte.mtl\n";
  seventeen_libraries = sixteen_libraries + "mtllib mebibyte.mtl\n";
  std::filesystem::create_directories(scratch().path("materials"));
  std::string usemtl = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int m = 0; m < 65536; ++m) usemtl += "usemtl undefined_" + std::to_string(m) + "\nf 1 2 3\n";
  const std::vector<Case> cases{
      {hostile + "off-counts-on-header-line.off",
       "line 1: the vertex, face and edge counts must have their own line, after \"OFF\"", 2},
      {hostile + "off-vertex-line-short-of-its-normal.off",
       "line 4: a vertex of NOFF has 6 numbers, this line 5", 2},
      {hostile + "ply-element-without-properties.ply",
       "the header announces 1000000000000000 records of element \"junk\", which has no properties", 2},
      {hostile + "ply-element-without-properties-binary.ply",
       "the header announces 1000000000000000 records of element \"junk\", which has no properties", 2},
      {hostile + "ply-many-elements-without-properties.ply",
       "the header announces 1000000000 records of element \"e0\", which has no properties", 2},
      {hostile + "ply-count-beyond-file-binary.ply",
       "the file ends in element \"vertex\": the header announces 1000000000 records of at least 12 "
       "bytes, and 49 bytes follow", 2},
      {hostile + "obj-material-library-device.obj", "line 1: the material library \"../../", 2},
      {hostile + "obj-corner-of-many-slashes.obj", "line 4: \"1////", 2},
      {scratch().write("gigabyte-material.obj", "mtllib gigabyte.mtl\n" + triangle),
       "line 1: the material library \"gigabyte.mtl\" (1073741824 bytes) takes the material "
       "libraries beyond 16 MiB in all", 2},
      {scratch().write("sixteen-materials.obj", sixteen_libraries + triangle), "(loaded)", 5},
      {scratch().write("seventeen-materials.obj", seventeen_libraries + triangle),
       "line 17: the material library \"mebibyte.mtl\" (1048576 bytes) takes the material "
       "libraries beyond 16 MiB in all", 2},
      {scratch().write("folder-material.obj", "mtllib materials\n" + triangle),
       "line 1: the material library \"materials\" is not a regular file", 2},
      {scratch().write("slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1" + std::string(600000, '/') + " 2 3\n"),
       "is not a vertex reference (v, v/vt, v//vn or v/vt/vn", 5},
      // 64k distinct undefined materials: OpenMesh logs one line each, collected in linear time.
      {scratch().write("usemtl.obj", usemtl), "(loaded)", 5},
  };
  std::vector<std::string> paths;
  for (const Case& c : cases) paths.push_back(c.path);
  std::string failure;
  const std::vector<BoundedLoad> loads = load_bounded(paths, failure);
  CHECK(failure == "");
  REQUIRE(loads.size() == cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO(cases[i].path << ": " << loads[i].problem << " in " << loads[i].seconds << " CPU s");
    CHECK(contains(loads[i].problem, cases[i].problem));
    CHECK(loads[i].seconds < cases[i].seconds);
  }
}

// ---------------------------------------------------------------------------------------------
// [special][threads]: concurrent loads (ThreadSanitizer runs these, tools/test.sh --thread)

namespace {

template <class T>
bool same_load(const LoadedMesh<T>& a, const LoadedMesh<T>& b) {
  return a.mesh.positions == b.mesh.positions && a.mesh.triangles == b.mesh.triangles &&
         a.mesh.normals == b.mesh.normals && a.mesh.uvs == b.mesh.uvs && a.report.format == b.report.format &&
         a.report.vertices == b.report.vertices && a.report.faces == b.report.faces &&
         a.report.polygons_triangulated == b.report.polygons_triangulated &&
         a.report.degenerate_triangles == b.report.degenerate_triangles &&
         a.report.nonsimple_polygons == b.report.nonsimple_polygons && a.report.warnings == b.report.warnings;
}

}  // namespace

// Every format, an OM file, and an OBJ whose missing material OpenMesh logs (its process-global
// log streams, collected into each load's own report). Four threads load different files at
// once (each starts at another file), then all four load the same file at once, file by file;
// every load equals the serial one: mesh and report, warnings included.
TEMPLATE_TEST_CASE("mesh: concurrent loads give the serial results", "[special][threads]", float, double) {
  using T = TestType;
  const std::vector<std::string> paths{data_directory + "cube.obj", data_directory + "polygons.off",
                                       data_directory + "cube.ply", data_directory + "tetrahedron.stl",
                                       openmesh_om_file("threads.om", true),
                                       scratch().write("threads-material.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")};
  std::vector<LoadedMesh<T>> serial;
  for (const std::string& path : paths) serial.push_back(raykit::load_mesh_with_report<T>(path));
  REQUIRE(serial.back().report.warnings.size() == 1);  // OpenMesh's log line is part of the answer
  constexpr std::size_t thread_count = 4;
  std::vector<int> mismatches(thread_count, 0);
  std::atomic<std::size_t> arrived{0};
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < thread_count; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 5; ++round) {
        for (std::size_t i = 0; i < paths.size(); ++i) {
          const std::size_t file = (i + t) % paths.size();
          mismatches[t] += !same_load(raykit::load_mesh_with_report<T>(paths[file]), serial[file]);
        }
      }
      for (std::size_t file = 0; file < paths.size(); ++file) {
        // all threads start on this file together
        arrived.fetch_add(1);
        while (arrived.load() < thread_count * (file + 1)) std::this_thread::yield();
        mismatches[t] += !same_load(raykit::load_mesh_with_report<T>(paths[file]), serial[file]);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(mismatches == std::vector<int>(thread_count, 0));
}

// ---------------------------------------------------------------------------------------------
// [mesh]: real meshes

namespace {

bool present_or_warn(const std::string& path, const char* fetch) {
  if (std::ifstream(path)) return true;
  WARN("*** SKIPPED: " << path << " is missing. Run tools/" << fetch << " (ctest runs it as a fixture) "
       "or set RAYKIT_TEST_DATA. ***");
  return false;
}

}  // namespace

TEMPLATE_TEST_CASE("mesh: the CGAL demo meshes, against an independent OFF reader", "[mesh]", float,
                   double) {
  using T = TestType;
  for (const char* name : {"eight.off", "anchor.off", "joint.off"}) {
    const std::string path = raykit_test::test_data_directory("cgal-demo") + "/" + name;
    if (!present_or_warn(path, "fetch-test-data.sh")) continue;
    INFO(path);
    const raykit_test::OffMesh reference = raykit_test::read_off(path);
    const LoadedMesh<T> loaded = raykit::load_mesh_with_report<T>(path);
    CHECK(invariant_problem(loaded) == "");
    REQUIRE(loaded.report.vertices == reference.vertices.size());
    REQUIRE(loaded.report.faces == reference.triangles.size());
    CHECK(loaded.mesh.triangles == reference.triangles);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < reference.vertices.size(); ++i) {
      const auto& v = reference.vertices[i];
      differing += !same_bits(loaded.mesh.positions[i], rounded<T>({v[0], v[1], v[2]}));
    }
    CHECK(differing == 0);  // bit for bit: strtod's doubles (rounded once for float)
    CHECK(raykit_test::closedness_problem(loaded.mesh.triangles) == "");
    CHECK(loaded.report.degenerate_triangles == 0);
  }
}

TEMPLATE_TEST_CASE("mesh: the glmark2 bunny, against an independent parse", "[mesh]", float, double) {
  using T = TestType;
  const std::string path = raykit_test::test_data_directory("glmark2") + "/bunny.obj";
  if (!present_or_warn(path, "fetch-bench-data.sh")) return;
  // The file's own lines: "v x y z" and "f a b c", parsed with strtod and strtol.
  std::vector<Vec3<double>> vertices;
  Triangles triangles;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const char* text = line.c_str();
    char* end = nullptr;
    if (line.rfind("v ", 0) == 0) {
      const double x = std::strtod(text + 2, &end), y = std::strtod(end, &end), z = std::strtod(end, &end);
      vertices.push_back({x, y, z});
    } else if (line.rfind("f ", 0) == 0) {
      const long a = std::strtol(text + 2, &end, 10), b = std::strtol(end, &end, 10), c = std::strtol(end, &end, 10);
      triangles.push_back({std::uint32_t(a - 1), std::uint32_t(b - 1), std::uint32_t(c - 1)});
    }
  }
  REQUIRE(vertices.size() == 34835);  // Debian's glmark2-data 2023.01 bunny.obj
  REQUIRE(triangles.size() == 69666);
  const LoadedMesh<T> loaded = raykit::load_mesh_with_report<T>(path);
  CHECK(invariant_problem(loaded) == "");
  CHECK(loaded.report.vertices == vertices.size());
  CHECK(loaded.report.faces == triangles.size());
  CHECK(loaded.report.polygons_triangulated == 0);
  CHECK(loaded.report.warnings.empty());
  CHECK(loaded.mesh.triangles == triangles);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    differing += !same_bits(loaded.mesh.positions[i], rounded<T>(vertices[i]));
  }
  CHECK(differing == 0);
  // Closed, edge-manifold, consistently oriented (104,499 edges, each in two triangles).
  CHECK(raykit_test::closedness_problem(loaded.mesh.triangles) == "");
  WARN("bunny.obj (" << (std::is_same_v<T, float> ? "float" : "double") << "): "
                     << loaded.report.degenerate_triangles << " degenerate triangles");
}

TEST_CASE("mesh: the assimp-testmodels corpus loads or is refused, never crashes", "[mesh]") {
  const std::string directory = raykit_test::test_data_directory("assimp-testmodels");
  if (!present_or_warn(directory + "/PROVENANCE", "fetch-mesh-test-data.sh")) return;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().filename() != "PROVENANCE" && entry.path().filename() != "copyright") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 40);
  std::ostringstream table;
  std::size_t loaded_count = 0, refused_count = 0;
  for (const auto& file : files) {
    const std::string path = file.string();
    INFO(path);
    const bool invalid = file.parent_path().filename() == "invalid";
    try {
      const LoadedMesh<double> loaded = raykit::load_mesh_with_report<double>(path);
      const LoadedMesh<float> single = raykit::load_mesh_with_report<float>(path);
      CHECK(invariant_problem(loaded) == "");
      CHECK(invariant_problem(single) == "");
      CHECK(single.mesh.triangles == loaded.mesh.triangles);
      CHECK_FALSE(invalid);  // the malformed models are refused
      ++loaded_count;
      table << "\n  loaded   " << file.filename().string() << ": " << loaded.report.vertices << " vertices, "
            << loaded.report.faces << " faces, " << loaded.mesh.triangles.size() << " triangles";
    } catch (const MeshError& error) {
      CHECK(error.path() == path);
      ++refused_count;
      table << "\n  refused  " << file.filename().string() << ": " << error.problem().substr(0, 90);
    }
  }
  WARN("assimp-testmodels: " << loaded_count << " loaded, " << refused_count << " refused" << table.str());
  CHECK(loaded_count > 20);
}
