// Tests for include/raykit/triangle/order.hpp: the exact order of hits whose t round equal.
#include <catch2/catch.hpp>

#include <limits>
#include <type_traits>

#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

TEMPLATE_TEST_CASE("triangle: compare_hit_parameters orders hits whose t round equal", "[special]", float, double) {
  using T = TestType;
  const Ray<T> ray{{0, 0, 5}, {0, 0, -1}};
  // A lies in z = 1 (exact t = 4); B tilts from z = 1 down to z = 1 - e, so the ray crosses it at
  // z = 1 - e / 4, t = 4 + e / 4: half an ulp of 4 for e = 8 eps, so both t round to 4.
  const T e = std::numeric_limits<T>::epsilon() * 8;
  const Triangle<T> flat{{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1}};
  const Triangle<T> tilted{{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1 - e}};
  const auto first = raykit::intersect(ray, flat, raykit::exact), second = raykit::intersect(ray, tilted, raykit::exact);
  REQUIRE(first);
  REQUIRE(second);
  CHECK(first->t == T(4));
  CHECK(second->t == T(4));  // the rounding tie
  CHECK(raykit::compare_hit_parameters(ray, flat, tilted) == -1);
  CHECK(raykit::compare_hit_parameters(ray, tilted, flat) == 1);
  CHECK(raykit::compare_exact_hits(ray, first->t, flat, second->t, tilted) == -1);
  CHECK(raykit::compare_exact_hits(ray, second->t, tilted, first->t, flat) == 1);
  // Far apart: decided by t alone, the same answer.
  const Triangle<T> lower{{-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}};
  CHECK(raykit::compare_hit_parameters(ray, lower, flat) == 1);
  CHECK(raykit::compare_exact_hits(ray, T(5), lower, T(4), flat) == 1);
  // Through a shared edge (x = y), and through a shared vertex: the same exact t.
  const Triangle<T> left{{-2, -2, 1}, {2, 2, 1}, {-2, 2, 3}}, right{{-2, -2, 1}, {2, -2, -1}, {2, 2, 1}};
  CHECK(raykit::compare_hit_parameters(ray, left, right) == 0);
  CHECK(raykit::compare_exact_hits(ray, T(4), left, T(4), right) == 0);
  const Triangle<T> fan{{0, 0, 1}, {1, 0, 2}, {0, 1, 0}};
  CHECK(raykit::compare_hit_parameters(ray, fan, flat) == 0);
  // A plane parallel to the ray has no crossing parameter: 0.
  const Triangle<T> vertical{{0, -1, 0}, {0, 1, 0}, {0, 0, 4}};
  CHECK(raykit::compare_hit_parameters(ray, vertical, flat) == 0);
  // Far from the origin, where the t are huge, and float inputs widened exactly.
  const T far = std::is_same_v<T, float> ? T(1e30) : T(1e300);
  const Ray<T> distant{{0, 0, far}, {0, 0, -1}};
  CHECK(raykit::compare_hit_parameters(distant, flat, tilted) == -1);
}
