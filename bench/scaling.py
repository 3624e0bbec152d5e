# SPDX-License-Identifier: BSD-3-Clause
"""Strong and weak scaling of DEC filters under ParaView's MPI engine.

    /usr/bin/python3 bench/scaling.py [--build build] [--ranks 1,2] [--repeat 3]

Each measurement is its own ``mpirun -np R pvbatch --symmetric bench/scaling_run.py``
launch (cold, its own peak memory), min - median - max over the repeats:

- strong scaling: one sphere of about 1.31M triangles (resolution 810) on R ranks;
- weak scaling: about 1.31M triangles per rank (resolution 810 * sqrt(R)).

Filters: DEC Angle Defect and DEC Laplacian (local: each rank works on its
piece and its ghost layer), DEC Heat Solve, Poisson Solve and Geodesic Distance
(global solves: PETSc on the pieces; gathered to one rank in a build without
it). ``--petsc-options`` is passed as PETSC_OPTIONS (e.g. "-dec_pc_type hypre"
to compare preconditioners). Then an estimate for 64 ranks from the measured
ghost layer and iterations: what each rank sends for a local filter and per
iteration of a distributed solve.
"""

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FILTERS = ["vtkDECAngleDefect", "vtkDECLaplacian", "vtkDECHeatSolve", "vtkDECPoissonSolve",
           "vtkDECGeodesicDistance"]
BASE = 810  # 2 * 810 * 808 = 1.31M triangles


def launch(build, ranks, resolution, name, petsc_options=""):
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    if petsc_options:
        env["PETSC_OPTIONS"] = petsc_options
    env.pop("PV_PLUGIN_PATH", None)
    command = [shutil.which("mpirun"), "--allow-run-as-root", "--oversubscribe", "-np",
               str(ranks), shutil.which("pvbatch"), "--symmetric",
               os.path.join(HERE, "scaling_run.py"), str(resolution), name]
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=3600)
    for line in done.stdout.splitlines():
        if line.startswith("SCALING "):
            return json.loads(line[len("SCALING "):])["rows"][0]
    raise RuntimeError("no result from %s:\n%s\n%s" % (" ".join(command), done.stdout[-2000:],
                                                       done.stderr[-4000:]))


def spread(values, unit="s"):
    values = sorted(values)
    return "%.2f – %.2f – %.2f %s" % (values[0], statistics.median(values), values[-1], unit)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(os.path.dirname(HERE), "build"))
    parser.add_argument("--ranks", default="1,2")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--filters", default=",".join(FILTERS))
    parser.add_argument("--modes", default="strong,weak")
    parser.add_argument("--petsc-options", default="")
    args = parser.parse_args()
    ranks = [int(r) for r in args.ranks.split(",")]
    results = {}
    for mode in args.modes.split(","):
        for r in ranks:
            resolution = BASE if mode == "strong" else int(round(BASE * math.sqrt(r)))
            for name in args.filters.split(","):
                runs = [launch(args.build, r, resolution, name, args.petsc_options)
                        for _ in range(args.repeat)]
                results[(mode, r, name)] = (resolution, runs)
                print("measured %s R=%d %s" % (mode, r, name), file=sys.stderr, flush=True)
    print("| scaling | filter | ranks | triangles | time min – median – max | "
          "peak RSS per rank (median) | owned / ghost triangles per rank | solver (iterations) |")
    print("|---|---|---:|---:|---:|---:|---:|---|")
    for (mode, r, name), (resolution, runs) in results.items():
        triangles = 2 * resolution * (resolution - 2)
        peaks = [statistics.median(run["peak_mb"][k] for run in runs) for k in range(r)]
        owned = runs[0]["owned"]
        ghost = runs[0]["ghost_cells"]
        solver = runs[0].get("solver", "")
        print("| %s | %s | %d | %s | %s | %s | %s | %s |" % (
            mode, name, r, format(triangles, ","), spread([run["seconds"] for run in runs]),
            " / ".join("%.0f MB" % p for p in peaks),
            " / ".join("%s / %s" % (format(int(o), ","), format(int(g), ",")) for o, g in
                       zip(owned, ghost)),
            "%s (%d)" % (solver, runs[0].get("iterations", 0)) if solver else "—"))
    # The estimate for 64 ranks, from the 2-rank strong run's ghost layer.
    key = ("strong", 2, "vtkDECAngleDefect")
    if key in results:
        resolution, runs = results[key]
        triangles = 2 * resolution * (resolution - 2)
        ghost = statistics.median(runs[0]["ghost_cells"])
        # A cut of the sphere into 2 halves has a ghost layer of `ghost` triangles; a piece of
        # n triangles among P has a boundary of about c sqrt(n) with c measured from this cut
        # (one circle of length ~ 2 pi r for n = T / 2: ghost = k * sqrt(T / 2), k fitted).
        # Assumptions, stated: a piece of n triangles among P ranks has a halo of about
        # k sqrt(n) triangles, k fitted on this cut (the 2-rank pieces' cut, n = T / 2); each
        # halo triangle brings about one vertex, 1.5 edges and one triangle value per array.
        k = ghost / math.sqrt(triangles / 2)
        n64 = 1.31e6  # weak scaling: 1.31M triangles per rank
        halo64 = k * math.sqrt(n64)
        per_array = 8 * halo64 * 3.5
        gathered = 64 * n64 * (0.5 * 32 + 24)  # per vertex: xyz + id; per triangle: 3 ids
        # A distributed solve: per CG iteration, the ghost rows (about one vertex per halo
        # triangle) go to the neighbours only, plus a few all-reduces of one number.
        per_iteration = 8 * halo64
        iterations = {n: results[("strong", 2, n)][1][0].get("iterations", 0)
                      for n in FILTERS if ("strong", 2, n) in results}
        solves = "; ".join("%s %d iterations, %.1f MB" % (n[len("vtkDEC"):], i,
                                                          i * per_iteration / 1e6)
                           for n, i in iterations.items() if i)
        print()
        print("Estimate for 64 ranks at 1.31M triangles per rank, from the measured ghost "
              "layer (%d ghost triangles per rank for %s triangles on 2 ranks, k = %.2f): a "
              "piece's halo is about %.0f triangles; a local filter's ghost synchronisation "
              "sends about %.2f MB per rank and output array, and, being an all-gather, each "
              "rank receives 64 times that (%.0f MB). A distributed solve sends, per "
              "iteration, its ghost rows to its neighbours only (about %.0f kB per rank) and "
              "takes a few all-reduces of one number; with the iterations measured on 2 ranks "
              "(more on 64: multigrid's grow slowly, Jacobi's with the mesh, not with the "
              "ranks) that is per rank: %s. Gathering the mesh to one rank instead (a build "
              "without PETSc) would move about %.1f GB there." % (
                  ghost, format(triangles, ","), k, halo64, per_array / 1e6,
                  64 * per_array / 1e6, per_iteration / 1e3, solves or "no solve measured",
                  gathered / 1e9))


if __name__ == "__main__":
    main()
