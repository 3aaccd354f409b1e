#include "vertex_normals.hpp"

#include <optional>

namespace raykit::cast {

template <class T>
std::vector<Vec3<T>> area_weighted_vertex_normals(const TriangleMesh<T>& mesh) {
  std::vector<Vec3<double>> sums(mesh.positions.size(), Vec3<double>{0, 0, 0});
  std::vector<std::optional<Vec3<double>>> first_face(mesh.positions.size());
  for (const auto& triangle : mesh.triangles) {
    const Vec3<double> a = convert<double>(mesh.positions[triangle[0]]);
    const Vec3<double> b = convert<double>(mesh.positions[triangle[1]]);
    const Vec3<double> c = convert<double>(mesh.positions[triangle[2]]);
    const Vec3<double> face = cross(b - a, c - a);
    if (is_zero(face)) continue;
    for (const std::uint32_t vertex : triangle) {
      sums[vertex] = sums[vertex] + face;
      if (!first_face[vertex]) first_face[vertex] = face;
    }
  }
  std::vector<Vec3<T>> normals(mesh.positions.size());
  for (std::size_t vertex = 0; vertex < sums.size(); ++vertex) {
    const Vec3<double> sum = is_zero(sums[vertex])
                                 ? first_face[vertex].value_or(Vec3<double>{0, 0, 1})
                                 : sums[vertex];
    normals[vertex] = convert<T>(normalize(sum));
  }
  return normals;
}

template std::vector<Vec3<float>> area_weighted_vertex_normals(const TriangleMesh<float>&);
template std::vector<Vec3<double>> area_weighted_vertex_normals(const TriangleMesh<double>&);

}  // namespace raykit::cast
