"""intersect, occluded, all_hits, contains, closest_points, winding_number, signed_distance against
a direct numpy reference, every kernel, float32 and float64; broadcasting, bounds, zero-copy
views, threads."""

import threading
import time

import numpy as np
import pytest

import raykit
from conftest import cube, icosphere


def reference_hits(vertices, faces, origins, directions):
    """Every ray against every triangle in float64 (Möller–Trumbore without culling): t and
    the barycentrics (k, m), t = inf where the ray misses, and each ray's smallest distance of a
    hit from a triangle edge in barycentric terms (to skip rays too close to call)."""
    v = vertices.astype(np.float64)
    a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
    e1, e2 = b - a, c - a
    o, d = origins.astype(np.float64)[:, None, :], directions.astype(np.float64)[:, None, :]
    p = np.cross(d, e2)
    det = np.einsum("kmi,mi->km", p, e1)
    s = o - a
    u = np.einsum("kmi,kmi->km", s, p) / det
    q = np.cross(s, e1)
    w = np.einsum("kmi,kmi->km", d, q) / det
    t = np.einsum("kmi,mi->km", q, e2) / det
    margin = np.minimum(np.minimum(u, w), 1 - u - w)
    hit = (margin >= 0) & (t >= 0) & np.isfinite(t)
    return np.where(hit, t, np.inf), np.stack([1 - u - w, u, w], axis=-1), np.where(hit, margin, np.inf)


def random_rays(rng, count, dtype):
    """Rays from a sphere of radius 3 aimed at random points of [-1, 1]^3."""
    origins = rng.normal(size=(count, 3))
    origins *= 3 / np.linalg.norm(origins, axis=1)[:, None]
    directions = rng.uniform(-1, 1, (count, 3)) - origins
    return origins.astype(dtype), directions.astype(dtype)


@pytest.fixture
def sphere(dtype):
    return raykit.Mesh(*icosphere(2, dtype))


def test_intersect_matches_the_numpy_reference(sphere, dtype, kernel):
    rng = np.random.default_rng(1)
    origins, directions = random_rays(rng, 2000, dtype)
    t_all, barycentric_all, margin_all = reference_hits(sphere.vertices, sphere.faces, origins, directions)
    nearest = np.argmin(t_all, axis=1)
    rows = np.arange(len(origins))
    expected_t = t_all[rows, nearest]
    expected_hit = np.isfinite(expected_t)
    # Rays whose hit lies within 1e-4 (barycentric) of an edge could go either way in float32.
    clear = np.where(expected_hit, margin_all[rows, nearest] > 1e-4, True)
    assert clear.sum() > 1900 and expected_hit.sum() > 500

    hits = sphere.intersect(origins, directions, kernel=kernel)
    assert hits.t.dtype == dtype and hits.triangle.dtype == np.int64 and hits.barycentric.shape == (2000, 3)
    assert np.array_equal(hits.hit[clear], expected_hit[clear])
    both = clear & expected_hit
    assert np.array_equal(hits.triangle[both], nearest[both])
    # embree_native decides in float even for a double mesh (raykit/scene.hpp).
    tolerance = 1e-5 if dtype == np.float32 or kernel == "embree_native" else 1e-12
    np.testing.assert_allclose(hits.t[both], expected_t[both], rtol=tolerance)
    np.testing.assert_allclose(hits.barycentric[both], barycentric_all[rows, nearest][both], atol=10 * tolerance)
    assert np.all(np.isinf(hits.t[~hits.hit])) and np.all(np.isnan(hits.barycentric[~hits.hit]))
    assert np.array_equal(sphere.occluded(origins, directions, kernel=kernel), hits.hit)


def test_bounds_limit_the_hits(dtype, kernel):
    mesh = raykit.Mesh(*cube(dtype=dtype))
    origins = np.array([[-1, 1, 1], [-1, 2, 3], [-1, 3, 3]], dtype)
    direction = np.array([1, 0, 0], dtype)  # broadcast: enters at t = 1, leaves at t = 5
    # embree_native's t is Embree's float t mapped back to the ray: close, not always exact.
    same = np.array_equal if kernel != "embree_native" else lambda a, b: np.allclose(a, b, rtol=1e-6)
    assert same(mesh.intersect(origins, direction, kernel=kernel).t, [1, 1, 1])
    assert same(mesh.intersect(origins, direction, kernel=kernel, tmin=2).t, [5, 5, 5])
    hits = mesh.intersect(origins, direction, kernel=kernel, tmin=np.array([0, 2, 6]), tmax=np.array([0.5, 9, 9]))
    assert np.array_equal(hits.triangle >= 0, [False, True, False]) and same(hits.t[1:2], [5])
    assert np.array_equal(mesh.occluded(origins, direction, kernel=kernel, tmax=np.array([1, 0.99, 5])),
                          [True, False, True])


