"""In ParaView (pvpython with the plugin): a failed filter shows an empty output, an
unwelded soup is named, and progress reaches the client (issue 9, items 3 and 4).

ParaView's Box is made of quads: DEC Laplacian refuses it, and its output must
be empty (it used to pass the box through, so the failed filter still
displayed it). A soup of separate triangles (every corner its own point, as
the OBJ reader gives) is refused by DEC Curvature with DEC Prepare Mesh named.
"""

import re

SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Box, Sphere, TrivialProducer, Calculator
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray
from vtkmodules.vtkCommonCore import vtkPoints
LoadPlugin(sys.argv[1], remote=False, ns=globals())

box = Box()
lap = DECLaplacian(Input=Calculator(Input=box, ResultArrayName="x", Function="coordsX"))
lap.UpdatePipeline()
print("BOX_POINTS", servermanager.Fetch(box).GetNumberOfPoints())
print("FAILED_POINTS", servermanager.Fetch(lap).GetNumberOfPoints())

# A soup: every triangle of a sphere with its own three points.
sphere = vtkSphereSource(); sphere.SetThetaResolution(24); sphere.SetPhiResolution(24)
tri = vtkTriangleFilter(); tri.SetInputConnection(sphere.GetOutputPort()); tri.Update()
mesh = tri.GetOutput()
points, cells = vtkPoints(), vtkCellArray()
for c in range(mesh.GetNumberOfCells()):
    ids = mesh.GetCell(c).GetPointIds()
    corners = []
    for k in range(3):
        corners.append(points.InsertNextPoint(mesh.GetPoint(ids.GetId(k))))
    cells.InsertNextCell(3, corners)
soup = vtkPolyData(); soup.SetPoints(points); soup.SetPolys(cells)
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(soup)
curvature = DECCurvature(Input=producer)
curvature.UpdatePipeline()
print("SOUP_POINTS", servermanager.Fetch(curvature).GetNumberOfPoints())

# Progress events reach an observer of the filter ParaView runs.
heat = DECHeatSolve(Input=Calculator(Input=DECPrepareMesh(Input=Sphere(ThetaResolution=64,
                                                                       PhiResolution=64)),
                                     ResultArrayName="z", Function="coordsZ"),
                    SelectInputArray=["POINTS", "z"])
events = []
heat.GetClientSideObject().AddObserver(
    vtkCommand.ProgressEvent, lambda o, e: events.append(o.GetProgress()))
heat.UpdatePipeline()
print("HEAT_EVENTS", len([p for p in events if 0 < p < 1]))
"""


def test_failed_filters_show_nothing_and_the_soup_is_named(run_pvpython):
    result = run_pvpython(SCRIPT, "failures_pv.py")
    out, err = result.stdout, result.stderr
    assert result.returncode == 0, out + err
    # VTK's log shares the output: find each fact wherever its line starts.
    facts = dict(re.findall(r"(BOX_POINTS|FAILED_POINTS|SOUP_POINTS|HEAT_EVENTS) (\d+)", out))
    assert int(facts["BOX_POINTS"]) > 0
    assert facts["FAILED_POINTS"] == "0", out + err
    assert facts["SOUP_POINTS"] == "0", out + err
    assert "not welded" in out + err and "DEC Prepare Mesh" in out + err, out + err
    assert int(facts["HEAT_EVENTS"]) >= 5, out
