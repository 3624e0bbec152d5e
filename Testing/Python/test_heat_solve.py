"""Heat flow: analytic decay on the sphere, conservation, boundary conditions, reuse.

The factorizations go through the private vtkDECLinearSolver (CHOLMOD or
Eigen); their reuse is checked with GetNumberOfFactorizations().
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData

import dectest

H = vtkdec.vtkDECHeatSolve


def with_coordinate(pd, axis=2, name="u0"):
    points = vtk_to_numpy(pd.GetPoints().GetData())
    array = numpy_to_vtk(points[:, axis].copy(), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    return pd, points[:, axis].copy()


def heat(pd, **settings):
    solver = H()
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    for key, value in settings.items():
        getattr(solver, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    values = vtk_to_numpy(out.GetPointData().GetArray(solver.GetOutputArrayName()))
    return solver, out, values, warnings


@pytest.mark.parametrize("scheme", [H.BACKWARD_EULER, H.CRANK_NICOLSON, H.FORWARD_EULER])
def test_z_on_the_sphere_decays_like_exp_minus_2_alpha_t(scheme):
    pd, z = with_coordinate(meshes.icosphere(4))
    alpha, t = 0.5, 0.2
    steps = 400 if scheme == H.FORWARD_EULER else 100
    _, _, u, warnings = heat(pd, Time=t, NumberOfSteps=steps, DiffusionCoefficient=alpha,
                             Scheme=scheme)
    assert not warnings, warnings
    exact = np.exp(-2 * alpha * t) * z
    assert np.abs(u - exact).max() < 5e-3


def test_crank_nicolson_is_second_order_in_time():
    pd, z = with_coordinate(meshes.icosphere(3))
    # Compare against a fine-step reference on the same mesh (space error cancels).
    _, _, ref, _ = heat(pd, Time=0.5, NumberOfSteps=2000, Scheme=H.CRANK_NICOLSON)
    errs = {}
    for scheme in (H.BACKWARD_EULER, H.CRANK_NICOLSON):
        errs[scheme] = []
        for steps in (10, 20, 40):
            _, _, u, _ = heat(pd, Time=0.5, NumberOfSteps=steps, Scheme=scheme)
            errs[scheme].append(np.abs(u - ref).max())
    be = np.log2(np.array(errs[H.BACKWARD_EULER][:-1]) / errs[H.BACKWARD_EULER][1:])
    cn = np.log2(np.array(errs[H.CRANK_NICOLSON][:-1]) / errs[H.CRANK_NICOLSON][1:])
    assert np.all(np.abs(be - 1) < 0.15), be
    assert np.all(np.abs(cn - 2) < 0.2), cn


@pytest.mark.parametrize("scheme", [H.BACKWARD_EULER, H.CRANK_NICOLSON, H.FORWARD_EULER])
@pytest.mark.parametrize("mesh", ["torus", "hemisphere", "obtuse_grid"])
def test_neumann_conserves_total_heat(scheme, mesh):
    pd = getattr(meshes, mesh)()
    pd, x = with_coordinate(pd, axis=0)
    u0 = np.cos(3 * x) + 2.0
    arr = numpy_to_vtk(u0, deep=1)
    arr.SetName("u0")
    pd.GetPointData().AddArray(arr)
    steps = 2000 if scheme == H.FORWARD_EULER else 20
    _, _, u, _ = heat(pd, Time=0.01, NumberOfSteps=steps, Scheme=scheme)
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    before, after = np.sum(mass * u0), np.sum(mass * u)
    assert abs(after - before) <= 1e-10 * abs(before)
    assert np.ptp(u) < np.ptp(u0)  # and it really diffused


def test_dirichlet_holds_boundary_values_and_interior_tends_to_harmonic():
    pd = meshes.disk(n_rings=10)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    x, y = points[:, 0], points[:, 1]
    harmonic = x * x - y * y  # Delta = 0 in the plane
    bump = harmonic + np.where(np.hypot(x, y) < 0.7, 0.3 * np.cos(np.hypot(x, y) * np.pi / 1.4), 0.0)
    arr = numpy_to_vtk(bump.copy(), deep=1)
    arr.SetName("u0")
    pd.GetPointData().AddArray(arr)
    _, out, u, _ = heat(pd, Time=5.0, NumberOfSteps=50, BoundaryCondition=H.DIRICHLET)
    boundary = np.isclose(np.hypot(x, y), 1.0)
    assert boundary.sum() > 10
    np.testing.assert_array_equal(u[boundary], bump[boundary])
    # After a long time the solution is the discrete harmonic extension (close to x^2 - y^2).
    assert np.abs(u - harmonic).max() < 0.02


def test_dirichlet_on_a_closed_mesh_warns_and_acts_like_neumann():
    pd, _ = with_coordinate(meshes.icosphere(2))
    _, _, u_d, warnings = heat(pd, BoundaryCondition=H.DIRICHLET)
    assert any("closed mesh" in w for w in warnings)
    _, _, u_n, _ = heat(pd)
    np.testing.assert_allclose(u_d, u_n, rtol=0, atol=1e-14)


def test_factorization_is_reused_across_executions():
    pd, _ = with_coordinate(meshes.icosphere(3))
    solver = H()
    solver.SetLinearSolverToDirect()  # factor reuse is what is tested
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 1
    solver.SetOutputArrayName("other")
    solver.Update()
    # Same step: Time and NumberOfSteps doubled together.
    solver.SetTime(2 * solver.GetTime())
    solver.SetNumberOfSteps(2 * solver.GetNumberOfSteps())
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 1
    solver.SetDiffusionCoefficient(2.0)
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 2
    solver.SetScheme(H.CRANK_NICOLSON)
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 3
    out = solver.GetOutput()
    name = out.GetFieldData().GetAbstractArray("DECSolver").GetValue(0)
    assert name == H.GetSolverName() and name in ("CHOLMOD", "Eigen SimplicialLDLT")


def test_forward_euler_warns_beyond_its_stability_bound():
    pd, _ = with_coordinate(meshes.icosphere(3))
    solver = H()
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.SetSchemeToForwardEuler()
    solver.SetTime(0.1)
    solver.SetNumberOfSteps(5)
    _, errors, warnings = dectest.run_filter(solver)
    assert any("unstable" in w for w in warnings), warnings


def test_zero_time_returns_the_initial_values():
    pd, z = with_coordinate(meshes.torus())
    _, _, u, _ = heat(pd, Time=0.0)
    np.testing.assert_array_equal(u, z)


def test_circumcentric_mass_on_obtuse_mesh_is_refused_with_a_reason():
    pd, _ = with_coordinate(meshes.obtuse_grid())
    solver = H()
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.SetMassToCircumcentric()
    _, errors, _ = dectest.run_filter(solver)
    voronoi = vtkdec.operators(pd, dual_type="circumcentric").star0.diagonal()
    if (voronoi <= 0).any():
        assert any("mass" in e for e in errors), errors
    else:
        assert not errors


def test_report_time_steps_scrubs_with_one_factorization():
    pd, z = with_coordinate(meshes.icosphere(3))
    solver = H()
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.SetTime(0.2)
    solver.SetNumberOfSteps(20)
    solver.ReportTimeStepsOn()
    solver.UpdateInformation()
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
    info = solver.GetOutputInformation(0)
    times = [info.Get(SDDP.TIME_STEPS(), k) for k in range(info.Length(SDDP.TIME_STEPS()))]
    np.testing.assert_allclose(times, np.linspace(0, 0.2, 21), atol=1e-15)
    results = {}
    for t in (0.05, 0.1, 0.2, 0.0, 0.12):  # forward, forward, backward, forward
        solver.UpdateTimeStep(t)
        out = solver.GetOutput()
        assert abs(out.GetInformation().Get(out.DATA_TIME_STEP()) - t) < 1e-12
        results[t] = vtk_to_numpy(out.GetPointData().GetArray("Heat")).copy()
    assert solver.GetNumberOfFactorizations() == 1
    np.testing.assert_array_equal(results[0.0], z)
    # Same answer as a plain solve to that time with the same step.
    for t, steps in ((0.1, 10), (0.12, 12), (0.2, 20)):
        _, _, u, _ = heat(pd, Time=t, NumberOfSteps=steps)
        np.testing.assert_allclose(results[t], u, rtol=0, atol=1e-13)


def _laplacian_of(pd, values, **settings):
    copy = vtkPolyData()
    copy.ShallowCopy(pd)
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    array.SetName("u")
    copy.GetPointData().AddArray(array)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(copy)
    lap.SetInputArrayToProcess(0, 0, 0, 0, "u")
    for key, value in settings.items():
        getattr(lap, "Set" + key)(value)
    lap.Update()
    return vtk_to_numpy(lap.GetOutput().GetPointData().GetArray("Laplacian"))


@pytest.mark.parametrize("formulation", [H.COTAN, H.BARYCENTRIC_DEC])
def test_backward_euler_step_solves_with_the_laplacian_of_its_formulation(formulation):
    """One step u1 of (M + dt K) u1 = M u0 satisfies (u1 - u0) / dt = Delta u1, with
    Delta the DEC Laplacian filter of the same Formulation and Mass."""
    pd = meshes.obtuse_grid(10, shear=1.4)
    xy = vtk_to_numpy(pd.GetPoints().GetData())[:, :2]
    z = xy[:, 0] ** 2 + 0.5 * xy[:, 1] ** 3
    u0 = numpy_to_vtk(z, deep=1)
    u0.SetName("u0")
    pd.GetPointData().AddArray(u0)
    dt = 0.01
    solver, _, u1, _ = heat(pd, Time=dt, NumberOfSteps=1, Formulation=formulation)
    assert solver.GetFormulation() == formulation
    same = _laplacian_of(pd, u1, Formulation=formulation)
    other = _laplacian_of(
        pd, u1, Formulation=H.COTAN if formulation == H.BARYCENTRIC_DEC else H.BARYCENTRIC_DEC)
    rate = (u1 - z) / dt
    scale = np.abs(same).max()
    assert np.abs(rate - same).max() < 1e-8 * scale
    # The other operator is measurably different on this obtuse mesh.
    assert np.abs(rate - other).max() > 1e-3 * scale


def test_changing_the_formulation_or_the_mass_refactors():
    pd, _ = with_coordinate(meshes.obtuse_grid(8, shear=1.4))
    solver = H()
    solver.SetLinearSolverToDirect()  # factor reuse is what is tested
    solver.SetTimeScaleToAbsolute()  # times below are absolute
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 1
    solver.SetFormulationToBarycentricDEC()
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 2
    solver.SetMassToBarycentric()  # the mass enters M + alpha dt K too
    solver.Update()
    assert solver.GetNumberOfFactorizations() == 3


def test_default_time_is_in_units_of_the_surface_area():
    """The same default Time gives the same picture on a unit sphere and on one 200 times
    larger (t = Time * A); TimeScale Absolute runs to t = Time itself."""
    results = {}
    for radius in (1.0, 200.0):
        pd, z = with_coordinate(meshes.icosphere(3, radius=radius))
        solver = H()
        solver.SetInputData(pd)
        solver.SetInputArrayToProcess(0, 0, 0, 0, "u0")
        assert solver.GetTimeScale() == H.TIME_SURFACE_AREA and solver.GetTime() == 0.01
        out, errors, _ = dectest.run_filter(solver)
        assert not errors, errors
        u = vtk_to_numpy(out.GetPointData().GetArray("Heat"))
        results[radius] = u / radius
        points, triangles = meshes.to_arrays(pd)
        a, b, c = (points[triangles[:, k]] for k in range(3))
        area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
        t = out.GetFieldData().GetArray("HeatTime").GetValue(0)
        assert t == pytest.approx(0.01 * area, rel=1e-12)
        # A visible change: z decays by about exp(-2 t / R^2) = exp(-0.08 pi) on any radius.
        assert np.abs(u / z - np.exp(-2 * t / radius ** 2))[np.abs(z) > 0.5 * radius].max() < 0.02
    np.testing.assert_allclose(results[1.0], results[200.0], atol=1e-9)
    _, out, _, _ = heat(with_coordinate(meshes.icosphere(3))[0], Time=0.01)
    assert out.GetFieldData().GetArray("HeatTime").GetValue(0) == pytest.approx(0.01)
