"""Property-based tests (Hypothesis) of every input the Python layer takes: raykit.Mesh and
the queries intersect, occluded, all_hits, contains over arbitrary shapes, dtypes, strides,
NaN/inf, huge and subnormal values and empty arrays. Each call raises a clear ValueError or
TypeError, or returns a result that agrees ray by ray (point by point) with the same query on
that single ray (point): never a crash, a hang, or another exception."""

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import raykit
from conftest import KERNELS, octahedron

# A huge float64 ray component cast to a float32 mesh's dtype overflows to inf, which numpy
# warns about before raykit refuses it (ValueError "... is not finite").
pytestmark = pytest.mark.filterwarnings("ignore:overflow encountered in cast:RuntimeWarning")

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# The values where floating point misbehaves, and ordinary ones.
SPECIAL = [0.0, -0.0, 1.0, -1.0, 0.5, 3.0, np.nan, np.inf, -np.inf, 1e300, -1e300, 3e38, 1e-310,
           5e-324, 1e-40, np.finfo(np.float32).max, np.finfo(np.float32).tiny]
DTYPES = [np.float64, np.float32, np.float16, np.int64, np.int32, np.uint8, np.bool_,
          np.complex128]
floats = st.one_of(st.sampled_from(SPECIAL), st.floats(allow_nan=True, allow_infinity=True, width=64))


def arrays(shapes):
    """Arrays of any dtype of DTYPES and a shape from `shapes`, possibly strided (every other
    row of a twice-as-long array) or Fortran-ordered."""

    @st.composite
    def build(draw):
        dtype = draw(st.sampled_from(DTYPES))
        shape = draw(shapes)
        layout = draw(st.sampled_from(["c", "strided", "fortran"]))
        if layout == "strided" and len(shape) >= 1:
            values = draw(hnp.arrays(np.float64, (2 * shape[0],) + tuple(shape[1:]), elements=floats))
            values = values[::2]
        else:
            values = draw(hnp.arrays(np.float64, shape, elements=floats))
            if layout == "fortran":
                values = np.asfortranarray(values)
        with np.errstate(all="ignore"):
            return values.astype(dtype)

    return build()


ray_shapes = st.one_of(st.just((3,)), st.tuples(st.integers(0, 6), st.just(3)),
                       st.tuples(st.integers(0, 3), st.integers(0, 4)), st.just(()))
MESHES = {np.dtype(dtype): raykit.Mesh(*octahedron(dtype)) for dtype in (np.float32, np.float64)}


def rejected_clearly(call):
    """call()'s result, or None when it raised ValueError or TypeError (anything else fails)."""
    try:
        result = call()
    except (ValueError, TypeError) as error:
        assert str(error), "an error without a message"
        event("refused")  # (--hypothesis-show-statistics counts the events)
        return None
    event("answered")
    return result


@SETTINGS
@given(vertices=arrays(st.tuples(st.integers(0, 5), st.integers(2, 4))),
       faces=hnp.arrays(np.int64, st.tuples(st.integers(0, 4), st.integers(2, 4)), elements=st.integers(-2, 6)),
       face_dtype=st.sampled_from([np.int64, np.int32, np.uint16, np.float64]))
def test_mesh_is_built_or_refused_clearly(vertices, faces, face_dtype):
    faces = faces.astype(face_dtype)  # (a negative index wraps around in uint16)
    mesh = rejected_clearly(lambda: raykit.Mesh(vertices, faces))
    if mesh is not None:
        assert mesh.vertices.shape == vertices.shape and mesh.faces.shape == faces.shape
        assert np.all(np.isfinite(mesh.vertices))
        assert np.array_equal(mesh.vertices, vertices.astype(mesh.dtype))


def single(result, i):
    """Row i of a Hits result."""
    return result.t[i], result.triangle[i], result.barycentric[i]


@SETTINGS
@given(dtype=st.sampled_from([np.float32, np.float64]), shape=ray_shapes, data=st.data(),
       kernel=st.sampled_from(KERNELS), tmin=st.one_of(st.just(0.0), floats),
       tmax=st.one_of(st.just(np.inf), floats))
def test_queries_answer_each_ray_as_alone_or_refuse_clearly(dtype, shape, data, kernel, tmin, tmax):
    # Mostly origins and directions of one shape (a valid batch), else of any two.
    origins = data.draw(arrays(st.just(shape)))
    directions = data.draw(arrays(st.sampled_from([shape, shape, (3,)]) | ray_shapes))
    mesh = MESHES[np.dtype(dtype)]
    hits = rejected_clearly(lambda: mesh.intersect(origins, directions, kernel=kernel, tmin=tmin, tmax=tmax))
    occluded = rejected_clearly(lambda: mesh.occluded(origins, directions, kernel=kernel, tmin=tmin, tmax=tmax))
    every = rejected_clearly(lambda: mesh.all_hits(origins, directions, kernel=kernel, tmin=tmin, tmax=tmax))
    assert (hits is None) == (occluded is None) == (every is None)
    if hits is None:
        return
    assert np.array_equal(occluded, hits.hit)
    count = len(hits.t)
    # a single row, (3,) or (1, 3), is broadcast to every ray, as raykit does
    rows = lambda a: np.broadcast_to(np.asarray(a).reshape(-1, 3), (count, 3)) if np.size(a) == 3 else a  # noqa: E731
    for i in range(count):
        origin, direction = np.asarray(rows(origins))[i], np.asarray(rows(directions))[i]
        alone = mesh.intersect(origin, direction, kernel=kernel, tmin=tmin, tmax=tmax)
        t, triangle, barycentric = single(hits, i)
        assert triangle == alone.triangle[0]
        assert np.array_equal(t, alone.t[0], equal_nan=True)
        assert np.array_equal(barycentric, alone.barycentric[0], equal_nan=True)
        assert (triangle >= 0) == np.isfinite(t)
        mine = every.ray == i
        alone_all = mesh.all_hits(origin, direction, kernel=kernel, tmin=tmin, tmax=tmax)
        assert np.array_equal(every.t[mine], alone_all.t) and np.array_equal(every.triangle[mine], alone_all.triangle)


@SETTINGS
@given(dtype=st.sampled_from([np.float32, np.float64]), points=arrays(ray_shapes))
def test_contains_answers_each_point_as_alone_or_refuses_clearly(dtype, points):
    mesh = MESHES[np.dtype(dtype)]
    inside = rejected_clearly(lambda: mesh.contains(points))
    if inside is None:
        return
    rows = np.asarray(points).reshape(-1, 3)
    assert inside.shape == (len(rows),) and inside.dtype == bool
    for i, point in enumerate(rows):
        assert inside[i] == mesh.contains(point)[0]
        if np.all(np.abs(point.astype(np.float64)) < 0.2):  # well inside |x|+|y|+|z| <= 1
            assert inside[i]
        if np.any(np.abs(point.astype(np.float64)) > 1.5):
            assert not inside[i]


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_empty_batches_give_empty_answers(dtype):
    mesh = MESHES[np.dtype(dtype)]
    empty = np.zeros((0, 3), dtype)
    assert len(mesh.intersect(empty, empty).t) == 0
    assert len(mesh.all_hits(empty, empty).ray) == 0
    assert len(mesh.contains(empty)) == 0
