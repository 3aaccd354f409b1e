find_package(Catch2 REQUIRED)
include(Catch)

# One Catch2 executable per test file; test files mirror headers (tests/triangle_test.cpp for
# include/raykit/triangle.hpp, tests/triangle/watertight_test.cpp for
# include/raykit/triangle/watertight.hpp, whose target is triangle_watertight_test).
file(GLOB raykit_test_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
# cast_test and audit_test run the raykit-cast and raykit-audit binaries: only with the tools.
if(NOT RAYKIT_BUILD_TOOLS)
  list(FILTER raykit_test_sources EXCLUDE REGEX "/(cast|audit)_test\\.cpp$")
endif()
foreach(source IN LISTS raykit_test_sources)
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" name "${relative}")
  string(REPLACE "/" "_" name "${name}")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE raykit::raykit raykit_warnings Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # discovered below, with their data fixtures
  if(NOT name MATCHES "^(watertight|mesh|scene_mesh|cast|audit)_test$")
    catch_discover_tests(${name} TEST_PREFIX "${name}: ")
  endif()
endforeach()

# The README's example, compiled and run, and checked to be the very text the README shows.
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE raykit::raykit raykit_warnings)
add_test(NAME readme.example_runs COMMAND readme_example)
set_tests_properties(readme.example_runs PROPERTIES PASS_REGULAR_EXPRESSION
  "triangle: t = 5, barycentrics = \\(0.5, 0.25, 0.25\\)\nsphere: t = 4, entering = 1\n")
add_test(NAME readme.example_in_sync
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_in_sync.cmake)

# The three ways to consume the package, each a separate CMake project built by ctest.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/package)
add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --component raykit
          --prefix ${package_dir}/prefix)
set_tests_properties(package.install PROPERTIES
  FIXTURES_SETUP raykit_installed)
foreach(way find_package add_subdirectory fetchcontent)
  add_test(NAME package.${way}
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
            ${CMAKE_CURRENT_SOURCE_DIR}/package/${way} ${package_dir}/${way}
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DCMAKE_PREFIX_PATH=${package_dir}/prefix
                            -DRAYKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                            -DRAYKIT_EXPECTED_VERSION=${PROJECT_VERSION}
                            -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
            --test-command consumer)
endforeach()
set_tests_properties(package.find_package PROPERTIES
  FIXTURES_REQUIRED raykit_installed)
# The installed compiled parts (find_package(raykit COMPONENTS mesh scene image)).
if(TARGET raykit::mesh AND TARGET raykit::scene AND TARGET raykit::image)
  add_test(NAME package.find_package_libs
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
            ${CMAKE_CURRENT_SOURCE_DIR}/package/find_package_libs ${package_dir}/find_package_libs
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DCMAKE_PREFIX_PATH=${package_dir}/prefix
                            -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                            # the static libraries' own flags (a sanitizer build needs its runtime)
                            "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
            --test-command consumer)
  set_tests_properties(package.find_package_libs PROPERTIES FIXTURES_REQUIRED raykit_installed)
endif()

# The exact-arithmetic tests compare with GMP rationals (libgmp-dev's gmpxx), an exact reference
# independent of raykit's expansion arithmetic. Nothing in include/ uses GMP.
target_link_libraries(expansion_test PRIVATE gmpxx gmp)
target_link_libraries(predicates_test PRIVATE gmpxx gmp)
target_link_libraries(triangle_exact_test PRIVATE gmpxx gmp)
target_link_libraries(exact_long_accumulator_test PRIVATE gmpxx gmp)
target_link_libraries(exact_fan_sum_test PRIVATE gmpxx gmp)
# The spawn_ray tests of planes and polygons decide sides with GMP rationals and ask the CGAL
# oracle (lib/oracle) whether a spawned ray meets the primitive again.
target_link_libraries(plane_spawn_test PRIVATE gmpxx gmp raykit::oracle)
target_link_libraries(polygon_spawn_test PRIVATE gmpxx gmp raykit::oracle)

# The suites that compare raykit against the CGAL exact oracle (lib/oracle). The oracle's own
# self-test re-derives answers with GMP rationals (gmpxx) rounded by MPFR; the [watertight]
# suite checks with rationals that its rays are built exactly. triangle_closest_point_test
# compares the closest-point distances with the oracle's exact distance, triangle_solid_angle_test
# the solid angles with the oracle's (MPFR from exact differences).
foreach(name oracle_self_test oracle_test watertight_test plane_exact_test sphere_exact_test
        triangle_closest_point_test triangle_solid_angle_test)
  target_link_libraries(${name} PRIVATE raykit::oracle)
endforeach()
target_link_libraries(oracle_self_test PRIVATE gmpxx gmp mpfr)
target_link_libraries(watertight_test PRIVATE gmpxx gmp)
# The real meshes of [watertight] come from Debian's libcgal-demo, fetched into a cache by
# tools/fetch-test-data.sh; ctest runs it first as a fixture (it succeeds, loudly, when the
# download is impossible, and the suite then skips the real meshes with a warning).
add_test(NAME watertight.fetch_test_data
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fetch-test-data.sh)
set_tests_properties(watertight.fetch_test_data PROPERTIES FIXTURES_SETUP raykit_test_data)
catch_discover_tests(watertight_test TEST_PREFIX "watertight_test: "
  PROPERTIES FIXTURES_REQUIRED raykit_test_data)

