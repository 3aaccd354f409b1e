// raykit Python bindings — raykit._oracle, the exact arbiter of the cross-check tests
// (python/tests/test_trimesh_crosscheck.py): CGAL's answers through raykit::oracle (lib/oracle),
// never raykit's own routines. Built only with RAYKIT_PYTHON_ORACLE=ON (python/CMakeLists.txt).
#include <nanobind/nanobind.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/tuple.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "arrays.hpp"
#include "raykit/oracle.hpp"

namespace raykit_python {
namespace {

using InIndices = nb::ndarray<const std::uint32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

// The candidate triangles of a mesh, index-checked (a bad index is a ValueError, not a crash).
template <class T>
class Candidates {
 public:
  Candidates(const InRows<T>& vertices, const InFaces& faces, const InIndices& candidates)
      : vertices_(vertices), faces_(faces), candidates_(candidates) {
    for (std::size_t i = 0; i < candidates.shape(0); ++i) {
      if (candidates(i) >= faces.shape(0)) throw std::invalid_argument("raykit._oracle: candidate out of range");
      for (std::size_t corner = 0; corner < 3; ++corner) {
        if (faces(candidates(i), corner) >= vertices.shape(0)) throw std::invalid_argument("raykit._oracle: face index out of range");
      }
    }
  }
  [[nodiscard]] std::size_t size() const { return candidates_.shape(0); }
  [[nodiscard]] std::uint32_t index(std::size_t i) const { return candidates_(i); }
  [[nodiscard]] raykit::Triangle<T> triangle(std::size_t i) const {
    const auto corner = [&](std::size_t c) {
      const std::uint32_t v = faces_(candidates_(i), c);
      return raykit::Vec3<T>{vertices_(v, 0), vertices_(v, 1), vertices_(v, 2)};
    };
    return {corner(0), corner(1), corner(2)};
  }

 private:
  const InRows<T>& vertices_;
  const InFaces& faces_;
  const InIndices& candidates_;
};

template <class T>
raykit::Ray<T> ray_of(const std::array<T, 3>& origin, const std::array<T, 3>& direction, T tmin, T tmax) {
  return {{origin[0], origin[1], origin[2]}, {direction[0], direction[1], direction[2]}, tmin, tmax};
}

// The candidates whose exact first point along the ray has the smallest exact t (every one of
// them when several tie, e.g. at a shared edge), and that t rounded to T (inf when none is hit).
template <class T>
nb::tuple first_hits(const InRows<T>& vertices, const InFaces& faces, const InIndices& candidates,
                     const std::array<T, 3>& origin, const std::array<T, 3>& direction, T tmin, T tmax) {
  const Candidates<T> mesh(vertices, faces, candidates);
  const raykit::Ray<T> ray = ray_of(origin, direction, tmin, tmax);
  std::vector<std::uint32_t> nearest;  // positions in candidates
  T t = std::numeric_limits<T>::infinity();
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto answer = raykit::oracle::intersect(ray, mesh.triangle(i));
    if (!answer.hit) continue;
    const int order = nearest.empty() ? -1 : raykit::oracle::compare_hit_parameters(ray, mesh.triangle(i), mesh.triangle(nearest[0]));
    if (order < 0) {
      nearest.clear();
      t = answer.t;
    }
    if (order <= 0) nearest.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::int64_t> triangles;
  for (const std::uint32_t i : nearest) triangles.push_back(mesh.index(i));
  return nb::make_tuple(to_numpy(std::move(triangles)), t);
}

// The exact crossings of the ray [0, inf) from origin: (the number of candidates crossed in
// their interior at t > 0, whether any hit is on an edge or vertex or coplanar (then the count
// does not decide parity), whether the origin itself lies on a candidate).
template <class T>
nb::tuple crossings(const InRows<T>& vertices, const InFaces& faces, const InIndices& candidates,
                    const std::array<T, 3>& origin, const std::array<T, 3>& direction) {
  const Candidates<T> mesh(vertices, faces, candidates);
  const raykit::Ray<T> ray = ray_of(origin, direction, T(0), std::numeric_limits<T>::infinity());
  std::size_t interior = 0;
  bool degenerate = false, on_surface = false;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto answer = raykit::oracle::intersect(ray, mesh.triangle(i));
    if (!answer.hit) continue;
    if (answer.t_at_bound) {
      on_surface = true;
    } else if (answer.relation != raykit::oracle::Relation::interior) {
      degenerate = true;
    } else {
      ++interior;
    }
  }
  return nb::make_tuple(interior, degenerate, on_surface);
}

template <class T>
void bind_oracle(nb::module_& module) {
  module.def("first_hits", &first_hits<T>, nb::arg("vertices").noconvert(), nb::arg("faces").noconvert(),
             nb::arg("candidates").noconvert(), nb::arg("origin"), nb::arg("direction"), nb::arg("tmin"), nb::arg("tmax"));
  module.def("crossings", &crossings<T>, nb::arg("vertices").noconvert(), nb::arg("faces").noconvert(),
             nb::arg("candidates").noconvert(), nb::arg("origin"), nb::arg("direction"));
}

}  // namespace
}  // namespace raykit_python

NB_MODULE(_oracle, module) {
  module.doc() = "The CGAL exact arbiter of raykit's cross-check tests (test-only)";
  raykit_python::bind_oracle<float>(module);
  raykit_python::bind_oracle<double>(module);
}
