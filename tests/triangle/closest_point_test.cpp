// Tests for include/raykit/triangle/closest_point.hpp: worked examples of every Voronoi region
// (Ericson 2005, section 5.1.5), degenerate triangles, non-finite inputs, and families of points
// against the CGAL oracle's exact distance (lib/oracle: squared_distance over Epeck, its square
// root correctly rounded). The bounds asserted are the header's contract
// (docs/proofs/closest-point.md): distance within 1 ulp of the correctly rounded exact distance,
// barycentrics >= 0 summing to 1 within 3u (1 + 2u), point within gamma_3 of b0 a + b1 b + b2 c.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "raykit/oracle.hpp"
#include "raykit/triangle.hpp"
#include "support/oracle_suite.hpp"
#include "support/point_triangle_cases.hpp"
#include "support/wide.hpp"

using raykit::closest_point;
using raykit::Triangle;
using raykit::TriangleClosestPoint;
using raykit::Vec3;

namespace {

template <class T>
void check_example(const Vec3<T>& p, const Triangle<T>& tri, const Vec3<T>& point, T distance,
                   std::array<T, 3> barycentrics) {
  CAPTURE(p.x, p.y, p.z);
  const auto result = closest_point(p, tri);
  REQUIRE(result);
  CHECK(result->point.x == point.x);
  CHECK(result->point.y == point.y);
  CHECK(result->point.z == point.z);
  CHECK(result->distance == distance);
  CHECK(result->b0 == barycentrics[0]);
  CHECK(result->b1 == barycentrics[1]);
  CHECK(result->b2 == barycentrics[2]);
}

}  // namespace

