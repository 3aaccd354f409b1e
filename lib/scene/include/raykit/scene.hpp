// raykit — scenes of meshes, spheres, planes and polygons: Embree (BVH traversal) finds
// the candidates, raykit's routines decide the hits (DESIGN.md section 7).
//
// Embree types never appear here: the scene lives in lib/scene (target raykit::scene), which
// links embree and TBB privately.
//
// How a query works. Every bounded primitive is an Embree user geometry (a mesh: one Embree
// primitive per triangle, the fastest cluster size, docs/performance.md#cluster-size);
// Embree's float BVH only proposes candidates, and the callbacks decide each one with the raykit
// routine of the kernel on the caller's own ray (double for Scene<double>), never on Embree's
// float copy. Planes are unbounded: every query tests them outside Embree.
//
// What is guaranteed (docs/proofs/embree-traversal.md has the proof). Primitive boxes are padded
// by 2^-19 (E + M) in Embree's float space (the scene's box translated to its centre and scaled
// by a power of two: E its largest extent, M its largest coordinate, both about 1), the float
// ray Embree traverses provably stays within a sixteenth of that of the caller's ray inside the
// scene, and the rest of the pad covers the rounding of the box test Embree runs on user
// geometry (its non-robust one, whatever RTC_SCENE_FLAG_ROBUST says). Hence:
//   - exact, exact_half_open: intersect, occluded and all_hits give exactly what a loop over
//     every primitive with the same routine gives (the same t to the bit, the same tie winner),
//     for every valid ray, far-away origins and huge or tiny scenes included;
//   - moller_trumbore, watertight: the same, except that a hit whose point o + t d lies farther
//     than 2^-22 of the scene's largest extent from its primitive's bounding box may be missed.
//     Such hits are the fast methods' rounding, which grows with the origin's distance (in
//     tests/scene_test.cpp only rays from 1e3 to 1e7 scene sizes away in float and 1e6 to 1e14
//     in double had any, none of the nearer ones) and a brute-force loop would report them;
//     every reported hit is one the routine returns, and all_hits keeps the brute force's order.
// A ray whose float copy cannot be built (an overflow, for coordinates near double's range) is
// answered by testing every primitive: slower, the same answers.
//
// Choices made here (DESIGN.md is silent on them):
//   - Ties: equal t goes to the smaller (geometry, primitive), in every query, whatever order
//     Embree visits the primitives in.
//   - Closest hit with exact and exact_half_open: the exact methods' t are within an ulp of the
//     correctly rounded exact value, so two triangles' t can round equal (or even swap) when
//     their exact parameters differ. Triangle hits the ray crosses (not coplanar) are therefore
//     ordered by their exact parameters (raykit::compare_exact_hits, exact ties to the smaller
//     (geometry, primitive)); the first of them then competes with every other hit (spheres,
//     planes, polygons, coplanar triangle hits) by (t, geometry, primitive). all_hits stays
//     sorted by the returned t. The fast kernels order by their rounded t.
//   - all_hits: each primitive's hits in [tmin, tmax]; a sphere crossed twice gives both roots
//     (the first hit and, when it enters the ball, the entering hit of the reversed ray
//     o + t' (-d), t' in [-tmax, -tmin], i.e. the exit, decided by the same routine); a tangent
//     ray gives its one touching point, and two roots that round to the same t are reported
//     once. Repeats (a primitive Embree visits twice) are removed.
//   - exact_half_open has methods for triangles only: spheres, planes and polygons use exact
//     with it (closed), so its parity guarantee is for closed triangle meshes.
//   - embree_native: Embree's own triangle geometry (RTC_GEOMETRY_TYPE_TRIANGLE) on the mesh's
//     vertices rounded to float in Embree's space, so its resolution is float's relative to the
//     whole scene's extent (a far-apart scene coarsens every mesh); t = Embree's t mapped back
//     to the caller's parameter, b0 = 1 - u - v, b1 = u, b2 = v from Embree's u, v. Spheres,
//     planes and polygons are decided by raykit's fast routines. For a ray answered by testing
//     every primitive (see above) its triangles are decided by raykit's watertight.
//   - add() rejects, with std::invalid_argument naming the problem: a mesh with an index out of
//     range, normals or uvs that are neither empty nor one per position, or a NaN or infinite
//     position, normal or uv; a sphere with a non-finite centre or a radius that is not finite
//     and > 0 (or whose box overflows); a plane with a non-finite coefficient or a zero normal;
//     a polygon with fewer than 3 vertices or a non-finite vertex. Nothing is added then.
//     Degenerate triangles and polygons and empty meshes are accepted; they are never hit.
//   - Queries before the first commit(), or after an add() without a new commit(), throw
//     std::logic_error; so does any use of a moved-from scene (kernel() then returns exact).
//     Invalid rays (ray.hpp) miss in every query. Embree's errors throw std::runtime_error with
//     Embree's error code and message, except that Embree running out of memory throws a
//     std::bad_alloc (with the same message in what()). Each Scene owns one Embree device.
//   - Threads: after commit(), the query functions are const and may run concurrently; add()
//     and commit() must not run concurrently with anything else on the same scene.
//   - Normals: a triangle's geometric normal is (b - a) x (c - a) normalised in long double; a
//     sphere's is the hit point minus the centre, normalised; a plane's its normal normalised; a
//     polygon's its Newell normal normalised (computed at add). A normal that rounds to zero
//     (a triangle too thin for long double, a sphere hit at its centre) is -dir normalised.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "raykit/mesh.hpp"
#include "raykit/plane.hpp"
#include "raykit/ray.hpp"
#include "raykit/sphere.hpp"
#include "raykit/vec.hpp"

