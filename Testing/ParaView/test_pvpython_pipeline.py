# SPDX-License-Identifier: BSD-3-Clause
"""The DEC plugin in a pvpython pipeline, checked against references computed here.

Run as::

    xvfb-run -a pvpython --dr Testing/ParaView/test_pvpython_pipeline.py

Environment:

* ``VTKDEC_PLUGIN``: path of DECPlugin.so (default
  ``../../build/lib/paraview-plugins/DECPlugin/DECPlugin.so`` next to this file);
* ``VTKDEC_SOURCE_DIR``: the source tree, for ``Data/sphere_ico3.vtp`` (default
  two folders up from this file).

The pipeline is XMLPolyDataReader(sphere_ico3.vtp) -> Triangulate -> Clean ->
Calculator (point array ``coordsZ`` = z) -> each DEC filter. Every reference
value (edges, angles, areas, cotangent weights, d0, d1) is computed below with
numpy from the point coordinates and triangles of the fetched Calculator output,
never from the library. Each check prints PASS or FAIL; the exit code is 1 when
any check failed.
"""

import atexit
import math
import os
import shutil
import sys
import tempfile
import traceback

import numpy as np

from paraview.simple import (
    Calculator,
    Clean,
    Delete,
    IDSelectionSource,
    LoadPlugin,
    Triangulate,
    XMLPolyDataReader,
)
from paraview import servermanager
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.normpath(
    os.path.join(HERE, os.pardir, os.pardir))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, "build", "lib", "paraview-plugins", "DECPlugin",
    "DECPlugin.so"))

# Public API of the plugin: proxy name -> (menu label, property names).
PROXIES = {
    "DECDualMesh": ("DEC Dual Mesh", {"Input", "DualType", "OutputDualEdges"}),
    "DECExteriorDerivative": ("DEC Exterior Derivative",
                              {"Input", "SelectInputArray", "Dual", "OutputArrayName"}),
    "DECHodgeStar": ("DEC Hodge Star",
                     {"Input", "SelectInputArray", "Inverse", "DualType", "OutputArrayName"}),
    "DECLaplacian": ("DEC Laplacian",
                     {"Input", "SelectInputArray", "Mass", "Formulation", "Weak",
                      "IntrinsicDelaunay", "OutputArrayName"}),
    "DECHeatSolve": ("DEC Heat Solve",
                     {"Input", "SelectInputArray", "Time", "NumberOfSteps",
                      "DiffusionCoefficient", "Scheme", "BoundaryCondition", "Mass",
                      "OutputArrayName", "ReportTimeSteps", "TimestepValues",
                      "IntrinsicDelaunay", "Formulation", "TimeScale",
                      "LinearSolver", "KeepFactorizations"}),
    "DECAngleDefect": ("DEC Angle Defect", {"Input", "DualType"}),
    "DECGeodesicDistance": ("DEC Geodesic Distance",
                            {"Input", "Selection", "SelectInputArray", "SourcePointIds",
                             "TimeFactor", "BoundaryCondition", "IntrinsicDelaunay",
                             "AvoidUnderflow", "KeepFactorizations", "OutputArrayName"}),
    "DECPoissonSolve": ("DEC Poisson Solve",
                        {"Input", "DirichletSelection", "SelectInputArray", "DirichletValues",
                         "FixedPoints", "BoundaryCondition", "Mass", "Formulation",
                         "IntrinsicDelaunay", "KeepFactorizations", "OutputArrayName"}),
}

# The selection inputs (XML name "Selection"; Python name, from the label) of the filters
# that take the GUI's active selection, as ParaView's Extract Selection does.
SELECTION_INPUTS = {"DECGeodesicDistance": "Selection", "DECPoissonSolve": "DirichletSelection"}

# Enumeration texts and the integer each must set (the C++ enum values).
ENUMS = {
    "DECDualMesh": {"DualType": {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2}},
    "DECHodgeStar": {"DualType": {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2}},
    "DECLaplacian": {"Mass": {"Barycentric": 0, "Circumcentric": 1, "Mixed": 3},
                     "Formulation": {"Cotan": 1, "Barycentric DEC": 0}},
    "DECHeatSolve": {"Scheme": {"Backward Euler": 0, "Forward Euler": 1,
                                "Crank-Nicolson": 2},
                     "BoundaryCondition": {"Neumann": 0, "Dirichlet": 1},
                     "Mass": {"Barycentric": 0, "Circumcentric": 1, "Mixed": 3},
                     "Formulation": {"Cotan": 1, "Barycentric DEC": 0},
                     "TimeScale": {"Surface Area": 1, "Absolute": 0}},
    "DECAngleDefect": {"DualType": {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2}},
}

