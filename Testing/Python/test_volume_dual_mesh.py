"""vtkDECVolumeDualMesh: the dual graph's points (centroids, circumcenters equidistant from the
four corners, boundary triangle centers), one line per triangle with its length and
orientation, the data carried over, and the refusals; references computed here from the
coordinates."""
import itertools

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import VTK_LINE

import dectest

BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC = 0, 1, 2


def faces_of(tets):
    """Sorted triangles, their tetrahedra and the opposite corners, from the tetrahedra."""
    triangles = {}
    for t, tet in enumerate(tets):
        for k in range(4):
            face = tuple(sorted(tet[c] for c in range(4) if c != k))
            triangles.setdefault(face, []).append((t, tet[k]))
    keys = sorted(triangles)
    return np.array(keys), [triangles[key] for key in keys]


def triangle_circumcenter(a, b, c):
    u, v = b - a, c - a
    w = np.cross(u, v)
    return a + (np.dot(u, u) * np.cross(v, w) + np.dot(v, v) * np.cross(w, u)) / (2 * np.dot(w, w))


def dual_mesh(grid, dual_type=None):
    f = vtkdec.vtkDECVolumeDualMesh()
    f.SetInputData(grid)
    if dual_type is not None:
        f.SetDualType(dual_type)
    return dectest.run_filter(f)


def arrays(out):
    points = vtk_to_numpy(out.GetPoints().GetData())
    lines = vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 2)
    cell = lambda name: vtk_to_numpy(out.GetCellData().GetArray(name))
    return points, lines, cell


@pytest.fixture(scope="module")
def box():
    points, tets = meshes.grid_to_arrays(meshes.tetrahedral_box(3))
    points = points + np.random.default_rng(11).uniform(-0.25, 0.25, points.shape) / 3
    return meshes.grid_from_arrays(points, tets), points, tets


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, CIRCUMCENTRIC])
def test_one_point_per_tetrahedron_and_boundary_triangle_one_line_per_triangle(box, dual_type):
    grid, points, tets = box
    triangles, incident = faces_of(tets)
    boundary = np.array([len(i) == 1 for i in incident])
    out, errors, warnings = dual_mesh(grid, dual_type)
    assert not errors and not warnings
    assert out.GetNumberOfPoints() == len(tets) + boundary.sum()
    assert out.GetNumberOfCells() == len(triangles)
    assert all(out.GetCellType(c) == VTK_LINE for c in range(out.GetNumberOfCells()))
    tet_ids = vtk_to_numpy(out.GetPointData().GetArray("TetrahedronId"))
    np.testing.assert_array_equal(tet_ids, np.r_[np.arange(len(tets)), -np.ones(boundary.sum())])
    _, _, cell = arrays(out)
    np.testing.assert_array_equal(cell("TriangleId"), np.arange(len(triangles)))
    np.testing.assert_array_equal(
        vtk_to_numpy(out.GetFieldData().GetArray("DECTriangles")).reshape(-1, 3), triangles)


def test_barycentric_points_are_the_centroids_and_boundary_centroids(box):
    grid, points, tets = box
    triangles, incident = faces_of(tets)
    boundary = [f for f, i in enumerate(incident) if len(i) == 1]
    out, errors, _ = dual_mesh(grid)           # Barycentric is the default
    assert not errors
    dual_points, _, _ = arrays(out)
    np.testing.assert_allclose(dual_points[:len(tets)], points[tets].mean(axis=1), atol=1e-14)
    np.testing.assert_allclose(dual_points[len(tets):], points[triangles[boundary]].mean(axis=1),
                               atol=1e-14)


def test_circumcenters_are_equidistant_from_the_four_corners(box):
    grid, points, tets = box
    triangles, incident = faces_of(tets)
    boundary = [f for f, i in enumerate(incident) if len(i) == 1]
    out, errors, _ = dual_mesh(grid, CIRCUMCENTRIC)
    assert not errors
    dual_points, _, _ = arrays(out)
    distances = np.linalg.norm(points[tets] - dual_points[:len(tets), None, :], axis=2)
    np.testing.assert_allclose(distances, distances[:, :1].repeat(4, axis=1), rtol=1e-10)
    # Boundary centers: in the triangle's plane, equidistant from its three corners.
    corners = points[triangles[boundary]]
    centers = dual_points[len(tets):]
    d = np.linalg.norm(corners - centers[:, None, :], axis=2)
    np.testing.assert_allclose(d, d[:, :1].repeat(3, axis=1), rtol=1e-10)
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    np.testing.assert_allclose(np.einsum("ij,ij->i", centers - corners[:, 0], normals), 0.0,
                               atol=1e-13)


def test_lines_join_the_tetrahedra_of_each_triangle(box):
    grid, points, tets = box
    _, incident = faces_of(tets)
    out, errors, _ = dual_mesh(grid)
    assert not errors
    _, lines, _ = arrays(out)
    next_center = len(tets)
    for f, around in enumerate(incident):
        ends = set(lines[f])
        if len(around) == 2:
            assert ends == {around[0][0], around[1][0]}
        else:
            assert ends == {around[0][0], next_center}
            next_center += 1


