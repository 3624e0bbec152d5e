"""Hodge decomposition omega = d alpha + delta beta + h: orthogonality, closedness
and co-closedness of the parts, known decompositions, the harmonic dimension 2g on
the torus and the shared genus-2 / genus-4 meshes (b1 on surfaces with boundary),
the harmonic basis, factor reuse and refused input."""
import os

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import dectest

H = vtkdec.vtkDECHodgeDecomposition
FIELD = 2  # SetInputArrayToProcess association: field data (1-forms)
DUAL_NAMES = {0: "barycentric", 1: "circumcentric", 2: "incentric"}


def bundled_torus(source_dir):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(source_dir, "Data", "torus.vtp"))
    reader.Update()
    return reader.GetOutput()


def annulus(n_radial=6, n_angular=40, inner=0.5):
    """A flat annulus (b1 = 1), built from coordinates."""
    r = np.linspace(inner, 1.0, n_radial + 1)
    a = np.linspace(0, 2 * np.pi, n_angular, endpoint=False)
    R, A = np.meshgrid(r, a, indexing="ij")
    A = A + 0.5 * (np.arange(n_radial + 1)[:, None] % 2) * (2 * np.pi / n_angular)
    pts = np.stack([R * np.cos(A), R * np.sin(A), 0 * R], axis=-1).reshape(-1, 3)
    tris = []
    for i in range(n_radial):
        for j in range(n_angular):
            p, q = i * n_angular + j, i * n_angular + (j + 1) % n_angular
            p2, q2 = p + n_angular, q + n_angular
            tris += [(p, q, q2), (p, q2, p2)]
    return meshes.from_arrays(pts, np.array(tris))


def add_field(pd, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    pd.GetFieldData().AddArray(array)
    return array


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def decompose(pd, omega, expect_warnings=False, **settings):
    add_field(pd, "omega", omega)
    h = H()
    h.SetInputData(pd)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    for key, value in settings.items():
        getattr(h, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(h)
    assert not errors, errors
    if not expect_warnings:
        assert not warnings, warnings
    return h, out


def used_operators(pd, out):
    name = out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0)
    return vtkdec.operators(pd, name.lower())


def check_decomposition(pd, out, omega):
    ops = used_operators(pd, out)
    s1 = ops.star1.diagonal()
    assert np.all(s1 > 0)
    inner = lambda a, b: a @ (s1 * b)
    ex, co, ha = (field(out, n) for n in ("Exact", "Coexact", "Harmonic"))
    scale = inner(omega, omega)
    # Mutually orthogonal in the *1 inner product.
    for a, b in ((ex, co), (ex, ha), (co, ha)):
        assert abs(inner(a, b)) <= 1e-10 * scale
    # They sum to omega.
    assert np.abs(ex + co + ha - omega).max() <= 1e-12 * max(1.0, np.abs(omega).max())
    # The exact part is d alpha, the co-exact part delta beta = *1^-1 d1^T *2 beta.
    alpha = vtk_to_numpy(out.GetPointData().GetArray("ExactPotential"))
    beta = vtk_to_numpy(out.GetCellData().GetArray("CoexactPotential"))
    np.testing.assert_allclose(ops.d0 @ alpha, ex, atol=1e-12 * np.sqrt(scale))
    np.testing.assert_allclose((ops.d1.T @ (ops.star2 @ beta)) / s1, co, atol=1e-10 * np.sqrt(scale))
    # Closed / co-closed.
    tol = 1e-9 * np.sqrt(scale)
    assert np.abs(ops.d1 @ ex).max() <= tol
    assert np.abs(ops.d0.T @ (s1 * co)).max() <= tol
    assert np.abs(ops.d1 @ ha).max() <= tol
    assert np.abs(ops.d0.T @ (s1 * ha)).max() <= tol
    # The norms.
    for name, part in (("ExactNorm", ex), ("CoexactNorm", co), ("HarmonicNorm", ha)):
        assert abs(field(out, name)[0] - np.sqrt(inner(part, part))) <= 1e-12 * np.sqrt(scale)
    return ex, co, ha


def random_form(pd, seed=0):
    ne = vtkdec.operators(pd).d0.shape[0]
    return np.random.default_rng(seed).standard_normal(ne)


MESHES = {
    "icosphere": lambda src: meshes.icosphere(3),
    "torus": lambda src: bundled_torus(src),
    "hemisphere": lambda src: meshes.hemisphere(3),
    "disk": lambda src: meshes.disk(),
    "annulus": lambda src: annulus(),
}
EXPECTED_B1 = {"icosphere": 0, "torus": 2, "hemisphere": 0, "disk": 0, "annulus": 1}


@pytest.mark.parametrize("name", sorted(MESHES))
def test_parts_are_orthogonal_closed_and_coclosed(name, source_dir):
    pd = MESHES[name](source_dir)
    omega = random_form(pd)
    # Barycentric: positive *1 on every mesh here (no fallback warning).
    h, out = decompose(pd, omega, DualType=H.BARYCENTRIC)
    ex, co, ha = check_decomposition(pd, out, omega)
    assert np.linalg.norm(ex) > 0 and np.linalg.norm(co) > 0
    size = out.GetFieldData().GetArray("HarmonicBasisSize").GetValue(0)
    assert size == EXPECTED_B1[name]
    if size == 0:
        assert field(out, "HarmonicNorm")[0] <= 1e-10 * np.linalg.norm(omega)


def test_default_is_the_always_positive_barycentric_star_without_a_warning():
    """On a non-Delaunay mesh the default runs as asked: no fallback, no warning."""
    assert H().GetDualType() == H.BARYCENTRIC
    pd = meshes.torus()  # some cot a + cot b <= 0
    omega = random_form(pd)
    _, out = decompose(pd, omega)  # asserts no warning
    assert out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0) == "Barycentric"
    check_decomposition(pd, out, omega)


