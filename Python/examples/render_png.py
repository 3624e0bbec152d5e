# SPDX-License-Identifier: BSD-3-Clause
"""A small offscreen renderer for the main job: one PNG of a surface coloured by an array.

``render_png(polydata, array_name, filename, ...)`` draws ``polydata``
coloured by one of its point or cell arrays with a diverging blue-grey-red
colour map (symmetric about 0 when the data has both signs, so grey means
zero), a horizontal scalar bar and a title, from VTK's default camera fitted
by ``ResetCamera`` and turned to azimuth 30, elevation 25 degrees with +z up,
and writes the window to a PNG. The window is offscreen; run under
``xvfb-run -a`` without a display. Pass the returned window back in
(``window=``) to draw every image into one window (VTK 9.2 under Xvfb runs out
of X resources after a few dozen offscreen windows).

This is for looking at results, not for image regression: the tests have
their own harness (Testing/Python/imagetest.py) with a camera and colour map
fixed to the pixel.
"""

import os

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkColorTransferFunction,
    vtkMapper,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkTextActor,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text and scalar bar labels)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

__all__ = ["render_png"]


def _lookup_table(lo, hi):
    m = max(abs(lo), abs(hi))
    if not m > 1e-12:  # zero up to round-off (also NaN): uniformly grey
        lo, hi = -1.0, 1.0
    elif lo == hi or lo < 0.0 < hi:
        lo, hi = -m, m
    ctf = vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, 0.230, 0.299, 0.754)
    ctf.AddRGBPoint(1.0, 0.706, 0.016, 0.150)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    lut.Build()
    for i in range(256):
        lut.SetTableValue(i, *ctf.GetColor(i / 255.0), 1.0)
    lut.SetNanColor(1.0, 1.0, 0.0, 1.0)
    lut.SetTableRange(lo, hi)
    return lut


def _surface_actor(polydata, color, wireframe=False):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    if wireframe:
        actor.GetProperty().SetRepresentationToWireframe()
        actor.GetProperty().LightingOff()
    return actor


def render_png(polydata, array_name, filename, association="points", title=None,
               edges=False, overlay=None, overlay_color=(0.0, 0.0, 0.0), underlay=None,
               size=(400, 400), window=None):
    """Render ``polydata`` coloured by ``array_name`` into ``filename``; return the window.

    ``association`` is ``"points"`` or ``"cells"``; arrays with several
    components are coloured by magnitude. ``edges`` draws the cell edges,
    ``overlay`` is drawn on top as a wireframe in ``overlay_color``,
    ``underlay`` as an opaque grey surface (so that lines on the far side are
    hidden)."""
    data = polydata.GetPointData() if association == "points" else polydata.GetCellData()
    array = data.GetArray(array_name)
    if array is None:
        raise KeyError("no %s array %r" % (association, array_name))
    magnitude = array.GetNumberOfComponents() > 1
    lut = _lookup_table(*array.GetRange(-1 if magnitude else 0))
    if magnitude:
        lut.SetVectorModeToMagnitude()
    vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.SetLookupTable(lut)
    mapper.UseLookupTableScalarRangeOn()
    if association == "points":
        mapper.SetScalarModeToUsePointFieldData()
        mapper.InterpolateScalarsBeforeMappingOn()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array_name)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToFlat()
    if polydata.GetNumberOfPolys() == 0 and polydata.GetNumberOfLines() > 0:
        actor.GetProperty().SetLineWidth(3.0)
        actor.GetProperty().LightingOff()
    if edges:
        actor.GetProperty().EdgeVisibilityOn()
        actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)

    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AddActor(actor)
    if underlay is not None:
        renderer.AddActor(_surface_actor(underlay, (0.62, 0.62, 0.62)))
    if overlay is not None:
        renderer.AddActor(_surface_actor(overlay, overlay_color, wireframe=True))

    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(array_name)
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%-#8.3g")
    bar.SetOrientationToHorizontal()
    bar.SetPosition(0.1, 0.01)
    bar.SetWidth(0.8)
    bar.SetHeight(0.16)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0.0, 0.0, 0.0)
        text.ShadowOff()
    renderer.AddActor2D(bar)
    if title:
        text = vtkTextActor()
        text.SetInput(str(title))
        text.SetDisplayPosition(8, int(size[1]) - 22)
        text.GetTextProperty().SetFontSize(14)
        text.GetTextProperty().SetColor(0.0, 0.0, 0.0)
        renderer.AddActor2D(text)

    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, -1.0, 0.0)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.Azimuth(30.0)
    camera.Elevation(25.0)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    camera.SetWindowCenter(0.0, -0.075)  # room for the title and the scalar bar

    if window is None:
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
    window.GetRenderers().RemoveAllItems()
    window.SetSize(int(size[0]), int(size[1]))
    window.AddRenderer(renderer)
    window.Render()

    os.makedirs(os.path.dirname(os.path.abspath(filename)), exist_ok=True)
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(filename)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return window
