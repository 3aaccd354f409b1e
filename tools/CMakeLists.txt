# The example program (a few rays against each primitive, printed); raykit-cast, the scanline
# ray-cast tool that the README's first command (tools/demo.sh) runs on the demo scene;
# benchmarks in tools/bench.
add_executable(raykit-example example/raykit_example.cpp)
target_link_libraries(raykit-example PRIVATE raykit::raykit raykit_warnings)
add_subdirectory(raykit-cast)
if(RAYKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(raykit-audit)
add_subdirectory(raykit-hash)
