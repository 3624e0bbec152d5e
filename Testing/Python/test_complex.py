"""vtkDECComplex: the shared complex cache never serves stale geometry.

(The identities of its operators are in test_complex_identities.py, its
solvers in Testing/Cxx.)

Every modification a VTK user can announce (the data set's Modified(), the
points', their data array's, the cells') must invalidate the cached complex,
while a pipeline of shallow copies keeps sharing one complex. References are
computed in the test from the coordinates (vtkMassProperties for the area,
numpy for edge counts), never from the code under test.
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkMassProperties

import dectest


def dual_area_total(polydata):
    dual = vtkdec.vtkDECDualMesh()
    dual.SetInputData(polydata)
    dual.SetDualTypeToBarycentric()
    output, errors, _ = dectest.run_filter(dual)
    assert not errors
    return vtk_to_numpy(output.GetCellData().GetArray("DualArea")).sum()


def surface_area(polydata):
    mass = vtkMassProperties()
    mass.SetInputData(polydata)
    mass.Update()
    return mass.GetSurfaceArea()


def test_cache_sees_points_scaled_in_place_with_set_point():
    sphere = meshes.icosphere(2)
    before = dual_area_total(sphere)
    assert before == pytest.approx(surface_area(sphere), rel=1e-12)
    points = sphere.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x, y, z = points.GetPoint(i)
        points.SetPoint(i, 2 * x, 2 * y, 2 * z)
    sphere.Modified()  # the data set's Modified(): the points' MTime is unchanged
    after = dual_area_total(sphere)
    assert after == pytest.approx(surface_area(sphere), rel=1e-12)
    assert after / before == pytest.approx(4.0, rel=1e-12)


def test_cache_sees_coordinates_written_through_numpy():
    sphere = meshes.icosphere(2)
    before = dual_area_total(sphere)
    xyz = vtk_to_numpy(sphere.GetPoints().GetData())  # a view, written in place
    xyz *= 3.0
    sphere.GetPoints().GetData().Modified()
    after = dual_area_total(sphere)
    assert after / before == pytest.approx(9.0, rel=1e-12)
    assert after == pytest.approx(surface_area(sphere), rel=1e-12)


def edge_count(triangles):
    return len({tuple(sorted(e)) for t in triangles
                for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))})


def test_cache_sees_connectivity_edited_in_place():
    # Two separate triangles; then the second is glued to the first's edge.
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [3, 0, 0], [2, 1, 0]], float)
    mesh = meshes.from_arrays(points, np.array([[0, 1, 2], [3, 4, 5]]))
    assert vtkdec.vtkDECComplex.GetSharedComplex(mesh).GetNumberOfEdges() == 6
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    triangles[1] = [2, 1, 3]  # in place, through the numpy view
    mesh.Modified()
    complex_ = vtkdec.vtkDECComplex.GetSharedComplex(mesh)
    assert complex_.GetNumberOfEdges() == edge_count(triangles) == 5
    assert complex_.GetNumberOfBoundaryEdges() == 4


def test_cache_is_shared_down_a_pipeline_of_shallow_copies():
    sphere = meshes.icosphere(2)
    first = vtkdec.vtkDECAngleDefect()
    first.SetInputData(sphere)
    second = vtkdec.vtkDECDualMesh()
    second.SetInputConnection(first.GetOutputPort())
    second.Update()
    upstream = vtkdec.vtkDECComplex.GetSharedComplex(sphere)
    downstream = vtkdec.vtkDECComplex.GetSharedComplex(first.GetOutput())
    assert upstream is not None and upstream == downstream
    # Re-requesting an unchanged mesh returns the same object, not a rebuild.
    assert vtkdec.vtkDECComplex.GetSharedComplex(sphere) == upstream


def test_cache_sees_points_replaced_by_a_new_array():
    sphere = meshes.icosphere(2)
    before = dual_area_total(sphere)
    xyz = vtk_to_numpy(sphere.GetPoints().GetData()).copy() * 0.5
    from vtkmodules.util.numpy_support import numpy_to_vtk
    sphere.GetPoints().SetData(numpy_to_vtk(xyz, deep=1))
    after = dual_area_total(sphere)
    assert after / before == pytest.approx(0.25, rel=1e-12)


def test_solver_factorization_follows_edited_points():
    """A cached factorization keyed on the complex must not survive an edit."""
    sphere = meshes.icosphere(3)
    xyz = vtk_to_numpy(sphere.GetPoints().GetData())
    from vtkmodules.util.numpy_support import numpy_to_vtk
    z = numpy_to_vtk(xyz[:, 2].copy(), deep=1)
    z.SetName("z")
    sphere.GetPointData().AddArray(z)
    laplacian = vtkdec.vtkDECLaplacian()
    laplacian.SetInputData(sphere)
    laplacian.SetInputArrayToProcess(0, 0, 0, 0, "z")
    laplacian.Update()
    lz1 = vtk_to_numpy(laplacian.GetOutput().GetPointData().GetArray("Laplacian")).copy()
    xyz *= 2.0  # in place; z (a copy) keeps its values
    sphere.Modified()
    laplacian.Update()
    lz2 = vtk_to_numpy(laplacian.GetOutput().GetPointData().GetArray("Laplacian")).copy()
    # The Laplacian scales as s^-2 with the coordinates.
    np.testing.assert_allclose(lz2, lz1 / 4.0, rtol=1e-10, atol=1e-12)
