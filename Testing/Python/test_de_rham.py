"""vtkDECDeRham: quadrature exactness, Stokes' theorem, sampling, point arrays, orientation, errors.

Every reference is computed here from the coordinates, independently of the
filter's quadrature tables. Polynomial fields are integrated exactly in
rational arithmetic (fractions.Fraction, the float coordinates converted
exactly): restricted to an edge r(s) = a + s (b - a) or a triangle
r(s, t) = a + s (b - a) + t (c - a) the integrand is a polynomial in s (and t),
expanded exactly and integrated term by term with integral s^i ds = 1 / (i + 1)
and, over the reference triangle, integral s^i t^j ds dt = i! j! / (i + j + 2)!.
(numpy.polynomial in floating point is not good enough for degree 11: the
binomial expansion of (a + s d)^11 cancels to 1e-13.) Vertex values and
potential differences are computed with numpy.
"""
import re
from fractions import Fraction
from math import factorial

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

POINTS = 0

# A few generic triangles (no coordinate 0, no symmetry): 5 points, 4 triangles, 8 edges.
GENERIC_POINTS = np.array([
    [0.31, -0.22, 0.53],
    [1.13, 0.41, -0.37],
    [0.24, 0.93, 0.71],
    [-0.62, 0.17, 0.26],
    [0.57, -0.81, -0.44],
])
GENERIC_TRIANGLES = np.array([[0, 1, 2], [0, 2, 3], [0, 4, 1], [3, 4, 0]])


def generic_mesh():
    return meshes.from_arrays(GENERIC_POINTS, GENERIC_TRIANGLES)


def de_rham(pd, degree, expression=None, points=None, array=None, output="DeRham"):
    f = vtkdec.vtkDECDeRham()
    f.SetInputData(pd)
    f.SetDegree(degree)
    if expression is not None:
        f.SetExpression(expression)
    if points is not None:
        f.SetQuadraturePoints(points)
    if array is not None:
        f.UseInputArrayOn()
        f.SetInputArrayToProcess(0, 0, 0, POINTS, array)
    f.SetOutputArrayName(output)
    return dectest.run_filter(f)


def result(out, degree, name="DeRham"):
    data = (out.GetPointData(), out.GetFieldData(), out.GetCellData())[degree]
    array = data.GetArray(name)
    assert array is not None, "no %s array" % name
    assert vtkdec.form_info(array) == (degree, False)
    return vtk_to_numpy(array).astype(float)


def edges_of(out):
    return vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)


def coordinates(pd):
    return vtk_to_numpy(pd.GetPoints().GetData()).astype(float)


def add_point_array(pd, values, name):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)


def exterior_derivative(out, name="DeRham"):
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(out)
    d.SetInputArrayToProcess(0, 0, 0, 2, name)
    d.SetOutputArrayName("d")
    dout, errors, _ = dectest.run_filter(d)
    assert not errors
    return vtk_to_numpy(dout.GetCellData().GetArray("d")).astype(float)


# ---------------------------------------------------------------------------
# Test fields: (expression, python function usable on floats, arrays and Exact polynomials)
# ---------------------------------------------------------------------------

def homogeneous_field(p):
    """F = (y^p, z^p, x^p): every component of degree exactly p, not a gradient."""
    if p == 0:
        return "iHat + jHat + kHat", lambda x, y, z: (x ** 0, x ** 0, x ** 0)
    return ("y^%d*iHat + z^%d*jHat + x^%d*kHat" % (p, p, p),
            lambda x, y, z: (y ** p, z ** p, x ** p))


class Exact:
    """A polynomial in (s, t) with exact rational coefficients: {(i, j): Fraction}."""

    def __init__(self, terms):
        self.terms = {k: v for k, v in terms.items() if v != 0}

    @staticmethod
    def affine(c0, cs, ct=0.0):
        return Exact({(0, 0): Fraction(c0), (1, 0): Fraction(cs), (0, 1): Fraction(ct)})

    def __add__(self, other):
        other = other if isinstance(other, Exact) else Exact({(0, 0): Fraction(other)})
        terms = dict(self.terms)
        for k, v in other.terms.items():
            terms[k] = terms.get(k, 0) + v
        return Exact(terms)

    __radd__ = __add__

    def __mul__(self, other):
        other = other if isinstance(other, Exact) else Exact({(0, 0): Fraction(other)})
        terms = {}
        for (i, j), u in self.terms.items():
            for (k, m), v in other.terms.items():
                terms[(i + k, j + m)] = terms.get((i + k, j + m), 0) + u * v
        return Exact(terms)

    __rmul__ = __mul__

    def __pow__(self, p):
        out = Exact({(0, 0): Fraction(1)})
        for _ in range(p):
            out = out * self
        return out

    def integral_over_segment(self):
        """Integral over s in [0, 1] (t = 0)."""
        return sum(v / (i + 1) for (i, j), v in self.terms.items() if j == 0)

    def integral_over_triangle(self):
        """Integral over s, t >= 0, s + t <= 1."""
        return sum(v * Fraction(factorial(i) * factorial(j), factorial(i + j + 2))
                   for (i, j), v in self.terms.items())


