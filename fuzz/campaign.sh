#!/usr/bin/env bash
# A long fuzz campaign: runs each named target until it has used BUDGET seconds of CPU time
# (user + system, measured, not wall time, so a busy machine still gets the full budget), in
# chunks of CHUNK wall seconds, into a scratch corpus seeded by the committed one. Findings go
# to OUT/<target>/artifacts/; the cov/ft lines of each chunk to OUT/<target>/log.
#
#   fuzz/campaign.sh BUILD_DIR OUT [BUDGET=1800] [CHUNK=600] TARGET...
#   e.g. fuzz/campaign.sh build-fuzz /tmp/campaign 1800 600 fuzz_triangle fuzz_sphere
set -euo pipefail
build=$1 out=$2 budget=${3:-1800} chunk=${4:-600}
shift 4
here=$(cd "$(dirname "$0")" && pwd)
for target in "$@"; do
  binary="$build/fuzz/${target}_fuzzer"
  [[ -x $binary ]] || { echo "campaign: $binary not built (configure with CXX=clang++)" >&2; exit 2; }
  dir="$out/$target"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  # CPU of reaped children in clock ticks: fields 16 and 17 of /proc/self/stat (cutime,
  # cstime); this shell's own time is negligible.
  children_ticks() { awk '{print $16 + $17}' /proc/$$/stat; }
  base=$(children_ticks) used=0 round=0
  while (( used < budget )); do
    round=$((round + 1))
    # -timeout: an input slower than 10 s is a finding (slow-unit / timeout artifact).
    "$binary" -max_total_time="$chunk" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
      -dict="$here/special.dict" -artifact_prefix="$dir/artifacts/" \
      "$dir/corpus" "$here/corpus/$target" >>"$dir/log" 2>&1 || echo "round $round: exit $?" >>"$dir/log"
    used=$(( ($(children_ticks) - base) / $(getconf CLK_TCK) ))
    echo "round $round: cpu seconds so far $used" >>"$dir/log"
  done
  echo "$target: $used CPU seconds" >>"$out/summary"
done
