#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "raykit/barycentric.hpp"
#include "support/ulp.hpp"

using raykit::barycentric;
using raykit::interpolate;
using raykit::Vec3;

namespace {

// (x, y, z) -> (y, z, x), applied k times: moves a triangle's dominant normal axis around
// without any rounding.
template <class T>
Vec3<T> rotate_axes(const Vec3<T>& v, int k) {
  Vec3<T> r = v;
  for (int i = 0; i < k; ++i) r = Vec3<T>{r.y, r.z, r.x};
  return r;
}

template <class T>
bool all_nan(const std::array<T, 3>& w) {
  return std::isnan(w[0]) && std::isnan(w[1]) && std::isnan(w[2]);
}

// Bounds asserted by the accuracy test: the worst measured over 1.2e6 cases of its family (six
// seeds; docs/proofs/exact-arithmetic.md#barycentric-error) with a margin of about 1.5, for the coordinates and for |sum - 1|.
template <class T>
constexpr double barycentric_bound() {
  return std::is_same_v<T, float> ? 1.2e-6 : 2.5e-15;
}
template <class T>
constexpr double sum_bound() {
  return std::is_same_v<T, float> ? 1.4e-6 : 2.4e-15;
}

}  // namespace

TEMPLATE_TEST_CASE("barycentric: worked examples", "[unit]", float, double) {
  using T = TestType;
  const Vec3<T> a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0};

  // Interior: p = (1,1) = 1/4 b + 1/4 c + 1/2 a. Twice the areas: Area(a,b,c) = 16,
  // Area(p,b,c) = 8, Area(a,p,c) = 4, Area(a,b,p) = 4; every ratio is a power of two.
  CHECK(barycentric(Vec3<T>{1, 1, 0}, a, b, c) == std::array<T, 3>{0.5, 0.25, 0.25});
  // The midpoint (2,0) of edge ab: the weight of c is exactly 0.
  CHECK(barycentric(Vec3<T>{2, 0, 0}, a, b, c) == std::array<T, 3>{0.5, 0.5, 0});
  // A point outside, beyond edge bc: (4,4) = -a + b + c, so alpha = -1 < 0.
  CHECK(barycentric(Vec3<T>{4, 4, 0}, a, b, c) == std::array<T, 3>{-1, 1, 1});
  // Beyond a: (-4,-4) = 3a - b - c.
  CHECK(barycentric(Vec3<T>{-4, -4, 0}, a, b, c) == std::array<T, 3>{3, -1, -1});
  // Winding does not matter: the area ratios are invariant, returned in the caller's order.
  CHECK(barycentric(Vec3<T>{1, 1, 0}, a, c, b) == std::array<T, 3>{0.5, 0.25, 0.25});
  CHECK(barycentric(Vec3<T>{3, 0.5, 0}, c, a, b) == std::array<T, 3>{0.125, 0.125, 0.75});
  static_assert(noexcept(barycentric(a, a, b, c)));
}

