# SPDX-License-Identifier: BSD-3-Clause
"""The volume session of docs/paraview.md (section 8) replays in pvpython and is right.

Run as::

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython --dr \\
        Testing/ParaView/test_paraview_volume_session.py

It runs Python/examples/paraview_volume_session.py, the section's Python trace,
with pvpython (under xvfb-run when there is no display) in a temporary folder.
The state it saves and the committed Python/examples/paraview_volume_session.pvsm
are then loaded in one fresh pvpython running this file as ``pvpython
test_paraview_volume_session.py --dump STATE OUT.npz ...``, which re-executes
every source, renders every view and saves the arrays the checks read (and
every VTK error) in OUT.npz; this process only judges, against references
computed here with numpy and scipy from the points and tetrahedra of the
loaded grid, never from the library:

* topology: V, E, F, T of the tetrahedra, the Euler characteristic
  V - E + F - T, the components (scipy), the boundary surface (the triangles of
  one tetrahedron), its components and its Euler characteristic (0: a torus);
  from those b3 = 0 (every component has a boundary), b2 = boundary
  components - b0 and b1 = b0 + b2 - chi, i.e. 1 1 0 0 (a tunnel), and
  chi = chi(boundary) / 2; no tetrahedron reaches into the tunnel;
* the flow is the Calculator's formula at the points, and the flat is the
  trapezoid rule on the edge table built here;
* the Hodge decomposition: the parts sum to the flat, the exact part is d0 of
  its potential, exact and harmonic parts are closed (d1 = 0), co-exact and
  harmonic parts co-closed (d0^T *1 = 0), the parts are *1-orthogonal, their
  norms are the printed ones, in the barycentric *1 built here; the harmonic
  dimension is the b1 above; the harmonic part is the *1-projection of the flat
  on the harmonic 1-form built here from the angle about the tunnel's axis (the
  wrapped angle increments, made co-closed by a scipy solve), so that its
  circulation around the tunnel is 2 pi times its coefficient;
* circulations along the squares |x|, |y| = k (k = 4, 6, 8) in the plane z = 0,
  summed here along the grid's edges: the flat's is the trapezoid rule of the
  formula along the square, the exact part's is 0, the harmonic part's is
  2 pi times its coefficient on every square; the printed ones are these;
* Poisson: the temperature is the held WallTemperature (1 where r < 3.1, 0
  elsewhere) on the boundary vertices, the P1 finite-element solution of
  Delta u = 0 (stiffness assembled here) inside, and between 0 and 1 (maximum
  principle);
* the four screenshots exist, have their sizes and are not blank; the saved
  state loads back without a VTK error.

And the committed files are what the script makes: the committed state lists
the same pipeline proxies and colour maps as the one made here, loads without
a VTK error and computes the same flat, Hodge parts and temperature (it needs
no data file: every source is ParaView's); docs/images/volume_session_*.png are
the same images by name and size (pixels are not compared).

Environment: VTKDEC_PLUGIN (DECPlugin.so), VTKDEC_SOURCE_DIR (the source tree).
Each check prints PASS, FAIL or SKIP; the exit code is 1 when any check failed.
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
from scipy import sparse
from scipy.sparse import csgraph
from scipy.sparse import linalg as sparse_linalg

from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader

from guitest import screenshot_stats  # next to this file

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.normpath(
    os.path.join(HERE, os.pardir, os.pardir))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    SOURCE_DIR, "build", "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")

SCRIPT = os.path.join(SOURCE_DIR, "Python", "examples", "paraview_volume_session.py")
COMMITTED_STATE = os.path.join(SOURCE_DIR, "Python", "examples", "paraview_volume_session.pvsm")
COMMITTED_IMAGES = os.path.join(SOURCE_DIR, "docs", "images")
# The screenshots of section 8, at the script's default sizes.
SCREENSHOTS = {"topology": (800, 600), "flow": (800, 600), "hodge": (1200, 450),
               "poisson": (800, 600)}
TUNNEL_RADIUS = 3.0   # the Clip's cylinder
WALL_RADIUS = 3.1     # the WallTemperature Calculator: 1 where r < 3.1
LOOPS = (4, 6, 8)     # the squares |x|, |y| = k of the CIRCULATION_k facts
EDGE_PAIRS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
TIMEOUT = 240

results = []


def flow_field(P):
    """The Calculator's flow: a vortex of speed 1 about z, a point source of strength 4
    at the origin, a uniform flow 0.5 along x."""
    x, y = P[:, 0], P[:, 1]
    rho = np.hypot(x, y)
    r = np.linalg.norm(P, axis=1)
    vortex = np.stack([-y / rho, x / rho, np.zeros_like(x)], axis=1)
    return vortex + 4.0 * P / r[:, None] ** 3 + np.array([0.5, 0.0, 0.0])


def check(name, func, *args):
    try:
        detail = func(*args)
        results.append((name, "PASS"))
        print("PASS %s %s" % (name, detail or ""))
    except Exception as exc:  # noqa: BLE001 - report every failure, keep going
        results.append((name, "FAIL"))
        print("FAIL %s: %s" % (name, exc))
        traceback.print_exc(file=sys.stdout)
    sys.stdout.flush()


def close(actual, expected, tol, what):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    if actual.shape != expected.shape:
        raise AssertionError("%s: shape %s, expected %s" % (what, actual.shape, expected.shape))
    err = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    if not err <= tol:
        raise AssertionError("%s: max error %.3g > %.3g" % (what, err, tol))
    return err


def one(facts, name, kind=float):
    if name not in facts:
        raise AssertionError("the script printed no %s" % name)
    values = facts[name][-1]
    return [kind(v) for v in values] if len(values) > 1 else kind(values[0])


# --------------------------------------------------------------------------
# Independent references (numpy / scipy from points and tetrahedra)
# --------------------------------------------------------------------------
class Grid:
    """Edges, triangles, boundary, d0, d1, the barycentric *1 and the P1 stiffness of a
    grid of tetrahedra, with the DEC orderings (lexicographic, i < j < k)."""

    def __init__(self, points, tets):
        self.P = np.asarray(points, dtype=float)
        self.tets = np.asarray(tets, dtype=np.int64)
        self.V, self.T = len(self.P), len(self.tets)
        pairs = np.concatenate([self.tets[:, list(p)] for p in EDGE_PAIRS])
        self.edges = np.unique(np.sort(pairs, axis=1), axis=0)
        self.E = len(self.edges)
        self.edge_key = self.edges[:, 0] * self.V + self.edges[:, 1]
        faces = np.sort(np.concatenate([self.tets[:, [1, 2, 3]], self.tets[:, [0, 2, 3]],
                                        self.tets[:, [0, 1, 3]], self.tets[:, [0, 1, 2]]]),
                        axis=1)
        self.triangles, count = np.unique(faces, axis=0, return_counts=True)
        self.F = len(self.triangles)
        self.boundary_triangles = self.triangles[count == 1]
        self.boundary_vertex = np.zeros(self.V, dtype=bool)
        self.boundary_vertex[self.boundary_triangles.ravel()] = True

        rows = np.repeat(np.arange(self.E), 2)
        self.d0 = sparse.csr_matrix((np.tile([-1.0, 1.0], self.E), (rows, self.edges.ravel())),
                                    shape=(self.E, self.V))
        t = self.triangles
        cols = np.concatenate([self.edge_index(t[:, 0], t[:, 1]), self.edge_index(t[:, 1], t[:, 2]),
                               self.edge_index(t[:, 0], t[:, 2])])
        signs = np.concatenate([np.ones(self.F), np.ones(self.F), -np.ones(self.F)])
        self.d1 = sparse.csr_matrix((signs, (np.tile(np.arange(self.F), 3), cols)),
                                    shape=(self.F, self.E))

        x = self.P[self.tets]
        sides = x[:, 1:, :] - x[:, :1, :]
        self.volume = np.linalg.det(sides) / 6.0
        inverse = np.linalg.inv(sides)
        grads = np.zeros((self.T, 4, 3))
        grads[:, 1:, :] = np.transpose(inverse, (0, 2, 1))
        grads[:, 0, :] = -grads[:, 1:, :].sum(axis=1)
        local = np.abs(self.volume)[:, None, None] * np.einsum("tai,tbi->tab", grads, grads)
        self.K = sparse.csr_matrix((local.ravel(), (np.repeat(self.tets, 4, axis=1).ravel(),
                                                    np.tile(self.tets, (1, 4)).ravel())),
                                   shape=(self.V, self.V))
        # Barycentric *1: per tetrahedron, the dual face of edge ab is the two triangles
        # (midpoint of ab, centroid of a face at ab, centroid); *1 = its area / |ab|.
        centroid = x.mean(axis=1)
        self.star1 = np.zeros(self.E)
        for a, b in EDGE_PAIRS:
            mid = 0.5 * (x[:, a] + x[:, b])
            area = np.zeros(self.T)
            for k in (k for k in range(4) if k not in (a, b)):
                face = (x[:, a] + x[:, b] + x[:, k]) / 3.0
                area += 0.5 * np.linalg.norm(np.cross(face - mid, centroid - mid), axis=1)
            length = np.linalg.norm(x[:, b] - x[:, a], axis=1)
            i, j = self.tets[:, a], self.tets[:, b]
            np.add.at(self.star1, self.edge_index(np.minimum(i, j), np.maximum(i, j)),
                      area / length)

    def edge_index(self, i, j):
        key = np.asarray(i) * self.V + np.asarray(j)
        index = np.searchsorted(self.edge_key, key)
        if not np.all(self.edge_key[np.minimum(index, self.E - 1)] == key):
            raise AssertionError("an edge is not in the table")
        return index

    def inner(self, a, b):
        return float(np.sum(self.star1 * a * b))

    def norm(self, a):
        return math.sqrt(max(self.inner(a, a), 0.0))

    def trapezoid(self, X):
        i, j = self.edges[:, 0], self.edges[:, 1]
        return np.einsum("ei,ei->e", 0.5 * (X[i] + X[j]), self.P[j] - self.P[i])

    def components(self):
        graph = sparse.coo_matrix((np.ones(self.E), (self.edges[:, 0], self.edges[:, 1])),
                                  shape=(self.V, self.V))
        used = np.unique(self.tets)
        count, labels = csgraph.connected_components(graph, directed=False)
        return len(np.unique(labels[used]))

    def boundary_surface(self):
        """(components, Euler characteristic) of the boundary triangles, joined by edges."""
        b = self.boundary_triangles
        sides = np.sort(np.concatenate([b[:, [0, 1]], b[:, [1, 2]], b[:, [0, 2]]]), axis=1)
        edges, inverse = np.unique(sides, axis=0, return_inverse=True)
        inverse = inverse.ravel()
        n = len(b)
        owner = np.tile(np.arange(n), 3)
        # triangles sharing an edge: triangle -> edge incidence, then B B^T
        incidence = sparse.csr_matrix((np.ones(3 * n), (owner, inverse)), shape=(n, len(edges)))
        count, _ = csgraph.connected_components(incidence @ incidence.T, directed=False)
        chi = len(np.unique(b)) - len(edges) + n
        return count, chi

    def harmonic_about_z(self):
        """A harmonic 1-form of the grid: zeta = the wrapped increments of the angle about
        the z axis (closed where no triangle surrounds the axis, circulation 2 pi around
        it), made co-closed: h0 = zeta - d0 a, (d0^T *1 d0) a = d0^T *1 zeta."""
        theta = np.arctan2(self.P[:, 1], self.P[:, 0])
        zeta = theta[self.edges[:, 1]] - theta[self.edges[:, 0]]
        zeta = (zeta + np.pi) % (2 * np.pi) - np.pi
        s1 = sparse.diags(self.star1)
        L = (self.d0.T @ s1 @ self.d0).tocsc()[1:, 1:]
        a = np.concatenate([[0.0], sparse_linalg.spsolve(L, (self.d0.T @ (self.star1 * zeta))[1:])])
        return zeta, zeta - self.d0 @ a


def square_loop(k):
    """The grid points of the square |x|, |y| = k, z = 0, counter-clockwise about +z,
    closed (the last point is the first)."""
    corners = [(k, -k), (k, k), (-k, k), (-k, -k), (k, -k)]
    loop = []
    for (x0, y0), (x1, y1) in zip(corners[:-1], corners[1:]):
        for s in range(2 * k):
            loop.append((x0 + (x1 - x0) * s / (2 * k), y0 + (y1 - y0) * s / (2 * k), 0.0))
    loop.append(loop[0])
    return np.array(loop)


# --------------------------------------------------------------------------
# Running pvpython
# --------------------------------------------------------------------------
def pvpython_command():
    """pvpython on this process's display (ctest gives each test its own Xvfb), or
    under xvfb-run when there is none (-noreset: see Testing/CMakeLists.txt)."""
    pvpython = shutil.which("pvpython")
    if pvpython is None:
        raise AssertionError("pvpython not found on PATH")
    if os.environ.get("DISPLAY"):
        return [pvpython, "--dr"]
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        raise AssertionError("no DISPLAY and no xvfb-run to render the screenshots")
    return [xvfb, "-a", "-s", "-screen 0 1280x1024x24 -noreset", pvpython, "--dr"]


def run_pvpython(arguments, folder, log_name):
    """Run pvpython on arguments in folder; return (output, None) or (None, error)."""
    env = dict(os.environ, VTKDEC_PLUGIN=PLUGIN)
    path = os.path.join(folder, log_name)
    with open(path, "w") as log:
        proc = subprocess.Popen(pvpython_command() + arguments, env=env, cwd=folder, stdout=log,
                                stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            code = proc.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            code = "killed after %d s" % TIMEOUT
    with open(path) as handle:
        output = handle.read()
    errors = [line for line in output.splitlines() if "ERR|" in line or "Traceback" in line]
    if code != 0:
        return None, "pvpython %s exited with %s:\n%s" % (
            os.path.basename(arguments[0]), code, "\n".join(output.splitlines()[-40:]))
    if errors:
        return None, "pvpython %s reported errors: %s" % (os.path.basename(arguments[0]),
                                                          errors[:3])
    return output, None


def dump(jobs):
    """pvpython side: for each (state, output), LoadState, update every source, render
    every view, save the arrays the checks need (and every VTK error) in output."""
    from paraview.simple import Delete, GetRenderViews, LoadPlugin, ResetSession
    from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

    errors = []

    def on_error(caller, event, data=None):
        errors.append(str(data))

    on_error.CallDataType = "string0"
    vtkOutputWindow.GetInstance().AddObserver(vtkCommand.ErrorEvent, on_error)
    for index, (state, output) in enumerate(jobs):
        if index:
            # A render view left at ResetSession or at exit makes the X server report
            # GLXBadContext and the process exit with 1.
            for view in GetRenderViews():
                Delete(view)
            ResetSession()
        del errors[:]
        LoadPlugin(PLUGIN, remote=False, ns=globals())
        try:
            saved = dump_state(state)
        except Exception:  # noqa: BLE001 - reported to the judging process
            saved = {}
            errors.append(traceback.format_exc())
        saved["errors"] = np.array(errors, dtype=str)
        np.savez(output, **saved)
        print("DUMPED %s: %d VTK errors" % (state, len(errors)))
    for view in GetRenderViews():
        Delete(view)


def dump_state(state):
    from paraview import servermanager
    from paraview.simple import FindSource, GetRenderViews, GetSources, LoadState, Render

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
        return servermanager.Fetch(proxy)

    def values(attributes, name):
        array = attributes.GetArray(name)
        if array is None:
            raise AssertionError("no array %s" % name)
        return numpy_support.vtk_to_numpy(array).copy()

    saved = {"sources": np.array(sorted(name for name, _ in sources))}
    topology = output_of("DECVolumeTopology1")
    cells = topology.GetCells()
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
    if not np.all(np.diff(offsets) == 4):
        raise AssertionError("the clipped grid is not all tetrahedra")
    types = {topology.GetCellType(c) for c in range(topology.GetNumberOfCells())}
    if types != {10}:
        raise AssertionError("cell types %s, not only VTK_TETRA (10)" % sorted(types))
    saved["points"] = numpy_support.vtk_to_numpy(topology.GetPoints().GetData()).astype(float)
    saved["tets"] = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 4).copy()
    for name in ("BettiNumbers", "EulerCharacteristic", "BoundaryComponents"):
        saved[name] = values(topology.GetFieldData(), name)
    hodge = output_of("DECVolumeHodgeDecomposition1")
    saved["Flow"] = values(hodge.GetPointData(), "Flow")
    saved["ExactPotential"] = values(hodge.GetPointData(), "ExactPotential")
    for name in ("DECEdges", "Flat", "Exact", "Coexact", "Harmonic", "HarmonicDimension",
                 "ExactNorm", "CoexactNorm", "HarmonicNorm"):
        saved[name] = values(hodge.GetFieldData(), name)
    poisson = output_of("DECVolumePoissonSolve1")
    for name in ("Temperature", "WallTemperature"):
        saved[name] = values(poisson.GetPointData(), name)
    saved["NumberOfFixedPoints"] = values(poisson.GetFieldData(), "NumberOfFixedPoints")
    return saved


def load_states(states, folder):
    """Load each {label: state file} in one fresh pvpython (this file with --dump);
    return {label: the saved arrays, or an error message}."""
    labels = sorted(states)
    arguments = [os.path.abspath(__file__), "--dump"]
    for label in labels:
        arguments += [states[label], os.path.join(folder, "reloaded_%s.npz" % label)]
    _, error = run_pvpython(arguments, folder, "reload.log")
    outcome = {}
    for label in labels:
        output = os.path.join(folder, "reloaded_%s.npz" % label)
        if not os.path.isfile(output):
            outcome[label] = error or "no %s" % output
            continue
        with np.load(output, allow_pickle=False) as saved:
            loaded = {key: saved[key] for key in saved.files}
        if loaded["errors"].size:
            outcome[label] = "loading %s gave errors: %s" % (states[label],
                                                            list(loaded["errors"][:2]))
        else:
            outcome[label] = loaded
    return outcome


def image_size(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return tuple(reader.GetOutput().GetDimensions()[:2])


def pipeline_of(state_file):
    """[(registration name, group, type)] of the state's sources, and its colour maps."""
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


