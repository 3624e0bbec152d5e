"""Geodesic distance by the heat method: sphere and plane references, several
sources, boundary conditions, intrinsic Delaunay, factorization reuse, and the
rescaled heat that cannot underflow.

References are computed here from the coordinates: arccos(p . q) on the unit
sphere (minimum over the sources), Euclidean distance on flat meshes.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkSelection, vtkSelectionNode

import dectest

G = vtkdec.vtkDECGeodesicDistance


def unit_points(pd):
    p = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    return p / np.linalg.norm(p, axis=1)[:, None]


def nearest(points, q):
    q = np.asarray(q, float)
    return int(np.argmin(np.linalg.norm(points - q / np.linalg.norm(q), axis=1)))


def distance(pd, sources=(), filter=None, expect_warnings=False, **settings):
    f = filter or G()
    f.SetInputData(pd)
    f.ClearSourcePointIds()
    for s in sources:
        f.AddSourcePointId(int(s))
    for key, value in settings.items():
        getattr(f, "Set" + key)(value)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors, errors
    if not expect_warnings:
        assert not warnings, warnings
    return vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance")).copy(), f, out


def sphere_reference(points, sources):
    return np.min(np.arccos(np.clip(points @ points[list(sources)].T, -1.0, 1.0)), axis=1)


def mean_relative_error(d, exact):
    mask = exact > 1e-9
    return np.mean(np.abs(d[mask] - exact[mask]) / exact[mask])


def test_sphere_single_source_converges_to_arccos():
    errors = []
    for level in range(2, 6):
        pd = meshes.icosphere(level)
        p = unit_points(pd)
        d, _, _ = distance(pd, [0])
        assert d[0] == pytest.approx(0.0, abs=1e-12)
        errors.append(mean_relative_error(d, sphere_reference(p, [0])))
    assert all(b < 0.75 * a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < 0.01, errors


def test_sphere_several_sources_is_the_nearest_one_and_not_halved():
    pd = meshes.icosphere(5)
    p = unit_points(pd)
    sources = [nearest(p, q) for q in ([0, 0, 1], [1, 0, 0.2], [-0.3, -1, -0.5])]
    d, _, _ = distance(pd, sources)
    exact = sphere_reference(p, sources)
    assert mean_relative_error(d, exact) < 0.015
    assert np.abs(d - exact).max() < 0.06
    singles = np.min([distance(pd, [s])[0] for s in sources], axis=0)
    assert np.abs(d - singles).max() < 0.06
    # Not halved, not doubled: the far field matches in scale.
    far = exact > 0.5
    assert np.median(d[far] / exact[far]) == pytest.approx(1.0, abs=0.01)


def test_sphere_errors_shrink_for_several_sources():
    errors = []
    for level in (3, 4, 5):
        pd = meshes.icosphere(level)
        p = unit_points(pd)
        sources = [nearest(p, q) for q in ([0, 0, 1], [0, 0, -1], [1, 1, 0])]
        errors.append(mean_relative_error(distance(pd, sources)[0], sphere_reference(p, sources)))
    assert errors[0] > errors[1] > errors[2], errors


@pytest.mark.parametrize("bc", [G.NEUMANN, G.DIRICHLET, G.AVERAGE])
def test_flat_disk_matches_euclidean_distance(bc):
    pd = meshes.disk(n_rings=24)
    points, _ = meshes.to_arrays(pd)
    source = int(np.argmin(np.linalg.norm(points - [0.3, 0.2, 0.0], axis=1)))
    d, _, _ = distance(pd, [source], BoundaryCondition=bc)
    exact = np.linalg.norm(points - points[source], axis=1)
    error = mean_relative_error(d, exact)
    assert error < {G.NEUMANN: 0.05, G.DIRICHLET: 0.05, G.AVERAGE: 0.02}[bc], error


def test_average_boundary_condition_is_better_than_the_mean_of_the_two():
    pd = meshes.disk(n_rings=24)
    points, _ = meshes.to_arrays(pd)
    source = int(np.argmin(np.linalg.norm(points - [0.5, 0.0, 0.0], axis=1)))
    exact = np.linalg.norm(points - points[source], axis=1)
    err = {bc: mean_relative_error(distance(pd, [source], BoundaryCondition=bc)[0], exact)
           for bc in (G.NEUMANN, G.DIRICHLET, G.AVERAGE)}
    # Measured: Neumann 0.012, Dirichlet 0.024, Average 0.014.
    assert err[G.AVERAGE] < 0.5 * (err[G.NEUMANN] + err[G.DIRICHLET]), err
    assert err[G.AVERAGE] < 0.02, err


def test_obtuse_grid_with_and_without_intrinsic_delaunay():
    pd = meshes.obtuse_grid(n=24, shear=1.8)
    points, _ = meshes.to_arrays(pd)
    source = int(np.argmin(np.linalg.norm(points - [0.5, 0.5, 0.0], axis=1)))
    exact = np.linalg.norm(points - points[source], axis=1)
    plain, f0, out0 = distance(pd, [source], expect_warnings=True, IntrinsicDelaunay=False)
    flipped, f1, out1 = distance(pd, [source])  # the default
    assert f1.GetIntrinsicDelaunay()
    assert out0.GetFieldData().GetArray("IntrinsicDelaunayFlips") is None
    assert out1.GetFieldData().GetArray("IntrinsicDelaunayFlips").GetValue(0) > 0
    assert f1.GetIntrinsicDelaunayFlips() > 0
    e0, e1 = mean_relative_error(plain, exact), mean_relative_error(flipped, exact)
    assert e1 < e0, (e0, e1)
    assert e1 < 0.05, e1


def test_intrinsic_delaunay_on_a_delaunay_mesh_changes_nothing():
    pd = meshes.icosphere(3)
    plain, _, _ = distance(pd, [5])
    flipped, f, _ = distance(pd, [5], IntrinsicDelaunay=True)
    assert f.GetIntrinsicDelaunayFlips() == 0
    np.testing.assert_array_equal(plain, flipped)


def test_factorizations_are_reused_when_only_the_sources_change():
    pd = meshes.hemisphere(4)
    f = G()
    distance(pd, [0], filter=f)
    first = f.GetNumberOfFactorizations()
    assert first == 3  # Neumann heat, Dirichlet heat (average), Poisson
    distance(pd, [100], filter=f)
    assert f.GetNumberOfFactorizations() == first
    # Several sources: one more factorization (K with the sources held), kept for that set.
    distance(pd, [7, 40], filter=f)
    assert f.GetNumberOfFactorizations() == first + 1
    distance(pd, [40, 7], filter=f)
    distance(pd, [100], filter=f)
    assert f.GetNumberOfFactorizations() == first + 1
    # A new time step: the two heat systems (the pinned K of the Poisson step keeps its factor).
    distance(pd, [100], filter=f, TimeFactor=2.0)
    assert f.GetNumberOfFactorizations() == first + 3
    # Another operator: all three.
    distance(pd, [100], filter=f, IntrinsicDelaunay=False, expect_warnings=True)
    assert f.GetNumberOfFactorizations() == first + 6


def test_sources_from_ids_array_and_selection_agree():
    pd = meshes.icosphere(3)
    ids = [3, 77, 300]
    by_ids, _, _ = distance(pd, ids)
    marks = np.zeros(pd.GetNumberOfPoints())
    marks[ids] = 2.5
    array = numpy_to_vtk(marks, deep=1)
    array.SetName("sources")
    pd.GetPointData().AddArray(array)
    f = G()
    f.SetInputArrayToProcess(0, 0, 0, 0, "sources")
    by_array, _, _ = distance(pd, filter=f)
    np.testing.assert_array_equal(by_ids, by_array)
    id_list = vtkIdList()
    for i in ids:
        id_list.InsertNextId(i)
    f2 = G()
    f2.SetSourcePointIds(id_list)
    f2.SetInputData(pd)
    f2.Update()
    np.testing.assert_array_equal(
        by_ids, vtk_to_numpy(f2.GetOutput().GetPointData().GetArray("GeodesicDistance")))
    node = vtkSelectionNode()
    node.SetFieldType(vtkSelectionNode.POINT)
    node.SetContentType(vtkSelectionNode.INDICES)
    selected = vtkIdTypeArray()
    for i in ids:
        selected.InsertNextValue(i)
    node.SetSelectionList(selected)
    selection = vtkSelection()
    selection.AddNode(node)
    f3 = G()
    f3.SetInputData(pd)
    f3.SetInputData(1, selection)
    out, errors, warnings = dectest.run_filter(f3)
    assert not errors and not warnings, (errors, warnings)
    np.testing.assert_array_equal(
        by_ids, vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance")))


def id_node(ids, field=vtkSelectionNode.POINT, inverse=False):
    """An id selection node (content INDICES), as ParaView's Select Points On / Select Cells On
    make them."""
    node = vtkSelectionNode()
    node.SetFieldType(field)
    node.SetContentType(vtkSelectionNode.INDICES)
    selected = vtkIdTypeArray()
    for i in ids:
        selected.InsertNextValue(int(i))
    node.SetSelectionList(selected)
    if inverse:
        node.GetProperties().Set(vtkSelectionNode.INVERSE(), 1)
    return node


def frustum_node(half_width, near, far):
    """The frustum of Select Points Through: the box |x|, |y| < half_width, far < z < near, as
    its 8 homogeneous corners in vtkFrustumSelector's order."""
    corners = vtkDoubleArray()
    corners.SetNumberOfComponents(4)
    for x in (-half_width, half_width):
        for y in (-half_width, half_width):
            for z in (near, far):
                corners.InsertNextTuple4(x, y, z, 1.0)
    node = vtkSelectionNode()
    node.SetFieldType(vtkSelectionNode.POINT)
    node.SetContentType(vtkSelectionNode.FRUSTUM)
    node.SetSelectionList(corners)
    return node


