"""vtkDECFlat: vectors to 1-forms.

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


def test_flat_of_point_vectors_is_the_edge_line_integral(run_filter):
    pd = mesh("torus")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    X = RNG.standard_normal((len(P), 3))
    add_array(pd, "X", X)
    out = run(run_filter, vtkdec.vtkDECFlat(), pd, POINTS, "X")[0]
    w = field(out, "Flat")
    assert close(w, ((X[E[:, 0]] + X[E[:, 1]]) / 2 * (P[E[:, 1]] - P[E[:, 0]])).sum(1))
    assert form_keys(out.GetFieldData().GetArray("Flat")) == (1, 0)
    assert close(field(out, "DECEdges"), E)
    # A linear field: the exact integral along the segment (Simpson's rule).
    A, c = RNG.standard_normal((3, 3)), RNG.standard_normal(3)
    add_array(pd, "L", P @ A.T + c)
    mid = (P[E[:, 0]] + P[E[:, 1]]) / 2
    exact = ((mid @ A.T + c) * (P[E[:, 1]] - P[E[:, 0]])).sum(1)
    assert close(flat(run_filter, pd, POINTS, "L"), exact)


def test_flat_of_cell_vectors_averages_over_the_edge_triangles(run_filter):
    pd = mesh("hemisphere")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    X = RNG.standard_normal((len(T), 3))
    add_array(pd, "X", X, "cells")
    w = flat(run_filter, pd, CELLS, "X")
    index = edge_index(E)
    total, count = np.zeros(len(E)), np.zeros(len(E))
    for t, tri in enumerate(T):
        for a, b in ((0, 1), (1, 2), (2, 0)):
            i, j = sorted((int(tri[a]), int(tri[b])))
            total[index[(i, j)]] += X[t] @ (P[j] - P[i])
            count[index[(i, j)]] += 1
    assert close(w, total / count)


@pytest.mark.parametrize("name", CURVED + FLAT)
def test_flat_of_the_triangle_gradient_is_d0(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    u = RNG.standard_normal(len(P))
    add_array(pd, "u", u)
    grad = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    assert close(flat(run_filter, grad, CELLS, "Gradient"), d0(edges_of(T), u))
