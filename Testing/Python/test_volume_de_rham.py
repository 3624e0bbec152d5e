"""vtkDECVolumeDeRham: the de Rham map of fields on a grid of tetrahedra.

The references are computed here with numpy: polynomial fields as tables of monomials (their
curl and divergence differentiated term by term), and their integrals over edges, triangles
and tetrahedra by high-order Gauss-Legendre tensor rules (16 points per direction, on the
unit interval, the Duffy-collapsed triangle and tetrahedron), exact far beyond the degrees
tested. d0, d1, d2 are built from the tetrahedra's sorted faces with the orientation rule
of docs/conventions.md (boundary [a,b,c,d] = [b,c,d] - [a,c,d] + [a,b,d] - [a,b,c]).
"""

import itertools

import numpy as np
import pytest
import scipy.sparse as sp

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import vtkdec
from vtkdec import meshes

RNG = np.random.default_rng(20260419)
PAIRS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
FACES = [(1, 2, 3), (0, 2, 3), (0, 1, 3), (0, 1, 2)]
NODES, WEIGHTS = np.polynomial.legendre.leggauss(16)
NODES, WEIGHTS = (NODES + 1) / 2, WEIGHTS / 2          # on [0, 1]


# --------------------------------------------------------------------------------------
# polynomials: {(a, b, c): coefficient} for x^a y^b z^c


def random_polynomial(degree, terms=4):
    """A few monomials of total degree <= degree, one of them of degree exactly `degree`."""
    exps = [e for e in itertools.product(range(degree + 1), repeat=3) if sum(e) <= degree]
    top = [e for e in exps if sum(e) == degree]
    chosen = [top[RNG.integers(len(top))]] + [exps[i] for i in RNG.integers(len(exps), size=terms)]
    poly = {}
    for e in chosen:
        poly[e] = poly.get(e, 0.0) + float(np.round(RNG.uniform(-2, 2), 3))
    return poly


def derivative(poly, axis):
    out = {}
    for e, c in poly.items():
        if e[axis]:
            f = list(e)
            f[axis] -= 1
            out[tuple(f)] = out.get(tuple(f), 0.0) + c * e[axis]
    return out


def add(p, q, sign=1.0):
    out = dict(p)
    for e, c in q.items():
        out[e] = out.get(e, 0.0) + sign * c
    return out


def curl(F):
    d = lambda i, axis: derivative(F[i], axis)
    return [add(d(2, 1), d(1, 2), -1), add(d(0, 2), d(2, 0), -1), add(d(1, 0), d(0, 1), -1)]


def divergence(F):
    return add(add(derivative(F[0], 0), derivative(F[1], 1)), derivative(F[2], 2))


def evaluate(poly, X):
    X = np.asarray(X)
    out = np.zeros(X.shape[:-1])
    for (a, b, c), k in poly.items():
        out = out + k * X[..., 0] ** a * X[..., 1] ** b * X[..., 2] ** c
    return out


def text(poly):
    terms = []
    for (a, b, c), k in poly.items():
        factors = ["(%r)" % k] + ["%s^%d" % (v, n) for v, n in zip("xyz", (a, b, c)) if n]
        terms.append("*".join(factors))
    return " + ".join(terms) if terms else "0"


def vector_text(F):
    return " + ".join("(%s)*%s" % (text(p), unit) for p, unit in zip(F, ("iHat", "jHat", "kHat")))


# --------------------------------------------------------------------------------------
# elements, incidence and reference integrals


def elements(T):
    E = np.unique(np.sort(np.vstack([T[:, list(p)] for p in PAIRS]), axis=1), axis=0)
    F = np.unique(np.sort(np.vstack([T[:, list(f)] for f in FACES]), axis=1), axis=0)
    return E, F


def parity(seq):
    seq, sign = list(seq), 1
    for i in range(len(seq)):
        for j in range(i + 1, len(seq)):
            if seq[i] > seq[j]:
                sign = -sign
    return sign


