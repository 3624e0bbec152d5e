"""Hodge decomposition of a 1-form on grids of tetrahedra, omega = d alpha + delta beta + h,
with the absolute (tangential) and relative (normal) boundary conditions: the parts sum to
omega and are orthogonal in *1, each is closed / co-closed where it must be, known parts come
back unchanged, the harmonic part of eight random 1-forms spans a space of dimension b1
(absolute) or b2 (relative), with the Betti numbers computed here from the ranks of d0, d1, d2
built from the DECEdges / DECTriangles tables and the tetrahedra; norms, vectors and refused
input."""
import numpy as np
import pytest
import scipy.sparse as sp

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

H = vtkdec.vtkDECVolumeHodgeDecomposition
FIELD = 2  # SetInputArrayToProcess association: field data (1-forms)
ABSOLUTE, RELATIVE = 0, 1

MESHES = {
    "box": lambda: meshes.tetrahedral_box(4, 0.25, 3),
    "tunnel": lambda: meshes.tetrahedral_box_with_tunnel(6, 0.2, 5),
    "cavity": lambda: meshes.tetrahedral_box_with_cavity(6, 0.2, 7),
}
# The Betti numbers (b1, b2) the generators document; asserted against the ranks below.
DOCUMENTED_BETTI = {"box": (0, 0), "tunnel": (1, 0), "cavity": (0, 1)}


