// raykit::Scene<T> — Embree finds the candidates, raykit's routines decide (raykit/scene.hpp).
//
// Every bounded primitive is an Embree USER geometry: a mesh is one geometry whose primitives
// are clusters of triangles (clusters.hpp), a sphere or a polygon is a geometry with one
// primitive; with embree_native a mesh is Embree's own triangle geometry instead. Planes are
// unbounded and are tested outside Embree in every query. Embree geometry ids are the ids add()
// returns (rtcAttachGeometryByID), so planes leave gaps. Each kind is one type with its own
// decide, normal_at, nearest, world_box and primitive_count (geometry_kinds.hpp), reached by
// std::visit.
//
// A query passes the caller's ray to the callbacks in a QueryContext (query_context.hpp). The
// callbacks decide on that ray, never on Embree's float copy, and keep the answer in the
// context: the closest candidate by (t, geometry, primitive), any hit, or every hit. Embree's
// tfar only steers the traversal: after an accepted hit it becomes an upper bound (rounded up,
// with margins: EmbreeRay::far_parameter, search_bound) of the parameters at which any
// primitive could still produce a hit at a t <= the best t, so ties are still visited and
// resolved by the smaller (geometry, primitive). docs/proofs/embree-traversal.md proves that the float ray
// visits every primitive the caller's ray can hit.
#include "raykit/scene.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>

#include "closest_hit.hpp"
#include "clusters.hpp"
#include "embree_device.hpp"
#include "embree_space.hpp"
#include "geometry_kinds.hpp"
#include "gradual_underflow.hpp"
#include "query_context.hpp"
#include "unit_vector.hpp"
#include "winding_tree.hpp"

namespace raykit {

namespace scene_detail {

namespace {

// The upper bound of the caller's parameters still worth visiting after a best hit at t. A
// competitor that can still win returns t' <= t, or, for the exact methods' triangles, t' within
// the near window of t (16 ulp, closest_hit.hpp). It either has its point o + t' d within pad / 2
// of its primitive (then s(t') <= s(t + window) suffices, docs/proofs/embree-traversal.md) or, for the exact
// methods, has its exact parameter within 2.5 ulp of t': 2^-17 (float) and 2^-46 (double)
// relative are at least 32 ulp, more than the window, those 2.5 ulp and 8 ulp of margin; 4 of
// T's smallest subnormals cover the ulp of a t near zero.
template <class T>
[[nodiscard]] double search_bound(T t) noexcept {
  constexpr double slack = std::is_same_v<T, float> ? 0x1p-17 : 0x1p-46;
  constexpr double tiny = 4.0 * std::numeric_limits<T>::denorm_min();
  const double wide = t;
  return std::nextafter(wide + std::abs(wide) * slack + tiny, std::numeric_limits<double>::infinity());
}

// ---- Embree callbacks (C function pointers; they never throw) --------------------------------

template <class T>
void bounds_callback(const RTCBoundsFunctionArguments* args) {
  const auto* geometry = static_cast<const Geometry<T>*>(args->geometryUserPtr);
  *args->bounds_o = geometry->space->bounds(world_box(*geometry, args->primID));
}

// After a changed answer: shrink Embree's tfar (closest), or stop the traversal (any).
template <class T>
void steer(QueryContext<T>& context, float& tfar) noexcept {
  if (context.mode == Mode::closest && context.closest.plain()) {
    tfar = std::min(tfar, context.embree.far_parameter(search_bound(context.closest.plain()->t)));
  } else if (context.done()) {
    tfar = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
  }
}

template <class T>
void intersect_callback(const RTCIntersectFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto& context = *static_cast<QueryContext<T>*>(args->context);
  const auto& geometry = *static_cast<const Geometry<T>*>(args->geometryUserPtr);
  if (!decide(geometry, args->primID, context)) return;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  steer(context, RTCRayN_tfar(ray, args->N, 0));
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  RTCHitN_geomID(hit, args->N, 0) = args->geomID;
  RTCHitN_primID(hit, args->N, 0) = args->primID;
}

template <class T>
void occluded_callback(const RTCOccludedFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto& context = *static_cast<QueryContext<T>*>(args->context);
  const auto& geometry = *static_cast<const Geometry<T>*>(args->geometryUserPtr);
  if (decide(geometry, args->primID, context)) steer(context, RTCRayN_tfar(args->ray, args->N, 0));
}

// Embree's own triangle hits (embree_native), for every query: Embree has set the ray's tfar to
// the hit's parameter. The hit joins the context's answer like any other; all_hits rejects it
// so that the traversal goes on to the next one, the other queries accept it (Embree then
// shrinks tfar, or stops an occlusion query).
template <class T>
void native_filter(const RTCFilterFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto& context = *static_cast<QueryContext<T>*>(args->context);
  const auto& geometry = *static_cast<const Geometry<T>*>(args->geometryUserPtr);
  const unsigned n = args->N;
  const T t = static_cast<T>(context.embree.caller_parameter(RTCRayN_tfar(args->ray, n, 0)));
  if (!in_range(context.ray, t)) {
    args->valid[0] = 0;
    return;
  }
  const T u = RTCHitN_u(args->hit, n, 0), v = RTCHitN_v(args->hit, n, 0);
  context.offer(Candidate<T>{positive_zero(t), geometry.id, RTCHitN_primID(args->hit, n, 0),
                             positive_zero(T(1) - u - v), u, v});
  if (context.mode == Mode::all) args->valid[0] = 0;
}

// ---- point queries (closest_point) ------------------------------------------------------------

// The state of one closest_point query: the caller's point and the best (distance, geometry,
// primitive) so far. Handed to rtcPointQuery as its user pointer.
template <class T>
struct PointQueryContext {
  const Vec3<T>& p;
  const std::vector<std::unique_ptr<Geometry<T>>>& geometries;
  bool native_triangles;  // embree_native: a mesh's Embree primitives are its triangles
  EmbreePoint embree;
  std::optional<ClosestPoint<T>> best;

