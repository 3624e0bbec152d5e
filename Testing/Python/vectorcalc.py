"""Shared references and helpers of the vector calculus tests (test_sharp.py,
test_flat.py, test_gradient.py, test_divergence.py, test_curl.py,
test_sharp_flat_round_trips.py, test_vector_calculus_inputs.py).

Every reference is computed here with numpy from the coordinates and the
triangles: barycentric gradients grad l_k = n x (p_{k+2} - p_{k+1}) / |n|^2,
edge vectors, areas, analytic fields. The exactness claims of the headers are
tested exactly (1e-12, relative to the size of the values); the
approximations (curved meshes, general linear fields at vertices) with a
convergence check.
"""


import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray

import vtkdec
from vtkdec import meshes

POINTS, CELLS, FIELD = 0, 1, 2
EXACT = 1e-12


# --------------------------------------------------------------------------
# numpy references


def add_array(pd, name, values, where="points"):
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    a.SetName(name)
    {"points": pd.GetPointData, "cells": pd.GetCellData,
     "field": pd.GetFieldData}[where]().AddArray(a)
    return a


def edges_of(T):
    """DECEdges order: (i, j), i < j, lexicographic."""
    e = np.sort(np.vstack([T[:, [1, 2]], T[:, [2, 0]], T[:, [0, 1]]]), axis=1)
    return np.unique(e, axis=0)


def barycentric_gradients(P, T):
    p = P[T]  # F x 3 x 3
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n2 = (n * n).sum(1)[:, None]
    return np.stack([np.cross(n, p[:, (k + 2) % 3] - p[:, (k + 1) % 3]) / n2
                     for k in range(3)], axis=1), n


def areas(P, T):
    return 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1)


def triangle_gradient(P, T, u):
    g, _ = barycentric_gradients(P, T)
    return np.einsum("fk,fkc->fc", u[T], g)


def edge_index(E):
    return {(int(i), int(j)): k for k, (i, j) in enumerate(E)}


def whitney_sharp(P, T, E, w):
    """sum over the edges (i, j) of w_ij (grad l_j - grad l_i) / 3."""
    g, _ = barycentric_gradients(P, T)
    index = edge_index(E)
    X = np.zeros((len(T), 3))
    for t, tri in enumerate(T):
        for a in range(3):
            for b in range(3):
                i, j = tri[a], tri[b]
                if i < j:
                    X[t] += w[index[(i, j)]] * (g[t, b] - g[t, a]) / 3.0
    return X


def vertex_average(P, T, X):
    A = areas(P, T)
    s = np.zeros((len(P), 3))
    wsum = np.zeros(len(P))
    for k in range(3):
        np.add.at(s, T[:, k], A[:, None] * X)
        np.add.at(wsum, T[:, k], A)
    return s / np.where(wsum > 0, wsum, 1)[:, None]


def d0(E, u):
    return u[E[:, 1]] - u[E[:, 0]]


def interior(pd):
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    count = np.zeros(len(E), int)
    index = edge_index(E)
    for tri in T:
        for a, b in ((0, 1), (1, 2), (2, 0)):
            count[index[tuple(sorted((int(tri[a]), int(tri[b]))))]] += 1
    boundary = np.zeros(len(P), bool)
    boundary[E[count == 1].ravel()] = True
    return ~boundary


def non_obtuse_vertices(P, T):
    """Vertices none of whose triangles is obtuse (there mixed mass = Voronoi area)."""
    p = P[T]
    obtuse = np.zeros(len(T), bool)
    for k in range(3):
        obtuse |= ((p[:, (k + 1) % 3] - p[:, k]) * (p[:, (k + 2) % 3] - p[:, k])).sum(1) < 0
    ok = np.ones(len(P), bool)
    ok[T[obtuse].ravel()] = False
    return ok


def close(a, b, tol=EXACT):
    scale = max(1.0, np.abs(b).max())
    return np.abs(np.asarray(a) - np.asarray(b)).max() <= tol * scale


# --------------------------------------------------------------------------
# filter helpers


def run(run_filter, alg, pd, assoc, name, expect_clean=True):
    alg.SetInputData(pd)
    alg.SetInputArrayToProcess(0, 0, 0, assoc, name)
    out, errors, warnings = run_filter(alg)
    if expect_clean:
        assert not errors, errors
    return out, errors, warnings


def point(out, name):
    return vtk_to_numpy(out.GetPointData().GetArray(name)).astype(float)


def cell(out, name):
    return vtk_to_numpy(out.GetCellData().GetArray(name)).astype(float)


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def form_keys(array):
    info = array.GetInformation()
    degree, dual = vtkdec.vtkDECComplex.FORM_DEGREE(), vtkdec.vtkDECComplex.FORM_IS_DUAL()
    return (info.Get(degree) if info.Has(degree) else None,
            info.Get(dual) if info.Has(dual) else None)


def mesh(name):
    return {
        "icosphere": lambda: meshes.icosphere(3),
        "torus": lambda: meshes.torus(n_major=24, n_minor=12),
        "disk": lambda: meshes.disk(),
        "obtuse_grid": lambda: meshes.obtuse_grid(),
        "hemisphere": lambda: meshes.hemisphere(3),
    }[name]()


CURVED = ["icosphere", "torus", "hemisphere"]
FLAT = ["disk", "obtuse_grid"]
RNG = np.random.default_rng(20261213)


def sharp(run_filter, pd, name, location="Triangles"):
    s = vtkdec.vtkDECSharp()
    getattr(s, "SetLocationTo" + location)()
    return run(run_filter, s, pd, FIELD, name)[0]


def flat(run_filter, pd, assoc, name):
    return field(run(run_filter, vtkdec.vtkDECFlat(), pd, assoc, name)[0], "Flat")


def projected_barycenter_field(P, T, f):
    B = P[T].mean(1)
    ref = f(B)
    _, n = barycentric_gradients(P, T)
    n /= np.linalg.norm(n, axis=1)[:, None]
    return ref - (ref * n).sum(1)[:, None] * n


def fields(P, a, b, c):
    JP = np.c_[-P[:, 1], P[:, 0], 0 * P[:, 0]]
    return a * P * np.array([1, 1, 0]) + b * JP + c


def with_input(alg, pd):
    alg.SetInputData(pd)
    return alg
