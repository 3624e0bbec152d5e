"""Volume Poisson solve Delta u = f on grids of tetrahedra: second-order L2 convergence in the
unit cube against manufactured solutions (zero and non-zero Dirichlet data, regular and
jittered grids), exact reproduction of linear functions, equality with the P1 finite-element
system assembled here from the coordinates (Dirichlet, mask, Neumann), the Neumann
compatibility correction and gauge, factor reuse, the Dirichlet selection on input port 1 (ids
of points, a frustum, ids of cells) against the P1 system with the same held points, and refused
input."""
import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkSelection, vtkSelectionNode

import dectest

POINTS, CELLS = 0, 1


def add_point_array(grid, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    grid.GetPointData().AddArray(array)
    return array


def p1_system(grid):
    """The P1 stiffness K (sum over tetrahedra of |V| grad l_a . grad l_b), the lumped mass
    (|V| / 4 per corner) and the boundary vertices (corners of faces of one tetrahedron),
    from the coordinates alone."""
    pts, tets = meshes.grid_to_arrays(grid)
    n = len(pts)
    x = pts[tets]                                   # (T, 4, 3)
    edges = x[:, 1:, :] - x[:, :1, :]               # (T, 3, 3)
    det = np.linalg.det(edges)
    vol = np.abs(det) / 6.0
    inv = np.linalg.inv(edges)                      # rows of inv^T: gradients of l1..l3
    grads = np.empty((len(tets), 4, 3))
    grads[:, 1:, :] = np.transpose(inv, (0, 2, 1))
    grads[:, 0, :] = -grads[:, 1:, :].sum(axis=1)
    local = vol[:, None, None] * np.einsum("tai,tbi->tab", grads, grads)
    rows = np.repeat(tets, 4, axis=1).ravel()
    cols = np.tile(tets, (1, 4)).ravel()
    K = sp.csr_matrix((local.ravel(), (rows, cols)), shape=(n, n))
    mass = np.zeros(n)
    for k in range(4):
        np.add.at(mass, tets[:, k], vol / 4.0)
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]],
                                    tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]]), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    boundary = np.zeros(n, dtype=bool)
    boundary[unique[counts == 1].ravel()] = True
    return K, mass, boundary


def fem_dirichlet(K, mass, f, held, g):
    """K u = -M f on the free vertices, u = g on the held ones (scipy's spsolve)."""
    free = ~held
    u = np.where(held, g, 0.0)
    rhs = -mass[free] * f[free] - K[free][:, held] @ g[held]
    u[free] = spla.spsolve(K[free][:, free].tocsc(), rhs)
    return u


def poisson(grid, f, values=None, mask=None, expect_warnings=False, solver=None, selection=None,
            **settings):
    add_point_array(grid, "f", f)
    if solver is None:
        solver = vtkdec.vtkDECVolumePoissonSolve()
        solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputData(grid)
    if selection is not None:
        solver.SetInputData(1, selection)
    if values is not None:
        add_point_array(grid, "g", values)
        solver.SetInputArrayToProcess(1, 0, 0, POINTS, "g")
    if mask is not None:
        add_point_array(grid, "mask", mask)
        solver.SetInputArrayToProcess(2, 0, 0, POINTS, "mask")
    for key, value in settings.items():
        getattr(solver, "Set" + key)(value)
    grid.Modified()
    out, errors, warnings = dectest.run_filter(solver)
    assert not errors, errors
    if not expect_warnings:
        assert not warnings, warnings
    u = vtk_to_numpy(out.GetPointData().GetArray(solver.GetOutputArrayName())).astype(float)
    return solver, out, u, warnings


def coordinates(grid):
    return vtk_to_numpy(grid.GetPoints().GetData()).astype(float)


def sine_problem(p):
    x, y, z = p.T
    u = np.sin(np.pi * x) * np.sin(np.pi * y) * np.sin(np.pi * z)
    return u, -3.0 * np.pi ** 2 * u


