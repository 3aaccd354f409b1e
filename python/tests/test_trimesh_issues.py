"""The ray-casting failures reported against trimesh (and Embree underneath it), reproduced as
tests raykit passes: rays slipping between triangles (trimesh #1766), hits on shared edges and
vertices counted once, twice or n times (trimesh #2317, Embree #188), wrong `contains`
(trimesh #242), intersects_any disagreeing with intersects_id (trimesh #1496)."""

import numpy as np
import pytest

import raykit
from conftest import WATERTIGHT_KERNELS, cube, icosphere, octahedron

# trimesh's contains_points casts along this direction (trimesh/ray/ray_util.py).
TRIMESH_CONTAINS_DIRECTION = np.array([0.4395064455, 0.617598629942, 0.652231566745])


def two_triangles(dtype):
    """A skew quad split along its diagonal a-c: the triangles (a, b, c) and (a, c, d) share
    the edge a-c, whose points are not representable, as in a real mesh."""
    a, b, c, d = [0.1, 0.2, 0.3], [1.7, 0.1, 0.9], [1.9, 1.3, 0.2], [0.3, 1.1, 1.1]
    return np.array([a, b, c, d], dtype), np.array([[0, 1, 2], [0, 2, 3]])


@pytest.mark.parametrize("kernel", WATERTIGHT_KERNELS)
def test_1766_no_ray_passes_between_triangles_sharing_an_edge(dtype, kernel):
    vertices, faces = two_triangles(dtype)
    mesh = raykit.Mesh(vertices, faces)
    a, c = vertices[0].astype(np.float64), vertices[2].astype(np.float64)
    s = np.linspace(0.01, 0.99, 4001)[:, None]
    targets = (a + s * (c - a)).astype(dtype)  # the diagonal's points, rounded to dtype
    origins = (targets + np.array([0.3, -0.2, 2.0])).astype(dtype)
    directions = np.array([-0.3, 0.2, -2.0], dtype)
    hits = mesh.intersect(origins, directions, kernel=kernel)
    assert hits.hit.all(), f"{np.count_nonzero(~hits.hit)} rays slipped through the shared edge"
    if kernel == "exact_half_open":
        counts = np.bincount(mesh.all_hits(origins, directions).ray, minlength=len(origins))
        assert np.all(counts == 1)


def test_2317_a_crossing_through_a_shared_vertex_or_edge_counts_once(dtype):
    mesh = raykit.Mesh(*octahedron(dtype))
    origins = np.array([[0, 0, 2],             # through the vertices (0, 0, 1) and (0, 0, -1)
                        [2, 2, 0],             # through the edge midpoints (.5, .5, 0), (-.5, -.5, 0)
                        [0.5, 0.5, 2],         # through the edge point (.5, 0, .5)... and out
                        [1, 0, 3]], dtype)     # through the vertex (1, 0, 0) only, tangentially
    directions = np.array([[0, 0, -1], [-1, -1, 0], [0, -0.5, -1.5], [0, 0, -1]], dtype)
    half_open = mesh.all_hits(origins, directions)
    assert np.array_equal(np.bincount(half_open.ray, minlength=4), [2, 2, 2, 0])
    assert np.array_equal(half_open.t[half_open.ray == 0], [1, 3])
    # The closed exact kernel reports every triangle at the point: the vertex (0, 0, 1) has 4.
    closed = mesh.all_hits(origins, directions, kernel="exact")
    assert np.count_nonzero((closed.ray == 0) & (closed.t == 1)) == 4
    assert np.count_nonzero(closed.ray == 1) == 4 and np.count_nonzero(closed.ray == 3) == 4


def test_embree_188_rays_through_the_vertices_of_a_closed_mesh_cross_it_twice(dtype):
    vertices, faces = icosphere(2, dtype)
    mesh = raykit.Mesh(vertices, faces)
    # From each vertex's double outward (exact in binary) through the vertex: in once, out once.
    origins = 2 * vertices
    directions = -vertices
    counts = np.bincount(mesh.all_hits(origins, directions).ray, minlength=len(vertices))
    assert np.all(counts == 2)
    exact = np.bincount(mesh.all_hits(origins, directions, kernel="exact").ray, minlength=len(vertices))
    assert np.all(exact >= 6)  # every triangle around the entry vertex (5 or 6) and more


