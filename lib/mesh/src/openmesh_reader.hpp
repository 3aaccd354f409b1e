// lib/mesh internals: a file read by OpenMesh 9's readers (OpenMesh::IO::IOManager) through
// raykit's importer, which records what the readers report instead of building an OpenMesh
// mesh from it. That importer stands where read_mesh's ImporterT would, because ImporterT drops
// a face with a repeated or out-of-range vertex and, for a non-manifold face ("complex
// edge/vertex"), adds it again on duplicated vertices; raykit keeps every face on the file's
// own vertices. It also checks every handle a reader passes, since ImporterT writes through
// them unchecked (a corrupt file's index would write out of bounds).
#pragma once

#include <string>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

struct OpenMeshRead {
  // Positions as OpenMesh's reader gave them; faces only for OM (walked from its halfedges):
  // for the text formats raykit reads the faces itself.
  MeshRecords records;
  VertexAttributes attributes;
};

// format: "obj", "off", "ply" or "om". OpenMesh reads `contents` from a stream when given (an
// OM file's checked bytes, an OFF file's text without comments), else the file at `path`.
// MeshError when OpenMesh cannot read it, or reports records that do not fit together (an OM
// file that is truncated, or whose halfedges name vertices or halfedges that do not exist, or
// do not close into loops).
[[nodiscard]] OpenMeshRead read_with_openmesh(const std::string& path, const std::string& format,
                                              const std::string* contents = nullptr);

}  // namespace raykit::mesh_file
