# SPDX-License-Identifier: BSD-3-Clause
"""The "DEC in ParaView" session (docs/paraview.md) as a ParaView Python trace.

The body of this script is what Tools > Start Trace records while the session
of docs/paraview.md is done by hand in the GUI: open a mesh, DEC Prepare Mesh,
DEC Topology, DEC Curvature, DEC Geodesic Distance from a picked point, a hot
spot around it diffused by DEC Heat Solve and played with the animation
controls, then DEC de Rham and DEC Hodge Decomposition of a 1-form. It replays
in pvpython; around the trace the script only parses its arguments, loads the
plugin, saves the screenshots and the state, and prints what it computed.

Run from the repository root (a virtual display for OpenGL)::

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
        pvpython Python/examples/paraview_session.py \\
        --output docs/images --state-file Python/examples/paraview_session.pvsm

which regenerates docs/images/paraview_*.png and the example state file.

Arguments:

* ``--mesh FILE``: the mesh (default: ``spot.obj``, else ``fertility.off``
  from the shared meshes folder, ``$VTKDEC_SHARED_MESHES`` or
  ``../shared/data/meshes`` next to the repository, else the bundled
  ``Data/torus.vtp``, so that the script runs anywhere);
* ``--plugin FILE``: DECPlugin.so (default ``$VTKDEC_PLUGIN``, else
  ``build/lib/paraview-plugins/DECPlugin/DECPlugin.so``, else a DECPlugin.so
  in a folder of ``$PV_PLUGIN_PATH``; not needed when the plugin is already
  loaded);
* ``--output DIR``: folder of the screenshots (default ``paraview_session``);
* ``--state-file FILE``: the state file (default ``DIR/paraview_session.pvsm``);
* ``--source-point ID``: the geodesic source, a point id of the prepared mesh
  (default: the point with the smallest z, the tip of Spot's muzzle; in the GUI
  it is picked with the mouse);
* ``--resolution W H``: screenshot size in pixels (default 640 480).

Output on stdout, one fact per line, ``NAME value``: the mesh, its size, Euler
characteristic, genus and first Betti number (DEC Topology), the range of the
mean and Gaussian curvature, the geodesic source and the range of the distance,
the heat time and range of the heat at the first and last animation step, the
norms of the input 1-form and of its three Hodge parts, the size of the
harmonic space and the largest |exact + coexact + harmonic - omega| over the
edges. Testing/ParaView/test_paraview_session.py checks them.
"""

import argparse
import math
import os
import sys

import numpy

from paraview.simple import *  # noqa: F401,F403 - the trace's own import
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
SHARED_MESHES = os.environ.get("VTKDEC_SHARED_MESHES") or os.path.join(
    SOURCE_DIR, os.pardir, "shared", "data", "meshes")
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    SOURCE_DIR, "build", "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")


def default_mesh():
    for name in ("spot.obj", "fertility.off"):
        path = os.path.join(SHARED_MESHES, name)
        if os.path.isfile(path):
            return path
    return os.path.join(SOURCE_DIR, "Data", "torus.vtp")


parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--mesh", help="the mesh (default: spot.obj, fertility.off or Data/torus.vtp)")
parser.add_argument("--plugin", default=PLUGIN, help="DECPlugin.so (default %(default)s)")
parser.add_argument("--output", default="paraview_session", help="folder of the screenshots")
parser.add_argument("--state-file", help="the state file (default OUTPUT/paraview_session.pvsm)")
parser.add_argument("--source-point", type=int, help="point id of the geodesic source")
parser.add_argument("--resolution", type=int, nargs=2, default=[640, 480], metavar=("W", "H"),
                    help="screenshot size in pixels (default 640 480)")
args = parser.parse_args()

MESH = os.path.abspath(args.mesh or default_mesh())
OUTPUT = os.path.abspath(args.output)
STATE = os.path.abspath(args.state_file or os.path.join(OUTPUT, "paraview_session.pvsm"))
RESOLUTION = list(args.resolution)
os.makedirs(OUTPUT, exist_ok=True)
os.makedirs(os.path.dirname(STATE), exist_ok=True)

if "DECPrepareMesh" not in globals():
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


def field_value(proxy, name):
    """The first value of a field-data array, from the proxy's data information."""
    return proxy.FieldData[name].GetRange(0)[0]


def screenshot(name, view):
    path = os.path.join(OUTPUT, "paraview_%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=RESOLUTION, FontScaling="Do not scale fonts",
                   CompressionLevel="9")
    fact("SCREENSHOT", path)


