// raykit-audit: the robustness report (issue "bench"). Runs the oracle case families for every
// method and precision against the CGAL oracle, the closed-mesh leak and parity rays, the
// far/small sphere sweep and the leak map; prints the Markdown report and writes it with its
// charts (SVG, PNG) to --out. Exit status 0 on success, 1 on a bad argument (--cases beyond
// what this machine's memory holds among them) or an unwritable output, 3 when memory runs out,
// with a message naming the problem.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "charts.hpp"
#include "closed_meshes.hpp"
#include "families.hpp"
#include "leak_map.hpp"
#include "report.hpp"
#include "selection.hpp"
#include "sphere_sweep.hpp"
#include "support/test_data.hpp"

namespace {

using namespace raykit_audit;

struct Options {
  std::size_t cases = 10000;
  std::string out = "audit";
  Selection selection;
  std::string mesh;  // empty: eight.off from the test data cache (tools/fetch-test-data.sh)
  std::size_t leak_map_width = 768;
  std::size_t sweep_offsets = 0;  // 0: from --cases
};

std::string command_line(int argc, char** argv) {
  std::string text = "raykit-audit";
  for (int k = 1; k < argc; ++k) text += std::string(" ") + argv[k];
  return text;
}

constexpr int out_of_memory_status = 3;

// Refuses, before anything runs, a --cases whose per-case t errors (a double per case in each
// row of a family, method and precision; at most six methods per primitive) could exceed the
// machine's memory.
void check_memory(const Options& options) {
  const Selection& selection = options.selection;
  std::size_t families = 0, methods = 0, precisions = 0;
  for (const std::string& id : known_family_ids()) {
    families += selection.wants_family(id.substr(0, id.find('/')), id);
  }
  for (const std::string& method : known_methods()) methods += selection.wants_method(method);
  for (const char* precision : {"float", "double"}) precisions += selection.wants_precision(precision);
  const double bytes = static_cast<double>(options.cases) * static_cast<double>(families) *
                       static_cast<double>(std::min<std::size_t>(methods, 6)) *
                       static_cast<double>(precisions) * sizeof(double);
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return;
  const double memory = static_cast<double>(pages) * static_cast<double>(page_size);
  if (bytes > memory) {
    throw std::invalid_argument("--cases " + std::to_string(options.cases) + " would keep up to " +
                                std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                                " MiB of per-case errors, more than this machine's memory (" +
                                std::to_string(static_cast<long long>(memory / (1 << 20))) + " MiB)");
  }
}

int run(const Options& options, const std::string& command) {
  validate(options.selection);
  check_memory(options);
  std::filesystem::create_directories(options.out);
  const auto started = std::chrono::steady_clock::now();
  const auto progress = [&](const std::string& what) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(stderr, "raykit-audit: [%6.1f s] %s\n", seconds, what.c_str());
  };

  AuditResults results;
  results.command = command;
  results.cases = options.cases;
  results.seed = options.selection.seed;

  const bool default_mesh = options.mesh.empty();
  const std::string mesh_path =
      default_mesh ? raykit_test::test_data_directory("cgal-demo") + "/eight.off" : options.mesh;
  std::vector<std::string> off_files;
  if (std::ifstream(mesh_path)) {
    off_files.push_back(mesh_path);
  } else if (default_mesh) {
    const std::string warning = "*** " + mesh_path +
                                " is missing: run tools/fetch-test-data.sh (or pass --mesh). The real closed mesh and "
                                "the leak map are SKIPPED; the generated meshes run. ***";
    std::fprintf(stderr, "raykit-audit: %s\n", warning.c_str());
    results.notes.push_back(warning);
  } else {
    throw std::runtime_error(mesh_path + ": cannot open the mesh");
  }

  progress("oracle families, " + std::to_string(options.cases) + " cases per family and precision");
  FamilyRun families = run_families(options.selection, options.cases);
  results.families = std::move(families.results);
  results.notes.insert(results.notes.end(), families.notes.begin(), families.notes.end());

