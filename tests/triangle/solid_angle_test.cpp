// Tests for include/raykit/triangle/solid_angle.hpp: worked examples (an octant, closed
// tetrahedra around and beside a point, the plane of the triangle), non-finite inputs, and the
// families of tests/support/point_triangle_cases.hpp against the oracle's solid angle (MPFR at
// 320 bits from exact differences, lib/oracle). The contract asserted: |value - exact| <=
// error_bound in every case, and the bound is small where the angle is well conditioned.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include "raykit/oracle.hpp"
#include "raykit/triangle/solid_angle.hpp"
#include "support/oracle_suite.hpp"
#include "support/point_triangle_cases.hpp"

using raykit::solid_angle;
using raykit::Triangle;
using raykit::Vec3;

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;

template <class T>
double angle_of(const Vec3<T>& p, const Triangle<T>& tri) {
  const auto result = solid_angle(p, tri);
  REQUIRE(result);
  CHECK(result->error_bound < 1e-12);
  return result->value;
}

}  // namespace

TEMPLATE_TEST_CASE("solid_angle: an octant, its sign, and the triangle's plane", "[unit]", float, double) {
  using T = TestType;
  // From the origin, the triangle (1,0,0) (0,1,0) (0,0,1) covers an eighth of the sphere; its
  // normal (1,1,1) points away from the origin, so the origin is behind it: + 4 pi / 8.
  const Triangle<T> octant{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK(angle_of(Vec3<T>{0, 0, 0}, octant) == Approx(pi / 2).epsilon(1e-15));
  CHECK(angle_of(Vec3<T>{0, 0, 0}, Triangle<T>{octant.a, octant.c, octant.b}) == Approx(-pi / 2).epsilon(1e-15));
  // In the plane x + y + z = 1: exactly zero (outside the triangle, and on it: the principal value).
  for (const Vec3<T>& p : {Vec3<T>{2, 0, -1}, Vec3<T>{T(0.25), T(0.25), T(0.5)}, Vec3<T>{T(0.5), T(0.5), 0}, Vec3<T>{1, 0, 0}}) {
    const auto on_plane = solid_angle(p, octant);
    REQUIRE(on_plane);
    CHECK(on_plane->value == 0);
    CHECK(on_plane->error_bound == 0);
  }
  // A triangle whose vertices are all at p, and a degenerate one, subtend nothing.
  const auto at_p = solid_angle(Vec3<T>{1, 2, 3}, Triangle<T>{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
  REQUIRE(at_p);
  CHECK(at_p->value == 0);
  CHECK(at_p->error_bound == 0);
  const auto flat = solid_angle(Vec3<T>{0, 0, 5}, Triangle<T>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  REQUIRE(flat);
  CHECK(flat->value == 0);
}

TEMPLATE_TEST_CASE("solid_angle: a closed tetrahedron sums to 4 pi inside and 0 outside", "[unit]", float, double) {
  using T = TestType;
  const Vec3<T> v0{0, 0, 0}, v1{4, 0, 0}, v2{0, 4, 0}, v3{0, 0, 4};
  // Wound outward: each face's (b - a) x (c - a) points away from the solid.
  const std::array<Triangle<T>, 4> faces{{{v0, v2, v1}, {v0, v1, v3}, {v0, v3, v2}, {v1, v2, v3}}};
  const auto total = [&](const Vec3<T>& p) {
    double sum = 0, bound = 0;
    for (const auto& face : faces) {
      const auto angle = solid_angle(p, face);
      REQUIRE(angle);
      sum += angle->value;
      bound += angle->error_bound;
    }
    CHECK(bound < 1e-12);
    return sum;
  };
  CHECK(total(Vec3<T>{1, 1, 1}) == Approx(4 * pi).epsilon(1e-14));
  CHECK(total(Vec3<T>{T(0.001), T(0.002), T(0.003)}) == Approx(4 * pi).epsilon(1e-12));
  CHECK(std::abs(total(Vec3<T>{5, 5, 5})) < 1e-14);
  CHECK(std::abs(total(Vec3<T>{-1, 2, 2})) < 1e-14);
  // On a face (the principal value): the other three faces see half the sphere.
  CHECK(total(Vec3<T>{1, 1, 0}) == Approx(2 * pi).epsilon(1e-14));
}

TEMPLATE_TEST_CASE("solid_angle: a NaN or infinite coordinate gives nullopt", "[unit]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Triangle<T> tri{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  for (const T bad : {nan, inf, -inf}) {
    CHECK_FALSE(solid_angle(Vec3<T>{bad, 0, 0}, tri));
    CHECK_FALSE(solid_angle(Vec3<T>{1, 1, 1}, Triangle<T>{{0, bad, 0}, tri.b, tri.c}));
    CHECK_FALSE(solid_angle(Vec3<T>{1, 1, 1}, Triangle<T>{tri.a, tri.b, {0, 0, bad}}));
  }
}

TEMPLATE_TEST_CASE("solid_angle: at the limits of T's range", "[unit]", float, double) {
  using T = TestType;
  const T max = std::numeric_limits<T>::max(), tiny = std::numeric_limits<T>::denorm_min();
  // Differences beyond double's range (double only) and products beyond it: the same octant.
  const Triangle<T> huge{{max, 0, 0}, {0, max, 0}, {0, 0, max}};
  CHECK(angle_of(Vec3<T>{0, 0, 0}, huge) == Approx(pi / 2).epsilon(1e-15));
  const Triangle<T> far{{max, -max, -max}, {-max, max, -max}, {-max, -max, max}};
  const auto seen = solid_angle(Vec3<T>{-max, -max, -max}, far);
  REQUIRE(seen);
  CHECK(std::abs(seen->value - raykit::oracle::solid_angle(Vec3<T>{-max, -max, -max}, far)) <= seen->error_bound);
  const Triangle<T> small{{tiny, 0, 0}, {0, tiny, 0}, {0, 0, tiny}};
  CHECK(angle_of(Vec3<T>{0, 0, 0}, small) == Approx(pi / 2).epsilon(1e-15));
}

// ---- the oracle families ------------------------------------------------------------------

namespace {

using raykit_test::Case;
using raykit_test::Random;

struct FamilyResult {
  std::size_t cases = 0, unbounded = 0;  // unbounded: error_bound 4 pi (p on or at an edge)
  double worst_error = 0, worst_bound = 0, worst_ratio = 0;
};

template <class T>
void check_case(const Case<T>& test, FamilyResult& result) {
  std::ostringstream where;
  where << std::hexfloat << "p {" << test.p.x << ", " << test.p.y << ", " << test.p.z << "} triangle {" << test.tri.a.x
        << ", " << test.tri.a.y << ", " << test.tri.a.z << "} {" << test.tri.b.x << ", " << test.tri.b.y << ", "
        << test.tri.b.z << "} {" << test.tri.c.x << ", " << test.tri.c.y << ", " << test.tri.c.z << "}";
  INFO(where.str());
  const auto angle = solid_angle(test.p, test.tri);
  REQUIRE(angle);
  const double exact = raykit::oracle::solid_angle(test.p, test.tri);
  const double error = std::abs(angle->value - exact);
  INFO("value " << std::hexfloat << angle->value << ", exact " << exact << ", bound " << angle->error_bound);
  REQUIRE(error <= angle->error_bound);
  REQUIRE(std::abs(angle->value) <= 2 * pi);
  ++result.cases;
  if (angle->error_bound >= 4 * pi) {
    ++result.unbounded;
    return;
  }
  result.worst_error = std::max(result.worst_error, error);
  result.worst_bound = std::max(result.worst_bound, angle->error_bound);
  if (angle->error_bound > 0) result.worst_ratio = std::max(result.worst_ratio, error / angle->error_bound);
}

// Runs one family; `tight`: the bound every case must meet (the well-conditioned families).
template <class T>
std::string run_family(const std::string& name, const std::function<Case<T>(Random&)>& generate, double tight) {
  // A hundredth of the [oracle] suites' count per family, as closest_point's (MPFR's atan2 at
  // 320 bits costs tens of microseconds).
  const std::size_t cases = std::max<std::size_t>(raykit_test::oracle_cases() / 100, 50);
  FamilyResult result;
  const std::uint64_t id = raykit_test::family_id("solid_angle/" + name + "/" + raykit_test::precision_name<T>());
  for (std::size_t index = 0; index < cases; ++index) {
    Random random(raykit_test::oracle_seed(), id, index);
    INFO(name << " (" << raykit_test::precision_name<T>() << ") case " << index << ", seed " << raykit_test::oracle_seed());
    check_case(generate(random), result);
  }
  std::ostringstream line;
  line << "  " << name << ": " << result.cases << " cases, worst error " << result.worst_error << ", worst bound "
       << result.worst_bound << ", worst error/bound " << result.worst_ratio << ", unbounded " << result.unbounded;
  INFO(line.str());
  CHECK(result.worst_bound <= tight);
  return line.str();
}

}  // namespace

TEMPLATE_TEST_CASE("solid_angle: within its error bound of the oracle's angle", "[oracle]", float, double) {
  using T = TestType;
  std::string table = std::string("[oracle] solid_angle (") + raykit_test::precision_name<T>() + ", seed " +
                      std::to_string(raykit_test::oracle_seed()) + ")\n";
  const auto run = [&](const std::string& name, const std::function<Case<T>(Random&)>& generate, double tight) {
    table += run_family<T>(name, generate, tight) + "\n";
  };
  const double anything = 4 * pi;  // families that reach edges: only the contract itself
  // Near the face and far away the angle is well conditioned: the bound stays far below 1e-9
  // (near the face it is about 1e-14 |a||b||c| / rho, large for a point that sees an edge at
  // nearly 180 degrees).
  run("near the face", raykit_test::near_face<T>, 1e-10);
  run("far away", raykit_test::far_away<T>, 1e-12);
  for (int edge = 0; edge < 3; ++edge) {
    run("near edge " + std::to_string(edge), [edge](Random& random) { return raykit_test::near_edge<T>(random, edge); },
        anything);
  }
  for (int vertex = 0; vertex < 3; ++vertex) {
    run("near vertex " + std::to_string(vertex),
        [vertex](Random& random) { return raykit_test::near_vertex<T>(random, vertex); }, anything);
  }
  run("on the surface", raykit_test::on_surface<T>, anything);
  run("thin and needle triangles", raykit_test::thin<T>, anything);
  run("degenerate triangles", raykit_test::degenerate<T>, anything);
  run("huge and tiny coordinates", raykit_test::extreme_scale<T>, anything);
  WARN(table);
}
