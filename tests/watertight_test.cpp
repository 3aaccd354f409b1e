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
// Exactness: the mesh vertices are snapped to a grid of 2^-14 (float) or 2^-36 (double) times
// the mesh's power-of-two size, origins lie on that grid, and edge points use s with 6 (float)
// or 12 (double) bits, so every target and every direction target - origin is exact in T
// (verified with GMP rationals for each ray). Snapping keeps the connectivity, hence closedness.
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
#include "support/hexfloat.hpp"
#include "support/off_reader.hpp"
#include "support/test_data.hpp"
#include "support/oracle_suite.hpp"

using raykit::Ray;
using raykit::Triangle;
using raykit::Vec3;
using raykit_test::hex;
using raykit_test::Random;

namespace {

template <class T>
struct Snap;
template <>
struct Snap<float> {
  static constexpr int grid_bits = 14;
  static constexpr int lerp_bits = 6;
};
template <>
struct Snap<double> {
  static constexpr int grid_bits = 36;
  static constexpr int lerp_bits = 12;
};

std::size_t rays_per_mesh() {
  static const std::size_t rays =
      static_cast<std::size_t>(raykit_test::environment_number("RAYKIT_WATERTIGHT_RAYS", 100000));
  return rays;
}

struct SourceMesh {
  std::string name;
  std::vector<Vec3<double>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// ---- generated meshes -----------------------------------------------------------------------

SourceMesh icosphere(int subdivisions) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  SourceMesh mesh{"icosphere (" + std::to_string(subdivisions) + " subdivisions)", {}, {}};
  mesh.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::vector<std::array<std::uint32_t, 3>> finer;
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>> midpoints;
    const auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      for (const auto& [k, index] : midpoints) {
        if (k == key) return index;
      }
      const Vec3<double> m = (mesh.vertices[i] + mesh.vertices[j]) * 0.5;
      mesh.vertices.push_back(m);
      const auto index = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
      midpoints.push_back({key, index});
      return index;
    };
    for (const auto& t : mesh.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = finer;
  }
  for (Vec3<double>& v : mesh.vertices) v = raykit::normalize(v);
  return mesh;
}

// pbrt-v3's watertight test: a sphere whose vertex radii are perturbed at random. Rings of
// constant latitude between two poles, fans at the poles.
SourceMesh perturbed_uv_sphere(int rings, int segments, std::uint64_t seed) {
  SourceMesh mesh{"UV sphere, perturbed radii (" + std::to_string(rings) + "x" + std::to_string(segments) + ")",
                  {},
                  {}};
  Random random(seed);
  const double pi = 3.14159265358979323846;
  const auto radius = [&] { return random.uniform(0.7, 1.0); };
  mesh.vertices.push_back({0, 0, radius()});
  for (int i = 1; i < rings; ++i) {
    const double theta = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * pi * j / segments;
      const double r = radius();
      mesh.vertices.push_back({r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                               r * std::cos(theta)});
    }
  }
  mesh.vertices.push_back({0, 0, -radius()});
  const auto ring_vertex = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments));
  };
  const auto south = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring_vertex(1, j), ring_vertex(1, j + 1)});
    mesh.triangles.push_back({south, ring_vertex(rings - 1, j + 1), ring_vertex(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i + 1, j), ring_vertex(i + 1, j + 1)});
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i + 1, j + 1), ring_vertex(i, j + 1)});
    }
  }
  return mesh;
}

// ---- the mesh in T, snapped ------------------------------------------------------------------

struct Box {
  Vec3<double> lo, hi;
};

template <class T>
struct TestMesh {
  std::string name;
  std::vector<Vec3<T>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Box> boxes;  // per triangle, padded
  Box bounds;
  int exponent = 0;  // every |coordinate| < 2^exponent
  double step = 0;   // the grid: 2^(exponent - grid_bits)

  Triangle<T> triangle(std::size_t i) const {
    return {vertices[triangles[i][0]], vertices[triangles[i][1]], vertices[triangles[i][2]]};
  }
};

