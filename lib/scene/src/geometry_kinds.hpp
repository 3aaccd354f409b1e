// raykit::scene internals — one type per kind of primitive a scene holds, each with the four
// operations the scene performs on it:
//
//   primitive_count(kind)                 its Embree primitives (a mesh: its clusters)
//   world_box(kind, primitive)            the world box of one Embree primitive
//   decide(kind, geometry, primitive, c)  that primitive's hits on the query's ray, offered to c
//   normal_at(kind, hit, ray)             the geometric and shading normals of one of its hits
//   nearest(kind, primitive, p)           that primitive's closest point to p (point queries)
//   add_solid_angle(kind, q, sum)         its solid angle at q (winding numbers; not meshes,
//                                         whose terms come from their WindingTree)
//
// A Geometry holds one kind in a Shape (the kinds in PrimitiveKind's order) and dispatches the
// five with std::visit (end of this file), so a kind that lacks one of them does not compile.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <variant>
#include <vector>

#include "closest_hit.hpp"
#include "clusters.hpp"
#include "embree_space.hpp"
#include "kernel_methods.hpp"
#include "query_context.hpp"
#include "raykit/plane.hpp"
#include "raykit/polygon.hpp"
#include "raykit/scene.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"
#include "raykit/triangle/closest_point.hpp"
#include "raykit/triangle/solid_angle.hpp"
#include "raykit/triangle_mesh.hpp"
#include "unit_vector.hpp"
#include "winding_tree.hpp"

