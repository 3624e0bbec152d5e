"""Volume heat flow du/dt = Delta u on grids of tetrahedra: one step of each scheme against the
scipy solve of the P1 system assembled here from the coordinates (lumped mass), conservation
of sum(M u) with Neumann, constants kept, the decay of the Neumann eigenfunction cos(pi x) of
the unit cube, held boundary values with Dirichlet, the maximum principle of backward Euler,
the forward-Euler stability warning, the time scale, factor reuse and refused input."""
import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

POINTS, CELLS = 0, 1
H = vtkdec.vtkDECVolumeHeatSolve


def p1_system(grid):
    """P1 stiffness K, lumped mass (|V| / 4 per corner), boundary vertices and total volume,
    from the coordinates alone."""
    pts, tets = meshes.grid_to_arrays(grid)
    n = len(pts)
    edges = pts[tets][:, 1:, :] - pts[tets][:, :1, :]
    vol = np.abs(np.linalg.det(edges)) / 6.0
    grads = np.empty((len(tets), 4, 3))
    grads[:, 1:, :] = np.transpose(np.linalg.inv(edges), (0, 2, 1))
    grads[:, 0, :] = -grads[:, 1:, :].sum(axis=1)
    local = vol[:, None, None] * np.einsum("tai,tbi->tab", grads, grads)
    K = sp.csr_matrix((local.ravel(), (np.repeat(tets, 4, axis=1).ravel(),
                                       np.tile(tets, (1, 4)).ravel())), shape=(n, n))
    mass = np.zeros(n)
    for k in range(4):
        np.add.at(mass, tets[:, k], vol / 4.0)
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]],
                                    tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]]), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    boundary = np.zeros(n, dtype=bool)
    boundary[unique[counts == 1].ravel()] = True
    return K, mass, boundary, vol.sum()


def coordinates(grid):
    return vtk_to_numpy(grid.GetPoints().GetData()).astype(float)


def heat(grid, u0, solver=None, expect_warnings=False, **settings):
    array = numpy_to_vtk(np.ascontiguousarray(u0, dtype=float), deep=1)
    array.SetName("u0")
    grid.GetPointData().AddArray(array)
    grid.Modified()
    if solver is None:
        solver = H()
        solver.SetInputArrayToProcess(0, 0, 0, POINTS, "u0")
        solver.SetTimeScale(H.TIME_ABSOLUTE)
    solver.SetInputData(grid)
    for key, value in settings.items():
        getattr(solver, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    if not expect_warnings:
        assert not warnings, warnings
    u = vtk_to_numpy(out.GetPointData().GetArray(solver.GetOutputArrayName())).astype(float)
    return solver, out, u, warnings


def bump(p):
    return np.exp(-10.0 * np.sum((p - 0.4) ** 2, axis=1))


# ---------------------------------------------------------------- one step against scipy

def test_one_backward_euler_step_equals_the_scipy_solve():
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=1)
    p = coordinates(grid)
    K, mass, _, _ = p1_system(grid)
    u0 = bump(p)
    t = 0.03
    _, out, u1, _ = heat(grid, u0, Time=t, NumberOfSteps=1)
    M = sp.diags(mass)
    reference = spla.spsolve((M + t * K).tocsc(), mass * u0)
    assert np.abs(u1 - reference).max() < 1e-12 * np.abs(reference).max()
    assert out.GetFieldData().GetArray("HeatTime").GetValue(0) == pytest.approx(t, rel=1e-15)


def test_one_crank_nicolson_step_equals_the_scipy_solve():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=2)
    p = coordinates(grid)
    K, mass, _, _ = p1_system(grid)
    u0 = bump(p)
    t = 0.02
    _, _, u1, _ = heat(grid, u0, Time=t, NumberOfSteps=1, Scheme=H.CRANK_NICOLSON)
    M = sp.diags(mass)
    reference = spla.spsolve((M + t / 2 * K).tocsc(), (M - t / 2 * K) @ u0)
    assert np.abs(u1 - reference).max() < 1e-12 * np.abs(reference).max()