mpq_class exact(double x) { return mpq_class(x); }
bool zero_area(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c) {
  const mpq_class ux = exact(b.x) - exact(a.x), uy = exact(b.y) - exact(a.y), uz = exact(b.z) - exact(a.z);
  const mpq_class vx = exact(c.x) - exact(a.x), vy = exact(c.y) - exact(a.y), vz = exact(c.z) - exact(a.z);
  return uy * vz - uz * vy == 0 && uz * vx - ux * vz == 0 && ux * vy - uy * vx == 0;
}

template <class T>
TestMesh<T> snapped(const SourceMesh& source) {
  TestMesh<T> mesh;
  mesh.name = source.name;
  mesh.triangles = source.triangles;
  double largest = 0;
  for (const Vec3<double>& v : source.vertices) {
    largest = std::max({largest, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  }
  // room for origins 10% outside the bounding box
  mesh.exponent = static_cast<int>(std::ceil(std::log2(largest * 1.5)));
  mesh.step = std::ldexp(1.0, mesh.exponent - Snap<T>::grid_bits);
  for (const Vec3<double>& v : source.vertices) {
    mesh.vertices.push_back({static_cast<T>(std::round(v.x / mesh.step) * mesh.step),
                             static_cast<T>(std::round(v.y / mesh.step) * mesh.step),
                             static_cast<T>(std::round(v.z / mesh.step) * mesh.step)});
  }
  const double inf = std::numeric_limits<double>::infinity();
  mesh.bounds = {{inf, inf, inf}, {-inf, -inf, -inf}};
  const double pad = std::ldexp(1.0, mesh.exponent - 12);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    Box box{{inf, inf, inf}, {-inf, -inf, -inf}};
    for (const std::uint32_t k : mesh.triangles[i]) {
      const Vec3<double> p = raykit::convert<double>(mesh.vertices[k]);
      box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z)};
      box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z)};
    }
    mesh.bounds.lo = {std::min(mesh.bounds.lo.x, box.lo.x), std::min(mesh.bounds.lo.y, box.lo.y),
                      std::min(mesh.bounds.lo.z, box.lo.z)};
    mesh.bounds.hi = {std::max(mesh.bounds.hi.x, box.hi.x), std::max(mesh.bounds.hi.y, box.hi.y),
                      std::max(mesh.bounds.hi.z, box.hi.z)};
    box.lo = box.lo - Vec3<double>{pad, pad, pad};
    box.hi = box.hi + Vec3<double>{pad, pad, pad};
    mesh.boxes.push_back(box);
  }
  return mesh;
}

// The ray [0, inf) can meet the box (padded far beyond the rounding of this test).
bool may_meet(const Vec3<double>& o, const Vec3<double>& d, const Box& box) {
  double near = 0, far = std::numeric_limits<double>::infinity();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double lo = box.lo[axis], hi = box.hi[axis], origin = o[axis], direction = d[axis];
    if (direction == 0) {
      if (origin < lo || origin > hi) return false;
      continue;
    }
    double t0 = (lo - origin) / direction, t1 = (hi - origin) / direction;
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

template <class T>
std::vector<std::size_t> candidates(const TestMesh<T>& mesh, const Ray<T>& ray, bool filter = true) {
  std::vector<std::size_t> result;
  const Vec3<double> o = raykit::convert<double>(ray.origin), d = raykit::convert<double>(ray.dir);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (!filter || may_meet(o, d, mesh.boxes[i])) result.push_back(i);
  }
  return result;
}

// Inside (1) or outside (0) by the oracle, or -1 when the point lies on the surface or no
// generic direction was found.
template <class T>
int oracle_parity(const TestMesh<T>& mesh, const Vec3<T>& point, Random& random) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    Vec3<T> dir{static_cast<T>(random.uniform(-1, 1)), static_cast<T>(random.uniform(-1, 1)),
                static_cast<T>(random.uniform(-1, 1))};
    if (raykit::is_zero(dir)) continue;
    Ray<T> ray;
    ray.origin = point;
    ray.dir = dir;
    int hits = 0;
    bool generic = true;
    for (const std::size_t i : candidates(mesh, ray)) {
      const auto answer = raykit::oracle::intersect(ray, mesh.triangle(i));
      if (!answer.hit) continue;
      if (answer.t_at_bound) return -1;  // the point is on the surface
      if (answer.relation != raykit::oracle::Relation::interior) {
        generic = false;
        break;
      }
      ++hits;
    }
    if (generic) return hits % 2;
  }
  return -1;
}