def coboundaries(T, E, F, nv):
    eidx = {tuple(e): k for k, e in enumerate(E.tolist())}
    fidx = {tuple(f): k for k, f in enumerate(F.tolist())}
    d0 = sp.csr_matrix((np.r_[-np.ones(len(E)), np.ones(len(E))],
                        (np.r_[np.arange(len(E)), np.arange(len(E))],
                         np.r_[E[:, 0], E[:, 1]])), shape=(len(E), nv))
    rows, cols, vals = [], [], []
    for f, (i, j, k) in enumerate(F.tolist()):
        for edge, s in (((i, j), 1), ((j, k), 1), ((i, k), -1)):
            rows.append(f), cols.append(eidx[edge]), vals.append(s)
    d1 = sp.csr_matrix((vals, (rows, cols)), shape=(len(F), len(E)))
    rows, cols, vals = [], [], []
    for t, tet in enumerate(T.tolist()):
        for k, face in enumerate(FACES):
            corners = [tet[m] for m in face]
            rows.append(t), cols.append(fidx[tuple(sorted(corners))])
            vals.append((-1) ** k * parity(corners))
    d2 = sp.csr_matrix((vals, (rows, cols)), shape=(len(T), len(F)))
    return d0, d1, d2


def edge_integrals(P, E, F):
    a, d = P[E[:, 0]], P[E[:, 1]] - P[E[:, 0]]
    X = a[:, None] + NODES[None, :, None] * d[:, None]
    values = np.stack([evaluate(p, X) for p in F], axis=-1)
    return np.einsum("q,eqc,ec->e", WEIGHTS, values, d)


def triangle_fluxes(P, Tr, F):
    a, ab, ac = P[Tr[:, 0]], P[Tr[:, 1]] - P[Tr[:, 0]], P[Tr[:, 2]] - P[Tr[:, 0]]
    n = np.cross(ab, ac)
    u, v = np.meshgrid(NODES, NODES, indexing="ij")
    w = np.outer(WEIGHTS, WEIGHTS) * (1 - u)
    s, t = u.ravel(), ((1 - u) * v).ravel()
    X = a[:, None] + s[None, :, None] * ab[:, None] + t[None, :, None] * ac[:, None]
    values = np.stack([evaluate(p, X) for p in F], axis=-1)
    return np.einsum("q,fqc,fc->f", w.ravel(), values, n)


def tetrahedron_integrals(P, T, f):
    p = P[T]
    a, e = p[:, 0], p[:, 1:] - p[:, :1]
    det = np.linalg.det(e)
    u, v, w = np.meshgrid(NODES, NODES, NODES, indexing="ij")
    weight = (WEIGHTS[:, None, None] * WEIGHTS[None, :, None] * WEIGHTS[None, None, :]
              * (1 - u) ** 2 * (1 - v)).ravel()
    s, t, r = u.ravel(), ((1 - u) * v).ravel(), ((1 - u) * (1 - v) * w).ravel()
    X = (a[:, None] + s[None, :, None] * e[:, None, 0] + t[None, :, None] * e[:, None, 1]
         + r[None, :, None] * e[:, None, 2])
    return det * (evaluate(f, X) @ weight)


# --------------------------------------------------------------------------------------
# the filter


def de_rham(run_filter, grid, degree, expression=None, points=None, use_array=None,
            expect_clean=True):
    alg = vtkdec.vtkDECVolumeDeRham()
    alg.SetInputData(grid)
    alg.SetDegree(degree)
    if expression is not None:
        alg.SetExpression(expression)
    if points is not None:
        alg.SetQuadraturePoints(points)
    if use_array is not None:
        alg.UseInputArrayOn()
        alg.SetInputArrayToProcess(0, 0, 0, 0, use_array)
    out, errors, warnings = run_filter(alg)
    if expect_clean:
        assert not errors, errors
        assert not warnings, warnings
    return alg, out, errors


def values(out, degree, name="DeRham"):
    data = [out.GetPointData, out.GetFieldData, out.GetFieldData, out.GetCellData][degree]()
    return vtk_to_numpy(data.GetArray(name)).astype(float)


def close(a, b, tol=1e-12):
    scale = max(1.0, np.abs(b).max())
    return np.abs(np.asarray(a) - np.asarray(b)).max() <= tol * scale


