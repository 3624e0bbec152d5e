"""Gauss-Bonnet and the metric hold on degenerate and extreme input (issue 7, item 6).

A mesh scaled by s must give the same angles and angle defects, dual areas
times s^2, a Laplacian times s^-2 and curvatures times s^-1, at any scale where
those results are representable (here 1e-80 and 1e80, where squares of
coordinates still fit in a double but fourth powers do not). References: the
unit-scale run of the same mesh and 2*pi*chi computed in the test from counts.
A triangle with two coincident corners (distinct ids) has the angles of a
needle's limit, pi/2, pi/2 and 0, so the defect stays exact.
"""

import math

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

SCALES = [2.0 ** -266, 1e-80, 1e-40, 1e40, 1e80, 2.0 ** 266]


def scaled(polydata, s):
    points, triangles = meshes.to_arrays(polydata)
    return meshes.from_arrays(points * s, triangles)


def with_z(polydata):
    z = numpy_to_vtk(vtk_to_numpy(polydata.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    polydata.GetPointData().AddArray(z)
    return polydata


def point_array(algorithm, name):
    output, errors, warnings = dectest.run_filter(algorithm)
    assert not errors, errors
    return vtk_to_numpy(output.GetPointData().GetArray(name)).astype(float), warnings


def euler_characteristic(triangles, n_points):
    used = np.unique(triangles)
    edges = {tuple(sorted(e)) for t in triangles.tolist()
             for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
    return len(used) - len(edges) + len(triangles)


def angle_defect(mesh):
    f = vtkdec.vtkDECAngleDefect()
    f.SetInputData(mesh)
    values, warnings = point_array(f, "AngleDefect")
    return values, f.GetOutput(), warnings


@pytest.mark.parametrize("s", SCALES)
def test_angle_defect_is_scale_free_and_gauss_bonnet_exact(s):
    unit, unit_output, _ = angle_defect(meshes.icosphere(3))
    defect, output, warnings = angle_defect(scaled(meshes.icosphere(3), s))
    assert not warnings, warnings
    np.testing.assert_allclose(defect, unit, rtol=0, atol=1e-13)
    assert defect.sum() == pytest.approx(4 * math.pi, abs=1e-11)
    total = output.GetFieldData().GetArray("TotalAngleDefect").GetValue(0)
    assert total == pytest.approx(4 * math.pi, abs=1e-11)
    gauss = vtk_to_numpy(output.GetPointData().GetArray("GaussianCurvature"))
    unit_gauss = vtk_to_numpy(unit_output.GetPointData().GetArray("GaussianCurvature"))
    np.testing.assert_allclose(gauss * s * s, unit_gauss, rtol=1e-12)
    assert np.median(unit_gauss) == pytest.approx(1.0, rel=0.01)  # unit sphere


@pytest.mark.parametrize("s", SCALES)
@pytest.mark.parametrize("dual", ["Barycentric", "Circumcentric", "Incentric"])
def test_dual_areas_scale_as_the_square(s, dual):
    def areas(mesh):
        f = vtkdec.vtkDECDualMesh()
        f.SetInputData(mesh)
        getattr(f, "SetDualTypeTo" + dual)()
        output, errors, _ = dectest.run_filter(f)
        assert not errors, errors
        return vtk_to_numpy(output.GetCellData().GetArray("DualArea")).astype(float)

    unit = areas(meshes.icosphere(2))
    big = areas(scaled(meshes.icosphere(2), s))
    np.testing.assert_allclose(big / (s * s), unit, rtol=1e-12)


@pytest.mark.parametrize("s", SCALES)
def test_laplacian_scales_as_inverse_square(s):
    def laplacian(mesh):
        f = vtkdec.vtkDECLaplacian()
        f.SetInputData(with_z(mesh))
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
        values, warnings = point_array(f, "Laplacian")
        assert not warnings, warnings
        return values

    unit = laplacian(meshes.icosphere(3))
    big = laplacian(scaled(meshes.icosphere(3), s))
    assert np.all(np.isfinite(big))
    # u = z scales as s, the operator as s^-2: Laplacian(s z) * s = Laplacian(z).
    np.testing.assert_allclose(big * s, unit, rtol=1e-10, atol=1e-12)
    assert np.abs(unit).max() > 0.5


@pytest.mark.parametrize("s", [1e-80, 1e80])
def test_mean_curvature_scales_as_inverse_length(s):
    def mean_curvature(mesh):
        f = vtkdec.vtkDECCurvature()
        f.SetInputData(mesh)
        values, _ = point_array(f, "MeanCurvature")
        return values

    unit = mean_curvature(meshes.icosphere(3))
    big = mean_curvature(scaled(meshes.icosphere(3), s))
    np.testing.assert_allclose(big * s, unit, rtol=1e-10)
    np.testing.assert_allclose(unit, 1.0, rtol=0.02)


@pytest.mark.parametrize("s", [1e-80, 1e80])
def test_gradient_is_scale_consistent(s):
    def gradient(mesh):
        f = vtkdec.vtkDECGradient()
        f.SetInputData(with_z(mesh))
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
        output, errors, _ = dectest.run_filter(f)
        assert not errors, errors
        cd = output.GetCellData()
        name = next(cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())
                    if cd.GetArray(i).GetNumberOfComponents() == 3)
        return vtk_to_numpy(cd.GetArray(name)).astype(float)

    unit = gradient(meshes.icosphere(2))
    big = gradient(scaled(meshes.icosphere(2), s))
    # grad of z (which scales as s) with lengths scaled by s: dimensionless, unchanged.
    np.testing.assert_allclose(big, unit, rtol=1e-10, atol=1e-13)


def coincident_corner_mesh():
    """A unit square as two triangles plus a triangle on edge (1, 2) whose
    third corner, point 4, is a distinct id at point 2's position."""
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [1, 1, 0]], float)
    triangles = np.array([[0, 1, 2], [0, 2, 3], [1, 4, 2]])
    return points, triangles


