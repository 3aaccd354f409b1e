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

using raykit_test::Random;
using raykit_test::Wide;
using raykit_test::narrow;
using raykit_test::widen;

Wide random_direction(Random& random) {
  for (;;) {
    const Wide v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const long double length = dot(v, v);
    if (length > 0.01 && length <= 1) return normalized(v);
  }
}

// Which feature the returned barycentrics name: the number of nonzero ones.
enum class Feature { vertex = 1, edge = 2, face = 3 };
template <class T>
Feature feature_of(const TriangleClosestPoint<T>& r) {
  return static_cast<Feature>((r.b0 != 0) + (r.b1 != 0) + (r.b2 != 0));
}

template <class T>
struct Case {
  Vec3<T> p;
  Triangle<T> tri;
};

// A random well-shaped triangle of size ~scale around centre (vertices rounded to T).
template <class T>
Triangle<T> random_triangle(Random& random, long double scale, const Wide& centre) {
  for (;;) {
    const Wide a = centre + scale * random_direction(random), b = centre + scale * random_direction(random),
                  c = centre + scale * random_direction(random);
    const Wide n = cross(b - a, c - a);
    if (std::sqrt(dot(n, n)) > 0.2L * scale * scale) return {narrow<T>(a), narrow<T>(b), narrow<T>(c)};
  }
}

// A distance 2^k times the triangle's size, k uniform in [-40, 10] (the brief's span).
long double relative_distance(Random& random) { return std::ldexp(1.0L, static_cast<int>(random.integer(-40, 10))); }

template <class T>
Case<T> near_face(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const Wide a = widen(tri.a), b = widen(tri.b), c = widen(tri.c);
  long double u = random.uniform(0.05, 0.9), v = random.uniform(0.05, 0.9);
  if (u + v > 0.95) u = 0.95 - u, v = 0.95 - v;
  if (u < 0.02 || v < 0.02) u = v = 0.3L;
  const Wide q = a + u * (b - a) + v * (c - a);
  const Wide n = normalized(cross(b - a, c - a));
  return {narrow<T>(q + (random.sign() * scale * relative_distance(random)) * n), tri};
}

// Near edge `edge` (0: ab, 1: bc, 2: ca), outside it: the direction mixes the outward in-plane
// normal of the edge with the plane normal.
template <class T>
Case<T> near_edge(Random& random, int edge) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const std::array<Wide, 3> v{widen(tri.a), widen(tri.b), widen(tri.c)};
  const Wide s = v[edge], t = v[(edge + 1) % 3], other = v[(edge + 2) % 3];
  const Wide n = normalized(cross(v[1] - v[0], v[2] - v[0]));
  Wide outward = normalized(cross(t - s, n));
  if (dot(outward, other - s) > 0) outward = -1 * outward;
  const long double angle = random.uniform(-1.5, 1.5);
  const Wide direction = std::cos(angle) * outward + std::sin(angle) * n;
  const Wide q = s + static_cast<long double>(random.uniform(0.05, 0.95)) * (t - s);
  return {narrow<T>(q + (scale * relative_distance(random)) * direction), tri};
}

// Near vertex `vertex`, away from the triangle (inside the vertex's Voronoi cone when the
// direction is within it, which the two edge directions bound).
template <class T>
Case<T> near_vertex(Random& random, int vertex) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const std::array<Wide, 3> v{widen(tri.a), widen(tri.b), widen(tri.c)};
  const Wide corner = v[vertex];
  const Wide away = normalized((corner - v[(vertex + 1) % 3]) + (corner - v[(vertex + 2) % 3]));
  const Wide direction = normalized(away + static_cast<long double>(0.3) * random_direction(random));
  return {narrow<T>(corner + (scale * relative_distance(random)) * direction), tri};
}

template <class T>
Case<T> far_away(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const long double distance = scale * std::ldexp(1.0L, static_cast<int>(random.integer(2, 20)));
  return {narrow<T>(distance * random_direction(random)), tri};
}

// Exactly on the surface: triangles with integer vertices below 2^10 and the points
// (i a + j b + k c) / 256, i + j + k = 256 (exact in T: the sums stay below 2^18), inside the
// face (i, j, k > 0), on an edge (one of them 0) or at a vertex; or points in the plane z = k of
// an axis-aligned triangle, inside or outside it, on a 1/256 grid.
template <class T>
Case<T> on_surface(Random& random) {
  const auto integer = [&](int bound) { return static_cast<T>(random.integer(-bound, bound)); };
  if (random.chance(0.2)) {
    const T z = integer(64);
    const Triangle<T> tri{{integer(64), integer(64), z}, {integer(64), integer(64), z}, {integer(64), integer(64), z}};
    const Vec3<T> p{static_cast<T>(random.integer(-64 * 256, 64 * 256)) / 256,
                    static_cast<T>(random.integer(-64 * 256, 64 * 256)) / 256, z};
    return {p, tri};
  }
  const Triangle<T> tri{{integer(1023), integer(1023), integer(1023)},
                        {integer(1023), integer(1023), integer(1023)},
                        {integer(1023), integer(1023), integer(1023)}};
  std::array<std::int64_t, 3> weights{};
  const double kind = random.unit();
  if (kind < 0.6) {  // inside the face
    weights[0] = random.integer(1, 254);
    weights[1] = random.integer(1, 255 - weights[0]);
  } else if (kind < 0.9) {  // on an edge
    weights[0] = random.integer(1, 255);
  } else {  // a vertex
    weights[0] = 256;
  }
  weights[2] = 256 - weights[0] - weights[1];
  std::shuffle(weights.begin(), weights.end(), std::mt19937_64(random.next()));
  const auto combination = [&](T a, T b, T c) {
    return static_cast<T>(weights[0] * std::int64_t(a) + weights[1] * std::int64_t(b) + weights[2] * std::int64_t(c)) / 256;
  };
  return {{combination(tri.a.x, tri.b.x, tri.c.x), combination(tri.a.y, tri.b.y, tri.c.y),
           combination(tri.a.z, tri.b.z, tri.c.z)},
          tri};
}

