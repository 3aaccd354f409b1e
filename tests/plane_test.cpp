// Tests for include/raykit/plane.hpp itself: the types and constructors (plane/types.hpp) and the
// default method. The methods' tests are in tests/plane/.
#include <catch2/catch.hpp>

#include "plane/plane_cases.hpp"
#include "raykit/plane.hpp"

using namespace plane_cases;

TEMPLATE_TEST_CASE("plane constructors", "[unit]", float, double) {
  using T = TestType;
  // Through q = (0, 0, 3) with normal (0, 0, 2): D = -q·n = -6, so 2z - 6 = 0 is z = 3.
  const auto from_normal = raykit::plane_from_point_normal(Vec3<T>{0, 0, 3}, Vec3<T>{0, 0, 2});
  CHECK(from_normal.normal == Vec3<T>{0, 0, 2});
  CHECK(from_normal.d == -6);
  // Through (1,0,0), (0,1,0), (0,0,1): n = (b-a) x (c-a) = (-1,1,0) x (-1,0,1) = (1,1,1),
  // D = -n·a = -1: the plane x + y + z = 1, normal towards the counter-clockwise side.
  const auto from_points =
      raykit::plane_from_points(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}, Vec3<T>{0, 0, 1});
  CHECK(from_points.normal == Vec3<T>{1, 1, 1});
  CHECK(from_points.d == -1);
  // Collinear points give the zero normal, which never hits.
  const auto collinear =
      raykit::plane_from_points(Vec3<T>{0, 0, 0}, Vec3<T>{1, 1, 1}, Vec3<T>{2, 2, 2});
  CHECK(raykit::is_zero(collinear.normal));
  CHECK_FALSE(intersect(Ray<T>{{0, 0, -1}, {1, 2, 3}}, collinear));
}
