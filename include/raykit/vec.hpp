// raykit — Vec3, the three-component vector every routine is written in.
//
// An aggregate (brace-initialise it: Vec3<double>{1, 2, 3}) with the small algebra the
// intersection formulas need. The routines use T = float or double (Ray<T> insists); wider
// fallbacks and test references use long double, and the exact predicates evaluate the very
// same formulas (cross, dot, -) over raykit's exact number types (include/raykit/exact/), whose
// sums and products change type as they grow; so +, - , dot and cross take any component types
// and return whatever the components' arithmetic returns. Nothing here allocates or throws.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace raykit {

// The scalar types raykit's routines are written and tested for. Ray<T> (and so every routine)
// requires one of them.
template <class T>
inline constexpr bool is_supported_scalar_v = std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
struct Vec3 {
  T x, y, z;

  // Component by axis index 0, 1, 2 (x, y, z); used to pick the dominant axis of a normal.
  [[nodiscard]] constexpr T operator[](std::size_t axis) const noexcept {
    return axis == 0 ? x : (axis == 1 ? y : z);
  }
};

template <class T, class U>
[[nodiscard]] constexpr auto operator+(const Vec3<T>& u, const Vec3<U>& v) noexcept
    -> Vec3<decltype(u.x + v.x)> {
  return {u.x + v.x, u.y + v.y, u.z + v.z};
}
template <class T, class U>
[[nodiscard]] constexpr auto operator-(const Vec3<T>& u, const Vec3<U>& v) noexcept
    -> Vec3<decltype(u.x - v.x)> {
  return {u.x - v.x, u.y - v.y, u.z - v.z};
}
template <class T>
[[nodiscard]] constexpr auto operator-(const Vec3<T>& u) noexcept -> Vec3<decltype(-u.x)> {
  return {-u.x, -u.y, -u.z};
}
template <class T>
[[nodiscard]] constexpr Vec3<T> operator*(T s, const Vec3<T>& v) noexcept {
  return {s * v.x, s * v.y, s * v.z};
}
template <class T>
[[nodiscard]] constexpr Vec3<T> operator*(const Vec3<T>& v, T s) noexcept {
  return s * v;
}
template <class T>
[[nodiscard]] constexpr Vec3<T> operator/(const Vec3<T>& v, T s) noexcept {
  return {v.x / s, v.y / s, v.z / s};
}
template <class T>
[[nodiscard]] constexpr bool operator==(const Vec3<T>& u, const Vec3<T>& v) noexcept {
  return u.x == v.x && u.y == v.y && u.z == v.z;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const Vec3<T>& u, const Vec3<T>& v) noexcept {
  return !(u == v);
}

template <class T, class U>
[[nodiscard]] constexpr auto dot(const Vec3<T>& u, const Vec3<U>& v) noexcept {
  return u.x * v.x + u.y * v.y + u.z * v.z;
}
template <class T, class U>
[[nodiscard]] constexpr auto cross(const Vec3<T>& u, const Vec3<U>& v) noexcept
    -> Vec3<decltype(u.y * v.z - u.z * v.y)> {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
template <class T>
[[nodiscard]] constexpr T length_squared(const Vec3<T>& v) noexcept {
  return dot(v, v);
}
template <class T>
[[nodiscard]] T length(const Vec3<T>& v) noexcept {
  return std::sqrt(length_squared(v));
}
// v / |v|; the zero vector stays NaN, as the division says — callers check first.
template <class T>
[[nodiscard]] Vec3<T> normalize(const Vec3<T>& v) noexcept {
  return v / length(v);
}
template <class T>
[[nodiscard]] Vec3<T> abs(const Vec3<T>& v) noexcept {
  return {std::abs(v.x), std::abs(v.y), std::abs(v.z)};
}
// is_finite and is_zero: & rather than &&, three comparisons and no branch.
template <class T>
[[nodiscard]] bool is_finite(const Vec3<T>& v) noexcept {
  const bool x = std::isfinite(v.x), y = std::isfinite(v.y), z = std::isfinite(v.z);
  return x & y & z;
}
template <class T>
[[nodiscard]] constexpr bool is_zero(const Vec3<T>& v) noexcept {
  return (v.x == 0) & (v.y == 0) & (v.z == 0);
}

// Index of the component of largest magnitude (ties go to the lower axis, so the choice is
// deterministic). The seed's "project onto the plane where the normal's component is largest".
template <class T>
[[nodiscard]] constexpr std::size_t dominant_axis(const Vec3<T>& v) noexcept {
  const T ax = v.x < 0 ? -v.x : v.x;
  const T ay = v.y < 0 ? -v.y : v.y;
  const T az = v.z < 0 ? -v.z : v.z;
  // Arithmetic on the comparisons, not branches: a camera's rays change dominant axis from one
  // ray to the next, which a branch would mispredict.
  const bool x_dominant = (ax >= ay) & (ax >= az);
  const bool z_over_y = !(ay >= az);
  return static_cast<std::size_t>(!x_dominant) + static_cast<std::size_t>(!x_dominant & z_over_y);
}

// x + 0: turns -0.0 into +0.0 and leaves every other value, NaN included, as it is. Hits are
// returned through it so that a t or a barycentric of zero never prints as "-0".
template <class T>
[[nodiscard]] constexpr T positive_zero(T x) noexcept {
  return x + T(0);
}

// Exact widening (float -> double is exact) or rounding narrowing, component by component.
template <class To, class From>
[[nodiscard]] constexpr Vec3<To> convert(const Vec3<From>& v) noexcept {
  return {static_cast<To>(v.x), static_cast<To>(v.y), static_cast<To>(v.z)};
}

}  // namespace raykit