namespace raykit {

// Which routine decides a ray against a primitive. Mesh triangles: the raykit method of the
// same name, or with embree_native Embree's own triangle test (kept for comparison; a double
// mesh is rounded to float for it). Spheres, planes and polygons: exact and exact_half_open use
// the exact methods, the other kernels the default fast ones (sphere stable, plane naive,
// polygon projected).
//
// The enumerators share their names with the method tags (raykit::exact, ...) on purpose. They
// are scoped (Kernel::exact), so nothing is shadowed, but GCC's -Wshadow warns about scoped
// enumerators named like a namespace-scope variable (GCC bug 55776); the pragma silences that
// one false positive here only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#endif
enum class Kernel { moller_trumbore, watertight, exact, exact_half_open, embree_native };
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

enum class PrimitiveKind : std::uint8_t { triangle, sphere, plane, polygon };

// Whether intersect and all_hits compute a hit's normals. skipped: both normals are (0, 0, 0)
// and every other field is what computed gives, bit for bit. For callers that read t, the ids
// and the barycentrics only (the Python package): the normals are normalised in long double,
// a measurable part of a query (docs/performance.md).
enum class HitNormals : std::uint8_t { computed, skipped };

template <class T>
struct SceneHit {
  T t;                      // the routine's t, bit for bit (embree_native: Embree's, mapped)
  std::uint32_t geometry;   // what add() returned
  std::uint32_t primitive;  // the triangle's index in its mesh; 0 for the other kinds
  T b0, b1, b2;             // barycentrics for a triangle; 1, 0, 0 otherwise
  // Unit length, never flipped toward the ray: a triangle's (b - a) x (c - a) in the mesh's
  // winding, a sphere's outward normal, a plane's normal, a polygon's Newell normal.
  Vec3<T> geometric_normal;
  // The mesh's vertex normals interpolated with the barycentrics and normalised (the seed's
  // Phong normal) when the mesh has normals (and they do not cancel), else the geometric normal.
  Vec3<T> shading_normal;
  PrimitiveKind kind;
};

// A ray batch without copying: count rays starting at rays.
template <class T>
struct RayBatch {
  const Ray<T>* rays;
  std::size_t count;
};

// The scene's nearest point to a query point (DESIGN.md section 8).
template <class T>
struct ClosestPoint {
  Vec3<T> point;            // on the primitive
  T distance;               // from the query point to the primitive (accuracy: closest_point below)
  std::uint32_t geometry;   // what add() returned
  std::uint32_t primitive;  // the triangle's index in its mesh; 0 for the other kinds
  T b0, b1, b2;             // a triangle's barycentrics of point; 1, 0, 0 otherwise
};

// How contains and signed_distance decide whether a point is inside (DESIGN.md section 8).
//   parity:  exact, for closed scenes: the parity of the exact_half_open crossings of a ray from
//            the point. Closed: the meshes together use every edge (vertices identified by their
//            coordinates) an even number of times, and the scene has no plane and no polygon
//            (spheres are closed); std::invalid_argument otherwise, naming the reason.
//   winding: any scene: inside iff the generalized winding number w has |w| >= 1/2.
// A point exactly on the surface is inside with both.
enum class Containment { parity, winding };

// A winding number with a bound on its error: |value - w| <= error_bound.
template <class T>
struct BoundedWindingNumber {
  T value;
  T error_bound;
};

// A point batch without copying: count points starting at points.
template <class T>
struct PointBatch {
  const Vec3<T>* points;
  std::size_t count;
};

template <class T>
class Scene {
 public:
  explicit Scene(Kernel kernel = Kernel::exact);
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Each add returns the geometry id (0, 1, 2, ... in call order) and copies its argument.
  // add after commit() requires another commit() before the next query.
  std::uint32_t add(const TriangleMesh<T>& mesh);
  std::uint32_t add(const Sphere<T>& sphere);
  std::uint32_t add(const Plane<T>& plane);          // unbounded: tested outside the BVH
  std::uint32_t add(std::vector<Vec3<T>> polygon);   // planar, >= 3 vertices
  void commit();                                     // builds the Embree BVH

