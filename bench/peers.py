#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""vtkDEC against peer libraries (libigl, potpourri3d, scikit-sparse, VTK).

One command (the peers go into a throwaway virtualenv, made on first use)::

    /usr/bin/python3 bench/peers.py [--build build] [--levels 7,8] [--repeat 3]
        [--jobs operators,heat,...] [--venv /tmp/vtkdec-bench-venv]
        [--output FILE]

It prints a Markdown table (job, triangles, vtkDEC min-median-max, peer,
peer min-median-max, ratio of the medians, resident growth of each side, the
target and a check of each side's result), then where vtkDEC's time goes,
stage by stage, in the median run of each job. bench/README.md describes the
protocol and the peers' settings.

Protocol. The mesh is ``vtkdec.meshes.icosphere(level)`` (level 7: 327,680
triangles, level 8: 1,310,720), written once per level by the vtkDEC build
into a ``.npz`` file (float64 V, int64 F, and vtkDEC's edge table for the
1-form of the Hodge job) that every measurement reads untimed. Every
measurement is a new process that loads the file (nothing is cached from an
earlier run: no complex, no factor), builds its native input untimed (a
vtkPolyData for vtkDEC and vtkCurvatures, numpy V, F for the others), then
times the job from that input to its result in memory (wall clock,
``time.perf_counter``). For each job the sides alternate: vtkDEC, then every
peer line, ``--repeat`` times.

Resident growth: once the input is built the process resets its peak
resident size (``echo 5 > /proc/self/clear_refs``) and reads VmRSS; the
growth is the largest VmHWM during the job minus that VmRSS: the memory the
job needed on top of the loaded mesh (median over the runs). vtkDEC's stages
come from a ``vtkCommand.ProgressEvent`` observer (time, progress and
``GetProgressText()``, when a filter sets one); the operators job is timed
from Python in two stages, the complex (``vtkDECComplex.GetSharedComplex``)
and the operators.

Processes. vtkDEC runs in ``/usr/bin/python3`` with ``--build``'s ``python``
directory on ``PYTHONPATH``; vtkCurvatures runs in the same interpreter
without vtkdec; libigl, potpourri3d and scikit-sparse run in the virtualenv
(``--venv``, made with ``/usr/bin/python3 -m venv`` and pip from PyPI when it
does not exist or lacks a package; scikit-sparse is pinned to 0.4.16, the
last release that builds against Debian 12's SuiteSparse 5.12, and needs
libsuitesparse-dev). The peers are benchmark-only.
"""

import argparse
import gc
import importlib
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

SYSTEM_PYTHON = "/usr/bin/python3"
DEFAULT_VENV = "/tmp/vtkdec-bench-venv"
PEER_PACKAGES = ["numpy", "scipy", "libigl", "potpourri3d", "scikit-sparse==0.4.16"]
PEER_DISTRIBUTIONS = ["numpy", "scipy", "libigl", "potpourri3d", "scikit-sparse"]
HEAT_TIME = 1e-3
OPERATORS_RSS_LIMIT_MB = 512.0  # the memory target for the complex + every operator

# Measurements: name -> (process kind, function). "vtkdec": system python with
# the build on the path; "vtk": system python without vtkdec; "venv": the peers.
MEASUREMENTS = {}
# What a worker of each kind imports before it builds its input, so that no
# clock runs over a first import.
WORKER_IMPORTS = {
    "vtkdec": ["numpy", "vtkdec", "vtkmodules.util.numpy_support"],
    "vtk": ["numpy", "vtkmodules.vtkFiltersGeneral", "vtkmodules.util.numpy_support"],
    "venv": ["numpy", "scipy.sparse", "igl", "potpourri3d", "sksparse.cholmod"],
}


def registrar(measurements):
    """A decorator @measurement(name, kind) that registers a function in `measurements`."""
    def measurement(name, kind):
        def register(fn):
            measurements[name] = (kind, fn)
            return fn
        return register
    return measurement


measurement = registrar(MEASUREMENTS)


# Table rows: (job, label, (vtkDEC measurement, result key),
# [(peer label, measurement, result key[, target of this peer alone])],
# target ratio or None for "ahead"). A peer's own target "informational" sets none.
ROWS = [
    ("operators", "complex + every operator (into scipy.sparse)",
     ("v_operators", "main"),
     [("libigl cotmatrix + massmatrix (VORONOI, the default)", "p_igl_operators", "main")],
     0.5),
    ("angle_defect", "angle defect (vtkDECAngleDefect)",
     ("v_angle_defect", "main"),
     [("vtkCurvatures Gaussian", "p_vtk_gauss", "main")], 0.5),
    ("curvature", "curvature (vtkDECCurvature: H, K, k1, k2 in one run)",
     ("v_curvature", "main"),
     [("vtkCurvatures Mean", "p_vtk_mean", "main"),
      # Informational: vtkCurvatures computes K alone here, vtkDECCurvature H, K, k1 and k2;
      # the Gaussian-curvature job is the angle defect row.
      ("vtkCurvatures Gaussian (K alone)", "p_vtk_gauss", "main", "informational"),
      ("vtkCurvatures Mean + Gaussian (two filters)", "p_vtk_both", "main")], 0.5),
    ("heat", "one heat step (backward Euler, t = 1e-3)",
     ("v_heat", "main"),
     [("libigl L, M + cholmod.cholesky (defaults)", "p_heat_default", "main"),
      ("libigl L, M + cholmod.cholesky (ordering_method amd)", "p_heat_amd", "main")], 0.5),
    ("geodesic", "geodesic distance, one source",
     ("v_geodesic", "main"),
     [("potpourri3d heat method (defaults: use_robust=True)", "p_geo_robust", "main"),
      ("potpourri3d heat method (use_robust=False)", "p_geo_plain", "main")], 0.2),
    ("geodesic", "geodesic distance, a further source (warm solver)",
     ("v_geodesic", "further"),
     [("potpourri3d compute_distance (defaults: use_robust=True)", "p_geo_robust", "further"),
      ("potpourri3d compute_distance (use_robust=False)", "p_geo_plain", "further")], 1.0),
    ("poisson", "Poisson, closed sphere",
     ("v_poisson", "main"),
     [("libigl L, M + cholmod.cholesky (defaults)", "p_poisson_default", "main"),
      ("libigl L, M + cholmod.cholesky (ordering_method amd)", "p_poisson_amd", "main")], None),
    ("hodge", "Hodge decomposition of a 1-form (DualType Circumcentric)",
     ("v_hodge", "main"),
     [("libigl *1, edge map + 2 cholmod.cholesky (defaults)", "p_hodge_default", "main"),
      ("libigl *1, edge map + 2 cholmod.cholesky (ordering_method amd)", "p_hodge_amd",
       "main")], None),
]
JOBS = list(dict.fromkeys(row[0] for row in ROWS))


# ---------------------------------------------------------------------------
# Time and memory, inside the worker processes.

def _status_kb(field):
    with open("/proc/self/status") as handle:
        for line in handle:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    return 0


def _reset_peak():
    """Reset VmHWM to the current VmRSS (Linux 4.0 and later)."""
    with open("/proc/self/clear_refs", "w") as handle:
        handle.write("5")


class Recorder:
    """Wall time and peak resident growth of a job, stage by stage."""

    def __init__(self):
        gc.collect()
        _reset_peak()
        self.base_kb = _status_kb("VmRSS")
        self.stages = []  # [label, seconds, peak kb during the stage]
        self.last = time.perf_counter()

    def mark(self, label):
        """The stage `label` ended now (it began at the previous mark)."""
        now = time.perf_counter()
        self.stages.append([label, now - self.last, _status_kb("VmHWM")])
        _reset_peak()
        self.last = time.perf_counter()

    def result(self, check, ok, **extra):
        out = {"time": sum(s[1] for s in self.stages),
               "rss_mb": (max(s[2] for s in self.stages) - self.base_kb) / 1024.0,
               "check": check, "ok": bool(ok),
               "stages": [[label, seconds, (kb - self.base_kb) / 1024.0]
                          for label, seconds, kb in self.stages]}
        out.update(extra)
        return out


def _run_filter(rec, filt):
    """filt.Update() timed; its stages are the intervals between progress events.

    An interval is labelled with the progress text when the filter set one,
    else with its progress range; intervals under 1 % of the run join the next.
    """
    from vtkmodules.vtkCommonCore import vtkCommand
    events = []  # (time, progress, text, peak kb since the previous event)

    def on_progress(obj, _event):
        events.append((time.perf_counter(), obj.GetProgress(), obj.GetProgressText() or "",
                       _status_kb("VmHWM")))
        _reset_peak()

    tag = filt.AddObserver(vtkCommand.ProgressEvent, on_progress)
    start = time.perf_counter()
    filt.Update()
    end = time.perf_counter()
    events.append((end, None, "", _status_kb("VmHWM")))
    filt.RemoveObserver(tag)
    _reset_peak()

    threshold = 0.01 * (end - start)
    stages = []  # [label, seconds, peak kb, progress from, progress to, short range]
    previous_time, previous_progress = start, None
    for when, progress, text, kb in events:
        ranged = previous_progress is not None and progress is not None and not text
        last = stages[-1] if stages else None
        if ranged and last is not None and last[5]:
            last[0] = "progress %.2f-%.2f" % (last[3], progress)
            last[1] += when - previous_time
            last[2] = max(last[2], kb)
            last[4] = progress
            last[5] = last[1] < threshold
        else:
            if previous_progress is None:
                label = "Update, before the first progress event"
            elif progress is None:
                label = "Update, after the last progress event"
            else:
                label = text or ("progress %.2f-%.2f" % (previous_progress, progress)
                                 if progress != previous_progress
                                 else "progress %.2f, again" % progress)
            seconds = when - previous_time
            stages.append([label, seconds, kb, previous_progress, progress,
                           ranged and seconds < threshold])
        previous_time, previous_progress = when, progress
    rec.stages.extend(stage[:3] for stage in stages)
    rec.last = time.perf_counter()


# ---------------------------------------------------------------------------
# Mesh file and inputs.

def make_mesh(level, path):
    """Write vtkdec.meshes.icosphere(level): float64 V, int64 F and vtkDEC's edges E."""
    import numpy as np
    import vtkdec
    from vtkdec import meshes
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    pd = meshes.icosphere(level)
    V, F = meshes.to_arrays(pd)
    edges = vtkIdTypeArray()
    vtkdec.vtkDECComplex.GetSharedComplex(pd).GetEdges(edges)
    E = numpy_support.vtk_to_numpy(edges).reshape(-1, 2)
    np.savez(path, V=np.ascontiguousarray(V, dtype=np.float64),
             F=np.ascontiguousarray(F, dtype=np.int64),
             E=np.ascontiguousarray(E, dtype=np.int64))


def load_mesh(path):
    import numpy as np
    with np.load(path) as data:
        return {key: np.ascontiguousarray(data[key]) for key in data.files}


def polydata(V, F, point_array=None):
    """A vtkPolyData of V, F built with VTK alone (the same for vtkDEC and vtkCurvatures)."""
    import numpy as np
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    points = vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(V, deep=1))
    offsets = numpy_support.numpy_to_vtkIdTypeArray(
        np.arange(0, 3 * len(F) + 1, 3, dtype=np.int64), deep=1)
    connectivity = numpy_support.numpy_to_vtkIdTypeArray(F.ravel(), deep=1)
    cells = vtkCellArray()
    cells.SetData(offsets, connectivity)
    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetPolys(cells)
    if point_array is not None:
        name, values = point_array
        array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        array.SetName(name)
        pd.GetPointData().AddArray(array)
    return pd