# Integer defaults of the C++ classes that the XML must repeat.
DEFAULTS = {
    "DECDualMesh": {"DualType": 0, "OutputDualEdges": 0},
    "DECExteriorDerivative": {"Dual": 0, "OutputArrayName": "ExteriorDerivative"},
    "DECHodgeStar": {"Inverse": 0, "DualType": 1, "OutputArrayName": "HodgeStar"},
    "DECLaplacian": {"Mass": 3, "Formulation": 1, "Weak": 0, "IntrinsicDelaunay": 0,
                     "OutputArrayName": "Laplacian"},
    "DECHeatSolve": {"Time": 0.01, "NumberOfSteps": 10, "DiffusionCoefficient": 1.0,
                     "Scheme": 0, "BoundaryCondition": 0, "Mass": 3,
                     "OutputArrayName": "Heat", "ReportTimeSteps": 0, "IntrinsicDelaunay": 0,
                     "Formulation": 1, "TimeScale": 1},
    "DECAngleDefect": {"DualType": 0},
    "DECGeodesicDistance": {},
    "DECPoissonSolve": {},
}

FIELD = 2  # vtkDataObject::FIELD == FIELD_ASSOCIATION_NONE


# --------------------------------------------------------------------------
# Independent reference geometry (numpy only)
# --------------------------------------------------------------------------
class Mesh:
    """Points, triangles and the DEC quantities of a triangle mesh, in numpy."""

    def __init__(self, polydata):
        self.P = numpy_support.vtk_to_numpy(polydata.GetPoints().GetData()).astype(float)
        polys = polydata.GetPolys()
        offsets = numpy_support.vtk_to_numpy(polys.GetOffsetsArray())
        conn = numpy_support.vtk_to_numpy(polys.GetConnectivityArray())
        if not np.all(np.diff(offsets) == 3):
            raise AssertionError("reference mesh is not all triangles")
        self.T = conn.reshape(-1, 3).astype(np.int64)
        self.V, self.F = len(self.P), len(self.T)
        self.cell_offset = polydata.GetNumberOfVerts() + polydata.GetNumberOfLines()
        self.z = self.P[:, 2].copy()

        # Edges: (i, j), i < j, unique, lexicographic.
        sides = np.concatenate([self.T[:, [0, 1]], self.T[:, [1, 2]], self.T[:, [2, 0]]])
        self.edges = np.unique(np.sort(sides, axis=1), axis=0)
        self.E = len(self.edges)
        index = {tuple(e): k for k, e in enumerate(self.edges)}

        a, b, c = (self.P[self.T[:, k]] for k in range(3))
        cross = np.cross(b - a, c - a)
        self.area = 0.5 * np.linalg.norm(cross, axis=1)

        # Corner k: angle at vertex T[:, k] between the two other vertices.
        corners = [(a, b, c), (b, c, a), (c, a, b)]
        self.angle = np.zeros((self.F, 3))
        self.cot = np.zeros((self.F, 3))
        for k, (p, q, r) in enumerate(corners):
            u, v = q - p, r - p
            cos = np.einsum("ij,ij->i", u, v)
            sin = np.linalg.norm(np.cross(u, v), axis=1)
            self.angle[:, k] = np.arctan2(sin, cos)
            self.cot[:, k] = cos / sin

        # Circumcentric *1 = (cot a + cot b) / 2 per edge; d0 and d1 by hand.
        self.star1 = np.zeros(self.E)
        self.d1 = np.zeros((self.F, self.E))  # dense is fine for 1280 x 1920
        self.voronoi = np.zeros(self.V)
        self.barycentric = np.zeros(self.V)
        for t in range(self.F):
            tri = self.T[t]
            for k in range(3):
                i, j = tri[(k + 1) % 3], tri[(k + 2) % 3]  # edge opposite corner k
                e = index[(min(i, j), max(i, j))]
                self.star1[e] += 0.5 * self.cot[t, k]
                self.d1[t, e] += 1.0 if i < j else -1.0
                length2 = float(np.sum((self.P[i] - self.P[j]) ** 2))
                # Voronoi area: each end of edge (i, j) gets |ij|^2 cot(k) / 8.
                self.voronoi[i] += length2 * self.cot[t, k] / 8.0
                self.voronoi[j] += length2 * self.cot[t, k] / 8.0
                self.barycentric[tri[k]] += self.area[t] / 3.0
        self.d0 = np.zeros((self.E, self.V))
        self.d0[np.arange(self.E), self.edges[:, 0]] = -1.0
        self.d0[np.arange(self.E), self.edges[:, 1]] = 1.0

    def weak_laplacian(self, u):
        """-d0^T *1 d0 u, the cotan Laplacian integrated over dual cells."""
        return -self.d0.T @ (self.star1 * (self.d0 @ u))

    def angle_defect(self):
        total = np.zeros(self.V)
        np.add.at(total, self.T.ravel(), self.angle.ravel())
        return 2.0 * math.pi - total


