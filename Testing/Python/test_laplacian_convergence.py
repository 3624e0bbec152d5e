"""Pointwise and L2 convergence of the Laplace-Beltrami operator on icospheres.

Reference: for u = z on the unit sphere, Delta u = -2 z (analyst's sign).
An independent implementation on the same midpoint-subdivided icospheres
(levels 2-5) measured, with the circumcentric mass, L-infinity errors
0.0284, 0.0150, 0.0076, 0.0038 (order 1) and an L2 order of about 1.4; the
barycentric mass stalls near 0.248 in L-infinity at the valence-5 vertices.
The filter's other properties (weak form, scaling) are in test_laplacian.py.
"""
import numpy as np

import vtkdec

import dectest

LEVELS = [2, 3, 4, 5]


def errors(mass):
    linf, l2, h = [], [], []
    for level in LEVELS:
        points, values, weights = dectest.icosphere_laplacian_of_z(level, mass)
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
    points, values, _ = dectest.icosphere_laplacian_of_z(4, formulation=vtkdec.vtkDECLaplacian.BARYCENTRIC_DEC)
    points_c, values_c, _ = dectest.icosphere_laplacian_of_z(4)
    err_bary = np.abs(values + 2 * points[:, 2]).max()
    err_cot = np.abs(values_c + 2 * points_c[:, 2]).max()
    assert err_bary > 2 * err_cot
