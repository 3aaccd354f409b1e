"""raykit against trimesh on real meshes (the glmark2 bunny, CGAL's closed eight.off): every
disagreement of intersect and contains is arbitrated by the exact CGAL oracle (arbiter.py), and
raykit (exact kernel) must be right in all of them. Prints the table (shown with or without -s).

trimesh's paths: its numpy ray_triangle (float64 with tolerances, candidates from rtree) and, if
embreex is installed, its Embree path (ray_pyembree, float32). The numpy path takes about 40 ms
per ray on the bunny, so it sees a few hundred rays there."""

import numpy as np
import pytest

import raykit
from arbiter import Arbiter
from conftest import data_file, table_printer

trimesh = pytest.importorskip("trimesh", reason="*** trimesh is not installed (tools/python-test.sh installs it) ***")


def trimesh_paths():
    from trimesh.ray import ray_triangle
    paths = {"ray_triangle": ray_triangle.RayMeshIntersector}
    try:
        from trimesh.ray import ray_pyembree
        if ray_pyembree.RayMeshIntersector is not None:
            paths["embree"] = ray_pyembree.RayMeshIntersector
    except ImportError:
        pass
    return paths


MESHES = {  # name: (file, dtype, rays and points for the numpy path, for the Embree path)
    "bunny": (("glmark2", "bunny.obj"), np.float64, (150, 100), (3000, 3000)),
    "eight": (("cgal-demo", "eight.off"), np.float64, (3000, 2000), (6000, 3000)),
    "eight-f32": (("cgal-demo", "eight.off"), np.float32, (3000, 2000), (6000, 3000)),
}

ROWS = []


print_table = table_printer(ROWS, [
    "| mesh | query | trimesh path | cases | disagree | raykit right | trimesh right "
    "| trimesh wrong: missed / triangle not hit / farther triangle |",
    "|---|---|---|---:|---:|---:|---:|---:|"])