  // Offers one Embree primitive of a geometry; true when the best changed.
  bool offer(const Geometry<T>& geometry, std::uint32_t primitive) noexcept {
    const std::optional<Nearest<T>> candidate =
        native_triangles && geometry.kind() == PrimitiveKind::triangle
            ? nearest_triangle(std::get<MeshGeometry<T>>(geometry.shape).mesh, primitive, p)
            : nearest(geometry, primitive, p);
    if (!candidate) return false;
    if (best && !(std::tie(candidate->distance, geometry.id, candidate->primitive) <
                  std::tie(best->distance, best->geometry, best->primitive))) {
      return false;
    }
    best = ClosestPoint<T>{candidate->point, candidate->distance, geometry.id, candidate->primitive,
                           candidate->b0,    candidate->b1,       candidate->b2};
    return true;
  }
};

// Embree's point-query callback, for every primitive whose box passes Embree's distance test:
// offers it and shrinks the radius to cover the new best (ties included).
template <class T>
bool point_query_callback(RTCPointQueryFunctionArguments* args) {
  auto& context = *static_cast<PointQueryContext<T>*>(args->userPtr);
  if (!context.offer(*context.geometries[args->geomID], args->primID)) return false;
  args->query->radius = context.embree.radius(static_cast<double>(context.best->distance));
  return true;
}

// ---- inside or outside (contains, signed_distance) ---------------------------------------------

// The direction of the parity rays and of the zero-length on-surface rays: any fixed direction
// is exact (exact_half_open breaks every tie by one symbolic perturbation), a non-axis one just
// meets fewer ties on axis-aligned models. Small integers, so tests can aim points at vertices
// and edges exactly.
template <class T>
constexpr Vec3<T> parity_direction{3, 5, 7};

// The winding number of a sum of solid angles, with its error bound (rounded up to T).
template <class T>
BoundedWindingNumber<T> winding_of(const SolidAngleSum& sum) noexcept {
  constexpr long double four_pi = 4 * 3.141592653589793238462643383279502884L;
  const long double w = sum.value() / four_pi;
  const T value = static_cast<T>(w);
  const long double error = static_cast<long double>(sum.error_bound()) / four_pi * (1 + 0x1p-60L) +
                            std::abs(w - static_cast<long double>(value)) + std::abs(w) * 0x1p-62L;
  T bound = static_cast<T>(error);
  if (static_cast<long double>(bound) < error) bound = std::nextafter(bound, std::numeric_limits<T>::infinity());
  return {value, bound};
}

// A hit list sorted by (t, geometry, primitive), each hit once (Embree may visit a primitive
// twice: a reference split across leaves).
template <class T>
void sort_unique(std::vector<Candidate<T>>& hits) {
  std::sort(hits.begin(), hits.end(), precedes<T>);
  const auto same = [](const auto& a, const auto& b) {
    return a.t == b.t && a.geometry == b.geometry && a.primitive == b.primitive;
  };
  hits.erase(std::unique(hits.begin(), hits.end(), same), hits.end());
}

// The sign of a crossing of the triangle by exact_half_open's perturbed direction
// d' = d + (eps^8, eps^16, eps^32) (raykit/triangle/exact_half_open.hpp): the sign of d' . n,
// n = (b - a) x (c - a), exactly. +1 where the ray leaves through the front face.
template <class T>
int crossing_sign(const Triangle<T>& triangle, const Vec3<T>& direction) noexcept {
  const Vec3<double> a = convert<double>(triangle.a), b = convert<double>(triangle.b), c = convert<double>(triangle.c);
  if (const int sign = exact_arithmetic::normal_dot_sign(a, b, c, convert<double>(direction))) return sign;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (const int sign = exact_arithmetic::normal_component_sign(a, b, c, axis)) return sign;
  }
  return 0;  // a degenerate triangle, which exact_half_open never reports
}

// ---- validation --------------------------------------------------------------------------------

[[noreturn]] void reject(const std::string& what, const std::string& problem) {
  throw std::invalid_argument("raykit::Scene::add(" + what + "): " + problem);
}

template <class T>
void require_finite(const Vec3<T>& v, const std::string& what, const std::string& name) {
  if (!is_finite(v)) reject(what, name + " has a NaN or infinite coordinate");
}

template <class T>
void validate(const TriangleMesh<T>& mesh) {
  const std::string what = "mesh";
  const std::size_t count = mesh.positions.size();
  for (std::size_t i = 0; i < count; ++i) require_finite(mesh.positions[i], what, "position " + std::to_string(i));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (const std::uint32_t index : mesh.triangles[i]) {
      if (index >= count) {
        reject(what, "triangle " + std::to_string(i) + " uses vertex " + std::to_string(index) + " but the mesh has " +
                         std::to_string(count) + " positions");
      }
    }
  }
  if (!mesh.normals.empty() && mesh.normals.size() != count) {
    reject(what, std::to_string(mesh.normals.size()) + " normals for " + std::to_string(count) +
                     " positions (per vertex: empty or one each)");
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) require_finite(mesh.normals[i], what, "normal " + std::to_string(i));
  if (!mesh.uvs.empty() && mesh.uvs.size() != count) {
    reject(what, std::to_string(mesh.uvs.size()) + " uvs for " + std::to_string(count) +
                     " positions (per vertex: empty or one each)");
  }
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i) {
    if (!std::isfinite(mesh.uvs[i][0]) || !std::isfinite(mesh.uvs[i][1])) {
      reject(what, "uv " + std::to_string(i) + " is NaN or infinite");
    }
  }
}

}  // namespace

}  // namespace scene_detail

