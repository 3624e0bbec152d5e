"""vtkDECAngleDefect: Gauss-Bonnet, boundary, curvature of the sphere, topology counts."""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy

import dectest

CHI = {"icosphere": 2, "torus": 0, "hemisphere": 1, "disk": 1, "obtuse_grid": 1}
LOOPS = {"icosphere": 0, "torus": 0, "hemisphere": 1, "disk": 1, "obtuse_grid": 1}


def defect(pd, dual_type=None):
    f = vtkdec.vtkDECAngleDefect()
    f.SetInputData(pd)
    if dual_type is not None:
        f.SetDualType(dual_type)
    return dectest.run_filter(f)


def field(out, name):
    return out.GetFieldData().GetArray(name).GetValue(0)


def angle_sums(points, triangles):
    sums = np.zeros(len(points))
    for k in range(3):
        u = points[triangles[:, (k + 1) % 3]] - points[triangles[:, k]]
        w = points[triangles[:, (k + 2) % 3]] - points[triangles[:, k]]
        angle = np.arctan2(np.linalg.norm(np.cross(u, w), axis=1), np.einsum("ij,ij->i", u, w))
        np.add.at(sums, triangles[:, k], angle)
    return sums


@pytest.mark.parametrize("mesh", sorted(CHI))
def test_gauss_bonnet_holds_to_1e_9(mesh):
    pd = getattr(meshes, mesh)()
    out, errors, warnings = defect(pd)
    assert not errors and not warnings
    total = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()
    assert abs(total - 2 * np.pi * CHI[mesh]) < 1e-9
    assert field(out, "EulerCharacteristic") == CHI[mesh]
    assert field(out, "BoundaryLoops") == LOOPS[mesh]
    assert abs(field(out, "TotalAngleDefect") - 2 * np.pi * CHI[mesh]) < 1e-9


@pytest.mark.parametrize("mesh", ["hemisphere", "obtuse_grid"])
def test_defect_is_pi_minus_angles_on_the_boundary(mesh):
    pd = getattr(meshes, mesh)()
    points, triangles = meshes.to_arrays(pd)
    out, _, _ = defect(pd)
    boundary = vtk_to_numpy(out.GetPointData().GetArray("IsBoundary")).astype(bool)
    values = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect"))
    sums = angle_sums(points, triangles)
    assert boundary.any() and (~boundary).any()
    np.testing.assert_allclose(values[boundary], np.pi - sums[boundary], atol=1e-12)
    np.testing.assert_allclose(values[~boundary], 2 * np.pi - sums[~boundary], atol=1e-12)


def test_gaussian_curvature_of_the_unit_sphere_is_one():
    for level, tol in ((3, 0.02), (5, 0.002)):
        pd = meshes.icosphere(level)
        out, _, _ = defect(pd, dual_type=1)
        k = vtk_to_numpy(out.GetPointData().GetArray("GaussianCurvature"))
        assert np.abs(k - 1).max() < tol
    # Radius 2: K = 1/4 (curvature has units 1/length^2).
    out, _, _ = defect(meshes.icosphere(4, radius=2.0))
    k = vtk_to_numpy(out.GetPointData().GetArray("GaussianCurvature"))
    assert abs(np.median(k) - 0.25) < 0.01


@pytest.mark.parametrize("scale", [1e-8, 1e8])
def test_angle_defect_is_scale_invariant(scale):
    pd = meshes.torus()
    points, triangles = meshes.to_arrays(pd)
    base = vtk_to_numpy(defect(pd)[0].GetPointData().GetArray("AngleDefect"))
    scaled, _, _ = defect(meshes.from_arrays(points * scale, triangles))
    np.testing.assert_allclose(
        vtk_to_numpy(scaled.GetPointData().GetArray("AngleDefect")), base, atol=1e-12)


def test_gauss_bonnet_with_a_non_manifold_edge():
    # Three triangles on the edge (0, 1): a "book" with three pages.
    points = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], float)
    triangles = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    out, errors, warnings = defect(meshes.from_arrays(points, triangles))
    assert not errors
    assert any("more than two triangles" in w for w in warnings)
    chi = 5 - 7 + 3
    assert field(out, "EulerCharacteristic") == chi
    total = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()
    assert abs(total - 2 * np.pi * chi) < 1e-12


def test_gauss_bonnet_with_a_bow_tie_vertex():
    # Two triangles sharing only vertex 0.
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]], float)
    triangles = np.array([[0, 1, 2], [0, 3, 4]])
    out, errors, _ = defect(meshes.from_arrays(points, triangles))
    assert not errors
    total = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()
    assert abs(total - 2 * np.pi * 1) < 1e-12  # chi = 5 - 6 + 2
    assert field(out, "BoundaryLoops") == 1  # one boundary graph through the bow tie


def test_isolated_points_get_zero_and_a_warning():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], float)
    pd = meshes.from_arrays(points, np.array([[0, 1, 2]]))
    out, errors, warnings = defect(pd)
    assert not errors and any("used by no triangle" in w for w in warnings)
    values = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect"))
    assert values[3] == 0
    assert field(out, "EulerCharacteristic") == 1
    assert abs(values.sum() - 2 * np.pi) < 1e-12


def test_output_arrays_are_marked_and_active():
    out, _, _ = defect(meshes.icosphere(1))
    pdata = out.GetPointData()
    assert vtkdec.form_info(pdata.GetArray("AngleDefect")) == (2, True)
    assert vtkdec.form_info(pdata.GetArray("GaussianCurvature")) == (0, False)
    assert pdata.GetScalars().GetName() == "AngleDefect"
