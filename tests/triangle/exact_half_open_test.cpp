// Tests for include/raykit/triangle/exact_half_open.hpp: one owner per surface point on shared
// edges, fans and closed meshes, the rule against a brute-force expansion of the perturbed ray,
// and its hits against exact's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>
#include <map>

#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

namespace {

// A closed triangle mesh with bit-identical shared vertices, faces oriented outward.
template <class T>
struct Mesh {
  std::vector<Vec3<T>> vertices;
  std::vector<std::array<int, 3>> faces;

  Triangle<T> triangle(std::size_t f) const {
    return {vertices[faces[f][0]], vertices[faces[f][1]], vertices[faces[f][2]]};
  }
  // Orients every face so that `inside` is behind it (orient3d < 0); inside must be strictly
  // inside the convex hull of each face's neighbourhood (true for the star-shaped meshes here).
  void orient_away_from(const Vec3<T>& inside) {
    for (auto& f : faces)
      if (orient(triangle_of(f), inside) > 0) std::swap(f[1], f[2]);
  }
  Triangle<T> triangle_of(const std::array<int, 3>& f) const {
    return {vertices[f[0]], vertices[f[1]], vertices[f[2]]};
  }
};

template <class T>
Mesh<T> octahedron() {
  Mesh<T> m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int x : {0, 1})
    for (int y : {2, 3})
      for (int z : {4, 5}) m.faces.push_back({x, y, z});
  m.orient_away_from({0, 0, 0});
  return m;
}

// The octahedron with its top vertex pushed down to (0, 0, -1/4): a closed, non-convex solid
// (a pyramid with a pyramidal dent), so rays can cross it 3 or 4 times.
template <class T>
Mesh<T> dented_octahedron() {
  Mesh<T> m = octahedron<T>();
  m.vertices[4] = {0, 0, T(-0.25)};
  return m;  // the orientation of the faces, a property of the manifold, is kept
}

template <class T>
Mesh<T> cube() {
  Mesh<T> m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({T(i & 1 ? 1 : -1), T(i & 2 ? 1 : -1), T(i & 4 ? 1 : -1)});
  // Each face of the cube (fixed axis value) as two triangles over its diagonal.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      std::vector<int> corners;
      for (int i = 0; i < 8; ++i)
        if (((i >> axis) & 1) == side) corners.push_back(i);
      // corners in binary order form the quad (0, 1, 3, 2)
      m.faces.push_back({corners[0], corners[1], corners[3]});
      m.faces.push_back({corners[0], corners[3], corners[2]});
    }
  m.orient_away_from({0, 0, 0});
  return m;
}

// The icosahedron (0, +-1, +-phi) and cyclic, with phi = 13/8 (dyadic, so that aimed rays stay
// exact; still strictly convex with the icosahedron's faces).
template <class T>
Mesh<T> icosahedron() {
  Mesh<T> m;
  const T phi = T(13) / 8;
  for (T s : {T(-1), T(1)})
    for (T t : {-phi, phi}) {
      m.vertices.push_back({0, s, t});
      m.vertices.push_back({s, t, 0});
      m.vertices.push_back({t, 0, s});
    }
  const int n = static_cast<int>(m.vertices.size());
  auto adjacent = [&](int i, int j) {
    return raykit::length_squared(m.vertices[i] - m.vertices[j]) < 5;  // edges: 4 to 4.03
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k)) m.faces.push_back({i, j, k});
  m.orient_away_from({0, 0, 0});
  return m;
}

// A random point on the 2^-6 grid, in the box [-r, r]^3.
template <class T>
Vec3<T> grid_point_in(std::mt19937_64& random, int r64) {
  std::uniform_int_distribution<int> g(-r64, r64);
  return {T(g(random)) / 64, T(g(random)) / 64, T(g(random)) / 64};
}

// The number of hits of `method` along `ray` over the mesh, each face in a random vertex order.
template <class T, class Method>
int count_hits(const Mesh<T>& mesh, const Ray<T>& ray, Method method, std::mt19937_64& random) {
  int hits = 0;
  for (const auto& f : mesh.faces) {
    const Triangle<T> tri = permute(mesh.triangle_of(f), permutations[random() % 6]);
    if (raykit::intersect(ray, tri, method)) ++hits;
  }
  return hits;
}

