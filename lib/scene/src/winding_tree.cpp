// raykit::scene internals — the winding tree (winding_tree.hpp).
#include "winding_tree.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "raykit/triangle/solid_angle.hpp"

namespace raykit::scene_detail {

namespace {

// Vertices identified by their coordinates: merged[v] is the smallest index of a vertex with
// v's coordinates (+0 and -0 alike, as == compares them).
template <class T>
std::vector<std::uint32_t> merge_vertices(const std::vector<Vec3<T>>& positions) {
  std::vector<std::uint32_t> sorted(positions.size());
  std::iota(sorted.begin(), sorted.end(), 0u);
  const auto less = [&](std::uint32_t i, std::uint32_t j) {
    const Vec3<T>& p = positions[i];
    const Vec3<T>& q = positions[j];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return i < j;
  };
  std::sort(sorted.begin(), sorted.end(), less);
  std::vector<std::uint32_t> merged(positions.size());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const bool same = k > 0 && positions[sorted[k]] == positions[sorted[k - 1]];
    merged[sorted[k]] = same ? merged[sorted[k - 1]] : sorted[k];
  }
  return merged;
}

// The order-1 expansion's remainder bound per unit area, 3 r^2 / (d - r)^4 (rounded up), for
// d > r; infinity otherwise.
double expansion_bound_per_area(double distance, double radius) noexcept {
  const double gap = distance * (1.0 - 0x1p-50) - radius;
  if (!(gap > 0)) return std::numeric_limits<double>::infinity();
  const double squared_gap = gap * gap;
  return 3.0 * radius * radius / (squared_gap * squared_gap) * (1.0 + 0x1p-48);
}

// The signed uses of the edges of triangles[first .. last) (vertices merged), sorted by
// edge, the edges whose uses cancel left out: the boundary of that patch. An edge of no length
// bounds nothing.
template <class T, class Indices>
std::vector<EdgeUse> patch_boundary(const TriangleMesh<T>& mesh, const Indices& triangles,
                                    const std::vector<std::uint32_t>& merged) {
  std::vector<EdgeUse> uses;
  for (const std::uint32_t triangle : triangles) {
    const auto& corners = mesh.triangles[triangle];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t from = merged[corners[k]], to = merged[corners[(k + 1) % 3]];
      if (from == to) continue;
      uses.push_back(from < to ? EdgeUse{from, to, 1} : EdgeUse{to, from, -1});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const EdgeUse& x, const EdgeUse& y) { return std::tie(x.low, x.high) < std::tie(y.low, y.high); });
  std::vector<EdgeUse> combined;
  for (const EdgeUse& edge : uses) {
    if (!combined.empty() && combined.back().low == edge.low && combined.back().high == edge.high) {
      combined.back().uses += edge.uses;
    } else {
      combined.push_back(edge);
    }
  }
  combined.erase(std::remove_if(combined.begin(), combined.end(), [](const EdgeUse& e) { return e.uses == 0; }),
                 combined.end());
  return combined;
}

// The triangle indices first .. first + count of a permutation, as a range.
struct Slots {
  const std::vector<std::uint32_t>& order;
  std::uint32_t first, count;
  [[nodiscard]] auto begin() const { return order.begin() + first; }
  [[nodiscard]] auto end() const { return order.begin() + first + count; }
};

// 0 .. count - 1.
struct AllTriangles {
  std::uint32_t count;
  struct Iterator {
    std::uint32_t i;
    std::uint32_t operator*() const { return i; }
    Iterator& operator++() { return ++i, *this; }
    bool operator!=(const Iterator& other) const { return i != other.i; }
  };
  [[nodiscard]] Iterator begin() const { return {0}; }
  [[nodiscard]] Iterator end() const { return {count}; }
};

}  // namespace

template <class T>
bool is_oriented_closed(const TriangleMesh<T>& mesh) {
  const std::vector<std::uint32_t> merged = merge_vertices(mesh.positions);
  return patch_boundary(mesh, AllTriangles{static_cast<std::uint32_t>(mesh.triangles.size())}, merged).empty();
}