def add_field(grid, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    grid.GetFieldData().AddArray(array)
    return array


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def decompose(grid, omega, expect_warnings=False, **settings):
    add_field(grid, "omega", omega)
    h = H()
    h.SetInputData(grid)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    for key, value in settings.items():
        getattr(h, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(h)
    assert not errors, errors
    if not expect_warnings:
        assert not warnings, warnings
    return out


class Complex:
    """The complex of a grid rebuilt here: d0, d1, d2 from the output's DECEdges and
    DECTriangles and the tetrahedra (boundary of [a,b,c,d] = [b,c,d] - [a,c,d] + [a,b,d] -
    [a,b,c]), the boundary from the triangles of one tetrahedron, Betti numbers from ranks."""

    def __init__(self, grid, out):
        self.points, tets = meshes.grid_to_arrays(grid)
        self.edges = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).astype(np.int64)
        self.triangles = vtk_to_numpy(out.GetFieldData().GetArray("DECTriangles")).astype(np.int64)
        nv, ne, nf, nt = len(self.points), len(self.edges), len(self.triangles), len(tets)
        edge_id = {tuple(e): k for k, e in enumerate(self.edges)}
        triangle_id = {tuple(t): k for k, t in enumerate(self.triangles)}
        rows = np.repeat(np.arange(ne), 2)
        self.d0 = sp.csr_matrix((np.tile([-1.0, 1.0], ne), (rows, self.edges.ravel())),
                                shape=(ne, nv))
        r, c, v = [], [], []
        for f, (i, j, k) in enumerate(self.triangles):
            for edge, sign in (((j, k), 1.0), ((i, k), -1.0), ((i, j), 1.0)):
                r.append(f), c.append(edge_id[edge]), v.append(sign)
        self.d1 = sp.csr_matrix((v, (r, c)), shape=(nf, ne))
        r, c, v = [], [], []
        for t, tet in enumerate(tets):
            for k in range(4):
                face = [tet[m] for m in range(4) if m != k]
                order = np.argsort(face)
                inversions = sum(order[a] > order[b] for a in range(3) for b in range(a + 1, 3))
                sign = (-1.0) ** k * (-1.0) ** inversions
                r.append(t), c.append(triangle_id[tuple(sorted(face))]), v.append(sign)
        self.d2 = sp.csr_matrix((v, (r, c)), shape=(nt, nf))
        tets_per_triangle = np.asarray(abs(self.d2).sum(axis=0)).ravel()
        self.boundary_triangles = tets_per_triangle == 1
        self.boundary_edges = np.zeros(ne, bool)
        self.boundary_edges[np.unique(abs(self.d1[self.boundary_triangles]).indices)] = True
        self.boundary_vertices = np.zeros(nv, bool)
        self.boundary_vertices[self.edges[self.boundary_edges].ravel()] = True

    def betti(self):
        """(b1, b2) from rank d_k = rank of the Gram matrix d_k^T d_k (dense, small grids)."""
        def rank(d):
            gram = (d.T @ d).toarray() if d.shape[1] <= d.shape[0] else (d @ d.T).toarray()
            eig = np.linalg.eigvalsh(gram)
            return int((eig > 1e-8 * eig.max()).sum())
        r0, r1, r2 = rank(self.d0), rank(self.d1), rank(self.d2)
        ne, nf = self.d1.shape[1], self.d1.shape[0]
        return (ne - r1) - r0, (nf - r2) - r1


_CACHE = {}


def mesh(name):
    """A fresh grid, its complex rebuilt here and its Betti numbers (computed once)."""
    grid = MESHES[name]()
    if name not in _CACHE:
        probe = H()
        probe.SetInputData(grid)
        add_field(grid, "zero", np.zeros(vtkdec.operators(grid, "barycentric").d0.shape[0]))
        probe.SetInputArrayToProcess(0, 0, 0, FIELD, "zero")
        probe.Update()
        complex_ = Complex(grid, probe.GetOutput())
        _CACHE[name] = (complex_, complex_.betti())
        grid = MESHES[name]()
    return grid, _CACHE[name][0], _CACHE[name][1]


def smooth_flat(points, edges):
    """The flat of X = (sin 2y + z, cos 3x z, x y + 1) by the trapezoid rule."""
    x, y, z = points.T
    X = np.c_[np.sin(2 * y) + z, np.cos(3 * x) * z, x * y + 1]
    i, j = edges.T
    return np.einsum("ij,ij->i", 0.5 * (X[i] + X[j]), points[j] - points[i])


def check_parts(grid, cx, out, omega, condition):
    """Every property of the decomposition, for each component of omega."""
    star1 = vtkdec.operators(grid, "barycentric").star1.diagonal()
    assert out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0) == "Barycentric"
    omega = omega.reshape(len(star1), -1)
    exact, coexact, harmonic = (field(out, n).reshape(omega.shape)
                                for n in ("Exact", "Coexact", "Harmonic"))
    alpha = vtk_to_numpy(out.GetPointData().GetArray("ExactPotential")).reshape(-1, omega.shape[1])
    scale = np.sqrt(np.einsum("ec,e,ec->c", omega, star1, omega))
    norm = lambda a: np.sqrt(np.einsum("ec,e,ec->c", a, star1, a))
    np.testing.assert_allclose(exact + coexact + harmonic, omega, rtol=0, atol=1e-12 * np.abs(omega).max())
    np.testing.assert_allclose(exact, cx.d0 @ alpha, rtol=0, atol=1e-12 * np.abs(omega).max())
    for a, b in ((exact, coexact), (exact, harmonic), (coexact, harmonic)):
        assert np.all(np.abs(np.einsum("ec,e,ec->c", a, star1, b)) <= 1e-9 * scale ** 2)
    # The d of each part, relative to the d of omega's size.
    d1_scale = np.abs(cx.d1).max() * np.abs(omega).max()
    assert np.abs(cx.d1 @ exact).max() <= 1e-12 * d1_scale
    assert np.abs(cx.d1 @ harmonic).max() <= 1e-9 * d1_scale
    codiff = lambda a: cx.d0.T @ (star1[:, None] * a)
    codiff_scale = np.abs(codiff(np.abs(omega))).max()
    vertices = slice(None) if condition == ABSOLUTE else ~cx.boundary_vertices
    assert np.abs(codiff(coexact)[vertices]).max() <= 1e-9 * codiff_scale
    assert np.abs(codiff(harmonic)[vertices]).max() <= 1e-9 * codiff_scale
    if condition == RELATIVE:
        assert np.all(alpha[cx.boundary_vertices] == 0)
        assert np.all(harmonic[cx.boundary_edges] == 0)
        np.testing.assert_array_equal(coexact[cx.boundary_edges], omega[cx.boundary_edges])
    for name, part in (("ExactNorm", exact), ("CoexactNorm", coexact), ("HarmonicNorm", harmonic)):
        np.testing.assert_allclose(field(out, name).ravel(), norm(part), rtol=1e-12,
                                   atol=1e-14 * scale.max())
    assert field(out, "CoexactResidual")[0] < 1e-10
    return exact, coexact, harmonic


@pytest.mark.parametrize("condition", [ABSOLUTE, RELATIVE])
@pytest.mark.parametrize("name", sorted(MESHES))
def test_random_and_smooth_forms_decompose_orthogonally(name, condition):
    grid, cx, (b1, b2) = mesh(name)
    rng = np.random.default_rng(11)
    omega = np.c_[rng.standard_normal(len(cx.edges)), smooth_flat(cx.points, cx.edges)]
    out = decompose(grid, omega, BoundaryCondition=condition)
    check_parts(grid, cx, out, omega, condition)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_betti_numbers_of_the_test_grids(name):
    _, _, betti = mesh(name)
    assert betti == DOCUMENTED_BETTI[name]


