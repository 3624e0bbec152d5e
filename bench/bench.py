#!/usr/bin/env python3
"""Benchmark of vtkDEC on icospheres.

Run with the system interpreter and the built package on the path::

    PYTHONPATH=build/python /usr/bin/python3 bench/bench.py [--levels 5,7,8]
        [--repeat 3] [--output bench/RESULTS.md]

Each icosphere level runs in its own subprocess, so the peak resident set
size (``resource.getrusage(...).ru_maxrss``) measures that size alone; C++
allocations are invisible to tracemalloc. Level L has 20 * 4**L triangles
(level 5: 20,480; 7: 327,680; 8: 1,310,720).

Timed stages (wall clock, median of ``--repeat`` runs; a stage whose first
run takes longer than ``--slow`` seconds is run once):

* mesh: ``vtkdec.meshes.icosphere(level)`` (not part of vtkDEC proper).
* Build: ``vtkDECComplex.Build`` on a new complex (topology: edges, incidence).
* C++ operators: ``Build`` plus ``GetOperator`` for D0, D1, Star0, Star1,
  Star2, Laplacian and MixedMass (circumcentric dual) into VTK arrays; this
  includes the lazily computed geometry (lengths, areas, cotangents).
* vtkdec.operators: the same through the Python layer, returning
  scipy.sparse CSR matrices (all eight operators, conversion included).
* Laplacian filter cold: ``vtkDECLaplacian`` on u = z right after
  ``vtkDECComplex.ClearCache()`` (builds the shared complex); warm: again
  with the complex cached (``Modified()`` forces re-execution).
* Heat solve: ``vtkDECHeatSolve``, 10 backward-Euler steps of u = z with the
  complex cached: a new filter (includes its one sparse Cholesky
  factorization), and the same filter re-executed (reuses the factor).
* Mesh preparation and analysis: ``vtkDECAngleDefect``, ``vtkDECDualMesh``,
  ``vtkDECPrepareMesh`` (on the clean icosphere, and on the same surface as an
  unwelded soup of 3F points that it welds back), ``vtkDECTopology`` (cold:
  includes building the complex) and ``vtkDECEdgeMesh`` with dual edges.
* Solvers: ``vtkDECGeodesicDistance`` (heat method; the first source pays
  for the factorizations, a second source reuses them), ``vtkDECPoissonSolve``
  on the closed sphere (factor + solve, then a new right-hand side), and
  ``vtkDECHodgeDecomposition`` of a 1-form (two factorizations), each run once.

The peak RSS rows are the process's maximum resident set size after the
mesh was generated and at the end, and the growth between the two (what
vtkDEC itself needed at its peak on top of the mesh and the interpreter).
"""

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time

STAGES = [
    ("mesh", "icosphere generation (numpy, 1 run)"),
    ("build", "vtkDECComplex.Build"),
    ("cpp_ops", "Build + 7 x GetOperator (C++)"),
    ("py_ops", "vtkdec.operators (scipy CSR)"),
    ("lap_cold", "vtkDECLaplacian, cold cache"),
    ("lap_warm", "vtkDECLaplacian, warm cache"),
    ("heat", "vtkDECHeatSolve, 10 steps, new filter (factorizes)"),
    ("heat_warm", "vtkDECHeatSolve, 10 steps, re-run (cached factor)"),
    ("angle_defect", "vtkDECAngleDefect (warm complex)"),
    ("dual_mesh", "vtkDECDualMesh, circumcentric (warm complex)"),
    ("prepare", "vtkDECPrepareMesh, clean mesh (all steps on)"),
    ("prepare_soup", "vtkDECPrepareMesh, unwelded soup (3F points)"),
    ("topology", "vtkDECTopology, cold complex"),
    ("edge_mesh", "vtkDECEdgeMesh, with dual edges (warm complex)"),
    ("geodesic", "vtkDECGeodesicDistance, first source (factorizes)"),
    ("geodesic_again", "vtkDECGeodesicDistance, a new source (cached factors)"),
    ("poisson", "vtkDECPoissonSolve, closed sphere (factorizes)"),
    ("poisson_again", "vtkDECPoissonSolve, a new right-hand side"),
    ("hodge", "vtkDECHodgeDecomposition of d z + noise (2 factorizations)"),
]


