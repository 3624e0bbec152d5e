"""Vector calculus filters: vtkDECSharp, vtkDECFlat, vtkDECGradient,
vtkDECDivergence and vtkDECCurl.

Every reference is computed here with numpy from the coordinates and the
triangles: barycentric gradients grad l_k = n x (p_{k+2} - p_{k+1}) / |n|^2,
edge vectors, areas, analytic fields. The exactness claims of the headers are
tested exactly (1e-12, relative to the size of the values); the
approximations (curved meshes, general linear fields at vertices) with a
convergence check.
"""

import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray

import vtkdec
from vtkdec import meshes

POINTS, CELLS, FIELD = 0, 1, 2
EXACT = 1e-12


# --------------------------------------------------------------------------
# numpy references


def add_array(pd, name, values, where="points"):
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    a.SetName(name)
    {"points": pd.GetPointData, "cells": pd.GetCellData,
     "field": pd.GetFieldData}[where]().AddArray(a)
    return a


def edges_of(T):
    """DECEdges order: (i, j), i < j, lexicographic."""
    e = np.sort(np.vstack([T[:, [1, 2]], T[:, [2, 0]], T[:, [0, 1]]]), axis=1)
    return np.unique(e, axis=0)


def barycentric_gradients(P, T):
    p = P[T]  # F x 3 x 3
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n2 = (n * n).sum(1)[:, None]
    return np.stack([np.cross(n, p[:, (k + 2) % 3] - p[:, (k + 1) % 3]) / n2
                     for k in range(3)], axis=1), n


def areas(P, T):
    return 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1)


def triangle_gradient(P, T, u):
    g, _ = barycentric_gradients(P, T)
    return np.einsum("fk,fkc->fc", u[T], g)


def edge_index(E):
    return {(int(i), int(j)): k for k, (i, j) in enumerate(E)}


def whitney_sharp(P, T, E, w):
    """sum over the edges (i, j) of w_ij (grad l_j - grad l_i) / 3."""
    g, _ = barycentric_gradients(P, T)
    index = edge_index(E)
    X = np.zeros((len(T), 3))
    for t, tri in enumerate(T):
        for a in range(3):
            for b in range(3):
                i, j = tri[a], tri[b]
                if i < j:
                    X[t] += w[index[(i, j)]] * (g[t, b] - g[t, a]) / 3.0
    return X


def vertex_average(P, T, X):
    A = areas(P, T)
    s = np.zeros((len(P), 3))
    wsum = np.zeros(len(P))
    for k in range(3):
        np.add.at(s, T[:, k], A[:, None] * X)
        np.add.at(wsum, T[:, k], A)
    return s / np.where(wsum > 0, wsum, 1)[:, None]


def d0(E, u):
    return u[E[:, 1]] - u[E[:, 0]]


def interior(pd):
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    count = np.zeros(len(E), int)
    index = edge_index(E)
    for tri in T:
        for a, b in ((0, 1), (1, 2), (2, 0)):
            count[index[tuple(sorted((int(tri[a]), int(tri[b]))))]] += 1
    boundary = np.zeros(len(P), bool)
    boundary[E[count == 1].ravel()] = True
    return ~boundary


def non_obtuse_vertices(P, T):
    """Vertices none of whose triangles is obtuse (there mixed mass = Voronoi area)."""
    p = P[T]
    obtuse = np.zeros(len(T), bool)
    for k in range(3):
        obtuse |= ((p[:, (k + 1) % 3] - p[:, k]) * (p[:, (k + 2) % 3] - p[:, k])).sum(1) < 0
    ok = np.ones(len(P), bool)
    ok[T[obtuse].ravel()] = False
    return ok


def close(a, b, tol=EXACT):
    scale = max(1.0, np.abs(b).max())
    return np.abs(np.asarray(a) - np.asarray(b)).max() <= tol * scale


# --------------------------------------------------------------------------
# filter helpers


