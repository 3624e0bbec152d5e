"""Pointwise and L2 convergence of the Laplace-Beltrami operator on icospheres.

Reference: for u = z on the unit sphere, Delta u = -2 z (analyst's sign).
An independent implementation on the same midpoint-subdivided icospheres
(levels 2-5) measured, with the circumcentric mass, L-infinity errors
0.0284, 0.0150, 0.0076, 0.0038 (order 1) and an L2 order of about 1.4; the
barycentric mass stalls near 0.248 in L-infinity at the valence-5 vertices.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

LEVELS = [2, 3, 4, 5]


def laplacian_of_z(level, mass=None, formulation=None):
    pd = meshes.icosphere(level)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    z = numpy_to_vtk(points[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(pd)
    lap.SetInputArrayToProcess(0, 0, 0, 0, "z")
    if mass is not None:
        lap.SetMass(mass)
    if formulation is not None:
        lap.SetFormulation(formulation)
    lap.Update()
    out = lap.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetArray("Laplacian"))
    mixed = vtkdec.operators(pd).mixed_mass.diagonal()
    return points, values, mixed


def errors(mass):
    linf, l2, h = [], [], []
    for level in LEVELS:
        points, values, weights = laplacian_of_z(level, mass)
        err = values + 2.0 * points[:, 2]
        linf.append(np.abs(err).max())
        l2.append(np.sqrt(np.sum(weights * err ** 2)))
        h.append(2.0 ** -level)
    return np.array(linf), np.array(l2), np.array(h)


def observed_orders(err):
    return np.log2(err[:-1] / err[1:])


def test_circumcentric_mass_converges_pointwise_at_order_one():
    linf, l2, _ = errors(vtkdec.vtkDECLaplacian.MASS_CIRCUMCENTRIC)
    np.testing.assert_allclose(linf, [0.0284, 0.0150, 0.0076, 0.0038], rtol=0.05)
    orders = observed_orders(linf)
    assert np.all((orders > 0.85) & (orders < 1.15)), orders
    l2_orders = observed_orders(l2)
    assert l2_orders[-1] > 1.2, l2_orders


def test_mixed_mass_is_the_default_and_matches_voronoi_on_acute_meshes():
    assert vtkdec.vtkDECLaplacian().GetMass() == vtkdec.vtkDECLaplacian.MASS_MIXED
    default, _, _ = errors(None)
    voronoi, _, _ = errors(vtkdec.vtkDECLaplacian.MASS_CIRCUMCENTRIC)
    np.testing.assert_allclose(default, voronoi, rtol=1e-9)


def test_barycentric_mass_stalls_pointwise_but_converges_in_l2():
    linf, l2, _ = errors(vtkdec.vtkDECLaplacian.MASS_BARYCENTRIC)
    # No pointwise convergence: the error at valence-5 vertices stays ~0.25.
    assert linf[-1] > 0.2 and abs(linf[-1] - linf[-2]) < 0.02, linf
    orders = observed_orders(l2)
    assert orders[-1] > 0.8, orders


def test_barycentric_dec_formulation_is_worse_than_cotan():
    # The original library's *1 from barycentric dual edge lengths.
    points, values, _ = laplacian_of_z(4, formulation=vtkdec.vtkDECLaplacian.BARYCENTRIC_DEC)
    points_c, values_c, _ = laplacian_of_z(4)
    err_bary = np.abs(values + 2 * points[:, 2]).max()
    err_cot = np.abs(values_c + 2 * points_c[:, 2]).max()
    assert err_bary > 2 * err_cot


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
    base = laplacian_of_z(3)[1]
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
