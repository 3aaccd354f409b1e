#!/usr/bin/env bash
# The Python package's test suite (python/tests, pytest): installs the Python test dependencies
# from PyPI (numpy, pytest, hypothesis, trimesh, rtree; embreex if it installs), builds and installs
# ./python with the CGAL arbiter raykit._oracle, fetches the real meshes, and runs pytest.
#   bash tools/python-test.sh [pytest arguments]
# Needs the Debian packages of tools/install-deps.sh (tools/test.sh runs it first). The build
# is cached in ${PYTHON_BUILD_DIR:-./build-python}; PYTHON overrides the interpreter.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${PYTHON:-python3}
build_dir=${PYTHON_BUILD_DIR:-$root/build-python}
pip=("$python" -m pip install --quiet --disable-pip-version-check --root-user-action=ignore)

"${pip[@]}" numpy pytest hypothesis "trimesh==5.2.5" rtree
"${pip[@]}" embreex || echo "python-test: *** embreex did not install: trimesh's Embree path is skipped ***" >&2
RAYKIT_PYTHON_ORACLE=ON "${pip[@]}" --force-reinstall --no-deps \
  --config-settings=build-dir="$build_dir/{wheel_tag}" "$root/python"
bash "$root/tools/fetch-test-data.sh"
bash "$root/tools/fetch-bench-data.sh"
# The cross-check fails instead of skipping when the arbiter, trimesh or the meshes are missing.
cd "$root/python"
RAYKIT_PYTHON_CROSSCHECK_REQUIRED=1 RAYKIT_TEST_DATA_REQUIRED=${RAYKIT_TEST_DATA_REQUIRED:-0} \
  "$python" -m pytest -q tests "$@"
