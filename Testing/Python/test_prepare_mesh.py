"""vtkDECPrepareMesh: triangulation, welding, cleaning, orientation, id maps.

Every expected count is computed here from the coordinates and connectivity
given to the filter (numpy/scipy), or taken from SOURCES.md of the shared
third-party meshes; the filter's own field-data counts are checked against
those, not the other way round.
"""
import math
import os

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkOBJReader

import dectest

COUNTS = ["NumberOfTriangulatedPolygons", "NumberOfFanTriangulationFallbacks",
          "NumberOfMergedPoints", "NumberOfRemovedUnusedPoints",
          "NumberOfRemovedNonFinitePoints",
          "NumberOfRemovedDegenerateTriangles", "NumberOfRemovedDuplicateTriangles",
          "NumberOfSplitEdges", "NumberOfSplitVertices", "NumberOfAddedPoints",
          "NumberOfFlippedTriangles", "NumberOfNonOrientableComponents",
          "NumberOfRemovedVertsAndLines"]
STEPS = ["TriangulatePolygons", "MergePoints", "RemoveDegenerateTriangles",
         "RemoveDuplicateTriangles", "SplitNonManifold", "OrientConsistently",
         "RemoveUnusedPoints"]

# SOURCES.md: used vertices, chi, components, boundary loops, genus (None: n/a).
# OBJ files on their v indices; tref.off after merging coincident vertices.
SOURCES = {
    "double-torus-3-holes.off": (228, -5, 1, 3, 2),
    "tref.off": (328, 0, 1, 2, 0),
    "nefertiti-face.off": (299, 1, 1, 1, 0),
    "eight.off": (315, -2, 1, 0, 2),
    "sphere.obj": (642, 2, 1, 0, 0),
    "hand_lowres.obj": (810, 1, 1, 1, 0),
    "torus.obj": (2304, 0, 1, 0, 1),
    "spot.obj": (2930, 2, 1, 0, 0),
    "fertility.off": (4494, -6, 1, 0, 4),
    "makehuman-base-hm08.obj": (19158, 280, 154, 28, 0),
    "sword-quad-dominant.obj": (22293, 2, 1, 0, 0),
    "polygon_mesh.off": (16344, -23, 1, 14, None),
    "stanford-bunny.obj": (34834, -3, 1, 5, 0),
    "nefertiti.obj": (49971, 2, 1, 0, 0),
    "koala.obj": (49999, 2, 1, 0, 0),
}


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------

def prepare(pd, **options):
    """Run vtkDECPrepareMesh; return (output, counts dict, errors, warnings)."""
    f = vtkdec.vtkDECPrepareMesh()
    f.SetInputData(pd)
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    out, errors, warnings = dectest.run_filter(f)
    fd = out.GetFieldData()
    counts = {}
    for name in COUNTS:
        array = fd.GetArray(name)
        counts[name] = None if array is None else int(array.GetValue(0))
    return out, counts, errors, warnings


def polydata(points, polys=(), strips=(), verts=(), lines=()):
    """A vtkPolyData from a point list and lists of cells (any sizes)."""
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    pd.SetPoints(pts)
    for cells, setter in ((verts, pd.SetVerts), (lines, pd.SetLines),
                          (polys, pd.SetPolys), (strips, pd.SetStrips)):
        cells = [list(c) for c in cells]
        if not cells:
            continue
        offsets = np.cumsum([0] + [len(c) for c in cells])
        conn = np.array([i for c in cells for i in c], dtype=np.int64)
        array = vtkCellArray()
        array.SetData(numpy_to_vtkIdTypeArray(offsets.astype(np.int64), deep=1),
                      numpy_to_vtkIdTypeArray(conn, deep=1))
        setter(array)
    return pd


def cells_of(pd):
    """Polys of a vtkPolyData as a list of tuples."""
    polys = pd.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    conn = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    return [tuple(conn[offsets[i]:offsets[i + 1]]) for i in range(len(offsets) - 1)]


def arrays(pd):
    """(points, triangles) of a triangle mesh."""
    return meshes.to_arrays(pd)


def canonical(triangle):
    """The cyclic rotation of a triangle starting at its smallest id."""
    k = int(np.argmin(triangle))
    return tuple(int(triangle[(k + i) % 3]) for i in range(3))


def directed_edges(T):
    return np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]])


def undirected_edges(T):
    e = np.sort(directed_edges(T), axis=1)
    unique, counts = np.unique(e, axis=0, return_counts=True)
    return unique, counts


def bowtie_vertices(T, n):
    """Vertices whose triangles form more than one fan (joined through edges)."""
    F = len(T)
    corner_of = lambda t, k: 3 * t + k  # noqa: E731
    # Half-edge (t, k) runs from corner k to corner k + 1 of triangle t.
    starts = T.ravel()
    ends = np.roll(T, -1, axis=1).ravel()
    key = np.minimum(starts, ends) * n + np.maximum(starts, ends)
    order = np.argsort(key, kind="stable")
    key_sorted = key[order]
    rows, cols = [], []
    i = 0
    while i < len(order):
        j = i
        while j < len(order) and key_sorted[j] == key_sorted[i]:
            j += 1
        if j - i == 2:  # a manifold edge: join the corners at both its ends
            h1, h2 = order[i], order[i + 1]
            t1, k1 = divmod(h1, 3)
            t2, k2 = divmod(h2, 3)
            for v in (starts[h1], ends[h1]):
                c1 = corner_of(t1, int(np.flatnonzero(T[t1] == v)[0]))
                c2 = corner_of(t2, int(np.flatnonzero(T[t2] == v)[0]))
                rows.append(c1)
                cols.append(c2)
        i = j
    graph = sp.coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(3 * F, 3 * F))
    _, label = connected_components(graph, directed=False)
    fans = np.unique(np.column_stack([T.ravel(), label]), axis=0)
    per_vertex = np.bincount(fans[:, 0], minlength=n)
    return np.flatnonzero(per_vertex > 1)


def topology(P, T):
    """Independent chi, components, boundary loops and genus of a triangle mesh.

    Genus is the sum over components of (2 - chi_c - b_c) / 2, given only when
    the mesh is manifold: every edge has at most two triangles and no vertex
    is a bow-tie (else None)."""
    n = len(P)
    used = np.zeros(n, bool)
    used[T.ravel()] = True
    edges, counts = undirected_edges(T)
    chi = int(used.sum()) - len(edges) + len(T)
    graph = sp.coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    comps = np.unique(label[used])
    boundary = edges[counts == 1]
    bgraph = sp.coo_matrix((np.ones(len(boundary)), (boundary[:, 0], boundary[:, 1])),
                           shape=(n, n))
    _, blabel = connected_components(bgraph, directed=False)
    onb = np.zeros(n, bool)
    onb[boundary.ravel()] = True
    loops = len(np.unique(blabel[onb]))
    genus = None
    if counts.max() <= 2 and len(bowtie_vertices(T, n)) == 0:
        twice = 0
        for c in comps:
            vc = int(np.count_nonzero(used & (label == c)))
            ec = int(np.count_nonzero(label[edges[:, 0]] == c))
            fc = int(np.count_nonzero(label[T[:, 0]] == c))
            bc = len(np.unique(blabel[onb & (label == c)]))
            twice += 2 - (vc - ec + fc) - bc
        genus = twice // 2
    return chi, len(comps), loops, genus


