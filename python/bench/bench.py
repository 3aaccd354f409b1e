"""raykit's Python queries against Open3D's RaycastingScene, libigl and trimesh on the same
inputs, in one run: rays per second of raykit.Mesh.intersect (every kernel, float32 and float64
meshes), points per second of raykit.Mesh.contains and raykit.Mesh.closest_points (against
Open3D's compute_closest_points and compute_distance), winding_number and
contains(method="winding") (against libigl's fast_winding_number and winding_number, on the
mesh and on the mesh with every hundredth triangle removed, with the share of points the first
pass certifies), signed_distance (against Open3D's compute_signed_distance and libigl's
signed_distance, the signs that differ from raykit's exact parity arbitrated by the CGAL oracle
of python/tests/arbiter.py), the memory of the point-query data, and the leak count of every
ray engine. A benchmark, not a test: it never fails on timing. Prints Markdown tables.

    python3 python/bench/bench.py [--mesh PATH] [--side N] [--points N] [--repeats N]
                                  [--leak-points N] [--leak-rays N] [--slow N] [--uniform N]

The inputs (seeded):
- camera rays: a pinhole camera 2.5 mesh diagonals away looking at the mesh's centre, one ray
  per pixel of a side x side image (the camera of tools/bench/scene's raykit-scene-bench);
- near-surface points: uniform points of the surface (area-weighted triangles) pushed along
  their triangle's normal by +-1e-3 of the box diagonal (contains, closest_points);
- uniform points: --uniform points drawn uniformly in the mesh's bounding box (closest_points);
- leak rays: from --leak-points points inside the closed mesh, rays aimed at mesh vertices and
  edge midpoints (half each, --leak-rays in all). Every such ray starts inside a closed surface,
  so it must hit it; a "leak" is a ray that misses the mesh entirely.

Every engine uses all cores (raykit: TBB; Open3D: nthreads=0). Each engine's first call, which
builds its structure, is timed apart as "build"; then every figure is the median of --repeats
calls after an untimed one, in wall-clock seconds and in the process's CPU seconds (all threads;
on a machine loaded by others, rates per CPU second move less). raykit gets the rays already in
the mesh's dtype (no conversion is timed). Ratios are to Open3D in the same run. "C++ batch" is
the extension's own call on the same rays, already checked, with reused outputs
(raykit.Mesh.intersect less its argument checks and output allocation), called in turn with
Mesh.intersect: the share of the Python layer is 1 - C++ batch / seconds. Open3D and trimesh
are optional: without them their rows say so and the rest still runs.
"""

import argparse
import os
import statistics
import time

import numpy as np

import raykit


def interleaved(functions, repeats, warm=True):
    """For each function: its result and the medians of repeats timed calls (wall-clock and
    process CPU seconds, the CPU time of every thread), the functions called in turn within each
    round so that a change of the machine's load falls on all of them alike; one untimed round
    first when warm (caches, lazily built structures)."""
    if warm:
        for function in functions:
            function()
    wall, cpu = [[] for _ in functions], [[] for _ in functions]
    results = [None] * len(functions)
    for _ in range(repeats):
        for index, function in enumerate(functions):
            start, start_cpu = time.perf_counter(), time.process_time()
            results[index] = function()
            wall[index].append(time.perf_counter() - start)
            cpu[index].append(time.process_time() - start_cpu)
    return [(result, statistics.median(w), statistics.median(c)) for result, w, c in zip(results, wall, cpu)]


def median_seconds(function, repeats, warm=True):
    """function's result, median wall-clock and median CPU seconds (interleaved, alone)."""
    return interleaved([function], repeats, warm)[0]


def timed_once(function):
    start = time.perf_counter()
    result = function()
    return result, time.perf_counter() - start


def load_average():
    try:
        with open("/proc/loadavg") as file:
            return " ".join(file.read().split()[:3])
    except OSError:
        return "-"


