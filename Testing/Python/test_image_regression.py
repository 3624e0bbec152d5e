"""Image regression tests: one offscreen render per filter against a baseline PNG.

Each test runs a filter on a bundled mesh (Data/*.vtp), renders its output
with ``imagetest.render`` (fixed colour map, camera and window size, no
multisampling) and compares the window with
``Testing/Data/Baseline/<test name>.png`` using ``imagetest.compare_image``
(vtkImageDifference's thresholded error, threshold
``imagetest.DEFAULT_THRESHOLD``). The last tests check that the
comparison does fail for a wrong image, and what happens without a baseline.

A failing test writes the current image and the amplified difference to
``<build>/Testing/Temporary/``. To accept a new image, copy it into
Testing/Data/Baseline/ (look at it first). Missing baselines are written
instead of failing when VTKDEC_UPDATE_BASELINES=1.

The tests need an OpenGL context: CTest runs them under ``xvfb-run -a``; by
hand: ``xvfb-run -a /usr/bin/python3 -m pytest Testing/Python/test_image_regression.py``.
"""

import os

import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import dectest
import imagetest
import vtkdec

POINTS = 0  # SetInputArrayToProcess association: point data

# Fixed colour ranges where the scale is known (u = z on the unit sphere:
# Laplacian -2 z; heat from an indicator: [0, 1]), so that a wrong scale shows
# as wrong colours rather than only as different scalar bar labels.
LAPLACIAN_RANGE = (-2.0, 2.0)


@pytest.fixture(scope="module")
def read(source_dir):
    """Read Data/<name>.vtp and add the point array z (the z coordinate)."""
    def reader(name):
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(source_dir, "Data", name + ".vtp"))
        r.Update()
        pd = r.GetOutput()
        z = vtk_to_numpy(pd.GetPoints().GetData())[:, 2].astype(float)
        add_point_array(pd, "z", z)
        return pd
    return reader