@pytest.mark.parametrize("condition", [ABSOLUTE, RELATIVE])
@pytest.mark.parametrize("name", sorted(MESHES))
def test_harmonic_parts_span_b1_or_b2(name, condition):
    grid, cx, (b1, b2) = mesh(name)
    omega = np.random.default_rng(5).standard_normal((len(cx.edges), 8))
    out = decompose(grid, omega, BoundaryCondition=condition)
    harmonic = field(out, "Harmonic")
    singular = np.linalg.svd(harmonic, compute_uv=False)
    rank = int((singular > 1e-8 * np.linalg.norm(omega, 2)).sum())
    expected = b1 if condition == ABSOLUTE else b2
    assert rank == expected, singular[:4]
    assert int(field(out, "HarmonicDimension")[0]) == expected


@pytest.mark.parametrize("condition", [ABSOLUTE, RELATIVE])
@pytest.mark.parametrize("name", sorted(MESHES))
def test_exact_and_coexact_forms_come_back(name, condition):
    """d0 f is all exact and *1^-1 d1^T g all co-exact (f, g zero on the boundary for the
    relative condition)."""
    grid, cx, _ = mesh(name)
    star1 = vtkdec.operators(grid, "barycentric").star1.diagonal()
    rng = np.random.default_rng(2)
    f = rng.standard_normal(len(cx.points))
    g = rng.standard_normal(len(cx.triangles))
    if condition == RELATIVE:
        f[cx.boundary_vertices] = 0
        g[cx.boundary_triangles] = 0
    gradient = cx.d0 @ f
    curl = (cx.d1.T @ g) / star1
    if condition == RELATIVE:
        curl[cx.boundary_edges] = 0
    out = decompose(grid, np.c_[gradient, curl], BoundaryCondition=condition)
    exact, coexact, harmonic = (field(out, n) for n in ("Exact", "Coexact", "Harmonic"))
    for part, want in ((exact, gradient), (coexact, curl)):
        got = part[:, 0] if want is gradient else part[:, 1]
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * np.abs(want).max())
    np.testing.assert_allclose(exact[:, 1], 0, atol=1e-9 * np.abs(curl).max())
    np.testing.assert_allclose(coexact[:, 0], 0, atol=1e-9 * np.abs(gradient).max())
    np.testing.assert_allclose(harmonic, 0, atol=1e-9 * max(np.abs(gradient).max(), np.abs(curl).max()))


def test_vectors_of_a_gradient_are_the_gradient():
    """The flat of grad(x + 2y + 3z) is exact; its Whitney vectors are (1, 2, 3) on every
    tetrahedron and at every point, the others zero."""
    grid, cx, _ = mesh("tunnel")
    omega = cx.d0 @ (cx.points @ np.array([1.0, 2.0, 3.0]))
    out = decompose(grid, omega)
    for data in (out.GetCellData(), out.GetPointData()):
        np.testing.assert_allclose(vtk_to_numpy(data.GetArray("ExactVectors")),
                                   np.broadcast_to([1.0, 2.0, 3.0], (data.GetNumberOfTuples(), 3)),
                                   atol=1e-9)
        for name in ("CoexactVectors", "HarmonicVectors"):
            np.testing.assert_allclose(vtk_to_numpy(data.GetArray(name)), 0, atol=1e-9)


