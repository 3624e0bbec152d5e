"""vtkDECSharp: 1-forms to vectors (Whitney interpolation).

References are computed from the coordinates (see vectorcalc.py).
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes

from vectorcalc import *  # noqa: F401,F403 (the shared numpy references)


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


def test_a_point_array_is_refused_naming_where_a_one_form_comes_from():
    """The error speaks the GUI's language: which array to pick and which filter makes one."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.util.numpy_support import vtk_to_numpy as to_numpy
    import dectest
    pd = vtkdec.meshes.icosphere(1)
    z = numpy_to_vtk(to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    sharp = vtkdec.vtkDECSharp()
    sharp.SetInputData(pd)
    sharp.SetInputArrayToProcess(0, 0, 0, 0, "z")
    _, errors, _ = dectest.run_filter(sharp)
    assert errors and "pick a 1-form" in errors[0] and "DEC de Rham (Degree 1)" in errors[0], errors
    assert "'z' is on vertices" in errors[0], errors
    assert "SetInputArrayToProcess" not in errors[0]
