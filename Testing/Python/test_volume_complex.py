"""The volume complex of a grid of tetrahedra: tables, d, Hodge stars, bad input.

Every reference is computed here from the points and tetrahedra with numpy: the
face and edge tables by sorting, the boundary operators from their definition,
volumes and barycentric gradients from coordinates, the P1 finite-element
stiffness matrix assembled tetrahedron by tetrahedron. Nothing is copied from
the code under test.
"""
import itertools

import numpy as np
import pytest
import scipy.sparse as sp

import vtkdec
from vtkdec import meshes
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkCommonDataModel import vtkPolyData



def delaunay_grid(n=200, seed=3):
    """vtkDelaunay3D of random points in the unit cube: tetrahedra only."""
    rng = np.random.default_rng(seed)
    pts = vtkPoints()
    for p in rng.random((n, 3)):
        pts.InsertNextPoint(*p)
    poly = vtkPolyData()
    poly.SetPoints(pts)
    d = vtkDelaunay3D()
    d.SetInputData(poly)
    d.Update()
    points, tets = meshes.grid_to_arrays(d.GetOutput())
    return meshes.grid_from_arrays(points, positively_oriented(points, tets))


def positively_oriented(points, tets):
    p = points[tets]
    det = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))
    tets = tets.copy()
    tets[det < 0, 2], tets[det < 0, 3] = tets[det < 0, 3].copy(), tets[det < 0, 2].copy()
    return tets


GRIDS = {
    "box": lambda: meshes.tetrahedral_box(4),
    "jittered_box": lambda: meshes.tetrahedral_box(5, jitter=0.2, seed=1),
    "tunnel": lambda: meshes.tetrahedral_box_with_tunnel(6, jitter=0.2),
    "cavity": lambda: meshes.tetrahedral_box_with_cavity(6, jitter=0.2),
    "delaunay": delaunay_grid,
}


def reference_tables(tets):
    """Sorted unique triangles and edges, and the boundary matrices, from their definitions."""
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]],
                                    tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]]), axis=1)
    triangles = np.unique(faces, axis=0)
    edges = np.unique(np.sort(triangles[:, [[0, 1], [0, 2], [1, 2]]].reshape(-1, 2), axis=1),
                      axis=0)
    tri_index = {tuple(t): i for i, t in enumerate(triangles)}
    edge_index = {tuple(e): i for i, e in enumerate(edges)}
    # d2: [a,b,c,d] -> [b,c,d] - [a,c,d] + [a,b,d] - [a,b,c], each face compared with its
    # sorted (canonical) orientation through the parity of the sort.
    rows, cols, vals = [], [], []
    for t, tet in enumerate(tets):
        for k in range(4):
            face = [tet[i] for i in range(4) if i != k]
            order = np.argsort(face)
            parity = 1 if sum(1 for i, j in itertools.combinations(range(3), 2)
                              if face[i] > face[j]) % 2 == 0 else -1
            rows.append(t)
            cols.append(tri_index[tuple(np.array(face)[order])])
            vals.append((-1) ** k * parity)
    d2 = sp.csr_matrix((vals, (rows, cols)), shape=(len(tets), len(triangles)))
    rows, cols, vals = [], [], []
    for f, (i, j, k) in enumerate(triangles):
        # [i,j] + [j,k] - [i,k] for i < j < k
        for e, s in (((i, j), 1), ((j, k), 1), ((i, k), -1)):
            rows.append(f)
            cols.append(edge_index[e])
            vals.append(s)
    d1 = sp.csr_matrix((vals, (rows, cols)), shape=(len(triangles), len(edges)))
    return triangles, edges, d1, d2


def fe_matrices(points, tets):
    """P1 stiffness and the barycentric lumped mass, assembled here."""
    n = len(points)
    rows, cols, vals = [], [], []
    mass = np.zeros(n)
    for tet in tets:
        m = np.c_[np.ones(4), points[tet]]
        grads = np.linalg.inv(m)[1:, :]  # column a: grad of barycentric coordinate a
        volume = abs(np.linalg.det(m)) / 6.0
        k = volume * grads.T @ grads
        for a in range(4):
            mass[tet[a]] += volume / 4.0
            for b in range(4):
                rows.append(tet[a])
                cols.append(tet[b])
                vals.append(k[a, b])
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, n)), mass


