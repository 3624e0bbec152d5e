# SPDX-License-Identifier: BSD-3-Clause
"""The DEC volume filters in a pvpython pipeline, checked against references computed here.

Run as::

    xvfb-run -a pvpython --dr Testing/ParaView/test_pvpython_volume_pipeline.py

Environment: ``VTKDEC_PLUGIN`` (path of DECPlugin.so, default
``../../build/lib/paraview-plugins/DECPlugin/DECPlugin.so`` next to this file),
``VTKDEC_SOURCE_DIR`` (the source tree, for Plugin/DECFiltersMenu.xml) and
``PYTHONPATH`` with the build's ``python`` folder (for ``vtkdec``, whose fresh
instances give the C++ defaults the XML must repeat).

First the XML of the eleven "DEC Volume ..." proxies: labels, property names,
documentation, defaults against the getters of a fresh instance of each C++ class,
enumeration texts against the C++ enum codes, ranges the C++ setters accept, input
domains (grids of tetrahedra only), and their place at the end of Filters > DEC.
Then the pipeline a user builds in the GUI: Wavelet -> Tetrahedralize -> DEC Volume
Topology -> Calculators (a point vector field X = a rotation plus a gradient, a
linear function, r^2, constants) -> DEC Volume Flat -> DEC Volume Hodge
Decomposition -> DEC Volume Sharp of each part, and the other volume filters on the
same grid. Every reference (edges, triangles, volumes, barycentric gradients, the P1
stiffness and lumped mass, the barycentric *1, d0, d1, line integrals, fluxes, the
exact part of the decomposition by a scipy solve) is computed below with numpy and
scipy from the points and tetrahedra of the fetched Tetrahedralize output, never from
the library. Each check prints PASS or FAIL; the exit code is 1 when any check failed.
"""

import os
import sys
import traceback
import xml.etree.ElementTree as ElementTree

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg

from paraview.simple import (
    Calculator,
    Delete,
    LoadPlugin,
    Sphere,
    Tetrahedralize,
    Wavelet,
)
from paraview import servermanager
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkObject

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.normpath(
    os.path.join(HERE, os.pardir, os.pardir))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, "build", "lib", "paraview-plugins", "DECPlugin",
    "DECPlugin.so"))

# Public API: proxy name -> (label, C++ class, property names). pvpython names a
# filter after its label without spaces (DEC Volume de Rham: DECVolumedeRham).
PROXIES = {
    "DECVolumeTopology": ("DEC Volume Topology", "vtkDECVolumeTopology",
                          {"Input", "MaximumRankWork"}),
    "DECVolumeDualMesh": ("DEC Volume Dual Mesh", "vtkDECVolumeDualMesh",
                          {"Input", "DualType"}),
    "DECVolumeDeRham": ("DEC Volume de Rham", "vtkDECVolumeDeRham",
                        {"Input", "Degree", "UseInputArray", "Expression", "SelectInputArray",
                         "QuadraturePoints", "OutputArrayName"}),
    "DECVolumeExteriorDerivative": ("DEC Volume Exterior Derivative",
                                    "vtkDECVolumeExteriorDerivative",
                                    {"Input", "SelectInputArray", "Dual", "OutputArrayName"}),
    "DECVolumeHodgeStar": ("DEC Volume Hodge Star", "vtkDECVolumeHodgeStar",
                           {"Input", "SelectInputArray", "Inverse", "DualType",
                            "OutputArrayName"}),
    "DECVolumeLaplacian": ("DEC Volume Laplacian", "vtkDECVolumeLaplacian",
                           {"Input", "SelectInputArray", "Mass", "Formulation", "Weak",
                            "OutputArrayName"}),
    "DECVolumeSharp": ("DEC Volume Sharp", "vtkDECVolumeSharp",
                       {"Input", "SelectInputArray", "Location", "OutputArrayName"}),
    "DECVolumeFlat": ("DEC Volume Flat", "vtkDECVolumeFlat",
                      {"Input", "SelectInputArray", "OutputArrayName"}),
    "DECVolumeHeatSolve": ("DEC Volume Heat Solve", "vtkDECVolumeHeatSolve",
                           {"Input", "SelectInputArray", "Time", "NumberOfSteps",
                            "DiffusionCoefficient", "Scheme", "BoundaryCondition", "Mass",
                            "Formulation", "TimeScale", "OutputArrayName",
                            "KeepFactorizations"}),
    "DECVolumePoissonSolve": ("DEC Volume Poisson Solve", "vtkDECVolumePoissonSolve",
                              {"Input", "DirichletSelection", "SelectInputArray",
                               "DirichletValues", "FixedPoints", "BoundaryCondition", "Mass",
                               "Formulation", "OutputArrayName", "KeepFactorizations"}),
    "DECVolumeHodgeDecomposition": ("DEC Volume Hodge Decomposition",
                                    "vtkDECVolumeHodgeDecomposition",
                                    {"Input", "SelectInputArray", "DualType",
                                     "BoundaryCondition", "KeepFactorizations"}),
}

# C++ setters that have no XML property on purpose: a vtkIdList (the GUI's way to hold
# points is the Fixed Points mask).
NOT_IN_XML = {"vtkDECVolumePoissonSolve": {"SetDirichletPointIds"}}

