// raykit — the triangle, its hit, face culling, and the checks the fast methods share.
#pragma once

#include <optional>

#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit {

template <class T>
struct Triangle {
  static_assert(is_supported_scalar_v<T>, "raykit: T must be float or double");
  Vec3<T> a, b, c;
};

// point = b0 a + b1 b + b2 c; b0 + b1 + b2 == 1 up to rounding (each method states how much).
template <class T>
struct TriangleHit {
  T t, b0, b1, b2;
};

// Face culling. The front face is the side toward which (b - a) x (c - a) points, i.e. the side
// from which a, b, c appear counter-clockwise: a ray hits the front face iff
// dot(dir, (b - a) x (c - a)) < 0. Cull::back discards hits on the back face (keeps front-face
// hits, as glCullFace(GL_BACK)); Cull::front discards hits on the front face. Each method reads
// the facing from the sign of its own determinant, which has the sign of -dot(dir, normal).
enum class Cull { none, back, front };

namespace detail {

template <class T>
[[nodiscard]] constexpr bool lexicographically_less(const Vec3<T>& u, const Vec3<T>& v) noexcept {
  return u.x < v.x || (u.x == v.x && (u.y < v.y || (u.y == v.y && u.z < v.z)));
}

// The one degenerate-triangle rejection of the three fast methods: finite vertices and a nonzero
// floating-point normal (an area that underflows counts as zero). The normal is computed from
// the vertices in lexicographic order so the answer depends on the vertex set only: (b - a) x
// (c - a) of a rotated triangle rounds differently and could be zero for one rotation only.
template <class T>
[[gnu::always_inline]] [[nodiscard]] inline bool is_hittable(const Triangle<T>& tri) noexcept {
  const bool finite_a = is_finite(tri.a), finite_b = is_finite(tri.b), finite_c = is_finite(tri.c);
  if (!(finite_a & finite_b & finite_c)) return false;
  // Only the first vertex of the order matters: swapping the other two negates every component
  // exactly (fl(x - y) == -fl(y - x)), and so does negating one edge. So the normals from the
  // three possible first vertices, written with the edges ab = b - a, ac = c - a, bc = c - b,
  // are cross(ab, ac), cross(bc, ab), cross(ac, bc) up to exact negations. Where all three are
  // zero or all three nonzero (every triangle but a few nearly degenerate ones) that is the
  // answer, with no lexicographic comparison; otherwise the first vertex picks one. Vertices
  // tied lexicographically differ at most in the signs of zero components, which turn no
  // component zero or nonzero.
  const Vec3<T> ab = tri.b - tri.a, ac = tri.c - tri.a, bc = tri.c - tri.b;
  // Usually the z components alone show all three nonzero.
  const bool z_a = cross(ab, ac).z != 0, z_b = cross(bc, ab).z != 0, z_c = cross(ac, bc).z != 0;
  if (z_a & z_b & z_c) return true;
  const bool from_a = !is_zero(cross(ab, ac)), from_b = !is_zero(cross(bc, ab)),
             from_c = !is_zero(cross(ac, bc));
  if ((from_a == from_b) & (from_b == from_c)) return from_a;
  if (!lexicographically_less(tri.b, tri.a) && !lexicographically_less(tri.c, tri.a)) return from_a;
  if (lexicographically_less(tri.b, tri.a) && !lexicographically_less(tri.c, tri.b)) return from_b;
  return from_c;
}

// Whether every condition holds, as a count of the true ones: && and & alike compile to a chain
// of branches (compilers split a & b), where the fast methods want one branch on hit or miss,
// whose outcome is the one a camera's rays make unpredictable.
template <class... Conditions>
[[nodiscard]] constexpr bool all_true(Conditions... conditions) noexcept {
  return (0 + ... + static_cast<int>(conditions)) == static_cast<int>(sizeof...(conditions));
}

// Culling by the sign of a method's determinant (det > 0: front face, see Cull).
[[nodiscard]] constexpr bool culled(Cull cull, bool front_facing) noexcept {
  return (cull == Cull::back && !front_facing) || (cull == Cull::front && front_facing);
}

// The fast methods' last step: a hit survives only for a valid ray and a hittable triangle.
// Checked last rather than first, off the miss path (about two thirds of the tests in a typical
// scene), with the same results: what runs before on such inputs is IEEE arithmetic on NaN and
// +-inf (the library requires IEC 559, see exact/error_free.hpp), which yields values, never
// traps or undefined behaviour, and every index (dominant_axis) and branch stays in bounds
// whatever the comparisons with NaN return. Forced inline, with is_valid and is_hittable: a call
// on the hit path makes the caller save and reload its floating-point registers (all of them
// are caller-saved on x86-64), which cost the fast methods more than the checks themselves.
template <class T>
[[gnu::always_inline]] [[nodiscard]] inline std::optional<TriangleHit<T>> valid_hit(
    const Ray<T>& ray, const Triangle<T>& tri, const std::optional<TriangleHit<T>>& hit) noexcept {
  if (!hit || !is_valid(ray) || !is_hittable(tri)) return std::nullopt;
  return hit;
}

}  // namespace detail

}  // namespace raykit
