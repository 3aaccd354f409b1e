// raykit-cast — arbitrary output values: debugging images of the eye rays' closest hits
// instead of the shaded image (--aov). A miss is black in every one of them.
#pragma once

#include <cstdint>

#include "raykit/image.hpp"
#include "raykit/scene.hpp"

namespace raykit::cast {

enum class Aov { shaded, depth, normal, id, barycentric };

// normal: the geometric normal (unit, not flipped) as ((n + 1) / 2) * 255.
// id: a colour hashed from (geometry, primitive), never black (each triangle its own colour).
// barycentric: (b0, b1, b2) * 255 (a sphere, plane or polygon is red: 1, 0, 0).
// depth needs the whole image's range: see depth_grey.
template <class T>
[[nodiscard]] Rgb8 aov_colour(Aov aov, const SceneHit<T>& hit) noexcept;

// depth: t (the distance from the eye, eye rays being unit) mapped linearly from the nearest
// hit of the image, 255, to the farthest, 32 (so every hit is brighter than a miss).
[[nodiscard]] Rgb8 depth_grey(double depth, double nearest, double farthest) noexcept;

}  // namespace raykit::cast
