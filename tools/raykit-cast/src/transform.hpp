// raykit-cast — affine transforms of meshes: x -> linear x + translation.
#pragma once

#include <array>

#include "raykit/vec.hpp"

namespace raykit::cast {

struct Transform {
  // Row-major 3x3 linear part; the identity by default.
  std::array<std::array<double, 3>, 3> linear{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3<double> translation{0, 0, 0};

  [[nodiscard]] bool is_identity() const noexcept;
  [[nodiscard]] Vec3<double> apply_to_point(const Vec3<double>& point) const noexcept;
  // Normals transform by the inverse transpose of the linear part (then need normalising).
  [[nodiscard]] Vec3<double> apply_to_normal(const Vec3<double>& normal) const noexcept;
  [[nodiscard]] double determinant() const noexcept;
};

[[nodiscard]] bool operator==(const Transform& first, const Transform& second) noexcept;

// first, then second: (second ∘ first)(x) = second(first(x)).
[[nodiscard]] Transform then(const Transform& first, const Transform& second) noexcept;

[[nodiscard]] Transform translation(const Vec3<double>& offset) noexcept;
[[nodiscard]] Transform scaling(const Vec3<double>& factors) noexcept;
// Right-handed rotation by `degrees` about `axis` (any nonzero length; Rodrigues' formula).
[[nodiscard]] Transform rotation(const Vec3<double>& axis, double degrees) noexcept;

}  // namespace raykit::cast