def exp_problem(p):
    x, y, z = p.T
    return np.exp(x) * y + z ** 2, np.exp(x) * y + 2.0


def lumped_mass(grid):
    """|V| / 4 at each corner of every tetrahedron, from the coordinates."""
    pts, tets = meshes.grid_to_arrays(grid)
    x = pts[tets]
    vol = np.abs(np.linalg.det(x[:, 1:, :] - x[:, :1, :])) / 6.0
    mass = np.zeros(len(pts))
    for k in range(4):
        np.add.at(mass, tets[:, k], vol / 4.0)
    return mass


def observed_orders(problem, jitter, sizes):
    """Mass-weighted L2 errors on tetrahedral_box(n) and the orders log(e1/e2) / log(n2/n1)."""
    errors = []
    for n in sizes:
        grid = meshes.tetrahedral_box(n, jitter=jitter, seed=3)
        exact, f = problem(coordinates(grid))
        _, _, u, _ = poisson(grid, f, values=exact)
        errors.append(np.sqrt(np.sum(lumped_mass(grid) * (u - exact) ** 2)))
    errors = np.array(errors)
    sizes = np.array(sizes, dtype=float)
    return errors, np.log(errors[:-1] / errors[1:]) / np.log(sizes[1:] / sizes[:-1])


# ---------------------------------------------------------------- accuracy

# Measured (seed 3), orders between successive sizes:
#   regular, n = 4, 8, 16:       sine 2.03, 2.01; exp 1.86, 1.97
#   jitter 0.2, n = 4, 8, 16, 24: sine 1.87, 1.89, 1.95; exp 1.72, 1.62, 1.86
# On the jittered grids the exp problem is pre-asymptotic at n = 16 (its error there is 25
# times the regular grid's, where the Kuhn split superconverges), so the jittered runs add
# n = 24 and the order >= 1.8 is asserted on the finest pair.
@pytest.mark.parametrize("jitter, sizes", [(0.0, (4, 8, 16)), (0.2, (4, 8, 16, 24))],
                         ids=["regular", "jittered"])
@pytest.mark.parametrize("problem", [sine_problem, exp_problem], ids=["sine", "exp"])
def test_second_order_l2_convergence_in_the_unit_cube(problem, jitter, sizes):
    errors, orders = observed_orders(problem, jitter, sizes)
    assert np.all(errors[1:] < errors[:-1]), errors
    assert orders[-1] >= 1.8, (errors, orders)
    assert orders.min() >= 1.5, (errors, orders)


def test_linear_function_reproduced_exactly_with_its_dirichlet_values():
    grid = meshes.tetrahedral_box(5, jitter=0.25, seed=1)
    x, y, z = coordinates(grid).T
    exact = 1.0 + 2.0 * x - 3.0 * y + 0.5 * z
    _, _, u, _ = poisson(grid, np.zeros_like(x), values=exact)
    assert np.abs(u - exact).max() < 1e-10


def test_equals_the_p1_finite_element_solution_assembled_from_coordinates():
    grid = meshes.tetrahedral_box(6, jitter=0.2, seed=7)
    p = coordinates(grid)
    exact, f = exp_problem(p)
    K, mass, boundary = p1_system(grid)
    _, out, u, _ = poisson(grid, f, values=exact)
    reference = fem_dirichlet(K, mass, f, boundary, exact)
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()
    fixed = out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0)
    assert fixed == int(boundary.sum())
    assert out.GetFieldData().GetArray("CompatibilityCorrection").GetNumberOfTuples() == 0


def test_zero_dirichlet_values_when_none_are_selected():
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=2)
    _, f = sine_problem(coordinates(grid))
    K, mass, boundary = p1_system(grid)
    _, _, u, _ = poisson(grid, f)
    reference = fem_dirichlet(K, mass, f, boundary, np.zeros(len(f)))
    assert np.abs(u[boundary]).max() == 0.0
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()


