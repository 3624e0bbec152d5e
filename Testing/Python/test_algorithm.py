"""vtkDECAlgorithm: the common start every DEC filter shares.

Every filter derived from vtkDECAlgorithm gets the same opening: an input
without triangles passes through with a warning and no error, triangle strips
are refused with an error that names the fix, and a zero-area triangle is
refused exactly by the filters that need a metric (the README's bad-mesh
table). The subclasses are found by introspection, so a new filter is covered
as soon as it derives from the base.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

import dectest

# The abstract bases: vtkDECAlgorithm, vtkDECDualAlgorithm (DualType) and
# vtkDECLaplaceAlgorithm (Mass and Formulation).
ABSTRACT = {"vtkDECAlgorithm", "vtkDECDualAlgorithm", "vtkDECLaplaceAlgorithm"}
SUBCLASSES = sorted(
    name for name in dir(vtkdec)
    if name.startswith("vtkDEC") and isinstance(getattr(vtkdec, name), type)
    and name not in ABSTRACT
    and issubclass(getattr(vtkdec, name), vtkdec.vtkDECAlgorithm))
LAPLACE_FILTERS = {"vtkDECCurl", "vtkDECDivergence", "vtkDECHeatSolve", "vtkDECLaplacian",
                   "vtkDECPoissonSolve"}

# The README's table: filters that compute on zero-area triangles (no metric needed).
NO_METRIC = {"vtkDECAngleDefect", "vtkDECTopology", "vtkDECExteriorDerivative",
             "vtkDECDualMesh", "vtkDECEdgeMesh", "vtkDECDeRham"}


def test_every_filter_except_prepare_mesh_derives_from_the_base():
    expected = {"vtkDECAngleDefect", "vtkDECCurl", "vtkDECCurvature", "vtkDECDeRham",
                "vtkDECDivergence",
                "vtkDECDualMesh", "vtkDECEdgeMesh", "vtkDECExteriorDerivative", "vtkDECFlat",
                "vtkDECGeodesicDistance", "vtkDECGradient", "vtkDECHeatSolve",
                "vtkDECHodgeDecomposition", "vtkDECHodgeStar", "vtkDECLaplacian",
                "vtkDECPoissonSolve", "vtkDECSharp", "vtkDECTopology"}
    assert set(SUBCLASSES) == expected


def test_the_laplace_system_filters_share_mass_and_formulation_from_one_base():
    base = vtkdec.vtkDECLaplaceAlgorithm
    assert {n for n in SUBCLASSES if issubclass(getattr(vtkdec, n), base)} == LAPLACE_FILTERS
    with pytest.raises(TypeError):
        base()  # abstract
    for name in LAPLACE_FILTERS:
        cls = getattr(vtkdec, name)
        f = cls()
        assert (f.GetMass(), f.GetFormulation()) == (cls.MASS_MIXED, cls.COTAN)
        assert (cls.MASS_MIXED, cls.COTAN, cls.BARYCENTRIC_DEC) == (
            vtkdec.vtkDECOptions.Mixed, vtkdec.vtkDECOptions.Circumcentric,
            vtkdec.vtkDECOptions.Barycentric)


@pytest.mark.parametrize("name", SUBCLASSES)
def test_input_without_triangles_passes_through_with_a_warning(name):
    points = vtkPoints()
    for x in range(3):
        points.InsertNextPoint(x, 0.0, 0.0)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    f = getattr(vtkdec, name)()
    f.SetInputData(mesh)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    assert any("no triangles" in w for w in warnings), warnings
    assert out.GetNumberOfCells() == 0


@pytest.mark.parametrize("name", SUBCLASSES)
def test_triangle_strips_are_refused_naming_the_fix(name):
    mesh = meshes.from_arrays(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float),
                              np.zeros((0, 3), int))
    strips = vtkCellArray()
    strips.InsertNextCell(4, [0, 1, 2, 3])
    mesh.SetStrips(strips)
    f = getattr(vtkdec, name)()
    f.SetInputData(mesh)
    out, errors, _ = dectest.run_filter(f)
    assert errors and "strips" in errors[0] and "Triangulate" in errors[0], errors
    # A failed filter shows nothing, not its input passed through.
    assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0


def _soup(pd):
    """Every triangle of ``pd`` with its own three points, as VTK's OBJ reader gives."""
    points, triangles = meshes.to_arrays(pd)
    corners = points[triangles.reshape(-1)]
    return meshes.from_arrays(corners, np.arange(len(corners)).reshape(-1, 3))