def test_broadcast_origin_or_direction_equals_the_tiled_batch(sphere, dtype):
    rng = np.random.default_rng(2)
    directions = rng.normal(size=(100, 3)).astype(dtype)
    origin = np.array([0.1, 0.2, 0.3], dtype)
    single = sphere.intersect(origin, directions)
    tiled = sphere.intersect(np.tile(origin, (100, 1)), directions)
    assert np.array_equal(single.t, tiled.t) and np.array_equal(single.triangle, tiled.triangle)
    assert single.hit.all()  # from inside the sphere every ray leaves it
    origins = rng.normal(size=(100, 3)).astype(dtype) * 3
    assert np.array_equal(sphere.occluded(origins, directions[0]), sphere.occluded(origins, np.tile(directions[0], (100, 1))))
    empty = sphere.intersect(np.zeros((0, 3), dtype), origin)
    assert empty.t.shape == (0,) and sphere.all_hits(np.zeros((0, 3)), origin).ray.shape == (0,)


def test_all_hits_are_every_crossing_sorted_by_ray_then_t(sphere, dtype):
    rng = np.random.default_rng(3)
    origins, directions = random_rays(rng, 500, dtype)
    t_all, _, margin_all = reference_hits(sphere.vertices, sphere.faces, origins, directions)
    clear = np.all(np.isinf(margin_all) | (margin_all > 1e-4), axis=1)
    hits = sphere.all_hits(origins, directions)
    assert np.all(np.diff(hits.ray) >= 0)
    same_ray = np.diff(hits.ray) == 0
    assert np.all(np.diff(hits.t)[same_ray] >= 0)
    for ray in np.flatnonzero(clear):
        mine = hits.ray == ray
        expected = np.flatnonzero(np.isfinite(t_all[ray]))
        expected = expected[np.argsort(t_all[ray, expected])]
        assert np.array_equal(hits.triangle[mine], expected), ray
        np.testing.assert_allclose(hits.t[mine], t_all[ray, expected], rtol=1e-5)
    # From outside a closed surface every ray crosses it an even number of times.
    assert np.all(np.bincount(hits.ray, minlength=500) % 2 == 0)


def reference_closest(vertices, faces, points):
    """Every point against every triangle in float64, minimised over a barycentric grid of
    each triangle (231 points): an upper bound of the distance to the mesh (k,), within the
    grid's resolution of it, independent of raykit's routine."""
    v = vertices.astype(np.float64)
    a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
    steps = np.linspace(0, 1, 21)
    u, w = np.meshgrid(steps, steps)
    keep = u + w <= 1
    u, w = u[keep], w[keep]
    # (m, g, 3): grid points of every triangle
    grid = a[:, None, :] + u[None, :, None] * (b - a)[:, None, :] + w[None, :, None] * (c - a)[:, None, :]
    best = np.full(len(points), np.inf)
    for start in range(0, len(points), 16):
        chunk = points[start:start + 16].astype(np.float64)
        gaps = np.linalg.norm(grid[None, :, :, :] - chunk[:, None, None, :], axis=-1)
        best[start:start + 16] = gaps.min(axis=(1, 2))
    return best


