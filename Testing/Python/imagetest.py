"""Test harness: reproducible offscreen renders of DEC forms, and image regression checks.

Used by the image tests (Testing/Python/test_image_*.py); it is not part of
the vtkdec package (the main job has its own small helper,
Python/examples/render_png.py).

``render(polydata, array_name, ...)`` draws a surface (or lines) coloured by
one of its arrays into an offscreen vtkRenderWindow and optionally writes a
PNG; ``compare_image(render_window, baseline_png)`` compares a render window
with a baseline PNG using VTK's vtkImageDifference, the filter behind VTK's
own regression tests.

Everything that affects the pixels is fixed here so that the same data gives
the same image on the same OpenGL implementation:

* Colour map: Kenneth Moreland's diverging "cool to warm" map (blue
  (0.230, 0.299, 0.754) -> light grey (0.865, 0.865, 0.865) -> red
  (0.706, 0.016, 0.150), interpolated in vtkColorTransferFunction's diverging
  colour space), sampled into a 256-entry vtkLookupTable. NaN is yellow.
* Scalar range: ``scalar_range`` when given; otherwise from the array, made
  symmetric about 0, ``[-m, m]`` with ``m = max|value|``, when the data has
  both signs (so white/grey means zero and blue/red the sign); ``[min, max]``
  when it has one sign; ``[-|c|, |c|]`` for a constant ``c`` (so the sign still
  shows); ``[-1, 1]`` when every ``|value| <= ZERO_TOLERANCE`` (a form that is
  zero up to round-off, such as d(d u), is drawn uniformly grey rather than as
  magnified round-off noise). Arrays with several components are coloured by
  their magnitude.
* Camera: perspective, 30 degree view angle, looking at the centre of the
  bounds (of the polydata, overlay and underlay together) from azimuth 30 and
  elevation 25 degrees (azimuth measured about +z from the -y axis, so 0/0 is
  a front view with z up; view up +z), at the smallest distance at which
  every point is inside the view, then ``zoom`` 0.75 (the object fills 3/4
  of the window's height or width). The image centre is shifted up (window
  centre (0, -0.075)) to leave room for the title at the top and the
  horizontal scalar bar at the bottom. ``camera`` (a dict) overrides any of:
  ``azimuth``, ``elevation``, ``zoom``, ``view_angle``, ``view_up``,
  ``focal_point``, ``position``, ``window_center``, ``parallel_projection``
  and ``parallel_scale``.
* White background, headlight only, flat shading (the facets of the mesh are
  visible, which is what a DEC form lives on), no multisampling
  (``SetMultiSamples(0)``), no FXAA, no depth peeling, lines not drawn as
  tubes, coincident lines/wireframes drawn over surfaces by polygon offset.

The render window is offscreen (``SetOffScreenRendering(1)``); under a
display-less session run the program with ``xvfb-run -a``. Call
``Finalize()`` on the returned window when done with it to free its OpenGL
context early (it is freed anyway when the window is garbage collected).

Image comparison (``compare_image``): VTK's Python test helper
``vtkmodules.test.Testing.compareImage`` works outside VTK's test harness only
through module globals (its temporary folder), returns nothing and sets
``sys.tracebacklimit = 0`` on failure; so ``compare_image`` uses
vtkImageDifference, the filter behind it, directly, with AllowShift and
Averaging on (as in VTK's tests: a pixel may match any of its 8 neighbours
or the 3x3 average, which forgives one-pixel shifts of edges and text) and
tests ``GetThresholdedError()``: the sum over pixels of
``(max(dr - T, 0) + max(dg - T, 0) + max(db - T, 0)) / (3 * 255)`` for the
best-matching neighbour, i.e. roughly the number of completely wrong pixels.

* Per-channel tolerance T = ``DEFAULT_PIXEL_THRESHOLD`` = 16 (of 255), not
  VTK 9.2's default of 105: with 105 a colour map shift of up to ~40% of the
  map is invisible to the test (the Laplacian image with the values of half
  the sphere scaled by 1.5, channel differences up to 68, scores exactly 0),
  while 16 still ignores small shading and rounding differences between
  OpenGL implementations.
* Image threshold ``DEFAULT_THRESHOLD`` = 5.0: about five completely wrong
  pixels, or a few hundred slightly (T + 5 levels) off. Repeated renders on
  one machine score exactly 0; the half-scaled Laplacian scores ~1600.
"""