def add_point_array(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    return array


def run(algorithm, pd, assoc=None, name=None):
    algorithm.SetInputData(pd)
    if name is not None:
        algorithm.SetInputArrayToProcess(0, 0, 0, assoc, name)
    out, errors, warnings = dectest.run_filter(algorithm)
    assert not errors, errors
    assert not warnings, warnings
    return out


def check(window, baseline_dir, temp_dir, name, **kwargs):
    """Compare ``window`` with Baseline/<name>.png, free the window, return the error."""
    try:
        error = imagetest.compare_image(window, os.path.join(baseline_dir, name + ".png"),
                                     temp_dir=temp_dir, **kwargs)
    finally:
        window.Finalize()
    print("%s: image error %g" % (name, error))
    return error


def laplacian_of_z(read):
    return run(vtkdec.vtkDECLaplacian(), read("sphere_ico3"), POINTS, "z")


# ---------------------------------------------------------------------------
# One image per filter
# ---------------------------------------------------------------------------

def test_dual_mesh_over_primal(read, baseline_dir, temp_dir):
    """Circumcentric dual cells of the hemisphere coloured by DualArea (the
    boundary cells are the open half cells), primal triangles in white on top."""
    primal = read("hemisphere")
    circumcentric = vtkdec.vtkDECDualMesh()
    circumcentric.SetDualTypeToCircumcentric()
    dual = run(circumcentric, primal)
    window = imagetest.render(dual, "DualArea", association="cells", overlay=primal,
                           overlay_color=(1.0, 1.0, 1.0), edges=True,
                           title="vtkDECDualMesh: DualArea")
    check(window, baseline_dir, temp_dir, "test_dual_mesh_over_primal")


def test_exterior_derivative_on_dual_edges(read, baseline_dir, temp_dir):
    """d z, a primal 1-form (field data, E tuples), drawn on the dual edges
    (vtkDECDualMesh OutputDualEdges) over the grey primal surface."""
    primal = read("sphere_ico3")
    dz = run(vtkdec.vtkDECExteriorDerivative(), primal, POINTS, "z")
    edges_filter = vtkdec.vtkDECDualMesh()
    edges_filter.SetDualTypeToCircumcentric()
    edges_filter.OutputDualEdgesOn()
    dual_edges = run(edges_filter, dz)
    assert dual_edges.GetNumberOfLines() == primal.GetNumberOfPolys() * 3 // 2
    window = imagetest.render(dual_edges, "ExteriorDerivative", association="cells",
                           underlay=primal, title="vtkDECExteriorDerivative: d z")
    check(window, baseline_dir, temp_dir, "test_exterior_derivative_on_dual_edges")


def test_hodge_star(read, baseline_dir, temp_dir):
    """*0 z = dual area * z, a dual 2-form stored on the vertices."""
    out = run(vtkdec.vtkDECHodgeStar(), read("sphere_ico3"), POINTS, "z")
    window = imagetest.render(out, "HodgeStar", edges=True, title="vtkDECHodgeStar: *0 z")
    check(window, baseline_dir, temp_dir, "test_hodge_star")


def test_laplacian(read, baseline_dir, temp_dir):
    """Laplacian of z on the unit sphere, about -2 z."""
    out = laplacian_of_z(read)
    window = imagetest.render(out, "Laplacian", scalar_range=LAPLACIAN_RANGE,
                           title="vtkDECLaplacian: Laplacian of z")
    check(window, baseline_dir, temp_dir, "test_laplacian")


def test_heat_solve(read, baseline_dir, temp_dir):
    """Heat flow on the sphere from the indicator of the cap z > 0.8 to t = 0.05."""
    pd = read("sphere_ico3")
    z = vtk_to_numpy(pd.GetPointData().GetArray("z"))
    add_point_array(pd, "cap", (z > 0.8).astype(float))
    heat = vtkdec.vtkDECHeatSolve()
    heat.SetTimeScaleToAbsolute()
    heat.SetTime(0.05)
    heat.SetNumberOfSteps(10)
    out = run(heat, pd, POINTS, "cap")
    window = imagetest.render(out, "Heat", scalar_range=(0.0, 1.0),
                           title="vtkDECHeatSolve: cap, t = 0.05")
    check(window, baseline_dir, temp_dir, "test_heat_solve")


def test_angle_defect_torus(read, baseline_dir, temp_dir):
    """Angle defect on the torus: positive outside, negative inside, sum 0."""
    out = run(vtkdec.vtkDECAngleDefect(), read("torus"))
    defect = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect"))
    assert defect.min() < 0.0 < defect.max()
    window = imagetest.render(out, "AngleDefect", title="vtkDECAngleDefect: torus")
    check(window, baseline_dir, temp_dir, "test_angle_defect_torus")


# ---------------------------------------------------------------------------
# The comparison itself
# ---------------------------------------------------------------------------

def test_identical_render_has_zero_error(read, baseline_dir, tmp_path):
    """Two renders of the same data in one process give the same pixels."""
    out = laplacian_of_z(read)
    first = imagetest.render(out, "Laplacian", scalar_range=LAPLACIAN_RANGE,
                          title="vtkDECLaplacian: Laplacian of z")
    reference = str(tmp_path / "reference.png")
    imagetest.write_png(first, reference)
    first.Finalize()
    second = imagetest.render(out, "Laplacian", scalar_range=LAPLACIAN_RANGE,
                           title="vtkDECLaplacian: Laplacian of z")
    assert check(second, str(tmp_path), str(tmp_path), "reference") == 0.0


def test_perturbed_laplacian_fails_comparison(read, baseline_dir, tmp_path):
    """The Laplacian image with the values on the x > 0 half scaled by 1.5
    (same colour range, values beyond it clamped) must not match the
    test_laplacian baseline."""
    baseline = os.path.join(baseline_dir, "test_laplacian.png")
    assert os.path.isfile(baseline), "missing baseline " + baseline
    out = laplacian_of_z(read)
    values = vtk_to_numpy(out.GetPointData().GetArray("Laplacian")).astype(float)
    x = vtk_to_numpy(out.GetPoints().GetData())[:, 0]
    values[x > 0.0] *= 1.5
    perturbed = type(out)()
    perturbed.DeepCopy(out)
    perturbed.GetPointData().RemoveArray("Laplacian")
    add_point_array(perturbed, "Laplacian", values)
    window = imagetest.render(perturbed, "Laplacian", scalar_range=LAPLACIAN_RANGE,
                           title="vtkDECLaplacian: Laplacian of z")
    with pytest.raises(AssertionError) as failure:
        check(window, baseline_dir, str(tmp_path), "test_laplacian", update=False)
    message = str(failure.value)
    print(message)
    assert "thresholded error" in message
    error = float(message.split("thresholded error ")[1].split()[0])
    assert error > 10 * imagetest.DEFAULT_THRESHOLD
    assert os.path.isfile(str(tmp_path / "test_laplacian.png"))
    assert os.path.isfile(str(tmp_path / "test_laplacian.diff.png"))


def test_missing_baseline_fails_unless_updating(read, tmp_path):
    """Without a baseline: AssertionError naming the written image, or, with
    update, the baseline is written and the comparison passes."""
    out = laplacian_of_z(read)
    baseline = str(tmp_path / "baselines" / "missing.png")
    window = imagetest.render(out, "Laplacian")
    try:
        with pytest.raises(AssertionError, match="missing baseline"):
            imagetest.compare_image(window, baseline, temp_dir=str(tmp_path / "tmp"), update=False)
        assert os.path.isfile(str(tmp_path / "tmp" / "missing.png"))
        assert not os.path.exists(baseline)
        with pytest.warns(UserWarning, match="did not exist"):
            assert imagetest.compare_image(window, baseline, update=True) == 0.0
        assert os.path.isfile(baseline)
        assert imagetest.compare_image(window, baseline, update=False) == 0.0
    finally:
        window.Finalize()
