// raykit — Eigen interoperability: Vec3 to and from Eigen vectors, and libigl-style mesh
// matrices (V: #V x 3 vertex positions, F: #F x 3 vertex indices, one triangle per row) seen
// as raykit triangles without copying.
//
// The only raykit header that includes Eigen (Eigen 3.4; link Eigen3::Eigen); the core headers
// never do.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "raykit/triangle.hpp"
#include "raykit/triangle_mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit {

template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> to_eigen(const Vec3<T>& v) {
  return {v.x, v.y, v.z};
}

// Any Eigen vector of three coefficients (a column or a row, fixed or dynamic size, a block,
// a map). Throws std::invalid_argument for a dynamic size other than 3.
template <class Derived>
[[nodiscard]] Vec3<typename Derived::Scalar> to_vec3(const Eigen::MatrixBase<Derived>& v) {
  static_assert(Derived::SizeAtCompileTime == 3 || Derived::SizeAtCompileTime == Eigen::Dynamic,
                "raykit::to_vec3: a vector of three coefficients");
  if (v.size() != 3 || (v.rows() != 1 && v.cols() != 1)) {
    throw std::invalid_argument("raykit::to_vec3: a vector of three coefficients, not " +
                                std::to_string(v.rows()) + " x " + std::to_string(v.cols()));
  }
  const auto at = [&v](Eigen::Index k) { return v.rows() == 1 ? v(0, k) : v(k, 0); };
  return {at(0), at(1), at(2)};
}

namespace detail {

// Every index of F (#F x 3) names a row of V: std::invalid_argument naming the first that does
// not (and where it is), or a matrix that does not have three columns.
template <class DerivedF>
void check_triangle_indices(const Eigen::DenseBase<DerivedF>& F, Eigen::Index vertex_count) {
  static_assert(std::is_integral_v<typename DerivedF::Scalar>, "raykit: F holds integer indices");
  if (F.cols() != 3) {
    throw std::invalid_argument("raykit: F must have 3 columns (one triangle per row), not " +
                                std::to_string(F.cols()));
  }
  const auto limit = std::min<long long>(vertex_count, std::numeric_limits<std::uint32_t>::max());
  for (Eigen::Index row = 0; row < F.rows(); ++row) {
    for (Eigen::Index column = 0; column < 3; ++column) {
      const auto index = F(row, column);
      bool negative = false;
      if constexpr (std::is_signed_v<typename DerivedF::Scalar>) negative = index < 0;
      if (negative || static_cast<unsigned long long>(index) >= static_cast<unsigned long long>(limit)) {
        throw std::invalid_argument("raykit: F(" + std::to_string(row) + ", " +
                                    std::to_string(column) + ") = " + std::to_string(index) +
                                    " is not a row of V (" + std::to_string(vertex_count) +
                                    " vertices)");
      }
    }
  }
}

template <class DerivedV>
void check_positions(const Eigen::DenseBase<DerivedV>& V) {
  static_assert(is_supported_scalar_v<typename DerivedV::Scalar>, "raykit: V holds float or double");
  if (V.cols() != 3) {
    throw std::invalid_argument("raykit: V must have 3 columns (x, y, z), not " +
                                std::to_string(V.cols()));
  }
}

// A #rows x 3 map of any directly accessible matrix, whatever its storage order and strides,
// onto the same memory: element (i, j) lives at data + i * inner + j * outer.
template <class Scalar>
using StridedRows = Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 3>, Eigen::Unaligned,
                               Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;

template <class Derived>
[[nodiscard]] StridedRows<typename Derived::Scalar> strided_rows(const Eigen::DenseBase<Derived>& m) {
  static_assert(static_cast<bool>(Derived::Flags & Eigen::DirectAccessBit),
                "raykit::EigenMeshView maps a matrix's memory: pass a matrix, a Map or a block "
                "of one, not an expression (evaluate it first, or use to_triangle_mesh)");
  const Derived& matrix = m.derived();
  // Row-major: consecutive columns are inner-stride apart and consecutive rows outer-stride.
  const Eigen::Index row_step = Derived::IsRowMajor ? matrix.outerStride() : matrix.innerStride();
  const Eigen::Index column_step = Derived::IsRowMajor ? matrix.innerStride() : matrix.outerStride();
  return {matrix.data(), matrix.rows(), 3, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(column_step, row_step)};
}

}  // namespace detail

