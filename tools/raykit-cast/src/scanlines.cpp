#include "scanlines.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace raykit::cast {

void for_each_scanline(std::size_t rows, std::size_t threads, ProgressBar& progress,
                       const std::function<void(std::size_t)>& render_row) {
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t y = range.begin(); y != range.end(); ++y) {
                          render_row(y);
                          progress.advance();
                        }
                      });
  });
}

}  // namespace raykit::cast