// ---- Scene<T>::Impl ----------------------------------------------------------------------------

template <class T>
struct Scene<T>::Impl {
  using Geometry = scene_detail::Geometry<T>;
  using Context = scene_detail::QueryContext<T>;

  explicit Impl(Kernel kernel_) : kernel(kernel_) {}

  Kernel kernel;
  scene_detail::EmbreeDevice device;
  std::vector<std::unique_ptr<Geometry>> geometries;  // index = id; stable addresses for Embree
  std::vector<std::uint32_t> planes;
  scene_detail::EmbreeScene embree_scene;
  scene_detail::EmbreeSpace space;
  bool committed = false;

  // What the inside/outside queries need, built on their first use after each commit (the
  // queries are const and may run concurrently: std::call_once).
  struct Closedness {
    std::once_flag built;
    std::size_t odd_edges = 0;
    std::string parity_obstacle;         // why parity does not apply; empty when it does
    std::vector<bool> oriented_closed;   // per geometry: a mesh that is a closed oriented surface
    bool any_oriented_closed = false;
    bool any_open_mesh = false;          // a mesh that is not a closed oriented surface
    double mesh_area = 0;                // of every mesh's triangles
  };
  // Each mesh's tree, built when a query first needs it (a closed oriented mesh's only for
  // points on the surface).
  struct WindingTrees {
    explicit WindingTrees(std::size_t count) : built(std::make_unique<std::once_flag[]>(count)), of_geometry(count) {}
    std::unique_ptr<std::once_flag[]> built;
    std::vector<std::unique_ptr<scene_detail::WindingTree<T>>> of_geometry;
  };
  // Each open mesh's boundary fill (scene_detail::boundary_fill) as a scene of its own, of
  // kernel exact_half_open, when the fill has at most a quarter as many triangles as the mesh
  // (else null: the mesh's tree answers); built when a query first needs it.
  struct Fills {
    explicit Fills(std::size_t count) : built(std::make_unique<std::once_flag[]>(count)), of_geometry(count) {}
    std::unique_ptr<std::once_flag[]> built;
    std::vector<std::unique_ptr<Scene<T>>> of_geometry;
  };
  std::unique_ptr<Closedness> closedness = std::make_unique<Closedness>();
  std::unique_ptr<WindingTrees> winding_trees = std::make_unique<WindingTrees>(0);
  std::unique_ptr<Fills> fills = std::make_unique<Fills>(0);

  std::uint32_t add(scene_detail::Shape<T> shape) {
    if (geometries.size() >= std::numeric_limits<std::uint32_t>::max()) {
      throw std::length_error("raykit::Scene::add: too many geometries");
    }
    auto geometry = std::make_unique<Geometry>();
    geometry->id = static_cast<std::uint32_t>(geometries.size());
    geometry->shape = std::move(shape);
    if (geometry->kind() == PrimitiveKind::plane) planes.push_back(geometry->id);
    geometries.push_back(std::move(geometry));
    committed = false;
    return geometries.back()->id;
  }

  void require_committed() const {
    if (!committed) {
      throw std::logic_error("raykit::Scene: query before commit() (every add() needs a commit() before the next query)");
    }
  }

  [[nodiscard]] bool native(const Geometry& geometry) const noexcept {
    return kernel == Kernel::embree_native && geometry.kind() == PrimitiveKind::triangle;
  }

