"""The flow use case end to end, with an image regression test: a point vector field on a
box of tetrahedra with a tunnel along z (tetrahedral_box_with_tunnel(9)), a vortex about the
tunnel's axis plus a source at the centre plus a uniform flow,
-> vtkDECVolumeFlat -> vtkDECVolumeHodgeDecomposition (absolute) -> the exact, co-exact and
harmonic parts as point vectors (the Whitney sharp averaged at the points, equal to
vtkDECVolumeSharp's), drawn as arrows on
the points of the layer z = 4/9 in three viewports side by side, compared with
``Testing/Data/Baseline/test_volume_flow_image.png`` (written when missing and
VTKDEC_UPDATE_BASELINES=1). Numerically: the source and the uniform flow (linear fields, whose
trapezoid flat is exactly d0 of a quadratic) are entirely exact; by linearity the whole field's
exact part is theirs plus the vortex's; the harmonic part keeps the vortex's circulation
around the tunnel (a loop of edges), the exact part has none. Needs an OpenGL context: run
under ``xvfb-run -a``.
"""

import os

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkGlyph3D
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkArrowSource
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkTextActor

import dectest
import imagetest
import vtkdec
from vtkdec import meshes

N = 9
LAYER = 4  # the arrows' layer z = LAYER / N
VORTEX = 0.2  # circulation 2 pi VORTEX around the axis
CENTRE = np.array([0.5, 0.5, 0.5])
PANEL = 400
NAME = "test_volume_flow_image"


def velocities(points):
    """(vortex, source + uniform flow) at the points."""
    p = points - CENTRE
    r2 = p[:, 0] ** 2 + p[:, 1] ** 2
    vortex = VORTEX * np.c_[-p[:, 1] / r2, p[:, 0] / r2, 0 * r2]
    return vortex, p + [0.0, 0.0, 1.0]


def decompose(grid, vectors):
    """vectors -> DEC Volume Flat -> DEC Volume Hodge Decomposition; (output, the 1-form)."""
    copy = vtkUnstructuredGrid()
    copy.ShallowCopy(grid)
    grid = copy
    array = numpy_to_vtk(np.ascontiguousarray(vectors), deep=1)
    array.SetName("velocity")
    grid.GetPointData().AddArray(array)
    flat = vtkdec.vtkDECVolumeFlat()
    flat.SetInputData(grid)
    flat.SetInputArrayToProcess(0, 0, 0, 0, "velocity")
    hodge = vtkdec.vtkDECVolumeHodgeDecomposition()
    hodge.SetInputConnection(flat.GetOutputPort())
    hodge.SetInputArrayToProcess(0, 0, 0, 2, "Flat")
    out, errors, warnings = dectest.run_filter(hodge)
    assert not errors, errors
    assert not warnings, warnings
    return out


_GRID = []


def meshes_grid():
    if not _GRID:
        _GRID.append(meshes.tetrahedral_box_with_tunnel(N))
    return _GRID[0]


def field(out, name):
    return vtk_to_numpy(out.GetFieldData().GetArray(name)).astype(float)


