#!/usr/bin/env bash
# ctest bench.kernel_tools: the benchmark tooling works end to end (not a timing test).
#   smoke_test.sh <raykit-kernel-bench> <raykit-fallback-rate> <work dir>
# Asserts: the benchmark writes JSON that report.py turns into the ns, ratio and target tables;
# raykit's exact triangle test and CGAL Epick do_intersect (both exact decisions, rays [0, inf))
# report the same hit fraction on the bunny camera cases; report.py rejects a broken file with
# a message and exit status 1; raykit-fallback-rate prints one row per exact method and
# workload (23 per precision) and rejects a bad argument.
set -euo pipefail
bench=$1 fallback=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
fail() { echo "smoke_test: $*" >&2; exit 1; }

"$bench" --benchmark_filter='^triangle/camera/float/(textbook_moller_trumbore|moller_trumbore|watertight|exact|cgal_epick_do_intersect)$' \
  --benchmark_min_time=0.01 --benchmark_out="$work/kernels.json" --benchmark_out_format=json >/dev/null
python3 "$here/report.py" "$work/kernels.json" >"$work/report.md"
for expected in '**triangle, float: ns per test (ratio to textbook_moller_trumbore)**' \
                '**triangle, float: ratio to raykit'"'"'s moller_trumbore**' \
                '**triangle: speed-up over CGAL Epick do_intersect' '**Targets**' \
                '| triangle watertight / moller_trumbore, bunny camera, float | ≤ 1.1× |'; do
  grep -qF -- "$expected" "$work/report.md" || fail "report.md lacks: $expected"
done
python3 - "$work/kernels.json" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
exact = runs["triangle/camera/float/exact"]["hit_fraction"]
epick = runs["triangle/camera/float/cgal_epick_do_intersect"]["hit_fraction"]
if exact != epick or not 0.2 < exact < 0.45:
    sys.exit(f"smoke_test: hit fractions differ or are implausible: exact {exact}, Epick {epick}")
PY

echo '{"benchmarks": [' >"$work/broken.json"
if python3 "$here/report.py" "$work/broken.json" 2>"$work/broken.err"; then fail "report.py accepted a broken file"; fi
grep -q "broken.json" "$work/broken.err" || fail "report.py's error does not name the file"

"$fallback" 300 >"$work/fallback.md"
rows=$(grep -c '^| [a-z]* | [^|]* | \(float\|double\) | exact' "$work/fallback.md" || true)
[ "$rows" = 50 ] || fail "raykit-fallback-rate printed $rows rows, expected 50"
if "$fallback" 12x >/dev/null 2>&1; then fail "raykit-fallback-rate accepted '12x'"; fi
echo "smoke_test: ok"