  void attach(RTCScene scene, Geometry& geometry) {
    const RTCDevice handle = device.get();
    const std::size_t primitives = scene_detail::primitive_count(geometry);
    if (primitives == 0) return;  // an empty mesh: nothing to hit
    if (native(geometry)) {
      const scene_detail::EmbreeGeometry embree(rtcNewGeometry(handle, RTC_GEOMETRY_TYPE_TRIANGLE));
      device.check("rtcNewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE)");
      const TriangleMesh<T>& triangles = std::get<scene_detail::MeshGeometry<T>>(geometry.shape).mesh;
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          embree.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), triangles.positions.size()));
      auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          embree.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.triangles.size()));
      device.check("rtcSetNewGeometryBuffer");
      for (std::size_t i = 0; i < triangles.positions.size(); ++i) {
        const Vec3<float> p = space.point(convert<double>(triangles.positions[i]));
        vertices[3 * i] = p.x;
        vertices[3 * i + 1] = p.y;
        vertices[3 * i + 2] = p.z;
      }
      for (std::size_t i = 0; i < triangles.triangles.size(); ++i) {
        for (std::size_t k = 0; k < 3; ++k) indices[3 * i + k] = triangles.triangles[i][k];
      }
      rtcSetGeometryIntersectFilterFunction(embree.get(), &scene_detail::native_filter<T>);
      rtcSetGeometryOccludedFilterFunction(embree.get(), &scene_detail::native_filter<T>);
      finish(scene, embree.get(), geometry);
      return;
    }
    geometry.space = &space;  // the bounds callback maps each primitive's box when Embree builds
    const scene_detail::EmbreeGeometry embree(rtcNewGeometry(handle, RTC_GEOMETRY_TYPE_USER));
    device.check("rtcNewGeometry(RTC_GEOMETRY_TYPE_USER)");
    rtcSetGeometryUserPrimitiveCount(embree.get(), static_cast<unsigned>(primitives));
    rtcSetGeometryBoundsFunction(embree.get(), &scene_detail::bounds_callback<T>, nullptr);
    rtcSetGeometryIntersectFunction(embree.get(), &scene_detail::intersect_callback<T>);
    rtcSetGeometryOccludedFunction(embree.get(), &scene_detail::occluded_callback<T>);
    finish(scene, embree.get(), geometry);
  }

  void finish(RTCScene scene, RTCGeometry embree, Geometry& geometry) {
    rtcSetGeometryUserData(embree, &geometry);
    rtcCommitGeometry(embree);
    device.check("rtcCommitGeometry");
    rtcAttachGeometryByID(scene, embree, geometry.id);
    device.check("rtcAttachGeometryByID");
  }

  void commit() {
    committed = false;
    embree_scene.reset();
    closedness = std::make_unique<Closedness>();
    winding_trees = std::make_unique<WindingTrees>(geometries.size());
    fills = std::make_unique<Fills>(geometries.size());
    scene_detail::Box box = scene_detail::empty_box();
    for (const auto& geometry : geometries) {
      const std::size_t count = scene_detail::primitive_count(*geometry);
      for (std::size_t primitive = 0; primitive < count; ++primitive) {
        extend(box, scene_detail::world_box(*geometry, static_cast<std::uint32_t>(primitive)));
      }
    }
    if (!scene_detail::is_empty(box)) {
      space = scene_detail::EmbreeSpace(box);
      embree_scene.reset(rtcNewScene(device.get()));
      device.check("rtcNewScene");
      const RTCScene scene = embree_scene.get();
      // Robust: embree_native's triangles get Embree's watertight test. User geometry is
      // traversed with the non-robust box test all the same (docs/proofs/embree-traversal.md).
      rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
      for (const auto& geometry : geometries) {
        if (geometry->kind() != PrimitiveKind::plane) attach(scene, *geometry);
      }
      rtcCommitScene(scene);
      device.check("rtcCommitScene");
    }
    committed = true;
  }

  // Fills the context's answer for a valid ray.
  void trace(Context& context) const {
    for (const std::uint32_t id : planes) {
      scene_detail::decide(*geometries[id], 0, context);
      if (context.done()) return;
    }
    if (embree_scene.get() == nullptr) return;
    const Ray<T>& ray = context.ray;
    context.embree = space.ray(Ray<double>{convert<double>(ray.origin), convert<double>(ray.dir), ray.tmin, ray.tmax});
    switch (context.embree.status) {
      case scene_detail::EmbreeRay::Status::miss:
        return;
      case scene_detail::EmbreeRay::Status::brute_force:
        brute_force(context);
        break;
      case scene_detail::EmbreeRay::Status::traced:
        traverse(context);
        break;
    }
    if (context.out_of_memory) throw std::bad_alloc();
  }

  void traverse(Context& context) const {
    const scene_detail::EmbreeRay& embree = context.embree;
    RTCRayHit query{};
    RTCRay& ray = query.ray;
    ray.org_x = embree.origin.x;
    ray.org_y = embree.origin.y;
    ray.org_z = embree.origin.z;
    ray.dir_x = embree.dir.x;
    ray.dir_y = embree.dir.y;
    ray.dir_z = embree.dir.z;
    ray.tnear = 0;
    ray.tfar = embree.tfar;
    if (const auto& closest = context.closest.plain()) {
      ray.tfar = std::min(ray.tfar, embree.far_parameter(scene_detail::search_bound(closest->t)));
    }
    ray.mask = ~0u;
    ray.time = 0;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.primID = RTC_INVALID_GEOMETRY_ID;
    if (context.mode == scene_detail::Mode::any) {
      rtcOccluded1(embree_scene.get(), &context, &ray);
    } else {
      rtcIntersect1(embree_scene.get(), &context, &query);
    }
  }

  // Every bounded primitive, for a ray Embree cannot be given (embree_space.hpp, status brute_force).
  void brute_force(Context& context) const {
    if (kernel == Kernel::embree_native) context.shear = detail::watertight_shear(context.ray.dir);
    for (const auto& geometry : geometries) {
      const std::size_t count = scene_detail::primitive_count(*geometry);  // planes: none, trace() tested them
      for (std::size_t primitive = 0; primitive < count && !context.done(); ++primitive) {
        scene_detail::decide(*geometry, static_cast<std::uint32_t>(primitive), context);
      }
    }
  }

  // The queries. Their caller holds a scene_detail::GradualUnderflow (gradual_underflow.hpp)
  // throughout: one per single-ray call, one per range of a batch.
  [[nodiscard]] std::optional<SceneHit<T>> intersect(const Ray<T>& ray, HitNormals normals) const {
    if (!is_valid(ray)) return std::nullopt;
    Context context(ray, kernel, scene_detail::Mode::closest);
    trace(context);
    const auto closest = context.closest.answer();
    if (!closest) return std::nullopt;
    return scene_detail::make_hit(*geometries[closest->geometry], *closest, ray, normals);
  }

  [[nodiscard]] bool occluded(const Ray<T>& ray) const {
    if (!is_valid(ray)) return false;
    Context context(ray, kernel, scene_detail::Mode::any);
    trace(context);
    return context.found;
  }

  [[nodiscard]] std::vector<SceneHit<T>> all_hits(const Ray<T>& ray, HitNormals normals) const {
    std::vector<SceneHit<T>> result;
    if (!is_valid(ray)) return result;
    Context context(ray, kernel, scene_detail::Mode::all);
    trace(context);
    std::vector<scene_detail::Candidate<T>>& hits = context.hits;
    scene_detail::sort_unique(hits);
    result.reserve(hits.size());
    for (const auto& hit : hits) result.push_back(scene_detail::make_hit(*geometries[hit.geometry], hit, ray, normals));
    return result;
  }

  // ---- inside or outside ----

  const Closedness& closed() const {
    Closedness& data = *closedness;
    std::call_once(data.built, [&] {
      std::vector<const TriangleMesh<T>*> meshes;
      data.oriented_closed.assign(geometries.size(), false);
      for (const auto& geometry : geometries) {
        const auto id = std::to_string(geometry->id);
        if (const auto* mesh = std::get_if<scene_detail::MeshGeometry<T>>(&geometry->shape)) {
          meshes.push_back(&mesh->mesh);
          data.oriented_closed[geometry->id] = scene_detail::is_oriented_closed(mesh->mesh);
          data.any_oriented_closed = data.any_oriented_closed || data.oriented_closed[geometry->id];
          data.any_open_mesh = data.any_open_mesh || !data.oriented_closed[geometry->id];
          data.mesh_area += scene_detail::surface_area(mesh->mesh);
        } else if (geometry->kind() == PrimitiveKind::plane && data.parity_obstacle.empty()) {
          data.parity_obstacle = "geometry " + id + " is a plane, which bounds no solid of finite parity";
        } else if (geometry->kind() == PrimitiveKind::polygon && data.parity_obstacle.empty()) {
          data.parity_obstacle = "geometry " + id + " is a polygon, which parity does not count exactly";
        }
      }
      data.odd_edges = scene_detail::odd_edge_count(meshes);
      if (data.parity_obstacle.empty() && data.odd_edges != 0) {
        data.parity_obstacle = "the meshes are not closed: " + std::to_string(data.odd_edges) +
                               " edges are used by an odd number of triangles";
      }
    });
    return data;
  }

  void require_parity() const {
    const std::string& obstacle = closed().parity_obstacle;
    if (!obstacle.empty()) {
      throw std::invalid_argument("raykit::Scene: Containment::parity needs a closed scene (" + obstacle +
                                  "); use Containment::winding");
    }
  }

  // The winding tree of mesh geometry `id`.
  const scene_detail::WindingTree<T>& tree(std::uint32_t id) const {
    WindingTrees& data = *winding_trees;
    std::call_once(data.built[id], [&] {
      data.of_geometry[id] = std::make_unique<scene_detail::WindingTree<T>>(
          std::get<scene_detail::MeshGeometry<T>>(geometries[id]->shape).mesh);
    });
    return *data.of_geometry[id];
  }

  // The fill scene of mesh geometry `id`, or null when the tree is the cheaper answer.
  const Scene<T>* fill(std::uint32_t id) const {
    Fills& data = *fills;
    std::call_once(data.built[id], [&] {
      const TriangleMesh<T>& mesh = std::get<scene_detail::MeshGeometry<T>>(geometries[id]->shape).mesh;
      const std::vector<std::array<std::uint32_t, 3>> triangles = scene_detail::boundary_fill(mesh);
      if (triangles.empty() || triangles.size() * 4 > mesh.triangles.size()) return;
      TriangleMesh<T> filler;  // the fill's vertices only, bit for bit the mesh's
      std::vector<std::uint32_t> index(mesh.positions.size(), std::numeric_limits<std::uint32_t>::max());
      for (const auto& corners : triangles) {
        std::array<std::uint32_t, 3> renumbered{};
        for (std::size_t k = 0; k < 3; ++k) {
          if (index[corners[k]] == std::numeric_limits<std::uint32_t>::max()) {
            index[corners[k]] = static_cast<std::uint32_t>(filler.positions.size());
            filler.positions.push_back(mesh.positions[corners[k]]);
          }
          renumbered[k] = index[corners[k]];
        }
        filler.triangles.push_back(renumbered);
      }
      auto scene = std::make_unique<Scene<T>>(Kernel::exact_half_open);
      scene->add(filler);
      scene->commit();
      data.of_geometry[id] = std::move(scene);
    });
    return data.of_geometry[id].get();
  }

  // The scene's solid angle at p; the approximations cost at most tolerance (in units of w).
  // Off the surface, a mesh that is a closed oriented surface adds 4 pi times the signed count
  // of the crossings of one exact_half_open ray from p (exact: every crossing of a closed
  // surface once, each signed by the side it leaves through). An open mesh with a small
  // boundary fill F (off F too) adds that of the closed whole, mesh + F, on the same ray, minus
  // F's solid angle (F's own tree); any other mesh its tree's sum.
  // off_surface: the caller knows that p is not on the surface.
  [[nodiscard]] scene_detail::SolidAngleSum solid_angles(const Vec3<T>& p, double tolerance,
                                                         bool off_surface = false) const {
    const Closedness& data = closed();
    const Vec3<double> q = convert<double>(p);
    // Per unit area, so that the approximated nodes (disjoint patches of the meshes) cost at
    // most tolerance 4 pi together (1 - 2^-40 for the rounding of the area's sum).
    const double budget =
        tolerance > 0 && data.mesh_area > 0 ? tolerance * 4 * scene_detail::pi / data.mesh_area * (1 - 0x1p-40) : 0;
    const bool off = (data.any_oriented_closed || data.any_open_mesh) && (off_surface || !on_surface(p));
    std::vector<bool> by_crossings(geometries.size(), false);
    std::int64_t crossings = 0;
    scene_detail::SolidAngleSum sum;
    for (const auto& geometry : geometries) {
      std::visit(
          [&](const auto& kind) {
            if constexpr (std::is_same_v<std::decay_t<decltype(kind)>, scene_detail::MeshGeometry<T>>) {
              const std::uint32_t id = geometry->id;
              const Scene<T>* filler = off && !data.oriented_closed[id] ? fill(id) : nullptr;
              if (off && data.oriented_closed[id]) {
                by_crossings[id] = true;
              } else if (filler != nullptr && !filler->impl_->on_surface(p)) {
                by_crossings[id] = true;
                const scene_detail::SolidAngleSum fill_sum = filler->impl_->solid_angles(p, tolerance, true);
                const auto fill_value = static_cast<double>(fill_sum.value());
                sum.add(-fill_value, fill_sum.error_bound() + std::abs(fill_value) * 0x1p-52);
                crossings += filler->impl_->signed_crossings(p, std::vector<bool>{true});
              } else {
                tree(id).accumulate(q, budget, sum);
              }
            } else {
              scene_detail::add_solid_angle(kind, q, sum);
            }
          },
          geometry->shape);
    }
    if (std::find(by_crossings.begin(), by_crossings.end(), true) != by_crossings.end()) {
      crossings += signed_crossings(p, by_crossings);
    }
    if (crossings != 0) sum.add(4 * scene_detail::pi * static_cast<double>(crossings), 0.0);
    return sum;
  }

  // The crossings of the meshes `counted` (by geometry id) by the exact_half_open ray from p in
  // parity_direction, each +1 or -1 (crossing_sign): their winding number where they are
  // closed oriented surfaces.
  [[nodiscard]] std::int64_t signed_crossings(const Vec3<T>& p, const std::vector<bool>& counted) const {
    const Ray<T> ray{p, scene_detail::parity_direction<T>, 0, std::numeric_limits<T>::infinity()};
    Context context(ray, Kernel::exact_half_open, scene_detail::Mode::all);
    trace_exactly(context);
    scene_detail::sort_unique(context.hits);
    std::int64_t count = 0;
    for (const auto& hit : context.hits) {
      const auto* mesh = std::get_if<scene_detail::MeshGeometry<T>>(&geometries[hit.geometry]->shape);
      if (mesh == nullptr || !counted[hit.geometry]) continue;
      count += scene_detail::crossing_sign(scene_detail::triangle_of(mesh->mesh, hit.primitive), ray.dir);
    }
    return count;
  }

  [[nodiscard]] BoundedWindingNumber<T> bounded_winding_number(const Vec3<T>& p, double tolerance) const {
    if (!(tolerance >= 0 && std::isfinite(tolerance))) {
      throw std::invalid_argument("raykit::Scene::bounded_winding_number: the tolerance must be finite and >= 0");
    }
    if (!is_finite(p)) return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()};
    return scene_detail::winding_of<T>(solid_angles(p, tolerance));
  }

  // The exact kernels' ray queries on any scene: embree_native's meshes are Embree's own
  // triangles, so there every primitive is tested.
  void trace_exactly(Context& context) const {
    if (kernel != Kernel::embree_native) return trace(context);
    for (const std::uint32_t id : planes) {
      scene_detail::decide(*geometries[id], 0, context);
      if (context.done()) return;
    }
    brute_force(context);
    if (context.out_of_memory) throw std::bad_alloc();
  }

  // Exactly on a primitive: the exact hit of the zero-length ray at p.
  [[nodiscard]] bool on_surface(const Vec3<T>& p) const {
    if (!is_finite(p)) return false;
    const Ray<T> ray{p, scene_detail::parity_direction<T>, 0, 0};
    Context context(ray, Kernel::exact, scene_detail::Mode::any);
    trace_exactly(context);
    return context.found;
  }

  // For p off the surface of a closed scene: an odd number of exact_half_open crossings of the
  // ray from p, spheres counted by their exact inside test instead (a ray tangent to a sphere
  // touches it once).
  [[nodiscard]] bool odd_crossings(const Vec3<T>& p) const {
    const Ray<T> ray{p, scene_detail::parity_direction<T>, 0, std::numeric_limits<T>::infinity()};
    Context context(ray, Kernel::exact_half_open, scene_detail::Mode::all);
    trace_exactly(context);
    scene_detail::sort_unique(context.hits);
    std::size_t crossings = 0;
    for (const auto& hit : context.hits) crossings += geometries[hit.geometry]->kind() == PrimitiveKind::triangle;
    const Vec3<double> q = convert<double>(p);
    for (const auto& geometry : geometries) {
      if (const auto* sphere = std::get_if<scene_detail::SphereGeometry<T>>(&geometry->shape)) {
        scene_detail::SolidAngleSum inside;
        scene_detail::add_solid_angle(*sphere, q, inside);
        crossings += inside.value() > 3 * scene_detail::pi;  // 4 pi strictly inside (p is off the surface)
      }
    }
    return crossings % 2 == 1;
  }

  // contains for p off the surface (the caller checked parity's precondition).
  [[nodiscard]] bool contains_off_surface(const Vec3<T>& p, Containment containment) const {
    if (containment == Containment::parity) return odd_crossings(p);
    double exact_sum = 0;
    for (const double tolerance : {0.05, 0.0}) {
      const BoundedWindingNumber<double> w = scene_detail::winding_of<double>(solid_angles(p, tolerance, true));
      if (std::abs(w.value) - 0.5 > w.error_bound) return true;
      if (0.5 - std::abs(w.value) > w.error_bound) return false;
      exact_sum = w.value;
    }
    if (closed().parity_obstacle.empty()) return odd_crossings(p);
    return std::abs(exact_sum) >= 0.5;
  }

  [[nodiscard]] bool contains(const Vec3<T>& p, Containment containment) const {
    if (!is_finite(p)) return false;
    return on_surface(p) || contains_off_surface(p, containment);
  }

  [[nodiscard]] T signed_distance(const Vec3<T>& p, Containment containment) const {
    if (!is_finite(p)) return std::numeric_limits<T>::quiet_NaN();
    const std::optional<ClosestPoint<T>> closest = closest_point(p);
    if (!closest) return std::numeric_limits<T>::infinity();
    if (closest->distance == 0) return 0;
    return contains(p, containment) ? -closest->distance : closest->distance;
  }

  [[nodiscard]] std::optional<ClosestPoint<T>> closest_point(const Vec3<T>& p) const {
    if (!is_finite(p)) return std::nullopt;
    scene_detail::PointQueryContext<T> context{p, geometries, kernel == Kernel::embree_native, {}, std::nullopt};
    for (const std::uint32_t id : planes) context.offer(*geometries[id], 0);
    if (embree_scene.get() == nullptr) return context.best;
    context.embree = space.point_query(convert<double>(p));
    if (!context.embree.traced) {  // too far for float: every primitive, by the clusters
      context.native_triangles = false;
      for (const auto& geometry : geometries) {
        const std::size_t count = scene_detail::primitive_count(*geometry);  // planes: none, offered above
        for (std::size_t primitive = 0; primitive < count; ++primitive) {
          context.offer(*geometry, static_cast<std::uint32_t>(primitive));
        }
      }
      return context.best;
    }
    RTCPointQuery query{};
    query.x = context.embree.point.x;
    query.y = context.embree.point.y;
    query.z = context.embree.point.z;
    query.time = 0;
    query.radius = context.best ? context.embree.radius(static_cast<double>(context.best->distance))
                                : std::numeric_limits<float>::infinity();
    RTCPointQueryContext embree_context;
    rtcInitPointQueryContext(&embree_context);
    rtcPointQuery(embree_scene.get(), &query, &embree_context, &scene_detail::point_query_callback<T>, &context);
    return context.best;
  }
};