import math
import os
import warnings

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkImagingCore import vtkImageDifference, vtkImageShiftScale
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

__all__ = [
    "render",
    "shared_window",
    "write_png",
    "compare_image",
    "make_lookup_table",
    "symmetric_range",
    "default_temporary_dir",
    "DEFAULT_THRESHOLD",
    "DEFAULT_PIXEL_THRESHOLD",
    "ZERO_TOLERANCE",
    "UPDATE_BASELINES_ENV",
]

#: Default ``compare_image`` threshold on vtkImageDifference's thresholded error.
DEFAULT_THRESHOLD = 5.0

#: Default per-channel tolerance (vtkImageDifference Threshold) of ``compare_image``.
DEFAULT_PIXEL_THRESHOLD = 16

#: Values with ``|value| <= ZERO_TOLERANCE`` count as zero when choosing the range.
ZERO_TOLERANCE = 1e-12

#: Set this environment variable to 1 to write missing baselines instead of failing.
UPDATE_BASELINES_ENV = "VTKDEC_UPDATE_BASELINES"

_COOL = (0.230, 0.299, 0.754)
_WARM = (0.706, 0.016, 0.150)
_NAN_COLOR = (1.0, 1.0, 0.0)
_BACKGROUND = (1.0, 1.0, 1.0)
_TEXT_COLOR = (0.0, 0.0, 0.0)
_UNDERLAY_COLOR = (0.62, 0.62, 0.62)
_EDGE_COLOR = (0.15, 0.15, 0.15)
_TABLE_SIZE = 256

_DEFAULT_CAMERA = {
    "azimuth": 30.0,
    "elevation": 25.0,
    "zoom": 0.75,
    "view_angle": 30.0,
    "view_up": (0.0, 0.0, 1.0),
    "window_center": (0.0, -0.075),
    "parallel_projection": False,
}


def make_lookup_table(scalar_range):
    """The fixed diverging blue-grey-red vtkLookupTable over ``scalar_range``."""
    ctf = vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, *_COOL)
    ctf.AddRGBPoint(1.0, *_WARM)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(_TABLE_SIZE)
    lut.Build()
    for i in range(_TABLE_SIZE):
        r, g, b = ctf.GetColor(i / (_TABLE_SIZE - 1.0))
        lut.SetTableValue(i, r, g, b, 1.0)
    lut.SetNanColor(*_NAN_COLOR, 1.0)
    lut.SetTableRange(float(scalar_range[0]), float(scalar_range[1]))
    return lut


def symmetric_range(lo, hi):
    """The range ``render`` uses for data spanning ``[lo, hi]`` (see the module doc)."""
    lo, hi = float(lo), float(hi)
    m = max(abs(lo), abs(hi))
    if not (m > ZERO_TOLERANCE):  # also catches NaN
        return (-1.0, 1.0)
    if lo == hi:
        return (-m, m)
    if lo < 0.0 < hi:
        return (-m, m)
    return (lo, hi)


def _find_array(polydata, array_name, association):
    if association in ("points", "point", 0):
        data, mode = polydata.GetPointData(), "points"
    elif association in ("cells", "cell", 1):
        data, mode = polydata.GetCellData(), "cells"
    else:
        raise ValueError("association must be 'points' or 'cells', not %r" % (association,))
    array = data.GetArray(array_name)
    if array is None:
        names = [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())]
        raise KeyError("no %s array %r (have %s)" % (mode[:-1], array_name, names))
    return array, mode


def _union_bounds(datasets):
    bounds = None
    for pd in datasets:
        if pd is None or pd.GetNumberOfPoints() == 0:
            continue
        b = pd.GetBounds()
        if bounds is None:
            bounds = list(b)
        else:
            for k in range(3):
                bounds[2 * k] = min(bounds[2 * k], b[2 * k])
                bounds[2 * k + 1] = max(bounds[2 * k + 1], b[2 * k + 1])
    return bounds or [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0]


