// raykit Python bindings — raykit.Mesh's queries for one scalar type.
#pragma once

#include <nanobind/nanobind.h>

namespace raykit_python {

// Binds, for T = float (suffix "32") or double ("64"), explicitly instantiated:
//   Rays<suffix>: RayArrays<T> (arrays.hpp), a batch of rays viewing numpy arrays;
//   Mesh<suffix>: MeshQueries<T> (mesh_queries.cpp), a triangle mesh and its raykit::Scene<T>s,
//                 one per kernel, built on first use, with the batch queries.
// The public, validating API is raykit.Mesh in Python (src/raykit/__init__.py).
template <class T>
void bind_mesh_queries(nanobind::module_& module, const char* suffix);

}  // namespace raykit_python