// ---- Scene<T> ----------------------------------------------------------------------------------

namespace {

template <class Impl>
Impl& require(const std::unique_ptr<Impl>& impl) {
  if (!impl) throw std::logic_error("raykit::Scene: use of a moved-from scene");
  return *impl;
}

// One result per item (ray or point), computed on all cores; each item's answer is its
// single-item answer. The floating-point environment is set once per range (each runs on one
// thread), not per item.
template <class Result, class Item, class Query>
std::vector<Result> for_each_item(const Item* items, std::size_t count, const char* batch, const Query& query) {
  std::vector<Result> results(count);
  if (count != 0 && items == nullptr) throw std::invalid_argument(std::string("raykit::Scene: ") + batch + " == nullptr");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& range) {
    const scene_detail::GradualUnderflow ieee_subnormals;
    for (std::size_t i = range.begin(); i != range.end(); ++i) results[i] = query(items[i]);
  });
  return results;
}
template <class T, class Result, class Query>
std::vector<Result> for_each_ray(RayBatch<T> rays, const Query& query) {
  return for_each_item<Result>(rays.rays, rays.count, "RayBatch with rays", query);
}

}  // namespace

template <class T>
Scene<T>::Scene(Kernel kernel) : impl_(std::make_unique<Impl>(kernel)) {}
template <class T>
Scene<T>::~Scene() = default;
template <class T>
Scene<T>::Scene(Scene&&) noexcept = default;
template <class T>
Scene<T>& Scene<T>::operator=(Scene&&) noexcept = default;

