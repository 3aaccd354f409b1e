// [mesh] raykit::Scene on real meshes (loaded by raykit::load_mesh from the test-data cache:
// the glmark2 Stanford bunny and CGAL's closed demo meshes eight, anchor and joint), end to end
// through Embree. Asserted:
//   - primary rays from a camera (RAYKIT_MESH_RAYS_SIDE^2 of them, default 128^2, and a quarter
//     as many from the eye aimed at vertices and at points of edges): wherever a
//     kernel's closest hit (hit/miss or triangle) differs from exact's, and on a sample of the
//     rays where all agree, the CGAL oracle decides the truth (the nearest triangle by exact t,
//     oracle::compare_hit_parameters, ties to the smaller index), and exact is right on every
//     arbitrated ray (also where another triangle's t rounds to the nearest's: exact orders
//     close hits by their exact parameters); a table gives each kernel's disagreements with exact
//     and who was right;
//   - watertightness through the whole Embree path: rays from points inside and outside the
//     closed meshes (classified by the oracle), aimed exactly at vertices, at points of edges
//     and of triangles (tests/support/closed_meshes.hpp), and in random directions: no ray from
//     inside escapes with watertight or exact, exact hits every aimed ray, and exact_half_open's
//     all_hits has the right parity on every ray; moller_trumbore's escapes are reported;
//   - closest points on the bunny, eight.off and a random soup: within 1 ulp of CGAL's exact
//     distance to the nearest triangle (oracle::distance), and so is the triangle returned.
// The data: the fixtures watertight.fetch_test_data and mesh.fetch_bench_data fetch it; a
// missing file is skipped with a loud warning (a failure with RAYKIT_TEST_DATA_REQUIRED=1).
// Knobs: RAYKIT_MESH_RAYS_SIDE (default 128), RAYKIT_SCENE_WATERTIGHT_RAYS (rays per mesh and
// precision, default 30000), RAYKIT_ORACLE_SEED.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/oracle.hpp"
#include "raykit/scene.hpp"
#include "raykit/triangle/closest_point.hpp"
#include "support/closed_meshes.hpp"
#include "support/hexfloat.hpp"
#include "support/mesh_origins.hpp"
#include "support/off_reader.hpp"
#include "support/oracle_suite.hpp"
#include "support/scene_reference.hpp"
#include "support/test_data.hpp"

using raykit::Kernel;
using raykit::Ray;
using raykit::Scene;
using raykit::SceneHit;
using raykit::TriangleMesh;
using raykit::Vec3;
using raykit_test::hex;
using raykit_test::kernel_name;
using raykit_test::Random;

