"""vtkDECExteriorDerivative: values from coordinates, d d = 0, dual d, storage."""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

POINTS, CELLS, FIELD = 0, 1, 2


def add_point_array(pd, values, name):
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    return pd


def derivative(pd, association, name, dual=False, output="ExteriorDerivative"):
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(pd)
    d.SetInputArrayToProcess(0, 0, 0, association, name)
    d.SetDual(dual)
    d.SetOutputArrayName(output)
    out, errors, _ = dectest.run_filter(d)
    return out, errors


@pytest.mark.parametrize("mesh", ["icosphere", "torus", "hemisphere", "obtuse_grid"])
def test_d0_of_a_function_is_its_difference_along_each_edge(mesh):
    pd = getattr(meshes, mesh)()
    points = vtk_to_numpy(pd.GetPoints().GetData())
    f = np.sin(3 * points[:, 0]) + points[:, 1] * points[:, 2]
    add_point_array(pd, f, "f")
    out, errors = derivative(pd, POINTS, "f")
    assert not errors
    edges = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    df = vtk_to_numpy(out.GetFieldData().GetArray("ExteriorDerivative"))
    assert edges.shape[0] == df.shape[0]
    np.testing.assert_allclose(df, f[edges[:, 1]] - f[edges[:, 0]], rtol=0, atol=1e-15)
    assert vtkdec.form_info(out.GetFieldData().GetArray("ExteriorDerivative")) == (1, False)


@pytest.mark.parametrize("mesh", ["icosphere", "torus", "hemisphere", "obtuse_grid"])
def test_d_of_d_is_zero_through_the_pipeline(mesh):
    pd = getattr(meshes, mesh)()
    points = vtk_to_numpy(pd.GetPoints().GetData())
    add_point_array(pd, np.exp(points[:, 0]) * points[:, 1], "f")
    first, errors = derivative(pd, POINTS, "f", output="df")
    assert not errors
    second, errors = derivative(first, FIELD, "df", output="ddf")
    assert not errors
    ddf = vtk_to_numpy(second.GetCellData().GetArray("ddf"))
    assert ddf.shape[0] == second.GetNumberOfCells()
    # Exact up to the rounding of three differences of O(1) values.
    assert np.abs(ddf).max() < 1e-14
    assert vtkdec.form_info(second.GetCellData().GetArray("ddf")) == (2, False)


def test_d1_integrates_a_one_form_around_each_triangle():
    pd = meshes.single_triangle()  # (0,0,0), (1,0,0), (0,1,0)
    d = vtkdec.vtkDECComplex()
    assert d.Build(pd)
    # A 1-form with values on edges (0,1), (0,2), (1,2).
    omega = np.array([2.0, 3.0, 5.0])
    vtkdec.set_form(pd, "omega", omega, degree=1)
    out, errors = derivative(pd, FIELD, "omega")
    assert not errors
    # Boundary of (0,1,2): +e01 + e12 - e02.
    assert vtk_to_numpy(out.GetCellData().GetArray("ExteriorDerivative"))[0] == 2 + 5 - 3
    flipped = meshes.reversed_copy(meshes.single_triangle())
    vtkdec.set_form(flipped, "omega", omega, degree=1)
    out, errors = derivative(flipped, FIELD, "omega")
    assert vtk_to_numpy(out.GetCellData().GetArray("ExteriorDerivative"))[0] == -(2 + 5 - 3)


def test_dual_derivative_of_star_d_gives_the_weak_laplacian():
    pd = meshes.torus()
    points = vtk_to_numpy(pd.GetPoints().GetData())
    add_point_array(pd, points[:, 2] ** 2 + points[:, 0], "f")
    grad, _ = derivative(pd, POINTS, "f", output="df")
    star = vtkdec.vtkDECHodgeStar()
    star.SetInputData(grad)
    star.SetInputArrayToProcess(0, 0, 0, FIELD, "df")
    star.SetOutputArrayName("star_df")
    star.Update()
    div, errors = derivative(star.GetOutput(), FIELD, "star_df", dual=True, output="d_star_df")
    assert not errors
    array = div.GetPointData().GetArray("d_star_df")
    assert vtkdec.form_info(array) == (2, True)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(pd)
    lap.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    lap.WeakOn()
    lap.Update()
    expected = vtk_to_numpy(lap.GetOutput().GetPointData().GetArray("Laplacian"))
    np.testing.assert_allclose(vtk_to_numpy(array), expected, rtol=1e-12, atol=1e-13)


def test_dual_derivative_of_dual_zero_form_then_dual_one_form_vanishes():
    pd = meshes.icosphere(2)
    centers = vtk_to_numpy(pd.GetPoints().GetData())[meshes.to_arrays(pd)[1]].mean(axis=1)
    vtkdec.set_form(pd, "beta", np.cos(2 * centers[:, 0]), degree=0, dual=True)
    first, errors = derivative(pd, CELLS, "beta", dual=True, output="d_beta")
    assert not errors
    assert vtkdec.form_info(first.GetFieldData().GetArray("d_beta")) == (1, True)
    second, errors = derivative(first, FIELD, "d_beta", dual=True, output="dd_beta")
    assert not errors
    assert np.abs(vtk_to_numpy(second.GetPointData().GetArray("dd_beta"))).max() < 1e-14


def test_multicomponent_arrays_are_differentiated_per_component():
    pd = meshes.torus()
    points = vtk_to_numpy(pd.GetPoints().GetData())
    add_point_array(pd, points, "xyz")
    out, errors = derivative(pd, POINTS, "xyz")
    assert not errors
    edges = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    np.testing.assert_allclose(
        vtk_to_numpy(out.GetFieldData().GetArray("ExteriorDerivative")),
        points[edges[:, 1]] - points[edges[:, 0]], atol=1e-15)


def test_two_forms_are_refused():
    pd = meshes.icosphere(1)
    vtkdec.set_form(pd, "sigma", np.ones(pd.GetNumberOfPolys()), degree=2)
    _, errors = derivative(pd, CELLS, "sigma")
    assert errors and "2-form" in errors[0]
    add_point_array(pd, np.ones(pd.GetNumberOfPoints()), "dual2")
    _, errors = derivative(pd, POINTS, "dual2", dual=True)
    assert errors and "2-form" in errors[0]


def test_stale_edge_table_is_refused():
    pd = meshes.icosphere(1)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    add_point_array(pd, points[:, 0], "f")
    out, _ = derivative(pd, POINTS, "f")
    other = meshes.torus()
    other.GetFieldData().AddArray(out.GetFieldData().GetArray("DECEdges"))
    add_point_array(other, vtk_to_numpy(other.GetPoints().GetData())[:, 0], "f")
    _, errors = derivative(other, POINTS, "f")
    assert errors and "DECEdges" in errors[0]


def test_input_arrays_pass_through_unchanged():
    pd = meshes.hemisphere()
    points = vtk_to_numpy(pd.GetPoints().GetData())
    add_point_array(pd, points[:, 0].copy(), "f")
    out, _ = derivative(pd, POINTS, "f")
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPointData().GetArray("f")), points[:, 0])
    assert out.GetNumberOfPoints() == pd.GetNumberOfPoints()
    assert out.GetNumberOfCells() == pd.GetNumberOfCells()