def test_mask_replaces_the_boundary_as_fixed_set():
    # Held on the face x = 0 only: the other faces get the natural condition.
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=4)
    p = coordinates(grid)
    mask = (p[:, 0] == 0.0).astype(float)
    f = np.cos(p[:, 1]) + p[:, 2]
    g = np.sin(p[:, 1] + p[:, 2])
    K, mass, _ = p1_system(grid)
    _, out, u, _ = poisson(grid, f, values=g, mask=mask)
    reference = fem_dirichlet(K, mass, f, mask > 0, g)
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == int(mask.sum())


def test_dirichlet_point_ids_hold_those_points():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=5)
    p = coordinates(grid)
    held = np.flatnonzero(p[:, 2] == 1.0)
    ids = vtkIdList()
    for v in held:
        ids.InsertNextId(int(v))
    f = np.ones(len(p))
    K, mass, _ = p1_system(grid)
    mask = np.zeros(len(p), dtype=bool)
    mask[held] = True
    _, _, u, _ = poisson(grid, f, DirichletPointIds=ids)
    reference = fem_dirichlet(K, mass, f, mask, np.zeros(len(p)))
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()


def id_selection(ids, field=vtkSelectionNode.POINT):
    """A vtkSelection of ids (content INDICES), as ParaView's Select Points (Cells) On makes it."""
    selected = vtkIdTypeArray()
    for i in ids:
        selected.InsertNextValue(int(i))
    node = vtkSelectionNode()
    node.SetFieldType(field)
    node.SetContentType(vtkSelectionNode.INDICES)
    node.SetSelectionList(selected)
    selection = vtkSelection()
    selection.AddNode(node)
    return selection


def frustum_selection(x, y, z):
    """The frustum of Select Points Through: the box x[0] < x < x[1], ... as its 8 homogeneous
    corners in vtkFrustumSelector's order (x, then y, then near z[1] and far z[0])."""
    corners = vtkDoubleArray()
    corners.SetNumberOfComponents(4)
    for cx in x:
        for cy in y:
            for cz in (z[1], z[0]):
                corners.InsertNextTuple4(cx, cy, cz, 1.0)
    node = vtkSelectionNode()
    node.SetFieldType(vtkSelectionNode.POINT)
    node.SetContentType(vtkSelectionNode.FRUSTUM)
    node.SetSelectionList(corners)
    selection = vtkSelection()
    selection.AddNode(node)
    return selection


def held_by_selection(kind, grid):
    """A selection of that kind and the points it must hold, found here from the coordinates
    (ids, a box between the grid lines) or the cells (the corners of the selected tetrahedra)."""
    p = coordinates(grid)
    _, tets = meshes.grid_to_arrays(grid)
    held = np.zeros(len(p), dtype=bool)
    if kind == "point ids":
        ids = np.flatnonzero((p[:, 2] == 1.0) | (np.abs(p - 0.5).max(axis=1) < 0.2))
        held[ids] = True
        return id_selection(ids), held
    if kind == "frustum":
        # Planes half-way between grid lines: the jitter (1/30 at most) never crosses them.
        box = [(0.25, 0.75), (0.25, 0.75), (7 / 12, 2.0)]
        held[:] = np.all([(p[:, k] > box[k][0]) & (p[:, k] < box[k][1]) for k in range(3)],
                         axis=0)
        return frustum_selection(*box), held
    cells = np.arange(0, len(tets), 7)
    held[tets[cells].ravel()] = True
    return id_selection(cells, vtkSelectionNode.CELL), held


@pytest.mark.parametrize("kind", ["point ids", "frustum", "cell ids"])
def test_dirichlet_selection_holds_exactly_its_points(kind):
    grid = meshes.tetrahedral_box(6, jitter=0.2, seed=11)
    p = coordinates(grid)
    selection, held = held_by_selection(kind, grid)
    assert 0 < held.sum() < len(p) and not np.array_equal(held, p1_system(grid)[2])
    f = np.cos(p[:, 0]) + p[:, 1] * p[:, 2]
    g = np.sin(p[:, 0] + 2 * p[:, 1]) - p[:, 2]
    K, mass, _ = p1_system(grid)
    _, out, u, _ = poisson(grid, f, values=g, selection=selection)
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == held.sum()
    np.testing.assert_array_equal(u[held], g[held])
    reference = fem_dirichlet(K, mass, f, held, g)
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()


