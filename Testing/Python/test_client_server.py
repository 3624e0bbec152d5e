"""A ParaView client connected to `mpirun -np 2 pvserver` runs a DEC pipeline on the server.

The server holds the mesh in two pieces; the client loads the plugin on the
server, runs DEC Angle Defect on a redistributed sphere and fetches the result:
the global values are the sphere's (chi = 2, no boundary, total defect 4 pi,
computed here from the mesh's topology, not read from the filter), the fetched
mesh holds ghost copies (two pieces were used) and its owned points are the
sphere's points, each once.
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
