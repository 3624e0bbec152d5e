"""vtkDECVolumeLaplacian: the weak Laplacian is minus the P1 finite-element stiffness assembled
here from the coordinates (and minus d0^T *1 d0 with the barycentric dual faces for the
barycentric formulation), symmetric with constants in its kernel, exact on linear functions at
interior vertices, Delta(x^2 + y^2 + z^2) = 6, and the refusals."""
import itertools

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

BARYCENTRIC, CIRCUMCENTRIC, MIXED = 0, 1, 3
BARYCENTRIC_DEC, COTAN = 0, 1


# ---- references from the coordinates --------------------------------------------------------
def volumes(points, tets):
    p = points[tets]
    return np.abs(np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                            np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))) / 6.0


def p1_stiffness(points, tets):
    """K_ab = sum_T |T| grad(lambda_a) . grad(lambda_b), the P1 finite-element stiffness."""
    n = len(points)
    K = np.zeros((n, n))
    for tet in tets:
        p = points[tet]
        jacobian = np.array([p[1] - p[0], p[2] - p[0], p[3] - p[0]])
        grads = np.linalg.inv(jacobian).T
        grads = np.vstack([-grads.sum(axis=0), grads])
        K[np.ix_(tet, tet)] += abs(np.linalg.det(jacobian)) / 6.0 * grads @ grads.T
    return K


def barycentric_dec_stiffness(points, tets):
    """d0^T *1 d0 with *1 = barycentric dual face area / edge length: for each tetrahedron and
    edge ab, the triangles (midpoint of ab, centroid of a face at ab, centroid of the tet)."""
    n = len(points)
    weights = {}
    for tet in tets:
        p = points[tet]
        centroid = p.mean(axis=0)
        for a, b in itertools.combinations(range(4), 2):
            midpoint = 0.5 * (p[a] + p[b])
            area = sum(0.5 * np.linalg.norm(np.cross((p[a] + p[b] + p[c]) / 3 - midpoint,
                                                     centroid - midpoint))
                       for c in set(range(4)) - {a, b})
            key = tuple(sorted((tet[a], tet[b])))
            weights[key] = weights.get(key, 0.0) + area / np.linalg.norm(p[b] - p[a])
    K = np.zeros((n, n))
    for (i, j), w in weights.items():
        K[i, i] += w
        K[j, j] += w
        K[i, j] -= w
        K[j, i] -= w
    return K


def interior(points):
    return np.all((points > 1e-9) & (points < 1 - 1e-9), axis=1)


# ---- running the filter ---------------------------------------------------------------------
def laplacian(grid, u, mass=None, formulation=None, weak=False):
    array = numpy_to_vtk(np.ascontiguousarray(u, dtype=np.float64), deep=1)
    array.SetName("u")
    grid.GetPointData().AddArray(array)
    f = vtkdec.vtkDECVolumeLaplacian()
    f.SetInputData(grid)
    f.SetInputArrayToProcess(0, 0, 0, 0, "u")
    if mass is not None:
        f.SetMass(mass)
    if formulation is not None:
        f.SetFormulation(formulation)
    f.SetWeak(weak)
    out, errors, warnings = dectest.run_filter(f)
    array = out.GetPointData().GetArray("Laplacian") if not errors else None
    return (vtk_to_numpy(array) if array is not None else None), array, errors, warnings


def jittered_box(n, seed=1):
    # jitter 0.2 keeps every tetrahedron of these boxes positively oriented (0.3 does not always)
    grid = meshes.tetrahedral_box(n, jitter=0.2, seed=seed)
    points, tets = meshes.grid_to_arrays(grid)
    return grid, points, tets


def test_weak_laplacian_is_minus_the_p1_stiffness():
    grid, points, tets = jittered_box(3)
    identity = np.eye(len(points))          # one component per vertex: the whole matrix
    L, array, errors, warnings = laplacian(grid, identity, weak=True)
    assert not errors and not warnings
    np.testing.assert_allclose(L, -p1_stiffness(points, tets), rtol=1e-10, atol=1e-13)
    assert vtkdec.form_info(array) == (3, True)
    np.testing.assert_allclose(L, L.T, atol=1e-13)


def test_weak_barycentric_dec_is_minus_d0t_star1_d0_of_the_barycentric_dual():
    grid, points, tets = jittered_box(3)
    L, _, errors, _ = laplacian(grid, np.eye(len(points)), formulation=BARYCENTRIC_DEC, weak=True)
    assert not errors
    np.testing.assert_allclose(L, -barycentric_dec_stiffness(points, tets), rtol=1e-10,
                               atol=1e-13)
    np.testing.assert_allclose(L, L.T, atol=1e-13)


@pytest.mark.parametrize("formulation", [COTAN, BARYCENTRIC_DEC])
@pytest.mark.parametrize("weak", [False, True])
def test_constants_are_in_the_kernel(formulation, weak):
    grid, points, _ = jittered_box(4)
    L, _, errors, _ = laplacian(grid, np.full(len(points), 3.5), formulation=formulation,
                                weak=weak)
    assert not errors
    np.testing.assert_allclose(L, 0.0, atol=1e-11)


