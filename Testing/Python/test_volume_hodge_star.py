"""vtkDECVolumeHodgeStar: the four stars of both duals against geometry computed here from the
coordinates (volumes, centroids, circumcenters, the P1 stiffness), round trips with Inverse,
the form keys, and the refusals (incentric dual, zero-volume tetrahedra)."""
import itertools

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest

POINTS, CELLS, FIELD = 0, 1, 2
BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC = 0, 1, 2


# ---- geometry from the coordinates, independent of the library ------------------------------
def signed_volumes(points, tets):
    p = points[tets]
    return np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                     np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6.0


def sorted_edges(tets):
    t = np.sort(tets, axis=1)
    return np.unique(np.concatenate([t[:, [a, b]] for a, b in itertools.combinations(range(4), 2)]),
                     axis=0)


def sorted_triangles(tets):
    t = np.sort(tets, axis=1)
    return np.unique(np.concatenate([t[:, list(c)] for c in itertools.combinations(range(4), 3)]),
                     axis=0)


def p1_stiffness(points, tets):
    """The P1 finite-element stiffness K_ab = sum_T |T| grad(lambda_a) . grad(lambda_b)."""
    n = len(points)
    K = np.zeros((n, n))
    for tet in tets:
        p = points[tet]
        jacobian = np.array([p[1] - p[0], p[2] - p[0], p[3] - p[0]])
        volume = abs(np.linalg.det(jacobian)) / 6.0
        grads = np.linalg.inv(jacobian).T          # rows: grad lambda_1..3
        grads = np.vstack([-grads.sum(axis=0), grads])
        K[np.ix_(tet, tet)] += volume * grads @ grads.T
    return K


def tet_circumcenter(p):
    a = 2.0 * (p[1:] - p[0])
    b = (p[1:] ** 2).sum(axis=1) - (p[0] ** 2).sum()
    return np.linalg.solve(a, b)


def triangle_circumcenter(a, b, c):
    u, v = b - a, c - a
    w = np.cross(u, v)
    return a + (np.dot(u, u) * np.cross(v, w) + np.dot(v, v) * np.cross(w, u)) / (2 * np.dot(w, w))


def triangle_area(a, b, c):
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a))


# ---- running the filter ---------------------------------------------------------------------
def add_array(grid, association, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
    array.SetName(name)
    [grid.GetPointData, grid.GetCellData, grid.GetFieldData][association]().AddArray(array)
    return array


def star(grid, association, name, dual_type=CIRCUMCENTRIC, inverse=False, output="HodgeStar"):
    s = vtkdec.vtkDECVolumeHodgeStar()
    s.SetInputData(grid)
    s.SetInputArrayToProcess(0, 0, 0, association, name)
    s.SetDualType(dual_type)
    s.SetInverse(inverse)
    s.SetOutputArrayName(output)
    return dectest.run_filter(s)


def result(out, association, name="HodgeStar"):
    data = [out.GetPointData, out.GetCellData, out.GetFieldData][association]()
    array = data.GetArray(name)
    return vtk_to_numpy(array), vtkdec.form_info(array)


@pytest.fixture(scope="module")
def jittered():
    """A Kuhn box with every vertex moved, the boundary ones too (no right angles left)."""
    points, tets = meshes.grid_to_arrays(meshes.tetrahedral_box(4))
    points = points + np.random.default_rng(5).uniform(-0.3, 0.3, points.shape) / 4
    assert (signed_volumes(points, tets) > 0).all()
    return meshes.grid_from_arrays(points, tets), points, tets


def test_edges_and_triangles_tables_are_the_sorted_lexicographic_elements(jittered):
    grid, points, tets = jittered
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, _ = star(grid, POINTS, "one")
    assert not errors
    edges = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    triangles = vtk_to_numpy(out.GetFieldData().GetArray("DECTriangles")).reshape(-1, 3)
    np.testing.assert_array_equal(edges, sorted_edges(tets))
    np.testing.assert_array_equal(triangles, sorted_triangles(tets))


def test_barycentric_star0_is_a_quarter_of_the_incident_volumes(jittered):
    grid, points, tets = jittered
    expected = np.zeros(len(points))
    for k in range(4):
        np.add.at(expected, tets[:, k], np.abs(signed_volumes(points, tets)) / 4)
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, warnings = star(grid, POINTS, "one", dual_type=BARYCENTRIC)
    assert not errors and not warnings
    values, info = result(out, POINTS)
    np.testing.assert_allclose(values, expected, rtol=1e-12)
    assert info == (3, True)


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, CIRCUMCENTRIC])
def test_star3_divides_by_the_volume(jittered, dual_type):
    grid, points, tets = jittered
    sigma = np.arange(1.0, len(tets) + 1)
    add_array(grid, CELLS, "sigma", sigma)
    out, errors, _ = star(grid, CELLS, "sigma", dual_type=dual_type)
    assert not errors
    values, info = result(out, CELLS)
    np.testing.assert_allclose(values, sigma / np.abs(signed_volumes(points, tets)), rtol=1e-12)
    assert info == (0, True)


