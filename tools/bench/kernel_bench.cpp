// raykit-kernel-bench: ns per ray–primitive test for every method and precision, on the
// workloads of kernel_workloads.hpp, with the anchors in the same binary and run: a textbook
// Möller–Trumbore written here, glm::intersectRayTriangle (Debian libglm-dev), and CGAL Epick
// do_intersect / Epeck intersection (cgal_baselines.cpp). Google Benchmark; run by
// tools/bench/run-kernels.sh, whose report.py turns the JSON into ratio tables.
//
// Benchmark names: <primitive>/<workload>/<precision>/<method>, e.g.
// triangle/camera/float/watertight, polygon/8/edges/double/exact. Counters: ns_per_test and
// hit_fraction (a check that every method saw the same cases). Methods named proposal_* are
// variants written only here (watertight_precomputed.hpp), not raykit's.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/intersect.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <raykit/raykit.hpp>

#include "cgal_baselines.hpp"
#include "kernel_workloads.hpp"
#include "watertight_precomputed.hpp"

namespace {

using raykit_bench::NamedWorkload;

constexpr std::size_t case_count = 1 << 16;
constexpr std::size_t polygon_case_count = 1 << 14;  // 32-gons: keeps the working set ~ the triangles'

// The baseline: Möller–Trumbore as textbooks print it (1997, with the division up front and
// no validity, degeneracy or NaN handling), written here so every ratio has the same anchor.
struct textbook_moller_trumbore_t {};

template <class T>
std::optional<raykit::TriangleHit<T>> intersect(const raykit::Ray<T>& ray, const raykit::Triangle<T>& triangle,
                                                textbook_moller_trumbore_t) {
  const raykit::Vec3<T> e1 = triangle.b - triangle.a, e2 = triangle.c - triangle.a;
  const raykit::Vec3<T> pvec = raykit::cross(ray.dir, e2);
  const T det = raykit::dot(e1, pvec);
  if (det == 0) return std::nullopt;
  const T inverse_det = 1 / det;
  const raykit::Vec3<T> tvec = ray.origin - triangle.a;
  const T u = raykit::dot(tvec, pvec) * inverse_det;
  if (u < 0 || u > 1) return std::nullopt;
  const raykit::Vec3<T> qvec = raykit::cross(tvec, e1);
  const T v = raykit::dot(ray.dir, qvec) * inverse_det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const T t = raykit::dot(e2, qvec) * inverse_det;
  if (t < ray.tmin || t > ray.tmax) return std::nullopt;
  return raykit::TriangleHit<T>{t, 1 - u - v, u, v};
}

// glm 0.9.9's intersectRayTriangle as a user calls it: two-sided, |det| > machine epsilon
// (an absolute threshold), no check of t against the ray's bounds.
struct glm_intersect_ray_triangle_t {};

template <class T>
std::optional<T> intersect(const raykit::Ray<T>& ray, const raykit::Triangle<T>& triangle,
                           glm_intersect_ray_triangle_t) {
  using Vector = glm::vec<3, T, glm::defaultp>;
  const auto to_glm = [](const raykit::Vec3<T>& v) { return Vector(v.x, v.y, v.z); };
  glm::vec<2, T, glm::defaultp> barycentric;
  T distance;
  if (!glm::intersectRayTriangle(to_glm(ray.origin), to_glm(ray.dir), to_glm(triangle.a), to_glm(triangle.b),
                                 to_glm(triangle.c), barycentric, distance))
    return std::nullopt;
  return distance;
}

template <class T>
const char* precision_name() {
  return raykit_test::precision_name<T>();
}

void set_counters(benchmark::State& state, std::size_t hits, std::size_t cases_per_iteration) {
  const double tests = static_cast<double>(state.iterations()) * static_cast<double>(cases_per_iteration);
  state.counters["ns_per_test"] =
      benchmark::Counter(tests * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["hit_fraction"] = static_cast<double>(hits) / tests;
}

// One raykit (or textbook, or glm) method on one workload: test(case) returns an optional hit.
template <class Case, class Test>
void register_method(const std::string& name, const std::vector<Case>* cases, Test test) {
  benchmark::RegisterBenchmark(name.c_str(), [cases, test](benchmark::State& state) {
    std::size_t hits = 0;
    for (auto _ : state) {
      for (const Case& c : *cases) {
        const auto hit = test(c);
        benchmark::DoNotOptimize(hit);
        hits += hit.has_value();
      }
    }
    set_counters(state, hits, cases->size());
  });
}

// The CGAL batch of the workload being measured. Benchmarks run in registration order, so one
// batch at a time is kept (Epeck objects of every workload would take gigabytes).
template <class Case>
const raykit_bench::CgalBatch& cgal_batch_of(const std::vector<Case>* cases) {
  static const void* current_cases = nullptr;
  static std::unique_ptr<raykit_bench::CgalBatch> current;
  if (current_cases != cases) {
    current.reset();
    current = std::make_unique<raykit_bench::CgalBatch>(*cases);
    current_cases = cases;
  }
  return *current;
}

template <class Case>
void register_cgal(const std::string& name, const std::vector<Case>* cases,
                   std::size_t (raykit_bench::CgalBatch::*run)() const) {
  benchmark::RegisterBenchmark(name.c_str(), [cases, run](benchmark::State& state) {
    const raykit_bench::CgalBatch& batch = cgal_batch_of(cases);
    std::size_t hits = 0;
    for (auto _ : state) {
      const std::size_t batch_hits = (batch.*run)();
      benchmark::DoNotOptimize(batch_hits);
      hits += batch_hits;
    }
    set_counters(state, hits, batch.size());
  });
}

// The workloads live for the whole run; benchmarks keep pointers to their cases.
template <class Case>
const std::vector<NamedWorkload<Case>>& keep(std::vector<NamedWorkload<Case>> workloads) {
  static std::vector<std::unique_ptr<std::vector<NamedWorkload<Case>>>> kept;
  kept.push_back(std::make_unique<std::vector<NamedWorkload<Case>>>(std::move(workloads)));
  return *kept.back();
}

// Registers test(case, method) under prefix/<method_name> for each method of the list.
template <class Case, class Test, class... Methods>
void register_methods(const std::string& prefix, const std::vector<Case>* cases, Test test,
                      const std::pair<const char*, Methods>&... methods) {
  (register_method(prefix + methods.first, cases,
                   [test, method = methods.second](const Case& c) { return test(c, method); }),
   ...);
}

// The proposed variant of watertight_precomputed.hpp: the sheared rays are computed at
// registration, outside the timed loop (the per-ray setup fully amortised).
template <class T>
void register_precomputed_watertight(const std::string& name, const std::vector<raykit_bench::TriangleCase<T>>* cases) {
  auto sheared = std::make_shared<std::vector<raykit_bench::ShearedRay<T>>>();
  for (const auto& c : *cases) sheared->push_back(raykit_bench::shear(c.ray));
  benchmark::RegisterBenchmark(name.c_str(), [cases, sheared](benchmark::State& state) {
    std::size_t hits = 0;
    for (auto _ : state) {
      for (std::size_t i = 0; i < cases->size(); ++i) {
        const auto hit = raykit_bench::intersect_sheared((*sheared)[i], (*cases)[i].tri);
        benchmark::DoNotOptimize(hit);
        hits += hit.has_value();
      }
    }
    set_counters(state, hits, cases->size());
  });
}

template <class T>
void register_triangles(const raykit_bench::ObjMesh& bunny) {
  const auto test = [](const raykit_bench::TriangleCase<T>& c, auto method) {
    using raykit::intersect;
    return intersect(c.ray, c.tri, method);
  };
  for (const auto& workload : keep(raykit_bench::triangle_workloads<T>(bunny, case_count))) {
    const std::string prefix = "triangle/" + workload.name + "/" + precision_name<T>() + "/";
    register_methods(prefix, &workload.cases, test, std::pair{"textbook_moller_trumbore", textbook_moller_trumbore_t{}},
                     std::pair{"glm_intersectRayTriangle", glm_intersect_ray_triangle_t{}},
                     std::pair{"moller_trumbore", raykit::moller_trumbore}, std::pair{"watertight", raykit::watertight},
                     std::pair{"projected", raykit::projected}, std::pair{"exact", raykit::exact},
                     std::pair{"exact_half_open", raykit::exact_half_open});
    register_precomputed_watertight<T>(prefix + "proposal_watertight_per_ray_shear", &workload.cases);
    register_cgal(prefix + "cgal_epick_do_intersect", &workload.cases, &raykit_bench::CgalBatch::epick_do_intersect);
    register_cgal(prefix + "cgal_epeck_intersection", &workload.cases, &raykit_bench::CgalBatch::epeck_intersection);
  }
}

template <class T>
void register_spheres(const raykit_bench::ObjMesh& bunny) {
  const auto test = [](const raykit_bench::SphereCase<T>& c, auto method) {
    return raykit::intersect(c.ray, c.sphere, method);
  };
  for (const auto& workload : keep(raykit_bench::sphere_workloads<T>(bunny, case_count))) {
    const std::string prefix = "sphere/" + workload.name + "/" + precision_name<T>() + "/";
    register_methods(prefix, &workload.cases, test, std::pair{"naive", raykit::naive},
                     std::pair{"stable", raykit::stable}, std::pair{"exact", raykit::exact});
    register_cgal(prefix + "cgal_epick_do_intersect", &workload.cases, &raykit_bench::CgalBatch::epick_do_intersect);
  }
}

template <class T>
void register_planes(const raykit_bench::ObjMesh& bunny) {
  const auto test = [](const raykit_bench::PlaneCase<T>& c, auto method) {
    return raykit::intersect(c.ray, c.plane, method);
  };
  for (const auto& workload : keep(raykit_bench::plane_workloads<T>(bunny, case_count))) {
    const std::string prefix = "plane/" + workload.name + "/" + precision_name<T>() + "/";
    register_methods(prefix, &workload.cases, test, std::pair{"naive", raykit::naive},
                     std::pair{"exact", raykit::exact});
    register_cgal(prefix + "cgal_epick_do_intersect", &workload.cases, &raykit_bench::CgalBatch::epick_do_intersect);
  }
}

template <class T>
void register_polygons(const raykit_bench::ObjMesh& bunny) {
  const auto test = [](const raykit_bench::PolygonCase<T>& c, auto method) {
    return raykit::intersect(c.ray, raykit::PolygonView<T>{c.vertices.data(), c.vertices.size()}, method);
  };
  for (const auto& workload : keep(raykit_bench::polygon_workloads<T>(bunny, polygon_case_count))) {
    const std::string prefix = "polygon/" + workload.name + "/" + precision_name<T>() + "/";
    register_methods(prefix, &workload.cases, test, std::pair{"projected", raykit::projected},
                     std::pair{"triangulated", raykit::triangulated}, std::pair{"exact", raykit::exact});
    register_cgal(prefix + "cgal_epick_do_intersect", &workload.cases, &raykit_bench::CgalBatch::epick_do_intersect);
  }
}

template <class T>
void register_all(const raykit_bench::ObjMesh& bunny) {
  register_triangles<T>(bunny);
  register_spheres<T>(bunny);
  register_planes<T>(bunny);
  register_polygons<T>(bunny);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const raykit_bench::ObjMesh bunny = raykit_bench::load_bunny("raykit-kernel-bench");
  register_all<float>(bunny);
  register_all<double>(bunny);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