def run(run_filter, alg, pd, assoc, name, expect_clean=True):
    alg.SetInputData(pd)
    alg.SetInputArrayToProcess(0, 0, 0, assoc, name)
    out, errors, warnings = run_filter(alg)
    if expect_clean:
        assert not errors, errors
    return out, errors, warnings


def point(out, name):
    return vtk_to_numpy(out.GetPointData().GetArray(name)).astype(float)


def cell(out, name):
    return vtk_to_numpy(out.GetCellData().GetArray(name)).astype(float)


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def form_keys(array):
    info = array.GetInformation()
    degree, dual = vtkdec.vtkDECComplex.FORM_DEGREE(), vtkdec.vtkDECComplex.FORM_IS_DUAL()
    return (info.Get(degree) if info.Has(degree) else None,
            info.Get(dual) if info.Has(dual) else None)


def mesh(name):
    return {
        "icosphere": lambda: meshes.icosphere(3),
        "torus": lambda: meshes.torus(n_major=24, n_minor=12),
        "disk": lambda: meshes.disk(),
        "obtuse_grid": lambda: meshes.obtuse_grid(),
        "hemisphere": lambda: meshes.hemisphere(3),
    }[name]()


CURVED = ["icosphere", "torus", "hemisphere"]
FLAT = ["disk", "obtuse_grid"]
RNG = np.random.default_rng(20261213)


def sharp(run_filter, pd, name, location="Triangles"):
    s = vtkdec.vtkDECSharp()
    getattr(s, "SetLocationTo" + location)()
    return run(run_filter, s, pd, FIELD, name)[0]


def flat(run_filter, pd, assoc, name):
    return field(run(run_filter, vtkdec.vtkDECFlat(), pd, assoc, name)[0], "Flat")


# --------------------------------------------------------------------------
# sharp


@pytest.mark.parametrize("name", CURVED + FLAT)
def test_sharp_of_d0_is_the_triangle_gradient_on_any_mesh(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    u = RNG.standard_normal(len(P))
    add_array(pd, "w", d0(E, u), "field")
    out = sharp(run_filter, pd, "w")
    assert close(cell(out, "Sharp"), triangle_gradient(P, T, u))


@pytest.mark.parametrize("name", FLAT)
def test_sharp_reproduces_a_constant_field_on_flat_meshes(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    X = np.array([0.7, -1.3, 0.0])
    add_array(pd, "w", (P[E[:, 1]] - P[E[:, 0]]) @ X, "field")
    out = sharp(run_filter, pd, "w", "Both")
    assert close(cell(out, "Sharp"), np.tile(X, (len(T), 1)))
    assert close(point(out, "Sharp"), np.tile(X, (len(P), 1)))


def test_sharp_of_a_general_form_is_whitney_at_the_barycenter(run_filter):
    pd = mesh("torus")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    w = RNG.standard_normal(len(E))
    add_array(pd, "w", w, "field")
    out = sharp(run_filter, pd, "w", "Both")
    X = cell(out, "Sharp")
    assert close(X, whitney_sharp(P, T, E, w))
    assert close(point(out, "Sharp"), vertex_average(P, T, X))
    # Tangent to each triangle, and X_t . (p_j - p_i) = w_e - s (d1 w)_t / 3.
    _, n = barycentric_gradients(P, T)
    assert close((X * n).sum(1), 0 * X[:, 0])
    index = edge_index(E)
    for t in range(0, len(T), 7):
        tri = T[t]
        loop = [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])]
        signed = [(w[index[(min(a, b), max(a, b))]] * (1 if a < b else -1)) for a, b in loop]
        circulation = sum(signed)
        for (a, b), value in zip(loop, signed):
            assert abs(X[t] @ (P[b] - P[a]) - (value - circulation / 3)) < 1e-12


