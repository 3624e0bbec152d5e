"""Sharp and flat together: the round trips and what they reproduce exactly.

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


@pytest.mark.parametrize("name", CURVED + FLAT)
def test_round_trip_flat_of_sharp_is_identity_on_closed_forms(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    w = d0(edges_of(T), np.sin(3 * P[:, 0]) + P[:, 1] * P[:, 2])
    add_array(pd, "w", w, "field")
    out = sharp(run_filter, pd, "w")
    assert close(flat(run_filter, out, CELLS, "Sharp"), w)


@pytest.mark.parametrize("name", FLAT)
@pytest.mark.parametrize("assoc", [POINTS, CELLS])
def test_round_trip_sharp_of_flat_reproduces_constant_fields(run_filter, name, assoc):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    X = np.array([-0.4, 2.5, 0.0])
    add_array(pd, "X", np.tile(X, (len(P) if assoc == POINTS else len(T), 1)),
              "points" if assoc == POINTS else "cells")
    add_array(pd, "w", flat(run_filter, pd, assoc, "X"), "field")
    out = sharp(run_filter, pd, "w", "Both")
    assert close(cell(out, "Sharp"), np.tile(X, (len(T), 1)))
    assert close(point(out, "Sharp"), np.tile(X, (len(P), 1)))


@pytest.mark.parametrize("name", FLAT)
def test_round_trip_sharp_of_flat_reproduces_linear_rotations_at_barycenters(run_filter, name):
    """X = a p + b J p + c: only the rotation part b J p + c is in the Whitney
    space, and the symmetric part a p = grad(a |p|^2 / 2) is the gradient of a
    quadratic; exact are the constant + rotation fields."""
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    JP = np.c_[-P[:, 1], P[:, 0], 0 * P[:, 0]]
    c = np.array([0.3, -0.2, 0.0])
    add_array(pd, "X", 1.7 * JP + c)
    add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
    out = sharp(run_filter, pd, "w")
    B = P[T].mean(1)
    assert close(cell(out, "Sharp"), 1.7 * np.c_[-B[:, 1], B[:, 0], 0 * B[:, 0]] + c)


def test_round_trip_sharp_of_flat_is_exact_for_rigid_rotations_on_curved_meshes(run_filter):
    """X = W p + c with W antisymmetric (a rigid motion, e.g. e_z x p on the
    sphere): its restriction to each triangle's plane is a constant plus an
    in-plane rotation, in the Whitney space; so sharp(flat(X)) is X at the
    barycenter projected on the triangle's plane, exactly, on any mesh."""
    omega, c = np.array([0.3, -0.5, 1.0]), np.array([0.1, 0.2, -0.3])
    for name in CURVED:
        pd = mesh(name)
        P, T = meshes.to_arrays(pd)
        f = lambda Q: np.cross(omega, Q) + c
        add_array(pd, "X", f(P))
        add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
        X = cell(sharp(run_filter, pd, "w"), "Sharp")
        assert close(X, projected_barycenter_field(P, T, f)), name


def test_round_trip_sharp_of_flat_converges_for_tangent_fields_on_the_sphere(run_filter):
    """Curved mesh, tangent field X = e_z - z p (grad z, not a rigid motion):
    the sharp of its flat matches X at the barycenters projected on each
    triangle's plane up to O(h)."""
    errors = []
    f = lambda Q: np.array([0, 0, 1.0]) - Q[:, 2:3] * Q
    for level in (2, 3, 4):
        pd = meshes.icosphere(level)
        P, T = meshes.to_arrays(pd)
        add_array(pd, "X", f(P))
        add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
        X = cell(sharp(run_filter, pd, "w"), "Sharp")
        errors.append(np.abs(X - projected_barycenter_field(P, T, f)).max())
    assert errors[-1] < 0.02, errors
    assert errors[1] < 0.6 * errors[0] and errors[2] < 0.6 * errors[1], errors
