"""Image regression tests of vtkDECCurvature ("curvature colouring").

The torus (R = 1, r = 0.4, 48 x 24) coloured by GaussianCurvature on the fixed
range of the analytic K = cos t / (r (R + r cos t)) (from -1/(r (R - r)) to
1/(r (R + r))): red outside, blue inside, grey on the top and bottom circles;
and the ellipsoid (icosphere level 4 scaled by (1, 0.7, 0.4)) coloured by
MeanCurvature on the analytic range [min H, max H] of that ellipsoid.
Baselines: Testing/Data/Baseline/test_image_curvature_*.png (see
test_image_regression.py for the comparison and how to update baselines).
"""

import os

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy

import dectest
import imagetest
import vtkdec
from vtkdec import meshes


def run(pd):
    alg = vtkdec.vtkDECCurvature()
    alg.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(alg)
    assert not errors, errors
    assert not dectest.unexpected_warnings(warnings), warnings
    return out


def check(window, baseline_dir, temp_dir, name):
    try:
        error = imagetest.compare_image(window, os.path.join(baseline_dir, name + ".png"),
                                     temp_dir=temp_dir)
    finally:
        window.Finalize()
    print("%s: image error %g" % (name, error))
    return error


def test_image_curvature_torus_gaussian(baseline_dir, temp_dir):
    R, r = 1.0, 0.4
    out = run(meshes.torus(R, r, 48, 24))
    K = vtk_to_numpy(out.GetPointData().GetArray("GaussianCurvature"))
    lo, hi = -1.0 / (r * (R - r)), 1.0 / (r * (R + r))
    assert lo * 1.05 < K.min() < 0.0 < K.max() < hi * 1.05
    window = imagetest.render(out, "GaussianCurvature", scalar_range=(lo, -lo),
                           title="vtkDECCurvature: Gaussian curvature, torus")
    check(window, baseline_dir, temp_dir, "test_image_curvature_torus_gaussian")


def test_image_curvature_ellipsoid_mean(baseline_dir, temp_dir):
    a, b, c = 1.0, 0.7, 0.4
    points, triangles = meshes.to_arrays(meshes.icosphere(4))
    out = run(meshes.from_arrays(points * np.array([a, b, c]), triangles))
    # Analytic extremes of H on this ellipsoid: at the ends of the axes.
    abc2 = (a * b * c) ** 2

    def mean(x, y, z):
        h2 = x ** 2 / a ** 4 + y ** 2 / b ** 4 + z ** 2 / c ** 4
        return (a ** 2 + b ** 2 + c ** 2 - (x ** 2 + y ** 2 + z ** 2)) / (2 * abc2 * h2 ** 1.5)

    ends = [mean(a, 0, 0), mean(0, b, 0), mean(0, 0, c)]
    lo, hi = min(ends), max(ends)
    H = vtk_to_numpy(out.GetPointData().GetArray("MeanCurvature"))
    assert lo * 0.9 < H.min() and H.max() < hi * 1.1
    window = imagetest.render(out, "MeanCurvature", scalar_range=(lo, hi),
                           title="vtkDECCurvature: mean curvature, ellipsoid")
    check(window, baseline_dir, temp_dir, "test_image_curvature_ellipsoid_mean")