TEMPLATE_TEST_CASE("barycentric: vertices give unit vectors, the centroid 1/3", "[unit]", float,
                   double) {
  using T = TestType;
  // The centroid of (0,0,0), (3,0,0), (0,3,0) is (1,1,0), exact; each area is 3 of 9, so each
  // coordinate is the correctly rounded 1/3.
  {
    const Vec3<T> a{0, 0, 0}, b{3, 0, 0}, c{0, 3, 0};
    const T third = T(1) / T(3);
    CHECK(barycentric(Vec3<T>{1, 1, 0}, a, b, c) == std::array<T, 3>{third, third, third});
  }
  std::mt19937_64 random(20240601);
  std::uniform_real_distribution<T> coordinate(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Vec3<T> a{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> b{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> c{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> n = raykit::cross(b - a, c - a);
    if (raykit::length(n) < T(0.2)) continue;  // keep well-shaped triangles
    // A vertex gives exactly its unit vector: its own ratio is Area(a,b,c)/Area(a,b,c), computed
    // from the same operands, and the others have a repeated point, so an exact zero.
    CHECK(barycentric(a, a, b, c) == std::array<T, 3>{1, 0, 0});
    CHECK(barycentric(b, a, b, c) == std::array<T, 3>{0, 1, 0});
    CHECK(barycentric(c, a, b, c) == std::array<T, 3>{0, 0, 1});
    // The centroid (rounded) gives 1/3 within the documented bound.
    const Vec3<T> g = (a + b + c) / T(3);
    const std::array<T, 3> w = barycentric(g, a, b, c);
    for (T wi : w) CHECK(std::abs(static_cast<double>(wi) - 1.0 / 3.0) <= barycentric_bound<T>());
  }
}

TEMPLATE_TEST_CASE("barycentric: the dominant projection of the normal is used", "[unit]", float,
                   double) {
  using T = TestType;
  // Axis-aligned triangles: in the xy plane (drop z), in the yz plane (drop x), in the zx
  // plane (drop y). A point moved off the plane along the dropped axis keeps its coordinates;
  // the expected values are those of (1,1) in the xy-plane example.
  const std::array<T, 3> expected{0.5, 0.25, 0.25};
  for (int k = 0; k < 3; ++k) {
    INFO("rotation " << k);
    const Vec3<T> a = rotate_axes(Vec3<T>{0, 0, 2}, k);
    const Vec3<T> b = rotate_axes(Vec3<T>{4, 0, 2}, k);
    const Vec3<T> c = rotate_axes(Vec3<T>{0, 4, 2}, k);
    const std::size_t dropped = raykit::DominantProjection::of_normal(raykit::cross(b - a, c - a))
                                    .dropped;
    CHECK(dropped == static_cast<std::size_t>((5 - k) % 3));  // z moves to y, then to x
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, 2}, k), a, b, c) == expected);
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, -7}, k), a, b, c) == expected);
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, 1e6}, k), a, b, c) == expected);
  }
  // Oblique: a = (0,0,0), b = (4,0,1), c = (0,4,1) has normal (-4,-4,16), dominant z though
  // not axis-aligned. (1, 1, 1/2) lies in its plane with coordinates (1/2, 1/4, 1/4). Moving
  // the point along z keeps them (z is dropped); moving it along x changes them (x is kept).
  for (int k = 0; k < 3; ++k) {
    INFO("rotation " << k);
    const Vec3<T> a = rotate_axes(Vec3<T>{0, 0, 0}, k);
    const Vec3<T> b = rotate_axes(Vec3<T>{4, 0, 1}, k);
    const Vec3<T> c = rotate_axes(Vec3<T>{0, 4, 1}, k);
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, 0.5}, k), a, b, c) == expected);
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, 9}, k), a, b, c) == expected);
    // (2, 1) in the xy projection is 1/4 a + 1/2 b + 1/4 c.
    CHECK(barycentric(rotate_axes(Vec3<T>{2, 1, 0.5}, k), a, b, c) ==
          std::array<T, 3>{0.25, 0.5, 0.25});
    // The negated normal (the other winding) selects the same axis.
    CHECK(barycentric(rotate_axes(Vec3<T>{1, 1, 9}, k), a, c, b) == expected);
  }
}

TEMPLATE_TEST_CASE("barycentric: a degenerate triangle gives NaN", "[special]", float, double) {
  using T = TestType;
  const Vec3<T> p{1, 1, 1};
  // Coincident, duplicate and exactly collinear (representable) vertices: (b-a) x (c-a) is
  // the zero vector, there is no answer.
  CHECK(all_nan(barycentric(p, Vec3<T>{1, 1, 1}, Vec3<T>{1, 1, 1}, Vec3<T>{1, 1, 1})));
  CHECK(all_nan(barycentric(p, Vec3<T>{0, 0, 0}, Vec3<T>{4, 0, 0}, Vec3<T>{4, 0, 0})));
  CHECK(all_nan(barycentric(p, Vec3<T>{0, 0, 0}, Vec3<T>{0, 0, 0}, Vec3<T>{0, 4, 0})));
  CHECK(all_nan(barycentric(p, Vec3<T>{0, 0, 0}, Vec3<T>{1, 1, 1}, Vec3<T>{2, 2, 2})));
  CHECK(all_nan(barycentric(p, Vec3<T>{0, 0, 0}, Vec3<T>{2, 4, 6}, Vec3<T>{1, 2, 3})));
  CHECK(all_nan(barycentric(Vec3<T>{1, 2, 3}, Vec3<T>{0, 0, 0}, Vec3<T>{1, 2, 3},
                            Vec3<T>{2, 4, 6})));
  // NaN compares false, so the seed's inside test "all >= 0" is false without a special case.
  const std::array<T, 3> w =
      barycentric(p, Vec3<T>{0, 0, 0}, Vec3<T>{1, 1, 1}, Vec3<T>{2, 2, 2});
  CHECK_FALSE((w[0] >= 0 && w[1] >= 0 && w[2] >= 0));
  // A thin but not degenerate triangle still has an answer.
  const T tiny = std::ldexp(T(1), -60);
  const std::array<T, 3> thin = barycentric(Vec3<T>{0.25, tiny / 4, 0}, Vec3<T>{0, 0, 0},
                                            Vec3<T>{1, 0, 0}, Vec3<T>{0, tiny, 0});
  CHECK(thin == std::array<T, 3>{0.5, 0.25, 0.25});
}

