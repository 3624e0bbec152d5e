"""Tests for the pure-Python mesh generators in ``Python/vtkdec/meshes.py``.

Run with ``/usr/bin/python3 -m pytest Testing/Python/test_meshes.py``.

``meshes.py`` is loaded from its file path with importlib, because
``vtkdec/__init__.py`` may import the compiled extension, which need not be
built for these tests.
"""

import importlib.util
import os

import numpy as np
import pytest

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

REPO = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
MESHES_PY = os.path.join(REPO, "Python", "vtkdec", "meshes.py")
DATA_DIR = os.path.join(REPO, "Data")


def _load_meshes():
    spec = importlib.util.spec_from_file_location("vtkdec_meshes_under_test",
                                                  MESHES_PY)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


meshes = _load_meshes()


# ---------------------------------------------------------------------------
# Helpers computed independently from the triangle arrays
# ---------------------------------------------------------------------------

def directed_edges(tris):
    """All directed edges (a->b, b->c, c->a), shape (3m, 2)."""
    return np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]],
                           tris[:, [2, 0]]])


def edge_counts(tris):
    """Unique undirected edges and how many triangles share each."""
    undirected = np.sort(directed_edges(tris), axis=1)
    return np.unique(undirected, axis=0, return_counts=True)


def topology(tris):
    """Return (V_used, E, F, number of boundary edges)."""
    edges, counts = edge_counts(tris)
    n_vertices = len(np.unique(tris))
    return n_vertices, len(edges), len(tris), int(np.sum(counts == 1))


def euler_characteristic(points, tris):
    _, n_edges, n_faces, _ = topology(tris)
    return len(points) - n_edges + n_faces


def max_directed_multiplicity(tris):
    _, counts = np.unique(directed_edges(tris), axis=0, return_counts=True)
    return counts.max()


def count_boundary_loops(tris):
    """Number of closed boundary loops (each boundary vertex has degree 2)."""
    edges, counts = edge_counts(tris)
    boundary = edges[counts == 1]
    if len(boundary) == 0:
        return 0
    # Union-find over boundary vertices.
    verts = np.unique(boundary)
    parent = {int(v): int(v) for v in verts}

    def find(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in boundary:
        ra, rb = find(int(a)), find(int(b))
        if ra != rb:
            parent[ra] = rb
    return len({find(int(v)) for v in verts})


def signed_volume(points, tris):
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    return np.einsum("ij,ij->", a, np.cross(b, c)) / 6.0


def face_normals(points, tris):
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    return np.cross(b - a, c - a)


def triangle_angles(points, tris):
    """Interior angles in degrees, shape (m, 3)."""
    p = points[tris]
    angles = []
    for k in range(3):
        u = p[:, (k + 1) % 3] - p[:, k]
        v = p[:, (k + 2) % 3] - p[:, k]
        cos = np.einsum("ij,ij->i", u, v) / (
            np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
    return np.stack(angles, axis=1)


def check_triangle_polydata(pd):
    """Common structural checks; return (points, tris)."""
    assert isinstance(pd, vtkPolyData)
    assert pd.GetPoints().GetDataType() == 11  # VTK_DOUBLE
    assert pd.GetNumberOfPolys() == pd.GetNumberOfCells()
    points, tris = meshes.to_arrays(pd)
    assert points.shape == (pd.GetNumberOfPoints(), 3)
    assert tris.shape == (pd.GetNumberOfCells(), 3)
    # Every point is used, no degenerate triangles.
    assert len(np.unique(tris)) == len(points)
    assert np.all(tris[:, 0] != tris[:, 1])
    assert np.all(tris[:, 1] != tris[:, 2])
    assert np.all(tris[:, 2] != tris[:, 0])
    assert np.all(np.linalg.norm(face_normals(points, tris), axis=1) > 0)
    # Manifold and consistently oriented: each directed edge at most once.
    assert max_directed_multiplicity(tris) == 1
    assert edge_counts(tris)[1].max() <= 2
    return points, tris


# ---------------------------------------------------------------------------
# Generators
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("level", [0, 1, 2, 3, 4])
def test_icosphere(level):
    radius = 2.5
    points, tris = check_triangle_polydata(meshes.icosphere(level, radius))
    assert len(tris) == 20 * 4 ** level
    assert len(points) == 10 * 4 ** level + 2
    n_vertices, n_edges, n_faces, n_boundary = topology(tris)
    assert n_edges == 30 * 4 ** level
    assert n_boundary == 0
    assert euler_characteristic(points, tris) == 2
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), radius,
                               rtol=1e-12)
    volume = signed_volume(points, tris)
    assert volume > 0
    assert volume < 4.0 / 3.0 * np.pi * radius ** 3
    # Each face normal points away from the origin.
    centroids = points[tris].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(points, tris),
                            centroids) > 0)