namespace {

constexpr Kernel kernels[] = {Kernel::exact, Kernel::moller_trumbore, Kernel::watertight, Kernel::exact_half_open,
                              Kernel::embree_native};

std::size_t camera_side() {
  static const auto side = static_cast<std::size_t>(raykit_test::environment_number("RAYKIT_MESH_RAYS_SIDE", 128));
  return side;
}
std::size_t watertight_rays() {
  static const auto rays = static_cast<std::size_t>(raykit_test::environment_number("RAYKIT_SCENE_WATERTIGHT_RAYS", 30000));
  return rays;
}

// The path of a cached mesh, or "" after a loud warning (a failure when the data is required).
std::string cached(const std::string& subdirectory, const std::string& name, const char* fetcher) {
  const std::string path = raykit_test::test_data_directory(subdirectory) + "/" + name;
  if (std::ifstream(path)) return path;
  const char* required = std::getenv("RAYKIT_TEST_DATA_REQUIRED");
  if (required != nullptr && std::string(required) == "1") FAIL(path << " is missing and RAYKIT_TEST_DATA_REQUIRED=1");
  WARN("*** SKIPPED: " << path << " is missing. Run " << fetcher
                       << " (ctest runs it as a fixture) or set RAYKIT_TEST_DATA. ***");
  return "";
}

struct Bounds {
  Vec3<double> lo, hi;
};
template <class T>
Bounds bounds_of(const TriangleMesh<T>& mesh) {
  Bounds box{raykit::convert<double>(mesh.positions[0]), raykit::convert<double>(mesh.positions[0])};
  for (const auto& p : mesh.positions) {
    const Vec3<double> q = raykit::convert<double>(p);
    box.lo = {std::min(box.lo.x, q.x), std::min(box.lo.y, q.y), std::min(box.lo.z, q.z)};
    box.hi = {std::max(box.hi.x, q.x), std::max(box.hi.y, q.y), std::max(box.hi.z, q.z)};
  }
  return box;
}

template <class T>
raykit::Triangle<T> triangle_of(const TriangleMesh<T>& mesh, std::uint32_t index) {
  const auto& corners = mesh.triangles[index];
  return {mesh.positions[corners[0]], mesh.positions[corners[1]], mesh.positions[corners[2]]};
}

// ---- primary rays, arbitrated by the oracle --------------------------------------------------

// A pinhole camera 1.1 mesh diagonals from the centre, the mesh filling the image: one ray per
// pixel of a side x side image, then side^2 / 4 rays from the eye aimed at vertices (half) and
// at points of edges (the case where the kernels differ).
template <class T>
std::vector<Ray<T>> camera_rays(const TriangleMesh<T>& mesh, std::size_t side, std::uint64_t stream) {
  const Bounds box = bounds_of(mesh);
  const Vec3<double> centre = 0.5 * (box.lo + box.hi);
  const double size = raykit::length(box.hi - box.lo);
  const Vec3<double> forward = raykit::normalize(Vec3<double>{-0.3, -0.4, -0.866});
  const Vec3<T> eye = raykit::convert<T>(centre - 1.1 * size * forward);
  const Vec3<double> right = raykit::normalize(raykit::cross(forward, Vec3<double>{0, 1, 0}));
  const Vec3<double> up = raykit::cross(right, forward);
  std::vector<Ray<T>> rays;
  rays.reserve(side * side + side * side / 4);
  for (std::size_t y = 0; y < side; ++y) {
    for (std::size_t x = 0; x < side; ++x) {
      const double u = ((x + 0.5) / side - 0.5) * 0.9, v = ((y + 0.5) / side - 0.5) * 0.9;
      rays.push_back(Ray<T>{eye, raykit::convert<T>(forward + u * right + v * up)});
    }
  }
  for (std::size_t i = 0; i < side * side / 4; ++i) {
    Random random(raykit_test::oracle_seed(), stream, i);
    const auto& corners = mesh.triangles[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(mesh.triangles.size()) - 1))];
    const Vec3<T>& a = mesh.positions[corners[0]];
    const Vec3<T>& b = mesh.positions[corners[1]];
    const Vec3<T> target = i % 2 == 0 ? a : a + static_cast<T>(random.unit()) * (b - a);
    rays.push_back(Ray<T>{eye, target - eye});
  }
  return rays;
}

// The oracle's nearest triangle: among the triangles CGAL says the ray meets (those whose
// padded box the ray can meet), the smallest exact t, ties to the smaller index.
struct Truth {
  bool hit = false;
  std::uint32_t primitive = 0;
};
template <class T>
class Arbiter {
 public:
  explicit Arbiter(const TriangleMesh<T>& mesh) : mesh_(mesh) {
    const Bounds box = bounds_of(mesh);
    const double pad = 1e-6 * raykit::length(box.hi - box.lo);
    for (const auto& corners : mesh.triangles) {
      raykit_test::Box b{raykit::convert<double>(mesh.positions[corners[0]]), raykit::convert<double>(mesh.positions[corners[0]])};
      for (const std::uint32_t k : corners) {
        const Vec3<double> p = raykit::convert<double>(mesh.positions[k]);
        b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
        b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
      }
      boxes_.push_back({b.lo - Vec3<double>{pad, pad, pad}, b.hi + Vec3<double>{pad, pad, pad}});
    }
  }

