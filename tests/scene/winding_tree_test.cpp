// Tests for lib/scene/src/winding_tree.hpp: the tree's solid-angle sums, with every budget,
// against the oracle's direct sum (the MPFR solid angle of every triangle, lib/oracle), on closed
// and open meshes; that the caps and the expansions replace most of the direct terms; and the
// closedness count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "raykit/oracle.hpp"
#include "raykit/triangle_mesh.hpp"
#include "support/closed_meshes.hpp"
#include "support/oracle_suite.hpp"
#include "winding_tree.hpp"

using raykit::TriangleMesh;
using raykit::Vec3;
using raykit::scene_detail::SolidAngleSum;
using raykit::scene_detail::WindingTree;

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;

template <class T>
TriangleMesh<T> mesh_of(const raykit_test::SourceMesh& source) {
  TriangleMesh<T> mesh;
  for (const Vec3<double>& v : source.vertices) mesh.positions.push_back(raykit::convert<T>(v));
  mesh.triangles = source.triangles;
  return mesh;
}

// The oracle's solid angles summed, and the error of that sum: each angle is rounded to double
// (half an ulp, at most 2^-53 of it), the sum kept in long double.
struct OracleSum {
  long double value = 0, error = 0;
};
template <class T>
OracleSum oracle_sum(const TriangleMesh<T>& mesh, const Vec3<double>& q) {
  OracleSum sum;
  long double magnitude = 0;
  for (const auto& corners : mesh.triangles) {
    const raykit::Triangle<double> tri{raykit::convert<double>(mesh.positions[corners[0]]),
                                       raykit::convert<double>(mesh.positions[corners[1]]),
                                       raykit::convert<double>(mesh.positions[corners[2]])};
    const double angle = raykit::oracle::solid_angle(q, tri);
    sum.value += angle;
    magnitude += std::abs(angle);
  }
  sum.error = magnitude * (0x1p-53L + static_cast<long double>(mesh.triangles.size()) * 0x1p-63L);
  return sum;
}

// Points inside, outside, far away and near the surface (a vertex pushed in or out by a relative
// 2^-k), in double (the tree's query type).
std::vector<Vec3<double>> query_points(const raykit_test::SourceMesh& source, raykit_test::Random& random, int count) {
  std::vector<Vec3<double>> points;
  for (int i = 0; i < count; ++i) {
    const Vec3<double> direction =
        raykit::normalize(Vec3<double>{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)});
    switch (i % 4) {
      case 0: points.push_back(direction * random.uniform(0, 0.8)); break;
      case 1: points.push_back(direction * random.uniform(1.2, 3)); break;
      case 2: points.push_back(direction * random.uniform(10, 1000)); break;
      default: {
        const Vec3<double>& v = source.vertices[static_cast<std::size_t>(random.integer(0, static_cast<std::int64_t>(source.vertices.size()) - 1))];
        const double offset = std::ldexp(random.sign() * 1.0, -static_cast<int>(random.integer(3, 30)));
        points.push_back(v * (1 + offset) + direction * std::abs(offset) * 0.1);
      }
    }
  }
  return points;
}

}  // namespace

TEMPLATE_TEST_CASE("winding tree: every budget stays within its bound of the oracle's direct sum", "[oracle]", float,
                   double) {
  using T = TestType;
  raykit_test::Random random(raykit_test::oracle_seed(), raykit_test::family_id("winding tree"), 0);
  raykit_test::SourceMesh closed = raykit_test::icosphere(4);  // 5120 triangles
  raykit_test::SourceMesh open = closed;
  open.name = "icosphere with holes";
  for (std::size_t i = 0; i < open.triangles.size(); i += 37) open.triangles.erase(open.triangles.begin() + static_cast<std::ptrdiff_t>(i));
  for (const raykit_test::SourceMesh* source : {&closed, &open}) {
    const TriangleMesh<T> mesh = mesh_of<T>(*source);
    const WindingTree<T> tree(mesh);
    // 24 points at the default RAYKIT_ORACLE_CASES (100000), a fifth under the sanitizers
    const auto count = static_cast<int>(std::max<std::size_t>(8, 24 * raykit_test::oracle_cases() / 100000));
    const std::vector<Vec3<double>> points = query_points(*source, random, count);
    for (const Vec3<double>& q : points) {
      const OracleSum exact = oracle_sum(mesh, q);
      for (const double tolerance : {0.0, 1e-6, 1e-3, 0.05}) {
        const double budget = tolerance * 4 * pi / tree.area();
        SolidAngleSum sum;
        tree.accumulate(q, budget, sum);
        INFO(source->name << ", q " << q.x << " " << q.y << " " << q.z << ", tolerance " << tolerance);
        INFO("sum " << static_cast<double>(sum.value()) << ", oracle " << static_cast<double>(exact.value) << ", bound "
                    << sum.error_bound() << ", the oracle's own " << static_cast<double>(exact.error));
        CHECK(std::abs(sum.value() - exact.value) <= sum.error_bound() + exact.error);
        // The bound is the approximations' budget plus rounding (p is never next to an edge here).
        CHECK(sum.error_bound() <= tolerance * 4 * pi + 1e-9);
      }
    }
  }
}

