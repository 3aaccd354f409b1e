"""Bad input: a clear ValueError (or FileNotFoundError) naming the problem, never a crash."""

import numpy as np
import pytest

import raykit
from conftest import cube


def test_vertices_must_be_n_by_3_reals():
    faces = [[0, 1, 2]]
    with pytest.raises(ValueError, match=r"vertices must have shape \(n, 3\)"):
        raykit.Mesh(np.zeros((3, 2)), faces)
    with pytest.raises(ValueError, match="vertices must be float32 or float64, got dtype int64"):
        raykit.Mesh(np.zeros((3, 3), np.int64), faces)
    with pytest.raises(ValueError, match="float32 or float64, got dtype float16"):
        raykit.Mesh(np.zeros((3, 3), np.float16), faces)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_vertices_must_be_finite(dtype, bad):
    vertices = np.zeros((3, 3), dtype)
    vertices[2, 1] = bad
    with pytest.raises(ValueError, match=r"vertices\[2\] is not finite"):
        raykit.Mesh(vertices, [[0, 1, 2]])


def test_faces_must_be_m_by_3_integers_in_range():
    vertices = np.eye(3)
    with pytest.raises(ValueError, match="faces must be an integer array, got dtype float64"):
        raykit.Mesh(vertices, np.array([[0.0, 1.0, 2.0]]))
    with pytest.raises(ValueError, match=r"faces must have shape \(m, 3\)"):
        raykit.Mesh(vertices, np.array([[0, 1, 2, 0]]))
    with pytest.raises(ValueError, match=r"faces\[1\] has a negative index: \[0, -1, 2\]"):
        raykit.Mesh(vertices, np.array([[0, 1, 2], [0, -1, 2]]))
    with pytest.raises(ValueError, match=r"faces\[0\] = \[0, 1, 3\] indexes beyond the 3 vertices"):
        raykit.Mesh(vertices, np.array([[0, 1, 3]], np.uint16))


def test_a_valid_mesh_keeps_its_dtype_and_read_only_copies(dtype):
    vertices, faces = cube(dtype=dtype)
    mesh = raykit.Mesh(vertices, faces.astype(np.int16))
    assert mesh.dtype == dtype and mesh.vertices.dtype == dtype
    assert np.array_equal(mesh.vertices, vertices) and np.array_equal(mesh.faces, faces)
    vertices[0, 0] = 99  # the mesh copied its input
    assert mesh.vertices[0, 0] == 0
    with pytest.raises(ValueError):
        mesh.vertices[0, 0] = 1
    assert raykit.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]).dtype == np.float64
    assert raykit.Mesh(np.zeros((0, 3)), np.zeros((0, 3), int)).intersect([0, 0, 0], [1, 0, 0]).triangle[0] == -1


@pytest.fixture
def mesh():
    return raykit.Mesh(*cube())


def test_ray_arguments_are_validated(mesh):
    origin, direction = np.array([[-1.0, 1, 1]]), np.array([[1.0, 0, 0]])
    with pytest.raises(ValueError, match=r"origins must have shape \(n, 3\) or \(3,\)"):
        mesh.intersect(np.zeros((2, 2)), direction)
    with pytest.raises(ValueError, match="directions must hold real numbers"):
        mesh.intersect(origin, np.array([["a", "b", "c"]]))
    with pytest.raises(ValueError, match=r"origins\[1\] is not finite"):
        mesh.intersect(np.array([[0, 0, 0], [np.nan, 0, 0]]), direction)
    with pytest.raises(ValueError, match=r"directions\[0\] is not finite"):
        mesh.occluded(origin, np.array([[np.inf, 0, 0]]))
    with pytest.raises(ValueError, match=r"directions\[1\] is zero"):
        mesh.all_hits(np.zeros((2, 3)), np.array([[1.0, 0, 0], [0, 0, 0]]))
    with pytest.raises(ValueError, match="tmin contains NaN"):
        mesh.intersect(origin, direction, tmin=np.nan)
    with pytest.raises(ValueError, match="tmin > tmax for ray 0"):
        mesh.intersect(origin, direction, tmin=2, tmax=1)
    with pytest.raises(ValueError, match="origins 2, directions 3"):
        mesh.intersect(np.zeros((2, 3)), np.ones((3, 3)))
    with pytest.raises(ValueError, match="tmax must be a number or a 1-d array"):
        mesh.occluded(origin, direction, tmax=np.ones((1, 1)))
    with pytest.raises(ValueError, match="unknown kernel 'fast'; the kernels are moller_trumbore"):
        mesh.intersect(origin, direction, kernel="fast")
    with pytest.raises(ValueError, match=r"points\[0\] is not finite"):
        mesh.contains(np.array([[np.nan, 0, 0]]))