  [[nodiscard]] Kernel kernel() const noexcept;
  // The kind of an added geometry; std::out_of_range for an id add() never returned.
  [[nodiscard]] PrimitiveKind kind(std::uint32_t geometry) const;

  // Closest hit in [tmin, tmax]; equal t: the smaller (geometry, primitive).
  [[nodiscard]] std::optional<SceneHit<T>> intersect(const Ray<T>& ray,
                                                     HitNormals normals = HitNormals::computed) const;
  // Any hit in [tmin, tmax].
  [[nodiscard]] bool occluded(const Ray<T>& ray) const;
  // Every crossing in [tmin, tmax], sorted by t then (geometry, primitive). With
  // exact_half_open each crossing of a closed surface is reported exactly once.
  [[nodiscard]] std::vector<SceneHit<T>> all_hits(const Ray<T>& ray, HitNormals normals = HitNormals::computed) const;

  // Batches: the same answers as the single-ray calls, in ray order, on all cores (TBB
  // parallel_for; each answer depends on its ray only, so the result is deterministic).
  // std::invalid_argument for rays == nullptr with count > 0.
  [[nodiscard]] std::vector<std::optional<SceneHit<T>>> intersect(RayBatch<T> rays,
                                                                  HitNormals normals = HitNormals::computed) const;
  [[nodiscard]] std::vector<std::uint8_t> occluded(RayBatch<T> rays) const;  // 1 = occluded
  [[nodiscard]] std::vector<std::vector<SceneHit<T>>> all_hits(RayBatch<T> rays,
                                                               HitNormals normals = HitNormals::computed) const;

  // The nearest point of any primitive to p: a triangle's (raykit::closest_point, whose
  // distance accuracy applies), a sphere's surface, a plane's foot, a polygon's (its plane's
  // foot when inside, else its nearest edge's). Equal distances: the smaller (geometry,
  // primitive). std::nullopt for a p with a NaN or infinite coordinate and for a scene with no
  // primitive. Whatever the kernel (point queries have no kernel choice); Embree's point-query
  // traversal only proposes candidates (docs/proofs/embree-traversal.md#point-queries), so the
  // answer is that of a loop over every primitive.
  [[nodiscard]] std::optional<ClosestPoint<T>> closest_point(const Vec3<T>& p) const;
  // The batch: the same answers, in point order, on all cores. std::invalid_argument for
  // points == nullptr with count > 0.
  [[nodiscard]] std::vector<std::optional<ClosestPoint<T>>> closest_point(PointBatch<T> points) const;

