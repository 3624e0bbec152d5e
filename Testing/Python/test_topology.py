"""vtkDECTopology: counts, components, genus, Betti numbers, orientation and quality arrays.

Every reference is computed here from the points and triangles with numpy and
scipy (edge table by np.unique, components by scipy.sparse.csgraph, angles by
arccos, orientation by a breadth-first flip, fans by a per-vertex search, Betti
numbers from numpy.linalg.matrix_rank of the dense d0 and d1), never from the
filter's own code. The shared third-party meshes are compared with SOURCES.md.

Components and orientability use the private union-find vtkDECParitySets, fans a
join of each vertex's corners, all through the core's MeshDefects().
"""
import os
import sys
import textwrap

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkFiltersCore import vtkCleanPolyData

import dectest


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------

def topology(pd, **options):
    f = vtkdec.vtkDECTopology()
    f.SetInputData(pd)
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    return dectest.run_filter(f)


def field(out, name):
    array = out.GetFieldData().GetAbstractArray(name)
    assert array is not None, name
    assert array.GetNumberOfTuples() == 1, name
    if array.GetNumberOfComponents() == 1:
        return array.GetValue(0) if hasattr(array, "GetValue") else array.GetVariantValue(0)
    return tuple(array.GetComponent(0, c) for c in range(array.GetNumberOfComponents()))


def summary(out):
    return out.GetFieldData().GetAbstractArray("Summary").GetValue(0)


def edge_array(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name))


def point_array(out, name):
    return vtk_to_numpy(out.GetPointData().GetArray(name))


def cell_array(out, name, offset=0):
    return vtk_to_numpy(out.GetCellData().GetArray(name))[offset:]


class Reference:
    """Independent topology of (points, triangles)."""

    def __init__(self, points, triangles):
        self.P = np.asarray(points, dtype=float)
        self.T = np.asarray(triangles, dtype=np.int64)
        T = self.T
        nv = len(self.P)
        half = np.concatenate([T[:, [1, 2]], T[:, [2, 0]], T[:, [0, 1]]])  # opposite corner k
        self.corner_of_half = np.concatenate([np.arange(len(T)) * 3 + k for k in range(3)])
        lo, hi = half.min(axis=1), half.max(axis=1)
        keys, inverse, counts = np.unique(lo * nv + hi, return_inverse=True, return_counts=True)
        self.edges = np.stack([keys // nv, keys % nv], axis=1)
        self.half_edge = inverse            # edge of each half-edge
        self.half_sign = np.where(half[:, 0] == lo, 1, -1)  # +1 where the triangle runs i -> j
        self.degree = counts
        self.referenced = np.zeros(nv, bool)
        self.referenced[T.ravel()] = True
        self.V, self.E, self.F = int(self.referenced.sum()), len(self.edges), len(T)
        self.chi = self.V - self.E + self.F

    # --- combinatorics ---------------------------------------------------
    def components(self):
        nv = len(self.P)
        g = sp.coo_matrix((np.ones(self.E), (self.edges[:, 0], self.edges[:, 1])), shape=(nv, nv))
        _, labels = connected_components(g, directed=False)
        roots = {}
        out = np.full(nv, -1)
        for v in range(nv):
            if self.referenced[v]:
                out[v] = roots.setdefault(labels[v], len(roots))
        return out, len(roots)

    def boundary_loops(self):
        nv = len(self.P)
        b = self.edges[self.degree == 1]
        if len(b) == 0:
            return 0
        g = sp.coo_matrix((np.ones(len(b)), (b[:, 0], b[:, 1])), shape=(nv, nv))
        _, labels = connected_components(g, directed=False)
        return len(np.unique(labels[np.unique(b.ravel())]))

    def triangles_of_edge(self):
        lists = [[] for _ in range(self.E)]
        for h, e in enumerate(self.half_edge):
            lists[e].append((self.corner_of_half[h] // 3, self.half_sign[h]))
        return lists

    def orientable_and_conflicts(self):
        """Breadth-first flips across edges with two triangles."""
        lists = self.triangles_of_edge()
        neighbours = [[] for _ in range(self.F)]
        for items in lists:
            if len(items) == 2:
                (t1, s1), (t2, s2) = items
                neighbours[t1].append((t2, int(s1 == s2)))
                neighbours[t2].append((t1, int(s1 == s2)))
        flip = [-1] * self.F
        orientable = True
        for start in range(self.F):
            if flip[start] >= 0:
                continue
            flip[start] = 0
            queue = [start]
            while queue:
                t = queue.pop()
                for n, parity in neighbours[t]:
                    want = flip[t] ^ parity
                    if flip[n] < 0:
                        flip[n] = want
                        queue.append(n)
                    elif flip[n] != want:
                        orientable = False
        conflicts = 0
        for items in lists:
            signs = [s for _, s in items]
            conflicts += int(signs.count(1) > 1) + int(signs.count(-1) > 1)
        return orientable, conflicts

    def fans(self):
        """Number of groups of each vertex's triangles connected through shared edges."""
        nv = len(self.P)
        at = [[] for _ in range(nv)]
        for t, tri in enumerate(self.T):
            for v in tri:
                at[v].append(t)
        result = np.zeros(nv, int)
        for v in range(nv):
            tris = at[v]
            seen, groups = set(), 0
            for t in tris:
                if t in seen:
                    continue
                groups += 1
                stack = [t]
                seen.add(t)
                while stack:
                    a = stack.pop()
                    for b in tris:
                        if b not in seen and len(set(self.T[a]) & set(self.T[b])) == 2:
                            seen.add(b)
                            stack.append(b)
            result[v] = groups
        return result

    def dense_betti(self, pd):
        ops = vtkdec.operators(pd)
        r0 = np.linalg.matrix_rank(ops.d0.toarray()) if self.E else 0
        r1 = np.linalg.matrix_rank(ops.d1.toarray()) if self.F else 0
        return self.V - r0, self.E - r0 - r1, self.F - r1

    # --- geometry --------------------------------------------------------
    def corner_geometry(self):
        P, T = self.P, self.T
        cos, cot, angle = [], [], []
        for k in range(3):
            u = P[T[:, (k + 1) % 3]] - P[T[:, k]]
            w = P[T[:, (k + 2) % 3]] - P[T[:, k]]
            d = np.einsum("ij,ij->i", u, w)
            n = np.linalg.norm(np.cross(u, w), axis=1)
            c = d / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
            angle.append(np.arccos(np.clip(c, -1.0, 1.0)))
            cot.append(d / n)
        return np.stack(angle, 1), np.stack(cot, 1)

    def cotan_weights(self):
        _, cot = self.corner_geometry()
        w = np.zeros(self.E)
        np.add.at(w, self.half_edge, 0.5 * cot.T.ravel())
        return w

    def opposite_angle_sums(self):
        angle, _ = self.corner_geometry()
        s = np.zeros(self.E)
        np.add.at(s, self.half_edge, angle.T.ravel())
        return s


def reference(pd):
    return Reference(*meshes.to_arrays(pd))


# ---------------------------------------------------------------------------
# small constructed meshes
# ---------------------------------------------------------------------------

RNG = np.random.default_rng(20241213)


def random_points(n):
    return RNG.normal(size=(n, 3))


def two_spheres():
    p, t = meshes.to_arrays(meshes.icosphere(1))
    return meshes.from_arrays(np.vstack([p, p + [3.0, 0, 0]]), np.vstack([t, t + len(p)]))


def spheres_sharing_a_vertex():
    p, t = meshes.to_arrays(meshes.icosphere(1))
    a, b = int(np.argmax(p[:, 0])), int(np.argmin(p[:, 0]))
    t2 = t + len(p)
    t2[t2 == len(p) + b] = a
    points = np.vstack([p, p + [2.0 * p[a, 0] - p[b, 0], 0, 0]])
    return meshes.from_arrays(points, np.vstack([t, t2]))


def bow_tie():
    return meshes.from_arrays([[0, 0, 0], [1, 0.5, 0], [1, -0.5, 0], [-1, 0.5, 0], [-1, -0.5, 0]],
                              [[0, 2, 1], [0, 3, 4]])


def book():
    """Three triangles on the edge (0, 1): a non-manifold edge."""
    return meshes.from_arrays([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]],
                              [[0, 1, 2], [1, 0, 3], [0, 1, 4]])


def moebius(n=12, width=0.3):
    i = np.arange(n)
    theta = 2 * np.pi * i / n
    phi = theta / 2
    centre = np.stack([np.cos(theta), np.sin(theta), 0 * theta], 1)
    direction = np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta), np.sin(phi)], 1)
    points = np.empty((2 * n, 3))
    points[0::2] = centre + width * direction   # top(i) = 2 i
    points[1::2] = centre - width * direction   # bottom(i) = 2 i + 1
    tris = []
    for k in range(n):
        a, b = 2 * k, 2 * k + 1
        if k < n - 1:
            c, d = 2 * k + 3, 2 * k + 2          # bottom(k+1), top(k+1)
        else:
            c, d = 0, 1                          # the half twist: top(0) below, bottom(0) above
        tris += [[a, b, c], [a, c, d]]
    return meshes.from_arrays(points, tris)