def read_obj_vtk(path):
    reader = vtkOBJReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def read_off_polygons(path):
    """An OFF file's points and faces as polygons (no triangulation)."""
    with open(path, "r", encoding="utf-8", errors="replace") as handle:
        lines = [line.split("#", 1)[0].split() for line in handle]
    lines = [f for f in lines if f]
    first = lines.pop(0)
    if first[0].upper().endswith("OFF"):
        first = first[1:] or lines.pop(0)
    nv, nf = int(first[0]), int(first[1])
    points = np.array([f[:3] for f in lines[:nv]], dtype=np.float64)
    faces = [[int(t) for t in f[1:1 + int(f[0])]] for f in lines[nv:nv + nf]]
    return points, faces


def read_obj_records(path):
    """v, vt and the faces (as (v index, vt index) corner lists, vt index -1
    when absent) of an OBJ."""
    v, vt, faces = [], [], []
    with open(path, "r", encoding="utf-8", errors="replace") as handle:
        for line in handle:
            if line.startswith("v "):
                v.append(line.split()[1:4])
            elif line.startswith("vt "):
                vt.append(line.split()[1:3])
            elif line.startswith("f "):
                corners = []
                for c in line.split()[1:]:
                    parts = c.split("/")
                    t = int(parts[1]) - 1 if len(parts) > 1 and parts[1] else -1
                    corners.append((int(parts[0]) - 1, t))
                faces.append(corners)
    return np.array(v, np.float64), np.array(vt, np.float64), faces


def triangle_areas(P, T):
    return 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1)


def moebius(n=24, width=0.3):
    """A Moebius strip: n quads (2 triangles each) around a half twist."""
    points = []
    for i in range(n):
        t = 2 * np.pi * i / n
        centre = np.array([np.cos(t), np.sin(t), 0.0])
        direction = np.cos(t / 2) * centre + np.array([0.0, 0.0, np.sin(t / 2)])
        points.append(centre - width * direction)  # row 0: id 2 i
        points.append(centre + width * direction)  # row 1: id 2 i + 1
    triangles = []
    for i in range(n):
        a, b = 2 * i, 2 * i + 1
        if i + 1 < n:
            c, d = 2 * (i + 1), 2 * (i + 1) + 1
        else:
            c, d = 1, 0  # the half twist swaps the rows
        triangles += [(a, c, d), (a, d, b)]
    return np.array(points), np.array(triangles)


# ---------------------------------------------------------------------------
# step 1: triangulation
# ---------------------------------------------------------------------------

def test_quad_is_split_along_its_shorter_diagonal():
    # Rhombus: diagonal 0-2 has length 4, diagonal 1-3 length 2.
    P = [(-2, 0, 0), (0, -1, 0), (2, 0, 0), (0, 1, 0)]
    out, counts, errors, _ = prepare(polydata(P, polys=[(0, 1, 2, 3)]))
    assert not errors
    assert counts["NumberOfTriangulatedPolygons"] == 1
    T = np.array(cells_of(out))
    assert len(T) == 2
    assert all({1, 3} <= set(t) for t in T)  # both triangles hold the short diagonal
    # The same quad starting at another corner: the short diagonal is now 0-2.
    out, _, _, _ = prepare(polydata(P, polys=[(1, 2, 3, 0)]))
    T = np.array(cells_of(out))
    assert all({1, 3} <= set(t) for t in T)
    Q = np.array(P, float)
    normals = np.cross(Q[T[:, 1]] - Q[T[:, 0]], Q[T[:, 2]] - Q[T[:, 0]])
    assert np.all(normals[:, 2] > 0)  # the quad's orientation is kept


def test_non_convex_quad_is_split_inside():
    # A dart: the reflex corner 2 makes 1-3 (the shorter diagonal, length 2)
    # run outside the quad; only 0-2 (length 2.5) splits it.
    P = np.array([(0, 0, 0), (3, -1, 0), (2.5, 0, 0), (3, 1, 0)], float)
    out, _, errors, _ = prepare(polydata(P, polys=[(0, 1, 2, 3)]))
    assert not errors
    T = np.array(cells_of(out))
    assert all({0, 2} <= set(t) for t in T)
    normals = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
    assert np.all(normals[:, 2] > 0)
    assert triangle_areas(P, T).sum() == pytest.approx(2.5)  # shoelace area


def test_non_convex_polygon_is_ear_clipped():
    # A 12-corner star, not convex: a fan from corner 0 would overlap itself.
    k = 6
    angles = np.arange(2 * k) * np.pi / k
    radii = np.where(np.arange(2 * k) % 2 == 0, 1.0, 0.4)
    P = np.column_stack([radii * np.cos(angles), radii * np.sin(angles), np.zeros(2 * k)])
    out, counts, errors, _ = prepare(polydata(P, polys=[range(2 * k)]))
    assert not errors
    assert counts["NumberOfTriangulatedPolygons"] == 1
    assert counts["NumberOfFanTriangulationFallbacks"] == 0
    P2, T = arrays(out)
    assert len(T) == 2 * k - 2
    x, y = P[:, 0], P[:, 1]
    shoelace = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    normals = np.cross(P2[T[:, 1]] - P2[T[:, 0]], P2[T[:, 2]] - P2[T[:, 0]])
    assert np.all(normals[:, 2] > 0)
    assert triangle_areas(P2, T).sum() == pytest.approx(shoelace, rel=1e-12)
    _, counts_e = undirected_edges(T)
    assert counts_e.max() <= 2  # a proper triangulation: no overlapping triangles


def test_polygon_with_points_on_its_sides_gets_no_zero_area_triangle():
    # A square with the midpoint of every side: 8 corners, 4 of them flat.
    P = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (2, 2, 0), (1, 2, 0), (0, 2, 0), (0, 1, 0)]
    out, counts, errors, _ = prepare(polydata(P, polys=[range(8)]))
    assert not errors
    assert counts["NumberOfFanTriangulationFallbacks"] == 0
    assert counts["NumberOfRemovedDegenerateTriangles"] == 0
    P2, T = arrays(out)
    assert len(T) == 6
    assert triangle_areas(P2, T).min() > 0.1
    assert triangle_areas(P2, T).sum() == pytest.approx(4.0)


def test_flat_polygon_falls_back_to_a_fan_and_is_removed():
    # All corners on a line: no plane, no ear; the fan's triangles have zero area.
    P = [(i, 2 * i, 0) for i in range(5)]
    out, counts, errors, warnings = prepare(polydata(P, polys=[range(5)]))
    assert not errors
    assert counts["NumberOfFanTriangulationFallbacks"] == 1
    assert counts["NumberOfRemovedDegenerateTriangles"] == 3
    assert out.GetNumberOfPolys() == 0 and out.GetNumberOfPoints() == 0
    assert len(warnings) == 1 and "fanned" in warnings[0]