def exact_edge_integral(field, a, b):
    """Integral of F . dr along a -> b, exactly (then rounded once)."""
    d = [Fraction(b[i]) - Fraction(a[i]) for i in range(3)]
    x, y, z = (Exact.affine(a[i], d[i]) for i in range(3))
    F = field(x, y, z)
    return float((F[0] * d[0] + F[1] * d[1] + F[2] * d[2]).integral_over_segment())


def exact_flux(field, a, b, c):
    """Flux of F through triangle (a, b, c) along (b - a) x (c - a), exactly."""
    ab = [Fraction(b[i]) - Fraction(a[i]) for i in range(3)]
    ac = [Fraction(c[i]) - Fraction(a[i]) for i in range(3)]
    N = [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
         ab[0] * ac[1] - ab[1] * ac[0]]
    x, y, z = (Exact.affine(a[i], ab[i], ac[i]) for i in range(3))
    F = field(x, y, z)
    return float((F[0] * N[0] + F[1] * N[1] + F[2] * N[2]).integral_over_triangle())


def test_exact_references_on_closed_forms():
    """The exact integrators against hand-computed values."""
    a, b, c = GENERIC_POINTS[:3]
    N = np.cross(b - a, c - a)
    constant = lambda x, y, z: (1 + 0 * x, 2 + 0 * x, 3 + 0 * x)  # noqa: E731
    assert exact_flux(constant, a, b, c) == pytest.approx(0.5 * np.dot([1, 2, 3], N), rel=1e-15)
    assert exact_edge_integral(constant, a, b) == pytest.approx(np.dot([1, 2, 3], b - a), rel=1e-15)
    # Gradient field of x y z: line integral = potential difference.
    grad = lambda x, y, z: (y * z, x * z, x * y)  # noqa: E731
    assert exact_edge_integral(grad, a, b) == pytest.approx(np.prod(b) - np.prod(a), rel=1e-15)
    # Flux of (x^2, 0, 0) through the unit right triangle in the xz plane ((0,0,0), (0,0,1),
    # (1,0,0)): normal +y, so zero; through ((0,0,0), (0,1,0), (0,0,1)) at x = 0: zero; through
    # ((0,0,0), (1,0,0), (0,1,0)) of (0, 0, x^2): integral of x^2 = 1/12.
    square = lambda x, y, z: (0 * x, 0 * x, x * x)  # noqa: E731
    assert exact_flux(square, np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])) == 1 / 12


# ---------------------------------------------------------------------------
# Quadrature exactness
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("n", range(1, 7))
def test_gauss_legendre_on_edges_is_exact_up_to_degree_2n_minus_1(n):
    pd = generic_mesh()
    P = coordinates(pd)
    for p in range(0, 2 * n + 1):
        expression, field = homogeneous_field(p)
        out, errors, warnings = de_rham(pd, 1, expression, points=n)
        assert not errors and not warnings
        edges = edges_of(out)
        exact = np.array([exact_edge_integral(field, P[i], P[j]) for i, j in edges])
        error = np.abs(result(out, 1) - exact) / np.abs(exact)
        if p <= 2 * n - 1:
            assert error.max() < 1e-13, (n, p, error.max())
        else:
            assert error.max() > 1e-8, (n, p, error.max())  # degree 2n: no longer exact


@pytest.mark.parametrize("n", range(1, 7))
def test_collapsed_triangle_rule_is_exact_up_to_degree_2n_minus_1(n):
    pd = generic_mesh()
    P = coordinates(pd)
    for p in range(0, 2 * n + 1):
        expression, field = homogeneous_field(p)
        out, errors, warnings = de_rham(pd, 2, expression, points=n)
        assert not errors and not warnings
        exact = np.array([exact_flux(field, *P[t]) for t in GENERIC_TRIANGLES])
        error = np.abs(result(out, 2) - exact) / np.abs(exact)
        if p <= 2 * n - 1:
            assert error.max() < 1e-13, (n, p, error.max())
        else:
            assert error.max() > 1e-8, (n, p, error.max())