def flipped_sphere():
    p, t = meshes.to_arrays(meshes.icosphere(2))
    t = t.copy()
    t[7] = t[7, ::-1]
    return meshes.from_arrays(p, t)


def projective_plane():
    """The 6-vertex real projective plane (hemi-icosahedron), random coordinates."""
    tris = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1],
            [1, 2, 4], [2, 3, 5], [3, 4, 1], [4, 5, 2], [5, 1, 3]]
    return meshes.from_arrays(random_points(6), tris)


def klein_triangles(n=6, m=5):
    def vid(i, j):
        i %= n
        return i * m + (j % m)
    tris = []
    for i in range(n):
        for j in range(m):
            if i < n - 1:
                a, b, c, d = vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)
            else:  # glue the last column to the first one reflected: a Klein bottle
                a, b, c, d = vid(i, j), vid(0, -j), vid(0, -(j + 1)), vid(i, j + 1)
            tris += [[a, b, c], [a, c, d]]
    return n * m, tris


def klein_bottle():
    nv, tris = klein_triangles()
    return meshes.from_arrays(random_points(nv), tris)


def klein_bottle_with_a_tetrahedron():
    """A tetrahedron sharing an edge with a Klein bottle: b2 = 1 (only the tetrahedron)."""
    nv, tris = klein_triangles()
    v0, v1 = tris[0][0], tris[0][1]
    x, y = nv, nv + 1
    tris = tris + [[v0, v1, x], [v0, x, y], [v0, y, v1], [v1, y, x]]
    return meshes.from_arrays(random_points(nv + 2), tris)


def theta_complex():
    """Three disks glued along one circle: b = (1, 0, 2)."""
    tris = []
    for apex in (3, 4, 5):
        tris += [[0, 1, apex], [1, 2, apex], [2, 0, apex]]
    return meshes.from_arrays(random_points(6), tris)


def tetrahedra_sharing_an_edge():
    tris = [[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2],
            [0, 1, 4], [0, 4, 5], [0, 5, 1], [1, 5, 4]]
    return meshes.from_arrays(random_points(6), tris)


def with_a_dangling_triangle(pd):
    """A closed mesh with one extra triangle on one of its edges (non-manifold edge)."""
    p, t = meshes.to_arrays(pd)
    a, b = t[0, 0], t[0, 1]
    return meshes.from_arrays(np.vstack([p, [[5.0, 5.0, 5.0]]]), np.vstack([t, [[a, b, len(p)]]]))