  progress("closed meshes, " + std::to_string(options.cases) + " rays per mesh and precision");
  ClosedMeshRun meshes = run_closed_meshes(options.selection, options.cases, off_files);
  results.closed_meshes = std::move(meshes.results);
  results.notes.insert(results.notes.end(), meshes.notes.begin(), meshes.notes.end());

  const std::size_t offsets =
      options.sweep_offsets > 0 ? options.sweep_offsets : std::clamp<std::size_t>(options.cases / 5, 100, 2000);
  progress("far/small sphere sweep, " + std::to_string(offsets) + " rays per ratio");
  results.sweep = run_sphere_sweep(options.selection, offsets);

  const auto chart = [&](const std::string& name, const Svg& svg) {
    svg.save(options.out + "/" + name);
    results.charts.push_back(name);
  };
  for (const std::string& primitive : known_primitives()) {
    const bool present = std::any_of(results.families.begin(), results.families.end(),
                                     [&](const FamilyResult& r) { return r.primitive == primitive; });
    if (!present) continue;
    chart("t_error_" + primitive + ".svg", t_error_histograms(primitive, results.families));
    chart("disagreement_" + primitive + ".svg", disagreement_heatmap(primitive, results.families));
  }
  if (!results.sweep.empty()) chart("sphere_sweep.svg", sphere_sweep_chart(results.sweep));
  // the leak map is Möller–Trumbore against exact on triangles in float
  if (!off_files.empty() && options.selection.wants_family("triangle", "") &&
      options.selection.wants_precision("float")) {
    progress("leak map of " + mesh_path);
    results.leak_map =
        render_leak_map(mesh_path, options.out + "/leak_map.png", options.leak_map_width, options.selection.seed);
    results.charts.push_back("leak_map.png");
  }

  const std::string report = markdown_report(results);
  const std::string report_path = options.out + "/report.md";
  std::ofstream file(report_path);
  file << report;
  file.close();
  if (!file) throw std::runtime_error(report_path + ": cannot write the report");
  std::cout << report << std::flush;
  progress("done; report and charts in " + options.out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"raykit-audit: how often each raykit method is wrong, against the CGAL exact oracle"};
  app.add_option("--cases", options.cases, "cases per family and precision, and rays per closed mesh")
      ->check(CLI::Range(std::size_t(1), std::size_t(100000000)))
      ->capture_default_str();
  app.add_option("--out", options.out, "directory for report.md and the charts")->capture_default_str();
  app.add_option("--families", options.selection.families,
                 "family ids (triangle/edge, ...) or primitives (triangle, sphere, plane, polygon); default all")
      ->delimiter(',');
  app.add_option("--methods", options.selection.methods,
                 "methods (moller_trumbore, watertight, projected, exact, exact_half_open, naive, stable, "
                 "triangulated); default all")
      ->delimiter(',');
  app.add_option("--precisions", options.selection.precisions, "float, double; default both")->delimiter(',');
  app.add_option("--seed", options.selection.seed, "base seed of every case stream")->capture_default_str();
  app.add_option("--mesh", options.mesh,
                 "closed OFF mesh for the leak and parity rays and the leak map (default: eight.off from "
                 "tools/fetch-test-data.sh's cache)");
  app.add_option("--leak-map-width", options.leak_map_width, "leak map width in pixels (height: half)")
      ->check(CLI::Range(std::size_t(8), std::size_t(8192)))
      ->capture_default_str();
  app.add_option("--sweep-offsets", options.sweep_offsets,
                 "rays per distance/radius ratio of the sphere sweep (default: cases / 5, within 100..2000)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
  CLI11_PARSE(app, argc, argv);
  try {
    return run(options, command_line(argc, argv));
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "raykit-audit: error: out of memory (--cases or the mesh too large for this "
                         "machine)\n");
    return out_of_memory_status;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "raykit-audit: error: %s\n", error.what());
    return 1;
  }
}