def cube_points_aimed_at_vertices_and_edges(direction, size=4.0):
    """Points inside and outside the cube [0, size]^3 whose ray along direction (exact in
    float64 for raykit's (3, 5, 7); rounded for trimesh's direction) meets a vertex or an
    edge of the cube, and the exact answer for each."""
    vertices, _ = cube(size)
    edge_points = np.array([[size, size, 1.0], [0.0, size, 2.5], [size, 0.5, 0.0], [3.0, 0.0, size]])
    targets = np.concatenate([vertices, edge_points])
    points = np.concatenate([targets - s * direction for s in (1 / 8, 1 / 4, 1 / 2, 1, 3)]
                            + [targets + s * direction for s in (1 / 8, 1 / 2)])
    inside = np.all((points >= 0) & (points <= size), axis=1)
    return points, inside


@pytest.mark.parametrize("direction", [np.array([3.0, 5.0, 7.0]), TRIMESH_CONTAINS_DIRECTION,
                                       -TRIMESH_CONTAINS_DIRECTION, np.array([1.0, 1.0, 1.0])],
                         ids=["raykit-direction", "trimesh-direction", "trimesh-reversed", "diagonal"])
def test_242_contains_is_exact_where_rays_meet_vertices_and_edges(dtype, direction):
    mesh = raykit.Mesh(*cube(dtype=dtype))
    points, inside = cube_points_aimed_at_vertices_and_edges(direction)
    points = points.astype(dtype)
    inside = np.all((points >= 0) & (points <= 4), axis=1)  # decided on the rounded points
    assert inside.any() and not inside.all()
    assert np.array_equal(mesh.contains(points), inside)


def test_242_contains_near_and_on_the_surface(dtype):
    # The subnormal offsets also catch flush-to-zero: Embree leaves it set in TBB's threads,
    # where -tiny would read as 0, on the surface (lib/scene/src/gradual_underflow.hpp).
    mesh = raykit.Mesh(*cube(dtype=dtype))
    info = np.finfo(dtype)
    below, above = np.nextafter(dtype.type(4), dtype.type(0)), np.nextafter(dtype.type(4), dtype.type(5))
    tiny = info.smallest_subnormal
    values = np.array([-tiny, 0, tiny, 1, below, 4, above], dtype)
    grid = np.stack(np.meshgrid(values, values, values, indexing="ij"), axis=-1).reshape(-1, 3)
    on_boundary = np.any((grid == 0) | (grid == 4), axis=1)
    closed_inside = np.all((grid >= 0) & (grid <= 4), axis=1)
    surface = closed_inside & on_boundary
    assert np.array_equal(mesh.on_surface(grid), surface)
    assert np.array_equal(mesh.contains(grid), closed_inside)  # the surface counts as inside
    assert surface.sum() == 5 ** 3 - 3 ** 3 and (closed_inside & ~surface).sum() == 27


@pytest.mark.parametrize("kernel", raykit.KERNELS)
def test_1496_occluded_agrees_with_intersect_on_rays_through_vertices(dtype, kernel):
    vertices, faces = icosphere(2, dtype)
    mesh = raykit.Mesh(vertices, faces)
    rng = np.random.default_rng(7)
    # Rays aimed exactly at vertices and at edge midpoints (exact: halves), from many sides.
    edges = faces[:, [0, 1]]
    targets = np.concatenate([vertices, (vertices[edges[:, 0]] + vertices[edges[:, 1]]) / 2]).astype(dtype)
    origins = np.concatenate([2 * targets, targets + 4 * np.round(rng.normal(size=targets.shape))]).astype(dtype)
    directions = np.concatenate([targets, targets]) - origins
    keep = np.any(directions != 0, axis=1)
    origins, directions = origins[keep], directions[keep]
    hits = mesh.intersect(origins, directions, kernel=kernel)
    assert np.array_equal(mesh.occluded(origins, directions, kernel=kernel), hits.hit)
    if kernel in WATERTIGHT_KERNELS:
        assert hits.hit[: len(vertices)].all()  # the exact targets are on the surface
