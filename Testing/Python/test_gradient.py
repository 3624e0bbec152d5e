"""vtkDECGradient: the per-triangle gradient of a 0-form.

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


@pytest.mark.parametrize("name", FLAT)
def test_gradient_is_exact_for_linear_functions_on_flat_meshes(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    g = np.array([1.5, -2.25, 0.0])
    add_array(pd, "u", P @ g + 0.5)
    g_ = vtkdec.vtkDECGradient()
    g_.SetLocationToBoth()
    out = run(run_filter, g_, pd, POINTS, "u")[0]
    assert close(cell(out, "Gradient"), np.tile(g, (len(T), 1)))
    assert close(point(out, "Gradient"), np.tile(g, (len(P), 1)))
    assert form_keys(out.GetCellData().GetArray("Gradient")) == (None, None)


@pytest.mark.parametrize("name", CURVED)
def test_gradient_is_the_tangential_gradient_of_the_interpolant(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    u = np.cos(2 * P[:, 0]) * P[:, 2]
    add_array(pd, "u", u)
    grad = vtkdec.vtkDECGradient()
    grad.SetLocationToBoth()
    out = run(run_filter, grad, pd, POINTS, "u")[0]
    G = cell(out, "Gradient")
    assert close(G, triangle_gradient(P, T, u))
    _, n = barycentric_gradients(P, T)
    assert close((G * n).sum(1), np.zeros(len(T)))
    assert close(point(out, "Gradient"), vertex_average(P, T, G))
    # The gradient of a linear function on a curved mesh: its tangential part.
    a = np.array([0.3, -1.0, 2.0])
    add_array(pd, "lin", P @ a)
    G = cell(run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "lin")[0], "Gradient")
    nn = n / np.linalg.norm(n, axis=1)[:, None]
    assert close(G, a - (nn @ a)[:, None] * nn)


def test_gradient_equals_sharp_of_exterior_derivative(run_filter):
    pd = mesh("torus")
    P, _ = meshes.to_arrays(pd)
    add_array(pd, "u", P[:, 0] * P[:, 1])
    d = run(run_filter, vtkdec.vtkDECExteriorDerivative(), pd, POINTS, "u")[0]
    s = sharp(run_filter, d, "ExteriorDerivative")
    g = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    assert close(cell(s, "Sharp"), cell(g, "Gradient"))
