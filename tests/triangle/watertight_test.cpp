// Tests for include/raykit/triangle/watertight.hpp: vertex-order independence, the wider
// fallback, shared edges and vertices (where moller_trumbore and projected are counted too),
// accuracy.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

TEMPLATE_TEST_CASE("triangle: watertight hit/miss never depends on the vertex order",
                   "[special][watertight]", float, double) {
  using T = TestType;
  // Rays aimed at (rounded) points on the edges, where the decision is delicate. watertight's
  // edge functions are only permuted and negated by a vertex permutation, exactly, so the
  // decision is identical; watertight and projected are bit-identical under the reversal
  // (a, c, b). Under the other orders t and the barycentrics may differ by the rounding of the
  // sums det and T.
  std::mt19937_64 random(99);
  std::uniform_real_distribution<T> unit(0, 1);
  int hits = 0, misses = 0, mt_disagreements = 0;
  for (int i = 0; i < 5000; ++i) {
    const Case<T> k = well_conditioned_case<T>(random);
    const std::array<Vec3<T>, 3> v{k.tri.a, k.tri.b, k.tri.c};
    const int edge = static_cast<int>(random() % 3);
    const Vec3<T> p = v[edge] + unit(random) * (v[(edge + 1) % 3] - v[edge]);
    const Ray<T> ray{k.ray.origin, p - k.ray.origin};
    // For the t comparison: with every vertex ahead of the origin along the dominant axis kz,
    // the terms of det and of T all have one sign, each sum rounds within 2u relative in any
    // order, so t of two orders differ by at most (2 + 2 + 2 + 2 + 2)u t <= 10 ulp.
    const std::size_t kz = raykit::dominant_axis(ray.dir);
    bool ahead = true;
    for (const Vec3<T>& vertex : v) ahead = ahead && (vertex - ray.origin)[kz] * ray.dir[kz] > 0;
    const Hit<T> base = raykit::intersect(ray, k.tri, raykit::watertight);
    (base ? hits : misses)++;
    const Hit<T> base_mt = raykit::intersect(ray, k.tri, raykit::moller_trumbore);
    for (const Permutation& perm : permutations) {
      const Triangle<T> tri = permute(k.tri, perm);
      const Hit<T> hit = raykit::intersect(ray, tri, raykit::watertight);
      REQUIRE(hit.has_value() == base.has_value());
      if (hit) {
        if (ahead) CHECK(raykit_test::error_in_ulp(hit->t, L(base->t)) <= 10);
        // b = U/det with the same U and det within 4u: at most 3 eps apart.
        const std::array<T, 3> w = unpermute(*hit, perm);
        for (int m = 0; m < 3; ++m)
          CHECK(std::abs(w[m] - weights_of(*base)[m]) <= 3 * std::numeric_limits<T>::epsilon());
      }
      if (raykit::intersect(ray, tri, raykit::moller_trumbore).has_value() != base_mt.has_value())
        ++mt_disagreements;
    }
    // Both associate their sums so that the reversal computes exact negations.
    const auto bit_identical_under_reversal = [&](auto method) {
      const Hit<T> hit = raykit::intersect(ray, k.tri, method);
      const Hit<T> reversed =
          raykit::intersect(ray, Triangle<T>{k.tri.a, k.tri.c, k.tri.b}, method);
      REQUIRE(hit.has_value() == reversed.has_value());
      if (hit) {
        CHECK(hit->t == reversed->t);
        CHECK(hit->b0 == reversed->b0);
        CHECK(hit->b1 == reversed->b2);
        CHECK(hit->b2 == reversed->b1);
      }
    };
    bit_identical_under_reversal(raykit::watertight);
    bit_identical_under_reversal(raykit::projected);
  }
  // Shows the rays are on the edge: both outcomes occur.
  CHECK(hits > 100);
  CHECK(misses > 100);
  WARN(type_name<T>() << ": on 5000 near-edge rays x 6 vertex orders, moller_trumbore changed "
                      << "hit/miss with the vertex order " << mt_disagreements << " times");
}

