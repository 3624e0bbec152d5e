# SPDX-License-Identifier: BSD-3-Clause
"""One run of bench/scaling.py: DEC filters on a sphere split over the ranks.

Started as ``mpirun -np R pvbatch --symmetric scaling_run.py RESOLUTION FILTERS``:
every rank makes its own piece of a vtkSphereSource (RESOLUTION x RESOLUTION,
about 2 RESOLUTION^2 triangles, split by the source itself: each piece has its
own copy of the seam points, which the filters weld by global ids) and runs each
filter of the comma-separated FILTERS on it, a new filter each time (cold: the
piece, its ghosts and its complex are made again). Rank 0 prints one line per
filter: the wall time (barrier to barrier, so the slowest rank's), each rank's
peak resident memory so far (run one filter per launch for its own peak, as
bench/scaling.py does), each rank's owned and ghost triangles, and what solved
(field data DECSolver, DECSolverIterations).
"""

import json
import resource
import sys
import time

import vtkdec
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkParallelCore import vtkMultiProcessController

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
resolution = int(sys.argv[1])
filters = sys.argv[2].split(",")

SETUP = {
    "vtkDECHeatSolve": lambda f: f.SetInputArrayToProcess(0, 0, 0, 0, "f"),
    "vtkDECPoissonSolve": lambda f: f.SetInputArrayToProcess(0, 0, 0, 0, "f"),
    "vtkDECLaplacian": lambda f: f.SetInputArrayToProcess(0, 0, 0, 0, "f"),
    "vtkDECGeodesicDistance": lambda f: f.SetInputArrayToProcess(0, 0, 0, 0, "src"),
}


def source():
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(resolution)
    sphere.SetPhiResolution(resolution)
    from vtkmodules.vtkFiltersCore import vtkArrayCalculator
    f = vtkArrayCalculator()
    f.SetInputConnection(sphere.GetOutputPort())
    f.AddCoordinateScalarVariable("x", 0)
    f.AddCoordinateScalarVariable("y", 1)
    f.AddCoordinateScalarVariable("z", 2)
    f.SetFunction("x*y+z")
    f.SetResultArrayName("f")
    src = vtkArrayCalculator()
    src.SetInputConnection(f.GetOutputPort())
    src.AddCoordinateScalarVariable("z", 2)
    src.SetFunction("z > 0.4999")  # the north pole: one source point
    src.SetResultArrayName("src")
    return src


rows = []
for name in filters:
    upstream = source()
    upstream.UpdatePiece(rank, ranks, 0)
    filt = getattr(vtkdec, name)()
    SETUP.get(name, lambda f: None)(filt)
    filt.SetInputConnection(upstream.GetOutputPort())
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    controller.Barrier()
    start = time.perf_counter()
    filt.UpdatePiece(rank, ranks, 0)
    controller.Barrier()
    seconds = time.perf_counter() - start
    out = filt.GetOutput()
    ghosts = out.GetCellData().GetArray("vtkGhostType")
    ghost_cells = int((vtk_to_numpy(ghosts) & 1).sum()) if ghosts is not None else 0
    owned = out.GetNumberOfPolys() - ghost_cells
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # MB
    local = [peak, float(owned), float(ghost_cells)]
    gathered = [0.0] * (3 * ranks)
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    send, receive = vtkDoubleArray(), vtkDoubleArray()
    for v in local:
        send.InsertNextValue(v)
    controller.AllGather(send, receive)
    values = [receive.GetValue(i) for i in range(receive.GetNumberOfTuples())]
    fd = out.GetFieldData()
    solver = fd.GetAbstractArray("DECSolver")
    iterations = fd.GetArray("DECSolverIterations")
    rows.append({"filter": name, "seconds": seconds,
                 "peak_mb": values[0::3], "owned": values[1::3], "ghost_cells": values[2::3],
                 "solver": solver.GetValue(0) if solver is not None else "",
                 "iterations": int(iterations.GetValue(0)) if iterations is not None else 0})
    del filt, upstream
if rank == 0:
    print("SCALING " + json.dumps({"ranks": ranks, "resolution": resolution, "rows": rows}))
