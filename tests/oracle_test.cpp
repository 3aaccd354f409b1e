// [oracle]: seeded random families, float and double, checked case by case against the CGAL
// exact oracle (lib/oracle, raykit::oracle), DESIGN.md section 4 and issue "exact".
//
// Required (asserted): zero disagreements for every exact method — triangle exact, classify,
// exact_half_open (wherever it must agree with exact), sphere, plane and polygon exact — and
// their t and barycentrics within 2 ulp of the oracle's correctly rounded values for every hit
// that is not coplanar. Reported (a table per family and precision, printed as a Catch2
// warning, never asserted): the fast methods' disagreement rate and worst t error in ulp.
//
//   RAYKIT_ORACLE_CASES=N   cases per family and precision (default 100000)
//   RAYKIT_ORACLE_SEED=S    base seed (default 20240611)
//   RAYKIT_ORACLE_ONLY=i    run case i of every family only (replays a reported failure)
// e.g. RAYKIT_ORACLE_CASES=1000000 ./build/tests/oracle_test "[oracle]"; every failure prints
// its family, precision, seed, case index and the inputs in hexadecimal floating point.
//
// The families build their degenerate cases exactly: points on edges are a + s (b - a) with s
// dyadic and every coordinate on a grid coarse enough that the sum, and the direction
// target - origin, are exact in T; coplanar rays live in lattice planes p0 + i u + j v with
// integer u, v; tangent rays and rays with an exact root come from Pythagorean quadruples.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "raykit/oracle.hpp"
#include "raykit/raykit.hpp"
#include "support/hexfloat.hpp"
#include "support/oracle_families.hpp"
#include "support/oracle_suite.hpp"

using raykit::Plane;
using raykit::PolygonView;
using raykit::Ray;
using raykit::Sphere;
using raykit::Triangle;
using raykit::Vec3;
using raykit_test::hex;
using raykit_test::MethodTally;
using raykit_test::next_down;
using raykit_test::next_up;
using raykit_test::Random;
using raykit_test::Tally;
using raykit_test::ulp_error;

namespace oracle = raykit::oracle;
using namespace raykit_test::families;

