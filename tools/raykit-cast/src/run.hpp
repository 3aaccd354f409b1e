// raykit-cast — one run: read the scene, build it in the chosen precision, render, compare,
// arbitrate, write the PNGs, report.
#pragma once

#include "options.hpp"

namespace raykit::cast {

// Returns the exit status. Throws on bad input (raykit::MeshError, std::runtime_error with a
// message naming the file and the problem); main turns that into a message and status 1.
[[nodiscard]] int run(const Options& options);

}  // namespace raykit::cast
