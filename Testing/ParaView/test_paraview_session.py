# SPDX-License-Identifier: BSD-3-Clause
"""The "DEC in ParaView" session (docs/paraview.md) replays in pvpython and is right.

Run as::

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython --dr \
        Testing/ParaView/test_paraview_session.py

It runs Python/examples/paraview_session.py, the session's Python trace, with
pvpython (under xvfb-run when there is no display) in a temporary folder, on
the bundled Data/torus.vtp and on the shared spot.obj. Without the shared mesh
the spot run is skipped, except under CI=true, where that is a failure (as in
Testing/Python/dectest.py). Every run is then judged on facts computed here,
from the mesh files and from the outputs of the saved state loaded back with
LoadState, never from the library:

* the Euler characteristic (V - E + F of the file: 0 for the torus, 2 for
  spot), the genus and Betti numbers it implies, the number of triangles;
* the mean and Gaussian curvature range of the torus against the analytic
  curvatures of a torus of revolution (radii measured from the points);
* the geodesic distance: 0 at the source, > 0 everywhere else, at least the
  straight-line distance and at most the shortest path along the edges
  (within the heat method's error, beyond 5 edge lengths from the source);
* the heat: frame 0 of the animation is the hot spot exp(-(d / w)^2),
  w = max d / 10, of the geodesic distance d; from frame to frame the maximum
  falls and the minimum rises (maximum principle), so the range (max - min) at
  the last step is smaller than at the first, and it stays in [0, 1];
* the de Rham 1-form is the line integral of (-y, x, z) along each edge; the
  Hodge parts sum to it, the exact part is d0 of its potential, the exact and
  harmonic parts are closed (d1 = 0), the co-exact and harmonic parts
  co-closed (d0^T *1 = 0), the parts are orthogonal and their norms are the
  printed ones, in the barycentric *1 built here; the harmonic space has
  dimension 2 - chi;
* the six screenshots exist, have the default size and are not blank;
* the saved state loads back in pvpython and re-executes without a VTK error.

The two sessions run one after the other. Their states (and the committed
one) are then loaded in one fresh pvpython running this file as ``pvpython
test_paraview_session.py --dump STATE OUT.npz DATA_DIR|- ...``, which loads
each state (searching its data files under DATA_DIR unless "-"), updates
every source, renders every view and saves the arrays the checks read (and
every VTK error) in OUT.npz; this process only judges.

And the committed files are what the script makes: Python/examples/
paraview_session.pvsm lists the same pipeline proxies (the reader aside when
the mesh differs) and the same colour maps, and docs/images/paraview_*.png are
the same images by name and size (pixels are not compared). When the shared
mesh is there the committed state is also loaded, with its data file found
under the shared folder, and re-executed.

Environment: VTKDEC_PLUGIN (DECPlugin.so), VTKDEC_SOURCE_DIR (the source
tree), VTKDEC_SHARED_MESHES (the shared meshes folder), CI. Each check prints
PASS, FAIL or SKIP; the exit code is 1 when any check failed.
"""

import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import traceback
import xml.etree.ElementTree as ElementTree

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from guitest import screenshot_stats  # next to this file

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.normpath(
    os.path.join(HERE, os.pardir, os.pardir))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    SOURCE_DIR, "build", "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")
SHARED_MESHES = os.path.abspath(os.environ.get("VTKDEC_SHARED_MESHES") or os.path.join(
    SOURCE_DIR, os.pardir, "shared", "data", "meshes"))
IN_CI = os.environ.get("CI") == "true"

SCRIPT = os.path.join(SOURCE_DIR, "Python", "examples", "paraview_session.py")
COMMITTED_STATE = os.path.join(SOURCE_DIR, "Python", "examples", "paraview_session.pvsm")
COMMITTED_IMAGES = os.path.join(SOURCE_DIR, "docs", "images")
# The screenshots docs/paraview.md shows, at the script's default size.
SCREENSHOTS = ["prepared", "curvature", "geodesic", "heat_early", "heat_late", "hodge"]
SIZE = (640, 480)
# The field the session's DEC de Rham integrates: (-y, x, z).
FIELD = lambda p: np.stack([-p[:, 1], p[:, 0], p[:, 2]], axis=1)  # noqa: E731
TIMEOUT = 180

results = []