def test_circumcentric_star1_is_minus_the_p1_stiffness_off_diagonal(jittered):
    grid, points, tets = jittered
    edges = sorted_edges(tets)
    K = p1_stiffness(points, tets)
    expected = -K[edges[:, 0], edges[:, 1]]
    add_array(grid, FIELD, "one", np.ones(len(edges)))
    out, errors, _ = star(grid, FIELD, "one")
    assert not errors
    values, info = result(out, FIELD)
    assert len(values) == len(edges)
    np.testing.assert_allclose(values, expected, rtol=1e-10, atol=1e-14)
    assert info == (2, True)


def test_circumcentric_star0_sums_to_the_volume(jittered):
    grid, points, tets = jittered
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, _ = star(grid, POINTS, "one")
    assert not errors
    values, _ = result(out, POINTS)
    np.testing.assert_allclose(values.sum(), np.abs(signed_volumes(points, tets)).sum(),
                               rtol=1e-12)


def test_barycentric_star1_is_the_barycentric_dual_face_area_over_the_length(jittered):
    grid, points, tets = jittered
    edges = sorted_edges(tets)
    index = {tuple(e): n for n, e in enumerate(edges)}
    area = np.zeros(len(edges))
    for tet in tets:
        p = points[tet]
        centroid = p.mean(axis=0)
        for a, b in itertools.combinations(range(4), 2):
            midpoint = 0.5 * (p[a] + p[b])
            for c in set(range(4)) - {a, b}:   # the two faces of the tetrahedron at edge ab
                face_centroid = (p[a] + p[b] + p[c]) / 3
                area[index[tuple(sorted((tet[a], tet[b])))]] += triangle_area(
                    midpoint, face_centroid, centroid)
    lengths = np.linalg.norm(points[edges[:, 1]] - points[edges[:, 0]], axis=1)
    add_array(grid, FIELD, "one", np.ones(len(edges)))
    out, errors, _ = star(grid, FIELD, "one", dual_type=BARYCENTRIC)
    assert not errors
    values, _ = result(out, FIELD)
    np.testing.assert_allclose(values, area / lengths, rtol=1e-10)


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, CIRCUMCENTRIC])
def test_star2_is_the_dual_edge_length_over_the_area(jittered, dual_type):
    grid, points, tets = jittered
    triangles = sorted_triangles(tets)
    index = {tuple(f): n for n, f in enumerate(triangles)}
    length = np.zeros(len(triangles))
    tets_of = np.zeros(len(triangles), dtype=int)
    for tet in tets:
        p = points[tet]
        center = p.mean(axis=0) if dual_type == BARYCENTRIC else tet_circumcenter(p)
        for k in range(4):                     # the face opposite corner k
            face = [c for c in range(4) if c != k]
            a, b, c = p[face]
            f = index[tuple(sorted(tet[face]))]
            tets_of[f] += 1
            if dual_type == BARYCENTRIC:
                length[f] += np.linalg.norm(center - (a + b + c) / 3)
            else:
                # Signed: positive when the circumcenter is on the tetrahedron's side of the face.
                normal = np.cross(b - a, c - a)
                normal /= np.linalg.norm(normal)
                if np.dot(p[k] - a, normal) < 0:
                    normal = -normal
                length[f] += np.dot(center - triangle_circumcenter(a, b, c), normal)
    areas = np.array([triangle_area(*points[f]) for f in triangles])
    add_array(grid, FIELD, "one", np.ones(len(triangles)))
    out, errors, _ = star(grid, FIELD, "one", dual_type=dual_type)
    assert not errors
    values, info = result(out, FIELD)
    assert len(values) == len(triangles)
    np.testing.assert_allclose(values, length / areas, rtol=1e-9, atol=1e-12)
    assert info == (1, True)
    if dual_type == CIRCUMCENTRIC:
        assert (values < 0).any()  # the jittered grid has triangles whose dual edge turns back