# --------------------------------------------------------------------------
# The checks
# --------------------------------------------------------------------------
def check_facts(facts, folder):
    def screenshots():
        printed = sorted(os.path.basename(p[0]) for p in facts.get("SCREENSHOT", []))
        expected = sorted("volume_session_%s.png" % name for name in SCREENSHOTS)
        if printed != expected:
            raise AssertionError("screenshots %s, expected %s" % (printed, expected))
        stats = []
        for name, size in sorted(SCREENSHOTS.items()):
            path = os.path.join(folder, "volume_session_%s.png" % name)
            width, height, covered, colours = screenshot_stats(path)
            if (width, height) != size or covered < 0.05 or colours < 20:
                raise AssertionError("%s looks wrong: %dx%d, %.3f covered, %d colours"
                                     % (name, width, height, covered, colours))
            stats.append("%s %.0f%%/%d" % (name, 100 * covered, colours))
        return "(" + ", ".join(stats) + ")"

    check("session.screenshots", screenshots)


def check_reloaded(facts, loaded):
    grid = Grid(loaded["points"], loaded["tets"])
    P = grid.P
    references = {}

    def topology():
        chi = grid.V - grid.E + grid.F - grid.T
        b0 = grid.components()
        boundary_components, boundary_chi = grid.boundary_surface()
        b3 = 0  # every component of a clipped box has a boundary
        b2 = boundary_components - b0
        b1 = b0 + b2 - b3 - chi
        if 2 * chi != boundary_chi:
            raise AssertionError("chi %d, chi(boundary) %d: not a 3-manifold with boundary"
                                 % (chi, boundary_chi))
        if [b0, b1, b2, b3] != [1, 1, 0, 0] or boundary_chi != 0:
            raise AssertionError("reference Betti numbers %s, boundary chi %d: the Clip made "
                                 "no tunnel" % ([b0, b1, b2, b3], boundary_chi))
        rho = np.hypot(P[grid.tets][..., 0], P[grid.tets][..., 1]).max(axis=1)
        if not np.all(rho > TUNNEL_RADIUS - 1e-9):
            raise AssertionError("a tetrahedron lies inside the cylinder r < %g" % TUNNEL_RADIUS)
        for name, value in (("POINTS", grid.V), ("EDGES", grid.E), ("TRIANGLES", grid.F),
                            ("TETRAHEDRA", grid.T), ("EULER_CHARACTERISTIC", chi),
                            ("BOUNDARY_COMPONENTS", boundary_components),
                            ("BOUNDARY_TRIANGLES", len(grid.boundary_triangles))):
            if one(facts, name, int) != value:
                raise AssertionError("%s %d, the grid has %d"
                                     % (name, one(facts, name, int), value))
        if one(facts, "BETTI_NUMBERS", int) != [b0, b1, b2, b3]:
            raise AssertionError("BETTI_NUMBERS %s, reference %s"
                                 % (one(facts, "BETTI_NUMBERS", int), [b0, b1, b2, b3]))
        close(loaded["BettiNumbers"].ravel(), [b0, b1, b2, b3], 0, "BettiNumbers in the state")
        close(loaded["EulerCharacteristic"].ravel(), [chi], 0, "EulerCharacteristic in the state")
        references["b1"] = b1
        return "(V %d E %d F %d T %d, chi %d, boundary: %d torus, b = %d %d %d %d)" % (
            grid.V, grid.E, grid.F, grid.T, chi, boundary_components, b0, b1, b2, b3)

    def flat():
        close(loaded["Flow"], flow_field(P), 1e-12, "Flow vs the formula")
        close(loaded["DECEdges"].reshape(-1, 2), grid.edges, 0, "DECEdges vs the edge table")
        close(loaded["Flat"], grid.trapezoid(flow_field(P)), 1e-12, "Flat vs the trapezoid rule")
        if one(facts, "FLAT_EDGES", int) != grid.E:
            raise AssertionError("FLAT_EDGES %d, E %d" % (one(facts, "FLAT_EDGES", int), grid.E))
        return "(E %d)" % grid.E

    def hodge():
        omega, exact, coexact, harmonic = (loaded[n] for n in ("Flat", "Exact", "Coexact",
                                                               "Harmonic"))
        scale = np.abs(omega).max()
        residual = np.abs(exact + coexact + harmonic - omega).max()
        close(residual, 0.0, 1e-12 * scale, "max |exact + coexact + harmonic - flat|")
        close(one(facts, "HODGE_RESIDUAL"), residual, 1e-12 * scale, "HODGE_RESIDUAL")
        close(exact, grid.d0 @ loaded["ExactPotential"], 1e-10 * scale, "exact vs d0 alpha")
        curl = np.abs(grid.d1 @ omega).max()
        divergence = np.abs(grid.d0.T @ (grid.star1 * omega)).max()
        for part, name in ((exact, "exact"), (harmonic, "harmonic")):
            close(grid.d1 @ part, np.zeros(grid.F), 1e-9 * curl, "d1 %s" % name)
        for part, name in ((coexact, "coexact"), (harmonic, "harmonic")):
            close(grid.d0.T @ (grid.star1 * part), np.zeros(grid.V), 1e-9 * divergence,
                  "d0^T *1 %s" % name)
        norm = grid.norm(omega)
        for a, b, what in ((exact, coexact, "exact.coexact"), (exact, harmonic, "exact.harmonic"),
                           (coexact, harmonic, "coexact.harmonic")):
            close(grid.inner(a, b), 0.0, 1e-9 * norm ** 2, "<%s>_*1" % what)
        for part, name in ((exact, "EXACT"), (coexact, "COEXACT"), (harmonic, "HARMONIC")):
            close(one(facts, "HODGE_%s_NORM" % name), grid.norm(part), 1e-9 * norm,
                  "HODGE_%s_NORM vs sqrt(x^T *1 x)" % name)
            close(loaded[name.capitalize() + "Norm"].ravel(), [grid.norm(part)], 1e-9 * norm,
                  "%sNorm in the state" % name.capitalize())
        # Each part is a substantial share of the flow: the field was chosen so.
        for part, name in ((exact, "exact"), (coexact, "coexact"), (harmonic, "harmonic")):
            if not grid.norm(part) > 0.2 * norm:
                raise AssertionError("the %s part has norm %.3g of %.3g" % (name, grid.norm(part),
                                                                            norm))
        dimension = one(facts, "HARMONIC_DIMENSION", int)
        if dimension != references.get("b1") or loaded["HarmonicDimension"].ravel()[0] != dimension:
            raise AssertionError("HARMONIC_DIMENSION %d, reference b1 %s"
                                 % (dimension, references.get("b1")))
        # The harmonic part is the projection of the flat on the harmonic 1-form h0.
        zeta, h0 = grid.harmonic_about_z()
        close(grid.d1 @ zeta, np.zeros(grid.F), 1e-12, "d1 of the angle increments")
        coefficient = grid.inner(omega, h0) / grid.inner(h0, h0)
        close(harmonic, coefficient * h0, 1e-8 * scale,
              "Harmonic vs the projection on the angle's harmonic form")
        references["circulation"] = 2 * math.pi * coefficient
        return "(|flat| %.4g = sqrt(%.4g^2 + %.4g^2 + %.4g^2), harmonic = %.5g h0)" % (
            norm, grid.norm(exact), grid.norm(coexact), grid.norm(harmonic), coefficient)

    def circulation():
        if "circulation" not in references:
            raise AssertionError("no harmonic reference (the hodge check failed)")
        ids = {tuple(np.rint(p).astype(int)): i for i, p in enumerate(P) if abs(p[2]) < 1e-12}
        forms = [loaded[n] for n in ("Flat", "Exact", "Coexact", "Harmonic")]
        printed_flats = []
        for k in LOOPS:
            loop = square_loop(k)
            X = flow_field(loop)
            reference = float(np.sum(0.5 * (X[1:] + X[:-1]) * np.diff(loop, axis=0)))
            # The loop's edges in the grid (cube edges, which every tetrahedralization of
            # the Wavelet's cubes has) and the sums of the four 1-forms along them.
            a = np.array([ids[tuple(np.rint(q).astype(int))] for q in loop])
            i, j = a[:-1], a[1:]
            sign = np.where(i < j, 1.0, -1.0)
            rows = grid.edge_index(np.minimum(i, j), np.maximum(i, j))
            flat_sum, exact_sum, coexact_sum, harmonic_sum = (float(np.sum(sign * f[rows]))
                                                              for f in forms)
            tol = 1e-12 * len(rows) * np.abs(forms[0]).max()
            close(flat_sum, reference, tol,
                  "flat circulation on |x|,|y| = %d vs the trapezoid rule of the flow" % k)
            close(exact_sum, 0.0, tol, "exact circulation on k = %d" % k)
            close(harmonic_sum, references["circulation"], 1e-8 * abs(reference),
                  "harmonic circulation on k = %d vs 2 pi x its coefficient" % k)
            # The printed facts (10 significant digits) are these sums.
            printed = one(facts, "CIRCULATION_%d" % k)
            close(printed, [flat_sum, exact_sum, coexact_sum, harmonic_sum],
                  1e-9 * abs(reference), "CIRCULATION_%d vs the sums along the loop" % k)
            printed_flats.append("k %d: flat %.4g coexact %.4g" % (k, flat_sum, coexact_sum))
        return "(harmonic %.5g on every square; %s)" % (
            references["circulation"], ", ".join(printed_flats))

    def poisson():
        u = loaded["Temperature"]
        rho = np.hypot(P[:, 0], P[:, 1])
        wall = (rho < WALL_RADIUS).astype(float)
        close(loaded["WallTemperature"], wall, 0, "WallTemperature vs r < %g" % WALL_RADIUS)
        bound = grid.boundary_vertex
        inner = ~bound
        close(u[bound], wall[bound], 1e-12, "Temperature held on the boundary")
        K = grid.K.tocsr()
        reference = wall.copy()
        reference[inner] = sparse_linalg.spsolve(K[inner][:, inner].tocsc(),
                                                 -(K[inner][:, bound] @ wall[bound]))
        close(u, reference, 1e-9, "Temperature vs the P1 solve of Delta u = 0")
        if u.min() < -1e-12 or u.max() > 1 + 1e-12:
            raise AssertionError("temperature outside [0, 1]: [%g, %g]" % (u.min(), u.max()))
        close(one(facts, "POISSON_RANGE"), [u.min(), u.max()], 1e-12, "POISSON_RANGE")
        fixed = int(bound.sum())
        if one(facts, "POISSON_FIXED_POINTS", int) != fixed or \
                int(loaded["NumberOfFixedPoints"].ravel()[0]) != fixed:
            raise AssertionError("POISSON_FIXED_POINTS %d, %d boundary vertices"
                                 % (one(facts, "POISSON_FIXED_POINTS", int), fixed))
        middle = np.abs(P[:, 2]) < 1e-9
        return "(%d fixed, %d held at 1; on z = 0 u = %.3f at r = 4, %.3f at r = 6)" % (
            fixed, int(wall[bound].sum()),
            float(u[middle & (np.abs(rho - 4) < 1e-9)].mean()),
            float(u[middle & (np.abs(rho - 6) < 1e-9)].mean()))

    check("reloaded.topology", topology)
    check("reloaded.flow_and_flat", flat)
    check("reloaded.hodge_decomposition", hodge)
    check("reloaded.circulation", circulation)
    check("reloaded.poisson", poisson)


