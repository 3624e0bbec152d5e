"""vtkDECCurl: the curl (vorticity) of vector fields.

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


def test_triangle_curl_is_exact_for_every_linear_field_on_flat_meshes(run_filter):
    for name in FLAT:
        pd = mesh(name)
        P, T = meshes.to_arrays(pd)
        A = np.array([[0.4, 2.0, 0.0], [-3.0, 1.1, 0.0], [0.0, 0.0, 0.0]])
        add_array(pd, "X", P @ A.T + np.array([1.0, 2.0, 0.0]))
        tc = vtkdec.vtkDECCurl()
        tc.SetLocationToTriangles()
        out = run(run_filter, tc, pd, POINTS, "X")[0]
        assert close(cell(out, "Curl"), np.full(len(T), A[1, 0] - A[0, 1]))
        assert form_keys(out.GetCellData().GetArray("Curl")) == (0, 1)
        tc.WeakOn()
        out = run(run_filter, tc, pd, POINTS, "X")[0]
        assert close(cell(out, "Curl"), (A[1, 0] - A[0, 1]) * areas(P, T))
        assert form_keys(out.GetCellData().GetArray("Curl")) == (2, 0)


def test_curl_and_divergence_on_the_sphere_converge(run_filter):
    """Unit sphere: X = e_z x p (rotation) has vorticity 2 z and divergence 0;
    the tangential part of e_z (grad z) has divergence -2 z and curl 0."""
    maxima, means = [], []
    for level in (3, 4, 5):
        pd = meshes.icosphere(level)
        P, _ = meshes.to_arrays(pd)
        z = P[:, 2]
        add_array(pd, "rot", np.cross([0, 0, 1.0], P))
        add_array(pd, "grad", np.array([0, 0, 1.0]) - z[:, None] * P)
        Cr = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0], "Curl")
        Dr = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "rot")[0], "Divergence")
        Dg = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "grad")[0], "Divergence")
        Cg = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "grad")[0], "Curl")
        errors = np.abs([Cr - 2 * z, Dr, Dg + 2 * z, Cg])
        maxima.append(errors.max(1))
        means.append(errors.mean(1))
    maxima, means = np.array(maxima), np.array(means)
    # Like the Laplacian with the mixed mass on the icosphere: O(h) at the
    # irregular vertices (max), faster on average.
    assert (maxima[-1] < 0.01).all(), maxima
    assert (maxima[2] < 0.6 * maxima[1]).all(), maxima
    assert (means[1] < 0.6 * means[0]).all() and (means[2] < 0.6 * means[1]).all(), means


def test_curl_follows_the_orientation_and_weak_is_circulation(run_filter):
    pd = mesh("disk")
    P, T = meshes.to_arrays(pd)
    inner = interior(pd)
    rev = meshes.reversed_copy(pd)
    for m in (pd, rev):
        add_array(m, "rot", fields(P, 0, 1, 0))
    C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0], "Curl")
    R = point(run(run_filter, vtkdec.vtkDECCurl(), rev, POINTS, "rot")[0], "Curl")
    assert close(R[inner], -C[inner])
    out = run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0]
    assert form_keys(out.GetPointData().GetArray("Curl")) == (0, 0)
    # Pointwise x mass = weak (circumcentric mass from the complex's *0).
    c = vtkdec.vtkDECCurl()
    c.SetMassToCircumcentric()
    pointwise = point(run(run_filter, c, pd, POINTS, "rot")[0], "Curl")
    c.WeakOn()
    weak = point(run(run_filter, c, pd, POINTS, "rot")[0], "Curl")
    complex_ = vtkdec.vtkDECComplex()
    complex_.Build(pd)
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    rows, cols, vals = vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray()
    complex_.GetOperator(2, 1, rows, cols, vals)  # Star0, circumcentric
    star0 = np.zeros(len(P))
    star0[vtk_to_numpy(rows)] = vtk_to_numpy(vals)
    assert close(weak, pointwise * star0)