template <class T>
Vec3<T> grid_point(const TestMesh<T>& mesh, const Vec3<double>& p) {
  return {static_cast<T>(std::round(p.x / mesh.step) * mesh.step), static_cast<T>(std::round(p.y / mesh.step) * mesh.step),
          static_cast<T>(std::round(p.z / mesh.step) * mesh.step)};
}

struct Origin {
  Vec3<double> point;  // exactly a T value
  bool inside;
};

// Origins: for the generated spheres (star-shaped about 0, radii >= 0.7) interior points near
// the centre and exterior points beyond the bounding ball; for real meshes random points of the
// enlarged bounding box. Every one classified by the oracle.
template <class T>
std::vector<Origin> origins(const TestMesh<T>& mesh, bool sphere_like, std::size_t inside_wanted,
                            std::size_t outside_wanted, std::uint64_t stream) {
  std::vector<Origin> result;
  std::size_t inside = 0, outside = 0;
  const Vec3<double> center = (mesh.bounds.lo + mesh.bounds.hi) * 0.5;
  const Vec3<double> half = (mesh.bounds.hi - mesh.bounds.lo) * 0.55;
  for (std::uint64_t attempt = 0; attempt < 200000 && (inside < inside_wanted || outside < outside_wanted);
       ++attempt) {
    Random random(raykit_test::oracle_seed(), stream, attempt);
    Vec3<double> p;
    if (sphere_like) {
      const bool want_inside = inside < inside_wanted && (outside >= outside_wanted || random.chance(0.6));
      const double r = want_inside ? random.uniform(0, 0.3) : random.uniform(1.3, 2.5);
      Vec3<double> u{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
      const double length = std::sqrt(raykit::dot(u, u));
      if (length < 1e-3 || length > 1) continue;
      p = u * (r / length);
    } else {
      p = {center.x + half.x * random.uniform(-1, 1), center.y + half.y * random.uniform(-1, 1),
           center.z + half.z * random.uniform(-1, 1)};
    }
    const Vec3<T> point = grid_point(mesh, p);
    const int parity = oracle_parity(mesh, point, random);
    if (parity < 0) continue;
    if (parity == 1 && inside < inside_wanted) {
      result.push_back({raykit::convert<double>(point), true});
      ++inside;
    } else if (parity == 0 && outside < outside_wanted) {
      result.push_back({raykit::convert<double>(point), false});
      ++outside;
    }
  }
  return result;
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
    const std::size_t which = static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(mesh.triangles.size()) - 1));
    const Triangle<T> t = mesh.triangle(which);
    const std::array<Vec3<T>, 3> corner{t.a, t.b, t.c};
    const int e = static_cast<int>(random.integer(0, 2));
    const Vec3<T>& p = corner[e];
    const Vec3<T>& q = corner[(e + 1) % 3];
    const Vec3<T>& r = corner[(e + 2) % 3];
    const int m = Snap<T>::lerp_bits;
    Vec3<T> target;
    const double u = random.unit();
    mpq_class s_exact = 0, w_exact = 0;
    if (u < 0.45) {
      const T s = static_cast<T>(std::ldexp(double(random.integer(1, (std::int64_t(1) << m) - 1)), -m));
      target = p + s * (q - p);
      s_exact = exact(s);
      ++edge_targets;
    } else if (u < 0.85) {
      target = p;
      ++vertex_targets;
    } else {
      const std::int64_t half = std::int64_t(1) << (m / 2);
      const std::int64_t k1 = random.integer(1, half - 2), k2 = random.integer(1, half - 1 - k1);
      const T s = static_cast<T>(std::ldexp(double(k1), -(m / 2))), w = static_cast<T>(std::ldexp(double(k2), -(m / 2)));
      target = p + s * (q - p) + w * (r - p);
      s_exact = exact(s);
      w_exact = exact(w);
      ++interior_targets;
    }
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
