"""Shared meshes and helpers of raykit's Python tests."""

import os

import numpy as np
import pytest

import raykit

DTYPES = (np.float32, np.float64)
KERNELS = raykit.KERNELS
#: The kernels that never let a ray slip between triangles sharing an edge.
WATERTIGHT_KERNELS = ("watertight", "exact", "exact_half_open")


def cube(size=4.0, dtype=np.float64):
    """The closed cube [0, size]^3 as 12 triangles (outward winding)."""
    vertices = np.array([[x, y, z] for x in (0, size) for y in (0, size) for z in (0, size)], dtype)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices, faces


def octahedron(dtype=np.float64):
    """The closed octahedron with vertices +-e_x, +-e_y, +-e_z."""
    vertices = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype)
    faces = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                      [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return vertices, faces


def icosphere(subdivisions=2, dtype=np.float64):
    """A closed icosphere of radius about 1 (vertices normalised in float64)."""
    g = (1 + 5 ** 0.5) / 2
    vertices = [[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0], [0, -1, g], [0, 1, g],
                [0, -1, -g], [0, 1, -g], [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]]
    faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
             [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
             [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    for _ in range(subdivisions):
        midpoints = {}

        def midpoint(i, j):
            key = (min(i, j), max(i, j))
            if key not in midpoints:
                vertices.append([(a + b) / 2 for a, b in zip(vertices[i], vertices[j])])
                midpoints[key] = len(vertices) - 1
            return midpoints[key]

        finer = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            finer += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        faces = finer
    vertices = np.array(vertices)
    vertices /= np.linalg.norm(vertices, axis=1)[:, None]
    return vertices.astype(dtype), np.array(faces)


def data_file(*parts):
    """A file of the test-data cache (tools/fetch-*.sh), or a loud skip when it is absent
    (a failure when RAYKIT_TEST_DATA_REQUIRED=1)."""
    root = os.environ.get("RAYKIT_TEST_DATA", os.path.expanduser("~/.cache/raykit-test-data"))
    path = os.path.join(root, *parts)
    if not os.path.isfile(path):
        message = f"*** {path} is missing: run tools/fetch-test-data.sh and tools/fetch-bench-data.sh ***"
        if os.environ.get("RAYKIT_TEST_DATA_REQUIRED") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return path


@pytest.fixture(params=DTYPES, ids=lambda dtype: np.dtype(dtype).name)
def dtype(request):
    return np.dtype(request.param)


@pytest.fixture(params=KERNELS)
def kernel(request):
    return request.param


def table_printer(rows, header):
    """A module fixture (autouse) that prints `rows` as a Markdown table under `header` (the
    title row and the alignment row) after the module's tests, with or without -s."""

    @pytest.fixture(scope="module", autouse=True)
    def print_table(request):
        yield
        if not rows:
            return
        lines = ["", *header] + [f"| {' | '.join(str(cell) for cell in row)} |" for row in rows]
        capture = request.config.pluginmanager.getplugin("capturemanager")
        with capture.global_and_fixture_disabled():
            print("\n".join(lines))

    return print_table
