#include "openmesh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace raykit::mesh_file {

namespace {

// Double points, normals and texture coordinates, so that nothing OpenMesh hands over in
// double (OM files of double meshes) is rounded through float on the way.
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Attributes::StatusInfo;

// One per-vertex attribute as the reader assigns it: OBJ assigns a vertex's normal or uv once
// per face corner that names one, so a vertex can be given different values (a uv seam).
// Whether a file had normals or uvs is taken from these calls, not from the options the reader
// hands back: the STL reader, for one, returns the VertexNormal and VertexTexCoord it was asked
// for without filling either.
template <class Value>
struct AssignedPerVertex {
  std::vector<Value> values;
  std::vector<unsigned char> assigned;  // 0 never, 1 once or always alike, 2 differently
  void grow(std::size_t count) {
    values.resize(count);
    assigned.resize(count, 0);
  }
  void assign(std::size_t vertex, const Value& value) {
    if (assigned[vertex] == 0) assigned[vertex] = 1;
    else if (values[vertex] != value) assigned[vertex] = 2;
    values[vertex] = value;
  }
  // The values when every vertex has one; otherwise none, and a warning says why.
  std::vector<Value> kept(const char* what, std::vector<std::string>& warnings) const {
    std::size_t given = 0, conflicting = 0, non_finite = 0;
    for (std::size_t i = 0; i < assigned.size(); ++i) {
      given += assigned[i] != 0;
      conflicting += assigned[i] == 2;
      if (assigned[i] != 0 && !finite(values[i])) ++non_finite;
    }
    if (given == 0) return {};
    if (given < assigned.size()) {
      warnings.push_back(std::string(what) + " of " + std::to_string(given) + " of " +
                         std::to_string(assigned.size()) + " vertices only: none kept");
      return {};
    }
    if (non_finite > 0) {
      warnings.push_back(std::to_string(non_finite) + " vertices have non-finite " + what +
                         ": none kept");
      return {};
    }
    if (conflicting > 0) {
      warnings.push_back(std::to_string(conflicting) + " vertices have face corners with different " +
                         what + ": each keeps the last one read");
    }
    return values;
  }

 private:
  static bool finite(const Vec3<double>& v) { return is_finite(v); }
  static bool finite(const std::array<double, 2>& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }
};

// Records what OpenMesh's readers report (see the header for why not ImporterT's mesh), and
// builds nothing: every handle it returns is its own count, and the OpenMesh mesh stays empty.
// It derives from ImporterT<PolyMesh> only for what the readers ask of an importer besides
// records: kernel() (the OM reader requires one, for custom properties, none of which exist in
// an empty mesh: they are skipped) and setters for colours and face normals, no-ops without
// those properties. So no handle from a file ever indexes anything but raykit's own arrays,
// and those are checked.
class RecordingImporter final : public OpenMesh::IO::ImporterT<PolyMesh> {
 public:
  explicit RecordingImporter(PolyMesh& empty) : ImporterT<PolyMesh>(empty) {}

  MeshRecords records;
  AssignedPerVertex<Vec3<double>> normals;
  AssignedPerVertex<std::array<double, 2>> uvs;
  std::string problem;  // the first report that did not fit; "" when all did

  VertexHandle add_vertex(const OpenMesh::Vec3f& point) override {
    return added({point[0], point[1], point[2]});
  }
  VertexHandle add_vertex(const OpenMesh::Vec3d& point) override {
    return added({point[0], point[1], point[2]});
  }
  VertexHandle add_vertex() override {  // the point follows by set_point
    const double nan = std::nan("");
    return added({nan, nan, nan});
  }
  void set_point(VertexHandle vertex, const OpenMesh::Vec3f& point) override {
    if (check(vertex, "set_point")) records.positions[index(vertex)] = {point[0], point[1], point[2]};
  }

  // Faces as vertex lists: the text formats' and those of OM files before version 2.0. (For
  // the text formats raykit reads the faces from the file itself and ignores these.)
  FaceHandle add_face(const VHandles& vertices) override {
    for (const VertexHandle vertex : vertices) records.corners.push_back(vertex.idx());
    records.end_face();
    return FaceHandle(static_cast<int>(records.face_count() - 1));
  }