def test_default_is_four_points_and_the_count_is_clamped():
    f = vtkdec.vtkDECDeRham()
    assert f.GetQuadraturePoints() == 4
    assert f.GetDegree() == 1
    assert f.GetExpression() == "-y*iHat + x*jHat"
    assert f.GetOutputArrayName() == "DeRham"
    assert not f.GetUseInputArray()
    f.SetQuadraturePoints(0)
    assert f.GetQuadraturePoints() == 1
    f.SetQuadraturePoints(9)
    assert f.GetQuadraturePoints() == 6
    # Degree 7 along edges: exact with the default 4 points, not with 3.
    pd = generic_mesh()
    P = coordinates(pd)
    expression, field = homogeneous_field(7)
    out4, _, _ = de_rham(pd, 1, expression)
    out3, _, _ = de_rham(pd, 1, expression, points=3)
    exact = np.array([exact_edge_integral(field, P[i], P[j]) for i, j in edges_of(out4)])
    assert np.abs(result(out4, 1) - exact).max() < 1e-13 * np.abs(exact).max()
    assert np.abs(result(out3, 1) - exact).max() > 1e-8 * np.abs(exact).max()


# ---------------------------------------------------------------------------
# Stokes' theorem
# ---------------------------------------------------------------------------

PHI = "x^2*y + sin(z)"
GRAD_PHI = "2*x*y*iHat + x^2*jHat + cos(z)*kHat"


@pytest.mark.parametrize("mesh", ["icosphere", "torus", "hemisphere"])
def test_one_form_of_a_gradient_is_the_potential_difference_and_closed(mesh):
    pd = getattr(meshes, mesh)()
    P = coordinates(pd)
    out, errors, warnings = de_rham(pd, 1, GRAD_PHI)
    assert not errors and not warnings
    edges = edges_of(out)
    phi = P[:, 0] ** 2 * P[:, 1] + np.sin(P[:, 2])
    w = result(out, 1)
    np.testing.assert_allclose(w, phi[edges[:, 1]] - phi[edges[:, 0]], rtol=0, atol=1e-13)
    assert np.abs(exterior_derivative(out)).max() < 1e-12


def test_d0_of_the_zero_form_equals_the_one_form_of_the_gradient():
    pd = meshes.icosphere(3)
    out0, errors0, _ = de_rham(pd, 0, PHI)
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(out0)
    d.SetInputArrayToProcess(0, 0, 0, POINTS, "DeRham")
    dout, errors, _ = dectest.run_filter(d)
    out1, errors1, _ = de_rham(pd, 1, GRAD_PHI)
    assert not (errors0 or errors or errors1)
    d0u = vtk_to_numpy(dout.GetFieldData().GetArray("ExteriorDerivative"))
    np.testing.assert_allclose(d0u, result(out1, 1), rtol=0, atol=1e-13)


F_EXPR = "y^2*iHat - x*z*jHat + x*y*z*kHat"
CURL_F_EXPR = "(x*z + x)*iHat - y*z*jHat + (-z - 2*y)*kHat"  # curl (y^2, -x z, x y z)


def stokes_defect(pd, n, field=F_EXPR, curl=CURL_F_EXPR):
    out1, errors1, _ = de_rham(pd, 1, field, points=n)
    out2, errors2, _ = de_rham(pd, 2, curl, points=n)
    assert not errors1 and not errors2
    flux = result(out2, 2)
    return np.abs(exterior_derivative(out1) - flux).max() / np.abs(flux).max()


def test_curl_reference_is_the_curl():
    """The curl written above, checked by central differences of F."""
    F = lambda x, y, z: np.array([y ** 2, -x * z, x * y * z])  # noqa: E731
    curl = lambda x, y, z: np.array([x * z + x, -y * z, -z - 2 * y])  # noqa: E731
    h = 1e-5
    for q in GENERIC_POINTS:
        J = np.empty((3, 3))  # J[i, j] = dF_i / dx_j
        for j in range(3):
            e = np.zeros(3)
            e[j] = h
            J[:, j] = (F(*(q + e)) - F(*(q - e))) / (2 * h)
        numeric = np.array([J[2, 1] - J[1, 2], J[0, 2] - J[2, 0], J[1, 0] - J[0, 1]])
        np.testing.assert_allclose(numeric, curl(*q), atol=1e-9)


