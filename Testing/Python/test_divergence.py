"""vtkDECDivergence: divergence of vector fields (and, where a test checks both, the curl beside it).

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


@pytest.mark.parametrize("name", CURVED + FLAT)
@pytest.mark.parametrize("mass", [0, 1, 3])  # vtkDECOptions codes
@pytest.mark.parametrize("formulation", [0, 1])
def test_divergence_of_gradient_is_the_laplacian(run_filter, name, mass, formulation):
    pd = mesh(name)
    P, _ = meshes.to_arrays(pd)
    add_array(pd, "u", np.exp(P[:, 0]) * np.sin(2 * P[:, 1]) + P[:, 2] ** 2)
    grad = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    div = vtkdec.vtkDECDivergence()
    div.SetMass(mass)
    div.SetFormulation(formulation)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetMass(mass)
    lap.SetFormulation(formulation)
    # The circumcentric mass may be <= 0 near obtuse triangles: both warn alike.
    D = point(run(run_filter, div, grad, CELLS, "Gradient")[0], "Divergence")
    L = point(run(run_filter, lap, pd, POINTS, "u")[0], "Laplacian")
    assert close(D, L)
    div.WeakOn()
    lap.WeakOn()
    assert close(point(run(run_filter, div, grad, CELLS, "Gradient")[0], "Divergence"),
                 point(run(run_filter, lap, pd, POINTS, "u")[0], "Laplacian"))


@pytest.mark.parametrize("name", FLAT)
def test_divergence_and_curl_of_scaling_plus_rotation_exact_at_interior_vertices(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    inner = interior(pd)
    add_array(pd, "X", fields(P, 0.8, -1.3, np.array([0.2, 0.5, 0.0])))
    masses = [1, 3] if name == "disk" else [1]  # mixed = Voronoi without obtuse triangles
    for mass in masses:
        div = vtkdec.vtkDECDivergence()
        div.SetMass(mass)
        out, _, _ = run(run_filter, div, pd, POINTS, "X", expect_clean=False)
        D = point(out, "Divergence")
        curl = vtkdec.vtkDECCurl()
        curl.SetMass(mass)
        out, _, _ = run(run_filter, curl, pd, POINTS, "X", expect_clean=False)
        C = point(out, "Curl")
        # Circumcentric: vertices with a non-positive Voronoi area get 0;
        # mixed: exact where it is the Voronoi area.
        ok = inner & (np.abs(D) > 0)
        if mass == 3:
            ok &= non_obtuse_vertices(P, T)
        assert ok.sum() > 0.3 * inner.sum()
        assert close(D[ok], np.full(ok.sum(), 2 * 0.8), 1e-11)
        assert close(C[ok], np.full(ok.sum(), 2 * -1.3), 1e-11)


def test_disk_rotation_and_radial_fields(run_filter):
    """The issue's examples: (-y, x, 0) has curl 2, divergence 0; (x, y, 0)
    divergence 2, curl 0, exactly at interior vertices away from obtuse
    triangles (default mixed mass) and, for the triangle curl, everywhere."""
    pd = mesh("disk")
    P, T = meshes.to_arrays(pd)
    inner = interior(pd) & non_obtuse_vertices(P, T)
    assert inner.sum() > 100
    add_array(pd, "rot", fields(P, 0, 1, 0))
    add_array(pd, "rad", fields(P, 1, 0, 0))
    for name, div_ref, curl_ref in (("rot", 0, 2), ("rad", 2, 0)):
        D = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, name)[0], "Divergence")
        C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, name)[0], "Curl")
        assert close(D[inner], np.full(inner.sum(), div_ref))
        assert close(C[inner], np.full(inner.sum(), curl_ref))
        tc = vtkdec.vtkDECCurl()
        tc.SetLocationToTriangles()
        assert close(cell(run(run_filter, tc, pd, POINTS, name)[0], "Curl"),
                     np.full(len(T), curl_ref))


def test_general_linear_field_divergence_and_curl_converge_at_vertices(run_filter):
    """A p + c with an anisotropic A is not exact at vertices: O(h) error that
    goes to 0 on refined disks (mean over interior vertices)."""
    A = np.array([[0.4, 2.0, 0.0], [-3.0, 1.1, 0.0], [0.0, 0.0, 0.0]])
    div_err, curl_err = [], []
    for rings in (4, 8, 16):
        pd = meshes.disk(n_rings=rings)
        P, _ = meshes.to_arrays(pd)
        inner = interior(pd)
        add_array(pd, "X", P @ A.T)
        D = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "X")[0], "Divergence")
        C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "X")[0], "Curl")
        div_err.append(np.abs(D[inner] - np.trace(A)).mean())
        curl_err.append(np.abs(C[inner] - (A[1, 0] - A[0, 1])).mean())
    assert div_err[2] < div_err[1] < div_err[0], div_err
    assert curl_err[2] < curl_err[1] < curl_err[0], curl_err


@pytest.mark.parametrize("name", ["icosphere", "torus"])
@pytest.mark.parametrize("assoc", [POINTS, CELLS])
def test_weak_divergence_and_curl_sum_to_zero_on_closed_surfaces(run_filter, name, assoc):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    n = len(P) if assoc == POINTS else len(T)
    add_array(pd, "X", RNG.standard_normal((n, 3)), "points" if assoc == POINTS else "cells")
    for cls in (vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        alg = cls()
        alg.WeakOn()
        out = run(run_filter, alg, pd, assoc, "X")[0]
        values = point(out, alg.GetOutputArrayName())
        assert abs(values.sum()) < 1e-12 * np.abs(values).sum()
        assert form_keys(out.GetPointData().GetArray(alg.GetOutputArrayName())) == (2, 1)
    tc = vtkdec.vtkDECCurl()
    tc.SetLocationToTriangles()
    tc.WeakOn()
    values = cell(run(run_filter, tc, pd, assoc, "X")[0], "Curl")
    # The circulations of the flat of anything sum to 0 (d1 of a 1-form on a closed surface).
    assert abs(values.sum()) < 1e-12 * np.abs(values).sum()