def complex_of(grid):
    c = vtkdec.vtkDECComplex()
    assert c.Build(grid), c.GetErrorMessage()
    return c


@pytest.mark.parametrize("name", sorted(GRIDS))
def test_tables_and_boundary_operators_match_their_definitions(name):
    grid = GRIDS[name]()
    points, tets = meshes.grid_to_arrays(grid)
    triangles, edges, d1_ref, d2_ref = reference_tables(tets)
    c = complex_of(grid)
    assert c.GetDimension() == 3
    assert c.GetNumberOfTetrahedra() == len(tets)
    assert c.GetNumberOfTriangles() == len(triangles)
    assert c.GetNumberOfEdges() == len(edges)
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    from vtkmodules.util import numpy_support
    t_array = vtkIdTypeArray()
    c.GetTriangles(t_array)
    np.testing.assert_array_equal(numpy_support.vtk_to_numpy(t_array).reshape(-1, 3), triangles)
    assert c.NewTrianglesArray().GetName() == "DECTriangles"
    ops = vtkdec.operators(grid)
    d0_ref = sp.csr_matrix((np.r_[-np.ones(len(edges)), np.ones(len(edges))],
                            (np.r_[np.arange(len(edges)), np.arange(len(edges))],
                             np.r_[edges[:, 0], edges[:, 1]])), shape=(len(edges), len(points)))
    assert abs(ops.d0 - d0_ref).max() == 0
    assert abs(ops.d1 - d1_ref).max() == 0
    assert abs(ops.d2 - d2_ref).max() == 0
    # Exactly zero: integer matrices.
    assert abs(ops.d1 @ ops.d0).max() == 0
    assert abs(ops.d2 @ ops.d1).max() == 0
    # chi = V - E + F - T, and the boundary triangles are those of one tetrahedron.
    assert c.GetEulerCharacteristic() == len(points) - len(edges) + len(triangles) - len(tets)
    counts = np.asarray(abs(d2_ref).sum(axis=0)).ravel()
    assert c.GetNumberOfBoundaryTriangles() == int(np.sum(counts == 1))
    boundary_vertices = np.unique(triangles[counts == 1])
    for v in range(len(points)):
        assert c.IsBoundaryVertex(v) == (v in set(boundary_vertices.tolist()))
    assert c.GetNumberOfInvertedTetrahedra() == 0
    assert c.GetNumberOfOrientationConflictTriangles() == 0


@pytest.mark.parametrize("name", sorted(GRIDS))
def test_circumcentric_laplacian_is_minus_the_p1_stiffness_exactly(name):
    grid = GRIDS[name]()
    points, tets = meshes.grid_to_arrays(grid)
    stiffness, mass = fe_matrices(points, tets)
    ops = vtkdec.operators(grid, "circumcentric")
    scale = abs(stiffness).max()
    assert abs(ops.laplacian + stiffness).max() <= 1e-13 * scale
    assert abs(-ops.d0.T @ ops.star1 @ ops.d0 - ops.laplacian).max() <= 1e-13 * scale
    # Signed Voronoi volumes still add up to the volume; *3 = 1 / volume.
    volumes = np.abs(np.linalg.det(np.stack([points[tets[:, k]] - points[tets[:, 0]]
                                             for k in (1, 2, 3)], axis=1))) / 6.0
    assert ops.star0.diagonal().sum() == pytest.approx(volumes.sum(), rel=1e-13)
    np.testing.assert_allclose(1.0 / ops.star3.diagonal(), volumes, rtol=1e-13)
    bary = vtkdec.operators(grid, "barycentric")
    np.testing.assert_allclose(bary.star0.diagonal(), mass, rtol=1e-13)
    np.testing.assert_allclose(bary.mass.diagonal(), mass, rtol=1e-13)
    assert bary.star1.diagonal().min() > 0 and bary.star2.diagonal().min() > 0