template <class T>
std::uint32_t Scene<T>::add(const TriangleMesh<T>& mesh) {
  Impl& impl = require(impl_);
  scene_detail::validate(mesh);
  return impl.add(scene_detail::MeshGeometry<T>{mesh, scene_detail::cluster_triangles(mesh)});
}

template <class T>
std::uint32_t Scene<T>::add(const Sphere<T>& sphere) {
  Impl& impl = require(impl_);
  scene_detail::require_finite(sphere.center, "sphere", "the centre");
  if (!(std::isfinite(sphere.radius) && sphere.radius > 0)) {
    scene_detail::reject("sphere", "the radius must be finite and > 0");
  }
  const scene_detail::SphereGeometry<T> geometry{sphere};
  const scene_detail::Box box = scene_detail::world_box(geometry, 0);
  if (!is_finite(box.lo) || !is_finite(box.hi)) scene_detail::reject("sphere", "centre +- radius overflows");
  return impl.add(geometry);
}

template <class T>
std::uint32_t Scene<T>::add(const Plane<T>& plane) {
  Impl& impl = require(impl_);
  scene_detail::require_finite(plane.normal, "plane", "the normal");
  if (!std::isfinite(plane.d)) scene_detail::reject("plane", "d is NaN or infinite");
  if (is_zero(plane.normal)) scene_detail::reject("plane", "the normal is zero");
  return impl.add(scene_detail::PlaneGeometry<T>{plane});
}

