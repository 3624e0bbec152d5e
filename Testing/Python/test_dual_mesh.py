"""Tests for vtkDECDualMesh, the dual complex as polydata.

Run with ``/usr/bin/python3 -m pytest Testing/Python/test_dual_mesh.py``
(conftest.py finds ``build/python``, or ``$VTKDEC_BUILD_DIR/python``).

Every reference is computed here from the point coordinates and the triangle
list with numpy (edge table, areas, centers, cotangents), never taken from the
filter or the core.
"""

import dectest
import numpy as np
import pytest

from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlaneSource

from vtkdec import meshes
from vtkdec import vtkDECComplex, vtkDECDualMesh

BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC = 0, 1, 2
DUAL_TYPES = [BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC]
DUAL_NAMES = {BARYCENTRIC: "barycentric", CIRCUMCENTRIC: "circumcentric",
              INCENTRIC: "incentric"}

MESHES = {
    "sphere": lambda: meshes.icosphere(2),
    "torus": lambda: meshes.torus(n_major=24, n_minor=12),
    "hemisphere": lambda: meshes.hemisphere(3),
    "disk": lambda: meshes.disk(n_rings=5),
}


# ---------------------------------------------------------------------------
# Independent references
# ---------------------------------------------------------------------------

def edge_table(tris):
    """Undirected edges (i < j), sorted lexicographically, and for each
    triangle the ids of its edges (v0,v1), (v1,v2), (v2,v0)."""
    pairs = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    pairs = np.sort(pairs, axis=1)
    edges, inverse = np.unique(pairs, axis=0, return_inverse=True)
    tri_edges = inverse.reshape(3, -1).T
    return edges, tri_edges


def edge_triangles(tri_edges, n_edges):
    """List of incident triangles per edge."""
    result = [[] for _ in range(n_edges)]
    for t, row in enumerate(tri_edges):
        for e in row:
            result[e].append(t)
    return result


def vertex_triangles(tris, n_points):
    result = [[] for _ in range(n_points)]
    for t, row in enumerate(tris):
        for v in row:
            result[v].append(t)
    return result


def triangle_areas(P, T):
    return 0.5 * np.linalg.norm(
        np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1)


def barycenters(P, T):
    return P[T].mean(axis=1)


def circumcenters(P, T):
    """Barycentric-coordinate formula a^2 (b^2 + c^2 - a^2), ..."""
    A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    a2 = np.sum((B - C) ** 2, axis=1)
    b2 = np.sum((C - A) ** 2, axis=1)
    c2 = np.sum((A - B) ** 2, axis=1)
    w = np.stack([a2 * (b2 + c2 - a2), b2 * (c2 + a2 - b2),
                  c2 * (a2 + b2 - c2)], axis=1)
    w /= w.sum(axis=1)[:, None]
    return w[:, :1] * A + w[:, 1:2] * B + w[:, 2:] * C


def cot_at(P, T, k):
    """Cotangent of the angle at corner k, from arccos of the edge vectors."""
    o = P[T[:, k]]
    u = P[T[:, (k + 1) % 3]] - o
    w = P[T[:, (k + 2) % 3]] - o
    cos = np.sum(u * w, axis=1) / (np.linalg.norm(u, axis=1)
                                   * np.linalg.norm(w, axis=1))
    return 1.0 / np.tan(np.arccos(cos))


def voronoi_areas(P, T):
    """Signed Voronoi area: per triangle (|va|^2 cot(b) + |vb|^2 cot(a)) / 8."""
    areas = np.zeros(len(P))
    cots = [cot_at(P, T, k) for k in range(3)]
    for k in range(3):
        k1, k2 = (k + 1) % 3, (k + 2) % 3
        la2 = np.sum((P[T[:, k1]] - P[T[:, k]]) ** 2, axis=1)
        lb2 = np.sum((P[T[:, k2]] - P[T[:, k]]) ** 2, axis=1)
        np.add.at(areas, T[:, k], (la2 * cots[k2] + lb2 * cots[k1]) / 8.0)
    return areas


def boundary_vertices(T, n_points):
    edges, tri_edges = edge_table(T)
    counts = np.bincount(tri_edges.ravel(), minlength=len(edges))
    flags = np.zeros(n_points, dtype=bool)
    flags[edges[counts == 1].ravel()] = True
    return flags


def shoelace(xy):
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


# ---------------------------------------------------------------------------
# Filter helpers
# ---------------------------------------------------------------------------

