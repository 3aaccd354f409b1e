#!/usr/bin/env bash
# The kernel benchmarks in one command: fetches the bunny, builds raykit-kernel-bench and
# raykit-fallback-rate (Release; -O3 -march=native on the benchmark binary only), runs them
# and prints Markdown tables (tools/bench/report.py) on stdout; Google Benchmark's console
# output goes to stderr and its JSON to <build dir>/kernel-bench.json.
#
#   tools/bench/run-kernels.sh [build dir, default <repo>/build-bench]
#
# Environment: RAYKIT_BENCH_REPETITIONS (3; the median is reported), RAYKIT_BENCH_MIN_TIME
# (0.2 s per repetition), RAYKIT_BENCH_FILTER (a Google Benchmark regex, default all),
# RAYKIT_FALLBACK_TESTS (1000000 tests per workload; 0 skips the fallback count).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-bench}
repetitions=${RAYKIT_BENCH_REPETITIONS:-3}
min_time=${RAYKIT_BENCH_MIN_TIME:-0.2}
filter=${RAYKIT_BENCH_FILTER:-.}
fallback_tests=${RAYKIT_FALLBACK_TESTS:-1000000}

RAYKIT_TEST_DATA_REQUIRED=1 bash "$root/tools/fetch-bench-data.sh" >&2
if [ -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
else
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target raykit-kernel-bench raykit-fallback-rate -j2 >&2
bench=$build/tools/bench/raykit-kernel-bench
[ -x "$bench" ] || { echo "run-kernels: $bench was not built (is libbenchmark-dev installed? tools/install-deps.sh)" >&2; exit 1; }

json=$build/kernel-bench.json
echo "run-kernels: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(uname -sr)," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
"$bench" --benchmark_filter="$filter" --benchmark_repetitions="$repetitions" \
  --benchmark_report_aggregates_only=true --benchmark_min_time="$min_time" \
  --benchmark_out="$json" --benchmark_out_format=json >&2
python3 "$root/tools/bench/report.py" "$json"
if [ "$fallback_tests" != 0 ]; then
  echo
  "$build/tools/bench/raykit-fallback-rate" "$fallback_tests"
fi
