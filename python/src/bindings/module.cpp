// raykit Python bindings — the private extension module raykit._raykit. The public API, with
// argument validation and documentation, is the Python package around it (src/raykit).
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "mesh_queries.hpp"
#include "raykit/mesh.hpp"
#include "raykit/scene.hpp"

namespace raykit_python {
namespace {

// A mesh file through raykit::load_mesh<T> (OpenMesh's readers, checked by raykit's): the
// positions (n, 3) and the triangles (m, 3) as new numpy arrays. raykit::MeshError, whose
// message names the file and the problem, becomes ValueError (translator below).
template <class T>
nb::tuple load(const std::string& path) {
  raykit::TriangleMesh<T> mesh = [&] {
    nb::gil_scoped_release unlocked;
    return raykit::load_mesh<T>(path);
  }();
  std::vector<T> positions;
  positions.reserve(3 * mesh.positions.size());
  for (const auto& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const auto& triangle : mesh.triangles) triangles.insert(triangles.end(), triangle.begin(), triangle.end());
  return nb::make_tuple(to_numpy_rows(std::move(positions)), to_numpy_rows(std::move(triangles)));
}

}  // namespace
}  // namespace raykit_python

NB_MODULE(_raykit, module) {
  namespace nb = nanobind;
  using raykit::Kernel;
  module.doc() = "raykit's extension module (private): use the raykit package";
  nb::enum_<Kernel>(module, "Kernel")
      .value("moller_trumbore", Kernel::moller_trumbore)
      .value("watertight", Kernel::watertight)
      .value("exact", Kernel::exact)
      .value("exact_half_open", Kernel::exact_half_open)
      .value("embree_native", Kernel::embree_native);
  nb::enum_<raykit::Containment>(module, "Containment")
      .value("parity", raykit::Containment::parity)
      .value("winding", raykit::Containment::winding);
  nb::register_exception_translator([](const std::exception_ptr& thrown, void*) {
    try {
      std::rethrow_exception(thrown);
    } catch (const raykit::MeshError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });
  raykit_python::bind_mesh_queries<float>(module, "32");
  raykit_python::bind_mesh_queries<double>(module, "64");
  module.def("load32", &raykit_python::load<float>, nb::arg("path"));
  module.def("load64", &raykit_python::load<double>, nb::arg("path"));
}