def run(mesh, dual_type=CIRCUMCENTRIC, edges=False):
    """Run the filter; returns (output, messages, pipeline status). Every VTK
    error and warning of the update is captured (dectest), none is printed."""
    vtkDECComplex.ClearCache()
    f = vtkDECDualMesh()
    f.SetInputData(mesh)
    f.SetDualType(dual_type)
    f.SetOutputDualEdges(edges)
    with dectest.capture_vtk_messages(f) as messages:
        status = f.GetExecutive().Update()
    return f.GetOutput(), messages, status


def cells(cell_array):
    offsets = numpy_support.vtk_to_numpy(cell_array.GetOffsetsArray())
    conn = numpy_support.vtk_to_numpy(cell_array.GetConnectivityArray())
    return [conn[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]


def points_of(pd):
    return numpy_support.vtk_to_numpy(pd.GetPoints().GetData()).astype(float)


def cell_array(pd, name):
    array = pd.GetCellData().GetArray(name)
    assert array is not None, "missing cell array %s" % name
    return numpy_support.vtk_to_numpy(array).astype(float)


def add_array(attributes, name, values):
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, float),
                                       deep=True)
    array.SetName(name)
    attributes.AddArray(array)
    return array


def tol(P):
    return 1e-12 * max(1.0, np.abs(P).max())


# ---------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------

def test_defaults_and_dual_type_clamping():
    f = vtkDECDualMesh()
    assert f.GetDualType() == BARYCENTRIC  # positive areas, no folded cells on any mesh
    assert not f.GetOutputDualEdges()
    f.SetDualTypeToIncentric()
    assert f.GetDualType() == INCENTRIC
    f.SetDualType(9)
    assert f.GetDualType() == INCENTRIC
    f.SetDualTypeToBarycentric()
    assert f.GetDualType() == BARYCENTRIC
    assert "DualType" in str(f)


@pytest.mark.parametrize("dual_type", DUAL_TYPES, ids=DUAL_NAMES.get)
@pytest.mark.parametrize("name", sorted(MESHES))
def test_one_dual_cell_per_primal_vertex_made_of_its_star(name, dual_type):
    mesh = MESHES[name]()
    P, T = meshes.to_arrays(mesh)
    E, tri_edges = edge_table(T)
    F = len(T)
    out, messages, status = run(mesh, dual_type)
    assert status == 1 and not messages.errors and not messages.warnings
    assert out.GetNumberOfCells() == len(P)
    assert out.GetNumberOfPolys() == len(P)
    boundary = boundary_vertices(T, len(P))
    assert out.GetNumberOfPoints() == F + len(E) + boundary.sum()
    vt = vertex_triangles(T, len(P))
    polys = cells(out.GetPolys())
    for v, poly in enumerate(polys):
        centers = sorted(i for i in poly if i < F)
        mids = sorted(i - F for i in poly if F <= i < F + len(E))
        copies = [i for i in poly if i >= F + len(E)]
        assert centers == sorted(vt[v])
        incident = np.flatnonzero((E[:, 0] == v) | (E[:, 1] == v))
        assert mids == sorted(incident)
        assert len(copies) == (1 if boundary[v] else 0)
        assert len(poly) == 2 * len(vt[v]) + (2 if boundary[v] else 0)


@pytest.mark.parametrize("dual_type", DUAL_TYPES, ids=DUAL_NAMES.get)
def test_output_points_are_centers_then_edge_midpoints(dual_type):
    mesh = meshes.hemisphere(2)
    P, T = meshes.to_arrays(mesh)
    E, _ = edge_table(T)
    out, _, _ = run(mesh, dual_type)
    Q = points_of(out)
    F = len(T)
    np.testing.assert_allclose(Q[F:F + len(E)], 0.5 * (P[E[:, 0]] + P[E[:, 1]]),
                               atol=1e-14)
    C = Q[:F]
    A, B, D = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    normal = np.cross(B - A, D - A)
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    # Every dual vertex lies in its triangle's plane.
    np.testing.assert_allclose(np.sum((C - A) * normal, axis=1), 0, atol=1e-12)
    if dual_type == BARYCENTRIC:
        np.testing.assert_allclose(C, barycenters(P, T), atol=1e-14)
    elif dual_type == CIRCUMCENTRIC:
        ra, rb, rd = (np.linalg.norm(C - X, axis=1) for X in (A, B, D))
        np.testing.assert_allclose(ra, rb, rtol=1e-10)
        np.testing.assert_allclose(ra, rd, rtol=1e-10)
        np.testing.assert_allclose(C, circumcenters(P, T), atol=1e-12)
    else:
        def line_distance(X, Y):
            d = Y - X
            return (np.linalg.norm(np.cross(C - X, d), axis=1)
                    / np.linalg.norm(d, axis=1))
        r0, r1, r2 = line_distance(B, D), line_distance(D, A), line_distance(A, B)
        np.testing.assert_allclose(r0, r1, rtol=1e-10)
        np.testing.assert_allclose(r0, r2, rtol=1e-10)
        # Inside the triangle: positive barycentric coordinates.
        for X, Y in ((A, B), (B, D), (D, A)):
            assert np.all(np.sum(np.cross(Y - X, C - X) * normal, axis=1) > 0)


