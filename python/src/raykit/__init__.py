"""raykit: exact ray casting on triangle meshes, in numpy batches.

A thin layer over raykit::Scene (Embree finds the candidate triangles, raykit's routines decide
every hit on the caller's own ray). Every query takes numpy arrays and answers a whole batch on
all cores with the GIL released.

    import numpy as np, raykit
    mesh = raykit.load("bunny.obj")                    # or raykit.Mesh(vertices, faces)
    hits = mesh.intersect(origins, np.array([0.0, 0.0, -1.0]))
    print(hits.t[hits.hit], hits.triangle[hits.hit])   # inf / -1 on a miss
    inside = mesh.contains(points)                     # exact, on-surface points count as inside
    w = mesh.winding_number(points)                    # any mesh: open, holes, soups
    d = mesh.signed_distance(points, method="winding") # negative inside

Kernels (the ``kernel=`` argument; the same names as raykit::Kernel):

- ``"exact"`` (default): the exact hit of the closed triangle (edges and vertices included),
  as CGAL's exact do_intersect decides it; a ray through a shared edge hits the nearer triangle
  with the smaller index among those at the same t.
- ``"exact_half_open"``: exact, and every point of a closed surface belongs to exactly one of
  the triangles around it (simulation of simplicity), so ``all_hits`` counts each crossing once.
- ``"watertight"``: Woop, Benthin and Wald's watertight test (no ray slips through an edge).
- ``"moller_trumbore"``: the classic fast test (can miss rays through shared edges).
- ``"embree_native"``: Embree's own float triangle test, for comparison.

Dtypes: a mesh of float32 vertices is a raykit::Scene<float>, float64 a Scene<double>. Ray and
point arrays are converted to the mesh's dtype; arrays that already are C-contiguous in that
dtype are read in place (no copy), others are copied once.
"""

from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from . import _raykit

__all__ = ["Mesh", "load", "Hits", "AllHits", "Closest", "KERNELS"]

#: The kernel names ``intersect``, ``occluded`` and ``all_hits`` accept.
KERNELS = tuple(kernel.name for kernel in _raykit.Kernel)

_CORE = {np.dtype(np.float32): (_raykit.Mesh32, _raykit.Rays32, _raykit.load32),
         np.dtype(np.float64): (_raykit.Mesh64, _raykit.Rays64, _raykit.load64)}


class Hits(NamedTuple):
    """The closest hit of each ray: ``t`` (k,), inf on a miss; ``triangle`` (k,) int64, -1 on
    a miss; ``barycentric`` (k, 3), the weights of the triangle's three vertices (the hit point
    is their weighted sum), NaN on a miss."""

    t: np.ndarray
    triangle: np.ndarray
    barycentric: np.ndarray

    @property
    def hit(self) -> np.ndarray:
        """(k,) bool: the rays that hit."""
        return self.triangle >= 0


class AllHits(NamedTuple):
    """Every hit of every ray, flat and sorted by ray, then t: ``ray`` (h,) int64 (the ray's
    index), ``t`` (h,), ``triangle`` (h,) int64."""

    ray: np.ndarray
    t: np.ndarray
    triangle: np.ndarray


class Closest(NamedTuple):
    """The nearest point of the mesh to each query point: ``point`` (k, 3), ``distance`` (k,),
    ``triangle`` (k,) int64 (equal distances: the smaller index), ``barycentric`` (k, 3), the
    weights of the triangle's vertices at ``point``. For a mesh without triangles: NaN, inf,
    -1 and NaN."""

    point: np.ndarray
    distance: np.ndarray
    triangle: np.ndarray
    barycentric: np.ndarray