def test_one_dirichlet_step_equals_the_scipy_solve_and_holds_the_boundary():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=3)
    p = coordinates(grid)
    K, mass, boundary, _ = p1_system(grid)
    u0 = bump(p) + p[:, 0]
    t = 0.02
    for scheme in (H.BACKWARD_EULER, H.CRANK_NICOLSON):
        _, _, u1, _ = heat(grid, u0, Time=t, NumberOfSteps=1, Scheme=scheme,
                           BoundaryCondition=H.DIRICHLET)
        free, held = ~boundary, boundary
        s = t if scheme == H.BACKWARD_EULER else t / 2
        A = (sp.diags(mass) + s * K).tocsr()
        B = (sp.diags(mass) - s * K).tocsr() if scheme == H.CRANK_NICOLSON else sp.diags(mass).tocsr()
        rhs = B[free][:, free] @ u0[free] + (B[free][:, held] - A[free][:, held]) @ u0[held]
        reference = u0.copy()
        reference[free] = spla.spsolve(A[free][:, free].tocsc(), rhs)
        assert np.abs(u1 - reference).max() < 1e-12 * np.abs(reference).max(), scheme
        assert np.array_equal(u1[boundary], u0[boundary])


def test_forward_euler_step_is_the_explicit_formula():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=4)
    p = coordinates(grid)
    K, mass, _, _ = p1_system(grid)
    u0 = bump(p)
    t = 1e-4
    _, out, u1, _ = heat(grid, u0, Time=t, NumberOfSteps=1, Scheme=H.FORWARD_EULER)
    reference = u0 - t * (K @ u0) / mass
    assert np.abs(u1 - reference).max() < 1e-12
    assert out.GetFieldData().GetAbstractArray("DECSolver").GetValue(0) == "none (explicit)"


# ---------------------------------------------------------------- properties of the flow

@pytest.mark.parametrize("scheme", [H.BACKWARD_EULER, H.CRANK_NICOLSON, H.FORWARD_EULER])
def test_neumann_conserves_the_total_heat(scheme):
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=5)
    p = coordinates(grid)
    _, mass, _, _ = p1_system(grid)
    u0 = bump(p) + 0.5 * p[:, 2]
    # Forward Euler with a stable step (40 steps of 2.5e-4 at h = 0.2).
    steps = 40 if scheme == H.FORWARD_EULER else 10
    _, _, u, _ = heat(grid, u0, Time=0.01 if scheme == H.FORWARD_EULER else 0.5,
                      NumberOfSteps=steps, Scheme=scheme)
    assert abs(np.sum(mass * u) - np.sum(mass * u0)) < 1e-12 * np.sum(mass * u0)
    assert np.abs(u - u0).max() > 1e-3  # it did flow


def test_a_constant_stays_constant():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=6)
    for scheme in (H.BACKWARD_EULER, H.CRANK_NICOLSON, H.FORWARD_EULER):
        for boundary in (H.NEUMANN, H.DIRICHLET):
            _, _, u, _ = heat(grid, np.full(grid.GetNumberOfPoints(), 2.5), Time=1e-3,
                              NumberOfSteps=10, Scheme=scheme, BoundaryCondition=boundary)
            assert np.abs(u - 2.5).max() < 1e-12, (scheme, boundary)


def decay_error(n, steps):
    """Mass-weighted relative L2 error |u(t) - exp(-pi^2 t) cos(pi x)| / |exp(-pi^2 t) cos(pi x)|
    after Crank-Nicolson to t = 0.05 on tetrahedral_box(n, jitter 0.2)."""
    grid = meshes.tetrahedral_box(n, jitter=0.2, seed=7)
    x = coordinates(grid)[:, 0]
    _, mass, _, _ = p1_system(grid)
    t = 0.05
    _, _, u, _ = heat(grid, np.cos(np.pi * x), Time=t, NumberOfSteps=steps,
                      Scheme=H.CRANK_NICOLSON)
    exact = np.exp(-np.pi ** 2 * t) * np.cos(np.pi * x)
    return np.sqrt(np.sum(mass * (u - exact) ** 2) / np.sum(mass * exact ** 2))