TEMPLATE_TEST_CASE("triangle: watertight decides a zero edge function in the wider type",
                   "[special]", float, double) {
  using T = TestType;
  // With e = 2^-k, k = (digits + 1)/2, (1 + e)^2 = 1 + 2e + e^2 rounds to 1 + 2e in T (e^2 is
  // at most half an ulp of 1). Seen along +z from the xy origin (so the sheared coordinates are
  // the x, y coordinates, exactly), the edge function of bc is U = Cx By - Cy Bx = +-e^2 but
  // rounds to 0 in T. The wider recomputation is exact (float -> double always; double -> long
  // double when long double has >= 55 bits) and decides the side.
  if (std::is_same_v<T, double> && std::numeric_limits<long double>::digits < 55) {
    WARN("long double is not wider than double here: the double fallback cannot help");
    return;
  }
  const int k = (std::numeric_limits<T>::digits + 1) / 2;
  const T e = std::ldexp(T(1), -k);
  const T one = 1;
  REQUIRE((one + e) * (one + e) == one + 2 * e);  // the premise: the product rounds
  const Ray<T> ray{{0, 0, -1}, {0, 0, 1}};
  // Outside by e^2: U = (1 + e)^2 - (1 + 2e) = +e^2 while V, W < 0. Without the fallback the
  // closed test would accept U == 0.
  const Triangle<T> outside{{-1, 1, 0}, {-(one + e), -1, 0}, {one + 2 * e, one + e, 0}};
  CHECK_FALSE(raykit::intersect(ray, outside, raykit::watertight));
  // Inside by e^2: U = -e^2 with V, W < 0: a hit whose weight of a is tiny but positive.
  const Triangle<T> inside{{-1, 1, 0}, {-1, -(one + e), 0}, {one + e, one + 2 * e, 0}};
  const Hit<T> hit = raykit::intersect(ray, inside, raykit::watertight);
  REQUIRE(hit);
  CHECK(hit->t == 1);
  CHECK(hit->b0 > 0);
  CHECK(hit->b0 < 4 * e * e);
}

TEMPLATE_TEST_CASE("triangle: watertight never misses both triangles at a shared edge",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(2013);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), along(16, 240);
  std::uniform_real_distribution<T> box(-4, 4);
  Tally exact_rays, rounded_rays;
  for (int pair = 0; pair < 400; ++pair) {
    const Vec3<T> a = grid_point<T>(random), b = grid_point<T>(random);
    const Vec3<T> c = grid_point<T>(random), d = grid_point<T>(random);
    // tri1 = (a, b, c), tri2 = (b, a, d): the shared edge with bit-identical vertices,
    // consistently oriented; the second pair takes (a, b, d) (inconsistent winding).
    const std::vector<Triangle<T>> consistent{{a, b, c}, {b, a, d}};
    const std::vector<Triangle<T>> inconsistent{{a, b, c}, {a, b, d}};
    bool well_shaped = true;
    for (const Triangle<T>& tri : consistent) {
      const T longest = std::max({raykit::length_squared(tri.b - tri.a),
                                  raykit::length_squared(tri.c - tri.b),
                                  raykit::length_squared(tri.a - tri.c)});
      well_shaped = well_shaped &&
                    raykit::length(raykit::cross(tri.b - tri.a, tri.c - tri.a)) >= T(0.1) * longest;
    }
    if (!well_shaped) continue;
    for (int r = 0; r < 50; ++r) {
      // P = a + s (b - a), s = k/256: on the 2^-16 grid, exact.
      const Vec3<T> p = a + (T(along(random)) / 256) * (b - a);
      // Exact rays through P: origin P - t0 w, direction w (small integers).
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (!raykit::is_zero(w) && crosses_cleanly(w, consistent)) {
        const Ray<T> ray{p - T(steps(random)) * w, w};
        tally(exact_rays, ray, consistent);
        tally(exact_rays, ray, inconsistent);
      }
      // Random origins, direction P - origin rounded: through P up to rounding.
      const Vec3<T> o{box(random), box(random), box(random)};
      const Vec3<T> dir = p - o;
      if (crosses_cleanly(dir, consistent)) {
        const Ray<T> ray{o, dir};
        tally(rounded_rays, ray, consistent);
        tally(rounded_rays, ray, inconsistent);
      }
    }
  }
  REQUIRE(exact_rays.rays > 5000);
  REQUIRE(rounded_rays.rays > 5000);
  CHECK(exact_rays.watertight_none == 0);
  CHECK(rounded_rays.watertight_none == 0);
  // Each ray is tried on both windings of the pair: the counts are of (ray, winding) tests.
  WARN(type_name<T>() << " shared edge, (ray, winding) tests missing both triangles: exact-ray "
                      << exact_rays.rays << ": watertight " << exact_rays.watertight_none
                      << ", moller_trumbore " << exact_rays.mt_none << ", projected "
                      << exact_rays.projected_none << "; rounded-ray " << rounded_rays.rays
                      << ": watertight " << rounded_rays.watertight_none << ", moller_trumbore "
                      << rounded_rays.mt_none << ", projected " << rounded_rays.projected_none);
}