def check(name, func, *args):
    try:
        detail = func(*args)
        results.append((name, "PASS"))
        print("PASS %s %s" % (name, detail or ""))
    except Skip as exc:
        results.append((name, "SKIP"))
        print("SKIP %s: %s" % (name, exc))
    except Exception as exc:  # noqa: BLE001 - report every failure, keep going
        results.append((name, "FAIL"))
        print("FAIL %s: %s" % (name, exc))
        traceback.print_exc(file=sys.stdout)
    sys.stdout.flush()


class Skip(Exception):
    pass


def require(condition, message):
    """Skip the check unless condition; under CI=true a missing prerequisite fails."""
    if condition:
        return
    if IN_CI:
        raise AssertionError("CI=true and " + message + " (under CI a missing prerequisite "
                             "is a failure, not a skip)")
    raise Skip(message)


# --------------------------------------------------------------------------
# Independent references (numpy / scipy from points and triangles)
# --------------------------------------------------------------------------
def euler_characteristic(triangles):
    """V - E + F of a triangle list, V counting the points a triangle uses."""
    sides = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = np.unique(np.sort(sides, axis=1), axis=0)
    return len(np.unique(triangles)) - len(edges) + len(triangles)


def read_file_triangles(path):
    """The triangles of the mesh file, by vertex record (no welding, no repair)."""
    if path.endswith(".vtp"):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        polys = reader.GetOutput().GetPolys()
        offsets = numpy_support.vtk_to_numpy(polys.GetOffsetsArray())
        if not np.all(np.diff(offsets) == 3):
            raise AssertionError("%s is not all triangles" % path)
        return numpy_support.vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
    triangles = []
    with open(path, encoding="utf-8", errors="replace") as handle:  # OBJ: v and f records
        count = 0
        for line in handle:
            if line.startswith("v "):
                count += 1
            elif line.startswith("f "):
                ids = [int(c.split("/")[0]) for c in line.split()[1:]]
                ids = [i - 1 if i > 0 else count + i for i in ids]
                triangles += [(ids[0], ids[k], ids[k + 1]) for k in range(1, len(ids) - 1)]
    return np.array(triangles, dtype=np.int64)


class Mesh:
    """Edges, d0, d1 and the barycentric *1 of a triangle mesh (DEC conventions)."""

    def __init__(self, points, triangles):
        self.P = np.asarray(points, dtype=float)
        self.T = np.asarray(triangles, dtype=np.int64)
        self.V, self.F = len(self.P), len(self.T)
        sides = np.concatenate([self.T[:, [0, 1]], self.T[:, [1, 2]], self.T[:, [2, 0]]])
        self.edges, inverse = np.unique(np.sort(sides, axis=1), axis=0, return_inverse=True)
        inverse = inverse.ravel()
        self.E = len(self.edges)
        rows = np.tile(np.arange(self.F), 3)
        signs = np.where(sides[:, 0] < sides[:, 1], 1.0, -1.0)
        self.d1 = coo_matrix((signs, (rows, inverse)), shape=(self.F, self.E)).tocsr()
        e = np.arange(self.E)
        self.d0 = coo_matrix((np.r_[-np.ones(self.E), np.ones(self.E)],
                              (np.r_[e, e], np.r_[self.edges[:, 0], self.edges[:, 1]])),
                             shape=(self.E, self.V)).tocsr()
        # Barycentric *1: dual edge = barycenter(t) -> midpoint(e), summed over the
        # triangles of e, divided by |e|.
        barycenters = self.P[self.T].mean(axis=1)
        midpoints = 0.5 * (self.P[sides[:, 0]] + self.P[sides[:, 1]])
        halves = np.linalg.norm(np.tile(barycenters, (3, 1)) - midpoints, axis=1)
        dual = np.bincount(inverse, weights=halves, minlength=self.E)
        lengths = np.linalg.norm(self.P[self.edges[:, 1]] - self.P[self.edges[:, 0]], axis=1)
        self.lengths = lengths
        self.star1 = dual / lengths

    def inner(self, a, b):
        return float(np.sum(self.star1 * a * b))

    def de_rham(self, field):
        """Line integrals of a linear field along the edges i -> j (exact by the midpoint rule)."""
        i, j = self.edges[:, 0], self.edges[:, 1]
        middle = 0.5 * (self.P[i] + self.P[j])
        return np.einsum("ij,ij->i", field(middle), self.P[j] - self.P[i])

    def edge_path_distance(self, source):
        graph = coo_matrix((self.lengths, (self.edges[:, 0], self.edges[:, 1])),
                           shape=(self.V, self.V))
        return dijkstra(graph, directed=False, indices=source)