def test_icosphere_volume_converges():
    p3, t3 = meshes.to_arrays(meshes.icosphere(3))
    p5, t5 = meshes.to_arrays(meshes.icosphere(5))
    exact = 4.0 / 3.0 * np.pi
    err3 = abs(signed_volume(p3, t3) - exact)
    err5 = abs(signed_volume(p5, t5) - exact)
    # Second-order convergence: error drops ~4x per level.
    assert err5 < err3 / 10.0
    assert err5 < 3e-3


def test_icosphere_invalid_level():
    with pytest.raises(ValueError):
        meshes.icosphere(-1)


@pytest.mark.parametrize("n_major,n_minor", [(48, 24), (5, 3), (7, 11)])
def test_torus(n_major, n_minor):
    R, r = 1.0, 0.4
    pd = meshes.torus(R, r, n_major, n_minor)
    points, tris = check_triangle_polydata(pd)
    assert len(points) == n_major * n_minor
    assert len(tris) == 2 * n_major * n_minor
    assert topology(tris)[3] == 0
    assert euler_characteristic(points, tris) == 0
    # Points on the torus surface.
    rho = np.hypot(points[:, 0], points[:, 1])
    np.testing.assert_allclose(np.hypot(rho - R, points[:, 2]), r,
                               atol=1e-12)
    assert signed_volume(points, tris) > 0
    # Outward: normal agrees with direction from the tube centre line.
    centroids = points[tris].mean(axis=1)
    crho = np.hypot(centroids[:, 0], centroids[:, 1])
    core = np.stack([R * centroids[:, 0] / crho, R * centroids[:, 1] / crho,
                     np.zeros(len(crho))], axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(points, tris),
                            centroids - core) > 0)


def test_torus_default_volume():
    points, tris = meshes.to_arrays(meshes.torus())
    exact = 2.0 * np.pi ** 2 * 1.0 * 0.4 ** 2
    assert signed_volume(points, tris) == pytest.approx(exact, rel=0.02)


@pytest.mark.parametrize("n_rings,n_sectors", [(8, 6), (1, 6), (5, 4),
                                               (12, 7)])
def test_disk(n_rings, n_sectors):
    points, tris = check_triangle_polydata(meshes.disk(n_rings, n_sectors))
    assert len(points) == 1 + n_sectors * n_rings * (n_rings + 1) // 2
    assert len(tris) == n_sectors * n_rings ** 2
    assert euler_characteristic(points, tris) == 1
    assert topology(tris)[3] == n_sectors * n_rings
    assert count_boundary_loops(tris) == 1
    np.testing.assert_array_equal(points[:, 2], 0.0)
    assert np.linalg.norm(points[:, :2], axis=1).max() == pytest.approx(1.0)
    assert np.all(face_normals(points, tris)[:, 2] > 0)
    area = 0.5 * face_normals(points, tris)[:, 2].sum()
    assert area < np.pi


def test_disk_quality():
    points, tris = meshes.to_arrays(meshes.disk())
    angles = triangle_angles(points, tris)
    assert angles.min() > 30.0
    assert angles.max() < 110.0


@pytest.mark.parametrize("level", [0, 1, 2, 3, 4])
def test_hemisphere(level):
    points, tris = check_triangle_polydata(meshes.hemisphere(level))
    assert euler_characteristic(points, tris) == 1
    assert count_boundary_loops(tris) == 1
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), 1.0,
                               rtol=1e-12)
    assert points[:, 2].min() >= 0.0
    # Boundary vertices lie on the equator.
    edges, counts = edge_counts(tris)
    boundary_vertices = np.unique(edges[counts == 1])
    np.testing.assert_array_equal(points[boundary_vertices, 2], 0.0)
    # Outward orientation: normals point away from the centre.
    centroids = points[tris].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(points, tris),
                            centroids) > 0)
    # Cone volume over the cap is positive (outward).
    assert signed_volume(points, tris) > 0


