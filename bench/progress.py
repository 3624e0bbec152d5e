#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Progress and abort latency of the solver filters, as a table.

For each solver filter on a fresh icosphere (no complex or factor cached): the
time of a full run, its number of progress events, the longest wait between
two of them (what a user watches the progress bar not move for), and the time
an abort takes to return when requested from a progress observer once the
solve has started. Usage::

    PYTHONPATH=build/python python3 bench/progress.py [--levels 7 8]
"""
import argparse
import time

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

FILTERS = ("vtkDECHeatSolve", "vtkDECPoissonSolve", "vtkDECGeodesicDistance",
           "vtkDECHodgeDecomposition")


def make(name, level):
    pd = meshes.icosphere(level)
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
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
    vtkdec.vtkDECComplex.GetSharedComplex(pd)  # the mesh is not what is measured
    return f


def full_run(name, level):
    f = make(name, level)
    times = []
    f.AddObserver(vtkCommand.ProgressEvent, lambda c, e: times.append(time.perf_counter()))
    start = time.perf_counter()
    f.Update()
    end = time.perf_counter()
    marks = [start] + times + [end]
    return end - start, len(times), max(b - a for a, b in zip(marks, marks[1:]))


def aborted_run(name, level):
    f = make(name, level)
    asked = []

    def abort(caller, event):
        if caller.GetProgress() > 0.0 and not asked:
            asked.append(time.perf_counter())
            caller.SetAbortExecute(1)

    f.AddObserver(vtkCommand.ProgressEvent, abort)
    from vtkmodules.vtkCommonCore import vtkObject
    vtkObject.GlobalWarningDisplayOff()
    f.Update()
    vtkObject.GlobalWarningDisplayOn()
    return time.perf_counter() - asked[0] if asked else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[7])
    args = parser.parse_args()
    print("| filter | triangles | full run | progress events | longest wait | abort returns in |")
    print("|---|---:|---:|---:|---:|---:|")
    for level in args.levels:
        for name in FILTERS:
            total, count, gap = full_run(name, level)
            latency = aborted_run(name, level)
            print("| %s | %s | %.2f s | %d | %.2f s | %.2f s |"
                  % (name, format(20 * 4 ** level, ","), total, count, gap, latency))


if __name__ == "__main__":
    main()
