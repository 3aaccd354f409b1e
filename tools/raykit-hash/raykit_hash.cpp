// raykit-hash: a fingerprint of every method's results, for refactors that must not change them.
//
// For each primitive, method and precision it runs the oracle case families of tests/support
// (the same constructions as the [oracle] suite) and a family of raw random inputs (special
// values, subnormals, huge and random bit patterns), and folds every result bit into a 64-bit
// hash: hit or miss, t, the barycentrics, SphereHit::entering, classify's relation, the rays of
// spawn_ray / spawn_ray_to at triangle and sphere hits, barycentric(). Two builds that print
// the same table compute the same bits on every case.
//
// Two columns allow the changes a refactor may make on purpose: "decisions" hashes hit/miss
// (and classify, entering) only, and "canonical" counts an exact hit whose t is +-max (the rule
// for a t beyond T's range) as the miss it used to be; "max" counts those hits.
//
//   raykit-hash [--cases N] [--seed S] [--oracle N] [--no-triangle-oracle] [--dump FILE]
//               [--show-disagreements] [--trace ROW]
//
// --oracle N compares the t of the exact methods' hits with the CGAL oracle's correctly rounded
// t on the first N cases of every family and prints how many ulps they are off; --dump writes
// those distances (one byte per exact hit of sphere, plane and polygon, capped at 255) so two
// builds can be compared case by case (tools/raykit-hash/compare_dumps.py).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raykit/oracle.hpp"
#include "raykit/raykit.hpp"
#include "support/oracle_families.hpp"
#include "support/oracle_suite.hpp"

