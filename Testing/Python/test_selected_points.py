"""vtkDECSelectedPoints: one evaluation of a vtkSelection into points, for both its users.

DEC Geodesic Distance (sources) and DEC Poisson Solve (the Dirichlet set) read
their Selection input through the same private vtkDECSelectedPoints. For the
same selection they must name the same points: the points where the distance
is exactly 0 are the points where Poisson holds u at exactly 0 (and, with a
positive source f, nowhere else), and both are the ids written in the
selection (or the corners of the selected cells).
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkSelection, vtkSelectionNode

import dectest


def id_selection(ids, field=vtkSelectionNode.POINT, inverse=False):
    node = vtkSelectionNode()
    node.SetFieldType(field)
    node.SetContentType(vtkSelectionNode.INDICES)
    selected = vtkIdTypeArray()
    for i in ids:
        selected.InsertNextValue(int(i))
    node.SetSelectionList(selected)
    if inverse:
        node.GetProperties().Set(vtkSelectionNode.INVERSE(), 1)
    selection = vtkSelection()
    selection.AddNode(node)
    return selection


def zero_points_of(name, pd, selection):
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    f.SetInputData(1, selection)
    if name == "vtkDECPoissonSolve":
        f.SetInputArrayToProcess(0, 0, 0, 0, "f")
    out, errors, _ = dectest.run_filter(f)
    assert not errors, errors
    array = "GeodesicDistance" if name == "vtkDECGeodesicDistance" else "Solution"
    values = vtk_to_numpy(out.GetPointData().GetArray(array))
    return sorted(np.flatnonzero(values == 0.0).tolist())


def sphere_with_positive_source():
    pd = meshes.icosphere(3)
    f = numpy_to_vtk(np.ones(pd.GetNumberOfPoints()), deep=1)
    f.SetName("f")
    pd.GetPointData().AddArray(f)
    return pd


@pytest.mark.parametrize("kind", ["points", "cells", "inverted"])
def test_geodesic_sources_and_poisson_held_points_are_the_same_selected_points(kind):
    pd = sphere_with_positive_source()
    n = pd.GetNumberOfPoints()
    if kind == "points":
        selection, expected = id_selection([3, 77, 300]), [3, 77, 300]
    elif kind == "cells":
        cell = pd.GetCell(5)
        selection = id_selection([5], vtkSelectionNode.CELL)
        expected = sorted(cell.GetPointId(k) for k in range(3))
    else:
        selection, expected = id_selection(np.arange(2, n), inverse=True), [0, 1]
    geodesic = zero_points_of("vtkDECGeodesicDistance", pd, selection)
    poisson = zero_points_of("vtkDECPoissonSolve", pd, selection)
    assert geodesic == expected, (kind, geodesic)
    assert poisson == expected, (kind, poisson)
