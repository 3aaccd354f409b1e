# Benchmarks (Google Benchmark): never run by ctest, never fail a build on timing.
# -O3 -march=native on these binaries only (never on an exported target); raykit's
# -ffp-contract=off still applies, so native FMA never changes a result.
# The scene benchmark (scene/) needs no Google Benchmark: plain timing, see scene/CMakeLists.txt.
if(TARGET raykit::scene)
  add_subdirectory(scene)
endif()

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "raykit: Google Benchmark not found, tools/bench skipped")
  return()
endif()
add_executable(raykit-kernel-bench kernel_bench.cpp)
target_link_libraries(raykit-kernel-bench PRIVATE raykit::raykit benchmark::benchmark)
target_compile_options(raykit-kernel-bench PRIVATE -O3 -march=native)

add_executable(raykit-fallback-rate fallback_rate.cpp)
target_link_libraries(raykit-fallback-rate PRIVATE raykit::raykit)
target_compile_options(raykit-fallback-rate PRIVATE -O2)