def test_barycentric_lengths_are_the_bent_dual_edges(box):
    grid, points, tets = box
    triangles, incident = faces_of(tets)
    out, errors, _ = dual_mesh(grid)
    assert not errors
    dual_points, lines, cell = arrays(out)
    length = cell("DualEdgeLength")
    centroid_f = points[triangles].mean(axis=1)
    expected = np.array([sum(np.linalg.norm(points[tets[t]].mean(axis=0) - centroid_f[f])
                             for t, _ in around) for f, around in enumerate(incident)])
    np.testing.assert_allclose(length, expected, rtol=1e-12)
    straight = np.linalg.norm(dual_points[lines[:, 1]] - dual_points[lines[:, 0]], axis=1)
    boundary = np.array([len(i) == 1 for i in incident])
    # Boundary dual edges are straight: the length is the distance between the line's ends.
    np.testing.assert_allclose(length[boundary], straight[boundary], rtol=1e-12)
    # Interior ones bend at the triangle's centroid: never shorter than the straight line.
    assert (length[~boundary] >= straight[~boundary] * (1 - 1e-12)).all()
    assert (length[~boundary] > straight[~boundary] * (1 + 1e-6)).any()
    assert vtkdec.form_info(out.GetCellData().GetArray("DualEdgeLength")) == (1, True)


def test_circumcentric_lines_are_the_dual_edges_with_their_signed_lengths(box):
    grid, points, tets = box
    triangles, incident = faces_of(tets)
    out, errors, _ = dual_mesh(grid, CIRCUMCENTRIC)
    assert not errors
    dual_points, lines, cell = arrays(out)
    length = cell("DualEdgeLength")
    straight = np.linalg.norm(dual_points[lines[:, 1]] - dual_points[lines[:, 0]], axis=1)
    np.testing.assert_allclose(np.abs(length), straight, rtol=1e-9, atol=1e-12)
    # The sign: the signed distances of the circumcenters from the triangle, each positive on
    # its tetrahedron's side.
    signed = np.zeros(len(triangles))
    for f, around in enumerate(incident):
        a, b, c = points[triangles[f]]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        for t, opposite in around:
            side = n if np.dot(points[opposite] - a, n) > 0 else -n
            signed[f] += np.dot(dual_points[t] - triangle_circumcenter(a, b, c), side)
    np.testing.assert_allclose(length, signed, rtol=1e-9, atol=1e-12)
    assert (length < 0).any()


def test_lines_run_from_the_minus_to_the_plus_side(box):
    # Then d2^T u is u(end) - u(start) for a dual 0-form u, 0 outside the grid.
    grid, points, tets = box
    rng = np.random.default_rng(2)
    u = rng.standard_normal(len(tets))
    array = numpy_to_vtk(u, deep=1)
    array.SetName("u")
    grid.GetCellData().AddArray(array)
    out, errors, _ = dual_mesh(grid)
    grid.GetCellData().RemoveArray("u")
    assert not errors
    _, lines, _ = arrays(out)
    on_points = vtk_to_numpy(out.GetPointData().GetArray("u"))
    np.testing.assert_array_equal(on_points, np.r_[u, np.zeros(out.GetNumberOfPoints() - len(tets))])
    d2 = vtkdec.operators(grid).d2
    np.testing.assert_allclose(on_points[lines[:, 1]] - on_points[lines[:, 0]], d2.T @ u,
                               atol=1e-14)


def test_triangle_field_arrays_become_line_data(box):
    grid, points, tets = box
    triangles, _ = faces_of(tets)
    values = np.arange(len(triangles), dtype=float) * 0.5
    array = numpy_to_vtk(values, deep=1)
    array.SetName("w")
    grid.GetFieldData().AddArray(array)
    out, errors, _ = dual_mesh(grid)
    grid.GetFieldData().RemoveArray("w")
    assert not errors
    np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray("w")), values)


def test_incentric_is_refused_and_zero_volume_is_an_error():
    grid = meshes.tetrahedral_box(2)
    out, errors, _ = dual_mesh(grid, INCENTRIC)
    assert errors and "surfaces only" in errors[0]
    assert out.GetNumberOfPoints() == 0
    flat = meshes.grid_from_arrays(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]]),
                                   np.array([[0, 1, 2, 3]]))
    out, errors, _ = dual_mesh(flat, CIRCUMCENTRIC)
    assert errors and "zero volume" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_defaults():
    f = vtkdec.vtkDECVolumeDualMesh()
    assert f.GetDualType() == BARYCENTRIC
    with dectest.capture_vtk_messages(f) as messages:
        f.SetDualType(3)
    assert f.GetDualType() == BARYCENTRIC and messages.warnings
