# SPDX-License-Identifier: BSD-3-Clause
"""The volume session of docs/paraview.md (section 8) as a ParaView Python trace.

The body of this script is what Tools > Start Trace records while section 8 of
docs/paraview.md, "A flow in a volume: its Hodge decomposition", is done by
hand in the GUI: a Wavelet source cut into tetrahedra (Tetrahedralize), a
tunnel along z cut out of it (Clip by a Cylinder, Crinkle clip), DEC Volume
Topology, a flow field typed into a Calculator (a vortex about the tunnel's
axis, a point source and a uniform flow), DEC Volume Flat, DEC Volume Hodge
Decomposition and its three parts as arrows on a slice in three views side by
side, then DEC Volume Poisson Solve of the temperature around the tunnel shown
on two slices. It replays in pvpython; around the trace the script only parses
its arguments, loads the plugin, saves the screenshots and the state, and
prints what it computed. No data file is read: every source is ParaView's.

Run from the repository root (a virtual display for OpenGL)::

    VTKDEC_PLUGIN=build/lib/paraview-plugins/DECPlugin/DECPlugin.so \\
        xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
        pvpython --force-offscreen-rendering Python/examples/paraview_volume_session.py \\
        --output docs/images --state-file Python/examples/paraview_volume_session.pvsm

which regenerates docs/images/volume_session_*.png and the example state file.

Arguments:

* ``--plugin FILE``: DECPlugin.so (default ``$VTKDEC_PLUGIN``, else
  ``build/lib/paraview-plugins/DECPlugin/DECPlugin.so``, else a DECPlugin.so
  in a folder of ``$PV_PLUGIN_PATH``; not needed when the plugin is already
  loaded);
* ``--output DIR``: folder of the screenshots (default
  ``paraview_volume_session``);
* ``--state-file FILE``: the state file (default
  ``DIR/paraview_volume_session.pvsm``);
* ``--resolution W H``: size of the single-view screenshots in pixels
  (default 800 600; the three-view one is 3/2 W by 3/4 H).

Output on stdout, one fact per line, ``NAME value``: the size of the grid, its
Euler characteristic, Betti numbers and boundary components (DEC Volume
Topology), the number of edges of the 1-form, the norms of the flat and of its
three Hodge parts, the harmonic dimension, the largest
|exact + coexact + harmonic - flat| over the edges, the circulation of the flat
and of each part around the tunnel along the squares |x|, |y| = k in the plane
z = 0 (k = 4, 6, 8), and the range of the Poisson solution with its number of
fixed points. Testing/ParaView/test_paraview_volume_session.py checks them.
"""

import argparse
import os
import sys

import numpy

from paraview.simple import *  # noqa: F401,F403 - the trace's own import
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    SOURCE_DIR, "build", "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--plugin", default=PLUGIN, help="DECPlugin.so (default %(default)s)")
parser.add_argument("--output", default="paraview_volume_session",
                    help="folder of the screenshots")
parser.add_argument("--state-file",
                    help="the state file (default OUTPUT/paraview_volume_session.pvsm)")
parser.add_argument("--resolution", type=int, nargs=2, default=[800, 600], metavar=("W", "H"),
                    help="screenshot size in pixels (default 800 600)")
args = parser.parse_args()

OUTPUT = os.path.abspath(args.output)
STATE = os.path.abspath(args.state_file or os.path.join(OUTPUT, "paraview_volume_session.pvsm"))
RESOLUTION = list(args.resolution)
os.makedirs(OUTPUT, exist_ok=True)
os.makedirs(os.path.dirname(STATE), exist_ok=True)

if "DECVolumeTopology" not in globals():
    plugin = args.plugin
    if not os.path.isfile(plugin):  # else a DECPlugin.so on PV_PLUGIN_PATH
        for folder in os.environ.get("PV_PLUGIN_PATH", "").split(os.pathsep):
            for candidate in (os.path.join(folder, "DECPlugin.so"),
                              os.path.join(folder, "DECPlugin", "DECPlugin.so")):
                if folder and os.path.isfile(candidate):
                    plugin = candidate
    if not os.path.isfile(plugin):
        sys.exit("DECPlugin.so not found at %s: pass --plugin, or set VTKDEC_PLUGIN or "
                 "PV_PLUGIN_PATH" % args.plugin)
    LoadPlugin(plugin, remote=False, ns=globals())


