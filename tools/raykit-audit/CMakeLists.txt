# raykit-audit, the robustness report (issue "bench"): the oracle case families of tests/support
# for every method and precision against the CGAL oracle, leaks and parity on closed meshes, the
# far/small sphere sweep and a leak map, as Markdown tables, SVG charts and a PNG. The case
# constructions are the test suite's own headers (tests/support), included, never copied.
find_package(CLI11 CONFIG REQUIRED)

add_executable(raykit-audit
  src/main.cpp
  src/selection.cpp
  src/families.cpp
  src/closed_meshes.cpp
  src/sphere_sweep.cpp
  src/leak_map.cpp
  src/svg.cpp
  src/charts.cpp
  src/report.cpp)
target_include_directories(raykit-audit PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(raykit-audit PRIVATE
  raykit::raykit raykit::oracle raykit::scene raykit::image CLI11::CLI11 raykit_warnings)