template <class T>
std::vector<std::array<std::uint32_t, 3>> boundary_fill(const TriangleMesh<T>& mesh) {
  const std::vector<std::uint32_t> merged = merge_vertices(mesh.positions);
  const std::vector<EdgeUse> boundary =
      patch_boundary(mesh, AllTriangles{static_cast<std::uint32_t>(mesh.triangles.size())}, merged);
  // The boundary's directed edges a -> b, by a; every vertex has as many in as out (the boundary
  // of a sum of triangles is a sum of closed walks).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const EdgeUse& edge : boundary) {
    for (std::int64_t k = 0; k < std::llabs(edge.uses); ++k) {
      edges.push_back(edge.uses > 0 ? std::pair{edge.low, edge.high} : std::pair{edge.high, edge.low});
    }
  }
  std::sort(edges.begin(), edges.end());
  // next_unused[the first edge of a vertex's run]: the next edge of that run not yet walked.
  std::vector<std::size_t> next_unused(edges.size());
  std::iota(next_unused.begin(), next_unused.end(), std::size_t{0});
  const auto run_of = [&](std::uint32_t vertex) {
    const auto found = std::lower_bound(edges.begin(), edges.end(), std::pair{vertex, std::uint32_t{0}});
    return static_cast<std::size_t>(found - edges.begin());
  };
  std::vector<bool> used(edges.size(), false);
  std::vector<std::array<std::uint32_t, 3>> fill;
  std::vector<std::uint32_t> walk;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    walk.assign({edges[start].first});
    std::uint32_t at = edges[start].second;
    while (at != walk.front()) {
      walk.push_back(at);
      const std::size_t run = run_of(at);
      std::size_t& next = next_unused[run];
      while (next < edges.size() && edges[next].first == at && used[next]) ++next;
      if (next >= edges.size() || edges[next].first != at) break;  // unreachable: in = out everywhere
      used[next] = true;
      at = edges[next].second;
    }
    // The fan (v0, v_{i+1}, v_i) has the walk, reversed, as its boundary.
    for (std::size_t i = 1; i + 1 < walk.size(); ++i) fill.push_back({walk[0], walk[i + 1], walk[i]});
  }
  return fill;
}

template <class T>
double surface_area(const TriangleMesh<T>& mesh) noexcept {
  double area = 0;
  for (const auto& corners : mesh.triangles) {
    const Vec3<double> a = convert<double>(mesh.positions[corners[0]]), b = convert<double>(mesh.positions[corners[1]]),
                       c = convert<double>(mesh.positions[corners[2]]);
    area += length(cross(b - a, c - a)) * 0.5;
  }
  return area;
}

double SolidAngleSum::error_bound() const noexcept {
  const auto n = static_cast<long double>(terms_);
  const long double summation = n * 0x1p-64L * magnitude_ / (1.0L - n * 0x1p-64L);
  return static_cast<double>((static_cast<long double>(bound_) * (1.0L + n * 0x1p-52L) + summation) * (1.0L + 0x1p-50L));
}


template <class T>
WindingTree<T>::WindingTree(const TriangleMesh<T>& mesh) : mesh_(mesh) {
  const std::size_t count = mesh.triangles.size();
  if (count == 0) return;
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), 0u);
  std::vector<Vec3<double>> centroids(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& corners = mesh.triangles[i];
    centroids[i] = (position(corners[0]) + position(corners[1]) + position(corners[2])) / 3.0;
  }
  const std::vector<std::uint32_t> merged = merge_vertices(mesh.positions);
  nodes_.reserve(2 * (count / leaf_triangles + 1));
  nodes_.push_back(Node{});
  static_cast<void>(build(0, 0, static_cast<std::uint32_t>(count), centroids, merged));
  nodes_.shrink_to_fit();
  cap_edges_.shrink_to_fit();
}

template <class T>
Vec3<double> WindingTree<T>::position(std::uint32_t vertex) const noexcept {
  return convert<double>(mesh_.positions[vertex]);
}

template <class T>
std::size_t WindingTree<T>::bytes() const noexcept {
  return nodes_.capacity() * sizeof(Node) + order_.capacity() * sizeof(std::uint32_t) +
         cap_edges_.capacity() * sizeof(cap_edges_[0]);
}

