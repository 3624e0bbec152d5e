"""Image regression: isolines of the geodesic distance on a torus.

The torus is coloured by vtkDECGeodesicDistance from one source point on the
outer equator, with the isolines d = 0.25, 0.5, ... (vtkContourFilter on the
GeodesicDistance array) drawn over it in black: rings around the source that
wrap around the tube and meet on the far side. Baseline:
Testing/Data/Baseline/test_image_geodesic_torus_isolines.png (accept a new one
with VTKDEC_UPDATE_BASELINES=1, after looking at it).
"""
import os

import numpy as np

from vtkmodules.vtkFiltersCore import vtkContourFilter

import dectest
import imagetest
import vtkdec
from vtkdec import meshes


def test_image_geodesic_torus_isolines(baseline_dir):
    pd = meshes.torus(R=1.0, r=0.4, n_major=96, n_minor=48)
    points, _ = meshes.to_arrays(pd)
    source = int(np.argmin(np.linalg.norm(points - [0.0, -1.4, 0.0], axis=1)))
    f = vtkdec.vtkDECGeodesicDistance()
    f.SetInputData(pd)
    f.AddSourcePointId(source)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors and not warnings, (errors, warnings)
    contour = vtkContourFilter()
    contour.SetInputData(out)
    contour.SetInputArrayToProcess(0, 0, 0, 0, "GeodesicDistance")
    contour.GenerateValues(16, 0.25, 4.0)
    contour.Update()
    assert contour.GetOutput().GetNumberOfLines() > 0
    window = imagetest.render(out, "GeodesicDistance", overlay=contour.GetOutput(),
                           scalar_range=(0.0, 4.0), line_width=2, camera={"elevation": 40},
                           title="vtkDECGeodesicDistance: isolines on a torus")
    imagetest.compare_image(window, os.path.join(baseline_dir,
                                              "test_image_geodesic_torus_isolines.png"))
