// raykit-scene-bench: primary rays through raykit::Scene on the Stanford bunny, per kernel and
// precision: BVH build time and single-threaded closest-hit rays per second (and the batch
// call on all cores). Not a test; numbers only.
//
//   raykit-scene-bench [image side, default 512]     (RAYKIT_BUNNY: the OBJ, see workloads.hpp)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <raykit/scene.hpp>

#include "obj_reader.hpp"
#include "workloads.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A pinhole camera 2.5 bunny sizes away looking at the bunny's centre, one ray per pixel.
template <class T>
std::vector<raykit::Ray<T>> camera_rays(const raykit_bench::ObjMesh& mesh, int side) {
  using raykit::Vec3;
  const auto [centre, size] = raykit_bench::frame_of(mesh);
  const Vec3<double> eye = centre + Vec3<double>{0.3 * size, 0.4 * size, 2.5 * size};
  const Vec3<double> forward = raykit::normalize(centre - eye);
  const Vec3<double> right = raykit::normalize(raykit::cross(forward, Vec3<double>{0, 1, 0}));
  const Vec3<double> up = raykit::cross(right, forward);
  std::vector<raykit::Ray<T>> rays;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const double u = ((x + 0.5) / side - 0.5) * 0.3, v = ((y + 0.5) / side - 0.5) * 0.3;
      rays.push_back({raykit::convert<T>(eye), raykit::convert<T>(forward + u * right + v * up)});
    }
  }
  return rays;
}

template <class T>
void run(const raykit_bench::ObjMesh& obj, int side, raykit::Kernel kernel, const char* name) {
  raykit::TriangleMesh<T> mesh;
  for (const auto& p : obj.positions) mesh.positions.push_back(raykit::convert<T>(p));
  mesh.triangles = obj.triangles;
  const std::vector<raykit::Ray<T>> rays = camera_rays<T>(obj, side);
  const auto build_start = Clock::now();
  raykit::Scene<T> scene(kernel);
  scene.add(mesh);
  scene.commit();
  const double build = seconds_since(build_start);
  std::size_t hits = 0;
  const auto single_start = Clock::now();
  for (const auto& ray : rays) hits += scene.intersect(ray).has_value();
  const double single = seconds_since(single_start);
  const auto batch_start = Clock::now();
  const auto batch = scene.intersect(raykit::RayBatch<T>{rays.data(), rays.size()});
  const double parallel = seconds_since(batch_start);
  std::printf("%-6s %-16s build %7.3f s   1 thread %7.3f Mrays/s   batch %7.3f Mrays/s   hits %zu of %zu\n",
              sizeof(T) == 4 ? "float" : "double", name, build, rays.size() / single * 1e-6,
              rays.size() / parallel * 1e-6, hits, rays.size());
  (void)batch;
}

}  // namespace

int main(int argc, char** argv) {
  const int side = argc > 1 ? std::atoi(argv[1]) : 512;
  const std::string path = raykit_bench::bunny_path();
  const raykit_bench::ObjMesh obj = raykit_bench::read_obj(path);
  std::printf("%s: %zu triangles, %d x %d primary rays\n", path.c_str(), obj.triangles.size(), side, side);
  const std::pair<raykit::Kernel, const char*> kernels[] = {
      {raykit::Kernel::moller_trumbore, "moller_trumbore"}, {raykit::Kernel::watertight, "watertight"},
      {raykit::Kernel::exact, "exact"}, {raykit::Kernel::exact_half_open, "exact_half_open"},
      {raykit::Kernel::embree_native, "embree_native"}};
  for (const auto& [kernel, name] : kernels) run<float>(obj, side, kernel, name);
  for (const auto& [kernel, name] : kernels) run<double>(obj, side, kernel, name);
}