def _rows(array, dtype, name: str) -> np.ndarray:
    """array as C-contiguous (r, 3) of dtype, a single (3,) row as (1, 3); the array itself when
    it already is one (no copy)."""
    rows = np.asarray(array)
    if rows.dtype.kind not in "fiu" or rows.dtype == np.float16:
        raise ValueError(f"{name} must hold real numbers, got dtype {rows.dtype}")
    if rows.shape == (3,):
        rows = rows.reshape(1, 3)
    if rows.ndim != 2 or rows.shape[1] != 3:
        raise ValueError(f"{name} must have shape (n, 3) or (3,), got {rows.shape}")
    rows = np.ascontiguousarray(rows, dtype=dtype)
    # The whole array at once; the rows only to name a bad one (numpy's reduction along
    # axis=1 of an (n, 3) array is about 30 times slower than over the flat array).
    if not np.isfinite(rows).all():
        bad = int(np.flatnonzero(~np.isfinite(rows).all(axis=1))[0])
        raise ValueError(f"{name}[{bad}] is not finite: {rows[bad].tolist()}")
    return rows


def _bounds(value, dtype, name: str) -> np.ndarray:
    """A scalar or (k,) bound as a C-contiguous 1-d array of dtype (length 1 for a scalar)."""
    values = np.ascontiguousarray(np.atleast_1d(np.asarray(value, dtype=dtype)))
    if values.ndim != 1:
        raise ValueError(f"{name} must be a number or a 1-d array, got shape {values.shape}")
    if np.isnan(values).any():
        raise ValueError(f"{name} contains NaN")
    return values


def _batch_size(lengths: dict) -> int:
    """The common length of broadcast arguments (each of length k or 1), as numpy broadcasts."""
    sizes = {length for length in lengths.values() if length != 1}
    if len(sizes) > 1:
        described = ", ".join(f"{name} {length}" for name, length in lengths.items())
        raise ValueError(f"the ray arguments have lengths {described}: each must be the same or 1")
    return sizes.pop() if sizes else 1


def _kernel(name: str):
    if name not in KERNELS:
        raise ValueError(f"unknown kernel {name!r}; the kernels are {', '.join(KERNELS)}")
    return _raykit.Kernel[name]


_METHODS = ("parity", "winding")


def _method(name: str):
    if name not in _METHODS:
        raise ValueError(f"unknown method {name!r}; the methods are {', '.join(_METHODS)}")
    return _raykit.Containment[name]