@pytest.mark.parametrize("mesh", ["icosphere", "torus"])
def test_stokes_d1_of_the_one_form_is_the_flux_of_the_curl(mesh):
    """F is cubic and curl F quadratic: exact from 2 points on; 1 point is not."""
    pd = getattr(meshes, mesh)()
    defects = [stokes_defect(pd, n) for n in range(1, 7)]
    assert defects[0] > 1e-6, defects
    for n in range(2, 7):
        assert defects[n - 1] < 1e-12, defects


@pytest.mark.parametrize("mesh", ["icosphere", "torus"])
def test_stokes_defect_vanishes_as_the_quadrature_grows_for_a_smooth_field(mesh):
    pd = getattr(meshes, mesh)()
    field = "sin(2*y)*iHat + cos(x*z)*jHat + exp(x)*y*kHat"
    # curl of (sin 2y, cos xz, e^x y): (e^x + x sin xz, -e^x y, -z sin xz - 2 cos 2y)
    curl = "(exp(x) + x*sin(x*z))*iHat - exp(x)*y*jHat + (-z*sin(x*z) - 2*cos(2*y))*kHat"
    defects = [stokes_defect(pd, n, field, curl) for n in range(1, 7)]
    for n in range(1, 4):
        assert defects[n] < 0.1 * defects[n - 1], defects
    assert defects[-1] < 1e-12, defects


# ---------------------------------------------------------------------------
# 0-forms, point arrays, orientation, storage
# ---------------------------------------------------------------------------

def test_zero_form_samples_the_expression_at_the_vertices():
    pd = meshes.torus()
    P = coordinates(pd)
    out, errors, warnings = de_rham(pd, 0, PHI + " + coordsX*coordsZ + mag(coords)")
    assert not errors and not warnings
    expected = (P[:, 0] ** 2 * P[:, 1] + np.sin(P[:, 2]) + P[:, 0] * P[:, 2]
                + np.linalg.norm(P, axis=1))
    np.testing.assert_allclose(result(out, 0), expected, rtol=1e-15, atol=1e-15)


def test_isolated_points_get_zero_in_the_zero_form():
    P = np.vstack([GENERIC_POINTS, [[3.0, 2.0, 1.0]]])
    pd = meshes.from_arrays(P, GENERIC_TRIANGLES)
    out, errors, _ = de_rham(pd, 0, "x + 10")
    assert not errors
    values = result(out, 0)
    np.testing.assert_allclose(values[:5], GENERIC_POINTS[:, 0] + 10, rtol=1e-15)
    assert values[5] == 0.0


LINEAR = np.array([[0.7, -1.2, 0.4], [2.0, 0.3, -0.5], [-0.6, 0.9, 1.1]])
OFFSET = np.array([0.25, -1.5, 0.8])
LINEAR_EXPR = ("(0.7*x - 1.2*y + 0.4*z + 0.25)*iHat + (2*x + 0.3*y - 0.5*z - 1.5)*jHat"
               " + (-0.6*x + 0.9*y + 1.1*z + 0.8)*kHat")


@pytest.mark.parametrize("mesh", ["icosphere", "torus", "obtuse_grid"])
def test_point_array_input_is_exact_for_linear_fields(mesh):
    pd = getattr(meshes, mesh)()
    P = coordinates(pd)
    add_point_array(pd, P @ LINEAR.T + OFFSET, "F")
    field = lambda p: p @ LINEAR.T + OFFSET  # noqa: E731
    out1, errors1, _ = de_rham(pd, 1, array="F")
    out2, errors2, _ = de_rham(pd, 2, array="F")
    assert not errors1 and not errors2
    edges = edges_of(out1)
    a, b = P[edges[:, 0]], P[edges[:, 1]]
    # A linear field's line integral is its midpoint value times the edge vector.
    np.testing.assert_allclose(result(out1, 1), np.einsum("ij,ij->i", field(0.5 * (a + b)), b - a),
                               rtol=0, atol=1e-14)
    tris = meshes.to_arrays(pd)[1]
    A, B, C = P[tris[:, 0]], P[tris[:, 1]], P[tris[:, 2]]
    # ... and its flux the centroid value times the area vector.
    N = 0.5 * np.cross(B - A, C - A)
    np.testing.assert_allclose(result(out2, 2), np.einsum("ij,ij->i", field((A + B + C) / 3), N),
                               rtol=0, atol=1e-14)
    # The same field as an expression, with a single quadrature point.
    e1, _, _ = de_rham(pd, 1, LINEAR_EXPR, points=1)
    e2, _, _ = de_rham(pd, 2, LINEAR_EXPR, points=1)
    np.testing.assert_allclose(result(e1, 1), result(out1, 1), rtol=0, atol=1e-14)
    np.testing.assert_allclose(result(e2, 2), result(out2, 2), rtol=0, atol=1e-14)


