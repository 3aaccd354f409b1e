// [watertight]: closed meshes (generated icospheres and UV spheres with randomly perturbed radii,
// as pbrt-v3's watertight test builds them, and real closed meshes from Debian's libcgal-demo
// data, fetched by tools/fetch-test-data.sh), shot with rays from interior and exterior points
// aimed exactly at shared edges (a + s (b - a), s dyadic), at vertices and at triangle
// interiors, every triangle tested (the scene's BVH arrives with issue "scene"; a padded
// bounding-box test skips the triangles a ray cannot meet).
//
// Asserted, per ray:
//   - from an interior point, watertight and exact hit at least one triangle (no leaks);
//   - exact hits at least one triangle for every ray (its target lies on the surface);
//   - exact_half_open crosses an odd number of times from an interior point and an even
//     number from an exterior point, and its hits are a subset of exact's.
// Inside or outside is the oracle's verdict (lib/oracle, CGAL): the parity of the exact hits
// along a generic ray from the point whose every hit is a proper crossing of a triangle's
// interior. Reported (a table, not asserted): moller_trumbore's leaks and parity errors.
//
// Exactness: the meshes, origins and targets of tests/support/closed_meshes.hpp are built so
// that every target and every direction target - origin is exact in T (verified here with GMP
// rationals for each ray).
//
// Knobs: RAYKIT_WATERTIGHT_RAYS (rays per mesh and precision, default 100000),
// RAYKIT_ORACLE_SEED (default 20240611), RAYKIT_TEST_DATA (the cache of the real meshes).
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "raykit/oracle.hpp"
#include "raykit/raykit.hpp"
#include "support/closed_meshes.hpp"
#include "support/hexfloat.hpp"
#include "support/mesh_origins.hpp"
#include "support/off_reader.hpp"
#include "support/test_data.hpp"
#include "support/oracle_suite.hpp"

using raykit::Ray;
using raykit::Triangle;
using raykit::Vec3;
using raykit_test::hex;
using raykit_test::Origin;
using raykit_test::SourceMesh;
using raykit_test::TestMesh;
using raykit_test::candidates;
using raykit_test::icosphere;
using raykit_test::origins;
using raykit_test::perturbed_uv_sphere;
using raykit_test::snapped;
using raykit_test::Random;

namespace {

std::size_t rays_per_mesh() {
  static const std::size_t rays =
      static_cast<std::size_t>(raykit_test::environment_number("RAYKIT_WATERTIGHT_RAYS", 100000));
  return rays;
}

mpq_class exact(double x) { return mpq_class(x); }
bool zero_area(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c) {
  const mpq_class ux = exact(b.x) - exact(a.x), uy = exact(b.y) - exact(a.y), uz = exact(b.z) - exact(a.z);
  const mpq_class vx = exact(c.x) - exact(a.x), vy = exact(c.y) - exact(a.y), vz = exact(c.z) - exact(a.z);
  return uy * vz - uz * vy == 0 && uz * vx - ux * vz == 0 && ux * vy - uy * vx == 0;
}

struct Counts {
  std::size_t leaks_inside = 0;  // rays from an interior point with no hit
  std::size_t parity_errors = 0;
};

template <class T>
void run_mesh(const SourceMesh& source, bool sphere_like) {
  const std::string precision = raykit_test::precision_name<T>();
  INFO("mesh " << source.name << ", " << precision);
  REQUIRE(raykit_test::closedness_problem(source.triangles).empty());
  const TestMesh<T> mesh = snapped<T>(source);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle<T> t = mesh.triangle(i);
    INFO("triangle " << i << " " << hex(t));
    REQUIRE_FALSE(zero_area(raykit::convert<double>(t.a), raykit::convert<double>(t.b), raykit::convert<double>(t.c)));
  }

  const std::size_t ray_count = rays_per_mesh();
  const std::size_t rays_per_origin = 50;
  const std::size_t origin_count = std::max<std::size_t>(1, (ray_count + rays_per_origin - 1) / rays_per_origin);
  const std::uint64_t stream = raykit_test::family_id("watertight/" + source.name + "/" + precision);
  const std::vector<Origin> starts =
      origins(mesh, sphere_like, origin_count * 6 / 10, origin_count - origin_count * 6 / 10, stream);
  REQUIRE(starts.size() == origin_count);

