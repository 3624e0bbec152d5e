"""Poisson solve Delta u = f: second-order convergence against analytic solutions
on the unit disk (Dirichlet) and the unit sphere (closed: compatibility and
gauge), boundary conditions and point selections, factor reuse, errors, and the
ParaView proxies DECPoissonSolve and DECHodgeDecomposition in pvpython."""
import textwrap

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList

import dectest

P = vtkdec.vtkDECPoissonSolve
POINTS, CELLS = 0, 1


def add_point_array(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    return array


def coordinates(pd):
    return vtk_to_numpy(pd.GetPoints().GetData()).astype(float)


def poisson(pd, values=None, mask=None, selection=None, expect_warnings=False, **settings):
    solver = P()
    solver.SetInputData(pd)
    if selection is not None:
        solver.SetInputData(1, selection)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    if values is not None:
        solver.SetInputArrayToProcess(1, 0, 0, POINTS, values)
    if mask is not None:
        solver.SetInputArrayToProcess(2, 0, 0, POINTS, mask)
    for key, value in settings.items():
        getattr(solver, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    if not expect_warnings:
        assert not dectest.unexpected_warnings(warnings), warnings
    u = vtk_to_numpy(out.GetPointData().GetArray(solver.GetOutputArrayName())).astype(float)
    return solver, out, u, warnings


def lumped_area(pd):
    """Barycentric vertex areas (a third of each triangle), from the coordinates."""
    pts, tris = meshes.to_arrays(pd)
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    weights = np.zeros(len(pts))
    for k in range(3):
        np.add.at(weights, tris[:, k], area / 3.0)
    return weights


def errors_of(u, exact, weights):
    return np.sqrt(np.sum(weights * (u - exact) ** 2)), np.abs(u - exact).max()


def orders(errs):
    errs = np.asarray(errs)
    return np.log2(errs[:-1] / errs[1:])


# ---------------------------------------------------------------- accuracy

def disk_problem(n_rings):
    """u = cos(pi r / 2) on the unit disk: Delta u = u'' + u'/r, u = 0 on r = 1."""
    pd = meshes.disk(n_rings=n_rings)
    x, y, _ = coordinates(pd).T
    r = np.hypot(x, y)
    k = np.pi / 2
    sinc = np.where(r > 0, np.sin(k * r) / np.where(r > 0, r, 1.0), k)  # sin(kr)/r -> k
    f = -k * k * np.cos(k * r) - k * sinc
    exact = np.cos(k * r)
    add_point_array(pd, "f", f)
    add_point_array(pd, "g", exact)
    return pd, exact


def test_disk_dirichlet_converges_at_second_order():
    """h halves with each n_rings doubling (the boundary polygon converges to the circle at O(h^2))."""
    l2, linf = [], []
    for n in (4, 8, 16, 32, 64):
        pd, exact = disk_problem(n)
        solver, out, u, _ = poisson(pd, values="g")
        boundary = np.abs(np.hypot(*coordinates(pd)[:, :2].T) - 1) < 1e-12
        np.testing.assert_allclose(u[boundary], exact[boundary], atol=1e-14)  # held
        assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == boundary.sum()
        assert out.GetFieldData().GetArray("CompatibilityCorrection").GetNumberOfTuples() == 0
        e2, ei = errors_of(u, exact, lumped_area(pd))
        l2.append(e2)
        linf.append(ei)
    print("disk L2", l2, "orders", orders(l2))
    print("disk Linf", linf, "orders", orders(linf))
    assert linf[-1] < 1e-4
    assert np.all(orders(l2) > 1.8), orders(l2)
    assert np.all(orders(linf) > 1.8), orders(linf)


@pytest.mark.parametrize("degree", [1, 2])
def test_sphere_closed_converges_at_second_order(degree):
    """Spherical harmonics: Delta Y_l = -l (l + 1) Y_l; Y_1 = z, Y_2 = (3 z^2 - 1) / 2."""
    l2, linf = [], []
    for level in (2, 3, 4, 5):
        pd = meshes.icosphere(level)
        z = coordinates(pd)[:, 2]
        y = z if degree == 1 else (3 * z * z - 1) / 2
        add_point_array(pd, "f", -degree * (degree + 1) * y)
        _, out, u, _ = poisson(pd)  # default Dirichlet: no boundary, so the closed problem
        fd = out.GetFieldData()
        assert fd.GetArray("NumberOfFixedPoints").GetValue(0) == 0
        assert fd.GetArray("CompatibilityCorrection").GetNumberOfTuples() == 1
        mass = vtkdec.operators(pd).mixed_mass.diagonal()
        assert abs(np.sum(mass * u)) < 1e-12 * np.sum(mass)  # the documented gauge
        exact = y - np.sum(mass * y) / np.sum(mass)  # the same gauge for the reference
        e2, ei = errors_of(u, exact, lumped_area(pd))
        l2.append(e2)
        linf.append(ei)
    print("sphere Y_%d L2" % degree, l2, "orders", orders(l2))
    print("sphere Y_%d Linf" % degree, linf, "orders", orders(linf))
    assert np.all(np.abs(orders(l2) - 2) < 0.2), orders(l2)
    assert np.all(np.abs(orders(linf) - 2) < 0.2), orders(linf)


def test_quadratic_with_constant_source_on_the_disk():
    """u = 1 - r^2 / 4 solves Delta u = -1 with u = 3/4 on the unit circle (header example)."""
    pd = meshes.disk(n_rings=16)
    x, y, _ = coordinates(pd).T
    exact = 1 - (x * x + y * y) / 4
    add_point_array(pd, "f", -np.ones_like(x))
    add_point_array(pd, "g", exact)
    _, _, u, _ = poisson(pd, values="g")
    assert np.abs(u - exact).max() < 2e-3


# ---------------------------------------------------- compatibility, gauge

def test_compatibility_correction_is_reported_and_removed():
    pd = meshes.icosphere(3)
    z = coordinates(pd)[:, 2]
    add_point_array(pd, "f", -2 * z + 0.3)
    _, out, u, warnings = poisson(pd, expect_warnings=True)
    assert any("non-zero mean" in w for w in warnings), warnings
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    expected = np.sum(mass * (-2 * z + 0.3)) / np.sum(mass)
    correction = out.GetFieldData().GetArray("CompatibilityCorrection").GetValue(0)
    assert abs(correction - expected) < 1e-14
    assert abs(correction - 0.3) < 1e-3
    # Same solution as for the compatible source.
    pd2 = meshes.icosphere(3)
    add_point_array(pd2, "f", -2 * z)
    _, _, u2, _ = poisson(pd2)
    np.testing.assert_allclose(u, u2, atol=1e-12)


def test_each_closed_component_gets_its_own_correction_and_gauge():
    a, b = meshes.icosphere(2), meshes.icosphere(2)
    pa, ta = meshes.to_arrays(a)
    pb, tb = meshes.to_arrays(b)
    pd = meshes.from_arrays(np.vstack([pa, pb + [3, 0, 0]]), np.vstack([ta, tb + len(pa)]))
    z = coordinates(pd)[:, 2]
    n = len(pa)
    f = -2 * z + np.where(np.arange(len(z)) < n, 1.0, -2.0)
    add_point_array(pd, "f", f)
    _, out, u, _ = poisson(pd, expect_warnings=True)
    corr = vtk_to_numpy(out.GetFieldData().GetArray("CompatibilityCorrection"))
    np.testing.assert_allclose(corr, [1.0, -2.0], atol=1e-12)
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    for part in (slice(0, n), slice(n, None)):
        assert abs(np.sum(mass[part] * u[part])) < 1e-12
        assert np.abs(u[part] - z[part]).max() < 0.03


def test_neumann_on_the_disk_with_zero_mean_source():
    """u = r^2 - r^4 / 2 has du/dr = 0 on r = 1; Delta u = 4 - 8 r^2 has zero mean."""
    errs = []
    for n in (8, 16, 32):
        pd = meshes.disk(n_rings=n)
        x, y, _ = coordinates(pd).T
        r2 = x * x + y * y
        add_point_array(pd, "f", 4 - 8 * r2)
        # The discrete mean of f is only O(h^2) small: the correction may warn.
        solver, out, u, _ = poisson(pd, expect_warnings=True,
                                    BoundaryCondition=P.NEUMANN)
        assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == 0
        mass = vtkdec.operators(pd).mixed_mass.diagonal()
        exact = r2 - r2 * r2 / 2
        exact -= np.sum(mass * exact) / np.sum(mass)
        errs.append(np.abs(u - exact).max())
    print("Neumann disk Linf", errs, "orders", orders(errs))
    assert errs[-1] < 5e-3
    assert np.all(orders(errs) > 1.5), orders(errs)


# ----------------------------------------------- boundary conditions, selections

def test_default_dirichlet_values_are_zero():
    pd, exact = disk_problem(16)
    _, _, u, _ = poisson(pd)  # no values array: u = 0 held on the boundary = cos(pi/2)
    _, _, u2, _ = poisson(pd, values="g")
    np.testing.assert_allclose(u, u2, atol=1e-10)


def point_selection(ids, field=None):
    """A vtkSelection of ids (content INDICES) as ParaView's Select Points On makes it."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkSelection, vtkSelectionNode
    node = vtkSelectionNode()
    node.SetFieldType(vtkSelectionNode.POINT if field is None else field)
    node.SetContentType(vtkSelectionNode.INDICES)
    selected = vtkIdTypeArray()
    for i in ids:
        selected.InsertNextValue(int(i))
    node.SetSelectionList(selected)
    selection = vtkSelection()
    selection.AddNode(node)
    return selection


@pytest.mark.parametrize("how", ["mask", "ids", "selection"])
def test_point_selection_replaces_the_boundary(how):
    """Holding the exact solution on the boundary and on an interior ring: the held values stay,
    and the result is closer to the exact solution than with the boundary alone."""
    pd, exact = disk_problem(16)
    r = np.hypot(*coordinates(pd)[:, :2].T)
    selected = (np.abs(r - 1) < 1e-12) | (np.abs(r - 0.5) < 1e-12)
    assert 0 < selected.sum() < len(r)
    if how == "mask":
        add_point_array(pd, "fixed", selected.astype(float))
        _, out, u, _ = poisson(pd, values="g", mask="fixed")
    elif how == "ids":
        _, out, u, _ = poisson(pd, values="g", DirichletPointIds=id_list(np.flatnonzero(selected)))
    else:
        _, out, u, _ = poisson(pd, values="g", selection=point_selection(np.flatnonzero(selected)))
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == selected.sum()
    np.testing.assert_allclose(u[selected], exact[selected], atol=1e-14)
    _, _, u_boundary, _ = poisson(pd, values="g")
    assert np.abs(u - exact).max() < np.abs(u_boundary - exact).max()


def test_extract_selection_insidedness_is_a_mask():
    """The ParaView route: a point selection through vtkExtractSelection with PreserveTopology
    gives the point array vtkInsidedness (1 selected, 0 not), usable as the mask."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkSelection, vtkSelectionNode
    from vtkmodules.vtkFiltersExtraction import vtkExtractSelection
    pd, exact = disk_problem(8)
    r = np.hypot(*coordinates(pd)[:, :2].T)
    chosen = np.flatnonzero(np.abs(r - 1) < 1e-12)[::2]  # every other boundary point
    node = vtkSelectionNode()
    node.SetFieldType(vtkSelectionNode.POINT)
    node.SetContentType(vtkSelectionNode.INDICES)
    ids = vtkIdTypeArray()
    for i in chosen:
        ids.InsertNextValue(int(i))
    node.SetSelectionList(ids)
    selection = vtkSelection()
    selection.AddNode(node)
    extract = vtkExtractSelection()
    extract.SetInputData(0, pd)
    extract.SetInputData(1, selection)
    extract.PreserveTopologyOn()
    extract.Update()
    marked = extract.GetOutput()
    assert marked.IsA("vtkPolyData")
    _, out, u, _ = poisson(marked, values="g", mask="vtkInsidedness")
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == len(chosen)
    np.testing.assert_allclose(u[chosen], exact[chosen], atol=1e-14)


def test_a_selection_without_the_boundary_leaves_it_neumann():
    """Holding only the centre: u - u(0) solves the Neumann problem (zero flux at r = 1)."""
    pd = meshes.disk(n_rings=16)
    x, y, _ = coordinates(pd).T
    r2 = x * x + y * y
    add_point_array(pd, "f", 4 - 8 * r2)
    exact = r2 - r2 * r2 / 2  # exact(0) = 0
    centre = int(np.argmin(r2))
    ids = vtkIdList()
    ids.InsertNextId(centre)
    # Not a floating problem any more: no compatibility projection, so the
    # discrete mean of f (O(h^2)) enters the solution at O(h^2) too.
    _, out, u, _ = poisson(pd, DirichletPointIds=ids)
    assert u[centre] == 0.0
    assert out.GetFieldData().GetArray("CompatibilityCorrection").GetNumberOfTuples() == 0
    assert np.abs(u - exact).max() < 2e-2


def test_a_cell_selection_holds_the_points_of_its_cells():
    from vtkmodules.vtkCommonDataModel import vtkSelectionNode
    pd, _ = disk_problem(8)
    cells = [0, 7]
    held = sorted({pd.GetCell(c).GetPointId(k) for c in cells for k in range(3)})
    _, out, u, _ = poisson(pd, selection=point_selection(cells, vtkSelectionNode.CELL))
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == len(held)
    assert np.all(u[held] == 0.0) and np.count_nonzero(u == 0.0) == len(held)
    _, _, by_ids, _ = poisson(pd, DirichletPointIds=id_list(held))
    np.testing.assert_array_equal(u, by_ids)


def test_a_selection_names_the_input_points_of_a_grid():
    """On a non-polydata input (its surface extracted and numbered anew) the selection's ids
    are the input's points, mapped through vtkOriginalPointIds."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkUnstructuredGrid
    pd, _ = disk_problem(8)
    p, t = meshes.to_arrays(pd)
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.vstack([[[9.0, 9.0, 9.0]], p]), deep=1))  # point 0 unused
    grid.SetPoints(points)
    for tri in t + 1:
        grid.InsertNextCell(VTK_TRIANGLE, 3, [int(i) for i in tri])
    f = vtk_to_numpy(pd.GetPointData().GetArray("f"))
    add_point_array(grid, "f", np.concatenate([[0.0], f]))
    held = [0, 5, 17]  # of the disk
    _, _, reference, _ = poisson(pd, DirichletPointIds=id_list(held))
    _, out, u, _ = poisson(grid, selection=point_selection([i + 1 for i in held]))
    original = vtk_to_numpy(out.GetPointData().GetArray("vtkOriginalPointIds"))
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == len(held)
    np.testing.assert_allclose(u, reference[original - 1], atol=1e-12)


def test_a_selection_of_nothing_is_warned_and_a_mixed_one_refused():
    from vtkmodules.vtkCommonDataModel import vtkSelectionNode
    pd, _ = disk_problem(8)
    _, out, _, warnings = poisson(pd, selection=point_selection([10 ** 6]), expect_warnings=True)
    assert any("holds no point" in w for w in warnings), warnings
    mixed = point_selection([0])
    mixed.AddNode(point_selection([1], vtkSelectionNode.CELL).GetNode(0))
    solver = P()
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputData(1, mixed)
    _, errors, _ = dectest.run_filter(solver)
    assert errors and "Dirichlet selection: the selection mixes points and cells" in errors[0]


def test_neumann_ignores_a_selection_with_a_warning():
    pd, _ = disk_problem(8)
    add_point_array(pd, "fixed", np.ones(pd.GetNumberOfPoints()))
    _, out, _, warnings = poisson(pd, mask="fixed", expect_warnings=True,
                                  BoundaryCondition=P.NEUMANN)
    assert any("ignored" in w for w in warnings), warnings
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == 0


def id_list(ids):
    result = vtkIdList()
    for i in ids:
        result.InsertNextId(int(i))
    return result


def test_none_selects_no_optional_array():
    pd, _ = disk_problem(8)
    _, _, u, _ = poisson(pd, values="None", mask="None")
    _, _, u2, _ = poisson(pd)
    np.testing.assert_array_equal(u, u2)


def test_several_components_are_solved_column_by_column():
    pd, exact = disk_problem(8)
    f = vtk_to_numpy(pd.GetPointData().GetArray("f"))
    add_point_array(pd, "f", np.stack([f, 2 * f], axis=1))
    add_point_array(pd, "g", np.stack([exact, 2 * exact], axis=1))
    _, _, u, _ = poisson(pd, values="g")
    assert u.shape == (len(f), 2)
    np.testing.assert_allclose(u[:, 1], 2 * u[:, 0], atol=1e-12)


# ----------------------------------------------------------- factor reuse

def test_factorization_is_reused_when_only_the_data_change():
    pd, exact = disk_problem(8)
    solver, out, u, _ = poisson(pd, values="g")
    assert solver.GetNumberOfFactorizations() == 1
    solver_name = out.GetFieldData().GetAbstractArray("DECSolver").GetValue(0)
    assert solver_name in ("CHOLMOD", "Eigen SimplicialLDLT")
    # New source and new held values: same factor.
    f = pd.GetPointData().GetArray("f")
    vtk_to_numpy(f)[:] *= 2
    f.Modified()
    g = pd.GetPointData().GetArray("g")
    vtk_to_numpy(g)[:] *= 2
    g.Modified()
    out, errors, _ = dectest.run_filter(solver)
    assert not errors
    u2 = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    np.testing.assert_allclose(u2, 2 * u, atol=1e-12)
    assert solver.GetNumberOfFactorizations() == 1
    # A new mass changes M, not K: the same factor.
    solver.SetMassToBarycentric()
    dectest.run_filter(solver)
    assert solver.GetNumberOfFactorizations() == 1
    # A new formulation or a new fixed set: a new factor.
    solver.SetFormulationToBarycentricDEC()
    dectest.run_filter(solver)
    assert solver.GetNumberOfFactorizations() == 2
    ids = vtkIdList()
    ids.InsertNextId(0)
    solver.SetDirichletPointIds(ids)
    dectest.run_filter(solver)
    assert solver.GetNumberOfFactorizations() == 3
    ids.InsertNextId(1)
    ids.Modified()  # vtkIdList::InsertNextId does not bump the MTime
    dectest.run_filter(solver)
    assert solver.GetNumberOfFactorizations() == 4


# ------------------------------------------------------------ robustness

def test_intrinsic_delaunay_option():
    """Passes whether or not the intrinsic Delaunay Laplacian is built yet (skips then)."""
    pd = meshes.obtuse_grid()
    x, y, _ = coordinates(pd).T
    exact = x * x + y * y  # Delta = 4
    add_point_array(pd, "f", 4 * np.ones_like(x))
    add_point_array(pd, "g", exact)
    solver = P()
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "g")
    solver.IntrinsicDelaunayOn()
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    flips = out.GetFieldData().GetArray("IntrinsicDelaunayFlips").GetValue(0)
    assert flips > 0  # the grid is sheared: many edges are not Delaunay
    u = vtk_to_numpy(out.GetPointData().GetArray("Solution")).copy()
    # Off again: no flips reported, and the extrinsic cotan weights (negative on
    # the sheared grid) are further from the exact solution.
    solver.IntrinsicDelaunayOff()
    out, errors, _ = dectest.run_filter(solver)
    assert not errors
    assert out.GetFieldData().GetArray("IntrinsicDelaunayFlips") is None
    u_extrinsic = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    error, error_extrinsic = np.abs(u - exact).max(), np.abs(u_extrinsic - exact).max()
    print("obtuse grid Linf: intrinsic Delaunay %g, extrinsic %g" % (error, error_extrinsic))
    assert error < 0.5 * error_extrinsic


def test_source_must_be_a_point_array():
    pd = meshes.icosphere(1)
    array = numpy_to_vtk(np.ones(pd.GetNumberOfCells()), deep=1)
    array.SetName("f")
    pd.GetCellData().AddArray(array)
    solver = P()
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, CELLS, "f")
    _, errors, _ = dectest.run_filter(solver)
    assert errors and "0-form" in errors[0]


def test_bad_dirichlet_inputs_are_errors():
    pd, exact = disk_problem(4)
    add_point_array(pd, "g2", np.stack([exact, exact], axis=1))
    for setup, message in (
        (lambda s: s.SetInputArrayToProcess(1, 0, 0, POINTS, "g2"), "components"),
        (lambda s: s.SetInputArrayToProcess(1, 0, 0, POINTS, "missing"), "not found"),
        (lambda s: s.SetInputArrayToProcess(2, 0, 0, POINTS, "missing"), "not found"),
    ):
        solver = P()
        solver.SetInputData(pd)
        solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
        setup(solver)
        _, errors, _ = dectest.run_filter(solver)
        assert errors and message in errors[0], errors
    ids = vtkIdList()
    ids.InsertNextId(10 ** 6)
    solver = P()
    solver.SetInputData(pd)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetDirichletPointIds(ids)
    _, errors, _ = dectest.run_filter(solver)
    assert errors and "out of range" in errors[0]


def test_unused_points_get_zero():
    pd, exact = disk_problem(4)
    pts, tris = meshes.to_arrays(pd)
    pd2 = meshes.from_arrays(np.vstack([pts, [[5.0, 5.0, 0.0]]]), tris)
    f = vtk_to_numpy(pd.GetPointData().GetArray("f"))
    add_point_array(pd2, "f", np.append(f, 7.0))
    add_point_array(pd2, "g", np.append(exact, 7.0))
    solver = P()
    solver.SetInputData(pd2)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "g")
    out, errors, _ = dectest.run_filter(solver)  # an isolated-point warning is expected
    assert not errors
    u = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    assert u[-1] == 0.0
    _, _, u_ref, _ = poisson(pd, values="g")
    np.testing.assert_allclose(u[:-1], u_ref, atol=1e-13)


# ------------------------------------------------------------- ParaView

PVPYTHON_SCRIPT = textwrap.dedent("""
    import sys
    import numpy as np
    from paraview.simple import (LoadPlugin, Sphere, Triangulate, Clean, Calculator,
                                 IDSelectionSource, ExtractSelection)
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    mesh = Clean(Input=Triangulate(Input=Sphere(ThetaResolution=24, PhiResolution=24)))
    calc = Calculator(Input=mesh, ResultArrayName="f", Function="-2*coordsZ/0.25")
    # A point selection as a mask: Extract Selection with Preserve Topology.
    selection = IDSelectionSource(FieldType="POINT", IDs=[0, 0, 0, 1])
    marked = ExtractSelection(Input=calc, Selection=selection)
    marked.PreserveTopology = 1
    poisson = DECPoissonSolve(Input=marked, SelectInputArray=["POINTS", "f"])
    print("DEFAULTS", poisson.DirichletValues[1], poisson.FixedPoints[1], poisson.BoundaryCondition)
    out = servermanager.Fetch(poisson)
    u = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    z = vtk_to_numpy(out.GetPoints().GetData())[:, 2]
    print("CLOSED", out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0),
          bool(np.abs(u - z).max() < 0.02))
    poisson.FixedPoints = ["POINTS", "vtkInsidedness"]
    out = servermanager.Fetch(poisson)
    u = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    print("FIXED", out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0),
          bool(u[0] == 0.0 and u[1] == 0.0))
    print("PPROPS", sorted(poisson.ListProperties()))
    d = DECExteriorDerivative(Input=calc, SelectInputArray=["POINTS", "f"])
    hodge = DECHodgeDecomposition(Input=d, SelectInputArray=["FIELD", "ExteriorDerivative"],
                                  DualType="Barycentric", ComputeHarmonicBasis=1)
    out = servermanager.Fetch(hodge)
    fd = out.GetFieldData()
    exact = vtk_to_numpy(fd.GetArray("Exact"))
    omega = vtk_to_numpy(fd.GetArray("ExteriorDerivative"))
    print("HODGE", fd.GetArray("HarmonicBasisSize").GetValue(0), bool(np.abs(exact - omega).max() < 1e-9))
    print("HPROPS", sorted(hodge.ListProperties()))
""")


def test_pvpython_proxies_with_a_selection_mask(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, 'solvers_pv.py')
    lines = dict(line.split(" ", 1) for line in result.stdout.splitlines() if " " in line)
    assert lines.get("DEFAULTS") == "None None 'Dirichlet'", result.stdout + result.stderr
    assert lines.get("CLOSED") == "0 True"
    assert lines.get("FIXED") == "2 True"
    assert lines.get("PPROPS") == str(sorted([
        "BoundaryCondition", "DirichletSelection", "DirichletValues", "FixedPoints",
        "Formulation", "Input", "IntrinsicDelaunay", "KeepFactorizations", "Mass",
        "OutputArrayName", "SelectInputArray"]))
    assert lines.get("HODGE") == "0 True"
    assert lines.get("HPROPS") == str(sorted(["ComputeHarmonicBasis", "DualType", "Input",
                                              "KeepFactorizations", "SelectInputArray"]))
