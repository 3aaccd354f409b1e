// raykit::scene internals — unit normals that neither overflow nor underflow on the way.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "raykit/vec.hpp"

namespace raykit::scene_detail {

// v / |v| rounded to T: v is scaled by a power of two first (exact), so |v| is computed without
// overflow or underflow whatever v's magnitude. nullopt for a zero or non-finite v.
template <class T, class U>
[[nodiscard]] std::optional<Vec3<T>> unit_vector(const Vec3<U>& v) noexcept {
  const U largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(largest > 0) || !std::isfinite(largest)) return std::nullopt;
  const int exponent = std::ilogb(largest);
  // The products with 2^-exponent round exactly as scalbn does (both correctly rounded), with
  // one libm call instead of three; per component only where 2^-exponent is not a normal U.
  const bool normal_factor = -exponent >= std::numeric_limits<U>::min_exponent - 1 &&
                             -exponent <= std::numeric_limits<U>::max_exponent - 1;
  const U factor = normal_factor ? std::scalbn(U(1), -exponent) : U(1);
  const Vec3<U> w = normal_factor ? Vec3<U>{v.x * factor, v.y * factor, v.z * factor}
                                  : Vec3<U>{std::scalbn(v.x, -exponent), std::scalbn(v.y, -exponent),
                                            std::scalbn(v.z, -exponent)};
  return convert<T>(w / std::sqrt(dot(w, w)));
}

}  // namespace raykit::scene_detail
