"""Issue 7, item 2: geodesic distance is right by default.

The distance is a property of the surface, not of its triangulation, so the
geodesic filter defaults to the intrinsic Delaunay operator; every filter that
runs the plain cotan operator on a mesh with negative cotan weights says so in
one warning with their count and what removes them.

Exact references computed here: the Euclidean distance on a flat sheared grid
of obtuse triangles, and the unrolled distance on a cylinder triangulated with
obtuse triangles (both intrinsically flat). Optional: exact MMP geodesics
(``gdist``, on the shared ``koala`` mesh) and ``potpourri3d``'s robust heat
method, when those packages are importable.
"""
import os

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

G = vtkdec.vtkDECGeodesicDistance


def mean_relative_error(d, exact):
    mask = exact > 1e-9
    return np.mean(np.abs(d[mask] - exact[mask]) / exact[mask])


def geodesic(pd, sources, **settings):
    f = G()
    f.SetInputData(pd)
    for s in sources:
        f.AddSourcePointId(int(s))
    for key, value in settings.items():
        getattr(f, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    return vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance")).copy(), warnings


def negative_weights(pd):
    """Edges whose cotan weight (sum of the cotangents of the opposite angles) is negative."""
    points, triangles = meshes.to_arrays(pd)
    weight = {}
    for tri in triangles:
        for k in range(3):
            o, i, j = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            u, v = points[i] - points[o], points[j] - points[o]
            cot = np.dot(u, v) / np.linalg.norm(np.cross(u, v))
            key = (min(i, j), max(i, j))
            weight[key] = weight.get(key, 0.0) + cot
    return sum(1 for w in weight.values() if w < -1e-9)


def sheared_cylinder(radius=1.0, height=2.0, n_around=48, n_up=24, shear=1.6):
    """An open cylinder whose rows are twisted against each other: obtuse triangles."""
    h = 2.0 * np.pi / n_around
    theta = np.arange(n_around) * h
    rows = []
    for j in range(n_up + 1):
        offset = (0.5 * shear * h) * (1 if j % 2 == 0 else -1)
        rows.append(np.stack([theta + offset, np.full(n_around, height * j / n_up)], axis=1))
    flat = np.concatenate(rows)  # (angle, z)
    points = np.stack([radius * np.cos(flat[:, 0]), radius * np.sin(flat[:, 0]), flat[:, 1]], axis=1)
    diagonal = np.arange(n_up) % 2 == 0
    triangles = meshes._grid_triangles(n_up + 1, n_around, wrap_cols=True, diagonal=diagonal)
    return meshes.from_arrays(points, triangles), flat


def cylinder_distance(flat, source, radius=1.0):
    dtheta = np.abs(flat[:, 0] - flat[source, 0]) % (2.0 * np.pi)
    dtheta = np.minimum(dtheta, 2.0 * np.pi - dtheta)
    return np.hypot(radius * dtheta, flat[:, 1] - flat[source, 1])


def test_intrinsic_delaunay_is_the_default():
    assert G().GetIntrinsicDelaunay()
    # The other filters keep the plain cotan operator of the DEC identities.
    for cls in (vtkdec.vtkDECLaplacian, vtkdec.vtkDECHeatSolve, vtkdec.vtkDECPoissonSolve):
        assert not cls().GetIntrinsicDelaunay()


def test_flat_obtuse_grid_is_right_by_default():
    pd = meshes.obtuse_grid(n=24, shear=1.8)
    points, _ = meshes.to_arrays(pd)
    source = int(np.argmin(np.linalg.norm(points - [0.5, 0.5, 0.0], axis=1)))
    exact = np.linalg.norm(points - points[source], axis=1)
    default, warnings = geodesic(pd, [source])
    assert not warnings, warnings
    plain, plain_warnings = geodesic(pd, [source], IntrinsicDelaunay=False)
    e_default, e_plain = mean_relative_error(default, exact), mean_relative_error(plain, exact)
    # Measured: 0.011 by default, 0.39 with the plain cotan operator.
    assert e_default < 0.02, e_default
    assert e_plain > 10 * e_default, (e_plain, e_default)
    # The plain run says why, with the count, and what fixes it.
    assert len(plain_warnings) == 1, plain_warnings
    count = negative_weights(pd)
    assert count > 0
    assert "%d of " % count in plain_warnings[0], plain_warnings
    assert "IntrinsicDelaunay" in plain_warnings[0]


def test_cylinder_with_obtuse_triangles_is_right_by_default():
    pd, flat = sheared_cylinder()
    source = int(np.argmin(np.abs(flat[:, 0] - 1.0) + np.abs(flat[:, 1] - 1.0)))
    exact = cylinder_distance(flat, source)
    default, warnings = geodesic(pd, [source])
    assert not warnings, warnings
    plain, _ = geodesic(pd, [source], IntrinsicDelaunay=False)
    e_default, e_plain = mean_relative_error(default, exact), mean_relative_error(plain, exact)
    assert e_default < 0.03, e_default
    assert e_default < 0.5 * e_plain, (e_default, e_plain)


def add_point_array(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)


def test_every_plain_cotan_filter_warns_with_the_count_and_the_fix():
    pd = meshes.obtuse_grid(n=12, shear=1.5)
    count = negative_weights(pd)
    points, _ = meshes.to_arrays(pd)
    add_point_array(pd, "f", points[:, 0] ** 2)
    for cls in (vtkdec.vtkDECLaplacian, vtkdec.vtkDECHeatSolve, vtkdec.vtkDECPoissonSolve):
        for intrinsic in (False, True):
            f = cls()
            f.SetInputData(pd)
            f.SetInputArrayToProcess(0, 0, 0, 0, "f")
            f.SetIntrinsicDelaunay(intrinsic)
            _, errors, warnings = dectest.run_filter(f)
            assert not errors, (cls, errors)
            said = [w for w in warnings if dectest.NEGATIVE_WEIGHTS in w]
            if intrinsic:
                assert not said, (cls, said)
            else:
                assert len(said) == 1, (cls, warnings)
                assert "%d of " % count in said[0] and "turn on IntrinsicDelaunay" in said[0]
    # The curvature filter has no IntrinsicDelaunay option: its warning names what does help.
    f = vtkdec.vtkDECCurvature()
    f.SetInputData(pd)
    _, errors, warnings = dectest.run_filter(f)
    said = [w for w in warnings if dectest.NEGATIVE_WEIGHTS in w]
    assert len(said) == 1, warnings
    assert "%d of " % count in said[0] and "remeshing" in said[0]
    assert "IntrinsicDelaunay" not in said[0]


def test_delaunay_mesh_gives_no_warning():
    pd = meshes.icosphere(3)
    assert negative_weights(pd) == 0
    for intrinsic in (False, True):
        _, warnings = geodesic(pd, [0], IntrinsicDelaunay=intrinsic)
        assert not warnings, warnings


# ---------------------------------------------------------------------------
# Optional comparisons with other implementations
# ---------------------------------------------------------------------------

def test_at_least_as_accurate_as_potpourri3d_robust_on_exact_flat_references():
    pp3d = pytest.importorskip("potpourri3d")
    cases = []
    pd = meshes.obtuse_grid(n=40, shear=1.8)
    points, triangles = meshes.to_arrays(pd)
    for q in ([0.5, 0.5], [0.1, 0.8], [0.9, 0.3]):
        s = int(np.argmin(np.linalg.norm(points[:, :2] - q, axis=1)))
        cases.append((pd, points, triangles, s, np.linalg.norm(points - points[s], axis=1)))
    pd, flat = sheared_cylinder()
    points, triangles = meshes.to_arrays(pd)
    for s in (0, len(points) // 2, len(points) - 7):
        cases.append((pd, points, triangles, s, cylinder_distance(flat, s)))
    ours, theirs = [], []
    for pd, points, triangles, s, exact in cases:
        solver = pp3d.MeshHeatMethodDistanceSolver(points, triangles, use_robust=True)
        theirs.append(mean_relative_error(solver.compute_distance(s), exact))
        ours.append(mean_relative_error(geodesic(pd, [s])[0], exact))
    assert np.mean(ours) <= np.mean(theirs), (ours, theirs)


def test_koala_against_exact_geodesics(shared_meshes_dir):
    gdist = pytest.importorskip("gdist")
    path = dectest.shared_mesh_path("koala.obj")
    pd = dectest.read_mesh(path)
    points, triangles = meshes.to_arrays(pd)
    used = np.unique(triangles)
    sources = [int(used[0]), int(used[len(used) // 2]), int(used[-1])]
    exact = [gdist.compute_gdist(points.astype(np.float64), triangles.astype(np.int32),
                                 source_indices=np.array([s], np.int32), max_distance=1e100)
             for s in sources]
    e_default = np.mean([mean_relative_error(geodesic(pd, [s])[0], e) for s, e in zip(sources, exact)])
    e_plain = np.mean([mean_relative_error(geodesic(pd, [s], IntrinsicDelaunay=False)[0], e)
                       for s, e in zip(sources, exact)])
    # Measured: 0.67 % by default, 14.5 % plain.
    assert e_default < 0.01, e_default
    assert e_plain > 10 * e_default, (e_plain, e_default)
    try:
        import potpourri3d as pp3d
    except ImportError:
        return
    solver = pp3d.MeshHeatMethodDistanceSolver(points, triangles, use_robust=True)
    e_robust = np.mean([mean_relative_error(solver.compute_distance(s), e)
                        for s, e in zip(sources, exact)])
    # Measured: potpourri3d robust 0.77 %.
    assert e_default <= e_robust, (e_default, e_robust)
