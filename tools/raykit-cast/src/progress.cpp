#include "progress.hpp"

#include <cstdio>
#include <utility>
#include <string>

#include <unistd.h>

namespace raykit::cast {

bool stderr_is_terminal() noexcept { return isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, std::size_t total, std::string unit, bool enabled)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(enabled && total > 0) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && drawn_percent_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::advance() {
  const std::size_t done = ++done_;
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done / total_);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (percent <= drawn_percent_) return;  // redraw only when the percentage grows
  drawn_percent_ = percent;
  constexpr int width = 40;
  const int filled = percent * width / 100;
  std::fprintf(stderr, "\r%s [%s%s] %3d%% (%zu/%zu %s)", label_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), '.').c_str(), percent, done,
               total_, unit_.c_str());
  std::fflush(stderr);
}

}  // namespace raykit::cast