@pytest.mark.parametrize("dual_type", [BARYCENTRIC, CIRCUMCENTRIC])
@pytest.mark.parametrize("association, count", [(POINTS, "V"), (FIELD, "E"), (FIELD, "F"),
                                                (CELLS, "T")])
def test_star_then_inverse_is_the_identity(jittered, dual_type, association, count):
    grid, points, tets = jittered
    n = {"V": len(points), "E": len(sorted_edges(tets)), "F": len(sorted_triangles(tets)),
         "T": len(tets)}[count]
    rng = np.random.default_rng(3)
    form = rng.standard_normal((n, 3))
    add_array(grid, association, "form", form)
    out, errors, _ = star(grid, association, "form", dual_type=dual_type, output="starred")
    assert not errors
    starred, _ = result(out, association, "starred")
    assert starred.shape == form.shape
    out2, errors, warnings = star(out, association, "starred", dual_type=dual_type, inverse=True,
                                  output="back")
    assert not errors and not warnings
    back, info = result(out2, association, "back")
    np.testing.assert_allclose(back, form, rtol=1e-10, atol=1e-12)
    degree = {"V": 0, "E": 1, "F": 2, "T": 3}[count]
    assert info == (degree, False)


def test_a_dual_form_starred_again_warns():
    grid = meshes.tetrahedral_box(2)
    points, _ = meshes.grid_to_arrays(grid)
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, _ = star(grid, POINTS, "one", dual_type=BARYCENTRIC)
    assert not errors
    _, errors, warnings = star(out, POINTS, "HodgeStar", dual_type=BARYCENTRIC, output="again")
    assert not errors
    assert any("marked as a dual form but Inverse is off" in w for w in warnings)


def test_inverse_of_a_zero_circumcentric_star_is_zero_with_a_warning():
    # On the unjittered Kuhn grid the P1 stiffness is the 7-point stencil: the face and body
    # diagonals have *1 = 0 (up to rounding, which the inverse would blow up).
    grid = meshes.tetrahedral_box(2)
    points, tets = meshes.grid_to_arrays(grid)
    edges = sorted_edges(tets)
    K = p1_stiffness(points, tets)
    diagonal = np.abs(K[edges[:, 0], edges[:, 1]]) < 1e-12
    assert diagonal.any()
    add_array(grid, FIELD, "w", np.ones(len(edges)))
    out, errors, warnings = star(grid, FIELD, "w", inverse=True)
    assert not errors
    values, _ = result(out, FIELD)
    stars = -K[edges[:, 0], edges[:, 1]]
    np.testing.assert_allclose(values[~diagonal], 1.0 / stars[~diagonal], rtol=1e-10)
    np.testing.assert_array_equal(values[diagonal], 0.0)
    assert any("zero" in w and "Circumcentric" in w and str(int(diagonal.sum())) in w
               for w in warnings)


def test_incentric_is_refused_as_surface_only():
    grid = meshes.tetrahedral_box(2)
    points, _ = meshes.grid_to_arrays(grid)
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, _ = star(grid, POINTS, "one", dual_type=INCENTRIC)
    assert errors and "surfaces only" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_an_unknown_dual_type_code_is_refused_by_the_setter():
    s = vtkdec.vtkDECVolumeHodgeStar()
    with dectest.capture_vtk_messages(s) as messages:
        s.SetDualType(3)
    assert s.GetDualType() == CIRCUMCENTRIC
    assert messages.warnings


def test_defaults():
    s = vtkdec.vtkDECVolumeHodgeStar()
    assert s.GetDualType() == CIRCUMCENTRIC
    assert not s.GetInverse()
    assert s.GetOutputArrayName() == "HodgeStar"


def test_zero_volume_tetrahedron_is_an_error():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]], dtype=float)
    tets = np.array([[0, 1, 2, 3], [0, 1, 4, 2]])   # the second is flat (z = 0)
    grid = meshes.grid_from_arrays(points, tets)
    add_array(grid, POINTS, "one", np.ones(len(points)))
    out, errors, _ = star(grid, POINTS, "one")
    assert errors and "zero volume" in errors[0]
    assert out.GetNumberOfPoints() == 0