def test_sharp_location_names_and_no_form_keys(run_filter):
    pd = mesh("icosphere")
    P, T = meshes.to_arrays(pd)
    add_array(pd, "w", d0(edges_of(T), P[:, 2]), "field")
    tri = sharp(run_filter, pd, "w", "Triangles")
    assert tri.GetCellData().GetArray("Sharp") and not tri.GetPointData().GetArray("Sharp")
    assert tri.GetCellData().GetVectors().GetName() == "Sharp"
    ver = sharp(run_filter, pd, "w", "Vertices")
    assert ver.GetPointData().GetArray("Sharp") and not ver.GetCellData().GetArray("Sharp")
    both = sharp(run_filter, pd, "w", "Both")
    for array in (both.GetCellData().GetArray("Sharp"), both.GetPointData().GetArray("Sharp")):
        assert array.GetNumberOfComponents() == 3
        assert form_keys(array) == (None, None)
    s = vtkdec.vtkDECSharp()
    s.SetOutputArrayName("X")
    out = run(run_filter, s, pd, FIELD, "w")[0]
    assert out.GetCellData().GetArray("X")


# --------------------------------------------------------------------------
# flat


def test_flat_of_point_vectors_is_the_edge_line_integral(run_filter):
    pd = mesh("torus")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    X = RNG.standard_normal((len(P), 3))
    add_array(pd, "X", X)
    out = run(run_filter, vtkdec.vtkDECFlat(), pd, POINTS, "X")[0]
    w = field(out, "Flat")
    assert close(w, ((X[E[:, 0]] + X[E[:, 1]]) / 2 * (P[E[:, 1]] - P[E[:, 0]])).sum(1))
    assert form_keys(out.GetFieldData().GetArray("Flat")) == (1, 0)
    assert close(field(out, "DECEdges"), E)
    # A linear field: the exact integral along the segment (Simpson's rule).
    A, c = RNG.standard_normal((3, 3)), RNG.standard_normal(3)
    add_array(pd, "L", P @ A.T + c)
    mid = (P[E[:, 0]] + P[E[:, 1]]) / 2
    exact = ((mid @ A.T + c) * (P[E[:, 1]] - P[E[:, 0]])).sum(1)
    assert close(flat(run_filter, pd, POINTS, "L"), exact)


def test_flat_of_cell_vectors_averages_over_the_edge_triangles(run_filter):
    pd = mesh("hemisphere")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    X = RNG.standard_normal((len(T), 3))
    add_array(pd, "X", X, "cells")
    w = flat(run_filter, pd, CELLS, "X")
    index = edge_index(E)
    total, count = np.zeros(len(E)), np.zeros(len(E))
    for t, tri in enumerate(T):
        for a, b in ((0, 1), (1, 2), (2, 0)):
            i, j = sorted((int(tri[a]), int(tri[b])))
            total[index[(i, j)]] += X[t] @ (P[j] - P[i])
            count[index[(i, j)]] += 1
    assert close(w, total / count)