def _antipode(V, source):
    import numpy as np
    return int(np.argmin(V @ V[source]))


def _point_array(filt, name):
    from vtkmodules.util import numpy_support
    return numpy_support.vtk_to_numpy(filt.GetOutput().GetPointData().GetArray(name))


def _field_value(output, name):
    """The first value of a field data array, as a number or a string."""
    array = output.GetFieldData().GetAbstractArray(name)
    return array.GetValue(0) if array.IsA("vtkStringArray") else array.GetComponent(0, 0)


def _deviation(values):
    """Median and maximum of abs(abs(values) - 1): curvatures of the unit sphere are 1."""
    import numpy as np
    dev = np.abs(np.abs(values) - 1.0)
    return float(np.median(dev)), float(np.max(dev))


def _curvature_check(name, values):
    median, largest = _deviation(values)
    # Right on the unit sphere: 1 at most vertices, not far off at any.
    return "%s: median %.0e, max %.0e" % (name, median, largest), \
        median < 1e-2 and largest < 0.5


def _noise(a, b):
    """A small 1-form on the oriented edges a -> b, the same for any edge numbering."""
    import numpy as np
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    return 1e-3 * np.where(a < b, 1.0, -1.0) * np.sin(0.7 * lo + 1.3 * hi)


def _one_form(z, E):
    """omega = d z + noise on the edges E (E x 2)."""
    return z[E[:, 1]] - z[E[:, 0]] + _noise(E[:, 0], E[:, 1])


