#include "json_reader.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace raykit::cast {

namespace {

std::string type_name(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "something else";
  }
}

std::string join(const std::set<std::string>& keys) {
  std::string joined;
  for (const std::string& key : keys) joined += (joined.empty() ? "" : ", ") + key;
  return joined;
}

}  // namespace

std::string JsonValue::where() const {
  return file + ": " + (path.empty() ? std::string("top level") : path);
}

void JsonValue::fail(const std::string& problem) const {
  throw std::runtime_error(where() + ": " + problem);
}

JsonValue JsonValue::member(const std::string& key) const {
  return {value.at(key), file, path.empty() ? key : path + "." + key};
}

double JsonValue::number() const {
  if (!value.is_number()) fail("expected a number, got " + type_name(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

double JsonValue::number_in(double low, double high) const {
  const double x = number();
  if (!(low <= x && x <= high)) {
    fail("expected a number in [" + Json(low).dump() + ", " + Json(high).dump() + "], got " +
         value.dump());
  }
  return x;
}

double JsonValue::positive_number() const {
  const double x = number();
  if (!(x > 0)) fail("expected a positive number, got " + value.dump());
  return x;
}

std::string JsonValue::string() const {
  if (!value.is_string()) fail("expected a string, got " + type_name(value));
  return value.get<std::string>();
}

std::size_t JsonValue::array_size() const {
  if (!value.is_array()) fail("expected an array, got " + type_name(value));
  return value.size();
}

JsonValue JsonValue::element(std::size_t index) const {
  return {value.at(index), file, path + "[" + std::to_string(index) + "]"};
}

Vec3<double> JsonValue::vec3() const {
  if (array_size() != 3) fail("expected an array of 3 numbers [x, y, z]");
  return {element(0).number(), element(1).number(), element(2).number()};
}

std::array<double, 3> JsonValue::colour() const {
  if (array_size() != 3) fail("expected an array of 3 numbers [r, g, b]");
  std::array<double, 3> colour{};
  for (std::size_t i = 0; i < 3; ++i) {
    colour[i] = element(i).number();
    if (colour[i] < 0) element(i).fail("a colour component must be >= 0");
  }
  return colour;
}

JsonObject::JsonObject(const JsonValue& value, std::initializer_list<const char*> known_keys)
    : value_(value) {
  if (!value.value.is_object()) value.fail("expected an object, got " + type_name(value.value));
  const std::set<std::string> known(known_keys.begin(), known_keys.end());
  for (const auto& item : value.value.items()) {
    if (known.count(item.key()) == 0) {
      value.fail("unknown key \"" + item.key() + "\" (known keys: " + join(known) + ")");
    }
  }
}

bool JsonObject::has(const char* key) const { return value_.value.contains(key); }

std::optional<JsonValue> JsonObject::optional(const char* key) const {
  if (!has(key)) return std::nullopt;
  return value_.member(key);
}

JsonValue JsonObject::required(const char* key) const {
  if (!has(key)) value_.fail(std::string("missing key \"") + key + "\"");
  return value_.member(key);
}

}  // namespace raykit::cast