def test_sword_quads_are_split_along_the_shorter_diagonal(shared_meshes_dir):
    path = dectest.shared_mesh_path("sword-quad-dominant.obj")
    V, _, faces = read_obj_records(path)
    polys = [[c[0] for c in f] for f in faces]
    out, counts, errors, _ = prepare(polydata(V, polys=polys))
    assert not errors
    quads = np.array([f for f in polys if len(f) == 4])
    assert counts["NumberOfTriangulatedPolygons"] == len(quads) == 22117  # SOURCES.md
    _, T = arrays(out)
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    is_quad = np.array([len(f) == 4 for f in polys])
    quad_of = np.cumsum(is_quad) - 1  # face index -> row in quads
    pair = T[is_quad[source]].reshape(-1, 2, 3)  # the two triangles of each quad, in order
    assert np.array_equal(source[is_quad[source]][::2], np.flatnonzero(is_quad))
    q = quads[quad_of[np.flatnonzero(is_quad)]]
    on_02 = np.array([{a, c} <= set(t0) & set(t1) for (a, _, c, _), (t0, t1) in zip(q, pair)])
    d02 = np.linalg.norm(V[q[:, 0]] - V[q[:, 2]], axis=1)
    d13 = np.linalg.norm(V[q[:, 1]] - V[q[:, 3]], axis=1)

    def folded(a, b, c, d):  # split (a,b,c)+(a,c,d) puts the triangles on opposite sides
        n1 = np.cross(V[b] - V[a], V[c] - V[a])
        n2 = np.cross(V[c] - V[a], V[d] - V[a])
        return (n1 * n2).sum(axis=1) <= 0

    fold02 = folded(q[:, 0], q[:, 1], q[:, 2], q[:, 3])
    fold13 = folded(q[:, 1], q[:, 2], q[:, 3], q[:, 0])
    forced = fold02 != fold13  # only one split keeps the quad unfolded
    shorter_02 = d02 <= d13
    assert np.array_equal(on_02[~forced], shorter_02[~forced])
    assert np.array_equal(on_02[forced], ~fold02[forced])