def diagonal(proxy):
    """The length of the diagonal of the proxy's bounding box."""
    bounds = proxy.GetDataInformation().GetBounds()
    return math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)))


def place_camera(view, proxy):
    """A fixed three-quarter view, fitted to the bounds (the same for every screenshot)."""
    bounds = proxy.GetDataInformation().GetBounds()
    centre = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]
    direction = [0.59, 0.35, -0.73]  # unit vector: Spot's front (-z), right and above
    view.CameraFocalPoint = centre
    view.CameraPosition = [c + diagonal(proxy) * d for c, d in zip(centre, direction)]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    view.ResetCamera(False)
    view.GetActiveCamera().Dolly(1.3)


fact("MESH", MESH)

# ---------------------------------------------------------------------------
# The trace (Tools > Start Trace, then the session of docs/paraview.md).
# ---------------------------------------------------------------------------

#### disable automatic camera reset on 'Show'
paraview.simple._DisableFirstRenderCameraReset()

# create a new reader (File > Open)
mesh = OpenDataFile(MESH, registrationName=os.path.basename(MESH))

# get active view
renderView1 = GetActiveViewOrCreate('RenderView')
renderView1.ViewSize = RESOLUTION
renderView1.OrientationAxesVisibility = 0

# create a new 'DEC Prepare Mesh'
dECPrepareMesh1 = DECPrepareMesh(registrationName='DECPrepareMesh1', Input=mesh)

# create a new 'DEC Topology'
dECTopology1 = DECTopology(registrationName='DECTopology1', Input=dECPrepareMesh1)

# show data in view
dECTopology1Display = Show(dECTopology1, renderView1, 'GeometryRepresentation')
dECTopology1Display.SetRepresentationType('Surface With Edges')
ColorBy(dECTopology1Display, ('CELLS', 'MinimumAngle'))
dECTopology1Display.RescaleTransferFunctionToDataRange(True, False)
dECTopology1Display.SetScalarBarVisibility(renderView1, True)
minimumAngleLUT = GetColorTransferFunction('MinimumAngle')
minimumAngleLUT.ApplyPreset('Viridis (matplotlib)', True)
minimumAngleLUT.RescaleTransferFunction(0.0, 60.0)

fact("POINTS", dECTopology1.GetDataInformation().GetNumberOfPoints())
fact("TRIANGLES", int(field_value(dECTopology1, 'NumberOfTriangles')))
fact("EULER_CHARACTERISTIC", int(field_value(dECTopology1, 'EulerCharacteristic')))
fact("GENUS", int(field_value(dECTopology1, 'Genus')))
fact("BETTI_NUMBERS", [int(dECTopology1.FieldData['BettiNumbers'].GetRange(k)[0])
                       for k in range(3)])
place_camera(renderView1, dECTopology1)
Render(renderView1)
screenshot("prepared", renderView1)

# set active source (a click on DECPrepareMesh1 in the Pipeline Browser)
SetActiveSource(dECPrepareMesh1)

# create a new 'DEC Curvature'
dECCurvature1 = DECCurvature(registrationName='DECCurvature1', Input=dECPrepareMesh1)
Hide(dECTopology1, renderView1)
dECCurvature1Display = Show(dECCurvature1, renderView1, 'GeometryRepresentation')
ColorBy(dECCurvature1Display, ('POINTS', 'MeanCurvature'))
dECCurvature1Display.SetScalarBarVisibility(renderView1, True)
meanCurvatureLUT = GetColorTransferFunction('MeanCurvature')
meanCurvatureLUT.ApplyPreset('Cool to Warm', True)

mean_low, mean_high = dECCurvature1.PointData['MeanCurvature'].GetRange()
fact("MEAN_CURVATURE_RANGE", [mean_low, mean_high])
fact("GAUSSIAN_CURVATURE_RANGE", list(dECCurvature1.PointData['GaussianCurvature'].GetRange()))
# A real mesh has a few extreme vertices (Spot's horns and ears): the colour map
# is symmetric about 0 and covers 98 % of the vertices.
curvature = servermanager.Fetch(dECCurvature1).GetPointData().GetArray('MeanCurvature')
limit = float(numpy.percentile(numpy.abs(vtk_to_numpy(curvature)), 98))
meanCurvatureLUT.RescaleTransferFunction(-limit, limit)
Render(renderView1)
screenshot("curvature", renderView1)

