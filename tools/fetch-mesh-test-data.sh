#!/usr/bin/env bash
# Fetches the robustness corpus of tests/mesh_test.cpp: the OBJ, OFF, PLY and STL files of
# Debian's assimp-testmodels (Assimp's own test models, BSD-3-clause; 20 MB download), among
# them its invalid/ folder of malformed models (empty files, out-of-range indices, a face count
# meant to exhaust memory), into
#
#   ${RAYKIT_TEST_DATA:-$HOME/.cache/raykit-test-data}/assimp-testmodels/{invalid,OBJ,OFF,PLY,STL}/
#
# Only those folders' files with the extensions raykit reads are kept (about 5 MB). Idempotent.
# ctest runs it as the fixture "mesh.fetch_mesh_test_data". Exit status and requirements:
# tools/fetch-common.sh (0 with a loud message when the corpus cannot be fetched: the test then
# skips it with a warning; RAYKIT_TEST_DATA_REQUIRED=1 makes that an error, 2).
set -euo pipefail
fetch_name=fetch-mesh-test-data
fetch_skip="the [mesh] robustness test will skip the assimp-testmodels corpus"
. "$(dirname "$0")/fetch-common.sh"

target=$fetch_cache/assimp-testmodels
package=assimp-testmodels
folders=(invalid OBJ OFF PLY STL)
if [ -s "$target/PROVENANCE" ]; then
  echo "fetch-mesh-test-data: cached in $target"
  exit 0
fi

fetch_package "$package"
models=$fetch_work/package/usr/share/assimp/models
[ -d "$models/invalid" ] || fetch_unavailable "$package $fetch_version has no models/invalid"
rm -rf "$target"
for folder in "${folders[@]}"; do
  mkdir -p "$target/$folder"
  find "$models/$folder" -maxdepth 1 -type f \
    \( -iname '*.obj' -o -iname '*.off' -o -iname '*.ply' -o -iname '*.stl' \) \
    -exec cp {} "$target/$folder/" \;
done
copyright=$fetch_work/package/usr/share/doc/$package/copyright
[ -r "$copyright" ] && cp "$copyright" "$target/copyright"
{
  echo "Source: Debian package $package $fetch_version ($(basename "$fetch_deb")), fetched $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "Path in the package: /usr/share/assimp/models/{${folders[*]}}, files *.obj *.off *.ply *.stl"
  echo "Licence: BSD-3-clause, ASSIMP Development Team (the package's copyright file, copied here)"
  echo "sha256:"
  (cd "$target" && find . -type f ! -name PROVENANCE ! -name copyright | sort | xargs sha256sum)
} >"$target/PROVENANCE"
echo "fetch-mesh-test-data: $(find "$target" -type f ! -name PROVENANCE ! -name copyright | wc -l) files from $package $fetch_version cached in $target"