TEMPLATE_TEST_CASE("closest_point: worked examples, one per Voronoi region", "[unit]", float, double) {
  using T = TestType;
  const Triangle<T> tri{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  const T root2 = std::sqrt(T(2)), root8 = std::sqrt(T(8));
  // Vertex regions: beyond each corner.
  check_example<T>({-1, -1, 0}, tri, tri.a, root2, {1, 0, 0});
  check_example<T>({5, -1, 0}, tri, tri.b, root2, {0, 1, 0});
  check_example<T>({-1, 5, 0}, tri, tri.c, root2, {0, 0, 1});
  // Edge regions: ab below y = 0 (and above the plane), ac left of x = 0, bc beyond x + y = 4.
  check_example<T>({1, -2, 2}, tri, {1, 0, 0}, root8, {T(0.75), T(0.25), 0});
  check_example<T>({-3, 1, 0}, tri, {0, 1, 0}, 3, {T(0.75), 0, T(0.25)});
  check_example<T>({3, 3, 0}, tri, {2, 2, 0}, root2, {0, T(0.5), T(0.5)});
  // Face region: above and below the face, and on it.
  check_example<T>({1, 1, 5}, tri, {1, 1, 0}, 5, {T(0.5), T(0.25), T(0.25)});
  check_example<T>({1, 1, -5}, tri, {1, 1, 0}, 5, {T(0.5), T(0.25), T(0.25)});
  check_example<T>({1, 2, 0}, tri, {1, 2, 0}, 0, {T(0.25), T(0.25), T(0.5)});
  // On an edge and on a vertex: distance exactly 0.
  check_example<T>({2, 0, 0}, tri, {2, 0, 0}, 0, {T(0.5), T(0.5), 0});
  check_example<T>({0, 4, 0}, tri, tri.c, 0, {0, 0, 1});
}

TEMPLATE_TEST_CASE("closest_point: degenerate triangles are their segment or point", "[unit]", float, double) {
  using T = TestType;
  // Collinear, c between a and b: the segment ab.
  const Triangle<T> collinear{{0, 0, 0}, {2, 0, 0}, {1, 0, 0}};
  check_example<T>({T(1.5), 1, 0}, collinear, {T(1.5), 0, 0}, 1, {T(0.25), T(0.75), 0});
  check_example<T>({5, 0, 4}, collinear, collinear.b, 5, {0, 1, 0});
  check_example<T>({-3, 4, 0}, collinear, collinear.a, 5, {1, 0, 0});
  // Collinear, a in the middle: the segment bc.
  const Triangle<T> middle{{1, 0, 0}, {0, 0, 0}, {2, 0, 0}};
  check_example<T>({T(0.5), 0, 2}, middle, {T(0.5), 0, 0}, 2, {0, T(0.75), T(0.25)});
  // Two coincident vertices: the segment ac.
  const Triangle<T> two{{0, 0, 0}, {0, 0, 0}, {2, 0, 0}};
  check_example<T>({1, 0, 3}, two, {1, 0, 0}, 3, {T(0.5), 0, T(0.5)});
  // Three coincident vertices: the point.
  const Triangle<T> point{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  check_example<T>({1, 1, 3}, point, point.a, 2, {1, 0, 0});
}

TEMPLATE_TEST_CASE("closest_point: a NaN or infinite coordinate gives nullopt", "[unit]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Triangle<T> tri{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  for (const T bad : {nan, inf, -inf}) {
    CHECK_FALSE(closest_point(Vec3<T>{bad, 0, 0}, tri));
    CHECK_FALSE(closest_point(Vec3<T>{0, 0, bad}, tri));
    CHECK_FALSE(closest_point(Vec3<T>{1, 1, 1}, Triangle<T>{{0, bad, 0}, tri.b, tri.c}));
    CHECK_FALSE(closest_point(Vec3<T>{1, 1, 1}, Triangle<T>{tri.a, {bad, 0, 0}, tri.c}));
    CHECK_FALSE(closest_point(Vec3<T>{1, 1, 1}, Triangle<T>{tri.a, tri.b, {0, 0, bad}}));
  }
}

TEMPLATE_TEST_CASE("closest_point: at the limits of T's range", "[unit]", float, double) {
  using T = TestType;
  const T max = std::numeric_limits<T>::max(), tiny = std::numeric_limits<T>::denorm_min();
  // A distance beyond T's range is +inf (the exact one is about 2 max); no overflow elsewhere.
  const Triangle<T> huge{{-max, -max, -max}, {-max, max, -max}, {max, -max, -max}};
  const auto far = closest_point(Vec3<T>{max, max, max}, huge);
  REQUIRE(far);
  CHECK(far->distance == std::numeric_limits<T>::infinity());
  CHECK(far->distance == raykit::oracle::distance(Vec3<T>{max, max, max}, huge));
  CHECK(far->b0 + far->b1 + far->b2 == T(1));
  // Inside the huge face: a finite distance, exactly max from the plane z = -max.
  const auto inside = closest_point(Vec3<T>{-max / 2, -max / 2, 0}, huge);
  REQUIRE(inside);
  CHECK(inside->distance == max);
  // A triangle of subnormal size: the distance is the correctly rounded subnormal.
  const Triangle<T> small{{0, 0, 0}, {4 * tiny, 0, 0}, {0, 4 * tiny, 0}};
  const auto above = closest_point(Vec3<T>{tiny, tiny, 3 * tiny}, small);
  REQUIRE(above);
  CHECK(above->distance == 3 * tiny);
  const auto beyond = closest_point(Vec3<T>{8 * tiny, 0, 0}, small);
  REQUIRE(beyond);
  CHECK(beyond->distance == 4 * tiny);
  CHECK(beyond->b1 == 1);
}

// ---- the oracle families ------------------------------------------------------------------

namespace {

using raykit_test::Case;
using raykit_test::Random;
using raykit_test::Wide;
using raykit_test::widen;

// Which feature the returned barycentrics name: the number of nonzero ones.
enum class Feature { vertex = 1, edge = 2, face = 3 };
template <class T>
Feature feature_of(const TriangleClosestPoint<T>& r) {
  return static_cast<Feature>((r.b0 != 0) + (r.b1 != 0) + (r.b2 != 0));
}

struct Family {
  std::string name;
  Feature expected;  // a feature the family must reach in at least a tenth of its cases
};

template <class T>
struct FamilyResult {
  std::size_t cases = 0, correctly_rounded = 0;
  std::array<std::size_t, 4> features{};
  double worst_ulp = 0;
};

// Every assertion of the contract on one case.
template <class T>
void check_case(const Case<T>& test, FamilyResult<T>& result) {
  const auto r = closest_point(test.p, test.tri);
  const T exact = raykit::oracle::distance(test.p, test.tri);
  std::ostringstream where;
  where << std::hexfloat << "p {" << test.p.x << ", " << test.p.y << ", " << test.p.z << "} triangle {" << test.tri.a.x
        << ", " << test.tri.a.y << ", " << test.tri.a.z << "} {" << test.tri.b.x << ", " << test.tri.b.y << ", "
        << test.tri.b.z << "} {" << test.tri.c.x << ", " << test.tri.c.y << ", " << test.tri.c.z << "}";
  INFO(where.str());
  REQUIRE(r);
  const double ulp = raykit_test::ulp_error(r->distance, exact);
  INFO("distance " << std::hexfloat << r->distance << ", exact " << exact << ", " << std::defaultfloat << ulp << " ulp");
  REQUIRE(ulp <= 1);
  result.worst_ulp = std::max(result.worst_ulp, ulp);
  result.correctly_rounded += ulp == 0;
  ++result.cases;
  ++result.features[static_cast<std::size_t>(feature_of(*r))];
  // Barycentrics: >= 0, sum within 3u (1 + 2u) of 1 (the sum in long double: exact enough).
  constexpr long double u = std::numeric_limits<T>::epsilon() / 2;
  REQUIRE(r->b0 >= 0);
  REQUIRE(r->b1 >= 0);
  REQUIRE(r->b2 >= 0);
  const long double sum = static_cast<long double>(r->b0) + static_cast<long double>(r->b1) + static_cast<long double>(r->b2);
  REQUIRE(std::abs(sum - 1) <= 3 * u * (1 + 2 * u) + 0x1p-62L);
  // point: within gamma_3 (b0 |a_i| + b1 |b_i| + b2 |c_i|) of b0 a + b1 b + b2 c, per component
  // (the long double reference itself within 2^-62 of that scale).
  const long double gamma3 = 3 * u / (1 - 3 * u) + 0x1p-62L;
  const auto component = [&](T point, T a, T b, T c) {
    const long double scale = static_cast<long double>(r->b0) * std::abs(static_cast<long double>(a)) + static_cast<long double>(r->b1) * std::abs(static_cast<long double>(b)) + static_cast<long double>(r->b2) * std::abs(static_cast<long double>(c));
    const long double combination = static_cast<long double>(r->b0) * a + static_cast<long double>(r->b1) * b + static_cast<long double>(r->b2) * c;
    return std::abs(static_cast<long double>(point) - combination) <= gamma3 * scale + 2 * static_cast<long double>(std::numeric_limits<T>::denorm_min());
  };
  REQUIRE(component(r->point.x, test.tri.a.x, test.tri.b.x, test.tri.c.x));
  REQUIRE(component(r->point.y, test.tri.a.y, test.tri.b.y, test.tri.c.y));
  REQUIRE(component(r->point.z, test.tri.a.z, test.tri.b.z, test.tri.c.z));
  // The point is the closest one: |p - point| equals the distance up to the point's own
  // rounding (each barycentric within 3u of exact: 9u M + gamma_3 M, M the largest vertex
  // coordinate, times sqrt(3) for the three components), checked where nothing overflows.
  const Wide p = widen(test.p), q = widen(r->point);
  const long double separation = std::sqrt(dot(p - q, p - q));
  const long double largest = std::max({std::abs(static_cast<long double>(test.tri.a.x)), std::abs(static_cast<long double>(test.tri.a.y)), std::abs(static_cast<long double>(test.tri.a.z)),
                                 std::abs(static_cast<long double>(test.tri.b.x)), std::abs(static_cast<long double>(test.tri.b.y)), std::abs(static_cast<long double>(test.tri.b.z)),
                                 std::abs(static_cast<long double>(test.tri.c.x)), std::abs(static_cast<long double>(test.tri.c.y)), std::abs(static_cast<long double>(test.tri.c.z))});
  if (std::isfinite(r->distance) && std::isfinite(separation)) {
    const long double slack = 2 * (12 * u * largest + std::abs(static_cast<long double>(r->distance)) * 2 * u) * std::sqrt(3.0L) +
                       4 * static_cast<long double>(std::numeric_limits<T>::denorm_min());
    INFO("|p - point| " << static_cast<double>(separation) << ", slack " << static_cast<double>(slack));
    REQUIRE(std::abs(separation - static_cast<long double>(r->distance)) <= slack);
  }
}

// Runs one family; returns its line of the printed table.
template <class T>
std::string run_family(const Family& family, const std::function<Case<T>(Random&)>& generate) {
  // A hundredth of the [oracle] suites' count per family (1000 at the default): CGAL's exact
  // distance costs tens of microseconds, and the suite must stay at a few seconds.
  const std::size_t cases = std::max<std::size_t>(raykit_test::oracle_cases() / 100, 50);
  FamilyResult<T> result;
  const std::uint64_t id = raykit_test::family_id("closest_point/" + family.name + "/" + raykit_test::precision_name<T>());
  for (std::size_t index = 0; index < cases; ++index) {
    Random random(raykit_test::oracle_seed(), id, index);
    INFO(family.name << " (" << raykit_test::precision_name<T>() << ") case " << index << ", seed "
                     << raykit_test::oracle_seed());
    check_case(generate(random), result);
  }
  std::ostringstream line;
  line << "  " << family.name << ": " << result.cases << " cases, worst " << result.worst_ulp
       << " ulp, correctly rounded " << result.correctly_rounded << ", vertex/edge/face "
       << result.features[1] << "/" << result.features[2] << "/" << result.features[3];
  INFO(line.str());
  // A family that never reaches its region tests nothing there.
  CHECK(result.features[static_cast<std::size_t>(family.expected)] * 10 >= result.cases);
  return line.str();
}

}  // namespace

TEMPLATE_TEST_CASE("closest_point: distance against CGAL's exact squared_distance", "[oracle]", float, double) {
  using T = TestType;
  std::string table = std::string("[oracle] closest_point (") + raykit_test::precision_name<T>() + ", seed " +
                      std::to_string(raykit_test::oracle_seed()) + ")\n";
  const auto run = [&](const Family& family, const std::function<Case<T>(Random&)>& generate) {
    table += run_family<T>(family, generate) + "\n";
  };
  run({"near the face", Feature::face}, raykit_test::near_face<T>);
  for (int edge = 0; edge < 3; ++edge) {
    run({"near edge " + std::to_string(edge), Feature::edge}, [edge](Random& random) { return raykit_test::near_edge<T>(random, edge); });
  }
  for (int vertex = 0; vertex < 3; ++vertex) {
    run({"near vertex " + std::to_string(vertex), Feature::vertex},
        [vertex](Random& random) { return raykit_test::near_vertex<T>(random, vertex); });
  }
  run({"far away", Feature::vertex}, raykit_test::far_away<T>);
  run({"on the surface", Feature::face}, raykit_test::on_surface<T>);
  run({"thin and needle triangles", Feature::edge}, raykit_test::thin<T>);
  run({"degenerate triangles", Feature::edge}, raykit_test::degenerate<T>);
  run({"huge and tiny coordinates", Feature::face}, raykit_test::extreme_scale<T>);
  WARN(table);
}