// Inside/outside of a point off the surface, independently of the half-open rule: the parity of
// exact hits along a ray in a generic direction whose every hit is interior (classify).
template <class T>
bool inside(const Mesh<T>& mesh, const Vec3<T>& p, std::mt19937_64& random) {
  for (;;) {
    const Ray<T> ray{p, random_unit<T>(random)};
    int crossings = 0;
    bool generic = true;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const TriangleRelation r = raykit::classify(ray, mesh.triangle(f));
      if (r == TriangleRelation::interior) ++crossings;
      else if (r != TriangleRelation::miss) generic = false;
    }
    if (generic) return crossings % 2 == 1;
  }
}

// The points rays are aimed at exactly: vertices, points a + s (b - a) of the edges
// (s = k/16), and points of the faces (a + s (b - a) + r (c - a) on the 2^-4 grid of weights).
template <class T>
std::vector<Vec3<T>> aim_points(const Mesh<T>& mesh) {
  std::vector<Vec3<T>> points = mesh.vertices;
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) {
      const Vec3<T> a = mesh.vertices[f[e]], b = mesh.vertices[f[(e + 1) % 3]];
      for (int k : {1, 5, 8, 13}) points.push_back(a + (T(k) / 16) * (b - a));
    }
  for (const auto& f : mesh.faces) {
    const Vec3<T> a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    points.push_back(a + T(0.25) * (b - a) + T(0.5) * (c - a));
  }
  return points;
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: exact_half_open owns a shared edge once", "[special][watertight]",
                   float, double) {
  using T = TestType;
  // Two triangles on the 2^-8 grid sharing the edge ab with bit-identical vertices, each in all
  // six vertex orders (so both windings, consistent or not, and the edge in every position).
  // Rays exactly through points of the edge: a ray that crosses the two-triangle surface there
  // (both triangles face it the same way, with consistent orientation) must hit exactly one
  // triangle, and the same one for every vertex order; a ray that grazes the ridge (opposite
  // facings) hits neither or both. exact hits both in every case.
  std::mt19937_64 random(1990);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), along(1, 255);
  int crossing = 0, grazing = 0, along_edge = 0;
  for (int pair = 0; pair < 300; ++pair) {
    const Vec3<T> a = grid_point<T>(random), b = grid_point<T>(random);
    const Vec3<T> c = grid_point<T>(random);
    // Every fourth pair is flat (d in the plane of abc: a split quad) for the coplanar case.
    const Vec3<T> d = pair % 4 == 0 ? a + b - c : grid_point<T>(random);
    const Triangle<T> first{a, b, c}, second{b, a, d};
    if (degenerate(first) || degenerate(second)) continue;
    for (int r = 0; r < 40; ++r) {
      // P = a + (k/256) (b - a), 0 < k < 256 (inside the edge; vertices are the fan test's),
      // exact on the grid.
      const Vec3<T> p = a + (T(along(random)) / 256) * (b - a);
      Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (r % 8 == 0) w = b - a;                    // along the edge's own line
      if (r % 8 == 1 && pair % 4 == 0) w = p - c;   // in the plane of a flat pair
      if (raykit::is_zero(w)) continue;
      const Ray<T> ray{p - T(steps(random)) * w, w};
      const int f1 = facing(first, w), f2 = facing(second, w);
      INFO("pair " << pair << " ray " << r);
      int owner = -1;  // which triangle the first vertex orders chose
      for (const Permutation& p1 : permutations)
        for (const Permutation& p2 : permutations) {
          const Hit<T> h1 = raykit::intersect(ray, permute(first, p1), raykit::exact_half_open);
          const Hit<T> h2 = raykit::intersect(ray, permute(second, p2), raykit::exact_half_open);
          CHECK(raykit::intersect(ray, permute(first, p1), raykit::exact));
          CHECK(raykit::intersect(ray, permute(second, p2), raykit::exact));
          const int hits = int(h1.has_value()) + int(h2.has_value());
          if (f1 == 0 && f2 == 0) {
            CHECK(hits == 0);  // in both planes (along the edge, or in a flat pair): no hit
          } else if (f1 == 0 || f2 == 0) {
            // In one triangle's plane: that one is never hit; the other may be, consistently.
            CHECK_FALSE((f1 == 0 ? h1 : h2));
            const int who = hits;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          } else if (f1 == f2) {
            REQUIRE(hits == 1);
            const int who = h1 ? 1 : 2;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          } else {
            CHECK(hits % 2 == 0);
            const int who = hits == 0 ? 0 : 3;
            if (owner == -1) owner = who;
            CHECK(who == owner);
          }
        }
      if (f1 == 0 || f2 == 0) ++along_edge;
      else (f1 == f2 ? crossing : grazing)++;
    }
  }
  CHECK(crossing > 3000);
  CHECK(grazing > 1000);
  CHECK(along_edge > 500);
}