def test_neumann_eigenfunction_decays_like_exp_minus_pi_squared_t():
    # cos(pi x) is a Neumann eigenfunction of the unit cube (eigenvalue pi^2). Crank-Nicolson
    # with 40 steps makes the time error negligible (160 steps change the error by 1e-5 of
    # itself), so what is left is the space error of P1 with a lumped mass, O(h^2): measured
    # 4.8e-2 at n = 4, 1.2e-2 at n = 8 and 2.9e-3 at n = 16 (ratios 4.0, 4.1). The tolerance
    # at n = 8 is that measurement with 25 % room, and the ratio must show second order.
    coarse, fine = decay_error(4, 40), decay_error(8, 40)
    assert fine < 0.015, fine
    assert coarse / fine > 3.5, (coarse, fine)


def test_dirichlet_keeps_the_boundary_values():
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=8)
    p = coordinates(grid)
    _, _, boundary, _ = p1_system(grid)
    u0 = bump(p) + p[:, 1] ** 2
    _, _, u, _ = heat(grid, u0, Time=0.2, NumberOfSteps=5, BoundaryCondition=H.DIRICHLET)
    assert np.array_equal(u[boundary], u0[boundary])
    assert np.abs(u[~boundary] - u0[~boundary]).max() > 1e-2


def test_backward_euler_maximum_principle_on_the_regular_grid():
    grid = meshes.tetrahedral_box(6)
    p = coordinates(grid)
    K, _, _, _ = p1_system(grid)
    off = K - sp.diags(K.diagonal())
    # The premise: the Kuhn split's P1 stiffness has no positive off-diagonal entry, so
    # M + t K is an M-matrix with non-negative row sums of its inverse times M.
    assert off.max() <= 1e-12 * np.abs(K.diagonal()).max()
    rng = np.random.default_rng(9)
    u0 = rng.uniform(-1.0, 2.0, len(p))
    for boundary in (H.NEUMANN, H.DIRICHLET):
        _, _, u, _ = heat(grid, u0, Time=0.05, NumberOfSteps=3, BoundaryCondition=boundary)
        assert u.min() >= u0.min() - 1e-12 and u.max() <= u0.max() + 1e-12, boundary
        assert np.abs(u - u0).max() > 0.1  # it did flow


def test_forward_euler_beyond_its_bound_warns():
    grid = meshes.tetrahedral_box(4)
    p = coordinates(grid)
    K, mass, _, _ = p1_system(grid)
    lam = spla.eigsh(K.tocsc(), k=1, M=sp.diags(mass).tocsc(), which="LM",
                     return_eigenvectors=False)[0]
    dt = 3.0 / lam  # beyond 2 / lambda_max
    _, _, _, warnings = heat(grid, bump(p), Time=dt, NumberOfSteps=1,
                             Scheme=H.FORWARD_EULER, expect_warnings=True)
    assert any("unstable" in w for w in warnings), warnings
    stable = 1.5 / lam
    _, _, _, warnings = heat(grid, bump(p), Time=stable, NumberOfSteps=1,
                             Scheme=H.FORWARD_EULER)


# ---------------------------------------------------------------- time scale, reuse, errors

def test_volume_time_scale_is_the_total_volume_to_the_two_thirds():
    grid = meshes.tetrahedral_box(3, jitter=0.2, seed=10)
    pts, tets = meshes.grid_to_arrays(grid)
    scaled = meshes.grid_from_arrays(3.0 * pts, tets)
    K, mass, _, volume = p1_system(scaled)
    u0 = bump(pts)
    solver, out, u1, _ = heat(scaled, u0, TimeScale=H.TIME_VOLUME, Time=0.01, NumberOfSteps=1)
    t = 0.01 * volume ** (2.0 / 3.0)
    assert out.GetFieldData().GetArray("HeatTime").GetValue(0) == pytest.approx(t, rel=1e-12)
    reference = spla.spsolve((sp.diags(mass) + t * K).tocsc(), mass * u0)
    assert np.abs(u1 - reference).max() < 1e-12


