// Leaks and parity on closed meshes: the [watertight] suite's construction (tests/support/
// closed_meshes.hpp, mesh_origins.hpp) — rays from points inside and outside, classified by the
// CGAL oracle, aimed exactly at shared edges, vertices and interiors — for every selected
// triangle method, and for the polygon methods with each triangle as a 3-vertex polygon.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "results.hpp"
#include "selection.hpp"

namespace raykit_audit {

struct ClosedMeshRun {
  std::vector<ClosedMeshResult> results;
  std::vector<std::string> notes;  // e.g. a real mesh that could not be read
};

// `rays` rays per mesh and precision on a generated icosphere, pbrt-v3's perturbed UV sphere and
// the OFF files given (closed triangle meshes; a missing or unreadable one is a note).
ClosedMeshRun run_closed_meshes(const Selection& selection, std::size_t rays, const std::vector<std::string>& off_files);

}  // namespace raykit_audit
