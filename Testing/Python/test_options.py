"""One integer code per meaning, everywhere (issue 8, item 2).

vtkDECOptions defines the codes once (Barycentric 0, Circumcentric 1,
Incentric 2, Mixed 3); every filter's DualType, Mass and Formulation accepts
exactly its documented subset, the per-class names are aliases of the shared
codes, the SetXToY() helpers set them, and every EnumerationDomain of the
plugin XML (parsed here) gives each entry text the same code.
"""

import glob
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkdec
from vtkdec import meshes

import dectest

O = vtkdec.vtkDECOptions
SHARED = {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2, "Mixed": 3}

DUAL = {O.Barycentric, O.Circumcentric, O.Incentric}
MASS = {O.Barycentric, O.Circumcentric, O.Mixed}
FORMULATION = {O.Barycentric, O.Circumcentric}

# (class, property, accepted codes, {per-class alias: code})
PROPERTIES = [
    ("vtkDECAngleDefect", "DualType", DUAL, {}),
    ("vtkDECDualMesh", "DualType", DUAL, {}),
    ("vtkDECEdgeMesh", "DualType", DUAL, {}),
    ("vtkDECHodgeStar", "DualType", DUAL, {}),
    ("vtkDECHodgeDecomposition", "DualType", DUAL,
     {"BARYCENTRIC": 0, "CIRCUMCENTRIC": 1, "INCENTRIC": 2}),
]
for _cls in ("vtkDECCurl", "vtkDECCurvature", "vtkDECDivergence", "vtkDECHeatSolve",
             "vtkDECLaplacian", "vtkDECPoissonSolve"):
    PROPERTIES.append((_cls, "Mass", MASS,
                       {"MASS_BARYCENTRIC": 0, "MASS_CIRCUMCENTRIC": 1, "MASS_MIXED": 3}))
for _cls in ("vtkDECCurl", "vtkDECDivergence", "vtkDECHeatSolve", "vtkDECLaplacian",
             "vtkDECPoissonSolve"):
    PROPERTIES.append((_cls, "Formulation", FORMULATION,
                       {"BARYCENTRIC_DEC": 0, "COTAN": 1}))

HELPERS = {
    "DualType": {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2},
    "Mass": {"Barycentric": 0, "Circumcentric": 1, "Mixed": 3},
    "Formulation": {"BarycentricDEC": 0, "Cotan": 1},
}

# Entry texts of the XML and the shared code each must have.
XML_TEXTS = {
    "DualType": {"Barycentric": 0, "Circumcentric": 1, "Incentric": 2},
    "Mass": {"Barycentric": 0, "Circumcentric": 1, "Mixed": 3},
    "Formulation": {"Barycentric DEC": 0, "Cotan": 1},
}
# The volume proxies offer the same codes without the surface-only ones (Incentric, Mixed).
VOLUME_XML_TEXTS = {
    "DualType": {"Barycentric": 0, "Circumcentric": 1},
    "Mass": {"Barycentric": 0, "Circumcentric": 1},
    "Formulation": {"Barycentric DEC": 0, "Cotan": 1},
}

PLUGIN = os.path.join(os.path.dirname(__file__), "..", "..", "Plugin")


def ids(p):
    return p[0] + "." + p[1]


def test_shared_codes_are_wrapped():
    for name, code in SHARED.items():
        assert getattr(O, name) == code
        assert O.GetGeometryName(code) == name
    assert (O.Neumann, O.Dirichlet, O.Average) == (0, 1, 2)
    assert (O.Triangles, O.Vertices, O.Both) == (0, 1, 2)


def test_complex_dual_types_are_the_shared_codes():
    c = vtkdec.vtkDECComplex
    assert (c.Barycentric, c.Circumcentric, c.Incentric) == (0, 1, 2)


@pytest.mark.parametrize("prop", PROPERTIES, ids=ids)
def test_per_class_names_are_aliases_of_the_shared_codes(prop):
    cls, _, _, aliases = prop
    for alias, code in aliases.items():
        assert getattr(getattr(vtkdec, cls), alias) == code, alias


