"""Every filter on the third-party meshes of ../shared/data/meshes.

Each file is read (OBJ on its ``v`` indices, polygons fan-triangulated), then
Triangulate + Clean (exact point merging) as a user would in ParaView. The
expected Euler characteristics and boundary loops are those of SOURCES.md
(for tref.off, the figures it gives after merging coincident points).
Skipped when the folder is absent; under CI (CI=true) that is a failure.
"""
import os

import numpy as np
import pytest
import scipy.sparse as sp

import vtkdec
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter

import dectest

# file: (chi, boundary loops), from SOURCES.md.
EXPECTED = {
    "double-torus-3-holes.off": (-5, 3),
    "tref.off": (0, 2),
    "nefertiti-face.off": (1, 1),
    "eight.off": (-2, 0),
    "sphere.obj": (2, 0),
    "hand_lowres.obj": (1, 1),
    "torus.obj": (0, 0),
    "spot.obj": (2, 0),
    "fertility.off": (-6, 0),
    "makehuman-base-hm08.obj": (280, 28),
    "sword-quad-dominant.obj": (2, 0),
    "polygon_mesh.off": (-23, 14),
    "stanford-bunny.obj": (-3, 5),
    "nefertiti.obj": (2, 0),
    "koala.obj": (2, 0),
}


def prepared(path):
    triangulate = vtkTriangleFilter()
    triangulate.SetInputData(dectest.read_mesh(path))
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangulate.GetOutputPort())
    clean.PointMergingOn()
    clean.SetTolerance(0.0)
    clean.Update()
    pd = clean.GetOutput()
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    return pd


@pytest.fixture(params=sorted(EXPECTED))
def mesh(request, shared_meshes_dir):
    path = dectest.shared_mesh_path(request.param)
    return request.param, prepared(path)


def test_topology_and_gauss_bonnet_match_sources(mesh):
    name, pd = mesh
    out, errors, _ = dectest.run_filter(_filter("vtkDECAngleDefect", pd))
    assert not errors, errors
    chi, loops = EXPECTED[name]
    assert out.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == chi
    assert out.GetFieldData().GetArray("BoundaryLoops").GetValue(0) == loops
    total = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()
    assert abs(total - 2 * np.pi * chi) < 1e-9


def test_d1_d0_vanishes(mesh):
    _, pd = mesh
    ops = vtkdec.operators(pd)
    product = sp.csr_matrix(ops.d1 @ ops.d0)
    product.eliminate_zeros()
    assert product.nnz == 0


def _filter(name, pd):
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    if name not in ("vtkDECAngleDefect", "vtkDECDualMesh"):
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
    return f


@pytest.mark.parametrize("name", ["vtkDECDualMesh", "vtkDECExteriorDerivative",
                                  "vtkDECHodgeStar", "vtkDECLaplacian", "vtkDECHeatSolve"])
def test_every_filter_runs_and_gives_finite_values(mesh, name):
    mesh_name, pd = mesh
    out, errors, _ = dectest.run_filter(_filter(name, pd))
    assert not errors, (mesh_name, errors)
    for data in (out.GetPointData(), out.GetCellData(), out.GetFieldData()):
        for i in range(data.GetNumberOfArrays()):
            array = data.GetArray(i)
            if array is not None:
                assert np.all(np.isfinite(vtk_to_numpy(array))), (mesh_name, array.GetName())


def test_heat_conserves_total_heat(mesh):
    _, pd = mesh
    f = _filter("vtkDECHeatSolve", pd)
    f.SetTime(1e-3 * _squared_size(pd))
    out, errors, _ = dectest.run_filter(f)
    assert not errors
    mass = vtkdec.operators(pd).mixed_mass.diagonal()
    z = vtk_to_numpy(pd.GetPointData().GetArray("z")) + 1.0
    u = vtk_to_numpy(out.GetPointData().GetArray("Heat")) + 1.0  # linear: shift commutes
    assert abs(np.sum(mass * u) - np.sum(mass * z)) <= 1e-10 * np.sum(mass * z)


def _squared_size(pd):
    b = pd.GetBounds()
    return (b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2


def test_curvature_clamps_h2_below_k_without_a_warning(mesh):
    """H^2 < K is routine discretization noise on real meshes: counted, not warned."""
    _, pd = mesh
    curvature = vtkdec.vtkDECCurvature()
    curvature.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(curvature)
    assert not errors, errors
    assert not any("H^2 < K" in w for w in warnings), warnings
    assert out.GetFieldData().GetArray("NumberOfClampedVertices") is not None


def test_an_obj_file_read_by_vtk_is_named_an_unwelded_soup(shared_meshes_dir):
    """VTK's OBJ reader gives every face corner its own point (spot.obj: 17,568 points for
    5,856 triangles): curvature refuses it naming DEC Prepare Mesh; the angle defect warns;
    after DEC Prepare Mesh chi is 2 again."""
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    reader = vtkOBJReader()
    reader.SetFileName(dectest.shared_mesh_path("spot.obj"))
    reader.Update()
    soup = reader.GetOutput()
    assert soup.GetNumberOfPoints() == 3 * soup.GetNumberOfPolys()
    curvature = vtkdec.vtkDECCurvature()
    curvature.SetInputData(soup)
    out, errors, _ = dectest.run_filter(curvature)
    assert errors and "not welded" in errors[0] and "DEC Prepare Mesh" in errors[0], errors
    assert out.GetNumberOfPoints() == 0
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(soup)
    _, errors, warnings = dectest.run_filter(defect)
    assert not errors and any("not welded" in w for w in warnings), warnings
    prepare = vtkdec.vtkDECPrepareMesh()
    prepare.SetInputData(soup)
    defect.SetInputConnection(prepare.GetOutputPort())
    out, errors, warnings = dectest.run_filter(defect)
    assert not any("welded" in m for m in errors + warnings), errors + warnings
    assert out.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 2


def test_default_dual_mesh_has_positive_areas(mesh):
    """The default (barycentric) dual cells never fold: every DualArea > 0 and they sum
    to the surface area; the circumcentric one is signed on these meshes' obtuse triangles."""
    _, pd = mesh
    dual = vtkdec.vtkDECDualMesh()
    dual.SetInputData(pd)
    out, errors, _ = dectest.run_filter(dual)
    assert not errors, errors
    area = vtk_to_numpy(out.GetCellData().GetArray("DualArea"))
    assert area.min() > 0
    total = vtkdec.operators(pd, "barycentric").star2.diagonal()
    np.testing.assert_allclose(area.sum(), np.sum(1.0 / total), rtol=1e-9)