def camera_rays(vertices, side):
    """The (side^2, 3) origins and directions of raykit-scene-bench's camera (float64)."""
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    centre, size = (low + high) / 2, np.linalg.norm(high - low)
    eye = centre + size * np.array([0.3, 0.4, 2.5])
    forward = (centre - eye) / np.linalg.norm(centre - eye)
    right = np.cross(forward, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    steps = ((np.arange(side) + 0.5) / side - 0.5) * 0.3
    v, u = np.meshgrid(steps, steps, indexing="ij")
    directions = forward + u.reshape(-1, 1) * right + v.reshape(-1, 1) * up
    return np.broadcast_to(eye, directions.shape).copy(), directions


def near_surface_points(vertices, faces, count, rng):
    corners = vertices[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    areas = np.linalg.norm(normals, axis=1)
    proper = areas > 0
    triangle = rng.choice(np.flatnonzero(proper), count, p=areas[proper] / areas[proper].sum())
    a, b = rng.uniform(size=(2, count))
    flip = a + b > 1  # uniform on the triangle
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    c = corners[triangle]
    surface = c[:, 0] + a[:, None] * (c[:, 1] - c[:, 0]) + b[:, None] * (c[:, 2] - c[:, 0])
    diagonal = np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0))
    offset = 1e-3 * diagonal * rng.choice([-1.0, 1.0], count)
    return surface + offset[:, None] * normals[triangle] / areas[triangle, None]


