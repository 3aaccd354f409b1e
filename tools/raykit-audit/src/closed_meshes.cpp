#include "closed_meshes.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "raykit/raykit.hpp"
#include "support/closed_meshes.hpp"
#include "support/mesh_origins.hpp"
#include "support/off_reader.hpp"
#include "support/oracle_suite.hpp"

namespace raykit_audit {

namespace {

using raykit::Ray;
using raykit::Triangle;
using raykit_test::Random;
using raykit_test::SourceMesh;
using raykit_test::TestMesh;

// One method under test: whether it hits one face, and its running counts.
template <class T>
struct Contender {
  ClosedMeshResult counts;
  std::function<bool(const Ray<T>&, const Triangle<T>&)> hits;
  int crossings = 0;  // of the current ray
};

template <class T, class Method>
std::function<bool(const Ray<T>&, const Triangle<T>&)> triangle_test(Method method) {
  return [method](const Ray<T>& ray, const Triangle<T>& tri) { return raykit::intersect(ray, tri, method).has_value(); };
}
// The triangle as a 3-vertex polygon: the polygon methods on the shared edges of a closed mesh.
template <class T, class Method>
std::function<bool(const Ray<T>&, const Triangle<T>&)> polygon_test(Method method) {
  return [method](const Ray<T>& ray, const Triangle<T>& tri) {
    const std::array<raykit::Vec3<T>, 3> corners{tri.a, tri.b, tri.c};
    return raykit::intersect(ray, raykit::PolygonView<T>{corners.data(), corners.size()}, method).has_value();
  };
}

template <class T>
std::vector<Contender<T>> contenders(const Selection& selection, const std::string& mesh) {
  const std::string precision = raykit_test::precision_name<T>();
  std::vector<Contender<T>> result;
  const auto add = [&](const char* primitive, const char* method, bool exact,
                       std::function<bool(const Ray<T>&, const Triangle<T>&)> hits) {
    if (!selection.wants_method(method) || !selection.wants_family(primitive, "")) return;
    result.push_back({ClosedMeshResult{mesh, primitive, method, precision, exact, 0, 0, 0, 0}, std::move(hits), 0});
  };
  add("triangle", "moller_trumbore", false, triangle_test<T>(raykit::moller_trumbore));
  add("triangle", "watertight", false, triangle_test<T>(raykit::watertight));
  add("triangle", "projected", false, triangle_test<T>(raykit::projected));
  add("triangle", "exact", true, triangle_test<T>(raykit::exact));
  add("triangle", "exact_half_open", true, triangle_test<T>(raykit::exact_half_open));
  add("polygon", "projected", false, polygon_test<T>(raykit::projected));
  add("polygon", "triangulated", false, polygon_test<T>(raykit::triangulated));
  add("polygon", "exact", true, polygon_test<T>(raykit::exact));
  return result;
}

// The [watertight] suite's rays: 50 per origin, 60% of the origins inside; each aimed at an edge
// point, a vertex or an interior point, exactly (the target and direction are exact in T).
template <class T>
void run_mesh(const Selection& selection, const SourceMesh& source, bool sphere_like, std::size_t ray_count,
              ClosedMeshRun& run) {
  const std::string precision = raykit_test::precision_name<T>();
  if (!selection.wants_precision(precision)) return;
  std::vector<Contender<T>> methods = contenders<T>(selection, source.name);
  if (methods.empty()) return;
  const TestMesh<T> mesh = raykit_test::snapped<T>(source);
  const std::size_t rays_per_origin = 50;
  const std::size_t origin_count = std::max<std::size_t>(1, (ray_count + rays_per_origin - 1) / rays_per_origin);
  // the origins' generator (mesh_origins.hpp) takes its base seed from RAYKIT_ORACLE_SEED: --seed
  // enters through the stream
  const std::uint64_t stream =
      raykit_test::family_id("audit/watertight/" + source.name + "/" + precision) ^ selection.seed;
  const std::vector<raykit_test::Origin> starts = raykit_test::origins(
      mesh, sphere_like, origin_count * 6 / 10, origin_count - origin_count * 6 / 10, stream);
  if (starts.size() != origin_count) {
    run.notes.push_back(source.name + " (" + precision + "): found only " + std::to_string(starts.size()) + " of " +
                        std::to_string(origin_count) + " origins classified by the oracle");
  }
  for (std::size_t index = 0; index < ray_count && index / rays_per_origin < starts.size(); ++index) {
    const raykit_test::Origin& start = starts[index / rays_per_origin];
    Random random(selection.seed, stream + 1, index);
    const raykit_test::SurfaceTarget<T> target = raykit_test::aim_at_surface(mesh, random);
    Ray<T> ray;
    ray.origin = raykit::convert<T>(start.point);
    ray.dir = target.point - ray.origin;
    if (raykit::is_zero(ray.dir)) continue;
    for (Contender<T>& m : methods) m.crossings = 0;
    for (const std::size_t i : raykit_test::candidates(mesh, ray)) {
      const Triangle<T> tri = mesh.triangle(i);
      for (Contender<T>& m : methods) m.crossings += m.hits(ray, tri);
    }
    for (Contender<T>& m : methods) {
      ++m.counts.rays;
      m.counts.inside_rays += start.inside;
      m.counts.leaks += start.inside && m.crossings == 0;
      m.counts.parity_errors += (m.crossings % 2 == 1) != start.inside;
    }
  }
  for (Contender<T>& m : methods) run.results.push_back(m.counts);
}

}  // namespace

ClosedMeshRun run_closed_meshes(const Selection& selection, std::size_t rays, const std::vector<std::string>& off_files) {
  ClosedMeshRun run;
  std::vector<std::pair<SourceMesh, bool>> meshes{{raykit_test::icosphere(3), true},
                                                  {raykit_test::perturbed_uv_sphere(16, 32, selection.seed), true}};
  for (const std::string& path : off_files) {
    try {
      const raykit_test::OffMesh off = raykit_test::read_off(path);
      const std::string problem = raykit_test::closedness_problem(off.triangles);
      if (!problem.empty()) throw std::runtime_error(path + ": not a closed mesh: " + problem);
      SourceMesh source{path.substr(path.find_last_of('/') + 1), {}, off.triangles};
      for (const auto& v : off.vertices) source.vertices.push_back({v[0], v[1], v[2]});
      meshes.push_back({source, false});
    } catch (const std::runtime_error& error) {
      run.notes.push_back(std::string("skipped: ") + error.what());
    }
  }
  for (const auto& [source, sphere_like] : meshes) {
    run_mesh<float>(selection, source, sphere_like, rays, run);
    run_mesh<double>(selection, source, sphere_like, rays, run);
  }
  return run;
}

}  // namespace raykit_audit