@pytest.mark.parametrize("name", CURVED + FLAT)
def test_flat_of_the_triangle_gradient_is_d0(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    u = RNG.standard_normal(len(P))
    add_array(pd, "u", u)
    grad = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    assert close(flat(run_filter, grad, CELLS, "Gradient"), d0(edges_of(T), u))


# --------------------------------------------------------------------------
# round trips


@pytest.mark.parametrize("name", CURVED + FLAT)
def test_round_trip_flat_of_sharp_is_identity_on_closed_forms(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    w = d0(edges_of(T), np.sin(3 * P[:, 0]) + P[:, 1] * P[:, 2])
    add_array(pd, "w", w, "field")
    out = sharp(run_filter, pd, "w")
    assert close(flat(run_filter, out, CELLS, "Sharp"), w)


@pytest.mark.parametrize("name", FLAT)
@pytest.mark.parametrize("assoc", [POINTS, CELLS])
def test_round_trip_sharp_of_flat_reproduces_constant_fields(run_filter, name, assoc):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    X = np.array([-0.4, 2.5, 0.0])
    add_array(pd, "X", np.tile(X, (len(P) if assoc == POINTS else len(T), 1)),
              "points" if assoc == POINTS else "cells")
    add_array(pd, "w", flat(run_filter, pd, assoc, "X"), "field")
    out = sharp(run_filter, pd, "w", "Both")
    assert close(cell(out, "Sharp"), np.tile(X, (len(T), 1)))
    assert close(point(out, "Sharp"), np.tile(X, (len(P), 1)))


@pytest.mark.parametrize("name", FLAT)
def test_round_trip_sharp_of_flat_reproduces_linear_rotations_at_barycenters(run_filter, name):
    """X = a p + b J p + c: only the rotation part b J p + c is in the Whitney
    space, and the symmetric part a p = grad(a |p|^2 / 2) is the gradient of a
    quadratic; exact are the constant + rotation fields."""
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    JP = np.c_[-P[:, 1], P[:, 0], 0 * P[:, 0]]
    c = np.array([0.3, -0.2, 0.0])
    add_array(pd, "X", 1.7 * JP + c)
    add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
    out = sharp(run_filter, pd, "w")
    B = P[T].mean(1)
    assert close(cell(out, "Sharp"), 1.7 * np.c_[-B[:, 1], B[:, 0], 0 * B[:, 0]] + c)


def _projected_barycenter_field(P, T, f):
    B = P[T].mean(1)
    ref = f(B)
    _, n = barycentric_gradients(P, T)
    n /= np.linalg.norm(n, axis=1)[:, None]
    return ref - (ref * n).sum(1)[:, None] * n


def test_round_trip_sharp_of_flat_is_exact_for_rigid_rotations_on_curved_meshes(run_filter):
    """X = W p + c with W antisymmetric (a rigid motion, e.g. e_z x p on the
    sphere): its restriction to each triangle's plane is a constant plus an
    in-plane rotation, in the Whitney space; so sharp(flat(X)) is X at the
    barycenter projected on the triangle's plane, exactly, on any mesh."""
    omega, c = np.array([0.3, -0.5, 1.0]), np.array([0.1, 0.2, -0.3])
    for name in CURVED:
        pd = mesh(name)
        P, T = meshes.to_arrays(pd)
        f = lambda Q: np.cross(omega, Q) + c
        add_array(pd, "X", f(P))
        add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
        X = cell(sharp(run_filter, pd, "w"), "Sharp")
        assert close(X, _projected_barycenter_field(P, T, f)), name


def test_round_trip_sharp_of_flat_converges_for_tangent_fields_on_the_sphere(run_filter):
    """Curved mesh, tangent field X = e_z - z p (grad z, not a rigid motion):
    the sharp of its flat matches X at the barycenters projected on each
    triangle's plane up to O(h)."""
    errors = []
    f = lambda Q: np.array([0, 0, 1.0]) - Q[:, 2:3] * Q
    for level in (2, 3, 4):
        pd = meshes.icosphere(level)
        P, T = meshes.to_arrays(pd)
        add_array(pd, "X", f(P))
        add_array(pd, "w", flat(run_filter, pd, POINTS, "X"), "field")
        X = cell(sharp(run_filter, pd, "w"), "Sharp")
        errors.append(np.abs(X - _projected_barycenter_field(P, T, f)).max())
    assert errors[-1] < 0.02, errors
    assert errors[1] < 0.6 * errors[0] and errors[2] < 0.6 * errors[1], errors


# --------------------------------------------------------------------------
# gradient


@pytest.mark.parametrize("name", FLAT)
def test_gradient_is_exact_for_linear_functions_on_flat_meshes(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    g = np.array([1.5, -2.25, 0.0])
    add_array(pd, "u", P @ g + 0.5)
    g_ = vtkdec.vtkDECGradient()
    g_.SetLocationToBoth()
    out = run(run_filter, g_, pd, POINTS, "u")[0]
    assert close(cell(out, "Gradient"), np.tile(g, (len(T), 1)))
    assert close(point(out, "Gradient"), np.tile(g, (len(P), 1)))
    assert form_keys(out.GetCellData().GetArray("Gradient")) == (None, None)


@pytest.mark.parametrize("name", CURVED)
def test_gradient_is_the_tangential_gradient_of_the_interpolant(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    u = np.cos(2 * P[:, 0]) * P[:, 2]
    add_array(pd, "u", u)
    grad = vtkdec.vtkDECGradient()
    grad.SetLocationToBoth()
    out = run(run_filter, grad, pd, POINTS, "u")[0]
    G = cell(out, "Gradient")
    assert close(G, triangle_gradient(P, T, u))
    _, n = barycentric_gradients(P, T)
    assert close((G * n).sum(1), np.zeros(len(T)))
    assert close(point(out, "Gradient"), vertex_average(P, T, G))
    # The gradient of a linear function on a curved mesh: its tangential part.
    a = np.array([0.3, -1.0, 2.0])
    add_array(pd, "lin", P @ a)
    G = cell(run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "lin")[0], "Gradient")
    nn = n / np.linalg.norm(n, axis=1)[:, None]
    assert close(G, a - (nn @ a)[:, None] * nn)


def test_gradient_equals_sharp_of_exterior_derivative(run_filter):
    pd = mesh("torus")
    P, _ = meshes.to_arrays(pd)
    add_array(pd, "u", P[:, 0] * P[:, 1])
    d = run(run_filter, vtkdec.vtkDECExteriorDerivative(), pd, POINTS, "u")[0]
    s = sharp(run_filter, d, "ExteriorDerivative")
    g = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    assert close(cell(s, "Sharp"), cell(g, "Gradient"))


# --------------------------------------------------------------------------
# divergence


@pytest.mark.parametrize("name", CURVED + FLAT)
@pytest.mark.parametrize("mass", [0, 1, 3])  # vtkDECOptions codes
@pytest.mark.parametrize("formulation", [0, 1])
def test_divergence_of_gradient_is_the_laplacian(run_filter, name, mass, formulation):
    pd = mesh(name)
    P, _ = meshes.to_arrays(pd)
    add_array(pd, "u", np.exp(P[:, 0]) * np.sin(2 * P[:, 1]) + P[:, 2] ** 2)
    grad = run(run_filter, vtkdec.vtkDECGradient(), pd, POINTS, "u")[0]
    div = vtkdec.vtkDECDivergence()
    div.SetMass(mass)
    div.SetFormulation(formulation)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetMass(mass)
    lap.SetFormulation(formulation)
    # The circumcentric mass may be <= 0 near obtuse triangles: both warn alike.
    D = point(run(run_filter, div, grad, CELLS, "Gradient")[0], "Divergence")
    L = point(run(run_filter, lap, pd, POINTS, "u")[0], "Laplacian")
    assert close(D, L)
    div.WeakOn()
    lap.WeakOn()
    assert close(point(run(run_filter, div, grad, CELLS, "Gradient")[0], "Divergence"),
                 point(run(run_filter, lap, pd, POINTS, "u")[0], "Laplacian"))


def fields(P, a, b, c):
    JP = np.c_[-P[:, 1], P[:, 0], 0 * P[:, 0]]
    return a * P * np.array([1, 1, 0]) + b * JP + c


@pytest.mark.parametrize("name", FLAT)
def test_divergence_and_curl_of_scaling_plus_rotation_exact_at_interior_vertices(run_filter, name):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    inner = interior(pd)
    add_array(pd, "X", fields(P, 0.8, -1.3, np.array([0.2, 0.5, 0.0])))
    masses = [1, 3] if name == "disk" else [1]  # mixed = Voronoi without obtuse triangles
    for mass in masses:
        div = vtkdec.vtkDECDivergence()
        div.SetMass(mass)
        out, _, _ = run(run_filter, div, pd, POINTS, "X", expect_clean=False)
        D = point(out, "Divergence")
        curl = vtkdec.vtkDECCurl()
        curl.SetMass(mass)
        out, _, _ = run(run_filter, curl, pd, POINTS, "X", expect_clean=False)
        C = point(out, "Curl")
        # Circumcentric: vertices with a non-positive Voronoi area get 0;
        # mixed: exact where it is the Voronoi area.
        ok = inner & (np.abs(D) > 0)
        if mass == 3:
            ok &= non_obtuse_vertices(P, T)
        assert ok.sum() > 0.3 * inner.sum()
        assert close(D[ok], np.full(ok.sum(), 2 * 0.8), 1e-11)
        assert close(C[ok], np.full(ok.sum(), 2 * -1.3), 1e-11)


def test_disk_rotation_and_radial_fields(run_filter):
    """The issue's examples: (-y, x, 0) has curl 2, divergence 0; (x, y, 0)
    divergence 2, curl 0, exactly at interior vertices away from obtuse
    triangles (default mixed mass) and, for the triangle curl, everywhere."""
    pd = mesh("disk")
    P, T = meshes.to_arrays(pd)
    inner = interior(pd) & non_obtuse_vertices(P, T)
    assert inner.sum() > 100
    add_array(pd, "rot", fields(P, 0, 1, 0))
    add_array(pd, "rad", fields(P, 1, 0, 0))
    for name, div_ref, curl_ref in (("rot", 0, 2), ("rad", 2, 0)):
        D = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, name)[0], "Divergence")
        C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, name)[0], "Curl")
        assert close(D[inner], np.full(inner.sum(), div_ref))
        assert close(C[inner], np.full(inner.sum(), curl_ref))
        tc = vtkdec.vtkDECCurl()
        tc.SetLocationToTriangles()
        assert close(cell(run(run_filter, tc, pd, POINTS, name)[0], "Curl"),
                     np.full(len(T), curl_ref))


