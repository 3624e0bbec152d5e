"""Small helpers shared by the vtkDEC Python tests (no pytest fixtures here).

``run_filter(filter)`` updates a VTK algorithm and returns
``(output, errors, warnings)`` with every VTK error and warning message the
update produced, from the filter itself, its executive, or any other VTK
object (through the global vtkOutputWindow), so tests can assert that a
filter refuses bad input with a helpful message, or that good input is
processed silently.

``read_mesh(path)`` reads .vtp/.vtk/.obj/.ply/.stl/.off files into a
triangle-only vtkPolyData (polygons are fan-triangulated) for the shared
third-party meshes.
"""

import contextlib
import os

import numpy as np

from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

__all__ = ["VTKMessages", "capture_vtk_messages", "run_filter", "read_mesh",
           "NEGATIVE_WEIGHTS", "unexpected_warnings"]

#: Text of the warning every filter that runs the plain cotan operator gives on a
#: mesh with negative cotan weights (vtkDECFilterUtilities::WarnNegativeWeights).
NEGATIVE_WEIGHTS = "have a negative cotan weight"


def unexpected_warnings(warnings):
    """The warnings other than the negative-cotan-weight one, which is true on
    every mesh with obtuse triangles (tests that check it do so explicitly)."""
    return [w for w in warnings if NEGATIVE_WEIGHTS not in w]


class VTKMessages:
    """Collects the text of VTK ErrorEvent and WarningEvent messages."""

    def __init__(self):
        self.errors = []
        self.warnings = []

    def __call__(self, caller, event, data):
        text = data if isinstance(data, str) else str(data)
        if event == "ErrorEvent":
            self.errors.append(text)
        elif event == "WarningEvent":
            self.warnings.append(text)

    # VTK passes the message (char*) as call data when this attribute is set.
    CallDataType = "string0"


@contextlib.contextmanager
def capture_vtk_messages(*objects):
    """Context manager yielding a :class:`VTKMessages` that records, while
    active, the errors and warnings of ``objects`` (and their executives when
    they are algorithms) and of every other VTK object via the output window.
    Observed messages are not printed."""
    messages = VTKMessages()
    observed = []
    targets = [vtkOutputWindow.GetInstance()]
    for obj in objects:
        targets.append(obj)
        executive = getattr(obj, "GetExecutive", None)
        if executive is not None and executive() is not None:
            targets.append(executive())
    for target in targets:
        for event in (vtkCommand.ErrorEvent, vtkCommand.WarningEvent):
            observed.append((target, target.AddObserver(event, messages)))
    try:
        yield messages
    finally:
        for target, tag in observed:
            target.RemoveObserver(tag)


def run_filter(algorithm, port=0):
    """Update ``algorithm`` and return ``(output, errors, warnings)``.

    ``output`` is ``GetOutputDataObject(port)`` after the update (a refused
    input usually gives an empty output); ``errors`` and ``warnings`` are lists
    of VTK message strings."""
    with capture_vtk_messages(algorithm) as messages:
        algorithm.Update()
    return algorithm.GetOutputDataObject(port), messages.errors, messages.warnings


def _read_off(path):
    """Points and fan-triangulated faces of an OFF file (per-face colours ignored)."""
    with open(path, "r", encoding="utf-8", errors="replace") as handle:
        lines = [line.split("#", 1)[0].split() for line in handle]
    lines = [fields for fields in lines if fields]
    first = lines.pop(0)
    if first[0].upper().endswith("OFF"):
        first = first[1:] or lines.pop(0)  # counts may follow the keyword
    n_points, n_faces = int(first[0]), int(first[1])
    points = np.array([fields[:3] for fields in lines[:n_points]], dtype=np.float64)
    triangles = []
    for fields in lines[n_points:n_points + n_faces]:
        k = int(fields[0])
        ids = [int(t) for t in fields[1:1 + k]]
        for i in range(1, k - 1):
            triangles.append((ids[0], ids[i], ids[i + 1]))
    return points, np.array(triangles, dtype=np.int64).reshape(-1, 3)


def _read_obj(path):
    """Points and fan-triangulated faces of an OBJ file, welded by vertex index.

    vtkOBJReader splits vertices per texture/normal index (one point per face
    corner on meshes with ``vt``), which would disconnect the surface; this
    reads only ``v`` and ``f`` records."""
    points = []
    triangles = []
    with open(path, "r", encoding="utf-8", errors="replace") as handle:
        for line in handle:
            if line.startswith("v "):
                points.append(line.split()[1:4])
            elif line.startswith("f "):
                ids = []
                for corner in line.split()[1:]:
                    index = int(corner.split("/", 1)[0])
                    ids.append(index - 1 if index > 0 else len(points) + index)
                for i in range(1, len(ids) - 1):
                    triangles.append((ids[0], ids[i], ids[i + 1]))
    return (np.array(points, dtype=np.float64).reshape(-1, 3),
            np.array(triangles, dtype=np.int64).reshape(-1, 3))


def read_mesh(path):
    """Read a surface mesh into a triangle-only vtkPolyData with double points.

    OFF and OBJ are parsed here (vertex ids kept as in the file, polygons
    fan-triangulated from their first corner, no welding of coincident
    points); other formats go through the VTK reader and vtkTriangleFilter."""
    from vtkdec import meshes

    ext = os.path.splitext(path)[1].lower()
    if ext == ".off":
        points, triangles = _read_off(path)
        return meshes.from_arrays(points, triangles)
    if ext == ".obj":
        points, triangles = _read_obj(path)
        return meshes.from_arrays(points, triangles)
    if ext == ".stl":
        from vtkmodules.vtkIOGeometry import vtkSTLReader as Reader
    elif ext == ".ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader as Reader
    else:
        raise ValueError("unsupported mesh format: %s" % path)
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter

    reader = Reader()
    reader.SetFileName(path)
    triangulate = vtkTriangleFilter()
    triangulate.SetInputConnection(reader.GetOutputPort())
    triangulate.PassVertsOff()
    triangulate.PassLinesOff()
    triangulate.Update()
    points, triangles = meshes.to_arrays(triangulate.GetOutput())
    return meshes.from_arrays(points, triangles)