  Truth truth(const Ray<T>& ray) const {
    Truth best;
    const Vec3<double> o = raykit::convert<double>(ray.origin), d = raykit::convert<double>(ray.dir);
    for (std::uint32_t i = 0; i < mesh_.triangles.size(); ++i) {
      if (!raykit_test::may_meet(o, d, boxes_[i]) || !raykit::oracle::intersect(ray, triangle_of(mesh_, i)).hit) continue;
      if (!best.hit || raykit::oracle::compare_hit_parameters(ray, triangle_of(mesh_, i), triangle_of(mesh_, best.primitive)) < 0) {
        best = {true, i};
      }
    }
    return best;
  }

  // Right: the same hit/miss, and a triangle at exactly the truth's t (the truth itself, or one
  // tied with it). A rounding tie: a triangle the ray meets whose exact t is larger but whose
  // t rounds to the truth's (the header's rule picks by rounded t, then by index).
  enum class Verdict { right, rounding_tie, wrong };
  Verdict judge(const Ray<T>& ray, const Truth& truth, const std::optional<SceneHit<T>>& hit) const {
    if (hit.has_value() != truth.hit) return Verdict::wrong;
    if (!hit || hit->primitive == truth.primitive) return Verdict::right;
    const raykit::Triangle<T> chosen = triangle_of(mesh_, hit->primitive), nearest = triangle_of(mesh_, truth.primitive);
    if (!raykit::oracle::intersect(ray, chosen).hit) return Verdict::wrong;
    const int order = raykit::oracle::compare_hit_parameters(ray, chosen, nearest);
    if (order == 0) return Verdict::right;
    if (order > 0 && hit->t == raykit::oracle::intersect(ray, nearest).t) return Verdict::rounding_tie;
    return Verdict::wrong;
  }

 private:
  const TriangleMesh<T>& mesh_;
  std::vector<raykit_test::Box> boxes_;
};

struct KernelTally {
  std::size_t differ = 0;         // rays where the kernel's closest hit differs from exact's
  std::size_t kernel_right = 0;   // ... and the oracle sides with the kernel
  std::size_t exact_right = 0;    // ... with exact
  std::size_t both_wrong = 0;
  std::size_t rounding_ties = 0;  // arbitrated rays where the kernel's answer is a rounding tie
};

template <class T>
bool same_answer(const std::optional<SceneHit<T>>& a, const std::optional<SceneHit<T>>& b) {
  return a.has_value() == b.has_value() && (!a || a->primitive == b->primitive);
}

