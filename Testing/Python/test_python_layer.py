"""Tests for the numpy/scipy layer ``vtkdec.operators``, ``get_form``,
``set_form`` and ``form_info`` (Python/vtkdec/_forms.py).

References are computed here from the point coordinates and triangle
indices, independently of the C++ complex.
"""

import numpy as np
import pytest
import scipy.sparse

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkFiltersSources import vtkPlaneSource

import vtkdec
from vtkdec import vtkDECComplex


def unique_edges(tris):
    """Sorted (i < j) unique undirected edges of a triangle array."""
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def cotangent_star1(points, tris, edges):
    """(cot a + cot b) / 2 per edge, from the angles opposite it."""
    index = {tuple(e): k for k, e in enumerate(edges)}
    star1 = np.zeros(len(edges))
    for t in tris:
        for k in range(3):
            o, a, b = t[k], t[(k + 1) % 3], t[(k + 2) % 3]
            u, v = points[a] - points[o], points[b] - points[o]
            cot = np.dot(u, v) / np.linalg.norm(np.cross(u, v))
            star1[index[(min(a, b), max(a, b))]] += 0.5 * cot
    return star1


@pytest.fixture(scope="module")
def torus(meshes):
    return meshes.torus()


@pytest.fixture(scope="module")
def torus_ops(torus):
    return vtkdec.operators(torus)


def test_operator_shapes_on_torus(meshes, torus, torus_ops):
    points, tris = meshes.to_arrays(torus)
    V, E, F = len(points), len(unique_edges(tris)), len(tris)
    assert V - E + F == 0  # torus
    expected = {
        "d0": (E, V), "d1": (F, E), "star0": (V, V), "star1": (E, E),
        "star2": (F, F), "laplacian": (V, V), "mass": (V, V),
        "mixed_mass": (V, V),
    }
    assert torus_ops._fields == tuple(expected)
    for name, shape in expected.items():
        matrix = getattr(torus_ops, name)
        assert isinstance(matrix, scipy.sparse.csr_matrix), name
        assert matrix.shape == shape, name
        assert matrix.dtype == np.float64, name


def test_d1_d0_is_exactly_zero(torus_ops):
    product = (torus_ops.d1 @ torus_ops.d0).tocsr()
    product.eliminate_zeros()
    assert product.nnz == 0


def test_d0_follows_edge_orientation(meshes, torus, torus_ops):
    points, tris = meshes.to_arrays(torus)
    edges = unique_edges(tris)
    d0 = torus_ops.d0.toarray()
    rows = np.arange(len(edges))
    assert np.all(d0[rows, edges[:, 0]] == -1.0)
    assert np.all(d0[rows, edges[:, 1]] == 1.0)
    assert np.all(np.abs(d0).sum(axis=1) == 2.0)


def test_d1_signs_follow_triangle_orientation(meshes, torus, torus_ops):
    points, tris = meshes.to_arrays(torus)
    edges = unique_edges(tris)
    index = {tuple(e): k for k, e in enumerate(edges)}
    expected = scipy.sparse.lil_matrix((len(tris), len(edges)))
    for t, (a, b, c) in enumerate(tris):
        for i, j in ((a, b), (b, c), (c, a)):
            expected[t, index[(min(i, j), max(i, j))]] = 1.0 if i < j else -1.0
    assert abs(torus_ops.d1 - expected.tocsr()).max() == 0.0


def test_stars_match_coordinates(meshes, torus, torus_ops):
    points, tris = meshes.to_arrays(torus)
    edges = unique_edges(tris)
    p0, p1, p2 = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    np.testing.assert_allclose(torus_ops.star2.diagonal(), 1.0 / area, rtol=1e-12)
    np.testing.assert_allclose(torus_ops.star1.diagonal(),
                               cotangent_star1(points, tris, edges),
                               rtol=1e-10, atol=1e-12)
    # Closed surface: the dual areas tile the surface.
    assert torus_ops.star0.diagonal().sum() == pytest.approx(area.sum(), rel=1e-12)
    assert torus_ops.mixed_mass.diagonal().sum() == pytest.approx(area.sum(), rel=1e-12)


def test_laplacian_is_minus_d0t_star1_d0(torus_ops):
    o = torus_ops
    reference = -(o.d0.T @ o.star1 @ o.d0)
    assert abs(o.laplacian - reference).max() <= 1e-12 * abs(reference).max()
    assert abs(o.laplacian @ np.ones(o.laplacian.shape[0])).max() < 1e-12
    assert abs(o.mass - o.star0).max() == 0.0


def test_dual_type_names_and_ints_agree(meshes):
    pd = meshes.obtuse_grid()
    for name, code in (("barycentric", 0), ("circumcentric", 1), ("incentric", 2)):
        by_name = vtkdec.operators(pd, dual_type=name)
        by_int = vtkdec.operators(pd, dual_type=code)
        for a, b in zip(by_name, by_int):
            assert abs(a - b).max() == 0.0
    # Barycentric dual areas are a third of each incident triangle.
    points, tris = meshes.to_arrays(pd)
    p0, p1, p2 = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    third = np.zeros(len(points))
    for k in range(3):
        np.add.at(third, tris[:, k], area / 3.0)
    np.testing.assert_allclose(
        vtkdec.operators(pd, "barycentric").star0.diagonal(), third, rtol=1e-12)


@pytest.mark.parametrize("bad", ["voronoi", 3, -1, 1.5, None])
def test_unknown_dual_type_raises(meshes, bad):
    with pytest.raises(ValueError, match="dual_type"):
        vtkdec.operators(meshes.single_triangle(), dual_type=bad)