# name: (builder, components, boundary loops, genus, manifold, orientable, consistent, betti)
SMALL = {
    "two_spheres": (two_spheres, 2, 0, 0, 1, 1, 1, (2, 0, 2)),
    "spheres_sharing_a_vertex": (spheres_sharing_a_vertex, 1, 0, -1, 0, 1, 1, (1, 0, 2)),
    "bow_tie": (bow_tie, 1, 1, -1, 0, 1, 1, (1, 0, 0)),
    "book": (book, 1, 1, -1, 0, 1, 0, (1, 0, 0)),  # one boundary graph through 0 and 1
    "moebius": (moebius, 1, 1, -1, 1, 0, 0, (1, 1, 0)),
    "flipped_sphere": (flipped_sphere, 1, 0, 0, 1, 1, 0, (1, 0, 1)),
    "projective_plane": (projective_plane, 1, 0, -1, 1, 0, 0, (1, 0, 0)),
    "klein_bottle": (klein_bottle, 1, 0, -1, 1, 0, 0, (1, 1, 0)),
    "klein_bottle_with_a_tetrahedron": (klein_bottle_with_a_tetrahedron, 1, 0, -1, 0, 0, 0,
                                        (1, 1, 1)),
    "theta_complex": (theta_complex, 1, 0, -1, 0, 1, 0, (1, 0, 2)),
    "tetrahedra_sharing_an_edge": (tetrahedra_sharing_an_edge, 1, 0, -1, 0, 1, 0, (1, 0, 2)),
    "torus_with_a_dangling_triangle": (lambda: with_a_dangling_triangle(meshes.torus(n_major=12, n_minor=6)),
                                       1, 1, -1, 0, 1, 0, (1, 2, 1)),
}

# name: (builder, genus, boundary loops, betti)
GENERATED = {
    "icosphere": (lambda: meshes.icosphere(3), 0, 0, (1, 0, 1)),
    "torus": (meshes.torus, 1, 0, (1, 2, 1)),
    "hemisphere": (meshes.hemisphere, 0, 1, (1, 0, 0)),
    "disk": (meshes.disk, 0, 1, (1, 0, 0)),
    "obtuse_grid": (meshes.obtuse_grid, 0, 1, (1, 0, 0)),
}


# ---------------------------------------------------------------------------
# generated meshes
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(GENERATED))
def test_counts_genus_and_betti_numbers_of_the_generated_meshes(name):
    build, genus, loops, betti = GENERATED[name]
    pd = build()
    ref = reference(pd)
    out, errors, warnings = topology(pd)
    assert not errors and not warnings
    assert field(out, "NumberOfVertices") == ref.V
    assert field(out, "NumberOfEdges") == ref.E
    assert field(out, "NumberOfTriangles") == ref.F
    assert field(out, "EulerCharacteristic") == ref.chi
    assert field(out, "NumberOfComponents") == 1
    assert field(out, "BoundaryLoops") == loops == ref.boundary_loops()
    assert field(out, "Genus") == genus
    assert field(out, "BettiNumbers") == betti
    assert (field(out, "IsManifold"), field(out, "IsOrientable"),
            field(out, "IsConsistentlyOriented")) == (1, 1, 1)
    assert field(out, "NumberOfBoundaryEdges") == int((ref.degree == 1).sum())
    assert field(out, "NumberOfNonManifoldEdges") == 0
    assert field(out, "NumberOfNonManifoldVertices") == 0
    text = summary(out)
    assert "genus %d" % genus in text and "chi %d" % ref.chi in text
    assert "V %d, E %d, F %d" % (ref.V, ref.E, ref.F) in text


@pytest.mark.parametrize("name", ["icosphere", "torus", "hemisphere", "disk"])
def test_betti_numbers_equal_the_ranks_of_d0_and_d1(name):
    small = {"icosphere": lambda: meshes.icosphere(2),
             "torus": lambda: meshes.torus(n_major=16, n_minor=8),
             "hemisphere": lambda: meshes.hemisphere(2), "disk": lambda: meshes.disk(4, 6)}
    pd = small[name]()
    out, _, _ = topology(pd)
    assert field(out, "BettiNumbers") == reference(pd).dense_betti(pd)


@pytest.mark.parametrize("name", sorted(GENERATED))
def test_valence_sums_to_twice_the_edges_and_regular_means_6_inside_4_on_the_boundary(name):
    pd = GENERATED[name][0]()
    ref = reference(pd)
    out, _, _ = topology(pd)
    valence = point_array(out, "Valence")
    expected = np.bincount(ref.edges.ravel(), minlength=len(ref.P))
    np.testing.assert_array_equal(valence, expected)
    assert valence.sum() == 2 * ref.E
    boundary = np.zeros(len(ref.P), bool)
    boundary[ref.edges[ref.degree == 1].ravel()] = True
    np.testing.assert_array_equal(point_array(out, "IsBoundary"), boundary)
    np.testing.assert_array_equal(point_array(out, "IsRegular"),
                                  np.where(boundary, expected == 4, expected == 6))
    assert field(out, "MeanValence") == pytest.approx(2 * ref.E / ref.V, rel=1e-14)
    np.testing.assert_array_equal(point_array(out, "IsNonManifold"), 0)
    np.testing.assert_array_equal(point_array(out, "ComponentId"), 0)