namespace {

using namespace raykit;
namespace families = raykit_test::families;
using raykit_test::Random;
using families::PlaneCase;
using families::PolygonCase;
using families::SphereCase;
using families::TriangleCase;

struct Hash {
  std::uint64_t value = 0x9e3779b97f4a7c15ULL;
  void add(std::uint64_t x) {
    value ^= x + 0x9e3779b97f4a7c15ULL + (value << 6) + (value >> 2);
    value *= 0xbf58476d1ce4e5b9ULL;
    value ^= value >> 31;
  }
  // Every NaN counts as one value: which NaN payload and sign an operation on NaN inputs
  // returns depends on the order the compiler gives its operands (x86 returns the first
  // operand's NaN), not on the algorithm.
  template <class T>
  void add_bits(T x) {
    if (std::isnan(x)) x = std::numeric_limits<T>::quiet_NaN();
    if constexpr (sizeof(T) == 4) {
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      add(bits);
    } else {
      std::uint64_t bits;
      std::memcpy(&bits, &x, 8);
      add(bits);
    }
  }
  template <class T>
  void add_vec(const Vec3<T>& v) {
    add_bits(v.x);
    add_bits(v.y);
    add_bits(v.z);
  }
};

struct Row {
  Hash full, decisions, canonical;
  std::uint64_t cases = 0, hits = 0, max_hits = 0;
  // ulp distance to the oracle's t: 0, 1, 2, more; and hits the oracle calls misses or
  // misses it calls hits (both must stay 0 for the exact methods)
  std::uint64_t ulps[4] = {0, 0, 0, 0};
  std::uint64_t oracle_cases = 0, decision_disagreements = 0;
};

std::map<std::string, Row> rows;
std::FILE* dump = nullptr;
bool show_disagreements = false;
bool oracle_for_triangles = true;
std::string traced_row;  // --trace ROW: every result of that row, one line each
std::uint64_t input_cases = 0;

template <class T>
const char* precision_name() {
  return sizeof(T) == 4 ? "float" : "double";
}

template <class T>
bool is_max(T t) {
  return std::abs(t) == std::numeric_limits<T>::max();
}

// Ordered integer distance between two values of T (ulps).
template <class T>
std::uint64_t ulp_distance(T x, T y) {
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  const auto ordered = [](T v) {
    Bits bits;
    std::memcpy(&bits, &v, sizeof v);
    return bits < 0 ? static_cast<long double>(std::numeric_limits<Bits>::min()) - bits
                    : static_cast<long double>(bits);
  };
  const long double d = std::abs(ordered(x) - ordered(y));
  return d > 1e18L ? ~0ULL : static_cast<std::uint64_t>(d);
}

// Records one result: `hit` and its payload (bits), plus an optional exact t to compare.
template <class T>
void record(Row& row, bool hit, const std::vector<std::uint64_t>& payload, T t, bool exact_method,
            const std::optional<std::pair<bool, T>>& oracle, bool dumped) {
  if (!traced_row.empty() && &row == &rows[traced_row]) {
    std::printf("trace %llu %d %a", static_cast<unsigned long long>(row.cases), hit, static_cast<double>(t));
    for (std::uint64_t p : payload) std::printf(" %016llx", static_cast<unsigned long long>(p));
    std::printf("\n");
  }
  ++row.cases;
  row.full.add(hit);
  row.decisions.add(hit);
  const bool at_max = exact_method && hit && is_max(t);
  row.canonical.add(hit && !at_max);
  if (hit) {
    ++row.hits;
    if (at_max) ++row.max_hits;
    for (std::uint64_t p : payload) row.full.add(p);
    if (!at_max)
      for (std::uint64_t p : payload) row.canonical.add(p);
  }
  if (oracle) {
    ++row.oracle_cases;
    if (oracle->first != hit) {
      ++row.decision_disagreements;
      if (show_disagreements) std::printf("  disagreement: raykit %s, oracle %s (t = %a, oracle t = %a)\n", hit ? "hit" : "miss", oracle->first ? "hit" : "miss", static_cast<double>(t), static_cast<double>(oracle->second));
    }
    if (hit && oracle->first) {
      // the oracle rounds a t beyond T's range to infinity; the rule returns +-max
      const T expected = std::isinf(oracle->second) ? std::copysign(std::numeric_limits<T>::max(), oracle->second)
                                                    : oracle->second;
      const std::uint64_t d = ulp_distance(t, expected);
      ++row.ulps[d > 2 ? 3 : d];
      if (dumped && dump != nullptr) std::fputc(static_cast<int>(d > 255 ? 255 : d), dump);
    }
  }
}

template <class T>
std::uint64_t bits_of(T x) {
  Hash h;
  h.add_bits(x);
  return h.value;
}

template <class T>
std::vector<std::uint64_t> triangle_payload(const Triangle<T>& tri, const std::optional<TriangleHit<T>>& hit,
                                            bool spawn) {
  std::vector<std::uint64_t> p;
  if (!hit) return p;
  p = {bits_of(hit->t), bits_of(hit->b0), bits_of(hit->b1), bits_of(hit->b2)};
  if (spawn) {
    const Vec3<T> direction{T(0.25), T(-0.5), T(1)};
    const Ray<T> r = spawn_ray(tri, *hit, direction);
    const Ray<T> s = spawn_ray_to(tri, *hit, Vec3<T>{T(3), T(2), T(-1)});
    Hash h;
    h.add_vec(r.origin);
    h.add_vec(r.dir);
    h.add_bits(r.tmin);
    h.add_bits(r.tmax);
    h.add_vec(s.origin);
    h.add_vec(s.dir);
    h.add_bits(s.tmin);
    h.add_bits(s.tmax);
    p.push_back(h.value);
  }
  return p;
}

// Records one result in its method's row and in that method's row for the case's family;
// `dumped`: the method's row writes its ulp distance to --dump. `decision`, when given, is
// folded into the decisions hash of both rows (classify's relation, the sphere's entering).
template <class T>
void record_method(const std::string& prefix, const char* name, const std::string& family, bool hit,
                   const std::vector<std::uint64_t>& payload, T t, bool exact_method,
                   const std::optional<std::pair<bool, T>>& oracle, bool dumped,
                   std::optional<std::uint64_t> decision = std::nullopt) {
  for (const std::string key : {prefix + name, prefix + name + "  [" + family + "]"}) {
    Row& row = rows[key];
    record<T>(row, hit, payload, t, exact_method, oracle, dumped && key == prefix + name);
    if (decision) row.decisions.add(*decision);
  }
}

// The payload of a hit that is only its t.
template <class Hit>
std::vector<std::uint64_t> t_payload(const std::optional<Hit>& hit) {
  if (!hit) return {};
  return {bits_of(hit->t)};
}

Cull cull_of(std::size_t index) { return index % 5 == 3 ? Cull::back : index % 5 == 4 ? Cull::front : Cull::none; }

template <class T>
void run_triangle(const std::string& family, const TriangleCase<T>& c, std::size_t index, bool oracle_here) {
  const std::string prefix = std::string("triangle/") + precision_name<T>() + "/";
  const Cull cull = cull_of(index);
  std::optional<std::pair<bool, T>> answer;
  if (oracle_here && oracle_for_triangles && cull == Cull::none) {
    const auto o = oracle::intersect(c.ray, c.tri);
    answer = std::make_pair(o.hit, o.t);
  }
  const auto go = [&](const char* name, const std::optional<TriangleHit<T>>& hit, bool exact_method,
                      const std::optional<std::pair<bool, T>>& o) {
    record_method<T>(prefix, name, family, hit.has_value(), triangle_payload(c.tri, hit, true),
                     hit ? hit->t : T(0), exact_method, o, false);
  };
  go("moller_trumbore", intersect(c.ray, c.tri, moller_trumbore, cull), false, std::nullopt);
  go("watertight", intersect(c.ray, c.tri, watertight, cull), false, std::nullopt);
  go("projected", intersect(c.ray, c.tri, projected, cull), false, std::nullopt);
  go("exact", intersect(c.ray, c.tri, exact, cull), true, answer);
  go("exact_half_open", intersect(c.ray, c.tri, exact_half_open, cull), true, std::nullopt);
  const TriangleRelation relation = classify(c.ray, c.tri);
  record_method<T>(prefix, "classify", family, relation != TriangleRelation::miss,
                   {static_cast<std::uint64_t>(relation)}, T(0), false, std::nullopt, false,
                   static_cast<std::uint64_t>(relation));
  // barycentric() of the point the ray's t = 1 reaches (any point: the formula is hashed)
  const Vec3<T> p = c.ray.origin + c.ray.dir;
  const std::array<T, 3> b = barycentric(p, c.tri.a, c.tri.b, c.tri.c);
  Row& bary = rows[prefix + "barycentric()"];
  record<T>(bary, true, {bits_of(b[0]), bits_of(b[1]), bits_of(b[2])}, T(0), false, std::nullopt, false);
}

template <class T>
void run_sphere(const std::string& family, const SphereCase<T>& c, bool oracle_here) {
  const std::string prefix = std::string("sphere/") + precision_name<T>() + "/";
  std::optional<std::pair<bool, T>> answer;
  if (oracle_here) {
    const auto o = oracle::intersect(c.ray, c.sphere);
    answer = std::make_pair(o.hit, o.t);
  }
  const auto go = [&](const char* name, const std::optional<SphereHit<T>>& hit, bool exact_method) {
    std::vector<std::uint64_t> payload;
    if (hit) {
      payload = {bits_of(hit->t), static_cast<std::uint64_t>(hit->entering)};
      const Ray<T> r = spawn_ray(c.sphere, c.ray, *hit, Vec3<T>{T(0.25), T(-0.5), T(1)});
      Hash h;
      h.add_vec(r.origin);
      h.add_vec(r.dir);
      payload.push_back(h.value);
    }
    record_method<T>(prefix, name, family, hit.has_value(), payload, hit ? hit->t : T(0), exact_method,
                     exact_method ? answer : std::nullopt, exact_method,
                     hit ? std::optional<std::uint64_t>(hit->entering) : std::nullopt);
  };
  go("naive", intersect(c.ray, c.sphere, naive), false);
  go("stable", intersect(c.ray, c.sphere, stable), false);
  go("exact", intersect(c.ray, c.sphere, exact), true);
}

template <class T>
void run_plane(const std::string& family, const PlaneCase<T>& c, bool oracle_here) {
  const std::string prefix = std::string("plane/") + precision_name<T>() + "/";
  std::optional<std::pair<bool, T>> answer;
  if (oracle_here) {
    const auto o = oracle::intersect(c.ray, c.plane);
    answer = std::make_pair(o.hit, o.t);
    // a line lying in the plane: the oracle's t is -inf (DESIGN: raykit returns 0 or tmax)
    if (o.hit && std::isinf(o.t) && o.in_plane) answer.reset();
  }
  const auto go = [&](const char* name, const std::optional<PlaneHit<T>>& hit, bool exact_method) {
    record_method<T>(prefix, name, family, hit.has_value(), t_payload(hit), hit ? hit->t : T(0), exact_method,
                     exact_method ? answer : std::nullopt, exact_method);
  };
  go("naive", intersect(c.ray, c.plane, naive), false);
  const auto exact_hit = intersect(c.ray, c.plane, exact);
  if (show_disagreements && answer && answer->first != exact_hit.has_value())
    std::printf("  plane case: o %a %a %a d %a %a %a [%a, %a] n %a %a %a D %a\n", double(c.ray.origin.x), double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.dir.x), double(c.ray.dir.y), double(c.ray.dir.z), double(c.ray.tmin), double(c.ray.tmax), double(c.plane.normal.x), double(c.plane.normal.y), double(c.plane.normal.z), double(c.plane.d));
  go("exact", exact_hit, true);
}