def test_circumcentric_star_is_used_when_positive():
    pd = meshes.icosphere(3)  # well-centred: all cotan weights positive
    omega = random_form(pd)
    _, out = decompose(pd, omega, DualType=H.CIRCUMCENTRIC)
    assert out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0) == "Circumcentric"
    check_decomposition(pd, out, omega)


def test_non_positive_circumcentric_star_falls_back_to_barycentric(source_dir):
    pd = meshes.torus()  # quads split into near-right triangles: some cot a + cot b <= 0
    assert np.any(vtkdec.operators(pd).star1.diagonal() <= 0)
    omega = random_form(pd)
    _, out = decompose(pd, omega, expect_warnings=True, DualType=H.CIRCUMCENTRIC)
    assert out.GetFieldData().GetAbstractArray("HodgeStarDualType").GetValue(0) == "Barycentric"
    check_decomposition(pd, out, omega)


def test_known_parts_are_recovered():
    """omega = d f + *1^-1 d1^T g: the exact part is d f, the co-exact part the second term,
    and the harmonic part vanishes on the sphere."""
    pd = meshes.icosphere(3)
    ops = vtkdec.operators(pd)
    pts, tris = meshes.to_arrays(pd)
    f = pts[:, 0] * pts[:, 2] + pts[:, 1] ** 2
    centers = pts[tris].mean(axis=1)
    g = np.sin(3 * centers[:, 0]) + centers[:, 2]
    s1 = ops.star1.diagonal()
    exact, coexact = ops.d0 @ f, (ops.d1.T @ g) / s1
    _, out = decompose(pd, exact + coexact, DualType=H.CIRCUMCENTRIC)
    np.testing.assert_allclose(field(out, "Exact"), exact, atol=1e-10)
    np.testing.assert_allclose(field(out, "Coexact"), coexact, atol=1e-10)
    assert np.abs(field(out, "Harmonic")).max() < 1e-10
    # alpha = f up to the gauge (barycentric-area-weighted mean zero).
    alpha = vtk_to_numpy(out.GetPointData().GetArray("ExactPotential"))
    area = vtkdec.operators(pd, "barycentric").star0.diagonal()
    np.testing.assert_allclose(alpha, f - np.sum(area * f) / np.sum(area), atol=1e-10)
    assert abs(np.sum(area * alpha)) < 1e-12