def _set_camera(camera, datasets, overrides, aspect):
    settings = dict(_DEFAULT_CAMERA)
    if overrides:
        unknown = set(overrides) - set(_DEFAULT_CAMERA) - {
            "focal_point", "position", "parallel_scale"}
        if unknown:
            raise KeyError("unknown camera settings: %s" % sorted(unknown))
        settings.update(overrides)
    bounds = _union_bounds(datasets)
    center = np.array([0.5 * (bounds[2 * k] + bounds[2 * k + 1]) for k in range(3)])
    focal = np.array(settings.get("focal_point", center), dtype=float)
    points = [numpy_support.vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
              for pd in datasets if pd is not None and pd.GetNumberOfPoints() > 0]
    points = np.concatenate(points) - focal if points else np.zeros((1, 3))
    view_angle = float(settings["view_angle"])
    tan_half = math.tan(math.radians(view_angle) / 2.0)
    if "position" in settings:
        position = np.array(settings["position"], dtype=float)
        direction = (position - focal) / np.linalg.norm(position - focal)
    else:
        az = math.radians(settings["azimuth"])
        el = math.radians(settings["elevation"])
        direction = np.array([math.cos(el) * math.sin(az), -math.cos(el) * math.cos(az),
                              math.sin(el)])
    # View axes; every point q (relative to the focal point) must satisfy
    # |q.up| <= (D - q.dir) tan(angle/2) and |q.right| <= aspect (D - q.dir) tan(angle/2).
    up = np.array(settings["view_up"], dtype=float)
    right = np.cross(-direction, up)
    if np.linalg.norm(right) < 1e-12:  # looking along view_up
        right = np.cross(-direction, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, -direction)
    x = np.abs(points @ right)
    y = np.abs(points @ up)
    depth = points @ direction
    half_height = float(max((x / aspect).max(), y.max())) or 1.0
    if "position" not in settings:
        distance = float((depth + np.maximum(y, x / aspect) / tan_half).max())
        if not distance > 0.0:
            distance = 1.0
        position = focal + distance * direction
    camera.SetFocalPoint(*focal)
    camera.SetPosition(*position)
    camera.SetViewUp(*up)
    camera.SetViewAngle(view_angle)
    camera.SetParallelProjection(bool(settings["parallel_projection"]))
    camera.SetParallelScale(float(settings.get("parallel_scale", half_height)))
    camera.SetWindowCenter(*settings["window_center"])
    distance = float(np.linalg.norm(position - focal))
    radius = float(np.sqrt((points ** 2).sum(axis=1)).max()) or 1.0
    camera.SetClippingRange(max(distance - 1.5 * radius, 1e-3 * distance), distance + 1.5 * radius)
    camera.Zoom(float(settings["zoom"]))


def _only_lines(polydata):
    return polydata.GetNumberOfLines() > 0 and polydata.GetNumberOfPolys() == 0 \
        and polydata.GetNumberOfStrips() == 0