def small_grid(seed=1):
    return meshes.tetrahedral_box(2, jitter=0.2, seed=seed)


# --------------------------------------------------------------------------------------
# tests


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6])
def test_every_rule_is_exact_to_degree_2n_minus_1_and_not_beyond(run_filter, n):
    # Exact on a jittered grid for random polynomials of degree 2n - 1.
    grid = small_grid(seed=n)
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    F = [random_polynomial(2 * n - 1) for _ in range(3)]
    f = random_polynomial(2 * n - 1)
    assert close(values(de_rham(run_filter, grid, 1, vector_text(F), n)[1], 1),
                 edge_integrals(P, E, F), 1e-12)
    assert close(values(de_rham(run_filter, grid, 2, vector_text(F), n)[1], 2),
                 triangle_fluxes(P, Tr, F), 1e-12)
    assert close(values(de_rham(run_filter, grid, 3, text(f), n)[1], 3),
                 tetrahedron_integrals(P, T, f), 1e-12)
    # Degree 2n is beyond them: on the unit corner tetrahedron (elements of size 1, where the
    # quadrature error of x^2n is not hidden by a small h) the test sees the difference.
    P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    T = np.array([[0, 1, 2, 3]])
    E, Tr = elements(T)
    grid = meshes.grid_from_arrays(P, T)
    F = [random_polynomial(2 * n) for _ in range(3)]
    f = random_polynomial(2 * n)
    for degree, got, ref in (
            (1, vector_text(F), edge_integrals(P, E, F)),
            (2, vector_text(F), triangle_fluxes(P, Tr, F)),
            (3, text(f), tetrahedron_integrals(P, T, f))):
        got = values(de_rham(run_filter, grid, degree, got, n)[1], degree)
        assert np.abs(got - ref).max() > 1e-8 * np.abs(ref).max(), degree


def test_degree_0_samples_and_d0_of_it_is_the_one_form_of_the_gradient(run_filter):
    grid = small_grid(seed=7)
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    d0, _, _ = coboundaries(T, E, Tr, len(P))
    f = random_polynomial(4)
    u = values(de_rham(run_filter, grid, 0, text(f))[1], 0)
    assert close(u, evaluate(f, P))
    grad = [derivative(f, axis) for axis in range(3)]
    w = values(de_rham(run_filter, grid, 1, vector_text(grad))[1], 1)   # degree 3 <= 2*4-1
    assert close(d0 @ u, w, 1e-11)


def test_stokes_d1_of_the_one_form_is_the_two_form_of_the_curl(run_filter):
    grid = meshes.tetrahedral_box(3, jitter=0.2, seed=3)
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    _, d1, _ = coboundaries(T, E, Tr, len(P))
    # Polynomial F of degree 5 (curl of degree 4): the 3-point rules are exact for both.
    F = [random_polynomial(5) for _ in range(3)]
    w = values(de_rham(run_filter, grid, 1, vector_text(F), 3)[1], 1)
    q = values(de_rham(run_filter, grid, 2, vector_text(curl(F)), 3)[1], 2)
    assert close(d1 @ w, q, 1e-11)
    # A smooth F: equal up to the quadrature error, which falls fast with the points.
    smooth = "sin(y*z)*iHat + exp(x*z)*jHat + cos(x+2*y)*kHat"
    curl_smooth = ("(-sin(x+2*y)*2 - x*exp(x*z))*iHat + (y*cos(y*z) + sin(x+2*y))*jHat"
                   " + (z*exp(x*z) - z*cos(y*z))*kHat")
    gaps = []
    for n in (1, 2, 4):
        w = values(de_rham(run_filter, grid, 1, smooth, n)[1], 1)
        q = values(de_rham(run_filter, grid, 2, curl_smooth, n)[1], 2)
        gaps.append(np.abs(d1 @ w - q).max() / np.abs(q).max())
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 1e-8, gaps