def selection_of(nodes, expression=None):
    selection = vtkSelection()
    for name, node in nodes.items():
        selection.SetNode(name, node)
    if expression:
        selection.SetExpression(expression)
    return selection


def distance_from_selection(pd, selection):
    f = G()
    f.SetInputData(pd)
    f.SetInputData(1, selection)
    out, errors, warnings = dectest.run_filter(f)
    assert not errors and not warnings, (errors, warnings)
    return vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance")).copy()


def test_every_kind_of_selection_paraview_makes_gives_its_points():
    """The selections of the render view's tools, each against the same sources given as ids:
    the selection modifiers (add "|", subtract "&!", toggle "^" of ParaView's append
    selections), Invert Selection, Select Cells On (the cells' points) and the frustum of
    Select Points Through."""
    pd = meshes.icosphere(3)
    a, b = [3, 77, 300, 301], [300, 301, 500]
    cases = {
        "add": (selection_of({"s0": id_node(a), "s1": id_node(b)}, "s0|s1"),
                sorted(set(a) | set(b))),
        "subtract": (selection_of({"s0": id_node(a), "s1": id_node(b)}, "s0&!s1"), [3, 77]),
        "toggle": (selection_of({"s0": id_node(a), "s1": id_node(b)}, "s0^s1"), [3, 77, 500]),
        "invert": (selection_of({"s0": id_node(np.arange(2, pd.GetNumberOfPoints()),
                                               inverse=True)}), [0, 1]),
    }
    triangle = pd.GetCell(5)
    cases["cells"] = (selection_of({"s0": id_node([5], vtkSelectionNode.CELL)}),
                      sorted(triangle.GetPointId(k) for k in range(3)))
    p = vtk_to_numpy(pd.GetPoints().GetData())
    inside = np.flatnonzero((np.abs(p[:, 0]) < 0.3) & (np.abs(p[:, 1]) < 0.3) & (p[:, 2] > 0.5))
    assert 5 < len(inside) < 40
    cases["frustum"] = (selection_of({"s0": frustum_node(0.3, 2.0, 0.5)}), inside.tolist())
    for name, (selection, ids) in cases.items():
        d = distance_from_selection(pd, selection)
        by_ids, _, _ = distance(pd, ids)
        np.testing.assert_array_equal(d, by_ids, err_msg=name)
        assert sorted(np.flatnonzero(d == 0.0).tolist()) == sorted(ids), name
        assert np.all(d[np.setdiff1d(np.arange(len(d)), ids)] > 0.0), name