def test_triangle_curl_is_exact_for_every_linear_field_on_flat_meshes(run_filter):
    for name in FLAT:
        pd = mesh(name)
        P, T = meshes.to_arrays(pd)
        A = np.array([[0.4, 2.0, 0.0], [-3.0, 1.1, 0.0], [0.0, 0.0, 0.0]])
        add_array(pd, "X", P @ A.T + np.array([1.0, 2.0, 0.0]))
        tc = vtkdec.vtkDECCurl()
        tc.SetLocationToTriangles()
        out = run(run_filter, tc, pd, POINTS, "X")[0]
        assert close(cell(out, "Curl"), np.full(len(T), A[1, 0] - A[0, 1]))
        assert form_keys(out.GetCellData().GetArray("Curl")) == (0, 1)
        tc.WeakOn()
        out = run(run_filter, tc, pd, POINTS, "X")[0]
        assert close(cell(out, "Curl"), (A[1, 0] - A[0, 1]) * areas(P, T))
        assert form_keys(out.GetCellData().GetArray("Curl")) == (2, 0)


def test_general_linear_field_divergence_and_curl_converge_at_vertices(run_filter):
    """A p + c with an anisotropic A is not exact at vertices: O(h) error that
    goes to 0 on refined disks (mean over interior vertices)."""
    A = np.array([[0.4, 2.0, 0.0], [-3.0, 1.1, 0.0], [0.0, 0.0, 0.0]])
    div_err, curl_err = [], []
    for rings in (4, 8, 16):
        pd = meshes.disk(n_rings=rings)
        P, _ = meshes.to_arrays(pd)
        inner = interior(pd)
        add_array(pd, "X", P @ A.T)
        D = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "X")[0], "Divergence")
        C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "X")[0], "Curl")
        div_err.append(np.abs(D[inner] - np.trace(A)).mean())
        curl_err.append(np.abs(C[inner] - (A[1, 0] - A[0, 1])).mean())
    assert div_err[2] < div_err[1] < div_err[0], div_err
    assert curl_err[2] < curl_err[1] < curl_err[0], curl_err


