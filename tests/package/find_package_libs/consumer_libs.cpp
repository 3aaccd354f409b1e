// Loads a tetrahedron written as OFF, casts a ray through it with an exact scene, checks the
// closest hit and the two crossings, and writes a PNG: the installed compiled parts work.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <raykit/image.hpp>
#include <raykit/mesh.hpp>
#include <raykit/scene.hpp>

int main() {
  const std::filesystem::path directory = std::filesystem::temp_directory_path();
  const std::string off = (directory / "raykit_consumer_tetrahedron.off").string();
  std::ofstream(off) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const raykit::TriangleMesh<double> mesh = raykit::load_mesh<double>(off);
  raykit::Scene<double> scene(raykit::Kernel::exact_half_open);
  scene.add(mesh);
  scene.commit();
  const raykit::Ray<double> ray{{0.25, 0.25, -1}, {0, 0, 1}};
  const auto hit = scene.intersect(ray);
  const auto crossings = scene.all_hits(ray);
  if (!hit || hit->t != 1 || hit->primitive != 0 || crossings.size() != 2) {
    std::fprintf(stderr, "consumer: wrong answer from the installed raykit::scene\n");
    return 1;
  }
  raykit::Image image(2, 2, {255, 0, 0});
  const std::string png = (directory / "raykit_consumer.png").string();
  raykit::write_png(png, image);
  if (raykit::read_png(png).width() != 2) {
    std::fprintf(stderr, "consumer: the PNG did not round-trip\n");
    return 1;
  }
  std::printf("raykit::scene, raykit::mesh and raykit::image work from the installed package\n");
  return 0;
}