# --------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------
def pvpython_command():
    """pvpython on this process's display (ctest gives each test its own Xvfb),
    or under xvfb-run when there is none (-noreset: see Testing/CMakeLists.txt;
    this process holds no connection, so the server would reset after every
    pvpython and a connection made during the reset fails)."""
    pvpython = shutil.which("pvpython")
    if pvpython is None:
        raise AssertionError("pvpython not found on PATH")
    if os.environ.get("DISPLAY"):
        return [pvpython, "--dr"]
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        raise AssertionError("no DISPLAY and no xvfb-run to render the screenshots")
    return [xvfb, "-a", "-s", "-screen 0 1280x1024x24 -noreset", pvpython, "--dr"]


def start_pvpython(arguments, folder, log_name):
    """Start pvpython on arguments in folder, its output going to folder/log_name."""
    env = dict(os.environ, VTKDEC_PLUGIN=PLUGIN)
    log = open(os.path.join(folder, log_name), "w")
    proc = subprocess.Popen(pvpython_command() + arguments, env=env, cwd=folder, stdout=log,
                            stderr=subprocess.STDOUT, universal_newlines=True)
    return proc, log


def run_pvpython(runs):
    """Run pvpython on each (arguments, folder, log_name) of runs, one after the
    other; return [(output, None) or (None, error message)] in the same order."""
    results = []
    for arguments, folder, log_name in runs:
        proc, log = start_pvpython(arguments, folder, log_name)
        try:
            code = proc.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            proc.kill()
            code = "killed after %d s" % TIMEOUT
        log.close()
        with open(os.path.join(folder, log_name)) as handle:
            output = handle.read()
        errors = [line for line in output.splitlines() if "ERR|" in line or "Traceback" in line]
        if code != 0:
            results.append((None, "pvpython %s exited with %s:\n%s" % (
                " ".join(os.path.basename(a) for a in arguments), code,
                "\n".join(output.splitlines()[-40:]))))
        elif errors:
            results.append((None, "pvpython %s reported errors: %s"
                            % (os.path.basename(arguments[0]), errors[:3])))
        else:
            results.append((output, None))
    return results


def run_sessions(sessions):
    """Run the session script on each {label: (mesh, folder)}; return
    {label: (facts {NAME: [[tokens]]}, state file) or error message}."""
    labels = sorted(sessions)
    runs = []
    for label in labels:
        mesh, folder = sessions[label]
        state = os.path.join(folder, "paraview_session.pvsm")
        runs.append(([SCRIPT, "--mesh", mesh, "--output", folder, "--state-file", state],
                     folder, "session.log"))
    outcome = {}
    for label, run, (output, error) in zip(labels, runs, run_pvpython(runs)):
        if error:
            outcome[label] = error
            continue
        facts = {}
        for line in output.splitlines():
            match = re.match(r"^([A-Z][A-Z0-9_]*) (.+)$", line)
            if match:
                facts.setdefault(match.group(1), []).append(match.group(2).split())
        outcome[label] = (facts, run[0][-1])
    return outcome


def load_states(states, folder):
    """Load each {label: (state file, data directory or None)} in one fresh
    pvpython (this file with --dump), re-execute it; return {label: what dump()
    saved, or an error message}."""
    labels = sorted(states)
    arguments = [os.path.abspath(__file__), "--dump"]
    for label in labels:
        state, data_directory = states[label]
        arguments += [state, os.path.join(folder, "reloaded_%s.npz" % label),
                      data_directory or "-"]
    (_, error), = run_pvpython([(arguments, folder, "reload.log")])
    outcome = {}
    for label in labels:
        output = os.path.join(folder, "reloaded_%s.npz" % label)
        if not os.path.isfile(output):
            outcome[label] = error or "no %s" % output
            continue
        with np.load(output, allow_pickle=False) as saved:
            loaded = {key: saved[key] for key in saved.files}
        if loaded["errors"].size:
            outcome[label] = "loading %s gave errors: %s" % (states[label][0],
                                                            list(loaded["errors"][:2]))
        else:
            outcome[label] = loaded
    return outcome