# Enumeration texts -> the C++ enum constant each must set (the class attribute).
ENUMS = {
    "DECVolumeDualMesh": {"DualType": {"Barycentric": "BARYCENTRIC",
                                       "Circumcentric": "CIRCUMCENTRIC"}},
    "DECVolumeHodgeStar": {"DualType": {"Barycentric": "BARYCENTRIC",
                                        "Circumcentric": "CIRCUMCENTRIC"}},
    "DECVolumeLaplacian": {"Mass": {"Barycentric": "MASS_BARYCENTRIC",
                                    "Circumcentric": "MASS_CIRCUMCENTRIC"},
                           "Formulation": {"Cotan": "COTAN",
                                           "Barycentric DEC": "BARYCENTRIC_DEC"}},
    "DECVolumeSharp": {"Location": {"Tetrahedra": "TETRAHEDRA", "Vertices": "VERTICES",
                                    "Both": "BOTH"}},
    "DECVolumeHeatSolve": {"Scheme": {"Backward Euler": "BACKWARD_EULER",
                                      "Forward Euler": "FORWARD_EULER",
                                      "Crank-Nicolson": "CRANK_NICOLSON"},
                           "BoundaryCondition": {"Neumann": "NEUMANN",
                                                 "Dirichlet": "DIRICHLET"},
                           "Mass": {"Barycentric": "MASS_BARYCENTRIC",
                                    "Circumcentric": "MASS_CIRCUMCENTRIC"},
                           "Formulation": {"Cotan": "COTAN",
                                           "Barycentric DEC": "BARYCENTRIC_DEC"},
                           "TimeScale": {"Volume": "TIME_VOLUME", "Absolute": "TIME_ABSOLUTE"}},
    "DECVolumePoissonSolve": {"BoundaryCondition": {"Neumann": "NEUMANN",
                                                    "Dirichlet": "DIRICHLET"},
                              "Mass": {"Barycentric": "MASS_BARYCENTRIC",
                                       "Circumcentric": "MASS_CIRCUMCENTRIC"},
                              "Formulation": {"Cotan": "COTAN",
                                              "Barycentric DEC": "BARYCENTRIC_DEC"}},
    "DECVolumeHodgeDecomposition": {"DualType": {"Barycentric": "BARYCENTRIC",
                                                 "Circumcentric": "CIRCUMCENTRIC"},
                                    "BoundaryCondition": {"Absolute": "BOUNDARY_ABSOLUTE",
                                                          "Relative": "BOUNDARY_RELATIVE"}},
    "DECVolumeDeRham": {"Degree": {"0-form (point values)": 0, "1-form (edge integrals)": 1,
                                   "2-form (triangle fluxes)": 2,
                                   "3-form (tetrahedron integrals)": 3}},
}

# The filters with the Edges and Triangles output ports (vtkDECVolumeAlgorithm).
THREE_PORTS = {"DECVolumeDeRham", "DECVolumeExteriorDerivative", "DECVolumeHodgeStar",
               "DECVolumeFlat", "DECVolumeHodgeDecomposition"}

EXTENT = 4  # Wavelet WholeExtent [-4, 4]^3: 729 points, 2560 tetrahedra
EDGE_PAIRS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


# --------------------------------------------------------------------------
# Independent reference geometry (numpy and scipy only)
# --------------------------------------------------------------------------
class Grid:
    """Points, tetrahedra and the DEC quantities of a grid of tetrahedra, in numpy."""

    def __init__(self, grid):
        self.P = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
        cells = grid.GetCells()
        offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
        if not np.all(np.diff(offsets) == 4):
            raise AssertionError("reference grid is not all tetrahedra")
        self.tets = numpy_support.vtk_to_numpy(
            cells.GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
        self.V, self.T = len(self.P), len(self.tets)

        pairs = np.concatenate([self.tets[:, list(p)] for p in EDGE_PAIRS])
        self.edges = np.unique(np.sort(pairs, axis=1), axis=0)
        self.E = len(self.edges)
        faces = np.sort(np.concatenate([self.tets[:, [1, 2, 3]], self.tets[:, [0, 2, 3]],
                                        self.tets[:, [0, 1, 3]], self.tets[:, [0, 1, 2]]]),
                        axis=1)
        self.triangles, face_count = np.unique(faces, axis=0, return_counts=True)
        self.F = len(self.triangles)
        self.boundary_triangles = self.triangles[face_count == 1]
        self.boundary_vertex = np.zeros(self.V, dtype=bool)
        self.boundary_vertex[self.boundary_triangles.ravel()] = True

        # Edge index of every (i, j), i < j.
        self.edge_key = self.edges[:, 0] * self.V + self.edges[:, 1]

        # d0 (E x V) and d1 (F x E): boundary of [i, j, k] = [j, k] - [i, k] + [i, j].
        rows = np.repeat(np.arange(self.E), 2)
        self.d0 = sparse.csr_matrix(
            (np.tile([-1.0, 1.0], self.E), (rows, self.edges.ravel())), shape=(self.E, self.V))
        tri = self.triangles
        cols = np.concatenate([self.edge_index(tri[:, 0], tri[:, 1]),
                               self.edge_index(tri[:, 1], tri[:, 2]),
                               self.edge_index(tri[:, 0], tri[:, 2])])
        signs = np.concatenate([np.ones(self.F), np.ones(self.F), -np.ones(self.F)])
        self.d1 = sparse.csr_matrix((signs, (np.tile(np.arange(self.F), 3), cols)),
                                    shape=(self.F, self.E))

        # Signed volumes and gradients of the barycentric coordinates of every tetrahedron.
        x = self.P[self.tets]                                   # T x 4 x 3
        edges = x[:, 1:, :] - x[:, :1, :]                       # rows p_k - p_0
        self.volume = np.linalg.det(edges) / 6.0
        inverse = np.linalg.inv(edges)                          # columns grad l_1..l_3
        grads = np.zeros((self.T, 4, 3))
        grads[:, 1:, :] = np.transpose(inverse, (0, 2, 1))
        grads[:, 0, :] = -grads[:, 1:, :].sum(axis=1)
        self.grad = grads
        self.centroid = x.mean(axis=1)

        # P1 stiffness K_ab = sum_t |V_t| grad l_a . grad l_b and the lumped mass |V_t| / 4.
        local = np.abs(self.volume)[:, None, None] * np.einsum("tai,tbi->tab", grads, grads)
        a_index = np.repeat(self.tets, 4, axis=1).ravel()
        b_index = np.tile(self.tets, (1, 4)).ravel()
        self.K = sparse.csr_matrix((local.ravel(), (a_index, b_index)),
                                   shape=(self.V, self.V))
        self.mass = np.zeros(self.V)
        np.add.at(self.mass, self.tets.ravel(), np.repeat(np.abs(self.volume) / 4.0, 4))

        # Barycentric *1: in each tetrahedron the dual face of edge ab is the triangles
        # (midpoint of ab, centroid of a face at ab, centroid of the tetrahedron); *1 is
        # their area over |ab|.
        self.star1_barycentric = np.zeros(self.E)
        for a, b in EDGE_PAIRS:
            c, d = [k for k in range(4) if k not in (a, b)]
            mid = 0.5 * (x[:, a] + x[:, b])
            area = np.zeros(self.T)
            for k in (c, d):
                face = (x[:, a] + x[:, b] + x[:, k]) / 3.0
                area += 0.5 * np.linalg.norm(np.cross(face - mid, self.centroid - mid), axis=1)
            length = np.linalg.norm(x[:, b] - x[:, a], axis=1)
            i, j = self.tets[:, a], self.tets[:, b]
            np.add.at(self.star1_barycentric,
                      self.edge_index(np.minimum(i, j), np.maximum(i, j)), area / length)

    def edge_index(self, i, j):
        """Row of the edges (i, j), i < j, in the lexicographic edge table."""
        key = np.asarray(i) * self.V + np.asarray(j)
        index = np.searchsorted(self.edge_key, key)
        if not np.all(self.edge_key[np.minimum(index, self.E - 1)] == key):
            raise AssertionError("an edge is not in the table")
        return index

    def trapezoid(self, X):
        """(X_i + X_j) / 2 . (p_j - p_i) on every edge (exact for a linear field)."""
        i, j = self.edges[:, 0], self.edges[:, 1]
        return np.einsum("ei,ei->e", 0.5 * (X[i] + X[j]), self.P[j] - self.P[i])

    def whitney(self, w):
        """The Whitney field of the 1-form w at the centroids:
        sum over the edges (i, j), i < j, of w_ij (grad l_j - grad l_i) / 4."""
        out = np.zeros((self.T, 3))
        for a, b in EDGE_PAIRS:
            i, j = self.tets[:, a], self.tets[:, b]
            lo, hi = np.minimum(i, j), np.maximum(i, j)
            grad_lo = np.where((i < j)[:, None], self.grad[:, a], self.grad[:, b])
            grad_hi = np.where((i < j)[:, None], self.grad[:, b], self.grad[:, a])
            out += w[self.edge_index(lo, hi)][:, None] * (grad_hi - grad_lo) / 4.0
        return out

    def vertex_average(self, cell_vectors):
        """Per vertex the average of the vectors of its tetrahedra weighted by volume."""
        total = np.zeros((self.V, 3))
        weight = np.zeros(self.V)
        w = np.abs(self.volume)
        for k in range(4):
            np.add.at(total, self.tets[:, k], w[:, None] * cell_vectors)
            np.add.at(weight, self.tets[:, k], w)
        return total / weight[:, None]


# --------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------
def fetch(proxy, port=0):
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy, idx=port)
    if data is None:
        raise AssertionError("Fetch returned nothing")
    return data


