# SPDX-License-Identifier: BSD-3-Clause
"""The DEC filters in the real ParaView GUI, reached through Filters > DEC, and the
order of that menu.

A driver (run with pvpython or /usr/bin/python3)::

    xvfb-run -a pvpython --dr Testing/ParaView/test_gui_menu.py

Testing/ParaView/guitest.py writes the Qt event playback and starts the paraview
client with the plugin. The playback clicks, like a user: View > Python Shell;
Sources > Alphabetical > Sphere, Apply; Filters > Alphabetical > Triangulate,
Apply; then for each filter of FILTERS it selects Triangulate1 in the Pipeline
Browser and clicks Filters > DEC > <filter> (DEC Laplacian through Filters >
Alphabetical), Apply. The playback fails (non-zero exit) if a menu entry is
missing. Then a grid of tetrahedra: Sources > Alphabetical > Wavelet, Apply; Filters >
Alphabetical > Tetrahedralize, Apply; Filters > DEC > DEC Volume Topology, Apply; Filters >
Alphabetical > Gradient, Apply (a point vector array beside the scalars and the topology's
field arrays, the arrays the volume filters' input domains ask for). Then the order: with
DECTopology1 current (its output has the point,
vector and field arrays every filter's input domain asks for, so every entry is
enabled), it opens Filters > DEC with the keyboard and triggers the entry at
position 0, 1, ..., 18 (Down k times, Return), once each, without Apply; the volume
entries after them are disabled there (their input domain takes grids of tetrahedra only,
and the walk skips disabled entries). With Gradient1 current it triggers the entries at
positions 19, ..., 29, the "DEC Volume ..." filters (the surface entries before them are
enabled on a vtkUnstructuredGrid too: their domains take any vtkDataSet). The
check script, run in the GUI's Python shell, records every pipeline object, the
proxies' menu hints, facts about the applied filters' outputs and the proxies
those keystrokes created, in creation order, in a JSON file; colours
DECLaplacian1 by its result and saves a screenshot of the GUI's render view to
<build>/Testing/gui_screenshot.png. A second, short playback starts paraview
without --plugins, loads the plugin as the README tells users to (Tools > Manage
Plugins > Load New, the .so file) and triggers the first and the last enabled entry
of Filters > DEC on Triangulate1 (the last surface entry). The driver asserts on the exit codes, the JSON (the created
order must be MENU then VOLUME_MENU, the order of Plugin/DECFiltersMenu.xml) and the
screenshot's pixels.

Environment: as guitest.py (VTKDEC_PLUGIN, PV_PLUGIN_PATH, VTKDEC_BUILD_DIR).
"""

import math
import os
import sys

import guitest
from guitest import accept, menu, menu_by_position, open_python_shell, run_script
from guitest import screenshot_stats, select_in_pipeline

# Proxy name -> label, in the order the playback creates them (DECTopology first: the
# keyboard walk through the menu starts from it, the first child of Triangulate1;
# DECLaplacian last: it is the active source for the screenshot).
FILTERS = [
    ("DECTopology", "DEC Topology"),
    ("DECAngleDefect", "DEC Angle Defect"),
    ("DECEdgeMesh", "DEC Edge Mesh"),
    ("DECPrepareMesh", "DEC Prepare Mesh"),
    ("DECCurvature", "DEC Curvature"),
    ("DECDeRham", "DEC de Rham"),
    ("DECDualMesh", "DEC Dual Mesh"),
    ("DECExteriorDerivative", "DEC Exterior Derivative"),
    ("DECHodgeStar", "DEC Hodge Star"),
    ("DECHeatSolve", "DEC Heat Solve"),
    ("DECLaplacian", "DEC Laplacian"),
]

