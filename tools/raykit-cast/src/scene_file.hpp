// raykit-cast — the scene file (JSON; schema in tools/raykit-cast/README.md).
#pragma once

#include <string>

#include "description.hpp"

namespace raykit::cast {

// Reads and validates a scene file. Relative mesh paths are resolved against the file's folder.
// Throws std::runtime_error "<path>: <where in the file>: <problem>" for a missing or
// unreadable file, malformed JSON, an unknown key, a value of the wrong type or out of range.
[[nodiscard]] SceneDescription read_scene_file(const std::string& path);

}  // namespace raykit::cast