def test_curl_and_divergence_on_the_sphere_converge(run_filter):
    """Unit sphere: X = e_z x p (rotation) has vorticity 2 z and divergence 0;
    the tangential part of e_z (grad z) has divergence -2 z and curl 0."""
    maxima, means = [], []
    for level in (3, 4, 5):
        pd = meshes.icosphere(level)
        P, _ = meshes.to_arrays(pd)
        z = P[:, 2]
        add_array(pd, "rot", np.cross([0, 0, 1.0], P))
        add_array(pd, "grad", np.array([0, 0, 1.0]) - z[:, None] * P)
        Cr = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0], "Curl")
        Dr = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "rot")[0], "Divergence")
        Dg = point(run(run_filter, vtkdec.vtkDECDivergence(), pd, POINTS, "grad")[0], "Divergence")
        Cg = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "grad")[0], "Curl")
        errors = np.abs([Cr - 2 * z, Dr, Dg + 2 * z, Cg])
        maxima.append(errors.max(1))
        means.append(errors.mean(1))
    maxima, means = np.array(maxima), np.array(means)
    # Like the Laplacian with the mixed mass on the icosphere: O(h) at the
    # irregular vertices (max), faster on average.
    assert (maxima[-1] < 0.01).all(), maxima
    assert (maxima[2] < 0.6 * maxima[1]).all(), maxima
    assert (means[1] < 0.6 * means[0]).all() and (means[2] < 0.6 * means[1]).all(), means