  // The generalized winding number at p (Jacobson, Kavan and Sorkine-Hornung 2013): the solid
  // angle the scene subtends at p over 4 pi, signed by the primitives' orientation. A mesh
  // contributes the sum of its triangles' solid angles (raykit::solid_angle), a polygon that of
  // its fan, a sphere 1 inside and 0 outside, a plane 1 behind (n . p + d < 0) and 0 in front
  // (a sphere or plane 1/2 on itself; a triangle 0 at points of its own plane). A closed outward
  // mesh gives 1 inside and 0 outside; an inward one -1. On a surface the value is the principal
  // value (the mean of the two sides' limits for a point inside a face).
  // bounded_winding_number: the value and a bound on its error; tolerance (>= 0, in units of w)
  // is what the fast approximations (Barill et al. 2018, order 1) may cost at most, 0 for the
  // exact sums alone; the bound adds every term's rounding, which is tiny except for p within
  // about 1e-13 (relative) of an edge, where it grows to 1 per nearby triangle.
  // Off the surface a mesh that is a closed oriented surface counts exactly (signed crossings of
  // one exact_half_open ray; bound 0), and an open one with a small boundary through its
  // boundary fill (the closed whole's crossings minus the fill's solid angle).
  // docs/proofs/winding-number.md proves all of it. std::invalid_argument for a negative or
  // non-finite tolerance. p with a NaN or infinite coordinate: NaN, bound +inf.
  // winding_number: bounded_winding_number(p, winding_tolerance).value.
  static constexpr double winding_tolerance = 1e-6;
  [[nodiscard]] T winding_number(const Vec3<T>& p) const;
  [[nodiscard]] BoundedWindingNumber<T> bounded_winding_number(const Vec3<T>& p, double tolerance) const;

  // Whether p is inside (Containment above; on the surface: inside). winding is certified: the
  // estimate decides when ||w| - 1/2| exceeds its error bound (first at tolerance 0.05, then at
  // 0); otherwise a closed scene answers by parity, and only an open one takes |w| >= 1/2 of the
  // exact sum (p within its rounding of the |w| = 1/2 surface, or next to an edge). false for p
  // with a NaN or infinite coordinate. The exact ray queries run on the scene's BVH, except in an
  // embree_native scene, whose meshes are Embree's own triangles: there every primitive is
  // tested (slow; build a scene of another kernel for point queries).
  [[nodiscard]] bool contains(const Vec3<T>& p, Containment containment = Containment::parity) const;
  // The distance to the nearest surface point (closest_point), negative when p is inside
  // (contains) and off the surface; +0 on it. +inf for a scene without primitives, NaN for p with
  // a NaN or infinite coordinate. parity's std::invalid_argument as contains.
  [[nodiscard]] T signed_distance(const Vec3<T>& p, Containment containment = Containment::parity) const;
  // Whether p lies exactly on a primitive (edges and vertices included): the exact kernel's hit
  // of the zero-length ray at p. false for p with a NaN or infinite coordinate.
  [[nodiscard]] bool on_surface(const Vec3<T>& p) const;
  // The edges the meshes use an odd number of times (vertices identified by coordinates,
  // triangles with a repeated vertex ignored): 0 for closed meshes.
  [[nodiscard]] std::size_t odd_edge_count() const;

  // Batches: the same answers, in point order, on all cores; std::invalid_argument for points ==
  // nullptr with count > 0, and for parity in a scene that is not closed (before any work).
  [[nodiscard]] std::vector<T> winding_number(PointBatch<T> points) const;
  [[nodiscard]] std::vector<std::uint8_t> contains(PointBatch<T> points,
                                                   Containment containment = Containment::parity) const;  // 1 = inside
  [[nodiscard]] std::vector<T> signed_distance(PointBatch<T> points,
                                               Containment containment = Containment::parity) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace raykit
