// raykit-cast — the seed's Shade(point, ray): "calculate surface normal vector; use Phong
// illumination formula (or something similar) to calculate contributions of each light
// source", with shadow rays "from surface point toward light source".
#pragma once

#include <cstdint>

#include "description.hpp"
#include "raykit/image.hpp"
#include "raykit/ray.hpp"
#include "raykit/scene.hpp"
#include "world.hpp"

namespace raykit::cast {

// Phong's model per light, in linear RGB (C the surface colour, N the shading normal, L the
// unit vector to the light, V the unit vector to the eye, R = 2 (N.L) N - L the mirrored L):
//   I = k_a I_a C + sum over lights with S = 1 of I_l (k_d C max(0, N.L) + k_s max(0, R.V)^n)
// S = 1 when the light is on the viewer's side of the surface (the geometric normal, so an
// interpolated normal cannot light a face from behind) and its shadow ray is not occluded in
// `scene`. Point lights, no distance fall-off (the classic model). Each shadow ray cast adds 1
// to shadow_rays.
template <class T>
[[nodiscard]] Colour shade(const World<T>& world, const Scene<T>& scene, const Ray<T>& ray,
                           const SceneHit<T>& hit, std::uint64_t& shadow_rays);

// Linear [0, 1] to 8-bit sRGB (IEC 61966-2-1 transfer curve), after clamping each component to
// [0, 1]: no tone mapping, so over-bright light saturates to white.
[[nodiscard]] Rgb8 to_srgb8(const Colour& linear) noexcept;

}  // namespace raykit::cast