def test_factor_reused_for_a_new_initial_condition_and_the_same_step():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=11)
    p = coordinates(grid)
    solver, _, _, _ = heat(grid, bump(p), Time=0.1, NumberOfSteps=10)
    assert solver.GetNumberOfFactorizations() == 1
    heat(grid, p[:, 0], solver=solver)
    heat(grid, p[:, 0], solver=solver, Time=0.2, NumberOfSteps=20)  # same dt
    assert solver.GetNumberOfFactorizations() == 1
    heat(grid, p[:, 0], solver=solver, Time=0.3)  # new dt
    assert solver.GetNumberOfFactorizations() == 2
    heat(grid, p[:, 0], solver=solver, BoundaryCondition=H.DIRICHLET)
    assert solver.GetNumberOfFactorizations() == 3


def test_factor_is_shared_with_another_solve_of_the_same_system():
    """The factor comes from the shared cache: a second filter with the same grid, options and
    step uses the first one's while it is held, and it is factored again once nobody holds it."""
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=14)
    p = coordinates(grid)
    K, mass, _, _ = p1_system(grid)
    first, _, _, _ = heat(grid, bump(p), Time=0.05, NumberOfSteps=5)
    assert first.GetNumberOfFactorizations() == 1
    second, _, u, _ = heat(grid, p[:, 0], Time=0.05, NumberOfSteps=5)
    assert second.GetNumberOfFactorizations() == 0
    reference = p[:, 0].copy()
    step = (sp.diags(mass) + 0.01 * K).tocsc()
    for _ in range(5):
        reference = spla.spsolve(step, mass * reference)
    assert np.abs(u - reference).max() < 1e-12
    other, _, _, _ = heat(grid, p[:, 0], Time=0.05, NumberOfSteps=4)
    assert other.GetNumberOfFactorizations() == 1  # another step: another system
    first.SetKeepFactorizations(False)
    second.SetKeepFactorizations(False)
    heat(grid, bump(p), solver=first)
    heat(grid, bump(p), solver=second)
    assert first.GetNumberOfFactorizations() + second.GetNumberOfFactorizations() == 1
    third, _, _, _ = heat(grid, bump(p), Time=0.05, NumberOfSteps=5)
    assert third.GetNumberOfFactorizations() == 1  # released by both: factored again


def test_initial_condition_that_is_not_a_point_array_is_refused():
    grid = meshes.tetrahedral_box(3)
    array = numpy_to_vtk(np.ones(grid.GetNumberOfCells()), deep=1)
    array.SetName("c")
    grid.GetCellData().AddArray(array)
    solver = H()
    solver.SetInputData(grid)
    solver.SetInputArrayToProcess(0, 0, 0, CELLS, "c")
    _, errors, _ = dectest.run_filter(solver)
    assert errors and "point array" in " ".join(errors)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "missing")
    _, errors, _ = dectest.run_filter(solver)
    assert errors and "missing" in " ".join(errors)


def test_out_of_range_properties_are_refused_or_clamped():
    solver = H()
    with dectest.capture_vtk_messages(solver) as messages:
        solver.SetMass(3)
        solver.SetDiffusionCoefficient(-1.0)
        solver.SetNumberOfSteps(0)
    assert len(messages.warnings) == 3
    assert solver.GetMass() == H.MASS_BARYCENTRIC and solver.GetNumberOfSteps() == 1
    grid = meshes.tetrahedral_box(3)
    array = numpy_to_vtk(np.ones(grid.GetNumberOfPoints()), deep=1)
    array.SetName("u0")
    grid.GetPointData().AddArray(array)
    solver.SetInputData(grid)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "u0")
    _, errors, _ = dectest.run_filter(solver)  # DiffusionCoefficient clamped to 0
    assert errors and "DiffusionCoefficient must be positive" in " ".join(errors)