def test_multiple_components_decompose_independently():
    a, b = meshes.icosphere(2), annulus()
    pa, ta = meshes.to_arrays(a)
    pb, tb = meshes.to_arrays(b)
    pd = meshes.from_arrays(np.vstack([pa, pb + [3, 0, 0]]), np.vstack([ta, tb + len(pa)]))
    omega = random_form(pd, seed=3)
    _, out = decompose(pd, omega, DualType=H.BARYCENTRIC)
    check_decomposition(pd, out, omega)
    assert out.GetFieldData().GetArray("HarmonicBasisSize").GetValue(0) == 1


def check_basis(pd, out, expected):
    assert out.GetFieldData().GetArray("HarmonicBasisSize").GetValue(0) == expected
    ops = used_operators(pd, out)
    s1 = ops.star1.diagonal()
    basis = np.stack([field(out, "HarmonicBasis%d" % k) for k in range(expected)], axis=1) \
        if expected else np.zeros((ops.d0.shape[0], 0))
    assert out.GetFieldData().GetArray("HarmonicBasis%d" % expected) is None
    if expected == 0:
        return basis
    gram = basis.T @ (s1[:, None] * basis)
    assert np.linalg.matrix_rank(gram, tol=1e-8 * np.abs(gram).max()) == expected
    # The squared norm of a 1-form is scale-free in 2D; integer periods keep it away from 0.
    assert np.linalg.eigvalsh(gram).min() > 1e-3
    scale = np.sqrt(np.diag(gram)).max()
    assert np.abs(ops.d1 @ basis).max() <= 1e-9 * scale  # closed
    assert np.abs(ops.d0.T @ (s1[:, None] * basis)).max() <= 1e-9 * scale  # co-closed
    return basis


@pytest.mark.parametrize("name", sorted(MESHES))
def test_harmonic_basis_on_bundled_meshes(name, source_dir):
    pd = MESHES[name](source_dir)
    _, out = decompose(pd, random_form(pd), DualType=H.BARYCENTRIC, ComputeHarmonicBasis=True)
    check_basis(pd, out, EXPECTED_B1[name])


def test_harmonic_basis_of_vtkdec_torus():
    pd = meshes.torus()
    _, out = decompose(pd, random_form(pd), DualType=H.BARYCENTRIC, ComputeHarmonicBasis=True)
    basis = check_basis(pd, out, 2)
    # The harmonic part of omega lies in the span of the basis.
    s1 = used_operators(pd, out).star1.diagonal()
    h = field(out, "Harmonic")
    coef = np.linalg.solve(basis.T @ (s1[:, None] * basis), basis.T @ (s1 * h))
    assert np.abs(basis @ coef - h).max() < 1e-9 * np.abs(h).max()


def loop_integral(out, form, loop):
    """Sum of the 1-form over the closed vertex loop, edges oriented along the loop."""
    edges = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).astype(np.int64)
    index = {(int(i), int(j)): e for e, (i, j) in enumerate(edges)}
    total = 0.0
    for a, b in zip(loop, np.roll(loop, -1)):
        total += form[index[(a, b)]] if a < b else -form[index[(b, a)]]
    return total


def test_annulus_harmonic_form_has_unit_period_around_the_hole():
    """The basis form is the harmonic representative of its class: period +-1 around the hole,
    the same around every concentric ring (it is closed), and tangential (co-closed) at the
    boundary."""
    n_radial, n_angular = 6, 40
    pd = annulus(n_radial, n_angular)
    _, out = decompose(pd, random_form(pd), DualType=H.BARYCENTRIC, ComputeHarmonicBasis=True)
    h = check_basis(pd, out, 1)[:, 0]
    periods = [loop_integral(out, h, np.arange(n_angular) + ring * n_angular)
               for ring in range(n_radial + 1)]
    np.testing.assert_allclose(np.abs(periods), 1.0, atol=1e-12)
    assert np.ptp(periods) < 1e-12


