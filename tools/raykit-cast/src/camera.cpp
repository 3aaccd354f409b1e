#include "camera.hpp"

#include <cmath>
#include <stdexcept>

namespace raykit::cast {

namespace {

constexpr double degrees_to_radians = M_PI / 180;

void require_bounds(const Bounds& bounds, const char* what) {
  if (bounds.empty()) {
    throw std::runtime_error(std::string("the scene has nothing to frame (planes only?): give ") +
                             what + " (--eye/--look-at or the scene file's camera)");
  }
}

}  // namespace

Camera make_camera(const CameraDescription& settings, const Bounds& bounds, ImageSize size) {
  const double fov = settings.fov_degrees.value_or(default_fov_degrees);
  const double tan_half_fov = std::tan(0.5 * fov * degrees_to_radians);
  const Vec3<double> up_hint = settings.up.value_or(Vec3<double>{0, 1, 0});

  if (!settings.look_at) require_bounds(bounds, "a look-at point");
  const Vec3<double> look_at = settings.look_at.value_or(bounds.center());
  Vec3<double> eye;
  if (settings.eye) {
    eye = *settings.eye;
  } else {
    require_bounds(bounds, "an eye position");
    // The enclosing sphere of the box fills the narrower of the two fields of view.
    const double radius = std::max(0.5 * length(bounds.diagonal()), 1e-9) +
                          length(bounds.center() - look_at);
    const double aspect = static_cast<double>(size.width) / static_cast<double>(size.height);
    const double tan_narrow = tan_half_fov * std::min(1.0, aspect);
    const double sin_narrow = tan_narrow / std::sqrt(1 + tan_narrow * tan_narrow);
    eye = look_at + (1.05 * radius / sin_narrow) * normalize(Vec3<double>{0.55, 0.45, 1});
  }
  const Vec3<double> view = look_at - eye;
  if (!(length(view) > 0)) throw std::runtime_error("the eye and the look-at point coincide");
  const Vec3<double> forward = normalize(view);
  const Vec3<double> right_unnormalized = cross(forward, up_hint);
  if (!(length(right_unnormalized) > 1e-12 * length(up_hint))) {
    throw std::runtime_error("the up vector is parallel to the view direction");
  }
  const Vec3<double> right = normalize(right_unnormalized);
  return Camera{eye, forward, right, cross(right, forward), tan_half_fov, size, length(view)};
}

}  // namespace raykit::cast
