#include "transform.hpp"

#include <cmath>

namespace raykit::cast {

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

Vec3<double> multiply(const Matrix& m, const Vec3<double>& v) noexcept {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Matrix multiply(const Matrix& a, const Matrix& b) noexcept {
  Matrix product{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) product[i][j] += a[i][k] * b[k][j];
    }
  }
  return product;
}

}  // namespace

bool Transform::is_identity() const noexcept {
  return *this == Transform{};
}

bool operator==(const Transform& first, const Transform& second) noexcept {
  return first.linear == second.linear && first.translation == second.translation;
}

Vec3<double> Transform::apply_to_point(const Vec3<double>& point) const noexcept {
  return multiply(linear, point) + translation;
}

// The inverse transpose is the cofactor matrix divided by the determinant: its rows are
// r1 x r2, r2 x r0, r0 x r1 (r_i the rows of the linear part) over det. Only the direction
// matters, so the positive factor 1/|det| is dropped and a mirror (det < 0) flips the sign.
Vec3<double> Transform::apply_to_normal(const Vec3<double>& normal) const noexcept {
  const Matrix& m = linear;
  const Vec3<double> r0{m[0][0], m[0][1], m[0][2]}, r1{m[1][0], m[1][1], m[1][2]},
      r2{m[2][0], m[2][1], m[2][2]};
  const Vec3<double> transformed{dot(cross(r1, r2), normal), dot(cross(r2, r0), normal),
                                 dot(cross(r0, r1), normal)};
  return determinant() < 0 ? -transformed : transformed;
}

double Transform::determinant() const noexcept {
  const Matrix& m = linear;
  return dot(Vec3<double>{m[0][0], m[0][1], m[0][2]},
             cross(Vec3<double>{m[1][0], m[1][1], m[1][2]},
                   Vec3<double>{m[2][0], m[2][1], m[2][2]}));
}

Transform then(const Transform& first, const Transform& second) noexcept {
  return {multiply(second.linear, first.linear),
          multiply(second.linear, first.translation) + second.translation};
}

Transform translation(const Vec3<double>& offset) noexcept {
  Transform transform;
  transform.translation = offset;
  return transform;
}

Transform scaling(const Vec3<double>& factors) noexcept {
  Transform transform;
  transform.linear = {{{factors.x, 0, 0}, {0, factors.y, 0}, {0, 0, factors.z}}};
  return transform;
}

Transform rotation(const Vec3<double>& axis, double degrees) noexcept {
  const Vec3<double> k = normalize(axis);
  const double angle = degrees * (M_PI / 180);
  const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
  Transform transform;
  transform.linear = {{{c + k.x * k.x * v, k.x * k.y * v - k.z * s, k.x * k.z * v + k.y * s},
                       {k.y * k.x * v + k.z * s, c + k.y * k.y * v, k.y * k.z * v - k.x * s},
                       {k.z * k.x * v - k.y * s, k.z * k.y * v + k.x * s, c + k.z * k.z * v}}};
  return transform;
}

}  // namespace raykit::cast