# --------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------
def fetch(proxy):
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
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


def domain_entries(proxy):
    """(name, association) of every array the SelectInputArray domain offers."""
    prop = proxy.GetProperty("SelectInputArray").SMProperty
    dom = prop.FindDomain("vtkSMArrayListDomain")
    if dom is None:
        raise AssertionError("SelectInputArray has no ArrayListDomain")
    dom.Update(prop)
    return [(dom.GetString(i), dom.GetFieldAssociation(i)) for i in range(dom.GetNumberOfStrings())]


# --------------------------------------------------------------------------
# Checks
# --------------------------------------------------------------------------
def main():
    if not os.path.exists(PLUGIN):
        print("FAIL: plugin not found at %s (set VTKDEC_PLUGIN)" % PLUGIN)
        return 1
    mesh_file = os.path.join(SOURCE_DIR, "Data", "sphere_ico3.vtp")
    if not os.path.exists(mesh_file):
        print("FAIL: mesh not found at %s (set VTKDEC_SOURCE_DIR)" % mesh_file)
        return 1

    LoadPlugin(PLUGIN, remote=False, ns=globals())
    ns = globals()
    missing = [name for name in PROXIES if name not in ns]
    if missing:
        print("FAIL: the plugin did not define %s" % missing)
        return 1

    reader = XMLPolyDataReader(FileName=[mesh_file])
    tri = Triangulate(Input=reader)
    clean = Clean(Input=tri)
    calc = Calculator(Input=clean, ResultArrayName="coordsZ", Function="coordsZ")
    base = fetch(calc)
    mesh = Mesh(base)
    z = mesh.z
    if mesh.V != 642 or mesh.F != 1280:
        print("FAIL: unexpected reference mesh %d V %d F" % (mesh.V, mesh.F))
        return 1

    # The same mesh with two field arrays made here: a random primal 1-form
    # "w_ref" (E tuples) and the reference edge table "DECEdges" (vtkIdType),
    # which the array lists must hide. Written to a file and read back, so that
    # the field data reaches the pipeline as it would from a user's file.
    w = np.random.default_rng(7).standard_normal(mesh.E)
    with_forms = vtkPolyData()
    with_forms.DeepCopy(base)
    w_array = numpy_support.numpy_to_vtk(w, deep=1)
    w_array.SetName("w_ref")
    edge_array = numpy_support.numpy_to_vtkIdTypeArray(mesh.edges.copy(), deep=1)
    edge_array.SetName("DECEdges")
    with_forms.GetFieldData().AddArray(w_array)
    with_forms.GetFieldData().AddArray(edge_array)
    scratch = tempfile.mkdtemp(prefix="vtkdec_pv_")
    atexit.register(shutil.rmtree, scratch, True)
    forms_file = os.path.join(scratch, "sphere_forms.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(forms_file)
    writer.SetInputData(with_forms)
    # Inline binary: this VTK (9.2, ParaView 5.11) writes appended base64 files
    # with field data that its own reader rejects ("junk after document element").
    writer.SetDataModeToBinary()
    if not writer.Write():
        print("FAIL: could not write %s" % forms_file)
        return 1
    forms = XMLPolyDataReader(FileName=[forms_file])
    forms_data = fetch(forms)
    if len(field_array(forms_data, "w_ref")) != mesh.E:
        print("FAIL: the test 1-form did not survive the round trip")
        return 1

    results = []

    def check(name, func):
        try:
            detail = func()
            results.append((name, True, detail or ""))
            print("PASS %s %s" % (name, detail or ""))
        except Exception as exc:  # noqa: BLE001 - report every failure, keep going
            results.append((name, False, str(exc)))
            print("FAIL %s: %s" % (name, exc))
            traceback.print_exc(file=sys.stdout)
        sys.stdout.flush()

    # --- XML: proxies, labels, properties, documentation, menu, defaults ---
    def xml_definitions():
        pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
        for name, (label, props) in PROXIES.items():
            proxy = ns[name](Input=calc)
            sm = proxy.SMProxy
            if sm.GetXMLLabel() != label:
                raise AssertionError("%s label %r != %r" % (name, sm.GetXMLLabel(), label))
            have = set(proxy.ListProperties())
            if have != props:
                raise AssertionError("%s properties %s != %s" % (name, sorted(have), sorted(props)))
            hints = sm.GetHints()
            menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
            # A plain ShowInMenu; Plugin/DECFiltersMenu.xml makes Filters > DEC (xml.menu).
            if menu is None or menu.GetAttribute("category") is not None:
                raise AssertionError("%s has no plain ShowInMenu hint" % name)
            doc = sm.GetDocumentation()
            if not (doc and doc.GetDescription() and doc.GetDescription().strip()):
                raise AssertionError("%s has no documentation" % name)
            for prop_name in props:
                pdoc = proxy.GetProperty(prop_name).SMProperty.GetDocumentation()
                if not (pdoc and pdoc.GetDescription() and pdoc.GetDescription().strip()):
                    raise AssertionError("%s.%s has no documentation" % (name, prop_name))
            if pdm.GetProxyDefinition("filters", name) is None:
                raise AssertionError("no definition filters/%s" % name)
            for prop_name, value in DEFAULTS[name].items():
                got = proxy.GetPropertyValue(prop_name)
                if isinstance(value, float):
                    ok = abs(float(got) - value) < 1e-15
                elif isinstance(value, str):
                    ok = got == value
                else:
                    ok = int_element(proxy, prop_name) == value
                if not ok:
                    raise AssertionError("%s.%s default %r != %r" % (name, prop_name, got, value))
            if "SelectInputArray" in props:
                sel = proxy.GetProperty("SelectInputArray").SMProperty
                if sel.GetNumberOfElements() != 5:
                    raise AssertionError("%s.SelectInputArray is not 5 elements" % name)
            Delete(proxy)
        return "(%d proxies)" % len(PROXIES)

    def xml_enumerations():
        count = 0
        for name, props in ENUMS.items():
            proxy = ns[name](Input=calc)
            for prop_name, entries in props.items():
                for text, value in entries.items():
                    proxy.SetPropertyWithName(prop_name, text)
                    got = int_element(proxy, prop_name)
                    if got != value:
                        raise AssertionError("%s.%s = %r set %d, expected %d"
                                             % (name, prop_name, text, got, value))
                    count += 1
        return "(%d entries)" % count

    def xml_ranges():
        heat = ns["DECHeatSolve"](Input=calc)
        found = []
        for prop_name, domain_class, lowest in (
                ("Time", "vtkSMDoubleRangeDomain", None),
                ("NumberOfSteps", "vtkSMIntRangeDomain", 1),
                ("DiffusionCoefficient", "vtkSMDoubleRangeDomain", None)):
            dom = heat.GetProperty(prop_name).SMProperty.FindDomain(domain_class)
            if dom is None or not dom.GetMinimumExists(0):
                raise AssertionError("%s has no %s with a minimum" % (prop_name, domain_class))
            low = dom.GetMinimum(0)
            if (lowest is None and not 0.0 < low <= 1e-6) or (lowest is not None and low != lowest):
                raise AssertionError("%s minimum %r (want %s)"
                                     % (prop_name, low, "> 0" if lowest is None else lowest))
            found.append("%s>=%g" % (prop_name, low))
        Delete(heat)
        return "(" + ", ".join(found) + ")"

    def xml_field_array_selection():
        details = []
        for name in ("DECExteriorDerivative", "DECHodgeStar"):
            proxy = ns[name](Input=forms)
            entries = domain_entries(proxy)
            if ("w_ref", FIELD) not in entries:
                raise AssertionError("%s does not offer the field array w_ref: %s" % (name, entries))
            if ("coordsZ", 0) not in entries:
                raise AssertionError("%s does not offer the point array coordsZ: %s" % (name, entries))
            if any(n == "DECEdges" for n, _ in entries):
                raise AssertionError("%s offers the DECEdges table: %s" % (name, entries))
            proxy.SelectInputArray = ["FIELD", "w_ref"]
            sel = proxy.GetProperty("SelectInputArray").SMProperty
            got = [sel.GetElement(i) for i in range(5)]
            if got[3] != str(FIELD) or got[4] != "w_ref":
                raise AssertionError("%s SelectInputArray elements %s" % (name, got))
            details.append("%s:%d arrays" % (name, len(entries)))
        for name in ("DECLaplacian", "DECHeatSolve"):
            entries = domain_entries(ns[name](Input=forms))
            if any(assoc != 0 for _, assoc in entries) or ("coordsZ", 0) not in entries:
                raise AssertionError("%s should offer point arrays only: %s" % (name, entries))
        return " ".join(details)

    def xml_menu():
        """Plugin/DECFiltersMenu.xml lists every filter of the plugin once, in category DEC with
        preserve_order, and no other proxy (test_gui_menu.py checks the order in the GUI)."""
        import xml.etree.ElementTree as ElementTree
        path = os.path.join(SOURCE_DIR, "Plugin", "DECFiltersMenu.xml")
        root = ElementTree.parse(path).getroot()
        categories = root.findall("Category")
        if root.tag != "ParaViewFilters" or len(categories) != 1:
            raise AssertionError("%s: root %s with %d categories"
                                 % (path, root.tag, len(categories)))
        category = categories[0]
        if category.get("name") != "DEC" or category.get("preserve_order") != "1":
            raise AssertionError("%s: category %s" % (path, category.attrib))
        listed = [(e.get("group"), e.get("name")) for e in category.findall("Proxy")]
        pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
        iterator = pdm.NewSingleGroupIterator("filters")
        plugin = set()
        iterator.InitTraversal()
        while not iterator.IsDoneWithTraversal():
            if iterator.GetProxyName().startswith("DEC"):
                plugin.add(("filters", iterator.GetProxyName()))
            iterator.GoToNextItem()
        if len(listed) != len(set(listed)) or set(listed) != plugin:
            raise AssertionError("the menu lists %s; the plugin's filters are %s"
                                 % (listed, sorted(plugin)))
        return "(%d filters)" % len(listed)

    def xml_selection_inputs():
        """Selection inputs as Extract Selection's, and Source Point Ids a repeatable integer
        property with a minimum of 0 (the list widget); the selection hint does not make the
        input required (the filters are created from the menu with one input)."""
        details = []
        selection_source = IDSelectionSource(FieldType="POINT", IDs=[0, 1])
        for name, python_name in SELECTION_INPUTS.items():
            proxy = ns[name](Input=calc)
            prop = proxy.SMProxy.GetProperty("Selection")
            if prop is None or not prop.IsA("vtkSMInputProperty"):
                raise AssertionError("%s has no input property Selection" % name)
            if proxy.GetProperty(python_name) is None:
                raise AssertionError("%s: no Python property %s" % (name, python_name))
            hints = prop.GetHints()
            if not hints or hints.FindNestedElementByName("SelectionInput") is None:
                raise AssertionError("%s.Selection has no SelectionInput hint" % name)
            groups = prop.FindDomain("vtkSMProxyGroupDomain")
            types = prop.FindDomain("vtkSMDataTypeDomain")
            if groups is None or sorted(groups.GetGroup(i) for i in range(
                    groups.GetNumberOfGroups())) != ["filters", "sources"]:
                raise AssertionError("%s.Selection: ProxyGroupDomain %s" % (name, groups))
            if types is None or not types.IsInDomain(selection_source.SMProxy) \
                    or types.IsInDomain(calc.SMProxy):
                raise AssertionError("%s.Selection: DataTypeDomain takes no vtkSelection only"
                                     % name)
            if prop.GetNumberOfProxies() != 0:
                raise AssertionError("%s.Selection is not empty by default" % name)
            helper = proxy.SMProxy.GetHints().FindNestedElementByName("InitializationHelper")
            if helper is None or helper.GetAttribute("class") != \
                    "vtkSMExtractSelectionProxyInitializationHelper":
                raise AssertionError("%s copies no active selection when created" % name)
            Delete(proxy)
            details.append("%s.%s" % (name, python_name))
        Delete(selection_source)
        geodesic = ns["DECGeodesicDistance"](Input=calc)
        ids = geodesic.GetProperty("SourcePointIds").SMProperty
        rng = ids.FindDomain("vtkSMIntRangeDomain")
        if not (ids.IsA("vtkSMIntVectorProperty") and ids.GetRepeatable()
                and ids.GetNumberOfElements() == 0 and rng is not None
                and rng.GetMinimumExists(0) and rng.GetMinimum(0) == 0):
            raise AssertionError("SourcePointIds is not a repeatable int property with min 0")
        Delete(geodesic)
        return " ".join(details) + ", SourcePointIds"

    check("xml.definitions", xml_definitions)
    check("xml.menu", xml_menu)
    check("xml.selection_inputs", xml_selection_inputs)
    check("xml.enumerations", xml_enumerations)
    check("xml.ranges", xml_ranges)
    check("xml.field_array_selection", xml_field_array_selection)

    # --- Filters ---------------------------------------------------------------
    def laplacian():
        lap = ns["DECLaplacian"](Input=calc, SelectInputArray=["POINTS", "coordsZ"])
        out = fetch(lap)
        L = point_array(out, "Laplacian")
        err = close(L, -2.0 * z, 0.05, "Laplacian of z vs -2z")
        lap.Weak = 1
        lap.OutputArrayName = "WeakLaplacian"
        weak = point_array(fetch(lap), "WeakLaplacian")
        close(weak, mesh.weak_laplacian(z), 1e-10, "weak Laplacian vs -d0^T *1 d0 z")
        if abs(weak.sum()) > 1e-10:
            raise AssertionError("weak Laplacian does not sum to 0: %g" % weak.sum())
        lap.Weak = 0
        lap.Mass = "Barycentric"
        lap.OutputArrayName = "LaplacianBary"
        bary = point_array(fetch(lap), "LaplacianBary")
        close(bary, mesh.weak_laplacian(z) / mesh.barycentric, 1e-9,
              "barycentric-mass Laplacian vs M^-1 L z")
        return "(max |Lz + 2z| = %.4f)" % err

    def exterior_derivative():
        d = ns["DECExteriorDerivative"](Input=calc, SelectInputArray=["POINTS", "coordsZ"])
        out = fetch(d)
        edges = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")) \
            if out.GetFieldData().GetArray("DECEdges") else None
        if edges is None:
            raise AssertionError("no DECEdges field array in the output")
        close(edges.reshape(-1, 2), mesh.edges, 0, "DECEdges vs the edge table")
        dz = field_array(out, "ExteriorDerivative")
        close(dz, z[mesh.edges[:, 1]] - z[mesh.edges[:, 0]], 1e-14, "d0 z vs z[j] - z[i]")
        # Second derivative of the field array: d1 d0 z = 0, and d1 w on the test form.
        dd = ns["DECExteriorDerivative"](Input=d, OutputArrayName="ddz",
                                         SelectInputArray=["FIELD", "ExteriorDerivative"])
        ddz = cell_array(fetch(dd), "ddz")[mesh.cell_offset:]
        close(ddz, np.zeros(mesh.F), 1e-14, "d1 d0 z")
        dw = ns["DECExteriorDerivative"](Input=forms, OutputArrayName="dw",
                                         SelectInputArray=["FIELD", "w_ref"])
        close(cell_array(fetch(dw), "dw")[mesh.cell_offset:], mesh.d1 @ w, 1e-12,
              "d1 w vs oriented triangle sums")

    def hodge_star():
        star = ns["DECHodgeStar"](Input=calc, SelectInputArray=["POINTS", "coordsZ"])
        sz = point_array(fetch(star), "HodgeStar")
        close(sz, mesh.voronoi * z, 1e-12, "*0 z vs Voronoi area * z")
        total, expected = sz.sum(), float(np.sum(mesh.voronoi * z))
        if abs(total - expected) > 1e-12:
            raise AssertionError("sum *0 z = %g, expected %g" % (total, expected))
        inv = ns["DECHodgeStar"](Input=star, Inverse=1, OutputArrayName="back",
                                 SelectInputArray=["POINTS", "HodgeStar"])
        close(point_array(fetch(inv), "back"), z, 1e-12, "*0^-1 *0 z vs z")
        s1 = ns["DECHodgeStar"](Input=forms, OutputArrayName="star_w",
                                SelectInputArray=["FIELD", "w_ref"])
        close(field_array(fetch(s1), "star_w"), mesh.star1 * w, 1e-12,
              "*1 w vs (cot a + cot b)/2 * w")

    def heat_solve():
        t_end = 0.1
        heat = ns["DECHeatSolve"](Input=calc, SelectInputArray=["POINTS", "coordsZ"],
                                  Time=t_end, TimeScale="Absolute", NumberOfSteps=10)
        out = fetch(heat)
        u = point_array(out, "Heat")
        if not np.all(np.isfinite(u)):
            raise AssertionError("Heat has non-finite values")
        if not np.max(np.abs(u)) < np.max(np.abs(z)):
            raise AssertionError("max |u| did not decrease: %g" % np.max(np.abs(u)))
        if abs(u.mean()) > 1e-6:
            raise AssertionError("mean of u drifted from 0: %g" % u.mean())
        # z is an eigenfunction of the sphere's Laplacian (eigenvalue -2): u = exp(-2t) z.
        big = np.abs(z) > 0.3
        ratio = u[big] / z[big]
        close(ratio, np.full(ratio.shape, math.exp(-2.0 * t_end)), 0.02, "u / z vs exp(-2t)")
        solver = out.GetFieldData().GetAbstractArray("DECSolver")
        if solver is None or solver.GetNumberOfValues() < 1:
            raise AssertionError("no DECSolver field array")
        # Report Time Steps: the animation times k dt through the TimestepValues property.
        if list(heat.TimestepValues):
            raise AssertionError("TimestepValues %s without ReportTimeSteps" % list(heat.TimestepValues))
        heat.ReportTimeSteps = 1
        heat.UpdatePipelineInformation()
        close(list(heat.TimestepValues), [k * t_end / 10 for k in range(11)], 1e-15,
              "TimestepValues vs k dt")
        heat.UpdatePipeline(t_end / 2)
        half = point_array(servermanager.Fetch(heat), "Heat")
        close(half[big] / z[big], np.full(int(big.sum()), (1.0 + 2.0 * t_end / 10) ** -5), 0.01,
              "u(t/2) / z vs 5 backward Euler steps")
        return "(solver %s, u/z in [%.4f, %.4f], exp(-2t) = %.4f)" % (
            solver.GetValue(0), ratio.min(), ratio.max(), math.exp(-2.0 * t_end))

    def angle_defect():
        ad = ns["DECAngleDefect"](Input=calc)
        out = fetch(ad)
        defect = point_array(out, "AngleDefect")
        close(defect, mesh.angle_defect(), 1e-12, "AngleDefect vs 2pi - sum of angles")
        if abs(defect.sum() - 4.0 * math.pi) > 1e-9:
            raise AssertionError("sum of AngleDefect %.15g != 4 pi" % defect.sum())
        close(point_array(out, "GaussianCurvature"), mesh.angle_defect() / mesh.barycentric,
              1e-9, "GaussianCurvature vs defect / barycentric area")
        close(point_array(out, "IsBoundary"), np.zeros(mesh.V), 0, "IsBoundary")
        close(field_array(out, "EulerCharacteristic").ravel()[:1], [2], 0, "EulerCharacteristic")
        close(field_array(out, "TotalAngleDefect").ravel()[:1], [4.0 * math.pi], 1e-9,
              "TotalAngleDefect")

    def dual_mesh():
        dm = ns["DECDualMesh"](Input=calc, DualType="Circumcentric")
        out = fetch(dm)
        if out.GetNumberOfCells() != mesh.V:
            raise AssertionError("dual mesh has %d cells, expected %d (one per input point)"
                                 % (out.GetNumberOfCells(), mesh.V))
        area = cell_array(out, "DualArea")
        close(area, mesh.voronoi, 1e-12, "DualArea vs Voronoi areas")
        if abs(area.sum() - mesh.area.sum()) > 1e-9:
            raise AssertionError("sum DualArea %g != surface area %g" % (area.sum(), mesh.area.sum()))
        dm.DualType = "Barycentric"
        close(cell_array(fetch(dm), "DualArea"), mesh.barycentric, 1e-12,
              "barycentric DualArea vs area / 3")

    def selections():
        """The active selection of the render view's tools, made as in the GUI (the same
        proxies), is copied into the filters when they are created: Select Points On (ids)
        for Geodesic Distance and Poisson Solve, Select Points Through (a frustum) for
        Geodesic Distance. The sources are compared with what ParaView's own Extract
        Selection extracts from the same selection. Source Point Ids = [0, 5] adds two."""
        from paraview import selection as pvselection
        from paraview.simple import (ClearSelection, CreateRenderView, ExtractSelection,
                                     Render, ResetCamera, SetActiveSource, Show)
        view = CreateRenderView()
        view.ViewSize = [400, 400]
        try:
            Show(calc, view)
            ResetCamera(view)
            Render(view)
            details = []
            for tool in ("SelectSurfacePoints", "SelectPointsThrough"):
                ClearSelection(calc)
                SetActiveSource(calc)
                getattr(pvselection, tool)(Rectangle=[120, 120, 280, 280], View=view)
                if calc.GetSelectionInput(0) is None:
                    raise AssertionError("%s made no selection" % tool)
                extract = ExtractSelection(Input=calc)
                original = numpy_support.vtk_to_numpy(
                    fetch(extract).GetPointData().GetArray("vtkOriginalPointIds"))
                selected = np.unique(original)
                if not 0 < len(selected) < mesh.V // 2:
                    raise AssertionError("%s selected %d of %d points"
                                         % (tool, len(selected), mesh.V))
                # "None": calc's active scalars (coordsZ) would be the default source array.
                geodesic = ns["DECGeodesicDistance"](Input=calc,
                                                     SelectInputArray=["POINTS", "None"])
                if geodesic.Selection is None:
                    raise AssertionError("%s: the active selection was not copied" % tool)
                d = point_array(fetch(geodesic), "GeodesicDistance")
                zeros = np.flatnonzero(d == 0.0)
                if not np.array_equal(zeros, selected):
                    raise AssertionError("%s: distance 0 at %s, Extract Selection gives %s"
                                         % (tool, zeros.tolist(), selected.tolist()))
                if not (np.all(np.isfinite(d)) and d.min() >= 0.0
                        and np.all(np.delete(d, zeros) > 0)):
                    raise AssertionError("%s: distance not finite, negative or 0 elsewhere"
                                         % tool)
                if tool == "SelectSurfacePoints":
                    extra = [i for i in (0, 5) if i not in selected]
                    geodesic.SourcePointIds = [0, 5]
                    d2 = point_array(fetch(geodesic), "GeodesicDistance")
                    if sorted(np.flatnonzero(d2 == 0.0).tolist()) != sorted(
                            selected.tolist() + extra):
                        raise AssertionError("SourcePointIds [0, 5] did not add sources")
                    # The optional arrays explicitly None: in a session where another DEC filter
                    # made an array, pvpython defaults them to that array's name.
                    poisson = ns["DECPoissonSolve"](Input=calc,
                                                    SelectInputArray=["POINTS", "coordsZ"],
                                                    DirichletValues=["POINTS", "None"],
                                                    FixedPoints=["POINTS", "None"])
                    if poisson.DirichletSelection is None:
                        raise AssertionError("Poisson: the active selection was not copied")
                    out = fetch(poisson)
                    u = point_array(out, "Solution")
                    held = int(out.GetFieldData().GetArray("NumberOfFixedPoints").GetValue(0))
                    if (held != len(selected) or np.any(u[selected] != 0.0)
                            or not np.all(np.isfinite(u))):
                        raise AssertionError("Poisson: %d held for %d selected, u there %s"
                                             % (held, len(selected), u[selected]))
                    Delete(poisson)
                details.append("%s:%d" % (tool, len(selected)))
                Delete(geodesic)
                Delete(extract)
            ClearSelection(calc)
            return "(" + ", ".join(details) + ")"
        finally:
            Delete(view)  # a render view left at exit aborts pvpython (GLXBadContext)

    check("selections", selections)
    check("DECLaplacian", laplacian)
    check("DECExteriorDerivative", exterior_derivative)
    check("DECHodgeStar", hodge_star)
    check("DECHeatSolve", heat_solve)
    check("DECAngleDefect", angle_defect)
    check("DECDualMesh", dual_mesh)

    failed = [name for name, ok, _ in results if not ok]
    print("SUMMARY: %d passed, %d failed%s" % (
        len(results) - len(failed), len(failed), (": " + ", ".join(failed)) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.stdout.flush()
    code = main()
    sys.stdout.flush()
    sys.exit(code)
