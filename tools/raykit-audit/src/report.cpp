#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "support/ulp.hpp"

namespace raykit_audit {

namespace {

std::string rate(std::size_t count, std::size_t total) {
  if (total == 0) return "n/a";
  if (count == 0) return "0";
  char buffer[32];
  const double percent = 100.0 * double(count) / double(total);
  std::snprintf(buffer, sizeof buffer, percent >= 0.1 ? "%.2f%%" : "%.2g%%", percent);
  return buffer;
}

// 0, 0.5, 12, 3.4e+05, inf
std::string ulp(double x) {
  if (x == 0) return "0";
  if (std::isinf(x)) return "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, x >= 1e4 ? "%.2g" : (x >= 10 ? "%.0f" : "%.2g"), x);
  return buffer;
}

// (method, precision) in first-seen order, float first.
template <class Row>
std::vector<std::pair<std::string, std::string>> method_precision_pairs(const std::vector<Row>& rows,
                                                                        const std::string& primitive) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string precision : {"float", "double"}) {
    const auto found = distinct(
        rows, [](const Row& r) { return std::make_pair(r.method, r.precision); },
        [&](const Row& r) { return r.primitive == primitive && r.precision == precision; });
    pairs.insert(pairs.end(), found.begin(), found.end());
  }
  return pairs;
}

// The header and separator rows of a table whose first column is `first` and whose other
// columns are "method (precision)", right-aligned numbers.
std::string method_precision_header(const std::string& first,
                                    const std::vector<std::pair<std::string, std::string>>& columns) {
  std::string header = "| " + first + " |", separator = "|---|";
  for (const auto& [method, precision] : columns) {
    header += " " + method + " (" + precision + ") |";
    separator += "---:|";
  }
  return header + "\n" + separator + "\n";
}

}  // namespace

std::string primitive_table(const AuditResults& results, const std::string& primitive) {
  const auto pairs = method_precision_pairs(results.families, primitive);
  if (pairs.empty()) return "";
  const bool has_meshes = primitive == "triangle" || primitive == "polygon";
  std::ostringstream out;
  out << "| method | precision | cases | disagreements | rate | leak rate | parity errors | worst t ulp | 99.9% t ulp | "
         "median t ulp |\n"
      << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [method, precision] : pairs) {
    std::size_t cases = 0, disagreements = 0;
    bool exact = false;
    std::vector<double> errors;
    for (const FamilyResult& r : results.families) {
      if (r.primitive != primitive || r.method != method || r.precision != precision) continue;
      cases += r.cases;
      disagreements += r.disagreements;
      exact = r.exact;
      errors.insert(errors.end(), r.t_errors.begin(), r.t_errors.end());
    }
    std::size_t rays = 0, inside = 0, leaks = 0, parity = 0;
    for (const ClosedMeshResult& r : results.closed_meshes) {
      if (r.primitive != primitive || r.method != method || r.precision != precision) continue;
      rays += r.rays;
      inside += r.inside_rays;
      leaks += r.leaks;
      parity += r.parity_errors;
    }
    const raykit_test::ErrorSummary t = raykit_test::summarize(errors);
    // the worst is often a hit whose exact t is 0, where one ulp is the smallest subnormal
    std::sort(errors.begin(), errors.end());
    const double p999 = errors.empty() ? 0 : errors[std::min(errors.size() - 1, errors.size() * 999 / 1000)];
    out << "| " << method << (exact ? " *" : "") << " | " << precision << " | " << cases << " | " << disagreements
        << " | " << rate(disagreements, cases) << " | "
        << (has_meshes && inside > 0 ? rate(leaks, inside) + " (" + std::to_string(leaks) + ")" : "n/a") << " | "
        << (has_meshes && rays > 0 ? rate(parity, rays) + " (" + std::to_string(parity) + ")" : "n/a") << " | "
        << (errors.empty() ? "n/a" : ulp(t.worst)) << " | " << (errors.empty() ? "n/a" : ulp(p999)) << " | "
        << (errors.empty() ? "n/a" : ulp(t.median)) << " |\n";
  }
  return out.str();
}

std::string closed_mesh_table(const AuditResults& results) {
  if (results.closed_meshes.empty()) return "";
  std::ostringstream out;
  out << "| mesh | primitive | method | precision | rays | from inside | leaks | parity errors |\n"
      << "|---|---|---|---|---:|---:|---:|---:|\n";
  for (const ClosedMeshResult& r : results.closed_meshes) {
    out << "| " << r.mesh << " | " << r.primitive << " | " << r.method << (r.exact ? " *" : "") << " | " << r.precision
        << " | " << r.rays << " | " << r.inside_rays << " | " << r.leaks << " | " << r.parity_errors << " |\n";
  }
  return out.str();
}