# --------------------------------------------------------------------------
def main():
    for path, what in ((PLUGIN, "plugin (set VTKDEC_PLUGIN)"), (SCRIPT, "session script")):
        if not os.path.isfile(path):
            print("FAIL: %s not found at %s" % (what, path))
            return 1
    scratch = tempfile.mkdtemp(prefix="vtkdec_volume_session_")
    try:
        state = os.path.join(scratch, "paraview_volume_session.pvsm")
        output, error = run_pvpython([SCRIPT, "--output", scratch, "--state-file", state],
                                     scratch, "session.log")

        def session():
            if error:
                raise AssertionError(error)
            if not os.path.isfile(state):
                raise AssertionError("no state file %s" % state)

        check("session.replays", session)
        facts = {}
        for line in (output or "").splitlines():
            match = re.match(r"^([A-Z][A-Z0-9_]*) (.+)$", line)
            if match:
                facts.setdefault(match.group(1), []).append(match.group(2).split())
        if output:
            check_facts(facts, scratch)
        states = {}
        if os.path.isfile(state):
            states["session"] = state
        if os.path.isfile(COMMITTED_STATE):
            states["committed"] = COMMITTED_STATE
        loaded = load_states(states, scratch) if states else {}

        def state_reloads():
            result = loaded.get("session", "not loaded")
            if isinstance(result, str):
                raise AssertionError(result)
            return "(%d sources re-executed)" % len(result["sources"])

        check("session.state_reloads", state_reloads)
        if output and not isinstance(loaded.get("session", ""), str):
            check_reloaded(facts, loaded["session"])

        def committed_state():
            if not os.path.isfile(COMMITTED_STATE):
                raise AssertionError("no committed state %s" % COMMITTED_STATE)
            if not os.path.isfile(state):
                raise AssertionError("no state was made to compare with")
            committed, produced = pipeline_of(COMMITTED_STATE), pipeline_of(state)
            if committed[0] != produced[0]:
                raise AssertionError("the committed state's pipeline %s differs from the "
                                     "script's %s" % (committed[0], produced[0]))
            if committed[1] != produced[1]:
                raise AssertionError("colour maps %s in the committed state, %s made"
                                     % (committed[1], produced[1]))
            return "(%d proxies, %d colour maps)" % (len(committed[0]), len(committed[1]))

        def committed_state_computes():
            result, made = loaded.get("committed", "not loaded"), loaded.get("session")
            if isinstance(result, str):
                raise AssertionError(result)
            if made is None or isinstance(made, str):
                raise AssertionError("the session's state did not load: nothing to compare")
            for name in ("tets", "Flat", "Exact", "Coexact", "Harmonic", "Temperature"):
                if result[name].shape != made[name].shape:
                    raise AssertionError("%s: shape %s committed, %s made" % (
                        name, result[name].shape, made[name].shape))
                close(result[name], made[name], 1e-9 * max(1.0, np.abs(made[name]).max()),
                      "%s of the committed state vs the script's" % name)
            return "(%d sources re-executed, same grid and results)" % len(result["sources"])

        def committed_images():
            committed = sorted(os.path.basename(p) for p in
                               glob.glob(os.path.join(COMMITTED_IMAGES, "volume_session_*.png")))
            expected = sorted("volume_session_%s.png" % name for name in SCREENSHOTS)
            if committed != expected:
                raise AssertionError("docs/images has %s, the script makes %s"
                                     % (committed, expected))
            total = 0
            for name, size in SCREENSHOTS.items():
                path = os.path.join(COMMITTED_IMAGES, "volume_session_%s.png" % name)
                total += os.path.getsize(path)
                if image_size(path) != size:
                    raise AssertionError("%s is %s, the script makes %s"
                                         % (name, image_size(path), size))
            if total > 1024 * 1024:
                raise AssertionError("the committed screenshots weigh %d KB" % (total // 1024))
            return "(%d images, %d KB)" % (len(committed), total // 1024)

        check("committed.state_structure", committed_state)
        check("committed.state_computes", committed_state_computes)
        check("committed.images", committed_images)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    failed = [name for name, status in results if status == "FAIL"]
    print("SUMMARY: %d passed, %d failed%s" % (
        len(results) - len(failed), len(failed), (": " + ", ".join(failed)) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--dump":  # --dump (STATE OUT.npz)...
        words = sys.argv[2:]
        dump([words[k:k + 2] for k in range(0, len(words), 2)])
        sys.exit(0)
    sys.stdout.flush()
    sys.exit(main())
