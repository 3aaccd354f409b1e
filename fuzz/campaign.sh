#!/usr/bin/env bash
# A long fuzz campaign: runs each named target until it has used BUDGET seconds of CPU time
# (user + system, measured, not wall time, so a busy machine still gets the full budget), in
# chunks of CHUNK wall seconds, into a scratch corpus seeded by the committed one. Findings go
# to OUT/<target>/artifacts/; the cov/ft lines of each chunk to OUT/<target>/log.
#
#   fuzz/campaign.sh BUILD_DIR OUT [BUDGET=1800] [CHUNK=600] TARGET...
#   e.g. fuzz/campaign.sh build-fuzz /tmp/campaign 1800 600 fuzz_mesh
set -euo pipefail
build=$1 out=$2 budget=${3:-1800} chunk=${4:-600}
shift 4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/target-flags.sh"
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
    # The target's dictionary and limits (target-flags.sh): an input beyond them is a finding
    # (slow-unit / timeout / oom artifact).
    # shellcheck disable=SC2046
    "$binary" -max_total_time="$chunk" -print_final_stats=1 $(raykit_fuzz_target_flags "$target") \
      -artifact_prefix="$dir/artifacts/" \
      "$dir/corpus" "$here/corpus/$target" >>"$dir/log" 2>&1 || echo "round $round: exit $?" >>"$dir/log"
    used=$(( ($(children_ticks) - base) / $(getconf CLK_TCK) ))
    echo "round $round: cpu seconds so far $used" >>"$dir/log"
  done
  echo "$target: $used CPU seconds" >>"$out/summary"
done