# include/raykit/eigen.hpp (the only header that includes Eigen).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(eigen_test PRIVATE Eigen3::Eigen)
add_test(NAME eigen.core_headers_without_eigen
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core_headers_without_eigen.cmake)
# The fast methods' headers (triangle/moller_trumbore.hpp, ..., plane/naive.hpp) never include
# the exact arithmetic (include/raykit/exact/).
add_test(NAME layout.fast_headers_without_exact
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -P ${CMAKE_CURRENT_SOURCE_DIR}/fast_headers_without_exact.cmake)

# lib/mesh. The test writes OM files with OpenMesh's own writer (OpenMeshCore, whose headers
# trip GCC 12's -Wmaybe-uninitialized inside OpenMesh's code, as in lib/mesh/CMakeLists.txt),
# and loads from several threads. Its real meshes come from three fetch scripts run first as
# fixtures (each succeeds, loudly, when the download is impossible; the test then skips that
# data with a warning): the CGAL demo meshes (above), the glmark2 bunny, and the
# assimp-testmodels robustness corpus.
find_package(OpenMesh CONFIG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(mesh_test PRIVATE raykit::mesh OpenMeshCore Threads::Threads)
target_compile_definitions(mesh_test PRIVATE
  RAYKIT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_source_files_properties(mesh_test.cpp PROPERTIES COMPILE_OPTIONS
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_test(NAME mesh.fetch_bench_data COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fetch-bench-data.sh)
set_tests_properties(mesh.fetch_bench_data PROPERTIES FIXTURES_SETUP raykit_bench_data)
add_test(NAME mesh.fetch_mesh_test_data
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fetch-mesh-test-data.sh)
set_tests_properties(mesh.fetch_mesh_test_data PROPERTIES FIXTURES_SETUP raykit_mesh_test_data)
catch_discover_tests(mesh_test TEST_PREFIX "mesh_test: "
  PROPERTIES FIXTURES_REQUIRED "raykit_test_data;raykit_bench_data;raykit_mesh_test_data")

# The Embree-accelerated scene (lib/scene) against brute force over the same raykit routines;
# its Embree error handling (lib/scene/src/embree_device.hpp) is tested directly, with Embree.
if(TARGET raykit::scene)
  find_package(embree 3.13 REQUIRED CONFIG)  # imported targets are per directory
  target_link_libraries(scene_test PRIVATE raykit::scene embree)
  target_include_directories(scene_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/scene/src)
  # The traversal's float ray against an emulation of Embree's box test (lib/scene/src).
  target_link_libraries(scene_embree_space_test PRIVATE raykit::scene embree)
  target_include_directories(scene_embree_space_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/scene/src)
  # The winding tree's sums (lib/scene/src) against the oracle's solid angles, triangle by triangle.
  target_link_libraries(scene_winding_tree_test PRIVATE raykit::scene raykit::oracle)
  target_include_directories(scene_winding_tree_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/scene/src)
  # [mesh]: the scene on real meshes (load_mesh), arbitrated by the CGAL oracle; its data comes
  # from the fixtures of the [watertight] and [mesh] suites above.
  target_link_libraries(scene_mesh_test PRIVATE raykit::scene raykit::mesh raykit::oracle)
  catch_discover_tests(scene_mesh_test TEST_PREFIX "scene_mesh_test: "
    PROPERTIES FIXTURES_REQUIRED "raykit_test_data;raykit_bench_data")
endif()

# lib/image's PNG round trip.
target_link_libraries(image_test PRIVATE raykit::image)

# raykit-cast, run as a program on small scenes (tests/cast_test.cpp): its PNGs are read back
# with raykit::image and its --stats with nlohmann-json. The real-mesh case renders the glmark2
# bunny of the fixture mesh.fetch_bench_data (above; the case skips loudly without it).
if(RAYKIT_BUILD_TOOLS)
  find_package(nlohmann_json 3 CONFIG REQUIRED)
  target_link_libraries(cast_test PRIVATE raykit::image nlohmann_json::nlohmann_json)
  target_compile_definitions(cast_test PRIVATE
    RAYKIT_CAST_EXECUTABLE="$<TARGET_FILE:raykit-cast>"
    RAYKIT_CAST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cast_test_work"
    RAYKIT_VERSION="${PROJECT_VERSION}")
  add_dependencies(cast_test raykit-cast)
  catch_discover_tests(cast_test TEST_PREFIX "cast_test: "
    PROPERTIES FIXTURES_REQUIRED raykit_bench_data)
endif()

# raykit-audit, run as a program at a small size (tests/audit_test.cpp); its leak map needs the
# CGAL demo mesh of the fixture watertight.fetch_test_data.
if(RAYKIT_BUILD_TOOLS)
  target_link_libraries(audit_test PRIVATE raykit::image)
  target_compile_definitions(audit_test PRIVATE
    RAYKIT_AUDIT_EXECUTABLE="$<TARGET_FILE:raykit-audit>"
    RAYKIT_AUDIT_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/audit_test_work")
  add_dependencies(audit_test raykit-audit)
  catch_discover_tests(audit_test TEST_PREFIX "audit_test: "
    PROPERTIES FIXTURES_REQUIRED raykit_test_data)
endif()