def leak_rays(mesh, count_points, count_rays, rng):
    """Origins inside the closed mesh and directions from each to a vertex or an edge midpoint,
    in the mesh's dtype (the target computed in that dtype)."""
    vertices = mesh.vertices
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    inside = np.empty((0, 3), vertices.dtype)
    while len(inside) < count_points:
        candidates = rng.uniform(low, high, (4 * count_points, 3)).astype(vertices.dtype)
        candidates = candidates[mesh.contains(candidates) & ~mesh.on_surface(candidates)]
        inside = np.concatenate([inside, candidates])
    inside = inside[:count_points]
    per_point = count_rays // count_points
    edges = np.concatenate([mesh.faces[:, [0, 1]], mesh.faces[:, [1, 2]], mesh.faces[:, [2, 0]]])
    origins, targets = [], []
    for point in inside:
        corner = vertices[rng.integers(0, len(vertices), per_point - per_point // 2)]
        edge = edges[rng.integers(0, len(edges), per_point // 2)]
        middle = (vertices[edge[:, 0]] + vertices[edge[:, 1]]) / vertices.dtype.type(2)
        origins.append(np.broadcast_to(point, (per_point, 3)))
        targets.append(np.concatenate([corner, middle]))
    origins = np.ascontiguousarray(np.concatenate(origins))
    return origins, np.ascontiguousarray(np.concatenate(targets) - origins)


class Open3D:
    """Open3D's RaycastingScene over the float32 mesh, or None when Open3D is missing."""

    def __init__(self, open3d, vertices, faces):
        self.version = open3d.__version__
        self.scene = open3d.t.geometry.RaycastingScene()
        self.scene.add_triangles(open3d.core.Tensor(vertices.astype(np.float32)),
                                 open3d.core.Tensor(faces.astype(np.uint32)))
        self.tensor = open3d.core.Tensor

    def rays(self, origins, directions):
        return self.tensor(np.ascontiguousarray(np.hstack([origins, directions]), dtype=np.float32))

    def cast(self, rays):
        return self.scene.cast_rays(rays)["t_hit"].numpy()

    def points(self, points):
        return self.tensor(np.ascontiguousarray(points, dtype=np.float32))

    def occupancy(self, points):
        return self.scene.compute_occupancy(points).numpy()

    def closest(self, points):
        return self.scene.compute_closest_points(points)["points"].numpy()

    def distance(self, points):
        return self.scene.compute_distance(points).numpy()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    default_mesh = os.path.join(os.environ.get("RAYKIT_TEST_DATA", os.path.expanduser("~/.cache/raykit-test-data")),
                                "glmark2", "bunny.obj")
    parser.add_argument("--mesh", default=default_mesh, help="a closed mesh (default: the glmark2 bunny)")
    parser.add_argument("--side", type=int, default=1024, help="camera rays: side x side pixels")
    parser.add_argument("--points", type=int, default=20_000, help="near-surface points")
    parser.add_argument("--repeats", type=int, default=3, help="timed calls per row (median)")
    parser.add_argument("--leak-points", type=int, default=20)
    parser.add_argument("--leak-rays", type=int, default=120_000)
    parser.add_argument("--slow", type=int, default=100, help="rays and points for trimesh's numpy path")
    parser.add_argument("--uniform", type=int, default=200_000, help="uniform points for closest_points")
    arguments = parser.parse_args()

    rng = np.random.default_rng(2026)
    meshes, builds = {}, {}  # a Mesh builds its exact scene at once (to validate)
    for dtype in (np.float32, np.float64):
        loaded = raykit.load(arguments.mesh, dtype)
        name = np.dtype(dtype).name
        meshes[name], builds[name] = timed_once(lambda: raykit.Mesh(loaded.vertices, loaded.faces))
    reference = meshes["float64"]
    if not reference.is_closed:
        raise SystemExit(f"{arguments.mesh} is not closed: contains and the leak count need a closed mesh")
    origins, directions = camera_rays(reference.vertices, arguments.side)
    points = near_surface_points(reference.vertices, reference.faces.astype(np.int64), arguments.points, rng)

    try:
        import open3d as module
    except ImportError:
        open3d = None
    else:
        open3d, open3d_build = timed_once(lambda: Open3D(module, meshes["float32"].vertices, meshes["float32"].faces))

    # rows: (engine, inputs, build s, (wall s, CPU s), C++ batch (wall s, CPU s) or None,
    # hits or inside count)
    ray_rows, point_rows, leak_rows = [], [], []
    # closest points: the near-surface points, and uniform points in the mesh's box
    low, high = reference.vertices.min(axis=0), reference.vertices.max(axis=0)
    closest_sets = {"near-surface points (+-1e-3 of the diagonal)": points,
                    "uniform points in the box": rng.uniform(low, high, (arguments.uniform, 3))}
    closest_rows = {title: [] for title in closest_sets}
    ray_count = len(origins)
    reference_rate = {}
    if open3d is None:
        ray_rows.append(("Open3D cast_rays: open3d not installed", ray_count, None, None, None, None))
        point_rows.append(("Open3D compute_occupancy: open3d not installed", len(points), None, None, None, None))
        leak_rows.append(("Open3D cast_rays: open3d not installed", None, None))
    else:
        rays = open3d.rays(origins, directions)
        _, first = timed_once(lambda: open3d.cast(open3d.rays(origins[:8], directions[:8])))  # commits the scene
        t, *seconds = median_seconds(lambda: open3d.cast(rays), arguments.repeats)
        ray_rows.append((f"Open3D {open3d.version} cast_rays", ray_count, open3d_build + first, seconds, None,
                         int(np.isfinite(t).sum())))
        reference_rate["intersect"] = [ray_count / s for s in seconds]
        query = open3d.points(points)
        inside, *seconds = median_seconds(lambda: open3d.occupancy(query), arguments.repeats)
        point_rows.append((f"Open3D {open3d.version} compute_occupancy", len(points), None, seconds, None,
                           int(inside.sum())))
        reference_rate["contains"] = [len(points) / s for s in seconds]
        for title, chosen in closest_sets.items():
            query = open3d.points(chosen)
            nearest, *seconds = median_seconds(lambda: open3d.closest(query), arguments.repeats)
            closest_rows[title].append((f"Open3D {open3d.version} compute_closest_points", len(chosen), None, seconds,
                                        None, len(nearest)))
            reference_rate["closest " + title] = [len(chosen) / s for s in seconds]
            distance, *seconds = median_seconds(lambda: open3d.distance(query), arguments.repeats)
            closest_rows[title].append((f"Open3D {open3d.version} compute_distance", len(chosen), None, seconds, None,
                                        int(np.isfinite(distance).sum())))

    for name, mesh in meshes.items():
        rows_origins = np.ascontiguousarray(origins, dtype=mesh.dtype)  # read in place, no copy
        rows_directions = np.ascontiguousarray(directions, dtype=mesh.dtype)
        batch = mesh._rays(rows_origins, rows_directions, 0.0, np.inf)
        outputs = (np.empty(ray_count, mesh.dtype), np.empty(ray_count, np.int64),
                   np.empty((ray_count, 3), mesh.dtype))
        for kernel in raykit.KERNELS:
            build = builds[name] if kernel == "exact" else None
            if build is None:  # the other kernels build their scene on first use
                _, build = timed_once(lambda: mesh.intersect(rows_origins[:8], rows_directions[:8], kernel=kernel))
            code = raykit._kernel(kernel)
            (hits, *seconds), (_, *core) = interleaved(
                [lambda: mesh.intersect(rows_origins, rows_directions, kernel=kernel),
                 lambda: mesh._core.intersect(batch, code, *outputs)], arguments.repeats)
            ray_rows.append((f"raykit {kernel} {name}", ray_count, build, seconds, core, int(hits.hit.sum())))
        query = np.ascontiguousarray(points, dtype=mesh.dtype)
        out = np.empty(len(query), bool)
        (inside, *seconds), (_, *core) = interleaved(
            [lambda: mesh.contains(query), lambda: mesh._core.contains(query, raykit._raykit.Containment.parity, out)],
            arguments.repeats)
        point_rows.append((f"raykit contains {name}", len(points), None, seconds, core, int(inside.sum())))
        for title, chosen in closest_sets.items():
            query = np.ascontiguousarray(chosen, dtype=mesh.dtype)
            outputs = (np.empty((len(query), 3), mesh.dtype), np.empty(len(query), mesh.dtype),
                       np.empty(len(query), np.int64), np.empty((len(query), 3), mesh.dtype))
            (nearest, *seconds), (_, *core) = interleaved(
                [lambda: mesh.closest_points(query), lambda: mesh._core.closest_points(query, *outputs)],
                arguments.repeats)
            closest_rows[title].append((f"raykit closest_points {name}", len(query), None, seconds, core,
                                        int(np.isfinite(nearest.distance).sum())))

    # Leaks: the rays of the float32 mesh for Open3D (which is float32) and raykit float32, the
    # float64 mesh's own for raykit float64.
    for name, mesh in meshes.items():
        leak_origins, leak_directions = leak_rays(mesh, arguments.leak_points, arguments.leak_rays,
                                                  np.random.default_rng(14))
        if name == "float32" and open3d is not None:
            t = open3d.cast(open3d.rays(leak_origins, leak_directions))
            leak_rows.append((f"Open3D {open3d.version} cast_rays float32", len(t), int(np.isinf(t).sum())))
        for kernel in raykit.KERNELS:
            hits = mesh.intersect(leak_origins, leak_directions, kernel=kernel)
            leak_rows.append((f"raykit {kernel} {name}", len(hits.t), int((~hits.hit).sum())))

    try:
        import trimesh
        from trimesh.ray import ray_triangle
    except ImportError:
        ray_rows.append(("trimesh: trimesh not installed", ray_count, None, None, None, None))
    else:
        model = trimesh.Trimesh(reference.vertices, reference.faces.astype(np.int64), process=False)
        # The numpy path gets --slow inputs spread over the arrays (the image's first rows miss).
        paths = [("trimesh ray_triangle", ray_triangle.RayMeshIntersector(model), arguments.slow)]
        try:
            from trimesh.ray import ray_pyembree
            if ray_pyembree.RayMeshIntersector is not None:
                paths.append(("trimesh embree (embreex)", ray_pyembree.RayMeshIntersector(model), None))
        except ImportError:
            ray_rows.append(("trimesh embree: embreex not installed", ray_count, None, None, None, None))
        for name, intersector, limit in paths:
            some = np.linspace(0, ray_count - 1, limit or ray_count).astype(np.int64)
            _, build = timed_once(lambda: intersector.intersects_first(origins[:8], directions[:8]))
            first, *seconds = median_seconds(lambda: intersector.intersects_first(origins[some], directions[some]),
                                            1 if limit else arguments.repeats, warm=not limit)
            ray_rows.append((name, len(some), build, seconds, None, int((first >= 0).sum())))
            some = np.linspace(0, len(points) - 1, limit or len(points)).astype(np.int64)
            inside, *seconds = median_seconds(lambda: intersector.contains_points(points[some]),
                                             1 if limit else arguments.repeats, warm=not limit)
            point_rows.append((f"{name} contains_points", len(some), None, seconds, None, int(inside.sum())))

    print(f"\n{os.path.basename(arguments.mesh)}: {len(reference.faces)} triangles, {os.cpu_count()} cores, "
          f"median of {arguments.repeats}; load average at the end {load_average()}")

    last_column = {"intersect": "hits", "contains": "inside", "closest": "answered"}

    def table(title, rows, unit, query):
        print(f"\n#### {title}\n")
        print(f"| engine | {unit} | build s | wall s | M{unit}/s | x Open3D | CPU s | M{unit}/CPU-s | x Open3D (CPU) "
              f"| C++ batch wall s | Python share (wall) | Python share (CPU) | {last_column[query.split()[0]]} |")
        print("|---|" + "---:|" * 12)
        for name, count, build, seconds, core, answered in rows:
            if seconds is None:
                print(f"| {name} | {count:,} |" + " - |" * 11)
                continue
            rates = [count / s for s in seconds]
            ratios = [f"{r / o:.2f}" for r, o in zip(rates, reference_rate[query])] if query in reference_rate else ["-"] * 2
            shares = ["-"] * 2 if core is None else [f"{1 - c / s:.1%}" for c, s in zip(core, seconds)]
            print(f"| {name} | {count:,} | {'-' if build is None else f'{build:.3f}'} | {seconds[0]:.3f} | "
                  f"{rates[0] / 1e6:.3f} | {ratios[0]} | {seconds[1]:.3f} | {rates[1] / 1e6:.3f} | {ratios[1]} | "
                  f"{'-' if core is None else f'{core[0]:.3f}'} | {shares[0]} | {shares[1]} | {answered:,} |")

    table(f"intersect: {arguments.side} x {arguments.side} camera rays", ray_rows, "rays", "intersect")
    table("contains: near-surface points (+-1e-3 of the diagonal)", point_rows, "points", "contains")
    for title, rows in closest_rows.items():
        table(f"closest points: {title}", rows, "points", "closest " + title)
    winding_tables(reference, meshes, closest_sets, open3d, arguments)
    print(f"\n#### leaks: rays from {arguments.leak_points} points inside the mesh aimed at vertices and "
          "edge midpoints that miss the mesh\n")
    print("| engine | rays | misses |")
    print("|---|---:|---:|")
    for name, count, misses in leak_rows:
        print(f"| {name} | - | - |" if count is None else f"| {name} | {count:,} | {misses:,} |")


MEMORY_PROBE = """
import os, sys, numpy as np, raykit
def resident():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20
data = np.load(sys.argv[1])
vertices, faces, points = data["vertices"], data["faces"], data["points"]
before = resident()
mesh = raykit.Mesh(vertices, faces)  # builds the exact scene (the ray queries')
mesh.intersect(points, np.ones(3))
with_rays = resident()
mesh.closest_points(points)
mesh.contains(points, method="winding")
mesh.winding_number(points)
print(with_rays - before, resident() - before)
"""


def point_query_memory(vertices, faces, points):
    """(MB added by a Mesh with its ray scene, MB with its point-query data too), measured in a
    fresh process (python -c MEMORY_PROBE) so that nothing freed earlier is reused."""
    import subprocess
    import sys
    import tempfile
    with tempfile.NamedTemporaryFile(suffix=".npz") as arrays:
        np.savez(arrays.name, vertices=vertices, faces=faces, points=points.astype(vertices.dtype))
        output = subprocess.run([sys.executable, "-c", MEMORY_PROBE, arrays.name], check=True, capture_output=True,
                                text=True).stdout.split()
    return float(output[0]), float(output[1])


def arbitrated_wrong_signs(arbiter, points, inside, claimed_inside, limit=400):
    """How many of the points where claimed_inside differs from raykit's exact inside are
    confirmed wrong by the CGAL arbiter (python/tests/arbiter.py), and how many raykit had wrong
    (must be 0); at most `limit` disagreements are arbitrated (the rest counted as unchecked)."""
    disagree = np.flatnonzero(claimed_inside != inside)
    rng = np.random.default_rng(5)
    claimed_wrong = raykit_wrong = 0
    for index in disagree[:limit]:
        side = arbiter.side(points[index], rng)
        if side == "surface":
            continue
        claimed_wrong += claimed_inside[index] != (side == "inside")
        raykit_wrong += inside[index] != (side == "inside")
    return len(disagree), claimed_wrong, raykit_wrong, max(0, len(disagree) - limit)


def winding_tables(reference, meshes, point_sets, open3d, arguments):
    """Winding numbers (raykit against libigl), contains(method="winding") with the share the
    first, 0.05-tolerance pass certifies, and signed distances (against Open3D and libigl, with
    the wrong signs confirmed by the CGAL arbiter), on the closed mesh and on the mesh with every
    hundredth triangle removed (holes)."""
    try:
        import igl
    except ImportError:
        igl = None
    try:
        import sys
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
        from arbiter import Arbiter
        arbiter = Arbiter(reference.vertices.astype(np.float64), reference.faces.astype(np.int64))
    except Exception as error:  # noqa: BLE001 - the arbiter needs raykit._oracle
        print(f"\n(no CGAL arbiter: {error})")
        arbiter = None
    near = point_sets["near-surface points (+-1e-3 of the diagonal)"]
    vertices, faces = reference.vertices.astype(np.float64), reference.faces.astype(np.int64)
    holed_faces = faces[np.arange(len(faces)) % 100 != 0]
    truth = reference.contains(near)
    subjects = {"closed": (faces, truth.astype(np.float64)),
                "1 % of the triangles removed": (holed_faces, None)}
    memory_rows = []
    for title, (subject_faces, _) in subjects.items():
        for name, mesh in meshes.items():
            memory_rows.append((f"{title}, {name}", *point_query_memory(mesh.vertices, subject_faces, near[:64])))
    print("\n#### memory: resident MB a fresh process adds for a Mesh's exact scene, and with its point-query "
          "data\n")
    print("| mesh | ray queries MB | with closest points, contains(winding) and winding numbers MB | x ray queries |")
    print("|---|---:|---:|---:|")
    for name, rays_only, with_points in memory_rows:
        print(f"| {name} | {rays_only:.1f} | {with_points:.1f} | {with_points / rays_only:.2f} |")
    for title, (subject_faces, exact) in subjects.items():
        rows = []
        libigl_rate = None
        if igl is not None:
            w, *seconds = median_seconds(lambda: igl.fast_winding_number(vertices, subject_faces, near), arguments.repeats)
            libigl_rate = len(near) / seconds[0]
            rows.append(("libigl fast_winding_number (precompute included)", seconds, w, None, "float64"))
            direct, *seconds = median_seconds(lambda: igl.winding_number(vertices, subject_faces, near), 1)
            rows.append(("libigl winding_number (hierarchical, Jacobson 2013)", seconds, direct, None, "float64"))
            if exact is None:  # the open mesh's reference: libigl's sum, on each dtype's vertices
                exact = {name: igl.winding_number(mesh.vertices.astype(np.float64), subject_faces, near)
                         for name, mesh in meshes.items()}
        for name, mesh in meshes.items():
            subject = mesh if title == "closed" else raykit.Mesh(mesh.vertices, subject_faces)
            query = np.ascontiguousarray(near, dtype=mesh.dtype)
            subject.winding_number(query[:8])  # builds the trees
            w, *seconds = median_seconds(lambda: subject.winding_number(query), arguments.repeats)
            value, bound = np.empty(len(query), mesh.dtype), np.empty(len(query), mesh.dtype)
            subject._core.bounded_winding_number(query, 0.05, value, bound)
            certified = float(np.mean(np.abs(np.abs(value) - 0.5) > bound))
            rows.append((f"raykit winding_number {name}", seconds, w, certified, name))
            inside, *seconds = median_seconds(lambda: subject.contains(query, method="winding"), arguments.repeats)
            rows.append((f"raykit contains(method=\"winding\") {name}", seconds, None, None, name))
        print(f"\n#### winding numbers, {title}: {len(near):,} near-surface points\n")
        print("| engine | wall s | Mpoints/s | x libigl fast_winding_number | max abs error | certified at tolerance 0.05 |")
        print("|---|---:|---:|---:|---:|---:|")
        for name, seconds, w, certified, dtype in rows:
            rate = len(near) / seconds[0]
            ratio = f"{rate / libigl_rate:.2f}" if libigl_rate else "-"
            expected = exact[dtype] if isinstance(exact, dict) else exact
            error = "-" if w is None or expected is None else f"{np.max(np.abs(w.astype(np.float64) - expected)):.1e}"
            share = "-" if certified is None else f"{certified:.4%}"
            print(f"| {name} | {seconds[0]:.3f} | {rate / 1e6:.3f} | {ratio} | {error} | {share} |")
    for title, chosen in point_sets.items():
        rows = []
        inside = reference.contains(chosen)
        reference_rate = None
        if open3d is not None:
            query = open3d.points(chosen)
            d, *seconds = median_seconds(lambda: open3d.scene.compute_signed_distance(query).numpy(), arguments.repeats)
            reference_rate = len(chosen) / seconds[0]
            rows.append((f"Open3D {open3d.version} compute_signed_distance", seconds, d < 0))
        if igl is not None and len(chosen) <= 50_000:
            (d, *_), *seconds = median_seconds(lambda: igl.signed_distance(chosen, vertices, faces), 1)
            rows.append(("libigl signed_distance (default: pseudonormal)", seconds, d < 0))
        for name, mesh in meshes.items():
            query = np.ascontiguousarray(chosen, dtype=mesh.dtype)
            for method in ("parity", "winding"):
                d, *seconds = median_seconds(lambda: mesh.signed_distance(query, method=method), arguments.repeats)
                rows.append((f"raykit signed_distance(method=\"{method}\") {name}", seconds, d < 0))
        print(f"\n#### signed distance: {title} ({len(chosen):,})\n")
        print("| engine | wall s | Mpoints/s | x Open3D | signs unlike raykit's exact parity | of them wrong (CGAL) "
              "| raykit wrong (CGAL) | not arbitrated |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for name, seconds, negative in rows:
            rate = len(chosen) / seconds[0]
            ratio = f"{rate / reference_rate:.2f}" if reference_rate else "-"
            if arbiter is None:
                counts = (int(np.count_nonzero(negative != inside)), "-", "-", "-")
            else:
                counts = arbitrated_wrong_signs(arbiter, chosen.astype(np.float64), inside, negative)
            print(f"| {name} | {seconds[0]:.3f} | {rate / 1e6:.3f} | {ratio} | " + " | ".join(str(c) for c in counts)
                  + " |")


if __name__ == "__main__":
    main()
