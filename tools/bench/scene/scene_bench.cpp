// raykit-scene-bench: one configuration of the scene benchmark per process, so that
// `/usr/bin/time -v` measures its peak memory (tools/bench/run-scenes.sh runs them all and prints
// the tables). Not a test; numbers only.
//
//   raykit-scene-bench MESH scene KERNEL PRECISION [skip-normals]
//                                                    raykit::Scene<float|double> with a Kernel;
//                                                    skip-normals: closest hit with HitNormals::skipped
//   raykit-scene-bench MESH embree [robust]          plain Embree (embree_direct.hpp)
//   raykit-scene-bench MESH embree-user METHOD       Embree user geometry, a raykit method
//                                                    (moller_trumbore | exact) on Embree's ray
//   raykit-scene-bench MESH cgal                     CGAL's AABB_tree (cgal_aabb.hpp)
//   raykit-scene-bench MESH none                     loads the mesh and makes the rays only
//
// MESH: bunny or bunny-x16 (bench_mesh.hpp). Rays: bench_rays.hpp, RAYKIT_BENCH_SIDE^2 of each
// set (default 512); each figure is the best of RAYKIT_BENCH_REPEATS runs (default 3), on 1 and
// on 2 threads (tally.hpp). Output: tab-separated lines
//   build  <mesh> <engine> <seconds> <seconds of Scene::commit() alone, -1 for the anchors>
//          <MB of resident memory the built engine added (tally.hpp resident_megabytes)>
//   rays   <mesh> <engine> <closest|any> <camera|inside> <threads> <rays per second> <hits> <sum of t>
//          <rays per CPU second of the calling thread (1 thread only; 0 otherwise)>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "bench_mesh.hpp"
#include "bench_rays.hpp"
#include "cgal_aabb.hpp"
#include "embree_direct.hpp"
#include "scene_engine.hpp"
#include "tally.hpp"

namespace {

using namespace raykit_bench;

int environment_number(const char* name, int fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr) return fallback;
  char* end = nullptr;
  const long number = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || number <= 0 || number > 100000) {
    throw std::invalid_argument(std::string(name) + " must be an integer in 1 .. 100000, not '" + value + "'");
  }
  return static_cast<int>(number);
}

// The rays of both sets in one precision.
template <class T>
struct RaySets {
  std::vector<raykit::Ray<T>> camera, inside;
};

// An engine's query over one ray set: its name in the output and the ranges it answers.
struct Run {
  std::string engine, query, set;
  std::size_t count;
  RangeQuery answer;
};

class Benchmark {
 public:
  Benchmark(std::string mesh_name, int repeats) : mesh_(std::move(mesh_name)), repeats_(repeats) {}

  // seconds: from the mesh in memory to a structure that answers queries (every engine);
  // commit: raykit::Scene::commit() alone; held: the resident MB the built engine added.
  void build(const std::string& engine, double seconds, double held, double commit = -1) const {
    std::printf("build\t%s\t%s\t%.4f\t%.4f\t%.1f\n", mesh_.c_str(), engine.c_str(), seconds, commit, held);
    std::fflush(stdout);
  }

  // Times closest(camera), any(camera) and any(inside) of an engine on 1 and 2 threads.
  template <class T, class Closest, class Any>
  void queries(const std::string& engine, const RaySets<T>& rays, Closest closest, Any any) const {
    const auto over = [](const std::vector<raykit::Ray<T>>& set, auto method) {
      return RangeQuery([&set, method](std::size_t begin, std::size_t end) { return method(set.data() + begin, end - begin); });
    };
    const Run runs[] = {{engine, "closest", "camera", rays.camera.size(), over(rays.camera, closest)},
                        {engine, "any", "camera", rays.camera.size(), over(rays.camera, any)},
                        {engine, "any", "inside", rays.inside.size(), over(rays.inside, any)}};
    for (const Run& run : runs) {
      for (const int threads : {1, 2}) {
        const Throughput result = measure(run.answer, run.count, threads, repeats_);
        std::printf("rays\t%s\t%s\t%s\t%s\t%d\t%.0f\t%zu\t%.6g\t%.0f\n", mesh_.c_str(), run.engine.c_str(),
                    run.query.c_str(), run.set.c_str(), threads, result.rays_per_second, result.tally.hits,
                    result.tally.t_sum, result.rays_per_cpu_second);
        std::fflush(stdout);
      }
    }
  }

 private:
  std::string mesh_;
  int repeats_;
};

raykit::Kernel kernel_named(const std::string& name) {
  const std::pair<const char*, raykit::Kernel> kernels[] = {
      {"moller_trumbore", raykit::Kernel::moller_trumbore}, {"watertight", raykit::Kernel::watertight},
      {"exact", raykit::Kernel::exact}, {"exact_half_open", raykit::Kernel::exact_half_open},
      {"embree_native", raykit::Kernel::embree_native}};
  for (const auto& [known, kernel] : kernels) {
    if (name == known) return kernel;
  }
  throw std::invalid_argument("unknown kernel '" + name + "'");
}

template <class T>
RaySets<T> sets_in(const RaySets<double>& rays) {
  return {converted<T>(rays.camera), converted<T>(rays.inside)};
}