def test_dirichlet_selection_joins_the_mask_and_the_ids():
    grid = meshes.tetrahedral_box(5, jitter=0.2, seed=12)
    p = coordinates(grid)
    face = p[:, 0] == 0.0
    corner = np.flatnonzero(p[:, 0] + p[:, 1] + p[:, 2] == 3.0)
    top = np.flatnonzero(p[:, 2] == 1.0)
    ids = vtkIdList()
    ids.InsertNextId(int(corner[0]))
    held = face.copy()
    held[top] = True
    held[corner] = True
    f = np.ones(len(p))
    K, mass, _ = p1_system(grid)
    _, out, u, _ = poisson(grid, f, mask=face.astype(float), selection=id_selection(top),
                           DirichletPointIds=ids)
    assert out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0) == held.sum()
    reference = fem_dirichlet(K, mass, f, held, np.zeros(len(p)))
    assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max()


def test_dirichlet_selection_is_ignored_with_neumann_and_mixed_kinds_are_refused():
    grid = meshes.tetrahedral_box(4)
    p = coordinates(grid)
    f = p[:, 0] - 0.5
    _, _, _, warnings = poisson(grid, f, selection=id_selection([0, 1]), expect_warnings=True,
                                BoundaryCondition=vtkdec.vtkDECVolumePoissonSolve.NEUMANN)
    assert any("Neumann" in w and "ignored" in w for w in warnings), warnings
    mixed = id_selection([0])
    mixed.AddNode(id_selection([1], vtkSelectionNode.CELL).GetNode(0))
    solver = vtkdec.vtkDECVolumePoissonSolve()
    add_point_array(grid, "f", f)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputData(grid)
    solver.SetInputData(1, mixed)
    out, errors, _ = dectest.run_filter(solver)
    assert errors and "Dirichlet selection" in errors[0], errors
    assert out.GetNumberOfPoints() == 0


def test_multiple_components_are_solved_separately():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=6)
    p = coordinates(grid)
    exact0, f0 = exp_problem(p)
    exact1 = p[:, 0] - p[:, 1]
    f = np.c_[f0, np.zeros(len(p))]
    _, _, u, _ = poisson(grid, f, values=np.c_[exact0, exact1])
    K, mass, boundary = p1_system(grid)
    assert np.abs(u[:, 0] - fem_dirichlet(K, mass, f0, boundary, exact0)).max() < 1e-10
    assert np.abs(u[:, 1] - exact1).max() < 1e-10


# ---------------------------------------------------------------- Neumann

def neumann_reference(K, mass, f):
    """K u = -M f with sum M u = 0: the bordered (Lagrange multiplier) system."""
    n = len(f)
    A = sp.bmat([[K, sp.csr_matrix(mass[:, None])], [sp.csr_matrix(mass[None, :]), None]])
    return spla.spsolve(A.tocsc(), np.r_[-mass * f, 0.0])[:n]


def test_neumann_with_a_compatible_source():
    grid = meshes.tetrahedral_box(6, jitter=0.2, seed=8)
    p = coordinates(grid)
    K, mass, _ = p1_system(grid)
    exact = np.cos(np.pi * p[:, 0]) * np.cos(np.pi * p[:, 1]) * np.cos(np.pi * p[:, 2])
    f = -3.0 * np.pi ** 2 * exact
    f -= np.sum(mass * f) / mass.sum()  # discretely compatible: no correction, no warning
    _, out, u, _ = poisson(grid, f, BoundaryCondition=vtkdec.vtkDECVolumePoissonSolve.NEUMANN)
    reference = neumann_reference(K, mass, f)
    assert np.abs(u - reference).max() < 1e-9 * np.abs(reference).max()
    assert abs(np.sum(mass * u)) < 1e-12 * np.sum(mass * np.abs(u))
    correction = vtk_to_numpy(out.GetFieldData().GetArray("CompatibilityCorrection"))
    assert correction.shape[0] == 1 and abs(correction.ravel()[0]) < 1e-12 * np.abs(f).max()
    # The continuous solution, up to the discretisation error (mean-zero gauge on both).
    shifted = exact - np.sum(mass * exact) / mass.sum()
    assert np.sqrt(np.sum(mass * (u - shifted) ** 2)) < 0.05