def _maxrss_mb():
    # Linux reports kilobytes.
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _timed(fn, repeat, slow, setup=None):
    """Median wall time of fn() over up to `repeat` runs (1 run if slow)."""
    times = []
    for _ in range(max(1, repeat)):
        if setup is not None:
            setup()
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
        if times[0] > slow:
            break
    return statistics.median(times), len(times)


def worker(level, repeat, slow):
    """Run every stage for one icosphere level; return a dict of results."""
    import numpy as np
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray

    import vtkdec
    from vtkdec import meshes, vtkDECComplex, vtkDECLaplacian

    from vtkmodules.vtkCommonCore import vtkObject
    vtkObject.GlobalWarningDisplayOff()  # PrepareMesh reports what it welded
    result = {"level": level, "rss_start": _maxrss_mb()}
    holder = {}

    def make_mesh():
        holder["pd"] = meshes.icosphere(level)

    result["mesh"], result["mesh_runs"] = _timed(make_mesh, 1, slow)
    pd = holder["pd"]
    result["triangles"] = pd.GetNumberOfPolys()
    result["vertices"] = pd.GetNumberOfPoints()
    z = numpy_support.vtk_to_numpy(pd.GetPoints().GetData())[:, 2].copy()
    u = numpy_support.numpy_to_vtk(z, deep=1)
    u.SetName("u")
    pd.GetPointData().AddArray(u)
    pd.GetPointData().SetActiveScalars("u")
    result["rss_mesh"] = _maxrss_mb()

    def build():
        c = vtkDECComplex()
        if not c.Build(pd):
            raise RuntimeError(c.GetErrorMessage())
        holder["edges"] = c.GetNumberOfEdges()

    result["build"], result["build_runs"] = _timed(build, repeat, slow)
    result["edges"] = holder["edges"]

    ops = [vtkDECComplex.D0, vtkDECComplex.D1, vtkDECComplex.Star0,
           vtkDECComplex.Star1, vtkDECComplex.Star2, vtkDECComplex.Laplacian,
           vtkDECComplex.MixedMass]

    def cpp_ops():
        c = vtkDECComplex()
        if not c.Build(pd):
            raise RuntimeError(c.GetErrorMessage())
        for op in ops:
            rows, cols, vals = vtkIdTypeArray(), vtkIdTypeArray(), vtkDoubleArray()
            if not c.GetOperator(op, vtkDECComplex.Circumcentric, rows, cols, vals):
                raise RuntimeError("GetOperator(%d) failed" % op)

    result["cpp_ops"], result["cpp_ops_runs"] = _timed(cpp_ops, repeat, slow)

    def py_ops():
        holder["ops"] = vtkdec.operators(pd)

    result["py_ops"], result["py_ops_runs"] = _timed(py_ops, repeat, slow)
    result["laplacian_nnz"] = int(holder.pop("ops").laplacian.nnz)

    lap = vtkDECLaplacian()
    lap.SetInputData(pd)
    lap.SetInputArrayToProcess(0, 0, 0, 0, "u")

    def run_lap():
        lap.Modified()
        lap.Update()

    result["lap_cold"], result["lap_cold_runs"] = _timed(
        run_lap, repeat, slow, setup=vtkDECComplex.ClearCache)
    result["lap_warm"], result["lap_warm_runs"] = _timed(run_lap, repeat, slow)
    out = lap.GetOutput().GetPointData().GetArray("Laplacian")
    if out is not None:
        # Pointwise Laplacian of z on the unit sphere is -2 z.
        values = numpy_support.vtk_to_numpy(out)
        result["lap_error"] = float(np.max(np.abs(values + 2.0 * z)))
    lap = None

    try:
        from vtkdec import vtkDECHeatSolve
        heat = vtkDECHeatSolve()
        available = hasattr(heat, "SetNumberOfSteps")
    except ImportError:
        available = False
    if available:
        def new_heat():
            h = vtkDECHeatSolve()
            if hasattr(h, "SetTimeScaleToAbsolute"):
                h.SetTimeScaleToAbsolute()  # the same t as before and as the peers
            h.SetInputData(pd)
            h.SetInputArrayToProcess(0, 0, 0, 0, "u")
            h.SetNumberOfSteps(10)
            holder["heat"] = h

        def run_heat():
            holder["heat"].Modified()
            holder["heat"].Update()

        # A new filter factorizes; re-executing the same filter reuses its factor.
        result["heat"], result["heat_runs"] = _timed(run_heat, repeat, slow, setup=new_heat)
        result["heat_warm"], result["heat_warm_runs"] = _timed(run_heat, repeat, slow)
        heat = holder.pop("heat")
        result["factorizations"] = heat.GetNumberOfFactorizations()
        solver = heat.GetOutput().GetFieldData().GetAbstractArray("DECSolver")
        if solver is not None and solver.GetNumberOfTuples() > 0:
            result["solver"] = solver.GetValue(0)
    else:
        result["heat"] = None
        result["heat_warm"] = None

    def filter_stage(key, name, configure=None, source=None, cold=False):
        """Time one more filter on the mesh (or on `source`), if it exists."""
        cls = getattr(vtkdec, name, None)
        if cls is None:
            result[key] = None
            return
        f = cls()
        f.SetInputData(source if source is not None else pd)
        if configure is not None:
            configure(f)

        def run():
            f.Modified()
            f.Update()

        result[key], result[key + "_runs"] = _timed(
            run, repeat, slow, setup=vtkDECComplex.ClearCache if cold else None)

    filter_stage("angle_defect", "vtkDECAngleDefect")
    filter_stage("dual_mesh", "vtkDECDualMesh", configure=lambda f: f.SetDualTypeToCircumcentric())
    filter_stage("prepare", "vtkDECPrepareMesh")
    # The same mesh as an unwelded soup: every corner its own point.
    points, triangles = meshes.to_arrays(pd)
    soup = meshes.from_arrays(points[triangles.ravel()],
                              np.arange(3 * len(triangles)).reshape(-1, 3))
    filter_stage("prepare_soup", "vtkDECPrepareMesh", source=soup)
    soup = None
    filter_stage("topology", "vtkDECTopology", cold=True)
    filter_stage("edge_mesh", "vtkDECEdgeMesh", configure=lambda f: f.SetIncludeDualEdges(True))

    # Geodesics: one source, then another one on the same filter (factors reused).
    unit = points / np.linalg.norm(points, axis=1)[:, None]
    geodesic = getattr(vtkdec, "vtkDECGeodesicDistance", None)
    if geodesic is not None:
        g = geodesic()
        g.SetInputData(pd)

        def source(sid):
            def run():
                g.ClearSourcePointIds()
                g.AddSourcePointId(sid)
                g.Update()
            return run

        result["geodesic"], result["geodesic_runs"] = _timed(source(0), 1, slow)
        result["geodesic_again"], result["geodesic_again_runs"] = _timed(source(1), 1, slow)
        d = numpy_support.vtk_to_numpy(g.GetOutput().GetPointData().GetArray("GeodesicDistance"))
        result["antipode"] = float(d[int(np.argmin(unit @ unit[1]))])
        g = None
    poisson = getattr(vtkdec, "vtkDECPoissonSolve", None)
    if poisson is not None:
        f = numpy_support.numpy_to_vtk(-2.0 * z, deep=1)
        f.SetName("f")
        pd.GetPointData().AddArray(f)
        p = poisson()
        p.SetInputData(pd)
        p.SetInputArrayToProcess(0, 0, 0, 0, "f")

        def run_poisson():
            p.Modified()
            p.Update()

        result["poisson"], result["poisson_runs"] = _timed(run_poisson, 1, slow)
        f2 = numpy_support.vtk_to_numpy(f)
        f2 *= 0.5  # a new right-hand side in place
        f.Modified()
        result["poisson_again"], result["poisson_again_runs"] = _timed(run_poisson, 1, slow)
        p = None
    hodge = getattr(vtkdec, "vtkDECHodgeDecomposition", None)
    if hodge is not None:
        edges = vtkIdTypeArray()
        c = vtkDECComplex.GetSharedComplex(pd)
        c.GetEdges(edges)
        e = numpy_support.vtk_to_numpy(edges).reshape(-1, 2)
        omega = z[e[:, 1]] - z[e[:, 0]] + 1e-3 * np.sin(np.arange(len(e)))
        vtkdec.set_form(pd, "omega", omega, degree=1)
        h = hodge()
        h.SetInputData(pd)
        h.SetInputArrayToProcess(0, 0, 0, 2, "omega")
        h.SetDualType(0)  # barycentric *1: always positive
        result["hodge"], result["hodge_runs"] = _timed(lambda: h.Update(), 1, slow)
        h = None
    result["rss_end"] = _maxrss_mb()
    return result


