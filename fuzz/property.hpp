// Shared by the fuzz targets: the property check. A broken property is printed with the case,
// then the process aborts, so that libFuzzer saves the input and the replay program fails.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace raykit_fuzz {

inline void require(bool holds, const char* property, const std::string& inputs) {
  if (holds) return;
  std::fprintf(stderr, "raykit fuzz: property violated: %s\n%s\n", property, inputs.c_str());
  std::abort();
}

}  // namespace raykit_fuzz