def test_quads_raise_value_error():
    plane = vtkPlaneSource()
    plane.SetResolution(3, 2)
    plane.Update()
    with pytest.raises(ValueError) as info:
        vtkdec.operators(plane.GetOutput())
    message = str(info.value)
    assert "cannot build" in message
    assert "4" in message or "triangle" in message


def test_degenerate_triangle_raises_value_error(meshes):
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]],
                            [[0, 1, 3], [0, 1, 2]])
    with pytest.raises(ValueError, match="zero area"):
        vtkdec.operators(pd)


# ---------------------------------------------------------------------------
# Forms
# ---------------------------------------------------------------------------

PLACEMENT = [
    # degree, dual, where it must be stored
    (0, False, "point"),
    (1, False, "field"),
    (2, False, "cell"),
    (0, True, "cell"),
    (1, True, "field"),
    (2, True, "point"),
]


def _attributes(pd, where):
    return {"point": pd.GetPointData(), "field": pd.GetFieldData(),
            "cell": pd.GetCellData()}[where]


@pytest.mark.parametrize("degree,dual,where", PLACEMENT)
def test_set_form_placement_and_round_trip(meshes, degree, dual, where):
    pd = meshes.disk()
    points, tris = meshes.to_arrays(pd)
    n = {"point": len(points), "field": len(unique_edges(tris)),
         "cell": len(tris)}[where]
    values = np.linspace(-1.0, 2.0, n)
    array = vtkdec.set_form(pd, "w", values, degree, dual=dual)
    for other in ("point", "field", "cell"):
        found = _attributes(pd, other).GetAbstractArray("w")
        if other == where:
            assert found is not None and found is array
        else:
            assert found is None, "form also stored in %s data" % other
    assert array.GetNumberOfTuples() == n
    assert vtkdec.form_info(array) == (degree, dual)
    np.testing.assert_array_equal(vtkdec.get_form(pd, "w"), values)
    np.testing.assert_array_equal(vtkdec.get_form(pd, "w", association=where), values)
    if where == "field":
        edges = pd.GetFieldData().GetAbstractArray("DECEdges")
        assert edges is not None
        assert edges.GetNumberOfTuples() == n


def test_vector_form_round_trip(meshes):
    pd = meshes.icosphere(1)
    points, _ = meshes.to_arrays(pd)
    array = vtkdec.set_form(pd, "X", points, 0)
    assert array.GetNumberOfComponents() == 3
    assert pd.GetPointData().GetVectors().GetName() == "X"
    np.testing.assert_array_equal(vtkdec.get_form(pd, "X"), points)


def test_cell_forms_skip_verts_and_lines(meshes):
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]],
                            [[0, 1, 2], [1, 3, 2]])
    verts = vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(4)
    pd.SetVerts(verts)
    lines = vtkCellArray()
    lines.InsertNextCell(2)
    lines.InsertCellPoint(0)
    lines.InsertCellPoint(4)
    pd.SetLines(lines)
    assert pd.GetNumberOfCells() == 4
    array = vtkdec.set_form(pd, "area2", [3.0, 4.0], 2)
    assert [array.GetValue(i) for i in range(4)] == [0.0, 0.0, 3.0, 4.0]
    np.testing.assert_array_equal(vtkdec.get_form(pd, "area2"), [3.0, 4.0])
    # The triangle rows line up with d1 and star2.
    ops = vtkdec.operators(pd)
    assert ops.star2.shape == (2, 2)


def test_set_form_replaces_existing_array(meshes):
    pd = meshes.single_triangle()
    vtkdec.set_form(pd, "u", [1.0, 2.0, 3.0], 0)
    vtkdec.set_form(pd, "u", [4.0, 5.0, 6.0], 0)
    assert pd.GetPointData().GetNumberOfArrays() == 1
    np.testing.assert_array_equal(vtkdec.get_form(pd, "u"), [4.0, 5.0, 6.0])


def test_set_form_rejects_bad_input(meshes):
    pd = meshes.single_triangle()
    with pytest.raises(ValueError, match="needs 3 rows"):
        vtkdec.set_form(pd, "edge", np.zeros(2), 1)
    with pytest.raises(ValueError, match="degree"):
        vtkdec.set_form(pd, "u", np.zeros(3), 3)
    with pytest.raises(ValueError, match="NaN"):
        vtkdec.set_form(pd, "u", [0.0, np.nan, 1.0], 0)
    plane = vtkPlaneSource()
    plane.Update()
    with pytest.raises(ValueError, match="cannot build"):
        vtkdec.set_form(plane.GetOutput(), "u", np.zeros(4), 0)


def test_form_info_without_keys():
    array = vtkDoubleArray()
    assert vtkdec.form_info(array) == (None, None)
    vtkDECComplex.MarkForm(array, 1, True)
    assert vtkdec.form_info(array) == (1, True)


def test_get_form_missing_array(meshes):
    pd = meshes.single_triangle()
    with pytest.raises(KeyError):
        vtkdec.get_form(pd, "nothing")
    with pytest.raises(ValueError):
        vtkdec.get_form(pd, "nothing", association="edges")


def test_operators_reach_scipy_without_a_copy(meshes):
    # The matrices' arrays are the VTK arrays' memory (int32 indices: scipy keeps them as
    # they are); a copy would double the operators' memory.
    ops = vtkdec.operators(meshes.icosphere(2))
    for name in ops._fields:
        m = getattr(ops, name)
        assert m.indices.dtype == np.int32 and m.indptr.dtype == np.int32, name
        assert m.indices.base is not None and m.data.base is not None, name  # views
