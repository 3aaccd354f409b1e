// The audit's Markdown report: a table per primitive (disagreement rate with the oracle, leak
// rate and parity errors on closed meshes, worst and median t error in ulp), the closed meshes,
// the disagreements per family, the sphere sweep and the leak map.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "results.hpp"

namespace raykit_audit {

struct AuditResults {
  std::string command;  // as run, for the report's first line
  std::size_t cases = 0;
  std::uint64_t seed = 0;
  std::vector<FamilyResult> families;
  std::vector<ClosedMeshResult> closed_meshes;
  std::vector<SweepResult> sweep;
  std::optional<LeakMapResult> leak_map;
  std::vector<std::string> notes;
  std::vector<std::string> charts;  // file names written beside the report
};

// The table of one primitive's methods (empty when the run has no row for it).
std::string primitive_table(const AuditResults& results, const std::string& primitive);
std::string closed_mesh_table(const AuditResults& results);
std::string family_table(const AuditResults& results, const std::string& primitive);
std::string sweep_table(const AuditResults& results);
std::string markdown_report(const AuditResults& results);

}  // namespace raykit_audit