def render(polydata, array_name, association="points", overlay=None, overlay_color=(0, 0, 0),
           filename=None, size=(400, 400), camera=None, scalar_range=None, edges=False,
           title=None, underlay=None, line_width=None, window=None):
    """Render ``polydata`` coloured by ``array_name`` offscreen; return the vtkRenderWindow.

    - ``association``: ``"points"`` (point data, interpolated across the
      triangles) or ``"cells"`` (cell data, one colour per cell: triangles,
      dual cells, or lines such as vtkDECDualMesh's dual edges).
    - ``overlay``: a vtkPolyData drawn on top in ``overlay_color``, unlit;
      its polygons as a wireframe, its lines as lines (e.g. the dual cells
      over the primal, or the primal triangles over the dual cells).
    - ``underlay``: a vtkPolyData drawn as an opaque grey surface, so that
      lines (``polydata`` with lines only) on the far side are hidden.
    - ``filename``: also write the image to this PNG file.
    - ``size``: window size in pixels (width, height).
    - ``camera``: dict overriding the deterministic camera (module doc).
    - ``scalar_range``: (lo, hi) for the colour map; default from the data.
    - ``edges``: draw the cell edges of ``polydata`` in dark grey.
    - ``title``: text at the top left.
    - ``line_width``: width of lines in ``polydata`` (default 3 for a line-only
      polydata, else 1) and of the overlay (default 1).
    - ``window``: the render window to draw into (its renderers are
      replaced). Default: one offscreen window shared by every call in the
      process (``shared_window()``), because VTK 9.2 under Xvfb runs out of X
      resources after a few dozen offscreen windows. The image of a call is
      therefore only valid until the next call; ``Finalize()`` on it is fine.
    """
    array, mode = _find_array(polydata, array_name, association)
    magnitude = array.GetNumberOfComponents() > 1
    if scalar_range is None:
        scalar_range = symmetric_range(*array.GetRange(-1 if magnitude else 0))
    lut = make_lookup_table(scalar_range)
    if magnitude:
        lut.SetVectorModeToMagnitude()

    vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.SetLookupTable(lut)
    mapper.UseLookupTableScalarRangeOn()
    mapper.ScalarVisibilityOn()
    mapper.SetColorModeToMapScalars()
    if mode == "points":
        mapper.SetScalarModeToUsePointFieldData()
        mapper.InterpolateScalarsBeforeMappingOn()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array_name)
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetInterpolationToFlat()
    lines_only = _only_lines(polydata)
    if lines_only:
        prop.SetLineWidth(float(line_width or 3.0))
        prop.LightingOff()
    elif line_width:
        prop.SetLineWidth(float(line_width))
    if edges:
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(*_EDGE_COLOR)

    renderer = vtkRenderer()
    renderer.SetBackground(*_BACKGROUND)
    renderer.SetUseFXAA(False)
    renderer.SetUseDepthPeeling(False)
    renderer.AutomaticLightCreationOn()
    renderer.AddActor(actor)

    if underlay is not None:
        under_mapper = vtkPolyDataMapper()
        under_mapper.SetInputData(underlay)
        under_mapper.ScalarVisibilityOff()
        under_actor = vtkActor()
        under_actor.SetMapper(under_mapper)
        under_actor.GetProperty().SetColor(*_UNDERLAY_COLOR)
        under_actor.GetProperty().SetInterpolationToFlat()
        renderer.AddActor(under_actor)

    if overlay is not None:
        over_mapper = vtkPolyDataMapper()
        over_mapper.SetInputData(overlay)
        over_mapper.ScalarVisibilityOff()
        over_actor = vtkActor()
        over_actor.SetMapper(over_mapper)
        over_prop = over_actor.GetProperty()
        over_prop.SetRepresentationToWireframe()
        over_prop.SetColor(*overlay_color)
        over_prop.LightingOff()
        over_prop.SetLineWidth(1.0 if line_width is None or lines_only else float(line_width))
        renderer.AddActor(over_actor)

    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(array_name)
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%-#8.3g")
    bar.SetMaximumNumberOfColors(_TABLE_SIZE)
    bar.SetOrientationToHorizontal()
    bar.SetPosition(0.1, 0.01)
    bar.SetWidth(0.8)
    bar.SetHeight(0.16)
    bar.SetBarRatio(0.25)
    bar.SetTextPositionToPrecedeScalarBar()
    bar.UnconstrainedFontSizeOn()
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(*_TEXT_COLOR)
        text.SetFontFamilyToArial()
        text.BoldOff()
        text.ItalicOff()
        text.ShadowOff()
    bar.GetTitleTextProperty().SetFontSize(13)
    bar.GetLabelTextProperty().SetFontSize(11)
    renderer.AddActor2D(bar)

    if title:
        text = vtkTextActor()
        text.SetInput(str(title))
        text.SetDisplayPosition(8, int(size[1]) - 22)
        tprop = text.GetTextProperty()
        tprop.SetFontSize(14)
        tprop.SetFontFamilyToArial()
        tprop.SetColor(*_TEXT_COLOR)
        tprop.ShadowOff()
        renderer.AddActor2D(text)

    _set_camera(renderer.GetActiveCamera(), [polydata, overlay, underlay], camera,
                float(size[0]) / float(size[1]))

    if window is None:
        window = shared_window()
    window.GetRenderers().RemoveAllItems()
    window.SetMultiSamples(0)
    window.SetAlphaBitPlanes(0)
    window.SetSize(int(size[0]), int(size[1]))
    window.AddRenderer(renderer)
    window.Render()

    if filename:
        write_png(window, filename)
    return window


_SHARED_WINDOW = []


