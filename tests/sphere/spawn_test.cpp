// Tests for include/raykit/sphere/spawn.hpp: spawn_ray from exact hits at many scales, checked
// with the exact predicates: the origin on the requested side, no re-hit outward, only the far
// side inward.
#include <cmath>

#include <catch2/catch.hpp>

#include "raykit/exact/predicates.hpp"
#include "raykit/sphere/exact.hpp"
#include "raykit/sphere/spawn.hpp"
#include "sphere/support.hpp"

using namespace raykit_test;

// spawn_ray: hits at scales 1e-4 .. 1e4 (centre, radius and origin distance scaled together),
// from outside and from inside, found by exact. For each, a direction on the outer side
// (nu·w >= 0.05 |w|, nu the exact outward direction at the hit, approximated by the computed
// normal) and one on the inner side. Checked exactly: the origin is strictly outside (inside)
// the sphere, an outward ray never hits the sphere again, an inward ray hits only the far side,
// at t well away from 0 (more than a tenth of the chord the direction's angle implies).
TEMPLATE_TEST_CASE("sphere spawn_ray: leaves the surface on the requested side", "[special]",
                   float, double) {
  using T = TestType;
  Random random(0x5ba3e8ac7ULL);
  int checked = 0;
  for (const long double scale : {1e-4L, 1e-2L, 1.0L, 1e2L, 1e4L}) {
    for (int i = 0; i < 400; ++i) {
      const long double radius = scale * random.uniform(0.5L, 2);
      const Wide center = random.in_cube(10 * scale);
      const bool from_inside = i % 4 == 3;
      const Wide origin = from_inside ? center + random.in_ball(0.9L * radius)
                                      : center + random.uniform(1.5L, 20) * radius * random.unit_vector();
      const Wide target = center + random.in_ball(radius);
      const Wide dir = random.uniform(0.5L, 2) * normalized(from_inside ? random.unit_vector()
                                                                        : target - origin);
      const Sphere<T> sphere = narrow_sphere<T>(center, radius);
      const Ray<T> ray{narrow<T>(origin), narrow<T>(dir)};
      const auto hit = raykit::intersect(ray, sphere, raykit::exact);
      if (!hit) continue;
      const Wide hit_point = widen(raykit::point_at(ray, hit->t));
      const Wide normal = normalized(hit_point - widen(sphere.center));
      for (const bool outward : {true, false}) {
        // w = cos * normal + sin * tangent, cos in [0.05, 1] (outward) or [-1, -0.05].
        const long double cosine = (outward ? 1 : -1) * random.uniform(0.05L, 1);
        const Wide tangent = random.perpendicular_unit(normal);
        const Wide w = random.uniform(0.5L, 2) *
                       (cosine * normal + std::sqrt(1 - cosine * cosine) * tangent);
        const Vec3<T> direction = narrow<T>(w);
        const Ray<T> spawned = raykit::spawn_ray(sphere, ray, *hit, direction);
        CAPTURE(double(scale), i, outward, double(cosine));
        REQUIRE(raykit::is_valid(spawned));
        const int side = raykit::exact_arithmetic::sphere_origin_side(
            raykit::convert<double>(spawned.origin), raykit::convert<double>(sphere.center),
            sphere.radius);
        CHECK(side == (outward ? 1 : -1));
        const auto again = raykit::intersect(spawned, sphere, raykit::exact);
        if (outward) {
          CHECK_FALSE(again);
        } else {
          REQUIRE(again);
          CHECK_FALSE(again->entering);
          const long double chord_t = 2 * radius * -cosine / std::sqrt(dot(w, w));
          CHECK(again->t > 0.1L * chord_t);
        }
        ++checked;
      }
    }
  }
  CHECK(checked > 3000);
}