def test_triangle_strip_is_decomposed_with_one_orientation():
    P = [(i // 2, i % 2, 0) for i in range(7)]
    out, counts, errors, _ = prepare(polydata(P, strips=[range(7)]))
    assert not errors
    assert counts["NumberOfTriangulatedPolygons"] == 1
    assert counts["NumberOfFlippedTriangles"] == 0
    P2, T = arrays(out)
    assert len(T) == 5
    normals = np.cross(P2[T[:, 1]] - P2[T[:, 0]], P2[T[:, 2]] - P2[T[:, 0]])
    assert np.all(np.sign(normals[:, 2]) == np.sign(normals[0, 2]))
    assert out.GetNumberOfStrips() == 0


def test_verts_and_lines_are_dropped_and_counted():
    P, T = arrays(meshes.icosphere(1))
    pd = polydata(P, polys=T, verts=[(0,), (1, 2)], lines=[(0, 1, 2)])
    out, counts, errors, warnings = prepare(pd)
    assert not errors
    assert counts["NumberOfRemovedVertsAndLines"] == 3
    assert out.GetNumberOfVerts() == 0 and out.GetNumberOfLines() == 0
    assert out.GetNumberOfPolys() == len(T)
    assert len(warnings) == 1 and "verts and lines: 3" in warnings[0]
    # Cell ids of the triangles account for the verts and lines before them.
    ids = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    assert np.array_equal(ids, np.arange(len(T)) + 3)


def test_polygons_of_double_torus_are_triangulated(shared_meshes_dir):
    path = dectest.shared_mesh_path("double-torus-3-holes.off")
    P, faces = read_off_polygons(path)
    out, counts, errors, _ = prepare(polydata(P, polys=faces))
    assert not errors
    big = [f for f in faces if len(f) > 3]
    assert counts["NumberOfTriangulatedPolygons"] == len(big) == 201  # SOURCES.md
    assert counts["NumberOfFanTriangulationFallbacks"] == 0
    P2, T = arrays(out)
    assert len(T) == sum(len(f) - 2 for f in faces) == 428
    assert topology(P2, T) == (-5, 1, 3, 2)
    # The polygon edges are all kept (no diagonal ends up on the boundary).
    polygon_edges = {tuple(sorted((f[i], f[(i + 1) % len(f)]))) for f in faces
                     for i in range(len(f))}
    tri_edges = {tuple(e) for e in undirected_edges(T)[0]}
    assert polygon_edges <= tri_edges
    assert len(tri_edges) == len(polygon_edges) + sum(len(f) - 3 for f in faces)


def test_tref_quad_soup_is_welded_into_a_tube(shared_meshes_dir):
    path = dectest.shared_mesh_path("tref.off")
    P, faces = read_off_polygons(path)
    assert len(P) == 1280 and len(faces) == 320
    out, counts, errors, warnings = prepare(polydata(P, polys=faces))
    assert not errors
    _, first = np.unique(P, axis=0, return_index=True)
    assert counts["NumberOfMergedPoints"] == len(P) - len(first) == 952
    assert counts["NumberOfTriangulatedPolygons"] == 320
    assert len(warnings) == 1 and "merged points: 952" in warnings[0]
    P2, T = arrays(out)
    assert len(P2) == 328 and len(T) == 640
    assert topology(P2, T) == (0, 1, 2, 0)
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(out)
    assert complex_.GetEulerCharacteristic() == 0
    assert complex_.GetNumberOfBoundaryLoops() == 2
    # Also through dectest.read_mesh (fan-triangulated as read).
    out, counts, _, _ = prepare(dectest.read_mesh(path))
    assert out.GetNumberOfPoints() == 328
    assert counts["NumberOfMergedPoints"] == 952


# ---------------------------------------------------------------------------
# step 2: merging
# ---------------------------------------------------------------------------

def test_tolerance_is_relative_to_the_bounding_box():
    P, T = arrays(meshes.icosphere(2))  # bounding box diagonal 2 sqrt(3)
    n = len(P)
    diagonal = 2 * math.sqrt(3)
    shifted = P + np.array([1e-7, 0.0, 0.0]) * diagonal  # a near copy of every point
    pd = polydata(np.vstack([P, shifted]), polys=np.vstack([T, T + n]))
    out, counts, _, _ = prepare(pd)
    assert counts["NumberOfMergedPoints"] == 0  # exact merging only by default
    assert out.GetNumberOfPoints() == 2 * n
    out, counts, _, _ = prepare(pd, Tolerance=1e-6)
    assert counts["NumberOfMergedPoints"] == n
    assert counts["NumberOfRemovedDuplicateTriangles"] == len(T)
    # The representative is the smallest id, and keeps its position.
    ids = vtk_to_numpy(out.GetPointData().GetArray("DECInputPointId"))
    assert np.array_equal(ids, np.arange(n))
    assert np.array_equal(arrays(out)[0], P)
    out, counts, _, _ = prepare(pd, Tolerance=1e-8)
    assert counts["NumberOfMergedPoints"] == 0


def test_exact_merging_is_bit_exact():
    P = np.array([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 0, 0), (1 + 2.0 ** -52, 0, 0)])
    pd = polydata(P, polys=[(0, 1, 2), (0, 2, 3), (0, 2, 4)])
    out, counts, _, _ = prepare(pd, OrientConsistently=False, RemoveDuplicateTriangles=False)
    assert counts["NumberOfMergedPoints"] == 1  # 3 into 1; 4 differs in the last bit
    out_ids = vtk_to_numpy(out.GetFieldData().GetArray("DECOutputPointIds"))
    assert list(out_ids) == [0, 1, 2, 1, 3]


# ---------------------------------------------------------------------------
# steps 3 and 4: degenerate and duplicate triangles
# ---------------------------------------------------------------------------

def test_zero_area_and_repeated_point_triangles_are_removed():
    P, T = arrays(meshes.icosphere(2))
    n = len(P)
    a, b = T[0, 0], T[0, 1]
    midpoint = 0.5 * (P[a] + P[b])
    sliver = P[a] + 1e-5 * (P[T[0, 2]] - P[a]) + 0.5 * (P[b] - P[a])  # thin, not zero
    P2 = np.vstack([P, midpoint, sliver])
    extra = np.array([(a, b, n), (a, a, b), (a, b, n + 1)])
    pd = polydata(P2, polys=np.vstack([T, extra]))
    # Independent test of zero area: 2A <= 1e-12 * longest edge squared.
    Te = extra
    twice_area = 2 * triangle_areas(P2, Te)
    longest = np.max([np.linalg.norm(P2[Te[:, i]] - P2[Te[:, (i + 1) % 3]], axis=1)
                      for i in range(3)], axis=0)
    expected = int(np.count_nonzero(twice_area <= 1e-12 * longest ** 2))
    assert expected == 2  # the collinear one and the one that repeats a point
    out, counts, errors, _ = prepare(pd, OrientConsistently=False)
    assert not errors
    assert counts["NumberOfRemovedDegenerateTriangles"] == expected
    assert counts["NumberOfRemovedUnusedPoints"] == 1  # the midpoint
    assert out.GetNumberOfPolys() == len(T) + 1  # the sliver stays
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(out) and complex_.IsMetricValid()
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    assert list(source[-1:]) == [len(T) + 2]


def test_duplicate_triangles_in_both_windings_are_removed():
    P, T = arrays(meshes.icosphere(2))
    rng = np.random.default_rng(1)
    same = T[rng.choice(len(T), 10, replace=False)]
    opposite = T[rng.choice(len(T), 7, replace=False)][:, ::-1]
    rotated = np.roll(T[rng.choice(len(T), 5, replace=False)], 1, axis=1)
    copies = np.vstack([same, opposite, rotated])
    pd = polydata(P, polys=np.vstack([T, copies]))
    keys = np.sort(np.vstack([T, copies]), axis=1)
    expected = len(keys) - len(np.unique(keys, axis=0))
    out, counts, errors, warnings = prepare(pd)
    assert not errors
    assert counts["NumberOfRemovedDuplicateTriangles"] == expected == 22
    assert counts["NumberOfFlippedTriangles"] == 0
    assert np.array_equal(arrays(out)[1], T)  # the first copies, in order
    assert len(warnings) == 1 and "duplicate triangles: 22" in warnings[0]
    out, counts, _, _ = prepare(pd, RemoveDuplicateTriangles=False, OrientConsistently=False)
    assert counts["NumberOfRemovedDuplicateTriangles"] == 0
    assert out.GetNumberOfPolys() == len(T) + len(copies)


# ---------------------------------------------------------------------------
# step 5: orientation
# ---------------------------------------------------------------------------

def test_half_flipped_mesh_is_oriented_consistently():
    P, T = arrays(meshes.icosphere(3))
    rng = np.random.default_rng(2)
    flip = rng.random(len(T)) < 0.5
    flip[0] = False  # the first triangle sets the orientation
    T2 = T.copy()
    T2[flip] = T2[flip][:, ::-1]
    # Independent: the input has conflicting half-edges, the original none.
    _, dup_before = np.unique(directed_edges(T2), axis=0, return_counts=True)
    assert dup_before.max() == 2
    pd = polydata(P, polys=T2)
    omega = np.arange(len(T), dtype=float) + 1.0
    vtkdec.set_form(pd, "omega", omega, degree=2)          # primal 2-form: sign flips
    vtkdec.set_form(pd, "phi", omega, degree=0, dual=True)  # dual 0-form: it does not
    out, counts, errors, warnings = prepare(pd)
    assert not errors
    assert counts["NumberOfFlippedTriangles"] == int(flip.sum())
    assert counts["NumberOfNonOrientableComponents"] == 0
    _, Tout = arrays(out)
    _, dup_after = np.unique(directed_edges(Tout), axis=0, return_counts=True)
    assert dup_after.max() == 1  # every directed edge at most once
    assert [canonical(t) for t in Tout] == [canonical(t) for t in T]
    assert np.array_equal(vtk_to_numpy(out.GetCellData().GetArray("omega")),
                          np.where(flip, -omega, omega))
    assert np.array_equal(vtk_to_numpy(out.GetCellData().GetArray("phi")), omega)
    assert len(warnings) == 1 and "flipped triangles: %d" % flip.sum() in warnings[0]


def test_each_component_keeps_the_orientation_of_its_first_triangle():
    P, T = arrays(meshes.icosphere(1))
    n = len(P)
    inverted = T[:, ::-1] + n  # a second sphere, all inward
    pd = polydata(np.vstack([P, P + 3.0]), polys=np.vstack([T, inverted]))
    out, counts, _, warnings = prepare(pd)
    assert counts["NumberOfFlippedTriangles"] == 0
    assert not warnings


def test_moebius_strip_is_reported_non_orientable():
    P, T = moebius()
    chi, comps, loops, _ = topology(P, T)
    assert (chi, comps, loops) == (0, 1, 1)
    # Independent check that no orientation exists: the strip's triangles
    # keep the parametrisation's orientation, so the twist edge is the only
    # one crossed twice in the same direction.
    _, twice = np.unique(directed_edges(T), axis=0, return_counts=True)
    assert np.count_nonzero(twice == 2) == 1
    sphere_P, sphere_T = arrays(meshes.icosphere(1))
    flipped_T = sphere_T.copy()
    flipped_T[1::2] = flipped_T[1::2, ::-1]
    allP = np.vstack([P, sphere_P + 3.0])
    allT = np.vstack([T, flipped_T + len(P)])
    out, counts, errors, warnings = prepare(polydata(allP, polys=allT))
    assert not errors
    assert counts["NumberOfNonOrientableComponents"] == 1
    assert counts["NumberOfFlippedTriangles"] == len(sphere_T[1::2])  # only the sphere
    _, Tout = arrays(out)
    assert np.array_equal(Tout[:len(T)], T)  # the strip is left as it was
    assert len(warnings) == 1 and "non-orientable components" in warnings[0]


def test_orientation_is_not_propagated_across_non_manifold_edges():
    # Three triangles on edge (0, 1); the third one is flipped relative to the
    # first two but there is no manifold edge to decide it by (the split,
    # which would cut the edge open, is off).
    P = [(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)]
    polys = [(0, 1, 2), (1, 0, 3), (0, 1, 4)]
    out, counts, _, _ = prepare(polydata(P, polys=polys), SplitNonManifold=False)
    assert counts["NumberOfFlippedTriangles"] == 0
    assert counts["NumberOfNonOrientableComponents"] == 0
    assert cells_of(out) == polys


# ---------------------------------------------------------------------------
# step 5: splitting non-manifold edges and vertices (issue 7, item 8)
# ---------------------------------------------------------------------------

TOPOLOGY_FIELDS = ["EulerCharacteristic", "NumberOfComponents", "NumberOfNonManifoldEdges",
                   "NumberOfNonManifoldVertices", "NumberOfOrientationConflicts",
                   "NumberOfBoundaryEdges", "IsManifold", "IsConsistentlyOriented"]


def dec_topology(pd):
    """vtkDECTopology's one-tuple field arrays of TOPOLOGY_FIELDS, and its warnings."""
    f = vtkdec.vtkDECTopology()
    f.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    fd = out.GetFieldData()
    return {name: int(fd.GetArray(name).GetValue(0)) for name in TOPOLOGY_FIELDS}, warnings


def edge_face_counts(T):
    """Number of triangles of every undirected edge."""
    return undirected_edges(np.asarray(T))[1]


def components(n, T):
    """Number of connected components of the used points (through edges)."""
    T = np.asarray(T)
    e = directed_edges(T)
    graph = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return len(np.unique(label[np.unique(T)]))


def assert_split_is_faithful(pd, out):
    """Every output point copies its input point (coordinates and data), every
    output triangle is its input cell on the input points, and the point maps
    agree."""
    Pin, Tin = arrays(pd)
    Pout, Tout = arrays(out)
    to_in = vtk_to_numpy(out.GetPointData().GetArray("DECInputPointId"))
    to_out = vtk_to_numpy(out.GetFieldData().GetArray("DECOutputPointIds"))
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    assert np.array_equal(Pout, Pin[to_in])
    for t, cell in enumerate(source):  # the same (merged) input points, up to a flip
        expected = to_in[to_out[Tin[cell]]]
        assert canonical(to_in[Tout[t]]) in (canonical(expected), canonical(expected[::-1]))
    used = np.flatnonzero(to_out >= 0)
    assert np.all(to_in[to_out[used]] <= used)  # the smallest of the merged ids
    assert np.array_equal(Pin[to_in[to_out[used]]], Pin[used])
    # Copies come after the point they copy, which maps to its first copy.
    for j in range(len(to_in)):
        assert to_out[to_in[j]] <= j
    return Pout, Tout, to_in


def test_bow_tie_vertex_is_split_into_one_point_per_fan():
    # Two triangles sharing only point 0.
    P = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)]
    pd = polydata(P, polys=[(0, 1, 2), (0, 3, 4)])
    value = numpy_to_vtk(np.arange(5, dtype=np.float64) + 10.0, deep=1)
    value.SetName("f")
    pd.GetPointData().AddArray(value)
    before, _ = dec_topology(pd)
    assert before["NumberOfNonManifoldVertices"] == 1 and before["NumberOfComponents"] == 1
    out, counts, errors, warnings = prepare(pd)
    assert not errors
    assert counts["NumberOfSplitVertices"] == 1 and counts["NumberOfAddedPoints"] == 1
    assert counts["NumberOfSplitEdges"] == 0
    assert len(warnings) == 1 and "points split into one per fan: 1" in warnings[0]
    Pout, Tout, to_in = assert_split_is_faithful(pd, out)
    assert len(Pout) == 6 and np.count_nonzero(to_in == 0) == 2  # two copies of point 0
    assert cells_of(out) == [(0, 1, 2), (5, 3, 4)]  # the first fan keeps the id
    f = vtk_to_numpy(out.GetPointData().GetArray("f"))
    assert np.array_equal(f, np.arange(5, dtype=np.float64)[to_in] + 10.0)
    after, warnings = dec_topology(out)
    assert not warnings
    assert after["NumberOfNonManifoldVertices"] == 0 and after["IsManifold"] == 1
    assert after["NumberOfComponents"] == 2 == components(len(Pout), Tout)
    assert after["EulerCharacteristic"] == 2  # two triangles: 2 (3 - 3 + 1)


