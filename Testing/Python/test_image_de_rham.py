"""Image regression test of vtkDECDeRham: the 1-form of the rotation field
F = -y iHat + x jHat on the unit sphere (Data/sphere_ico3.vtp).

The 1-form (a field array, one value per edge) is turned into line cells by
vtkDECEdgeMesh and drawn over the grey sphere, coloured by the edge integral
on the fixed range [-0.18, 0.18] (edges of ico3 are at most about 0.19 long
and |F| <= 1). The value of edge (i, j), i < j, is the circulation along it
from i to j: largest on the edges along the parallels near the equator, with a
sign that follows the direction i -> j, zero on meridional edges and at the
poles. Compared with Testing/Data/Baseline/test_image_de_rham_rotation_one_form.png;
missing baselines are written when VTKDEC_UPDATE_BASELINES=1. Needs an OpenGL
context: run under ``xvfb-run -a``.
"""

import os

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import dectest
import imagetest
import vtkdec

ONE_FORM_RANGE = (-0.18, 0.18)


def run(algorithm, pd):
    algorithm.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(algorithm)
    assert not errors, errors
    assert not warnings, warnings
    return out


def test_image_de_rham_rotation_one_form(source_dir, baseline_dir, temp_dir):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(source_dir, "Data", "sphere_ico3.vtp"))
    reader.Update()
    sphere = reader.GetOutput()

    de_rham = vtkdec.vtkDECDeRham()
    de_rham.SetDegree(1)
    de_rham.SetExpression("-y*iHat + x*jHat")
    one_form = run(de_rham, sphere)
    values = vtk_to_numpy(one_form.GetFieldData().GetArray("DeRham"))
    assert ONE_FORM_RANGE[0] < values.min() and values.max() < ONE_FORM_RANGE[1]

    edges = run(vtkdec.vtkDECEdgeMesh(), one_form)
    assert edges.GetNumberOfLines() == values.shape[0]
    np.testing.assert_array_equal(vtk_to_numpy(edges.GetCellData().GetArray("DeRham")), values)

    window = imagetest.render(edges, "DeRham", association="cells", underlay=sphere,
                           scalar_range=ONE_FORM_RANGE,
                           title="vtkDECDeRham: 1-form of -y i + x j")
    try:
        error = imagetest.compare_image(
            window, os.path.join(baseline_dir, "test_image_de_rham_rotation_one_form.png"),
            temp_dir=temp_dir)
    finally:
        window.Finalize()
    print("image error %g" % error)
