"""The exact arbiter of the trimesh cross-check: CGAL's exact answers through raykit._oracle
(lib/oracle), never raykit's own routines. The candidate triangles of a ray are those whose
bounding box, padded by 1e-9 of the mesh's extent, meets the ray (a float64 slab test in numpy:
the padding is far beyond its rounding, so no triangle the ray meets is left out)."""

import os

import numpy as np
import pytest


def oracle_module():
    """raykit._oracle, or a loud skip when the package was built without it (a failure when
    RAYKIT_PYTHON_CROSSCHECK_REQUIRED=1, as tools/python-test.sh sets)."""
    try:
        from raykit import _oracle
    except ImportError:
        message = ("*** raykit._oracle is missing: install with RAYKIT_PYTHON_ORACLE=ON "
                   "(tools/python-test.sh does) to arbitrate the cross-check ***")
        if os.environ.get("RAYKIT_PYTHON_CROSSCHECK_REQUIRED") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return _oracle


class Arbiter:
    def __init__(self, vertices, faces):
        self.oracle = oracle_module()
        self.vertices = np.ascontiguousarray(vertices)
        self.faces = np.ascontiguousarray(faces, dtype=np.uint32)
        corners = self.vertices.astype(np.float64)[self.faces.astype(np.int64)]
        pad = 1e-9 * float(np.ptp(corners.reshape(-1, 3), axis=0).max())
        self.low, self.high = corners.min(axis=1) - pad, corners.max(axis=1) + pad

    def candidates(self, origin, direction, tmin=0.0, tmax=np.inf):
        o, d = np.asarray(origin, np.float64), np.asarray(direction, np.float64)
        with np.errstate(divide="ignore", invalid="ignore"):
            t1, t2 = (self.low - o) / d, (self.high - o) / d
        parallel = d == 0
        inside_slab = (self.low <= o) & (o <= self.high)
        near = np.where(parallel, np.where(inside_slab, -np.inf, np.inf), np.minimum(t1, t2)).max(axis=1)
        far = np.where(parallel, np.where(inside_slab, np.inf, -np.inf), np.maximum(t1, t2)).min(axis=1)
        keep = (near <= far) & (far >= tmin) & (near <= tmax)
        return np.flatnonzero(keep).astype(np.uint32)

    def _ray(self, origin, direction):
        scalar = self.vertices.dtype.type
        return tuple(scalar(x) for x in origin), tuple(scalar(x) for x in direction)

    def first_hits(self, origin, direction):
        """(the set of triangles at the exact smallest t, that t rounded; inf for a miss)."""
        o, d = self._ray(origin, direction)
        triangles, t = self.oracle.first_hits(self.vertices, self.faces, self.candidates(o, d), o, d,
                                              self.vertices.dtype.type(0), self.vertices.dtype.type(np.inf))
        return set(triangles.tolist()), t

    def hit_t(self, origin, direction, triangle):
        """The exact t of one triangle's first point, rounded; inf when the ray misses it."""
        o, d = self._ray(origin, direction)
        return self.oracle.first_hits(self.vertices, self.faces, np.array([triangle], np.uint32), o, d,
                                      self.vertices.dtype.type(0), self.vertices.dtype.type(np.inf))[1]

    def side(self, point, rng):
        """"inside", "outside" or "surface", exactly: the parity of the interior crossings of a
        ray from the point, in random directions until one meets no edge, vertex or plane."""
        for _ in range(100):
            o, d = self._ray(point, rng.normal(size=3))
            count, degenerate, on_surface = self.oracle.crossings(self.vertices, self.faces,
                                                                  self.candidates(o, d), o, d)
            if on_surface:
                return "surface"
            if not degenerate:
                return "inside" if count % 2 else "outside"
        raise AssertionError(f"no ray from {point} in general position")
