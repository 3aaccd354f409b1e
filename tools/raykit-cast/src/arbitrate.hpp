// raykit-cast — deciding, for each pixel where two kernels differ, which one was right
// (--arbitrate), with the CGAL exact oracle (raykit::oracle) as the judge.
#pragma once

#include <cstdint>
#include <vector>

#include "camera.hpp"
#include "render.hpp"
#include "world.hpp"

namespace raykit::cast {

// Over the differing pixels: first_right / second_right count the pixels where that kernel's
// answer is right, whatever the other's; both_right those where both are (two primitives at
// the same exact distance, such as the triangles on either side of a shared edge);
// both_wrong those where neither is. first_right + second_right - both_right + both_wrong ==
// the number of differing pixels.
struct ArbitrateCounts {
  std::uint64_t first_right = 0, second_right = 0, both_right = 0, both_wrong = 0;
};

// The eye ray of each differing pixel (the very ray in T the kernels saw, widened exactly to
// double) is tested by the oracle against every primitive of the world widened to double:
// raykit::oracle::intersect for triangles, spheres, planes and polygons, each exact and its t
// the exact value correctly rounded to double. Triangles are first filtered by their bounding
// boxes, grown by far more than the slab test's rounding so no hit is ever filtered out.
// The right answer: a miss when no primitive is hit; else every primitive whose oracle t
// equals the smallest oracle t, except triangles that another triangle beats exactly
// (oracle::compare_hit_parameters). A kernel is right when its answer is a miss for a miss, or
// one of those primitives. A sphere, plane or polygon whose t rounds like another primitive's
// stays among the nearest: the oracle orders only two triangles' hits exactly.
// Runs on one thread (the oracle is called for the differing pixels only), with a progress bar
// over them when show_progress.
template <class T>
[[nodiscard]] ArbitrateCounts arbitrate(const World<T>& world, const Camera& camera,
                                        const std::vector<PixelHit>& first,
                                        const std::vector<PixelHit>& second, bool show_progress);

}  // namespace raykit::cast