# Filters > DEC from top to bottom: the workflow (prepare and look at the mesh, forms and
# operators, vector calculus, solvers), not the labels' alphabetical order.
MENU = [
    "DECPrepareMesh", "DECTopology", "DECAngleDefect", "DECCurvature", "DECDualMesh",
    "DECEdgeMesh",
    "DECDeRham", "DECExteriorDerivative", "DECHodgeStar", "DECLaplacian",
    "DECGradient", "DECDivergence", "DECCurl", "DECSharp", "DECFlat",
    "DECHeatSolve", "DECPoissonSolve", "DECGeodesicDistance", "DECHodgeDecomposition",
]
# Then the volume filters (grids of tetrahedra), disabled while a polydata is current.
VOLUME_MENU = [
    "DECVolumeTopology", "DECVolumeDualMesh", "DECVolumeDeRham", "DECVolumeExteriorDerivative",
    "DECVolumeHodgeStar", "DECVolumeLaplacian", "DECVolumeSharp", "DECVolumeFlat",
    "DECVolumeHeatSolve", "DECVolumePoissonSolve", "DECVolumeHodgeDecomposition",
]

TRIANGULATE = "/0/0/0"            # server / Sphere1 / Triangulate1
TOPOLOGY = TRIANGULATE + "/0"     # DECTopology1, the first child of Triangulate1
# server / Wavelet1 / Tetrahedralize1 / DECVolumeTopology1 / Gradient1
GRADIENT = "/0/1/0/0/0"


def events_xml(check_script):
    xml = [open_python_shell(),
           menu("menuSources", "Alphabetical", "SphereSource"), accept(),
           menu("menuFilters", "Alphabetical", "Triangulate"), accept()]
    for name, _ in FILTERS:
        submenu = "Alphabetical" if name == "DECLaplacian" else "DEC"
        xml += [select_in_pipeline(TRIANGULATE), menu("menuFilters", submenu, name), accept()]
    # The grid of tetrahedra, applied before the walks (an Apply after them would apply the
    # filters they create).
    xml += [menu("menuSources", "Alphabetical", "RTAnalyticSource"), accept(),
            menu("menuFilters", "Alphabetical", "DataSetTriangleFilter"), accept(),
            menu("menuFilters", "DEC", "DECVolumeTopology"), accept(),
            menu("menuFilters", "Alphabetical", "Gradient"), accept()]
    for position in range(len(MENU)):
        xml += [select_in_pipeline(TOPOLOGY), menu_by_position("menuFilters", "DEC", position)]
    for position in range(len(MENU), len(MENU) + len(VOLUME_MENU)):
        xml += [select_in_pipeline(GRADIENT), menu_by_position("menuFilters", "DEC", position)]
    xml.append(run_script(check_script))
    return xml


# Runs in the GUI of the second playback: the pipeline objects' XML names, in creation order.
CREATED_SCRIPT = r'''
import json
from paraview.simple import GetSources
created = sorted((p.SMProxy.GetGlobalID(), p.GetXMLName()) for p in GetSources().values())
with open(%(result)r, "w") as f:
    json.dump({"created": [name for _, name in created], "errors": []}, f)
'''


def dialog_events_xml(created_script):
    """The plugin loaded through Tools > Manage Plugins (no --plugins): Filters > DEC is
    there, in the same order (its first and its last entry enabled on Triangulate1, a
    polydata: the volume entries after it are disabled)."""
    return [open_python_shell(), guitest.load_plugin_from_dialog(),
            menu("menuSources", "Alphabetical", "SphereSource"), accept(),
            menu("menuFilters", "Alphabetical", "Triangulate"), accept(),
            menu_by_position("menuFilters", "DEC", 0),
            select_in_pipeline(TRIANGULATE),
            menu_by_position("menuFilters", "DEC", len(MENU) - 1),
            run_script(created_script)]