TEMPLATE_TEST_CASE("triangle: exact_half_open on closed meshes: one owner, right parity",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(2024);
  const T inf = std::numeric_limits<T>::infinity();
  struct Named {
    const char* name;
    Mesh<T> mesh;
    bool convex;
    Vec3<T> centre;  // where half of the ray origins are drawn around
  };
  const std::vector<Named> meshes{{"octahedron", octahedron<T>(), true, {0, 0, 0}},
                                  {"cube", cube<T>(), true, {0, 0, 0}},
                                  {"icosahedron", icosahedron<T>(), true, {0, 0, 0}},
                                  {"dented octahedron", dented_octahedron<T>(), false,
                                   {0, 0, T(-0.5)}}};
  for (const Named& named : meshes) {
    INFO(named.name);
    const Mesh<T>& mesh = named.mesh;
    // Closed: every edge is used once in each direction.
    for (const auto& f : mesh.faces)
      for (int e = 0; e < 3; ++e) {
        int opposite = 0;
        for (const auto& g : mesh.faces)
          for (int h = 0; h < 3; ++h)
            opposite += g[h] == f[(e + 1) % 3] && g[(h + 1) % 3] == f[e];
        REQUIRE(opposite == 1);
      }
    const std::vector<Vec3<T>> targets = aim_points(mesh);
    int rays = 0, from_inside = 0;
    for (int i = 0; i < 120; ++i) {
      // Origins on the 2^-6 grid, off the surface (classify of a zero-length segment).
      // Half of them near the centre (mostly inside), half in [-2, 2]^3.
      const Vec3<T> o = i % 2 ? grid_point_in<T>(random, 128)
                              : named.centre + T(0.5) * grid_point_in<T>(random, 40);
      bool on_surface = false;
      for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        on_surface = on_surface ||
                     raykit::classify(Ray<T>{o, {1, 0, 0}, 0, 0}, mesh.triangle(f)) !=
                         TriangleRelation::miss;
      if (on_surface) continue;
      const bool in = inside(mesh, o, random);
      from_inside += in;
      for (const Vec3<T>& target : targets) {
        const Vec3<T> w = target - o;  // exact: both on the 2^-6 grid
        if (raykit::is_zero(w)) continue;
        for (const Vec3<T>& dir : {w, -w}) {
          ++rays;
          const int hits = count_hits(mesh, Ray<T>{o, dir}, raykit::exact_half_open, random);
          INFO("origin " << o.x << " " << o.y << " " << o.z << " dir " << dir.x << " " << dir.y
                         << " " << dir.z << (in ? " inside" : " outside"));
          CHECK(hits % 2 == (in ? 1 : 0));
          if (named.convex) CHECK(hits == (in ? 1 : (hits == 0 ? 0 : 2)));
          // The whole line through o crosses a closed surface an even number of times.
          CHECK(count_hits(mesh, Ray<T>{o, dir, -inf, inf}, raykit::exact_half_open, random) % 2 ==
                0);
        }
      }
    }
    CHECK(from_inside > 20);
    CHECK(rays > 5000);
    // Rays starting exactly on the surface (a vertex, an edge point, a face point): the
    // perturbed origin is one fixed point off the surface, so the parity of the hits is the
    // same in every direction.
    for (std::size_t i = 0; i < targets.size(); i += 3) {
      int parity = -1;
      for (int r = 0; r < 60; ++r) {
        const Vec3<T> dir = grid_point_in<T>(random, 64);
        if (raykit::is_zero(dir)) continue;
        const int hits = count_hits(mesh, Ray<T>{targets[i], dir}, raykit::exact_half_open, random);
        if (parity == -1) parity = hits % 2;
        CHECK(hits % 2 == parity);
      }
    }
  }
}

