#!/usr/bin/env bash
# Installs the dependencies, builds raykit and runs the whole test suite with ctest, then the
# Python package's pytest suite (tools/python-test.sh).
#   bash tools/test.sh              the suite, RelWithDebInfo, in ./build
#   bash tools/test.sh --sanitize   the same suite built with AddressSanitizer and
#                                   UndefinedBehaviorSanitizer (-fno-sanitize-recover=all: any
#                                   report fails the test), in ./build-sanitize; the tools
#                                   (raykit-cast, raykit-audit, raykit-hash, the benchmarks) and
#                                   their tests (cast_test, audit_test) are left out of that build:
#                                   the sanitizers watch the library, its compiled parts and the
#                                   oracle, and CI's time goes to the kernel's suites
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/install-deps.sh"
if [ "${1:-}" = "--sanitize" ]; then
  export BUILD_DIR=${BUILD_DIR:-$root/build-sanitize}
  # -O1 -g1: under ASan a test compiles in a third to a half of -O2 -g's time and runs about as
  # fast; the reports keep file:line (line tables). The oracle keeps its own -O2 (lib/oracle).
  bash "$root/tools/build.sh" -DRAYKIT_BUILD_TOOLS=OFF -DRAYKIT_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # The [oracle] families at 20,000 cases each instead of 100,000: the full count runs in the
  # plain suite; under the sanitizers the suites look for memory and UB errors, not rare cases.
  export RAYKIT_ORACLE_CASES=${RAYKIT_ORACLE_CASES:-20000}
else
  bash "$root/tools/build.sh"
fi
ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure --parallel "$(nproc)"
# The Python package (python/, pytest) after the C++ suite; not under the sanitizers (the
# extension module would need the ASan runtime preloaded into the interpreter).
if [ "${1:-}" != "--sanitize" ]; then
  bash "$root/tools/python-test.sh"
fi