def test_harmonic_part_carries_the_circulation_around_the_tunnel():
    """On the tunnel grid, omega = the increments of the angle about the tunnel's axis (each
    wrapped to (-pi, pi]): closed, circulation 2 pi around the tunnel. Its absolute harmonic
    part keeps that circulation on a loop of edges around the tunnel, the exact part has none,
    the co-exact part is zero (omega is closed)."""
    grid, cx, _ = mesh("tunnel")
    angle = np.arctan2(cx.points[:, 1] - 0.5, cx.points[:, 0] - 0.5)
    i, j = cx.edges.T
    omega = np.angle(np.exp(1j * (angle[j] - angle[i])))
    assert np.abs(cx.d1 @ omega).max() < 1e-12
    out = decompose(grid, omega)
    exact, coexact, harmonic = (field(out, n) for n in ("Exact", "Coexact", "Harmonic"))
    # The loop z = 0 around the bottom face's outer square, counter-clockwise.
    n = 6
    lattice = {tuple(np.round(p * n).astype(int)): v for v, p in enumerate(cx.points)}
    corners = [(0, 0), (n, 0), (n, n), (0, n), (0, 0)]
    path = []
    for (ax, ay), (bx, by) in zip(corners, corners[1:]):
        steps = max(abs(bx - ax), abs(by - ay))
        path += [lattice[(ax + (bx - ax) * s // steps, ay + (by - ay) * s // steps, 0)]
                 for s in range(steps)]
    path.append(path[0])
    edge_id = {tuple(e): k for k, e in enumerate(cx.edges)}

    def circulation(form):
        return sum(form[edge_id[(a, b)]] if a < b else -form[edge_id[(b, a)]]
                   for a, b in zip(path, path[1:]))

    assert circulation(omega) == pytest.approx(2 * np.pi, abs=1e-12)
    assert circulation(harmonic) == pytest.approx(2 * np.pi, abs=1e-9)
    assert abs(circulation(exact)) < 1e-9
    np.testing.assert_allclose(coexact, 0, atol=1e-9)
    # Its vectors turn about the axis: positive along (-(y - 1/2), x - 1/2, 0) on every tetrahedron.
    tets = meshes.grid_to_arrays(grid)[1]
    centers = cx.points[tets].mean(axis=1) - 0.5
    turning = np.c_[-centers[:, 1], centers[:, 0], 0 * centers[:, 0]]
    vectors = vtk_to_numpy(out.GetCellData().GetArray("HarmonicVectors"))
    assert np.all(np.einsum("ij,ij->i", vectors, turning) > 0)


def test_circumcentric_falls_back_where_not_positive():
    grid, cx, _ = mesh("box")
    ops = vtkdec.operators(grid, "circumcentric")
    positive = np.all(ops.star1.diagonal() > 1e-12 * np.abs(ops.star1.diagonal()).max()) and \
        np.all(ops.star2.diagonal() > 1e-12 * np.abs(ops.star2.diagonal()).max())
    omega = np.random.default_rng(1).standard_normal(len(cx.edges))
    add_field(grid, "omega", omega)
    h = H()
    h.SetInputData(grid)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    h.SetDualTypeToCircumcentric()
    out, errors, warnings = dectest.run_filter(h)
    assert not errors
    used = out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0)
    if positive:
        assert used == "Circumcentric" and not warnings
    else:
        assert used == "Barycentric"
        assert any("non-positive" in w and "Barycentric" in w for w in warnings), warnings
    star1 = vtkdec.operators(grid, used.lower()).star1.diagonal()
    parts = [field(out, n) for n in ("Exact", "Coexact", "Harmonic")]
    assert abs(parts[0] @ (star1 * parts[1])) <= 1e-9 * omega @ (star1 * omega)


def test_refuses_what_is_not_a_primal_one_form():
    grid, cx, _ = mesh("box")
    values = numpy_to_vtk(np.zeros(len(cx.points)), deep=1)
    values.SetName("u")
    grid.GetPointData().AddArray(values)
    h = H()
    h.SetInputData(grid)
    h.SetInputArrayToProcess(0, 0, 0, 0, "u")
    _, errors, _ = dectest.run_filter(h)
    assert errors and any("primal 1-forms" in e for e in errors), errors
    dual = add_field(grid, "dual", np.zeros(len(cx.edges)))
    vtkdec.vtkDECComplex.MarkForm(dual, 2, True)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "dual")
    _, errors, _ = dectest.run_filter(h)
    assert errors and any("dual" in e for e in errors), errors


def test_unknown_codes_are_refused_with_a_warning():
    h = H()
    with dectest.capture_vtk_messages(h) as messages:
        h.SetBoundaryCondition(2)
        h.SetDualType(2)
    assert h.GetBoundaryCondition() == ABSOLUTE and h.GetDualType() == 0
    assert len(messages.warnings) == 2, messages.warnings


@pytest.mark.parametrize("condition", [0, 1])
def test_factors_are_kept_for_a_new_form_until_the_grid_changes(condition):
    grid, cx, _ = mesh("tunnel")
    rng = np.random.default_rng(11)
    ne = len(cx.edges)
    h = H()
    h.SetBoundaryCondition(condition)
    h.SetInputData(grid)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    outputs = []
    for run in range(2):
        omega = rng.standard_normal(ne)
        add_field(grid, "omega", omega)
        grid.Modified()  # a new form, the same grid
        out, errors, warnings = dectest.run_filter(h)
        assert not errors and not warnings, (errors, warnings)
        copy = type(out)()
        copy.DeepCopy(out)
        outputs.append((omega, copy))
        # The exact and the co-exact system, each factored once.
        assert h.GetNumberOfFactorizations() == 2
    for omega, out in outputs:
        check_parts(grid, cx, out, omega[:, None], condition)
    # A new grid (here: its points moved) is factored again; without KeepFactorizations too.
    points = grid.GetPoints()
    x = list(points.GetPoint(0))
    points.SetPoint(0, x[0], x[1], x[2])
    points.Modified()
    h.KeepFactorizationsOff()
    out, errors, _ = dectest.run_filter(h)
    assert not errors
    assert h.GetNumberOfFactorizations() == 4
    h.Modified()  # run again: nothing was kept
    dectest.run_filter(h)
    assert h.GetNumberOfFactorizations() == 6
