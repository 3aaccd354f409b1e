#!/usr/bin/env bash
# Configures and builds raykit into ./build (Release with debug info, Ninja). Used by
# tools/demo.sh and tools/test.sh; BUILD_DIR overrides the folder, BUILD_TARGETS (a space-separated
# list) builds only those targets.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
# shellcheck disable=SC2086
cmake --build "$build_dir" --parallel "$(nproc)" ${BUILD_TARGETS:+--target $BUILD_TARGETS}