template <class T>
void primary_rays(const std::string& name, const TriangleMesh<T>& mesh) {
  const std::string precision = raykit_test::precision_name<T>();
  INFO(name << ", " << precision);
  const std::size_t pixels = camera_side() * camera_side();
  const std::vector<Ray<T>> rays = camera_rays(mesh, camera_side(), raykit_test::family_id("scene-mesh/" + name + "/" + precision));
  const raykit::RayBatch<T> batch{rays.data(), rays.size()};
  std::vector<std::vector<std::optional<SceneHit<T>>>> answers;
  for (const Kernel kernel : kernels) {
    Scene<T> scene(kernel);
    scene.add(mesh);
    scene.commit();
    answers.push_back(scene.intersect(batch));
  }
  const Arbiter<T> arbiter(mesh);
  std::vector<KernelTally> tallies(std::size(kernels));
  std::size_t arbitrated = 0, sampled = 0, exact_hits = 0, pixel_hits = 0, exact_wrong = 0, exact_rounding_ties = 0;
  std::vector<std::string> examples;
  const std::size_t sample_every = std::max<std::size_t>(1, rays.size() / 64);
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const auto& exact = answers[0][r];
    exact_hits += exact.has_value();
    pixel_hits += r < pixels && exact.has_value();
    bool differs = false;
    for (std::size_t k = 1; k < std::size(kernels); ++k) differs = differs || !same_answer(answers[k][r], exact);
    const bool sample = r % sample_every == sample_every / 2;
    if (!differs && !sample) continue;
    ++arbitrated;
    sampled += !differs;
    const Truth truth = arbiter.truth(rays[r]);
    const auto exact_verdict = arbiter.judge(rays[r], truth, exact);
    exact_wrong += exact_verdict == Arbiter<T>::Verdict::wrong;
    exact_rounding_ties += exact_verdict == Arbiter<T>::Verdict::rounding_tie;
    if (exact_verdict == Arbiter<T>::Verdict::wrong && examples.size() < 8) {
      examples.push_back("ray " + std::to_string(r) + " " + hex(rays[r]) + ": exact " +
                         (exact ? "triangle " + std::to_string(exact->primitive) : "miss") + ", oracle " +
                         (truth.hit ? "triangle " + std::to_string(truth.primitive) : "miss"));
    }
    for (std::size_t k = 1; k < std::size(kernels); ++k) {
      const auto verdict = arbiter.judge(rays[r], truth, answers[k][r]);
      KernelTally& tally = tallies[k];
      tally.rounding_ties += verdict == Arbiter<T>::Verdict::rounding_tie;
      if (same_answer(answers[k][r], exact)) continue;
      ++tally.differ;
      const bool kernel_right = verdict != Arbiter<T>::Verdict::wrong;
      const bool exact_is_right = exact_verdict != Arbiter<T>::Verdict::wrong;
      tally.kernel_right += kernel_right && !exact_is_right;
      tally.exact_right += exact_is_right && !kernel_right;
      tally.both_wrong += !kernel_right && !exact_is_right;
      // both right: a tie at exactly equal t (the header's rule and the owner differ)
    }
  }
  std::ostringstream table;
  table << "[mesh] " << name << " (" << precision << ", " << mesh.triangles.size() << " triangles): "
        << pixels << " primary rays (" << pixel_hits << " hit) and " << rays.size() - pixels
        << " aimed at vertices and edges from the eye, " << exact_hits << " hit (exact); " << arbitrated
        << " arbitrated by the oracle (" << sampled << " sampled where all kernels agree)\n"
        << "  kernel           differ  kernel right  exact right  both wrong  ties\n";
  for (std::size_t k = 1; k < std::size(kernels); ++k) {
    const KernelTally& t = tallies[k];
    table << "  " << std::left << std::setw(16) << kernel_name(kernels[k]) << std::right << std::setw(7) << t.differ
          << std::setw(14) << t.kernel_right << std::setw(13) << t.exact_right << std::setw(12) << t.both_wrong
          << std::setw(6) << t.rounding_ties << "\n";
  }
  table << "  exact: wrong on " << exact_wrong << " of " << arbitrated << " arbitrated rays (asserted 0), "
        << exact_rounding_ties << " rounding ties (asserted 0). differ: closest triangle or hit/miss not exact's; "
           "kernel right / exact right: only that one right (the rest of differ: both right, at "
           "exactly equal t); ties: a triangle whose exact t is larger than the nearest's but "
           "rounds to the same t (the fast kernels order hits by rounded t; exact orders them exactly)";
  WARN(table.str());
  for (const std::string& example : examples) UNSCOPED_INFO(example);
  CHECK(exact_wrong == 0);
  CHECK(exact_rounding_ties == 0);
  CHECK(sampled > 0);
  CHECK(pixel_hits * 8 > pixels);  // the camera sees the mesh
}

// ---- watertightness through the scene --------------------------------------------------------

struct Escapes {
  std::size_t escapes = 0;        // rays from inside with no hit
  std::size_t parity_errors = 0;  // exact_half_open only
};

