// raykit-audit (tools/raykit-audit), run as a program at a small size: it writes its report and
// charts, its Markdown tables parse, the exact methods show no disagreement, leak or (for
// exact_half_open) parity error while Möller–Trumbore's do show, the leak map has red leak pixels
// and no yellow (exact) ones, the selection flags select, and bad arguments exit non-zero with a
// message.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "raykit/image.hpp"
#include "support/address_sanitizer.hpp"
#include "support/run_program.hpp"
#include "support/test_data.hpp"

namespace {

namespace fs = std::filesystem;

using raykit_test::Outcome;

Outcome audit(const std::vector<std::string>& arguments) {
  return raykit_test::run_program(RAYKIT_AUDIT_EXECUTABLE, arguments);
}

fs::path work_folder(const std::string& name) { return raykit_test::fresh_folder(RAYKIT_AUDIT_WORK_DIR, name); }

std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// A Markdown table: its header cells and rows of cells (separator row dropped).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == name) return k;
    }
    FAIL("no column \"" << name << "\"");
    return 0;
  }
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> result;
  std::size_t start = 1;
  for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1) {
    std::string cell = line.substr(start, bar - start);
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    result.push_back(cell);
  }
  return result;
}

// Every table of the report; each row must have the header's number of cells.
std::vector<Table> tables(const std::string& markdown) {
  std::vector<Table> result;
  std::istringstream in(markdown);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') {
      inside = false;
      continue;
    }
    const std::vector<std::string> row = cells(line);
    if (!inside) {
      result.push_back({row, {}});
      inside = true;
    } else if (line.rfind("|---", 0) != 0) {
      INFO(line);
      REQUIRE(row.size() == result.back().header.size());
      result.back().rows.push_back(row);
    }
  }
  return result;
}

// The primitive tables: those with a "disagreements" column, in report order.
std::vector<Table> method_tables(const std::vector<Table>& all) {
  std::vector<Table> result;
  for (const Table& t : all) {
    if (!t.header.empty() && t.header[0] == "method") result.push_back(t);
  }
  return result;
}

bool has_test_mesh() { return std::ifstream(raykit_test::test_data_directory("cgal-demo") + "/eight.off").good(); }

}  // namespace

TEST_CASE("audit: a small run writes the report and charts, and the exact rows are clean", "[oracle][watertight]") {
  const fs::path out = work_folder("small");
  const Outcome run = audit({"--cases", "200", "--leak-map-width", "128", "--out", out.string()});
  INFO(run.output);
  REQUIRE(run.status == 0);
  const std::string report = read_text(out / "report.md");
  CHECK(run.output.find(report) != std::string::npos);  // the report is also printed

  const std::vector<Table> primitives = method_tables(tables(report));
  REQUIRE(primitives.size() == 4);  // triangles, spheres, planes, polygons
  const std::vector<std::size_t> families_per_primitive{8, 5, 4, 4};
  std::size_t exact_rows = 0, moller_disagreements = 0, moller_leaks = 0;
  for (std::size_t p = 0; p < primitives.size(); ++p) {
    const Table& t = primitives[p];
    REQUIRE(t.rows.size() >= 4);
    const std::size_t method = t.column("method"), cases = t.column("cases"),
                      disagreements = t.column("disagreements"), leaks = t.column("leak rate"),
                      parity = t.column("parity errors");
    for (const auto& row : t.rows) {
      INFO(row[method] << " " << row[1]);
      CHECK(row[cases] == std::to_string(200 * families_per_primitive[p]));
      const bool exact = row[method].size() > 2 && row[method].substr(row[method].size() - 2) == " *";
      if (exact) {
        ++exact_rows;
        CHECK(row[disagreements] == "0");
        CHECK((row[leaks] == "0 (0)" || row[leaks] == "n/a"));
        if (row[method] == "exact_half_open *") CHECK(row[parity] == "0 (0)");
      }
      if (row[method] == "moller_trumbore") {
        moller_disagreements += std::stoul(row[disagreements]);
        moller_leaks += std::stoul(row[leaks].substr(row[leaks].find('(') + 1));
      }
    }
  }
  CHECK(exact_rows == 2 * (2 + 1 + 1 + 1));  // triangle exact, exact_half_open; sphere, plane, polygon exact
  // the families are built to hit rounding: the fast method must disagree and leak somewhere
  CHECK(moller_disagreements > 0);
  CHECK(moller_leaks > 0);

  for (const char* primitive : {"triangle", "sphere", "plane", "polygon"}) {
    for (const char* chart : {"t_error_", "disagreement_"}) {
      const std::string svg = read_text(out / (std::string(chart) + primitive + ".svg"));
      INFO(chart << primitive);
      CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
      CHECK(svg.find("</svg>\n") == svg.size() - 7);
      CHECK(svg.find("<rect x=") != std::string::npos);  // bars or cells were drawn
    }
  }
  const std::string sweep = read_text(out / "sphere_sweep.svg");
  CHECK(sweep.find("<polyline") != std::string::npos);

  if (!has_test_mesh()) {
    WARN("*** SKIPPED the leak map checks: eight.off is missing (tools/fetch-test-data.sh) ***");
    return;
  }
  const raykit::Image map = raykit::read_png((out / "leak_map.png").string());
  CHECK(map.width() == 128);
  CHECK(map.height() == 64);
  std::size_t red = 0, yellow = 0;
  for (std::size_t y = 0; y < map.height(); ++y) {
    for (std::size_t x = 0; x < map.width(); ++x) {
      red += map.at(x, y) == raykit::Rgb8{230, 20, 20};
      yellow += map.at(x, y) == raykit::Rgb8{250, 230, 0};
    }
  }
  CHECK(red > 0);      // Möller–Trumbore leaks on eight.off's edges in float
  CHECK(yellow == 0);  // exact never does
  CHECK(report.find("exact leaks 0.") != std::string::npos);
}