namespace {

// ---- comparisons ----------------------------------------------------------------------------

const char* relation_name(raykit::TriangleRelation relation) {
  switch (relation) {
    case raykit::TriangleRelation::miss: return "miss";
    case raykit::TriangleRelation::interior: return "interior";
    case raykit::TriangleRelation::edge: return "edge";
    case raykit::TriangleRelation::vertex: return "vertex";
    case raykit::TriangleRelation::coplanar: return "coplanar";
  }
  return "?";
}

template <class Hit>
const char* verdict(const Hit& hit) {
  return hit.has_value() ? "hit" : "miss";
}

// The fast methods: hit/miss against the oracle and t error where both hit off-plane.
template <class T, class Hit>
void tally_fast(MethodTally& m, const Hit& hit, bool oracle_hit, bool compare_t, T oracle_t) {
  ++m.cases;
  if (hit.has_value() != oracle_hit) {
    ++m.disagreements;
    return;
  }
  if (hit && compare_t) {
    ++m.t_compared;
    m.worst_t_ulp = std::max(m.worst_t_ulp, ulp_error(hit->t, oracle_t));
  }
}

// An exact method's t (and barycentrics) against the oracle: <= 2 ulp, else a failure.
template <class T>
bool accurate(MethodTally& m, T t, T oracle_t, std::initializer_list<std::array<T, 2>> weights,
              std::string* what) {
  bool ok = true;
  const double t_error = ulp_error(t, oracle_t);
  ++m.t_compared;
  m.worst_t_ulp = std::max(m.worst_t_ulp, t_error);
  if (t_error > 2) {
    ok = false;
    *what += " t " + hex(t) + " vs exact " + hex(oracle_t) + " (" + std::to_string(t_error) + " ulp);";
  }
  for (const auto& w : weights) {
    const double error = ulp_error(w[0], w[1]);
    m.worst_barycentric_ulp = std::max(m.worst_barycentric_ulp, error);
    if (error > 2) {
      ok = false;
      *what += " barycentric " + hex(w[0]) + " vs exact " + hex(w[1]) + " (" + std::to_string(error) + " ulp);";
    }
  }
  if (!ok) ++m.accuracy_failures;
  return ok;
}

// DESIGN.md section 3: an exact hit whose t exceeds T's range (the oracle rounds it to +-inf) is
// reported at t = +-max.
template <class T, class Hit>
void check_hit_at_max(Tally& tally, const char* method, const std::optional<Hit>& hit, T oracle_t,
                      const std::string& described) {
  MethodTally& m = tally.method(method, true);
  ++m.cases;
  if (!hit) ++m.disagreements;
  if (!hit || hit->t != std::copysign(std::numeric_limits<T>::max(), oracle_t))
    tally.failure(std::string(method) + ": a t beyond T's range must be a hit at +-max, got " + verdict(hit) + "; " +
                  described);
}

// ---- triangles ------------------------------------------------------------------------------

template <class T>
void check_triangle(Tally& tally, const std::string& where, const TriangleCase<T>& c) {
  const Ray<T>& ray = c.ray;
  const Triangle<T>& tri = c.tri;
  const oracle::TriangleAnswer<T> o = oracle::intersect(ray, tri);
  const auto describe = [&] {
    return where + "\n  " + hex(ray) + "\n  " + hex(tri) + "\n" + oracle::explain(ray, tri);
  };
  if (o.hit && !std::isfinite(o.t)) {
    check_hit_at_max(tally, "triangle exact", raykit::intersect(ray, tri, raykit::exact), o.t, describe());
    return;
  }
  const bool off_plane_hit = o.hit && !o.coplanar;

  {  // exact: agrees with CGAL on every input; t, barycentrics within 2 ulp off the plane
    MethodTally& m = tally.method("triangle exact", true);
    ++m.cases;
    const auto hit = raykit::intersect(ray, tri, raykit::exact);
    if (hit.has_value() != o.hit) {
      ++m.disagreements;
      tally.failure(std::string("triangle exact: ") + verdict(hit) + ", oracle " +
                    (o.hit ? "hit" : "miss") + "; " + describe());
    } else if (hit && off_plane_hit) {
      std::string what;
      if (!accurate<T>(m, hit->t, o.t, {{hit->b0, o.b0}, {hit->b1, o.b1}, {hit->b2, o.b2}}, &what)) {
        tally.failure("triangle exact:" + what + " " + describe());
      }
    } else if (hit) {  // coplanar: reported, not asserted beyond the range
      MethodTally& coplanar = tally.method("triangle exact, coplanar t", false);
      ++coplanar.cases;
      ++coplanar.t_compared;
      coplanar.worst_t_ulp = std::max(coplanar.worst_t_ulp, ulp_error(hit->t, o.t));
      if (!(ray.tmin <= hit->t && hit->t <= ray.tmax)) {
        tally.failure("triangle exact: coplanar t " + hex(hit->t) + " outside [tmin, tmax]; " + describe());
      }
    }
  }
  {  // classify
    MethodTally& m = tally.method("classify", true);
    ++m.cases;
    const char* relation = relation_name(raykit::classify(ray, tri));
    if (std::string(relation) != oracle::name(o.relation)) {
      ++m.disagreements;
      tally.failure(std::string("classify: ") + relation + ", oracle " + oracle::name(o.relation) +
                    "; " + describe());
    }
  }
  {  // exact_half_open: its hits are exact's off-plane hits (same t, barycentrics); it must hit
     // every interior crossing strictly inside (tmin, tmax); elsewhere it may decide either way
    MethodTally& m = tally.method("exact_half_open", true);
    const auto hit = raykit::intersect(ray, tri, raykit::exact_half_open);
    const bool must_hit = o.hit && o.relation == oracle::Relation::interior && !o.t_at_bound;
    const bool may_hit = off_plane_hit;
    ++m.cases;
    if ((must_hit && !hit) || (hit && !may_hit)) {
      ++m.disagreements;
      tally.failure(std::string("exact_half_open: ") + verdict(hit) + ", oracle " +
                    oracle::name(o.relation) + (o.t_at_bound ? " at a bound" : "") + "; " +
                    describe());
    } else if (hit) {
      std::string what;
      if (!accurate<T>(m, hit->t, o.t, {{hit->b0, o.b0}, {hit->b1, o.b1}, {hit->b2, o.b2}}, &what)) {
        tally.failure("exact_half_open:" + what + " " + describe());
      }
    }
  }
  tally_fast(tally.method("moller_trumbore", false), raykit::intersect(ray, tri, raykit::moller_trumbore),
             o.hit, off_plane_hit, o.t);
  tally_fast(tally.method("watertight", false), raykit::intersect(ray, tri, raykit::watertight), o.hit,
             off_plane_hit, o.t);
  tally_fast(tally.method("projected", false), raykit::intersect(ray, tri, raykit::projected), o.hit,
             off_plane_hit, o.t);
}

// ---- spheres --------------------------------------------------------------------------------

template <class T>
void check_sphere(Tally& tally, const std::string& where, const SphereCase<T>& c) {
  const oracle::SphereAnswer<T> o = oracle::intersect(c.ray, c.sphere);
  const auto describe = [&] {
    return where + "\n  " + hex(c.ray) + "\n  " + hex(c.sphere) + "\n  oracle: " +
           (o.hit ? "hit t " + hex(o.t) + (o.entering ? " entering" : " leaving") : std::string("miss")) +
           (o.tangent ? ", tangent" : "") + (o.t_at_bound ? ", at a bound" : "");
  };
  if (o.hit && !std::isfinite(o.t)) {
    check_hit_at_max(tally, "sphere exact", raykit::intersect(c.ray, c.sphere, raykit::exact), o.t, describe());
    return;
  }
  {
    MethodTally& m = tally.method("sphere exact", true);
    ++m.cases;
    const auto hit = raykit::intersect(c.ray, c.sphere, raykit::exact);
    if (hit.has_value() != o.hit) {
      ++m.disagreements;
      tally.failure(std::string("sphere exact: ") + verdict(hit) + "; " + describe());
    } else if (hit) {
      std::string what;
      const bool ok = accurate<T>(m, hit->t, o.t, {}, &what);
      if (hit->entering != o.entering) what += " entering " + std::to_string(hit->entering) + ";";
      if (!ok || hit->entering != o.entering) tally.failure("sphere exact:" + what + " " + describe());
    }
  }
  tally_fast(tally.method("sphere naive", false), raykit::intersect(c.ray, c.sphere, raykit::naive), o.hit,
             true, o.t);
  tally_fast(tally.method("sphere stable", false), raykit::intersect(c.ray, c.sphere, raykit::stable), o.hit,
             true, o.t);
}

// ---- planes ---------------------------------------------------------------------------------

template <class T>
void check_plane(Tally& tally, const std::string& where, const PlaneCase<T>& c) {
  const oracle::PlaneAnswer<T> o = oracle::intersect(c.ray, c.plane);
  const auto describe = [&] {
    return where + "\n  " + hex(c.ray) + "\n  " + hex(c.plane) + "\n  oracle: " +
           (o.hit ? "hit t " + hex(o.t) : std::string("miss")) + (o.parallel ? ", parallel" : "") +
           (o.in_plane ? ", in the plane" : "");
  };
  // A ray lying in the plane with tmin = -inf has no first point (the oracle says t = -inf);
  // only the hit is compared then.
  const bool compare_t = o.hit && std::isfinite(o.t);
  if (o.hit && !std::isfinite(o.t) && !o.in_plane) {
    check_hit_at_max(tally, "plane exact", raykit::intersect(c.ray, c.plane, raykit::exact), o.t, describe());
    return;
  }
  {
    MethodTally& m = tally.method("plane exact", true);
    ++m.cases;
    const auto hit = raykit::intersect(c.ray, c.plane, raykit::exact);
    if (hit.has_value() != o.hit) {
      ++m.disagreements;
      tally.failure(std::string("plane exact: ") + verdict(hit) + "; " + describe());
    } else if (hit && compare_t) {
      std::string what;
      if (!accurate<T>(m, hit->t, o.t, {}, &what)) tally.failure("plane exact:" + what + " " + describe());
    }
  }
  tally_fast(tally.method("plane naive", false), raykit::intersect(c.ray, c.plane, raykit::naive), o.hit,
             compare_t, o.t);
}

// ---- polygons -------------------------------------------------------------------------------

template <class T>
void check_polygon(Tally& tally, const std::string& where, const PolygonCase<T>& c) {
  const PolygonView<T> polygon{c.vertices.data(), c.vertices.size()};
  const oracle::PolygonAnswer<T> o = oracle::intersect(c.ray, polygon);
  const auto describe = [&] {
    return where + "\n  " + hex(c.ray) + "\n  " + hex(polygon) + "\n  oracle: " +
           (o.hit ? "hit t " + hex(o.t) : std::string("miss")) + (o.zero_area ? ", zero area" : "") +
           (o.coplanar ? ", coplanar" : "") + (o.on_boundary ? ", on the boundary" : "");
  };
  if (!o.zero_area && !o.planar) {
    tally.note(where + ": vertices not exactly coplanar, not compared");
    return;
  }
  if (o.hit && !std::isfinite(o.t)) {
    check_hit_at_max(tally, "polygon exact", raykit::intersect(c.ray, polygon, raykit::exact), o.t, describe());
    return;
  }
  {
    MethodTally& m = tally.method("polygon exact", true);
    ++m.cases;
    const auto hit = raykit::intersect(c.ray, polygon, raykit::exact);
    if (hit.has_value() != o.hit) {
      ++m.disagreements;
      tally.failure(std::string("polygon exact: ") + verdict(hit) + "; " + describe());
    } else if (hit && !o.coplanar) {
      std::string what;
      if (!accurate<T>(m, hit->t, o.t, {}, &what)) tally.failure("polygon exact:" + what + " " + describe());
    }
  }
  tally_fast(tally.method("polygon projected", false), raykit::intersect(c.ray, polygon, raykit::projected),
             o.hit, !o.coplanar, o.t);
  tally_fast(tally.method("polygon triangulated", false),
             raykit::intersect(c.ray, polygon, raykit::triangulated), o.hit, !o.coplanar, o.t);
}

// ---- the driver -----------------------------------------------------------------------------

template <class T, class Make, class Check>
void run_family(const std::string& family, Make&& make, Check&& check) {
  const std::string precision = raykit_test::precision_name<T>();
  Tally tally(family, precision);
  const std::uint64_t id = raykit_test::family_id(family + "/" + precision);
  const std::uint64_t only = raykit_test::environment_number("RAYKIT_ORACLE_ONLY", ~std::uint64_t(0));
  const std::size_t first = only == ~std::uint64_t(0) ? 0 : static_cast<std::size_t>(only);
  const std::size_t last = only == ~std::uint64_t(0) ? raykit_test::oracle_cases() : first + 1;
  for (std::size_t index = first; index < last; ++index) {
    Random random(raykit_test::oracle_seed(), id, index);
    const auto c = make(random);
    const std::string where = "family \"" + family + "\", " + precision + ", RAYKIT_ORACLE_SEED=" +
                              std::to_string(raykit_test::oracle_seed()) + " RAYKIT_ORACLE_ONLY=" +
                              std::to_string(index);
    try {
      check(tally, where, c);
    } catch (const std::exception& error) {
      tally.failure(where + ": threw " + error.what());
    }
  }
  WARN(tally.table());
  for (const std::string& example : tally.examples()) UNSCOPED_INFO(example);
  CHECK(tally.failures() == 0);
}

}  // namespace