template <class T>
void WindingTree<T>::summarise(Node& node) const {
  node.box = empty_box();
  node.area = 0;
  node.vector_area = {0, 0, 0};
  Vec3<double> weighted{0, 0, 0}, mean{0, 0, 0};
  for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
    const auto& corners = mesh_.triangles[order_[slot]];
    const Vec3<double> a = position(corners[0]), b = position(corners[1]), c = position(corners[2]);
    for (const Vec3<double>& v : {a, b, c}) extend(node.box, v);
    const Vec3<double> half_normal = cross(b - a, c - a) * 0.5;
    const double area = length(half_normal);
    const Vec3<double> centroid = (a + b + c) / 3.0;
    node.area += area;
    node.vector_area = node.vector_area + half_normal;
    weighted = weighted + centroid * area;
    mean = mean + centroid;
  }
  const Vec3<double> centre = node.area > 0 ? weighted / node.area : mean / static_cast<double>(node.count);
  // Inside the box, so that it is also a valid apex for the cap.
  node.centre = {std::clamp(centre.x, node.box.lo.x, node.box.hi.x), std::clamp(centre.y, node.box.lo.y, node.box.hi.y),
                 std::clamp(centre.z, node.box.lo.z, node.box.hi.z)};
  node.moment.fill(0);
  node.radius = 0;
  for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
    const auto& corners = mesh_.triangles[order_[slot]];
    const Vec3<double> a = position(corners[0]), b = position(corners[1]), c = position(corners[2]);
    const Vec3<double> half_normal = cross(b - a, c - a) * 0.5;
    const Vec3<double> offset = (a + b + c) / 3.0 - node.centre;
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 3; ++k) node.moment[3 * j + k] += half_normal[j] * offset[k];
    }
    for (const Vec3<double>& v : {a, b, c}) node.radius = std::max(node.radius, length(v - node.centre));
  }
  node.radius *= 1.0 + 0x1p-48;  // every vertex, despite the rounding of |v - centre|
}

template <class T>
std::vector<EdgeUse> WindingTree<T>::build(std::uint32_t index, std::uint32_t first,
                                                                     std::uint32_t count,
                                                                     const std::vector<Vec3<double>>& centroids,
                                                                     const std::vector<std::uint32_t>& merged) {
  nodes_[index].first = first;
  nodes_[index].count = count;
  nodes_[index].left = 0;
  nodes_[index].cap_first = nodes_[index].cap_count = 0;
  nodes_[index].has_cap = false;
  summarise(nodes_[index]);
  if (count <= leaf_triangles) return patch_boundary(mesh_, Slots{order_, first, count}, merged);
  // Split at the median centroid along the widest axis of the centroids (ties by index).
  Box spread = empty_box();
  for (std::uint32_t slot = first; slot < first + count; ++slot) extend(spread, centroids[order_[slot]]);
  const Vec3<double> extent = spread.hi - spread.lo;
  const std::size_t axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const std::uint32_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](std::uint32_t i, std::uint32_t j) {
                     const double ci = centroids[i][axis], cj = centroids[j][axis];
                     return ci < cj || (ci == cj && i < j);
                   });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[index].left = left;
  nodes_.push_back(Node{});
  nodes_.push_back(Node{});
  const std::vector<EdgeUse> first_half = build(left, first, half, centroids, merged);
  const std::vector<EdgeUse> second_half = build(left + 1, first + half, count - half, centroids, merged);
  // Merge the two sorted boundaries; edges used both ways cancel.
  std::vector<EdgeUse> boundary_sum;
  boundary_sum.reserve(first_half.size() + second_half.size());
  std::size_t i = 0, j = 0;
  while (i < first_half.size() || j < second_half.size()) {
    const bool take_first = j == second_half.size() ||
                            (i < first_half.size() && std::tie(first_half[i].low, first_half[i].high) <=
                                                          std::tie(second_half[j].low, second_half[j].high));
    const EdgeUse edge = take_first ? first_half[i++] : second_half[j++];
    if (!boundary_sum.empty() && boundary_sum.back().low == edge.low && boundary_sum.back().high == edge.high) {
      boundary_sum.back().uses += edge.uses;
      if (boundary_sum.back().uses == 0) boundary_sum.pop_back();
    } else {
      boundary_sum.push_back(edge);
    }
  }
  std::uint64_t edges = 0;
  for (const EdgeUse& edge : boundary_sum) edges += static_cast<std::uint64_t>(std::llabs(edge.uses));
  // A cap pays when it has at most half the triangles' terms (below 32 triangles it rarely does).
  if (count >= 32 && 2 * edges <= count) {
    nodes_[index].has_cap = true;
    nodes_[index].cap_first = static_cast<std::uint32_t>(cap_edges_.size());
    nodes_[index].cap_count = static_cast<std::uint32_t>(edges);
    for (const EdgeUse& edge : boundary_sum) {
      for (std::int64_t k = 0; k < std::llabs(edge.uses); ++k) {
        cap_edges_.push_back(edge.uses > 0 ? std::array<std::uint32_t, 2>{edge.low, edge.high}
                                           : std::array<std::uint32_t, 2>{edge.high, edge.low});
      }
    }
  }
  return boundary_sum;
}