namespace raykit::scene_detail {

template <class T>
struct MeshGeometry {
  TriangleMesh<T> mesh;
  Clusters clusters;  // the Embree primitives (clusters.hpp)
};

template <class T>
struct SphereGeometry {
  Sphere<T> sphere;
};

// Unbounded: no Embree primitive; trace() tests every plane in every query.
template <class T>
struct PlaneGeometry {
  Plane<T> plane;
};

template <class T>
struct PolygonGeometry {
  std::vector<Vec3<T>> vertices;
  Box box;
  std::optional<Vec3<T>> normal;  // unit Newell normal (nullopt: it rounds to zero)
};

template <class T>
using Shape = std::variant<MeshGeometry<T>, SphereGeometry<T>, PlaneGeometry<T>, PolygonGeometry<T>>;
static_assert(static_cast<int>(PrimitiveKind::triangle) == 0 && static_cast<int>(PrimitiveKind::sphere) == 1 &&
              static_cast<int>(PrimitiveKind::plane) == 2 && static_cast<int>(PrimitiveKind::polygon) == 3);

template <class T>
struct Normals {
  Vec3<T> geometric, shading;
};

template <class T>
[[nodiscard]] Triangle<T> triangle_of(const TriangleMesh<T>& mesh, std::uint32_t index) noexcept {
  const std::array<std::uint32_t, 3>& corners = mesh.triangles[index];
  return {mesh.positions[corners[0]], mesh.positions[corners[1]], mesh.positions[corners[2]]};
}

// `normal`, or else the direction facing back along the ray: the normal of last resort for a hit
// whose own normal rounds to zero (a triangle too thin for long double, a sphere hit computed at
// its centre), computed only then.
template <class T>
[[nodiscard]] Vec3<T> or_facing_ray(const std::optional<Vec3<T>>& normal, const Ray<T>& ray) noexcept {
  return normal ? *normal : unit_vector<T>(-convert<long double>(ray.dir)).value_or(Vec3<T>{0, 0, 1});
}

// A hit of a one-piece primitive (sphere, plane, polygon): primitive 0, b = (1, 0, 0).
template <class T>
bool offer_whole(QueryContext<T>& context, std::uint32_t geometry, T t) noexcept {
  return context.offer(Candidate<T>{t, geometry, 0, 1, 0, 0});
}

// ---- primitive_count -------------------------------------------------------------------------

template <class T>
[[nodiscard]] std::size_t primitive_count(const MeshGeometry<T>& mesh) noexcept {
  return cluster_count(mesh.clusters.order.size());
}
template <class T>
[[nodiscard]] std::size_t primitive_count(const SphereGeometry<T>&) noexcept {
  return 1;
}
template <class T>
[[nodiscard]] std::size_t primitive_count(const PlaneGeometry<T>&) noexcept {
  return 0;
}
template <class T>
[[nodiscard]] std::size_t primitive_count(const PolygonGeometry<T>&) noexcept {
  return 1;
}

// ---- world_box -------------------------------------------------------------------------------

template <class T>
[[nodiscard]] Box world_box(const MeshGeometry<T>& mesh, std::uint32_t cluster) noexcept {
  return cluster_box(mesh.mesh, mesh.clusters, cluster);
}
template <class T>
[[nodiscard]] Box world_box(const SphereGeometry<T>& kind, std::uint32_t) noexcept {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const Vec3<double> c = convert<double>(kind.sphere.center);
  const double r = kind.sphere.radius;
  // c +- r rounded outward (exact for most floats; one step covers the rounding otherwise)
  return {{std::nextafter(c.x - r, -infinity), std::nextafter(c.y - r, -infinity), std::nextafter(c.z - r, -infinity)},
          {std::nextafter(c.x + r, infinity), std::nextafter(c.y + r, infinity), std::nextafter(c.z + r, infinity)}};
}
template <class T>
[[nodiscard]] Box world_box(const PlaneGeometry<T>&, std::uint32_t) noexcept {
  return empty_box();  // never asked: a plane has no Embree primitive
}
template <class T>
[[nodiscard]] Box world_box(const PolygonGeometry<T>& polygon, std::uint32_t) noexcept {
  return polygon.box;
}

// ---- decide: true when the context's answer changed ------------------------------------------

template <class T>
bool decide(const MeshGeometry<T>& mesh, std::uint32_t geometry, std::uint32_t cluster,
            QueryContext<T>& context) noexcept {
  bool changed = false;
  const std::vector<std::uint32_t>& order = mesh.clusters.order;
  const std::size_t begin = std::size_t{cluster} * triangles_per_cluster;
  const std::size_t end = std::min(begin + triangles_per_cluster, order.size());
  for (std::size_t slot = begin; slot < end && !context.done(); ++slot) {
    const std::uint32_t index = order[slot];
    const Triangle<T> triangle = triangle_of(mesh.mesh, index);
    if (context.mode == Mode::any) {
      if (triangle_hits(context.kernel, context.ray, context.shear, triangle)) {
        changed = context.offer(Candidate<T>{0, geometry, index, 1, 0, 0}) || changed;  // only "found" is read
      }
      continue;
    }
    const auto hit = triangle_hit(context.kernel, context.ray, context.shear, triangle);
    if (hit) {
      changed = context.offer(Candidate<T>{hit->t, geometry, index, hit->b0, hit->b1, hit->b2}, &triangle) || changed;
    }
  }
  return changed;
}
template <class T>
bool decide(const SphereGeometry<T>& kind, std::uint32_t geometry, std::uint32_t, QueryContext<T>& context) noexcept {
  if (context.mode == Mode::all) {
    bool changed = false;
    for (const std::optional<T>& t : sphere_crossings(context.kernel, context.ray, kind.sphere)) {
      if (t) changed = offer_whole(context, geometry, *t) || changed;
    }
    return changed;
  }
  const auto hit = sphere_hit(context.kernel, context.ray, kind.sphere);
  return hit && offer_whole(context, geometry, hit->t);
}
template <class T>
bool decide(const PlaneGeometry<T>& kind, std::uint32_t geometry, std::uint32_t, QueryContext<T>& context) noexcept {
  const auto t = plane_hit(context.kernel, context.ray, kind.plane);
  return t && offer_whole(context, geometry, *t);
}
template <class T>
bool decide(const PolygonGeometry<T>& polygon, std::uint32_t geometry, std::uint32_t,
            QueryContext<T>& context) noexcept {
  const PolygonView<T> view{polygon.vertices.data(), polygon.vertices.size()};
  const auto t = polygon_hit(context.kernel, context.ray, view);
  return t && offer_whole(context, geometry, *t);
}

// ---- normal_at: unit normals, rounded from long double -----------------------------------------

// The geometric normal is the triangle's (b - a) x (c - a); the shading normal interpolates the
// mesh's vertex normals by the barycentrics (the geometric one without them, or when it rounds
// to zero).
template <class T>
[[nodiscard]] Normals<T> normal_at(const MeshGeometry<T>& mesh, const Candidate<T>& hit, const Ray<T>& ray) noexcept {
  using Wide = long double;
  const Triangle<T> tri = triangle_of(mesh.mesh, hit.primitive);
  const Vec3<Wide> a = convert<Wide>(tri.a);
  Normals<T> normals;
  normals.geometric = or_facing_ray(unit_vector<T>(cross(convert<Wide>(tri.b) - a, convert<Wide>(tri.c) - a)), ray);
  normals.shading = normals.geometric;
  if (!mesh.mesh.normals.empty()) {
    const std::array<std::uint32_t, 3>& corners = mesh.mesh.triangles[hit.primitive];
    const auto weighted = [&](int corner, T weight) {
      return static_cast<Wide>(weight) * convert<Wide>(mesh.mesh.normals[corners[corner]]);
    };
    const Vec3<Wide> interpolated = weighted(0, hit.b0) + weighted(1, hit.b1) + weighted(2, hit.b2);
    normals.shading = unit_vector<T>(interpolated).value_or(normals.geometric);
  }
  return normals;
}
template <class T>
[[nodiscard]] Normals<T> normal_at(const SphereGeometry<T>& kind, const Candidate<T>& hit, const Ray<T>& ray) noexcept {
  using Wide = long double;
  const Vec3<Wide> point = convert<Wide>(ray.origin) + static_cast<Wide>(hit.t) * convert<Wide>(ray.dir);
  const Vec3<T> normal = or_facing_ray(unit_vector<T>(point - convert<Wide>(kind.sphere.center)), ray);
  return {normal, normal};
}
template <class T>
[[nodiscard]] Normals<T> normal_at(const PlaneGeometry<T>& kind, const Candidate<T>&, const Ray<T>& ray) noexcept {
  const Vec3<T> normal = or_facing_ray(unit_vector<T>(kind.plane.normal), ray);
  return {normal, normal};
}
template <class T>
[[nodiscard]] Normals<T> normal_at(const PolygonGeometry<T>& polygon, const Candidate<T>&, const Ray<T>& ray) noexcept {
  const Vec3<T> normal = or_facing_ray(polygon.normal, ray);
  return {normal, normal};
}

// ---- nearest: one primitive's closest point to a query point ----------------------------------

// A closest point before its geometry id is known (primitive: the triangle's index in its mesh,
// 0 for the other kinds).
template <class T>
struct Nearest {
  Vec3<T> point;
  T distance;
  std::uint32_t primitive;
  T b0, b1, b2;
};

// The nearer of two, by (distance, primitive).
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearer(const std::optional<Nearest<T>>& a, const std::optional<Nearest<T>>& b) noexcept {
  if (!a) return b;
  if (!b) return a;
  return std::tie(b->distance, b->primitive) < std::tie(a->distance, a->primitive) ? b : a;
}

// A mesh triangle, by its index in the mesh: raykit::closest_point.
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest_triangle(const TriangleMesh<T>& mesh, std::uint32_t index,
                                                         const Vec3<T>& p) noexcept {
  const auto closest = closest_point(p, triangle_of(mesh, index));
  if (!closest) return std::nullopt;
  return Nearest<T>{closest->point, closest->distance, index, closest->b0, closest->b1, closest->b2};
}
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest(const MeshGeometry<T>& mesh, std::uint32_t cluster, const Vec3<T>& p) noexcept {
  const std::vector<std::uint32_t>& order = mesh.clusters.order;
  const std::size_t begin = std::size_t{cluster} * triangles_per_cluster;
  const std::size_t end = std::min(begin + triangles_per_cluster, order.size());
  std::optional<Nearest<T>> best;
  for (std::size_t slot = begin; slot < end; ++slot) best = nearer(best, nearest_triangle(mesh.mesh, order[slot], p));
  return best;
}
// The sphere's surface: the centre plus r along p - c (along +x for p at the centre), computed in
// long double; distance | |p - c| - r |.
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest(const SphereGeometry<T>& kind, std::uint32_t, const Vec3<T>& p) noexcept {
  using Wide = long double;
  const Vec3<Wide> center = convert<Wide>(kind.sphere.center), offset = convert<Wide>(p) - center;
  const Wide radius = kind.sphere.radius, length = std::sqrt(dot(offset, offset));
  const Vec3<Wide> direction = length > 0 ? offset / length : Vec3<Wide>{1, 0, 0};
  return Nearest<T>{convert<T>(center + radius * direction), static_cast<T>(std::abs(length - radius)), 0, 1, 0, 0};
}
// The foot of the perpendicular: p - s n / |n| with s = (n·p + d) / |n| the signed distance, in
// long double.
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest(const PlaneGeometry<T>& kind, std::uint32_t, const Vec3<T>& p) noexcept {
  using Wide = long double;
  const Vec3<Wide> normal = convert<Wide>(kind.plane.normal), point = convert<Wide>(p);
  const Wide length = std::sqrt(dot(normal, normal));
  const Wide signed_distance = (dot(normal, point) + static_cast<Wide>(kind.plane.d)) / length;
  return Nearest<T>{convert<T>(point - (signed_distance / length) * normal), static_cast<T>(std::abs(signed_distance)), 0,
                    1, 0, 0};
}
// A planar polygon: the foot of p on its plane (through vertex 0, along the unit Newell normal)
// when the foot lies inside (even-odd rule, in the projection that drops the normal's dominant
// axis), else the nearest point of its edges (each edge the degenerate triangle (v_i, v_j, v_j)).
// A polygon whose Newell normal rounds to zero has only its edges.
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest(const PolygonGeometry<T>& polygon, std::uint32_t,
                                                const Vec3<T>& p) noexcept {
  using Wide = long double;
  const std::vector<Vec3<T>>& vertices = polygon.vertices;
  if (polygon.normal) {
    const Vec3<Wide> normal = convert<Wide>(*polygon.normal), point = convert<Wide>(p);
    const Wide offset = dot(normal, point - convert<Wide>(vertices[0]));
    const Vec3<Wide> foot = point - offset * normal;
    const int drop = std::abs(normal.x) >= std::abs(normal.y) && std::abs(normal.x) >= std::abs(normal.z) ? 0
                     : std::abs(normal.y) >= std::abs(normal.z)                                          ? 1
                                                                                                         : 2;
    const auto u = [drop](const Vec3<Wide>& v) { return drop == 0 ? v.y : v.x; };
    const auto v = [drop](const Vec3<Wide>& w) { return drop == 2 ? w.y : w.z; };
    bool inside = false;
    for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
      const Vec3<Wide> a = convert<Wide>(vertices[i]), b = convert<Wide>(vertices[j]);
      if ((v(a) > v(foot)) != (v(b) > v(foot)) && u(foot) < (u(b) - u(a)) * (v(foot) - v(a)) / (v(b) - v(a)) + u(a)) {
        inside = !inside;
      }
    }
    if (inside) return Nearest<T>{convert<T>(foot), static_cast<T>(std::abs(offset)), 0, 1, 0, 0};
  }
  std::optional<Nearest<T>> best;
  for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const auto edge = closest_point(p, Triangle<T>{vertices[j], vertices[i], vertices[i]});
    if (edge && (!best || edge->distance < best->distance)) best = Nearest<T>{edge->point, edge->distance, 0, 1, 0, 0};
  }
  return best;
}