def test_neumann_incompatible_source_is_corrected_with_a_warning():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=9)
    p = coordinates(grid)
    K, mass, _ = p1_system(grid)
    f = 1.0 + p[:, 0] ** 2
    mean = np.sum(mass * f) / mass.sum()
    _, out, u, warnings = poisson(grid, f, expect_warnings=True,
                                  BoundaryCondition=vtkdec.vtkDECVolumePoissonSolve.NEUMANN)
    assert any("non-zero mean" in w for w in warnings), warnings
    correction = vtk_to_numpy(out.GetFieldData().GetArray("CompatibilityCorrection")).ravel()
    assert abs(correction[0] - mean) < 1e-12 * mean
    reference = neumann_reference(K, mass, f - mean)
    assert np.abs(u - reference).max() < 1e-9 * np.abs(reference).max()


def test_empty_mask_is_solved_as_neumann_with_a_warning():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=10)
    p = coordinates(grid)
    K, mass, _ = p1_system(grid)
    f = np.cos(np.pi * p[:, 0])
    f -= np.sum(mass * f) / mass.sum()
    _, _, u, warnings = poisson(grid, f, mask=np.zeros(len(p)), expect_warnings=True)
    assert any("holds no point" in w for w in warnings), warnings
    assert np.abs(u - neumann_reference(K, mass, f)).max() < 1e-9


# ---------------------------------------------------------------- options, reuse

def test_circumcentric_mass_and_barycentric_formulation():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=11)
    p = coordinates(grid)
    exact, f = exp_problem(p)
    for name in ("circumcentric", "barycentric"):
        ops = vtkdec.operators(grid, name)
        K = (-ops.laplacian).tocsr() if name == "circumcentric" else None
        mass = ops.star0.diagonal()
        if name == "circumcentric":
            _, _, u, _ = poisson(grid, f, values=exact, Mass=1)
            K_test, _, boundary = p1_system(grid)
            reference = fem_dirichlet(K_test, mass, f, boundary, exact)
        else:
            K = (ops.d0.T @ ops.star1 @ ops.d0).tocsr()
            _, _, u, _ = poisson(grid, f, values=exact, Formulation=0)
            _, mass_test, boundary = p1_system(grid)
            reference = fem_dirichlet(K, mass_test, f, boundary, exact)
        assert np.abs(u - reference).max() < 1e-10 * np.abs(reference).max(), name


def test_factor_reused_for_new_sources_values_and_mass():
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=12)
    p = coordinates(grid)
    K, mass, boundary = p1_system(grid)
    solver, _, _, _ = poisson(grid, np.ones(len(p)))
    assert solver.GetNumberOfFactorizations() == 1
    exact, f = exp_problem(p)
    _, _, u, _ = poisson(grid, f, values=exact, solver=solver)
    assert np.abs(u - fem_dirichlet(K, mass, f, boundary, exact)).max() < 1e-10
    _, _, u, _ = poisson(grid, f, values=exact, solver=solver, Mass=1)
    assert solver.GetNumberOfFactorizations() == 1
    _, _, _, _ = poisson(grid, f, solver=solver, Formulation=0)
    assert solver.GetNumberOfFactorizations() == 2
    solver.SetKeepFactorizations(False)
    _, _, _, _ = poisson(grid, 2 * f, solver=solver)
    assert solver.GetNumberOfFactorizations() == 2  # the kept factor, released after use
    _, _, _, _ = poisson(grid, 3 * f, solver=solver)
    _, _, _, _ = poisson(grid, 4 * f, solver=solver)
    assert solver.GetNumberOfFactorizations() == 4