@pytest.mark.parametrize("name", ["icosphere", "torus"])
@pytest.mark.parametrize("assoc", [POINTS, CELLS])
def test_weak_divergence_and_curl_sum_to_zero_on_closed_surfaces(run_filter, name, assoc):
    pd = mesh(name)
    P, T = meshes.to_arrays(pd)
    n = len(P) if assoc == POINTS else len(T)
    add_array(pd, "X", RNG.standard_normal((n, 3)), "points" if assoc == POINTS else "cells")
    for cls in (vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        alg = cls()
        alg.WeakOn()
        out = run(run_filter, alg, pd, assoc, "X")[0]
        values = point(out, alg.GetOutputArrayName())
        assert abs(values.sum()) < 1e-12 * np.abs(values).sum()
        assert form_keys(out.GetPointData().GetArray(alg.GetOutputArrayName())) == (2, 1)
    tc = vtkdec.vtkDECCurl()
    tc.SetLocationToTriangles()
    tc.WeakOn()
    values = cell(run(run_filter, tc, pd, assoc, "X")[0], "Curl")
    # The circulations of the flat of anything sum to 0 (d1 of a 1-form on a closed surface).
    assert abs(values.sum()) < 1e-12 * np.abs(values).sum()


def test_curl_follows_the_orientation_and_weak_is_circulation(run_filter):
    pd = mesh("disk")
    P, T = meshes.to_arrays(pd)
    inner = interior(pd)
    rev = meshes.reversed_copy(pd)
    for m in (pd, rev):
        add_array(m, "rot", fields(P, 0, 1, 0))
    C = point(run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0], "Curl")
    R = point(run(run_filter, vtkdec.vtkDECCurl(), rev, POINTS, "rot")[0], "Curl")
    assert close(R[inner], -C[inner])
    out = run(run_filter, vtkdec.vtkDECCurl(), pd, POINTS, "rot")[0]
    assert form_keys(out.GetPointData().GetArray("Curl")) == (0, 0)
    # Pointwise x mass = weak (circumcentric mass from the complex's *0).
    c = vtkdec.vtkDECCurl()
    c.SetMassToCircumcentric()
    pointwise = point(run(run_filter, c, pd, POINTS, "rot")[0], "Curl")
    c.WeakOn()
    weak = point(run(run_filter, c, pd, POINTS, "rot")[0], "Curl")
    complex_ = vtkdec.vtkDECComplex()
    complex_.Build(pd)
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    rows, cols, vals = vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray()
    complex_.GetOperator(2, 1, rows, cols, vals)  # Star0, circumcentric
    star0 = np.zeros(len(P))
    star0[vtk_to_numpy(rows)] = vtk_to_numpy(vals)
    assert close(weak, pointwise * star0)


# --------------------------------------------------------------------------
# bad input