def test_circumcentric_dual_edges_join_circumcenters():
    # On the regular Kuhn grid every interior triangle's dual edge joins the circumcenters of
    # its two tetrahedra: |*f| = distance between them (signed), so *2 area = that distance.
    grid = meshes.tetrahedral_box(3)
    points, tets = meshes.grid_to_arrays(grid)
    triangles, _, _, d2 = reference_tables(tets)
    ops = vtkdec.operators(grid, "circumcentric")

    def circumcenter(p):
        a = 2 * (p[1:] - p[0])
        b = np.sum(p[1:] ** 2 - p[0] ** 2, axis=1)
        return np.linalg.solve(a, b)

    centers = np.array([circumcenter(points[t]) for t in tets])
    areas = 0.5 * np.linalg.norm(np.cross(points[triangles[:, 1]] - points[triangles[:, 0]],
                                          points[triangles[:, 2]] - points[triangles[:, 0]]), axis=1)
    dual_length = ops.star2.diagonal() * areas
    d2c = d2.tocsc()
    for f in range(len(triangles)):
        at = d2c.indices[d2c.indptr[f]:d2c.indptr[f + 1]]
        if len(at) == 2:
            distance = np.linalg.norm(centers[at[0]] - centers[at[1]])
            assert abs(abs(dual_length[f]) - distance) <= 1e-12


def test_operators_are_scale_invariant():
    grid = meshes.tetrahedral_box(3, jitter=0.2)
    points, tets = meshes.grid_to_arrays(grid)
    base = vtkdec.operators(grid)
    for s in (1e-60, 1e60):
        scaled = vtkdec.operators(meshes.grid_from_arrays(points * s, tets))
        np.testing.assert_allclose(scaled.star1.diagonal(), base.star1.diagonal() * s, rtol=1e-12,
                                   atol=1e-13 * abs(base.star1.diagonal()).max() * s)
        np.testing.assert_allclose(scaled.star0.diagonal(), base.star0.diagonal() * s ** 3,
                                   rtol=1e-12)
        np.testing.assert_allclose(scaled.star2.diagonal(), base.star2.diagonal() / s, rtol=1e-12,
                                   atol=1e-13 * abs(base.star2.diagonal()).max() / s)


def cells_grid(points, cells, cell_type=VTK_TETRA):
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(*p)
    grid.SetPoints(pts)
    for cell in cells:
        grid.InsertNextCell(cell_type if len(cell) == 4 else VTK_HEXAHEDRON, len(cell), list(cell))
    return grid


CORNERS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1)]


@pytest.mark.parametrize("cells, fragment", [
    ([(0, 1, 2, 3), (0, 1, 5, 2, 3, 7, 4, 6)], "cell 1 is a vtkHexahedron"),
    ([(0, 1, 2, 3), (0, 1, 1, 4)], "tetrahedron 1 repeats point id 1"),
])
def test_bad_cells_are_refused_naming_the_first(cells, fragment):
    grid = cells_grid(CORNERS, cells)
    c = vtkdec.vtkDECComplex()
    assert not c.Build(grid)
    assert fragment in c.GetErrorMessage()
    with pytest.raises(ValueError, match=fragment):
        vtkdec.operators(grid)


def test_non_finite_point_is_refused():
    points = [list(p) for p in CORNERS[:4]]
    points[2][1] = float("nan")
    c = vtkdec.vtkDECComplex()
    assert not c.Build(cells_grid(points, [(0, 1, 2, 3)]))
    assert "point 2 has a non-finite coordinate" in c.GetErrorMessage()