def get_array(attributes, name, where):
    arr = attributes.GetArray(name) if attributes is not None else None
    if arr is None:
        have = [attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())]
        raise AssertionError("no %s array %r in the output (arrays: %s)" % (where, name, have))
    return numpy_support.vtk_to_numpy(arr).astype(float)


def point_array(data, name):
    return get_array(data.GetPointData(), name, "point")


def cell_array(data, name):
    return get_array(data.GetCellData(), name, "cell")


def field_array(data, name):
    return get_array(data.GetFieldData(), name, "field")


def close(actual, expected, tol, what):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    if actual.shape != expected.shape:
        raise AssertionError("%s: shape %s, expected %s" % (what, actual.shape, expected.shape))
    err = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    if not err <= tol:
        raise AssertionError("%s: max error %.3g > %.3g" % (what, err, tol))
    return err


def int_element(proxy, name):
    return int(proxy.GetProperty(name).SMProperty.GetElement(0))


def documented(item):
    doc = item.GetDocumentation()
    return bool(doc and doc.GetDescription() and doc.GetDescription().strip())


def python_name(name):
    """The pvpython function of a proxy: its label without spaces."""
    return PROXIES[name][0].replace(" ", "")


def own_setters(cls):
    """Set methods the class adds to vtkDECVolumeAlgorithm, without the SetXToY shortcuts."""
    import vtkdec
    names = set(dir(cls)) - set(dir(vtkdec.vtkDECVolumeAlgorithm))
    setters = {n for n in names if n.startswith("Set")}
    return {n for n in setters
            if not ("To" in n[3:] and any(n.startswith(s + "To") for s in setters))}


