// raykit — the floating-point rounding constants that error bounds are written with.
//
// unit_roundoff<T> is u = epsilon / 2, the relative error of one rounding to nearest;
// gamma<T>(n) = n u / (1 - n u) bounds the relative error of n successive roundings (Higham,
// "Accuracy and Stability of Numerical Algorithms", 2nd ed., 2002, lemma 3.1), as pbrt-v4's
// gamma(n). shadow_epsilon<T> is pbrt's ShadowEpsilon: a ray toward a point stops at
// 1 - shadow_epsilon of the way, short of the point's own surface.
#pragma once

#include <limits>

namespace raykit {

template <class T>
inline constexpr T unit_roundoff = std::numeric_limits<T>::epsilon() / 2;

template <class T>
[[nodiscard]] constexpr T gamma(int n) noexcept {
  return n * unit_roundoff<T> / (1 - n * unit_roundoff<T>);
}

template <class T>
inline constexpr T shadow_epsilon = T(1e-4);

}  // namespace raykit