  // The OM reader's halfedge topology: halfedge 2e runs from the edge's first vertex to its
  // second, 2e + 1 back; a face names one of its halfedges, and the next handles close the
  // loop. Handles that are only stored (a face's halfedge) are checked where walk_faces follows
  // them; the reader adds every edge before it sets any next handle.
  HalfedgeHandle add_edge(VertexHandle from, VertexHandle to) override {
    if (!check(from, "add_edge") || !check(to, "add_edge")) return HalfedgeHandle();
    halfedge_targets_.push_back(to.idx());
    halfedge_targets_.push_back(from.idx());
    next_halfedges_.resize(halfedge_targets_.size(), -1);
    return HalfedgeHandle(static_cast<int>(halfedge_targets_.size() - 2));
  }
  void set_next(HalfedgeHandle halfedge, HalfedgeHandle next) override {
    if (check(halfedge, "set_next") && check(next, "set_next")) {
      next_halfedges_[index(halfedge)] = next.idx();
    }
  }
  FaceHandle add_face(HalfedgeHandle halfedge) override {
    face_halfedges_.push_back(halfedge.idx());
    return FaceHandle(static_cast<int>(face_halfedges_.size() - 1));
  }
  // Not needed: which face a halfedge bounds, a vertex's outgoing halfedge, status flags.
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}

  // Per-vertex attributes.
  void set_normal(VertexHandle vertex, const OpenMesh::Vec3f& normal) override {
    if (check(vertex, "set_normal")) normals.assign(index(vertex), {normal[0], normal[1], normal[2]});
  }
  void set_normal(VertexHandle vertex, const OpenMesh::Vec3d& normal) override {
    if (check(vertex, "set_normal")) normals.assign(index(vertex), {normal[0], normal[1], normal[2]});
  }
  void set_texcoord(VertexHandle vertex, const OpenMesh::Vec2f& uv) override {
    if (check(vertex, "set_texcoord")) uvs.assign(index(vertex), {uv[0], uv[1]});
  }
  // Not kept: per-corner and 3-D texture coordinates, texture indices.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void request_face_texcoords2D() override {}
  void set_face_texindex(FaceHandle, int) override {}
  void reserve(unsigned int, unsigned int, unsigned int) override {}

  std::size_t n_vertices() const override { return records.positions.size(); }
  std::size_t n_faces() const override { return records.face_count() + face_halfedges_.size(); }
  std::size_t n_edges() const override { return halfedge_targets_.size() / 2; }

  // The OM faces, walked from their halfedges (as OpenMesh's face-vertex circulator does: the
  // target of the face's halfedge first).
  void walk_faces() {
    const std::size_t halfedges = halfedge_targets_.size();
    const auto exists = [halfedges](int halfedge) {
      return halfedge >= 0 && static_cast<std::size_t>(halfedge) < halfedges;
    };
    for (std::size_t f = 0; f < face_halfedges_.size(); ++f) {
      const int start = face_halfedges_[f];
      int halfedge = start;
      std::size_t steps = 0;
      do {
        if (!exists(halfedge) || ++steps > halfedges) {
          report("face " + std::to_string(f) + ": its halfedges do not close into a loop");
          return;
        }
        records.corners.push_back(halfedge_targets_[static_cast<std::size_t>(halfedge)]);
        halfedge = next_halfedges_[static_cast<std::size_t>(halfedge)];
      } while (halfedge != start);
      records.end_face();
    }
  }

 private:
  VertexHandle added(const Vec3<double>& position) {
    records.positions.push_back(position);
    normals.grow(records.positions.size());
    uvs.grow(records.positions.size());
    return VertexHandle(static_cast<int>(records.positions.size() - 1));
  }
  void report(const std::string& what) {
    if (problem.empty()) problem = what;
  }
  static std::size_t index(OpenMesh::BaseHandle handle) { return static_cast<std::size_t>(handle.idx()); }
  bool check(VertexHandle vertex, const char* call) {
    return within(vertex.idx(), records.positions.size(), call, "vertex");
  }
  bool check(HalfedgeHandle halfedge, const char* call) {
    return within(halfedge.idx(), halfedge_targets_.size(), call, "halfedge");
  }
  bool within(int handle, std::size_t count, const char* call, const char* what) {
    if (handle >= 0 && static_cast<std::size_t>(handle) < count) return true;
    report(std::string(call) + " names " + what + " " + std::to_string(handle) +
           ", which does not exist");
    return false;
  }

  std::vector<int> halfedge_targets_, next_halfedges_, face_halfedges_;
};