TEST_CASE("audit: --families, --methods and --precisions select the rows", "[oracle]") {
  const fs::path out = work_folder("selection");
  const Outcome run = audit({"--cases", "50", "--families", "triangle/edge,plane", "--methods",
                             "exact,moller_trumbore,naive", "--precisions", "double", "--out", out.string()});
  INFO(run.output);
  REQUIRE(run.status == 0);
  const std::vector<Table> primitives = method_tables(tables(read_text(out / "report.md")));
  REQUIRE(primitives.size() == 2);  // triangles and planes only
  CHECK(primitives[0].rows.size() == 2);  // moller_trumbore, exact
  CHECK(primitives[0].rows[0][0] == "moller_trumbore");
  CHECK(primitives[0].rows[0][2] == "50");  // one family
  CHECK(primitives[1].rows.size() == 2);  // naive, exact
  CHECK(primitives[1].rows[1][2] == "200");  // four families
  for (const Table& t : primitives) {
    for (const auto& row : t.rows) CHECK(row[1] == "double");
  }
  CHECK_FALSE(fs::exists(out / "t_error_sphere.svg"));
  CHECK_FALSE(fs::exists(out / "sphere_sweep.svg"));
}

TEST_CASE("audit: bad arguments exit non-zero with a message", "[unit]") {
  const fs::path out = work_folder("bad");
  const auto fails_with = [&](std::vector<std::string> arguments, const std::string& message) {
    arguments.insert(arguments.end(), {"--out", out.string()});
    const Outcome run = audit(arguments);
    INFO(run.output);
    CHECK(run.status != 0);
    CHECK(run.output.find(message) != std::string::npos);
  };
  fails_with({"--cases", "0"}, "--cases");
  fails_with({"--cases", "many"}, "--cases");
  fails_with({"--families", "triangle/nowhere"}, "unknown family \"triangle/nowhere\"");
  fails_with({"--methods", "fastest"}, "unknown method \"fastest\"");
  fails_with({"--precisions", "half"}, "unknown precision \"half\"");
  // Refused before anything runs: the per-case errors of 10^8 cases (up to 200 GB) exceed memory.
  fails_with({"--cases", "100000000"}, "more than this machine's memory");
  const std::string huge_mesh = (out / "huge.off").string();
  std::ofstream(huge_mesh) << "OFF\n4000000000000000000 1 0\n0 0 0\n";
  fails_with({"--cases", "10", "--mesh", huge_mesh}, "raykit-audit: error:");
  fails_with({"--mesh", "/nonexistent/mesh.off"}, "/nonexistent/mesh.off: cannot open");
  // Counts beyond what the file can hold are refused before anything is reserved by them:
  // 10^8 vertices and faces would reserve 3.6 GB, beyond an address space of 400 MB.
  const std::string announcing_mesh = (out / "announcing.off").string();
  std::ofstream(announcing_mesh) << "OFF\n100000000 100000000 0\n0 0 0\n";
  if (!raykit_test::address_sanitizer) {
    const Outcome bounded = raykit_test::run_program(
        "sh", {"-c", "ulimit -v 400000 && exec \"$0\" \"$@\"", RAYKIT_AUDIT_EXECUTABLE, "--cases", "10",
               "--mesh", announcing_mesh, "--out", out.string()});
    INFO(bounded.output);
    CHECK(bounded.status == 1);
    CHECK_THAT(bounded.output, Catch::Contains(announcing_mesh + ":2: the counts announce 100000000 vertices and "
                                               "100000000 faces, a line each, and 6 bytes follow"));
  }
  const std::string open_mesh = (out / "open.off").string();
  std::ofstream(open_mesh) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";  // one triangle: not closed
  fails_with({"--cases", "10", "--mesh", open_mesh}, "not a closed mesh");
  std::ofstream(out / "file") << "x";
  const Outcome below_a_file = audit({"--cases", "10", "--out", (out / "file" / "below").string()});
  CHECK(below_a_file.status != 0);
  CHECK(below_a_file.output.find("raykit-audit: error:") != std::string::npos);
}