# ---------------------------------------------------------------------------
# vtkDEC (system python, the build on PYTHONPATH).

@measurement("v_operators", "vtkdec")
def v_operators(mesh):
    import numpy as np
    import vtkdec
    V, F = mesh["V"], mesh["F"]
    pd = polydata(V, F)
    rec = Recorder()
    complex_ = vtkdec.vtkDECComplex.GetSharedComplex(pd)
    rec.mark("complex (GetSharedComplex: topology)")
    ops = vtkdec.operators(pd)
    rec.mark("vtkdec.operators (geometry, stars, Laplacian, masses, to scipy.sparse)")
    z = V[:, 2]
    err = float(np.max(np.abs(ops.laplacian @ z / ops.mixed_mass.diagonal() + 2 * z)))
    closed = (ops.d1 @ ops.d0).count_nonzero() == 0
    return {"main": rec.result(
        "max abs(M⁻¹Lz+2z) %.1e%s" % (err, "" if closed else ", d1 d0 ≠ 0"),
        err < 1e-2 and closed and complex_ is not None)}


@measurement("v_angle_defect", "vtkdec")
def v_angle_defect(mesh):
    import numpy as np
    import vtkdec
    f = vtkdec.vtkDECAngleDefect()
    f.SetInputData(polydata(mesh["V"], mesh["F"]))
    rec = Recorder()
    _run_filter(rec, f)
    err = abs(float(np.sum(_point_array(f, "AngleDefect"))) - 4 * np.pi)
    text, ok = _curvature_check("K−1", _point_array(f, "GaussianCurvature"))
    return {"main": rec.result("ΣAngleDefect−4π %.0e, %s" % (err, text), err < 1e-8 and ok)}


@measurement("v_curvature", "vtkdec")
def v_curvature(mesh):
    import vtkdec
    f = vtkdec.vtkDECCurvature()
    f.SetInputData(polydata(mesh["V"], mesh["F"]))
    rec = Recorder()
    _run_filter(rec, f)
    h_text, h_ok = _curvature_check("H−1", _point_array(f, "MeanCurvature"))
    k_text, k_ok = _curvature_check("K−1", _point_array(f, "GaussianCurvature"))
    return {"main": rec.result("%s; %s" % (h_text, k_text), h_ok and k_ok)}


@measurement("v_heat", "vtkdec")
def v_heat(mesh):
    import numpy as np
    import vtkdec
    V = mesh["V"]
    z = V[:, 2].copy()
    f = vtkdec.vtkDECHeatSolve()  # defaults: BackwardEuler, Mass Mixed, Formulation Cotan
    f.SetInputData(polydata(V, mesh["F"], ("u", z)))
    f.SetInputArrayToProcess(0, 0, 0, 0, "u")
    f.SetTimeScaleToAbsolute()
    f.SetTime(HEAT_TIME)
    f.SetNumberOfSteps(1)
    rec = Recorder()
    _run_filter(rec, f)
    u = _point_array(f, f.GetOutputArrayName())
    err = float(np.max(np.abs(u - z / (1 + 2 * HEAT_TIME))))
    solver = _field_value(f.GetOutput(), "DECSolver")
    return {"main": rec.result("max abs(u−z/(1+2t)) %.1e (%s)" % (err, solver), err < 1e-4)}