@pytest.mark.parametrize("pages", [3, 4, 5])
def test_book_of_triangles_on_one_edge_is_cut_open(pages):
    # `pages` triangles on the edge (0, 1), fanned around it, alternate windings.
    P = [(0, 0, 0), (0, 0, 1)]
    polys = []
    for k in range(pages):
        angle = 2 * np.pi * k / pages
        P.append((np.cos(angle), np.sin(angle), 0.5))
        polys.append((0, 1, k + 2) if k % 2 == 0 else (1, 0, k + 2))
    pd = polydata(P, polys=polys)
    assert edge_face_counts(polys).max() == pages
    out, counts, errors, _ = prepare(pd)
    assert not errors
    # The cut: one edge; both its ends get one copy per page.
    assert counts["NumberOfSplitEdges"] == 1
    assert counts["NumberOfSplitVertices"] == 2
    assert counts["NumberOfAddedPoints"] == 2 * (pages - 1)
    Pout, Tout, to_in = assert_split_is_faithful(pd, out)
    assert len(Pout) == pages + 2 + 2 * (pages - 1)
    assert edge_face_counts(Tout).max() == 1
    after, _ = dec_topology(out)
    assert after["NumberOfNonManifoldEdges"] == 0 and after["NumberOfNonManifoldVertices"] == 0
    assert after["NumberOfComponents"] == pages and after["EulerCharacteristic"] == pages


def cube(origin):
    """The 12 outward-oriented triangles of a unit cube at `origin`."""
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return corners + np.asarray(origin, float), np.array(tris)


def signed_volume(P, T):
    return np.einsum("ij,ij->i", P[T[:, 0]], np.cross(P[T[:, 1]], P[T[:, 2]])).sum() / 6.0


def test_two_cubes_sharing_an_edge_become_two_closed_cubes():
    # Cube A on [0,1]^3, cube B on [1,2]x[1,2]x[0,1]: they share the edge
    # x = y = 1, which has four triangles. Every third triangle is flipped.
    PA, TA = cube((0, 0, 0))
    PB, TB = cube((1, 1, 0))
    P = np.vstack([PA, PB])
    T = np.vstack([TA, TB + 8])
    T[::3] = T[::3, ::-1]
    pd = polydata(P, polys=T)  # MergePoints welds the two shared corners
    out, counts, errors, warnings = prepare(pd)
    assert not errors
    assert counts["NumberOfMergedPoints"] == 2
    assert counts["NumberOfSplitEdges"] == 1 and counts["NumberOfSplitVertices"] == 2
    assert counts["NumberOfAddedPoints"] == 2
    assert counts["NumberOfNonOrientableComponents"] == 0
    Pout, Tout, to_in = assert_split_is_faithful(pd, out)
    assert len(Pout) == 16
    after, _ = dec_topology(out)
    assert after == {"EulerCharacteristic": 4, "NumberOfComponents": 2,
                     "NumberOfNonManifoldEdges": 0, "NumberOfNonManifoldVertices": 0,
                     "NumberOfOrientationConflicts": 0, "NumberOfBoundaryEdges": 0,
                     "IsManifold": 1, "IsConsistentlyOriented": 1}
    # Each cube is closed and consistently oriented: its signed volume is +-1.
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    for cells in (source < 12, source >= 12):
        assert abs(signed_volume(Pout, Tout[cells])) == pytest.approx(1.0)


def test_two_spheres_touching_at_a_point_come_apart():
    # Sphere B is sphere A reflected through A's point 0: they touch there
    # only, and share that point (id 0).
    PA, TA = arrays(meshes.icosphere(2))
    PB = (2 * PA[0] - PA)[1:]
    TB = TA + len(PA) - 1
    TB[TA == 0] = 0
    P = np.vstack([PA, PB])
    T = np.vstack([TA, TB])
    pd = polydata(P, polys=T)
    before, _ = dec_topology(pd)
    assert before["NumberOfNonManifoldVertices"] == 1 and before["NumberOfComponents"] == 1
    assert before["EulerCharacteristic"] == 3
    out, counts, errors, _ = prepare(pd)
    assert not errors
    assert counts["NumberOfMergedPoints"] == 0
    assert counts["NumberOfSplitVertices"] == 1 and counts["NumberOfAddedPoints"] == 1
    Pout, Tout, _ = assert_split_is_faithful(pd, out)
    # By hand: V - E + F of the output, components of its edge graph.
    edges, per_edge = undirected_edges(Tout)
    chi = len(np.unique(Tout)) - len(edges) + len(Tout)
    after, warnings = dec_topology(out)
    assert not warnings
    assert chi == 4 and components(len(Pout), Tout) == 2
    assert after["EulerCharacteristic"] == chi and after["NumberOfComponents"] == 2
    assert after["NumberOfNonManifoldVertices"] == 0 and after["NumberOfBoundaryEdges"] == 0
    assert after["IsConsistentlyOriented"] == 1