def hard_rays(mesh, rng, count):
    """A third each: random rays through the box, rays aimed at vertices, at edge points; from
    a sphere twice the box's size."""
    vertices = mesh.vertices.astype(np.float64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    centre, radius = (low + high) / 2, np.linalg.norm(high - low)
    third = count // 3
    edges = mesh.faces[rng.integers(0, len(mesh.faces), count - 2 * third)][:, :2].astype(np.int64)
    s = rng.uniform(0, 1, (len(edges), 1))
    targets = np.concatenate([rng.uniform(low, high, (third, 3)),
                              vertices[rng.integers(0, len(vertices), third)],
                              vertices[edges[:, 0]] + s * (vertices[edges[:, 1]] - vertices[edges[:, 0]])])
    origins = rng.normal(size=(count, 3))
    origins = centre + radius * origins / np.linalg.norm(origins, axis=1)[:, None]
    origins = origins.astype(mesh.dtype)
    return origins, (targets - origins).astype(mesh.dtype)


def hard_points(mesh, rng, count):
    """Half uniform in the box, half within 1e-7 of the extent of vertices and edge points."""
    vertices = mesh.vertices.astype(np.float64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    half = count // 2
    faces = mesh.faces[rng.integers(0, len(mesh.faces), count - half)].astype(np.int64)
    s = rng.uniform(0, 1, (len(faces), 1)) * rng.integers(0, 2, (len(faces), 1))  # vertex or edge
    near = vertices[faces[:, 0]] + s * (vertices[faces[:, 1]] - vertices[faces[:, 0]])
    near += rng.normal(size=near.shape) * 1e-7 * np.ptp(vertices, axis=0).max()
    return np.concatenate([rng.uniform(low, high, (half, 3)), near]).astype(mesh.dtype)


def trimesh_first_hits(intersector, origins, directions):
    triangles, rays = intersector.intersects_id(origins.astype(np.float64), directions.astype(np.float64),
                                                multiple_hits=False)
    first = np.full(len(origins), -1, np.int64)
    first[rays] = triangles
    return first


@pytest.fixture(scope="module", params=list(MESHES))
def subject(request):
    name = request.param
    path, dtype, _, _ = MESHES[name]
    mesh = raykit.load(data_file(*path), dtype=dtype)
    # trimesh gets the very same triangles (float32 vertices widened exactly), unprocessed.
    model = trimesh.Trimesh(mesh.vertices.astype(np.float64), mesh.faces.astype(np.int64), process=False)
    return name, mesh, model, Arbiter(mesh.vertices, mesh.faces)


def case(subject, path, query):
    """(mesh name, raykit mesh, trimesh's intersector of that path, arbiter, number of cases)."""
    name, mesh, model, arbiter = subject
    paths = trimesh_paths()
    if path not in paths:
        pytest.skip(f"*** trimesh's {path} path is not available (embreex not installed) ***")
    counts = MESHES[name][2 if path == "ray_triangle" else 3]
    return name, mesh, paths[path](model), arbiter, counts[0 if query == "intersect" else 1]


@pytest.mark.parametrize("path", ["ray_triangle", "embree"])
def test_intersect_disagreements_are_raykit_right(subject, path):
    name, mesh, intersector, arbiter, count = case(subject, path, "intersect")
    rng = np.random.default_rng(11)
    origins, directions = hard_rays(mesh, rng, count)
    hits = mesh.intersect(origins, directions, kernel="exact")
    theirs = trimesh_first_hits(intersector, origins, directions)
    disagree = np.flatnonzero(hits.triangle != theirs)
    raykit_right = trimesh_right = 0
    wrong, trimesh_wrong = [], [0, 0, 0]
    for ray in disagree:
        exact, t = arbiter.first_hits(origins[ray], directions[ray])
        mine_right = (hits.triangle[ray] in exact) if exact else hits.triangle[ray] == -1
        if (theirs[ray] in exact) if exact else theirs[ray] == -1:
            trimesh_right += 1
        elif theirs[ray] == -1:  # how trimesh is wrong: it missed, hit a triangle the ray misses, or a farther one
            trimesh_wrong[0] += 1
        else:
            trimesh_wrong[1 if arbiter.hit_t(origins[ray], directions[ray], theirs[ray]) == np.inf else 2] += 1
        if mine_right:
            raykit_right += 1
            if exact and abs(hits.t[ray] - t) > 2 * np.spacing(mesh.dtype.type(t)):
                wrong.append(("t off", int(ray), float(hits.t[ray]), float(t)))
        else:  # includes a triangle whose t rounds like the nearest one's but lies exactly farther
            wrong.append(("wrong", int(ray), int(hits.triangle[ray]), float(hits.t[ray]), sorted(exact), float(t)))
    ROWS.append((name, "intersect", path, count, len(disagree), raykit_right, trimesh_right,
                 " / ".join(map(str, trimesh_wrong))))
    assert not wrong, f"raykit wrong on: {wrong[:5]}"


@pytest.mark.parametrize("path", ["ray_triangle", "embree"])
def test_contains_disagreements_are_raykit_right(subject, path):
    name, mesh, intersector, arbiter, count = case(subject, path, "contains")
    rng = np.random.default_rng(12)
    points = hard_points(mesh, rng, count)
    mine = mesh.contains(points)
    theirs = intersector.contains_points(points.astype(np.float64))
    disagree = np.flatnonzero(mine != theirs)
    raykit_right = trimesh_right = 0
    wrong = []
    for point in disagree:
        side = arbiter.side(points[point], rng)
        truth = side != "outside"  # raykit's rule: the surface belongs to the solid
        raykit_right += mine[point] == truth
        trimesh_right += theirs[point] == truth and side != "surface"
        if mine[point] != truth:
            wrong.append((points[point].tolist(), side))
    ROWS.append((name, "contains", path, count, len(disagree), raykit_right, trimesh_right, ""))
    assert not wrong, f"raykit wrong on (point, exact side): {wrong[:5]}"
