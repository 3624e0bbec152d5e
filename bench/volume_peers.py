#!/usr/bin/env python3
"""vtkDEC's volume calculus side by side with libigl on grids of tetrahedra.

    /usr/bin/python3 bench/volume_peers.py [--build build] [--sizes 35,55] [--repeat 3]
        [--jobs operators,poisson] [--venv /tmp/vtkdec-bench-venv] [--output volume.md]

The grid of size n is ``vtkdec.meshes.tetrahedral_box(n, jitter=0.2)``: the unit cube as
n^3 small cubes split into 6 tetrahedra each, interior points jittered (n = 55: 998,250
tetrahedra, 175,616 points). Every run is cold (a new process, nothing cached), the sides
alternate, and the table gives min - median - max wall time, the ratio of medians and the
peak resident growth; a line per stage says where vtkDEC's time goes. Jobs:

- operators: ``vtkdec.operators(grid)`` (the volume complex and every operator, d0, d1, d2,
  *0..*3, the Laplacian and the mass, into scipy.sparse) against libigl's ``cotmatrix`` on
  the tetrahedra alone (its default and only setting); the issue's target is <= 0.5.
- poisson: ``vtkDECVolumePoissonSolve`` (Dirichlet zero on the boundary, f = -3 pi^2
  sin(pi x) sin(pi y) sin(pi z)) against libigl ``cotmatrix`` + ``massmatrix`` (VORONOI,
  its default) + scikit-sparse ``cholmod.cholesky`` on the interior block, with CHOLMOD's
  default ordering and with AMD (its faster setting here); both checked against the exact
  solution sin(pi x) sin(pi y) sin(pi z).

The peers come from PyPI into a throwaway virtualenv (the one bench/peers.py makes and
shares); they are never dependencies of the project.
"""

import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peers  # noqa: E402  (the surface bench's machinery: recorder, venv, workers, report)

MEASUREMENTS = {}
WORKER_IMPORTS = {
    "vtkdec": ["numpy", "scipy.sparse", "vtkdec", "vtkmodules.util.numpy_support"],
    "venv": ["numpy", "scipy.sparse", "igl", "sksparse.cholmod"],
}


measurement = peers.registrar(MEASUREMENTS)


ROWS = [
    ("operators", "volume complex + every operator (into scipy.sparse)",
     ("v_operators", "main"),
     [("libigl cotmatrix on tetrahedra", "p_igl_cotmatrix", "main")], 0.5),
    ("poisson", "Poisson in the cube, Dirichlet zero",
     ("v_poisson", "main"),
     [("libigl cotmatrix + massmatrix + cholmod.cholesky (defaults)", "p_poisson_default", "main"),
      ("libigl cotmatrix + massmatrix + cholmod.cholesky (ordering_method amd)",
       "p_poisson_amd", "main")], None),
]
JOBS = list(dict.fromkeys(row[0] for row in ROWS))


def make_grid(n, path):
    import numpy as np
    from vtkdec import meshes
    V, T = meshes.grid_to_arrays(meshes.tetrahedral_box(n, jitter=0.2, seed=1))
    np.savez(path, V=np.ascontiguousarray(V), T=np.ascontiguousarray(T, dtype=np.int64))


def _grid(mesh, point_array=None):
    """The grid built with VTK alone (not timed)."""
    import numpy as np
    from vtkmodules.util import numpy_support
    from vtkdec import meshes
    grid = meshes.grid_from_arrays(mesh["V"], mesh["T"])
    if point_array is not None:
        name, values = point_array
        array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        array.SetName(name)
        grid.GetPointData().AddArray(array)
    return grid


def _interior(V):
    import numpy as np
    return np.all((V > 1e-12) & (V < 1 - 1e-12), axis=1)


def _exact(V):
    import numpy as np
    return np.sin(np.pi * V[:, 0]) * np.sin(np.pi * V[:, 1]) * np.sin(np.pi * V[:, 2])