// ---- solid angle: the winding number's terms of the kinds that are not meshes --------------
// (a mesh's come from its WindingTree, winding_tree.hpp). In steradians: 4 pi is w = 1.

// Exactly: 4 pi inside the ball, 0 outside, 2 pi on the sphere (the mean of the two sides).
template <class T>
void add_solid_angle(const SphereGeometry<T>& kind, const Vec3<double>& q, SolidAngleSum& sum) noexcept {
  const int side = exact_arithmetic::sign_of(
      [](const auto& p, const auto& centre, const auto& radius) {
        const auto offset = p - centre;
        return dot(offset, offset) - radius * radius;
      },
      q, convert<double>(kind.sphere.center), static_cast<double>(kind.sphere.radius));
  sum.add(side < 0 ? 4 * pi : (side == 0 ? 2 * pi : 0.0), 0.0);
}
// A plane bounds the half-space behind it (n . p + d < 0, as a closed surface's outward normal):
// 4 pi there, 0 in front, 2 pi on the plane; exactly.
template <class T>
void add_solid_angle(const PlaneGeometry<T>& kind, const Vec3<double>& q, SolidAngleSum& sum) noexcept {
  const int side = exact_arithmetic::sign_of(
      [](const auto& p, const auto& normal, const auto& offset) { return dot(normal, p) + offset; }, q,
      convert<double>(kind.plane.normal), static_cast<double>(kind.plane.d));
  sum.add(side < 0 ? 4 * pi : (side == 0 ? 2 * pi : 0.0), 0.0);
}
// A planar polygon: its fan from vertex 0, each triangle by raykit::solid_angle.
template <class T>
void add_solid_angle(const PolygonGeometry<T>& polygon, const Vec3<double>& q, SolidAngleSum& sum) noexcept {
  const std::vector<Vec3<T>>& v = polygon.vertices;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const auto angle = solid_angle(q, Triangle<double>{convert<double>(v[0]), convert<double>(v[i]), convert<double>(v[i + 1])});
    sum.add(angle->value, angle->error_bound);
  }
}