@pytest.mark.parametrize("name", ["disk", "obtuse_grid"])
def test_circumcentric_dual_cell_shoelace_area_is_signed_voronoi_area(name):
    mesh = meshes.disk(n_rings=6) if name == "disk" else meshes.obtuse_grid(8)
    P, T = meshes.to_arrays(mesh)
    assert np.allclose(P[:, 2], 0.0)
    out, _, status = run(mesh, CIRCUMCENTRIC)
    assert status == 1
    Q = points_of(out)
    area = cell_array(out, "DualArea")
    reference = voronoi_areas(P, T)
    polys = cells(out.GetPolys())
    shoelaces = np.array([shoelace(Q[poly, :2]) for poly in polys])
    boundary = boundary_vertices(T, len(P))
    # Interior vertices first (closed polygons), then all including boundary ones.
    np.testing.assert_allclose(shoelaces[~boundary], reference[~boundary],
                               rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(shoelaces, reference, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(area, reference, rtol=1e-10, atol=1e-14)
    if name == "obtuse_grid":
        # Meaningful only if obtuse triangles move circumcenters outside:
        # the signed Voronoi area then differs from the positive barycentric one.
        assert np.min([cot_at(P, T, k).min() for k in range(3)]) < -0.5
        barycentric = np.zeros(len(P))
        np.add.at(barycentric, T.ravel(), np.repeat(triangle_areas(P, T) / 3, 3))
        assert np.max(np.abs(reference - barycentric)) > 1e-3


@pytest.mark.parametrize("dual_type", DUAL_TYPES, ids=DUAL_NAMES.get)
@pytest.mark.parametrize("name", sorted(MESHES) + ["obtuse_grid"])
def test_dual_areas_sum_to_the_surface_area(name, dual_type):
    mesh = meshes.obtuse_grid(8) if name == "obtuse_grid" else MESHES[name]()
    P, T = meshes.to_arrays(mesh)
    out, _, _ = run(mesh, dual_type)
    area = cell_array(out, "DualArea")
    areas = triangle_areas(P, T)
    np.testing.assert_allclose(area.sum(), areas.sum(), rtol=1e-12)
    if dual_type == BARYCENTRIC:
        expected = np.zeros(len(P))
        np.add.at(expected, T.ravel(), np.repeat(areas / 3.0, 3))
        np.testing.assert_allclose(area, expected, rtol=1e-12)
    info = out.GetCellData().GetArray("DualArea").GetInformation()
    assert info.Get(vtkDECComplex.FORM_DEGREE()) == 2
    assert info.Get(vtkDECComplex.FORM_IS_DUAL()) == 1


@pytest.mark.parametrize("dual_type", DUAL_TYPES, ids=DUAL_NAMES.get)
@pytest.mark.parametrize("name", ["disk", "hemisphere"])
def test_boundary_cells_contain_the_primal_vertex(name, dual_type):
    mesh = MESHES[name]()
    P, T = meshes.to_arrays(mesh)
    E, tri_edges = edge_table(T)
    F = len(T)
    counts = np.bincount(tri_edges.ravel(), minlength=len(E))
    out, _, _ = run(mesh, dual_type)
    Q = points_of(out)
    boundary = boundary_vertices(T, len(P))
    assert boundary.sum() > 0
    for v, poly in enumerate(cells(out.GetPolys())):
        if not boundary[v]:
            assert np.all(poly < F + len(E))
            continue
        # v, midpoint of a boundary edge, ..., midpoint of the other one.
        assert poly[0] >= F + len(E)
        np.testing.assert_array_equal(Q[poly[0]], P[v])
        for end in (poly[1], poly[-1]):
            e = end - F
            assert 0 <= e < len(E) and counts[e] == 1 and v in E[e]


def test_point_data_becomes_cell_data_and_triangle_data_becomes_point_data():
    mesh = meshes.hemisphere(2)
    P, T = meshes.to_arrays(mesh)
    E, tri_edges = edge_table(T)
    F = len(T)
    # A vertex cell first, so triangle t is cell 1 + t of the input.
    verts = vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(0)
    mesh.SetVerts(verts)
    u = P[:, 0] + 2 * P[:, 1] + 3 * P[:, 2]
    add_array(mesh.GetPointData(), "u", u)
    mesh.GetPointData().SetActiveScalars("u")
    rng = np.random.default_rng(3)
    f = np.concatenate([[[1e6, 1e6]], rng.normal(size=(F, 2))])
    add_array(mesh.GetCellData(), "f", f)
    w = rng.normal(size=len(E))
    add_array(mesh.GetFieldData(), "w", w)

    out, messages, status = run(mesh, BARYCENTRIC)
    assert status == 1 and not messages.errors
    # Point data -> cell data, one to one; the active scalars follow.
    np.testing.assert_array_equal(cell_array(out, "u"), u)
    assert out.GetCellData().GetScalars().GetName() == "u"
    assert out.GetCellData().GetArray("DualArea") is not None
    # Triangle data -> point data.
    g = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("f"))
    assert g.shape == (out.GetNumberOfPoints(), 2)
    tri_f = f[1:]
    np.testing.assert_array_equal(g[:F], tri_f)
    et = edge_triangles(tri_edges, len(E))
    np.testing.assert_allclose(
        g[F:F + len(E)], [tri_f[ts].mean(axis=0) for ts in et], atol=1e-14)
    vt = vertex_triangles(T, len(P))
    boundary = np.flatnonzero(boundary_vertices(T, len(P)))
    np.testing.assert_allclose(
        g[F + len(E):], [tri_f[vt[v]].mean(axis=0) for v in boundary],
        atol=1e-14)
    # Field data passes through.
    np.testing.assert_array_equal(
        numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("w")), w)