template <class T>
void run_polygon(const std::string& family, const PolygonCase<T>& c, bool oracle_here) {
  const std::string prefix = std::string("polygon/") + precision_name<T>() + "/";
  const PolygonView<T> view{c.vertices.data(), c.vertices.size()};
  std::optional<std::pair<bool, T>> answer;
  if (oracle_here) {
    const auto o = oracle::intersect(c.ray, view);
    // the oracle's plane of a non-planar polygon passes through the vertex average, raykit's
    // through vertex 0 (DESIGN section 3): compare planar polygons only
    if (o.planar || o.zero_area) answer = std::make_pair(o.hit, o.t);
  }
  const auto go = [&](const char* name, const std::optional<PolygonHit<T>>& hit, bool exact_method) {
    record_method<T>(prefix, name, family, hit.has_value(), t_payload(hit), hit ? hit->t : T(0), exact_method,
                     exact_method ? answer : std::nullopt, exact_method);
  };
  go("projected", intersect(c.ray, view, projected), false);
  go("triangulated", intersect(c.ray, view, triangulated), false);
  const auto exact_hit = intersect(c.ray, view, exact);
  if (show_disagreements && answer && answer->first != exact_hit.has_value()) {
    std::printf("  polygon case: o %a %a %a d %a %a %a [%a, %a]", double(c.ray.origin.x), double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.dir.x), double(c.ray.dir.y), double(c.ray.dir.z), double(c.ray.tmin), double(c.ray.tmax));
    for (const auto& v : c.vertices) std::printf(" (%a %a %a)", double(v.x), double(v.y), double(v.z));
    std::printf("\n");
  }
  go("exact", exact_hit, true);
  std::vector<std::array<std::size_t, 3>> triangles;
  const TriangulationOutcome outcome = triangulate(view, triangles);
  Hash h;
  h.add(static_cast<std::uint64_t>(outcome));
  for (const auto& t : triangles) {
    h.add(t[0]);
    h.add(t[1]);
    h.add(t[2]);
  }
  record<T>(rows[prefix + "triangulate()"], true, {h.value}, T(0), false, std::nullopt, false);
}