// The triangles of libigl-style matrices V (#V x 3, float or double) and F (#F x 3, integers),
// read in place: no copy, row- or column-major, blocks and strided maps alike. The view refers
// to the matrices' memory, which must outlive it and not change size. The constructor checks
// the shapes and that every index of F names a row of V (std::invalid_argument otherwise), so
// triangle(i) is always defined for i < triangle_count() (i itself is not checked).
template <class T, class Index = int>
class EigenMeshView {
 public:
  template <class DerivedV, class DerivedF>
  EigenMeshView(const Eigen::DenseBase<DerivedV>& V, const Eigen::DenseBase<DerivedF>& F)
      : positions_(checked_positions(V)), faces_(checked_faces(F, V.rows())) {}

  [[nodiscard]] std::size_t vertex_count() const noexcept { return static_cast<std::size_t>(positions_.rows()); }
  [[nodiscard]] std::size_t triangle_count() const noexcept { return static_cast<std::size_t>(faces_.rows()); }
  [[nodiscard]] Vec3<T> vertex(std::size_t i) const noexcept {
    const auto row = static_cast<Eigen::Index>(i);
    return {positions_(row, 0), positions_(row, 1), positions_(row, 2)};
  }
  [[nodiscard]] std::array<Index, 3> face(std::size_t i) const noexcept {
    const auto row = static_cast<Eigen::Index>(i);
    return {faces_(row, 0), faces_(row, 1), faces_(row, 2)};
  }
  [[nodiscard]] Triangle<T> triangle(std::size_t i) const noexcept {
    const std::array<Index, 3> f = face(i);
    return {vertex(static_cast<std::size_t>(f[0])), vertex(static_cast<std::size_t>(f[1])),
            vertex(static_cast<std::size_t>(f[2]))};
  }
  // The matrices' own memory (what the view reads).
  [[nodiscard]] const T* positions_data() const noexcept { return positions_.data(); }
  [[nodiscard]] const Index* faces_data() const noexcept { return faces_.data(); }

 private:
  template <class DerivedV>
  static detail::StridedRows<T> checked_positions(const Eigen::DenseBase<DerivedV>& V) {
    static_assert(std::is_same_v<typename DerivedV::Scalar, T>, "raykit::EigenMeshView: V's scalar is T");
    detail::check_positions(V);
    return detail::strided_rows(V);
  }
  template <class DerivedF>
  static detail::StridedRows<Index> checked_faces(const Eigen::DenseBase<DerivedF>& F,
                                                  Eigen::Index vertex_count) {
    static_assert(std::is_same_v<typename DerivedF::Scalar, Index>, "raykit::EigenMeshView: F's scalar is Index");
    detail::check_triangle_indices(F, vertex_count);
    return detail::strided_rows(F);
  }

  detail::StridedRows<T> positions_;
  detail::StridedRows<Index> faces_;
};

template <class DerivedV, class DerivedF>
EigenMeshView(const Eigen::DenseBase<DerivedV>&, const Eigen::DenseBase<DerivedF>&)
    -> EigenMeshView<typename DerivedV::Scalar, typename DerivedF::Scalar>;

// A copy of V and F as a TriangleMesh (any Eigen expressions: evaluated coefficient by
// coefficient). std::invalid_argument for a shape other than #V x 3 and #F x 3 or an index
// that is not a row of V (naming it).
template <class DerivedV, class DerivedF>
[[nodiscard]] TriangleMesh<typename DerivedV::Scalar> to_triangle_mesh(const Eigen::DenseBase<DerivedV>& V,
                                                                       const Eigen::DenseBase<DerivedF>& F) {
  detail::check_positions(V);
  detail::check_triangle_indices(F, V.rows());
  TriangleMesh<typename DerivedV::Scalar> mesh;
  mesh.positions.reserve(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index row = 0; row < V.rows(); ++row) mesh.positions.push_back({V(row, 0), V(row, 1), V(row, 2)});
  mesh.triangles.reserve(static_cast<std::size_t>(F.rows()));
  for (Eigen::Index row = 0; row < F.rows(); ++row) {
    mesh.triangles.push_back({static_cast<std::uint32_t>(F(row, 0)), static_cast<std::uint32_t>(F(row, 1)),
                              static_cast<std::uint32_t>(F(row, 2))});
  }
  return mesh;
}

}  // namespace raykit