@measurement("v_geodesic", "vtkdec")
def v_geodesic(mesh):
    import numpy as np
    import vtkdec
    V = mesh["V"]
    f = vtkdec.vtkDECGeodesicDistance()  # defaults: TimeFactor 1, IntrinsicDelaunay on
    f.SetInputData(polydata(V, mesh["F"]))
    f.AddSourcePointId(0)
    rec = Recorder()
    _run_filter(rec, f)
    a0 = float(_point_array(f, "GeodesicDistance")[_antipode(V, 0)])
    factorizations = f.GetNumberOfFactorizations()
    first = rec.result("antipode %.4f (π 3.1416)" % a0, abs(a0 - np.pi) < 0.05)
    f.ClearSourcePointIds()
    f.AddSourcePointId(1)
    rec = Recorder()
    _run_filter(rec, f)
    a1 = float(_point_array(f, "GeodesicDistance")[_antipode(V, 1)])
    new = f.GetNumberOfFactorizations() - factorizations
    further = rec.result("antipode %.4f, %d new factorizations" % (a1, new),
                         abs(a1 - np.pi) < 0.05 and new == 0)
    return {"main": first, "further": further}


@measurement("v_poisson", "vtkdec")
def v_poisson(mesh):
    import numpy as np
    import vtkdec
    V = mesh["V"]
    z = V[:, 2].copy()
    f = vtkdec.vtkDECPoissonSolve()  # defaults: Mass Mixed; closed, so no point is held
    f.SetInputData(polydata(V, mesh["F"], ("f", -2.0 * z)))
    f.SetInputArrayToProcess(0, 0, 0, 0, "f")
    rec = Recorder()
    _run_filter(rec, f)
    err = float(np.max(np.abs(_point_array(f, "Solution") - z)))
    return {"main": rec.result("max abs(u−z) %.1e" % err, err < 1e-2)}


@measurement("v_hodge", "vtkdec")
def v_hodge(mesh):
    import vtkdec
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import VTK_ID_TYPE
    V, E = mesh["V"], mesh["E"]
    pd = polydata(V, mesh["F"])
    # The 1-form as vtkdec.set_form stores it (set_form itself would build the complex).
    omega = numpy_support.numpy_to_vtk(_one_form(V[:, 2], E), deep=1)
    omega.SetName("omega")
    vtkdec.vtkDECComplex.MarkForm(omega, 1, False)
    edges = numpy_support.numpy_to_vtk(E, deep=1, array_type=VTK_ID_TYPE)
    edges.SetName(vtkdec.vtkDECComplex.EdgesArrayName())
    pd.GetFieldData().AddArray(omega)
    pd.GetFieldData().AddArray(edges)
    f = vtkdec.vtkDECHodgeDecomposition()
    f.SetInputData(pd)
    f.SetInputArrayToProcess(0, 0, 0, 2, "omega")
    f.SetDualTypeToCircumcentric()  # libigl's cotan *1: both sides solve the same systems
    rec = Recorder()
    _run_filter(rec, f)
    out = f.GetOutput()
    exact, coexact, harmonic = (_field_value(out, n) for n in ("ExactNorm", "CoexactNorm", "HarmonicNorm"))
    rel = harmonic / exact
    return {"main": rec.result("‖coexact‖/‖exact‖ %.1e, ‖h‖/‖exact‖ %.0e (*1 %s)"
                               % (coexact / exact, rel, _field_value(out, "HodgeStarDualType")),
                               rel < 1e-6)}


# ---------------------------------------------------------------------------
# vtkCurvatures (system python, VTK alone).

def _vtk_curvature(rec, pd, mean):
    from vtkmodules.vtkFiltersGeneral import vtkCurvatures
    f = vtkCurvatures()
    f.SetInputData(pd)
    if mean:
        f.SetCurvatureTypeToMean()
    else:
        f.SetCurvatureTypeToGaussian()
    f.Update()
    rec.mark("vtkCurvatures %s" % ("Mean" if mean else "Gaussian"))
    if mean:
        return _curvature_check("H−1", _point_array(f, "Mean_Curvature"))
    return _curvature_check("K−1", _point_array(f, "Gauss_Curvature"))


@measurement("p_vtk_gauss", "vtk")
def p_vtk_gauss(mesh):
    pd = polydata(mesh["V"], mesh["F"])
    rec = Recorder()
    return {"main": rec.result(*_vtk_curvature(rec, pd, mean=False))}


@measurement("p_vtk_mean", "vtk")
def p_vtk_mean(mesh):
    pd = polydata(mesh["V"], mesh["F"])
    rec = Recorder()
    return {"main": rec.result(*_vtk_curvature(rec, pd, mean=True))}


@measurement("p_vtk_both", "vtk")
def p_vtk_both(mesh):
    pd = polydata(mesh["V"], mesh["F"])
    rec = Recorder()
    h_text, h_ok = _vtk_curvature(rec, pd, mean=True)
    k_text, k_ok = _vtk_curvature(rec, pd, mean=False)
    return {"main": rec.result("%s; %s" % (h_text, k_text), h_ok and k_ok)}


# ---------------------------------------------------------------------------
# Peers in the virtualenv (libigl, potpourri3d, scikit-sparse).

@measurement("p_igl_operators", "venv")
def p_igl_operators(mesh):
    import igl
    import numpy as np
    V, F = mesh["V"], mesh["F"]
    rec = Recorder()
    L = igl.cotmatrix(V, F)
    rec.mark("igl.cotmatrix")
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    rec.mark("igl.massmatrix")
    err = float(np.max(np.abs(L @ V[:, 2] / M.diagonal() + 2 * V[:, 2])))
    return {"main": rec.result("max abs(M⁻¹Lz+2z) %.1e" % err, err < 1e-2)}