TEMPLATE_TEST_CASE("triangle: watertight never misses a fan at its shared vertex",
                   "[special][watertight]", float, double) {
  using T = TestType;
  std::mt19937_64 random(1997);
  std::uniform_int_distribution<int> small(-8, 8), steps(1, 4), count(5, 10), axis_turns(0, 2);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), radius(0.3, 1.0);
  std::uniform_real_distribution<T> box(-4, 4);
  const double pi = 3.14159265358979323846;
  Tally exact_rays, rounded_rays;
  for (int fan = 0; fan < 300; ++fan) {
    // A ring around v in a local frame, heights up to 0.3 r, snapped to the 2^-8 grid, then
    // turned to another axis and mirrored (both exact).
    const int n = count(random), turns = axis_turns(random);
    const T flip = random() % 2 ? T(1) : T(-1);
    auto place = [&](double x, double y, double z) {
      Vec3<T> q{T(std::round(x * 256) / 256), T(std::round(y * 256) / 256),
                T(std::round(z * 256) / 256)};
      for (int i = 0; i < turns; ++i) q = Vec3<T>{q.y, q.z, q.x};
      return Vec3<T>{flip * q.x, q.y, q.z};
    };
    const Vec3<T> v = place(grid<T>(random), grid<T>(random), grid<T>(random));
    std::vector<Vec3<T>> ring;
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * pi * (i + jitter(random)) / n, r = radius(random);
      const Vec3<T> offset = place(r * std::cos(angle), r * std::sin(angle), jitter(random) * r);
      ring.push_back(v + offset);
    }
    std::vector<Triangle<T>> tris;
    for (int i = 0; i < n; ++i) {
      // The shared vertex in every position of the vertex order.
      const Triangle<T> tri{v, ring[i], ring[(i + 1) % n]};
      tris.push_back(permute(tri, permutations[i % 3]));
    }
    for (int r = 0; r < 40; ++r) {
      const Vec3<T> w{T(small(random)), T(small(random)), T(small(random))};
      if (!raykit::is_zero(w) && crosses_cleanly(w, tris))
        tally(exact_rays, Ray<T>{v - T(steps(random)) * w, w}, tris);
      const Vec3<T> o{box(random), box(random), box(random)};
      if (crosses_cleanly(v - o, tris)) tally(rounded_rays, Ray<T>{o, v - o}, tris);
    }
  }
  REQUIRE(exact_rays.rays > 1000);
  REQUIRE(rounded_rays.rays > 1000);
  CHECK(exact_rays.watertight_none == 0);
  CHECK(rounded_rays.watertight_none == 0);
  WARN(type_name<T>() << " fan, rays through the shared vertex hitting no triangle: exact rays "
                      << exact_rays.rays << ": watertight " << exact_rays.watertight_none
                      << ", moller_trumbore " << exact_rays.mt_none << ", projected "
                      << exact_rays.projected_none << "; rounded rays " << rounded_rays.rays
                      << ": watertight " << rounded_rays.watertight_none << ", moller_trumbore "
                      << rounded_rays.mt_none << ", projected " << rounded_rays.projected_none);
}

TEMPLATE_TEST_CASE("triangle: watertight accuracy on well-conditioned hits", "[accuracy]", float, double) {
  check_accuracy<TestType>(raykit::watertight, "watertight");
}