def _with_z(pd):
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    pd.GetPointData().SetActiveScalars("z")
    return pd


@pytest.mark.parametrize("name", SUBCLASSES)
def test_an_unwelded_soup_is_named_and_refused_where_it_would_give_wrong_numbers(name):
    soup = _with_z(_soup(meshes.icosphere(2)))
    f = getattr(vtkdec, name)()
    f.SetInputData(soup)
    if name == "vtkDECGeodesicDistance":
        f.AddSourcePointId(0)
    if name == "vtkDECDualMesh":
        f.SetDualTypeToBarycentric()
    out, errors, warnings = dectest.run_filter(f)
    messages = errors + warnings
    assert any("not welded" in m and "DEC Prepare Mesh" in m for m in messages), messages
    if name in NO_METRIC:
        # Combinatorial results of the separate triangles: computed, with the warning.
        assert not errors, errors
        assert out.GetNumberOfPoints() > 0
    else:
        assert any("not welded" in e for e in errors), errors
        assert out.GetNumberOfPoints() == 0


def test_separate_triangles_that_share_no_point_position_are_not_a_soup():
    """Disjoint triangles far apart are a legitimate mesh: no soup message."""
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]], float)
    pd = _with_z(meshes.from_arrays(points, np.array([[0, 1, 2], [3, 4, 5]])))
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(pd)
    _, errors, warnings = dectest.run_filter(lap)
    assert not errors and not any("welded" in w for w in warnings), errors + warnings


def test_a_welded_soup_gives_the_mesh_back():
    """DEC Prepare Mesh (the named remedy) turns the soup into the sphere: chi = 2."""
    prep = vtkdec.vtkDECPrepareMesh()
    prep.SetInputData(_soup(meshes.icosphere(2)))
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputConnection(prep.GetOutputPort())
    out, errors, warnings = dectest.run_filter(defect)
    assert not errors and not any("welded" in w for w in warnings), errors + warnings
    assert out.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 2


@pytest.mark.parametrize("name", SUBCLASSES)
def test_zero_area_triangles_are_refused_exactly_by_the_filters_that_need_a_metric(name):
    # A unit square and a flat triangle (collinear corners) beside it.
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [3, 0, 0]], float)
    mesh = meshes.from_arrays(points, np.array([[0, 1, 2], [0, 2, 3], [1, 4, 5]]))
    f = getattr(vtkdec, name)()
    f.SetInputData(mesh)
    if name == "vtkDECDualMesh":
        f.SetDualTypeToBarycentric()  # the circumcentric dual needs a metric
    if name == "vtkDECGeodesicDistance":
        f.AddSourcePointId(0)
    _, errors, _ = dectest.run_filter(f)
    refused = any("zero area" in e or "zero-area" in e for e in errors)
    assert refused == (name not in NO_METRIC), errors


def test_the_dual_complex_filters_share_dual_type_from_one_base():
    base = vtkdec.vtkDECDualAlgorithm
    dual_filters = {"vtkDECAngleDefect", "vtkDECDualMesh", "vtkDECEdgeMesh", "vtkDECHodgeStar",
                    "vtkDECHodgeDecomposition"}
    assert {n for n in SUBCLASSES if issubclass(getattr(vtkdec, n), base)} == dual_filters
    with pytest.raises(TypeError):
        base()  # abstract
    O = vtkdec.vtkDECOptions
    assert (base.BARYCENTRIC, base.CIRCUMCENTRIC, base.INCENTRIC) == (
        O.Barycentric, O.Circumcentric, O.Incentric)
    for name in dual_filters:
        f = getattr(vtkdec, name)()
        f.SetDualTypeToIncentric()
        assert f.GetDualType() == O.Incentric