# Runs inside the paraview GUI's Python shell. Records facts; the driver judges.
CHECK_SCRIPT = r'''
import json, math, traceback
from paraview.simple import *
from paraview import servermanager
from vtkmodules.util import numpy_support
import numpy as np

RESULT = %(result)r
SCREENSHOT = %(screenshot)r
FILTERS = %(filters)r
out = {"sources": {}, "filters": {}, "menu_order": [], "errors": []}
try:
    for (name, _), proxy in GetSources().items():
        out["sources"][name] = proxy.GetXMLName()
    tri = FindSource("Triangulate1")
    topology = FindSource("DECTopology1")
    # The filters the keyboard walk through Filters > DEC created on DECTopology1, in
    # creation order (increasing global ids); removed once recorded (never applied).
    walked = sorted((p.SMProxy.GetGlobalID(), n, p) for (n, _), p in GetSources().items()
                    if "Input" in p.ListProperties() and topology is not None
                    and p.Input == topology)
    out["menu_order"] = [p.GetXMLName() for _, _, p in walked]
    for _, _, p in reversed(walked):
        Delete(p)
    # The same for the volume walk on Gradient1 (Wavelet > Tetrahedralize > DEC Volume
    # Topology > Gradient).
    gradient = FindSource("Gradient1")
    walked = sorted((p.SMProxy.GetGlobalID(), n, p) for (n, _), p in GetSources().items()
                    if "Input" in p.ListProperties() and gradient is not None
                    and p.Input == gradient)
    out["volume_menu_order"] = [p.GetXMLName() for _, _, p in walked]
    for _, _, p in reversed(walked):
        Delete(p)
    volume_topology = FindSource("DECVolumeTopology1")
    if volume_topology is not None:
        betti = servermanager.Fetch(volume_topology).GetFieldData().GetArray("BettiNumbers")
        out["volume_betti"] = [betti.GetValue(k) for k in range(4)] if betti else None
    by_xml = {p.GetXMLName(): (n, p) for (n, _), p in GetSources().items()}
    pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    tri_data = servermanager.Fetch(tri)
    out["triangulate_points"] = tri_data.GetNumberOfPoints()
    for xml_name, label in FILTERS:
        info = {"created": xml_name in by_xml}
        out["filters"][xml_name] = info
        if not info["created"]:
            continue
        name, proxy = by_xml[xml_name]
        info["name"] = name
        info["label"] = proxy.SMProxy.GetXMLLabel()
        hints = proxy.SMProxy.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        info["show_in_menu"] = menu is not None
        info["category"] = menu.GetAttribute("category") if menu else None
        info["definition"] = pdm.GetProxyDefinition("filters", xml_name) is not None
        info["input"] = proxy.Input.GetXMLName() if proxy.Input else None
        data = servermanager.Fetch(proxy)
        info["points"] = data.GetNumberOfPoints()
        info["cells"] = data.GetNumberOfCells()
        info["point_arrays"] = [data.GetPointData().GetArrayName(i)
                                for i in range(data.GetPointData().GetNumberOfArrays())]
        info["cell_arrays"] = [data.GetCellData().GetArrayName(i)
                               for i in range(data.GetCellData().GetNumberOfArrays())]
        fd = data.GetFieldData()
        info["field_arrays"] = {fd.GetAbstractArray(i).GetName(): fd.GetAbstractArray(i).GetNumberOfTuples()
                                for i in range(fd.GetNumberOfArrays())}
        if "SelectInputArray" in proxy.ListProperties():
            info["selected"] = list(proxy.SelectInputArray)
        if xml_name == "DECAngleDefect" and data.GetPointData().GetArray("AngleDefect"):
            info["angle_defect_sum"] = float(numpy_support.vtk_to_numpy(
                data.GetPointData().GetArray("AngleDefect")).sum())
        if xml_name == "DECLaplacian" and data.GetPointData().GetArray("Laplacian"):
            lap = numpy_support.vtk_to_numpy(data.GetPointData().GetArray("Laplacian"))
            sel = info.get("selected", [None, None])[1]
            src = data.GetPointData().GetArray(sel) if sel else None
            info["laplacian_finite"] = bool(np.all(np.isfinite(lap)))
            if src is not None:
                u = numpy_support.vtk_to_numpy(src).reshape(lap.shape)
                # On a sphere every coordinate-like field has a negative Laplacian
                # along itself: sum(u . Lu) < 0.
                info["u_dot_laplacian"] = float(np.sum(u * lap))

    # Show only the Laplacian, coloured by its result, and save the GUI's view.
    view = GetActiveViewOrCreate("RenderView")
    for (name, _), proxy in GetSources().items():
        Hide(proxy, view)
    lap_proxy = FindSource("DECLaplacian1")
    if lap_proxy is not None:
        display = Show(lap_proxy, view)
        ColorBy(display, ("POINTS", "Laplacian", "Magnitude"))
        display.RescaleTransferFunctionToDataRange(True, False)
        display.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(GetColorTransferFunction("Laplacian"), view)
        bar.WindowLocation = "Lower Right Corner"
    view.ResetCamera()
    Render(view)
    SaveScreenshot(SCREENSHOT, view, ImageResolution=[800, 600],
                   FontScaling="Do not scale fonts")
    out["screenshot"] = SCREENSHOT
except Exception:
    out["errors"].append(traceback.format_exc())
with open(RESULT, "w") as f:
    json.dump(out, f, indent=1, sort_keys=True)
'''


