#include "sphere_sweep.hpp"

#include <cmath>
#include <string>
#include <type_traits>

#include "raykit/oracle.hpp"
#include "raykit/sphere.hpp"
#include "support/oracle_suite.hpp"

namespace raykit_audit {

namespace {

using raykit::Ray;
using raykit::Sphere;
using raykit::Vec3;
using raykit_test::Random;

Vec3<double> random_unit_vector(Random& random) {
  for (;;) {
    const Vec3<double> v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const double length = std::sqrt(raykit::dot(v, v));
    if (length > 1e-3 && length <= 1) return v / length;
  }
}

template <class T, class Method>
void tally(const Selection& selection, std::vector<SweepResult>& row_of_ratio, std::size_t slot, const char* name,
           const Ray<T>& ray, const Sphere<T>& sphere, Method method, bool truth) {
  if (!selection.wants_method(name)) return;
  SweepResult& row = row_of_ratio[slot];
  row.method = name;
  ++row.cases;
  row.wrong += raykit::intersect(ray, sphere, method).has_value() != truth;
}

template <class T>
void sweep(const Selection& selection, std::size_t offsets, std::vector<SweepResult>& results) {
  const std::string precision = raykit_test::precision_name<T>();
  if (!selection.wants_precision(precision)) return;
  const int last_decade = std::is_same_v<T, float> ? 7 : 14;
  constexpr int steps_per_decade = 4;
  for (int step = steps_per_decade; step <= last_decade * steps_per_decade; ++step) {
    const double ratio = std::pow(10.0, double(step) / steps_per_decade);
    std::vector<SweepResult> rows(3, SweepResult{"", precision, ratio, 0, 0});
    Random random(selection.seed, raykit_test::family_id("audit/sphere sweep/" + precision), std::uint64_t(step));
    for (std::size_t i = 0; i < offsets; ++i) {
      const double offset = 0.5 + double(i) / double(offsets > 1 ? offsets - 1 : 1);
      const double radius = random.uniform(0.5, 2);
      const Vec3<double> origin{random.uniform(-10, 10), random.uniform(-10, 10), random.uniform(-10, 10)};
      const Vec3<double> u = random_unit_vector(random);
      Vec3<double> side = raykit::cross(u, random_unit_vector(random));
      side = side / std::sqrt(raykit::dot(side, side));
      const Vec3<double> center = origin + (ratio * radius) * u + (radius * offset) * side;
      const Sphere<T> sphere{raykit::convert<T>(center), static_cast<T>(radius)};
      Ray<T> ray;
      ray.origin = raykit::convert<T>(origin);
      ray.dir = raykit::convert<T>(u);
      const bool truth = raykit::oracle::intersect(ray, sphere).hit;
      tally(selection, rows, 0, "naive", ray, sphere, raykit::naive, truth);
      tally(selection, rows, 1, "stable", ray, sphere, raykit::stable, truth);
      tally(selection, rows, 2, "exact", ray, sphere, raykit::exact, truth);
    }
    for (SweepResult& row : rows) {
      if (row.cases > 0) results.push_back(row);
    }
  }
}

}  // namespace

std::vector<SweepResult> run_sphere_sweep(const Selection& selection, std::size_t offsets) {
  std::vector<SweepResult> results;
  if (!selection.wants_family("sphere", "sphere/far")) return results;
  sweep<float>(selection, offsets, results);
  sweep<double>(selection, offsets, results);
  return results;
}

}  // namespace raykit_audit
