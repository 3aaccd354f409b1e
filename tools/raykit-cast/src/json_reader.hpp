// raykit-cast — checked reading of JSON values: every error names where it happened
// ("scene.json: spheres[1].radius: expected a number, got a string"), and objects reject keys
// they do not know, so a misspelt key is an error instead of being silently ignored.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "raykit/vec.hpp"

namespace raykit::cast {

using Json = nlohmann::json;

// A JSON value and where it is: the file and the path inside it ("meshes[0].transform"; empty
// for the top level).
struct JsonValue {
  const Json& value;
  std::string file;
  std::string path;

  [[nodiscard]] std::string where() const;  // "scene.json: meshes[0].transform"
  [[noreturn]] void fail(const std::string& problem) const;  // std::runtime_error
  [[nodiscard]] JsonValue member(const std::string& key) const;

  [[nodiscard]] double number() const;                     // finite
  [[nodiscard]] double number_in(double low, double high) const;  // low <= x <= high
  [[nodiscard]] double positive_number() const;            // finite, > 0
  [[nodiscard]] std::string string() const;
  [[nodiscard]] Vec3<double> vec3() const;                 // [x, y, z], finite
  [[nodiscard]] std::array<double, 3> colour() const;      // [r, g, b], finite, >= 0
  [[nodiscard]] std::size_t array_size() const;            // an array: its length
  [[nodiscard]] JsonValue element(std::size_t index) const;
};

// A JSON object with a fixed set of known keys: constructing it fails on any other key.
class JsonObject {
 public:
  JsonObject(const JsonValue& value, std::initializer_list<const char*> known_keys);
  [[nodiscard]] std::optional<JsonValue> optional(const char* key) const;
  [[nodiscard]] JsonValue required(const char* key) const;
  [[nodiscard]] bool has(const char* key) const;
  [[nodiscard]] const JsonValue& value() const noexcept { return value_; }

 private:
  JsonValue value_;
};

}  // namespace raykit::cast