def test_degenerate_and_inverted_tetrahedra_are_counted_and_named():
    flat = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1)]
    grid = cells_grid(flat, [(0, 1, 2, 4), (0, 1, 2, 3), (0, 2, 1, 4)])
    c = complex_of(grid)
    assert c.GetNumberOfDegenerateTetrahedra() == 1 and c.GetFirstDegenerateTetrahedron() == 1
    assert not c.IsMetricValid()
    assert c.GetNumberOfInvertedTetrahedra() == 1 and c.GetFirstInvertedTetrahedron() == 2
    with pytest.raises(ValueError, match="tetrahedron 1 has zero volume"):
        vtkdec.operators(grid)
    # d needs no metric: still exact.
    o = vtkdec.vtkDECComplex.D2
    assert c.GetOperatorRows(o) == 3


def test_non_manifold_and_orientation_conflicts_are_counted():
    # Three tetrahedra on one triangle (0, 1, 2): non-manifold; two with the same orientation
    # of (0,1,2) in their boundary: an orientation conflict.
    points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -1), (1, 1, 1)]
    grid = cells_grid(points, [(0, 1, 2, 3), (0, 2, 1, 4)])
    c = complex_of(grid)
    assert c.GetNumberOfNonManifoldTriangles() == 0
    assert c.GetNumberOfOrientationConflictTriangles() == 0
    conflicting = complex_of(cells_grid(points, [(0, 1, 2, 3), (0, 1, 2, 4)]))
    assert conflicting.GetNumberOfOrientationConflictTriangles() == 1
    three = complex_of(cells_grid(points, [(0, 1, 2, 3), (0, 2, 1, 4), (0, 1, 2, 5)]))
    assert three.GetNumberOfNonManifoldTriangles() == 1
    assert three.GetFirstNonManifoldTriangle() == 0  # (0, 1, 2) is the first triangle


def test_incentric_and_mixed_are_surface_only():
    grid = meshes.tetrahedral_box(2)
    with pytest.raises(ValueError, match="surfaces only"):
        vtkdec.operators(grid, "incentric")
    c = complex_of(grid)
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkTypeInt32Array
    o, cols, v = vtkTypeInt32Array(), vtkTypeInt32Array(), vtkDoubleArray()
    _, errors, _ = run_filter_like(lambda: c.GetOperatorCSR(vtkdec.vtkDECComplex.MixedMass, 0, o, cols, v), c)
    assert any("surfaces only" in e for e in errors)


def run_filter_like(call, obj=None):
    """Call `call` and collect the VTK errors it (or `obj`) reports."""
    from dectest import capture_vtk_messages
    with capture_vtk_messages(*([obj] if obj is not None else [])) as messages:
        result = call()
    return result, messages.errors, messages.warnings


def test_surface_complex_has_no_volume_operators():
    c = vtkdec.vtkDECComplex()
    assert c.Build(meshes.icosphere(1))
    assert c.GetDimension() == 2 and c.GetNumberOfTetrahedra() == 0
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkTypeInt32Array
    o, cols, v = vtkTypeInt32Array(), vtkTypeInt32Array(), vtkDoubleArray()
    ok, errors, _ = run_filter_like(lambda: c.GetOperatorCSR(vtkdec.vtkDECComplex.D2, 1, o, cols, v), c)
    assert not ok and any("volume" in e for e in errors)


def test_shared_complex_follows_edits():
    grid = meshes.tetrahedral_box(2)
    first = vtkdec.vtkDECComplex.GetSharedComplex(grid)
    assert vtkdec.vtkDECComplex.GetSharedComplex(grid) is first
    grid.GetPoints().SetPoint(0, -0.5, -0.5, -0.5)
    grid.Modified()
    again = vtkdec.vtkDECComplex.GetSharedComplex(grid)
    volumes = 1.0 / vtkdec.operators(grid).star3.diagonal()
    points, tets = meshes.grid_to_arrays(grid)
    ref = np.abs(np.linalg.det(np.stack([points[tets[:, k]] - points[tets[:, 0]]
                                         for k in (1, 2, 3)], axis=1))) / 6.0
    np.testing.assert_allclose(volumes, ref, rtol=1e-13)
    assert again is not None
