"""Progress through every long stage, and an abort that returns early (issue 9, item 4).

On a 327,680-triangle icosphere (level 7) each solver filter reports progress
at every stage (assembly, ordering, factorization, solves or steps), and an
abort requested from a progress observer once the solve has started (the way a
GUI's abort button reaches a filter: AbortExecute) makes Update return early,
with an empty result and the abort warning. The sparse Cholesky factorization
itself cannot be interrupted (one library call): the abort is honoured at the
next stage boundary.

No absolute time is asserted (that is the benchmark's business:
bench/progress.py prints the table); the test compares the aborted run with a
full run of the same filter on an identical mesh, so a slow machine slows both.
"""
import time

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

import dectest

LEVEL = 7  # 163,842 vertices, 327,680 triangles


def fresh_mesh():
    """A new mesh each time: no complex or factor cached from an earlier run."""
    pd = meshes.icosphere(LEVEL)
    z = numpy_to_vtk(vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    return pd


def make(name):
    f = dectest.solver_filter(name, fresh_mesh())
    # Build the complex first: the abort is for the solve, not for the mesh.
    vtkdec.vtkDECComplex.GetSharedComplex(f.GetInputDataObject(0, 0))
    return f


OUTPUT = {"vtkDECGeodesicDistance": "GeodesicDistance", "vtkDECHeatSolve": "Heat",
          "vtkDECPoissonSolve": "Solution", "vtkDECHodgeDecomposition": "Exact"}


def output_array(f, name):
    out = f.GetOutput()
    if name == "vtkDECHodgeDecomposition":
        return out.GetFieldData().GetArray(OUTPUT[name])
    return out.GetPointData().GetArray(f.GetOutputArrayName()
                                       if hasattr(f, "GetOutputArrayName") else OUTPUT[name])


@pytest.mark.parametrize("name", sorted(OUTPUT))
def test_progress_covers_the_stages_and_an_abort_returns_early(name):
    full = make(name)
    events = []
    full.AddObserver(vtkCommand.ProgressEvent,
                     lambda caller, event: events.append(caller.GetProgress()))
    start = time.perf_counter()
    _, errors, _ = dectest.run_filter(full)
    full_time = time.perf_counter() - start
    assert not errors, errors
    assert output_array(full, name) is not None
    inner = sorted({round(p, 3) for p in events if 0.0 < p < 1.0})
    # Assembly, ordering and factorization of each system, then the solves or steps.
    assert len(inner) >= 4, (name, events)
    assert np.all(np.diff(events) >= -1e-12), (name, events)  # never goes back

    aborting = make(name)
    asked = []

    def abort(caller, event):
        if caller.GetProgress() > 0.0 and not asked:
            asked.append(time.perf_counter())
            caller.SetAbortExecute(1)

    aborting.AddObserver(vtkCommand.ProgressEvent, abort)
    _, errors, warnings = dectest.run_filter(aborting)
    returned = time.perf_counter()
    assert asked, "no progress event to abort from"
    assert not errors, errors
    assert any("aborted" in w for w in warnings), warnings
    assert output_array(aborting, name) is None
    latency = returned - asked[0]
    # At most one factorization's worth of work after the request: well under a full run.
    assert latency < 0.6 * full_time, (name, latency, full_time)