TEMPLATE_TEST_CASE("triangle: exact_half_open gives a closed fan one hit at its vertex",
                   "[special][watertight]", float, double) {
  using T = TestType;
  // Random fans (as the watertight fan test builds them, on the 2^-8 grid) around v, rays
  // exactly through v that cross every triangle's plane the same way (a proper crossing of the
  // fan): exactly one hit, for every assignment of vertex orders.
  std::mt19937_64 random(1997);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), count(5, 10);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), radius(0.3, 1.0);
  const double pi = 3.14159265358979323846;
  int rays = 0;
  for (int fan = 0; fan < 200; ++fan) {
    const int n = count(random);
    auto snap = [](double x) { return T(std::round(x * 256) / 256); };
    const Vec3<T> v = grid_point<T>(random);
    std::vector<Vec3<T>> ring;
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * pi * (i + jitter(random)) / n, r = radius(random);
      ring.push_back(v + Vec3<T>{snap(r * std::cos(angle)), snap(r * std::sin(angle)),
                                 snap(jitter(random) * r)});
    }
    std::vector<Triangle<T>> tris;
    bool proper = true;
    for (int i = 0; i < n; ++i) {
      tris.push_back({v, ring[i], ring[(i + 1) % n]});
      proper = proper && !degenerate(tris.back());
    }
    if (!proper) continue;
    for (int r = 0; r < 30; ++r) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      // A proper crossing of the fan: every triangle faces w the same way, none grazing.
      if (raykit::is_zero(w) || !crosses_cleanly(w, tris)) continue;
      const Ray<T> ray{v - T(steps(random)) * w, w};
      for (int orders = 0; orders < 8; ++orders) {
        int hits = 0;
        for (const Triangle<T>& tri : tris)
          hits += raykit::intersect(ray, permute(tri, permutations[random() % 6]),
                                    raykit::exact_half_open)
                      .has_value();
        CHECK(hits == 1);
      }
      ++rays;
    }
  }
  CHECK(rays > 1000);
}

namespace {

// A polynomial in the infinitesimal eps with integer coefficients (sparse: exponent ->
// coefficient), to multiply the symbolically perturbed ray out by brute force.
struct EpsPolynomial {
  std::map<int, long long> terms;
  EpsPolynomial(long long constant = 0) {  // NOLINT: implicit, like a number
    if (constant != 0) terms[0] = constant;
  }
  static EpsPolynomial power(int k) {
    EpsPolynomial p;
    p.terms[k] = 1;
    return p;
  }
  // The sign for every small enough eps > 0: that of the lowest-order nonzero coefficient.
  int sign() const {
    for (const auto& term : terms)
      if (term.second != 0) return term.second > 0 ? 1 : -1;
    return 0;
  }
};
EpsPolynomial operator+(const EpsPolynomial& p, const EpsPolynomial& q) {
  EpsPolynomial r = p;
  for (const auto& term : q.terms) r.terms[term.first] += term.second;
  return r;
}
EpsPolynomial operator-(const EpsPolynomial& p) {
  EpsPolynomial r = p;
  for (auto& term : r.terms) term.second = -term.second;
  return r;
}
EpsPolynomial operator-(const EpsPolynomial& p, const EpsPolynomial& q) { return p + -q; }
EpsPolynomial operator*(const EpsPolynomial& p, const EpsPolynomial& q) {
  EpsPolynomial r;
  for (const auto& s : p.terms)
    for (const auto& t : q.terms) r.terms[s.first + t.first] += s.second * t.second;
  return r;
}

template <class T>
Vec3<EpsPolynomial> constant(const Vec3<T>& v) {
  return {static_cast<long long>(v.x), static_cast<long long>(v.y), static_cast<long long>(v.z)};
}

}  // namespace

