// The leak map: a closed mesh seen from a point inside it, as an equirectangular panorama (every
// direction one pixel), shaded by the exact closest hit; on it, rays aimed exactly at points of
// every edge (63 dyadic points per edge in float) and at every vertex, drawn as a grey wireframe,
// and in red where Möller–Trumbore's ray escapes (hits no triangle: a leak). Exact's leaks, of
// which there must be none, would be drawn in yellow. Float, where leaks are common; the scene
// (raykit::scene, Embree BVH) with Kernel::moller_trumbore and Kernel::exact answers the rays.
#pragma once

#include <cstddef>
#include <string>

#include "results.hpp"

namespace raykit_audit {

// Reads the closed OFF mesh at off_path (std::runtime_error naming the file on failure) and
// writes the PNG to png_path (width x width / 2 pixels).
LeakMapResult render_leak_map(const std::string& off_path, const std::string& png_path, std::size_t width,
                              std::uint64_t seed);

}  // namespace raykit_audit