template <class T>
void watertight_end_to_end(const std::string& name, const TriangleMesh<double>& loaded) {
  const std::string precision = raykit_test::precision_name<T>();
  INFO(name << ", " << precision);
  raykit_test::SourceMesh source{name, loaded.positions, loaded.triangles};
  REQUIRE(raykit_test::closedness_problem(source.triangles).empty());
  const raykit_test::TestMesh<T> snapped = raykit_test::snapped<T>(source);
  TriangleMesh<T> mesh;
  mesh.positions = snapped.vertices;
  mesh.triangles = snapped.triangles;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    INFO("triangle " << i);
    REQUIRE_FALSE(raykit::has_zero_area(triangle_of(mesh, static_cast<std::uint32_t>(i))));
  }

  const std::size_t ray_count = watertight_rays(), rays_per_origin = 50;
  const std::size_t origin_count = std::max<std::size_t>(1, (ray_count + rays_per_origin - 1) / rays_per_origin);
  const std::uint64_t stream = raykit_test::family_id("scene-watertight/" + name + "/" + precision);
  const std::vector<raykit_test::Origin> starts =
      raykit_test::origins(snapped, false, origin_count * 6 / 10, origin_count - origin_count * 6 / 10, stream);
  REQUIRE(starts.size() == origin_count);

  // four in five rays aimed exactly at a surface point, the rest in a random direction
  std::vector<Ray<T>> rays;
  std::vector<bool> inside, aimed;
  std::size_t edge_targets = 0, vertex_targets = 0, interior_targets = 0;
  for (std::size_t index = 0; index < ray_count; ++index) {
    const raykit_test::Origin& start = starts[index / rays_per_origin];
    Random random(raykit_test::oracle_seed(), stream + 1, index);
    const Vec3<T> origin = raykit::convert<T>(start.point);
    Ray<T> ray{origin, {0, 0, 0}};
    if (index % 5 != 4) {
      const raykit_test::SurfaceTarget<T> target = raykit_test::aim_at_surface(snapped, random);
      ray.dir = target.point - origin;
      REQUIRE(ray.origin + ray.dir == target.point);  // exact by the grids (closed_meshes.hpp)
      edge_targets += target.kind == raykit_test::TargetKind::edge;
      vertex_targets += target.kind == raykit_test::TargetKind::vertex;
      interior_targets += target.kind == raykit_test::TargetKind::interior;
    } else {
      do {
        ray.dir = {static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1))};
      } while (raykit::is_zero(ray.dir));
    }
    if (raykit::is_zero(ray.dir)) continue;
    rays.push_back(ray);
    inside.push_back(start.inside);
    aimed.push_back(index % 5 != 4);
  }
  const raykit::RayBatch<T> batch{rays.data(), rays.size()};
  std::vector<std::string> examples;
  const auto example = [&](std::size_t i, const std::string& what) {
    if (examples.size() < 8) examples.push_back(hex(rays[i]) + (inside[i] ? " (from inside): " : " (from outside): ") + what);
  };
  std::array<Escapes, 4> counts{};
  const Kernel decided[] = {Kernel::moller_trumbore, Kernel::watertight, Kernel::exact, Kernel::exact_half_open};
  std::size_t inside_rays = 0, exact_misses_aimed = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    Scene<T> scene(decided[k]);
    scene.add(mesh);
    scene.commit();
    const auto closest = scene.intersect(batch);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (inside[i] && !closest[i]) {
        ++counts[k].escapes;
        if (decided[k] == Kernel::watertight || decided[k] == Kernel::exact) example(i, std::string(kernel_name(decided[k])) + " escapes");
      }
      if (decided[k] == Kernel::exact && aimed[i] && !closest[i]) {
        ++exact_misses_aimed;
        example(i, "exact misses the surface point it aims at");
      }
    }
    if (decided[k] != Kernel::exact_half_open) continue;
    const auto all = scene.all_hits(batch);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      inside_rays += inside[i];
      if (all[i].size() % 2 != (inside[i] ? 1u : 0u)) {
        ++counts[k].parity_errors;
        example(i, "exact_half_open crosses " + std::to_string(all[i].size()) + " times");
      }
    }
  }
  std::ostringstream table;
  table << "[mesh][watertight] " << name << " through raykit::Scene (" << precision << ", " << mesh.triangles.size()
        << " triangles, seed " << raykit_test::oracle_seed() << "): " << rays.size() << " rays (" << inside_rays
        << " from inside), " << edge_targets << " at edge points, " << vertex_targets << " at vertices, "
        << interior_targets << " at interior points, the rest in random directions\n"
        << "  kernel            escapes from inside   parity errors\n";
  for (std::size_t k = 0; k < 4; ++k) {
    table << "  " << std::left << std::setw(18) << kernel_name(decided[k]) << std::right << std::setw(19)
          << counts[k].escapes << std::setw(16) << (decided[k] == Kernel::exact_half_open ? std::to_string(counts[k].parity_errors) : "-")
          << "\n";
  }
  table << "  asserted: no escapes with watertight and exact, exact hits every aimed ray, exact_half_open parity";
  WARN(table.str());
  for (const std::string& e : examples) UNSCOPED_INFO(e);
  CHECK(counts[1].escapes == 0);
  CHECK(counts[2].escapes == 0);
  CHECK(exact_misses_aimed == 0);
  CHECK(counts[3].parity_errors == 0);
  CHECK(inside_rays > 0);
}