def test_stokes_d2_of_the_two_form_is_the_three_form_of_the_divergence(run_filter):
    grid = meshes.tetrahedral_box(3, jitter=0.2, seed=4)
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    _, _, d2 = coboundaries(T, E, Tr, len(P))
    F = [random_polynomial(7) for _ in range(3)]
    q = values(de_rham(run_filter, grid, 2, vector_text(F), 4)[1], 2)
    r = values(de_rham(run_filter, grid, 3, text(divergence(F)), 4)[1], 3)
    assert close(d2 @ q, r, 1e-11)
    # Through the volume exterior derivative filter as well.
    d = vtkdec.vtkDECVolumeExteriorDerivative()
    alg = de_rham(run_filter, grid, 2, vector_text(F), 4)[0]
    d.SetInputConnection(alg.GetOutputPort())
    d.SetInputArrayToProcess(0, 0, 0, 2, "DeRham")
    out, errors, _ = run_filter(d)
    assert not errors, errors
    assert close(vtk_to_numpy(out.GetCellData().GetArray("ExteriorDerivative")), r, 1e-11)


@pytest.mark.parametrize("name", ["box", "tunnel"])
def test_the_three_form_of_one_sums_to_the_volume(run_filter, name):
    grid = {"box": lambda: meshes.tetrahedral_box(4, jitter=0.2, seed=5),
            "tunnel": lambda: meshes.tetrahedral_box_with_tunnel(3)}[name]()
    P, T = meshes.grid_to_arrays(grid)
    r = values(de_rham(run_filter, grid, 3, "1", 1)[1], 3)
    volumes = np.linalg.det(P[T][:, 1:] - P[T][:, :1]) / 6
    assert close(r, volumes)
    assert abs(r.sum() - {"box": 1.0, "tunnel": 8.0 / 9.0}[name]) < 1e-13


def test_a_reversed_tetrahedron_integrates_to_minus(run_filter):
    P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    for tet, sign in (([0, 1, 2, 3], 1), ([1, 0, 2, 3], -1)):
        grid = meshes.grid_from_arrays(P, [tet])
        alg = vtkdec.vtkDECVolumeDeRham()
        alg.SetInputData(grid)
        alg.SetDegree(3)
        alg.SetExpression("x*y*z + 1")
        out, errors, warnings = run_filter(alg)
        assert not errors
        # The reversed one is named in the inverted-tetrahedra warning, and only it.
        assert [w for w in warnings if "inverted" in w and "cell 0" in w] == \
            (warnings if sign < 0 else []) and len(warnings) == (1 if sign < 0 else 0)
        r = values(out, 3)
        # integral over the unit corner of x y z is 1/720, of 1 is 1/6
        assert abs(r[0] - sign * (1 / 720 + 1 / 6)) < 1e-15


def test_point_arrays_are_integrated_as_their_linear_interpolants(run_filter):
    grid = small_grid(seed=9)
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    s, X = RNG.standard_normal(len(P)), RNG.standard_normal((len(P), 3))
    for name, a in (("s", s), ("X", X)):
        arr = numpy_to_vtk(a, deep=1)
        arr.SetName(name)
        grid.GetPointData().AddArray(arr)
    assert close(values(de_rham(run_filter, grid, 0, use_array="s")[1], 0), s)
    w = values(de_rham(run_filter, grid, 1, use_array="X")[1], 1)
    assert close(w, ((X[E[:, 0]] + X[E[:, 1]]) / 2 * (P[E[:, 1]] - P[E[:, 0]])).sum(1))
    q = values(de_rham(run_filter, grid, 2, use_array="X")[1], 2)
    n = np.cross(P[Tr[:, 1]] - P[Tr[:, 0]], P[Tr[:, 2]] - P[Tr[:, 0]])
    assert close(q, (X[Tr].mean(1) * n / 2).sum(1))
    r = values(de_rham(run_filter, grid, 3, use_array="s")[1], 3)
    assert close(r, s[T].mean(1) * np.linalg.det(P[T][:, 1:] - P[T][:, :1]) / 6)
    # A linear field: the interpolant is the field, so array and expression agree.
    A, c = RNG.standard_normal((3, 3)), RNG.standard_normal(3)
    arr = numpy_to_vtk(P @ A.T + c, deep=1)
    arr.SetName("L")
    grid.GetPointData().AddArray(arr)
    expression = " + ".join("(%r + %r*x + %r*y + %r*z)*%s" % (c[i], A[i, 0], A[i, 1], A[i, 2], u)
                            for i, u in enumerate(("iHat", "jHat", "kHat")))
    for degree in (1, 2):
        assert close(values(de_rham(run_filter, grid, degree, use_array="L")[1], degree),
                     values(de_rham(run_filter, grid, degree, expression, 1)[1], degree))


