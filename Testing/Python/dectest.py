"""Small helpers shared by the vtkDEC Python tests (no pytest fixtures here).

``run_filter(filter)`` updates a VTK algorithm and returns
``(output, errors, warnings)`` with every VTK error and warning message the
update produced, from the filter itself, its executive, or any other VTK
object (through the global vtkOutputWindow), so tests can assert that a
filter refuses bad input with a helpful message, or that good input is
processed silently.

``read_mesh(path)`` reads .vtp/.vtk/.obj/.ply/.stl/.off files (with the
project's OFF and PLY readers) into a
triangle-only vtkPolyData (polygons are fan-triangulated) for the shared
third-party meshes.

Prerequisites (the shared meshes, the ParaView plugin, pvpython) are checked
by ``require_shared_meshes()``, ``shared_mesh_path(name)``,
``require_plugin()`` and ``require_pvpython()``: locally a missing one skips
the test with a message; under CI (environment variable ``CI=true``) it fails
the test, so that a missing ../shared or a broken plugin build is not green.
"""

import contextlib
import os
import shutil

import numpy as np
import pytest

from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

__all__ = ["VTKMessages", "capture_vtk_messages", "run_filter", "read_mesh",
           "NEGATIVE_WEIGHTS", "unexpected_warnings", "IN_CI", "require",
           "require_shared_meshes", "shared_mesh_path", "require_plugin",
           "require_pvpython", "icosphere_laplacian_of_z", "SOURCE_DIR", "BUILD_DIR", "SHARED_MESHES", "PLUGIN"]

_HERE = os.path.dirname(os.path.abspath(__file__))
#: The repository root.
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.dirname(os.path.dirname(_HERE))
#: The CMake build directory the tests run against.
BUILD_DIR = os.environ.get("VTKDEC_BUILD_DIR") or os.path.join(SOURCE_DIR, "build")
#: The folder of third-party meshes (../shared/data/meshes by default).
SHARED_MESHES = os.path.abspath(os.environ.get("VTKDEC_SHARED_MESHES") or os.path.join(
    SOURCE_DIR, os.pardir, "shared", "data", "meshes"))
#: The built ParaView plugin.
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    BUILD_DIR, "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")

#: True under CI (``CI=true``), where a missing prerequisite fails instead of skipping.
IN_CI = os.environ.get("CI") == "true"


def require(condition, message):
    """Skip the calling test with ``message`` unless ``condition``; under CI fail it."""
    if condition:
        return
    if IN_CI:
        pytest.fail("CI=true and " + message + " (under CI a missing prerequisite is a "
                    "failure, not a skip)", pytrace=False)
    pytest.skip(message)


def require_shared_meshes():
    """The shared meshes folder; skips (fails under CI) when it is absent."""
    require(os.path.isdir(SHARED_MESHES), "shared meshes folder not found: %s "
            "(set VTKDEC_SHARED_MESHES)" % SHARED_MESHES)
    return SHARED_MESHES


def shared_mesh_path(name):
    """The path of the shared mesh ``name``; skips (fails under CI) when it is absent."""
    path = os.path.join(require_shared_meshes(), name)
    require(os.path.isfile(path), "shared mesh missing: %s" % path)
    return path


def require_plugin():
    """The built ParaView plugin; skips (fails under CI) when it is absent."""
    require(os.path.isfile(PLUGIN), "ParaView plugin not built: %s" % PLUGIN)
    return PLUGIN


def require_pvpython():
    """The pvpython executable; skips (fails under CI) when it is not on PATH."""
    pvpython = shutil.which("pvpython")
    require(pvpython is not None, "pvpython not found on PATH")
    return pvpython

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


def icosphere_laplacian_of_z(level, mass=None, formulation=None):
    """vtkDECLaplacian of u = z on ``meshes.icosphere(level)``: returns
    ``(points, Laplacian values, mixed mass diagonal)``."""
    import vtkdec
    from vtkdec import meshes
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    pd = meshes.icosphere(level)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    z = numpy_to_vtk(points[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(pd)
    lap.SetInputArrayToProcess(0, 0, 0, 0, "z")
    if mass is not None:
        lap.SetMass(mass)
    if formulation is not None:
        lap.SetFormulation(formulation)
    lap.Update()
    out = lap.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetArray("Laplacian"))
    mixed = vtkdec.operators(pd).mixed_mass.diagonal()
    return points, values, mixed


def _fan_triangles(polydata):
    """The polygons of ``polydata`` fan-triangulated from their first corner."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    polys = polydata.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    ids = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    triangles = []
    for start, stop in zip(offsets[:-1], offsets[1:]):
        for i in range(start + 1, stop - 1):
            triangles.append((ids[start], ids[i], ids[i + 1]))
    return np.array(triangles, dtype=np.int64).reshape(-1, 3)


def _read_off(path):
    """Points and fan-triangulated faces of an OFF file, read by vtkDECOFFReader."""
    import vtkdec
    from vtkmodules.util.numpy_support import vtk_to_numpy

    reader = vtkdec.vtkDECOFFReader()
    reader.SetFileName(path)
    output, errors, _ = run_filter(reader)
    if errors:
        raise ValueError("vtkDECOFFReader refused %s: %s" % (path, errors[0]))
    points = vtk_to_numpy(output.GetPoints().GetData()).astype(np.float64).reshape(-1, 3)
    return points, _fan_triangles(output)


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

    OFF goes through vtkDECOFFReader and OBJ through the ``v``/``f`` records
    (vertex ids kept as in the file, polygons fan-triangulated from their
    first corner, no welding of coincident points); PLY goes through
    vtkDECPLYReader, STL/VTP/VTK through VTK's readers, then vtkTriangleFilter."""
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
        from vtkdec import vtkDECPLYReader as Reader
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


SOLVER_FILTERS = ("vtkDECGeodesicDistance", "vtkDECHeatSolve", "vtkDECPoissonSolve",
                  "vtkDECHodgeDecomposition")


def solver_filter(name, pd):
    """One of SOLVER_FILTERS on ``pd``, a mesh with the point array "z": geodesic
    distance from point 0, heat and Poisson of z, the Hodge decomposition of d z."""
    import vtkdec
    if name == "vtkDECHodgeDecomposition":
        d = vtkdec.vtkDECExteriorDerivative()
        d.SetInputData(pd)
        d.SetInputArrayToProcess(0, 0, 0, 0, "z")
        d.Update()
        pd = d.GetOutput()
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    if name == "vtkDECGeodesicDistance":
        f.AddSourcePointId(0)
    elif name == "vtkDECHodgeDecomposition":
        f.SetInputArrayToProcess(0, 0, 0, 2, "ExteriorDerivative")
    else:
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")
    return f