const char* const closed_meshes[] = {"eight.off", "anchor.off", "joint.off"};

// Scene::closest_point against CGAL's exact point-triangle distances (raykit::oracle::distance,
// correctly rounded): the distance is within 1 ulp of the exact distance to the nearest triangle
// and the triangle returned is within 1 ulp of it too. The oracle is asked about every triangle
// (`every_triangle`) or about those whose raykit distance is within 2^-20 (relative) of the
// answer: the routine is within 1 ulp of the exact distance (its contract, tested against the
// oracle in tests/triangle/closest_point_test.cpp), so the others are farther. Points: half near
// the vertices (1e-3 of the box's diagonal), half uniform in the box padded by a tenth.
template <class T>
void closest_points_against_cgal(const std::string& name, const TriangleMesh<T>& mesh, std::size_t count,
                                 bool every_triangle) {
  Scene<T> scene(Kernel::exact);
  scene.add(mesh);
  scene.commit();
  Vec3<double> low{1e300, 1e300, 1e300}, high{-1e300, -1e300, -1e300};
  for (const auto& v : mesh.positions) {
    low = {std::min(low.x, double(v.x)), std::min(low.y, double(v.y)), std::min(low.z, double(v.z))};
    high = {std::max(high.x, double(v.x)), std::max(high.y, double(v.y)), std::max(high.z, double(v.z))};
  }
  const Vec3<double> extent = high - low;
  const double diagonal = raykit::length(extent);
  Random random(raykit_test::oracle_seed(), raykit_test::family_id("scene closest_point/" + name), 0);
  std::size_t correctly_rounded = 0;
  double worst = 0;
  for (std::size_t k = 0; k < count; ++k) {
    Vec3<double> p;
    if (k % 2 == 0) {
      const auto& v = mesh.positions[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(mesh.positions.size()) - 1))];
      p = raykit::convert<double>(v) +
          Vec3<double>{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)} * (1e-3 * diagonal);
    } else {
      p = low - extent * 0.1 + Vec3<double>{random.uniform(0, 1.2) * extent.x, random.uniform(0, 1.2) * extent.y,
                                            random.uniform(0, 1.2) * extent.z};
    }
    const Vec3<T> point = raykit::convert<T>(p);
    INFO(name << " point " << hex(point.x) << " " << hex(point.y) << " " << hex(point.z));
    const auto closest = scene.closest_point(point);
    REQUIRE(closest.has_value());
    T nearest = std::numeric_limits<T>::infinity();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const raykit::Triangle<T> triangle{mesh.positions[mesh.triangles[i][0]], mesh.positions[mesh.triangles[i][1]],
                                         mesh.positions[mesh.triangles[i][2]]};
      if (!every_triangle &&
          raykit::closest_point(point, triangle)->distance > closest->distance * (1 + 0x1p-20) + std::numeric_limits<T>::denorm_min()) {
        continue;
      }
      nearest = std::min(nearest, raykit::oracle::distance(point, triangle));
    }
    const auto& returned = mesh.triangles[closest->primitive];
    const T returned_exact = raykit::oracle::distance(
        point, raykit::Triangle<T>{mesh.positions[returned[0]], mesh.positions[returned[1]], mesh.positions[returned[2]]});
    const double error = raykit_test::ulp_error(closest->distance, nearest);
    INFO("distance " << hex(closest->distance) << ", CGAL's nearest " << hex(nearest) << ", the returned triangle's "
                     << hex(returned_exact));
    CHECK(error <= 1);
    CHECK(raykit_test::ulp_error(returned_exact, nearest) <= 1);
    correctly_rounded += error == 0;
    worst = std::max(worst, error);
  }
  WARN("[mesh] closest_point " << name << " (" << raykit_test::precision_name<T>() << "): " << count
                               << " points against CGAL, correctly rounded " << correctly_rounded << ", worst " << worst
                               << " ulp");
}

}  // namespace

