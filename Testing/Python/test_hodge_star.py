"""vtkDECHodgeStar: values from coordinates for each degree and dual type, inverse."""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

POINTS, CELLS, FIELD = 0, 1, 2
DUALS = {"barycentric": 0, "circumcentric": 1, "incentric": 2}


def star(pd, association, name, dual_type=1, inverse=False, output="HodgeStar"):
    s = vtkdec.vtkDECHodgeStar()
    s.SetInputData(pd)
    s.SetInputArrayToProcess(0, 0, 0, association, name)
    s.SetDualType(dual_type)
    s.SetInverse(inverse)
    s.SetOutputArrayName(output)
    return dectest.run_filter(s)


def areas(points, triangles):
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def test_star2_divides_by_triangle_area():
    pd = meshes.obtuse_grid()
    points, triangles = meshes.to_arrays(pd)
    sigma = np.arange(1.0, triangles.shape[0] + 1)
    vtkdec.set_form(pd, "sigma", sigma, degree=2)
    out, errors, _ = star(pd, CELLS, "sigma")
    assert not errors
    array = out.GetCellData().GetArray("HodgeStar")
    np.testing.assert_allclose(vtk_to_numpy(array), sigma / areas(points, triangles), rtol=1e-12)
    assert vtkdec.form_info(array) == (0, True)


def test_barycentric_star0_is_a_third_of_the_incident_area():
    pd = meshes.hemisphere()
    points, triangles = meshes.to_arrays(pd)
    expected = np.zeros(len(points))
    for k in range(3):
        np.add.at(expected, triangles[:, k], areas(points, triangles) / 3)
    ones = numpy_to_vtk(np.ones(len(points)), deep=1)
    ones.SetName("one")
    pd.GetPointData().AddArray(ones)
    out, errors, _ = star(pd, POINTS, "one", dual_type=DUALS["barycentric"])
    assert not errors
    array = out.GetPointData().GetArray("HodgeStar")
    np.testing.assert_allclose(vtk_to_numpy(array), expected, rtol=1e-12)
    assert vtkdec.form_info(array) == (2, True)


def test_circumcentric_star1_is_half_the_cotan_sum():
    pd = meshes.obtuse_grid()
    points, triangles = meshes.to_arrays(pd)
    complex_ = vtkdec.vtkDECComplex()
    complex_.Build(pd)
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    table = vtkIdTypeArray()
    complex_.GetEdges(table)
    edges = vtk_to_numpy(table).reshape(-1, 2)
    index = {tuple(e): n for n, e in enumerate(edges)}
    expected = np.zeros(len(edges))
    for tri in triangles:
        for k in range(3):
            o, i, j = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            u, w = points[i] - points[o], points[j] - points[o]
            expected[index[tuple(sorted((i, j)))]] += 0.5 * u.dot(w) / np.linalg.norm(np.cross(u, w))
    vtkdec.set_form(pd, "one", np.ones(len(edges)), degree=1)
    out, errors, _ = star(pd, FIELD, "one")
    assert not errors
    array = out.GetFieldData().GetArray("HodgeStar")
    np.testing.assert_allclose(vtk_to_numpy(array), expected, rtol=1e-10, atol=1e-14)
    assert vtkdec.form_info(array) == (1, True)
    assert (expected < 0).any()


@pytest.mark.parametrize("dual", sorted(DUALS))
@pytest.mark.parametrize("association", [POINTS, FIELD, CELLS])
def test_inverse_undoes_the_star(dual, association):
    pd = meshes.icosphere(3)  # acute: every circumcentric star is non-zero
    n = {POINTS: pd.GetNumberOfPoints(), CELLS: pd.GetNumberOfPolys()}.get(association)
    if n is None:
        complex_ = vtkdec.vtkDECComplex()
        complex_.Build(pd)
        n = complex_.GetNumberOfEdges()
    values = np.cos(np.arange(n) * 0.37)
    degree = {POINTS: 0, FIELD: 1, CELLS: 2}[association]
    vtkdec.set_form(pd, "u", values, degree=degree)
    out, errors, _ = star(pd, association, "u", DUALS[dual], output="star_u")
    assert not errors
    back, errors, warnings = star(out, association, "star_u", DUALS[dual], inverse=True,
                                  output="u_again")
    assert not errors and not warnings
    np.testing.assert_allclose(vtkdec.get_form(back, "u_again"), values, rtol=1e-12, atol=1e-14)
    assert vtkdec.form_info(
        {POINTS: back.GetPointData(), FIELD: back.GetFieldData(),
         CELLS: back.GetCellData()}[association].GetArray("u_again")) == (degree, False)


def test_inverse_of_a_zero_star_warns_and_writes_zero():
    pd = meshes.single_triangle()  # the hypotenuse has circumcentric *1 = 0
    vtkdec.set_form(pd, "w", np.ones(3), degree=1, dual=True)
    out, errors, warnings = star(pd, FIELD, "w", inverse=True)
    assert not errors
    assert any("zero" in w for w in warnings), warnings
    np.testing.assert_allclose(vtk_to_numpy(out.GetFieldData().GetArray("HodgeStar")), [2, 2, 0])


def test_star_of_a_dual_form_warns_about_the_mismatch():
    pd = meshes.icosphere(1)
    vtkdec.set_form(pd, "w", np.ones(pd.GetNumberOfPoints()), degree=2, dual=True)
    _, errors, warnings = star(pd, POINTS, "w")
    assert not errors
    assert any("Inverse" in w for w in warnings), warnings
