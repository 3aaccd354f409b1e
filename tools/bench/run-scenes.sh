#!/usr/bin/env bash
# The scene benchmark in one command: fetches the bunny, builds raykit-scene-bench (Release) and
# runs every configuration as its own process under /usr/bin/time -v (peak memory), then prints
# Markdown tables: closest-hit and any-hit rays/s on 1 (per CPU second) and 2 threads (wall clock), ratios to raykit::Scene's
# embree_native kernel and to plain Embree's rtcIntersect1 / rtcOccluded1, build s, peak MB.
#
#   tools/bench/run-scenes.sh [BUILD_DIR]       (default: <repo>/build-bench-release)
#
# Environment: RAYKIT_BENCH_MESHES (default "bunny bunny-x16"), RAYKIT_BENCH_SIDE (rays per set:
# side^2, default 512), RAYKIT_BENCH_REPEATS (best of, default 3), RAYKIT_BENCH_RAW (a file
# that keeps the raw tab-separated results). Needs /usr/bin/time (Debian package time).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-bench-release}
meshes=${RAYKIT_BENCH_MESHES:-bunny bunny-x16}

if [ ! -x /usr/bin/time ]; then
  echo "run-scenes: /usr/bin/time not found (Debian package time; tools/install-deps.sh installs it)" >&2
  exit 2
fi
RAYKIT_TEST_DATA_REQUIRED=1 bash "$root/tools/fetch-bench-data.sh" >&2
generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DRAYKIT_BUILD_TESTS=OFF \
  -DRAYKIT_BUILD_FUZZ=OFF >/dev/null
cmake --build "$build" --target raykit-scene-bench -j2 >&2
bench=$build/tools/bench/scene/raykit-scene-bench

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=${RAYKIT_BENCH_RAW:-$work/results.tsv}
: >"$results"
configurations=("none" "embree" "embree robust" "cgal")
for precision in float double; do
  for kernel in embree_native moller_trumbore watertight exact exact_half_open; do
    configurations+=("scene $kernel $precision")
  done
done
for mesh in $meshes; do
  for configuration in "${configurations[@]}"; do
    echo "run-scenes: $mesh $configuration" >&2
    # shellcheck disable=SC2086  # the configuration is words on purpose
    /usr/bin/time -v -o "$work/time" "$bench" "$mesh" $configuration >"$work/one" 2>"$work/log" || {
      cat "$work/log" >&2
      exit 1
    }
    peak_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time")
    cat "$work/one" >>"$results"
    if [ "$configuration" = none ]; then
      printf 'peak\t%s\t%s\t%s\n' "$mesh" "mesh + rays only" "$peak_kb" >>"$results"
      sed -n 's/.*: \([0-9]*\) triangles.*/triangles\t'"$mesh"'\t\1/p' "$work/log" >>"$results"
    fi
    awk -F'\t' -v kb="$peak_kb" '$1 == "build" {printf "peak\t%s\t%s\t%s\n", $2, $3, kb}' "$work/one" >>"$results"
  done
done

