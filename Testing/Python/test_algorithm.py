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
             "vtkDECDualMesh", "vtkDECEdgeMesh"}


def test_every_filter_except_prepare_mesh_and_de_rham_derives_from_the_base():
    expected = {"vtkDECAngleDefect", "vtkDECCurl", "vtkDECCurvature", "vtkDECDivergence",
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
    _, errors, _ = dectest.run_filter(f)
    assert errors and "strips" in errors[0] and "Triangulate" in errors[0], errors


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