def test_hemisphere_default_counts_and_quality():
    points, tris = meshes.to_arrays(meshes.hemisphere())
    assert (len(points), len(tris), topology(tris)[3]) == (180, 326, 32)
    angles = triangle_angles(points, tris)
    assert angles.min() > 30.0
    assert angles.max() < 110.0


@pytest.mark.parametrize("n", [12, 2, 7])
def test_obtuse_grid(n):
    points, tris = check_triangle_polydata(meshes.obtuse_grid(n))
    assert len(points) == (n + 1) ** 2
    assert len(tris) == 2 * n ** 2
    assert euler_characteristic(points, tris) == 1
    assert topology(tris)[3] == 4 * n
    assert count_boundary_loops(tris) == 1
    np.testing.assert_array_equal(points[:, 2], 0.0)
    assert np.all(face_normals(points, tris)[:, 2] > 0)
    # The domain is still the unit square.
    area = 0.5 * face_normals(points, tris)[:, 2].sum()
    assert area == pytest.approx(1.0)
    assert points[:, :2].min() == pytest.approx(0.0)
    assert points[:, :2].max() == pytest.approx(1.0)


def test_obtuse_grid_is_obtuse_heavy():
    points, tris = meshes.to_arrays(meshes.obtuse_grid())
    max_angle = triangle_angles(points, tris).max(axis=1)
    assert np.mean(max_angle > 90.0 + 1e-6) > 0.3
    assert np.any(max_angle > 120.0)
    assert np.all(max_angle < 150.0)
    # Some interior edges have a negative cotan weight
    # (sum of cotangents of the two opposite angles).
    p = points[tris]
    cot = np.empty(tris.shape)
    for k in range(3):
        u = p[:, (k + 1) % 3] - p[:, k]
        v = p[:, (k + 2) % 3] - p[:, k]
        cot[:, k] = np.einsum("ij,ij->i", u, v) / np.abs(np.cross(u, v)[:, 2])
    # Edge opposite to corner k is (k+1, k+2).
    opposite = np.concatenate([tris[:, [1, 2]], tris[:, [2, 0]],
                               tris[:, [0, 1]]])
    keys, inverse = np.unique(np.sort(opposite, axis=1), axis=0,
                              return_inverse=True)
    weights = np.bincount(inverse.ravel(),
                          weights=np.concatenate([cot[:, 0], cot[:, 1],
                                                  cot[:, 2]]))
    assert np.sum(weights < 0) > 0.1 * len(keys)


def test_obtuse_grid_rejects_fold_over():
    with pytest.raises(ValueError):
        meshes.obtuse_grid(4, shear=20.0)


def test_obtuse_grid_shear_zero_is_right_triangles():
    points, tris = meshes.to_arrays(meshes.obtuse_grid(6, shear=0.0))
    np.testing.assert_allclose(triangle_angles(points, tris).max(axis=1),
                               90.0)


