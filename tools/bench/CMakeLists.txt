# Benchmarks (Google Benchmark): timings are never run by ctest and never fail a build (the
# ctest bench.kernel_tools below only checks the tooling on a few cases).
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
# The CGAL anchors compile once, in their own library: CGAL::CGAL's usage requirements
# (-frounding-math among them) must not reach the raykit kernels being timed. Found here as
# lib/oracle finds it (the top level includes CTest before, see lib/oracle/CMakeLists.txt).
find_package(CGAL 5.5 REQUIRED)
find_package(glm CONFIG REQUIRED)
add_library(raykit_bench_cgal STATIC cgal_baselines.cpp)
target_include_directories(raykit_bench_cgal PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(raykit_bench_cgal PUBLIC raykit::raykit PRIVATE CGAL::CGAL raykit_warnings)
target_compile_definitions(raykit_bench_cgal PRIVATE CGAL_NDEBUG)
# The same code generation as the benchmark binary it is linked into, so the anchors are fair.
target_compile_options(raykit_bench_cgal PRIVATE -O3 -march=native
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_executable(raykit-kernel-bench kernel_bench.cpp)
target_include_directories(raykit-kernel-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(raykit-kernel-bench PRIVATE raykit::raykit raykit_bench_cgal glm::glm benchmark::benchmark
  raykit_warnings)
target_compile_options(raykit-kernel-bench PRIVATE -O3 -march=native)

add_executable(raykit-fallback-rate fallback_rate.cpp)
target_include_directories(raykit-fallback-rate PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(raykit-fallback-rate PRIVATE raykit::raykit raykit_warnings)
target_compile_options(raykit-fallback-rate PRIVATE -O2)

# The tooling end to end on a few cases (tools/bench/smoke_test.sh; never a timing test). The
# bunny comes from the fixture mesh.fetch_bench_data of tests/CMakeLists.txt.
if(BUILD_TESTING)
  add_test(NAME bench.kernel_tools
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh $<TARGET_FILE:raykit-kernel-bench>
            $<TARGET_FILE:raykit-fallback-rate> ${CMAKE_CURRENT_BINARY_DIR}/smoke_test_work)
  set_tests_properties(bench.kernel_tools PROPERTIES FIXTURES_REQUIRED raykit_bench_data)
endif()
