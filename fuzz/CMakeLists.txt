# Fuzz targets (issue "fuzz"). Each fuzz/<name>.cpp defines LLVMFuzzerTestOneInput and builds
#  - with any compiler as <name>_replay (+ replay_main.cpp), registered in ctest as
#    fuzz.<name>.replay over fuzz/corpus/<name>/, so every corpus input is a regression test;
#  - with Clang also as the libFuzzer binary <name>_fuzzer (ASan + UBSan, no recovery), in `all`.
# The targets reuse the [oracle] suite's exact constructions from tests/support/; the file
# readers' targets (below) are built the same way.
set(raykit_fuzz_targets fuzz_triangle fuzz_sphere fuzz_plane fuzz_polygon fuzz_oracle)
set(raykit_fuzz_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

function(raykit_fuzz_link target name)
  target_link_libraries(${target} PRIVATE raykit::raykit)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  if(name STREQUAL "fuzz_oracle")
    target_link_libraries(${target} PRIVATE raykit::oracle)
  endif()
endfunction()

foreach(name IN LISTS raykit_fuzz_targets)
  add_executable(${name}_replay ${name}.cpp replay_main.cpp)
  raykit_fuzz_link(${name}_replay ${name})
  target_link_libraries(${name}_replay PRIVATE raykit_warnings)
  if(RAYKIT_BUILD_TESTS)
    add_test(NAME fuzz.${name}.replay
      COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()

  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_executable(${name}_fuzzer ${name}.cpp)
    raykit_fuzz_link(${name}_fuzzer ${name})
    target_compile_options(${name}_fuzzer PRIVATE ${raykit_fuzz_sanitizers})
    target_link_options(${name}_fuzzer PRIVATE ${raykit_fuzz_sanitizers})
  endif()
endforeach()

# The file readers' targets: fuzz_mesh (raykit::load_mesh, lib/mesh) and fuzz_scene_file
# (raykit-cast's scene reader). Their libFuzzer binaries compile the readers' sources
# themselves, so that the parsers carry libFuzzer's coverage and the sanitizers; the replay
# programs take lib/mesh as built (and need it: with the tests).
find_package(OpenMesh CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
file(GLOB raykit_fuzz_mesh_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/mesh/src/*.cpp)
set(raykit_fuzz_cast_dir ${PROJECT_SOURCE_DIR}/tools/raykit-cast/src)
set(raykit_fuzz_scene_file_sources
  ${raykit_fuzz_cast_dir}/scene_file.cpp ${raykit_fuzz_cast_dir}/json_reader.cpp
  ${raykit_fuzz_cast_dir}/transform.cpp)
# As in lib/mesh/CMakeLists.txt: GCC 12 warns inside OpenMesh's own headers.
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/mesh/src/openmesh_reader.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

function(raykit_fuzz_reader name)
  if(RAYKIT_BUILD_TESTS AND (name STREQUAL "fuzz_scene_file" OR TARGET raykit::mesh))
    add_executable(${name}_replay ${name}.cpp replay_main.cpp)
    target_include_directories(${name}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    if(name STREQUAL "fuzz_mesh")
      target_link_libraries(${name}_replay PRIVATE raykit::mesh)
    else()
      target_sources(${name}_replay PRIVATE ${raykit_fuzz_scene_file_sources})
      target_include_directories(${name}_replay PRIVATE ${raykit_fuzz_cast_dir})
      target_link_libraries(${name}_replay PRIVATE raykit::raykit nlohmann_json::nlohmann_json)
    endif()
    target_link_libraries(${name}_replay PRIVATE raykit_warnings)
    add_test(NAME fuzz.${name}.replay
      COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_executable(${name}_fuzzer ${name}.cpp)
    target_include_directories(${name}_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    if(name STREQUAL "fuzz_mesh")
      target_sources(${name}_fuzzer PRIVATE ${raykit_fuzz_mesh_sources})
      target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/lib/mesh/include)
      target_link_libraries(${name}_fuzzer PRIVATE raykit::raykit OpenMeshCore)
    else()
      target_sources(${name}_fuzzer PRIVATE ${raykit_fuzz_scene_file_sources})
      target_include_directories(${name}_fuzzer PRIVATE ${raykit_fuzz_cast_dir})
      target_link_libraries(${name}_fuzzer PRIVATE raykit::raykit nlohmann_json::nlohmann_json)
    endif()
    target_compile_options(${name}_fuzzer PRIVATE ${raykit_fuzz_sanitizers})
    target_link_options(${name}_fuzzer PRIVATE ${raykit_fuzz_sanitizers})
  endif()
endfunction()
raykit_fuzz_reader(fuzz_mesh)
raykit_fuzz_reader(fuzz_scene_file)
