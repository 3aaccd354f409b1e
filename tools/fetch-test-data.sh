#!/usr/bin/env bash
# Fetches the real closed meshes of the [watertight] suite (tests/watertight_test.cpp) from
# Debian's libcgal-demo package (CGAL 5.5's demo data; provenance and licence in
# tests/data/README.md) into a cache:
#
#   ${RAYKIT_TEST_DATA:-$HOME/.cache/raykit-test-data}/cgal-demo/{eight.off,anchor.off,...}
#
# Idempotent: when every mesh and the PROVENANCE file are present it does nothing. ctest runs it
# as the fixture "watertight.fetch_test_data" before the [watertight] tests. Exit status and
# requirements: tools/fetch-common.sh (0 with a loud message when the meshes cannot be fetched:
# the suite then skips the real meshes with a warning and still runs the generated ones;
# RAYKIT_TEST_DATA_REQUIRED=1 makes that an error, 2).
set -euo pipefail
fetch_name=fetch-test-data
fetch_skip="the [watertight] suite will skip the real meshes"
. "$(dirname "$0")/fetch-common.sh"

target=$fetch_cache/cgal-demo
meshes=(eight.off anchor.off joint.off)
package=libcgal-demo

complete=1
for mesh in "${meshes[@]}"; do [ -s "$target/$mesh" ] || complete=0; done
[ -s "$target/PROVENANCE" ] || complete=0
if [ "$complete" = 1 ]; then
  echo "fetch-test-data: cached in $target"
  exit 0
fi

fetch_package "$package"
# The package holds the demo data as a tarball inside its documentation directory.
data=$(find "$fetch_work/package" -name data.tar.gz -print -quit)
[ -n "$data" ] || fetch_unavailable "$package $fetch_version has no data.tar.gz"
members=()
for mesh in "${meshes[@]}"; do members+=("data/meshes/$mesh"); done
tar -xzf "$data" -C "$fetch_work" "${members[@]}" || fetch_unavailable "meshes missing from data.tar.gz"

mkdir -p "$target"
for mesh in "${meshes[@]}"; do cp "$fetch_work/data/meshes/$mesh" "$target/$mesh"; done
{
  echo "Source: Debian package $package $fetch_version ($(basename "$fetch_deb")), fetched $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "Path in the package: /usr/share/doc/libcgal-dev/data.tar.gz, members data/meshes/*.off"
  echo "Licence: CGAL's upstream LICENSE (quoted in /usr/share/doc/libcgal-dev/copyright):"
  echo "  files without an explicit copyright notice, such as these data files, are under"
  echo "  Creative Commons CC0 1.0 (https://creativecommons.org/publicdomain/zero/1.0/)."
  echo "sha256:"
  (cd "$target" && sha256sum "${meshes[@]}")
} >"$target/PROVENANCE"
if [ -r /usr/share/doc/libcgal-dev/copyright ]; then
  cp /usr/share/doc/libcgal-dev/copyright "$target/copyright"
fi
echo "fetch-test-data: ${meshes[*]} from $package $fetch_version cached in $target"