template <class T>
std::uint32_t Scene<T>::add(std::vector<Vec3<T>> polygon) {
  Impl& impl = require(impl_);
  if (polygon.size() < 3) {
    scene_detail::reject("polygon", std::to_string(polygon.size()) + " vertices (a polygon needs at least 3)");
  }
  scene_detail::PolygonGeometry<T> geometry{std::move(polygon), scene_detail::empty_box(), std::nullopt};
  std::vector<Vec3<long double>> wide;
  for (std::size_t i = 0; i < geometry.vertices.size(); ++i) {
    scene_detail::require_finite(geometry.vertices[i], "polygon", "vertex " + std::to_string(i));
    scene_detail::extend(geometry.box, convert<double>(geometry.vertices[i]));
    wide.push_back(convert<long double>(geometry.vertices[i]));
  }
  geometry.normal = scene_detail::unit_vector<T>(newell_normal(PolygonView<long double>{wide.data(), wide.size()}));
  return impl.add(std::move(geometry));
}

template <class T>
void Scene<T>::commit() {
  require(impl_).commit();
}

template <class T>
Kernel Scene<T>::kernel() const noexcept {
  return impl_ ? impl_->kernel : Kernel::exact;
}

template <class T>
PrimitiveKind Scene<T>::kind(std::uint32_t geometry) const {
  const Impl& impl = require(impl_);
  if (geometry >= impl.geometries.size()) {
    throw std::out_of_range("raykit::Scene::kind: no geometry " + std::to_string(geometry));
  }
  return impl.geometries[geometry]->kind();
}

