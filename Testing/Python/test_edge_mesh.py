"""vtkDECEdgeMesh: the edges as line cells carrying the per-edge field arrays.

References (edge table, circumcenters, barycenters, midpoints, normals) are
computed here with numpy from the points and triangles; the dual edges are
also compared with vtkDECDualMesh's OutputDualEdges, whose convention they
share.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

import dectest

BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC = 0, 1, 2
POINTS, FIELD = 0, 2


def edge_mesh(pd, dual=False, dual_type=None):
    f = vtkdec.vtkDECEdgeMesh()
    f.SetInputData(pd)
    f.SetIncludeDualEdges(dual)
    if dual_type is not None:
        f.SetDualType(dual_type)
    return dectest.run_filter(f)


def edge_table(T, nv):
    pairs = np.sort(np.concatenate([T[:, [1, 2]], T[:, [2, 0]], T[:, [0, 1]]]), axis=1)
    edges, inverse = np.unique(pairs, axis=0, return_inverse=True)
    return edges, inverse.reshape(3, -1).T  # tri_edges[t, k]: edge opposite corner k


def lines_of(pd):
    """Point-id lists of the line cells."""
    offsets = vtk_to_numpy(pd.GetLines().GetOffsetsArray())
    conn = vtk_to_numpy(pd.GetLines().GetConnectivityArray())
    return [conn[offsets[c]:offsets[c + 1]] for c in range(len(offsets) - 1)]


def with_z(pd):
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    pd.GetPointData().SetActiveScalars("z")
    return pd


def circumcenters(P, T):
    a, b, c = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    return a + (np.cross(n, ab) * (ac * ac).sum(1)[:, None]
                + np.cross(ac, n) * (ab * ab).sum(1)[:, None]) / (2 * (n * n).sum(1)[:, None])


def test_cell_e_is_edge_e_on_the_input_points():
    pd = with_z(meshes.icosphere(2))
    P, T = meshes.to_arrays(pd)
    edges, _ = edge_table(T, len(P))
    out, errors, warnings = edge_mesh(pd)
    assert not errors and not warnings
    assert out.GetNumberOfPolys() == 0 and out.GetNumberOfLines() == len(edges)
    assert out.GetPoints() is pd.GetPoints()  # shallow: the same vtkPoints
    np.testing.assert_array_equal(np.array(lines_of(out)), edges)
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPointData().GetArray("z")), P[:, 2])
    np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray("EdgeKind")), 0)
    np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray("EdgeId")),
                                  np.arange(len(edges)))
    np.testing.assert_array_equal(vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")), edges)


def test_every_per_edge_field_array_becomes_cell_data():
    pd = with_z(meshes.torus(n_major=24, n_minor=12))
    P, T = meshes.to_arrays(pd)
    edges, _ = edge_table(T, len(P))
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(pd)
    d.SetInputArrayToProcess(0, 0, 0, POINTS, "z")
    d.SetOutputArrayName("dz")
    topo = vtkdec.vtkDECTopology()
    topo.SetInputConnection(d.GetOutputPort())
    f = vtkdec.vtkDECEdgeMesh()
    f.SetInputConnection(topo.GetOutputPort())
    out, errors, warnings = dectest.run_filter(f)
    assert not errors and not warnings
    cd = out.GetCellData()
    dz = vtk_to_numpy(cd.GetArray("dz"))
    np.testing.assert_allclose(dz, P[edges[:, 1], 2] - P[edges[:, 0], 2], atol=1e-15)
    info = cd.GetArray("dz").GetInformation()
    assert info.Get(vtkdec.vtkDECComplex.FORM_DEGREE()) == 1
    assert info.Get(vtkdec.vtkDECComplex.FORM_IS_DUAL()) == 0
    fd = topo.GetOutput().GetFieldData()
    per_edge = [fd.GetArrayName(i) for i in range(fd.GetNumberOfArrays())
                if fd.GetAbstractArray(i).GetNumberOfTuples() == len(edges)
                and fd.GetArrayName(i) != "DECEdges"]
    assert {"dz", "CotanWeight", "CotanWeightSign", "EdgeIsLocallyDelaunay", "EdgeIsBoundary",
            "EdgeIsNonManifold", "EdgeIsOrientationConflict"} <= set(per_edge)
    for name in per_edge:
        source = fd.GetArray(name)
        np.testing.assert_array_equal(vtk_to_numpy(cd.GetArray(name)), vtk_to_numpy(source))
        assert cd.GetArray(name).GetDataType() == source.GetDataType()
    assert cd.GetArray("DECEdges") is None
    assert cd.GetAbstractArray("Summary") is None and cd.GetArray("Genus") is None
    # field data is passed, so the summary is still there
    assert out.GetFieldData().GetAbstractArray("Summary") is not None


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC])
@pytest.mark.parametrize("build", [lambda: meshes.icosphere(2), lambda: meshes.hemisphere(2)],
                         ids=["sphere", "hemisphere"])
def test_dual_edges_are_those_of_the_dual_mesh(build, dual_type):
    pd = with_z(build())
    P, T = meshes.to_arrays(pd)
    nv, nf = len(P), len(T)
    edges, _ = edge_table(T, nv)
    ne = len(edges)
    out, errors, _ = edge_mesh(pd, dual=True, dual_type=dual_type)
    assert not errors
    assert out.GetNumberOfLines() == 2 * ne
    Q = vtk_to_numpy(out.GetPoints().GetData())
    assert len(Q) == nv + nf + ne
    np.testing.assert_array_equal(Q[:nv], P)
    np.testing.assert_allclose(Q[nv + nf:], 0.5 * (P[edges[:, 0]] + P[edges[:, 1]]), atol=1e-15)
    if dual_type == CIRCUMCENTRIC:
        np.testing.assert_allclose(Q[nv:nv + nf], circumcenters(P, T), atol=1e-12)
    elif dual_type == BARYCENTRIC:
        np.testing.assert_allclose(Q[nv:nv + nf], P[T].mean(axis=1), atol=1e-15)
    # the same polylines as vtkDECDualMesh's dual edges
    dm = vtkdec.vtkDECDualMesh()
    dm.SetInputData(pd)
    dm.SetDualType(dual_type)
    dm.SetOutputDualEdges(True)
    dual, _, _ = dectest.run_filter(dm)
    R = vtk_to_numpy(dual.GetPoints().GetData())
    mine, theirs = lines_of(out)[ne:], lines_of(dual)
    assert len(mine) == len(theirs) == ne
    for a, b in zip(mine, theirs):
        np.testing.assert_array_equal(Q[a], R[b])
    kind = vtk_to_numpy(out.GetCellData().GetArray("EdgeKind"))
    np.testing.assert_array_equal(kind, np.repeat([0, 1], ne))
    np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray("EdgeId")),
                                  np.tile(np.arange(ne), 2))
    # point data of the appended points: mean of the corners / end points
    z = vtk_to_numpy(out.GetPointData().GetArray("z"))
    np.testing.assert_allclose(z[:nv], P[:, 2])
    np.testing.assert_allclose(z[nv:nv + nf], P[T, 2].mean(axis=1), atol=1e-15)
    np.testing.assert_allclose(z[nv + nf:], P[edges, 2].mean(axis=1), atol=1e-15)


def test_dual_edge_is_the_edge_turned_by_plus_90_degrees():
    pd = meshes.icosphere(2)
    P, T = meshes.to_arrays(pd)
    edges, _ = edge_table(T, len(P))
    ne = len(edges)
    out, _, _ = edge_mesh(pd, dual=True, dual_type=BARYCENTRIC)
    Q = vtk_to_numpy(out.GetPoints().GetData())
    for e, ids in enumerate(lines_of(out)[ne:]):
        assert len(ids) == 3 and ids[1] == len(P) + len(T) + e
        i, j = edges[e]
        normal = 0.5 * (P[i] + P[j])  # outward on the unit sphere
        turned = np.cross(normal, P[j] - P[i])
        assert np.dot(Q[ids[2]] - Q[ids[0]], turned) > 0


def test_per_edge_arrays_are_repeated_on_the_dual_copy():
    pd = meshes.hemisphere(2)
    topo = vtkdec.vtkDECTopology()
    topo.SetInputData(pd)
    topo.Update()
    out, errors, _ = edge_mesh(topo.GetOutput(), dual=True)
    assert not errors
    weight = vtk_to_numpy(topo.GetOutput().GetFieldData().GetArray("CotanWeight"))
    np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray("CotanWeight")),
                                  np.tile(weight, 2))
    # boundary dual edges are one half: 2 points; interior ones 3
    boundary = vtk_to_numpy(topo.GetOutput().GetFieldData().GetArray("EdgeIsBoundary"))
    sizes = np.array([len(ids) for ids in lines_of(out)[len(weight):]])
    np.testing.assert_array_equal(sizes, np.where(boundary == 1, 2, 3))


def test_a_non_manifold_edge_adds_one_dual_segment_per_further_triangle():
    P = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], float)
    T = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    pd = meshes.from_arrays(P, T)
    edges, _ = edge_table(T, len(P))
    ne = len(edges)
    topo = vtkdec.vtkDECTopology()
    topo.SetInputData(pd)
    topo.Update()
    out, errors, _ = edge_mesh(topo.GetOutput(), dual=True, dual_type=BARYCENTRIC)
    assert not errors
    assert out.GetNumberOfLines() == 2 * ne + 1
    edge_id = vtk_to_numpy(out.GetCellData().GetArray("EdgeId"))
    spine = edges.tolist().index([0, 1])
    assert edge_id[-1] == spine
    assert vtk_to_numpy(out.GetCellData().GetArray("EdgeKind"))[-1] == 1
    nm = vtk_to_numpy(out.GetCellData().GetArray("EdgeIsNonManifold"))
    assert nm[-1] == 1 and nm[spine] == 1 and nm[ne + spine] == 1
    Q = vtk_to_numpy(out.GetPoints().GetData())
    last = lines_of(out)[-1]
    assert len(last) == 2
    # the midpoint of the spine and the barycenter of one of its triangles
    ends = sorted(map(tuple, Q[last]))
    centres = [tuple(c) for c in P[T].mean(axis=1)]
    assert tuple(0.5 * (P[0] + P[1])) in ends
    assert any(np.allclose(end, c) for end in ends for c in centres)
    # same geometry as the dual mesh, extra segment included
    dm = vtkdec.vtkDECDualMesh()
    dm.SetInputData(pd)
    dm.SetDualTypeToBarycentric()
    dm.SetOutputDualEdges(True)
    dual, _, _ = dectest.run_filter(dm)
    R = vtk_to_numpy(dual.GetPoints().GetData())
    for a, b in zip(lines_of(out)[ne:], lines_of(dual)):
        np.testing.assert_array_equal(Q[a], R[b])


def test_zero_area_triangles_only_matter_for_circumcentric_dual_edges():
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 1, 0]],
                            [[0, 1, 3], [1, 2, 3], [0, 2, 1]])
    out, errors, _ = edge_mesh(pd)
    assert not errors and out.GetNumberOfLines() == 6
    out, errors, _ = edge_mesh(pd, dual=True, dual_type=BARYCENTRIC)
    assert not errors and out.GetNumberOfLines() == 12
    out, errors, _ = edge_mesh(pd, dual=True, dual_type=CIRCUMCENTRIC)
    assert errors and "zero area" in errors[0]


def test_no_triangles_gives_an_empty_output_and_a_warning():
    pd = vtkPolyData()
    points = vtkPoints()
    points.InsertNextPoint(0, 0, 0)
    pd.SetPoints(points)
    out, errors, warnings = edge_mesh(pd)
    assert not errors and warnings
    assert out.GetNumberOfCells() == 0