def test_the_private_module_checks_lengths_too(mesh):
    rays = raykit._raykit.Rays64(np.zeros((2, 3)), np.ones((2, 3)), np.zeros(1), np.full(1, np.inf))
    with pytest.raises(ValueError, match="wrong length"):
        mesh._core.intersect(rays, raykit._raykit.Kernel.exact, np.empty(1), np.empty(2, np.int64), np.empty((2, 3)))
    with pytest.raises(ValueError, match="do not broadcast"):
        raykit._raykit.Rays64(np.zeros((2, 3)), np.ones((3, 3)), np.zeros(1), np.zeros(1))
    with pytest.raises(TypeError):  # never converted behind the Python layer's back
        raykit._raykit.Rays64(np.zeros((2, 3), np.float32), np.ones((2, 3)), np.zeros(1), np.zeros(1))


def test_contains_needs_a_closed_mesh():
    vertices, faces = cube()
    open_box = raykit.Mesh(vertices, faces[:-1])
    assert not open_box.is_closed
    with pytest.raises(ValueError, match="contains needs a closed mesh: 3 edges.*method=\"winding\""):
        open_box.contains([1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="signed_distance needs a closed mesh: 3 edges"):
        open_box.signed_distance([1.0, 1.0, 1.0])
    assert open_box.contains([1.0, 1.0, 1.0], method="winding").tolist() == [True]
    with pytest.raises(ValueError, match="unknown method 'even_odd'; the methods are parity, winding"):
        open_box.contains([1.0, 1.0, 1.0], method="even_odd")


@pytest.mark.parametrize("query", ["winding_number", "signed_distance", "contains"])
def test_point_queries_validate_their_points(query):
    vertices, faces = cube()
    mesh = raykit.Mesh(vertices, faces)
    with pytest.raises(ValueError, match=r"points\[1\] is not finite"):
        getattr(mesh, query)(np.array([[0.5, 0.5, 0.5], [np.inf, 0, 0]]))
    with pytest.raises(ValueError, match="points must have shape"):
        getattr(mesh, query)(np.zeros((2, 2)))
    assert len(getattr(mesh, query)(np.zeros((0, 3)))) == 0


def test_load_errors_name_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such mesh file"):
        raykit.load(tmp_path / "missing.obj")
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")  # truncated
    with pytest.raises(ValueError, match="broken.off"):
        raykit.load(broken)
    unknown = tmp_path / "mesh.xyz"
    unknown.write_text("0 0 0\n")
    with pytest.raises(ValueError, match="mesh.xyz"):
        raykit.load(unknown)
    with pytest.raises(ValueError, match="dtype must be float32 or float64"):
        raykit.load(broken, dtype=np.int32)


def test_load_reads_a_mesh(tmp_path, dtype):
    path = tmp_path / "triangle.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n")  # a quad: two triangles
    mesh = raykit.load(path, dtype=dtype)
    assert mesh.dtype == dtype and mesh.faces.shape == (2, 3) and mesh.vertices.shape == (4, 3)
    assert mesh.intersect([0.5, 0.5, 1], [0, 0, -1]).t[0] == 1