@pytest.mark.parametrize("name", ["obtuse_grid", "torus", "hemisphere", "icosphere"])
def test_edge_arrays_match_numpy(name):
    pd = GENERATED[name][0]()
    ref = reference(pd)
    out, _, _ = topology(pd)
    np.testing.assert_array_equal(edge_array(out, "DECEdges"), ref.edges)
    w = ref.cotan_weights()
    weight = edge_array(out, "CotanWeight")
    np.testing.assert_allclose(weight, w, rtol=1e-12, atol=1e-12)
    # the circumcentric Hodge star *1 is the same number
    np.testing.assert_allclose(weight, vtkdec.operators(pd).star1.diagonal(), rtol=1e-10, atol=1e-13)
    clear = np.abs(w) > 1e-9
    np.testing.assert_array_equal(edge_array(out, "CotanWeightSign")[clear], np.sign(w[clear]))
    sums = ref.opposite_angle_sums()
    delaunay = np.where(ref.degree == 1, sums <= np.pi / 2, sums <= np.pi)
    np.testing.assert_array_equal(edge_array(out, "EdgeIsLocallyDelaunay")[clear], delaunay[clear])
    np.testing.assert_array_equal(edge_array(out, "EdgeIsBoundary"), ref.degree == 1)
    np.testing.assert_array_equal(edge_array(out, "EdgeIsNonManifold"), ref.degree > 2)
    np.testing.assert_array_equal(edge_array(out, "EdgeIsOrientationConflict"), 0)
    # weights within 1e-12 of 0 (cocircular pairs, e.g. the torus's trapezoids) count as 0
    np.testing.assert_array_equal(edge_array(out, "CotanWeightSign")[~clear],
                                  np.where(np.abs(w[~clear]) <= 1e-12, 0, np.sign(w[~clear])))
    negative = w < -1e-12
    assert field(out, "NumberOfNonDelaunayInteriorEdges") == int((negative & (ref.degree == 2)).sum())
    assert field(out, "NumberOfNonDelaunayEdges") == int(negative.sum())
    if name == "obtuse_grid":
        assert (w < 0).sum() > 100  # the mesh is built to be non-Delaunay


def test_triangle_arrays_match_numpy_and_skip_verts_and_lines():
    pd = meshes.obtuse_grid()
    ref = reference(pd)
    # Two vertex cells first: triangle t becomes cell 2 + t.
    verts = vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(0)
    verts.InsertNextCell(1)
    verts.InsertCellPoint(5)
    pd.SetVerts(verts)
    out, errors, warnings = topology(pd)
    assert not errors and not warnings
    angle, cot = ref.corner_geometry()
    degrees = np.degrees(angle)
    np.testing.assert_allclose(cell_array(out, "MinimumAngle", 2), degrees.min(1), atol=1e-6)
    np.testing.assert_allclose(cell_array(out, "MaximumAngle", 2), degrees.max(1), atol=1e-6)
    P, T = ref.P, ref.T
    area = 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1)
    np.testing.assert_allclose(cell_array(out, "Area", 2), area, rtol=1e-13)
    np.testing.assert_array_equal(cell_array(out, "IsObtuse", 2), degrees.max(1) > 90)
    np.testing.assert_array_equal(cell_array(out, "IsWellCentered", 2), degrees.max(1) < 90)
    for name in ("MinimumAngle", "IsObtuse", "Area"):
        np.testing.assert_array_equal(cell_array(out, name)[:2], 0)
    np.testing.assert_array_equal(cell_array(out, "ComponentId")[:2], -1)
    area_array = out.GetCellData().GetArray("Area")
    assert area_array.GetInformation().Get(vtkdec.vtkDECComplex.FORM_DEGREE()) == 2
    assert field(out, "NumberOfObtuseTriangles") == int((degrees.max(1) > 90).sum())
    lo, hi = field(out, "AngleRange")
    assert lo == pytest.approx(degrees.min(), abs=1e-6) and hi == pytest.approx(degrees.max(), abs=1e-6)


def test_a_right_triangle_is_neither_obtuse_nor_well_centered():
    # A unit square split along its diagonal: both triangles are right, the
    # diagonal's opposite angles sum to exactly 180 degrees.
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]])
    out, _, _ = topology(pd)
    np.testing.assert_array_equal(cell_array(out, "IsObtuse"), 0)
    np.testing.assert_array_equal(cell_array(out, "IsWellCentered"), 0)
    edges = edge_array(out, "DECEdges").tolist()
    diagonal = edges.index([0, 2])
    assert edge_array(out, "CotanWeightSign")[diagonal] == 0
    assert edge_array(out, "EdgeIsLocallyDelaunay")[diagonal] == 1


# ---------------------------------------------------------------------------
# constructed meshes: components, non-manifold, non-orientable
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(SMALL))
def test_small_meshes_against_expected_values_and_references(name):
    build, ncomp, loops, genus, manifold, orientable, consistent, betti = SMALL[name]
    pd = build()
    ref = reference(pd)
    out, errors, _ = topology(pd)
    assert not errors
    components, count = ref.components()
    assert field(out, "NumberOfComponents") == ncomp == count
    np.testing.assert_array_equal(point_array(out, "ComponentId"), components)
    assert field(out, "BoundaryLoops") == loops == ref.boundary_loops()
    assert field(out, "EulerCharacteristic") == ref.chi
    assert field(out, "Genus") == genus
    ref_orientable, conflicts = ref.orientable_and_conflicts()
    assert field(out, "IsOrientable") == orientable == int(ref_orientable)
    assert field(out, "NumberOfOrientationConflicts") == conflicts
    assert field(out, "IsConsistentlyOriented") == consistent == int(conflicts == 0)
    fans = ref.fans()
    on_nm_edge = np.zeros(len(ref.P), bool)
    on_nm_edge[ref.edges[ref.degree > 2].ravel()] = True
    nonmanifold = (fans > 1) | on_nm_edge
    np.testing.assert_array_equal(point_array(out, "IsNonManifold"), nonmanifold)
    assert field(out, "NumberOfNonManifoldVertices") == int(nonmanifold.sum())
    assert field(out, "IsManifold") == manifold == int(not nonmanifold.any())
    np.testing.assert_array_equal(edge_array(out, "EdgeIsNonManifold"), ref.degree > 2)
    assert field(out, "BettiNumbers") == betti == ref.dense_betti(pd)
    if genus < 0:
        reason = "non-manifold" if not manifold else "non-orientable"
        assert "genus n/a (%s)" % reason in summary(out)