template <class T>
std::optional<SceneHit<T>> Scene<T>::intersect(const Ray<T>& ray, HitNormals normals) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.intersect(ray, normals);
}

template <class T>
bool Scene<T>::occluded(const Ray<T>& ray) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.occluded(ray);
}

template <class T>
std::vector<SceneHit<T>> Scene<T>::all_hits(const Ray<T>& ray, HitNormals normals) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.all_hits(ray, normals);
}

template <class T>
std::vector<std::optional<SceneHit<T>>> Scene<T>::intersect(RayBatch<T> rays, HitNormals normals) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return for_each_ray<T, std::optional<SceneHit<T>>>(rays,
                                                     [&](const Ray<T>& ray) { return impl.intersect(ray, normals); });
}

template <class T>
std::vector<std::uint8_t> Scene<T>::occluded(RayBatch<T> rays) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return for_each_ray<T, std::uint8_t>(rays, [&](const Ray<T>& ray) {
    return static_cast<std::uint8_t>(impl.occluded(ray) ? 1 : 0);
  });
}

template <class T>
std::vector<std::vector<SceneHit<T>>> Scene<T>::all_hits(RayBatch<T> rays, HitNormals normals) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return for_each_ray<T, std::vector<SceneHit<T>>>(rays, [&](const Ray<T>& ray) { return impl.all_hits(ray, normals); });
}

template <class T>
std::optional<ClosestPoint<T>> Scene<T>::closest_point(const Vec3<T>& p) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.closest_point(p);
}

template <class T>
std::vector<std::optional<ClosestPoint<T>>> Scene<T>::closest_point(PointBatch<T> points) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return for_each_item<std::optional<ClosestPoint<T>>>(points.points, points.count, "PointBatch with points",
                                                       [&](const Vec3<T>& p) { return impl.closest_point(p); });
}

template <class T>
T Scene<T>::winding_number(const Vec3<T>& p) const {
  return bounded_winding_number(p, winding_tolerance).value;
}

template <class T>
BoundedWindingNumber<T> Scene<T>::bounded_winding_number(const Vec3<T>& p, double tolerance) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.bounded_winding_number(p, tolerance);
}

template <class T>
bool Scene<T>::contains(const Vec3<T>& p, Containment containment) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  if (containment == Containment::parity) impl.require_parity();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.contains(p, containment);
}

template <class T>
T Scene<T>::signed_distance(const Vec3<T>& p, Containment containment) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  if (containment == Containment::parity) impl.require_parity();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.signed_distance(p, containment);
}

template <class T>
bool Scene<T>::on_surface(const Vec3<T>& p) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  const scene_detail::GradualUnderflow ieee_subnormals;
  return impl.on_surface(p);
}

template <class T>
std::size_t Scene<T>::odd_edge_count() const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return impl.closed().odd_edges;
}

template <class T>
std::vector<T> Scene<T>::winding_number(PointBatch<T> points) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  return for_each_item<T>(points.points, points.count, "PointBatch with points", [&](const Vec3<T>& p) {
    return impl.bounded_winding_number(p, winding_tolerance).value;
  });
}

template <class T>
std::vector<std::uint8_t> Scene<T>::contains(PointBatch<T> points, Containment containment) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  if (containment == Containment::parity) impl.require_parity();
  return for_each_item<std::uint8_t>(points.points, points.count, "PointBatch with points", [&](const Vec3<T>& p) {
    return static_cast<std::uint8_t>(impl.contains(p, containment) ? 1 : 0);
  });
}

template <class T>
std::vector<T> Scene<T>::signed_distance(PointBatch<T> points, Containment containment) const {
  const Impl& impl = require(impl_);
  impl.require_committed();
  if (containment == Containment::parity) impl.require_parity();
  return for_each_item<T>(points.points, points.count, "PointBatch with points",
                          [&](const Vec3<T>& p) { return impl.signed_distance(p, containment); });
}

template class Scene<float>;
template class Scene<double>;

}  // namespace raykit
