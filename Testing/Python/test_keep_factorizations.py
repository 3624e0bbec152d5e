"""KeepFactorizations (issue 9, item 4: release what a finished filter no longer needs).

The solver filters keep their sparse factorizations between updates so that a
new source, right-hand side or initial condition is solved without factoring
again (on by default). Off, they are released when the update ends: the next
update factors again, and nothing is held meanwhile.
"""
import numpy as np
import pytest

import dectest
import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy


def sphere():
    pd = meshes.icosphere(3)
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    return pd


def change_only_the_data(name, f, pd):
    """A new source / right-hand side / initial condition: the matrix stays the same."""
    if name == "vtkDECGeodesicDistance":
        f.ClearSourcePointIds()
        f.AddSourcePointId(7)
    else:
        array = pd.GetPointData().GetArray("z") if name != "vtkDECHodgeDecomposition" \
            else pd.GetFieldData().GetArray("ExteriorDerivative")
        vtk_to_numpy(array)[:] *= 0.5
        array.Modified()


@pytest.mark.parametrize("name", dectest.SOLVER_FILTERS)
@pytest.mark.parametrize("keep", [True, False])
def test_factorizations_are_kept_or_released(name, keep):
    f = dectest.solver_filter(name, sphere())
    pd = f.GetInputDataObject(0, 0)
    assert f.GetKeepFactorizations()  # the default
    f.SetKeepFactorizations(keep)
    f.Update()
    first = f.GetNumberOfFactorizations()
    assert first >= 1
    change_only_the_data(name, f, pd)
    f.Update()
    again = f.GetNumberOfFactorizations() - first
    assert again == (0 if keep else first), (name, keep, first, again)
