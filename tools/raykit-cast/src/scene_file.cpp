#include "scene_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "json_reader.hpp"
#include "raykit/polygon.hpp"

namespace raykit::cast {

namespace {

template <class Read>
void for_each_element(const JsonValue& array, Read read) {
  const std::size_t size = array.array_size();
  for (std::size_t i = 0; i < size; ++i) read(array.element(i));
}

// object[key], an array, each element read by `read`; empty when the key is absent.
template <class Read>
auto read_list(const JsonObject& object, const char* key, Read read) {
  std::vector<decltype(read(std::declval<const JsonValue&>()))> list;
  if (auto array = object.optional(key)) {
    for_each_element(*array, [&](const JsonValue& one) { list.push_back(read(one)); });
  }
  return list;
}

Checker read_checker(const JsonValue& value) {
  const JsonObject object(value, {"color", "scale"});
  Checker checker;
  if (auto colour = object.optional("color")) checker.colour = colour->colour();
  if (auto scale = object.optional("scale")) checker.scale = scale->positive_number();
  return checker;
}

Material read_material(const JsonValue& value) {
  const JsonObject object(
      value, {"color", "ambient", "diffuse", "specular", "shininess", "checker"});
  Material material;
  if (auto colour = object.optional("color")) material.colour = colour->colour();
  if (auto ambient = object.optional("ambient")) material.ambient = ambient->number_in(0, 1e6);
  if (auto diffuse = object.optional("diffuse")) material.diffuse = diffuse->number_in(0, 1e6);
  if (auto specular = object.optional("specular")) {
    material.specular = specular->number_in(0, 1e6);
  }
  if (auto shininess = object.optional("shininess")) {
    material.shininess = shininess->number_in(0, 1e6);
  }
  if (auto checker = object.optional("checker")) material.checker = read_checker(*checker);
  return material;
}

Material read_optional_material(const JsonObject& object) {
  const auto material = object.optional("material");
  return material ? read_material(*material) : Material{};
}

Transform read_rotation(const JsonValue& value) {
  const JsonObject object(value, {"axis", "degrees"});
  const JsonValue axis_value = object.required("axis");
  const Vec3<double> axis = axis_value.vec3();
  if (is_zero(axis)) axis_value.fail("the rotation axis must not be zero");
  return rotation(axis, object.required("degrees").number());
}

// An affine 4x4 matrix in rows (the last row [0, 0, 0, 1]), or its first three rows.
Transform read_matrix(const JsonValue& value) {
  const std::size_t rows = value.array_size();
  if (rows != 3 && rows != 4) value.fail("expected 3 or 4 rows of 4 numbers");
  Transform transform;
  for (std::size_t i = 0; i < rows; ++i) {
    const JsonValue row = value.element(i);
    if (row.array_size() != 4) row.fail("expected a row of 4 numbers");
    std::array<double, 4> numbers{};
    for (std::size_t j = 0; j < 4; ++j) numbers[j] = row.element(j).number();
    if (i == 3) {
      if (numbers != std::array<double, 4>{0, 0, 0, 1}) {
        row.fail("only affine transforms are supported: the last row must be [0, 0, 0, 1]");
      }
      continue;
    }
    transform.linear[i] = {numbers[0], numbers[1], numbers[2]};
  }
  transform.translation = {value.value[0][3].get<double>(), value.value[1][3].get<double>(),
                           value.value[2][3].get<double>()};
  return transform;
}

// {"matrix": rows} or any of {"scale", "rotate", "translate"}, applied in that order.
Transform read_transform(const JsonValue& value) {
  const JsonObject object(value, {"matrix", "scale", "rotate", "translate"});
  Transform transform;
  if (auto matrix = object.optional("matrix")) {
    if (object.has("scale") || object.has("rotate") || object.has("translate")) {
      value.fail("\"matrix\" cannot be combined with scale, rotate or translate");
    }
    transform = read_matrix(*matrix);
  }
  if (auto scale = object.optional("scale")) {
    const Vec3<double> factors = scale->value.is_number()
                                     ? Vec3<double>{1, 1, 1} * scale->number()
                                     : scale->vec3();
    transform = scaling(factors);
  }
  if (auto rotate = object.optional("rotate")) {
    if (rotate->value.is_array()) {
      for_each_element(*rotate, [&](const JsonValue& one) {
        transform = then(transform, read_rotation(one));
      });
    } else {
      transform = then(transform, read_rotation(*rotate));
    }
  }
  if (auto translate = object.optional("translate")) {
    transform = then(transform, translation(translate->vec3()));
  }
  const double determinant = transform.determinant();
  if (!(std::abs(determinant) > 0) || !std::isfinite(determinant)) {
    value.fail("the transform is singular (zero scale?) or not finite");
  }
  return transform;
}

MeshDescription read_mesh(const JsonValue& value, const std::filesystem::path& folder) {
  const JsonObject object(value, {"file", "transform", "material", "vertex_colors"});
  MeshDescription mesh;
  const std::filesystem::path file = object.required("file").string();
  mesh.path = (file.is_relative() ? folder / file : file).string();
  if (auto transform = object.optional("transform")) mesh.transform = read_transform(*transform);
  mesh.material = read_optional_material(object);
  mesh.vertex_colours =
      read_list(object, "vertex_colors", [](const JsonValue& one) { return one.colour(); });
  mesh.origin = value.where();
  return mesh;
}

SphereDescription read_sphere(const JsonValue& value) {
  const JsonObject object(value, {"center", "radius", "material"});
  return {object.required("center").vec3(), object.required("radius").positive_number(),
          read_optional_material(object)};
}

// {"normal": n, "point": p} or {"normal": n, "d": d} (dot(n, x) + d == 0).
PlaneDescription read_plane(const JsonValue& value) {
  const JsonObject object(value, {"normal", "point", "d", "material"});
  const JsonValue normal_value = object.required("normal");
  const Vec3<double> normal = normal_value.vec3();
  if (is_zero(normal)) normal_value.fail("the plane normal must not be zero");
  if (object.has("point") == object.has("d")) {
    value.fail("give exactly one of \"point\" and \"d\"");
  }
  const auto point = object.optional("point");
  const double d = point ? -dot(normal, point->vec3()) : object.required("d").number();
  return {normal, d, read_optional_material(object)};
}

PolygonDescription read_polygon(const JsonValue& value) {
  const JsonObject object(value, {"vertices", "material"});
  const JsonValue vertices = object.required("vertices");
  PolygonDescription polygon;
  polygon.vertices = read_list(object, "vertices", [](const JsonValue& one) { return one.vec3(); });
  if (polygon.vertices.size() < 3) vertices.fail("a polygon needs at least 3 vertices");
  if (is_zero(newell_normal(PolygonView<double>{polygon.vertices.data(),
                                                polygon.vertices.size()}))) {
    vertices.fail("the polygon has zero area (collinear or coincident vertices)");
  }
  polygon.material = read_optional_material(object);
  return polygon;
}

LightDescription read_light(const JsonValue& value) {
  const JsonObject object(value, {"position", "color", "intensity"});
  LightDescription light;
  light.position = object.required("position").vec3();
  if (auto colour = object.optional("color")) light.colour = colour->colour();
  if (auto intensity = object.optional("intensity")) {
    const double scale = intensity->number_in(0, 1e6);
    for (double& component : light.colour) component *= scale;
  }
  return light;
}

CameraDescription read_camera(const JsonValue& value) {
  const JsonObject object(value, {"eye", "look_at", "up", "fov"});
  CameraDescription camera;
  if (auto eye = object.optional("eye")) camera.eye = eye->vec3();
  if (auto look_at = object.optional("look_at")) camera.look_at = look_at->vec3();
  if (auto up = object.optional("up")) {
    camera.up = up->vec3();
    if (is_zero(*camera.up)) up->fail("the up vector must not be zero");
  }
  if (auto fov = object.optional("fov")) {
    camera.fov_degrees = fov->number_in(0.01, 179);
  }
  return camera;
}

Json parse_file(const std::string& path) {
  errno = 0;
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open the scene file: " +
                             (errno != 0 ? std::strerror(errno) : "unknown error"));
  }
  try {
    return Json::parse(in);
  } catch (const Json::exception& error) {
    // A syntax error (nlohmann's message names the byte offset: "parse error at line 3,
    // column 7: ...") or a number beyond double's range ("number overflow parsing '1e400'").
    throw std::runtime_error(path + ": malformed JSON: " + error.what());
  }
}

}  // namespace

SceneDescription read_scene_file(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw std::runtime_error(path + ": cannot open the scene file: it is a directory");
  }
  const Json document = parse_file(path);
  const JsonValue root{document, path, ""};
  const JsonObject object(root, {"camera", "background", "ambient_light", "meshes", "spheres",
                                 "planes", "polygons", "lights"});
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  SceneDescription scene;
  if (auto camera = object.optional("camera")) scene.camera = read_camera(*camera);
  if (auto background = object.optional("background")) scene.background = background->colour();
  if (auto ambient = object.optional("ambient_light")) scene.ambient_light = ambient->colour();
  scene.meshes = read_list(object, "meshes", [&](const JsonValue& one) {
    return read_mesh(one, folder);
  });
  scene.spheres = read_list(object, "spheres", read_sphere);
  scene.planes = read_list(object, "planes", read_plane);
  scene.polygons = read_list(object, "polygons", read_polygon);
  scene.lights = read_list(object, "lights", read_light);
  return scene;
}

}  // namespace raykit::cast
