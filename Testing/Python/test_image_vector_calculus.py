"""Image regression tests of the vector calculus filters: arrow glyphs of the
sharp of a 1-form on the unit sphere (icosphere level 2, seen from 45 degrees above the
equator so that the north pole shows).

Each test builds the glyph polydata here (vtkCellCenters or the mesh points,
then vtkGlyph3D with vtkArrowSource, scaled by the vector), renders it with
``imagetest.render`` coloured by the vector magnitude over the grey
sphere (``underlay``), and compares with
``Testing/Data/Baseline/test_image_vector_calculus_<name>.png``. Missing
baselines are written when VTKDEC_UPDATE_BASELINES=1. Needs an OpenGL
context: run under ``xvfb-run -a``.
"""

import os

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCellCenters, vtkGlyph3D
from vtkmodules.vtkFiltersSources import vtkArrowSource

import dectest
import imagetest
import vtkdec
from vtkdec import meshes

POINTS, CELLS, FIELD = 0, 1, 2
CAMERA = {"elevation": 45}
MAGNITUDE_RANGE = (0.0, 1.0)  # |grad z| = sin(theta), |e_z x p| = sin(theta) on the unit sphere


def run(algorithm, pd, assoc, name):
    algorithm.SetInputData(pd)
    algorithm.SetInputArrayToProcess(0, 0, 0, assoc, name)
    out, errors, warnings = dectest.run_filter(algorithm)
    assert not errors, errors
    assert not warnings, warnings
    return out


def arrows(points_pd, vector_name, scale=0.22):
    """Arrow glyphs at the points of ``points_pd``, along and scaled by the
    point vectors ``vector_name``; vtkGlyph3D copies the vectors onto the
    glyph points as the point array "GlyphVector" (coloured by magnitude)."""
    points_pd.GetPointData().SetActiveVectors(vector_name)
    arrow = vtkArrowSource()
    arrow.SetTipResolution(8)
    arrow.SetShaftResolution(8)
    glyph = vtkGlyph3D()
    glyph.SetInputData(points_pd)
    glyph.SetSourceConnection(arrow.GetOutputPort())
    glyph.SetVectorModeToUseVector()
    glyph.SetScaleModeToScaleByVector()
    glyph.SetScaleFactor(scale)
    glyph.OrientOn()
    glyph.Update()
    return glyph.GetOutput()


def check(window, baseline_dir, temp_dir, name):
    try:
        error = imagetest.compare_image(window, os.path.join(baseline_dir, name + ".png"),
                                     temp_dir=temp_dir)
    finally:
        window.Finalize()
    print("%s: image error %g" % (name, error))
    return error


def sphere_with(name, values):
    pd = meshes.icosphere(2)
    a = numpy_to_vtk(np.ascontiguousarray(values(meshes.to_arrays(pd)[0]), dtype=float), deep=1)
    a.SetName(name)
    pd.GetPointData().AddArray(a)
    return pd


def test_image_vector_calculus_sharp_of_dz(baseline_dir, temp_dir):
    """Per-triangle sharp of d z (the gradient of z, pointing to the north pole,
    length sin(theta)), arrows at the triangle centers."""
    sphere = sphere_with("z", lambda P: P[:, 2])
    dz = run(vtkdec.vtkDECExteriorDerivative(), sphere, POINTS, "z")
    sharp = run(vtkdec.vtkDECSharp(), dz, FIELD, "ExteriorDerivative")
    centers = vtkCellCenters()
    centers.SetInputData(sharp)
    centers.VertexCellsOff()
    centers.Update()
    glyphs = arrows(centers.GetOutput(), "Sharp")
    window = imagetest.render(glyphs, "GlyphVector", underlay=sphere,
                           scalar_range=MAGNITUDE_RANGE, camera=CAMERA,
                           title="vtkDECSharp: sharp of d z (per triangle)")
    check(window, baseline_dir, temp_dir, "test_image_vector_calculus_sharp_of_dz")


def test_image_vector_calculus_sharp_of_rotation(baseline_dir, temp_dir):
    """Per-vertex sharp of the flat of the rotation e_z x p (counter-clockwise
    about +z seen from above), arrows at the vertices."""
    sphere = sphere_with("X", lambda P: np.cross([0.0, 0.0, 1.0], P))
    w = run(vtkdec.vtkDECFlat(), sphere, POINTS, "X")
    s = vtkdec.vtkDECSharp()
    s.SetLocationToVertices()
    sharp = run(s, w, FIELD, "Flat")
    X = vtk_to_numpy(sharp.GetPointData().GetArray("Sharp"))
    P = meshes.to_arrays(sphere)[0]
    assert np.abs(X - np.cross([0.0, 0.0, 1.0], P)).max() < 0.1
    glyphs = arrows(sharp, "Sharp")
    window = imagetest.render(glyphs, "GlyphVector", underlay=sphere,
                           scalar_range=MAGNITUDE_RANGE, camera=CAMERA,
                           title="vtkDECSharp: sharp of flat(e_z x p) (per vertex)")
    check(window, baseline_dir, temp_dir, "test_image_vector_calculus_sharp_of_rotation")
