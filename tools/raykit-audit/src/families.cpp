#include "families.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "raykit/oracle.hpp"
#include "raykit/raykit.hpp"
#include "support/oracle_families.hpp"
#include "support/oracle_suite.hpp"

namespace raykit_audit {

namespace {

using raykit::PolygonView;
using raykit::Ray;
using raykit_test::Random;
using raykit_test::ulp_error;
namespace families = raykit_test::families;
namespace oracle = raykit::oracle;

// The rows of one family in one precision, created on first use, only for selected methods.
class FamilyTally {
 public:
  FamilyTally(const Selection& selection, std::string primitive, std::string family, std::string precision)
      : selection_(selection),
        primitive_(std::move(primitive)),
        family_(std::move(family)),
        precision_(std::move(precision)) {}

  // nullptr when the method is not selected.
  FamilyResult* method(const std::string& name, bool exact) {
    if (!selection_.wants_method(name)) return nullptr;
    for (FamilyResult& row : rows_) {
      if (row.method == name) return &row;
    }
    rows_.push_back(FamilyResult{primitive_, family_, name, precision_, exact, 0, 0, {}});
    return &rows_.back();
  }
  std::vector<FamilyResult>& rows() { return rows_; }

 private:
  const Selection& selection_;
  std::string primitive_, family_, precision_;
  std::vector<FamilyResult> rows_;
};

// A method's answer against the oracle's: a disagreement when hit/miss differ, else the t error
// when both hit and t is comparable.
template <class T>
void record(FamilyResult& row, bool hit, T t, bool oracle_hit, bool compare_t, T oracle_t) {
  ++row.cases;
  if (hit != oracle_hit) {
    ++row.disagreements;
  } else if (hit && compare_t) {
    row.t_errors.push_back(ulp_error(t, oracle_t));
  }
}

template <class T, class Primitive, class Method>
void compare_method(FamilyTally& tally, const char* name, bool exact, const Ray<T>& ray, const Primitive& primitive,
                    Method method, bool oracle_hit, bool compare_t, T oracle_t) {
  FamilyResult* row = tally.method(name, exact);
  if (row == nullptr) return;
  const auto hit = raykit::intersect(ray, primitive, method);
  record<T>(*row, hit.has_value(), hit ? hit->t : T(0), oracle_hit, compare_t, oracle_t);
}

// Returns false when the case is not compared (the suite's rules: an exact t beyond T's range;
// polygon vertices that are not exactly coplanar).
template <class T>
bool check_triangle(FamilyTally& tally, const families::TriangleCase<T>& c) {
  const oracle::TriangleAnswer<T> o = oracle::intersect(c.ray, c.tri);
  if (o.hit && !std::isfinite(o.t)) return false;
  const bool off_plane_hit = o.hit && !o.coplanar;
  compare_method(tally, "moller_trumbore", false, c.ray, c.tri, raykit::moller_trumbore, o.hit, off_plane_hit, o.t);
  compare_method(tally, "watertight", false, c.ray, c.tri, raykit::watertight, o.hit, off_plane_hit, o.t);
  compare_method(tally, "projected", false, c.ray, c.tri, raykit::projected, o.hit, off_plane_hit, o.t);
  compare_method(tally, "exact", true, c.ray, c.tri, raykit::exact, o.hit, off_plane_hit, o.t);
  if (FamilyResult* row = tally.method("exact_half_open", true)) {
    // Half-open by design: it must hit every interior crossing strictly inside (tmin, tmax), may
    // hit any other off-plane hit of the closed triangle, and nothing else (the suite's rule).
    const auto hit = raykit::intersect(c.ray, c.tri, raykit::exact_half_open);
    const bool must_hit = o.hit && o.relation == oracle::Relation::interior && !o.t_at_bound;
    ++row->cases;
    if ((must_hit && !hit) || (hit && !off_plane_hit)) {
      ++row->disagreements;
    } else if (hit) {
      row->t_errors.push_back(ulp_error(hit->t, o.t));
    }
  }
  return true;
}

template <class T>
bool check_sphere(FamilyTally& tally, const families::SphereCase<T>& c) {
  const oracle::SphereAnswer<T> o = oracle::intersect(c.ray, c.sphere);
  if (o.hit && !std::isfinite(o.t)) return false;
  compare_method(tally, "naive", false, c.ray, c.sphere, raykit::naive, o.hit, true, o.t);
  compare_method(tally, "stable", false, c.ray, c.sphere, raykit::stable, o.hit, true, o.t);
  compare_method(tally, "exact", true, c.ray, c.sphere, raykit::exact, o.hit, true, o.t);
  return true;
}

template <class T>
bool check_plane(FamilyTally& tally, const families::PlaneCase<T>& c) {
  const oracle::PlaneAnswer<T> o = oracle::intersect(c.ray, c.plane);
  // a ray in the plane with tmin = -inf has no first point: only hit/miss is compared
  if (o.hit && !std::isfinite(o.t) && !o.in_plane) return false;
  const bool compare_t = o.hit && std::isfinite(o.t);
  compare_method(tally, "naive", false, c.ray, c.plane, raykit::naive, o.hit, compare_t, o.t);
  compare_method(tally, "exact", true, c.ray, c.plane, raykit::exact, o.hit, compare_t, o.t);
  return true;
}

template <class T>
bool check_polygon(FamilyTally& tally, const families::PolygonCase<T>& c) {
  const PolygonView<T> polygon{c.vertices.data(), c.vertices.size()};
  const oracle::PolygonAnswer<T> o = oracle::intersect(c.ray, polygon);
  if (!o.zero_area && !o.planar) return false;
  if (o.hit && !std::isfinite(o.t)) return false;
  compare_method(tally, "projected", false, c.ray, polygon, raykit::projected, o.hit, !o.coplanar, o.t);
  compare_method(tally, "triangulated", false, c.ray, polygon, raykit::triangulated, o.hit, !o.coplanar, o.t);
  compare_method(tally, "exact", true, c.ray, polygon, raykit::exact, o.hit, !o.coplanar, o.t);
  return true;
}

// Case i of a family comes from (seed, "audit/<id>/<precision>", i) alone, so a run with more
// cases extends a smaller one.
template <class T, class Case>
void run_family(const Selection& selection, const std::string& id, std::size_t cases, Case (*make)(Random&),
                bool (*check)(FamilyTally&, const Case&), FamilyRun& run) {
  const std::vector<std::string>& known = known_family_ids();
  if (std::find(known.begin(), known.end(), id) == known.end()) {
    throw std::logic_error("family " + id + " is missing from known_family_ids() (selection.cpp)");
  }
  const std::string primitive = id.substr(0, id.find('/'));
  const std::string precision = raykit_test::precision_name<T>();
  if (!selection.wants_family(primitive, id) || !selection.wants_precision(precision)) return;
  FamilyTally tally(selection, primitive, id, precision);
  const std::uint64_t stream = raykit_test::family_id("audit/" + id + "/" + precision);
  std::size_t out_of_range = 0, oracle_errors = 0;
  for (std::size_t index = 0; index < cases; ++index) {
    Random random(selection.seed, stream, index);
    const Case c = make(random);
    try {
      if (!check(tally, c)) ++out_of_range;
    } catch (const std::exception&) {
      ++oracle_errors;  // the oracle's two computations disagreed (an oracle bug): reported
    }
  }
  for (FamilyResult& row : tally.rows()) run.results.push_back(std::move(row));
  if (out_of_range > 0) {
    run.notes.push_back(id + " (" + precision + "): " + std::to_string(out_of_range) +
                        " cases not compared (exact t beyond the precision's range, or polygon vertices not "
                        "exactly coplanar)");
  }
  if (oracle_errors > 0) {
    run.notes.push_back(id + " (" + precision + "): " + std::to_string(oracle_errors) + " cases where the oracle threw");
  }
}

template <class T>
void run_precision(const Selection& selection, std::size_t cases, FamilyRun& run) {
  const auto family = [&](const char* id, auto make, auto check) { run_family<T>(selection, id, cases, make, check, run); };
  family("triangle/generic", &families::triangle_generic<T, Random>, &check_triangle<T>);
  family("triangle/edge", &families::triangle_edge<T, Random>, &check_triangle<T>);
  family("triangle/vertex", &families::triangle_vertex<T, Random>, &check_triangle<T>);
  family("triangle/coplanar", &families::triangle_coplanar<T, Random>, &check_triangle<T>);
  family("triangle/parallel", &families::triangle_parallel<T, Random>, &check_triangle<T>);
  family("triangle/bounds", &families::triangle_bounds<T, Random>, &check_triangle<T>);
  family("triangle/extreme", &families::triangle_extreme_scale<T, Random>, &check_triangle<T>);
  family("triangle/degenerate", &families::triangle_degenerate<T, Random>, &check_triangle<T>);
  family("sphere/generic", &families::sphere_generic<T, Random>, &check_sphere<T>);
  family("sphere/grazing", &families::sphere_grazing<T, Random>, &check_sphere<T>);
  family("sphere/far", &families::sphere_far<T, Random>, &check_sphere<T>);
  family("sphere/bounds", &families::sphere_bounds<T, Random>, &check_sphere<T>);
  family("sphere/extreme", &families::sphere_extreme_and_degenerate<T, Random>, &check_sphere<T>);
  family("plane/generic", &families::plane_generic<T, Random>, &check_plane<T>);
  family("plane/parallel", &families::plane_parallel<T, Random>, &check_plane<T>);
  family("plane/bounds", &families::plane_bounds<T, Random>, &check_plane<T>);
  family("plane/extreme", &families::plane_extreme_scale<T, Random>, &check_plane<T>);
  family("polygon/generic", &families::polygon_generic<T, Random>, &check_polygon<T>);
  family("polygon/edges", &families::polygon_edges_vertices<T, Random>, &check_polygon<T>);
  family("polygon/coplanar", &families::polygon_coplanar<T, Random>, &check_polygon<T>);
  family("polygon/degenerate", &families::polygon_degenerate<T, Random>, &check_polygon<T>);
}

}  // namespace

FamilyRun run_families(const Selection& selection, std::size_t cases) {
  FamilyRun run;
  run_precision<float>(selection, cases, run);
  run_precision<double>(selection, cases, run);
  return run;
}

}  // namespace raykit_audit
