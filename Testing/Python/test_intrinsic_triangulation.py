"""vtkDECIntrinsicTriangulation (the core's intrinsic Delaunay cotan operator):
flips, non-negative weights, planar Delaunay reference.

On a flat mesh of a convex region the intrinsic Delaunay triangulation is the
planar Delaunay triangulation of its points, so the flipped stiffness must be
the cotan stiffness of scipy's Delaunay triangulation, computed here from the
coordinates. The stiffness is read through the weak Laplacian of the V unit
vectors (one V-component point array: column j is -K e_j).

The flips are done by the private vtkDECIntrinsicTriangulation (DEC::Core),
reached here through the filters' IntrinsicDelaunay option.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest


def add(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)


def laplacian(pd, name, intrinsic, weak=False, mass=None):
    f = vtkdec.vtkDECLaplacian()
    f.SetInputData(pd)
    f.SetInputArrayToProcess(0, 0, 0, 0, name)
    f.SetIntrinsicDelaunay(intrinsic)
    f.SetWeak(weak)
    if mass is not None:
        f.SetMass(mass)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    assert not dectest.unexpected_warnings(warnings), warnings
    flips = out.GetFieldData().GetArray("IntrinsicDelaunayFlips")
    return vtk_to_numpy(out.GetPointData().GetArray("Laplacian")), (
        flips.GetValue(0) if flips else None)


def stiffness(pd, intrinsic):
    n = pd.GetNumberOfPoints()
    add(pd, "unit", np.eye(n))
    weak, flips = laplacian(pd, "unit", intrinsic, weak=True)
    return -weak.reshape(n, n), flips


def cotan_stiffness(points, triangles):
    n = len(points)
    k = np.zeros((n, n))
    for tri in triangles:
        for c in range(3):
            i, j, o = tri[(c + 1) % 3], tri[(c + 2) % 3], tri[c]
            a, b = points[i] - points[o], points[j] - points[o]
            w = 0.5 * np.dot(a, b) / abs(np.cross(a[:2], b[:2]))
            k[i, i] += w
            k[j, j] += w
            k[i, j] -= w
            k[j, i] -= w
    return k


def test_obtuse_grid_flips_to_the_planar_delaunay_stiffness():
    from scipy.spatial import Delaunay
    pd = meshes.obtuse_grid()
    points, _ = meshes.to_arrays(pd)
    k_plain, none = stiffness(pd, False)
    k, flips = stiffness(pd, True)
    assert none is None
    assert flips > 0
    off = k - np.diag(np.diag(k))
    off_plain = k_plain - np.diag(np.diag(k_plain))
    assert off_plain.max() > 1e-3          # negative cotan weights without flips
    assert off.max() <= 1e-12              # none with them
    np.testing.assert_allclose(k, k.T, atol=1e-12)
    np.testing.assert_allclose(k.sum(axis=1), 0.0, atol=1e-12)
    reference = cotan_stiffness(points, Delaunay(points[:, :2]).simplices)
    np.testing.assert_allclose(k, reference, atol=1e-9)


def test_delaunay_mesh_needs_no_flip_and_is_unchanged():
    pd = meshes.icosphere(3)
    points, _ = meshes.to_arrays(pd)
    add(pd, "f", points[:, 0] * points[:, 2] + points[:, 1])
    plain, _ = laplacian(pd, "f", False)
    flipped, flips = laplacian(pd, "f", True)
    assert flips == 0
    np.testing.assert_array_equal(plain, flipped)


def test_linear_functions_stay_harmonic_and_total_area_is_kept():
    pd = meshes.obtuse_grid(n=16)
    points, _ = meshes.to_arrays(pd)
    add(pd, "lin", 2.0 * points[:, 0] - 3.0 * points[:, 1])
    add(pd, "one", np.ones(len(points)))
    weak, flips = laplacian(pd, "lin", True, weak=True)
    assert flips > 0
    boundary = (np.isclose(points[:, 0], 0) | np.isclose(points[:, 0], 1) |
                np.isclose(points[:, 1], 0) | np.isclose(points[:, 1], 1))
    assert np.abs(weak[~boundary]).max() < 1e-12
    # Mass = weak / pointwise Laplacian of a function with non-zero Laplacian.
    add(pd, "sq", points[:, 0] ** 2 + points[:, 1] ** 2)
    for mass in (0, 3):
        w, _ = laplacian(pd, "sq", True, weak=True, mass=mass)
        p, _ = laplacian(pd, "sq", True, mass=mass)
        m = w / p
        assert np.all(m > 0)
        assert abs(m.sum() - 1.0) < 1e-12   # the unit square's area


def test_heat_stays_non_negative_with_intrinsic_delaunay():
    pd = meshes.obtuse_grid(n=16, shear=1.8)
    points, _ = meshes.to_arrays(pd)
    spike = np.zeros(len(points))
    spike[len(points) // 2] = 1.0
    add(pd, "u0", spike)
    results = {}
    for intrinsic in (False, True):
        h = vtkdec.vtkDECHeatSolve()
        h.SetInputData(pd)
        h.SetInputArrayToProcess(0, 0, 0, 0, "u0")
        h.SetTime(1e-3)
        h.SetNumberOfSteps(1)
        h.SetIntrinsicDelaunay(intrinsic)
        out, errors, _ = dectest.run_filter(h)
        assert not errors, errors
        results[intrinsic] = vtk_to_numpy(out.GetPointData().GetArray("Heat"))
        flips = out.GetFieldData().GetArray("IntrinsicDelaunayFlips")
        assert (flips is not None) == intrinsic
        if intrinsic:
            assert flips.GetValue(0) > 0
    assert results[False].min() < -1e-6      # negative weights: negative heat
    assert results[True].min() >= -1e-15     # M-matrix: heat stays non-negative
    # The factorization is keyed on IntrinsicDelaunay: switching it refactors.
    h.SetIntrinsicDelaunay(False)
    count = h.GetNumberOfFactorizations()
    h.Update()
    assert h.GetNumberOfFactorizations() == count + 1


def test_barycentric_formulation_is_refused():
    pd = meshes.obtuse_grid()
    add(pd, "one", np.ones(pd.GetNumberOfPoints()))
    f = vtkdec.vtkDECLaplacian()
    f.SetInputData(pd)
    f.SetInputArrayToProcess(0, 0, 0, 0, "one")
    f.SetIntrinsicDelaunay(True)
    f.SetFormulationToBarycentricDEC()
    _, errors, _ = dectest.run_filter(f)
    assert errors and "cotan formulation" in errors[0]
