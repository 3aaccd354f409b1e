// The far/small sphere sweep (as tests/sphere/support.hpp's sweep builds it): rays toward a sphere
// of radius r at distance D, the closest approach swept across the silhouette from 0.5 r to
// 1.5 r, for D/r from 10 to 10^7 (float) or 10^14 (double); each ray's hit/miss compared with
// the CGAL oracle on the rounded inputs, for naive, stable and exact.
#pragma once

#include <cstddef>
#include <vector>

#include "results.hpp"
#include "selection.hpp"

namespace raykit_audit {

// `offsets` rays per ratio and precision.
std::vector<SweepResult> run_sphere_sweep(const Selection& selection, std::size_t offsets);

}  // namespace raykit_audit
