"""vtkDECVolumeSharp: primal 1-forms on a grid of tetrahedra to vector fields.

References are computed here with numpy from the coordinates and the tetrahedra: the edges
(sorted vertex pairs), barycentric gradients from the inverse of each tetrahedron's edge
matrix, Whitney interpolation at the centroids, exact line integrals of linear fields.
"""

import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import vtkdec
from vtkdec import meshes

POINTS, CELLS, FIELD = 0, 1, 2
RNG = np.random.default_rng(20260418)
PAIRS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


def add_array(grid, name, values, where="field"):
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    a.SetName(name)
    {"points": grid.GetPointData, "cells": grid.GetCellData,
     "field": grid.GetFieldData}[where]().AddArray(a)
    return a


def edges_of(T):
    return np.unique(np.sort(np.vstack([T[:, list(p)] for p in PAIRS]), axis=1), axis=0)


def barycentric_gradients(P, T):
    """grad l_k of every tetrahedron (T x 4 x 3): the rows of the inverse edge matrix."""
    p = P[T]
    inv = np.linalg.inv(p[:, 1:] - p[:, :1])     # columns: grad l_1, grad l_2, grad l_3
    g123 = np.transpose(inv, (0, 2, 1))
    return np.concatenate([-g123.sum(1, keepdims=True), g123], axis=1)


def whitney_at_centroids(P, T, E, w):
    g = barycentric_gradients(P, T)
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(E)}
    X = np.zeros((len(T), 3))
    for t, tet in enumerate(T):
        for a in range(4):
            for b in range(4):
                i, j = int(tet[a]), int(tet[b])
                if i < j:
                    X[t] += w[index[(i, j)]] * (g[t, b] - g[t, a]) / 4.0
    return X


def volumes(P, T):
    p = P[T]
    return np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                     np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6.0


def vertex_average(P, T, X):
    V = np.abs(volumes(P, T))
    s, wsum = np.zeros((len(P), 3)), np.zeros(len(P))
    for k in range(4):
        np.add.at(s, T[:, k], V[:, None] * X)
        np.add.at(wsum, T[:, k], V)
    return s / np.where(wsum > 0, wsum, 1)[:, None]


def trapezoid_flat(P, E, X):
    return ((X[E[:, 0]] + X[E[:, 1]]) / 2 * (P[E[:, 1]] - P[E[:, 0]])).sum(1)


def close(a, b, tol=1e-12):
    scale = max(1.0, np.abs(b).max())
    return np.abs(np.asarray(a) - np.asarray(b)).max() <= tol * scale


def sharp(run_filter, grid, name, location="Tetrahedra", expect_clean=True):
    alg = vtkdec.vtkDECVolumeSharp()
    getattr(alg, "SetLocationTo" + location)()
    alg.SetInputData(grid)
    alg.SetInputArrayToProcess(0, 0, 0, FIELD, name)
    out, errors, warnings = run_filter(alg)
    if expect_clean:
        assert not errors, errors
        assert not warnings, warnings
    return out, errors


def cells(out, name="Sharp"):
    return vtk_to_numpy(out.GetCellData().GetArray(name)).astype(float)


def points(out, name="Sharp"):
    return vtk_to_numpy(out.GetPointData().GetArray(name)).astype(float)


def jittered(n, seed=1):
    # Jitter 0.2: at 0.3 a few tetrahedra of the finer boxes (n >= 6) fold over.
    return meshes.tetrahedral_box(n, jitter=0.2, seed=seed)


def test_sharp_is_whitney_interpolation_at_the_centroids(run_filter):
    grid = jittered(3, seed=4)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    w = RNG.standard_normal(len(E))
    add_array(grid, "w", w)
    out = sharp(run_filter, grid, "w", "Both")[0]
    X = whitney_at_centroids(P, T, E, w)
    assert close(cells(out), X)
    assert close(points(out), vertex_average(P, T, X))
    assert out.GetCellData().GetVectors().GetName() == "Sharp"
    assert out.GetPointData().GetVectors().GetName() == "Sharp"
    # Vectors, not forms: no form keys.
    assert not out.GetCellData().GetArray("Sharp").GetInformation().Has(
        vtkdec.vtkDECComplex.FORM_DEGREE())
    out = sharp(run_filter, grid, "w", "Vertices")[0]
    assert out.GetCellData().GetArray("Sharp") is None
    assert close(points(out), vertex_average(P, T, X))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_sharp_of_flat_gives_every_constant_field_back_exactly(run_filter, seed):
    grid = jittered(4, seed=seed)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    for c in np.vstack([np.eye(3), RNG.standard_normal((2, 3))]):
        add_array(grid, "w", trapezoid_flat(P, E, np.tile(c, (len(P), 1))))
        out = sharp(run_filter, grid, "w", "Both")[0]
        assert close(cells(out), np.tile(c, (len(T), 1)))
        assert close(points(out), np.tile(c, (len(P), 1)))