def test_point_array_zero_form_is_the_array_and_component_counts_are_checked():
    pd = generic_mesh()
    add_point_array(pd, np.arange(5.0) * 1.5, "u")
    add_point_array(pd, np.ones((5, 3)), "V")
    out, errors, _ = de_rham(pd, 0, array="u")
    assert not errors
    np.testing.assert_array_equal(result(out, 0), np.arange(5.0) * 1.5)
    out, errors, _ = de_rham(pd, 1, array="u")
    assert errors and "3-component" in errors[0] and "'u'" in errors[0]
    out, errors, _ = de_rham(pd, 0, array="V")
    assert errors and "1-component" in errors[0]
    out, errors, _ = de_rham(pd, 1, array="missing")
    assert errors and "missing" in errors[0]


def test_reversing_a_triangle_flips_the_sign_of_its_flux():
    pd = meshes.icosphere(2)
    flipped = meshes.reversed_copy(pd)
    expr = "(x + y^2)*iHat + (z - x*y)*jHat + exp(z)*kHat"
    out, errors, _ = de_rham(pd, 2, expr)
    rout, rerrors, _ = de_rham(flipped, 2, expr)
    assert not errors and not rerrors
    flux, rflux = result(out, 2), result(rout, 2)
    np.testing.assert_allclose(rflux, -flux, rtol=1e-12, atol=1e-15)
    # Outward orientation: the flux of r through the unit icosphere is about 4 pi.
    rout, _, _ = de_rham(pd, 2, "coords")
    assert 0.9 * 4 * np.pi < result(rout, 2).sum() <= 4 * np.pi


def test_one_form_orientation_and_storage():
    pd = meshes.single_triangle()
    out, errors, warnings = de_rham(pd, 1, "iHat", output="W")
    assert not errors and not warnings
    edges = edges_of(out)
    np.testing.assert_array_equal(edges, [[0, 1], [0, 2], [1, 2]])
    # Edge i -> j (i < j) of the constant field iHat: the x increment.
    np.testing.assert_allclose(result(out, 1, "W"), [1.0, 0.0, -1.0], atol=1e-15)
    assert out.GetFieldData().GetArray("W").GetNumberOfTuples() == 3
    # Flux of kHat through the right triangle in the xy plane (normal +z): its area.
    out, errors, _ = de_rham(pd, 2, "kHat")
    assert not errors
    np.testing.assert_allclose(result(out, 2), [0.5], rtol=1e-15)
    assert out.GetCellData().GetScalars().GetName() == "DeRham"


def test_flux_cell_array_gives_zero_to_verts_and_lines():
    pd = generic_mesh()
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    verts = vtkCellArray()
    verts.InsertNextCell(1, [0])
    pd.SetVerts(verts)
    out, errors, _ = de_rham(pd, 2, "kHat")
    assert not errors
    values = vtk_to_numpy(out.GetCellData().GetArray("DeRham"))
    assert values.shape == (5,) and values[0] == 0.0
    P = GENERIC_POINTS
    N = 0.5 * np.cross(P[GENERIC_TRIANGLES[:, 1]] - P[GENERIC_TRIANGLES[:, 0]],
                       P[GENERIC_TRIANGLES[:, 2]] - P[GENERIC_TRIANGLES[:, 0]])
    np.testing.assert_allclose(values[1:], N[:, 2], rtol=1e-14)


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("expression", ["x+", "foo*x", "sin(", ""])
def test_an_expression_that_does_not_parse_is_an_error_naming_it(expression):
    out, errors, _ = de_rham(generic_mesh(), 1, expression)
    assert errors
    assert "cannot parse the Expression \"%s\"" % expression in errors[0]
    assert out.GetFieldData().GetArray("DeRham") is None