@measurement("v_operators", "vtkdec")
def v_operators(mesh):
    import numpy as np
    import vtkdec
    grid = _grid(mesh)
    rec = peers.Recorder()
    ops = vtkdec.operators(grid)
    rec.mark("vtkdec.operators (complex, d0 d1 d2, *0..*3, L, M)")
    x = mesh["V"][:, 0]
    err = float(np.max(np.abs((ops.laplacian @ x)[_interior(mesh["V"])])))
    return {"main": rec.result("max abs(L x) inside %.1e" % err, err < 1e-10)}


@measurement("p_igl_cotmatrix", "venv")
def p_igl_cotmatrix(mesh):
    import igl
    import numpy as np
    rec = peers.Recorder()
    L = igl.cotmatrix(mesh["V"], mesh["T"])
    rec.mark("igl.cotmatrix")
    x = mesh["V"][:, 0]
    err = float(np.max(np.abs((L @ x)[_interior(mesh["V"])])))
    return {"main": rec.result("max abs(L x) inside %.1e" % err, err < 1e-10)}


def _poisson_check(V, u):
    import numpy as np
    err = float(np.max(np.abs(u - _exact(V))))
    return "max abs(u - exact) %.1e" % err, err < 5e-2


@measurement("v_poisson", "vtkdec")
def v_poisson(mesh):
    import numpy as np
    import vtkdec
    from vtkmodules.util import numpy_support
    V = mesh["V"]
    grid = _grid(mesh, ("f", -3 * np.pi ** 2 * _exact(V)))
    rec = peers.Recorder()
    poisson = vtkdec.vtkDECVolumePoissonSolve()
    poisson.SetInputData(grid)
    poisson.SetInputArrayToProcess(0, 0, 0, 0, "f")
    poisson.Update()
    rec.mark("vtkDECVolumePoissonSolve")
    out = poisson.GetOutput().GetPointData()
    name = poisson.GetOutputArrayName()
    u = numpy_support.vtk_to_numpy(out.GetArray(name))
    check, ok = _poisson_check(V, u)
    return {"main": rec.result(check, ok)}


def _peer_poisson(mesh, ordering):
    import igl
    import numpy as np
    from sksparse import cholmod
    V, T = mesh["V"], mesh["T"]
    f = -3 * np.pi ** 2 * _exact(V)
    rec = peers.Recorder()
    L = igl.cotmatrix(V, T)
    M = igl.massmatrix(V, T, igl.MASSMATRIX_TYPE_VORONOI)
    inside = np.flatnonzero(_interior(V))
    A = (-L)[inside][:, inside].tocsc()
    b = -(M @ f)[inside]
    rec.mark("L, M, interior block")
    factor = cholmod.cholesky(A) if ordering == "default" else \
        cholmod.cholesky(A, ordering_method=ordering)
    rec.mark("cholmod.cholesky")
    u = np.zeros(len(V))
    u[inside] = factor(b)
    rec.mark("solve")
    check, ok = _poisson_check(V, u)
    return {"main": rec.result(check, ok)}


@measurement("p_poisson_default", "venv")
def p_poisson_default(mesh):
    return _peer_poisson(mesh, "default")


@measurement("p_poisson_amd", "venv")
def p_poisson_amd(mesh):
    return _peer_poisson(mesh, "amd")