  std::size_t failures = 0, edge_targets = 0, vertex_targets = 0, interior_targets = 0;
  std::vector<std::string> examples;
  Counts moller, water, exact_counts, half_open;
  std::size_t inside_rays = 0;
  for (std::size_t index = 0; index < ray_count; ++index) {
    const Origin& start = starts[index / rays_per_origin];
    Random random(raykit_test::oracle_seed(), stream + 1, index);
    // the target: a point exactly on an edge, a vertex, or a point inside a triangle
    const raykit_test::SurfaceTarget<T> aimed = raykit_test::aim_at_surface(mesh, random);
    const Vec3<T>& p = aimed.p;
    const Vec3<T>& q = aimed.q;
    const Vec3<T>& r = aimed.r;
    const Vec3<T>& target = aimed.point;
    const mpq_class s_exact = exact(aimed.s), w_exact = exact(aimed.w);
    edge_targets += aimed.kind == raykit_test::TargetKind::edge;
    vertex_targets += aimed.kind == raykit_test::TargetKind::vertex;
    interior_targets += aimed.kind == raykit_test::TargetKind::interior;
    Ray<T> ray;
    ray.origin = raykit::convert<T>(start.point);
    ray.dir = target - ray.origin;
    const auto where = [&] {
      return "mesh \"" + source.name + "\", " + precision + ", RAYKIT_ORACLE_SEED=" +
             std::to_string(raykit_test::oracle_seed()) + ", ray " + std::to_string(index) +
             (start.inside ? " (from inside)" : " (from outside)") + ": " + hex(ray);
    };
    // The construction is exact: target = p + s (q - p) + w (r - p), origin + dir = target.
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const mpq_class exact_target =
          exact(p[axis]) + s_exact * (exact(q[axis]) - exact(p[axis])) + w_exact * (exact(r[axis]) - exact(p[axis]));
      if (exact(target[axis]) != exact_target || exact(ray.origin[axis]) + exact(ray.dir[axis]) != exact_target) {
        FAIL(where() << ": the target or the direction was rounded (a bug of this test's grids)");
      }
    }
    if (raykit::is_zero(ray.dir)) continue;  // the origin is a vertex: cannot happen off-surface

    // Every triangle the padded boxes allow; for the first rays, all triangles, to check that
    // the boxes never hide a hit.
    const bool filter = index >= 300;
    int n_moller = 0, n_water = 0, n_exact = 0, n_half = 0;
    bool subset = true;
    for (const std::size_t i : candidates(mesh, ray, filter)) {
      const Triangle<T> tri = mesh.triangle(i);
      n_moller += raykit::intersect(ray, tri, raykit::moller_trumbore).has_value();
      n_water += raykit::intersect(ray, tri, raykit::watertight).has_value();
      const bool e_hit = raykit::intersect(ray, tri, raykit::exact).has_value();
      const bool h_hit = raykit::intersect(ray, tri, raykit::exact_half_open).has_value();
      n_exact += e_hit;
      n_half += h_hit;
      if (h_hit && !e_hit) subset = false;
    }
    if (!filter) {
      // the same counts with the boxes
      int filtered_water = 0, filtered_exact = 0, filtered_half = 0;
      for (const std::size_t i : candidates(mesh, ray, true)) {
        const Triangle<T> tri = mesh.triangle(i);
        filtered_water += raykit::intersect(ray, tri, raykit::watertight).has_value();
        filtered_exact += raykit::intersect(ray, tri, raykit::exact).has_value();
        filtered_half += raykit::intersect(ray, tri, raykit::exact_half_open).has_value();
      }
      if (filtered_water != n_water || filtered_exact != n_exact || filtered_half != n_half) {
        FAIL(where() << ": the bounding boxes hid a hit (a bug of this test)");
      }
    }
    const int truth = start.inside ? 1 : 0;
    inside_rays += start.inside;
    if (start.inside) {
      moller.leaks_inside += n_moller == 0;
      water.leaks_inside += n_water == 0;
      exact_counts.leaks_inside += n_exact == 0;
      half_open.leaks_inside += n_half == 0;
    }
    moller.parity_errors += n_moller % 2 != truth;
    water.parity_errors += n_water % 2 != truth;
    exact_counts.parity_errors += n_exact % 2 != truth;
    half_open.parity_errors += n_half % 2 != truth;