def test_a_vector_expression_for_degree_zero_is_an_error():
    out, errors, _ = de_rham(generic_mesh(), 0, "x*iHat + y*jHat")
    assert errors
    assert "\"x*iHat + y*jHat\" gives a vector" in errors[0] and "Degree 0" in errors[0]
    assert out.GetPointData().GetArray("DeRham") is None


@pytest.mark.parametrize("degree", [1, 2])
def test_a_scalar_expression_for_degree_one_or_two_is_an_error(degree):
    out, errors, _ = de_rham(generic_mesh(), degree, "x*y")
    assert errors
    assert "\"x*y\" gives a scalar" in errors[0] and "Degree %d" % degree in errors[0]


def test_an_overflow_is_an_error_naming_the_first_bad_edge():
    pd = generic_mesh()
    out, errors, _ = de_rham(pd, 1, "exp(1000*x)*iHat")
    assert errors
    match = re.search(r"on edge (\d+) = \((\d+), (\d+)\)", errors[0])
    assert match and "non-finite" in errors[0], errors[0]
    # exp(1000 x) overflows where x > log(DBL_MAX) / 1000 = 0.7097...: the first
    # edge (DECEdges order) reaching that far is (0, 1), x from 0.31 to 1.13.
    assert match.groups() == ("0", "0", "1")
    assert out.GetFieldData().GetArray("DeRham") is None


def test_an_evaluation_error_names_the_triangle():
    out, errors, _ = de_rham(generic_mesh(), 2, "sqrt(z)*kHat")
    assert errors
    assert re.search(r"on triangle \d+ = \(\d+, \d+, \d+\)", errors[0])
    assert "square root" in errors[0]


def test_empty_input_warns_and_outputs_nothing():
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    out, errors, warnings = de_rham(vtkPolyData(), 1)
    assert not errors and warnings
    assert out.GetNumberOfCells() == 0


# ---------------------------------------------------------------------------
# ParaView proxy
# ---------------------------------------------------------------------------

PVPYTHON_SCRIPT = r"""
import sys
from paraview.simple import *
LoadPlugin(sys.argv[1], remote=False, ns=globals())
sphere = Sphere(ThetaResolution=12, PhiResolution=12)
tri = Triangulate(Input=sphere)
f = DECdeRham(Input=tri)
print("PROPS", sorted(f.ListProperties()))
f.Degree = 2
f.Expression = "coords"
f.QuadraturePoints = 2
f.UpdatePipeline()
print("FLUX", f.CellData.keys(), f.CellData["DeRham"].GetRange()[0] > 0)
f.UseInputArray = 1
f.SelectInputArray = ["POINTS", "Normals"]
f.UpdatePipeline()
print("ARRAY", f.CellData["DeRham"].GetRange()[0] > 0)
"""


def test_pvpython_proxy(run_pvpython):
    run = run_pvpython(PVPYTHON_SCRIPT, 'de_rham_pv.py')
    lines = dict(line.split(" ", 1) for line in run.stdout.splitlines() if " " in line)
    assert lines.get("PROPS") == str(sorted(["Degree", "Expression", "Input", "OutputArrayName",
                                             "QuadraturePoints", "SelectInputArray",
                                             "UseInputArray"])), run.stdout + run.stderr
    assert lines.get("FLUX") == "['DeRham'] True"
    assert lines.get("ARRAY") == "True"


def test_quads_and_cell_arrays_are_refused():
    from vtkmodules.vtkFiltersSources import vtkPlaneSource
    plane = vtkPlaneSource()
    plane.SetResolution(2, 2)
    plane.Update()
    _, errors, _ = de_rham(plane.GetOutput(), 1)
    assert errors and "Triangulate" in errors[0]
    pd = generic_mesh()
    cells = numpy_to_vtk(np.ones((4, 3)), deep=1)
    cells.SetName("C")
    pd.GetCellData().AddArray(cells)
    f = vtkdec.vtkDECDeRham()
    f.SetInputData(pd)
    f.UseInputArrayOn()
    f.SetInputArrayToProcess(0, 0, 0, 1, "C")
    _, errors, _ = dectest.run_filter(f)
    assert errors and "point array" in errors[0] and "vertices" in errors[0]


def test_non_finite_point_array_is_an_error():
    pd = generic_mesh()
    F = np.ones((5, 3))
    F[3, 1] = np.nan
    add_point_array(pd, F, "F")
    out, errors, _ = de_rham(pd, 1, array="F")
    assert errors
    assert out.GetFieldData().GetArray("DeRham") is None