@pytest.mark.parametrize("make", ["icosphere", "torus", "disk", "half_flipped", "moebius"])
def test_split_leaves_manifold_meshes_unchanged(make):
    if make == "moebius":
        P, T = moebius()  # non-orientable, but a manifold
    elif make == "half_flipped":
        P, T = arrays(meshes.icosphere(2))
        T = T.copy()
        T[1::2] = T[1::2, ::-1]  # orientation conflicts are not cuts
    else:
        P, T = arrays(getattr(meshes, make)())
    pd = polydata(P, polys=T)
    on, counts_on, errors, _ = prepare(pd)
    off, counts_off, _, _ = prepare(pd, SplitNonManifold=False)
    assert not errors
    assert counts_on["NumberOfSplitEdges"] == counts_on["NumberOfSplitVertices"] == 0
    assert counts_on["NumberOfAddedPoints"] == 0
    assert counts_on == counts_off
    assert on.GetNumberOfPoints() == off.GetNumberOfPoints() == len(P)
    assert on.GetNumberOfPolys() == off.GetNumberOfPolys() == len(T)
    assert np.array_equal(arrays(on)[1], arrays(off)[1])


def test_split_off_keeps_the_non_manifold_mesh():
    P = [(0, 0, 0), (0, 0, 1), (1, 0, 0.5), (-1, 0, 0.5), (0, 1, 0.5)]
    pd = polydata(P, polys=[(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    out, counts, errors, _ = prepare(pd, SplitNonManifold=False)
    assert not errors and out.GetNumberOfPoints() == 5
    assert counts["NumberOfSplitEdges"] is not None and counts["NumberOfSplitEdges"] == 0
    after, _ = dec_topology(out)
    assert after["NumberOfNonManifoldEdges"] == 1 and after["IsManifold"] == 0


def test_split_is_linear_on_a_big_mesh_with_a_few_non_manifold_spots():
    import time
    # A 100,000-triangle torus with fins (one extra triangle on an edge) and
    # bow ties (one extra triangle on a point), far apart from each other.
    P, T = arrays(meshes.torus(n_major=250, n_minor=200))
    assert len(T) == 100000
    edges = np.sort(directed_edges(T), axis=1)
    extra_P, extra_T = [], []
    n = len(P)
    fins, bows = [], []
    for k in range(5):
        a, b = edges[7919 * k + 11]
        apex = n + len(extra_P)
        extra_P.append(P[a] + P[b] + 0.01)
        extra_T.append((a, b, apex))
        fins.append((a, b))
    for k in range(4):
        v = T[20011 * k + 5000, 0]
        p = n + len(extra_P)
        extra_P += [P[v] * 1.01 + [0.0, 0.0, 0.001], P[v] * 1.02]
        extra_T.append((v, p, p + 1))
        bows.append(v)
    touched = np.array([x for f in fins for x in f] + bows)
    assert len(np.unique(touched)) == len(touched)  # the spots share no point
    P2, T2 = np.vstack([P, extra_P]), np.vstack([T, extra_T])
    pd = polydata(P2, polys=T2)
    start = time.perf_counter()
    out, counts, errors, _ = prepare(pd)
    elapsed = time.perf_counter() - start
    assert not errors
    assert counts["NumberOfSplitEdges"] == len(fins)
    assert counts["NumberOfSplitVertices"] == 2 * len(fins) + len(bows)
    assert counts["NumberOfAddedPoints"] == 2 * len(fins) + len(bows)
    assert out.GetNumberOfPoints() == len(P2) + counts["NumberOfAddedPoints"]
    assert elapsed < 10.0, elapsed  # well under a second when the machine is idle
    after, _ = dec_topology(out)
    assert after["NumberOfNonManifoldEdges"] == 0 and after["NumberOfNonManifoldVertices"] == 0
    # The torus (chi 0) stays whole; each extra triangle is a component of its own.
    assert after["NumberOfComponents"] == 1 + len(fins) + len(bows)
    assert after["EulerCharacteristic"] == len(fins) + len(bows)
    assert after["IsConsistentlyOriented"] == 1


@pytest.mark.parametrize("remove_duplicates", [True, False])
def test_random_triangle_soups_come_out_manifold_and_oriented(remove_duplicates):
    # Few points, many triangles: non-manifold edges and bow ties everywhere.
    rng = np.random.default_rng(1)
    for trial in range(150):
        n = int(rng.integers(4, 12))
        T = np.array([rng.choice(n, 3, replace=False) for _ in range(int(rng.integers(1, 30)))])
        out, counts, errors, _ = prepare(polydata(rng.standard_normal((n, 3)), polys=T),
                                         RemoveDuplicateTriangles=remove_duplicates)
        assert not errors, (trial, errors)
        _, Tout = arrays(out)
        assert edge_face_counts(Tout).max() <= 2, trial
        assert len(bowtie_vertices(Tout, out.GetNumberOfPoints())) == 0, trial
        after, _ = dec_topology(out)
        assert after["NumberOfNonManifoldEdges"] == after["NumberOfNonManifoldVertices"] == 0
        if counts["NumberOfNonOrientableComponents"] == 0:
            assert after["IsConsistentlyOriented"] == 1, trial
        assert out.GetNumberOfPoints() == len(np.unique(T)) + counts["NumberOfAddedPoints"]


def test_split_non_manifold_shared_meshes(shared_meshes_dir):
    """With the split (the default), polygon_mesh.off's 2 bow-tie vertices
    (SOURCES.md) are split and every shared mesh comes out a manifold; the
    others, manifold already, come out as with the split off."""
    for name in sorted(SOURCES):
        path = dectest.shared_mesh_path(name)
        pd = _read_shared(path)
        on, counts, errors, _ = prepare(pd)
        assert not errors, (name, errors)
        after, _ = dec_topology(on)
        assert after["NumberOfNonManifoldEdges"] == 0, name
        assert after["NumberOfNonManifoldVertices"] == 0, name
        off, counts_off, _, _ = prepare(pd, SplitNonManifold=False)
        P, T = arrays(on)
        if name == "polygon_mesh.off":
            assert counts["NumberOfSplitVertices"] == 2 and counts["NumberOfSplitEdges"] == 0
            added = counts["NumberOfAddedPoints"]
            assert len(P) == SOURCES[name][0] + added
            chi, _, loops, genus = topology(P, T)
            assert chi == SOURCES[name][1] + added and genus is not None
        else:
            assert counts["NumberOfAddedPoints"] == 0, name
            assert counts == counts_off, name
            assert np.array_equal(T, arrays(off)[1]), name


# ---------------------------------------------------------------------------
# step 6 and the id maps
# ---------------------------------------------------------------------------

def test_bunny_unused_points_are_removed(shared_meshes_dir):
    path = dectest.shared_mesh_path("stanford-bunny.obj")
    pd = read_obj_vtk(path)
    conn = vtk_to_numpy(pd.GetPolys().GetConnectivityArray())
    unused = pd.GetNumberOfPoints() - len(np.unique(conn))
    assert unused == 1113  # SOURCES.md
    out, counts, errors, _ = prepare(pd)
    assert not errors
    assert counts["NumberOfRemovedUnusedPoints"] == unused
    assert out.GetNumberOfPoints() == 34834
    to_out = vtk_to_numpy(out.GetFieldData().GetArray("DECOutputPointIds"))
    assert np.count_nonzero(to_out < 0) == unused
    assert np.array_equal(np.sort(np.unique(conn)), np.flatnonzero(to_out >= 0))


def test_point_and_cell_maps_round_trip(shared_meshes_dir):
    path = dectest.shared_mesh_path("spot.obj")
    pd = read_obj_vtk(path)
    n = pd.GetNumberOfPoints()
    Pin = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    value = np.sin(Pin[:, 0]) + Pin[:, 1] * Pin[:, 2]  # a function of position
    array = numpy_to_vtk(value, deep=1)
    array.SetName("f")
    pd.GetPointData().AddArray(array)
    out, _, errors, _ = prepare(pd)
    assert not errors
    Pout = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    to_in = vtk_to_numpy(out.GetPointData().GetArray("DECInputPointId"))
    to_out = vtk_to_numpy(out.GetFieldData().GetArray("DECOutputPointIds"))
    assert len(to_in) == out.GetNumberOfPoints() and len(to_out) == n
    assert np.array_equal(Pin[to_in], Pout)
    assert np.array_equal(to_out[to_in], np.arange(len(to_in)))
    assert np.all(to_in[to_out] <= np.arange(n))  # the smallest merged id
    assert np.array_equal(Pout[to_out], Pin)  # every input point went to its position
    fout = vtk_to_numpy(out.GetPointData().GetArray("f"))
    assert np.array_equal(fout[to_out], value)  # carried back to every input point
    # Cell data follows the source cells.
    groups_in = vtk_to_numpy(pd.GetCellData().GetArray("GroupIds"))
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    assert np.array_equal(vtk_to_numpy(out.GetCellData().GetArray("GroupIds")),
                          groups_in[source])


# ---------------------------------------------------------------------------
# OBJ welding on v indices, texture coordinates per corner
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name,points,chi,loops", [
    ("spot.obj", 2930, 2, 0),
    ("makehuman-base-hm08.obj", 19158, 280, 28),
])
def test_obj_is_welded_on_v_indices_keeping_corner_uvs(shared_meshes_dir, name, points,
                                                        chi, loops):
    path = dectest.shared_mesh_path(name)
    pd = read_obj_vtk(path)
    V, VT, faces = read_obj_records(path)
    corners = sum(len(f) for f in faces)
    assert pd.GetNumberOfPoints() == corners  # vtkOBJReader: one point per corner
    used_v = np.unique([c[0] for f in faces for c in f])
    assert len(used_v) == points  # SOURCES.md
    out, counts, errors, _ = prepare(pd)
    assert not errors
    assert out.GetNumberOfPoints() == points
    assert counts["NumberOfMergedPoints"] == corners - points
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(out)
    assert complex_.GetEulerCharacteristic() == chi
    assert complex_.GetNumberOfBoundaryLoops() == loops
    assert out.GetPointData().GetTCoords() is not None
    # Every output corner is a corner of its source face: same v position
    # and that corner's own vt (float32, as vtkOBJReader stores them).
    P, T = arrays(out)
    uv = vtk_to_numpy(out.GetCellData().GetArray("CornerTextureCoordinates")).reshape(-1, 3, 2)
    source = vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))
    k = max(len(f) for f in faces)
    fv = np.full((len(faces), k), -1)
    ft = np.full((len(faces), k), -1)
    for i, f in enumerate(faces):
        fv[i, :len(f)] = [c[0] for c in f]
        ft[i, :len(f)] = [c[1] for c in f]
    V32 = V.astype(np.float32).astype(np.float64)
    VT32 = VT.astype(np.float32).astype(np.float64)
    for corner in range(3):
        cand_v = fv[source]  # (F, k) v indices of the source face
        cand_t = ft[source]
        pos_ok = np.all(V32[cand_v] == P[T[:, corner]][:, None, :], axis=2)
        uv_ok = np.all(VT32[cand_t] == uv[:, corner][:, None, :], axis=2)
        assert np.all(np.any(pos_ok & uv_ok & (cand_v >= 0), axis=1))
    # Seams: some welded points carry different uvs at different corners.
    pairs = np.unique(np.column_stack([T.reshape(-1), uv.reshape(-1, 2)]), axis=0)
    assert len(pairs) > points  # more (point, uv) pairs than points


