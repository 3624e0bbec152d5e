"""The volume filters' shared form handling (vtkDECVolumeUtilities), through a filter.

What every volume filter inherits from it: where a selected array is read from (point data
a 0-form, field data of E tuples a 1-form and of F tuples a 2-form, cell data a 3-form),
the errors that name a wrong tuple count or a non-finite value, the stored result marked
with its form keys and made the active attribute, and the "Edges" and "Triangles" output
ports (one line per edge, one triangle per triangle, in DECEdges and DECTriangles order,
with the forms of that degree as cell data). References are the tables computed here.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

GRID = lambda: meshes.tetrahedral_box(2, jitter=0.2, seed=3)  # noqa: E731


def tables(grid):
    points, tets = meshes.grid_to_arrays(grid)
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                                    tets[:, [0, 1, 2]]]), axis=1)
    triangles = np.unique(faces, axis=0)
    edges = np.unique(np.sort(triangles[:, [[0, 1], [0, 2], [1, 2]]].reshape(-1, 2), axis=1),
                      axis=0)
    return points, tets, edges, triangles


def add(data, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=1)
    array.SetName(name)
    data.AddArray(array)


def derivative(grid, association, name, dual=False):
    f = vtkdec.vtkDECVolumeExteriorDerivative()
    f.SetInputData(grid)
    f.SetDual(dual)
    f.SetInputArrayToProcess(0, 0, 0, association, name)
    return f, dectest.run_filter(f)


def test_the_degree_follows_from_where_the_array_is():
    grid = GRID()
    points, tets, edges, triangles = tables(grid)
    add(grid.GetPointData(), "u", points[:, 0])
    add(grid.GetFieldData(), "w", np.arange(len(edges)))
    add(grid.GetFieldData(), "s", np.arange(len(triangles)))
    add(grid.GetCellData(), "c", np.ones(len(tets)))
    expected = {("u", 0): (1, "field", len(edges)), ("w", 2): (2, "field", len(triangles)),
                ("s", 2): (3, "cell", len(tets))}
    for (name, association), (degree, where, n) in expected.items():
        f, (out, errors, _) = derivative(grid, association, name)
        assert not errors, errors
        data = out.GetFieldData() if where == "field" else out.GetCellData()
        result = data.GetArray("ExteriorDerivative")
        assert result.GetNumberOfTuples() == n
        assert vtkdec.form_info(result) == (degree, False)
    # A cell array is a 3-form: its primal derivative is zero, refused by name.
    _, (out, errors, _) = derivative(grid, 1, "c")
    assert any("3-form" in e for e in errors)


def test_wrong_tuple_counts_and_non_finite_values_are_named():
    grid = GRID()
    points, tets, edges, triangles = tables(grid)
    add(grid.GetFieldData(), "odd", np.zeros(len(edges) + 1))
    _, (_, errors, _) = derivative(grid, 2, "odd")
    assert any("'odd' has %d tuples" % (len(edges) + 1) in e and str(len(edges)) in e and
               str(len(triangles)) in e for e in errors), errors
    values = points[:, 0].copy()
    values[5] = np.nan
    add(grid.GetPointData(), "bad", values)
    _, (_, errors, _) = derivative(grid, 0, "bad")
    assert any("non-finite value at tuple 5" in e for e in errors), errors
    _, (_, errors, _) = derivative(grid, 0, "missing")
    assert any("'missing' not found" in e for e in errors), errors


def test_results_become_the_active_attribute():
    grid = GRID()
    points, tets, edges, triangles = tables(grid)
    add(grid.GetFieldData(), "w", np.ones(len(edges)))
    add(grid.GetFieldData(), "s", np.ones(len(triangles)))
    # A dual 1-form (on the triangles) gives a dual 2-form on the edges: field data.
    f, (out, errors, _) = derivative(grid, 2, "s", dual=True)
    assert not errors
    assert vtkdec.form_info(out.GetFieldData().GetArray("ExteriorDerivative")) == (2, True)
    # The dual derivative of a dual 2-form (edges) is a dual 3-form on the points: active.
    f, (out, errors, _) = derivative(grid, 2, "w", dual=True)
    assert not errors
    assert out.GetPointData().GetScalars().GetName() == "ExteriorDerivative"


def test_edges_and_triangles_ports_carry_the_forms_in_table_order():
    grid = GRID()
    points, tets, edges, triangles = tables(grid)
    u = points[:, 0] ** 2 + points[:, 1]
    add(grid.GetPointData(), "u", u)
    f, (out, errors, _) = derivative(grid, 0, "u")
    assert not errors
    du = u[edges[:, 1]] - u[edges[:, 0]]
    lines = f.GetOutput(1)
    assert lines.GetNumberOfCells() == len(edges)
    connectivity = vtk_to_numpy(lines.GetCells().GetConnectivityArray()).reshape(-1, 2)
    np.testing.assert_array_equal(connectivity, edges)
    np.testing.assert_allclose(vtk_to_numpy(lines.GetCellData().GetArray("ExteriorDerivative")),
                               du, atol=1e-15)
    # d1 of that 1-form on the Triangles port (zero: d d = 0), the 1-form not there.
    f2 = vtkdec.vtkDECVolumeExteriorDerivative()
    f2.SetInputConnection(f.GetOutputPort())
    f2.SetInputArrayToProcess(0, 0, 0, 2, "ExteriorDerivative")
    f2.SetOutputArrayName("dd")
    out2, errors, _ = dectest.run_filter(f2)
    assert not errors
    faces = f2.GetOutput(2)
    assert faces.GetNumberOfCells() == len(triangles)
    connectivity = vtk_to_numpy(faces.GetCells().GetConnectivityArray()).reshape(-1, 3)
    np.testing.assert_array_equal(connectivity, triangles)
    dd = vtk_to_numpy(faces.GetCellData().GetArray("dd"))
    assert np.abs(dd).max() <= 1e-14
    assert faces.GetCellData().GetArray("ExteriorDerivative") is None  # a 1-form: edges only
    assert f2.GetOutput(1).GetCellData().GetArray("ExteriorDerivative") is not None