template <class T>
void run_scene(const Benchmark& bench, const ObjMesh& mesh, const RaySets<double>& all, const std::string& kernel,
               raykit::HitNormals normals) {
  const RaySets<T> rays = sets_in<T>(all);
  const double before = resident_megabytes();
  const SceneEngine<T> engine(mesh, kernel_named(kernel), normals);
  const double held = resident_megabytes() - before;
  const std::string name = "scene " + kernel + (sizeof(T) == 4 ? " float" : " double") +
                           (normals == raykit::HitNormals::skipped ? " skip-normals" : "");
  bench.build(name, engine.build_seconds(), held, engine.commit_seconds());
  bench.queries(name, rays, [&](const raykit::Ray<T>* r, std::size_t n) { return engine.closest(r, n); },
                [&](const raykit::Ray<T>* r, std::size_t n) { return engine.any(r, n); });
}

void run_embree(const Benchmark& bench, const ObjMesh& mesh, const RaySets<double>& all, bool robust) {
  const RaySets<float> rays = sets_in<float>(all);
  const double before = resident_megabytes();
  const EmbreeDirect engine(mesh, robust);
  const double held = resident_megabytes() - before;
  const std::string prefix = robust ? "embree robust " : "embree ";
  for (const char* packet : {"rtcIntersect1", "rtcIntersect16"}) bench.build(prefix + packet, engine.build_seconds(), held);
  bench.queries(prefix + "rtcIntersect1", rays, [&](const auto* r, std::size_t n) { return engine.closest1(r, n); },
                [&](const auto* r, std::size_t n) { return engine.any1(r, n); });
  bench.queries(prefix + "rtcIntersect16", rays, [&](const auto* r, std::size_t n) { return engine.closest16(r, n); },
                [&](const auto* r, std::size_t n) { return engine.any16(r, n); });
}

void run_embree_user(const Benchmark& bench, const ObjMesh& mesh, const RaySets<double>& all, const std::string& method) {
  const RaySets<float> rays = sets_in<float>(all);
  const double before = resident_megabytes();
  const EmbreeUser engine(mesh, method == "exact" ? EmbreeUser::Method::exact : EmbreeUser::Method::moller_trumbore);
  const double held = resident_megabytes() - before;
  const std::string name = "embree user " + method;
  bench.build(name, engine.build_seconds(), held);
  bench.queries(name, rays, [&](const auto* r, std::size_t n) { return engine.closest1(r, n); },
                [&](const auto* r, std::size_t n) { return engine.any1(r, n); });
}

void run_cgal(const Benchmark& bench, const ObjMesh& mesh, const RaySets<double>& rays) {
  const double before = resident_megabytes();
  const CgalAabbTree engine(mesh);
  const double held = resident_megabytes() - before;
  bench.build("cgal AABB_tree", engine.build_seconds(), held);
  bench.queries("cgal AABB_tree", rays, [&](const auto* r, std::size_t n) { return engine.closest(r, n); },
                [&](const auto* r, std::size_t n) { return engine.any(r, n); });
}

int usage() {
  std::fprintf(stderr,
               "usage: raykit-scene-bench MESH scene KERNEL float|double [skip-normals]\n"
               "       raykit-scene-bench MESH embree [robust]\n"
               "       raykit-scene-bench MESH embree-user moller_trumbore|exact\n"
               "       raykit-scene-bench MESH cgal|none\n"
               "MESH: bunny | bunny-x16; KERNEL: moller_trumbore | watertight | exact | exact_half_open | embree_native\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 2) return usage();
  try {
    const std::string& engine = args[1];
    const bool scene_arguments = (args.size() == 4 || (args.size() == 5 && args[4] == "skip-normals")) &&
                                 (args[3] == "float" || args[3] == "double");
    const bool valid = (engine == "scene" && scene_arguments) ||
                       (engine == "embree" && (args.size() == 2 || (args.size() == 3 && args[2] == "robust"))) ||
                       (engine == "embree-user" && args.size() == 3 && (args[2] == "moller_trumbore" || args[2] == "exact")) ||
                       ((engine == "cgal" || engine == "none") && args.size() == 2);
    if (!valid) return usage();
    if (engine == "scene") kernel_named(args[2]);  // an unknown kernel fails before the work
    const int side = environment_number("RAYKIT_BENCH_SIDE", 512);
    const Benchmark bench(args[0], environment_number("RAYKIT_BENCH_REPEATS", 3));
    const ObjMesh mesh = load_bench_mesh(args[0]);
    const RaySets<double> rays{camera_rays(mesh, side), inside_rays(mesh, static_cast<std::size_t>(side) * side)};
    std::fprintf(stderr, "%s: %zu triangles, %zu camera and %zu inside rays\n", args[0].c_str(), mesh.triangles.size(),
                 rays.camera.size(), rays.inside.size());
    const raykit::HitNormals normals = args.size() == 5 ? raykit::HitNormals::skipped : raykit::HitNormals::computed;
    if (engine == "scene" && args[3] == "float") run_scene<float>(bench, mesh, rays, args[2], normals);
    if (engine == "scene" && args[3] == "double") run_scene<double>(bench, mesh, rays, args[2], normals);
    if (engine == "embree") run_embree(bench, mesh, rays, args.size() == 3);
    if (engine == "embree-user") run_embree_user(bench, mesh, rays, args[2]);
    if (engine == "cgal") run_cgal(bench, mesh, rays);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "raykit-scene-bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