// ---- the suites -----------------------------------------------------------------------------

#define RAYKIT_TRIANGLE_FAMILY(title, generator)                                              \
  TEMPLATE_TEST_CASE("oracle: triangles, " title, "[oracle][triangle]", float, double) {      \
    run_family<TestType>("triangle " title, generator<TestType, Random>, check_triangle<TestType>);    \
  }

RAYKIT_TRIANGLE_FAMILY("generic", triangle_generic)
RAYKIT_TRIANGLE_FAMILY("aimed at an edge", triangle_edge)
RAYKIT_TRIANGLE_FAMILY("aimed at a vertex", triangle_vertex)
RAYKIT_TRIANGLE_FAMILY("coplanar and nearly coplanar", triangle_coplanar)
RAYKIT_TRIANGLE_FAMILY("parallel and nearly parallel", triangle_parallel)
RAYKIT_TRIANGLE_FAMILY("behind the origin, t exactly at tmin or tmax", triangle_bounds)
RAYKIT_TRIANGLE_FAMILY("tiny and huge coordinates", triangle_extreme_scale)
RAYKIT_TRIANGLE_FAMILY("degenerate triangles", triangle_degenerate)

#define RAYKIT_SPHERE_FAMILY(title, generator)                                              \
  TEMPLATE_TEST_CASE("oracle: spheres, " title, "[oracle][sphere]", float, double) {        \
    run_family<TestType>("sphere " title, generator<TestType, Random>, check_sphere<TestType>);      \
  }

