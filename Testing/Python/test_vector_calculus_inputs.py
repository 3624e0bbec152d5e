"""The five vector calculus filters (sharp, flat, gradient, divergence, curl) on bad, empty and partial input.

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


def test_bad_input_is_refused_with_a_message(run_filter):
    pd = mesh("icosphere")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    add_array(pd, "u", P[:, 2])
    add_array(pd, "X", P)
    add_array(pd, "cu", np.ones(len(T)), "cells")
    add_array(pd, "w", d0(E, P[:, 2]), "field")
    add_array(pd, "w2", np.c_[d0(E, P[:, 2]), d0(E, P[:, 0])], "field")
    dual = add_array(pd, "wd", d0(E, P[:, 2]), "field")
    vtkdec.vtkDECComplex.MarkForm(dual, 1, True)
    cases = [
        (vtkdec.vtkDECSharp, POINTS, "u", "field data"),
        (vtkdec.vtkDECSharp, FIELD, "w2", "1 component"),
        (vtkdec.vtkDECSharp, FIELD, "wd", "dual 1-form"),
        (vtkdec.vtkDECFlat, POINTS, "u", "3 components"),
        (vtkdec.vtkDECFlat, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECGradient, POINTS, "X", "1 component"),
        (vtkdec.vtkDECGradient, CELLS, "cu", "point data"),
        (vtkdec.vtkDECDivergence, POINTS, "u", "3 components"),
        (vtkdec.vtkDECDivergence, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECCurl, CELLS, "cu", "3 components"),
        (vtkdec.vtkDECCurl, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECCurl, POINTS, "missing", "not found"),
    ]
    for cls, assoc, name, message in cases:
        out, errors, _ = run(run_filter, cls(), pd, assoc, name, expect_clean=False)
        assert errors, (cls.__name__, name)
        assert any(message in e for e in errors), (cls.__name__, name, errors)


def test_sharp_needs_a_selected_array_and_defaults_elsewhere(run_filter):
    pd = mesh("icosphere")
    P, _ = meshes.to_arrays(pd)
    _, errors, _ = run_filter(with_input(vtkdec.vtkDECSharp(), pd))
    assert any("no input array selected" in e for e in errors)
    # Default inputs: active point scalars (gradient), active point vectors (others).
    add_array(pd, "u", P[:, 2])
    pd.GetPointData().SetActiveScalars("u")
    add_array(pd, "X", np.cross([0, 0, 1.0], P))
    pd.GetPointData().SetActiveVectors("X")
    for cls, name in ((vtkdec.vtkDECGradient, "Gradient"), (vtkdec.vtkDECFlat, None),
                      (vtkdec.vtkDECDivergence, "Divergence"), (vtkdec.vtkDECCurl, "Curl")):
        out, errors, warnings = run_filter(with_input(cls(), pd))
        assert not errors and not warnings, (cls.__name__, errors, warnings)


def test_empty_input_passes_through(run_filter):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    for cls in (vtkdec.vtkDECSharp, vtkdec.vtkDECFlat, vtkdec.vtkDECGradient,
                vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        out, errors, _ = run_filter(with_input(cls(), vtkPolyData()))
        assert not errors, (cls.__name__, errors)


def test_isolated_points_get_zero(run_filter):
    """A point used by no triangle gets 0 in every per-vertex output (with the
    complex's warning about unused points)."""
    base = mesh("disk")
    P, T = meshes.to_arrays(base)
    P = np.vstack([P, [[5.0, 5.0, 0.0]]])
    pd = meshes.from_arrays(P, T)
    add_array(pd, "u", P[:, 0] + 2 * P[:, 1])
    add_array(pd, "X", fields(P, 1.0, 1.0, 0.0))
    grad = vtkdec.vtkDECGradient()
    grad.SetLocationToBoth()
    out, errors, warnings = run(run_filter, grad, pd, POINTS, "u")
    assert any("used by no triangle" in w for w in warnings), warnings
    G = point(out, "Gradient")
    assert close(G[:-1], np.tile([1.0, 2.0, 0.0], (len(P) - 1, 1))) and not G[-1].any()
    for cls in (vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        out, errors, _ = run(run_filter, cls(), pd, POINTS, "X")
        assert point(out, cls().GetOutputArrayName())[-1] == 0.0
