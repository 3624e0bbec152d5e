"""Exact identities of the DEC operators on the project's meshes.

References are computed here from coordinates with numpy (areas, cotangents,
edge tables); nothing is copied from the code under test.
"""
import os

import numpy as np
import pytest
import scipy.sparse as sp

import vtkdec
from vtkdec import meshes
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

DATA = os.path.join(os.environ.get("VTKDEC_SOURCE_DIR") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", ".."), "Data")


def read_data(name):
    """A mesh the project ships in Data/ (written by Data/generate_data.py)."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name))
    reader.Update()
    return reader.GetOutput()


# Closed genus 0, genus 1, with boundary (curved and flat), obtuse-heavy.
MESHES = {
    "sphere_ico3.vtp": lambda: read_data("sphere_ico3.vtp"),
    "torus.vtp": lambda: read_data("torus.vtp"),
    "hemisphere.vtp": lambda: read_data("hemisphere.vtp"),
    "disk.vtp": lambda: read_data("disk.vtp"),
    "obtuse_grid.vtp": lambda: read_data("obtuse_grid.vtp"),
}
DUAL_TYPES = ["barycentric", "circumcentric", "incentric"]


def reference_edges(triangles):
    """Sorted unique (i < j) edges of a triangle array."""
    e = np.concatenate([triangles[:, [1, 2]], triangles[:, [2, 0]], triangles[:, [0, 1]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def triangle_areas(points, triangles):
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def cotan_stiffness(points, triangles):
    """The cotan matrix K = sum over corners of cot/2 on the opposite edge."""
    n = len(points)
    rows, cols, vals = [], [], []
    for k in range(3):
        i, j, o = triangles[:, (k + 1) % 3], triangles[:, (k + 2) % 3], triangles[:, k]
        u, w = points[i] - points[o], points[j] - points[o]
        cot = np.einsum("ij,ij->i", u, w) / np.linalg.norm(np.cross(u, w), axis=1)
        half = 0.5 * cot
        rows += [i, j, i, j]
        cols += [j, i, i, j]
        vals += [-half, -half, half, half]
    return sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))


@pytest.fixture(params=sorted(MESHES))
def mesh(request):
    pd = MESHES[request.param]()
    assert pd.GetNumberOfPolys() > 0, request.param
    points, triangles = meshes.to_arrays(pd)
    return request.param, pd, points, triangles


def test_edge_table_is_sorted_unique_and_canonical(mesh):
    _, pd, _, triangles = mesh
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(pd)
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    from vtkmodules.util.numpy_support import vtk_to_numpy
    edges = vtkIdTypeArray()
    complex_.GetEdges(edges)
    table = vtk_to_numpy(edges).reshape(-1, 2)
    np.testing.assert_array_equal(table, reference_edges(triangles))


def test_d1_d0_is_exactly_zero(mesh):
    _, pd, _, _ = mesh
    ops = vtkdec.operators(pd)
    product = (ops.d1 @ ops.d0).tocsr()
    product.eliminate_zeros()
    assert product.nnz == 0
    # Integer entries: the boundary operators are exact.
    assert set(np.unique(ops.d0.data)) <= {-1.0, 1.0}
    assert set(np.unique(ops.d1.data)) <= {-1.0, 1.0}


def test_laplacian_is_symmetric_and_kills_constants(mesh):
    _, pd, _, _ = mesh
    for dual in DUAL_TYPES:
        lap = vtkdec.operators(pd, dual_type=dual).laplacian
        assert abs(lap - lap.T).max() < 1e-12
        assert np.abs(lap @ np.ones(lap.shape[0])).max() < 1e-12


def test_circumcentric_laplacian_is_the_cotan_matrix(mesh):
    _, pd, points, triangles = mesh
    ops = vtkdec.operators(pd, dual_type="circumcentric")
    stiffness = (ops.d0.T @ ops.star1 @ ops.d0).tocsr()
    reference = cotan_stiffness(points, triangles)
    assert abs(stiffness - reference).max() < 1e-11
    assert abs(ops.laplacian + reference).max() < 1e-11


def test_dual_areas_partition_the_surface(mesh):
    name, pd, points, triangles = mesh
    total = triangle_areas(points, triangles).sum()
    for dual in DUAL_TYPES:
        star0 = vtkdec.operators(pd, dual_type=dual).star0.diagonal()
        assert abs(star0.sum() - total) < 1e-12 * max(1.0, total), (name, dual)
    # Barycentric: a third of every incident triangle.
    areas = triangle_areas(points, triangles)
    third = np.zeros(len(points))
    for k in range(3):
        np.add.at(third, triangles[:, k], areas / 3.0)
    star0 = vtkdec.operators(pd, dual_type="barycentric").star0.diagonal()
    np.testing.assert_allclose(star0, third, rtol=1e-12, atol=1e-15)


def test_star2_is_inverse_area(mesh):
    _, pd, points, triangles = mesh
    star2 = vtkdec.operators(pd).star2.diagonal()
    np.testing.assert_allclose(star2, 1.0 / triangle_areas(points, triangles), rtol=1e-12)


def test_mixed_mass_equals_voronoi_without_obtuse_triangles():
    pd = meshes.icosphere(3)  # no obtuse triangle
    ops = vtkdec.operators(pd, dual_type="circumcentric")
    np.testing.assert_allclose(ops.mixed_mass.diagonal(), ops.star0.diagonal(), rtol=1e-12)


def test_circumcentric_star1_is_negative_on_non_delaunay_edges():
    pd = meshes.obtuse_grid()
    points, triangles = meshes.to_arrays(pd)
    ops = vtkdec.operators(pd, dual_type="circumcentric")
    reference = cotan_stiffness(points, triangles)
    # Off-diagonal of the cotan matrix is -w: positive entries mean negative weights.
    edges = reference_edges(triangles)
    weights = -np.asarray(reference[edges[:, 0], edges[:, 1]]).ravel()
    lengths = np.linalg.norm(points[edges[:, 1]] - points[edges[:, 0]], axis=1)
    star1 = ops.star1.diagonal()
    assert (weights < 0).sum() > 10
    np.testing.assert_allclose(star1, weights, rtol=1e-10, atol=1e-13)
    assert np.all(np.sign(star1[weights < -1e-9]) < 0)
    assert lengths.min() > 0


def test_signs_of_boundary_operators_on_one_triangle():
    pd = meshes.single_triangle()  # triangle (0, 1, 2)
    ops = vtkdec.operators(pd)
    # Edges sorted: (0,1), (0,2), (1,2); d0 row e = (i, j): -1 at i, +1 at j.
    np.testing.assert_array_equal(
        ops.d0.toarray(), [[-1, 1, 0], [-1, 0, 1], [0, -1, 1]])
    # Boundary of (0,1,2) = [0,1] + [1,2] + [2,0] = e01 + e12 - e02.
    np.testing.assert_array_equal(ops.d1.toarray(), [[1, -1, 1]])


def test_signs_flip_on_the_reversed_triangle():
    pd = meshes.reversed_copy(meshes.single_triangle())  # triangle (2, 1, 0)
    ops = vtkdec.operators(pd)
    np.testing.assert_array_equal(
        ops.d0.toarray(), [[-1, 1, 0], [-1, 0, 1], [0, -1, 1]])
    np.testing.assert_array_equal(ops.d1.toarray(), [[-1, 1, -1]])


def test_right_triangle_hypotenuse_has_zero_circumcentric_star():
    # Circumcenter of a right triangle is the hypotenuse midpoint: dual half-edge 0.
    ops = vtkdec.operators(meshes.single_triangle(), dual_type="circumcentric")
    star1 = ops.star1.diagonal()  # edges (0,1), (0,2), (1,2)
    assert abs(star1[2]) < 1e-15
    # Legs: (|e|/2) cot(45 deg) / |e| = 1/2.
    np.testing.assert_allclose(star1[:2], [0.5, 0.5], rtol=1e-14)


def coo_operator(complex_, code, dual):
    """An operator through GetOperator's triplets, assembled by scipy (sums duplicates)."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray
    from vtkmodules.util.numpy_support import vtk_to_numpy
    rows, cols, vals = vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray()
    assert complex_.GetOperator(code, dual, rows, cols, vals)
    shape = (complex_.GetOperatorRows(code), complex_.GetOperatorColumns(code))
    if vals.GetNumberOfTuples() == 0:
        return sp.csr_matrix(shape)
    return sp.csr_matrix(
        (vtk_to_numpy(vals), (vtk_to_numpy(rows), vtk_to_numpy(cols))), shape=shape)


@pytest.mark.parametrize("index_array", ["vtkIdTypeArray", "vtkTypeInt32Array"])
def test_csr_form_of_every_operator_is_canonical_and_equals_its_triplets(mesh, index_array):
    """GetOperatorCSR, with 64- or 32-bit indices (the latter is what vtkdec.operators hands to
    scipy without a copy), gives sorted, duplicate-free rows and the same matrix as
    GetOperator's triplets."""
    from vtkmodules import vtkCommonCore
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.util.numpy_support import vtk_to_numpy
    vtkIdTypeArray = getattr(vtkCommonCore, index_array)
    _, pd, _, _ = mesh
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(pd)
    C = vtkdec.vtkDECComplex
    for code in (C.D0, C.D1, C.Star0, C.Star1, C.Star2, C.Laplacian, C.Mass, C.MixedMass):
        for dual in (C.Barycentric, C.Circumcentric, C.Incentric):
            offsets, cols, vals = vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray()
            assert complex_.GetOperatorCSR(code, dual, offsets, cols, vals)
            shape = (complex_.GetOperatorRows(code), complex_.GetOperatorColumns(code))
            indptr, indices = vtk_to_numpy(offsets), vtk_to_numpy(cols)
            assert len(indptr) == shape[0] + 1 and indptr[0] == 0
            assert indptr[-1] == len(indices) == vals.GetNumberOfTuples()
            for r in range(shape[0]):
                row = indices[indptr[r]:indptr[r + 1]]
                assert np.all(np.diff(row) > 0), (code, r)  # ascending, no duplicate
            csr = sp.csr_matrix((vtk_to_numpy(vals), indices, indptr), shape=shape)
            difference = csr - coo_operator(complex_, code, dual)
            assert difference.nnz == 0 or abs(difference).max() == 0.0, (code, dual)


def test_csr_form_refuses_what_get_operator_refuses():
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(meshes.icosphere(1))
    arrays = (vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray())
    shown = complex_.GetGlobalWarningDisplay()  # a process-wide switch: put it back
    complex_.GlobalWarningDisplayOff()
    try:
        assert not complex_.GetOperatorCSR(99, vtkdec.vtkDECComplex.Circumcentric, *arrays)
        assert not complex_.GetOperatorCSR(vtkdec.vtkDECComplex.Laplacian, 7, *arrays)
    finally:
        complex_.SetGlobalWarningDisplay(shown)


def fan(count):
    """A disk of `count` triangles around vertex 0, numbered in shuffled order."""
    angles = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    rim = np.random.default_rng(3).permutation(count) + 1  # the id of the k-th rim point
    points = np.zeros((count + 1, 3))
    points[rim] = np.c_[np.cos(angles), np.sin(angles), 0 * angles]
    triangles = np.array([[0, rim[k], rim[(k + 1) % count]] for k in range(count)])
    return meshes.from_arrays(points, triangles), triangles


@pytest.mark.parametrize("count", [5, 33, 400])
def test_edges_of_a_high_valence_vertex_are_sorted_and_incident_triangles_ascend(count):
    """The edge sort takes another path for a vertex of valence over 32: the same table."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pd, triangles = fan(count)
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(pd)
    edges = vtkIdTypeArray()
    complex_.GetEdges(edges)
    np.testing.assert_array_equal(vtk_to_numpy(edges).reshape(-1, 2), reference_edges(triangles))
    ops = vtkdec.operators(pd)
    assert (ops.d1 @ ops.d0).count_nonzero() == 0
    # Every spoke (0, j) lies on exactly two triangles; the rim edges on one.
    degree = np.asarray(abs(ops.d1).sum(axis=0)).ravel()
    table = vtk_to_numpy(edges).reshape(-1, 2)
    np.testing.assert_array_equal(degree, np.where(table[:, 0] == 0, 2, 1))