def test_factor_is_shared_with_another_solve_of_the_same_system():
    """The factor comes from the shared cache: a second filter on the same grid, options and
    unknowns uses the first one's while it is held, and it is factored again once nobody
    holds it."""
    grid = meshes.tetrahedral_box(4, jitter=0.2, seed=13)
    p = coordinates(grid)
    K, mass, boundary = p1_system(grid)
    exact, f = exp_problem(p)
    first, _, _, _ = poisson(grid, f, values=exact)
    assert first.GetNumberOfFactorizations() == 1
    second, _, u, _ = poisson(grid, f, values=exact)
    assert second.GetNumberOfFactorizations() == 0
    assert np.abs(u - fem_dirichlet(K, mass, f, boundary, exact)).max() < 1e-10
    neumann, _, _, _ = poisson(grid, f, BoundaryCondition=0, expect_warnings=True)
    assert neumann.GetNumberOfFactorizations() == 1  # other unknowns: another system
    first.SetKeepFactorizations(False)
    second.SetKeepFactorizations(False)
    poisson(grid, 2 * f, values=exact, solver=first)
    poisson(grid, 2 * f, values=exact, solver=second)
    assert first.GetNumberOfFactorizations() + second.GetNumberOfFactorizations() == 1
    third, _, _, _ = poisson(grid, f, values=exact)
    assert third.GetNumberOfFactorizations() == 1  # released by both: factored again


# ---------------------------------------------------------------- refused input

def run_expecting_error(solver):
    out, errors, _ = dectest.run_filter(solver)
    assert errors, "expected an error"
    return " ".join(errors)


def test_source_that_is_not_a_point_array_is_refused():
    grid = meshes.tetrahedral_box(3)
    array = numpy_to_vtk(np.ones(grid.GetNumberOfCells()), deep=1)
    array.SetName("c")
    grid.GetCellData().AddArray(array)
    solver = vtkdec.vtkDECVolumePoissonSolve()
    solver.SetInputData(grid)
    solver.SetInputArrayToProcess(0, 0, 0, CELLS, "c")
    assert "0-form (a point array)" in run_expecting_error(solver)


def test_missing_arrays_are_refused_by_name():
    grid = meshes.tetrahedral_box(3)
    add_point_array(grid, "f", np.ones(grid.GetNumberOfPoints()))
    solver = vtkdec.vtkDECVolumePoissonSolve()
    solver.SetInputData(grid)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "nothere")
    assert "nothere" in run_expecting_error(solver)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "novalues")
    message = run_expecting_error(solver)
    assert "Dirichlet values" in message and "novalues" in message
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "None")
    solver.SetInputArrayToProcess(2, 0, 0, POINTS, "nomask")
    message = run_expecting_error(solver)
    assert "mask" in message and "nomask" in message


def test_values_with_the_wrong_components_and_bad_ids_are_refused():
    grid = meshes.tetrahedral_box(3)
    n = grid.GetNumberOfPoints()
    add_point_array(grid, "f", np.ones(n))
    add_point_array(grid, "g2", np.ones((n, 2)))
    solver = vtkdec.vtkDECVolumePoissonSolve()
    solver.SetInputData(grid)
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "g2")
    assert "2 components" in run_expecting_error(solver)
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "None")
    ids = vtkIdList()
    ids.InsertNextId(n + 5)
    solver.SetDirichletPointIds(ids)
    assert "out of range" in run_expecting_error(solver)


def test_mixed_mass_is_refused_and_the_mass_kept():
    solver = vtkdec.vtkDECVolumePoissonSolve()
    with dectest.capture_vtk_messages(solver) as messages:
        solver.SetMass(3)
    assert messages.warnings and solver.GetMass() == 0
