"""The common start of every DEC volume filter, found by introspection.

Every subclass of vtkDECVolumeAlgorithm gets the same opening (docs/conventions.md,
"Volumes", bad input): a grid without cells passes through with a warning; a cell that
is not a tetrahedron, a repeated or out-of-range point id and a NaN point are refused
with an error naming the first one; a zero-volume tetrahedron is refused by every filter
that needs a metric, naming it, and a filter that computes anyway writes only finite
numbers; inverted tetrahedra are computed with a warning that names the first. A new
volume filter is covered as soon as it derives from the base.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, vtkPolyData,
                                           vtkUnstructuredGrid)

from vtkmodules.vtkCommonExecutionModel import vtkUnstructuredGridAlgorithm

import dectest

# The abstract bases of the volume filters (their properties once, as for the surface bases).
ABSTRACT = {"vtkDECVolumeAlgorithm", "vtkDECVolumeDualAlgorithm", "vtkDECVolumeLaplaceAlgorithm"}

SUBCLASSES = sorted(
    name for name in dir(vtkdec)
    if name.startswith("vtkDECVolume") and isinstance(getattr(vtkdec, name), type)
    and name not in ABSTRACT
    and issubclass(getattr(vtkdec, name), vtkdec.vtkDECVolumeAlgorithm))


def test_the_issue_s_eleven_volume_filters_derive_from_the_base():
    assert set(SUBCLASSES) == {
        "vtkDECVolumeDualMesh", "vtkDECVolumeExteriorDerivative", "vtkDECVolumeHodgeStar",
        "vtkDECVolumeLaplacian", "vtkDECVolumeHeatSolve", "vtkDECVolumePoissonSolve",
        "vtkDECVolumeDeRham", "vtkDECVolumeSharp", "vtkDECVolumeFlat",
        "vtkDECVolumeHodgeDecomposition", "vtkDECVolumeTopology"}
    for name in SUBCLASSES:
        assert issubclass(getattr(vtkdec, name), vtkUnstructuredGridAlgorithm)


def with_arrays(grid):
    """Every kind of input a filter may select: u (points), v (point vectors), w (a 1-form
    on the edges), c (cells)."""
    points = vtk_to_numpy(grid.GetPoints().GetData())
    u = numpy_to_vtk(points[:, 0] + 2 * points[:, 1] ** 2, deep=1)
    u.SetName("u")
    grid.GetPointData().AddArray(u)
    grid.GetPointData().SetActiveScalars("u")
    v = numpy_to_vtk(np.c_[-points[:, 1], points[:, 0], np.ones(len(points))], deep=1)
    v.SetName("v")
    grid.GetPointData().AddArray(v)
    grid.GetPointData().SetActiveVectors("v")
    c = numpy_to_vtk(np.ones(grid.GetNumberOfCells()), deep=1)
    c.SetName("c")
    grid.GetCellData().AddArray(c)
    complex_ = vtkdec.vtkDECComplex.GetSharedComplex(grid)
    if complex_ is not None:
        w = numpy_to_vtk(np.linspace(-1, 1, complex_.GetNumberOfEdges()), deep=1)
        w.SetName("w")
        grid.GetFieldData().AddArray(w)
    return grid


def configured(name):
    """The filter with an input array of the kind it reads."""
    f = getattr(vtkdec, name)()
    if name in ("vtkDECVolumeSharp", "vtkDECVolumeHodgeDecomposition"):
        f.SetInputArrayToProcess(0, 0, 0, 2, "w")
    elif name == "vtkDECVolumeFlat":
        f.SetInputArrayToProcess(0, 0, 0, 0, "v")
    elif name not in ("vtkDECVolumeTopology", "vtkDECVolumeDualMesh", "vtkDECVolumeDeRham"):
        f.SetInputArrayToProcess(0, 0, 0, 0, "u")
    return f


def run(name, grid):
    f = configured(name)
    f.SetInputData(grid)
    return dectest.run_filter(f)


def finite_outputs(output):
    for data in (output.GetPointData(), output.GetCellData(), output.GetFieldData()):
        for i in range(data.GetNumberOfArrays()):
            array = data.GetArray(i)
            if array is not None and array.GetNumberOfTuples() and array.GetDataType() in (10, 11):
                values = vtk_to_numpy(array)
                if not np.all(np.isfinite(values)):
                    return array.GetName()
    return None


def grid_of(points, cells):
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(*p)
    grid.SetPoints(pts)
    for cell in cells:
        grid.InsertNextCell(VTK_TETRA if len(cell) == 4 else VTK_HEXAHEDRON, len(cell), list(cell))
    return grid


@pytest.mark.parametrize("name", SUBCLASSES)
def test_a_regular_grid_runs_silently(name):
    output, errors, warnings = run(name, with_arrays(meshes.tetrahedral_box(3, jitter=0.2)))
    assert not errors, errors
    assert finite_outputs(output) is None


@pytest.mark.parametrize("name", SUBCLASSES)
def test_a_grid_without_cells_passes_through_with_a_warning(name):
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.InsertNextPoint(0, 0, 0)
    grid.SetPoints(pts)
    output, errors, warnings = run(name, grid)
    assert not errors and any("no cells" in w for w in warnings)


@pytest.mark.parametrize("name", SUBCLASSES)
@pytest.mark.parametrize("case, fragment", [
    ("hexahedron", "cell 1 is a vtkHexahedron"),
    ("repeated", "tetrahedron 1 repeats point id 2"),
    ("out_of_range", "uses point id 9 out of range"),
    ("nan", "point 3 has a non-finite coordinate"),
])
def test_bad_cells_and_points_are_refused_naming_the_first(name, case, fragment):
    points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (1, 1, 0), (0, 1, 1),
              (1, 0, 1)]
    cells = {"hexahedron": [(0, 1, 2, 3), (0, 1, 5, 2, 3, 7, 4, 6)],
             "repeated": [(0, 1, 2, 3), (1, 2, 2, 4)],
             "out_of_range": [(0, 1, 2, 3), (1, 2, 9, 4)],
             "nan": [(0, 1, 2, 3)]}[case]
    if case == "nan":
        points[3] = (0, 0, float("nan"))
    output, errors, _ = run(name, grid_of(points, cells))
    assert any(fragment in e for e in errors), errors
    assert output.GetNumberOfCells() == 0


@pytest.mark.parametrize("name", SUBCLASSES)
def test_zero_volume_is_refused_or_computed_with_finite_numbers(name):
    # Tetrahedron 1 is flat (four points in the plane z = 0).
    points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]
    grid = with_arrays(grid_of(points, [(0, 1, 2, 3), (0, 1, 4, 2)]))
    output, errors, _ = run(name, grid)
    if errors:
        assert any("tetrahedron 1" in e and "zero volume" in e for e in errors), errors
        assert output.GetNumberOfCells() == 0
    else:
        assert finite_outputs(output) is None


@pytest.mark.parametrize("name", SUBCLASSES)
def test_inverted_tetrahedra_are_named_in_a_warning(name):
    points, tets = meshes.grid_to_arrays(meshes.tetrahedral_box(2))
    tets = tets.copy()
    tets[[3, 5], 2], tets[[3, 5], 3] = tets[[3, 5], 3].copy(), tets[[3, 5], 2].copy()
    output, errors, warnings = run(name, with_arrays(meshes.grid_from_arrays(points, tets)))
    text = " ".join(warnings + errors)
    assert "inverted" in text and "cell 3" in text, (warnings, errors)


@pytest.mark.parametrize("name", SUBCLASSES)
def test_a_polydata_is_not_a_volume(name):
    f = configured(name)
    f.SetInputData(meshes.icosphere(1))
    _, errors, _ = dectest.run_filter(f)
    assert errors  # the pipeline refuses the input type (vtkUnstructuredGrid required)