def test_coincident_corners_keep_gauss_bonnet_exact():
    points, triangles = coincident_corner_mesh()
    mesh = meshes.from_arrays(points, triangles)
    defect, output, warnings = angle_defect(mesh)
    chi = euler_characteristic(triangles, len(points))
    assert defect.sum() == pytest.approx(2 * math.pi * chi, abs=1e-12)
    assert output.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == chi
    # The warning about the zero-area triangle says the defect is exact: it is.
    assert any("zero area" in w for w in warnings), warnings


def test_coincident_corners_get_the_needle_limit_angles():
    # The same split as the limit of an isosceles needle whose apex angle -> 0:
    # the two base angles tend to pi/2. Compare with such a needle, computed here.
    points, triangles = coincident_corner_mesh()
    defect, _, _ = angle_defect(meshes.from_arrays(points, triangles))
    needle = points.copy()
    needle[4] = [1 - 1e-9, 1, 0]  # point 4 moved off point 2, perpendicular to edge (1, 2)
    defect_needle, _, _ = angle_defect(meshes.from_arrays(needle, triangles))
    np.testing.assert_allclose(defect, defect_needle, atol=1e-6)


def test_all_three_corners_coincident_split_evenly():
    points = np.array([[0, 0, 0], [0, 0, 0], [0, 0, 0]], float)
    defect, _, _ = angle_defect(meshes.from_arrays(points, np.array([[0, 1, 2]])))
    # One triangle, chi = 1: each corner pi/3, boundary vertices: pi - pi/3.
    np.testing.assert_allclose(defect, 2 * math.pi / 3, atol=1e-14)
    assert defect.sum() == pytest.approx(2 * math.pi, abs=1e-13)


@pytest.mark.parametrize("s", [1e-80, 1e80])
def test_poisson_solution_scales_as_the_square(s):
    # Closed torus: the gauge (mass-weighted mean zero) must not overflow at
    # 1e80, where m_v u_v ~ s^4 is not representable but u ~ s^2 is.
    def solve(mesh):
        f = vtkdec.vtkDECPoissonSolve()
        f.SetInputData(with_z(mesh))
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
        f.SetBoundaryConditionToNeumann()
        output, errors, _ = dectest.run_filter(f)
        assert not errors, errors
        name = f.GetOutputArrayName() if hasattr(f, "GetOutputArrayName") else "Solution"
        return vtk_to_numpy(output.GetPointData().GetArray(name)).astype(float)

    # f = z scales as s, so u (Laplacian(u) = f) scales as s^3.
    unit = solve(meshes.torus(n_major=24, n_minor=12))
    big = solve(scaled(meshes.torus(n_major=24, n_minor=12), s))
    np.testing.assert_allclose(big / s ** 3, unit, rtol=1e-9, atol=1e-12 * np.abs(unit).max())


@pytest.mark.parametrize("s", [1e-80, 1e80])
def test_hodge_decomposition_parts_scale_with_the_form(s):
    def parts(mesh):
        d = vtkdec.vtkDECDeRham()
        d.SetInputData(mesh)
        d.SetExpression("iHat + 2*jHat - kHat")  # constant field: the 1-form scales as s
        h = vtkdec.vtkDECHodgeDecomposition()
        h.SetInputConnection(d.GetOutputPort())
        h.SetInputArrayToProcess(0, 0, 0, 2, "DeRham")
        output, errors, _ = dectest.run_filter(h)
        assert not errors, errors
        fd = output.GetFieldData()
        return {k: vtk_to_numpy(fd.GetArray(k)).astype(float) for k in ("Exact", "Coexact", "Harmonic")}

    unit = parts(meshes.torus(n_major=24, n_minor=12))
    big = parts(scaled(meshes.torus(n_major=24, n_minor=12), s))
    for key in unit:
        np.testing.assert_allclose(big[key] / s, unit[key], rtol=1e-8,
                                   atol=1e-10 * np.abs(unit["Exact"]).max())
