// raykit-cast — the scanline ray-cast tool (DESIGN.md section 7; usage: --help and
// tools/raykit-cast/README.md).
#include <cstdio>
#include <exception>
#include <new>
#include <variant>

#include "options.hpp"
#include "output_file.hpp"
#include "raykit/mesh.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  auto parsed = raykit::cast::parse_command_line(argc, argv);
  if (const int* status = std::get_if<int>(&parsed)) return *status;
  raykit::cast::remove_partial_output_on_signals();
  try {
    return raykit::cast::run(std::get<raykit::cast::Options>(parsed));
  } catch (const raykit::MeshError& error) {
    std::fprintf(stderr, "raykit-cast: error: cannot load mesh %s\n", error.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "raykit-cast: error: out of memory (the meshes or the image are too large "
                         "for this machine)\n");
    return raykit::cast::out_of_memory_status;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "raykit-cast: error: %s\n", error.what());
  }
  return 1;
}