// Raw inputs: every coordinate drawn from special values, subnormals, huge values and random
// bit patterns, so invalid rays, non-finite vertices and overflow are all reached.
template <class T>
T raw_value(Random& random) {
  constexpr T max = std::numeric_limits<T>::max();
  switch (random.integer(0, 11)) {
    case 0: return T(0);
    case 1: return -T(0);
    case 2: return static_cast<T>(random.sign());
    case 3: return std::numeric_limits<T>::denorm_min() * static_cast<T>(random.integer(-4, 4));
    case 4: return static_cast<T>(random.sign()) * max / static_cast<T>(random.integer(1, 4));
    case 5: return std::numeric_limits<T>::quiet_NaN();
    case 6: return static_cast<T>(random.sign()) * std::numeric_limits<T>::infinity();
    case 7: {
      using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
      const Bits bits = static_cast<Bits>(random.next());
      T v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    case 8: return static_cast<T>(random.integer(-8, 8)) / 4;
    default: return static_cast<T>(random.uniform(-4, 4) * std::exp2(random.integer(-40, 40)));
  }
}
template <class T>
Vec3<T> raw_vec(Random& random) {
  return {raw_value<T>(random), raw_value<T>(random), raw_value<T>(random)};
}
// Mostly ordinary values with one raw component, so the special values meet live geometry.
template <class T>
Vec3<T> mostly_ordinary(Random& random) {
  Vec3<T> v{static_cast<T>(random.uniform(-2, 2)), static_cast<T>(random.uniform(-2, 2)),
            static_cast<T>(random.uniform(-2, 2))};
  if (random.chance(0.3)) {
    const int axis = static_cast<int>(random.integer(0, 2));
    (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = raw_value<T>(random);
  }
  return v;
}
template <class T>
Ray<T> raw_ray(Random& random) {
  Ray<T> ray{mostly_ordinary<T>(random), mostly_ordinary<T>(random)};
  if (random.chance(0.2)) ray.origin = raw_vec<T>(random);
  if (random.chance(0.2)) ray.dir = raw_vec<T>(random);
  if (random.chance(0.3)) ray.tmin = raw_value<T>(random);
  if (random.chance(0.3)) ray.tmax = raw_value<T>(random);
  return ray;
}

template <class T>
void run_precision(std::size_t cases, std::uint64_t seed, std::size_t oracle_cases) {
  using Family = std::pair<const char*, std::function<void(Random&, std::size_t, bool)>>;
  std::vector<Family> list;
#define RAYKIT_TRI(name, f)                                                                     \
  list.push_back({name, [](Random& r, std::size_t i, bool o) { run_triangle<T>(name, families::f<T>(r), i, o); }})
#define RAYKIT_SPH(name, f)                                                                     \
  list.push_back({name, [](Random& r, std::size_t, bool o) { run_sphere<T>(name, families::f<T>(r), o); }})
#define RAYKIT_PLA(name, f)                                                                     \
  list.push_back({name, [](Random& r, std::size_t, bool o) { run_plane<T>(name, families::f<T>(r), o); }})
#define RAYKIT_POL(name, f)                                                                     \
  list.push_back({name, [](Random& r, std::size_t, bool o) { run_polygon<T>(name, families::f<T>(r), o); }})
  RAYKIT_TRI("generic", triangle_generic);
  RAYKIT_TRI("edge", triangle_edge);
  RAYKIT_TRI("vertex", triangle_vertex);
  RAYKIT_TRI("coplanar", triangle_coplanar);
  RAYKIT_TRI("parallel", triangle_parallel);
  RAYKIT_TRI("bounds", triangle_bounds);
  RAYKIT_TRI("extreme", triangle_extreme_scale);
  RAYKIT_TRI("degenerate", triangle_degenerate);
  RAYKIT_SPH("generic", sphere_generic);
  RAYKIT_SPH("grazing", sphere_grazing);
  RAYKIT_SPH("far", sphere_far);
  RAYKIT_SPH("bounds", sphere_bounds);
  RAYKIT_SPH("extreme", sphere_extreme_and_degenerate);
  RAYKIT_PLA("generic", plane_generic);
  RAYKIT_PLA("parallel", plane_parallel);
  RAYKIT_PLA("bounds", plane_bounds);
  RAYKIT_PLA("extreme", plane_extreme_scale);
  RAYKIT_POL("generic", polygon_generic);
  RAYKIT_POL("edges", polygon_edges_vertices);
  RAYKIT_POL("coplanar", polygon_coplanar);
  RAYKIT_POL("degenerate", polygon_degenerate);
#undef RAYKIT_TRI
#undef RAYKIT_SPH
#undef RAYKIT_PLA
#undef RAYKIT_POL
  list.push_back({"raw", [](Random& r, std::size_t i, bool o) {
                    run_triangle<T>("raw", TriangleCase<T>{raw_ray<T>(r), {mostly_ordinary<T>(r), mostly_ordinary<T>(r), mostly_ordinary<T>(r)}}, i, o);
                    run_sphere<T>("raw", SphereCase<T>{raw_ray<T>(r), {mostly_ordinary<T>(r), raw_value<T>(r)}}, o);
                    run_plane<T>("raw", PlaneCase<T>{raw_ray<T>(r), {mostly_ordinary<T>(r), raw_value<T>(r)}}, o);
                    std::vector<Vec3<T>> vertices(static_cast<std::size_t>(r.integer(0, 6)));
                    for (Vec3<T>& v : vertices) v = mostly_ordinary<T>(r);
                    run_polygon<T>("raw", PolygonCase<T>{raw_ray<T>(r), vertices}, o);
                  }});
  std::uint64_t family_index = 0;
  for (const Family& family : list) {
    ++family_index;
    for (std::size_t i = 0; i < cases; ++i) {
      Random random(seed + (sizeof(T) == 4 ? 0 : 1000), family_index, i);
      family.second(random, i, i < oracle_cases);
      ++input_cases;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t cases = 200000, oracle_cases = 0;
  std::uint64_t seed = 20261221;
  std::string dump_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "raykit-hash: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--cases") cases = std::stoull(value());
    else if (arg == "--seed") seed = std::stoull(value());
    else if (arg == "--oracle") oracle_cases = std::stoull(value());
    else if (arg == "--dump") dump_path = value();
    else if (arg == "--show-disagreements") show_disagreements = true;
    else if (arg == "--no-triangle-oracle") oracle_for_triangles = false;
    else if (arg == "--trace") traced_row = value();
    else {
      std::fprintf(stderr, "usage: raykit-hash [--cases N] [--seed S] [--oracle N] [--no-triangle-oracle] [--dump FILE] [--show-disagreements] [--trace ROW]\n");
      return 2;
    }
  }
  if (!dump_path.empty()) {
    dump = std::fopen(dump_path.c_str(), "wb");
    if (dump == nullptr) {
      std::fprintf(stderr, "raykit-hash: cannot write %s\n", dump_path.c_str());
      return 1;
    }
  }
  run_precision<float>(cases, seed, oracle_cases);
  run_precision<double>(cases, seed, oracle_cases);
  if (dump != nullptr) std::fclose(dump);
  std::uint64_t total = 0;
  std::printf("%-58s %10s %9s %16s %16s %16s %6s", "method [family]", "cases", "hits", "full", "decisions",
              "canonical", "max");
  if (oracle_cases > 0) std::printf(" %9s %8s %8s %8s %6s", "oracle", "0 ulp", "1 ulp", "2 ulp", ">2");
  std::printf("\n");
  for (const auto& [name, row] : rows) {
    if (name.find('[') == std::string::npos) total += row.cases;
    std::printf("%-58s %10llu %9llu %016llx %016llx %016llx %6llu", name.c_str(),
                static_cast<unsigned long long>(row.cases), static_cast<unsigned long long>(row.hits),
                static_cast<unsigned long long>(row.full.value), static_cast<unsigned long long>(row.decisions.value),
                static_cast<unsigned long long>(row.canonical.value), static_cast<unsigned long long>(row.max_hits));
    if (oracle_cases > 0 && row.oracle_cases > 0)
      std::printf(" %9llu %8llu %8llu %8llu %6llu  disagree %llu", static_cast<unsigned long long>(row.oracle_cases),
                  static_cast<unsigned long long>(row.ulps[0]), static_cast<unsigned long long>(row.ulps[1]),
                  static_cast<unsigned long long>(row.ulps[2]), static_cast<unsigned long long>(row.ulps[3]),
                  static_cast<unsigned long long>(row.decision_disagreements));
    std::printf("\n");
  }
  std::printf("input cases: %llu (the raw family's count once per primitive), results hashed: %llu\n",
              static_cast<unsigned long long>(input_cases), static_cast<unsigned long long>(total));
  return 0;
}