def _cholesky(A, ordering):
    from sksparse import cholmod
    if ordering == "default":
        return cholmod.cholesky(A)  # mode "auto", ordering_method "default"
    return cholmod.cholesky(A, ordering_method=ordering)


def _laplacian_and_mass(V, F):
    """libigl's cotan Laplacian L (negative semidefinite) and the diagonal of its Voronoi mass."""
    import igl
    return igl.cotmatrix(V, F), igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()


def _heat(mesh, ordering):
    import numpy as np
    import scipy.sparse as sp
    V, F = mesh["V"], mesh["F"]
    u0 = V[:, 2].copy()
    rec = Recorder()
    L, m = _laplacian_and_mass(V, F)
    A = (sp.diags(m) - HEAT_TIME * L).tocsc()
    rec.mark("L, M, M - t L")
    factor = _cholesky(A, ordering)
    rec.mark("cholmod.cholesky")
    u = factor(m * u0)
    rec.mark("solve")
    err = float(np.max(np.abs(u - u0 / (1 + 2 * HEAT_TIME))))
    return {"main": rec.result("max abs(u−z/(1+2t)) %.1e" % err, err < 1e-4)}


@measurement("p_heat_default", "venv")
def p_heat_default(mesh):
    return _heat(mesh, "default")


@measurement("p_heat_amd", "venv")
def p_heat_amd(mesh):
    return _heat(mesh, "amd")


def _geodesic(mesh, robust):
    import numpy as np
    import potpourri3d as pp3d
    V, F = mesh["V"], mesh["F"]
    rec = Recorder()
    solver = pp3d.MeshHeatMethodDistanceSolver(V, F, use_robust=robust)
    rec.mark("MeshHeatMethodDistanceSolver")
    d = solver.compute_distance(0)
    rec.mark("compute_distance")
    a0 = float(d[_antipode(V, 0)])
    first = rec.result("antipode %.4f (π 3.1416)" % a0, abs(a0 - np.pi) < 0.05)
    rec = Recorder()
    d = solver.compute_distance(1)
    rec.mark("compute_distance")
    a1 = float(d[_antipode(V, 1)])
    return {"main": first, "further": rec.result("antipode %.4f" % a1, abs(a1 - np.pi) < 0.05)}


@measurement("p_geo_robust", "venv")
def p_geo_robust(mesh):
    return _geodesic(mesh, True)


@measurement("p_geo_plain", "venv")
def p_geo_plain(mesh):
    return _geodesic(mesh, False)


def _poisson(mesh, ordering):
    """The system vtkDECPoissonSolve solves on a closed mesh, from libigl."""
    import numpy as np
    V, F = mesh["V"], mesh["F"]
    z = V[:, 2].copy()
    rec = Recorder()
    L, m = _laplacian_and_mass(V, F)
    f = -2.0 * z
    f -= np.dot(m, f) / m.sum()  # compatibility: M-weighted mean of f = 0
    K = (-L).tocsc()[1:, 1:]  # vertex 0 pinned to 0
    rec.mark("L, M, reduced K")
    factor = _cholesky(K, ordering)
    rec.mark("cholmod.cholesky")
    u = np.zeros(len(V))
    u[1:] = factor(-(m * f)[1:])
    u -= np.dot(m, u) / m.sum()  # gauge: M-weighted mean of u = 0
    rec.mark("solve")
    err = float(np.max(np.abs(u - z)))
    return {"main": rec.result("max abs(u−z) %.1e" % err, err < 1e-2)}


@measurement("p_poisson_default", "venv")
def p_poisson_default(mesh):
    return _poisson(mesh, "default")


@measurement("p_poisson_amd", "venv")
def p_poisson_amd(mesh):
    return _poisson(mesh, "amd")


def _hodge(mesh, ordering):
    """The two systems of vtkDECHodgeDecomposition (circumcentric *1), from libigl."""
    import igl
    import numpy as np
    import scipy.sparse as sp
    V, F = mesh["V"], mesh["F"]
    nv, nf = len(V), len(F)
    # The 1-form (untimed, as on the vtkDEC side): d z + noise on libigl's edges.
    omega = _one_form(V[:, 2], igl.unique_edge_map(F)[1])
    rec = Recorder()
    L = igl.cotmatrix(V, F)
    E, uE, EMAP = igl.unique_edge_map(F)[:3]  # E: F's directed edges, column by column
    ne = len(uE)
    d0 = sp.csr_matrix((np.r_[-np.ones(ne), np.ones(ne)],
                        (np.r_[np.arange(ne), np.arange(ne)], np.r_[uE[:, 0], uE[:, 1]])),
                       shape=(ne, nv))
    sign = np.where(E[:, 0] == uE[EMAP, 0], 1.0, -1.0)
    d1 = sp.csr_matrix((sign, (np.tile(np.arange(nf), 3), EMAP)), shape=(nf, ne))
    star1 = np.asarray(L[uE[:, 0], uE[:, 1]]).ravel()  # (cot a + cot b) / 2
    K = (-L).tocsc()[1:, 1:]  # d0^T *1 d0, vertex 0 pinned
    B = (d1 @ sp.diags(1.0 / star1) @ d1.T).tocsc()[1:, 1:]  # triangle 0 pinned
    rec.mark("L, edge map, d0, d1, *1, both systems")
    exact_factor = _cholesky(K, ordering)
    rec.mark("cholmod.cholesky (exact)")
    coexact_factor = _cholesky(B, ordering)
    rec.mark("cholmod.cholesky (co-exact)")
    area = igl.doublearea(V, F) / 2.0
    vertex_area = np.bincount(F.ravel(), np.repeat(area / 3.0, 3), minlength=nv)
    alpha = np.zeros(nv)
    alpha[1:] = exact_factor((d0.T @ (star1 * omega))[1:])
    alpha -= np.dot(vertex_area, alpha) / vertex_area.sum()
    gamma = np.zeros(nf)
    gamma[1:] = coexact_factor((d1 @ omega)[1:])
    gamma -= np.dot(area, gamma) / area.sum()
    exact = d0 @ alpha
    coexact = (d1.T @ gamma) / star1
    harmonic = omega - exact - coexact
    rec.mark("solves and parts")

    def norm(x):
        return float(np.sqrt(np.dot(x * star1, x)))
    rel = norm(harmonic) / norm(exact)
    return {"main": rec.result("‖coexact‖/‖exact‖ %.1e, ‖h‖/‖exact‖ %.0e"
                               % (norm(coexact) / norm(exact), rel), rel < 1e-6)}


