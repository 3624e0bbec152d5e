"""Tests of vtkDECCurvature: discrete mean, Gaussian and principal curvatures.

References are computed here from the coordinates:

* the discrete formulas themselves (cotan Laplacian of x, angle defect, mixed
  Voronoi area of Meyer et al. 2003), written again in numpy, which the
  filter must match to rounding;
* the analytic curvatures of the sphere (H = 1/r, K = 1/r^2), the torus
  (K = cos t / (r (R + r cos t)), H = (R + 2 r cos t) / (2 r (R + r cos t)),
  t the angle around the tube from the outer equator) and the ellipsoid
  (closed forms, checked against the curvature of the implicit surface from
  finite differences), which the filter must approach at the measured rate
  under refinement.

The convergence tables are printed (pytest -s shows them).
"""

import math

import numpy as np
import pytest

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

import dectest
import vtkdec
from vtkdec import meshes

ARRAYS = ("MeanCurvature", "GaussianCurvature", "PrincipalCurvature1", "PrincipalCurvature2")
MODES = {
    "InteriorAverage": vtkdec.vtkDECCurvature.BOUNDARY_INTERIOR_AVERAGE,
    "Compute": vtkdec.vtkDECCurvature.BOUNDARY_COMPUTE,
    "Zero": vtkdec.vtkDECCurvature.BOUNDARY_ZERO,
    "NaN": vtkdec.vtkDECCurvature.BOUNDARY_NAN,
}


# ---------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------

def curvature(pd, mass=None, boundary=None, tolerance=None, quiet=True):
    """Run the filter; return (dict of numpy arrays, field data dict, output, warnings)."""
    alg = vtkdec.vtkDECCurvature()
    if mass is not None:
        alg.SetMass(mass)
    if boundary is not None:
        alg.SetBoundaryHandling(boundary)
    if tolerance is not None:
        alg.SetClampWarningTolerance(tolerance)
    alg.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(alg)
    assert not errors, errors
    if quiet:
        assert not dectest.unexpected_warnings(warnings), warnings
    pdata = out.GetPointData()
    values = {name: vtk_to_numpy(pdata.GetArray(name)).astype(float) for name in ARRAYS}
    values["MeanCurvatureNormal"] = vtk_to_numpy(pdata.GetArray("MeanCurvatureNormal")).astype(float)
    values["IsBoundary"] = vtk_to_numpy(pdata.GetArray("IsBoundary")).astype(bool)
    fd = out.GetFieldData()
    field = {
        "NumberOfClampedVertices": int(fd.GetArray("NumberOfClampedVertices").GetValue(0)),
        "MaximumClampedAmount": float(fd.GetArray("MaximumClampedAmount").GetValue(0)),
    }
    return values, field, out, warnings


def scaled(pd, factors):
    """Copy of pd with the points multiplied by factors (a number or (a, b, c))."""
    points, triangles = meshes.to_arrays(pd)
    return meshes.from_arrays(points * np.asarray(factors, dtype=float), triangles)


def ellipsoid(level, a, b, c):
    return scaled(meshes.icosphere(level), (a, b, c))