def shared_window():
    """The offscreen vtkRenderWindow that ``render`` draws into by default."""
    if not _SHARED_WINDOW:
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        _SHARED_WINDOW.append(window)
    return _SHARED_WINDOW[0]


def _grab(window):
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    return grab


def write_png(window, filename):
    """Write the contents of a render window to a PNG file (folders are created)."""
    folder = os.path.dirname(os.path.abspath(filename))
    os.makedirs(folder, exist_ok=True)
    grab = _grab(window)  # keep a reference: the writer only holds its output port
    writer = vtkPNGWriter()
    writer.SetFileName(filename)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return filename


def default_temporary_dir():
    """``$VTKDEC_BUILD_DIR/Testing/Temporary``, else ``./Testing/Temporary``."""
    root = os.environ.get("VTKDEC_BUILD_DIR") or os.getcwd()
    return os.path.join(root, "Testing", "Temporary")


def compare_image(render_window, baseline_png, threshold=DEFAULT_THRESHOLD, temp_dir=None,
                  update=None, pixel_threshold=DEFAULT_PIXEL_THRESHOLD):
    """Compare ``render_window`` with ``baseline_png``; return the image error.

    The error is vtkImageDifference's ``GetThresholdedError()`` with
    per-channel tolerance ``pixel_threshold`` (module doc).
    Above ``threshold`` the current image is written to
    ``temp_dir/<baseline name>.png`` (default :func:`default_temporary_dir`)
    with the amplified difference as ``<name>.diff.png``, and AssertionError is
    raised giving the error and those paths.

    When ``baseline_png`` does not exist the current image is written to
    ``temp_dir`` and AssertionError says how to accept it, unless ``update``
    is true (default: environment variable VTKDEC_UPDATE_BASELINES is 1),
    in which case the image is written as the baseline and a warning is
    issued. ``update`` never replaces an existing baseline.
    """
    if update is None:
        update = os.environ.get(UPDATE_BASELINES_ENV, "") == "1"
    temp_dir = temp_dir or default_temporary_dir()
    name = os.path.splitext(os.path.basename(baseline_png))[0]
    current_png = os.path.join(temp_dir, name + ".png")
    grab = _grab(render_window)

    def write(image_port, path):
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(image_port)
        writer.Write()

    if not os.path.isfile(baseline_png):
        if update:
            write(grab.GetOutputPort(), baseline_png)
            warnings.warn("baseline %s did not exist: wrote the current image as the baseline; "
                          "look at it before committing it" % baseline_png)
            return 0.0
        write(grab.GetOutputPort(), current_png)
        raise AssertionError(
            "missing baseline image %s\ncurrent image written to %s\nto accept it: "
            "cp %s %s\n(or rerun with %s=1)" % (baseline_png, current_png, current_png,
                                                 baseline_png, UPDATE_BASELINES_ENV))

    reader = vtkPNGReader()
    reader.SetFileName(baseline_png)
    reader.Update()
    have = grab.GetOutput().GetDimensions()
    want = reader.GetOutput().GetDimensions()
    if have[:2] != want[:2]:
        write(grab.GetOutputPort(), current_png)
        raise AssertionError("image size %dx%d differs from baseline %s (%dx%d); current image "
                             "written to %s" % (have[0], have[1], baseline_png, want[0], want[1],
                                                current_png))

    diff = vtkImageDifference()
    diff.SetThreshold(int(pixel_threshold))
    diff.AllowShiftOn()
    diff.AveragingOn()
    diff.SetInputConnection(grab.GetOutputPort())
    diff.SetImageConnection(reader.GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError()
    if not (error <= threshold):
        write(grab.GetOutputPort(), current_png)
        amplified = vtkImageShiftScale()
        amplified.SetInputConnection(diff.GetOutputPort())
        amplified.SetShift(0)
        amplified.SetScale(10)
        amplified.SetOutputScalarTypeToUnsignedChar()
        amplified.ClampOverflowOn()
        diff_png = os.path.join(temp_dir, name + ".diff.png")
        write(amplified.GetOutputPort(), diff_png)
        raise AssertionError(
            "image differs from baseline %s: thresholded error %.6g > threshold %.6g\n"
            "current image: %s\ndifference (x10): %s\nto accept the current image: cp %s %s"
            % (baseline_png, error, threshold, current_png, diff_png, current_png, baseline_png))
    return error