// ---- Geometry: a kind with its id, and the five operations on whichever kind it holds ---------

// id: add()'s return value, also its Embree geometry id.
template <class T>
struct Geometry {
  std::uint32_t id = 0;
  Shape<T> shape;
  const EmbreeSpace* space = nullptr;  // the scene's, for Embree's bounds callback (set at commit)

  [[nodiscard]] PrimitiveKind kind() const noexcept {
    return static_cast<PrimitiveKind>(shape.index());  // Shape lists the kinds in order
  }
};

template <class T>
[[nodiscard]] std::size_t primitive_count(const Geometry<T>& geometry) noexcept {
  return std::visit([](const auto& kind) { return primitive_count(kind); }, geometry.shape);
}

template <class T>
[[nodiscard]] Box world_box(const Geometry<T>& geometry, std::uint32_t primitive) noexcept {
  return std::visit([primitive](const auto& kind) { return world_box(kind, primitive); }, geometry.shape);
}

// Decides Embree primitive `primitive` of the geometry on the caller's ray; true when the
// context's answer changed.
template <class T>
bool decide(const Geometry<T>& geometry, std::uint32_t primitive, QueryContext<T>& context) noexcept {
  return std::visit([&](const auto& kind) { return decide(kind, geometry.id, primitive, context); }, geometry.shape);
}

// The closest point of Embree primitive `primitive` of the geometry to p.
template <class T>
[[nodiscard]] std::optional<Nearest<T>> nearest(const Geometry<T>& geometry, std::uint32_t primitive,
                                                const Vec3<T>& p) noexcept {
  return std::visit([&](const auto& kind) { return nearest(kind, primitive, p); }, geometry.shape);
}

template <class T>
[[nodiscard]] SceneHit<T> make_hit(const Geometry<T>& geometry, const Candidate<T>& candidate, const Ray<T>& ray,
                                   HitNormals wanted) noexcept {
  const Normals<T> normals =
      wanted == HitNormals::skipped
          ? Normals<T>{Vec3<T>{0, 0, 0}, Vec3<T>{0, 0, 0}}
          : std::visit([&](const auto& kind) { return normal_at(kind, candidate, ray); }, geometry.shape);
  return {candidate.t,  candidate.geometry, candidate.primitive, candidate.b0,    candidate.b1,
          candidate.b2, normals.geometric,  normals.shading,     geometry.kind()};
}

}  // namespace raykit::scene_detail
