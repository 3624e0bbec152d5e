"""Issue 7, item 3: multi-source geodesics are distances.

With several sources the output is >= 0 and exactly 0 at every source (the
Poisson step holds phi = 0 at all of them), it is the distance to the nearest
source (each source gets the same heat per unit of angle, so none takes ground
from another), and a TimeFactor that makes the heat step meaningless is refused
(not positive and finite) or warned about (below 0.01).

Exact references computed here: the minimum over the sources of the
great-circle distance on the unit sphere, and of the Euclidean distance on a
flat grid whose vertex areas vary by a factor of several hundred.
"""
import math
import os

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy

import dectest

G = vtkdec.vtkDECGeodesicDistance


def run(pd, sources, **settings):
    f = G()
    f.SetInputData(pd)
    for s in sources:
        f.AddSourcePointId(int(s))
    for key, value in settings.items():
        getattr(f, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(f)
    return f, out, errors, warnings


def distance(pd, sources, **settings):
    f, out, errors, warnings = run(pd, sources, **settings)
    assert not errors, errors
    assert not dectest.unexpected_warnings(warnings), warnings
    d = vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance")).copy()
    clamped = out.GetFieldData().GetArray("GeodesicClampedPoints").GetValue(0)
    assert clamped == f.GetNumberOfClampedPoints()
    return d


def assert_is_a_distance(d, sources):
    assert np.all(np.isfinite(d))
    assert np.all(d >= 0.0), d.min()
    assert np.all(d[list(sources)] == 0.0), d[list(sources)]


def mean_relative_error(d, exact):
    mask = exact > 1e-9
    return np.mean(np.abs(d[mask] - exact[mask]) / exact[mask])


def sphere_case(level, directions):
    pd = meshes.icosphere(level)
    p, _ = meshes.to_arrays(pd)
    p = p / np.linalg.norm(p, axis=1)[:, None]
    sources = [int(np.argmax(p @ (np.asarray(q) / np.linalg.norm(q)))) for q in directions]
    exact = np.min(np.arccos(np.clip(p @ p[sources].T, -1.0, 1.0)), axis=1)
    return pd, sources, exact


@pytest.mark.parametrize("directions", [
    ([0, 0, 1], [0, 0.3, 0.95]),
    ([0, 0, 1], [1, 0, 0.2], [-0.3, -1, -0.5]),
    ([0, 0, 1], [0, 0, -1], [1, 1, 0]),
])
def test_sphere_sources_are_zero_and_the_distance_is_to_the_nearest(directions):
    pd, sources, exact = sphere_case(5, directions)
    d = distance(pd, sources)
    assert_is_a_distance(d, sources)
    # Measured: 0.49 % - 0.88 %; the single-source error on this mesh is 0.77 %.
    assert mean_relative_error(d, exact) < 0.01
    assert np.abs(d - exact).max() < 0.05


def test_graded_grid_sources_are_not_weighted_by_their_area():
    # Columns at x = 2 (i / 40)^2.5: vertex areas grow by a factor of ~400 from left to right.
    x = 2.0 * np.linspace(0.0, 1.0, 41) ** 2.5
    y = np.linspace(0.0, 1.0, 21)
    yy, xx = np.meshgrid(y, x, indexing="ij")
    points = np.stack([xx.ravel(), yy.ravel(), np.zeros(xx.size)], axis=1)
    pd = meshes.from_arrays(points, meshes._grid_triangles(len(y), len(x)))
    sources = [int(np.argmin(np.linalg.norm(points - q, axis=1))) for q in ([0.1, 0.5, 0], [1.8, 0.5, 0])]
    exact = np.min([np.linalg.norm(points - points[s], axis=1) for s in sources], axis=0)
    d = distance(pd, sources)
    assert_is_a_distance(d, sources)
    singles = np.min([distance(pd, [s]) for s in sources], axis=0)
    # Measured: 3.0 % mean error and 0.020 from the nearest single-source distance; with the
    # area-weighted initial heat the boundary between the sources moved: 7.9 % and 0.070.
    assert mean_relative_error(d, exact) < 0.045
    assert np.abs(d - singles).max() < 0.035


def test_one_source_per_component_needs_no_new_factorization():
    a, ta = meshes.to_arrays(meshes.icosphere(3))
    pd = meshes.from_arrays(np.vstack([a, a + [3.0, 0.0, 0.0]]), np.vstack([ta, ta + len(a)]))
    f, out, errors, warnings = run(pd, [0, len(a) + 5])
    assert not errors and not warnings, (errors, warnings)
    d = vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance"))
    assert_is_a_distance(d, [0, len(a) + 5])
    assert f.GetNumberOfFactorizations() == 2  # heat and pinned Poisson: no per-source system
    # Each component is its own single-source problem.
    np.testing.assert_allclose(d[: len(a)], distance(meshes.icosphere(3), [0]), atol=1e-10)


@pytest.mark.parametrize("name", ["eight.off", "fertility.off"])
def test_shared_figure_meshes_sources_are_zero(shared_meshes_dir, name):
    path = dectest.shared_mesh_path(name)
    pd = dectest.read_mesh(path)
    _, triangles = meshes.to_arrays(pd)
    used = np.unique(triangles)
    sources = [int(used[0]), int(used[len(used) // 2]), int(used[-1])]
    for intrinsic in (True, False):
        d = distance(pd, sources, IntrinsicDelaunay=intrinsic)
        assert_is_a_distance(d, sources)
        singles = np.min([distance(pd, [s], IntrinsicDelaunay=intrinsic) for s in sources], axis=0)
        # Several sources give about the distance to the nearest one (not shifted, not halved).
        assert np.median(np.abs(d - singles)) < 0.04 * singles.max()


@pytest.mark.parametrize("time_factor", [1e-3, 1e-6, 1e-8])
def test_small_time_factor_is_warned_about_and_still_a_distance(time_factor):
    pd = meshes.obtuse_grid(n=16, shear=1.5)
    sources = [0, 100, 200]
    for intrinsic in (True, False):
        f, out, errors, warnings = run(pd, sources, TimeFactor=time_factor,
                                       IntrinsicDelaunay=intrinsic)
        assert not errors, errors
        said = [w for w in warnings if "TimeFactor" in w]
        assert len(said) == 1 and "0.01" in said[0], warnings
        d = vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance"))
        assert_is_a_distance(d, sources)
        assert np.mean(d > 0) > 0.9  # not collapsed to 0


def test_usual_time_factors_are_not_warned_about():
    pd, sources, _ = sphere_case(3, ([0, 0, 1], [1, 0, 0]))
    for time_factor in (0.01, 1.0, 100.0):
        _, _, errors, warnings = run(pd, sources, TimeFactor=time_factor)
        assert not errors and not warnings, (time_factor, errors, warnings)


@pytest.mark.parametrize("time_factor", [0.0, -1.0, math.nan, math.inf])
def test_meaningless_time_factor_is_refused_not_clamped(time_factor):
    f = G()
    f.SetTimeFactor(time_factor)
    got = f.GetTimeFactor()
    assert got == time_factor or (math.isnan(got) and math.isnan(time_factor))
    _, _, errors, _ = run(meshes.icosphere(2), [0], TimeFactor=time_factor)
    assert errors and "TimeFactor must be positive and finite" in errors[0], errors


def test_out_of_range_boundary_condition_is_clamped_with_a_warning():
    f = G()
    with dectest.capture_vtk_messages(f) as messages:
        f.SetBoundaryCondition(7)
    assert f.GetBoundaryCondition() == G.AVERAGE
    assert len(messages.warnings) == 1 and "BoundaryCondition 7" in messages.warnings[0]
    with dectest.capture_vtk_messages(f) as messages:
        f.SetBoundaryCondition(-2)
        f.SetBoundaryConditionToDirichlet()
    assert f.GetBoundaryCondition() == G.DIRICHLET
    assert len(messages.warnings) == 1 and "using 0" in messages.warnings[0]
