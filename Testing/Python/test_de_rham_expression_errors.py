"""Expressions that cannot be evaluated are errors (issue 7, item 7).

VTK 9.2's function parser divides a vector by a zero scalar without a word
(``x*iHat/0`` evaluates to ``x*iHat``); a scalar division by zero it reports.
vtkDECDeRham must refuse every expression that cannot be evaluated somewhere
on the mesh, naming the element, and must still compute vector divisions that
are defined everywhere, with the values computed here from the coordinates.
"""

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy

import dectest


def de_rham(mesh, degree, expression, points=3):
    f = vtkdec.vtkDECDeRham()
    f.SetInputData(mesh)
    f.SetDegree(degree)
    f.SetExpression(expression)
    f.SetQuadraturePoints(points)
    return dectest.run_filter(f)


@pytest.mark.parametrize("expression", [
    "x*iHat/0", "(x*iHat)/0", "iHat/0*x", "x*iHat/(y-y)", "(x*iHat + jHat)/(2 - 2)",
    "iHat/0^2", "jHat/-(z-z)", "x*iHat/(1/0)", "iHat/(x*0)",
])
def test_vector_divided_by_zero_is_an_error(expression):
    output, errors, _ = de_rham(meshes.icosphere(1), 1, expression)
    assert errors, "no error for " + expression
    assert "divide by zero" in errors[0] and expression in errors[0], errors[0]
    assert "edge" in errors[0]
    assert output.GetNumberOfPoints() == 0


def test_vector_divided_by_a_field_that_vanishes_on_one_quadrature_point_is_an_error():
    # y = 0 on the equator, where edges and their Gauss points lie on the icosphere.
    output, errors, _ = de_rham(meshes.icosphere(1), 1, "x*iHat/y")
    assert errors and "divide by zero" in errors[0]
    assert output.GetNumberOfPoints() == 0


@pytest.mark.parametrize("degree, expression", [(0, "x/0"), (0, "1/(x-x)"), (2, "iHat/0")])
def test_scalar_and_flux_divisions_by_zero_are_errors(degree, expression):
    _, errors, _ = de_rham(meshes.icosphere(1), degree, expression)
    assert errors and "divide by zero" in errors[0]


def test_defined_vector_divisions_give_the_exact_integrals():
    mesh = meshes.icosphere(2)
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    # F = (x iHat + y jHat) / 4 + kHat / 2^2 - jHat/-(2): exact line integrals
    # along edge a -> b are (b.x^2 - a.x^2 + b.y^2 - a.y^2) / 8 + (b.z - a.z) / 4 + (b.y - a.y) / 2.
    output, errors, warnings = de_rham(mesh, 1, "(x*iHat + y*jHat)/4 + kHat/2^2 - jHat/-(2)")
    assert not errors, errors
    edges = vtk_to_numpy(output.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    a, b = xyz[edges[:, 0]], xyz[edges[:, 1]]
    expected = ((b[:, 0] ** 2 - a[:, 0] ** 2 + b[:, 1] ** 2 - a[:, 1] ** 2) / 8
                + (b[:, 2] - a[:, 2]) / 4 + (b[:, 1] - a[:, 1]) / 2)
    values = vtk_to_numpy(output.GetFieldData().GetArray("DeRham")).astype(float)
    np.testing.assert_allclose(values, expected, rtol=0, atol=1e-15)


def test_vector_division_by_a_field_that_never_vanishes_is_computed():
    mesh = meshes.icosphere(2)
    output, errors, _ = de_rham(mesh, 1, "iHat/(z+3)", points=6)
    assert not errors, errors
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    edges = vtk_to_numpy(output.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    a, b = xyz[edges[:, 0]], xyz[edges[:, 1]]
    # Along the segment, z = a.z + s (b.z - a.z): integral of dx / (z + 3).
    dz = b[:, 2] - a[:, 2]
    dx = b[:, 0] - a[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        exact = np.where(np.abs(dz) > 1e-12,
                         dx / dz * np.log((b[:, 2] + 3) / (a[:, 2] + 3)),
                         dx / (a[:, 2] + 3))
    values = vtk_to_numpy(output.GetFieldData().GetArray("DeRham")).astype(float)
    np.testing.assert_allclose(values, exact, rtol=1e-9, atol=1e-12)