    std::string problem;
    if (start.inside && n_water == 0) problem += " watertight leaks (no hit from inside);";
    if (start.inside && n_exact == 0) problem += " exact leaks (no hit from inside);";
    if (n_exact == 0) problem += " exact misses the surface point it aims at;";
    if (n_half % 2 != truth) problem += " exact_half_open parity " + std::to_string(n_half) + " hits;";
    if (!subset) problem += " an exact_half_open hit that exact misses;";
    if (!problem.empty()) {
      ++failures;
      if (examples.size() < 8) {
        std::ostringstream text;
        text << where() << ":" << problem << " hits: moller_trumbore " << n_moller << ", watertight " << n_water
             << ", exact " << n_exact << ", exact_half_open " << n_half;
        examples.push_back(text.str());
      }
    }
  }

  std::ostringstream table;
  table << "[watertight] " << source.name << " (" << precision << ", " << mesh.triangles.size()
        << " triangles, seed " << raykit_test::oracle_seed() << ")\n"
        << "  " << ray_count << " rays (" << inside_rays << " from inside) at " << edge_targets << " edge points, "
        << vertex_targets << " vertices, " << interior_targets << " interior points\n"
        << "  method            leaks from inside   parity errors\n";
  const auto row = [&](const char* name, const Counts& c) {
    table << "  " << std::left << std::setw(18) << name << std::right << std::setw(17) << c.leaks_inside
          << std::setw(16) << c.parity_errors << "\n";
  };
  row("moller_trumbore", moller);
  row("watertight", water);
  row("exact", exact_counts);
  row("exact_half_open *", half_open);
  table << "  * parity asserted; watertight and exact leaks asserted (0)";
  WARN(table.str());
  for (const std::string& example : examples) UNSCOPED_INFO(example);
  CHECK(failures == 0);
}

}  // namespace

TEMPLATE_TEST_CASE("watertight: icosphere", "[watertight]", float, double) {
  run_mesh<TestType>(icosphere(3), true);
}

TEMPLATE_TEST_CASE("watertight: UV sphere with perturbed radii", "[watertight]", float, double) {
  run_mesh<TestType>(perturbed_uv_sphere(16, 32, raykit_test::oracle_seed()), true);
}

TEMPLATE_TEST_CASE("watertight: real meshes from libcgal-demo", "[watertight][mesh]", float, double) {
  const std::string directory = raykit_test::test_data_directory("cgal-demo");
  for (const char* name : {"eight.off", "anchor.off"}) {
    const std::string path = directory + "/" + name;
    std::ifstream probe(path);
    if (!probe) {
      WARN("*** SKIPPED: " << path << " is missing. The real-mesh [watertight] cases need the CGAL demo "
           "data: run tools/fetch-test-data.sh (ctest runs it as watertight.fetch_test_data) or set "
           "RAYKIT_TEST_DATA. The generated meshes were tested. ***");
      continue;
    }
    const raykit_test::OffMesh off = raykit_test::read_off(path);
    SourceMesh source{std::string("libcgal-demo ") + name, {}, off.triangles};
    for (const auto& v : off.vertices) source.vertices.push_back({v[0], v[1], v[2]});
    INFO(path);
    REQUIRE(raykit_test::closedness_problem(source.triangles) == "");
    run_mesh<TestType>(source, false);
  }
}

TEST_CASE("watertight: the OFF reader is strict", "[watertight]") {
  const std::string directory = std::string(std::getenv("TMPDIR") != nullptr ? std::getenv("TMPDIR") : "/tmp");
  const auto read_text = [&](const std::string& text) {
    const std::string path = directory + "/raykit_off_reader_test_" + std::to_string(text.size()) + ".off";
    {
      std::ofstream out(path);
      out << text;
    }
    const auto cleanup = [&] { std::remove(path.c_str()); };
    try {
      raykit_test::OffMesh mesh = raykit_test::read_off(path);
      cleanup();
      return std::string("ok ") + std::to_string(mesh.vertices.size()) + " " + std::to_string(mesh.triangles.size());
    } catch (const std::runtime_error& error) {
      cleanup();
      return std::string(error.what());
    }
  };
  const std::string tetrahedron = "OFF\n# a comment\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  CHECK(read_text(tetrahedron) == "ok 4 4");
  CHECK(read_text("OF\n4 4 0\n").find("expected the header") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2 3\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .find("only triangles") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 x\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .find(":5: vertex: not a number") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 9\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .find("out of range") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .find("expected 4 numbers") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n").find("file ends") !=
        std::string::npos);
  CHECK(read_text(tetrahedron + "1 2 3\n").find("after the last face") != std::string::npos);
  CHECK(read_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 nan\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .find("not finite") != std::string::npos);
  // closedness: the tetrahedron is closed; without a face it has a boundary; a flipped face
  // breaks the orientation
  CHECK(raykit_test::closedness_problem({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}).empty());
  CHECK(raykit_test::closedness_problem({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}}).find("boundary") != std::string::npos);
  CHECK(raykit_test::closedness_problem({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}}).find("twice") !=
        std::string::npos);
}
