// raykit::oracle internals shared by the library's two translation units: exact.cpp (the
// polynomial evaluations over CGAL::Mpzf) and cgal_kernel.cpp (every use of CGAL's kernel).
// Private to lib/oracle.
#pragma once

#include <gmp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "raykit/vec.hpp"

namespace raykit::oracle::detail {

// The shape of the point set { o + t d : tmin <= t <= tmax } of a valid ray.
enum class Span { empty, point, segment, forward_ray, backward_ray, line };

inline Span span_of(double tmin, double tmax) {
  const double inf = std::numeric_limits<double>::infinity();
  if (tmin == inf || tmax == -inf) return Span::empty;  // tmin <= tmax: both infinite alike
  if (tmin == -inf) return tmax == inf ? Span::line : Span::backward_ray;
  if (tmax == inf) return Span::forward_ray;
  return tmin == tmax ? Span::point : Span::segment;
}

// The ray in double (float inputs widened exactly), with its validity (ray.hpp's rule).
struct RayD {
  Vec3<double> o, d;
  double tmin, tmax;
};

inline bool finite3(const Vec3<double>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool valid(const RayD& ray) {
  return finite3(ray.o) && finite3(ray.d) && !(ray.d.x == 0 && ray.d.y == 0 && ray.d.z == 0) &&
         ray.tmin <= ray.tmax;
}

std::string hex(double x);
std::string hex(const Vec3<double>& v);
std::string hex(const RayD& ray);

[[noreturn]] inline void oracle_bug(const std::string& what) {
  throw std::logic_error("raykit::oracle internal disagreement (an oracle bug): " + what);
}

// ---- correct rounding -----------------------------------------------------------------------
//
// round_to_nearest<T, NT>(estimate, sign_against) returns the exact real x rounded to T (to
// nearest, ties to even, overflow to infinity), knowing x only through the exact comparison
// sign_against(m) = sign(x - m) for exact numbers m of type NT (Mpzf, or the kernel's field
// type). The estimate (any double near x, NaN allowed) only decides where the search starts:
// the result is found by exact comparisons alone (a galloping search from the estimate, then
// bisection over the ordered T values, then one midpoint comparison), so it is correct however
// bad the estimate is; an estimate within a few ulps makes it cost ~4 comparisons, the worst
// (the wrong sign, NaN) about 130.

template <class T>
struct Bits;
template <>
struct Bits<float> {
  using type = std::uint32_t;
};
template <>
struct Bits<double> {
  using type = std::uint64_t;
};

// A monotone integer key of the T values: key(-x) = -key(x), key(+-0) = 0, key(inf) = the
// successor of key(max).
template <class T>
std::int64_t key_of(T x) {
  const T magnitude = std::abs(x);
  typename Bits<T>::type bits;
  std::memcpy(&bits, &magnitude, sizeof bits);
  const auto k = static_cast<std::int64_t>(bits);
  return x < 0 ? -k : k;
}
template <class T>
T value_of_key(std::int64_t k) {
  const auto bits = static_cast<typename Bits<T>::type>(k < 0 ? -k : k);
  T magnitude;
  std::memcpy(&magnitude, &bits, sizeof bits);
  return k < 0 ? -magnitude : magnitude;
}

template <class T, class NT, class SignAgainst>
T round_to_nearest(double estimate, const SignAgainst& sign_against) {
  const T inf = std::numeric_limits<T>::infinity();
  const std::int64_t inf_key = key_of(inf);
  // x >= value(k)?  (value(+-inf_key) = +-inf, against which a finite x compares trivially)
  const auto at_least = [&](std::int64_t k) {
    if (k >= inf_key) return false;
    if (k <= -inf_key) return true;
    return sign_against(NT(static_cast<double>(value_of_key<T>(k)))) >= 0;
  };
  // The keys span [-inf_key, inf_key], nearly 2^64 of them: from an estimate on the wrong side
  // of zero (-max for a positive x) the gallop needs a step of 2^63, beyond int64. So the step
  // saturates at inf_key, which keeps every key sum below and the bracket's width in range (the
  // unsaturated step overflowed, undefined behaviour, and in practice the search never ended).
  const auto doubled = [inf_key](std::int64_t step) {
    return step > inf_key / 2 ? inf_key : 2 * step;
  };
  std::int64_t start = 0;
  if (!std::isnan(estimate)) {
    const T guess = static_cast<T>(
        std::fmax(std::fmin(estimate, double(std::numeric_limits<T>::max())),
                  -double(std::numeric_limits<T>::max())));
    start = key_of(guess);
  }
  // Bracket: value(lo) <= x < value(hi).
  std::int64_t lo, hi;
  if (at_least(start)) {
    lo = start;
    std::int64_t step = 1;
    hi = start + 1;
    while (hi < inf_key && at_least(hi)) {
      lo = hi;
      step = doubled(step);
      hi = hi > inf_key - step ? inf_key : hi + step;
    }
  } else {
    hi = start;
    std::int64_t step = 1;
    lo = start - 1;
    while (lo > -inf_key && !at_least(lo)) {
      hi = lo;
      step = doubled(step);
      lo = lo < -inf_key + step ? -inf_key : lo - step;
    }
  }
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (at_least(mid)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // x == value(lo)?
  if (lo > -inf_key && sign_against(NT(static_cast<double>(value_of_key<T>(lo)))) == 0) {
    return value_of_key<T>(lo) + T(0);
  }
  // value(lo) < x < value(hi): compare with the midpoint. Beyond max the neighbour is the
  // virtual 2^emax (the next value if the exponent range went on), as IEEE 754 rounds.
  const auto exact_value = [](std::int64_t k) {
    if (k >= key_of(std::numeric_limits<T>::infinity()) ||
        k <= -key_of(std::numeric_limits<T>::infinity())) {
      const NT half_overflow(std::ldexp(1.0, std::numeric_limits<T>::max_exponent - 1));
      return k > 0 ? half_overflow * NT(2.0) : -(half_overflow * NT(2.0));
    }
    return NT(static_cast<double>(value_of_key<T>(k)));
  };
  const NT midpoint = (exact_value(lo) + exact_value(hi)) * NT(0.5);
  const int side = sign_against(midpoint);
  std::int64_t chosen;
  if (side < 0) {
    chosen = lo;
  } else if (side > 0) {
    chosen = hi;
  } else {
    // A tie: the even significand; at the overflow boundary the "even" neighbour is 2^emax,
    // i.e. infinity.
    if (hi >= inf_key) {
      chosen = hi;
    } else if (lo <= -inf_key) {
      chosen = lo;
    } else {
      chosen = (lo % 2 == 0) ? lo : hi;
    }
  }
  if (chosen >= inf_key) return inf;
  if (chosen <= -inf_key) return -inf;
  return value_of_key<T>(chosen) + T(0);
}

}  // namespace raykit::oracle::detail

namespace raykit::oracle::detail {

// ---- CGAL's kernel (cgal_kernel.cpp) --------------------------------------------------------
// Preconditions: a valid ray with a non-empty span; a non-degenerate triangle; a valid sphere;
// a non-zero normal.

// CGAL::squared_distance(Point_3 p, Triangle_3(a, b, c)), Epeck, its exact rational stored in
// result (an initialised mpq_t). CGAL 5.5 answers degenerate triangles too (the distance to the
// three segments, a zero-length segment being its point: Distance_3/Point_3_Triangle_3.h).
void cgal_squared_distance_triangle(const Vec3<double>& p, const Vec3<double>& a,
                                    const Vec3<double>& b, const Vec3<double>& c, mpq_t result);

// do_intersect(Ray_3 / Segment_3 / Line_3 / Point_3 of the span, Triangle_3(a, b, c)), Epeck.
bool cgal_do_intersect_triangle(const RayD& ray, const Vec3<double>& a, const Vec3<double>& b,
                                const Vec3<double>& c);

// do_intersect(span, Sphere_3(center, r * r)) with CGAL's meaning for each span (the ball for
// rays and lines, the surface for segments, has_on_boundary for a point).
bool cgal_do_intersect_sphere(const RayD& ray, const Vec3<double>& center, double radius);

// do_intersect(span, Plane_3(n.x, n.y, n.z, D)) (has_on for a point).
bool cgal_do_intersect_plane(const RayD& ray, const Vec3<double>& normal, double offset);

}  // namespace raykit::oracle::detail