TEMPLATE_TEST_CASE("scene: closest points on real meshes and soups against CGAL's exact distances", "[mesh]", float,
                   double) {
  using T = TestType;
  // 40, 50 and 50 points at the default RAYKIT_ORACLE_CASES (100000), a fifth under the
  // sanitizers (20000, tools/test.sh)
  const auto points = [](std::size_t full) {
    return std::max<std::size_t>(4, full * raykit_test::oracle_cases() / 100000);
  };
  const std::string bunny = cached("glmark2", "bunny.obj", "tools/fetch-bench-data.sh");
  if (!bunny.empty()) closest_points_against_cgal<T>("bunny", raykit::load_mesh<T>(bunny), points(40), false);
  const std::string eight = cached("cgal-demo", "eight.off", "tools/fetch-test-data.sh");
  if (!eight.empty()) closest_points_against_cgal<T>("eight.off", raykit::load_mesh<T>(eight), points(50), true);
  // A soup: 300 random triangles in the unit cube, each with its own vertices.
  Random random(raykit_test::oracle_seed(), raykit_test::family_id("scene closest_point/soup"), 0);
  TriangleMesh<T> soup;
  for (std::uint32_t i = 0; i < 300; ++i) {
    for (int k = 0; k < 3; ++k) {
      soup.positions.push_back(raykit::convert<T>(Vec3<double>{random.unit(), random.unit(), random.unit()}));
    }
    soup.triangles.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  closest_points_against_cgal<T>("random soup", soup, points(50), true);
}

TEMPLATE_TEST_CASE("scene: primary rays on real meshes, arbitrated by the oracle", "[mesh]", float, double) {
  using T = TestType;
  const std::string bunny = cached("glmark2", "bunny.obj", "tools/fetch-bench-data.sh");
  if (!bunny.empty()) primary_rays<T>("bunny", raykit::load_mesh<T>(bunny));
  for (const char* name : closed_meshes) {
    const std::string path = cached("cgal-demo", name, "tools/fetch-test-data.sh");
    if (!path.empty()) primary_rays<T>(name, raykit::load_mesh<T>(path));
  }
}

TEMPLATE_TEST_CASE("scene: closed real meshes are watertight through the scene", "[mesh][watertight]", float, double) {
  for (const char* name : closed_meshes) {
    const std::string path = cached("cgal-demo", name, "tools/fetch-test-data.sh");
    if (!path.empty()) watertight_end_to_end<TestType>(name, raykit::load_mesh<double>(path));
  }
}
