// raykit — an indexed triangle mesh: the plain data lib/mesh loads into (<raykit/mesh.hpp>),
// eigen.hpp converts from libigl-style matrices, and scenes take.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "raykit/vec.hpp"

namespace raykit {

// Triangles index positions; a vertex shared by several triangles is stored once, so
// neighbours see bit-identical coordinates (what watertight tests need). normals and uvs are
// per vertex: empty, or exactly positions.size() entries.
template <class T>
struct TriangleMesh {
  std::vector<Vec3<T>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Vec3<T>> normals;
  std::vector<std::array<T, 2>> uvs;
};

}  // namespace raykit