def test_genus_sums_over_components():
    # a sphere (genus 0), a torus (1) and a disk: genus 1, 3 components, 1 loop
    parts = [meshes.icosphere(1), meshes.torus(n_major=24, n_minor=12), meshes.disk(3, 6)]
    points, tris, n = [], [], 0
    for k, part in enumerate(parts):
        p, t = meshes.to_arrays(part)
        points.append(p + [4.0 * k, 0, 0])
        tris.append(t + n)
        n += len(p)
    pd = meshes.from_arrays(np.vstack(points), np.vstack(tris))
    out, _, _ = topology(pd)
    assert field(out, "NumberOfComponents") == 3
    assert field(out, "Genus") == 1
    assert field(out, "BoundaryLoops") == 1
    assert field(out, "BettiNumbers") == (3, 2, 2)
    assert "3 components" in summary(out)
    np.testing.assert_array_equal(np.unique(cell_array(out, "ComponentId")), [0, 1, 2])


def test_the_stored_orientation_does_not_decide_orientability():
    pd = flipped_sphere()
    out, _, _ = topology(pd)
    assert field(out, "IsOrientable") == 1 and field(out, "Genus") == 0
    assert field(out, "IsConsistentlyOriented") == 0
    conflict = edge_array(out, "EdgeIsOrientationConflict")
    assert conflict.sum() == 3  # the three edges of the flipped triangle
    ref = reference(pd)
    flipped_edges = set(map(tuple, np.sort(ref.T[7][[[0, 1], [1, 2], [2, 0]]], axis=1)))
    assert set(map(tuple, ref.edges[conflict == 1])) == flipped_edges
    assert "not consistently oriented" in summary(out)


def test_isolated_points_are_reported_but_not_counted():
    p, t = meshes.to_arrays(meshes.icosphere(1))
    pd = meshes.from_arrays(np.vstack([p, [[9.0, 9.0, 9.0]]]), t)
    out, errors, warnings = topology(pd)
    assert not errors and any("used by no triangle" in w for w in warnings)
    assert field(out, "NumberOfVertices") == len(p)
    assert field(out, "NumberOfIsolatedVertices") == 1
    assert field(out, "EulerCharacteristic") == 2
    assert point_array(out, "ComponentId")[-1] == -1
    assert point_array(out, "Valence")[-1] == 0 and point_array(out, "IsRegular")[-1] == 0
    assert field(out, "BettiNumbers") == reference(pd).dense_betti(pd) == (1, 0, 1)
    assert "(+1 isolated)" in summary(out)


def test_zero_area_triangle_warns_and_zeroes_its_cotan_weights():
    # triangle 2 is flat: points 0, 1, 2 are collinear
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 1, 0]],
                            [[0, 1, 3], [1, 2, 3], [0, 2, 1]])
    out, errors, warnings = topology(pd)
    assert not errors
    assert any("zero area" in w and "triangle 2" in w for w in warnings)
    assert field(out, "NumberOfDegenerateTriangles") == 1
    edges = edge_array(out, "DECEdges").tolist()
    weight = edge_array(out, "CotanWeight")
    sign = edge_array(out, "CotanWeightSign")
    assert np.all(np.isfinite(weight))
    for e in ([0, 1], [1, 2], [0, 2]):
        assert weight[edges.index(e)] == 0 and sign[edges.index(e)] == 0
    # the other edges keep their weights: edge (1, 3) sees two 45-degree corners
    assert weight[edges.index([1, 3])] == pytest.approx(1.0)
    assert sign[edges.index([1, 3])] == 1
    # the flat triangle has angles 0, 0, 180, and the range covers it
    assert cell_array(out, "MaximumAngle")[2] == pytest.approx(180.0)
    assert cell_array(out, "MinimumAngle")[2] == pytest.approx(0.0)
    assert field(out, "AngleRange") == pytest.approx((0.0, 180.0))
    assert "angles 0 to 180 deg" in summary(out)
    for name in ("CotanWeight", "MinimumAngle", "MaximumAngle", "Area"):
        data = out.GetFieldData().GetArray(name) or out.GetCellData().GetArray(name)
        assert np.all(np.isfinite(vtk_to_numpy(data)))


def corner_angles_degrees(P, T):
    """Corner angles of every triangle, by atan2(|u x w|, u . w) at each corner."""
    P, T = np.asarray(P, float), np.asarray(T)
    angles = np.empty(T.shape)
    for k in range(3):
        u = P[T[:, (k + 1) % 3]] - P[T[:, k]]
        w = P[T[:, (k + 2) % 3]] - P[T[:, k]]
        angles[:, k] = np.arctan2(np.linalg.norm(np.cross(u, w), axis=1),
                                  np.einsum("ij,ij->i", u, w))
    return np.degrees(angles)


@pytest.mark.parametrize("height", [0.0, 1e-13, 1e-7, 1e-3])
def test_needle_angle_range_reaches_180_degrees(height):
    # Issue 7, item 8: a needle printed "angles 0.00 to 0.00 deg". Its true
    # range is about 0 to 180 (exactly so when the corners are collinear,
    # a zero-area triangle, which is also reported as such).
    P = [[0, 0, 0], [2, 0, 0], [1, height, 0]]
    out, errors, warnings = topology(meshes.from_arrays(P, [[0, 1, 2]]))
    assert not errors
    degrees = corner_angles_degrees(P, [[0, 1, 2]])
    lo, hi = field(out, "AngleRange")
    assert lo == pytest.approx(degrees.min(), abs=1e-9)
    assert hi == pytest.approx(degrees.max(), abs=1e-9)
    assert hi > 179.0
    assert "angles %.3g to %.3g deg" % (degrees.min(), degrees.max()) in summary(out)
    degenerate = field(out, "NumberOfDegenerateTriangles")
    assert degenerate == (1 if height < 2e-12 else 0)  # 2 A <= 1e-12 l_max^2
    assert any("zero area" in w for w in warnings) == (degenerate == 1)