# ---------------------------------------------------------------------------
# options, clean input, bad input
# ---------------------------------------------------------------------------

def test_every_option_off_passes_the_triangles_through():
    P, T = arrays(meshes.icosphere(2))
    T2 = T.copy()
    T2[::3] = T2[::3, ::-1]
    T2 = np.vstack([T2, T2[:4]])  # duplicates
    P2 = np.vstack([P, P[:5], [(9, 9, 9)]])  # coincident and unused points
    pd = polydata(P2, polys=T2)
    options = {step: False for step in STEPS}
    out, counts, errors, warnings = prepare(pd, **options)
    assert not errors and not warnings
    assert all(counts[c] == 0 for c in COUNTS)
    Pout, Tout = arrays(out)
    assert np.array_equal(Pout, P2)
    assert np.array_equal(Tout, T2)


def test_polygons_pass_through_untriangulated_when_asked():
    P = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0, 0), (2, 1, 0)]
    polys = [(0, 1, 2, 3), (1, 4, 5, 2)]
    out, counts, errors, warnings = prepare(polydata(P, polys=polys),
                                            TriangulatePolygons=False)
    assert not errors
    assert cells_of(out) == polys
    assert counts["NumberOfTriangulatedPolygons"] == 0
    assert len(warnings) == 1 and "not triangles" in warnings[0]
    # Strips stay strips (after the polys in cell order), renumbered by merging.
    P2 = P + [(0, 0, 0)]
    pd = polydata(P2, polys=[(0, 1, 2)], strips=[(6, 1, 3, 2)])
    out, counts, errors, _ = prepare(pd, TriangulatePolygons=False)
    assert not errors
    assert out.GetNumberOfPolys() == 1 and out.GetNumberOfStrips() == 1
    strip = vtk_to_numpy(out.GetStrips().GetConnectivityArray()).tolist()
    assert strip == [0, 1, 3, 2]  # point 6 merged into 0; points 4, 5 unused
    assert counts["NumberOfMergedPoints"] == 1 and counts["NumberOfRemovedUnusedPoints"] == 2
    assert list(vtk_to_numpy(out.GetCellData().GetArray("DECInputCellId"))) == [0, 1]


def test_clean_mesh_is_left_alone_silently():
    pd = meshes.icosphere(3)
    out, counts, errors, warnings = prepare(pd)
    assert not errors and not warnings
    assert all(counts[c] == 0 for c in COUNTS)
    P, T = arrays(pd)
    Pout, Tout = arrays(out)
    assert np.array_equal(P, Pout) and np.array_equal(T, Tout)
    assert np.array_equal(vtk_to_numpy(out.GetPointData().GetArray("DECInputPointId")),
                          np.arange(len(P)))


def test_nan_coordinate_is_an_error():
    P, T = arrays(meshes.icosphere(1))
    P[7, 1] = np.nan
    f = vtkdec.vtkDECPrepareMesh()
    f.SetInputData(polydata(P, polys=T))
    out, errors, _ = dectest.run_filter(f)
    assert any("point 7" in e and "NaN" in e for e in errors), errors
    assert out.GetNumberOfPoints() == 0


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_on_an_unused_point_is_removed_and_counted(bad):
    # Issue 7, item 8: RemoveUnusedPoints drops a NaN point no face uses.
    P, T = arrays(meshes.icosphere(1))
    n = len(P)
    P2 = np.vstack([P, [(bad, 0, 0), (1, bad, 2), P[3]]])  # two bad, one coincident
    pd = polydata(P2, polys=T)
    out, counts, errors, warnings = prepare(pd)
    assert not errors, errors
    assert counts["NumberOfRemovedUnusedPoints"] == 2  # the coincident one is merged
    assert counts["NumberOfRemovedNonFinitePoints"] == 2
    assert counts["NumberOfMergedPoints"] == 1
    assert len(warnings) == 1 and "NaN or infinite coordinates: 2" in warnings[0]
    Pout, Tout = arrays(out)
    assert np.array_equal(Pout, P) and np.array_equal(Tout, T)
    to_out = vtk_to_numpy(out.GetFieldData().GetArray("DECOutputPointIds"))
    assert to_out[n] == -1 and to_out[n + 1] == -1 and to_out[n + 2] == 3
    # Merging with a tolerance skips them too.
    out, counts, errors, _ = prepare(pd, Tolerance=1e-6)
    assert not errors and out.GetNumberOfPoints() == n
    assert counts["NumberOfRemovedNonFinitePoints"] == 2


