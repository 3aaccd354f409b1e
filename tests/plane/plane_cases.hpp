// The shared part of the plane tests (tests/plane_test.cpp, tests/plane/*_test.cpp): the names
// they use and the accuracy family.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "raykit/plane.hpp"
#include "support/ulp.hpp"

namespace plane_cases {

using raykit::intersect;
using raykit::Plane;
using raykit::Ray;
using raykit::Vec3;

// The accuracy family (README, "Accuracy"): rays whose |cos(angle to the normal)| >= 0.1 and
// whose origin is at least 1 from the plane (relative to |n||p| + |D| <= 40). Returns the
// errors of `method`'s t, in ulp of T, against t = -(n·p + D)/(n·d) in long double on the same
// inputs (11 / 40 more bits than T).
template <class T, class Method>
raykit_test::ErrorSummary plane_t_errors(Method method, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<T> coordinate(-4, 4);
  std::vector<double> errors_in_ulp;
  for (int i = 0; i < 20000; ++i) {
    const Vec3<T> normal{coordinate(random), coordinate(random), coordinate(random)};
    if (raykit::length(normal) < 1) continue;
    const Vec3<T> point_on_plane{coordinate(random), coordinate(random), coordinate(random)};
    const auto plane = raykit::plane_from_point_normal(point_on_plane, normal);
    const Ray<T> ray{{coordinate(random), coordinate(random), coordinate(random)},
                     {coordinate(random), coordinate(random), coordinate(random)}, -1000, 1000};
    const T cosine = std::abs(raykit::dot(normal, ray.dir)) /
                     (raykit::length(normal) * raykit::length(ray.dir));
    const T distance = std::abs(raykit::dot(normal, ray.origin) + plane.d) / raykit::length(normal);
    if (cosine < T(0.1) || distance < 1) continue;
    const auto hit = raykit::intersect(ray, plane, method);
    REQUIRE(hit);
    const auto n = raykit::convert<long double>(plane.normal);
    const long double reference =
        -(raykit::dot(n, raykit::convert<long double>(ray.origin)) + plane.d) /
        raykit::dot(n, raykit::convert<long double>(ray.dir));
    errors_in_ulp.push_back(raykit_test::error_in_ulp(hit->t, reference));
  }
  REQUIRE(errors_in_ulp.size() > 5000);
  return raykit_test::summarize(errors_in_ulp);
}

// naive: each dot product carries at most 3 eps relative to its magnitude sum, so the error

}  // namespace plane_cases