TEMPLATE_TEST_CASE("interpolate: Vec3, scalars and array attributes", "[unit]", float, double) {
  using T = TestType;
  const std::array<T, 3> w{0.5, 0.25, 0.25};
  // Phong normals / positions: 0.5 (0,0,0) + 0.25 (4,0,0) + 0.25 (0,4,0) = (1,1,0).
  CHECK(interpolate(w, Vec3<T>{0, 0, 0}, Vec3<T>{4, 0, 0}, Vec3<T>{0, 4, 0}) == Vec3<T>{1, 1, 0});
  // A scalar attribute: 0.5*2 + 0.25*6 + 0.25*10 = 5.
  CHECK(interpolate(w, T(2), T(6), T(10)) == T(5));
  // Gouraud colours and UVs as std::array, component by component.
  using RGB = std::array<T, 3>;
  CHECK(interpolate(w, RGB{1, 0, 0}, RGB{0, 1, 0}, RGB{0, 0, 1}) == RGB{0.5, 0.25, 0.25});
  using UV = std::array<T, 2>;
  CHECK(interpolate(w, UV{0, 0}, UV{1, 0}, UV{0, 1}) == UV{0.25, 0.25});
  // Interpolating the vertex positions with barycentric() reproduces the point.
  const Vec3<T> a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0}, p{3, 0.5, 0};
  CHECK(interpolate(barycentric(p, a, b, c), a, b, c) == p);
  static_assert(noexcept(interpolate(w, a, b, c)));
  static_assert(noexcept(interpolate(w, UV{}, UV{}, UV{})));
}

TEMPLATE_TEST_CASE("barycentric: accuracy against a long double reference", "[accuracy]", float,
                   double) {
  using T = TestType;
  using L = long double;
  std::mt19937_64 random(0xba7c3);
  std::uniform_real_distribution<T> coordinate(-1, 1);
  std::uniform_real_distribution<T> weight(0.05, 0.95);
  std::vector<double> errors, sum_errors;
  double worst = 0;
  while (errors.size() < 20000) {
    const Vec3<T> a{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> b{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> c{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3<T> n = raykit::cross(b - a, c - a);
    const T longest = std::max({raykit::length_squared(b - a), raykit::length_squared(c - b),
                                raykit::length_squared(a - c)});
    if (raykit::length(n) < T(0.1) * longest) continue;  // well-shaped
    const T w1 = weight(random), w2 = weight(random), w0 = 1 - w1 - w2;
    if (w0 < T(0.05) || w0 > T(0.95)) continue;
    const Vec3<T> p = w0 * a + w1 * b + w2 * c;  // rounded: slightly off the plane in general
    const std::array<T, 3> computed = barycentric(p, a, b, c);
    // Reference: the same area ratios in the same projection (the one barycentric documents),
    // from the widened coordinates, in long double.
    const std::size_t k = raykit::DominantProjection::of_normal(n).dropped;
    const std::size_t i = (k + 1) % 3, j = (k + 2) % 3;
    auto orient = [&](const Vec3<T>& q, const Vec3<T>& r, const Vec3<T>& s) {
      return (L(r[i]) - L(q[i])) * (L(s[j]) - L(q[j])) - (L(s[i]) - L(q[i])) * (L(r[j]) - L(q[j]));
    };
    // M: the sum of the magnitudes of orient2d's two products, for the error bound.
    auto magnitude = [&](const Vec3<T>& q, const Vec3<T>& r, const Vec3<T>& s) {
      return std::abs((L(r[i]) - L(q[i])) * (L(s[j]) - L(q[j]))) +
             std::abs((L(s[i]) - L(q[i])) * (L(r[j]) - L(q[j])));
    };
    const L area = orient(a, b, c);
    const std::array<L, 3> reference{orient(p, b, c) / area, orient(a, p, c) / area,
                                     orient(a, b, p) / area};
    const std::array<L, 3> magnitudes{magnitude(p, b, c), magnitude(a, p, c), magnitude(a, b, p)};
    const L m_area = magnitude(a, b, c);
    const L u = std::numeric_limits<T>::epsilon() / 2, gamma4 = 4 * u / (1 - 4 * u);
    double e = 0;
    for (int m = 0; m < 3; ++m) {
      const L error = std::abs(L(computed[m]) - reference[m]);
      // The first-order bound of barycentric.hpp, with 1% for the second-order terms.
      const L bound = 1.01L * (gamma4 * (magnitudes[m] + std::abs(reference[m]) * m_area) /
                                   std::abs(area) +
                               u * std::abs(reference[m]));
      if (!(error <= bound)) {
        FAIL_CHECK("coordinate " << m << " error " << static_cast<double>(error)
                                 << " exceeds the a-priori bound " << static_cast<double>(bound));
      }
      e = std::max(e, static_cast<double>(error));
    }
    errors.push_back(e);
    worst = std::max(worst, e);
    sum_errors.push_back(
        static_cast<double>(std::abs(L(computed[0]) + L(computed[1]) + L(computed[2]) - 1)));
  }
  const auto summary = raykit_test::summarize(errors);
  const auto sums = raykit_test::summarize(sum_errors);
  WARN("barycentric<" << (std::is_same_v<T, float> ? "float" : "double")
                      << ">: abs error worst " << summary.worst << " median " << summary.median
                      << "; |sum - 1| worst " << sums.worst);
  CHECK(worst <= barycentric_bound<T>());
  CHECK(sums.worst <= sum_bound<T>());
}