@pytest.mark.parametrize("mass", [BARYCENTRIC, CIRCUMCENTRIC])
def test_linear_functions_have_zero_laplacian_at_interior_vertices(mass):
    grid, points, _ = jittered_box(4)
    u = np.c_[points @ [1.0, -2.0, 0.5] + 0.25, points[:, 0], points[:, 2]]
    L, array, errors, warnings = laplacian(grid, u, mass=mass)
    assert not errors and not warnings
    assert L.shape == u.shape
    inner = interior(points)
    assert inner.sum() == 27
    np.testing.assert_allclose(L[inner], 0.0, atol=1e-11)
    assert np.abs(L[~inner]).max() > 1.0   # the boundary flux is not zero: a real check
    assert vtkdec.form_info(array) == (0, False)


def test_pointwise_is_weak_divided_by_the_barycentric_mass():
    grid, points, tets = jittered_box(4)
    u = np.sin(points[:, 0]) * np.cos(2 * points[:, 1]) + points[:, 2] ** 3
    mass = np.zeros(len(points))
    for k in range(4):
        np.add.at(mass, tets[:, k], volumes(points, tets) / 4)
    weak, _, errors, _ = laplacian(grid, u, weak=True)
    assert not errors
    pointwise, _, errors, _ = laplacian(grid, u)
    assert not errors
    np.testing.assert_allclose(pointwise, weak / mass, rtol=1e-12)
    np.testing.assert_allclose(weak, -p1_stiffness(points, tets) @ u, rtol=1e-10, atol=1e-13)


@pytest.mark.parametrize("mass", [BARYCENTRIC, CIRCUMCENTRIC])
def test_laplacian_of_r2_is_6_on_the_kuhn_grid(mass):
    # Exact on the regular grid: the P1 stiffness is the 7-point stencil and both masses are h^3.
    grid = meshes.tetrahedral_box(5)
    points, _ = meshes.grid_to_arrays(grid)
    L, _, errors, _ = laplacian(grid, (points ** 2).sum(axis=1), mass=mass)
    assert not errors
    np.testing.assert_allclose(L[interior(points)], 6.0, rtol=1e-12)


def test_laplacian_of_r2_is_6_with_the_circumcentric_mass_on_jittered_grids():
    # Exact on any grid: with P1 reproducing linear functions, -(L r^2)_i = sum_j w_ij l_ij^2,
    # and the circumcentric (signed Voronoi) volume of i is that sum over 6.
    grid, points, _ = jittered_box(6)
    L, _, errors, _ = laplacian(grid, (points ** 2).sum(axis=1), mass=CIRCUMCENTRIC)
    assert not errors
    np.testing.assert_allclose(L[interior(points)], 6.0, rtol=1e-11)


def test_laplacian_of_r2_converges_to_6_with_the_barycentric_mass_in_the_mean():
    # Pointwise, the barycentric lumped mass does not converge at irregular vertices (as on
    # surfaces); its mass-weighted mean over the middle of the box does: measured 0.25, 0.033,
    # 0.0034 for n = 4, 8, 16.
    errors_by_n = []
    for n in (4, 8, 16):
        grid, points, tets = jittered_box(n)
        L, _, errors, warnings = laplacian(grid, (points ** 2).sum(axis=1))
        assert not errors and not warnings
        mass = np.zeros(len(points))
        for k in range(4):
            np.add.at(mass, tets[:, k], volumes(points, tets) / 4)
        middle = np.all((points > 0.25) & (points < 0.75), axis=1)
        errors_by_n.append(abs((mass[middle] * L[middle]).sum() / mass[middle].sum() - 6.0))
    assert errors_by_n[1] < errors_by_n[0] / 4 and errors_by_n[2] < errors_by_n[1] / 4
    assert errors_by_n[2] < 0.01


def test_a_form_not_on_the_points_is_refused():
    grid, _, tets = jittered_box(2)
    array = numpy_to_vtk(np.ones(len(tets)), deep=1)
    array.SetName("c")
    grid.GetCellData().AddArray(array)
    f = vtkdec.vtkDECVolumeLaplacian()
    f.SetInputData(grid)
    f.SetInputArrayToProcess(0, 0, 0, 1, "c")
    out, errors, _ = dectest.run_filter(f)
    assert errors and "0-forms (point data)" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_mixed_mass_is_refused_as_surface_only():
    grid, points, _ = jittered_box(2)
    f = vtkdec.vtkDECVolumeLaplacian()
    f.SetMass(MIXED)
    assert f.GetMass() == MIXED
    _, _, errors, _ = laplacian(grid, points[:, 0], mass=MIXED)
    assert errors and "Mixed" in errors[0] and "surfaces only" in errors[0]


def test_defaults_and_codes():
    f = vtkdec.vtkDECVolumeLaplacian()
    assert f.GetMass() == BARYCENTRIC
    assert f.GetFormulation() == COTAN
    assert not f.GetWeak()
    assert f.GetOutputArrayName() == "Laplacian"
    # The codes of the surface filter's properties.
    assert (f.MASS_BARYCENTRIC, f.MASS_CIRCUMCENTRIC, f.MASS_MIXED) == (
        vtkdec.vtkDECLaplacian.MASS_BARYCENTRIC, vtkdec.vtkDECLaplacian.MASS_CIRCUMCENTRIC,
        vtkdec.vtkDECLaplacian.MASS_MIXED)
    assert (f.BARYCENTRIC_DEC, f.COTAN) == (vtkdec.vtkDECLaplacian.BARYCENTRIC_DEC,
                                            vtkdec.vtkDECLaplacian.COTAN)
    with dectest.capture_vtk_messages(f) as messages:
        f.SetFormulation(2)
    assert f.GetFormulation() == COTAN and messages.warnings