def test_angle_range_is_over_every_triangle():
    # A perturbed disk plus a flat and a nearly flat triangle hung on its rim.
    P, T = meshes.to_arrays(meshes.disk())
    rng = np.random.default_rng(7)
    P = P + 0.02 * rng.standard_normal(P.shape)
    rim = int(np.argmax(np.linalg.norm(P[:, :2], axis=1)))
    far = P[rim] * 1.5
    P2 = np.vstack([P, [far, 2 * far - P[rim], far + [0, 1e-4, 0]]])
    n = len(P)
    T2 = np.vstack([T, [[rim, n, n + 1], [rim, n + 1, n + 2]]])
    out, errors, _ = topology(meshes.from_arrays(P2, T2))
    assert not errors
    degrees = corner_angles_degrees(P2, T2)
    np.testing.assert_allclose(cell_array(out, "MinimumAngle"), degrees.min(1), atol=1e-9)
    np.testing.assert_allclose(cell_array(out, "MaximumAngle"), degrees.max(1), atol=1e-9)
    lo, hi = field(out, "AngleRange")
    assert lo == pytest.approx(degrees.min(), abs=1e-9)
    assert hi == pytest.approx(degrees.max(), abs=1e-9)
    assert "angles %.3g to %.3g deg" % (degrees.min(), degrees.max()) in summary(out)
    # Without the two hung triangles the range is the disk's own.
    out, _, _ = topology(meshes.from_arrays(P, T))
    degrees = corner_angles_degrees(P, T)
    assert field(out, "AngleRange") == pytest.approx((degrees.min(), degrees.max()), abs=1e-9)
    assert 10 < degrees.min() < degrees.max() < 170


def test_rank_budget_exceeded_gives_minus_one_and_a_warning():
    pd = theta_complex()
    out, errors, warnings = topology(pd, MaximumRankWork=0)
    assert not errors
    assert any("MaximumRankWork" in w for w in warnings)
    assert field(out, "BettiNumbers") == (1, -1, -1)
    out, _, warnings = topology(pd)
    assert field(out, "BettiNumbers") == (1, 0, 2)
    # surfaces need no elimination at all
    out, _, warnings = topology(meshes.torus(), MaximumRankWork=0)
    assert field(out, "BettiNumbers") == (1, 2, 1) and not warnings


def test_running_twice_replaces_the_arrays():
    once, _, _ = topology(meshes.torus())
    twice, errors, _ = topology(once)
    assert not errors
    for data in ("GetFieldData", "GetPointData", "GetCellData"):
        a, b = getattr(once, data)(), getattr(twice, data)()
        assert a.GetNumberOfArrays() == b.GetNumberOfArrays()
    assert summary(once) == summary(twice)


def test_no_triangles_warns_and_passes_the_input():
    pd = vtkPolyData()
    points = vtkPoints()
    points.InsertNextPoint(0, 0, 0)
    pd.SetPoints(points)
    out, errors, warnings = topology(pd)
    assert not errors and warnings
    assert out.GetNumberOfPoints() == 1


def test_polygons_are_an_error():
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2]])
    quad = vtkCellArray()
    quad.InsertNextCell(4)
    for i in range(4):
        quad.InsertCellPoint(i)
    pd.SetPolys(quad)
    _, errors, _ = topology(pd)
    assert errors and "Triangulate" in errors[0]


# ---------------------------------------------------------------------------
# the shared third-party meshes (SOURCES.md)
# ---------------------------------------------------------------------------

# file: (chi, components, boundary loops, genus (-1: n/a), manifold, obtuse, non-Delaunay
#        interior edges, min angle, max angle), as in SOURCES.md; tref.off after merging.
# Obtuse and non-Delaunay counts are those of the fan triangulation for polygon files;
# makehuman's obtuse count is left out (see test_makehuman_right_triangles_are_not_obtuse).
SOURCES = {
    "double-torus-3-holes.off": (-5, 1, 3, 2, 1, 236, 104, 0.08, 179.52),
    "tref.off": (0, 1, 2, 0, 1, 296, 86, 19.69, 102.30),
    "nefertiti-face.off": (1, 1, 1, 0, 1, 149, 35, 10.59, 136.56),
    "eight.off": (-2, 1, 0, 2, 1, 342, 161, 5.03, 167.81),
    "sphere.obj": (2, 1, 0, 0, 1, 0, 0, 54.07, 71.85),
    "hand_lowres.obj": (1, 1, 1, 0, 1, 368, 159, 13.94, 117.60),
    "torus.obj": (0, 1, 0, 1, 1, 2304, 1152, 36.85, 91.86),
    "spot.obj": (2, 1, 0, 0, 1, 851, 269, 10.21, 131.72),
    "fertility.off": (-6, 1, 0, 4, 1, 3816, 1434, 5.43, 167.64),
    "makehuman-base-hm08.obj": (280, 154, 28, 0, 1, None, 9079, 2.88, 169.41),
    "sword-quad-dominant.obj": (2, 1, 0, 0, 1, 22363, 11165, 0.02, 179.95),
    "polygon_mesh.off": (-23, 1, 14, -1, 0, 13753, 4864, 0.55, 178.77),
    "stanford-bunny.obj": (-3, 1, 5, 0, 1, 9556, 2118, 0.48, 177.57),
    "nefertiti.obj": (2, 1, 0, 0, 1, 44893, 17878, 0.06, 179.60),
    "koala.obj": (2, 1, 0, 0, 1, 51366, 21622, 0.01, 179.84),
}
# triangle-only files: vertices (used), edges, triangles
COUNTS = {
    "nefertiti-face.off": (299, 860, 562),
    "eight.off": (315, 951, 634),
    "sphere.obj": (642, 1920, 1280),
    "hand_lowres.obj": (810, 2411, 1602),
    "torus.obj": (2304, 6912, 4608),
    "spot.obj": (2930, 8784, 5856),
    "fertility.off": (4494, 13500, 9000),
    "polygon_mesh.off": (16344, 48612, 32245),
    "stanford-bunny.obj": (34834, 104288, 69451),
    "nefertiti.obj": (49971, 149907, 99938),
    "koala.obj": (49999, 149991, 99994),
}


