"""vtkDECVolumeTopology: Betti numbers of balls, tunnels, cavities and disjoint pieces; chi and
the element counts against numpy counts of the tetrahedra's faces and edges; boundary flags."""
import itertools

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkDelaunay3D

import dectest

# The Kuhn split of a unit cube (corners numbered 4 x + 2 y + z), built here independently of
# vtkdec.meshes: six tetrahedra around the diagonal 0 -> 7.
KUHN = np.array([[0, 4, 6, 7], [0, 4, 5, 7], [0, 1, 5, 7],
                 [0, 1, 3, 7], [0, 2, 3, 7], [0, 2, 6, 7]])


def kuhn_grid(n, keep_cube=None):
    """(points, tets) of [0, n]^3 as n^3 Kuhn-split cubes, keeping cubes where keep_cube(i, j, k)."""
    g = np.arange(n + 1, dtype=float)
    points = np.array(list(itertools.product(g, g, g)))
    tets = []
    for i, j, k in itertools.product(range(n), repeat=3):
        if keep_cube is not None and not keep_cube(i, j, k):
            continue
        corners = [((i + a) * (n + 1) + (j + b)) * (n + 1) + (k + c)
                   for a in (0, 1) for b in (0, 1) for c in (0, 1)]
        tets.extend(np.array(corners)[KUHN])
    tets = np.array(tets)
    p = points[tets]
    det = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))
    tets[det < 0, 2], tets[det < 0, 3] = tets[det < 0, 3].copy(), tets[det < 0, 2].copy()
    used = np.unique(tets)
    remap = -np.ones(len(points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    return points[used], remap[tets]


def counts(tets):
    """(V, E, F, T, boundary triangles, boundary vertices) counted from the tetrahedra."""
    tets = np.sort(np.asarray(tets), axis=1)
    faces = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                            tets[:, [0, 1, 2]]])
    unique_faces, multiplicity = np.unique(faces, axis=0, return_counts=True)
    edges = np.unique(np.concatenate([tets[:, [a, b]] for a, b in
                                      itertools.combinations(range(4), 2)]), axis=0)
    boundary = unique_faces[multiplicity == 1]
    return (len(np.unique(tets)), len(edges), len(unique_faces), len(tets), len(boundary),
            np.unique(boundary))


def topology(grid, **properties):
    f = vtkdec.vtkDECVolumeTopology()
    f.SetInputData(grid)
    for name, value in properties.items():
        getattr(f, "Set" + name)(value)
    return dectest.run_filter(f)


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name))


def betti(out):
    return tuple(int(b) for b in field(out, "BettiNumbers").reshape(-1))


def check_counts(out, tets):
    v, e, f, t, nb, _ = counts(tets)
    assert int(field(out, "NumberOfVertices")[0]) == v
    assert int(field(out, "NumberOfEdges")[0]) == e
    assert int(field(out, "NumberOfTriangles")[0]) == f
    assert int(field(out, "NumberOfTetrahedra")[0]) == t
    assert int(field(out, "NumberOfBoundaryTriangles")[0]) == nb
    chi = v - e + f - t
    assert int(field(out, "EulerCharacteristic")[0]) == chi
    b = betti(out)
    assert b[0] - b[1] + b[2] - b[3] == chi


def test_ball_is_1_0_0_0_with_its_boundary_vertices():
    grid = meshes.tetrahedral_box(4, jitter=0.3, seed=2)
    points, tets = meshes.grid_to_arrays(grid)
    out, errors, warnings = topology(grid)
    assert not errors and not warnings
    assert betti(out) == (1, 0, 0, 0)
    check_counts(out, tets)
    assert int(field(out, "NumberOfComponents")[0]) == 1
    assert int(field(out, "BoundaryComponents")[0]) == 1
    on_cube_faces = np.any((points == 0) | (points == 1), axis=1)
    flags = vtk_to_numpy(out.GetPointData().GetArray("IsBoundaryVertex"))
    np.testing.assert_array_equal(flags, on_cube_faces.astype(np.uint8))
    _, _, _, _, _, boundary_vertices = counts(tets)
    np.testing.assert_array_equal(np.flatnonzero(flags), boundary_vertices)
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPointData().GetArray("ComponentId")), 0)
    # The input passes through, with the tables of the volume filters.
    assert out.GetNumberOfCells() == len(tets)
    assert out.GetFieldData().GetArray("DECTriangles") is not None


