// raykit-cast — what is to be rendered, as read from the scene file and the command line, in
// double precision and world coordinates (transforms applied later, by build_world).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "raykit/vec.hpp"
#include "transform.hpp"

namespace raykit::cast {

// Linear RGB (the shading model works in linear light; the PNG gets the sRGB curve).
using Colour = std::array<double, 3>;

// A UV checker: the square (floor(u scale) + floor(v scale)) odd takes `colour` instead of the
// material's own.
struct Checker {
  Colour colour{0.1, 0.1, 0.1};
  double scale = 8;
};

// The seed's Phong model (shading.hpp): ambient + diffuse + specular coefficients.
struct Material {
  Colour colour{0.8, 0.8, 0.8};  // diffuse (and ambient) reflectance
  double ambient = 0.1;
  double diffuse = 0.8;
  double specular = 0.3;
  double shininess = 32;
  std::optional<Checker> checker;
};

struct MeshDescription {
  std::string path;  // as given; relative paths resolved against the scene file's folder
  Transform transform;
  Material material;
  std::vector<Colour> vertex_colours;  // empty, or one per mesh vertex (Gouraud)
  std::string origin;                  // where it was described, for messages ("meshes[0]")
};

struct SphereDescription {
  Vec3<double> center;
  double radius;
  Material material;
};

// dot(normal, x) + d == 0, as raykit::Plane; the normal need not be unit length.
struct PlaneDescription {
  Vec3<double> normal;
  double d;
  Material material;
};

struct PolygonDescription {
  std::vector<Vec3<double>> vertices;
  Material material;
};

struct LightDescription {
  Vec3<double> position;
  Colour colour{1, 1, 1};  // already multiplied by the scene file's "intensity"
};

struct CameraDescription {
  std::optional<Vec3<double>> eye, look_at, up;
  std::optional<double> fov_degrees;  // vertical field of view
};

struct SceneDescription {
  std::vector<MeshDescription> meshes;
  std::vector<SphereDescription> spheres;
  std::vector<PlaneDescription> planes;
  std::vector<PolygonDescription> polygons;
  std::vector<LightDescription> lights;  // empty: one light placed by the camera (run.cpp)
  CameraDescription camera;
  Colour background{0.05, 0.05, 0.08};
  Colour ambient_light{1, 1, 1};
};

}  // namespace raykit::cast