def fact(name, value):
    """Print one fact of the session: NAME value."""
    if isinstance(value, float):
        value = "%.10g" % value
    elif isinstance(value, (list, tuple)):
        value = " ".join("%.10g" % v if isinstance(v, float) else str(v) for v in value)
    print("%s %s" % (name, value))
    sys.stdout.flush()


def field_value(proxy, name, component=0):
    """One value of a field-data array, from the proxy's data information."""
    return proxy.FieldData[name].GetRange(component)[0]


def screenshot(name, view_or_layout, resolution):
    path = os.path.join(OUTPUT, "volume_session_%s.png" % name)
    SaveScreenshot(path, view_or_layout, ImageResolution=resolution,
                   FontScaling="Do not scale fonts", CompressionLevel="9")
    fact("SCREENSHOT", path)


def place_camera(view, focal_point, direction, distance, up=(0.0, 0.0, 1.0)):
    """A fixed camera: looking at focal_point from focal_point + distance * direction."""
    view.CameraFocalPoint = list(focal_point)
    view.CameraPosition = [c + distance * d for c, d in zip(focal_point, direction)]
    view.CameraViewUp = list(up)
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0


def add_title(view, text, registration_name, location='Upper Center', size=20):
    """A Text source shown in the view (Sources > Alphabetical > Text)."""
    title = Text(registrationName=registration_name)
    title.Text = text
    titleDisplay = Show(title, view, 'TextSourceRepresentation')
    titleDisplay.WindowLocation = location
    titleDisplay.FontSize = size
    titleDisplay.Color = [0.1, 0.1, 0.1]
    return title


