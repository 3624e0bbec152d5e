"""After an abort the user is told why the output lacks its arrays (issue 7, item 8).

A filter whose execution is aborted (AbortExecute set from a progress
observer, as ParaView's abort button does) stops early; the output then has
none of the filter's arrays. A warning must say so.
"""

import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

import dectest


def with_z(mesh):
    z = numpy_to_vtk(vtk_to_numpy(mesh.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    mesh.GetPointData().AddArray(z)
    return mesh


def configure(name, mesh):
    f = getattr(vtkdec, name)()
    f.SetInputData(mesh)
    if name in ("vtkDECLaplacian", "vtkDECHeatSolve", "vtkDECPoissonSolve"):
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
    if name == "vtkDECGeodesicDistance":
        f.AddSourcePointId(0)
    return f


ARRAY = {
    "vtkDECLaplacian": ("point", "Laplacian"),
    "vtkDECHeatSolve": ("point", "Heat"),
    "vtkDECAngleDefect": ("point", "AngleDefect"),
    "vtkDECCurvature": ("point", "MeanCurvature"),
    "vtkDECGeodesicDistance": ("point", "GeodesicDistance"),
    "vtkDECDualMesh": ("cell", "DualArea"),
}


@pytest.mark.parametrize("name", sorted(ARRAY))
def test_aborted_filter_says_why_its_output_lacks_the_array(name):
    f = configure(name, with_z(meshes.icosphere(3)))

    def abort(caller, event):
        caller.SetAbortExecute(1)

    f.AddObserver(vtkCommand.ProgressEvent, abort)
    output, errors, warnings = dectest.run_filter(f)
    where, array = ARRAY[name]
    data = output.GetPointData() if where == "point" else output.GetCellData()
    assert data.GetArray(array) is None
    assert any("aborted" in w for w in warnings), warnings

    # Without the abort the same filter computes the array, silently about aborts.
    g = configure(name, with_z(meshes.icosphere(3)))
    output, errors, warnings = dectest.run_filter(g)
    data = output.GetPointData() if where == "point" else output.GetCellData()
    assert not errors and data.GetArray(array) is not None
    assert not any("aborted" in w for w in warnings)
