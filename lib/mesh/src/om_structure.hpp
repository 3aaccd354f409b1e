// lib/mesh internals: the chunk structure of an OM file (om_structure.cpp says why and what).
#pragma once

#include <string>
#include <string_view>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

// MeshError unless every chunk is one OpenMesh's OM reader handles as written.
void check_om_structure(const std::string& path, std::string_view bytes);

}  // namespace raykit::mesh_file