def test_dual_area_is_active_cell_scalars_without_input_scalars():
    out, _, _ = run(meshes.disk(n_rings=3), BARYCENTRIC)
    assert out.GetCellData().GetScalars().GetName() == "DualArea"


@pytest.mark.parametrize("dual_type", DUAL_TYPES, ids=DUAL_NAMES.get)
def test_dual_polygons_are_counter_clockwise_on_the_flat_disk(dual_type):
    mesh = meshes.disk(n_rings=6)
    P, T = meshes.to_arrays(mesh)
    out, _, _ = run(mesh, dual_type)
    Q = points_of(out)
    polys = cells(out.GetPolys())
    signed = np.array([shoelace(Q[poly, :2]) for poly in polys])
    assert np.all(signed > 0)
    # Flat mesh: the polygon's area is DualArea for every dual type.
    np.testing.assert_allclose(cell_array(out, "DualArea"), signed, rtol=1e-10)
    if dual_type == BARYCENTRIC:
        expected = np.zeros(len(P))
        np.add.at(expected, T.ravel(), np.repeat(triangle_areas(P, T) / 3, 3))
        np.testing.assert_allclose(signed, expected, rtol=1e-10)


def test_inconsistent_orientation_still_gives_whole_dual_cells():
    mesh = meshes.disk(n_rings=5)
    P, T = meshes.to_arrays(mesh)
    flipped = T.copy()
    flipped[::3] = flipped[::3, ::-1]
    out, messages, status = run(meshes.from_arrays(P, flipped), BARYCENTRIC)
    # The mesh policy reports the inconsistent orientation; the cells are still whole.
    assert status == 1
    assert [w for w in messages.warnings if "not consistently oriented" in w] == messages.warnings
    assert len(messages.warnings) == 1
    Q = points_of(out)
    F = len(T)
    vt = vertex_triangles(T, len(P))
    expected = np.zeros(len(P))
    np.add.at(expected, T.ravel(), np.repeat(triangle_areas(P, T) / 3, 3))
    for v, poly in enumerate(cells(out.GetPolys())):
        assert sorted(i for i in poly if i < F) == sorted(vt[v])
        # A simple polygon, one orientation or the other.
        assert abs(shoelace(Q[poly, :2])) == pytest.approx(expected[v],
                                                           rel=1e-10)


