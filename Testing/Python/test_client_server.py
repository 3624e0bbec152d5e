"""A ParaView client connected to `mpirun -np 2 pvserver` runs a DEC pipeline on the server.

The server holds the mesh in two pieces; the client loads the plugin on the
server, runs DEC Angle Defect on a redistributed sphere and fetches the result:
the global values are the sphere's (chi = 2, no boundary, total defect 4 pi,
computed here from the mesh's topology, not read from the filter), the fetched
mesh holds ghost copies (two pieces were used) and its owned points are the
sphere's points, each once. Then DEC Poisson Solve runs on the server's pieces
(PETSc) and equals the client's own serial solve of the mesh it fetched.
"""

import os
import shutil
import socket
import subprocess
import sys
import textwrap
import time

import pytest

import dectest

MPIRUN = shutil.which("mpirun")
PVSERVER = shutil.which("pvserver")
PVPYTHON = shutil.which("pvpython")

CLIENT = textwrap.dedent("""
    import sys
    import numpy as np
    from paraview.simple import *
    from paraview import servermanager as sm
    from vtkmodules.util.numpy_support import vtk_to_numpy
    Connect("localhost", int(sys.argv[2]))
    assert sm.ActiveConnection.GetNumberOfDataPartitions() == 2
    LoadPlugin(sys.argv[1], remote=True, ns=globals())
    sphere = Sphere(ThetaResolution=32, PhiResolution=32)
    mesh = ExtractSurface(Input=RedistributeDataSet(Input=Clean(Input=Triangulate(Input=sphere))))
    defect = DECAngleDefect(Input=mesh)
    out = sm.Fetch(defect)
    fd = out.GetFieldData()
    ghosts = vtk_to_numpy(out.GetPointData().GetArray("vtkGhostType"))
    owned = vtk_to_numpy(out.GetPoints().GetData())[(ghosts & 1) == 0]
    print("RESULT", fd.GetArray("EulerCharacteristic").GetValue(0),
          fd.GetArray("BoundaryLoops").GetValue(0), repr(fd.GetArray("TotalAngleDefect").GetValue(0)),
          int((ghosts & 1).sum()), len(owned), len({tuple(p) for p in owned}))

    # A global solve on the two server ranks (PETSc), against the same solve run here,
    # serially (CHOLMOD), by the client's own vtkdec on the mesh the server solved.
    f = Calculator(Input=mesh, Function="coordsX*coordsY+coordsZ", ResultArrayName="f")
    poisson = DECPoissonSolve(Input=f, SelectInputArray=["POINTS", "f"])
    out = sm.Fetch(poisson)
    ghosts = vtk_to_numpy(out.GetPointData().GetArray("vtkGhostType"))
    keep = (ghosts & 1) == 0
    points = vtk_to_numpy(out.GetPoints().GetData())[keep]
    values = vtk_to_numpy(out.GetPointData().GetArray("Solution"))[keep]
    residual = out.GetFieldData().GetArray("DECSolverResidual")
    # The mesh the server solved, whole: its owned points and owned triangles, fetched.
    import vtkdec
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    all_points = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    cell_ghosts = vtk_to_numpy(out.GetCellData().GetArray("vtkGhostType"))
    polys = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    polys = polys[(cell_ghosts[:len(polys)] & 1) == 0]
    number = {tuple(p): i for i, p in enumerate(points.astype(np.float64))}
    triangles = np.array([[number[tuple(all_points[v])] for v in t] for t in polys], np.int64)
    whole = vtkPolyData()
    pts = vtkPoints(); pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, np.float64), deep=1))
    whole.SetPoints(pts)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64),
                                          deep=1),
                  numpy_to_vtkIdTypeArray(triangles.ravel(), deep=1))
    whole.SetPolys(cells)
    xyz = points.astype(np.float64)
    f_values = numpy_to_vtk(xyz[:, 0] * xyz[:, 1] + xyz[:, 2], deep=1)
    f_values.SetName("f")
    whole.GetPointData().AddArray(f_values)
    serial = vtkdec.vtkDECPoissonSolve(); serial.SetInputData(whole)
    serial.SetInputArrayToProcess(0, 0, 0, 0, "f"); serial.Update()
    ref = vtk_to_numpy(serial.GetOutput().GetPointData().GetArray("Solution"))
    print("SOLVE", len(points), len(triangles), len(ref),
          repr(float(np.abs(values - ref).max() / np.abs(ref).max())),
          repr(residual.GetValue(0)) if residual is not None else "none")
    Disconnect()
""")


def _free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@pytest.fixture
def server():
    dectest.require(MPIRUN and PVSERVER and PVPYTHON, "mpirun, pvserver or pvpython is missing")
    dectest.require_plugin()
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if k != "PV_PLUGIN_PATH"}
    process = subprocess.Popen(
        [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", "2", PVSERVER,
         "--server-port=%d" % port],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    # The server prints its URL when it accepts connections.
    deadline = time.time() + 120
    seen = []
    while time.time() < deadline:
        line = process.stdout.readline()
        seen.append(line)
        if "Accepting connection" in line or "Connection URL" in line:
            break
        if process.poll() is not None:
            break
    assert process.poll() is None, "pvserver did not start:\n" + "".join(seen)
    yield port
    process.terminate()
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()


def test_a_client_runs_a_dec_pipeline_on_two_server_ranks(server, tmp_path):
    script = tmp_path / "client.py"
    script.write_text(CLIENT)
    env = {k: v for k, v in os.environ.items() if k != "PV_PLUGIN_PATH"}
    done = subprocess.run([PVPYTHON, "--force-offscreen-rendering", str(script), dectest.PLUGIN,
                           str(server)], capture_output=True, text=True, timeout=300, env=env)
    lines = [line for line in done.stdout.splitlines() if line.startswith("RESULT")]
    assert done.returncode == 0 and lines, done.stdout[-3000:] + done.stderr[-3000:]
    chi, loops, total, ghost_points, owned, distinct = lines[0].split()[1:]
    # The sphere of 32 x 32: V = 32 * 30 + 2 points, a closed genus-0 surface.
    assert (int(chi), int(loops)) == (2, 0)
    assert abs(float(total) - 4 * 3.141592653589793) < 1e-9
    assert int(ghost_points) > 0  # two pieces met
    assert int(owned) == int(distinct) == 32 * 30 + 2
    # The distributed Poisson solve (it reports a residual; the serial one does not) equals
    # the client's serial solve on every owned point, to the solves' tolerance.
    solve = [line for line in done.stdout.splitlines() if line.startswith("SOLVE")]
    assert solve, done.stdout[-3000:] + done.stderr[-3000:]
    points, triangles, serial_points, difference, residual = solve[0].split()[1:]
    assert int(points) == int(serial_points) == 32 * 30 + 2
    assert int(triangles) == 2 * (32 * 30 + 2) - 4  # F = 2V - 4 on a closed genus-0 surface
    assert float(difference) < 1e-9
    assert residual != "none" and float(residual) <= 1e-12
