// raykit-cast — a progress bar on stderr, advanced once per finished scanline (or arbitrated
// pixel), drawn only when stderr is a terminal (so logs, pipes and ctest see nothing).
#pragma once

#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>

namespace raykit::cast {

[[nodiscard]] bool stderr_is_terminal() noexcept;

class ProgressBar {
 public:
  // "<label> [#####.....]  50% (300/600 <unit>)"
  ProgressBar(std::string label, std::size_t total, std::string unit, bool enabled);
  ~ProgressBar();  // ends the line it drew
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance();  // thread-safe

 private:
  std::string label_;
  std::size_t total_;
  std::string unit_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  int drawn_percent_ = -1;
};

}  // namespace raykit::cast