def _run_level(level, repeat, slow):
    env = dict(os.environ)
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", str(level),
           "--repeat", str(repeat), "--slow", str(slow)]
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        raise SystemExit("bench: level %d failed (exit %d)" % (level, proc.returncode))
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _fmt_time(seconds, runs):
    if seconds is None:
        return "n/a"
    text = "%.3f s" % seconds if seconds < 10 else "%.1f s" % seconds
    if seconds < 0.01:
        text = "%.2f ms" % (seconds * 1e3)
    elif seconds < 1:
        text = "%.0f ms" % (seconds * 1e3)
    return text + (" (1 run)" if runs == 1 else "")


def table(results, repeat):
    header = "| stage | " + " | ".join("level %d" % r["level"] for r in results) + " |"
    lines = [header, "|---|" + "---:|" * len(results)]

    def row(label, cells):
        lines.append("| %s | %s |" % (label, " | ".join(cells)))

    row("triangles F", ["{:,}".format(r["triangles"]) for r in results])
    row("vertices V / edges E", ["{:,} / {:,}".format(r["vertices"], r["edges"])
                                 for r in results])
    for key, label in STAGES:
        cells = []
        for r in results:
            cells.append(_fmt_time(r.get(key), r.get(key + "_runs", repeat)
                                   if key != "mesh" else 0))
        row(label, cells)
    row("max abs(L z + 2 z) (mixed mass)",
        ["%.2e" % r["lap_error"] if "lap_error" in r else "n/a" for r in results])
    row("heat solver", [r.get("solver", "n/a") for r in results])
    row("geodesic distance at the antipode (pi = 3.14159)",
        ["%.4f" % r["antipode"] if "antipode" in r else "n/a" for r in results])
    row("peak RSS after mesh", ["%.0f MB" % r["rss_mesh"] for r in results])
    row("peak RSS at end", ["%.0f MB" % r["rss_end"] for r in results])
    row("peak RSS growth over mesh", ["%.0f MB" % (r["rss_end"] - r["rss_mesh"])
                                       for r in results])
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--levels", default="5,7,8",
                        help="comma-separated icosphere levels (default 5,7,8)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per stage, the median is reported (default 3)")
    parser.add_argument("--slow", type=float, default=20.0,
                        help="a stage whose first run exceeds this many seconds "
                             "is run once (default 20)")
    parser.add_argument("--output", help="also write the Markdown table to this file")
    parser.add_argument("--worker", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)

    if args.worker is not None:
        print(json.dumps(worker(args.worker, args.repeat, args.slow)))
        return 0

    levels = [int(x) for x in args.levels.split(",") if x.strip()]
    results = []
    for level in levels:
        print("bench: level %d ..." % level, file=sys.stderr, flush=True)
        results.append(_run_level(level, args.repeat, args.slow))
    from vtkmodules.vtkCommonCore import vtkVersion
    text = "\n".join([
        "# vtkDEC benchmark (icospheres)",
        "",
        "Machine: %s, %d CPUs, Python %s, VTK %s. Median of %d runs unless marked; "
        "wall-clock times; one subprocess per level." % (
            platform.platform(), os.cpu_count() or 0, platform.python_version(),
            vtkVersion.GetVTKVersion(), args.repeat),
        "",
        table(results, args.repeat),
        "",
    ])
    print(text)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