@pytest.mark.parametrize("prop", PROPERTIES, ids=ids)
def test_property_accepts_exactly_its_codes(prop):
    cls, name, accepted, _ = prop
    obj = getattr(vtkdec, cls)()
    for code in sorted(accepted):
        with dectest.capture_vtk_messages(obj) as messages:
            getattr(obj, "Set" + name)(code)
        assert getattr(obj, "Get" + name)() == code and not messages.warnings
    kept = getattr(obj, "Get" + name)()
    for code in sorted({-1, 0, 1, 2, 3, 4, 99} - accepted):
        with dectest.capture_vtk_messages(obj) as messages:
            getattr(obj, "Set" + name)(code)
        assert getattr(obj, "Get" + name)() == kept, (code, "must be refused")
        assert len(messages.warnings) == 1 and name in messages.warnings[0], messages.warnings
        assert "not one of its codes" in messages.warnings[0]


@pytest.mark.parametrize("prop", PROPERTIES, ids=ids)
def test_set_to_helpers_set_the_shared_codes(prop):
    cls, name, _, _ = prop
    obj = getattr(vtkdec, cls)()
    for suffix, code in HELPERS[name].items():
        getattr(obj, "Set%sTo%s" % (name, suffix))()
        assert getattr(obj, "Get" + name)() == code, suffix


def xml_enumerations():
    """(proxy, property, {entry text: value}, default) of every XML file."""
    found = []
    for path in sorted(glob.glob(os.path.join(PLUGIN, "*.xml"))):
        root = ET.parse(path).getroot()
        for proxy in root.iter("SourceProxy"):
            for prop in proxy.iter("IntVectorProperty"):
                domain = prop.find("EnumerationDomain")
                if domain is None:
                    continue
                entries = {e.get("text"): int(e.get("value")) for e in domain.iter("Entry")}
                found.append((proxy.get("name"), prop.get("name"), entries,
                              int(prop.get("default_values")), os.path.basename(path)))
    return found


def test_plugin_is_one_xml_file_per_proxy():
    """One proxy per file, named after it; besides them only the menu configuration."""
    paths = glob.glob(os.path.join(PLUGIN, "*.xml"))
    menus = [p for p in paths if ET.parse(p).getroot().tag == "ParaViewFilters"]
    assert [os.path.basename(p) for p in menus] == ["DECFiltersMenu.xml"], menus
    for path in set(paths) - set(menus):
        proxies = list(ET.parse(path).getroot().iter("SourceProxy"))
        assert len(proxies) == 1, path
        assert os.path.basename(path) == proxies[0].get("name") + ".xml"


def test_xml_enumerations_use_the_shared_codes():
    seen = set()
    for proxy, prop, entries, default, path in xml_enumerations():
        if prop not in XML_TEXTS:
            continue
        seen.add(prop)
        expected = VOLUME_XML_TEXTS if proxy.startswith("DECVolume") else XML_TEXTS
        assert entries == expected[prop], (path, prop, entries)
        # The XML default is the C++ default.
        cls = getattr(vtkdec, "vtk" + proxy)
        assert getattr(cls(), "Get" + prop)() == default, (path, prop)
    assert seen == set(XML_TEXTS)


def test_same_text_same_code_in_every_enumeration():
    codes = {}
    for proxy, prop, entries, _, path in xml_enumerations():
        if prop not in XML_TEXTS:
            continue
        for text, value in entries.items():
            codes.setdefault(text, set()).add(value)
    assert all(len(v) == 1 for v in codes.values()), codes


@pytest.mark.parametrize("code", [0, 1])
def test_gaussian_curvature_is_one_definition(code):
    """The same code gives the same GaussianCurvature in both filters
    (vtkDECAngleDefect's DualType, vtkDECCurvature's Mass)."""
    pd = meshes.torus(n_major=24, n_minor=10)  # closed: every vertex computed
    ad = vtkdec.vtkDECAngleDefect()
    ad.SetDualType(code)
    ad.SetInputData(pd)
    a, errors, _ = dectest.run_filter(ad)
    assert not errors
    cu = vtkdec.vtkDECCurvature()
    cu.SetMass(code)
    cu.SetInputData(pd)
    c, errors, _ = dectest.run_filter(cu)
    assert not errors
    ka = vtk_to_numpy(a.GetPointData().GetArray("GaussianCurvature"))
    kc = vtk_to_numpy(c.GetPointData().GetArray("GaussianCurvature"))
    np.testing.assert_allclose(ka, kc, rtol=1e-12, atol=1e-12)