def test_nan_on_a_used_point_is_an_error_naming_it_and_its_cell():
    P, T = arrays(meshes.icosphere(1))
    P = np.vstack([P, [(np.nan, 0, 0)]])  # unused, would be dropped
    P[5, 2] = np.nan  # used
    cell = int(np.flatnonzero((T == 5).any(axis=1))[0])
    out, counts, errors, _ = prepare(polydata(P, polys=T))
    assert errors  # (the executive adds a second one)
    assert "point 5" in errors[0] and "cell %d" % cell in errors[0] and "NaN" in errors[0]
    assert "2 such points" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_nan_on_an_unused_point_is_an_error_when_unused_points_are_kept():
    P, T = arrays(meshes.icosphere(1))
    P = np.vstack([P, [(0, np.nan, 0)]])
    out, _, errors, _ = prepare(polydata(P, polys=T), RemoveUnusedPoints=False)
    assert errors and "point %d" % (len(P) - 1) in errors[0]
    assert "RemoveUnusedPoints" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_empty_input_warns_and_gives_empty_output():
    out, counts, errors, warnings = prepare(polydata(np.zeros((0, 3))))
    assert not errors
    assert len(warnings) == 1 and "no polygons" in warnings[0]
    assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0
    out, counts, errors, warnings = prepare(polydata([(0, 0, 0), (1, 0, 0)], lines=[(0, 1)]))
    assert not errors and len(warnings) == 1
    assert counts["NumberOfRemovedVertsAndLines"] == 1


def test_decedges_and_one_forms_are_not_passed_on():
    pd = meshes.icosphere(1)
    complex_ = vtkdec.vtkDECComplex.GetSharedComplex(pd)
    vtkdec.set_form(pd, "alpha", np.ones(complex_.GetNumberOfEdges()), degree=1)
    assert pd.GetFieldData().GetArray("DECEdges") is not None
    out, _, _, _ = prepare(pd)
    assert out.GetFieldData().GetArray("DECEdges") is None
    assert out.GetFieldData().GetArray("alpha") is None


# ---------------------------------------------------------------------------
# every shared mesh
# ---------------------------------------------------------------------------

def _read_shared(path):
    # OBJ through vtkOBJReader (unwelded when the file has vt), so that the
    # filter's welding is exercised; OFF fan-triangulated by dectest.
    return read_obj_vtk(path) if path.endswith(".obj") else dectest.read_mesh(path)


@pytest.fixture(params=sorted(SOURCES))
def prepared_shared(request, shared_meshes_dir):
    # SOURCES.md describes the files as stored, bow ties included, so the
    # split is off here; test_split_non_manifold_shared_meshes covers it.
    path = dectest.shared_mesh_path(request.param)
    out, counts, errors, _ = prepare(_read_shared(path), SplitNonManifold=False)
    assert not errors, errors
    return request.param, out, counts


def test_shared_mesh_topology_matches_sources(prepared_shared):
    name, out, counts = prepared_shared
    vertices, chi, comps, loops, genus = SOURCES[name]
    P, T = arrays(out)
    assert len(P) == vertices
    assert topology(P, T) == (chi, comps, loops, genus)
    # SOURCES.md: no orientation conflicts, duplicate faces or zero-area triangles.
    assert counts["NumberOfFlippedTriangles"] == 0
    assert counts["NumberOfNonOrientableComponents"] == 0
    assert counts["NumberOfRemovedDuplicateTriangles"] == 0
    assert counts["NumberOfRemovedDegenerateTriangles"] == 0
    _, twice = np.unique(directed_edges(T), axis=0, return_counts=True)
    assert twice.max() == 1


def test_shared_mesh_gauss_bonnet_and_d1_d0(prepared_shared):
    name, out, _ = prepared_shared
    chi = SOURCES[name][1]
    angle = vtkdec.vtkDECAngleDefect()
    angle.SetInputData(out)
    result, errors, _ = dectest.run_filter(angle)
    assert not errors
    total = result.GetFieldData().GetArray("TotalAngleDefect").GetValue(0)
    assert abs(total - 2 * np.pi * chi) < 1e-9
    assert result.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == chi
    ops = vtkdec.operators(out)
    product = sp.csr_matrix(ops.d1 @ ops.d0)
    product.eliminate_zeros()
    assert product.nnz == 0


# ---------------------------------------------------------------------------
# the ParaView proxy
# ---------------------------------------------------------------------------

_PVPYTHON_SCRIPT = r"""
import sys
from paraview.simple import Cylinder, LoadPlugin
from paraview import servermanager as sm
LoadPlugin(sys.argv[1], ns=globals())
# vtkCylinderSource: 8 side quads and two octagonal caps, each cap with its own
# copies of the rim points.
cylinder = Cylinder(Resolution=8, Capping=1)
f = DECPrepareMesh(Input=cylinder)
proxy = f.SMProxy
assert proxy.GetXMLLabel() == "DEC Prepare Mesh", proxy.GetXMLLabel()
assert proxy.GetDocumentation().GetDescription()
expected = {"TriangulatePolygons": 1, "MergePoints": 1, "Tolerance": 0.0,
            "RemoveDegenerateTriangles": 1, "RemoveDuplicateTriangles": 1,
            "SplitNonManifold": 1, "OrientConsistently": 1, "RemoveUnusedPoints": 1}
for name, default in expected.items():
    prop = proxy.GetProperty(name)
    assert prop is not None, name
    assert prop.GetDocumentation() is not None and prop.GetDocumentation().GetDescription(), name
    assert f.GetPropertyValue(name) == default, (name, f.GetPropertyValue(name))
hints = proxy.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
# A plain ShowInMenu: Plugin/DECFiltersMenu.xml places it, first, in Filters > DEC.
assert menu is not None and menu.GetAttribute("category") is None
f.UpdatePipeline()
out = sm.Fetch(f)
fd = out.GetFieldData()
count = lambda data, name: data.GetFieldData().GetArray(name).GetValue(0)
assert count(out, "NumberOfMergedPoints") == 16, count(out, "NumberOfMergedPoints")
assert count(out, "NumberOfTriangulatedPolygons") == 10
assert out.GetNumberOfPoints() == 16 and out.GetNumberOfPolys() == 8 * 2 + 2 * 6
f.MergePoints = 0
f.UpdatePipeline()
out = sm.Fetch(f)
assert count(out, "NumberOfMergedPoints") == 0 and out.GetNumberOfPoints() == 32
print("OK")
"""


def test_paraview_proxy(run_pvpython):
    result = run_pvpython(_PVPYTHON_SCRIPT, 'prepare_proxy.py')
    assert result.returncode == 0 and "OK" in result.stdout, result.stdout + result.stderr
