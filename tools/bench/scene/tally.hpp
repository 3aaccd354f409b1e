// What an engine returns for a range of rays: how many hit (closest hit: and the sum of their t,
// so that engines can be cross-checked on the same rays), and the driver that times it.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstddef>
#include <fstream>
#include <functional>

#include <unistd.h>

namespace raykit_bench {

struct Tally {
  std::size_t hits = 0;
  double t_sum = 0;
};
inline Tally operator+(Tally a, const Tally& b) { return {a.hits + b.hits, a.t_sum + b.t_sum}; }

// Answers rays [begin, end) of one ray set.
using RangeQuery = std::function<Tally(std::size_t begin, std::size_t end)>;

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The CPU time the calling thread has used: on a loaded machine (other builds on the same two
// cores) it counts only the time the benchmark actually ran, where wall time counts the waits.
inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The process's resident memory now, in MB (/proc/self/statm): its growth over an engine's
// construction is what the engine holds once built (build temporaries Embree has freed are not
// counted, unlike the process's peak).
inline double resident_megabytes() {
  std::ifstream statm("/proc/self/statm");
  double total_pages = 0, resident_pages = 0;
  statm >> total_pages >> resident_pages;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Throughput {
  double rays_per_second = 0;      // wall time, the best of the repeats
  double rays_per_cpu_second = 0;  // 1 thread: the thread's CPU time, the best of the repeats
  Tally tally;
};

// 1 thread: the calling thread answers every ray in order. More: a tbb::task_arena of that many
// threads runs a parallel_reduce over chunks of 64 rays, the same for every engine (the
// RayBatch API of raykit::Scene is the same parallel_for, without an arena).
inline Throughput measure(const RangeQuery& query, std::size_t count, int threads, int repeats) {
  Throughput result;
  tbb::task_arena arena(threads);
  for (int repeat = 0; repeat < repeats; ++repeat) {
    const auto start = Clock::now();
    Tally tally;
    if (threads == 1) {
      const double cpu_start = thread_cpu_seconds();
      tally = query(0, count);
      result.rays_per_cpu_second = std::max(result.rays_per_cpu_second, count / (thread_cpu_seconds() - cpu_start));
    } else {
      tally = arena.execute([&] {
        return tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, count, 64), Tally{},
            [&](const tbb::blocked_range<std::size_t>& range, Tally sum) { return sum + query(range.begin(), range.end()); },
            [](const Tally& a, const Tally& b) { return a + b; });
      });
    }
    const double seconds = seconds_since(start);
    result.rays_per_second = std::max(result.rays_per_second, count / seconds);
    result.tally = tally;
  }
  return result;
}

}  // namespace raykit_bench