// Needles and slivers: a long edge and a third vertex at relative height 2^-k, k in [5, 40].
template <class T>
Case<T> thin(Random& random) {
  const long double scale = std::ldexp(1.0L, static_cast<int>(random.integer(-10, 10)));
  const Wide a = scale * random_direction(random);
  const Wide b = a + (2 * scale) * random_direction(random);
  const Wide side = normalized(cross(b - a, random_direction(random)));
  const long double height = 2 * scale * std::ldexp(1.0L, -static_cast<int>(random.integer(5, 40)));
  const long double along = random.chance(0.3) ? random.uniform(-0.5, 1.5) : random.uniform(0, 1);
  const Wide c = a + along * (b - a) + height * side;
  const Triangle<T> tri{narrow<T>(a), narrow<T>(b), narrow<T>(c)};
  const Wide centre = a + static_cast<long double>(random.unit()) * (b - a);
  return {narrow<T>(centre + (scale * relative_distance(random)) * random_direction(random)), tri};
}

// Zero area, exactly: collinear vertices c = a + s (b - a) on an integer grid with s a multiple
// of 1/16 in [-1, 2], or coincident vertices.
template <class T>
Case<T> degenerate(Random& random) {
  const auto integer = [&](int bound) { return static_cast<T>(random.integer(-bound, bound)); };
  const Vec3<T> a{integer(1024), integer(1024), integer(1024)};
  const Vec3<T> b{integer(1024), integer(1024), integer(1024)};
  Triangle<T> tri;
  switch (random.integer(0, 3)) {
    case 0: {
      const T s = static_cast<T>(random.integer(-16, 32)) / 16;
      tri = {a, b, a + s * (b - a)};
      break;
    }
    case 1: tri = {a, a, b}; break;
    case 2: tri = {b, a, a}; break;
    default: tri = {a, a, a}; break;
  }
  const long double reach = std::ldexp(2048.0L, -static_cast<int>(random.integer(0, 40)));
  const Wide centre = widen(a) + static_cast<long double>(random.uniform(-0.5, 1.5)) * (widen(b) - widen(a));
  return {narrow<T>(centre + reach * random_direction(random)), tri};
}

// Coordinates near T's range limits: a well-shaped triangle scaled by 2^e, e within 8 of the
// largest finite exponent or among the subnormals, p near it or far from it.
template <class T>
Case<T> extreme_scale(Random& random) {
  const int top = std::numeric_limits<T>::max_exponent, bottom = std::numeric_limits<T>::min_exponent -
                                                                  std::numeric_limits<T>::digits;
  const bool huge = random.chance(0.5);
  const int exponent = huge ? static_cast<int>(random.integer(top - 8, top - 2))
                            : static_cast<int>(random.integer(bottom + 4, bottom + 30));
  const long double scale = std::ldexp(1.0L, exponent);
  const Triangle<T> tri = random_triangle<T>(random, scale, {0, 0, 0});
  const long double reach = scale * std::ldexp(1.0L, static_cast<int>(random.integer(huge ? -20 : -3, 1)));
  const Wide p = reach * random_direction(random);
  return {narrow<T>(p), tri};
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
  run({"near the face", Feature::face}, near_face<T>);
  for (int edge = 0; edge < 3; ++edge) {
    run({"near edge " + std::to_string(edge), Feature::edge}, [edge](Random& random) { return near_edge<T>(random, edge); });
  }
  for (int vertex = 0; vertex < 3; ++vertex) {
    run({"near vertex " + std::to_string(vertex), Feature::vertex},
        [vertex](Random& random) { return near_vertex<T>(random, vertex); });
  }
  run({"far away", Feature::vertex}, far_away<T>);
  run({"on the surface", Feature::face}, on_surface<T>);
  run({"thin and needle triangles", Feature::edge}, thin<T>);
  run({"degenerate triangles", Feature::edge}, degenerate<T>);
  run({"huge and tiny coordinates", Feature::face}, extreme_scale<T>);
  WARN(table);
}