def dump(jobs):
    """pvpython side of load_states: for each (state, output, data directory or
    "-"), LoadState, update every source, render every view, and save the
    outputs the checks need (and every VTK error or exception) in output."""
    from paraview.simple import Delete, GetRenderViews, LoadPlugin, ResetSession
    from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

    errors = []

    def on_error(caller, event, data=None):
        errors.append(str(data))

    on_error.CallDataType = "string0"
    vtkOutputWindow.GetInstance().AddObserver(vtkCommand.ErrorEvent, on_error)
    for index, (state, output, data_directory) in enumerate(jobs):
        if index:
            # A render view left at ResetSession or at exit makes the X server
            # report GLXBadContext and the process exit with 1.
            for view in GetRenderViews():
                Delete(view)
            ResetSession()
        del errors[:]
        LoadPlugin(PLUGIN, remote=False, ns=globals())
        try:
            saved = dump_state(state, None if data_directory == "-" else data_directory)
        except Exception:  # noqa: BLE001 - reported to the judging process
            saved = {}
            errors.append(traceback.format_exc())
        saved["errors"] = np.array(errors, dtype=str)
        np.savez(output, **saved)
        print("DUMPED %s: %d VTK errors" % (state, len(errors)))
    for view in GetRenderViews():
        Delete(view)


def dump_state(state, data_directory):
    from paraview import servermanager
    from paraview.simple import FindSource, GetRenderViews, GetSources, LoadState, Render
    from paraview.modules.vtkRemotingServerManager import vtkSMCoreUtilities, \
        vtkSMPropertyHelper

    if data_directory:
        LoadState(state, data_directory=data_directory)
    else:
        LoadState(state)
    sources = GetSources()
    for proxy in sources.values():
        proxy.UpdatePipeline()
    for view in GetRenderViews():
        Render(view)

    def output_of(name):
        proxy = FindSource(name)
        if proxy is None:
            raise AssertionError("the state has no %s" % name)
        return proxy, servermanager.Fetch(proxy)

    def values(attributes, name):
        return numpy_support.vtk_to_numpy(attributes.GetArray(name)).copy()

    saved = {"sources": np.array(sorted(name for name, _ in sources))}
    readers = [p for p in sources.values() if p.SMProxy.GetXMLGroup() == "sources"]
    saved["reader_files"] = np.array([
        vtkSMPropertyHelper(p.SMProxy, vtkSMCoreUtilities.GetFileNameProperty(p.SMProxy))
        .GetAsString(0) for p in readers])
    _, prepared = output_of("DECPrepareMesh1")
    saved["points"] = numpy_support.vtk_to_numpy(prepared.GetPoints().GetData()).copy()
    saved["triangles"] = numpy_support.vtk_to_numpy(
        prepared.GetPolys().GetConnectivityArray()).reshape(-1, 3).copy()
    _, curvature = output_of("DECCurvature1")
    for name in ("MeanCurvature", "GaussianCurvature"):
        saved[name] = values(curvature.GetPointData(), name)
    geodesic, distance = output_of("DECGeodesicDistance1")
    saved["SourcePointIds"] = np.array(list(geodesic.SourcePointIds), dtype=np.int64)
    saved["GeodesicDistance"] = values(distance.GetPointData(), "GeodesicDistance")
    heat = FindSource("DECHeatSolve1")
    saved["TimestepValues"] = np.array(list(heat.TimestepValues))
    steps = []
    for t in saved["TimestepValues"]:
        heat.UpdatePipeline(t)
        steps.append(values(servermanager.Fetch(heat).GetPointData(), "Heat"))
    saved["Heat"] = np.array(steps)
    _, hodge = output_of("DECHodgeDecomposition1")
    for name in ("DECEdges", "omega", "Exact", "Coexact", "Harmonic"):
        saved[name] = values(hodge.GetFieldData(), name)
    saved["ExactPotential"] = values(hodge.GetPointData(), "ExactPotential")
    return saved


def one(facts, name, kind=float):
    if name not in facts:
        raise AssertionError("the script printed no %s" % name)
    values = facts[name][-1]
    return [kind(v) for v in values] if len(values) > 1 else kind(values[0])


def close(actual, expected, tol, what):
    if not abs(actual - expected) <= tol:
        raise AssertionError("%s: %.12g, expected %.12g (tolerance %.3g)"
                             % (what, actual, expected, tol))


