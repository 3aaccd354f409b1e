#!/usr/bin/env bash
# The fuzz smoke run of CI: builds the libFuzzer targets with clang++ into ./build-fuzz and runs
# each for SECONDS (default 60) of wall time from its committed corpus (fuzz/corpus/<target>,
# copied to a scratch directory so the repository is never written), with the dictionary and a
# fixed seed. Any finding (crash, property violation, sanitizer report, an input beyond the
# target's time or memory limits, fuzz/target-flags.sh) fails: exit status 1, the artifact and
# its log named.
#   bash tools/fuzz-smoke.sh [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
bash "$root/tools/install-deps.sh"
build_dir=${BUILD_DIR:-$root/build-fuzz}
CXX=clang++ cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRAYKIT_BUILD_TESTS=OFF -DRAYKIT_BUILD_TOOLS=OFF -DRAYKIT_BUILD_LIBS=OFF -DRAYKIT_BUILD_FUZZ=ON
targets=(fuzz_triangle fuzz_sphere fuzz_plane fuzz_polygon fuzz_oracle fuzz_mesh fuzz_scene_file)
source "$root/fuzz/target-flags.sh"
cmake --build "$build_dir" --parallel "$(nproc)" --target "${targets[@]/%/_fuzzer}"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=0
for target in "${targets[@]}"; do
  mkdir -p "$scratch/$target/corpus" "$scratch/$target/artifacts"
  log=$scratch/$target/log
  # shellcheck disable=SC2046
  if "$build_dir/fuzz/${target}_fuzzer" -max_total_time="$seconds" -seed=1 -print_final_stats=1 \
      $(raykit_fuzz_target_flags "$target") -artifact_prefix="$scratch/$target/artifacts/" \
      "$scratch/$target/corpus" "$root/fuzz/corpus/$target" >"$log" 2>&1; then
    echo "fuzz-smoke: $target clean: $(grep -E '^#[0-9]+' "$log" | tail -n 1 | cut -d' ' -f1-7)"
  else
    failed=1
    echo "fuzz-smoke: *** $target FOUND A PROBLEM ***" >&2
    grep -E -A8 'property violated|ERROR: |runtime error' "$log" | head -n 40 >&2 || tail -n 40 "$log" >&2
    for artifact in "$scratch/$target/artifacts"/*; do
      [ -e "$artifact" ] && echo "fuzz-smoke: artifact (hex): $(od -An -tx1 -v "$artifact" | tr -d ' \n')" >&2
    done
  fi
done
exit "$failed"
