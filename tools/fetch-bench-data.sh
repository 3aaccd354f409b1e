#!/usr/bin/env bash
# Fetches the real mesh of the benchmarks and of the [mesh] tests, the 69,666-triangle Stanford
# bunny that Debian's glmark2-data ships (/usr/share/glmark2/models/bunny.obj; package licence
# GPL-3+, the scan itself from the Stanford 3D Scanning Repository), into
#
#   ${RAYKIT_TEST_DATA:-$HOME/.cache/raykit-test-data}/glmark2/bunny.obj
#
# Idempotent. ctest runs it as the fixture "mesh.fetch_bench_data" before tests/mesh_test.cpp.
# Exit status and requirements: tools/fetch-common.sh (0 with a loud message when the bunny
# cannot be fetched: the [mesh] test skips it with a warning; RAYKIT_TEST_DATA_REQUIRED=1 makes
# that an error, 2).
set -euo pipefail
fetch_name=fetch-bench-data
fetch_skip="the benchmarks cannot run and the [mesh] tests will skip the bunny"
. "$(dirname "$0")/fetch-common.sh"

target=$fetch_cache/glmark2
package=glmark2-data
if [ -s "$target/bunny.obj" ] && [ -s "$target/PROVENANCE" ]; then
  echo "fetch-bench-data: cached in $target"
  exit 0
fi

fetch_package "$package"
source=$fetch_work/package/usr/share/glmark2/models/bunny.obj
[ -s "$source" ] || fetch_unavailable "$package $fetch_version has no models/bunny.obj"
mkdir -p "$target"
cp "$source" "$target/bunny.obj"
{
  echo "Source: Debian package $package $fetch_version ($(basename "$fetch_deb")), fetched $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "Path in the package: /usr/share/glmark2/models/bunny.obj"
  echo "Licence: GPL-3+ (the package); the scan: Stanford 3D Scanning Repository"
  echo "sha256:"
  (cd "$target" && sha256sum bunny.obj)
} >"$target/PROVENANCE"
echo "fetch-bench-data: bunny.obj from $package $fetch_version cached in $target"
