"""vtkDECVolumeFlat: vector fields on a grid of tetrahedra to primal 1-forms on the edges.

Every reference is computed here with numpy from the coordinates and the tetrahedra: the
edges (sorted vertex pairs, lexicographic), d0 and d1 from the edge and triangle lists, exact
line integrals of polynomial fields, per-tetrahedron gradients of linear interpolants.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import vtkdec
from vtkdec import meshes

POINTS, CELLS, FIELD = 0, 1, 2
RNG = np.random.default_rng(20260417)
PAIRS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


def add_array(grid, name, values, where="points"):
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    a.SetName(name)
    {"points": grid.GetPointData, "cells": grid.GetCellData,
     "field": grid.GetFieldData}[where]().AddArray(a)
    return a


def edges_of(T):
    return np.unique(np.sort(np.vstack([T[:, list(p)] for p in PAIRS]), axis=1), axis=0)


def triangles_of(T):
    faces = [(1, 2, 3), (0, 2, 3), (0, 1, 3), (0, 1, 2)]
    return np.unique(np.sort(np.vstack([T[:, list(f)] for f in faces]), axis=1), axis=0)


def d0_matrix(E, nv):
    n = len(E)
    return sp.csr_matrix((np.r_[-np.ones(n), np.ones(n)],
                          (np.r_[np.arange(n), np.arange(n)], np.r_[E[:, 0], E[:, 1]])),
                         shape=(n, nv))


def d1_matrix(F, E):
    """(d1 w)_ijk = w_ij + w_jk - w_ik for the triangle i < j < k."""
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(E)}
    rows, cols, vals = [], [], []
    for f, (i, j, k) in enumerate(F):
        for (a, b), s in (((i, j), 1.0), ((j, k), 1.0), ((i, k), -1.0)):
            rows.append(f)
            cols.append(index[(int(a), int(b))])
            vals.append(s)
    return sp.csr_matrix((vals, (rows, cols)), shape=(len(F), len(E)))


def volumes(P, T):
    p = P[T]
    return np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                     np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6.0


def tet_gradient(P, T, u):
    """Gradient of the linear interpolant of u on each tetrahedron (T x 3)."""
    p = P[T]
    A = p[:, 1:] - p[:, :1]                      # rows: p_k - p_0
    du = u[T[:, 1:]] - u[T[:, :1]]
    return np.linalg.solve(A, du[:, :, None])[:, :, 0]


def close(a, b, tol=1e-12):
    scale = max(1.0, np.abs(b).max())
    return np.abs(np.asarray(a) - np.asarray(b)).max() <= tol * scale


def flat(run_filter, grid, assoc=None, name=None, expect_clean=True):
    alg = vtkdec.vtkDECVolumeFlat()
    alg.SetInputData(grid)
    if name is not None:
        alg.SetInputArrayToProcess(0, 0, 0, assoc, name)
    out, errors, warnings = run_filter(alg)
    if expect_clean:
        assert not errors, errors
        assert not warnings, warnings
    return alg, out, errors


def flat_values(out, name="Flat"):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def jittered(n, seed=1):
    # Jitter 0.2: at 0.3 a few tetrahedra of the finer boxes (n >= 6) fold over.
    return meshes.tetrahedral_box(n, jitter=0.2, seed=seed)


def test_constant_and_linear_fields_give_the_exact_line_integrals(run_filter):
    grid = jittered(4)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    c = RNG.standard_normal(3)
    A = RNG.standard_normal((3, 3))
    add_array(grid, "C", np.tile(c, (len(P), 1)))
    add_array(grid, "L", P @ A.T + c)
    out = flat(run_filter, grid, POINTS, "C")[1]
    tangent = P[E[:, 1]] - P[E[:, 0]]
    assert close(flat_values(out), tangent @ c)
    assert close(vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")), E)
    info = out.GetFieldData().GetArray("Flat").GetInformation()
    assert info.Get(vtkdec.vtkDECComplex.FORM_DEGREE()) == 1
    assert info.Get(vtkdec.vtkDECComplex.FORM_IS_DUAL()) == 0
    # A linear field along a segment: its integral is the value at the midpoint times the
    # edge vector (Simpson's rule, exact for quadratics, evaluated from the formula).
    out = flat(run_filter, grid, POINTS, "L")[1]
    mid = (P[E[:, 0]] + P[E[:, 1]]) / 2
    exact = ((mid @ A.T + c) * tangent).sum(1)
    assert close(flat_values(out), exact)


def test_the_default_input_is_the_active_point_vectors(run_filter):
    grid = jittered(3)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    X = RNG.standard_normal((len(P), 3))
    add_array(grid, "X", X)
    grid.GetPointData().SetActiveVectors("X")
    alg, out, _ = flat(run_filter, grid)
    ref = ((X[E[:, 0]] + X[E[:, 1]]) / 2 * (P[E[:, 1]] - P[E[:, 0]])).sum(1)
    assert close(flat_values(out), ref)
    # Output port 1: the edges as lines with the 1-form as cell data.
    edges = alg.GetOutputDataObject(1)
    assert edges.GetNumberOfCells() == len(E)
    assert close(vtk_to_numpy(edges.GetCellData().GetArray("Flat")), ref)


def test_flat_of_a_quadratic_gradient_is_d0_exactly_and_of_a_smooth_gradient_to_second_order(
        run_filter):
    # f quadratic: grad f is linear, the trapezoid rule exact, flat(grad f) = d0 f.
    grid = jittered(4, seed=3)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    Q = RNG.standard_normal((3, 3))
    Q = Q + Q.T
    b = RNG.standard_normal(3)
    f = 0.5 * np.einsum("ij,jk,ik->i", P, Q, P) + P @ b
    add_array(grid, "G", P @ Q + b)
    w = flat_values(flat(run_filter, grid, POINTS, "G")[1])
    assert close(w, d0_matrix(E, len(P)) @ f)
    # f smooth: the trapezoid error on an edge of length L is L^3 f_sss(xi) / 12 (f_sss the
    # third derivative along the edge), so the error per unit length falls as h^2.
    errors, sizes = [], []
    for n in (3, 6, 12):
        grid = jittered(n, seed=2)
        P, T = meshes.grid_to_arrays(grid)
        E = edges_of(T)
        x, y, z = P.T
        f = np.sin(2 * x) * np.cos(y) * np.exp(z)
        grad = np.c_[2 * np.cos(2 * x) * np.cos(y) * np.exp(z),
                     -np.sin(2 * x) * np.sin(y) * np.exp(z),
                     np.sin(2 * x) * np.cos(y) * np.exp(z)]
        add_array(grid, "G", grad)
        w = flat_values(flat(run_filter, grid, POINTS, "G")[1])
        t = P[E[:, 1]] - P[E[:, 0]]
        lengths = np.linalg.norm(t, axis=1)
        error = np.abs(w - d0_matrix(E, len(P)) @ f)
        # |f_sss| <= e (2|t_x| + |t_y| + |t_z|)^3 for a unit direction t, on 0 <= z <= 1.
        bound = lengths ** 3 / 12 * np.e * (np.abs(t / lengths[:, None]) @ [2, 1, 1]) ** 3
        assert np.all(error <= bound * (1 + 1e-9))
        errors.append(np.sqrt(np.mean((error / lengths) ** 2)))
        sizes.append(1.0 / n)
    orders = np.diff(np.log(errors)) / np.diff(np.log(sizes))
    assert np.all(orders > 1.85), (errors, orders)  # measured 1.90, 1.95


def test_d1_of_the_flat_of_a_linear_gradient_is_zero(run_filter):
    grid = jittered(4, seed=5)
    P, T = meshes.grid_to_arrays(grid)
    E, F = edges_of(T), triangles_of(T)
    g = RNG.standard_normal(3)                    # f = g . p + 7
    add_array(grid, "G", np.tile(g, (len(P), 1)))
    out = flat(run_filter, grid, POINTS, "G")[1]
    w = flat_values(out)
    assert np.abs(d1_matrix(F, E) @ w).max() <= 1e-13 * np.abs(w).max()
    # The same through the filter of the volume exterior derivative.
    d = vtkdec.vtkDECVolumeExteriorDerivative()
    d.SetInputData(out)
    d.SetInputArrayToProcess(0, 0, 0, FIELD, "Flat")
    dout, errors, _ = run_filter(d)
    assert not errors, errors
    dw = vtk_to_numpy(dout.GetFieldData().GetArray("ExteriorDerivative"))
    assert len(dw) == len(F)
    assert np.abs(dw).max() <= 1e-13 * np.abs(w).max()


def test_cell_vectors_are_averaged_over_the_edge_tetrahedra_by_volume(run_filter):
    grid = jittered(3, seed=7)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(E)}
    X = RNG.standard_normal((len(T), 3))
    add_array(grid, "X", X, "cells")
    w = flat_values(flat(run_filter, grid, CELLS, "X")[1])
    V = np.abs(volumes(P, T))
    total, weight = np.zeros(len(E)), np.zeros(len(E))
    for t, tet in enumerate(T):
        for a, b in PAIRS:
            i, j = sorted((int(tet[a]), int(tet[b])))
            total[index[(i, j)]] += V[t] * X[t] @ (P[j] - P[i])
            weight[index[(i, j)]] += V[t]
    assert close(w, total / weight)


def test_flat_of_the_tetrahedron_gradients_is_d0(run_filter):
    grid = jittered(4, seed=9)
    P, T = meshes.grid_to_arrays(grid)
    E = edges_of(T)
    u = RNG.standard_normal(len(P))
    add_array(grid, "grad_u", tet_gradient(P, T, u), "cells")
    w = flat_values(flat(run_filter, grid, CELLS, "grad_u")[1])
    assert close(w, d0_matrix(E, len(P)) @ u, 1e-10)


def test_refusals_name_the_problem(run_filter):
    grid = jittered(2)
    P, T = meshes.grid_to_arrays(grid)
    add_array(grid, "s", RNG.standard_normal(len(P)))
    _, out, errors = flat(run_filter, grid, POINTS, "s", expect_clean=False)
    assert errors and "1 components" in errors[0]
    assert out.GetNumberOfPoints() == 0
    add_array(grid, "w", RNG.standard_normal((len(edges_of(T)), 3)), "field")
    _, _, errors = flat(run_filter, grid, FIELD, "w", expect_clean=False)
    assert errors and "field data" in errors[0]
    _, _, errors = flat(run_filter, meshes.tetrahedral_box(2), expect_clean=False)
    assert errors and "no active point vectors" in errors[0]
    _, _, errors = flat(run_filter, grid, POINTS, "missing", expect_clean=False)
    assert errors and "missing" in errors[0]
