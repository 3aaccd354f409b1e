#include "shading.hpp"

#include <algorithm>
#include <cmath>

#include "shadow_ray.hpp"
#include "surface.hpp"

namespace raykit::cast {

namespace {

Colour add_scaled(const Colour& sum, double scale, const Colour& colour) {
  return {sum[0] + scale * colour[0], sum[1] + scale * colour[1], sum[2] + scale * colour[2]};
}

Colour multiply(const Colour& first, const Colour& second) {
  return {first[0] * second[0], first[1] * second[1], first[2] * second[2]};
}

std::uint8_t encode_srgb(double linear) {
  const double x = linear > 0 ? std::min(linear, 1.0) : 0.0;  // NaN goes to 0 as well
  const double encoded = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(255 * encoded));
}

}  // namespace

template <class T>
Colour shade(const World<T>& world, const Scene<T>& scene, const Ray<T>& ray,
             const SceneHit<T>& hit, std::uint64_t& shadow_rays) {
  const Material& material = world.geometry[hit.geometry].material;
  const SurfacePoint surface = surface_at(world, ray, hit);
  const Vec3<double> to_eye = -normalize(convert<double>(ray.dir));
  Colour colour = add_scaled({0, 0, 0}, material.ambient,
                             multiply(world.ambient_light, surface.albedo));
  for (const LightDescription& light : world.lights) {
    const Vec3<double> to_light = light.position - surface.position;
    const double distance = length(to_light);
    if (!(distance > 0)) continue;
    const Vec3<double> l = to_light / distance;
    if (!(dot(surface.geometric_normal, l) > 0)) continue;  // the light is behind the surface
    ++shadow_rays;
    if (scene.occluded(shadow_ray(world, ray, hit, convert<T>(light.position)))) continue;
    const Vec3<double>& n = surface.shading_normal;
    const double n_dot_l = dot(n, l);
    const double diffuse = material.diffuse * std::max(0.0, n_dot_l);
    const Vec3<double> reflected = (2 * n_dot_l) * n - l;
    const double r_dot_v = std::max(0.0, dot(reflected, to_eye));
    const double specular = n_dot_l > 0 && material.specular > 0
                                ? material.specular * std::pow(r_dot_v, material.shininess)
                                : 0.0;
    // k_d C max(0, N.L) + k_s max(0, R.V)^n, the specular part white.
    const Colour reflectance = add_scaled({specular, specular, specular}, diffuse, surface.albedo);
    colour = add_scaled(colour, 1.0, multiply(light.colour, reflectance));
  }
  return colour;
}

Rgb8 to_srgb8(const Colour& linear) noexcept {
  return {encode_srgb(linear[0]), encode_srgb(linear[1]), encode_srgb(linear[2])};
}

template Colour shade(const World<float>&, const Scene<float>&, const Ray<float>&,
                      const SceneHit<float>&, std::uint64_t&);
template Colour shade(const World<double>&, const Scene<double>&, const Ray<double>&,
                      const SceneHit<double>&, std::uint64_t&);

}  // namespace raykit::cast