RAYKIT_SPHERE_FAMILY("generic", sphere_generic)
RAYKIT_SPHERE_FAMILY("grazing and tangent", sphere_grazing)
RAYKIT_SPHERE_FAMILY("far and small", sphere_far)
RAYKIT_SPHERE_FAMILY("behind the origin, roots exactly at tmin or tmax", sphere_bounds)
RAYKIT_SPHERE_FAMILY("tiny and huge coordinates, degenerate spheres", sphere_extreme_and_degenerate)

#define RAYKIT_PLANE_FAMILY(title, generator)                                            \
  TEMPLATE_TEST_CASE("oracle: planes, " title, "[oracle][plane]", float, double) {       \
    run_family<TestType>("plane " title, generator<TestType, Random>, check_plane<TestType>);     \
  }

RAYKIT_PLANE_FAMILY("generic", plane_generic)
RAYKIT_PLANE_FAMILY("parallel, nearly parallel and in the plane", plane_parallel)
RAYKIT_PLANE_FAMILY("behind the origin, t exactly at tmin or tmax", plane_bounds)
RAYKIT_PLANE_FAMILY("tiny and huge coordinates", plane_extreme_scale)

#define RAYKIT_POLYGON_FAMILY(title, generator)                                              \
  TEMPLATE_TEST_CASE("oracle: polygons, " title, "[oracle][polygon]", float, double) {       \
    run_family<TestType>("polygon " title, generator<TestType, Random>, check_polygon<TestType>);     \
  }

RAYKIT_POLYGON_FAMILY("generic (convex, star-shaped, self-intersecting)", polygon_generic)
RAYKIT_POLYGON_FAMILY("aimed at edges and vertices", polygon_edges_vertices)
RAYKIT_POLYGON_FAMILY("coplanar and nearly coplanar", polygon_coplanar)
RAYKIT_POLYGON_FAMILY("degenerate polygons", polygon_degenerate)
