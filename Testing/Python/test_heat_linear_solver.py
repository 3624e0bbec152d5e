"""vtkDECHeatSolve's LinearSolver: conjugate gradients (Jacobi) and the sparse Cholesky
factorization give the same steps, Automatic iterates only where the system allows a bound
on the iterations, and DECSolver / DECSolverIterations say what ran.

The reference is computed here from the operators with scipy's own sparse solver:
backward Euler is (M + t K) u1 = M u0 with K = d0^T *1 d0 and M the mixed mass.
"""
import numpy as np
import pytest
import scipy.sparse.linalg as sla

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

H = vtkdec.vtkDECHeatSolve
BACKEND = H.GetSolverName()
CG = "conjugate gradients (Jacobi)"


def with_field(pd, values, name="u0"):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    return pd


def run(solver):
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    fd = out.GetFieldData()
    return (vtk_to_numpy(out.GetPointData().GetArray("Heat")).copy(),
            fd.GetAbstractArray("DECSolver").GetValue(0),
            int(fd.GetArray("DECSolverIterations").GetValue(0)), warnings)


def make(pd, time, steps=1, method=None, **settings):
    solver = H()
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.SetTimeScaleToAbsolute()
    solver.SetTime(time)
    solver.SetNumberOfSteps(steps)
    if method:
        getattr(solver, "SetLinearSolverTo" + method)()
    for key, value in settings.items():
        getattr(solver, "Set" + key)(value)
    return solver


def scipy_backward_euler(pd, u0, time, steps):
    ops = vtkdec.operators(pd)
    stiffness = (ops.d0.T @ ops.star1 @ ops.d0).tocsc()
    mass = ops.mixed_mass.tocsc()
    dt = time / steps
    system = (mass + dt * stiffness).tocsc()
    u = u0.copy()
    for _ in range(steps):
        u = sla.spsolve(system, mass @ u)
    return u


def rough_field(pd):
    points = vtk_to_numpy(pd.GetPoints().GetData())
    rng = np.random.default_rng(7)
    return points[:, 2] + 0.3 * np.sin(9 * points[:, 0]) + 0.1 * rng.standard_normal(len(points))


@pytest.mark.parametrize("mesh", ["sphere", "obtuse_grid", "torus"])
@pytest.mark.parametrize("steps", [1, 5])
def test_conjugate_gradients_and_the_factorization_give_the_same_steps(mesh, steps):
    pd = {"sphere": lambda: meshes.icosphere(4),
          "obtuse_grid": lambda: meshes.obtuse_grid(24, shear=1.4),
          "torus": lambda: meshes.torus()}[mesh]()
    u0 = rough_field(pd)
    with_field(pd, u0)
    time = 2e-4 * steps
    settings = {"Mass": vtkdec.vtkDECOptions.Barycentric} if mesh == "obtuse_grid" else {}
    iterative, name_cg, iterations, _ = run(make(pd, time, steps, "Iterative", **settings))
    direct, name_direct, none, _ = run(make(pd, time, steps, "Direct", **settings))
    assert name_cg == CG and iterations > 0
    assert name_direct == BACKEND and none == 0
    scale = np.abs(u0).max()
    assert np.abs(iterative - direct).max() < 1e-11 * scale
    if mesh != "obtuse_grid":  # the scipy reference uses the mixed mass
        reference = scipy_backward_euler(pd, u0, time, steps)
        assert np.abs(iterative - reference).max() < 1e-11 * scale


def test_crank_nicolson_and_dirichlet_agree_between_the_solvers():
    pd = meshes.disk(n_rings=20, n_sectors=8)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    with_field(pd, np.cos(3 * points[:, 0]) + points[:, 1])
    results = {}
    for method in ("Iterative", "Direct"):
        solver = make(pd, 1e-3, 4, method, Scheme=H.CRANK_NICOLSON,
                      BoundaryCondition=H.DIRICHLET)
        results[method] = run(solver)
    assert results["Iterative"][1] == CG
    assert results["Direct"][1] == BACKEND
    assert np.abs(results["Iterative"][0] - results["Direct"][0]).max() < 1e-11


def test_automatic_iterates_a_short_step_without_any_factorization():
    pd = with_field(meshes.icosphere(5), np.zeros(10242))
    pd.GetPointData().GetArray("u0").SetValue(0, 1.0)
    solver = make(pd, 1e-6)
    u, name, iterations, _ = run(solver)
    assert name == CG
    assert 0 < iterations < 20  # M + t K is within a few percent of the diagonal M
    assert solver.GetNumberOfFactorizations() == 0
    # Heat is conserved by the iterated step as by the exact one (residual 1e-13).
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    assert abs(mass @ u - mass[0]) < 1e-12 * mass[0]


def test_automatic_factors_a_long_step_and_the_filter_says_so():
    pd = with_field(meshes.icosphere(4), rough_field(meshes.icosphere(4)))
    solver = make(pd, 1.0)  # t K dominates M: no bound on the iterations
    _, name, iterations, _ = run(solver)
    assert name == BACKEND and iterations == 0
    assert solver.GetNumberOfFactorizations() == 1
    solver.SetLinearSolverToIterative()  # not diagonally dominant: still the factor
    _, name, iterations, _ = run(solver)
    assert name == BACKEND and iterations == 0
    assert solver.GetNumberOfFactorizations() == 1  # the held factor serves


def test_a_held_factor_serves_a_later_iterative_request():
    pd = with_field(meshes.icosphere(4), rough_field(meshes.icosphere(4)))
    solver = make(pd, 1e-4, method="Direct")
    direct, name, _, _ = run(solver)
    assert name == BACKEND and solver.GetNumberOfFactorizations() == 1
    solver.SetLinearSolverToAutomatic()
    again, name, iterations, _ = run(solver)
    assert name == BACKEND and iterations == 0  # a factor's solve beats any iteration
    assert solver.GetNumberOfFactorizations() == 1
    np.testing.assert_array_equal(again, direct)


def test_many_steps_of_an_iterated_system_switch_to_one_factorization():
    pd = with_field(meshes.icosphere(4), rough_field(meshes.icosphere(4)))
    solver = make(pd, 2e-3, 1)
    _, name, _, _ = run(solver)
    assert name == CG and solver.GetNumberOfFactorizations() == 0
    # The same step a thousand times: tens of iterations for each step cost more than one
    # factorization and a thousand triangular solves, so Automatic factors once and keeps it.
    solver.SetTime(2e-3 * 1000)
    solver.SetNumberOfSteps(1000)
    _, name, iterations, _ = run(solver)
    assert name == BACKEND and iterations == 0
    assert solver.GetNumberOfFactorizations() == 1
    solver.SetTime(2e-3)
    solver.SetNumberOfSteps(1)
    _, name, _, _ = run(solver)
    assert name == BACKEND and solver.GetNumberOfFactorizations() == 1


def test_linear_solver_defaults_to_automatic():
    assert H().GetLinearSolver() == H.LINEAR_SOLVER_AUTOMATIC
    assert (H.LINEAR_SOLVER_AUTOMATIC, H.LINEAR_SOLVER_DIRECT, H.LINEAR_SOLVER_ITERATIVE) == \
        (vtkdec.vtkDECOptions.AutomaticSolver, vtkdec.vtkDECOptions.DirectSolver,
         vtkdec.vtkDECOptions.IterativeSolver)