def image_size(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return tuple(reader.GetOutput().GetDimensions()[:2])


def pipeline_of(state_file):
    """The pipeline of a state file: [(registration name, group, type)] of its
    sources, and the names of its colour maps."""
    root = ElementTree.parse(state_file).getroot()
    state = root.find("ServerManagerState")
    if state is None:
        raise AssertionError("%s has no ServerManagerState" % state_file)
    proxies = {p.get("id"): (p.get("group"), p.get("type")) for p in state.findall("Proxy")}
    collections = {c.get("name"): c for c in state.findall("ProxyCollection")}
    if "sources" not in collections:
        raise AssertionError("%s registers no sources" % state_file)
    sources = sorted((item.get("name"),) + proxies[item.get("id")]
                     for item in collections["sources"].findall("Item"))
    tables = sorted(item.get("name") for item in collections["lookup_tables"].findall("Item")) \
        if "lookup_tables" in collections else []
    return sources, tables


def filters_only(sources):
    readers = [s for s in sources if s[1] == "sources"]
    if len(readers) != 1:
        raise AssertionError("expected one reader in the state, found %s" % readers)
    return [s for s in sources if s[1] != "sources"]


# --------------------------------------------------------------------------
# Checks of one run
# --------------------------------------------------------------------------
def check_session(label, mesh_file, expected_chi, folder, outcome):
    """The checks of one session run on its printed facts and screenshots;
    returns the facts (None when the run failed)."""
    def session():
        if isinstance(outcome, str):
            raise AssertionError(outcome)
        return "(%d facts)" % len(outcome[0])

    check("%s.session_replays" % label, session)
    if isinstance(outcome, str):
        return None
    facts = outcome[0]

    def topology():
        chi = euler_characteristic(read_file_triangles(mesh_file))
        if chi != expected_chi:
            raise AssertionError("V - E + F of %s is %d, expected %d" % (mesh_file, chi, expected_chi))
        printed = one(facts, "EULER_CHARACTERISTIC", int)
        if printed != chi:
            raise AssertionError("EULER_CHARACTERISTIC %d, V - E + F of the file %d" % (printed, chi))
        genus = (2 - chi) // 2  # closed, connected, orientable
        if one(facts, "GENUS", int) != genus:
            raise AssertionError("GENUS %s, expected %d" % (one(facts, "GENUS", int), genus))
        if one(facts, "BETTI_NUMBERS", int) != [1, 2 * genus, 1]:
            raise AssertionError("BETTI_NUMBERS %s, expected [1, %d, 1]"
                                 % (one(facts, "BETTI_NUMBERS", int), 2 * genus))
        if one(facts, "TRIANGLES", int) != len(read_file_triangles(mesh_file)):
            raise AssertionError("TRIANGLES %s, the file has %d"
                                 % (one(facts, "TRIANGLES", int), len(read_file_triangles(mesh_file))))
        return "(chi %d, genus %d)" % (chi, genus)

    def screenshots():
        printed = sorted(os.path.basename(p[0]) for p in facts.get("SCREENSHOT", []))
        expected = sorted("paraview_%s.png" % name for name in SCREENSHOTS)
        if printed != expected:
            raise AssertionError("screenshots %s, expected %s" % (printed, expected))
        stats = []
        for name in SCREENSHOTS:
            path = os.path.join(folder, "paraview_%s.png" % name)
            if not os.path.isfile(path):
                raise AssertionError("no screenshot %s" % path)
            width, height, covered, colours = screenshot_stats(path)
            if (width, height) != SIZE or covered < 0.05 or colours < 20:
                raise AssertionError("%s looks wrong: %dx%d, %.3f covered, %d colours"
                                     % (name, width, height, covered, colours))
            stats.append("%s %.0f%%/%d" % (name, 100 * covered, colours))
        with open(os.path.join(folder, "paraview_heat_early.png"), "rb") as a, \
                open(os.path.join(folder, "paraview_heat_late.png"), "rb") as b:
            if a.read() == b.read():
                raise AssertionError("the two heat screenshots are identical")
        return "(" + ", ".join(stats) + ")"

    check("%s.topology" % label, topology)
    check("%s.screenshots" % label, screenshots)
    return facts


def check_reloaded(label, facts, loaded):
    """The checks of the outputs of one session's state, loaded back."""
    def state_reloads():
        if isinstance(loaded, str):
            raise AssertionError(loaded)
        return "(%d sources re-executed)" % len(loaded["sources"])

    check("%s.state_reloads" % label, state_reloads)
    if isinstance(loaded, str):
        return
    mesh = Mesh(loaded["points"], loaded["triangles"])

    def curvature():
        mean_range = one(facts, "MEAN_CURVATURE_RANGE")
        gauss_range = one(facts, "GAUSSIAN_CURVATURE_RANGE")
        H, K = loaded["MeanCurvature"], loaded["GaussianCurvature"]
        close(H.min(), mean_range[0], 1e-9 * abs(H).max(), "MeanCurvature min (state vs script)")
        close(K.max(), gauss_range[1], 1e-9 * abs(K).max(), "GaussianCurvature max (state vs script)")
        if label != "torus":
            return "(H in [%.4g, %.4g])" % tuple(mean_range)
        # A torus of revolution about z with radii R, r: H = (R + 2r cos v) / (2r (R + r cos v)),
        # K = cos v / (r (R + r cos v)); extremes on the outer (v = 0) and inner (v = pi) circles.
        rho = np.hypot(mesh.P[:, 0], mesh.P[:, 1])
        R, r = (rho.max() + rho.min()) / 2, (rho.max() - rho.min()) / 2
        expected_H = [(R - 2 * r) / (2 * r * (R - r)), (R + 2 * r) / (2 * r * (R + r))]
        expected_K = [-1.0 / (r * (R - r)), 1.0 / (r * (R + r))]
        for got, want, what in zip(mean_range + gauss_range, expected_H + expected_K,
                                   ["min H", "max H", "min K", "max K"]):
            close(got, want, 0.03 * abs(want), "torus %s vs the analytic torus" % what)
        return "(H in [%.4f, %.4f], analytic [%.4f, %.4f]; R %.3f r %.3f)" % (
            mean_range[0], mean_range[1], expected_H[0], expected_H[1], R, r)

    def geodesic():
        source = one(facts, "SOURCE_POINT", int)
        if list(loaded["SourcePointIds"]) != [source]:
            raise AssertionError("SourcePointIds %s in the state, SOURCE_POINT %d"
                                 % (list(loaded["SourcePointIds"]), source))
        d = loaded["GeodesicDistance"]
        if not np.all(np.isfinite(d)):
            raise AssertionError("non-finite distances")
        if d.min() < 0:
            raise AssertionError("negative distance %g" % d.min())
        if abs(d[source]) > 1e-12 * d.max():
            raise AssertionError("distance %g at the source" % d[source])
        others = np.delete(d, source)
        if not np.all(others > 0):
            raise AssertionError("%d points other than the source at distance 0"
                                 % int(np.sum(others <= 0)))
        close(d.max(), one(facts, "GEODESIC_RANGE")[1], 1e-9 * d.max(), "max distance (state vs script)")
        # A geodesic is no shorter than the straight line and no longer than the
        # shortest path along the edges. The heat method is a few percent off
        # (most within the first rings around the source), so the bounds are
        # checked beyond 5 mean edge lengths, with a margin.
        euclid = np.linalg.norm(mesh.P - mesh.P[source], axis=1)
        path = mesh.edge_path_distance(source)
        far = euclid > 5 * mesh.lengths.mean()
        low = float((d[far] / euclid[far]).min())
        high = float((d[far] / path[far]).max())
        if low < 0.9 or high > 1.06:
            raise AssertionError("distance / straight line >= %.4f, distance / edge path <= %.4f "
                                 "(bounds 0.9, 1.06)" % (low, high))
        return "(max %.4f, d / straight line >= %.3f, d / edge path <= %.3f)" % (d.max(), low, high)

    def heat():
        times = loaded["TimestepValues"]
        early, late = one(facts, "HEAT_TIME_EARLY"), one(facts, "HEAT_TIME_LATE")
        steps = [int(np.argmin(np.abs(times - t))) for t in (early, late)]
        if not (len(times) == one(facts, "HEAT_TIME_STEPS", int) and times[0] == 0.0
                and np.allclose(times[steps], [early, late], rtol=1e-9, atol=0)
                and steps[1] == len(times) - 1 and 0 < steps[0] < steps[1]):
            raise AssertionError("time steps %s, early %g, late %g" % (list(times), early, late))
        ranges = []
        for t, step, name in ((early, steps[0], "HEAT_RANGE_EARLY"),
                              (late, steps[1], "HEAT_RANGE_LATE")):
            u = loaded["Heat"][step]
            printed = one(facts, name)
            close(u.min(), printed[0], 1e-9, "%s min (state at t = %g vs script)" % (name, t))
            close(u.max(), printed[1], 1e-9, "%s max (state at t = %g vs script)" % (name, t))
            if u.min() < -1e-12 or u.max() > 1.0 + 1e-12:
                raise AssertionError("heat outside [0, 1] at t = %g: [%g, %g]" % (t, u.min(), u.max()))
            ranges.append(u.max() - u.min())
        if not ranges[1] < ranges[0]:
            raise AssertionError("the heat range grew: %g at t = %g, %g at t = %g"
                                 % (ranges[0], early, ranges[1], late))
        # Frame 0 is the hot spot exp(-(d / w)^2), w = max d / 10, 1 at the source;
        # from frame to frame the maximum falls and the minimum rises.
        d = loaded["GeodesicDistance"]
        close(np.abs(loaded["Heat"][0] - np.exp(-(d / (0.1 * d.max())) ** 2)).max(), 0.0, 1e-5,
              "heat at t = 0 vs the hot spot exp(-(10 d / max d)^2)")
        highs, lows = loaded["Heat"].max(axis=1), loaded["Heat"].min(axis=1)
        if np.any(np.diff(highs) > 1e-12) or np.any(np.diff(lows) < -1e-12):
            raise AssertionError("max heat per frame %s, min %s: not monotone" % (highs, lows))
        return "(range %.4f at t = %g, %.4f at t = %g)" % (ranges[0], early, ranges[1], late)

    def hodge():
        if not np.array_equal(loaded["DECEdges"].reshape(-1, 2), mesh.edges):
            raise AssertionError("DECEdges differs from the edge table built here")
        omega, exact, coexact, harmonic, alpha = (loaded[n] for n in (
            "omega", "Exact", "Coexact", "Harmonic", "ExactPotential"))
        scale = np.abs(omega).max()
        close(np.abs(omega - mesh.de_rham(FIELD)).max(), 0.0, 1e-12 * scale,
              "omega vs the line integrals of (-y, x, z)")
        residual = np.abs(exact + coexact + harmonic - omega).max()
        close(residual, 0.0, 1e-10 * scale, "max |exact + coexact + harmonic - omega|")
        close(one(facts, "HODGE_RESIDUAL"), residual, 1e-10 * scale, "HODGE_RESIDUAL (script)")
        close(np.abs(exact - mesh.d0 @ alpha).max(), 0.0, 1e-10 * scale, "exact vs d0 alpha")
        curl_scale = np.abs(mesh.d1 @ omega).max()
        div_scale = np.abs(mesh.d0.T @ (mesh.star1 * omega)).max()
        for part, name in ((exact, "exact"), (harmonic, "harmonic")):
            close(np.abs(mesh.d1 @ part).max(), 0.0, 1e-8 * curl_scale, "d1 %s" % name)
        for part, name in ((coexact, "coexact"), (harmonic, "harmonic")):
            close(np.abs(mesh.d0.T @ (mesh.star1 * part)).max(), 0.0, 1e-8 * div_scale,
                  "d0^T *1 %s" % name)
        norm = math.sqrt(mesh.inner(omega, omega))
        for a, b, what in ((exact, coexact, "exact.coexact"), (exact, harmonic, "exact.harmonic"),
                           (coexact, harmonic, "coexact.harmonic")):
            close(mesh.inner(a, b), 0.0, 1e-9 * norm * norm, "<%s>_*1" % what)
        for part, name in ((exact, "HODGE_EXACT_NORM"), (coexact, "HODGE_COEXACT_NORM"),
                           (harmonic, "HODGE_HARMONIC_NORM")):
            close(one(facts, name), math.sqrt(max(mesh.inner(part, part), 0.0)), 1e-8 * norm, name)
        dimension = 2 - euler_characteristic(mesh.T)
        if one(facts, "HODGE_HARMONIC_BASIS_SIZE", int) != dimension:
            raise AssertionError("HODGE_HARMONIC_BASIS_SIZE %d, 2 - chi = %d"
                                 % (one(facts, "HODGE_HARMONIC_BASIS_SIZE", int), dimension))
        harmonic_norm = math.sqrt(mesh.inner(harmonic, harmonic))
        if (dimension == 0) != (harmonic_norm < 1e-8 * norm):
            raise AssertionError("harmonic norm %g with a harmonic space of dimension %d"
                                 % (harmonic_norm, dimension))
        return "(|omega| %.4f = sqrt(%.4f^2 + %.4f^2 + %.4f^2), dim H = %d)" % (
            norm, math.sqrt(mesh.inner(exact, exact)), math.sqrt(mesh.inner(coexact, coexact)),
            harmonic_norm, dimension)

    check("%s.curvature" % label, curvature)
    check("%s.geodesic_distance" % label, geodesic)
    check("%s.heat_animation" % label, heat)
    check("%s.hodge_decomposition" % label, hodge)


# --------------------------------------------------------------------------
def main():
    for path, what in ((PLUGIN, "plugin (set VTKDEC_PLUGIN)"), (SCRIPT, "session script")):
        if not os.path.isfile(path):
            print("FAIL: %s not found at %s" % (what, path))
            return 1
    spot = os.path.join(SHARED_MESHES, "spot.obj")

    def spot_present():
        require(os.path.isfile(spot), "shared mesh missing: %s (set VTKDEC_SHARED_MESHES)" % spot)

    check("spot.mesh_present", spot_present)
    meshes = {"torus": (os.path.join(SOURCE_DIR, "Data", "torus.vtp"), 0)}
    if os.path.isfile(spot):
        meshes["spot"] = (spot, 2)

    scratch = tempfile.mkdtemp(prefix="vtkdec_session_")
    try:
        folders = {}
        for label in meshes:
            folders[label] = os.path.join(scratch, label)
            os.makedirs(folders[label])
        # The sessions run one after the other, then one pvpython loads every state back.
        sessions = run_sessions({label: (meshes[label][0], folders[label]) for label in meshes})
        facts = {label: check_session(label, meshes[label][0], meshes[label][1], folders[label],
                                      sessions[label]) for label in meshes}
        states = {label: (sessions[label][1], None) for label in meshes
                  if not isinstance(sessions[label], str)}
        if os.path.isfile(spot) and os.path.isfile(COMMITTED_STATE):
            states["committed"] = (COMMITTED_STATE, SHARED_MESHES)
        loaded = load_states(states, scratch) if states else {}
        for label in meshes:
            if facts[label] is not None:
                check_reloaded(label, facts[label], loaded.get(label, "not loaded"))

        def committed_state():
            if not os.path.isfile(COMMITTED_STATE):
                raise AssertionError("no committed state %s" % COMMITTED_STATE)
            committed, committed_tables = pipeline_of(COMMITTED_STATE)
            compared = []
            for label in meshes:
                if isinstance(sessions[label], str):
                    continue
                produced, produced_tables = pipeline_of(sessions[label][1])
                same_mesh = label == "spot"  # the committed state is the session on spot.obj
                a, b = (committed, produced) if same_mesh else (filters_only(committed),
                                                               filters_only(produced))
                if a != b:
                    raise AssertionError("the committed state's pipeline %s differs from the "
                                         "script's on %s: %s" % (a, label, b))
                if committed_tables != produced_tables:
                    raise AssertionError("colour maps %s in the committed state, %s made on %s"
                                         % (committed_tables, produced_tables, label))
                compared.append(label)
            if not compared:
                raise AssertionError("no state was produced to compare with")
            return "(%d proxies, same as made on %s)" % (len(committed), ", ".join(compared))

        def committed_images():
            committed = sorted(os.path.basename(p) for p in
                               glob.glob(os.path.join(COMMITTED_IMAGES, "paraview_*.png")))
            expected = sorted("paraview_%s.png" % name for name in SCREENSHOTS)
            if committed != expected:
                raise AssertionError("docs/images has %s, the script makes %s"
                                     % (committed, expected))
            total = 0
            for name in committed:
                path = os.path.join(COMMITTED_IMAGES, name)
                total += os.path.getsize(path)
                if image_size(path) != SIZE:
                    raise AssertionError("%s is %s, the script makes %s"
                                         % (name, image_size(path), SIZE))
            if total > 800 * 1024:
                raise AssertionError("the committed screenshots weigh %d KB" % (total // 1024))
            return "(%d images, %d KB)" % (len(committed), total // 1024)

        def committed_state_loads():
            require(os.path.isfile(spot), "shared mesh missing: %s" % spot)
            result = loaded.get("committed", "not loaded")
            if isinstance(result, str):
                raise AssertionError(result)
            files = [os.path.realpath(f) for f in result["reader_files"]]
            if files != [os.path.realpath(spot)]:
                raise AssertionError("the committed state's reader reads %s, not %s"
                                     % (files, spot))
            return "(%d sources re-executed, spot.obj found under %s)" % (
                len(result["sources"]), SHARED_MESHES)

        check("committed.state_structure", committed_state)
        check("committed.images", committed_images)
        check("committed.state_loads", committed_state_loads)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    failed = [name for name, status in results if status == "FAIL"]
    skipped = [name for name, status in results if status == "SKIP"]
    print("SUMMARY: %d passed, %d failed, %d skipped%s" % (
        len(results) - len(failed) - len(skipped), len(failed), len(skipped),
        (": " + ", ".join(failed)) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--dump":  # --dump (STATE OUT.npz DATA_DIR|-)...
        words = sys.argv[2:]
        dump([words[k:k + 3] for k in range(0, len(words), 3)])
        sys.exit(0)
    sys.stdout.flush()
    sys.exit(main())
