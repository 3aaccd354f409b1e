// raykit Python bindings — the queries of raykit.Mesh on numpy batches (see mesh_queries.hpp).
#include "mesh_queries.hpp"

#include <nanobind/stl/tuple.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "raykit/scene.hpp"

namespace raykit_python {

namespace {

using raykit::Kernel;
using raykit::Ray;
using raykit::Scene;

constexpr std::size_t kernel_count = 5;  // the enumerators of raykit::Kernel

template <class T>
class MeshQueries {
 public:
  MeshQueries(const InRows<T>& vertices, const InFaces& faces) {
    mesh_.positions.resize(vertices.shape(0));
    for (std::size_t i = 0; i < vertices.shape(0); ++i) {
      mesh_.positions[i] = {vertices(i, 0), vertices(i, 1), vertices(i, 2)};
    }
    mesh_.triangles.resize(faces.shape(0));
    for (std::size_t i = 0; i < faces.shape(0); ++i) mesh_.triangles[i] = {faces(i, 0), faces(i, 1), faces(i, 2)};
    // Scene::add validates (index range, finite positions): fail here, not at the first query.
    static_cast<void>(scene(Kernel::exact));
  }

  // Closest hit per ray: t (inf on a miss), triangle (-1), barycentrics (NaN).
  void intersect(const RayArrays<T>& rays, Kernel kernel, OutValues<T> t, OutValues<std::int64_t> triangle,
                 OutRows<T> barycentric) const {
    require_length(t, rays.count(), "t");
    require_length(triangle, rays.count(), "triangle");
    require_length(barycentric, rays.count(), "barycentric");
    const Scene<T>& queried = scene(kernel);
    parallel_for_each(rays.count(), [&](std::size_t i) {
      const auto hit = queried.intersect(rays[i], raykit::HitNormals::skipped);
      constexpr T nan = std::numeric_limits<T>::quiet_NaN();
      t(i) = hit ? hit->t : std::numeric_limits<T>::infinity();
      triangle(i) = hit ? static_cast<std::int64_t>(hit->primitive) : -1;
      barycentric(i, 0) = hit ? hit->b0 : nan;
      barycentric(i, 1) = hit ? hit->b1 : nan;
      barycentric(i, 2) = hit ? hit->b2 : nan;
    });
  }

  void occluded(const RayArrays<T>& rays, Kernel kernel, OutValues<bool> out) const {
    require_length(out, rays.count(), "occluded");
    const Scene<T>& queried = scene(kernel);
    parallel_for_each(rays.count(), [&](std::size_t i) { out(i) = queried.occluded(rays[i]); });
  }

  // Every hit of every ray as flat arrays (ray index, t, triangle), by ray then t.
  nb::tuple all_hits(const RayArrays<T>& rays, Kernel kernel) const {
    const Scene<T>& queried = scene(kernel);
    std::vector<std::vector<raykit::SceneHit<T>>> per_ray(rays.count());
    parallel_for_each(rays.count(),
                      [&](std::size_t i) { per_ray[i] = queried.all_hits(rays[i], raykit::HitNormals::skipped); });
    std::size_t total = 0;
    for (const auto& hits : per_ray) total += hits.size();
    std::vector<std::int64_t> ray_index, triangle;
    std::vector<T> t;
    ray_index.reserve(total);
    triangle.reserve(total);
    t.reserve(total);
    for (std::size_t i = 0; i < per_ray.size(); ++i) {
      for (const auto& hit : per_ray[i]) {
        ray_index.push_back(static_cast<std::int64_t>(i));
        t.push_back(hit.t);
        triangle.push_back(static_cast<std::int64_t>(hit.primitive));
      }
    }
    return nb::make_tuple(to_numpy(std::move(ray_index)), to_numpy(std::move(t)), to_numpy(std::move(triangle)));
  }

  // The nearest point of the mesh to each point: point (NaN rows when there is none: an empty
  // mesh), distance (inf), triangle (-1), barycentrics (NaN). Points are checked finite by the
  // Python layer.
  void closest_points(const InRows<T>& points, OutRows<T> point, OutValues<T> distance, OutValues<std::int64_t> triangle,
                      OutRows<T> barycentric) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    const std::size_t count = points.shape(0);
    require_length(point, count, "point");
    require_length(distance, count, "distance");
    require_length(triangle, count, "triangle");
    require_length(barycentric, count, "barycentric");
    const Scene<T>& exact = scene(Kernel::exact);  // point queries have no kernel choice
    parallel_for_each(count, [&](std::size_t i) {
      const auto closest = exact.closest_point(rows[i]);
      constexpr T nan = std::numeric_limits<T>::quiet_NaN();
      const raykit::Vec3<T> at = closest ? closest->point : raykit::Vec3<T>{nan, nan, nan};
      point(i, 0) = at.x;
      point(i, 1) = at.y;
      point(i, 2) = at.z;
      distance(i) = closest ? closest->distance : std::numeric_limits<T>::infinity();
      triangle(i) = closest ? static_cast<std::int64_t>(closest->primitive) : -1;
      barycentric(i, 0) = closest ? closest->b0 : nan;
      barycentric(i, 1) = closest ? closest->b1 : nan;
      barycentric(i, 2) = closest ? closest->b2 : nan;
    });
  }

  // Points on the surface, decided exactly (Scene::on_surface).
  void on_surface(const InRows<T>& points, OutValues<bool> out) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    require_length(out, points.shape(0), "on_surface");
    const Scene<T>& exact = scene(Kernel::exact);
    parallel_for_each(points.shape(0), [&](std::size_t i) { out(i) = exact.on_surface(rows[i]); });
  }