std::string family_table(const AuditResults& results, const std::string& primitive) {
  const auto pairs = method_precision_pairs(results.families, primitive);
  if (pairs.empty()) return "";
  std::ostringstream out;
  out << method_precision_header("family", pairs);
  const std::vector<std::string> families = distinct(
      results.families, [](const FamilyResult& r) { return r.family; },
      [&](const FamilyResult& r) { return r.primitive == primitive; });
  for (const std::string& family : families) {
    out << "| " << family << " |";
    for (const auto& [method, precision] : pairs) {
      const auto row = std::find_if(results.families.begin(), results.families.end(), [&](const FamilyResult& r) {
        return r.family == family && r.method == method && r.precision == precision;
      });
      out << " " << (row == results.families.end() ? "n/a" : rate(row->disagreements, row->cases)) << " |";
    }
    out << "\n";
  }
  return out.str();
}

std::string sweep_table(const AuditResults& results) {
  if (results.sweep.empty()) return "";
  const auto columns = distinct(
      results.sweep, [](const SweepResult& r) { return std::make_pair(r.method, r.precision); },
      [](const SweepResult&) { return true; });
  std::map<double, std::map<std::pair<std::string, std::string>, const SweepResult*>> rows;
  for (const SweepResult& r : results.sweep) rows[r.ratio][{r.method, r.precision}] = &r;
  std::ostringstream out;
  out << method_precision_header("distance / radius", columns);
  for (const auto& [ratio, cells] : rows) {
    if (std::abs(std::log10(ratio) - std::round(std::log10(ratio))) > 1e-9) continue;  // decades only
    char label[32];
    std::snprintf(label, sizeof label, "1e%d", static_cast<int>(std::round(std::log10(ratio))));
    out << "| " << label << " |";
    for (const auto& key : columns) {
      const auto found = cells.find(key);
      out << " " << (found == cells.end() ? "" : rate(found->second->wrong, found->second->cases)) << " |";
    }
    out << "\n";
  }
  return out.str();
}

std::string markdown_report(const AuditResults& results) {
  std::ostringstream out;
  out << "# raykit robustness report\n\n`" << results.command << "` (" << results.cases
      << " cases per family and precision, seed " << results.seed << ")\n\n"
      << "`*` an exact method: its disagreements must be 0. Disagreement: hit/miss differs from the CGAL "
         "oracle (exact_half_open: misses an interior crossing, or hits where the closed triangle has no off-plane "
         "hit). Leak rate: rays from inside a closed mesh, aimed exactly at shared edges, vertices and interiors, "
         "that hit no face. Parity errors: rays (from inside and outside) whose crossing count has the wrong "
         "parity; closed methods count a shared edge twice by design, only exact_half_open must have none. t "
         "error: in ulp of the precision against the oracle's correctly rounded t, over the hits both agree on "
         "off the primitive's plane (where the exact t is 0, one ulp is the smallest subnormal: a t of 1e-16 there counts "
         "as ~1e307 ulp, hence the astronomic worst values; the 99.9th percentile shows the bulk).\n\n";
  for (const std::string primitive : {"triangle", "sphere", "plane", "polygon"}) {
    const std::string table = primitive_table(results, primitive);
    if (table.empty()) continue;
    out << "## " << primitive << "s\n\n"
        << (primitive == "polygon" ? "Leaks and parity: the closed meshes with each triangle as a 3-vertex polygon.\n\n"
                                   : "")
        << table << "\n";
  }
  if (const std::string table = closed_mesh_table(results); !table.empty()) {
    out << "## Closed meshes\n\n" << table << "\n";
  }
  if (!results.families.empty()) {
    out << "## Disagreement rate per family\n\n";
    for (const std::string primitive : {"triangle", "sphere", "plane", "polygon"}) out << family_table(results, primitive) << "\n";
  }
  if (const std::string table = sweep_table(results); !table.empty()) {
    out << "## Far/small sphere sweep\n\nMisclassified rays (hit/miss differs from the oracle) per distance/radius "
           "ratio, closest approach swept from 0.5 r to 1.5 r (whole decades here; the chart has every quarter "
           "decade).\n\n"
        << table << "\n";
  }
  if (results.leak_map) {
    const LeakMapResult& m = *results.leak_map;
    out << "## Leak map\n\n" << m.mesh << " seen from inside (float, " << m.width << "x" << m.height
        << " equirectangular): " << m.rays << " rays aimed exactly at edge points and vertices; moller_trumbore leaks "
        << m.moller_leaks << " (" << rate(m.moller_leaks, m.rays) << ", " << m.leaking_pixels
        << " pixels, red), exact leaks " << m.exact_leaks << ". `" << m.path << "`\n\n";
  }
  if (!results.charts.empty()) {
    out << "## Charts\n\n";
    for (const std::string& chart : results.charts) out << "- `" << chart << "`\n";
    out << "\n";
  }
  if (!results.notes.empty()) {
    out << "## Notes\n\n";
    for (const std::string& note : results.notes) out << "- " << note << "\n";
  }
  return out.str();
}

}  // namespace raykit_audit
