#include <catch2/catch.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "raykit/eigen.hpp"
#include "raykit/triangle.hpp"

using raykit::EigenMeshView;
using raykit::Vec3;

namespace {

// A unit square (two triangles) and a point above it: V as libigl writes it.
template <class T, int Options>
Eigen::Matrix<T, Eigen::Dynamic, 3, Options> square_vertices() {
  Eigen::Matrix<T, Eigen::Dynamic, 3, Options> V(5, 3);
  V << 0, 0, 0,  //
      1, 0, 0,   //
      1, 1, 0,   //
      0, 1, 0,   //
      T(0.25), T(0.5), T(0.75);
  return V;
}

template <class Index, int Options = Eigen::ColMajor>
Eigen::Matrix<Index, Eigen::Dynamic, 3, Options> square_faces() {
  Eigen::Matrix<Index, Eigen::Dynamic, 3, Options> F(2, 3);
  F << 0, 1, 2,  //
      0, 2, 3;
  return F;
}

template <class T>
bool same(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

template <class T, class Matrix>
bool matches_row(const Vec3<T>& v, const Matrix& V, Eigen::Index row) {
  return v.x == V(row, 0) && v.y == V(row, 1) && v.z == V(row, 2);
}

template <class Function>
std::string invalid_argument_message(Function&& function) {
  try {
    function();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no exception)";
}

}  // namespace

TEMPLATE_TEST_CASE("eigen: Vec3 to and from Eigen vectors", "[unit]", float, double) {
  using T = TestType;
  const Vec3<T> v{T(0.1), T(-2), T(3.5)};
  const Eigen::Matrix<T, 3, 1> e = raykit::to_eigen(v);
  CHECK((e(0) == v.x && e(1) == v.y && e(2) == v.z));
  CHECK(same(raykit::to_vec3(e), v));
  CHECK(same(raykit::to_vec3(e.transpose()), v));  // a row vector
  const auto V = square_vertices<T, Eigen::ColMajor>();
  CHECK(matches_row(raykit::to_vec3(V.row(4)), V, 4));  // a strided block of a matrix
  const Eigen::Matrix<T, Eigen::Dynamic, 1> dynamic = e;
  CHECK(same(raykit::to_vec3(dynamic), v));
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> square = Eigen::Matrix<T, 3, 3>::Identity();
  CHECK(same(raykit::to_vec3(square.block(0, 1, 3, 1)), Vec3<T>{0, 1, 0}));  // a dynamic block
  const Eigen::Matrix<T, Eigen::Dynamic, 1> four = Eigen::Matrix<T, 4, 1>::Zero();
  CHECK(invalid_argument_message([&] { (void)raykit::to_vec3(four); }).find("4 x 1") != std::string::npos);
  CHECK(invalid_argument_message([&] { (void)raykit::to_vec3(square); }).find("3 x 3") != std::string::npos);
}

TEMPLATE_TEST_CASE("eigen: EigenMeshView reads V and F in place", "[unit]", float, double) {
  using T = TestType;
  const auto check_view = [](const auto& V, const auto& F, const auto& view) {
    REQUIRE(view.vertex_count() == 5);
    REQUIRE(view.triangle_count() == 2);
    CHECK(view.positions_data() == V.data());  // no copy
    CHECK(view.faces_data() == F.data());
    for (Eigen::Index i = 0; i < V.rows(); ++i) CHECK(matches_row(view.vertex(std::size_t(i)), V, i));
    for (std::size_t t = 0; t < 2; ++t) {
      const auto triangle = view.triangle(t);
      const auto face = view.face(t);
      for (int k = 0; k < 3; ++k) CHECK(face[std::size_t(k)] == F(Eigen::Index(t), k));
      CHECK(matches_row(triangle.a, V, F(Eigen::Index(t), 0)));
      CHECK(matches_row(triangle.b, V, F(Eigen::Index(t), 1)));
      CHECK(matches_row(triangle.c, V, F(Eigen::Index(t), 2)));
    }
  };
  SECTION("column-major V and F (Eigen's default, libigl's)") {
    const auto V = square_vertices<T, Eigen::ColMajor>();
    const auto F = square_faces<int>();
    check_view(V, F, EigenMeshView(V, F));  // T and Index deduced
  }
  SECTION("row-major V and F") {
    const auto V = square_vertices<T, Eigen::RowMajor>();
    const auto F = square_faces<int, Eigen::RowMajor>();
    check_view(V, F, EigenMeshView<T, int>(V, F));
  }
  SECTION("fully dynamic matrices, 64-bit and unsigned indices") {
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> V = square_vertices<T, Eigen::ColMajor>();
    const Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic> F = square_faces<std::int64_t>();
    check_view(V, F, EigenMeshView(V, F));
    const Eigen::Matrix<unsigned, Eigen::Dynamic, 3> unsigned_faces = square_faces<unsigned>();
    check_view(V, unsigned_faces, EigenMeshView(V, unsigned_faces));
  }
  SECTION("a map of interleaved memory (x y z w per vertex) and a block of rows") {
    std::vector<T> interleaved;
    const auto source = square_vertices<T, Eigen::RowMajor>();
    for (Eigen::Index i = 0; i < 5; ++i) {
      for (Eigen::Index k = 0; k < 3; ++k) interleaved.push_back(source(i, k));
      interleaved.push_back(T(99));  // padding the view must skip
    }
    const Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 3, Eigen::RowMajor>, 0, Eigen::OuterStride<4>> V(
        interleaved.data(), 5, 3);
    const auto F = square_faces<int>();
    check_view(V, F, EigenMeshView(V, F));
    Eigen::Matrix<T, Eigen::Dynamic, 3> padded = Eigen::Matrix<T, Eigen::Dynamic, 3>::Constant(7, 3, T(-1));
    padded.topRows(5) = source;
    const auto block = padded.topRows(5);
    const EigenMeshView view(block, F);
    CHECK(view.positions_data() == padded.data());
    check_view(block, F, view);
  }
}

TEMPLATE_TEST_CASE("eigen: EigenMeshView triangles intersect like raykit triangles", "[unit]", float,
                   double) {
  using T = TestType;
  const auto V = square_vertices<T, Eigen::ColMajor>();
  const auto F = square_faces<int>();
  const EigenMeshView view(V, F);
  const raykit::Ray<T> ray{{T(0.75), T(0.25), 1}, {0, 0, -1}};
  const auto hit = raykit::intersect(ray, view.triangle(0), raykit::exact);
  REQUIRE(hit);
  CHECK(hit->t == 1);
  CHECK_FALSE(raykit::intersect(ray, view.triangle(1), raykit::exact));
}

TEMPLATE_TEST_CASE("eigen: bad shapes and indices are refused, naming the index", "[special]", float,
                   double) {
  using T = TestType;
  const auto V = square_vertices<T, Eigen::ColMajor>();
  auto F = square_faces<int>();
  F(1, 2) = 7;
  const std::string out_of_range = "F(1, 2) = 7 is not a row of V (5 vertices)";
  CHECK(invalid_argument_message([&] { EigenMeshView<T, int> view(V, F); }).find(out_of_range) != std::string::npos);
  CHECK(invalid_argument_message([&] { (void)raykit::to_triangle_mesh(V, F); }).find(out_of_range) !=
        std::string::npos);
  F(1, 2) = -1;
  CHECK(invalid_argument_message([&] { (void)raykit::to_triangle_mesh(V, F); }).find("F(1, 2) = -1") !=
        std::string::npos);
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> four_columns = Eigen::Matrix<T, 5, 4>::Zero();
  CHECK(invalid_argument_message([&] { (void)raykit::to_triangle_mesh(four_columns, square_faces<int>()); })
            .find("V must have 3 columns") != std::string::npos);
  const Eigen::MatrixXi two_columns = Eigen::MatrixXi::Zero(2, 2);
  CHECK(invalid_argument_message([&] { EigenMeshView<T, int> view(V, two_columns); }).find("F must have 3 columns") !=
        std::string::npos);
}

TEMPLATE_TEST_CASE("eigen: to_triangle_mesh copies V and F", "[unit]", float, double) {
  using T = TestType;
  const auto V = square_vertices<T, Eigen::RowMajor>();
  const auto F = square_faces<long>();
  const raykit::TriangleMesh<T> mesh = raykit::to_triangle_mesh(V, F);
  REQUIRE(mesh.positions.size() == 5);
  for (Eigen::Index i = 0; i < 5; ++i) CHECK(matches_row(mesh.positions[std::size_t(i)], V, i));
  CHECK(mesh.triangles == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}});
  CHECK(mesh.normals.empty());
  CHECK(mesh.uvs.empty());
  // An expression without memory of its own is evaluated coefficient by coefficient.
  const raykit::TriangleMesh<T> scaled = raykit::to_triangle_mesh(T(2) * V, F);
  CHECK(scaled.positions[4].z == T(1.5));
}