def square_loop_circulation(points, edges, form, half_size):
    """The sum of a 1-form along the square |x|, |y| = half_size in the plane z = 0,
    counter-clockwise about +z (the tunnel's axis): grid points one unit apart,
    joined by the edges of the cubes the Wavelet's tetrahedra fill."""
    ids = {tuple(numpy.rint(p).astype(int)): i for i, p in enumerate(points)
           if abs(p[2]) < 1e-9}
    k = half_size
    corners = [(k, -k), (k, k), (-k, k), (-k, -k), (k, -k)]
    loop = []
    for (x0, y0), (x1, y1) in zip(corners[:-1], corners[1:]):
        steps = max(abs(x1 - x0), abs(y1 - y0))
        for s in range(steps):
            loop.append((x0 + (x1 - x0) * s // steps, y0 + (y1 - y0) * s // steps, 0))
    loop.append(loop[0])
    index = {(int(a), int(b)): e for e, (a, b) in enumerate(edges)}
    total = 0.0
    for p, q in zip(loop[:-1], loop[1:]):
        i, j = ids[p], ids[q]
        total += form[index[(i, j)]] if i < j else -form[index[(j, i)]]
    return total


TUNNEL_RADIUS = 3.0
fact("TUNNEL_RADIUS", TUNNEL_RADIUS)

# ---------------------------------------------------------------------------
# The trace (Tools > Start Trace, then section 8 of docs/paraview.md).
# ---------------------------------------------------------------------------

#### disable automatic camera reset on 'Show'
paraview.simple._DisableFirstRenderCameraReset()

# create a new 'Wavelet' (Sources > Alphabetical > Wavelet): 16 x 16 x 16 cubes
wavelet1 = Wavelet(registrationName='Wavelet1')
wavelet1.WholeExtent = [-8, 8, -8, 8, -8, 8]

# create a new 'Tetrahedralize' (Filters > Alphabetical > Tetrahedralize)
tetrahedralize1 = Tetrahedralize(registrationName='Tetrahedralize1', Input=wavelet1)

# create a new 'Clip': a tunnel along z, whole tetrahedra (Crinkle clip)
clip1 = Clip(registrationName='Clip1', Input=tetrahedralize1)
clip1.ClipType = 'Cylinder'
clip1.HyperTreeGridClipper = 'Plane'
clip1.Scalars = ['POINTS', 'RTData']
clip1.ClipType.Center = [0.0, 0.0, 0.0]
clip1.ClipType.Axis = [0.0, 0.0, 1.0]
clip1.ClipType.Radius = TUNNEL_RADIUS
clip1.Invert = 0
clip1.Crinkleclip = 1

# create a new 'DEC Volume Topology'
dECVolumeTopology1 = DECVolumeTopology(registrationName='DECVolumeTopology1', Input=clip1)

# get active view
renderView1 = GetActiveViewOrCreate('RenderView')
renderView1.ViewSize = RESOLUTION
renderView1.OrientationAxesVisibility = 1
renderView1.Background = [1.0, 1.0, 1.0]
renderView1.UseColorPaletteForBackground = 0

# show data in view
dECVolumeTopology1Display = Show(dECVolumeTopology1, renderView1,
                                 'UnstructuredGridRepresentation')
dECVolumeTopology1Display.SetRepresentationType('Surface With Edges')
ColorBy(dECVolumeTopology1Display, None)
dECVolumeTopology1Display.AmbientColor = [0.75, 0.8, 0.9]
dECVolumeTopology1Display.DiffuseColor = [0.75, 0.8, 0.9]
dECVolumeTopology1Display.EdgeColor = [0.2, 0.2, 0.35]

betti = [int(field_value(dECVolumeTopology1, 'BettiNumbers', k)) for k in range(4)]
chi = int(field_value(dECVolumeTopology1, 'EulerCharacteristic'))
fact("POINTS", int(field_value(dECVolumeTopology1, 'NumberOfVertices')))
fact("EDGES", int(field_value(dECVolumeTopology1, 'NumberOfEdges')))
fact("TRIANGLES", int(field_value(dECVolumeTopology1, 'NumberOfTriangles')))
fact("TETRAHEDRA", int(field_value(dECVolumeTopology1, 'NumberOfTetrahedra')))
fact("BOUNDARY_TRIANGLES", int(field_value(dECVolumeTopology1, 'NumberOfBoundaryTriangles')))
fact("EULER_CHARACTERISTIC", chi)
fact("BETTI_NUMBERS", betti)
fact("BOUNDARY_COMPONENTS", int(field_value(dECVolumeTopology1, 'BoundaryComponents')))

# the numbers of the Information panel, typed into a Text source as a title
add_title(renderView1, 'DEC Volume Topology: Betti numbers b0 b1 b2 b3 = %d %d %d %d\n'
          'Euler characteristic V - E + F - T = %d' % (tuple(betti) + (chi,)),
          'TopologyTitle')
place_camera(renderView1, [0.0, 0.0, 0.0], [0.45, -0.75, 0.48], 52.0)
Render(renderView1)
screenshot("topology", renderView1, RESOLUTION)

# set active source
SetActiveSource(dECVolumeTopology1)

# create a new 'Calculator': the flow, a vortex about the tunnel's axis (speed 1),
# a point source of strength 4 at the origin (in the tunnel) and a uniform flow along x
calculator1 = Calculator(registrationName='Calculator1', Input=dECVolumeTopology1)
calculator1.ResultArrayName = 'Flow'
calculator1.Function = ('(-coordsY*iHat+coordsX*jHat)/sqrt(coordsX^2+coordsY^2)'
                        '+4*coords/mag(coords)^3+0.5*iHat')

# create a new 'DEC Volume Flat': the 1-form of the flow, one value per edge
dECVolumeFlat1 = DECVolumeFlat(registrationName='DECVolumeFlat1', Input=calculator1)
dECVolumeFlat1.SelectInputArray = ['POINTS', 'Flow']
dECVolumeFlat1.OutputArrayName = 'Flat'

# create a new 'DEC Volume Hodge Decomposition'
dECVolumeHodgeDecomposition1 = DECVolumeHodgeDecomposition(
    registrationName='DECVolumeHodgeDecomposition1', Input=dECVolumeFlat1)
dECVolumeHodgeDecomposition1.SelectInputArray = ['FIELD', 'Flat']
dECVolumeHodgeDecomposition1.DualType = 'Barycentric'
dECVolumeHodgeDecomposition1.BoundaryCondition = 'Absolute'

# create a new 'Slice': the plane z = 0.5, between two layers of grid points
slice1 = Slice(registrationName='Slice1', Input=dECVolumeHodgeDecomposition1)
slice1.SliceType = 'Plane'
slice1.HyperTreeGridSlicer = 'Plane'
slice1.SliceOffsetValues = [0.0]
slice1.SliceType.Origin = [0.0, 0.0, 0.5]
slice1.SliceType.Normal = [0.0, 0.0, 1.0]

# the flow itself on the slice (Glyph of Flow)
glyph0 = Glyph(registrationName='GlyphFlow', Input=slice1, GlyphType='Arrow')
glyph0.OrientationArray = ['POINTS', 'Flow']
glyph0.ScaleArray = ['POINTS', 'Flow']
glyph0.ScaleFactor = 1.2
glyph0.GlyphMode = 'Uniform Spatial Distribution (Surface Sampling)'
glyph0.MaximumNumberOfSamplePoints = 350
glyph0.Seed = 1

Hide(dECVolumeTopology1, renderView1)
slice1Display = Show(slice1, renderView1, 'GeometryRepresentation')
ColorBy(slice1Display, None)
slice1Display.AmbientColor = [0.85, 0.85, 0.85]
slice1Display.DiffuseColor = [0.85, 0.85, 0.85]
glyph0Display = Show(glyph0, renderView1, 'GeometryRepresentation')
ColorBy(glyph0Display, ('POINTS', 'Flow', 'Magnitude'))
flowLUT = GetColorTransferFunction('Flow')
flowLUT.ApplyPreset('Viridis (matplotlib)', True)
flowLUT.RescaleTransferFunction(0.0, 1.5)
flowLUT.AutomaticRescaleRangeMode = 'Never'
glyph0Display.SetScalarBarVisibility(renderView1, True)
flowBar = GetScalarBar(flowLUT, renderView1)
flowBar.Title = 'Flow speed'
flowBar.ComponentTitle = ''
flowBar.RangeLabelFormat = '%.1f'
flowBar.TitleColor = [0.1, 0.1, 0.1]
flowBar.LabelColor = [0.1, 0.1, 0.1]
for proxy in GetSources().values():  # hide the topology title (its eye in the Pipeline Browser)
    if proxy.GetXMLName() == 'TextSource':
        Hide(proxy, renderView1)
add_title(renderView1, 'Flow = vortex + source + uniform flow, slice z = 0.5', 'FlowTitle')
place_camera(renderView1, [2.0, 1.0, 0.5], [0.0, 0.0, 1.0], 40.0, up=(0.0, 1.0, 0.0))
Render(renderView1)
screenshot("flow", renderView1, RESOLUTION)

norms = {}
for part in ('Exact', 'Coexact', 'Harmonic'):
    norms[part] = field_value(dECVolumeHodgeDecomposition1, part + 'Norm')
    fact("HODGE_%s_NORM" % part.upper(), norms[part])
fact("HARMONIC_DIMENSION", int(field_value(dECVolumeHodgeDecomposition1, 'HarmonicDimension')))
fact("COEXACT_RESIDUAL", field_value(dECVolumeHodgeDecomposition1, 'CoexactResidual'))

# the three parts side by side: split the view twice, one glyph set per view
layout1 = GetLayout(renderView1)
Hide(glyph0, renderView1)
for proxy in GetSources().values():
    if proxy.GetXMLName() == 'TextSource':
        Hide(proxy, renderView1)
layout1.SplitHorizontal(0, 1.0 / 3.0)
renderView2 = CreateView('RenderView')
AssignViewToLayout(view=renderView2, layout=layout1, hint=2)
layout1.SplitHorizontal(2, 0.5)
renderView3 = CreateView('RenderView')
AssignViewToLayout(view=renderView3, layout=layout1, hint=6)
views = [renderView1, renderView2, renderView3]
for view in views:
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    view.UseColorPaletteForBackground = 0
titles = {'Exact': 'Exact part (gradient)', 'Coexact': 'Co-exact part (curl)',
          'Harmonic': 'Harmonic part (about the tunnel)'}
for part, view in zip(('Exact', 'Coexact', 'Harmonic'), views):
    glyph = Glyph(registrationName='Glyph' + part, Input=slice1, GlyphType='Arrow')
    glyph.OrientationArray = ['POINTS', part + 'Vectors']
    glyph.ScaleArray = ['POINTS', part + 'Vectors']
    glyph.ScaleFactor = 2.0  # the same in the three views: the arrows compare
    glyph.GlyphMode = 'Uniform Spatial Distribution (Surface Sampling)'
    glyph.MaximumNumberOfSamplePoints = 350
    glyph.Seed = 1
    sliceDisplay = Show(slice1, view, 'GeometryRepresentation')
    ColorBy(sliceDisplay, None)
    sliceDisplay.AmbientColor = [0.85, 0.85, 0.85]
    sliceDisplay.DiffuseColor = [0.85, 0.85, 0.85]
    glyphDisplay = Show(glyph, view, 'GeometryRepresentation')
    ColorBy(glyphDisplay, ('POINTS', part + 'Vectors', 'Magnitude'))
    lut = GetColorTransferFunction(part + 'Vectors')
    lut.ApplyPreset('Viridis (matplotlib)', True)
    lut.RescaleTransferFunction(0.0, 1.5)  # the flow's range, in every view
    lut.AutomaticRescaleRangeMode = 'Never'
    glyphDisplay.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = '%sVectors' % part
    bar.RangeLabelFormat = '%.1f'
    bar.ComponentTitle = ''
    bar.TitleColor = [0.1, 0.1, 0.1]
    bar.LabelColor = [0.1, 0.1, 0.1]
    bar.WindowLocation = 'Lower Right Corner'
    bar.ScalarBarLength = 0.25
    bar.ScalarBarThickness = 12
    add_title(view, '%s\nnorm %.1f' % (titles[part], norms[part]), 'Title' + part, size=16)
    place_camera(view, [2.6, 1.2, 0.5], [0.0, 0.0, 1.0], 48.0, up=(0.0, 1.0, 0.0))
    Render(view)
layout1.SetSize(RESOLUTION[0] * 3 // 2, RESOLUTION[1] * 3 // 4)
screenshot("hodge", layout1, [RESOLUTION[0] * 3 // 2, RESOLUTION[1] * 3 // 4])

decomposition = servermanager.Fetch(dECVolumeHodgeDecomposition1)
fields = decomposition.GetFieldData()
flat, exact, coexact, harmonic = (vtk_to_numpy(fields.GetArray(name)) for name in
                                  ('Flat', 'Exact', 'Coexact', 'Harmonic'))
edges = vtk_to_numpy(fields.GetArray('DECEdges')).reshape(-1, 2)
points = vtk_to_numpy(decomposition.GetPoints().GetData())
fact("FLAT_EDGES", len(flat))
fact("HODGE_RESIDUAL", float(abs(exact + coexact + harmonic - flat).max()))
for k in (4, 6, 8):
    fact("CIRCULATION_%d" % k, [square_loop_circulation(points, edges, form, k)
                                for form in (flat, exact, coexact, harmonic)])

# the temperature around the tunnel: one view again (close the two others)
for view in views[1:]:
    Delete(view)
del views[1:]
SetActiveView(renderView1)
for proxy in GetSources().values():
    if proxy.GetXMLName() in ('TextSource', 'Glyph') or proxy is slice1:
        Hide(proxy, renderView1)

# set active source
SetActiveSource(dECVolumeTopology1)

# create a new 'Calculator': the held temperature, 1 on the tunnel wall (r <= 3),
# 0 elsewhere (DEC Volume Poisson Solve reads it at the boundary vertices only)
calculator2 = Calculator(registrationName='Calculator2', Input=dECVolumeTopology1)
calculator2.ResultArrayName = 'WallTemperature'
calculator2.Function = 'sqrt(coordsX^2+coordsY^2) < 3.1 ? 1 : 0'

# create a new 'Calculator': no heat source, f = 0
calculator3 = Calculator(registrationName='Calculator3', Input=calculator2)
calculator3.ResultArrayName = 'NoSource'
calculator3.Function = '0'

# create a new 'DEC Volume Poisson Solve': Delta u = 0, u held on the boundary
dECVolumePoissonSolve1 = DECVolumePoissonSolve(registrationName='DECVolumePoissonSolve1',
                                               Input=calculator3)
dECVolumePoissonSolve1.SelectInputArray = ['POINTS', 'NoSource']
dECVolumePoissonSolve1.DirichletValues = ['POINTS', 'WallTemperature']
dECVolumePoissonSolve1.FixedPoints = ['POINTS', 'None']
dECVolumePoissonSolve1.BoundaryCondition = 'Dirichlet'
dECVolumePoissonSolve1.OutputArrayName = 'Temperature'

# create two new 'Slice's: across the tunnel (z = 0.5) and along it (x = 0.5)
slice2 = Slice(registrationName='Slice2', Input=dECVolumePoissonSolve1)
slice2.SliceType = 'Plane'
slice2.HyperTreeGridSlicer = 'Plane'
slice2.SliceOffsetValues = [0.0]
slice2.SliceType.Origin = [0.0, 0.0, 0.5]
slice2.SliceType.Normal = [0.0, 0.0, 1.0]
slice3 = Slice(registrationName='Slice3', Input=dECVolumePoissonSolve1)
slice3.SliceType = 'Plane'
slice3.HyperTreeGridSlicer = 'Plane'
slice3.SliceOffsetValues = [0.0]
slice3.SliceType.Origin = [0.5, 0.0, 0.0]
slice3.SliceType.Normal = [1.0, 0.0, 0.0]

temperatureLUT = GetColorTransferFunction('Temperature')
temperatureLUT.ApplyPreset('Inferno (matplotlib)', True)
temperatureLUT.RescaleTransferFunction(0.0, 1.0)
temperatureLUT.AutomaticRescaleRangeMode = 'Never'
for proxy in (slice2, slice3):
    display = Show(proxy, renderView1, 'GeometryRepresentation')
    ColorBy(display, ('POINTS', 'Temperature'))
    display.SetScalarBarVisibility(renderView1, True)
temperatureBar = GetScalarBar(temperatureLUT, renderView1)
temperatureBar.Title = 'Temperature'
temperatureBar.ComponentTitle = ''
temperatureBar.RangeLabelFormat = '%.1f'
temperatureBar.TitleColor = [0.1, 0.1, 0.1]
temperatureBar.LabelColor = [0.1, 0.1, 0.1]

# the grid's outline for orientation (Filters > Alphabetical > Outline)
outline1 = Outline(registrationName='Outline1', Input=dECVolumePoissonSolve1)
outline1Display = Show(outline1, renderView1, 'GeometryRepresentation')
outline1Display.AmbientColor = [0.2, 0.2, 0.2]
outline1Display.DiffuseColor = [0.2, 0.2, 0.2]
add_title(renderView1, 'DEC Volume Poisson Solve: Delta u = 0,\n'
          'u = 1 on the tunnel wall, 0 on the outer faces', 'PoissonTitle')
place_camera(renderView1, [0.0, 0.0, 0.0], [0.75, -0.55, 0.45], 58.0)
Render(renderView1)
screenshot("poisson", renderView1, RESOLUTION)

fact("POISSON_RANGE", list(dECVolumePoissonSolve1.PointData['Temperature'].GetRange()))
fact("POISSON_FIXED_POINTS", int(field_value(dECVolumePoissonSolve1, 'NumberOfFixedPoints')))

# save state (File > Save State)
SaveState(STATE)
fact("STATE", STATE)