def test_closest_points_match_the_numpy_reference(sphere, dtype):
    rng = np.random.default_rng(3)
    points = rng.uniform(-2, 2, (300, 3)).astype(dtype)
    points[:20] = sphere.vertices[:20]  # on the surface: distance 0
    closest = sphere.closest_points(points)
    assert closest.point.shape == (300, 3) and closest.point.dtype == dtype
    assert closest.distance.dtype == dtype and closest.triangle.dtype == np.int64
    assert (closest.distance[:20] == 0).all()
    # the point is at the distance given, on the triangle named, with those barycentrics
    np.testing.assert_allclose(np.linalg.norm(closest.point.astype(np.float64) - points, axis=1), closest.distance,
                               rtol=1e-5, atol=1e-6)
    corners = sphere.vertices[sphere.faces[closest.triangle]].astype(np.float64)  # (k, 3, 3)
    np.testing.assert_allclose(np.einsum("ki,kij->kj", closest.barycentric.astype(np.float64), corners), closest.point,
                               rtol=1e-5, atol=1e-6)
    assert (closest.barycentric >= 0).all()
    np.testing.assert_allclose(closest.barycentric.sum(axis=1), 1, rtol=1e-5)
    # no triangle is nearer than the distance returned (the grid's points are on triangles) and
    # the grid's best is within its resolution of it
    grid_best = reference_closest(sphere.vertices, sphere.faces, points)
    assert (closest.distance <= grid_best * (1 + 1e-5) + 1e-6).all()
    assert (grid_best - closest.distance < 0.02).all()


def test_closest_points_validation(dtype):
    mesh = raykit.Mesh(*cube(dtype=dtype))
    with pytest.raises(ValueError, match="points"):
        mesh.closest_points(np.array([[np.nan, 0, 0]], dtype))
    with pytest.raises(ValueError, match="shape"):
        mesh.closest_points(np.zeros((2, 2), dtype))
    assert mesh.closest_points(np.zeros((0, 3), dtype)).distance.shape == (0,)
    one = mesh.closest_points(np.array([1.0, 2.0, 10.0]))
    assert one.distance[0] == 6 and one.point[0].tolist() == [1, 2, 4]  # the cube is [0, 4]^3


def test_contains_and_on_surface_match_the_sphere(dtype):
    mesh = raykit.Mesh(*icosphere(3, dtype))
    rng = np.random.default_rng(4)
    points = rng.uniform(-1.2, 1.2, (5000, 3)).astype(dtype)
    radius = np.linalg.norm(points.astype(np.float64), axis=1)
    clear = np.abs(radius - 1) > 0.02  # the icosphere lies between radius 0.98 and 1
    inside = mesh.contains(points)
    assert np.array_equal(inside[clear], radius[clear] < 1)
    assert not mesh.on_surface(points).any()
    assert mesh.on_surface(mesh.vertices).all() and mesh.contains(mesh.vertices).all()


def numpy_winding_numbers(vertices, faces, points):
    """The generalized winding number by Van Oosterom and Strackee's formula in float64 numpy,
    summed over every triangle: a reference independent of raykit's tree."""
    v = vertices.astype(np.float64)
    a = v[faces[:, 0]][None, :, :] - points[:, None, :]
    b = v[faces[:, 1]][None, :, :] - points[:, None, :]
    c = v[faces[:, 2]][None, :, :] - points[:, None, :]
    la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
    det = np.einsum("kmi,kmi->km", a, np.cross(b, c))
    dot = lambda x, y: np.einsum("kmi,kmi->km", x, y)  # noqa: E731
    denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
    return (2 * np.arctan2(det, denominator)).sum(axis=1) / (4 * np.pi)


def test_winding_number_matches_the_numpy_sum(dtype):
    mesh = raykit.Mesh(*icosphere(3, dtype))
    open_mesh = raykit.Mesh(mesh.vertices, mesh.faces[::2])  # every other triangle: open
    rng = np.random.default_rng(5)
    points = rng.uniform(-1.5, 1.5, (400, 3)).astype(dtype)
    for subject in (mesh, open_mesh):
        expected = numpy_winding_numbers(subject.vertices, subject.faces, points.astype(np.float64))
        w = subject.winding_number(points)
        assert w.dtype == dtype
        np.testing.assert_allclose(w, expected, atol=2e-6 if dtype == np.float64 else 1e-5)
    radius = np.linalg.norm(points.astype(np.float64), axis=1)
    clear = np.abs(radius - 1) > 0.02
    np.testing.assert_allclose(mesh.winding_number(points)[clear], (radius[clear] < 1).astype(float), atol=1e-6)
    # wound inward: -1 inside, and still inside for contains(method="winding")
    inward = raykit.Mesh(mesh.vertices, mesh.faces[:, ::-1])
    np.testing.assert_allclose(inward.winding_number(points)[clear], -(radius[clear] < 1).astype(float), atol=1e-6)
    assert np.array_equal(inward.contains(points, method="winding"), mesh.contains(points))