@pytest.mark.parametrize("filename, genus", [("eight.off", 2), ("fertility.off", 4)])
def test_harmonic_dimension_is_twice_the_genus(shared_meshes_dir, filename, genus):
    path = dectest.shared_mesh_path(filename)
    clean = vtkCleanPolyData()
    clean.SetInputData(dectest.read_mesh(path))
    clean.Update()
    pd = clean.GetOutput()
    omega = random_form(pd, seed=genus)
    _, out = decompose(pd, omega, DualType=H.BARYCENTRIC, ComputeHarmonicBasis=True)
    check_decomposition(pd, out, omega)
    check_basis(pd, out, 2 * genus)


def test_harmonic_forms_are_their_own_harmonic_part(source_dir):
    pd = bundled_torus(source_dir)
    _, out = decompose(pd, random_form(pd), DualType=H.BARYCENTRIC, ComputeHarmonicBasis=True)
    h0 = field(out, "HarmonicBasis0")
    _, out2 = decompose(pd, h0, DualType=H.BARYCENTRIC)
    np.testing.assert_allclose(field(out2, "Harmonic"), h0, atol=1e-10)
    assert np.abs(field(out2, "Exact")).max() < 1e-10
    assert np.abs(field(out2, "Coexact")).max() < 1e-10


def test_factorizations_are_reused_when_only_omega_changes():
    pd = meshes.icosphere(2)
    h, out = decompose(pd, random_form(pd), DualType=H.CIRCUMCENTRIC)
    assert h.GetNumberOfFactorizations() == 2  # exact and co-exact systems
    array = pd.GetFieldData().GetArray("omega")
    vtk_to_numpy(array)[:] = random_form(pd, seed=5)
    array.Modified()
    out, errors, _ = dectest.run_filter(h)
    assert not errors
    check_decomposition(pd, out, random_form(pd, seed=5))
    assert h.GetNumberOfFactorizations() == 2
    h.SetDualTypeToBarycentric()
    dectest.run_filter(h)
    assert h.GetNumberOfFactorizations() == 4


def test_several_components_of_omega():
    pd = meshes.icosphere(2)
    w1, w2 = random_form(pd, 1), random_form(pd, 2)
    _, out = decompose(pd, np.stack([w1, w2], axis=1))
    _, out1 = decompose(pd, w1)
    np.testing.assert_allclose(field(out, "Exact")[:, 0], field(out1, "Exact"), atol=1e-12)
    assert field(out, "ExactNorm").ravel().shape == (2,)


def test_refused_input():
    pd = meshes.icosphere(1)
    # A point array is not a 1-form.
    h = H()
    h.SetInputData(pd)
    pd.GetPointData().AddArray(numpy_to_vtk(np.ones(pd.GetNumberOfPoints()), deep=1))
    pd.GetPointData().GetArray(0).SetName("p")
    h.SetInputArrayToProcess(0, 0, 0, 0, "p")
    _, errors, _ = dectest.run_filter(h)
    assert errors and "1-forms" in errors[0]
    # A dual 1-form.
    dual = add_field(pd, "dual", random_form(pd))
    vtkdec.vtkDECComplex.MarkForm(dual, 1, True)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "dual")
    _, errors, _ = dectest.run_filter(h)
    assert errors and "dual 1-form" in errors[0]
    # Inconsistent orientation: one triangle reversed.
    pts, tris = meshes.to_arrays(meshes.icosphere(1))
    tris[0] = tris[0][::-1]
    bad = meshes.from_arrays(pts, tris)
    add_field(bad, "omega", random_form(bad))
    h = H()
    h.SetInputData(bad)
    h.SetInputArrayToProcess(0, 0, 0, FIELD, "omega")
    _, errors, _ = dectest.run_filter(h)
    assert any("consistently oriented" in e for e in errors), errors