@pytest.mark.parametrize("builder, expected, boundary_components", [
    (meshes.tetrahedral_box_with_tunnel, (1, 1, 0, 0), 1),
    (meshes.tetrahedral_box_with_cavity, (1, 0, 1, 0), 2),
])
def test_tunnel_and_cavity(builder, expected, boundary_components):
    grid = builder(6)
    _, tets = meshes.grid_to_arrays(grid)
    out, errors, warnings = topology(grid)
    assert not errors and not warnings
    assert betti(out) == expected
    assert int(field(out, "BoundaryComponents")[0]) == boundary_components
    check_counts(out, tets)


def test_two_disjoint_boxes():
    points, tets = meshes.grid_to_arrays(meshes.tetrahedral_box(3))
    grid = meshes.grid_from_arrays(np.r_[points, points + [2.0, 0.0, 0.0]],
                                   np.r_[tets, tets + len(points)])
    out, errors, warnings = topology(grid)
    assert not errors and not warnings
    assert betti(out) == (2, 0, 0, 0)
    assert int(field(out, "NumberOfComponents")[0]) == 2
    assert int(field(out, "BoundaryComponents")[0]) == 2
    check_counts(out, np.r_[tets, tets + len(points)])
    component = vtk_to_numpy(out.GetPointData().GetArray("ComponentId"))
    np.testing.assert_array_equal(component, np.repeat([0, 1], len(points)))


def test_box_with_two_tunnels():
    # Two columns of cubes along z removed from a 5 x 5 x 3 block (cubes (1, 1) and (3, 3)).
    points, tets = kuhn_grid(5, keep_cube=lambda i, j, k: (i, j) not in ((1, 1), (3, 3)) and k < 3)
    out, errors, warnings = topology(meshes.grid_from_arrays(points, tets))
    assert not errors and not warnings
    assert betti(out) == (1, 2, 0, 0)
    assert int(field(out, "BoundaryComponents")[0]) == 1
    check_counts(out, tets)


def test_cube_shell_with_two_cavities_and_a_tunnel():
    # 7^3 cubes without two interior cubes (two cavities) and a column through the middle
    # (a tunnel): b = (1, 1, 2, 0).
    holes = {(1, 1, 1), (5, 5, 5)}
    points, tets = kuhn_grid(7, keep_cube=lambda i, j, k: (i, j, k) not in holes and (i, j) != (3, 3))
    out, errors, warnings = topology(meshes.grid_from_arrays(points, tets))
    assert not errors and not warnings
    assert betti(out) == (1, 1, 2, 0)
    assert int(field(out, "BoundaryComponents")[0]) == 3
    check_counts(out, tets)


def test_delaunay_of_random_points_is_a_ball():
    rng = np.random.default_rng(7)
    vpoints = vtkPoints()
    for p in rng.uniform(0.0, 1.0, (150, 3)):
        vpoints.InsertNextPoint(*p)
    cloud = vtkPolyData()
    cloud.SetPoints(vpoints)
    delaunay = vtkDelaunay3D()
    delaunay.SetInputData(cloud)
    delaunay.Update()
    grid = delaunay.GetOutput()
    assert grid.GetNumberOfCells() > 0
    out, errors, _ = topology(grid)
    assert not errors
    _, tets = meshes.grid_to_arrays(grid)
    assert betti(out) == (1, 0, 0, 0)
    assert int(field(out, "BoundaryComponents")[0]) == 1
    check_counts(out, tets)


def test_rank_budget_exceeded_reports_minus_one_with_a_warning():
    # A cavity leaves a closed surface after the collapses, whose rank needs work.
    out, errors, warnings = topology(meshes.tetrahedral_box_with_cavity(6), MaximumRankWork=0)
    assert not errors
    assert any("MaximumRankWork" in w for w in warnings)
    assert -1 in betti(out)


def test_a_cell_that_is_not_a_tetrahedron_is_an_error():
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid, VTK_HEXAHEDRON
    g = np.arange(2, dtype=float)
    pts = vtkPoints()
    for p in itertools.product(g, g, g):
        pts.InsertNextPoint(*p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    grid.InsertNextCell(VTK_HEXAHEDRON, 8, [0, 4, 6, 2, 1, 5, 7, 3])
    out, errors, _ = topology(grid)
    assert errors
    assert out.GetNumberOfCells() == 0
