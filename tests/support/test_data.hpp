// Test support: where the fetched real meshes are (tools/fetch-*.sh):
// ${RAYKIT_TEST_DATA:-$HOME/.cache/raykit-test-data}/<subdirectory>.
#pragma once

#include <cstdlib>
#include <string>

namespace raykit_test {

inline std::string test_data_directory(const std::string& subdirectory) {
  if (const char* configured = std::getenv("RAYKIT_TEST_DATA"); configured != nullptr && *configured != '\0') {
    return std::string(configured) + "/" + subdirectory;
  }
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : "/tmp") + "/.cache/raykit-test-data/" + subdirectory;
}

}  // namespace raykit_test
