"""Image regression tests of DECGradient, DECDivergence and DECCurl on the
unit sphere (icosphere level 3, camera 45 degrees above the equator):

- gradient of z as arrow glyphs at the triangle centers (|grad z| = sin theta);
- divergence of the point field grad z = e_z - z p (tangent), which is the
  Laplacian -2 z, coloured on the fixed range [-2, 2];
- vorticity of the rotation field e_z x p, which is 2 z, on [-2, 2].

Baselines: Testing/Data/Baseline/test_image_grad_div_curl_<name>.png (written
when missing and VTKDEC_UPDATE_BASELINES=1). Run under xvfb-run -a.
"""
import os

import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCellCenters, vtkGlyph3D
from vtkmodules.vtkFiltersSources import vtkArrowSource

import dectest
import imagetest
import vtkdec
from vtkdec import meshes

CAMERA = {"elevation": 45}


@pytest.fixture(scope="module")
def paths(baseline_dir, temp_dir):
    return baseline_dir, temp_dir


def sphere():
    pd = meshes.icosphere(3)
    p = vtk_to_numpy(pd.GetPoints().GetData())
    z = numpy_to_vtk(p[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    grad = numpy_to_vtk(np.array([0.0, 0.0, 1.0]) - p[:, 2:3] * p, deep=1)
    grad.SetName("gradz")
    pd.GetPointData().AddArray(grad)
    rotation = numpy_to_vtk(np.cross([0.0, 0.0, 1.0], p), deep=1)
    rotation.SetName("rotation")
    pd.GetPointData().AddArray(rotation)
    return pd


def run(filter_class, pd, name):
    f = filter_class()
    f.SetInputData(pd)
    f.SetInputArrayToProcess(0, 0, 0, 0, name)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors and not warnings, (errors, warnings)
    return out


def compare(window, paths, name):
    baseline_dir, temp_dir = paths
    try:
        error = imagetest.compare_image(
            window, os.path.join(baseline_dir, "test_image_grad_div_curl_%s.png" % name),
            temp_dir=temp_dir)
    finally:
        window.Finalize()
    assert error <= imagetest.DEFAULT_THRESHOLD


def test_gradient_of_z_as_glyphs(paths):
    pd = sphere()
    out = run(vtkdec.vtkDECGradient, pd, "z")
    centers = vtkCellCenters()
    centers.SetInputData(out)
    centers.VertexCellsOn()
    centers.Update()
    points = centers.GetOutput()
    points.GetPointData().SetActiveVectors("Gradient")
    arrow = vtkArrowSource()
    glyph = vtkGlyph3D()
    glyph.SetInputData(points)
    glyph.SetSourceConnection(arrow.GetOutputPort())
    glyph.SetVectorModeToUseVector()
    glyph.SetScaleModeToScaleByVector()
    glyph.SetScaleFactor(0.12)
    glyph.Update()
    window = imagetest.render(glyph.GetOutput(), "GlyphVector", association="points",
                           underlay=out, camera=CAMERA, scalar_range=(0.0, 1.0),
                           title="DECGradient of z")
    compare(window, paths, "gradient")


def test_divergence_of_grad_z(paths):
    out = run(vtkdec.vtkDECDivergence, sphere(), "gradz")
    div = vtk_to_numpy(out.GetPointData().GetArray("Divergence"))
    z = vtk_to_numpy(out.GetPointData().GetArray("z"))
    assert np.abs(div + 2 * z).max() < 0.1  # the picture shows -2 z
    window = imagetest.render(out, "Divergence", camera=CAMERA, scalar_range=(-2.0, 2.0),
                           title="DECDivergence of grad z")
    compare(window, paths, "divergence")


def test_curl_of_rotation(paths):
    out = run(vtkdec.vtkDECCurl, sphere(), "rotation")
    curl = vtk_to_numpy(out.GetPointData().GetArray("Curl"))
    z = vtk_to_numpy(out.GetPointData().GetArray("z"))
    assert np.abs(curl - 2 * z).max() < 0.1  # the picture shows 2 z
    window = imagetest.render(out, "Curl", camera=CAMERA, scalar_range=(-2.0, 2.0),
                           title="DECCurl of e_z x p")
    compare(window, paths, "curl")
