// fuzz_scene_file: raykit-cast's scene reader (read_scene_file: camera, background, meshes,
// transforms, materials, spheres, planes, polygons, lights) over the input as a scene file.
// Properties: every document is read, or refused with a std::runtime_error
// "<path>: <where>: <problem>", where <where> is "malformed JSON" (with nlohmann's position)
// or a key path the document has ("top level", "meshes[0].transform.rotate[1].axis"); nothing
// else escapes (nlohmann's own exceptions, a bad_alloc are findings).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "input_file.hpp"
#include "property.hpp"
#include "scene_file.hpp"

namespace {

using raykit_fuzz::require;

// Whether `where` ("top level", "a.b[2].c") names a value of the document.
bool names_a_value(const nlohmann::json& document, const std::string& where) {
  if (where == "top level") return true;
  const nlohmann::json* value = &document;
  std::size_t position = 0;
  while (position < where.size()) {
    if (where[position] == '[') {
      const std::size_t close = where.find(']', position);
      if (close == std::string::npos || !value->is_array()) return false;
      const std::string digits = where.substr(position + 1, close - position - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
      const std::size_t index = std::stoul(digits);
      if (index >= value->size()) return false;
      value = &(*value)[index];
      position = close + 1;
      continue;
    }
    if (where[position] == '.') ++position;
    const std::size_t end = std::min(where.find_first_of(".[", position), where.size());
    const std::string key = where.substr(position, end - position);
    if (!value->is_object() || !value->contains(key)) return false;
    value = &(*value)[key];
    position = end;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = raykit_fuzz::input_directory().write("scene.json", data, size);
  try {
    static_cast<void>(raykit::cast::read_scene_file(path));
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    require(message.rfind(path + ": ", 0) == 0, "the message begins with the path", message);
    const std::string rest = message.substr(path.size() + 2);
    if (rest.rfind("malformed JSON: ", 0) == 0) return 0;
    const std::size_t colon = rest.find(": ");
    require(colon != std::string::npos, "the message names where, then the problem", message);
    const nlohmann::json document = nlohmann::json::parse(data, data + size, nullptr, false);
    require(!document.is_discarded(), "only malformed JSON is refused as such", message);
    require(names_a_value(document, rest.substr(0, colon)), "the message names a key path of the document",
            message);
  } catch (const std::exception& error) {
    require(false, "read_scene_file throws nothing but std::runtime_error", error.what());
  } catch (...) {
    require(false, "read_scene_file throws nothing but std::runtime_error", "(not a std::exception)");
  }
  return 0;
}
