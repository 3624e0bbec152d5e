"""Bad input never crashes, hangs or silently gives wrong numbers: every filter
either refuses it with an error that names the problem or computes a
documented answer with a warning.

The common start of every filter (vtkDECFilterUtilities: CheckInput,
AcquireComplex, ReadSelectedForm) is what these tests exercise.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlaneSource

import dectest

# Filters that read a point array "u" (those that take an input array).
ARRAY_FILTERS = ["vtkDECExteriorDerivative", "vtkDECHodgeStar", "vtkDECLaplacian",
                 "vtkDECHeatSolve"]
ALL_FILTERS = ARRAY_FILTERS + ["vtkDECAngleDefect", "vtkDECDualMesh"]
METRIC_FILTERS = ["vtkDECHodgeStar", "vtkDECLaplacian", "vtkDECHeatSolve"]


def with_u(pd):
    array = numpy_to_vtk(np.linspace(0.0, 1.0, pd.GetNumberOfPoints()), deep=1)
    array.SetName("u")
    pd.GetPointData().AddArray(array)
    return pd


def make(name, pd, array="u", association=0):
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    if name in ARRAY_FILTERS:
        f.SetInputArrayToProcess(0, 0, 0, association, array)
    return f


def quads():
    plane = vtkPlaneSource()
    plane.SetResolution(3, 3)
    plane.Update()
    return with_u(plane.GetOutput())


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_empty_polydata_warns_and_outputs_nothing(name):
    out, errors, warnings = dectest.run_filter(make(name, vtkPolyData()))
    assert not errors
    assert any("no triangles" in w for w in warnings), warnings
    assert out.GetNumberOfCells() == 0


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_quads_are_refused_naming_the_cell_and_the_fix(name):
    _, errors, _ = dectest.run_filter(make(name, quads()))
    assert errors, "quads must be refused"
    assert "cell 0" in errors[0] and "4 points" in errors[0] and "Triangulate" in errors[0]


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_lines_only_are_ignored_with_a_warning(name):
    pd = vtkPolyData()
    points = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (1, 1, 0)):
        points.InsertNextPoint(p)
    lines = vtkCellArray()
    lines.InsertNextCell(3, [0, 1, 2])
    pd.SetPoints(points)
    pd.SetLines(lines)
    out, errors, warnings = dectest.run_filter(make(name, with_u(pd)))
    assert not errors
    assert any("no triangles" in w for w in warnings)


@pytest.mark.parametrize("name", ARRAY_FILTERS)
def test_missing_array_is_an_error_that_names_it(name):
    _, errors, _ = dectest.run_filter(make(name, with_u(meshes.icosphere(1)), array="nope"))
    assert errors and "'nope'" in errors[0] and "not found" in errors[0]


@pytest.mark.parametrize("name", ["vtkDECExteriorDerivative", "vtkDECHodgeStar"])
def test_field_array_without_one_tuple_per_edge_is_refused(name):
    pd = with_u(meshes.icosphere(1))
    wrong = numpy_to_vtk(np.ones(7), deep=1)
    wrong.SetName("w")
    pd.GetFieldData().AddArray(wrong)
    _, errors, _ = dectest.run_filter(make(name, pd, array="w", association=2))
    assert errors and "7 tuples" in errors[0] and "edges" in errors[0]


@pytest.mark.parametrize("name", ARRAY_FILTERS)
def test_non_numeric_array_is_refused(name):
    pd = meshes.icosphere(1)
    text = vtkStringArray()
    text.SetName("s")
    text.SetNumberOfValues(pd.GetNumberOfPoints())
    pd.GetPointData().AddArray(text)
    _, errors, _ = dectest.run_filter(make(name, pd, array="s"))
    assert errors and "not numeric" in errors[0]


@pytest.mark.parametrize("name", ["vtkDECLaplacian", "vtkDECHeatSolve"])
def test_laplacian_and_heat_refuse_cell_arrays(name):
    pd = meshes.icosphere(1)
    vtkdec.set_form(pd, "c", np.ones(pd.GetNumberOfPolys()), degree=2)
    _, errors, _ = dectest.run_filter(make(name, pd, array="c", association=1))
    assert errors and "point data" in errors[0] and "0-forms" in errors[0]


@pytest.mark.parametrize("name", ARRAY_FILTERS)
def test_nan_values_in_the_input_array_are_refused(name):
    pd = with_u(meshes.icosphere(1))
    vtk_to_numpy(pd.GetPointData().GetArray("u"))[3] = np.nan
    _, errors, _ = dectest.run_filter(make(name, pd))
    assert errors and "NaN" in errors[0]


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_nan_coordinates_are_refused_naming_the_point(name):
    pd = with_u(meshes.icosphere(1))
    pd.GetPoints().SetPoint(5, np.nan, 0.0, 0.0)
    out, errors, _ = dectest.run_filter(make(name, pd))
    assert errors and "point 5" in errors[0] and "non-finite" in errors[0]


def zero_area_mesh():
    # Triangle 1 is a sliver with three collinear points.
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]], float)
    return with_u(meshes.from_arrays(points, np.array([[0, 1, 2], [0, 1, 3]])))


@pytest.mark.parametrize("name", METRIC_FILTERS)
def test_zero_area_triangles_are_refused_by_metric_filters(name):
    _, errors, _ = dectest.run_filter(make(name, zero_area_mesh()))
    assert errors and "triangle 1" in errors[0] and "zero area" in errors[0]


def test_zero_area_triangles_are_fine_for_topological_operators():
    out, errors, _ = dectest.run_filter(make("vtkDECExteriorDerivative", zero_area_mesh()))
    assert not errors
    assert out.GetFieldData().GetArray("ExteriorDerivative").GetNumberOfTuples() == 5
    out, errors, warnings = dectest.run_filter(make("vtkDECAngleDefect", zero_area_mesh()))
    assert not errors and any("zero area" in w for w in warnings)
    total = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()
    assert abs(total - 2 * np.pi * (4 - 5 + 2)) < 1e-12


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_isolated_points_give_a_warning_and_a_finite_result(name):
    pd = meshes.icosphere(1)
    points, triangles = meshes.to_arrays(pd)
    extra = meshes.from_arrays(np.vstack([points, [[3.0, 3.0, 3.0]]]), triangles)
    out, errors, warnings = dectest.run_filter(make(name, with_u(extra)))
    assert not errors, errors
    assert any("used by no triangle" in w or "isolated" in w for w in warnings), warnings
    for data in (out.GetPointData(), out.GetCellData()):
        for i in range(data.GetNumberOfArrays()):
            array = data.GetArray(i)
            if array is not None:
                assert np.all(np.isfinite(vtk_to_numpy(array))), array.GetName()


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_edge_with_three_triangles_gives_a_documented_warning(name):
    points = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], float)
    pd = with_u(meshes.from_arrays(points, np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])))
    out, errors, warnings = dectest.run_filter(make(name, pd))
    assert not errors, errors
    assert any("more than two triangles" in w or "non-manifold" in w for w in warnings), warnings


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_point_id_out_of_range_is_refused(name):
    pd = vtkPolyData()
    points = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0)):
        points.InsertNextPoint(p)
    polys = vtkCellArray()
    polys.InsertNextCell(3, [0, 1, 7])
    pd.SetPoints(points)
    pd.SetPolys(polys)
    _, errors, _ = dectest.run_filter(make(name, with_u(pd)))
    assert errors and "out of range" in errors[0]


@pytest.mark.parametrize("name", ALL_FILTERS)
def test_triangle_repeating_a_point_is_refused(name):
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    pd = with_u(meshes.from_arrays(pts, np.array([[0, 1, 2], [0, 1, 1]])))
    _, errors, _ = dectest.run_filter(make(name, pd))
    assert errors and "repeats a point" in errors[0]


def test_strips_are_refused():
    from vtkmodules.vtkFiltersCore import vtkStripper
    strip = vtkStripper()
    strip.SetInputData(meshes.icosphere(1))
    strip.Update()
    _, errors, _ = dectest.run_filter(make("vtkDECAngleDefect", strip.GetOutput()))
    assert errors and "strips" in errors[0]