def test_the_flat_and_sharp_filters_round_trip_a_constant_field(run_filter):
    grid = jittered(4, seed=6)
    P, T = meshes.grid_to_arrays(grid)
    c = np.array([0.3, -1.2, 2.5])
    add_array(grid, "C", np.tile(c, (len(P), 1)), "points")
    flat = vtkdec.vtkDECVolumeFlat()
    flat.SetInputData(grid)
    flat.SetInputArrayToProcess(0, 0, 0, POINTS, "C")
    s = vtkdec.vtkDECVolumeSharp()
    s.SetInputConnection(flat.GetOutputPort())
    s.SetInputArrayToProcess(0, 0, 0, FIELD, "Flat")
    s.SetLocationToBoth()
    out, errors, warnings = run_filter(s)
    assert not errors and not warnings, (errors, warnings)
    assert close(cells(out), np.tile(c, (len(T), 1)))
    assert close(points(out), np.tile(c, (len(P), 1)))


def test_rigid_rotations_are_exact_and_linear_fields_first_order_at_the_centroids(run_filter):
    A = RNG.standard_normal((3, 3))
    a, b = RNG.standard_normal(3), RNG.standard_normal(3)
    rms, largest, sizes = [], [], []
    for n in (2, 4, 8):
        sizes.append(1.0 / n)
        for jitter in (0.2, 0.0):
            grid = meshes.tetrahedral_box(n, jitter=jitter, seed=2)
            P, T = meshes.grid_to_arrays(grid)
            E = edges_of(T)
            B = P[T].mean(1)
            # a + b x p is in the Whitney (Nedelec) space: exact at every centroid.
            add_array(grid, "rot", trapezoid_flat(P, E, a + np.cross(b, P)))
            assert close(cells(sharp(run_filter, grid, "rot")[0]), a + np.cross(b, B))
            # A general linear field: the symmetric part of A is not in the space.
            add_array(grid, "lin", trapezoid_flat(P, E, P @ A.T + a))
            error = np.linalg.norm(cells(sharp(run_filter, grid, "lin")[0]) - (B @ A.T + a),
                                   axis=1)
            if jitter:
                rms.append(np.sqrt(np.mean(error ** 2)))
            else:
                largest.append(error.max())
    # Measured: RMS orders about 0.95 on the jittered boxes (their worst tetrahedra get
    # worse as there are more of them, so the maximum converges more slowly there), and
    # maximum orders 1.00 on the regular boxes (similar copies of one another).
    for errors in (rms, largest):
        orders = np.diff(np.log(errors)) / np.diff(np.log(sizes))
        assert np.all(orders > 0.9), (errors, orders)
    assert largest[-1] < 0.2 * np.abs(A).max()


def test_sharp_of_d0_is_the_gradient(run_filter):
    grid = jittered(4, seed=8)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    g = RNG.standard_normal(3)
    f = P @ g + 1.5
    add_array(grid, "df", f[E[:, 1]] - f[E[:, 0]])
    out = sharp(run_filter, grid, "df", "Both")[0]
    assert close(cells(out), np.tile(g, (len(T), 1)))
    assert close(points(out), np.tile(g, (len(P), 1)))
    # Any u: the gradient of its linear interpolant on each tetrahedron.
    u = RNG.standard_normal(len(P))
    add_array(grid, "du", u[E[:, 1]] - u[E[:, 0]])
    grad = np.einsum("tk,tkc->tc", u[T], barycentric_gradients(P, T))
    assert close(cells(sharp(run_filter, grid, "du")[0]), grad, 1e-10)


def test_what_is_not_a_primal_one_form_is_refused(run_filter):
    grid = jittered(2)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    add_array(grid, "short", np.ones(len(E) - 1))
    out, errors = sharp(run_filter, grid, "short", expect_clean=False)
    assert errors and "%d tuples" % (len(E) - 1) in errors[0] and "one per edge" in errors[0]
    assert out.GetNumberOfCells() == 0
    add_array(grid, "u", P[:, 0], "points")
    alg = vtkdec.vtkDECVolumeSharp()
    alg.SetInputData(grid)
    alg.SetInputArrayToProcess(0, 0, 0, POINTS, "u")
    _, errors, _ = run_filter(alg)
    assert errors and "vertices (point data)" in errors[0] and "1-forms" in errors[0]
    add_array(grid, "w3", np.ones((len(E), 3)))
    _, errors = sharp(run_filter, grid, "w3", expect_clean=False)
    assert errors and "3 components" in errors[0]
    dual = add_array(grid, "dual", np.ones(len(E)))
    vtkdec.vtkDECComplex.MarkForm(dual, 1, True)
    _, errors = sharp(run_filter, grid, "dual", expect_clean=False)
    assert errors and "dual 1-form" in errors[0]
    nf = len(np.unique(np.sort(np.vstack([T[:, [1, 2, 3]], T[:, [0, 2, 3]], T[:, [0, 1, 3]],
                                          T[:, [0, 1, 2]]]), axis=1), axis=0))
    add_array(grid, "twoform", np.ones(nf))
    _, errors = sharp(run_filter, grid, "twoform", expect_clean=False)
    assert errors and "triangles" in errors[0]


def test_location_out_of_range_is_clamped_with_a_warning(run_filter):
    alg = vtkdec.vtkDECVolumeSharp()
    assert alg.GetLocation() == alg.TETRAHEDRA == 0
    from dectest import capture_vtk_messages
    with capture_vtk_messages(alg) as messages:
        alg.SetLocation(7)
    assert alg.GetLocation() == alg.BOTH
    assert messages.warnings and "Location" in messages.warnings[0]