TEMPLATE_TEST_CASE("triangle: exact_half_open is the closed test of the perturbed ray",
                   "[special]", float, double) {
  using T = TestType;
  // The rule as stated: decide with o' = o + (eps, eps^2, eps^4), d' = d + (eps^8, eps^16,
  // eps^32). Here U', V', W', n·(a - o') - t n·d' and n·d' are multiplied out as polynomials in
  // eps (integer inputs: integer coefficients), independently of the header's hand expansion,
  // and the closed test is applied to their signs for tiny eps. Small integer inputs make
  // nearly every configuration degenerate in some way (edges, vertices, coplanar, parallel,
  // t* = tmin / tmax, repeated vertices).
  std::mt19937_64 random(1990);
  std::uniform_int_distribution<int> small(-3, 3), kind(0, 5);
  const T inf = std::numeric_limits<T>::infinity();
  const EpsPolynomial eps = EpsPolynomial::power(1);
  const Vec3<EpsPolynomial> origin_shift{eps, EpsPolynomial::power(2), EpsPolynomial::power(4)};
  const Vec3<EpsPolynomial> dir_shift{EpsPolynomial::power(8), EpsPolynomial::power(16),
                                      EpsPolynomial::power(32)};
  int hits = 0, boundary = 0;
  for (int i = 0; i < 30000; ++i) {
    auto v = [&] { return Vec3<T>{T(small(random)), T(small(random)), T(small(random))}; };
    const Triangle<T> tri{v(), v(), v()};
    Ray<T> ray{v(), v()};
    switch (kind(random)) {
      case 1: ray.tmin = -inf; break;
      case 2: ray.tmax = T(small(random) + 3); break;
      case 3: ray.tmin = T(small(random)); ray.tmax = ray.tmin + T(kind(random)); break;
      case 4: ray.tmin = -inf; ray.tmax = T(small(random)); break;
      default: break;
    }
    if (!raykit::is_valid(ray)) continue;
    const Vec3<EpsPolynomial> o = constant(ray.origin) + origin_shift;
    const Vec3<EpsPolynomial> d = constant(ray.dir) + dir_shift;
    const Vec3<EpsPolynomial> a = constant(tri.a), b = constant(tri.b), c = constant(tri.c);
    const int u = raykit::dot(d, raykit::cross(b - o, c - o)).sign();
    const int w_ = raykit::dot(d, raykit::cross(a - o, b - o)).sign();
    const int v_ = raykit::dot(d, raykit::cross(c - o, a - o)).sign();
    const Vec3<EpsPolynomial> n = raykit::cross(b - a, c - a);
    const EpsPolynomial num = raykit::dot(n, a - o), den = raykit::dot(n, d);
    bool expected = u != 0 && u == v_ && v_ == w_;
    if (expected) {
      REQUIRE(den.sign() == u);  // U' + V' + W' = n·d'
      const auto side = [&](T t) {
        return (num - EpsPolynomial(static_cast<long long>(t)) * den).sign();
      };
      if (ray.tmin != -inf) expected = expected && side(ray.tmin) * u > 0;
      if (ray.tmax != inf) expected = expected && side(ray.tmax) * u < 0;
    }
    const Hit<T> hit = raykit::intersect(ray, tri, raykit::exact_half_open);
    INFO("case " << i);
    CHECK(hit.has_value() == expected);
    hits += expected;
    boundary += expected && raykit::classify(ray, tri) != TriangleRelation::interior;
  }
  CHECK(hits > 1000);
  CHECK(boundary > 200);
}