def test_bad_input_is_refused_with_a_message(run_filter):
    pd = mesh("icosphere")
    P, T = meshes.to_arrays(pd)
    E = edges_of(T)
    add_array(pd, "u", P[:, 2])
    add_array(pd, "X", P)
    add_array(pd, "cu", np.ones(len(T)), "cells")
    add_array(pd, "w", d0(E, P[:, 2]), "field")
    add_array(pd, "w2", np.c_[d0(E, P[:, 2]), d0(E, P[:, 0])], "field")
    dual = add_array(pd, "wd", d0(E, P[:, 2]), "field")
    vtkdec.vtkDECComplex.MarkForm(dual, 1, True)
    cases = [
        (vtkdec.vtkDECSharp, POINTS, "u", "field data"),
        (vtkdec.vtkDECSharp, FIELD, "w2", "1 component"),
        (vtkdec.vtkDECSharp, FIELD, "wd", "dual 1-form"),
        (vtkdec.vtkDECFlat, POINTS, "u", "3 components"),
        (vtkdec.vtkDECFlat, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECGradient, POINTS, "X", "1 component"),
        (vtkdec.vtkDECGradient, CELLS, "cu", "point data"),
        (vtkdec.vtkDECDivergence, POINTS, "u", "3 components"),
        (vtkdec.vtkDECDivergence, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECCurl, CELLS, "cu", "3 components"),
        (vtkdec.vtkDECCurl, FIELD, "w", "not a field data array"),
        (vtkdec.vtkDECCurl, POINTS, "missing", "not found"),
    ]
    for cls, assoc, name, message in cases:
        out, errors, _ = run(run_filter, cls(), pd, assoc, name, expect_clean=False)
        assert errors, (cls.__name__, name)
        assert any(message in e for e in errors), (cls.__name__, name, errors)


def test_sharp_needs_a_selected_array_and_defaults_elsewhere(run_filter):
    pd = mesh("icosphere")
    P, _ = meshes.to_arrays(pd)
    _, errors, _ = run_filter(_with_input(vtkdec.vtkDECSharp(), pd))
    assert any("no input array selected" in e for e in errors)
    # Default inputs: active point scalars (gradient), active point vectors (others).
    add_array(pd, "u", P[:, 2])
    pd.GetPointData().SetActiveScalars("u")
    add_array(pd, "X", np.cross([0, 0, 1.0], P))
    pd.GetPointData().SetActiveVectors("X")
    for cls, name in ((vtkdec.vtkDECGradient, "Gradient"), (vtkdec.vtkDECFlat, None),
                      (vtkdec.vtkDECDivergence, "Divergence"), (vtkdec.vtkDECCurl, "Curl")):
        out, errors, warnings = run_filter(_with_input(cls(), pd))
        assert not errors and not warnings, (cls.__name__, errors, warnings)


def _with_input(alg, pd):
    alg.SetInputData(pd)
    return alg


def test_empty_input_passes_through(run_filter):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    for cls in (vtkdec.vtkDECSharp, vtkdec.vtkDECFlat, vtkdec.vtkDECGradient,
                vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        out, errors, _ = run_filter(_with_input(cls(), vtkPolyData()))
        assert not errors, (cls.__name__, errors)


def test_isolated_points_get_zero(run_filter):
    """A point used by no triangle gets 0 in every per-vertex output (with the
    complex's warning about unused points)."""
    base = mesh("disk")
    P, T = meshes.to_arrays(base)
    P = np.vstack([P, [[5.0, 5.0, 0.0]]])
    pd = meshes.from_arrays(P, T)
    add_array(pd, "u", P[:, 0] + 2 * P[:, 1])
    add_array(pd, "X", fields(P, 1.0, 1.0, 0.0))
    grad = vtkdec.vtkDECGradient()
    grad.SetLocationToBoth()
    out, errors, warnings = run(run_filter, grad, pd, POINTS, "u")
    assert any("used by no triangle" in w for w in warnings), warnings
    G = point(out, "Gradient")
    assert close(G[:-1], np.tile([1.0, 2.0, 0.0], (len(P) - 1, 1))) and not G[-1].any()
    for cls in (vtkdec.vtkDECDivergence, vtkdec.vtkDECCurl):
        out, errors, _ = run(run_filter, cls(), pd, POINTS, "X")
        assert point(out, cls().GetOutputArrayName())[-1] == 0.0
