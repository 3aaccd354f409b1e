# raykit-scene-bench (scene_bench.cpp): raykit::Scene against plain Embree and CGAL's AABB_tree.
# Plain timing, no Google Benchmark; tools/bench/run-scenes.sh builds it Release and runs it.
# No -march: the scene library and Embree's own runtime dispatch are what is measured.
#
# CGAL's AABB_tree is compiled once, in its own static library (cgal_aabb.cpp). find_package(CGAL)
# is called in this directory's scope, as lib/oracle does: its package config adds its own Find
# modules to CMAKE_MODULE_PATH and declares option(BUILD_TESTING ... OFF), a no-op here because
# the top level includes CTest first; neither leaks out of this directory.
find_package(embree 3.13 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(CGAL 5.5 REQUIRED)

add_library(raykit_bench_cgal_aabb STATIC cgal_aabb.cpp)
target_link_libraries(raykit_bench_cgal_aabb PUBLIC raykit::raykit TBB::tbb PRIVATE CGAL::CGAL raykit_warnings)
target_compile_definitions(raykit_bench_cgal_aabb PRIVATE CGAL_NDEBUG)
# GCC 12 reports -Wmaybe-uninitialized inside CGAL's inlined headers (as in lib/oracle).
target_compile_options(raykit_bench_cgal_aabb PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_executable(raykit-scene-bench scene_bench.cpp embree_direct.cpp)
target_link_libraries(raykit-scene-bench PRIVATE raykit::scene raykit_bench_cgal_aabb embree TBB::tbb raykit_warnings)
