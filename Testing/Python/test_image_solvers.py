"""Image regression tests of the elliptic solvers.

- vtkDECPoissonSolve on the unit disk (Data/disk.vtp): Delta u = -1 with
  u = x^2 - y^2 held on the boundary, whose solution is
  u = x^2 - y^2 + (1 - r^2) / 4: a saddle lifted in the middle, on the fixed
  colour range [-1, 1].
- vtkDECHodgeDecomposition on the bundled torus (Data/torus.vtp): the first
  harmonic basis 1-form, drawn with vtkDECEdgeMesh as coloured edges over the
  grey torus on a fixed symmetric range: the integral along each edge. Its
  period is 1 around the major circles, so edges along them carry about
  -1/48 (blue; red on the seam where the vertex numbering wraps and i -> j
  runs the other way), diagonal edges less, meridional edges 0 (white).

Compared with Testing/Data/Baseline/test_image_solvers_*.png; missing
baselines are written when VTKDEC_UPDATE_BASELINES=1. Needs an OpenGL context:
run under ``xvfb-run -a``.
"""

import os

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import dectest
import imagetest
import vtkdec

POINTS, FIELD = 0, 2
SOLUTION_RANGE = (-1.0, 1.0)
HARMONIC_RANGE = (-0.025, 0.025)  # period 1 over the 48 edges of a major circle: 1/48


def read(source_dir, name):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(source_dir, "Data", name + ".vtp"))
    reader.Update()
    return reader.GetOutput()


def add_point_array(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)


def run(algorithm, pd):
    algorithm.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(algorithm)
    assert not errors, errors
    assert not dectest.unexpected_warnings(warnings), warnings
    return out


def compare(window, baseline_dir, temp_dir, name):
    try:
        error = imagetest.compare_image(window, os.path.join(baseline_dir, name + ".png"),
                                     temp_dir=temp_dir)
    finally:
        window.Finalize()
    print("image error %g" % error)


def test_image_solvers_poisson_disk(source_dir, baseline_dir, temp_dir):
    disk = read(source_dir, "disk")
    x, y, _ = vtk_to_numpy(disk.GetPoints().GetData()).astype(float).T
    add_point_array(disk, "f", -np.ones_like(x))
    add_point_array(disk, "g", x * x - y * y)
    solver = vtkdec.vtkDECPoissonSolve()
    solver.SetInputArrayToProcess(0, 0, 0, POINTS, "f")
    solver.SetInputArrayToProcess(1, 0, 0, POINTS, "g")
    out = run(solver, disk)
    u = vtk_to_numpy(out.GetPointData().GetArray("Solution"))
    exact = x * x - y * y + (1 - x * x - y * y) / 4
    assert np.abs(u - exact).max() < 5e-3
    assert SOLUTION_RANGE[0] <= u.min() and u.max() <= SOLUTION_RANGE[1]
    window = imagetest.render(out, "Solution", scalar_range=SOLUTION_RANGE, edges=True,
                           camera={"elevation": 90.0, "view_up": (0.0, 1.0, 0.0)},
                           title="DECPoissonSolve: Delta u = -1, u = x^2 - y^2 on r = 1")
    compare(window, baseline_dir, temp_dir, "test_image_solvers_poisson_disk")


def test_image_solvers_torus_harmonic(source_dir, baseline_dir, temp_dir):
    torus = read(source_dir, "torus")
    ne = vtkdec.operators(torus).d0.shape[0]
    zero = numpy_to_vtk(np.zeros(ne), deep=1)
    zero.SetName("omega")
    torus.GetFieldData().AddArray(zero)
    hodge = vtkdec.vtkDECHodgeDecomposition()
    hodge.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    hodge.SetDualTypeToBarycentric()
    hodge.ComputeHarmonicBasisOn()
    out = run(hodge, torus)
    assert out.GetFieldData().GetArray("HarmonicBasisSize").GetValue(0) == 2
    h = vtk_to_numpy(out.GetFieldData().GetArray("HarmonicBasis0"))
    assert HARMONIC_RANGE[0] < h.min() and h.max() < HARMONIC_RANGE[1]
    assert np.abs(h).max() > 0.5 * HARMONIC_RANGE[1]
    edges = run(vtkdec.vtkDECEdgeMesh(), out)
    window = imagetest.render(edges, "HarmonicBasis0", association="cells", underlay=torus,
                           scalar_range=HARMONIC_RANGE,
                           title="DECHodgeDecomposition: HarmonicBasis0")
    compare(window, baseline_dir, temp_dir, "test_image_solvers_torus_harmonic")