# pick the source point: in the GUI, Select Points On (d) and a click on the
# mesh; here its id in the prepared mesh
prepared = servermanager.Fetch(dECPrepareMesh1)
source_point = args.source_point
if source_point is None:
    z = vtk_to_numpy(prepared.GetPoints().GetData())[:, 2]
    source_point = int(z.argmin())
fact("SOURCE_POINT", source_point)

# set active source
SetActiveSource(dECPrepareMesh1)

# create a new 'DEC Geodesic Distance'
dECGeodesicDistance1 = DECGeodesicDistance(registrationName='DECGeodesicDistance1',
                                           Input=dECPrepareMesh1)
dECGeodesicDistance1.SelectInputArray = ['POINTS', 'None']
dECGeodesicDistance1.SourcePointIds = [source_point]
Hide(dECCurvature1, renderView1)
dECGeodesicDistance1Display = Show(dECGeodesicDistance1, renderView1, 'GeometryRepresentation')
ColorBy(dECGeodesicDistance1Display, ('POINTS', 'GeodesicDistance'))
dECGeodesicDistance1Display.RescaleTransferFunctionToDataRange(True, False)
dECGeodesicDistance1Display.SetScalarBarVisibility(renderView1, True)
geodesicDistanceLUT = GetColorTransferFunction('GeodesicDistance')
geodesicDistanceLUT.ApplyPreset('Inferno (matplotlib)', True)

distance_low, distance_high = dECGeodesicDistance1.PointData['GeodesicDistance'].GetRange()
fact("GEODESIC_RANGE", [distance_low, distance_high])
distance = vtk_to_numpy(servermanager.Fetch(dECGeodesicDistance1).GetPointData()
                        .GetArray('GeodesicDistance'))
fact("GEODESIC_AT_SOURCE", float(distance[source_point]))

# create a new 'Contour': isolines of the distance
contour1 = Contour(registrationName='Contour1', Input=dECGeodesicDistance1)
contour1.ContourBy = ['POINTS', 'GeodesicDistance']
contour1.Isosurfaces = [distance_high * k / 12.0 for k in range(1, 12)]
contour1Display = Show(contour1, renderView1, 'GeometryRepresentation')
ColorBy(contour1Display, None)
contour1Display.AmbientColor = [1.0, 1.0, 1.0]
contour1Display.DiffuseColor = [1.0, 1.0, 1.0]
contour1Display.LineWidth = 2.0
Render(renderView1)
screenshot("geodesic", renderView1)

# create a new 'Calculator': a hot spot around the source point
width = 0.1 * distance_high
calculator1 = Calculator(registrationName='Calculator1', Input=dECGeodesicDistance1)
calculator1.ResultArrayName = 'HotSpot'
calculator1.Function = 'exp(-(GeodesicDistance/%.6g)^2)' % width

# create a new 'DEC Heat Solve'
dECHeatSolve1 = DECHeatSolve(registrationName='DECHeatSolve1', Input=calculator1)
dECHeatSolve1.SelectInputArray = ['POINTS', 'HotSpot']
dECHeatSolve1.Time = 0.01
dECHeatSolve1.NumberOfSteps = 10
dECHeatSolve1.ReportTimeSteps = 1
dECHeatSolve1.IntrinsicDelaunay = 1
Hide(dECGeodesicDistance1, renderView1)
Hide(contour1, renderView1)
dECHeatSolve1Display = Show(dECHeatSolve1, renderView1, 'GeometryRepresentation')
ColorBy(dECHeatSolve1Display, ('POINTS', 'Heat'))
dECHeatSolve1Display.SetScalarBarVisibility(renderView1, True)
heatLUT = GetColorTransferFunction('Heat')
heatLUT.ApplyPreset('Black-Body Radiation', True)
heatLUT.RescaleTransferFunction(0.0, 0.4)
heatLUT.AutomaticRescaleRangeMode = 'Never'

# get animation scene: the heat filter offers its time steps
animationScene1 = GetAnimationScene()
animationScene1.UpdateAnimationUsingDataTimeSteps()
timeKeeper1 = GetTimeKeeper()
times = list(dECHeatSolve1.TimestepValues)
fact("HEAT_TIME_STEPS", len(times))