def main():
    work = guitest.work_folder("gui_menu")
    testing = os.path.dirname(work)
    result = os.path.join(work, "result.json")
    screenshot = os.path.join(testing, "gui_screenshot.png")
    if os.path.exists(screenshot):
        os.remove(screenshot)
    check_script = os.path.join(work, "gui_check.py")
    with open(check_script, "w") as f:
        f.write(CHECK_SCRIPT % {"result": result, "screenshot": screenshot, "filters": FILTERS})
    log = guitest.run_paraview(work, events_xml(check_script))
    facts = guitest.read_facts(result, log)
    created_result = os.path.join(work, "created.json")
    created_script = os.path.join(work, "created.py")
    with open(created_script, "w") as f:
        f.write(CREATED_SCRIPT % {"result": created_result})
    dialog_log = guitest.run_paraview(work, dialog_events_xml(created_script), timeout=120,
                                      load_plugin=False, name="manage_plugins")
    created = guitest.read_facts(created_result, dialog_log)["created"]

    problems = []
    n_points = facts.get("triangulate_points", 0)
    for name, label in FILTERS:
        info = facts["filters"].get(name, {})
        where = "%s (Filters > DEC > %s)" % (name, label)
        if not info.get("created"):
            problems.append("%s: not in the pipeline after clicking its menu entry" % where)
            continue
        if info.get("label") != label:
            problems.append("%s: label %r" % (where, info.get("label")))
        # A plain ShowInMenu: Plugin/DECFiltersMenu.xml puts the filter in Filters > DEC.
        if not info.get("show_in_menu") or info.get("category") or not info.get("definition"):
            problems.append("%s: ShowInMenu hint %r with category %r (expected a plain one)"
                            % (where, info.get("show_in_menu"), info.get("category")))
        if info.get("input") != "TriangleFilter":
            problems.append("%s: input is %r, not Triangulate1" % (where, info.get("input")))
        expected = {
            "DECAngleDefect": ("point_arrays", "AngleDefect"),
            "DECTopology": ("field_arrays", "Summary"),
            "DECEdgeMesh": ("cell_arrays", "EdgeKind"),
            "DECPrepareMesh": ("point_arrays", "DECInputPointId"),
            "DECCurvature": ("point_arrays", "MeanCurvature"),
            "DECDeRham": ("field_arrays", "DeRham"),
            "DECDualMesh": ("cell_arrays", "DualArea"),
            "DECExteriorDerivative": ("field_arrays", "ExteriorDerivative"),
            "DECHodgeStar": ("point_arrays", "HodgeStar"),
            "DECHeatSolve": ("point_arrays", "Heat"),
            "DECLaplacian": ("point_arrays", "Laplacian"),
        }[name]
        if expected[1] not in info.get(expected[0], []):
            problems.append("%s: no %s %r in its output (%s)" % (
                where, expected[0].replace("_arrays", ""), expected[1], info.get(expected[0])))
    ad = facts["filters"].get("DECAngleDefect", {}).get("angle_defect_sum")
    if ad is None or abs(ad - 4.0 * math.pi) > 1e-9:
        problems.append("DECAngleDefect: sum of AngleDefect %r != 4 pi" % ad)
    dm = facts["filters"].get("DECDualMesh", {})
    if dm.get("cells") != n_points:
        problems.append("DECDualMesh: %r cells for %r input points" % (dm.get("cells"), n_points))
    ed = facts["filters"].get("DECExteriorDerivative", {}).get("field_arrays", {})
    if ed.get("ExteriorDerivative") is None or ed.get("ExteriorDerivative") != ed.get("DECEdges"):
        problems.append("DECExteriorDerivative: %r tuples for %r edges"
                        % (ed.get("ExteriorDerivative"), ed.get("DECEdges")))
    lap = facts["filters"].get("DECLaplacian", {})
    if not lap.get("laplacian_finite") or not lap.get("u_dot_laplacian", 0.0) < 0.0:
        problems.append("DECLaplacian: finite %r, sum(u . Lu) %r (expected < 0)"
                        % (lap.get("laplacian_finite"), lap.get("u_dot_laplacian")))

    if not os.path.exists(screenshot):
        problems.append("no screenshot at %s" % screenshot)
    else:
        width, height, covered, colours = screenshot_stats(screenshot)
        print("screenshot %s: %dx%d, %.1f%% non-background, %d colours"
              % (screenshot, width, height, 100 * covered, colours))
        if (width, height) != (800, 600) or covered < 0.05 or colours < 20:
            problems.append("screenshot looks empty: %dx%d, %.3f covered, %d colours"
                            % (width, height, covered, colours))

    for name, _ in FILTERS:
        info = facts["filters"].get(name, {})
        print("%-22s created=%s category=%s points=%s cells=%s selected=%s" % (
            name, info.get("created"), info.get("category"), info.get("points"),
            info.get("cells"), info.get("selected")))
    order = facts.get("menu_order")
    print("Filters > DEC, top to bottom: %s" % order)
    if order != MENU:
        problems.append("Filters > DEC is not in the workflow order: the entries at positions "
                        "0..%d created %s, expected %s" % (len(MENU) - 1, order, MENU))
    volume_order = facts.get("volume_menu_order")
    print("Filters > DEC on a grid of tetrahedra, positions %d..%d: %s"
          % (len(MENU), len(MENU) + len(VOLUME_MENU) - 1, volume_order))
    if volume_order != VOLUME_MENU:
        problems.append("Filters > DEC on Gradient1 (a grid of tetrahedra): the entries at "
                        "positions %d..%d created %s, expected %s"
                        % (len(MENU), len(MENU) + len(VOLUME_MENU) - 1, volume_order,
                           VOLUME_MENU))
    if facts.get("volume_betti") != [1, 0, 0, 0]:
        problems.append("DECVolumeTopology1 on the tetrahedralized Wavelet: BettiNumbers %r, "
                        "expected [1, 0, 0, 0]" % facts.get("volume_betti"))
    print("loaded with Tools > Manage Plugins, created: %s" % created)
    if created != ["SphereSource", "TriangleFilter", MENU[0], MENU[-1]]:
        problems.append("with the plugin loaded through Tools > Manage Plugins, the first and "
                        "last entries of Filters > DEC created %s, expected %s and %s"
                        % (created[2:], MENU[0], MENU[-1]))
    if problems:
        guitest.fail("\n  ".join(["%d problem(s):" % len(problems)] + problems))
    print("PASS: %d DEC filters created through the menus in the GUI; Filters > DEC in the "
          "workflow order (%d entries, then %d volume entries on a grid of tetrahedra), also "
          "when loaded through Tools > Manage Plugins" % (len(FILTERS), len(MENU),
                                                          len(VOLUME_MENU)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