def report(sizes, rows, results):
    lines = ["| job | tetrahedra | vtkDEC min – median – max | peer | peer min – median – max "
             "| ratio of medians | RSS growth vtkDEC / peer | target | check vtkDEC | check peer |",
             "|---|---:|---:|---|---:|---:|---:|---|---|---|"]
    for n in sizes:
        tets = "{:,}".format(6 * n ** 3)
        for job, label, (vname, vkey), peer_rows, target in rows:
            vruns, vfailed = peers._runs(results, n, vname, vkey)
            for plabel, pname, pkey in peer_rows:
                pruns, pfailed = peers._runs(results, n, pname, pkey)
                ratio = goal = "–"
                if vruns and pruns:
                    r = statistics.median(x["time"] for x in vruns) / \
                        statistics.median(x["time"] for x in pruns)
                    goal = ("ahead " + ("✓" if r < 1 else "✗")) if target is None else \
                        "≤ %g %s" % (target, "✓" if r <= target else "✗")
                    ratio = "%.2f" % r
                vrss = peers._fmt_mb(statistics.median(x["rss_mb"] for x in vruns)) if vruns else "–"
                prss = peers._fmt_mb(statistics.median(x["rss_mb"] for x in pruns)) if pruns else "–"
                cells = [label, tets, peers._spread(vruns) if vruns else "failed", plabel,
                         peers._spread(pruns) if pruns else "failed", ratio,
                         "%s / %s" % (vrss, prss), goal, peers._check(vruns, vfailed),
                         peers._check(pruns, pfailed)]
                lines.append("| %s |" % " | ".join(c.replace("|", "\\|") for c in cells))
    lines += ["", "Where the time goes (the median run of each side):", ""]
    for n in sizes:
        for job, label, (vname, vkey), peer_rows, target in rows:
            for side, name, key in [("vtkDEC", vname, vkey)] + [
                    ("peer " + p[0], p[1], p[2]) for p in peer_rows]:
                runs, _ = peers._runs(results, n, name, key)
                if runs:
                    run = peers._median_run(runs)
                    lines.append("- %s, %s, %s tetrahedra: %s" % (label, side, "{:,}".format(
                        6 * n ** 3), ", ".join("%s %s (peak +%s)" % (s, peers._fmt_s(t),
                                                                      peers._fmt_mb(mb))
                                               for s, t, mb in run["stages"])))
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), "build"))
    parser.add_argument("--sizes", default="35,55",
                        help="comma-separated box sizes n (6 n^3 tetrahedra; default 35,55)")
    parser.add_argument("--jobs", default=",".join(JOBS))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--venv", default=peers.DEFAULT_VENV)
    parser.add_argument("--output")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument("--mesh", help=argparse.SUPPRESS)
    parser.add_argument("--make-grid", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.make_grid is not None:
        make_grid(args.make_grid, args.mesh)
        print("{}")
        return 0
    if args.worker is not None:
        import importlib
        kind, fn = MEASUREMENTS[args.worker]
        for module in WORKER_IMPORTS[kind]:
            importlib.import_module(module)
        print(json.dumps(fn(peers.load_mesh(args.mesh))))
        return 0
    started = time.perf_counter()
    sizes = [int(x) for x in args.sizes.split(",") if x.strip()]
    jobs = [x.strip() for x in args.jobs.split(",") if x.strip()]
    rows = [r for r in ROWS if r[0] in jobs]
    build = os.path.abspath(args.build)
    workers = peers.Workers(build, peers.ensure_venv(os.path.abspath(args.venv)), __file__,
                            MEASUREMENTS)
    folder = tempfile.mkdtemp(prefix="vtkdec-volume-peers-")
    results = {}
    try:
        for n in sizes:
            path = os.path.join(folder, "box%d.npz" % n)
            if "failed" in workers.run("vtkdec", ["--make-grid", str(n), "--mesh", path]):
                raise SystemExit("volume_peers: could not write the grid of size %d" % n)
            results[n] = {}
            for row in rows:
                group = [row[2][0]] + [p[1] for p in row[3]]
                for run in range(args.repeat):
                    for name in group:
                        print("volume_peers: n %d, %s, run %d/%d" % (n, name, run + 1,
                                                                      args.repeat),
                              file=sys.stderr, flush=True)
                        results[n].setdefault(name, []).append(workers.measure(name, path))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    text = "\n".join([
        "vtkDEC volumes against libigl on %s." % peers.machine(),
        "vtkDEC build %s (source %s)." % (build, peers.build_source(build)),
        "Cold runs, %d per side, alternating; min – median – max wall time; ratio = vtkDEC "
        "median / peer median (below 1: vtkDEC is faster)." % args.repeat, "",
        report(sizes, rows, results), "",
        "Whole run: %s." % peers._fmt_s(time.perf_counter() - started), ""])
    print(text)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
