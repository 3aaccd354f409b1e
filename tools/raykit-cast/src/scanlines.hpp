// raykit-cast — the seed's scanline loop, on N threads: each scanline is one task that writes
// only its own pixels and its own counters, so the result is the same for every thread count
// and schedule (no shared accumulation whose order could vary).
#pragma once

#include <cstddef>
#include <functional>

#include "progress.hpp"

namespace raykit::cast {

// Calls render_row(y) for y = 0 .. rows - 1 inside a tbb::task_arena of `threads` threads
// (raykit::Scene's own batch parallelism, if used inside, joins the same arena), advancing
// `progress` after each row.
void for_each_scanline(std::size_t rows, std::size_t threads, ProgressBar& progress,
                       const std::function<void(std::size_t)>& render_row);

}  // namespace raykit::cast