TEMPLATE_TEST_CASE("winding tree: caps and expansions replace most direct terms", "[unit]", float, double) {
  using T = TestType;
  const raykit_test::SourceMesh source = raykit_test::icosphere(5);  // 20480 triangles
  const TriangleMesh<T> closed = mesh_of<T>(source);
  TriangleMesh<T> holed = closed;
  for (std::size_t i = 0; i < holed.triangles.size(); i += 101) holed.triangles.erase(holed.triangles.begin() + static_cast<std::ptrdiff_t>(i));
  for (const TriangleMesh<T>* mesh : {&closed, static_cast<const TriangleMesh<T>*>(&holed)}) {
    const WindingTree<T> tree(*mesh);
    const bool is_closed = mesh == &closed;
    INFO((is_closed ? "closed" : "with holes"));
    CHECK(tree.area() == Approx(4 * pi).epsilon(0.02));
    CHECK(tree.bytes() < mesh->triangles.size() * 64);
    for (const Vec3<double>& q : {Vec3<double>{0.1, 0.2, 0.3}, Vec3<double>{0, 0, 1.01}, Vec3<double>{0.6, 0.5, 0.6},
                                  Vec3<double>{3, 1, 2}, Vec3<double>{30, 10, 20}}) {
      SolidAngleSum exact_terms, approximate_terms;
      tree.accumulate(q, 0, exact_terms);
      tree.accumulate(q, 1e-3 * 4 * pi / tree.area(), approximate_terms);
      INFO("q " << q.x << " " << q.y << " " << q.z);
      if (is_closed) {
        const double expected = raykit::length(q) < 1 ? 4 * pi : 0;
        CHECK(std::abs(exact_terms.value() - expected) <= exact_terms.error_bound());
        CHECK(std::abs(approximate_terms.value() - expected) <= approximate_terms.error_bound());
      }
      CHECK(exact_terms.terms() * 10 < mesh->triangles.size());  // the caps
      CHECK(approximate_terms.terms() <= exact_terms.terms());
      if (raykit::length(q) > 2) {
        // Outside the box: a closed mesh's root is closed (no term), an open one's root cap or,
        // far enough, its expansion.
        if (is_closed) CHECK(exact_terms.terms() == 0);
        if (!is_closed) CHECK(exact_terms.terms() <= 3 * (closed.triangles.size() - mesh->triangles.size()));  // the holes
      }
      if (raykit::length(q) > 20 && !is_closed) CHECK(approximate_terms.terms() == 1);
    }
  }
}

TEMPLATE_TEST_CASE("winding tree: odd_edge_count", "[unit]", float, double) {
  using T = TestType;
  const TriangleMesh<T> sphere = mesh_of<T>(raykit_test::icosphere(1));
  CHECK(raykit::scene_detail::odd_edge_count<T>({&sphere}) == 0);
  TriangleMesh<T> holed = sphere;
  holed.triangles.pop_back();
  CHECK(raykit::scene_detail::odd_edge_count<T>({&holed}) == 3);
  // Two meshes close each other: the hole's triangle alone is a second mesh.
  TriangleMesh<T> lid = sphere;
  lid.triangles = {sphere.triangles.back()};
  CHECK(raykit::scene_detail::odd_edge_count<T>({&holed, &lid}) == 0);
  // A soup (every triangle with its own copies of its vertices) is closed by coordinates.
  TriangleMesh<T> soup;
  for (const auto& corners : sphere.triangles) {
    const auto first = static_cast<std::uint32_t>(soup.positions.size());
    for (const std::uint32_t v : corners) soup.positions.push_back(sphere.positions[v]);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  CHECK(raykit::scene_detail::odd_edge_count<T>({&soup}) == 0);
  // A triangle with a repeated vertex is no part of the surface.
  soup.triangles.push_back({0, 0, 1});
  CHECK(raykit::scene_detail::odd_edge_count<T>({&soup}) == 0);
}