// OpenMesh's log streams (omerr, omlog, omout: std::cerr, std::clog, std::cout by default)
// write into a string while this lives: a load prints nothing, and what OpenMesh said can go
// into a message or MeshReport::warnings. The streams' buffers are swapped rather than their
// targets reconnected: OpenMesh's mostream::disconnect leaks the target it removes.
class CapturedLogs {
 public:
  CapturedLogs() {
    for (std::size_t i = 0; i < streams_.size(); ++i) saved_[i] = streams_[i]->rdbuf(text_.rdbuf());
  }
  ~CapturedLogs() {
    for (std::size_t i = 0; i < streams_.size(); ++i) {
      streams_[i]->flush();
      streams_[i]->rdbuf(saved_[i]);
    }
  }
  CapturedLogs(const CapturedLogs&) = delete;
  CapturedLogs& operator=(const CapturedLogs&) = delete;

  // The lines logged so far, each once (a repeated one says how often: the OBJ reader warns
  // about an undefined material at every face that uses it).
  std::vector<std::string> lines() {
    for (std::ostream* stream : streams_) stream->flush();
    std::vector<std::pair<std::string, std::size_t>> counted;  // in the order first logged
    std::unordered_map<std::string, std::size_t> position;     // each line's entry in counted
    std::istringstream in(text_.str());
    for (std::string line; std::getline(in, line);) {
      const std::size_t start = line.find_first_not_of(" \t\r");
      if (start == std::string::npos) continue;
      line = line.substr(start, line.find_last_not_of(" \t\r") + 1 - start);
      const auto [entry, added] = position.try_emplace(line, counted.size());
      if (added) counted.emplace_back(line, 1);
      else ++counted[entry->second].second;
    }
    std::vector<std::string> lines;
    for (const auto& [line, count] : counted) {
      lines.push_back(count == 1 ? line : line + " (" + std::to_string(count) + " times)");
    }
    return lines;
  }

 private:
  std::array<std::ostream*, 3> streams_{&omerr(), &omlog(), &omout()};
  std::array<std::streambuf*, 3> saved_{};
  std::ostringstream text_;
};

// OpenMesh's readers are process-wide singletons with state (the OBJ reader keeps the file's
// directory and materials), and its log streams are global: one load at a time.
std::mutex& openmesh_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

OpenMeshRead read_with_openmesh(const std::string& path, const std::string& format,
                                const std::string* contents) {
  const std::lock_guard<std::mutex> lock(openmesh_mutex());
  CapturedLogs logs;
  PolyMesh empty;
  RecordingImporter importer(empty);
  OpenMesh::IO::Options options =
      OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
  bool read = false;
  bool truncated = false;
  try {
    if (contents != nullptr && format == "off") {
      // The OFF reader learns the header's layout (normals, colours, texture coordinates) in
      // can_u_read, into its singleton's state, which IOManager's stream read never calls: it
      // reads the header from the file, then the contents from the stream (as IOManager's file
      // read does, under the same lock).
      std::istringstream in(*contents);
      read = OpenMesh::IO::OFFReader().can_u_read(path) &&
             OpenMesh::IO::OFFReader().read(in, importer, options);
    } else if (contents != nullptr) {
      std::istringstream in(*contents);
      read = OpenMesh::IO::IOManager().read(in, "." + format, importer, options);
      // The OM reader reports success on a truncated file; the stream's state tells.
      truncated = format == "om" && in.fail();
    } else {
      read = OpenMesh::IO::IOManager().read(path, importer, options);
    }
  } catch (const std::exception& error) {
    fail(path, std::string("OpenMesh's reader failed: ") + error.what());
  }
  const std::vector<std::string> logged = logs.lines();
  const auto with_log = [&](std::string problem) {
    if (!logged.empty()) problem += " (OpenMesh: " + logged.front() + ")";
    return problem;
  };
  if (!read) {
    fail(path, with_log(format == "off" ? "OpenMesh's OFF reader does not take the header (it must "
                                          "be the first line)"
                                        : "OpenMesh cannot read it as " + format));
  }
  if (truncated) fail(path, "the OM file is truncated");
  if (format == "om") importer.walk_faces();
  if (!importer.problem.empty()) fail(path, with_log("OpenMesh's reader reports " + importer.problem));

  OpenMeshRead result;
  result.records = std::move(importer.records);
  result.attributes.normals = importer.normals.kept("normals", result.attributes.warnings);
  result.attributes.uvs = importer.uvs.kept("uvs", result.attributes.warnings);
  for (const std::string& line : logged) result.attributes.warnings.push_back("OpenMesh: " + line);
  return result;
}

}  // namespace raykit::mesh_file