TEMPLATE_TEST_CASE("triangle: the perturbed edge sign is a sign, antisymmetric in the edge",
                   "[special]", float, double) {
  using T = TestType;
  // The neighbour across an edge sees it reversed: exactly the negated sign, never zero for a
  // proper edge, and the exact sign whenever that is nonzero.
  std::mt19937_64 random(77);
  std::uniform_int_distribution<int> small(-2, 2);
  int resolved = 0;
  for (int i = 0; i < 20000; ++i) {
    auto v = [&] { return wide(Vec3<T>{T(small(random)), T(small(random)), T(small(random))}); };
    const Vec3<double> p = v(), q = v(), o = v(), d = v();
    if (raykit::is_zero(d)) continue;
    const raykit::detail::ExactInput in{o, d, p, q, p, 0, std::numeric_limits<double>::infinity()};
    const int exact_sign = raykit::exact_arithmetic::ray_edge_sign(o, d, p, q);
    const int forward =
        exact_sign != 0 ? exact_sign : raykit::detail::perturbed_edge_sign(in, p, q);
    const int backward = raykit::exact_arithmetic::ray_edge_sign(o, d, q, p) != 0
                             ? raykit::exact_arithmetic::ray_edge_sign(o, d, q, p)
                             : raykit::detail::perturbed_edge_sign(in, q, p);
    CHECK(forward == -backward);
    CHECK((forward != 0) == (p != q));
    resolved += exact_sign == 0 && p != q;
  }
  CHECK(resolved > 1500);
}

TEMPLATE_TEST_CASE("triangle: exact_half_open hits are exact hits", "[special]", float, double) {
  using T = TestType;
  // On small-integer inputs (many edge, vertex and coplanar cases): a half-open hit is an exact
  // hit with the same t and barycentrics, never coplanar; an exact interior hit with tmin < t* <
  // tmax is a half-open hit.
  std::mt19937_64 random(8);
  std::uniform_int_distribution<int> small(-3, 3), bounds(0, 5);
  const T inf = std::numeric_limits<T>::infinity();
  int half_open_hits = 0, boundary_hits = 0;
  for (int i = 0; i < 40000; ++i) {
    auto v = [&] { return Vec3<T>{T(small(random)), T(small(random)), T(small(random))}; };
    const Triangle<T> tri{v(), v(), v()};
    Ray<T> ray{v(), v()};
    const int kind = bounds(random);
    if (kind == 1) ray.tmin = -inf;
    if (kind == 2) ray.tmax = T(small(random) + 4) / 2;
    if (kind == 3) ray = Ray<T>{ray.origin, ray.dir, -inf, inf};
    if (!raykit::is_valid(ray)) continue;
    const Hit<T> closed = raykit::intersect(ray, tri, raykit::exact);
    const Hit<T> half_open = raykit::intersect(ray, tri, raykit::exact_half_open);
    const TriangleRelation relation = raykit::classify(ray, tri);
    CHECK(closed.has_value() == (relation != TriangleRelation::miss));
    if (half_open) {
      ++half_open_hits;
      REQUIRE(closed);
      CHECK(relation != TriangleRelation::coplanar);
      CHECK(half_open->t == closed->t);
      CHECK(weights_of(*half_open) == weights_of(*closed));
      boundary_hits += relation != TriangleRelation::interior;
    } else if (relation == TriangleRelation::interior) {
      // Missed only at t* == tmin or tmax exactly.
      const auto compare = [&](T t) {
        return raykit::exact_arithmetic::plane_parameter_compare(wide(tri.a), wide(tri.b),
                                                                 wide(tri.c), wide(ray.origin),
                                                                 wide(ray.dir), t);
      };
      CHECK(((ray.tmin != -inf && compare(ray.tmin) == 0) ||
             (ray.tmax != inf && compare(ray.tmax) == 0)));
    }
    // Culling follows the facing for both methods.
    if (closed && relation != TriangleRelation::coplanar) {
      const bool front = facing(tri, ray.dir) < 0;
      CHECK(raykit::intersect(ray, tri, raykit::exact, Cull::back).has_value() == front);
      if (half_open)
        CHECK(raykit::intersect(ray, tri, raykit::exact_half_open, Cull::back).has_value() ==
              front);
    }
  }
  CHECK(half_open_hits > 1000);
  CHECK(boundary_hits > 100);
}