def loop_around_the_tunnel(points, edges):
    """(edge ids, signs) of the loop round the outer square at z = LAYER / N, counter-clockwise."""
    lattice = {tuple(p): v for v, p in enumerate(np.round(points * N).astype(int))}
    corners = [(0, 0), (N, 0), (N, N), (0, N), (0, 0)]
    path = []
    for (ax, ay), (bx, by) in zip(corners, corners[1:]):
        path += [lattice[(ax + (bx - ax) * s // N, ay + (by - ay) * s // N, LAYER)]
                 for s in range(N)]
    path.append(path[0])
    edge_id = {tuple(e): k for k, e in enumerate(edges)}
    ids = [edge_id[(min(a, b), max(a, b))] for a, b in zip(path, path[1:])]
    signs = [1.0 if a < b else -1.0 for a, b in zip(path, path[1:])]
    return np.array(ids), np.array(signs)


def layer_arrows(out, name, length):
    """Arrows at the points of the layer along the point vectors `name`, the longest `length`."""
    points = vtk_to_numpy(out.GetPoints().GetData())
    vectors = vtk_to_numpy(out.GetPointData().GetArray(name))
    chosen = np.flatnonzero(np.abs(points[:, 2] * N - LAYER) < 1e-9)
    pd = vtkPolyData()
    vpoints = vtkPoints()
    vpoints.SetData(numpy_to_vtk(np.ascontiguousarray(points[chosen]), deep=1))
    pd.SetPoints(vpoints)
    array = numpy_to_vtk(np.ascontiguousarray(vectors[chosen]), deep=1)
    array.SetName(name)
    pd.GetPointData().AddArray(array)
    pd.GetPointData().SetActiveVectors(name)
    largest = float(np.linalg.norm(vectors[chosen], axis=1).max())
    arrow = vtkArrowSource()
    arrow.SetTipResolution(8)
    arrow.SetShaftResolution(8)
    arrow.SetTipRadius(0.2)
    arrow.SetShaftRadius(0.07)
    glyph = vtkGlyph3D()
    glyph.SetInputData(pd)
    glyph.SetSourceConnection(arrow.GetOutputPort())
    glyph.SetVectorModeToUseVector()
    glyph.SetScaleModeToScaleByVector()
    glyph.SetScaleFactor(length / largest)
    glyph.OrientOn()
    glyph.Update()
    return glyph.GetOutput(), largest


def box_edges(grid):
    """The sharp edges of the grid's boundary (the box and the tunnel) as lines."""
    surface = vtkGeometryFilter()
    surface.SetInputData(grid)
    edges = vtkFeatureEdges()
    edges.SetInputConnection(surface.GetOutputPort())
    edges.BoundaryEdgesOff()
    edges.ManifoldEdgesOff()
    edges.NonManifoldEdgesOff()
    edges.FeatureEdgesOn()
    edges.SetFeatureAngle(60.0)
    edges.ColoringOff()
    edges.Update()
    return edges.GetOutput()


def test_volume_flow_image(baseline_dir, temp_dir):
    grid = meshes_grid()
    points, _ = meshes.grid_to_arrays(grid)
    vortex, source = velocities(points)
    full = decompose(grid, vortex + source)
    only_source = decompose(grid, source)
    only_vortex = decompose(grid, vortex)
    edges = field(full, "DECEdges").astype(np.int64)
    parts = {out_name: {n: field(out, n) for n in ("Flat", "Exact", "Coexact", "Harmonic")}
             for out_name, out in (("full", full), ("source", only_source),
                                   ("vortex", only_vortex))}
    # The source and the uniform flow are linear: their flat is d0 f exactly, all exact.
    f = 0.5 * ((points - CENTRE) ** 2).sum(axis=1) + points[:, 2]
    d0f = f[edges[:, 1]] - f[edges[:, 0]]
    scale = np.abs(d0f).max()
    np.testing.assert_allclose(parts["source"]["Flat"], d0f, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(parts["source"]["Exact"], d0f, rtol=0, atol=1e-9 * scale)
    for name in ("Coexact", "Harmonic"):
        np.testing.assert_allclose(parts["source"][name], 0, atol=1e-9 * scale)
    # In the whole field the source stays in the exact part, beside the vortex's gradient part.
    for name in ("Exact", "Coexact", "Harmonic"):
        np.testing.assert_allclose(parts["full"][name],
                                   parts["source"][name] + parts["vortex"][name],
                                   rtol=0, atol=1e-9 * scale)
    # Circulation around the tunnel: 2 pi VORTEX for the vortex (the trapezoid flat is within
    # 1%), none for the gradients; the harmonic part keeps it (within the flat's error), the
    # exact part has none.
    ids, signs = loop_around_the_tunnel(points, edges)
    circulation = lambda form: float(signs @ form[ids])
    assert abs(circulation(parts["full"]["Flat"]) - 2 * np.pi * VORTEX) <= 0.01 * 2 * np.pi * VORTEX
    assert abs(circulation(parts["source"]["Flat"])) <= 1e-12
    assert abs(circulation(parts["full"]["Harmonic"]) - circulation(parts["full"]["Flat"])) <= \
        0.01 * abs(circulation(parts["full"]["Flat"]))
    assert abs(circulation(parts["full"]["Exact"])) <= 1e-12
    assert int(field(full, "HarmonicDimension")[0]) == 1
    # The vectors drawn are DEC Volume Sharp's of each part (at the vertices and tetrahedra).
    for part in ("Exact", "Coexact", "Harmonic"):
        sharp = vtkdec.vtkDECVolumeSharp()
        sharp.SetInputData(full)
        sharp.SetInputArrayToProcess(0, 0, 0, 2, part)
        sharp.SetLocationToBoth()
        out, errors, _ = dectest.run_filter(sharp)
        assert not errors, errors
        for data in (out.GetPointData(), out.GetCellData()):
            np.testing.assert_allclose(vtk_to_numpy(data.GetArray(part + "Vectors")),
                                       vtk_to_numpy(data.GetArray("Sharp")), rtol=0, atol=1e-12)

    # The picture: the three parts of the whole field, each scaled to its own largest arrow.
    outline = box_edges(grid)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetAlphaBitPlanes(0)
    window.SetSize(3 * PANEL, PANEL)
    renderers = []
    for k, name in enumerate(("ExactVectors", "CoexactVectors", "HarmonicVectors")):
        glyphs, largest = layer_arrows(full, name, 0.14)
        scratch = imagetest.render(glyphs, "GlyphVector", overlay=outline,
                                   scalar_range=(0.0, largest), size=(PANEL, PANEL),
                                   camera={"elevation": 65.0},
                                   title="%s (longest %.3g)" % (name, largest))
        renderer = scratch.GetRenderers().GetFirstRenderer()
        scratch.RemoveRenderer(renderer)
        actors = renderer.GetActors2D()
        actors.InitTraversal()
        for _ in range(actors.GetNumberOfItems()):
            actor = actors.GetNextActor2D()
            if isinstance(actor, vtkTextActor):  # the title, in this viewport's pixels
                actor.GetPositionCoordinate().SetCoordinateSystemToViewport()
                actor.SetPosition(8, PANEL - 22)
        renderer.SetViewport(k / 3.0, 0.0, (k + 1) / 3.0, 1.0)
        window.AddRenderer(renderer)
        renderers.append(renderer)
    window.Render()
    try:
        error = imagetest.compare_image(window, os.path.join(baseline_dir, NAME + ".png"),
                                        temp_dir=temp_dir)
    finally:
        window.Finalize()
    print("%s: image error %g" % (NAME, error))