def reference_discrete(points, triangles):
    """numpy versions of the filter's formulas: (Hn with mixed mass, H, K, mixed area, defect)."""
    n = len(points)
    P = points[triangles]  # (F, 3, 3)
    mixed = np.zeros(n)
    KX = np.zeros((n, 3))
    angles = np.zeros(triangles.shape)
    cross = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    normals = np.zeros((n, 3))
    for k in range(3):
        np.add.at(normals, triangles[:, k], cross)
    cots = np.zeros(triangles.shape)
    for k in range(3):
        o, i, j = P[:, k], P[:, (k + 1) % 3], P[:, (k + 2) % 3]
        u, w = i - o, j - o
        cots[:, k] = np.einsum("ij,ij->i", u, w) / np.linalg.norm(np.cross(u, w), axis=1)
        angles[:, k] = np.arctan2(np.linalg.norm(np.cross(u, w), axis=1),
                                  np.einsum("ij,ij->i", u, w))
    for k in range(3):
        # edge (i, j) opposite corner k, weight cot / 2 in K = d0^T *1 d0
        i, j = triangles[:, (k + 1) % 3], triangles[:, (k + 2) % 3]
        wgt = 0.5 * cots[:, k][:, None] * (points[i] - points[j])
        np.add.at(KX, i, wgt)
        np.add.at(KX, j, -wgt)
    obtuse = angles > 0.5 * np.pi
    any_obtuse = obtuse.any(axis=1)
    for k in range(3):
        o, i, j = (k, (k + 1) % 3, (k + 2) % 3)
        # Voronoi part of corner o: (|o i|^2 cot(j) + |o j|^2 cot(i)) / 8
        voronoi = (np.sum((P[:, i] - P[:, o]) ** 2, axis=1) * cots[:, j]
                   + np.sum((P[:, j] - P[:, o]) ** 2, axis=1) * cots[:, i]) / 8.0
        value = np.where(any_obtuse, np.where(obtuse[:, o], area / 2.0, area / 4.0), voronoi)
        np.add.at(mixed, triangles[:, o], value)
    defect = np.full(n, 2.0 * np.pi)
    np.add.at(defect, triangles.ravel(), -angles.ravel())
    # boundary correction: -pi/2 (2 - m_e) at both ends of each edge
    e = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]),
                axis=1)
    uniq, counts = np.unique(e, axis=0, return_counts=True)
    corr = 0.5 * np.pi * (2.0 - counts)
    np.add.at(defect, uniq[:, 0], -corr)
    np.add.at(defect, uniq[:, 1], -corr)
    Hn = 0.5 * KX / mixed[:, None]
    nv = normals / np.linalg.norm(normals, axis=1)[:, None]
    H = np.einsum("ij,ij->i", Hn, nv)
    return Hn, H, defect / mixed, mixed, defect


def torus_reference(points, R, r):
    x, y, z = points.T
    t = np.arctan2(z, np.hypot(x, y) - R)
    c = np.cos(t)
    return (R + 2 * r * c) / (2 * r * (R + r * c)), c / (r * (R + r * c)), t


def ellipsoid_reference(points, a, b, c):
    """Closed forms (outward normal, H > 0 on the convex ellipsoid)."""
    x, y, z = points.T
    h2 = x ** 2 / a ** 4 + y ** 2 / b ** 4 + z ** 2 / c ** 4
    abc2 = (a * b * c) ** 2
    K = 1.0 / (abc2 * h2 ** 2)
    H = (a ** 2 + b ** 2 + c ** 2 - (x ** 2 + y ** 2 + z ** 2)) / (2.0 * abc2 * h2 ** 1.5)
    return H, K


def implicit_curvatures(F, p, step=1e-4):
    """H and K of the level set F = 0 at p from central finite differences
    (outward normal grad F / |grad F|, H = div(n) / 2 > 0 on convex sets)."""
    e = np.eye(3) * step
    g = np.array([(F(p + e[i]) - F(p - e[i])) / (2 * step) for i in range(3)])
    Hs = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            Hs[i, j] = (F(p + e[i] + e[j]) - F(p + e[i] - e[j]) - F(p - e[i] + e[j])
                        + F(p - e[i] - e[j])) / (4 * step * step)
    gn = np.linalg.norm(g)
    mean = (gn ** 2 * np.trace(Hs) - g @ Hs @ g) / (2 * gn ** 3)
    adj = np.linalg.det(Hs) * np.linalg.inv(Hs)
    gauss = (g @ adj @ g) / gn ** 4
    return mean, gauss


def orders(errors):
    return [math.log2(errors[k] / errors[k + 1]) for k in range(len(errors) - 1)]


def print_table(title, rows, names):
    print("\n" + title)
    print("  %-12s" % "mesh" + "".join("%14s" % n for n in names))
    for label, errs in rows:
        print("  %-12s" % label + "".join("%14.3e" % v for v in errs))
    cols = list(zip(*[errs for _, errs in rows]))
    for name, col in zip(names, cols):
        print("  order %-10s %s" % (name, " ".join("%5.2f" % o for o in orders(col))))