def test_single_triangle():
    points, tris = check_triangle_polydata(meshes.single_triangle())
    np.testing.assert_array_equal(points, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(tris, [[0, 1, 2]])
    assert topology(tris)[3] == 3
    assert euler_characteristic(points, tris) == 1


@pytest.mark.parametrize("factory", [meshes.single_triangle,
                                     lambda: meshes.icosphere(2),
                                     meshes.torus, meshes.disk])
def test_reversed_copy(factory):
    pd = factory()
    rev = meshes.reversed_copy(pd)
    points, tris = meshes.to_arrays(pd)
    rpoints, rtris = check_triangle_polydata(rev)
    np.testing.assert_array_equal(points, rpoints)
    np.testing.assert_array_equal(rtris, tris[:, ::-1])
    # Original untouched.
    np.testing.assert_array_equal(meshes.to_arrays(pd)[1], tris)
    assert signed_volume(rpoints, rtris) == pytest.approx(
        -signed_volume(points, tris))


def test_reversed_copy_general_polygons():
    pd = meshes.from_arrays(np.eye(3), [[0, 1, 2]])
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    cells = vtkCellArray()
    cells.InsertNextCell(4, [0, 1, 2, 3])
    cells.InsertNextCell(3, [4, 5, 6])
    pd.SetPolys(cells)
    rev = meshes.reversed_copy(pd)
    ids = rev.GetCell(0).GetPointIds()
    assert [ids.GetId(i) for i in range(4)] == [3, 2, 1, 0]
    ids = rev.GetCell(1).GetPointIds()
    assert [ids.GetId(i) for i in range(3)] == [6, 5, 4]


# ---------------------------------------------------------------------------
# Conversion helpers
# ---------------------------------------------------------------------------

def test_from_to_arrays_roundtrip():
    rng = np.random.default_rng(0)
    points = rng.random((10, 3))
    tris = rng.integers(0, 10, size=(7, 3))
    pd = meshes.from_arrays(points, tris)
    assert pd.GetNumberOfPoints() == 10
    assert pd.GetNumberOfPolys() == 7
    p2, t2 = meshes.to_arrays(pd)
    np.testing.assert_array_equal(p2, points)
    np.testing.assert_array_equal(t2, tris)
    assert p2.dtype == np.float64 and t2.dtype == np.int64
    # Deep copies in both directions.
    points[0] = -1.0
    assert meshes.to_arrays(pd)[0][0, 0] != -1.0


def test_from_arrays_validation():
    with pytest.raises(ValueError):
        meshes.from_arrays(np.zeros((3, 2)), [[0, 1, 2]])
    with pytest.raises(ValueError):
        meshes.from_arrays(np.zeros((3, 3)), [[0, 1, 3]])
    with pytest.raises(ValueError):
        meshes.from_arrays(np.zeros((3, 3)), [[0, 1, -1]])
    with pytest.raises(ValueError):
        meshes.from_arrays(np.zeros((4, 3)), [[0, 1, 2, 3]])
    with pytest.raises(ValueError):
        meshes.from_arrays(np.zeros((3, 3)), [[0.0, 1.0, 2.0]])
    empty = meshes.from_arrays(np.zeros((0, 3)), np.zeros((0, 3), int))
    assert empty.GetNumberOfCells() == 0


def test_to_arrays_rejects_non_triangles():
    from vtkmodules.vtkFiltersSources import vtkPlaneSource
    plane = vtkPlaneSource()
    plane.Update()
    with pytest.raises(ValueError):
        meshes.to_arrays(plane.GetOutput())  # quads
    from vtkmodules.vtkFiltersSources import vtkLineSource
    line = vtkLineSource()
    line.Update()
    with pytest.raises(ValueError):
        meshes.to_arrays(line.GetOutput())  # line cells


def test_icosphere_level8_size():
    pd = meshes.icosphere(8)
    assert pd.GetNumberOfCells() == 1310720
    assert pd.GetNumberOfPoints() == 655362


# ---------------------------------------------------------------------------
# Stored data files
# ---------------------------------------------------------------------------

DATA_FILES = {
    "sphere_ico3.vtp": (lambda: meshes.icosphere(3), 2, 0),
    "torus.vtp": (meshes.torus, 0, 0),
    "hemisphere.vtp": (meshes.hemisphere, 1, None),
    "disk.vtp": (meshes.disk, 1, None),
    "obtuse_grid.vtp": (meshes.obtuse_grid, 1, None),
}


@pytest.mark.parametrize("name", sorted(DATA_FILES))
def test_data_file(name):
    path = os.path.join(DATA_DIR, name)
    assert os.path.isfile(path), "run Data/generate_data.py"
    assert os.path.getsize(path) < 200 * 1024
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput()
    factory, chi, n_boundary = DATA_FILES[name]
    expected = factory()
    assert pd.GetNumberOfPoints() == expected.GetNumberOfPoints()
    assert pd.GetNumberOfCells() == expected.GetNumberOfCells()
    points, tris = check_triangle_polydata(pd)
    assert euler_characteristic(points, tris) == chi
    if n_boundary is not None:
        assert topology(tris)[3] == n_boundary
    else:
        assert count_boundary_loops(tris) == 1
    epoints, etris = meshes.to_arrays(expected)
    np.testing.assert_allclose(points, epoints)
    np.testing.assert_array_equal(tris, etris)
