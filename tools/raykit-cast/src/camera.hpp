// raykit-cast — the pinhole camera of the seed's ray caster: "shoot ray from eye point through
// pixel (x,y) into scene".
#pragma once

#include <cstddef>

#include "bounds.hpp"
#include "description.hpp"
#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit::cast {

struct ImageSize {
  std::size_t width, height;
};

struct Camera {
  Vec3<double> eye;
  Vec3<double> forward, right, up;  // orthonormal, right-handed: right = forward x up
  double tan_half_fov;              // vertical
  ImageSize size;
  double distance_to_target;        // |look_at - eye|

  // The ray through the centre of pixel (x, y), row 0 at the top, with a unit direction (so
  // t is the distance from the eye), computed in double and rounded to T.
  template <class T>
  [[nodiscard]] Ray<T> eye_ray(std::size_t x, std::size_t y) const noexcept {
    const double aspect = static_cast<double>(size.width) / static_cast<double>(size.height);
    const double across = (2 * (static_cast<double>(x) + 0.5) / size.width - 1) * aspect;
    const double down = 1 - 2 * (static_cast<double>(y) + 0.5) / size.height;
    const Vec3<double> direction =
        normalize(forward + (across * tan_half_fov) * right + (down * tan_half_fov) * up);
    return Ray<T>{convert<T>(eye), convert<T>(direction)};
  }
};

inline constexpr double default_fov_degrees = 40;

// The camera the settings ask for; what they leave open frames `bounds`: look_at defaults to
// the bounds' centre, the eye to a point in front, right of and above it (direction
// (0.55, 0.45, 1), y up) far enough for the bounds' enclosing sphere to fill the narrower field
// of view. Throws std::runtime_error when the bounds are empty and the eye or look-at is
// missing, when eye and look-at coincide, or when up is parallel to the view direction.
[[nodiscard]] Camera make_camera(const CameraDescription& settings, const Bounds& bounds,
                                 ImageSize size);

}  // namespace raykit::cast
