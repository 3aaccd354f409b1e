"""Rays per second of raykit.Mesh.intersect and points per second of raykit.Mesh.contains
against trimesh's own paths (its numpy ray_triangle and, if embreex is installed, its Embree
path ray_pyembree) on the same inputs, one run each. A benchmark, not a test: it never fails on
timing. Prints a Markdown table.

    python3 python/bench/bench.py [--mesh PATH] [--rays N] [--points N] [--slow N]

The inputs: rays from a sphere twice the mesh's box size aimed at uniform points of the box,
points uniform in the box. trimesh's numpy path takes tens of milliseconds per ray on the
69,666-triangle bunny, so it gets the first --slow rays and points of the same arrays. Each
method's first call (which builds its acceleration structure) is timed apart, as "build".
"""

import argparse
import os
import time

import numpy as np

import raykit


def timed(function, *args):
    start = time.perf_counter()
    result = function(*args)
    return result, time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    default_mesh = os.path.join(os.environ.get("RAYKIT_TEST_DATA", os.path.expanduser("~/.cache/raykit-test-data")),
                                "glmark2", "bunny.obj")
    parser.add_argument("--mesh", default=default_mesh, help="mesh file (default: the glmark2 bunny)")
    parser.add_argument("--rays", type=int, default=200_000)
    parser.add_argument("--points", type=int, default=100_000)
    parser.add_argument("--slow", type=int, default=300, help="rays and points for trimesh's numpy path")
    arguments = parser.parse_args()

    mesh = raykit.load(arguments.mesh)
    rng = np.random.default_rng(2026)
    low, high = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    origins = rng.normal(size=(arguments.rays, 3))
    origins = (low + high) / 2 + np.linalg.norm(high - low) * origins / np.linalg.norm(origins, axis=1)[:, None]
    directions = rng.uniform(low, high, (arguments.rays, 3)) - origins
    points = rng.uniform(low, high, (arguments.points, 3))

    rows = []  # (method, query, inputs, build seconds, seconds)

    def measure(method, query, function, inputs, count, build=None):
        _, first = timed(function, *(array[:8] for array in inputs))  # builds the structure
        build = first if build is None else build
        _, seconds = timed(function, *(array[:count] for array in inputs))
        rows.append((method, query, count, build, seconds))

    # A Mesh builds its exact scene at once (to validate); the other kernels' on first use.
    mesh, exact_build = timed(raykit.Mesh, mesh.vertices, mesh.faces)
    for kernel in ("exact", "watertight", "embree_native"):
        measure(f"raykit {kernel}", "intersect", lambda o, d, k=kernel: mesh.intersect(o, d, kernel=k),
                (origins, directions), arguments.rays, exact_build if kernel == "exact" else None)
    measure("raykit", "contains", mesh.contains, (points,), arguments.points)

    try:
        import trimesh
        from trimesh.ray import ray_triangle
    except ImportError:
        print("*** trimesh is not installed: only raykit measured ***")
    else:
        model = trimesh.Trimesh(mesh.vertices, mesh.faces.astype(np.int64), process=False)
        paths = [("trimesh ray_triangle", ray_triangle.RayMeshIntersector(model), arguments.slow)]
        try:
            from trimesh.ray import ray_pyembree
            if ray_pyembree.RayMeshIntersector is not None:
                paths.append(("trimesh embree (embreex)", ray_pyembree.RayMeshIntersector(model), None))
        except ImportError:
            print("*** embreex is not installed: trimesh's Embree path not measured ***")
        for name, intersector, limit in paths:
            measure(name, "intersect", lambda o, d, i=intersector: i.intersects_id(o, d, multiple_hits=False),
                    (origins, directions), limit or arguments.rays)
            measure(name, "contains", intersector.contains_points, (points,), limit or arguments.points)

    print(f"\n{os.path.basename(arguments.mesh)}: {len(mesh.faces)} triangles, {os.cpu_count()} cores, "
          f"raykit {mesh.dtype}")
    print("| method | query | inputs | build (s) | seconds | per second |")
    print("|---|---|---:|---:|---:|---:|")
    for method, query, count, build, seconds in rows:
        unit = "rays" if query == "intersect" else "points"
        print(f"| {method} | {query} | {count:,} | {build:.3f} | {seconds:.3f} | {count / seconds:,.0f} {unit}/s |")


if __name__ == "__main__":
    main()
