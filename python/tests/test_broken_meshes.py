"""contains(method="winding") on real closed meshes made broken: 1 % of the triangles removed
(holes), duplicated (overlaps) or flipped, split at an edge's midpoint (T-junctions), and every
triangle given its own vertices (a soup). The truth is the closed mesh's exact parity.

A defect changes the winding number by at most k * (the defect triangles' solid angle) / 4 pi,
k = 1 for holes and overlaps, 2 for flips, 0 for T-junctions and the soup (the same surface).
Where that is below 0.45 the answer cannot change (w stays within 0.45 of 0 or 1), so raykit
must give the closed mesh's answer at every such point; the other points ("near a defect") are
counted, with raykit's agreement there. Parity refuses the meshes that are no longer closed.
Prints the table (shown with or without -s)."""

import numpy as np
import pytest

import raykit
from conftest import data_file, table_printer

MESHES = {  # name: file in the test-data cache
    "eight": ("cgal-demo", "eight.off"),
    "anchor": ("cgal-demo", "anchor.off"),
    "joint": ("cgal-demo", "joint.off"),
    "bunny": ("glmark2", "bunny.obj"),
}
DEFECTS = {"holes": 1, "overlaps": 1, "flipped": 2, "T-junctions": 0, "soup": 0}

ROWS = []


print_table = table_printer(ROWS, [
    "| mesh | defect | triangles | points | far from the defects (all right) | near "
    "| near, the closed mesh's answer | parity |",
    "|---|---|---:|---:|---:|---:|---:|---|"])


def broken(vertices, faces, defect, chosen):
    """The mesh with the defect applied to the triangles `chosen` (a boolean mask)."""
    if defect == "holes":
        return vertices, faces[~chosen]
    if defect == "overlaps":
        return vertices, np.concatenate([faces, faces[chosen]])
    if defect == "flipped":
        flipped = faces.copy()
        flipped[chosen] = flipped[chosen][:, ::-1]
        return vertices, flipped
    if defect == "T-junctions":
        # Each chosen triangle (a, b, c) becomes (a, m, c) and (m, b, c), m the midpoint of ab
        # (exact in binary floating point); the neighbour across ab keeps the edge whole.
        split = faces[chosen]
        midpoints = (vertices[split[:, 0]] + vertices[split[:, 1]]) / 2
        m = len(vertices) + np.arange(len(split))
        halves = np.concatenate([np.stack([split[:, 0], m, split[:, 2]], axis=1),
                                 np.stack([m, split[:, 1], split[:, 2]], axis=1)])
        return np.concatenate([vertices, midpoints]), np.concatenate([faces[~chosen], halves])
    assert defect == "soup"
    return vertices[faces.reshape(-1)], np.arange(3 * len(faces)).reshape(-1, 3)


def solid_angle_magnitudes(vertices, faces, points):
    """(k,) the sum of |solid angle| of the triangles at each point (Van Oosterom and Strackee in
    float64 numpy; used only to pick the points far from the defects)."""
    total = np.zeros(len(points))
    v = vertices.astype(np.float64)
    for start in range(0, len(points), 256):
        p = points[start:start + 256, None, :]
        a, b, c = v[faces[:, 0]][None] - p, v[faces[:, 1]][None] - p, v[faces[:, 2]][None] - p
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        dot = lambda x, y: np.einsum("kmi,kmi->km", x, y)  # noqa: E731
        det = dot(a, np.cross(b, c))
        denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
        total[start:start + 256] = np.abs(2 * np.arctan2(det, denominator)).sum(axis=1)
    return total


def sample_points(mesh, rng):
    """2000 points uniform in the box padded by a tenth, 2000 near the surface (a vertex moved
    by up to a thousandth of the box's diagonal)."""
    vertices = mesh.vertices.astype(np.float64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    pad = (high - low) * 0.1
    uniform = rng.uniform(low - pad, high + pad, (2000, 3))
    diagonal = np.linalg.norm(high - low)
    near = vertices[rng.integers(0, len(vertices), 2000)] + rng.normal(size=(2000, 3)) * diagonal * 1e-3 / 3 ** 0.5
    return np.concatenate([uniform, near])


@pytest.mark.parametrize("name", MESHES)
def test_winding_on_broken_meshes_agrees_with_the_closed_mesh_away_from_the_defects(name):
    closed = raykit.load(data_file(*MESHES[name]))
    if not closed.is_closed:
        pytest.fail(f"{name} is expected to be closed")
    rng = np.random.default_rng(11)
    points = sample_points(closed, rng)
    truth = closed.contains(points)
    off_surface = ~closed.on_surface(points)
    assert np.array_equal(closed.contains(points, method="winding"), truth)
    for defect, factor in DEFECTS.items():
        chosen = rng.random(len(closed.faces)) < 0.01
        vertices, faces = broken(closed.vertices, closed.faces.astype(np.int64), defect, chosen)
        mesh = raykit.Mesh(vertices, faces)
        answer = mesh.contains(points, method="winding")
        if factor == 0:
            far = off_surface
        else:
            change = factor * solid_angle_magnitudes(closed.vertices, closed.faces[chosen], points) / (4 * np.pi)
            far = off_surface & (change < 0.45)
        wrong = np.flatnonzero(far & (answer != truth))
        assert len(wrong) == 0, f"{name} {defect}: wrong at {len(wrong)} far points, first {points[wrong[0]].tolist()}"
        near = ~far & off_surface
        parity = "applies" if mesh.is_closed else "refused"
        if mesh.is_closed:
            # flips keep every edge even, and parity ignores orientation: still exact
            assert np.array_equal(mesh.contains(points), truth)
        else:
            with pytest.raises(ValueError, match="method=\"winding\""):
                mesh.contains(points[:1])
        ROWS.append((name, defect, len(faces), len(points), int(far.sum()), int(near.sum()),
                     int((near & (answer == truth)).sum()), parity))