def polyline_length(X):
    return np.sum(np.linalg.norm(np.diff(X, axis=0), axis=1))


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, INCENTRIC],
                         ids=DUAL_NAMES.get)
def test_dual_edges_are_center_midpoint_center_polylines(dual_type):
    mesh = meshes.hemisphere(2)
    P, T = meshes.to_arrays(mesh)
    E, tri_edges = edge_table(T)
    F = len(T)
    rng = np.random.default_rng(5)
    w = rng.normal(size=(len(E), 3))
    add_array(mesh.GetFieldData(), "w", w)
    out, messages, status = run(mesh, dual_type, edges=True)
    assert status == 1 and not messages.errors
    assert out.GetNumberOfPolys() == 0
    assert out.GetNumberOfLines() == len(E)
    Q = points_of(out)
    assert len(Q) == F + len(E)
    mids = 0.5 * (P[E[:, 0]] + P[E[:, 1]])
    if dual_type == BARYCENTRIC:
        centers = barycenters(P, T)
    else:
        centers = Q[:F]  # checked against the incenter definition elsewhere
    et = edge_triangles(tri_edges, len(E))
    lengths = np.zeros(len(E))
    for e, line in enumerate(cells(out.GetLines())):
        assert len(line) == len(et[e]) + 1
        assert F + e in line
        np.testing.assert_allclose(Q[F + e], mids[e], atol=1e-14)
        assert sorted(i for i in line if i < F) == sorted(et[e])
        lengths[e] = polyline_length(Q[line])
        expected = sum(np.linalg.norm(centers[t] - mids[e]) for t in et[e])
        assert lengths[e] == pytest.approx(expected, rel=1e-12)
    np.testing.assert_allclose(cell_array(out, "DualLength"), lengths,
                               rtol=1e-12)
    info = out.GetCellData().GetArray("DualLength").GetInformation()
    assert info.Get(vtkDECComplex.FORM_DEGREE()) == 1
    assert info.Get(vtkDECComplex.FORM_IS_DUAL()) == 1
    # The E-tuple field array becomes cell data of the lines.
    np.testing.assert_array_equal(
        numpy_support.vtk_to_numpy(out.GetCellData().GetArray("w")), w)
    assert out.GetCellData().GetArray("DECEdges") is None
    np.testing.assert_array_equal(
        numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")), E)


def test_circumcentric_dual_length_is_signed():
    mesh = meshes.obtuse_grid(6)
    P, T = meshes.to_arrays(mesh)
    E, tri_edges = edge_table(T)
    out, _, _ = run(mesh, CIRCUMCENTRIC, edges=True)
    length = cell_array(out, "DualLength")
    # |*e| = |e| (cot a + cot b) / 2 from the angles opposite each edge.
    expected = np.zeros(len(E))
    lengths = np.linalg.norm(P[E[:, 0]] - P[E[:, 1]], axis=1)
    for c in range(3):
        # tri_edges[:, c] is edge (v_c, v_{c+1}); the opposite corner is c + 2.
        cots = cot_at(P, T, (c + 2) % 3)
        np.add.at(expected, tri_edges[:, c], 0.5 * lengths[tri_edges[:, c]] * cots)
    np.testing.assert_allclose(length, expected, rtol=1e-10, atol=1e-14)
    assert length.min() < 0


def test_dual_edges_turn_primal_edges_counter_clockwise_on_the_disk():
    mesh = meshes.disk(n_rings=4)
    P, T = meshes.to_arrays(mesh)
    E, _ = edge_table(T)
    out, _, _ = run(mesh, BARYCENTRIC, edges=True)
    Q = points_of(out)
    for e, line in enumerate(cells(out.GetLines())):
        d = P[E[e, 1]] - P[E[e, 0]]
        rotated = np.array([-d[1], d[0], 0.0])  # z x d
        assert np.dot(Q[line[-1]] - Q[line[0]], rotated) > 0


def test_non_manifold_edge_gets_extra_dual_lines_after_the_edges():
    # Three triangles on the edge (0, 1) (a "book" of three pages).
    P = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0],
                  [0.5, 0, 1]], float)
    T = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    mesh = meshes.from_arrays(P, T)
    E, tri_edges = edge_table(T)
    w = np.arange(1.0, len(E) + 1)
    add_array(mesh.GetFieldData(), "w", w)
    out, messages, status = run(mesh, BARYCENTRIC, edges=True)
    assert status == 1
    lines = cells(out.GetLines())
    assert len(lines) == len(E) + 1
    F = len(T)
    e01 = int(np.flatnonzero((E[:, 0] == 0) & (E[:, 1] == 1))[0])
    covered = set(i for i in lines[e01] if i < F) | set(
        i for i in lines[-1] if i < F)
    assert len(lines[e01]) == 3 and len(lines[-1]) == 2
    assert F + e01 in lines[-1]
    assert covered == {0, 1, 2}
    cw = cell_array(out, "w")
    np.testing.assert_array_equal(cw[:len(E)], w)
    assert cw[-1] == 0
    # Dual cells: vertices 0 and 1 are non-manifold (a warning, one fan).
    out, messages, status = run(mesh, BARYCENTRIC)
    assert status == 1 and out.GetNumberOfCells() == len(P)
    assert any("non-manifold" in m for m in messages.warnings)