class Mesh:
    """A triangle mesh for ray queries.

    ``vertices``: (n, 3) float32 or float64 (a nested list is read as float64); ``faces``:
    (m, 3) of any integer dtype, each row three indices into vertices (winding is free: no
    culling). Raises ValueError for a wrong shape or dtype, a NaN or infinite vertex, or an
    index that is negative or not below n. Degenerate (zero-area) triangles are kept and never
    hit. The arrays are copied (``vertices`` and ``faces`` return read-only copies)."""

    def __init__(self, vertices, faces):
        if not isinstance(vertices, np.ndarray):
            vertices = np.asarray(vertices, dtype=np.float64)
        if vertices.dtype not in _CORE:
            raise ValueError(f"vertices must be float32 or float64, got dtype {vertices.dtype}")
        vertices = _rows(vertices, vertices.dtype, "vertices")
        faces = np.asarray(faces)
        if faces.size == 0 and faces.dtype.kind == "f":  # an empty list
            faces = faces.astype(np.int64)
        if faces.dtype.kind not in "iu":
            raise ValueError(f"faces must be an integer array, got dtype {faces.dtype}")
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"faces must have shape (m, 3), got {faces.shape}")
        if faces.size:
            low, high = faces.min(), faces.max()
            if low < 0:
                row = int(np.flatnonzero((faces < 0).any(axis=1))[0])
                raise ValueError(f"faces[{row}] has a negative index: {faces[row].tolist()}")
            if high >= len(vertices):
                row = int(np.flatnonzero((faces >= len(vertices)).any(axis=1))[0])
                raise ValueError(f"faces[{row}] = {faces[row].tolist()} indexes beyond the "
                                 f"{len(vertices)} vertices")
        self._vertices = vertices.copy()
        self._faces = np.ascontiguousarray(faces, dtype=np.uint32).copy()
        self._vertices.flags.writeable = False
        self._faces.flags.writeable = False
        mesh_type, self._rays_type, _ = _CORE[vertices.dtype]
        self._core = mesh_type(self._vertices, self._faces)
        self._odd_edges = None

    @property
    def vertices(self) -> np.ndarray:
        """(n, 3), the mesh's dtype, read-only."""
        return self._vertices

    @property
    def faces(self) -> np.ndarray:
        """(m, 3) uint32, read-only."""
        return self._faces

    @property
    def dtype(self) -> np.dtype:
        """float32 or float64: the scalar type of the scene and of every query."""
        return self._vertices.dtype

    @property
    def is_closed(self) -> bool:
        """Every edge is shared by an even number of triangles (vertices compared by
        coordinates, triangles with a repeated vertex ignored): the condition under which
        ``contains(method="parity")`` applies."""
        return self._odd_edge_count() == 0

    def _odd_edge_count(self) -> int:
        if self._odd_edges is None:
            self._odd_edges = self._core.odd_edge_count()
        return self._odd_edges

    def __repr__(self) -> str:
        return f"raykit.Mesh({len(self._vertices)} vertices, {len(self._faces)} triangles, {self.dtype})"

    def _rays(self, origins, directions, tmin, tmax):
        origins = _rows(origins, self.dtype, "origins")
        directions = _rows(directions, self.dtype, "directions")
        # three column comparisons: a row reduction (any(axis=1)) costs about 5 times more
        zero = (directions[:, 0] == 0) & (directions[:, 1] == 0) & (directions[:, 2] == 0)
        if zero.any():
            raise ValueError(f"directions[{int(np.flatnonzero(zero)[0])}] is zero")
        tmin = _bounds(tmin, self.dtype, "tmin")
        tmax = _bounds(tmax, self.dtype, "tmax")
        count = _batch_size({"origins": len(origins), "directions": len(directions),
                             "tmin": len(tmin), "tmax": len(tmax)})
        empty = np.broadcast_to(tmin, count) > np.broadcast_to(tmax, count)
        if empty.any():
            raise ValueError(f"tmin > tmax for ray {int(np.flatnonzero(empty)[0])}")
        return self._rays_type(origins, directions, tmin, tmax)

    def intersect(self, origins, directions, kernel: str = "exact", tmin=0.0, tmax=np.inf) -> Hits:
        """The closest hit of each ray origins[i] + t directions[i], tmin <= t <= tmax (t in
        units of the direction, which is not normalised). origins and directions are (k, 3) or
        a single (3,) row broadcast to every ray; tmin and tmax numbers or (k,) arrays. Equal t:
        the smaller triangle index. Raises ValueError for NaN or infinite components, a zero
        direction, a NaN bound or tmin > tmax."""
        rays = self._rays(origins, directions, tmin, tmax)
        t = np.empty(rays.count, self.dtype)
        triangle = np.empty(rays.count, np.int64)
        barycentric = np.empty((rays.count, 3), self.dtype)
        self._core.intersect(rays, _kernel(kernel), t, triangle, barycentric)
        return Hits(t, triangle, barycentric)

    def occluded(self, origins, directions, kernel: str = "exact", tmin=0.0, tmax=np.inf) -> np.ndarray:
        """(k,) bool: whether each ray hits anything in [tmin, tmax] (same arguments as
        ``intersect``; always ``intersect(...).hit`` for the same arguments)."""
        rays = self._rays(origins, directions, tmin, tmax)
        out = np.empty(rays.count, bool)
        self._core.occluded(rays, _kernel(kernel), out)
        return out

    def all_hits(self, origins, directions, kernel: str = "exact_half_open", tmin=0.0,
                 tmax=np.inf) -> AllHits:
        """Every hit of every ray in [tmin, tmax], flat, sorted by ray then t (equal t: by
        triangle). With the default exact_half_open each crossing of a closed surface is
        reported exactly once, through edges and vertices too; with exact a ray through a
        shared edge reports both triangles."""
        rays = self._rays(origins, directions, tmin, tmax)
        ray, t, triangle = self._core.all_hits(rays, _kernel(kernel))
        return AllHits(ray, t, triangle)

    def on_surface(self, points) -> np.ndarray:
        """(k,) bool: whether each point lies exactly on a triangle (edges and vertices
        included), in the mesh's dtype."""
        points = _rows(points, self.dtype, "points")
        out = np.empty(len(points), bool)
        self._core.on_surface(points, out)
        return out

    def closest_points(self, points) -> Closest:
        """The nearest point of the mesh's surface to each point (k, 3), in the mesh's dtype:
        ``Closest(point, distance, triangle, barycentric)``, computed by raykit's point–triangle
        routine over the triangles Embree's point query proposes (the answer of a loop over
        every triangle; the distance's accuracy is the routine's, README "Point queries")."""
        points = _rows(points, self.dtype, "points")
        count = len(points)
        point = np.empty((count, 3), self.dtype)
        distance = np.empty(count, self.dtype)
        triangle = np.empty(count, np.int64)
        barycentric = np.empty((count, 3), self.dtype)
        self._core.closest_points(points, point, distance, triangle, barycentric)
        return Closest(point, distance, triangle, barycentric)

    def contains(self, points, method: str = "parity") -> np.ndarray:
        """(k,) bool: whether each point is inside the mesh. A point on the surface
        (``on_surface``) is inside with both methods.

        - ``"parity"`` (default): exact, for a closed mesh (``is_closed``): the parity of the
          exact_half_open crossings of the ray from the point in direction (3, 5, 7), exact for
          any direction, whatever edges or vertices the ray meets. Raises ValueError when the
          mesh is not closed: inside is undefined then (use ``method="winding"``).
        - ``"winding"``: any mesh (open, with holes, overlapping, a soup): inside iff the
          generalized winding number (``winding_number``) has \|w\| >= 1/2, certified by its
          error bound; where the bound cannot decide, a closed mesh answers by parity and an open
          one by the exact sum (README "Point queries")."""
        core_method = _method(method)
        if method == "parity" and not self.is_closed:
            raise ValueError(f"contains needs a closed mesh: {self._odd_edge_count()} edges are shared "
                             "by an odd number of triangles; use method=\"winding\" for open meshes")
        points = _rows(points, self.dtype, "points")
        out = np.empty(len(points), bool)
        self._core.contains(points, core_method, out)
        return out

    def winding_number(self, points) -> np.ndarray:
        """(k,) the generalized winding number of each point, in the mesh's dtype (Jacobson,
        Kavan and Sorkine-Hornung 2013): the solid angle the triangles subtend at the point over
        4 pi, signed by their winding; 1 inside a closed outward mesh, 0 outside, -1 inside an
        inward one, fractional for open meshes. Accurate to 1e-6 plus a rounding bound that is
        tiny except next to an edge (README "Point queries")."""
        points = _rows(points, self.dtype, "points")
        out = np.empty(len(points), self.dtype)
        self._core.winding_number(points, out)
        return out

    def signed_distance(self, points, method: str = "parity") -> np.ndarray:
        """(k,) the distance to the surface (``closest_points``), negative inside
        (``contains(points, method)``), 0 on the surface; inf for a mesh without triangles.
        ``method`` as for ``contains`` (parity raises ValueError on an open mesh)."""
        core_method = _method(method)
        if method == "parity" and not self.is_closed:
            raise ValueError(f"signed_distance needs a closed mesh: {self._odd_edge_count()} edges are "
                             "shared by an odd number of triangles; use method=\"winding\" for open meshes")
        points = _rows(points, self.dtype, "points")
        out = np.empty(len(points), self.dtype)
        self._core.signed_distance(points, core_method, out)
        return out


def load(path, dtype=np.float64) -> Mesh:
    """A mesh file (OBJ, OFF, PLY, STL, OM; the format from the extension) through raykit's
    loader (OpenMesh, checked by raykit's own readers): polygons are triangulated, shared
    vertices stay shared. dtype float64 (default) or float32 (the file's values rounded to
    double, then to float). Raises FileNotFoundError for a missing file and ValueError, naming
    the file and the problem, for anything it cannot read."""
    dtype = np.dtype(dtype)
    if dtype not in _CORE:
        raise ValueError(f"dtype must be float32 or float64, got {dtype}")
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(2, "no such mesh file", path)
    vertices, faces = _CORE[dtype][2](path)
    return Mesh(vertices, faces)