def read_and_merge(path):
    clean = vtkCleanPolyData()
    clean.SetInputData(dectest.read_mesh(path))
    clean.PointMergingOn()
    clean.SetTolerance(0.0)
    clean.Update()
    return clean.GetOutput()


def shared(shared_meshes_dir, name):
    return dectest.shared_mesh_path(name)


@pytest.mark.parametrize("name", sorted(SOURCES))
def test_shared_meshes_match_sources_md(shared_meshes_dir, name):
    pd = read_and_merge(shared(shared_meshes_dir, name))
    out, errors, _ = topology(pd)
    assert not errors
    chi, ncomp, loops, genus, manifold, obtuse, non_delaunay, lo, hi = SOURCES[name]
    assert field(out, "EulerCharacteristic") == chi
    assert field(out, "NumberOfComponents") == ncomp
    assert field(out, "BoundaryLoops") == loops
    assert field(out, "Genus") == genus
    assert field(out, "IsManifold") == manifold
    assert field(out, "IsConsistentlyOriented") == 1  # SOURCES.md: 0 orientation conflicts
    if obtuse is not None:
        assert field(out, "NumberOfObtuseTriangles") == obtuse
    assert field(out, "NumberOfNonDelaunayInteriorEdges") == non_delaunay
    angle_range = field(out, "AngleRange")
    assert round(angle_range[0], 2) == lo and round(angle_range[1], 2) == hi
    if name in COUNTS:
        assert (field(out, "NumberOfVertices"), field(out, "NumberOfEdges"),
                field(out, "NumberOfTriangles")) == COUNTS[name]
    b0, b1, b2 = field(out, "BettiNumbers")
    assert b0 == ncomp and b0 - b1 + b2 == chi
    if genus < 0:
        assert "genus n/a (non-manifold)" in summary(out)
    else:
        assert "genus %d" % genus in summary(out)


def test_polygon_mesh_has_two_bow_tie_vertices(shared_meshes_dir):
    pd = read_and_merge(shared(shared_meshes_dir, "polygon_mesh.off"))
    out, _, _ = topology(pd)
    assert field(out, "NumberOfNonManifoldEdges") == 0
    assert field(out, "NumberOfNonManifoldVertices") == 2  # SOURCES.md: 2 nm verts
    assert field(out, "IsOrientable") == 1


def test_tref_as_stored_is_320_separate_quads(shared_meshes_dir):
    pd = dectest.read_mesh(shared(shared_meshes_dir, "tref.off"))
    out, _, _ = topology(pd)
    assert field(out, "NumberOfComponents") == 320
    assert field(out, "BoundaryLoops") == 320
    assert field(out, "EulerCharacteristic") == 320
    assert field(out, "NumberOfNonDelaunayInteriorEdges") == 86
    assert field(out, "Genus") == 0


def test_makehuman_right_triangles_are_not_obtuse(shared_meshes_dir):
    """SOURCES.md counts 18,639 obtuse fan triangles; 30 of them are right
    triangles (|cot| < 1e-12, the faces of the joint cubes) whose computed cosine
    is negative only by rounding. Here they are neither obtuse nor well-centered."""
    pd = read_and_merge(shared(shared_meshes_dir, "makehuman-base-hm08.obj"))
    out, _, _ = topology(pd)
    ref = reference(pd)
    _, cot = ref.corner_geometry()
    assert int((cot.min(1) < 0).sum()) == 18639
    assert field(out, "NumberOfObtuseTriangles") == int((cot.min(1) < -1e-12).sum()) == 18609


@pytest.mark.parametrize("name", ["nefertiti-face.off", "eight.off", "double-torus-3-holes.off"])
def test_betti_numbers_of_small_shared_meshes_equal_dense_ranks(shared_meshes_dir, name):
    pd = read_and_merge(shared(shared_meshes_dir, name))
    out, _, _ = topology(pd)
    assert field(out, "BettiNumbers") == reference(pd).dense_betti(pd)


# ---------------------------------------------------------------------------
# ParaView
# ---------------------------------------------------------------------------

PVPYTHON_SCRIPT = textwrap.dedent("""
    import sys
    from paraview.simple import LoadPlugin, Sphere, Triangulate, Clean
    from paraview import servermanager
    from paraview import simple
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    mesh = Clean(Input=Triangulate(Input=Sphere(ThetaResolution=16, PhiResolution=16)))
    topo = DECTopology(Input=mesh)
    topo.UpdatePipeline()
    info = topo.GetDataInformation().DataInformation.GetFieldDataInformation()
    array = info.GetArrayInformation("Summary")
    print("INFO", array is not None and "genus 0" in array.GetRangesAsString())
    out = servermanager.Fetch(topo)
    text = out.GetFieldData().GetAbstractArray("Summary").GetValue(0)
    print("FETCH", "chi 2" in text and "genus 0" in text)
    print("GENUS", out.GetFieldData().GetArray("Genus").GetValue(0))
    print("PROPS", sorted(topo.ListProperties()))
    edges = DECEdgeMesh(Input=topo, IncludeDualEdges=1, DualType="Barycentric")
    lines = servermanager.Fetch(edges)
    print("EDGES", lines.GetNumberOfCells() == 2 * out.GetFieldData().GetArray("NumberOfEdges").GetValue(0),
          lines.GetCellData().GetArray("CotanWeight") is not None)
    print("EPROPS", sorted(edges.ListProperties()))
""")