@measurement("p_hodge_default", "venv")
def p_hodge_default(mesh):
    return _hodge(mesh, "default")


@measurement("p_hodge_amd", "venv")
def p_hodge_amd(mesh):
    return _hodge(mesh, "amd")


def peer_versions():
    from importlib import metadata
    return {name: metadata.version(name) for name in PEER_DISTRIBUTIONS}


def vtkdec_info():
    import vtkdec
    from vtkmodules.vtkCommonCore import vtkVersion
    return {"vtk": vtkVersion.GetVTKVersion(), "solver": vtkdec.vtkDECHeatSolve.GetSolverName()}


# ---------------------------------------------------------------------------
# The driver.

def _venv_python(venv):
    return os.path.join(venv, "bin", "python")


def _venv_ok(venv):
    python = _venv_python(venv)
    probe = "import numpy, scipy, igl, potpourri3d, sksparse.cholmod"
    return os.path.exists(python) and subprocess.run(
        [python, "-c", probe], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def ensure_venv(venv):
    """Make (or complete) the peers' virtualenv; return its python."""
    python = _venv_python(venv)
    if _venv_ok(venv):
        return python
    if not os.path.exists(python):
        print("peers: creating the virtualenv %s" % venv, file=sys.stderr, flush=True)
        if subprocess.run([SYSTEM_PYTHON, "-m", "venv", venv]).returncode != 0:
            shutil.rmtree(venv, ignore_errors=True)
            raise SystemExit("peers: %s -m venv failed; install python3-venv "
                             "(sudo apt-get install -y python3-venv) and rerun" % SYSTEM_PYTHON)
    if not os.path.isdir("/usr/include/suitesparse"):
        raise SystemExit("peers: scikit-sparse builds against SuiteSparse's headers: "
                         "sudo apt-get install -y libsuitesparse-dev")
    print("peers: pip install %s" % " ".join(PEER_PACKAGES), file=sys.stderr, flush=True)
    subprocess.check_call([python, "-m", "pip", "install", "--quiet", "--upgrade", "pip"])
    subprocess.check_call([python, "-m", "pip", "install", "--quiet"] + PEER_PACKAGES)
    if not _venv_ok(venv):
        raise SystemExit("peers: the virtualenv %s still cannot import the peers" % venv)
    return python


class Workers:
    """Runs a measurement (or a helper) of a script (this one by default) in its own process;
    `measurements` is that script's MEASUREMENTS."""

    def __init__(self, build, venv_python, script=None, measurements=None):
        self.script = os.path.abspath(script or __file__)
        self.measurements = MEASUREMENTS if measurements is None else measurements
        base = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        self.env = {"vtkdec": dict(base, PYTHONPATH=os.path.join(build, "python")),
                    "vtk": base, "venv": base}
        self.python = {"vtkdec": SYSTEM_PYTHON, "vtk": SYSTEM_PYTHON, "venv": venv_python}
        self.messages = {}  # stderr line -> names of the measurements that wrote it

    def run(self, kind, args, name=None):
        """The JSON the worker prints last, or {"failed": reason}."""
        cmd = [self.python[kind], self.script] + args
        proc = subprocess.run(cmd, env=self.env[kind], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
        for line in proc.stderr.splitlines():
            if line.strip():
                self.messages.setdefault(line.strip(), set()).add(name or args[0])
        if proc.returncode != 0:
            tail = proc.stderr.strip().splitlines()[-1:] or [""]
            print("peers: %s failed (exit %d) %s" % (" ".join(cmd), proc.returncode, tail[0]),
                  file=sys.stderr, flush=True)
            return {"failed": "exit %d" % proc.returncode}
        return json.loads(proc.stdout.strip().splitlines()[-1])

    def measure(self, name, mesh):
        return self.run(self.measurements[name][0], ["--worker", name, "--mesh", mesh], name)


def _fmt_s(seconds):
    if seconds < 0.01:
        return "%.2f ms" % (seconds * 1e3)
    if seconds < 1:
        return "%.0f ms" % (seconds * 1e3)
    if seconds < 10:
        return "%.2f s" % seconds
    return "%.1f s" % seconds


def _fmt_mb(mb):
    return "%.0f MB" % mb if abs(mb) >= 1 else "%.1f MB" % mb


def _spread(runs):
    times = [r["time"] for r in runs]
    return "%s – %s – %s" % (_fmt_s(min(times)), _fmt_s(statistics.median(times)),
                             _fmt_s(max(times)))


def _median_run(runs):
    return sorted(runs, key=lambda r: r["time"])[(len(runs) - 1) // 2]


def _runs(results, level, name, key):
    """The successful runs' results of one measurement and the number of failed runs."""
    runs = results[level].get(name, [])
    good = [r[key] for r in runs if "failed" not in r]
    return good, len(runs) - len(good)


def _check(runs, failed):
    if not runs:
        return "all %d runs failed ✗" % failed
    ok = all(r["ok"] for r in runs) and not failed
    extra = ", %d runs failed" % failed if failed else ""
    return "%s%s %s" % (_median_run(runs)["check"], extra, "✓" if ok else "✗")


def report(levels, rows, results):
    """Markdown text of the table and the stage lines."""
    lines = ["| job | triangles | vtkDEC min – median – max | peer | peer min – median – max "
             "| ratio of medians | RSS growth vtkDEC / peer | target | check vtkDEC | check peer |",
             "|---|---:|---:|---|---:|---:|---:|---|---|---|"]
    for level in levels:
        triangles = "{:,}".format(20 * 4 ** level)
        for job, label, (vname, vkey), peers, target in rows:
            vruns, vfailed = _runs(results, level, vname, vkey)
            for plabel, pname, pkey, *own in peers:
                goal_of_peer = own[0] if own else target
                pruns, pfailed = _runs(results, level, pname, pkey)
                if vruns and pruns:
                    ratio = statistics.median(r["time"] for r in vruns) / \
                        statistics.median(r["time"] for r in pruns)
                    if goal_of_peer == "informational":
                        goal = "informational"
                    elif goal_of_peer is None:
                        goal = "ahead " + ("✓" if ratio < 1 else "✗")
                    else:
                        goal = "≤ %g %s" % (goal_of_peer, "✓" if ratio <= goal_of_peer else "✗")
                    ratio = "%.2f" % ratio
                else:
                    ratio = goal = "–"
                vrss = _fmt_mb(statistics.median(r["rss_mb"] for r in vruns)) if vruns else "–"
                prss = _fmt_mb(statistics.median(r["rss_mb"] for r in pruns)) if pruns else "–"
                if job == "operators" and vruns:
                    within = statistics.median(r["rss_mb"] for r in vruns) \
                        <= OPERATORS_RSS_LIMIT_MB
                    goal += "; vtkDEC RSS ≤ %.0f MB %s" % (OPERATORS_RSS_LIMIT_MB,
                                                          "✓" if within else "✗")
                cells = [label, triangles, _spread(vruns) if vruns else "failed", plabel,
                         _spread(pruns) if pruns else "failed", ratio,
                         "%s / %s" % (vrss, prss), goal,
                         _check(vruns, vfailed), _check(pruns, pfailed)]
                lines.append("| %s |" % " | ".join(c.replace("|", "\\|") for c in cells))
    out = lines + ["", "Where vtkDEC's time goes (the median run of each job; peak RSS growth "
                   "over the loaded mesh during each stage); the peers' stages for comparison:",
                   ""]
    for level in levels:
        for job, label, (vname, vkey), peers, target in rows:
            vruns, _ = _runs(results, level, vname, vkey)
            if not vruns:
                continue
            run = _median_run(vruns)
            out.append("- %s, %s triangles, %s:" % (label, "{:,}".format(20 * 4 ** level),
                                                    _fmt_s(run["time"])))
            for stage, seconds, mb in run["stages"]:
                out.append("  - %s: %s (%.0f %%), peak +%s" % (
                    stage, _fmt_s(seconds), 100.0 * seconds / max(run["time"], 1e-12),
                    _fmt_mb(mb)))
            for plabel, pname, pkey, *_ in peers:
                pruns, _ = _runs(results, level, pname, pkey)
                if pruns and len(_median_run(pruns)["stages"]) > 1:
                    out.append("  - peer %s: %s" % (plabel, ", ".join(
                        "%s %s" % (s, _fmt_s(t)) for s, t, _ in _median_run(pruns)["stages"])))
    return "\n".join(out)


def _command_output(cmd):
    try:
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              text=True).stdout.strip()
    except OSError:
        return ""


def machine():
    """CPU model, cores, RAM, OS and the BLAS that CHOLMOD (both sides) links."""
    fields = dict(line.split(":", 1) for line in _command_output(["lscpu"]).splitlines()
                  if ":" in line)
    with open("/proc/meminfo") as handle:
        mem_gb = int(handle.readline().split()[1]) / 1024.0 ** 2
    try:
        with open("/etc/debian_version") as handle:
            debian = "Debian " + handle.read().strip()
    except OSError:
        debian = platform.platform()
    blas = "?"
    for line in _command_output(["update-alternatives", "--query",
                                 "libblas.so.3-x86_64-linux-gnu"]).splitlines():
        if line.startswith("Value:"):
            blas = line.split(":", 1)[1].strip()
    return "%s, %d cores, %.0f GB RAM, %s (Linux %s), BLAS %s" % (
        fields.get("Model name", "?").strip(), os.cpu_count() or 0, mem_gb, debian,
        platform.release(), blas)


def build_source(build):
    """The source directory of a build, its commit and whether it has uncommitted changes."""
    source = "?"
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as handle:
            for line in handle:
                if line.startswith("CMAKE_HOME_DIRECTORY:"):
                    source = line.split("=", 1)[1].strip()
    except OSError:
        return "?"
    commit = _command_output(["git", "-C", source, "rev-parse", "--short", "HEAD"]) or "?"
    dirty = _command_output(["git", "-C", source, "status", "--porcelain", "--untracked-files=no"])
    return "%s at %s%s" % (source, commit, " with uncommitted changes" if dirty else "")


def _build_stamp(build):
    """Modification times of the build's compiled modules (to notice a rebuild during the run)."""
    package = os.path.join(build, "python", "vtkdec")
    return {name: os.path.getmtime(os.path.join(package, name))
            for name in sorted(os.listdir(package)) if name.endswith(".so")}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), "build"),
        help="vtkDEC build directory (its python/ goes on PYTHONPATH; "
             "default: build/ of the repository)")
    parser.add_argument("--levels", default="7,8",
                        help="comma-separated icosphere levels (default 7,8)")
    parser.add_argument("--jobs", default=",".join(JOBS),
                        help="comma-separated jobs (default all: %s)" % ",".join(JOBS))
    parser.add_argument("--repeat", type=int, default=3,
                        help="cold runs per side and job, alternating (default 3)")
    parser.add_argument("--venv", default=DEFAULT_VENV,
                        help="the peers' virtualenv, made when missing (default %s)"
                             % DEFAULT_VENV)
    parser.add_argument("--output", help="also write the Markdown report to this file")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument("--mesh", help=argparse.SUPPRESS)
    parser.add_argument("--make-mesh", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--info", choices=["peers", "vtkdec"], help=argparse.SUPPRESS)
    args = parser.parse_args(argv)

    if args.make_mesh is not None:
        make_mesh(args.make_mesh, args.mesh)
        print("{}")
        return 0
    if args.info is not None:
        print(json.dumps(peer_versions() if args.info == "peers" else vtkdec_info()))
        return 0
    if args.worker is not None:
        kind, fn = MEASUREMENTS[args.worker]
        for module in WORKER_IMPORTS[kind]:
            importlib.import_module(module)
        print(json.dumps(fn(load_mesh(args.mesh))))
        return 0

    started = time.perf_counter()
    levels = [int(x) for x in args.levels.split(",") if x.strip()]
    jobs = [x.strip() for x in args.jobs.split(",") if x.strip()]
    unknown = [j for j in jobs if j not in JOBS]
    if unknown:
        parser.error("unknown job(s) %s; choose from %s" % (", ".join(unknown), ", ".join(JOBS)))
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    build = os.path.abspath(args.build)
    if not os.path.isdir(os.path.join(build, "python", "vtkdec")):
        parser.error("no vtkdec package under %s/python (build it with scripts/build.sh)" % build)
    rows = [r for r in ROWS if r[0] in jobs]
    needed = list(dict.fromkeys(n for r in rows for n in [r[2][0]] + [p[1] for p in r[3]]))
    venv_python = None
    if any(MEASUREMENTS[n][0] == "venv" for n in needed):
        venv_python = ensure_venv(os.path.abspath(args.venv))
    workers = Workers(build, venv_python)
    versions = workers.run("venv", ["--info", "peers"]) if venv_python else {}
    info = workers.run("vtkdec", ["--info", "vtkdec"])
    if "failed" in info:
        raise SystemExit("peers: the vtkdec package of %s does not load" % build)
    stamp = _build_stamp(build)

    mesh_dir = tempfile.mkdtemp(prefix="vtkdec-peers-")
    results = {}
    try:
        for level in levels:
            mesh = os.path.join(mesh_dir, "icosphere%d.npz" % level)
            if "failed" in workers.run("vtkdec", ["--make-mesh", str(level), "--mesh", mesh]):
                raise SystemExit("peers: could not write the level %d mesh" % level)
            results[level] = {}
            for row in rows:
                group = [n for n in [row[2][0]] + [p[1] for p in row[3]]
                         if n not in results[level]]
                for run in range(args.repeat):
                    for name in group:
                        print("peers: level %d, %s, run %d/%d" % (level, name, run + 1,
                                                                  args.repeat),
                              file=sys.stderr, flush=True)
                        results[level].setdefault(name, []).append(workers.measure(name, mesh))
            os.remove(mesh)
    finally:
        shutil.rmtree(mesh_dir, ignore_errors=True)

    head = [
        "vtkDEC against peers on %s." % machine(),
        "vtkDEC build %s (source %s; solver %s); VTK %s; SuiteSparse (Debian libcholmod3) %s; "
        "peers: %s." % (build, build_source(build), info["solver"], info["vtk"],
                        _command_output(["dpkg-query", "-W", "-f", "${Version}", "libcholmod3"]),
                        ", ".join("%s %s" % kv for kv in versions.items()) or "none needed"),
        "Cold runs (a new process and nothing cached each), %d per side, alternating; "
        "min – median – max wall time; ratio = vtkDEC median / peer median (below 1: "
        "vtkDEC is faster); RSS growth: median peak resident growth over the loaded mesh."
        % args.repeat,
        "",
    ]
    tail = []
    if _build_stamp(build) != stamp:
        tail.append("**The build's compiled modules changed during the run: the vtkDEC "
                    "figures may mix two builds.**")
    if workers.messages:
        tail.append("Messages the workers wrote to stderr:")
        tail.append("")
        tail += ["- %s (%s)" % (line, ", ".join(sorted(names)))
                 for line, names in workers.messages.items()]
    tail.append("")
    tail.append("Whole run: %s." % _fmt_s(time.perf_counter() - started))
    text = "\n".join(head) + "\n" + report(levels, rows, results) + "\n\n" + "\n".join(tail) + "\n"
    print(text)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
