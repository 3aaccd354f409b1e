// raykit::scene internals — the generalized winding number of a triangle mesh at a point, with a
// bound on its error, by a tree over the mesh's triangles.
//
// w(q) = (1 / 4 pi) sum over triangles of their solid angle at q (Jacobson, Kavan and
// Sorkine-Hornung 2013; raykit::solid_angle). The tree (median splits of the centroids, up to
// leaf_triangles per leaf) answers a node's patch S of triangles in one of three ways, chosen
// per query:
//   - directly: the sum of its triangles' solid angles (a leaf that q does not let us skip);
//   - by its cap, exactly: when q lies outside the node's box, w(S) = sum over the boundary
//     edges a -> b of S of the solid angle of the triangle (o, a, b), o a fixed point of the box
//     (S and the cone from o over its boundary form a closed chain, whose winding number is 0
//     outside the box; Jacobson et al. 2013, section 3.2). Kept for nodes whose boundary has at
//     most half as many edges as they have triangles; a closed patch has no boundary and adds 0;
//   - approximately, when the budget allows: the first-order Taylor expansion of the solid
//     angle integrand about the node's area-weighted centre (Barill, Dickson, Schmidt, Levin and
//     Jacobson, "Fast winding numbers for soups and clouds", SIGGRAPH 2018, with order 1), whose
//     error is at most A 3 r^2 / (d - r)^4 steradians for a patch of area A within radius r of
//     the centre and q at distance d > r (docs/proofs/winding-number.md#expansion). It is used
//     only when that bound is at most budget * A, so the approximations of one query cost at
//     most budget * (the mesh's area) in total.
// Every term carries its rounding bound; the sum is kept in long double with its own bound.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "embree_space.hpp"
#include "raykit/triangle_mesh.hpp"
#include "raykit/vec.hpp"

namespace raykit::scene_detail {

inline constexpr double pi = 3.141592653589793238462643383279502884;

// A sum of solid angles (steradians) and a bound on its error.
class SolidAngleSum {
 public:
  void add(double omega, double bound) noexcept {
    value_ += omega;
    magnitude_ += omega < 0 ? -omega : omega;
    bound_ += bound;
    ++terms_;
  }
  [[nodiscard]] long double value() const noexcept { return value_; }
  [[nodiscard]] std::size_t terms() const noexcept { return terms_; }
  // The terms' bounds plus the rounding of the two sums (recursive summation: at most
  // (terms - 1) u sum |x_i| / (1 - terms u), u of long double and double respectively).
  [[nodiscard]] double error_bound() const noexcept;

 private:
  long double value_ = 0, magnitude_ = 0;
  double bound_ = 0;
  std::size_t terms_ = 0;
};

// An undirected edge of merged vertices and its signed use count.
struct EdgeUse {
  std::uint32_t low, high;  // merged vertex indices, low < high
  std::int64_t uses;        // +1 per traversal low -> high, -1 per high -> low
};

template <class T>
class WindingTree {
 public:
  // The tree of a mesh whose indices are valid; the mesh must outlive the tree.
  explicit WindingTree(const TriangleMesh<T>& mesh);

  // Adds the solid angle of the mesh at q to sum. budget: the approximation error allowed per
  // unit of area, in steradians (0: no approximation, only the exact direct and cap sums).
  void accumulate(const Vec3<double>& q, double budget, SolidAngleSum& sum) const;

  [[nodiscard]] double area() const noexcept { return nodes_.empty() ? 0.0 : nodes_[0].area; }

  // The memory the tree holds, in bytes.
  [[nodiscard]] std::size_t bytes() const noexcept;

  static constexpr std::uint32_t leaf_triangles = 32;

 private:
  struct Node {
    Box box;                     // of the node's vertices, exact
    Vec3<double> centre;         // area-weighted centroid (clamped into the box: the cap's apex)
    Vec3<double> vector_area;    // N = sum of (b - a) x (c - a) / 2
    std::array<double, 9> moment;  // M[j][k] = sum of N_j (centroid - centre)_k, row-major
    double area;                 // sum of |(b - a) x (c - a)| / 2
    double radius;               // every vertex within radius of centre (rounded up)
    std::uint32_t first, count;  // its triangles: order_[first .. first + count)
    std::uint32_t left;          // children left and left + 1; 0 for a leaf
    std::uint32_t cap_first, cap_count;  // its boundary edges in cap_edges_ (a closed patch: none)
    bool has_cap;                        // whether the node answers by its cap
  };
  std::vector<EdgeUse> build(std::uint32_t node, std::uint32_t first, std::uint32_t count,
                             const std::vector<Vec3<double>>& centroids, const std::vector<std::uint32_t>& merged);
  void summarise(Node& node) const;
  [[nodiscard]] Vec3<double> position(std::uint32_t vertex) const noexcept;

  const TriangleMesh<T>& mesh_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
  std::vector<std::array<std::uint32_t, 2>> cap_edges_;  // a -> b, vertex indices of the mesh
};

// Every edge (vertices identified by coordinates) used as often in each direction: the mesh is
// a closed oriented surface (a soup of one included), whose winding number off the surface is
// an integer, the signed count of a ray's crossings. An empty mesh is one.
template <class T>
[[nodiscard]] bool is_oriented_closed(const TriangleMesh<T>& mesh);

// Triangles (indices into mesh.positions) that close the mesh: its boundary (the edges whose
// uses in the two directions do not cancel, vertices identified by coordinates) split into
// closed walks, each filled by the fan from its first vertex, wound so that the mesh and the
// fill together use every edge as often in each direction. The winding number of the mesh is
// then that of the closed whole (an integer: signed ray crossings) minus the fill's, which is
// small where the holes are small (Scene: winding numbers of open meshes). Empty for a closed
// oriented mesh.
template <class T>
[[nodiscard]] std::vector<std::array<std::uint32_t, 3>> boundary_fill(const TriangleMesh<T>& mesh);

// The sum of the triangles' areas, |(b - a) x (c - a)| / 2 in double.
template <class T>
[[nodiscard]] double surface_area(const TriangleMesh<T>& mesh) noexcept;

// The number of undirected edges (vertices identified by their coordinates) used by an odd
// number of triangles of these meshes together, ignoring triangles with a repeated vertex: 0
// when the meshes are closed (DESIGN.md section 8, parity).
template <class T>
[[nodiscard]] std::size_t odd_edge_count(const std::vector<const TriangleMesh<T>*>& meshes);

}  // namespace raykit::scene_detail
