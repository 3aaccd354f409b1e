// raykit-fallback-rate: how often the exact methods leave their floating-point filters for the
// exact expansion stage, on every workload of the kernel benchmarks (kernel_workloads.hpp).
// Built with RAYKIT_EXACT_STATISTICS, which only counts (never changes a result);
// raykit-kernel-bench is built without it so its timings carry no counting.
//
//   raykit-fallback-rate [tests per workload, default 1000000]
//
// Prints a Markdown table: per primitive, workload, precision and exact method, the fraction of
// tests in which at least one predicate ran the exact stage (the fallback rate), and the
// predicate evaluations decided by a filter and by the exact stage. The cases are drawn in
// chunks (seeds 1, 2, ...; chunk 1 is the benchmark's own cases) so a million 32-gons never sit
// in memory at once.
#define RAYKIT_EXACT_STATISTICS 1

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <raykit/raykit.hpp>

#include "kernel_workloads.hpp"

namespace {

struct Tally {
  std::uint64_t tests = 0;
  std::uint64_t hits = 0;
  std::uint64_t tests_with_fallback = 0;
  std::uint64_t filtered = 0;
  std::uint64_t exact = 0;
};

template <class Case, class Test>
void measure(const std::vector<Case>& cases, Test test, Tally& tally) {
  auto& counters = raykit::exact_arithmetic::statistics();
  counters = {};
  for (const Case& c : cases) {
    const std::uint64_t exact_before = counters.exact;
    tally.hits += test(c).has_value();
    tally.tests_with_fallback += counters.exact != exact_before;
  }
  tally.tests += cases.size();
  tally.filtered += counters.filtered;
  tally.exact += counters.exact;
}

// Rows in first-seen order: (workload, method) -> tally.
class Table {
 public:
  Tally& row(const std::string& workload, const std::string& method) {
    const auto key = std::pair{workload, method};
    if (tallies_.find(key) == tallies_.end()) order_.push_back(key);
    return tallies_[key];
  }
  void print(const char* primitive, const char* precision) const {
    for (const auto& key : order_) {
      const Tally& t = tallies_.at(key);
      const double tests = static_cast<double>(t.tests);
      std::printf("| %s | %s | %s | %s | %llu | %.3f | %llu | %.2e | %.2f | %llu |\n", primitive, key.first.c_str(),
                  precision, key.second.c_str(), static_cast<unsigned long long>(t.tests),
                  static_cast<double>(t.hits) / tests, static_cast<unsigned long long>(t.tests_with_fallback),
                  static_cast<double>(t.tests_with_fallback) / tests, static_cast<double>(t.filtered) / tests,
                  static_cast<unsigned long long>(t.exact));
    }
  }

 private:
  std::vector<std::pair<std::string, std::string>> order_;
  std::map<std::pair<std::string, std::string>, Tally> tallies_;
};

// Every workload of one primitive, chunk by chunk; test(case, method) for each named method.
template <class MakeWorkloads, class Test, class... Methods>
void report(const char* primitive, const char* precision, std::size_t tests, std::size_t chunk,
            MakeWorkloads make_workloads, Test test, const std::pair<const char*, Methods>&... methods) {
  Table table;
  for (std::uint64_t seed = 1; (seed - 1) * chunk < tests; ++seed) {
    const std::size_t count = std::min(chunk, tests - static_cast<std::size_t>(seed - 1) * chunk);
    for (const auto& workload : make_workloads(count, seed)) {
      (measure(workload.cases, [&](const auto& c) { return test(c, methods.second); },
               table.row(workload.name, methods.first)),
       ...);
    }
  }
  table.print(primitive, precision);
  std::fflush(stdout);
}

template <class T>
void report_precision(const raykit_bench::ObjMesh& bunny, std::size_t tests) {
  const char* precision = raykit_test::precision_name<T>();
  constexpr std::size_t chunk = 1 << 16;
  report(
      "triangle", precision, tests, chunk,
      [&](std::size_t count, std::uint64_t seed) { return raykit_bench::triangle_workloads<T>(bunny, count, seed); },
      [](const auto& c, auto method) { return raykit::intersect(c.ray, c.tri, method); },
      std::pair{"exact", raykit::exact}, std::pair{"exact_half_open", raykit::exact_half_open});
  report(
      "sphere", precision, tests, chunk,
      [&](std::size_t count, std::uint64_t seed) { return raykit_bench::sphere_workloads<T>(bunny, count, seed); },
      [](const auto& c, auto method) { return raykit::intersect(c.ray, c.sphere, method); },
      std::pair{"exact", raykit::exact});
  report(
      "plane", precision, tests, chunk,
      [&](std::size_t count, std::uint64_t seed) { return raykit_bench::plane_workloads<T>(bunny, count, seed); },
      [](const auto& c, auto method) { return raykit::intersect(c.ray, c.plane, method); },
      std::pair{"exact", raykit::exact});
  report(
      "polygon", precision, tests, chunk / 4,
      [&](std::size_t count, std::uint64_t seed) { return raykit_bench::polygon_workloads<T>(bunny, count, seed); },
      [](const auto& c, auto method) {
        return raykit::intersect(c.ray, raykit::PolygonView<T>{c.vertices.data(), c.vertices.size()}, method);
      },
      std::pair{"exact", raykit::exact});
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t tests = 1000000;
  try {
    if (argc > 2) throw std::invalid_argument("too many arguments");
    if (argc == 2) {
      std::size_t end = 0;
      tests = std::stoul(argv[1], &end);
      if (argv[1][end] != '\0' || tests == 0) throw std::invalid_argument(argv[1]);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "usage: raykit-fallback-rate [tests per workload > 0] (%s)\n", error.what());
    return 2;
  }
  const raykit_bench::ObjMesh bunny = raykit_bench::load_bunny("raykit-fallback-rate");
  std::printf("Exact-stage fallback, %zu tests per workload (bunny: %zu triangles)\n\n", tests, bunny.triangles.size());
  std::printf("| primitive | workload | precision | method | tests | hit fraction | tests with fallback | fallback rate "
              "| filter decisions per test | exact-stage evaluations |\n");
  std::printf("|---|---|---|---|---:|---:|---:|---:|---:|---:|\n");
  report_precision<float>(bunny, tests);
  report_precision<double>(bunny, tests);
  return 0;
}