def test_pvpython_shows_the_summary_in_field_data(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, 'topology_pv.py')
    lines = dict(line.split(" ", 1) for line in result.stdout.splitlines() if " " in line)
    assert lines.get("INFO") == "True", result.stdout + result.stderr
    assert lines.get("FETCH") == "True"
    assert lines.get("GENUS") == "0"
    assert lines.get("PROPS") == "['Input', 'MaximumRankWork']"
    assert lines.get("EDGES") == "True True"
    assert lines.get("EPROPS") == "['DualType', 'IncludeDualEdges', 'Input']"


@pytest.mark.parametrize("seed", range(40))
def test_betti_numbers_of_random_complexes_equal_dense_ranks(seed):
    """Random triangles on a few vertices: non-manifold edges and vertices,
    Moebius-like patches and closed pieces in every combination."""
    rng = np.random.default_rng(seed)
    nv = int(rng.integers(4, 12))
    tris = np.array([rng.choice(nv, 3, replace=False) for _ in range(int(rng.integers(1, 40)))])
    pd = meshes.from_arrays(rng.normal(size=(nv, 3)), tris)
    out, errors, _ = topology(pd)
    assert not errors
    assert field(out, "BettiNumbers") == reference(pd).dense_betti(pd)


def test_the_summary_table_on_port_1_holds_chi_genus_and_betti_numbers():
    """A torus: chi 0, genus 1, Betti numbers (1, 2, 1), one row each in the table
    of output port 1, equal to the field data of port 0."""
    topology = vtkdec.vtkDECTopology()
    topology.SetInputData(meshes.torus())
    topology.Update()
    assert topology.GetNumberOfOutputPorts() == 2
    table = topology.GetOutputDataObject(1)
    assert table.IsA("vtkTable")
    names = table.GetColumnByName("Quantity")
    values = table.GetColumnByName("Value")
    rows = {names.GetValue(r): values.GetValue(r) for r in range(table.GetNumberOfRows())}
    assert rows["EulerCharacteristic"] == 0 and rows["Genus"] == 1
    assert (rows["BettiNumbers b0"], rows["BettiNumbers b1"], rows["BettiNumbers b2"]) == (1, 2, 1)
    assert rows["NumberOfComponents"] == 1 and rows["BoundaryLoops"] == 0
    fd = topology.GetOutput(0).GetFieldData()
    assert rows["NumberOfEdges"] == fd.GetArray("NumberOfEdges").GetValue(0)


# ---------------------------------------------------------------------------
# bow ties on manifold edges: fans that only a search around the vertex finds
# ---------------------------------------------------------------------------

TETRA = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]


def _glued(pieces):
    """Closed or open pieces (lists of triangles on local ids 0..) whose vertex 0 is one
    shared point: every edge keeps at most two triangles, so only the fans differ."""
    triangles, next_id = [], 1
    for piece in pieces:
        local = {0: 0}
        for tri in piece:
            row = []
            for v in tri:
                if v not in local:
                    local[v] = next_id
                    next_id += 1
                row.append(local[v])
            triangles.append(row)
    rng = np.random.default_rng(len(pieces))
    return meshes.from_arrays(rng.normal(size=(next_id, 3)), np.array(triangles))


@pytest.mark.parametrize("pieces, bow_tie", [
    ([TETRA, TETRA], True),                   # two closed fans (two cones tip to tip)
    ([TETRA, [(0, 1, 2)]], True),             # a closed fan and an open one
    ([[(0, 1, 2)], [(0, 1, 2)]], True),       # two open fans
    ([TETRA, TETRA, TETRA], True),            # three closed fans
    ([TETRA], False),                         # one closed fan
    ([[(0, 1, 2), (0, 2, 3), (0, 3, 4)]], False),  # one open fan of three triangles
])
def test_bow_tie_on_manifold_edges_is_found(pieces, bow_tie):
    pd = _glued(pieces)
    ref = reference(pd)
    assert ref.degree.max() <= 2  # no edge with three triangles: the fans alone decide
    out, errors, _ = topology(pd)
    assert not errors
    expected = ref.fans() > 1
    assert bool(expected[0]) == bow_tie and not expected[1:].any()
    np.testing.assert_array_equal(point_array(out, "IsNonManifold"), expected)
    assert field(out, "IsManifold") == int(not bow_tie)


def test_fans_of_random_glued_spheres_match_a_search_around_each_vertex():
    # Octahedra glued at random vertices (some twice, some with an extra triangle), and
    # edges with three triangles: every vertex's fan count against the search above.
    rng = np.random.default_rng(7)
    octa = [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 1), (5, 2, 1), (5, 3, 2), (5, 4, 3), (5, 1, 4)]
    triangles, n = [], 0
    for _ in range(40):
        triangles += [[n + a, n + b, n + c] for a, b, c in octa]
        n += 6
    T = np.array(triangles)
    for _ in range(25):  # merge two random vertices of different octahedra
        a, b = rng.choice(n, 2, replace=False)
        if a // 6 != b // 6:
            T[T == b] = a
    extra = [[int(T[t, 0]), int(T[t, 1]), n] for t in rng.choice(len(T), 6, replace=False)]
    T = np.vstack([T, extra])  # a third triangle on six edges, all meeting at point n
    T = T[np.array([len(set(t)) == 3 for t in T])]
    pd = meshes.from_arrays(rng.normal(size=(n + 1, 3)), T)
    ref = reference(pd)
    assert ref.degree.max() > 2 and (ref.fans() > 1).sum() > 3
    out, errors, _ = topology(pd)
    assert not errors
    on_nm_edge = np.zeros(len(ref.P), bool)
    on_nm_edge[ref.edges[ref.degree > 2].ravel()] = True
    np.testing.assert_array_equal(point_array(out, "IsNonManifold"), (ref.fans() > 1) | on_nm_edge)
    bow_ties = np.flatnonzero(ref.fans() > 1)
    assert "%d vertices with more than one fan, first %d" % (len(bow_ties), bow_ties[0]) \
        in summary(out)
