"""vtkDECLaplacian: the weak form, the output form keys, and scaling with length.

Convergence on icospheres (the mass choices, the formulations) is in
test_laplacian_convergence.py; the operator identities (symmetry, constants
in the kernel, the cotan matrix) in test_complex_identities.py.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest


def test_weak_laplacian_is_mass_times_pointwise():
    pd = meshes.icosphere(3)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    z = numpy_to_vtk(points[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    outputs = {}
    for weak in (False, True):
        lap = vtkdec.vtkDECLaplacian()
        lap.SetInputData(pd)
        lap.SetInputArrayToProcess(0, 0, 0, 0, "z")
        lap.SetWeak(weak)
        lap.Update()
        array = lap.GetOutput().GetPointData().GetArray("Laplacian")
        outputs[weak] = (vtk_to_numpy(array), vtkdec.form_info(array))
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    np.testing.assert_allclose(outputs[True][0], mass * outputs[False][0], rtol=1e-12, atol=1e-15)
    assert outputs[False][1] == (0, False)
    assert outputs[True][1] == (2, True)
    # The weak Laplacian integrates to zero on a closed surface (Green).
    assert abs(outputs[True][0].sum()) < 1e-12


@pytest.mark.parametrize("scale", [1e-8, 1e8])
def test_laplacian_scales_with_inverse_square_length(scale):
    pd = meshes.icosphere(3)
    points, triangles = meshes.to_arrays(pd)
    base = dectest.icosphere_laplacian_of_z(3)[1]
    scaled = meshes.from_arrays(points * scale, triangles)
    z = numpy_to_vtk((points[:, 2] * scale).copy(), deep=1)
    z.SetName("z")
    scaled.GetPointData().AddArray(z)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(scaled)
    lap.SetInputArrayToProcess(0, 0, 0, 0, "z")
    lap.Update()
    values = vtk_to_numpy(lap.GetOutput().GetPointData().GetArray("Laplacian"))
    np.testing.assert_allclose(values * scale, base, rtol=1e-9, atol=1e-12)
