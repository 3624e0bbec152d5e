"""Heat conserves mass or says why not (issue 7, item 5).

Neumann heat flow conserves sum(M u) exactly in exact arithmetic, for every
scheme and every time. The reference here is independent of the filter's
solver: the generalized eigenpairs K phi = lambda M phi of the operators
(scipy, dense, on a small mesh), with which one backward Euler step is
u' = sum_j c_j / (1 + s lambda_j) phi_j and one Crank-Nicolson step
u' = sum_j c_j (1 - s lambda_j / 2) / (1 + s lambda_j / 2) phi_j, accurate to
rounding for any s. Times go from ordinary to absurd (1e300), where
M + s K is singular to working precision.
"""

import numpy as np
import pytest
import scipy.linalg

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

TIMES = [1e-2, 1.0, 1e3, 1e6, 1e8, 1e10, 1e12, 1e14, 1e16, 1e20, 1e100, 1e300]


def initial_heat(mesh):
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    u0 = 0.1 * xyz[:, 2] + 0.015 * xyz[:, 0] ** 2 + 0.02
    array = numpy_to_vtk(u0.copy(), deep=1)
    array.SetName("u")
    mesh.GetPointData().AddArray(array)
    return u0


def heat(mesh, time, scheme, steps=1, bc="Neumann"):
    f = vtkdec.vtkDECHeatSolve()
    f.SetTimeScaleToAbsolute()  # analytic times
    f.SetInputData(mesh)
    f.SetInputArrayToProcess(0, 0, 0, 0, "u")
    getattr(f, "SetSchemeTo" + scheme)()
    getattr(f, "SetBoundaryConditionTo" + bc)()
    f.SetTime(time)
    f.SetNumberOfSteps(steps)
    output, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    return vtk_to_numpy(output.GetPointData().GetArray("Heat")).astype(float), warnings, f


def eigen_reference(mesh, u0, time, scheme, steps=1):
    ops = vtkdec.operators(mesh)
    K = -ops.laplacian.toarray()  # stiffness, positive semi-definite
    m = ops.mixed_mass.diagonal()  # the filter's default Mass (Mixed)
    lam, phi = scipy.linalg.eigh(K, np.diag(m))  # phi^T M phi = I
    # The constants' eigenvalue is 0 exactly (K 1 = 0); eigh gives it to rounding.
    lam[np.abs(lam) < 1e-10 * lam.max()] = 0.0
    c = phi.T @ (m * u0)
    s = time / steps
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        if scheme == "BackwardEuler":
            factor = 1.0 / (1.0 + s * lam)
        else:
            factor = np.where(lam * s > 1e200, -1.0, (1.0 - 0.5 * s * lam) / (1.0 + 0.5 * s * lam))
    return phi @ (c * factor ** steps), m


@pytest.mark.parametrize("scheme", ["BackwardEuler", "CrankNicolson"])
@pytest.mark.parametrize("time", TIMES)
def test_neumann_heat_conserves_mass_at_any_time(scheme, time):
    mesh = meshes.icosphere(2)
    u0 = initial_heat(mesh)
    u, warnings, _ = heat(mesh, time, scheme)
    reference, m = eigen_reference(mesh, u0, time, scheme)
    assert np.all(np.isfinite(u))
    assert m @ u == pytest.approx(m @ u0, rel=1e-13)
    np.testing.assert_allclose(u, reference, rtol=0, atol=1e-11 * np.abs(u0).max())


@pytest.mark.parametrize("time", [1e15, 1e20, 1e300])
def test_neumann_heat_long_time_limit_is_the_mass_weighted_mean(time):
    mesh = meshes.icosphere(3)
    u0 = initial_heat(mesh)
    u, _, _ = heat(mesh, time, "BackwardEuler")
    m = vtkdec.operators(mesh).mixed_mass.diagonal()
    mean = (m @ u0) / m.sum()
    np.testing.assert_allclose(u, mean, rtol=1e-12)


@pytest.mark.parametrize("time", [1e-3, 1e9, 1e15])
def test_neumann_heat_conserves_mass_over_many_steps(time):
    mesh = meshes.torus(n_major=24, n_minor=12)
    u0 = initial_heat(mesh)
    for scheme in ("BackwardEuler", "CrankNicolson"):
        u, _, _ = heat(mesh, time, scheme, steps=7)
        reference, m = eigen_reference(mesh, u0, time, scheme, steps=7)
        assert m @ u == pytest.approx(m @ u0, rel=1e-12)
        np.testing.assert_allclose(u, reference, rtol=0, atol=1e-10 * np.abs(u0).max())


def test_heat_conserves_mass_on_each_component_separately():
    a = meshes.icosphere(2)
    b_points, b_triangles = meshes.to_arrays(meshes.icosphere(1))
    a_points, a_triangles = meshes.to_arrays(a)
    points = np.vstack([a_points, 0.5 * b_points + [3.0, 0, 0]])
    triangles = np.vstack([a_triangles, b_triangles + len(a_points)])
    mesh = meshes.from_arrays(points, triangles)
    u0 = initial_heat(mesh)
    m = vtkdec.operators(mesh).mixed_mass.diagonal()
    first = np.arange(len(points)) < len(a_points)
    for time in (1e-2, 1e12, 1e200):
        u, _, _ = heat(mesh, time, "BackwardEuler")
        for part in (first, ~first):
            assert m[part] @ u[part] == pytest.approx(m[part] @ u0[part], rel=1e-12)


def test_dirichlet_heat_at_huge_time_tends_to_the_harmonic_extension():
    mesh = meshes.hemisphere(3)
    u0 = initial_heat(mesh)
    u, warnings, _ = heat(mesh, 1e300, "BackwardEuler", bc="Dirichlet")
    ops = vtkdec.operators(mesh)
    K = -ops.laplacian.tocsr()
    complex_ = vtkdec.vtkDECComplex.GetSharedComplex(mesh)
    boundary = np.array([complex_.IsBoundaryVertex(v) for v in range(len(u0))])
    interior = ~boundary
    import scipy.sparse.linalg
    harmonic = u0.copy()
    harmonic[interior] = scipy.sparse.linalg.spsolve(
        K[interior][:, interior].tocsc(), -K[interior][:, boundary] @ u0[boundary])
    np.testing.assert_allclose(u, harmonic, rtol=0, atol=1e-10)
    # Held vertices keep M + s K well conditioned: no long-time warning.
    assert not dectest.unexpected_warnings(warnings), warnings