awk -F'\t' -v side="${RAYKIT_BENCH_SIDE:-512}" '
  function reference(engine, base) {  # the same-precision embree_native row
    return engine ~ / double$/ || engine ~ /^cgal/ ? base " double" : base " float"
  }
  function commit_seconds(mesh, engine) {
    if (!((mesh, engine) in commit) || commit[mesh, engine] < 0) return "-"
    return sprintf("%.3f", commit[mesh, engine])
  }
  function mrays(key) { return (key in speed) ? sprintf("%.2f", speed[key] / 1e6) : "-" }
  function ratio(key, other) {
    return (key in speed && other in speed) ? sprintf("%.2f", speed[key] / speed[other]) : "-"
  }
  $1 == "triangles" { triangles[$2] = $3 }
  $1 == "peak" { peak[$2, $3] = $4; if (!(($2, $3) in seen)) { seen[$2, $3] = 1; order[$2] = order[$2] "\t" $3 } }
  $1 == "build" { build[$2, $3] = $4; commit[$2, $3] = $5; held[$2, $3] = $6 }
  # 1 thread: rays per CPU second of the thread; 2 threads: rays per wall-clock second
  $1 == "rays" { speed[$2, $3, $4, $5, $6] = $6 == 1 ? $10 : $7; hits[$2, $3, $4, $5, $6] = $8 }
  END {
    split("'"$meshes"'", mesh_list, " ")
    for (m = 1; m in mesh_list; ++m) {
      mesh = mesh_list[m]
      count = split(substr(order[mesh], 2), engines, "\t")
      printf "\n#### %s (%s triangles): closest hit, %d x %d camera rays\n\n", mesh, triangles[mesh], side, side
      print "| engine | 1 thread Mrays/CPU-s | 2 threads Mrays/s | x embree_native | x rtcIntersect1 | hits | build s | commit() s | held MB | peak MB |"
      print "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
      for (i = 1; i <= count; ++i) {
        e = engines[i]; k = mesh SUBSEP e SUBSEP "closest" SUBSEP "camera"
        native = mesh SUBSEP reference(e, "scene embree_native") SUBSEP "closest" SUBSEP "camera" SUBSEP 1
        direct = mesh SUBSEP "embree rtcIntersect1" SUBSEP "closest" SUBSEP "camera" SUBSEP 1
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.0f |\n", e, mrays(k SUBSEP 1), mrays(k SUBSEP 2),
               ratio(k SUBSEP 1, native), ratio(k SUBSEP 1, direct), ((k SUBSEP 1) in hits) ? hits[k, 1] : "-",
               ((mesh, e) in build) ? sprintf("%.3f", build[mesh, e]) : "-",
               commit_seconds(mesh, e), ((mesh, e) in held) ? sprintf("%.0f", held[mesh, e]) : "-", peak[mesh, e] / 1024
      }
      printf "\n#### %s: any hit (occluded), camera rays and %d inside rays of length 0.1 x diagonal\n\n", mesh, side * side
      print "| engine | camera 1 thread | camera 2 threads | inside 1 thread | inside 2 threads | x embree_native | x rtcOccluded1 | inside hits |"
      print "|---|---:|---:|---:|---:|---:|---:|---:|"
      for (i = 1; i <= count; ++i) {
        e = engines[i]; c = mesh SUBSEP e SUBSEP "any" SUBSEP "camera"; n = mesh SUBSEP e SUBSEP "any" SUBSEP "inside"
        if (!((c SUBSEP 1) in speed)) continue
        native = mesh SUBSEP reference(e, "scene embree_native") SUBSEP "any" SUBSEP "inside" SUBSEP 1
        direct = mesh SUBSEP "embree rtcIntersect1" SUBSEP "any" SUBSEP "inside" SUBSEP 1
        shown = e; sub(/rtcIntersect/, "rtcOccluded", shown)
        printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", shown, mrays(c SUBSEP 1), mrays(c SUBSEP 2), mrays(n SUBSEP 1),
               mrays(n SUBSEP 2), ratio(n SUBSEP 1, native), ratio(n SUBSEP 1, direct), hits[n, 1]
      }
    }
    print "\nMillions of rays per second, best of '"${RAYKIT_BENCH_REPEATS:-3}"' runs: 1 thread per second of the thread'"'"'s CPU time (robust to other load on the machine), 2 threads (task_arena(2) + parallel_reduce) per wall-clock second (so other load on the machine slows them). Ratios: 1 thread (any hit: inside rays) to raykit::Scene embree_native of the same precision (CGAL: double) and to plain Embree rtcIntersect1 / rtcOccluded1 (the rows embree rtcIntersect1 / rtcOccluded1).\nbuild s: from the mesh in memory to a structure that answers queries (raykit::Scene: add() + commit(); Embree: buffers + rtcCommitScene; CGAL: Triangle_3s + tree.build()), with Embree'"'"'s and TBB'"'"'s build threads on every core; held MB: the resident memory the built engine added (its structures once built, the rays and mesh excluded); peak MB: the whole process (maximum resident set of /usr/bin/time -v), mesh and rays included (the row mesh + rays only is that part alone)."
  }' "$results"