template <class T>
void WindingTree<T>::accumulate(const Vec3<double>& q, double budget, SolidAngleSum& sum) const {
  if (nodes_.empty()) return;
  std::array<std::uint32_t, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const bool outside = q.x < node.box.lo.x || q.x > node.box.hi.x || q.y < node.box.lo.y || q.y > node.box.hi.y ||
                         q.z < node.box.lo.z || q.z > node.box.hi.z;
    if (outside) {
      if (node.has_cap && node.cap_count == 0) continue;  // a closed patch: 0 outside its box, exactly
      const Vec3<double> y = node.centre - q;
      const double distance = length(y);
      if (budget > 0) {
        const double remainder = node.area * expansion_bound_per_area(distance, node.radius);
        if (remainder <= budget * node.area) {
          // K(y) . N + sum_jk DK_jk M_jk, K(y) = y / |y|^3, DK = (I - 3 y y^T / |y|^2) / |y|^3.
          const double inverse = 1.0 / distance, inverse_cube = inverse * inverse * inverse;
          const std::array<double, 9>& m = node.moment;
          const Vec3<double> my{m[0] * y.x + m[1] * y.y + m[2] * y.z, m[3] * y.x + m[4] * y.y + m[5] * y.z,
                                m[6] * y.x + m[7] * y.y + m[8] * y.z};
          const double trace = m[0] + m[4] + m[8];
          const double value =
              (dot(y, node.vector_area) + trace - 3.0 * dot(y, my) * inverse * inverse) * inverse_cube;
          // The rounding of N, M (sums over count triangles) and of this evaluation, relative to
          // the terms' size A / d^2 + 5 A r / d^3.
          const double size = node.area * inverse * inverse * (1.0 + 5.0 * node.radius * inverse);
          const double rounding = (static_cast<double>(node.count + 8) * 0x1p-52 + 0x1p-47) * size;
          sum.add(value, remainder + rounding);
          continue;
        }
      }
      if (node.has_cap) {
        for (std::uint32_t k = node.cap_first; k < node.cap_first + node.cap_count; ++k) {
          const auto& edge = cap_edges_[k];
          const auto angle = solid_angle(q, Triangle<double>{node.centre, position(edge[0]), position(edge[1])});
          sum.add(angle->value, angle->error_bound);
        }
        continue;
      }
    }
    if (node.left == 0) {
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        const auto& corners = mesh_.triangles[order_[slot]];
        const auto angle = solid_angle(q, Triangle<double>{position(corners[0]), position(corners[1]), position(corners[2])});
        sum.add(angle->value, angle->error_bound);
      }
      continue;
    }
    stack[top++] = node.left;
    stack[top++] = node.left + 1;
  }
}

template <class T>
std::size_t odd_edge_count(const std::vector<const TriangleMesh<T>*>& meshes) {
  std::vector<Vec3<T>> positions;
  std::vector<std::size_t> offsets;
  for (const TriangleMesh<T>* mesh : meshes) {
    offsets.push_back(positions.size());
    positions.insert(positions.end(), mesh->positions.begin(), mesh->positions.end());
  }
  const std::vector<std::uint32_t> merged = merge_vertices(positions);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    for (const auto& corners : meshes[m]->triangles) {
      std::array<std::uint32_t, 3> v{};
      for (std::size_t k = 0; k < 3; ++k) v[k] = merged[offsets[m] + corners[k]];
      if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;  // never hit: not part of the surface
      for (std::size_t k = 0; k < 3; ++k) edges.emplace_back(std::minmax(v[k], v[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::size_t odd = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    odd += (j - i) % 2;
    i = j;
  }
  return odd;
}

template class WindingTree<float>;
template class WindingTree<double>;
template std::size_t odd_edge_count(const std::vector<const TriangleMesh<float>*>&);
template bool is_oriented_closed(const TriangleMesh<float>&);
template std::vector<std::array<std::uint32_t, 3>> boundary_fill(const TriangleMesh<float>&);
template std::vector<std::array<std::uint32_t, 3>> boundary_fill(const TriangleMesh<double>&);
template bool is_oriented_closed(const TriangleMesh<double>&);
template double surface_area(const TriangleMesh<float>&) noexcept;
template double surface_area(const TriangleMesh<double>&) noexcept;
template std::size_t odd_edge_count(const std::vector<const TriangleMesh<double>*>&);

}  // namespace raykit::scene_detail