def test_contains_by_winding_equals_parity_on_a_closed_mesh(dtype):
    mesh = raykit.Mesh(*icosphere(3, dtype))
    rng = np.random.default_rng(6)
    points = np.concatenate([rng.uniform(-1.2, 1.2, (3000, 3)),
                             mesh.vertices.astype(np.float64) * rng.uniform(0.999, 1.001, (len(mesh.vertices), 1)),
                             mesh.vertices]).astype(dtype)
    assert np.array_equal(mesh.contains(points, method="winding"), mesh.contains(points, method="parity"))


def test_signed_distance_is_the_closest_distance_signed_by_contains(dtype):
    mesh = raykit.Mesh(*icosphere(2, dtype))
    rng = np.random.default_rng(7)
    points = rng.uniform(-1.5, 1.5, (500, 3)).astype(dtype)
    points[:10] = mesh.vertices[:10]
    distance = mesh.closest_points(points).distance
    inside = mesh.contains(points)
    for method in ("parity", "winding"):
        signed = mesh.signed_distance(points, method=method)
        assert signed.dtype == dtype
        assert np.array_equal(np.abs(signed), distance)
        assert np.array_equal(signed < 0, inside & (distance > 0))
        assert (signed[:10] == 0).all()
    empty = raykit.Mesh(np.zeros((0, 3), dtype), np.zeros((0, 3), np.int64))
    assert np.isinf(empty.signed_distance(points[:3], method="winding")).all()
    assert (empty.winding_number(points[:3]) == 0).all()


def test_contiguous_inputs_of_the_right_dtype_are_not_copied(dtype):
    rows = np.ones((10, 3), dtype)
    assert raykit._rows(rows, dtype, "origins") is rows
    single = raykit._rows(rows[0], dtype, "origins")
    assert single.base is rows or np.shares_memory(single, rows)
    other = np.float64 if dtype == np.float32 else np.float32
    assert raykit._rows(rows.astype(other), dtype, "origins") is not rows
    strided = np.ones((10, 6), dtype)[:, ::2]
    assert raykit._rows(strided, dtype, "origins").flags.c_contiguous


def test_strided_and_other_dtype_inputs_give_the_same_answers(sphere, dtype):
    rng = np.random.default_rng(5)
    origins, directions = random_rays(rng, 300, dtype)
    expected = sphere.intersect(origins, directions)
    padded = np.zeros((300, 6), dtype)
    padded[:, ::2] = origins
    strided = sphere.intersect(padded[:, ::2], np.asfortranarray(directions))
    assert np.array_equal(strided.t, expected.t) and np.array_equal(strided.triangle, expected.triangle)
    as_lists = sphere.intersect(origins.tolist(), directions.tolist())
    assert np.array_equal(as_lists.triangle, expected.triangle)


def test_concurrent_queries_from_threads_agree():
    mesh = raykit.Mesh(*icosphere(3))
    rng = np.random.default_rng(6)
    origins, directions = random_rays(rng, 20000, np.float64)
    results = {}

    def run(name, kernel):
        results[name] = mesh.intersect(origins, directions, kernel=kernel).triangle

    threads = [threading.Thread(target=run, args=(i, kernel)) for i, kernel in enumerate(raykit.KERNELS * 2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    expected = mesh.intersect(origins, directions, kernel="exact").triangle
    for name in (2, 3, 7, 8):  # the exact kernels, each run twice at once
        assert np.array_equal(results[name], expected)


def test_batches_release_the_gil():
    mesh = raykit.Mesh(*icosphere(4))
    origins, directions = random_rays(np.random.default_rng(8), 400000, np.float64)
    rays = mesh._rays(origins, directions, 0.0, np.inf)
    worker = threading.Thread(target=mesh._core.all_hits, args=(rays, raykit._raykit.Kernel.exact_half_open))
    # With the GIL held through the batch this loop would stall for the whole batch.
    start = previous = time.perf_counter()
    longest_stall = 0.0
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest_stall, previous = max(longest_stall, now - previous), now
    worker.join()
    duration = time.perf_counter() - start
    assert duration > 0.2 and longest_stall < duration / 4, (longest_stall, duration)