def test_output_ports_and_form_keys(run_filter):
    grid = small_grid()
    P, T = meshes.grid_to_arrays(grid)
    E, Tr = elements(T)
    alg, out, _ = de_rham(run_filter, grid, 2)
    array = out.GetFieldData().GetArray("DeRham")
    assert array.GetNumberOfTuples() == len(Tr)
    assert array.GetInformation().Get(vtkdec.vtkDECComplex.FORM_DEGREE()) == 2
    assert close(vtk_to_numpy(out.GetFieldData().GetArray("DECTriangles")), Tr)
    triangles = alg.GetOutputDataObject(2)
    assert triangles.GetNumberOfCells() == len(Tr)
    assert triangles.GetCellData().GetArray("DeRham") is not None
    # The default field -y i + x j is linear: its flux is its centroid value dotted with the
    # area vector.
    mid = P[Tr].mean(1)
    n = np.cross(P[Tr[:, 1]] - P[Tr[:, 0]], P[Tr[:, 2]] - P[Tr[:, 0]]) / 2
    assert close(vtk_to_numpy(array), -mid[:, 1] * n[:, 0] + mid[:, 0] * n[:, 1])


def test_bad_expressions_and_arrays_are_refused_naming_the_problem(run_filter):
    grid = small_grid()
    _, out, errors = de_rham(run_filter, grid, 1, "x*iHat +", expect_clean=False)
    assert errors and "cannot parse" in errors[0]
    assert out.GetNumberOfPoints() == 0
    _, _, errors = de_rham(run_filter, grid, 3, "x*iHat", expect_clean=False)
    assert errors and "gives a vector" in errors[0] and "Degree 3" in errors[0]
    _, _, errors = de_rham(run_filter, grid, 2, "x*y", expect_clean=False)
    assert errors and "gives a scalar" in errors[0]
    _, _, errors = de_rham(run_filter, grid, 3, "1/(x-x)", expect_clean=False)
    assert errors and "tetrahedron 0 (cell 0)" in errors[0]
    _, _, errors = de_rham(run_filter, grid, 1, "x*iHat/(y-y)", expect_clean=False)
    assert errors and "edge 0" in errors[0]
    _, _, errors = de_rham(run_filter, grid, 1, use_array="nothing", expect_clean=False)
    assert errors and "nothing" in errors[0]
    P, _ = meshes.grid_to_arrays(grid)
    arr = numpy_to_vtk(P[:, 0].copy(), deep=1)
    arr.SetName("s")
    grid.GetPointData().AddArray(arr)
    _, _, errors = de_rham(run_filter, grid, 2, use_array="s", expect_clean=False)
    assert errors and "3-component" in errors[0]
    alg = vtkdec.vtkDECVolumeDeRham()
    alg.SetInputData(meshes.tetrahedral_box(1))
    alg.UseInputArrayOn()
    alg.SetDegree(1)
    _, errors, _ = run_filter(alg)
    assert errors and "active point vectors" in errors[0]


def test_properties_are_clamped_with_a_warning():
    from dectest import capture_vtk_messages
    alg = vtkdec.vtkDECVolumeDeRham()
    assert (alg.GetDegree(), alg.GetQuadraturePoints(), alg.GetExpression(),
            alg.GetOutputArrayName()) == (1, 4, "-y*iHat + x*jHat", "DeRham")
    with capture_vtk_messages(alg) as messages:
        alg.SetDegree(4)
        alg.SetQuadraturePoints(0)
    assert (alg.GetDegree(), alg.GetQuadraturePoints()) == (3, 1)
    assert len(messages.warnings) == 2
