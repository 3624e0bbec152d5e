"""vtkdec.piece_operators: one rank's rows of the global operators, with global ids.

A piece is built here by hand as ParaView's engine gives one to a rank: the
triangles of one half of an icosphere (owned), the triangles that touch them
(one ghost layer, DUPLICATECELL), points in the order of their global ids (the
whole mesh's point ids), the points of no owned triangle flagged DUPLICATEPOINT.
On owned elements the piece's operators must be the whole mesh's, entry by
entry, once columns are read through the global ids.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkIdTypeArray


def _piece(points, triangles, owned):
    ghost_layer = np.isin(triangles, np.unique(triangles[owned])).any(axis=1) & ~owned
    keep = owned | ghost_layer
    used = np.unique(triangles[keep])  # sorted: the piece's points in global-id order
    local = np.searchsorted(used, triangles[keep])
    piece = meshes.from_arrays(points[used], local)
    ids = vtkIdTypeArray()
    ids.SetName("GlobalPointIds")
    for g in used:
        ids.InsertNextValue(int(g))
    piece.GetPointData().SetGlobalIds(ids)
    owned_points = np.isin(used, np.unique(triangles[owned]))
    point_flags = numpy_to_vtk(np.where(owned_points, 0, 1).astype(np.uint8), deep=True)
    point_flags.SetName("vtkGhostType")
    piece.GetPointData().AddArray(point_flags)
    cell_flags = numpy_to_vtk(np.where(owned[keep], 0, 1).astype(np.uint8), deep=True)
    cell_flags.SetName("vtkGhostType")
    piece.GetCellData().AddArray(cell_flags)
    return piece, np.flatnonzero(keep)


@pytest.mark.parametrize("dual_type", ["circumcentric", "barycentric"])
def test_owned_rows_are_the_whole_meshs_rows(dual_type):
    whole = meshes.icosphere(3)
    points, triangles = meshes.to_arrays(whole)
    owned = points[triangles].mean(axis=1)[:, 2] > 0.1
    piece, kept = _piece(points, triangles, owned)
    full = vtkdec.operators(whole, dual_type)
    p = vtkdec.piece_operators(piece, dual_type)
    g = p.vertex_ids
    assert p.owned_vertices.sum() == len(np.unique(triangles[owned]))
    assert p.owned_triangles.sum() == owned.sum()
    # Vertex rows: the Laplacian, the masses, star0.
    for name in ("laplacian", "mass", "mixed_mass", "star0"):
        mine = getattr(p.operators, name).tocsr()[np.flatnonzero(p.owned_vertices)].tocoo()
        theirs = getattr(full, name).tocsr()
        got = np.zeros((mine.shape[0], len(points)))
        got[mine.row, g[mine.col]] = mine.data
        expected = theirs[g[p.owned_vertices]].toarray()
        assert np.abs(got - expected).max() <= 1e-12 * np.abs(expected).max(), name
    # Edge rows: d0 and star1, each edge found by its global ids (oriented small -> large).
    full_edges = vtkdec.vtkDECComplex.GetSharedComplex(whole)
    table = vtkIdTypeArray()
    full_edges.GetEdges(table)
    full_table = np.array([table.GetTuple2(i) for i in range(table.GetNumberOfTuples())], np.int64)
    index = {tuple(e): i for i, e in enumerate(full_table)}
    rows = [index[tuple(e)] for e in p.edge_ids[p.owned_edges]]
    assert len(rows) == len(set(rows))
    d0 = p.operators.d0.tocsr()[np.flatnonzero(p.owned_edges)].tocoo()
    got = np.zeros((d0.shape[0], len(points)))
    got[d0.row, g[d0.col]] = d0.data
    assert np.array_equal(got, full.d0.tocsr()[rows].toarray())
    star1 = p.operators.star1.diagonal()[p.owned_edges]
    assert np.abs(star1 - full.star1.diagonal()[rows]).max() <= 1e-12 * np.abs(star1).max()
    # Triangle rows: d1 (columns: edges by their global ids) and star2.
    d1 = p.operators.d1.tocsr()[np.flatnonzero(p.owned_triangles)].tocoo()
    got = np.zeros((d1.shape[0], len(full_table)))
    got[d1.row, [index[tuple(e)] for e in p.edge_ids[d1.col]]] = d1.data
    owned_rows = kept[p.owned_triangles]
    assert np.array_equal(got, full.d1.tocsr()[owned_rows].toarray())
    assert np.array_equal(p.triangle_ids[p.owned_triangles], triangles[owned_rows])


def test_a_mesh_without_global_ids_is_not_a_piece():
    with pytest.raises(ValueError, match="global point ids"):
        vtkdec.piece_operators(meshes.icosphere(1))