# --------------------------------------------------------------------------
# Checks
# --------------------------------------------------------------------------
def main():
    if not os.path.exists(PLUGIN):
        print("FAIL: plugin not found at %s (set VTKDEC_PLUGIN)" % PLUGIN)
        return 1
    try:
        import vtkdec
    except ImportError as exc:
        print("FAIL: cannot import vtkdec (PYTHONPATH=<build>/python): %s" % exc)
        return 1

    LoadPlugin(PLUGIN, remote=False, ns=globals())
    ns = globals()
    missing = [python_name(n) for n in PROXIES if python_name(n) not in ns]
    if missing:
        print("FAIL: the plugin did not define %s" % missing)
        return 1

    def make(name, **kwargs):
        return ns[python_name(name)](**kwargs)

    wavelet = Wavelet(WholeExtent=[-EXTENT, EXTENT] * 3)
    tetrahedralize = Tetrahedralize(Input=wavelet)
    grid = Grid(fetch(tetrahedralize))
    if grid.V != (2 * EXTENT + 1) ** 3 or grid.T == 0 or not np.all(grid.volume > 0):
        print("FAIL: unexpected reference grid: %d points, %d tetrahedra, volumes in [%g, %g]"
              % (grid.V, grid.T, grid.volume.min(), grid.volume.max()))
        return 1

    results = []

    def check(name, func):
        try:
            detail = func()
            results.append((name, True))
            print("PASS %s %s" % (name, detail or ""))
        except Exception as exc:  # noqa: BLE001 - report every failure, keep going
            results.append((name, False))
            print("FAIL %s: %s" % (name, exc))
            traceback.print_exc(file=sys.stdout)
        sys.stdout.flush()

    # --- XML against the C++ classes -----------------------------------------
    def xml_definitions():
        pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
        for name, (label, class_name, props) in PROXIES.items():
            proxy = make(name, Input=tetrahedralize)
            sm = proxy.SMProxy
            if sm.GetXMLName() != name or sm.GetXMLLabel() != label:
                raise AssertionError("%s: XML name %r, label %r (expected %r)"
                                     % (name, sm.GetXMLName(), sm.GetXMLLabel(), label))
            if pdm.GetProxyDefinition("filters", name) is None:
                raise AssertionError("no definition filters/%s" % name)
            if sm.GetClientSideObject().GetClassName() != class_name:
                raise AssertionError("%s makes a %s" % (name,
                                                        sm.GetClientSideObject().GetClassName()))
            have = set(proxy.ListProperties())
            if have != props:
                raise AssertionError("%s properties %s != %s" % (name, sorted(have), sorted(props)))
            hints = sm.GetHints()
            menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
            if menu is None or menu.GetAttribute("category") is not None:
                raise AssertionError("%s has no plain ShowInMenu hint" % name)
            if not documented(sm):
                raise AssertionError("%s has no documentation" % name)
            for prop_name in props:
                if not documented(proxy.GetProperty(prop_name).SMProperty):
                    raise AssertionError("%s.%s has no documentation" % (name, prop_name))
            ports = sm.GetNumberOfOutputPorts()
            if ports != (3 if name in THREE_PORTS else 1):
                raise AssertionError("%s has %d output ports" % (name, ports))
            if ports == 3 and [sm.GetOutputPortName(k) for k in range(3)] != \
                    ["Output", "Edges", "Triangles"]:
                raise AssertionError("%s output ports %s" % (
                    name, [sm.GetOutputPortName(k) for k in range(3)]))
            for prop_name in props - {"Input"}:
                sel = proxy.GetProperty(prop_name).SMProperty
                if sel.GetCommand() == "SetInputArrayToProcess" and sel.GetNumberOfElements() != 5:
                    raise AssertionError("%s.%s is not 5 elements" % (name, prop_name))
            Delete(proxy)
        return "(%d proxies)" % len(PROXIES)

    def xml_defaults():
        """Every XML property that calls a setter has the default of a fresh C++ instance's
        getter; every setter the class adds is an XML property (or listed in NOT_IN_XML)."""
        count = 0
        for name, (_, class_name, props) in PROXIES.items():
            cls = getattr(vtkdec, class_name)
            fresh = cls()
            proxy = make(name, Input=tetrahedralize)
            commands = set()
            for prop_name in props:
                prop = proxy.GetProperty(prop_name).SMProperty
                command = prop.GetCommand()
                commands.add(command)
                if command in ("SetInputConnection", "SetInputArrayToProcess",
                               "SetSelectionConnection"):
                    continue
                getter = getattr(fresh, "Get" + command[3:], None)
                if getter is None:
                    raise AssertionError("%s.%s: %s has no getter" % (name, prop_name, class_name))
                expected = getter()
                got = proxy.GetPropertyValue(prop_name)
                if isinstance(expected, str):
                    ok = got == expected
                elif isinstance(expected, float):
                    ok = abs(float(got) - expected) <= 1e-15 * max(1.0, abs(expected))
                else:
                    ok = int(prop.GetElement(0)) == int(expected)
                if not ok:
                    raise AssertionError("%s.%s default %r, the C++ default is %r"
                                         % (name, prop_name, got, expected))
                count += 1
            extra = own_setters(cls) - commands - NOT_IN_XML.get(class_name, set())
            if extra:
                raise AssertionError("%s: C++ setters without an XML property: %s"
                                     % (name, sorted(extra)))
            Delete(proxy)
        return "(%d defaults)" % count

    def xml_enumerations():
        """Each text sets the C++ code, the C++ setter keeps it, and the list is complete."""
        count = 0
        vtkObject.GlobalWarningDisplayOff()
        try:
            for name, props in ENUMS.items():
                class_name = PROXIES[name][1]
                cls = getattr(vtkdec, class_name)
                proxy = make(name, Input=tetrahedralize)
                for prop_name, entries in props.items():
                    domain = proxy.GetProperty(prop_name).SMProperty.FindDomain(
                        "vtkSMEnumerationDomain")
                    texts = {domain.GetEntryText(i) for i in range(domain.GetNumberOfEntries())}
                    if texts != set(entries):
                        raise AssertionError("%s.%s entries %s, expected %s"
                                             % (name, prop_name, sorted(texts), sorted(entries)))
                    for text, constant in entries.items():
                        code = constant if isinstance(constant, int) else int(
                            getattr(cls, constant))
                        proxy.SetPropertyWithName(prop_name, text)
                        got = int_element(proxy, prop_name)
                        if got != code:
                            raise AssertionError("%s.%s = %r sets %d, %s.%s is %d"
                                                 % (name, prop_name, text, got, class_name,
                                                    constant, code))
                        instance = cls()
                        getattr(instance, "Set" + prop_name)(code)
                        if int(getattr(instance, "Get" + prop_name)()) != code:
                            raise AssertionError("%s::Set%s(%d) (%r) is refused"
                                                 % (class_name, prop_name, code, text))
                        count += 1
                Delete(proxy)
        finally:
            vtkObject.GlobalWarningDisplayOn()
        return "(%d entries)" % count

    def xml_ranges():
        """The ends of every XML range domain are values the C++ setter keeps."""
        found = []
        for name, (_, class_name, props) in PROXIES.items():
            cls = getattr(vtkdec, class_name)
            proxy = make(name, Input=tetrahedralize)
            for prop_name in sorted(props):
                prop = proxy.GetProperty(prop_name).SMProperty
                for domain_class in ("vtkSMIntRangeDomain", "vtkSMDoubleRangeDomain"):
                    domain = prop.FindDomain(domain_class)
                    if domain is None:
                        continue
                    for exists, value in ((domain.GetMinimumExists(0), domain.GetMinimum(0)),
                                          (domain.GetMaximumExists(0), domain.GetMaximum(0))):
                        if not exists:
                            continue
                        instance = cls()
                        getattr(instance, prop.GetCommand())(value)
                        if getattr(instance, "Get" + prop.GetCommand()[3:])() != value:
                            raise AssertionError("%s.%s: the XML allows %r, %s refuses it"
                                                 % (name, prop_name, value, class_name))
                    found.append("%s.%s" % (name[9:], prop_name))
            Delete(proxy)
        heat = make("DECVolumeHeatSolve", Input=tetrahedralize)
        steps = heat.GetProperty("NumberOfSteps").SMProperty.FindDomain("vtkSMIntRangeDomain")
        if steps is None or not steps.GetMinimumExists(0) or steps.GetMinimum(0) != 1:
            raise AssertionError("DECVolumeHeatSolve.NumberOfSteps has no minimum 1")
        Delete(heat)
        return "(" + ", ".join(found) + ")"

    def xml_input_domains():
        """Grids of tetrahedra only: a polydata (a sphere) is outside every volume proxy's
        input domain, so Filters > DEC disables the volume entries while a surface is
        selected; the Tetrahedralize output is inside."""
        sphere = Sphere()
        for name in PROXIES:
            proxy = make(name, Input=tetrahedralize)
            prop = proxy.GetProperty("Input").SMProperty
            types = prop.FindDomain("vtkSMDataTypeDomain")
            if types is None or types.IsInDomain(sphere.SMProxy) or \
                    not types.IsInDomain(tetrahedralize.SMProxy):
                raise AssertionError("%s: the input domain takes a polydata or no "
                                     "unstructured grid" % name)
            Delete(proxy)
        Delete(sphere)

    def xml_selection_input():
        """DEC Volume Poisson Solve's Dirichlet Selection is an input like Extract Selection's
        (XML name Selection, Python name DirichletSelection, the SelectionInput hint, a
        vtkSelection only, empty by default) and the proxy copies the active selection when
        it is created, as the surface Poisson proxy does."""
        proxy = make("DECVolumePoissonSolve", Input=tetrahedralize)
        prop = proxy.SMProxy.GetProperty("Selection")
        if prop is None or not prop.IsA("vtkSMInputProperty") or \
                prop.GetCommand() != "SetSelectionConnection":
            raise AssertionError("no input property Selection calling SetSelectionConnection")
        if proxy.GetProperty("DirichletSelection") is None:
            raise AssertionError("no Python property DirichletSelection")
        hints = prop.GetHints()
        if not hints or hints.FindNestedElementByName("SelectionInput") is None:
            raise AssertionError("Selection has no SelectionInput hint")
        types = prop.FindDomain("vtkSMDataTypeDomain")
        if types is None or types.IsInDomain(tetrahedralize.SMProxy):
            raise AssertionError("Selection takes a grid")
        if prop.GetNumberOfProxies() != 0:
            raise AssertionError("Selection is not empty by default")
        helper = proxy.SMProxy.GetHints().FindNestedElementByName("InitializationHelper")
        if helper is None or helper.GetAttribute("class") != \
                "vtkSMExtractSelectionProxyInitializationHelper":
            raise AssertionError("the proxy copies no active selection when created")
        Delete(proxy)
        return "(DECVolumePoissonSolve.DirichletSelection)"

    def xml_menu():
        """Filters > DEC ends with the 11 volume proxies, each listed once."""
        path = os.path.join(SOURCE_DIR, "Plugin", "DECFiltersMenu.xml")
        category = ElementTree.parse(path).getroot().find("Category")
        listed = [e.get("name") for e in category.findall("Proxy")]
        tail = listed[-len(PROXIES):]
        if sorted(tail) != sorted(PROXIES) or any(listed.count(n) != 1 for n in PROXIES):
            raise AssertionError("the menu ends with %s; expected the volume proxies %s"
                                 % (tail, sorted(PROXIES)))
        if any(n.startswith("DECVolume") for n in listed[:-len(PROXIES)]):
            raise AssertionError("a volume proxy among the surface entries: %s" % listed)
        return "(%d entries, volumes last: %s ... %s)" % (len(listed), tail[0], tail[-1])

    check("xml.definitions", xml_definitions)
    check("xml.defaults", xml_defaults)
    check("xml.enumerations", xml_enumerations)
    check("xml.ranges", xml_ranges)
    check("xml.input_domains", xml_input_domains)
    check("xml.selection_input", xml_selection_input)
    check("xml.menu", xml_menu)

    # --- The pipeline ---------------------------------------------------------
    P = grid.P
    x, y, z = P[:, 0], P[:, 1], P[:, 2]
    # X = a rotation about z plus the gradient of f = x^2 / 2 + y z; curl X = (0, 0, 2).
    X = np.stack([x - y, x + z, y], axis=1)
    f_gradient = 0.5 * x ** 2 + y * z
    linear = 1.0 + 2.0 * x - y + 0.5 * z
    topology = make("DECVolumeTopology", Input=tetrahedralize)
    vectors = Calculator(Input=topology, ResultArrayName="X",
                         Function="(coordsX-coordsY)*iHat+(coordsX+coordsZ)*jHat+coordsY*kHat")
    with_linear = Calculator(Input=vectors, ResultArrayName="linear",
                             Function="1+2*coordsX-coordsY+0.5*coordsZ")
    with_r2 = Calculator(Input=with_linear, ResultArrayName="r2",
                         Function="coordsX^2+coordsY^2+coordsZ^2")
    with_six = Calculator(Input=with_r2, ResultArrayName="six", Function="6")
    fields = Calculator(Input=with_six, ResultArrayName="zero", Function="0")
    flat = make("DECVolumeFlat", Input=fields, SelectInputArray=["POINTS", "X"])
    hodge = make("DECVolumeHodgeDecomposition", Input=flat, SelectInputArray=["FIELD", "Flat"])
    omega = grid.trapezoid(X)

    def topology_check():
        out = fetch(topology)
        counts = {"NumberOfVertices": grid.V, "NumberOfEdges": grid.E,
                  "NumberOfTriangles": grid.F, "NumberOfTetrahedra": grid.T,
                  "NumberOfBoundaryTriangles": len(grid.boundary_triangles),
                  "EulerCharacteristic": grid.V - grid.E + grid.F - grid.T,
                  "NumberOfComponents": 1, "BoundaryComponents": 1}
        for key, value in counts.items():
            close(field_array(out, key), [value], 0, key)
        if counts["EulerCharacteristic"] != 1:
            raise AssertionError("the reference chi is %d" % counts["EulerCharacteristic"])
        close(field_array(out, "BettiNumbers").ravel(), [1, 0, 0, 0], 0, "BettiNumbers")
        close(point_array(out, "IsBoundaryVertex"), grid.boundary_vertex, 0, "IsBoundaryVertex")
        on_box = np.any(np.abs(P) == EXTENT, axis=1)
        close(grid.boundary_vertex, on_box, 0, "reference boundary vs the box's faces")
        close(point_array(out, "ComponentId"), np.zeros(grid.V), 0, "ComponentId")
        return "(V %d E %d F %d T %d, chi 1, b = 1 0 0 0)" % (grid.V, grid.E, grid.F, grid.T)

    def flat_check():
        out = fetch(flat)
        table = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("DECEdges"))
        close(table.reshape(-1, 2), grid.edges, 0, "DECEdges vs the edge table")
        triangles = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("DECTriangles"))
        close(triangles.reshape(-1, 3), grid.triangles, 0, "DECTriangles vs the triangle table")
        w = field_array(out, "Flat")
        close(w, omega, 1e-12, "Flat vs the trapezoid rule")
        # The gradient part integrates exactly: the flat of grad f minus d0 f is the
        # flat of the rotation, (x_i y_j - x_j y_i) on each edge (exact line integral).
        i, j = grid.edges[:, 0], grid.edges[:, 1]
        rotation = x[i] * y[j] - x[j] * y[i]
        close(w, grid.d0 @ f_gradient + rotation, 1e-12, "Flat vs d0 f + rotation integrals")
        edges = fetch(flat, 1)
        if edges.GetNumberOfCells() != grid.E:
            raise AssertionError("the Edges port has %d cells for %d edges"
                                 % (edges.GetNumberOfCells(), grid.E))
        close(cell_array(edges, "Flat"), omega, 1e-12, "Flat on the Edges port")
        return "(E = %d)" % grid.E

    def exterior_derivative_check():
        d = make("DECVolumeExteriorDerivative", Input=flat, SelectInputArray=["FIELD", "Flat"])
        curl_flux = field_array(fetch(d), "ExteriorDerivative")
        # Stokes: d1 of the flat is the flux of curl X = 2 kHat, (p_j - p_i) x (p_k - p_i) . kHat.
        t = grid.triangles
        normal = np.cross(P[t[:, 1]] - P[t[:, 0]], P[t[:, 2]] - P[t[:, 0]])
        close(curl_flux, grid.d1 @ omega, 1e-12, "d1 Flat vs the oriented triangle sums")
        close(curl_flux, normal[:, 2], 1e-11, "d1 Flat vs the flux of curl X")
        d0 = make("DECVolumeExteriorDerivative", Input=fields,
                  SelectInputArray=["POINTS", "linear"], OutputArrayName="dlinear")
        close(field_array(fetch(d0), "dlinear"), grid.d0 @ linear, 1e-12, "d0 linear")
        dd = make("DECVolumeExteriorDerivative", Input=d0, OutputArrayName="ddlinear",
                  SelectInputArray=["FIELD", "dlinear"])
        close(field_array(fetch(dd), "ddlinear"), np.zeros(grid.F), 1e-13, "d1 d0 linear")
        d2 = make("DECVolumeExteriorDerivative", Input=d, OutputArrayName="divcurl",
                  SelectInputArray=["FIELD", "ExteriorDerivative"])
        close(cell_array(fetch(d2), "divcurl"), np.zeros(grid.T), 1e-11, "d2 d1 Flat")
        for proxy in (dd, d2, d0, d):
            Delete(proxy)

    def de_rham_check():
        dr1 = make("DECVolumeDeRham", Input=tetrahedralize,
                   Expression="(x-y)*iHat+(x+z)*jHat+y*kHat")
        close(field_array(fetch(dr1), "DeRham"), omega, 1e-11,
              "1-form of X vs its exact line integrals")
        dr3 = make("DECVolumeDeRham", Input=tetrahedralize, Degree=3, Expression="1")
        integral = cell_array(fetch(dr3), "DeRham")
        close(integral, grid.volume, 1e-12, "3-form of 1 vs the signed volumes")
        if abs(integral.sum() - (2 * EXTENT) ** 3) > 1e-9:
            raise AssertionError("the 3-form of 1 sums to %r" % integral.sum())
        Delete(dr3)
        Delete(dr1)

    def hodge_star_check():
        star = make("DECVolumeHodgeStar", Input=flat, SelectInputArray=["FIELD", "Flat"])
        # Circumcentric (the default) *1 = the P1 stiffness weights, -K_ij on edge (i, j).
        stiffness = -np.asarray(grid.K[grid.edges[:, 0], grid.edges[:, 1]]).ravel()
        close(field_array(fetch(star), "HodgeStar"), stiffness * omega, 1e-11,
              "circumcentric *1 Flat vs -K_ij Flat")
        star0 = make("DECVolumeHodgeStar", Input=fields, SelectInputArray=["POINTS", "linear"],
                     DualType="Barycentric", OutputArrayName="star0")
        close(point_array(fetch(star0), "star0"), grid.mass * linear, 1e-12,
              "barycentric *0 linear vs (sum |V| / 4) linear")
        back = make("DECVolumeHodgeStar", Input=star0, SelectInputArray=["POINTS", "star0"],
                    DualType="Barycentric", Inverse=1, OutputArrayName="back")
        close(point_array(fetch(back), "back"), linear, 1e-12, "*0^-1 *0 linear")
        star1 = make("DECVolumeHodgeStar", Input=flat, SelectInputArray=["FIELD", "Flat"],
                     DualType="Barycentric", OutputArrayName="star1")
        close(field_array(fetch(star1), "star1"), grid.star1_barycentric * omega, 1e-11,
              "barycentric *1 Flat vs dual face areas / lengths")
        for proxy in (star1, back, star0, star):
            Delete(proxy)

    def hodge_decomposition_check():
        out = fetch(hodge)
        exact, coexact, harmonic = (field_array(out, n) for n in ("Exact", "Coexact", "Harmonic"))
        scale = np.max(np.abs(omega))
        close(exact + coexact + harmonic, omega, 1e-12 * scale, "Exact + Coexact + Harmonic")
        # Reference: alpha from (d0^T *1 d0) alpha = d0^T *1 omega (vertex 0 pinned); in a
        # ball (b1 = 0) there is no harmonic part, the co-exact part is omega - d0 alpha.
        s1 = sparse.diags(grid.star1_barycentric)
        L = (grid.d0.T @ s1 @ grid.d0).tocsc()[1:, 1:]
        alpha = np.concatenate([[0.0], sparse_linalg.spsolve(L, (grid.d0.T @ s1 @ omega)[1:])])
        close(exact, grid.d0 @ alpha, 1e-8 * scale, "Exact vs d0 alpha of a scipy solve")
        close(coexact, omega - grid.d0 @ alpha, 1e-8 * scale, "Coexact vs omega - d0 alpha")
        close(harmonic, np.zeros(grid.E), 1e-8 * scale, "Harmonic in a ball")
        close(field_array(out, "HarmonicDimension"), [0], 0, "HarmonicDimension")
        potential = point_array(out, "ExactPotential")
        close(grid.d0 @ potential, exact, 1e-10 * scale, "d0 ExactPotential vs Exact")
        # Orthogonal in <a, b> = a^T *1 b, and the co-exact part co-closed at every vertex.
        inner = abs(exact @ (grid.star1_barycentric * coexact)) / (
            np.linalg.norm(exact) * np.linalg.norm(coexact))
        if not inner < 1e-9:
            raise AssertionError("<Exact, Coexact>_1 / norms = %.3g" % inner)
        close(grid.d0.T @ (grid.star1_barycentric * coexact), np.zeros(grid.V), 1e-8 * scale,
              "d0^T *1 Coexact")
        close(grid.d1 @ exact, np.zeros(grid.F), 1e-10 * scale, "d1 Exact")
        return "(|Exact| %.3g, |Coexact| %.3g, |Harmonic| %.2g)" % (
            np.linalg.norm(exact), np.linalg.norm(coexact), np.linalg.norm(harmonic))

    def sharp_check():
        out = fetch(hodge)
        details = []
        for part in ("Exact", "Coexact", "Flat"):
            w = field_array(out, part)
            sharp = make("DECVolumeSharp", Input=hodge, SelectInputArray=["FIELD", part],
                         Location="Both", OutputArrayName=part + "Sharp")
            result = fetch(sharp)
            cells = cell_array(result, part + "Sharp")
            reference = grid.whitney(w)
            close(cells, reference, 1e-10, "%s sharp vs the Whitney field" % part)
            close(point_array(result, part + "Sharp"), grid.vertex_average(reference), 1e-10,
                  "%s sharp at the vertices vs the volume-weighted mean" % part)
            if part != "Flat":
                close(cells, cell_array(out, part + "Vectors"), 1e-12,
                      "%s sharp vs the decomposition's %sVectors" % (part, part))
            if part == "Exact":
                # Sharp of d0 alpha: the gradient of the linear interpolant of alpha.
                alpha = point_array(out, "ExactPotential")
                gradient = np.einsum("ta,tai->ti", alpha[grid.tets], grid.grad)
                close(cells, gradient, 1e-10, "Exact sharp vs grad of the interpolant")
            details.append("%s %.3g" % (part, np.abs(cells).max()))
            Delete(sharp)
        # The Whitney space holds the constant fields: d0 of a linear function comes back as
        # its gradient on every tetrahedron.
        d0 = make("DECVolumeExteriorDerivative", Input=fields,
                  SelectInputArray=["POINTS", "linear"], OutputArrayName="dlinear")
        sharp = make("DECVolumeSharp", Input=d0, SelectInputArray=["FIELD", "dlinear"])
        close(cell_array(fetch(sharp), "Sharp"), np.tile([2.0, -1.0, 0.5], (grid.T, 1)), 1e-12,
              "sharp of d0 linear vs its gradient")
        Delete(sharp)
        Delete(d0)
        return "(max |sharp|: %s)" % ", ".join(details)

    def laplacian_check():
        weak = make("DECVolumeLaplacian", Input=fields, SelectInputArray=["POINTS", "r2"],
                    Weak=1, OutputArrayName="weak")
        r2 = x ** 2 + y ** 2 + z ** 2
        close(point_array(fetch(weak), "weak"), -(grid.K @ r2), 1e-10, "weak Laplacian vs -K r2")
        strong = make("DECVolumeLaplacian", Input=fields, SelectInputArray=["POINTS", "linear"])
        lap = point_array(fetch(strong), "Laplacian")
        close(lap, -(grid.K @ linear) / grid.mass, 1e-11, "Laplacian vs -M^-1 K linear")
        close(lap[~grid.boundary_vertex], np.zeros(int((~grid.boundary_vertex).sum())), 1e-11,
              "Laplacian of a linear function inside")
        Delete(strong)
        Delete(weak)

    def poisson_check():
        poisson = make("DECVolumePoissonSolve", Input=fields, SelectInputArray=["POINTS", "zero"],
                       DirichletValues=["POINTS", "linear"], FixedPoints=["POINTS", "None"])
        out = fetch(poisson)
        close(point_array(out, "Solution"), linear, 1e-10,
              "Delta u = 0 with linear Dirichlet data vs the linear function")
        close(field_array(out, "NumberOfFixedPoints"), [int(grid.boundary_vertex.sum())], 0,
              "NumberOfFixedPoints")
        # Delta u = 6 with u = r^2 on the boundary vs the P1 system solved here:
        # K_II u_I = -(M f)_I - K_IB g_B.
        poisson.SelectInputArray = ["POINTS", "six"]
        poisson.DirichletValues = ["POINTS", "r2"]
        u = point_array(fetch(poisson), "Solution")
        r2 = x ** 2 + y ** 2 + z ** 2
        inner, bound = ~grid.boundary_vertex, grid.boundary_vertex
        K = grid.K.tocsr()
        rhs = -(grid.mass * 6.0)[inner] - K[inner][:, bound] @ r2[bound]
        reference = r2.copy()
        reference[inner] = sparse_linalg.spsolve(K[inner][:, inner].tocsc(), rhs)
        close(u, reference, 1e-9, "Poisson u vs the P1 solve")
        err = float(np.max(np.abs(u - r2)))
        Delete(poisson)
        return "(max |u - r^2| = %.3g for Delta r^2 = 6)" % err

    def heat_check():
        steps, t_end = 4, 2.0
        heat = make("DECVolumeHeatSolve", Input=fields, SelectInputArray=["POINTS", "r2"],
                    Time=t_end, TimeScale="Absolute", NumberOfSteps=steps)
        u = point_array(fetch(heat), "Heat")
        u0 = x ** 2 + y ** 2 + z ** 2
        mass0, mass1 = float(grid.mass @ u0), float(grid.mass @ u)
        if not abs(mass1 - mass0) <= 1e-11 * abs(mass0):
            raise AssertionError("sum M u went from %.15g to %.15g" % (mass0, mass1))
        # Backward Euler: (M + dt K) u_(n+1) = M u_n.
        system = (sparse.diags(grid.mass) + (t_end / steps) * grid.K).tocsc()
        reference = u0.copy()
        for _ in range(steps):
            reference = sparse_linalg.spsolve(system, grid.mass * reference)
        close(u, reference, 1e-9, "Heat vs backward Euler solved here")
        if not np.ptp(u) < 0.9 * np.ptp(u0):
            raise AssertionError("the heat did not spread: range %g -> %g" % (np.ptp(u0), np.ptp(u)))
        Delete(heat)
        return "(sum M u = %.12g, range %.3g -> %.3g)" % (mass1, np.ptp(u0), np.ptp(u))

    def dual_mesh_check():
        dual = make("DECVolumeDualMesh", Input=tetrahedralize)
        out = fetch(dual)
        boundary = len(grid.boundary_triangles)
        if out.GetNumberOfPoints() != grid.T + boundary or out.GetNumberOfCells() != grid.F:
            raise AssertionError("dual mesh %d points %d lines, expected %d and %d" % (
                out.GetNumberOfPoints(), out.GetNumberOfCells(), grid.T + boundary, grid.F))
        points = numpy_support.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
        close(points[:grid.T], grid.centroid, 1e-12, "dual vertices vs centroids")
        centers = P[grid.boundary_triangles].mean(axis=1)
        order = np.lexsort(centers.T)
        found = points[grid.T:][np.lexsort(points[grid.T:].T)]
        close(found, centers[order], 1e-12, "boundary dual vertices vs triangle centers")
        if not np.all(cell_array(out, "DualEdgeLength") > 0):
            raise AssertionError("a barycentric dual edge length is not positive")
        Delete(dual)
        return "(%d dual vertices, %d dual edges)" % (out.GetNumberOfPoints(), grid.F)

    check("DECVolumeTopology", topology_check)
    check("DECVolumeFlat", flat_check)
    check("DECVolumeExteriorDerivative", exterior_derivative_check)
    check("DECVolumeDeRham", de_rham_check)
    check("DECVolumeHodgeStar", hodge_star_check)
    check("DECVolumeHodgeDecomposition", hodge_decomposition_check)
    check("DECVolumeSharp", sharp_check)
    check("DECVolumeLaplacian", laplacian_check)
    check("DECVolumePoissonSolve", poisson_check)
    check("DECVolumeHeatSolve", heat_check)
    check("DECVolumeDualMesh", dual_mesh_check)

    failed = [name for name, ok in results if not ok]
    print("SUMMARY: %d passed, %d failed%s" % (
        len(results) - len(failed), len(failed), (": " + ", ".join(failed)) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.stdout.flush()
    code = main()
    sys.stdout.flush()
    sys.exit(code)