def test_selections_that_cannot_give_sources_are_refused():
    pd = meshes.icosphere(2)
    f = G()
    f.SetInputData(pd)
    f.SetInputData(1, selection_of({"s0": id_node([0]), "s1": id_node([1], vtkSelectionNode.CELL)},
                                   "s0|s1"))
    _, errors, _ = dectest.run_filter(f)
    assert errors and "mixes points and cells" in errors[0], errors
    f.SetInputData(1, selection_of({"s0": id_node([0], vtkSelectionNode.ROW)}))
    _, errors, _ = dectest.run_filter(f)
    assert errors and "only a selection of points or of cells" in errors[0], errors
    # An empty selection (ids beyond the mesh) selects nothing: no source, said so.
    f.SetInputData(1, selection_of({"s0": id_node([10 ** 6])}))
    _, errors, _ = dectest.run_filter(f)
    assert errors and "no source point (the selection selects none)" in errors[0], errors
    assert "Select Points On" in errors[0] and "Source Point Ids" in errors[0], errors


def grid_with_unused_points(pd, unused=3):
    """`pd` as a vtkUnstructuredGrid whose first `unused` points belong to no cell, so the
    filters' extracted surface numbers the points differently from the input."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkUnstructuredGrid
    p, t = meshes.to_arrays(pd)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.vstack([np.full((unused, 3), 5.0), p]), deep=1))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for tri in t + unused:
        grid.InsertNextCell(VTK_TRIANGLE, 3, [int(i) for i in tri])
    return grid


def test_ids_and_selections_are_the_input_points_of_a_grid():
    """A non-polydata input has its surface extracted, numbered anew: point ids and
    selections name the input's points (as ParaView shows them) and are mapped through
    vtkOriginalPointIds."""
    pd = meshes.icosphere(3)
    ids = [3, 77, 300]
    reference, _, _ = distance(pd, ids)
    grid = grid_with_unused_points(pd)
    input_ids = [i + 3 for i in ids]
    results = {}
    for how in ("SourcePointIds", "Selection"):
        f = G()
        f.SetInputData(grid)
        if how == "SourcePointIds":
            for i in input_ids:
                f.AddSourcePointId(i)
        else:
            f.SetInputData(1, selection_of({"s0": id_node(input_ids)}))
        out, errors, warnings = dectest.run_filter(f)
        assert not errors and not warnings, (how, errors, warnings)
        original = vtk_to_numpy(out.GetPointData().GetArray("vtkOriginalPointIds"))
        assert not np.array_equal(original, np.arange(len(original))), "not renumbered"
        d = vtk_to_numpy(out.GetPointData().GetArray("GeodesicDistance"))
        np.testing.assert_allclose(d, reference[original - 3], atol=1e-12, err_msg=how)
        assert sorted(original[d == 0.0].tolist()) == input_ids, how
        results[how] = d
    np.testing.assert_array_equal(results["SourcePointIds"], results["Selection"])
    f = G()
    f.SetInputData(grid)
    f.AddSourcePointId(0)  # a point of no triangle: not on the surface
    _, errors, _ = dectest.run_filter(f)
    assert errors and "source point id 0 is not a point of a triangle of the input's surface" \
        in errors[0], errors


def test_no_source_and_bad_ids_are_refused():
    pd = meshes.icosphere(2)
    f = G()
    f.SetInputData(pd)
    _, errors, _ = dectest.run_filter(f)
    assert errors and "no source" in errors[0]
    f.AddSourcePointId(10 ** 6)
    _, errors, _ = dectest.run_filter(f)
    assert errors and "source point id" in errors[0]


def test_component_without_source_gets_nan():
    a, ta = meshes.to_arrays(meshes.icosphere(2))
    b = a + [3.0, 0.0, 0.0]
    pd = meshes.from_arrays(np.vstack([a, b]), np.vstack([ta, ta + len(a)]))
    d, _, _ = distance(pd, [0], expect_warnings=True)
    assert np.all(np.isfinite(d[: len(a)]))
    assert np.all(np.isnan(d[len(a):]))


def test_rescaled_heat_is_exact_where_nothing_underflows():
    # TimeFactor 0.01: the heat at the antipode is below the M-matrix threshold (1e-150 of
    # the peak), so the rescaled heat takes two pieces, yet still above 1e-308.
    pd = meshes.icosphere(5)
    on, f, _ = distance(pd, [0], TimeFactor=0.01)
    off, g, _ = distance(pd, [0], TimeFactor=0.01, AvoidUnderflow=False)
    assert f.GetNumberOfHeatSolves() > 1 and g.GetNumberOfHeatSolves() == 1
    np.testing.assert_allclose(on, off, atol=1e-9)


def test_underflowing_heat_still_gives_the_distance():
    # A tiny heat time makes the heat fall below 1e-308 long before the
    # antipode, as on a very large mesh; the plain method breaks there.
    pd = meshes.icosphere(4)
    p = unit_points(pd)
    antipode = int(np.argmin(p @ p[0]))
    # (Such a small TimeFactor is warned about: the heat step is near its t -> 0 limit.)
    small = dict(expect_warnings=True)
    reference, _, _ = distance(pd, [0], TimeFactor=1e-6, **small)      # no underflow yet
    plain, _, _ = distance(pd, [0], TimeFactor=1e-10, AvoidUnderflow=False, **small)
    rescaled, _, _ = distance(pd, [0], TimeFactor=1e-10, **small)
    assert plain[antipode] < 2.8                                # broken far away
    np.testing.assert_allclose(rescaled, reference, atol=1e-5)  # the t -> 0 limit
    assert rescaled[antipode] == pytest.approx(np.pi, rel=0.05)


def test_antipode_on_a_large_icosphere():
    # icosphere(7): 327,680 triangles.
    pd = meshes.icosphere(7)
    p = unit_points(pd)
    antipode = int(np.argmin(p @ p[0]))
    d, f, _ = distance(pd, [0])
    assert d[antipode] == pytest.approx(np.pi, rel=0.01)
    assert mean_relative_error(d, sphere_reference(p, [0])) < 0.005


PVPYTHON_SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Sphere, Triangulate, Clean, IDSelectionSource
from paraview import servermanager
LoadPlugin(sys.argv[1], remote=False, ns=globals())
mesh = Clean(Input=Triangulate(Input=Sphere(ThetaResolution=32, PhiResolution=32)))
by_ids = DECGeodesicDistance(Input=mesh, SourcePointIds=[0, 5])
c = servermanager.Fetch(by_ids).GetPointData().GetArray("GeodesicDistance")
print("TWO", list(by_ids.SourcePointIds), c.GetValue(0), c.GetValue(5), c.GetRange()[0])
by_ids.SourcePointIds = [0]
a = servermanager.Fetch(by_ids).GetPointData().GetArray("GeodesicDistance")
selected = DECGeodesicDistance(Input=mesh, Selection=IDSelectionSource(FieldType="POINT", IDs=[0, 0]))
b = servermanager.Fetch(selected).GetPointData().GetArray("GeodesicDistance")
same = all(a.GetValue(i) == b.GetValue(i) for i in range(a.GetNumberOfTuples()))
print("RESULT", a.GetValue(0) == 0.0, abs(a.GetRange()[1] / 0.5 - 3.14159) < 0.1, same)
print("PROPS", sorted(by_ids.ListProperties()))
print("DEFAULTS", by_ids.BoundaryCondition, by_ids.TimeFactor, by_ids.IntrinsicDelaunay,
      by_ids.AvoidUnderflow)
"""


def test_pvpython_proxy_with_ids_and_a_selection(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, 'geodesic_pv.py')
    lines = dict(line.split(" ", 1) for line in result.stdout.splitlines() if " " in line)
    assert lines.get("RESULT") == "True True True", result.stdout + result.stderr
    assert lines.get("TWO") == "[0, 5] 0.0 0.0 0.0"
    assert lines.get("PROPS") == str(sorted([
        "AvoidUnderflow", "BoundaryCondition", "Input", "IntrinsicDelaunay", "KeepFactorizations", "OutputArrayName",
        "SelectInputArray", "Selection", "SourcePointIds", "TimeFactor"]))
    assert lines.get("DEFAULTS") == "'Average' 1.0 1 1"
