// The meshes of the scene benchmark: the 69,666-triangle Stanford bunny (glmark2-data, see
// ../workloads.hpp) and, for a scene of over a million triangles, the same bunny split twice by
// the plain 1 -> 4 midpoint subdivision (1,114,656 triangles), generated at run time.
#pragma once

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "../obj_reader.hpp"
#include "../workloads.hpp"

namespace raykit_bench {

// Each triangle becomes four: its corners' triangles and the middle one, with the edge midpoints
// shared by both triangles of an edge (so the mesh stays as closed as it was). The surface does
// not change, only its resolution: every hit of the original is a hit of the split mesh.
inline ObjMesh split_at_midpoints(const ObjMesh& mesh) {
  ObjMesh split{mesh.positions, {}};
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto [slot, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(split.positions.size()));
    if (inserted) split.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
    return slot->second;
  };
  split.triangles.reserve(4 * mesh.triangles.size());
  for (const auto& [a, b, c] : mesh.triangles) {
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    split.triangles.push_back({a, ab, ca});
    split.triangles.push_back({ab, b, bc});
    split.triangles.push_back({ca, bc, c});
    split.triangles.push_back({ab, bc, ca});
  }
  return split;
}

// "bunny" or "bunny-x16" (the bunny split twice).
inline ObjMesh load_bench_mesh(const std::string& name) {
  if (name != "bunny" && name != "bunny-x16") {
    throw std::invalid_argument("unknown mesh '" + name + "' (bunny or bunny-x16)");
  }
  const std::string path = bunny_path();
  if (!std::ifstream(path)) throw std::runtime_error(path + ": cannot open (run tools/fetch-bench-data.sh)");
  ObjMesh mesh = read_obj(path);
  if (name == "bunny-x16") mesh = split_at_midpoints(split_at_midpoints(mesh));
  return mesh;
}

}  // namespace raykit_bench
