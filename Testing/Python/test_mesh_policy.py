"""Policy for bad meshes (issue 3, section 4): the core detects non-manifold
edges and vertices, non-orientable components, inconsistent orientation,
duplicate and zero-area triangles and unreferenced points; each filter either
computes a documented answer with a warning that names the first offending
element, or refuses with an error that names it and suggests DECPrepareMesh.
After DECPrepareMesh, the same mesh runs silently."""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

FILTERS = ["vtkDECDualMesh", "vtkDECExteriorDerivative", "vtkDECHodgeStar", "vtkDECLaplacian",
           "vtkDECHeatSolve", "vtkDECAngleDefect", "vtkDECTopology", "vtkDECEdgeMesh"]
WITH_ARRAY = ("vtkDECExteriorDerivative", "vtkDECHodgeStar", "vtkDECLaplacian", "vtkDECHeatSolve")


def with_u(pd):
    u = numpy_to_vtk(np.linspace(0, 1, pd.GetNumberOfPoints()), deep=1)
    u.SetName("u")
    pd.GetPointData().AddArray(u)
    return pd


def run(name, pd, **options):
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    if name in WITH_ARRAY:
        f.SetInputArrayToProcess(0, 0, 0, 0, "u")
    for key, value in options.items():
        getattr(f, "Set" + key)(value)
    return dectest.run_filter(f)


def flipped_sphere():
    points, triangles = meshes.to_arrays(meshes.icosphere(2))
    triangles = triangles.copy()
    triangles[7] = triangles[7][::-1]
    return with_u(meshes.from_arrays(points, triangles)), 7


def duplicated_sphere():
    points, triangles = meshes.to_arrays(meshes.icosphere(2))
    triangles = np.vstack([triangles, triangles[11][::-1]])  # a copy of 11, other winding
    return with_u(meshes.from_arrays(points, triangles)), len(triangles) - 1


def bow_tie():
    # Two fans meeting only at vertex 0.
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                       [-1, 0, 0], [-1, -1, 0], [0, -1, 0]], float)
    triangles = np.array([[0, 1, 2], [0, 2, 3], [0, 4, 5], [0, 5, 6]])
    return with_u(meshes.from_arrays(points, triangles))


def moebius(n=12):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    inner = np.c_[(1 - 0.3 * np.cos(t / 2)) * np.cos(t), (1 - 0.3 * np.cos(t / 2)) * np.sin(t),
                  -0.3 * np.sin(t / 2)]
    outer = np.c_[(1 + 0.3 * np.cos(t / 2)) * np.cos(t), (1 + 0.3 * np.cos(t / 2)) * np.sin(t),
                  0.3 * np.sin(t / 2)]
    points = np.vstack([inner, outer])
    triangles = []
    for i in range(n):
        j = (i + 1) % n
        a, b = i, n + i
        c, d = (j, n + j) if j else (n, 0)  # the half twist swaps the rails
        triangles += [[a, b, d], [a, d, c]]
    return with_u(meshes.from_arrays(points, np.array(triangles)))


@pytest.mark.parametrize("name", FILTERS)
def test_inconsistent_orientation_is_reported_with_the_first_edge(name):
    pd, _ = flipped_sphere()
    _, errors, warnings = run(name, pd)
    assert not errors, errors
    assert any("not consistently oriented" in w and "DECPrepareMesh" in w for w in warnings)


def test_dual_derivative_refuses_inconsistent_orientation():
    pd, _ = flipped_sphere()
    complex_ = vtkdec.vtkDECComplex()
    complex_.Build(pd)
    vtkdec.set_form(pd, "w", np.ones(complex_.GetNumberOfEdges()), degree=1, dual=True)
    f = vtkdec.vtkDECExteriorDerivative()
    f.SetInputData(pd)
    f.SetInputArrayToProcess(0, 0, 0, 2, "w")
    f.DualOn()
    _, errors, _ = dectest.run_filter(f)
    assert errors and "consistently oriented" in errors[0] and "DECPrepareMesh" in errors[0]


@pytest.mark.parametrize("name", FILTERS)
def test_duplicate_triangles_are_reported(name):
    pd, first = duplicated_sphere()
    _, errors, warnings = run(name, pd)
    assert not errors, errors
    assert any("triangle %d" % first in w and "repeat the vertices" in w for w in warnings), warnings


@pytest.mark.parametrize("name", FILTERS)
def test_bow_tie_vertex_is_reported(name):
    _, errors, warnings = run(name, bow_tie())
    assert not errors, errors
    assert any("vertex 0" in w and "non-manifold" in w for w in warnings), warnings


@pytest.mark.parametrize("name", FILTERS)
def test_non_orientable_component_is_reported(name):
    _, errors, warnings = run(name, moebius())
    assert not errors, errors
    assert any("not orientable" in w for w in warnings), warnings


def test_angle_defect_on_the_moebius_strip_still_satisfies_gauss_bonnet():
    out, _, _ = run("vtkDECAngleDefect", moebius())
    assert out.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 0
    assert abs(vtk_to_numpy(out.GetPointData().GetArray("AngleDefect")).sum()) < 1e-12


@pytest.mark.parametrize("name", ["vtkDECHodgeStar", "vtkDECLaplacian", "vtkDECHeatSolve"])
def test_zero_area_errors_suggest_prepare_mesh(name):
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]], float)
    pd = with_u(meshes.from_arrays(points, np.array([[0, 1, 2], [0, 1, 3]])))
    _, errors, _ = run(name, pd)
    assert errors and "triangle 1" in errors[0] and "DECPrepareMesh" in errors[0]


@pytest.mark.parametrize("make", [flipped_sphere, duplicated_sphere])
@pytest.mark.parametrize("name", FILTERS)
def test_prepare_mesh_makes_the_warnings_go_away(make, name):
    pd, _ = make()
    prepare = vtkdec.vtkDECPrepareMesh()
    prepare.SetInputData(pd)
    prepared, errors, _ = dectest.run_filter(prepare)
    assert not errors
    _, errors, warnings = run(name, prepared)
    assert not errors and not warnings, (errors, warnings)


def book():
    # Three triangles on the edge (0, 1): a non-manifold edge.
    points = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0.5], [-1, 0.2, 0.5], [0.1, 1, 0.5]], float)
    return with_u(meshes.from_arrays(points, np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])))


@pytest.mark.parametrize("make", [bow_tie, book])
@pytest.mark.parametrize("name", FILTERS)
def test_prepare_mesh_makes_the_non_manifold_warnings_go_away(make, name):
    # Issue 7, item 8: the warnings about non-manifold edges and vertices
    # suggest DECPrepareMesh; with its default SplitNonManifold it repairs them.
    pd = make()
    _, errors, warnings = run(name, pd)
    assert not errors and any("non-manifold" in w or "more than two" in w for w in warnings)
    prepare = vtkdec.vtkDECPrepareMesh()
    prepare.SetInputData(pd)
    prepared, errors, _ = dectest.run_filter(prepare)
    assert not errors
    assert prepared.GetFieldData().GetArray("NumberOfSplitVertices").GetValue(0) > 0
    _, errors, warnings = run(name, prepared)
    assert not errors and not warnings, (errors, warnings)


def test_warnings_name_no_problem_on_a_clean_mesh():
    for name in FILTERS:
        _, errors, warnings = run(name, with_u(meshes.torus()))
        assert not errors and not warnings, (name, errors, warnings)