  // Inside or on the surface (Scene::contains): parity needs a closed mesh, which the Python
  // layer checks first (odd_edge_count) to name method="winding" in its error.
  void contains(const InRows<T>& points, raykit::Containment method, OutValues<bool> out) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    require_length(out, points.shape(0), "contains");
    const Scene<T>& exact = scene(Kernel::exact);
    parallel_for_each(points.shape(0), [&](std::size_t i) { out(i) = exact.contains(rows[i], method); });
  }

  // The generalized winding number of each point (Scene::winding_number).
  void winding_number(const InRows<T>& points, OutValues<T> out) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    require_length(out, points.shape(0), "winding_number");
    const Scene<T>& exact = scene(Kernel::exact);
    parallel_for_each(points.shape(0), [&](std::size_t i) { out(i) = exact.winding_number(rows[i]); });
  }

  // Scene::bounded_winding_number (private: the benchmark's count of certified decisions).
  void bounded_winding_number(const InRows<T>& points, double tolerance, OutValues<T> value, OutValues<T> bound) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    require_length(value, points.shape(0), "value");
    require_length(bound, points.shape(0), "bound");
    const Scene<T>& exact = scene(Kernel::exact);
    parallel_for_each(points.shape(0), [&](std::size_t i) {
      const raykit::BoundedWindingNumber<T> w = exact.bounded_winding_number(rows[i], tolerance);
      value(i) = w.value;
      bound(i) = w.error_bound;
    });
  }

  // Scene::signed_distance: negative inside, +inf for a mesh without triangles.
  void signed_distance(const InRows<T>& points, raykit::Containment method, OutValues<T> out) const {
    const Vec3Rows<T> rows = rows_of(points, points.shape(0));
    require_length(out, points.shape(0), "signed_distance");
    const Scene<T>& exact = scene(Kernel::exact);
    parallel_for_each(points.shape(0), [&](std::size_t i) { out(i) = exact.signed_distance(rows[i], method); });
  }

  // Edges used by an odd number of triangles (Scene::odd_edge_count): 0 for a closed mesh.
  [[nodiscard]] std::size_t odd_edge_count() const { return scene(Kernel::exact).odd_edge_count(); }

 private:
  // The scene of a kernel, built on first use. Building runs without the GIL (a BVH of a big
  // mesh takes a while) under the mutex; the mutex is never held while taking the GIL.
  const Scene<T>& scene(Kernel kernel) const {
    const auto slot = static_cast<std::size_t>(kernel);
    if (slot >= kernel_count) throw std::invalid_argument("raykit: unknown kernel");
    nb::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> lock(build_mutex_);
    if (!scenes_[slot]) {
      auto built = std::make_unique<Scene<T>>(kernel);
      built->add(mesh_);
      built->commit();
      scenes_[slot] = std::move(built);
    }
    return *scenes_[slot];
  }

  raykit::TriangleMesh<T> mesh_;
  mutable std::array<std::unique_ptr<Scene<T>>, kernel_count> scenes_;
  mutable std::mutex build_mutex_;
};

}  // namespace

template <class T>
void bind_mesh_queries(nb::module_& module, const char* suffix) {
  using Queries = MeshQueries<T>;
  const std::string suffix_name(suffix);
  nb::class_<RayArrays<T>>(module, ("Rays" + suffix_name).c_str())
      .def(nb::init<InRows<T>, InRows<T>, InValues<T>, InValues<T>>(), nb::arg("origins").noconvert(),
           nb::arg("directions").noconvert(), nb::arg("tmin").noconvert(), nb::arg("tmax").noconvert())
      .def_prop_ro("count", &RayArrays<T>::count);
  nb::class_<Queries>(module, ("Mesh" + suffix_name).c_str())
      .def(nb::init<const InRows<T>&, const InFaces&>(), nb::arg("vertices").noconvert(), nb::arg("faces").noconvert())
      .def("intersect", &Queries::intersect, nb::arg("rays"), nb::arg("kernel"), nb::arg("t").noconvert(),
           nb::arg("triangle").noconvert(), nb::arg("barycentric").noconvert())
      .def("occluded", &Queries::occluded, nb::arg("rays"), nb::arg("kernel"), nb::arg("out").noconvert())
      .def("all_hits", &Queries::all_hits, nb::arg("rays"), nb::arg("kernel"))
      .def("on_surface", &Queries::on_surface, nb::arg("points").noconvert(), nb::arg("out").noconvert())
      .def("contains", &Queries::contains, nb::arg("points").noconvert(), nb::arg("method"),
           nb::arg("out").noconvert())
      .def("winding_number", &Queries::winding_number, nb::arg("points").noconvert(), nb::arg("out").noconvert())
      .def("signed_distance", &Queries::signed_distance, nb::arg("points").noconvert(), nb::arg("method"),
           nb::arg("out").noconvert())
      .def("odd_edge_count", &Queries::odd_edge_count)
      .def("bounded_winding_number", &Queries::bounded_winding_number, nb::arg("points").noconvert(),
           nb::arg("tolerance"), nb::arg("value").noconvert(), nb::arg("bound").noconvert())
      .def("closest_points", &Queries::closest_points, nb::arg("points").noconvert(), nb::arg("point").noconvert(),
           nb::arg("distance").noconvert(), nb::arg("triangle").noconvert(), nb::arg("barycentric").noconvert());
}

template void bind_mesh_queries<float>(nb::module_&, const char*);
template void bind_mesh_queries<double>(nb::module_&, const char*);

}  // namespace raykit_python