def test_bow_tie_vertex_warns_and_keeps_one_fan():
    P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]],
                 float)
    T = np.array([[0, 1, 2], [0, 3, 4]])
    out, messages, status = run(meshes.from_arrays(P, T), BARYCENTRIC)
    assert status == 1
    assert out.GetNumberOfCells() == len(P)
    # The core's mesh warning names the bow tie; the filter says what it does with it.
    specific = [w for w in messages.warnings if "1 vertices (first: 0)" in w]
    assert len(specific) == 1 and "one fan only" in specific[0]
    assert any("vertex 0" in w and "more than one fan" in w for w in messages.warnings)
    poly = cells(out.GetPolys())[0]
    assert len([i for i in poly if i < len(T)]) == 1
    Q = points_of(out)
    np.testing.assert_array_equal(Q[poly[0]], P[0])


def test_isolated_point_gets_a_one_point_cell_and_a_warning():
    mesh = meshes.disk(n_rings=2)
    P, T = meshes.to_arrays(mesh)
    extra = np.array([3.0, 4.0, 5.0])
    P2 = np.vstack([P[:4], [extra], P[4:]])
    T2 = np.where(T >= 4, T + 1, T)
    out, messages, status = run(meshes.from_arrays(P2, T2), BARYCENTRIC)
    assert status == 1
    assert out.GetNumberOfCells() == len(P2)
    poly = cells(out.GetPolys())[4]
    assert len(poly) == 1
    np.testing.assert_array_equal(points_of(out)[poly[0]], extra)
    assert cell_array(out, "DualArea")[4] == 0
    assert any("used by no triangle" in m for m in messages.warnings)


def test_quads_are_an_error_without_crash():
    plane = vtkPlaneSource()
    plane.SetResolution(3, 3)
    plane.Update()
    out, messages, status = run(plane.GetOutput(), BARYCENTRIC)
    assert status == 0
    assert any("triangles" in m for m in messages.errors)
    assert out.GetNumberOfCells() == 0


def test_zero_length_triangle_is_fine_for_barycentric_and_incentric_only():
    disk = meshes.disk(n_rings=2)
    P, T = meshes.to_arrays(disk)
    n = len(P)
    # Three distinct points at the same place: zero edge lengths.
    P2 = np.vstack([P, [[2.0, 2.0, 0.0]] * 3])
    T2 = np.vstack([T, [[n, n + 1, n + 2]]])
    mesh = meshes.from_arrays(P2, T2)
    for dual_type in (BARYCENTRIC, INCENTRIC):
        out, messages, status = run(mesh, dual_type)
        assert status == 1 and not messages.errors
        assert np.all(np.isfinite(points_of(out)))
        area = cell_array(out, "DualArea")
        assert np.all(np.isfinite(area))
        np.testing.assert_allclose(area[n:], 0.0, atol=0)
        np.testing.assert_array_equal(points_of(out)[len(T)], [2.0, 2.0, 0.0])
        out, messages, status = run(mesh, dual_type, edges=True)
        assert status == 1
        assert np.all(np.isfinite(cell_array(out, "DualLength")))
    out, messages, status = run(mesh, CIRCUMCENTRIC)
    assert status == 0
    assert any("zero area" in m for m in messages.errors)


def test_empty_input_warns_and_gives_empty_output():
    pd = vtkPolyData()
    points = vtkPoints()
    points.InsertNextPoint(0, 0, 0)
    pd.SetPoints(points)
    out, messages, status = run(pd)
    assert status == 1
    assert out.GetNumberOfCells() == 0 and out.GetNumberOfPoints() == 0
    assert any("no triangles" in m for m in messages.warnings)