# play the heat flow one step at a time (Next Frame), keeping the first and
# the last step
animationScene1.GoToFirst()
heat_ranges = {}
for step in range(len(times)):
    if step > 0:
        animationScene1.GoToNext()
    Render(renderView1)
    if step in (1, len(times) - 1):
        label = "EARLY" if step == 1 else "LATE"
        dECHeatSolve1.UpdatePipeline(timeKeeper1.Time)
        fact("HEAT_TIME_%s" % label, timeKeeper1.Time)
        fact("HEAT_ABSOLUTE_TIME_%s" % label, field_value(dECHeatSolve1, 'HeatTime'))
        fact("HEAT_RANGE_%s" % label, list(dECHeatSolve1.PointData['Heat'].GetRange()))
        screenshot("heat_%s" % label.lower(), renderView1)
animationScene1.GoToFirst()

# set active source
SetActiveSource(dECPrepareMesh1)

# create a new 'DEC de Rham': the 1-form of a vector field (line integrals
# along the edges)
dECdeRham1 = DECdeRham(registrationName='DECdeRham1', Input=dECPrepareMesh1)
dECdeRham1.Degree = '1-form (edge integrals)'
dECdeRham1.Expression = '-y*iHat + x*jHat + z*kHat'
dECdeRham1.OutputArrayName = 'omega'

# create a new 'DEC Hodge Decomposition'
dECHodgeDecomposition1 = DECHodgeDecomposition(registrationName='DECHodgeDecomposition1',
                                               Input=dECdeRham1)
dECHodgeDecomposition1.SelectInputArray = ['FIELD', 'omega']
Hide(dECHeatSolve1, renderView1)
dECHodgeDecomposition1Display = Show(dECHodgeDecomposition1, renderView1,
                                     'GeometryRepresentation')
# the co-exact part's potential beta (a 2-form, cell data): its level sets are
# the stream lines of the co-exact part
ColorBy(dECHodgeDecomposition1Display, ('CELLS', 'CoexactPotential'))
dECHodgeDecomposition1Display.SetScalarBarVisibility(renderView1, True)
coexactPotentialLUT = GetColorTransferFunction('CoexactPotential')
coexactPotentialLUT.ApplyPreset('Cool to Warm', True)
potential_low, potential_high = dECHodgeDecomposition1.CellData['CoexactPotential'].GetRange()
potential_limit = max(abs(potential_low), abs(potential_high))
coexactPotentialLUT.RescaleTransferFunction(-potential_limit, potential_limit)

# create a new 'DEC Sharp': the co-exact 1-form as vectors at the vertices
dECSharp1 = DECSharp(registrationName='DECSharp1', Input=dECHodgeDecomposition1)
dECSharp1.SelectInputArray = ['FIELD', 'Coexact']
dECSharp1.Location = 'Vertices'
dECSharp1.OutputArrayName = 'CoexactVectors'

# create a new 'Glyph'
glyph1 = Glyph(registrationName='Glyph1', Input=dECSharp1, GlyphType='Arrow')
glyph1.OrientationArray = ['POINTS', 'CoexactVectors']
glyph1.ScaleArray = ['POINTS', 'CoexactVectors']
longest = dECSharp1.PointData['CoexactVectors'].GetRange(-1)[1]  # -1: the magnitude
glyph1.ScaleFactor = 0.06 * diagonal(dECSharp1) / longest
glyph1.GlyphMode = 'Uniform Spatial Distribution (Surface Sampling)'
glyph1.MaximumNumberOfSamplePoints = 400
glyph1.Seed = 1
glyph1Display = Show(glyph1, renderView1, 'GeometryRepresentation')
ColorBy(glyph1Display, None)
glyph1Display.AmbientColor = [0.1, 0.1, 0.1]
glyph1Display.DiffuseColor = [0.1, 0.1, 0.1]
Render(renderView1)
screenshot("hodge", renderView1)

fact("HODGE_EXACT_NORM", field_value(dECHodgeDecomposition1, 'ExactNorm'))
fact("HODGE_COEXACT_NORM", field_value(dECHodgeDecomposition1, 'CoexactNorm'))
fact("HODGE_HARMONIC_NORM", field_value(dECHodgeDecomposition1, 'HarmonicNorm'))
fact("HODGE_HARMONIC_BASIS_SIZE", int(field_value(dECHodgeDecomposition1, 'HarmonicBasisSize')))
parts = servermanager.Fetch(dECHodgeDecomposition1).GetFieldData()
omega, exact, coexact, harmonic = (vtk_to_numpy(parts.GetArray(name))
                                   for name in ('omega', 'Exact', 'Coexact', 'Harmonic'))
fact("HODGE_EDGES", len(omega))
fact("HODGE_RESIDUAL", float(abs(exact + coexact + harmonic - omega).max()))

# save state (File > Save State)
SaveState(STATE)
fact("STATE", STATE)
