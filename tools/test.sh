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
#   bash tools/test.sh --thread     the [threads] tests (several threads on one scene, separate
#                                   scenes built at once, concurrent load_mesh; test names say
#                                   "concurrent") of scene_test and mesh_test, built alone with
#                                   clang's ThreadSanitizer, in ./build-thread; a report fails the
#                                   test (halt_on_error=1). TBB runs without worker threads (one
#                                   CPU) and TBB's header code uninstrumented, Embree and TBB's own
#                                   interceptor calls ignored: tools/tsan-ignorelist.txt and
#                                   tools/tsan.supp say why
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/install-deps.sh"
ctest_args=()
run_on=()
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
elif [ "${1:-}" = "--thread" ]; then
  export BUILD_DIR=${BUILD_DIR:-$root/build-thread}
  # Only the two test binaries and what they link (raykit::scene, raykit::mesh); no oracle.
  BUILD_TARGETS="scene_test mesh_test" bash "$root/tools/build.sh" -DCMAKE_CXX_COMPILER=clang++ \
    -DRAYKIT_BUILD_TOOLS=OFF -DRAYKIT_BUILD_BENCH=OFF -DRAYKIT_BUILD_FUZZ=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread -fsanitize-ignorelist=$root/tools/tsan-ignorelist.txt"
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tools/tsan.supp}
  ctest_args=(-R '^(scene|mesh)_test:.*concurrent' --fixture-exclude-any '.*')
  # One CPU, so TBB starts no worker threads: TBB hands a batch's ranges to its workers and
  # joins them inside libtbb.so, which ThreadSanitizer cannot see, so every result a worker
  # writes would be reported against the caller's read after the batch. The std::threads of
  # the tests are the concurrency checked (batch calls included, each on its calling thread).
  run_on=(taskset -c "$(taskset -pc $$ | sed 's/.*: //; s/[-,].*//')")
else
  bash "$root/tools/build.sh"
fi
"${run_on[@]}" ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure --parallel "$(nproc)" "${ctest_args[@]}"
# The Python package (python/, pytest) after the C++ suite; not under the sanitizers (the
# extension module would need the sanitizer runtime preloaded into the interpreter).
if [ -z "${1:-}" ]; then
  bash "$root/tools/python-test.sh"
fi