# ---------------------------------------------------------------------------
# The discrete formulas
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("make", [
    lambda: meshes.icosphere(3),
    lambda: meshes.torus(n_major=20, n_minor=9),
    lambda: ellipsoid(3, 1.0, 0.7, 0.4),
    lambda: meshes.obtuse_grid(),
    lambda: meshes.hemisphere(3),
], ids=["icosphere", "torus", "ellipsoid", "obtuse_grid", "hemisphere"])
def test_matches_numpy_formulas(make):
    """Hn = (1/2) M^-1 K x, H = <Hn, n_v>, K = defect / M with the mixed mass,
    kappa = H +- sqrt(max(H^2 - K, 0)), at every vertex (Compute mode)."""
    pd = make()
    points, triangles = meshes.to_arrays(pd)
    Hn, H, K, _, _ = reference_discrete(points, triangles)
    values, _, _, _ = curvature(pd, boundary=MODES["Compute"])
    np.testing.assert_allclose(values["MeanCurvatureNormal"], Hn, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(values["MeanCurvature"], H, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(values["GaussianCurvature"], K, rtol=1e-9, atol=1e-9)
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    mean_length = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean()
    flat = np.maximum(H * H, np.abs(K)) <= 1e-10 / mean_length ** 2
    root = np.where(flat, 0.0, np.sqrt(np.maximum(H * H - K, 0.0)))
    np.testing.assert_allclose(values["PrincipalCurvature1"], H + root, rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(values["PrincipalCurvature2"], H - root, rtol=1e-7, atol=1e-9)


def test_mean_curvature_normal_is_minus_half_the_laplacian_of_x():
    """Cross-check against vtkDECLaplacian of the coordinates, every Mass."""
    pd = ellipsoid(3, 1.0, 0.8, 0.5)
    points, _ = meshes.to_arrays(pd)
    array = numpy_to_vtk(np.ascontiguousarray(points), deep=1)
    array.SetName("x")
    pd.GetPointData().AddArray(array)
    for mass in (0, 1, 3):
        lap = vtkdec.vtkDECLaplacian()
        lap.SetMass(mass)
        lap.SetInputData(pd)
        lap.SetInputArrayToProcess(0, 0, 0, 0, "x")
        out, errors, _ = dectest.run_filter(lap)
        assert not errors
        delta = vtk_to_numpy(out.GetPointData().GetArray("Laplacian"))
        values, _, _, _ = curvature(pd, mass=mass)
        np.testing.assert_allclose(values["MeanCurvatureNormal"], -0.5 * delta, rtol=1e-12,
                                   atol=1e-12)


def test_gaussian_curvature_matches_angle_defect_filter():
    """K M is vtkDECAngleDefect's AngleDefect (M the same dual area)."""
    pd = meshes.torus(n_major=30, n_minor=12)
    ad = vtkdec.vtkDECAngleDefect()
    ad.SetInputData(pd)
    out, errors, _ = dectest.run_filter(ad)
    assert not errors
    defect = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect"))
    values, _, _, _ = curvature(pd, mass=0)  # barycentric, as the angle-defect default
    k_bary = vtk_to_numpy(out.GetPointData().GetArray("GaussianCurvature"))
    np.testing.assert_allclose(values["GaussianCurvature"], k_bary, rtol=1e-12, atol=1e-12)
    points, triangles = meshes.to_arrays(pd)
    _, _, _, mixed, _ = reference_discrete(points, triangles)
    values, _, _, _ = curvature(pd)
    np.testing.assert_allclose(values["GaussianCurvature"] * mixed, defect, rtol=1e-10,
                               atol=1e-12)


def test_output_arrays_and_form_marks():
    pd = meshes.icosphere(2)
    values, field, out, _ = curvature(pd)
    pdata = out.GetPointData()
    assert pdata.GetScalars().GetName() == "MeanCurvature"
    assert pdata.GetVectors().GetName() == "MeanCurvatureNormal"
    for name in ARRAYS + ("MeanCurvatureNormal",):
        assert vtkdec.form_info(pdata.GetArray(name)) == (0, False), name
    assert pdata.GetArray("MeanCurvatureNormal").GetNumberOfComponents() == 3
    assert not values["IsBoundary"].any()
    assert set(field) == {"NumberOfClampedVertices", "MaximumClampedAmount"}
    assert out.GetFieldData().GetArray("DECEdges") is not None


# ---------------------------------------------------------------------------
# Analytic surfaces: accuracy and convergence
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("radius", [1.0, 2.5])
def test_sphere_converges(radius):
    """Icospheres of levels 2..6: H -> 1/r, K -> 1/r^2, kappa1 = kappa2 -> 1/r.
    Measured (r independent, relative max error): all four errors fall by 4
    per level (order 2 in h); level 6: H 4.5e-7, K 8.9e-5, kappa 4.5e-7 (the
    largest K errors are where K > H^2, which is clamped, so kappa = H there)."""
    rows = []
    for level in range(2, 7):
        values, field, _, _ = curvature(meshes.icosphere(level, radius))
        errs = [np.abs(values["MeanCurvature"] * radius - 1).max(),
                np.abs(values["GaussianCurvature"] * radius ** 2 - 1).max(),
                np.abs(values["PrincipalCurvature1"] * radius - 1).max(),
                np.abs(values["PrincipalCurvature2"] * radius - 1).max()]
        rows.append(("level %d" % level, errs))
        assert np.all(values["PrincipalCurvature1"] >= values["PrincipalCurvature2"])
    print_table("sphere r = %g: max relative error" % radius, rows, ["H", "K", "k1", "k2"])
    errs = np.array([e for _, e in rows])
    ordr = np.array([orders(errs[:, k]) for k in range(4)])
    assert errs[-1, 0] < 2e-3 and errs[-1, 1] < 2e-3
    assert np.all(ordr[:, 1:] > 1.8), ordr  # order 2 for H, K, kappa1, kappa2
    assert errs[-1, 2] < 2e-3 and errs[-1, 3] < 2e-3


def test_inward_sphere_has_negative_mean_curvature():
    """Reversing the orientation flips H, kappa1 and kappa2 (kappa1 = -kappa2(outward))
    and keeps K and the mean-curvature normal vector."""
    r = 2.5
    pd = meshes.icosphere(4, r)
    out_v, _, _, _ = curvature(pd)
    in_v, _, _, _ = curvature(meshes.reversed_copy(pd))
    assert np.all(np.abs(in_v["MeanCurvature"] * r + 1) < 1e-2)
    np.testing.assert_allclose(in_v["MeanCurvature"], -out_v["MeanCurvature"], rtol=1e-12)
    np.testing.assert_allclose(in_v["GaussianCurvature"], out_v["GaussianCurvature"], rtol=1e-12)
    np.testing.assert_allclose(in_v["PrincipalCurvature1"], -out_v["PrincipalCurvature2"],
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(in_v["MeanCurvatureNormal"], out_v["MeanCurvatureNormal"],
                               rtol=1e-12, atol=1e-12)
    # Hn = -(1/2) Delta x points away from the centre, |Hn| ~ 1/r, whatever the orientation.
    points, _ = meshes.to_arrays(pd)
    radial = np.einsum("ij,ij->i", out_v["MeanCurvatureNormal"], points) / r
    assert np.all(np.abs(radial * r - 1) < 1e-2)


def test_torus_converges():
    """Torus R = 1, r = 0.4, grids 24x12 .. 192x96 (doubling): errors against
    K(t) = cos t / (r (R + r cos t)) and H(t) = (R + 2 r cos t) / (2 r (R + r cos t)),
    relative to max|K| = 1 / (r (R - r)) and max|H|; orders measured ~2 for H and K."""
    R, r = 1.0, 0.4
    rows = []
    for n in (12, 24, 48, 96):
        pd = meshes.torus(R, r, 2 * n, n)
        points, _ = meshes.to_arrays(pd)
        H, K, _ = torus_reference(points, R, r)
        values, _, _, _ = curvature(pd)
        k1 = np.maximum(1 / r * np.ones_like(H), 2 * H - 1 / r)
        k2 = np.minimum(1 / r * np.ones_like(H), 2 * H - 1 / r)
        errs = [np.abs(values["MeanCurvature"] - H).max() / np.abs(H).max(),
                np.abs(values["GaussianCurvature"] - K).max() / np.abs(K).max(),
                np.abs(values["PrincipalCurvature1"] - k1).max() / np.abs(k1).max(),
                np.abs(values["PrincipalCurvature2"] - k2).max() / np.abs(k1).max()]
        rows.append(("%dx%d" % (2 * n, n), errs))
    print_table("torus R = 1, r = 0.4: max error relative to max |reference|", rows,
                ["H", "K", "k1", "k2"])
    errs = np.array([e for _, e in rows])
    for k in range(4):
        assert np.all(np.array(orders(errs[:, k])) > 1.8), (k, orders(errs[:, k]))
    assert errs[-1].max() < 5e-3


def test_ellipsoid_reference_formulas():
    """The closed forms used below agree with the curvature of the implicit
    surface x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 from finite differences, and reduce
    to 1/r, 1/r^2 for a sphere."""
    a, b, c = 1.0, 0.7, 0.4
    F = lambda p: p[0] ** 2 / a ** 2 + p[1] ** 2 / b ** 2 + p[2] ** 2 / c ** 2 - 1.0  # noqa: E731
    rng = np.random.default_rng(7)
    dirs = rng.normal(size=(20, 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    points = dirs * np.array([a, b, c])
    H, K = ellipsoid_reference(points, a, b, c)
    for p, h, k in zip(points, H, K):
        hf, kf = implicit_curvatures(F, p)
        assert abs(hf - h) < 1e-5 * abs(h) and abs(kf - k) < 1e-5 * abs(k)
    H, K = ellipsoid_reference(dirs * 2.0, 2.0, 2.0, 2.0)
    np.testing.assert_allclose(H, 0.5)
    np.testing.assert_allclose(K, 0.25)


def test_ellipsoid_converges():
    """Icosphere levels 2..7 scaled by (1, 0.7, 0.4), errors relative to the
    largest reference value. Measured: the median and mean errors converge
    (order ~2 and ~1.8), but the max error does not: it stalls at ~5% (H) and
    ~4% (K) at a fixed handful of vertices, the 12 valence-5 vertices (H) and
    vertices of the first subdivisions such as the coarse edge midpoint
    (1, 0, 0) (K), whose 1-ring keeps the same non-symmetric shape under
    refinement once the sphere is stretched. This is the known behaviour of
    the cotan mean curvature and of the angle defect: pointwise convergence
    needs (nearly) symmetric vertex rings (Xu 2004; Hildebrandt, Polthier,
    Wardetzky 2006), which the sphere and the torus grid have."""
    a, b, c = 1.0, 0.7, 0.4
    rows, max_rows = [], []
    for level in range(2, 8):
        pd = ellipsoid(level, a, b, c)
        points, _ = meshes.to_arrays(pd)
        H, K = ellipsoid_reference(points, a, b, c)
        root = np.sqrt(np.maximum(H * H - K, 0))
        values, _, _, _ = curvature(pd)
        e = [np.abs(values["MeanCurvature"] - H) / H.max(),
             np.abs(values["GaussianCurvature"] - K) / K.max(),
             np.abs(values["PrincipalCurvature1"] - (H + root)) / (H + root).max(),
             np.abs(values["PrincipalCurvature2"] - (H - root)) / (H + root).max()]
        rows.append(("level %d" % level, [np.median(x) for x in e] + [x.mean() for x in e]))
        max_rows.append(("level %d" % level, [x.max() for x in e]))
    print_table("ellipsoid (1, 0.7, 0.4): median and mean error relative to max reference",
                rows, ["med H", "med K", "med k1", "med k2", "mean H", "mean K", "mean k1",
                       "mean k2"])
    print_table("ellipsoid (1, 0.7, 0.4): max error (does not converge)", max_rows,
                ["H", "K", "k1", "k2"])
    errs = np.array([e for _, e in rows])
    for k in range(8):
        assert np.all(np.array(orders(errs[:, k])[1:]) > (1.7 if k < 4 else 1.5)), \
            (k, orders(errs[:, k]))
    assert errs[-1, 4] < 1e-4 and errs[-1, 5] < 1e-4
    maxes = np.array([e for _, e in max_rows])
    assert np.all(maxes[1:, :2] < 0.06) and np.all(maxes[1:, 2:] < 0.08)


def test_gauss_bonnet_is_exact():
    """sum K M = 2 pi chi on closed meshes (chi 2 and 0) and, with Compute, on
    the hemisphere (chi 1), for the Mixed (default) and Barycentric masses
    (M computed here)."""
    cases = [(meshes.icosphere(3), 2), (ellipsoid(3, 1.0, 0.6, 0.3), 2),
             (meshes.torus(n_major=17, n_minor=7), 0), (meshes.hemisphere(3), 1)]
    for pd, chi in cases:
        points, triangles = meshes.to_arrays(pd)
        _, _, _, mixed, defect = reference_discrete(points, triangles)
        P = points[triangles]
        area = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
        bary = np.zeros(len(points))
        for k in range(3):
            np.add.at(bary, triangles[:, k], area / 3.0)
        for mass, M in ((3, mixed), (0, bary)):
            # (the barycentric mass gives H and K that disagree enough to warn about clamping)
            values, _, _, _ = curvature(pd, mass=mass, boundary=MODES["Compute"], quiet=False)
            total = np.sum(values["GaussianCurvature"] * M)
            assert abs(total - 2 * np.pi * chi) < 1e-9, (total, chi, mass)
        assert abs(defect.sum() - 2 * np.pi * chi) < 1e-9


def test_flat_disk_is_flat_inside():
    """H = K = kappa = 0 and Hn = 0 at interior vertices of a flat disk (the
    cotan Laplacian of linear functions vanishes inside, the angles sum to 2 pi);
    at the boundary Compute gives the boundary's geodesic curvature, the default
    gives the interior neighbours' values (0)."""
    pd = meshes.disk(n_rings=6)
    values, _, _, _ = curvature(pd, boundary=MODES["Compute"])
    inside = ~values["IsBoundary"]
    for name in ARRAYS:
        assert np.abs(values[name][inside]).max() < 1e-12, name
    assert np.abs(values["MeanCurvatureNormal"][inside]).max() < 1e-12
    assert np.all(values["GaussianCurvature"][~inside] > 0)  # pi - sum(angles) > 0 on a convex polygon
    default, _, _, _ = curvature(pd)
    for name in ARRAYS:
        assert np.abs(default[name]).max() < 1e-12, name


def test_scale_invariance():
    """Scaling by s divides H, kappa and Hn by s and K by s^2."""
    pd = ellipsoid(3, 1.0, 0.8, 0.5)
    base, _, _, _ = curvature(pd)
    for s in (0.01, 3.0, 1000.0):
        v, _, _, _ = curvature(scaled(pd, s))
        for name in ("MeanCurvature", "PrincipalCurvature1", "PrincipalCurvature2"):
            np.testing.assert_allclose(v[name] * s, base[name], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(v["GaussianCurvature"] * s * s, base["GaussianCurvature"],
                                   rtol=1e-9)
        np.testing.assert_allclose(v["MeanCurvatureNormal"] * s, base["MeanCurvatureNormal"],
                                   rtol=1e-9, atol=1e-12)


def test_principal_curvatures_are_ordered_and_sum_to_2h():
    for pd in (meshes.torus(n_major=40, n_minor=16), ellipsoid(4, 1.0, 0.5, 0.25),
               meshes.hemisphere(3), meshes.obtuse_grid()):
        v, _, _, _ = curvature(pd)
        assert np.all(v["PrincipalCurvature1"] >= v["PrincipalCurvature2"])
        np.testing.assert_allclose(v["PrincipalCurvature1"] + v["PrincipalCurvature2"],
                                   2 * v["MeanCurvature"], rtol=1e-12, atol=1e-12)


def test_clamping_is_counted_and_warned_only_beyond_tolerance():
    """On a sphere H^2 - K is discretization noise of both signs: the negative
    ones are clamped and counted, silently at the default tolerance; with a
    tolerance of 0 the same clamping is a warning. The torus's non-umbilic
    points (H^2 - K = ((k1 - k2) / 2)^2 > 0) are clamped nowhere."""
    pd = meshes.icosphere(4)
    values, field, _, _ = curvature(pd)
    H, K = values["MeanCurvature"], values["GaussianCurvature"]
    assert field["NumberOfClampedVertices"] == int(np.sum(H * H - K < 0)) > 0
    expected = np.max((K - H * H) / np.maximum(H * H, np.abs(K)))
    assert field["MaximumClampedAmount"] == pytest.approx(expected, rel=1e-9)
    assert field["MaximumClampedAmount"] < 0.1
    clamped = H * H - K < 0
    np.testing.assert_allclose(values["PrincipalCurvature1"][clamped], H[clamped], rtol=1e-15)
    _, _, _, warnings = curvature(pd, tolerance=0.0, quiet=False)
    warnings = dectest.unexpected_warnings(warnings)
    assert len(warnings) == 1 and "ClampWarningTolerance" in warnings[0], warnings
    _, field, _, _ = curvature(meshes.torus(n_major=48, n_minor=24))
    assert field["NumberOfClampedVertices"] == 0 and field["MaximumClampedAmount"] == 0.0


# ---------------------------------------------------------------------------
# Boundary vertices
# ---------------------------------------------------------------------------

def neighbours(triangles, n):
    nb = [set() for _ in range(n)]
    for t in triangles:
        for k in range(3):
            nb[t[k]].update((t[(k + 1) % 3], t[(k + 2) % 3]))
    return nb


def test_boundary_handling_modes():
    """Hemisphere: interior values identical in every mode; at the boundary
    Compute gives the formulas, Zero 0, NaN NaN (with a warning), and
    InteriorAverage the mean over interior edge neighbours of the computed values."""
    pd = meshes.hemisphere(4)
    points, triangles = meshes.to_arrays(pd)
    runs = {}
    for name, mode in MODES.items():
        runs[name] = curvature(pd, boundary=mode, quiet=(name != "NaN"))
    computed = runs["Compute"][0]
    boundary = computed["IsBoundary"]
    z = points[:, 2]
    np.testing.assert_array_equal(boundary, np.abs(z) < 1e-12)
    nb = neighbours(triangles, len(points))
    for name in ("InteriorAverage", "Zero", "NaN"):
        v = runs[name][0]
        for key in ARRAYS + ("MeanCurvatureNormal",):
            np.testing.assert_array_equal(v[key][~boundary], computed[key][~boundary])
    for key in ARRAYS + ("MeanCurvatureNormal",):
        assert np.all(runs["Zero"][0][key][boundary] == 0)
        assert np.all(np.isnan(runs["NaN"][0][key][boundary]))
        expected = np.array([np.mean([computed[key][w] for w in nb[v] if not boundary[w]], axis=0)
                             for v in np.flatnonzero(boundary)])
        np.testing.assert_allclose(runs["InteriorAverage"][0][key][boundary], expected,
                                   rtol=1e-12, atol=1e-15)
    warnings = dectest.unexpected_warnings(runs["NaN"][3])
    assert len(warnings) == 1 and "NaN" in warnings[0], warnings
    # The default boundary values stay close to the sphere's 1/r.
    default = runs["InteriorAverage"][0]
    assert np.abs(default["MeanCurvature"][boundary] - 1).max() < 0.01
    assert np.abs(default["GaussianCurvature"][boundary] - 1).max() < 0.05
    # Compute at the boundary: the equator is a great circle (geodesic
    # curvature 0), so pi - sum(angles) over the half cell still gives K ~ 1,
    # but the Laplacian of x is dominated by the boundary terms: H is far off.
    assert np.abs(computed["GaussianCurvature"][boundary] - 1).max() < 0.01
    assert np.abs(computed["MeanCurvature"][boundary] - 1).min() > 0.3


def test_boundary_gaussian_curvature_mixes_in_geodesic_curvature():
    """Spherical cap of polar angle 45 degrees, cut from meshes.hemisphere(4)
    along its latitude ring 8 of 16: the boundary circle has geodesic
    curvature cot(45 deg) = 1, which the boundary angle defect pi - sum(angles)
    adds (integrated along the boundary, ~ kg ds) to K A over a half cell of
    height ~ (pi / 32) / 2, so Compute gives K ~ 1 + 2 / (pi / 32) ~ 21 there;
    the default InteriorAverage gives ~1."""
    points, triangles = meshes.to_arrays(meshes.hemisphere(4))
    keep = triangles[np.all(points[triangles][:, :, 2] >= np.cos(np.pi / 4) - 1e-9, axis=1)]
    used, inverse = np.unique(keep, return_inverse=True)
    pd = meshes.from_arrays(points[used], inverse.reshape(-1, 3))
    computed, _, _, _ = curvature(pd, boundary=MODES["Compute"])
    default, _, _, _ = curvature(pd)
    boundary = computed["IsBoundary"]
    assert boundary.sum() > 40
    np.testing.assert_allclose(points[used][boundary, 2], np.cos(np.pi / 4), atol=1e-9)
    assert np.all(computed["GaussianCurvature"][boundary] > 10.0)
    assert np.abs(default["GaussianCurvature"][boundary] - 1).max() < 0.1
    assert np.abs(default["MeanCurvature"][boundary] - 1).max() < 0.05


def test_boundary_vertex_without_interior_neighbours_gets_zero():
    """A single triangle: all vertices are boundary vertices with no interior
    neighbour, so InteriorAverage gives 0."""
    values, _, _, _ = curvature(meshes.single_triangle())
    assert values["IsBoundary"].all()
    for name in ARRAYS + ("MeanCurvatureNormal",):
        assert np.all(values[name] == 0), name


# ---------------------------------------------------------------------------
# Input handling
# ---------------------------------------------------------------------------

def test_zero_area_triangle_is_refused():
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]], [[0, 1, 2], [0, 1, 3]])
    alg = vtkdec.vtkDECCurvature()
    alg.SetInputData(pd)
    _, errors, _ = dectest.run_filter(alg)
    assert errors and any("area" in e for e in errors), errors


def test_circumcentric_mass_with_obtuse_triangles_warns():
    # The two acute corners of a very obtuse triangle have negative signed Voronoi areas.
    pd = meshes.from_arrays([[0, 0, 0], [1, 0, 0], [0.5, 0.05, 0]], [[0, 1, 2]])
    values, _, _, warnings = curvature(pd, mass=1, boundary=MODES["Compute"], quiet=False)
    assert any("non-positive circumcentric dual area" in w and "Mixed" in w for w in warnings), warnings
    for name in ARRAYS:
        assert np.all(np.isfinite(values[name]))


def test_isolated_points_get_zero():
    points, triangles = meshes.to_arrays(meshes.icosphere(2))
    pts = np.vstack([points, [[5.0, 5.0, 5.0]]])
    pd = meshes.from_arrays(pts, triangles)
    values, _, _, _ = curvature(pd, quiet=False)
    for name in ARRAYS:
        assert values[name][-1] == 0.0
    assert np.all(values["MeanCurvatureNormal"][-1] == 0.0)


def test_empty_input_passes_through():
    alg = vtkdec.vtkDECCurvature()
    pd = vtkPolyData()
    pd.SetPoints(vtkPoints())
    alg.SetInputData(pd)
    out, errors, warnings = dectest.run_filter(alg)
    assert not errors
    assert out.GetNumberOfPoints() == 0


# ---------------------------------------------------------------------------
# ParaView plugin
# ---------------------------------------------------------------------------

PVPYTHON_SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Sphere, Triangulate
LoadPlugin(sys.argv[1], ns=globals())
sphere = Triangulate(Input=Sphere(Radius=2.0, ThetaResolution=48, PhiResolution=48))
curv = DECCurvature(Input=sphere)
print("PROPS", sorted(curv.ListProperties()))
print("DEFAULTS", curv.Mass, "|", curv.BoundaryHandling, "|", curv.ClampWarningTolerance)
curv.UpdatePipeline()
names = sorted(curv.PointData.keys())
print("ARRAYS", names)
lo, hi = curv.PointData["MeanCurvature"].GetRange()
print("H", abs(lo - 0.5) < 0.01 and abs(hi - 0.5) < 0.01)
"""


def test_pvpython_plugin_proxy(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, 'curvature_pv.py')
    lines = dict(line.split(" ", 1) for line in result.stdout.splitlines() if " " in line)
    assert lines.get("PROPS") == "['BoundaryHandling', 'ClampWarningTolerance', 'Input', 'Mass']", \
        result.stdout + result.stderr
    assert lines.get("DEFAULTS") == "'Mixed' | 'Interior Average' | 1.0"
    for name in ARRAYS + ("MeanCurvatureNormal", "IsBoundary"):
        assert name in lines.get("ARRAYS", ""), name
    assert lines.get("H") == "True"
