# SPDX-License-Identifier: BSD-3-Clause
"""The DEC filters in the real ParaView GUI, reached through Filters > DEC.

A driver (run with pvpython or /usr/bin/python3)::

    xvfb-run -a pvpython --dr Testing/ParaView/test_gui_menu.py

It writes a Qt event playback file and a Python script, then starts the
``paraview`` client under its own Xvfb::

    xvfb-run -a -s "-screen 0 1280x1024x24" paraview --dr --plugins=DECPlugin \\
        --test-directory=<work> --test-script=<events.xml> --exit

with PV_PLUGIN_PATH set to the plugin folder. The playback clicks, like a user:
Sources > Alphabetical > Sphere, Apply; Filters > Alphabetical > Triangulate,
Apply; then for each of the six DEC filters it selects Triangulate1 in the
Pipeline Browser and clicks Filters > DEC > <filter>, Apply. The playback fails
(non-zero exit) if a menu entry is missing. It then opens View > Python Shell
and runs the check script inside the GUI process, which records every pipeline
object, the proxies' menu hints and facts about their outputs in a JSON file,
colours DECLaplacian1 by its result and saves a screenshot of the GUI's render
view to <build>/Testing/gui_screenshot.png. The driver asserts on the exit code,
the JSON and the screenshot's pixels.

Environment: VTKDEC_PLUGIN (DECPlugin.so; default
../../build/lib/paraview-plugins/DECPlugin/DECPlugin.so next to this file),
PV_PLUGIN_PATH (default: the plugin's folder), VTKDEC_BUILD_DIR (where
Testing/gui_screenshot.png goes; default: four folders above the plugin).
"""

import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, "build", "lib", "paraview-plugins", "DECPlugin",
    "DECPlugin.so"))
PLUGIN_DIR = os.path.dirname(PLUGIN)
BUILD_DIR = os.environ.get("VTKDEC_BUILD_DIR") or os.path.normpath(
    os.path.join(PLUGIN_DIR, os.pardir, os.pardir, os.pardir))
TIMEOUT = 300

# Proxy name -> label, in the order the playback creates them (DECLaplacian last:
# it is the active source for the screenshot).
FILTERS = [
    ("DECAngleDefect", "DEC Angle Defect"),
    ("DECTopology", "DEC Topology"),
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

ACCEPT = ('  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" '
          'command="activate" arguments="" />\n')


def menu(menu_name, submenu, action):
    return ('  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="%s" />\n'
            '  <pqevent object="pqClientMainWindow/menubar/%s/%s" command="activate" '
            'arguments="%s" />\n' % (menu_name, menu_name, submenu, action))


def events_xml(check_script):
    xml = ['<?xml version="1.0" ?>\n<pqevents>\n']
    xml.append(menu("menuSources", "Alphabetical", "SphereSource") + ACCEPT)
    xml.append(menu("menuFilters", "Alphabetical", "Triangulate") + ACCEPT)
    for name, _ in FILTERS:
        # Select Triangulate1 (server / Sphere1 / Triangulate1) and add the filter to it.
        xml.append('  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" '
                   'command="currentChanged" arguments="/0/0/0|0" />\n')
        xml.append(menu("menuFilters", "DEC", name) + ACCEPT)
    xml.append('  <pqevent object="pqClientMainWindow/menubar" command="activate" '
               'arguments="menu_View" />\n'
               '  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" '
               'arguments="Python Shell" />\n'
               '  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" '
               'command="activate" arguments="" />\n'
               '  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/'
               'PythonShellRunScriptDialog" command="filesSelected" arguments="%s" />\n'
               % check_script)
    xml.append('</pqevents>\n')
    return "".join(xml)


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
out = {"sources": {}, "filters": {}, "errors": []}
try:
    for (name, _), proxy in GetSources().items():
        out["sources"][name] = proxy.GetXMLName()
    by_xml = {p.GetXMLName(): (n, p) for (n, _), p in GetSources().items()}
    pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    tri = FindSource("Triangulate1")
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


def fail(message, log=None):
    print("FAIL: " + message)
    if log:
        print("---- paraview output (last 60 lines) ----")
        print("\n".join(log.splitlines()[-60:]))
    sys.exit(1)


def screenshot_stats(path):
    """(width, height, fraction of non-background pixels, distinct colours)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util import numpy_support
    import numpy as np
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    background = pixels[0]  # a corner
    foreground = np.any(pixels != background, axis=1)
    colours = len({tuple(p) for p in pixels[foreground][::7]})
    return width, height, float(foreground.mean()), colours


def main():
    if not os.path.exists(PLUGIN):
        fail("plugin not found at %s (set VTKDEC_PLUGIN)" % PLUGIN)
    paraview = shutil.which("paraview")
    xvfb = shutil.which("xvfb-run")
    if not paraview or not xvfb:
        fail("needs paraview and xvfb-run on PATH (found %s, %s)" % (paraview, xvfb))

    testing = os.path.join(BUILD_DIR, "Testing")
    work = os.path.join(testing, "gui_menu")
    os.makedirs(work, exist_ok=True)
    result = os.path.join(work, "result.json")
    screenshot = os.path.join(testing, "gui_screenshot.png")
    for stale in (result, screenshot):
        if os.path.exists(stale):
            os.remove(stale)
    check_script = os.path.join(work, "gui_check.py")
    with open(check_script, "w") as f:
        f.write(CHECK_SCRIPT % {"result": result, "screenshot": screenshot, "filters": FILTERS})
    events = os.path.join(work, "dec_menu_events.xml")
    with open(events, "w") as f:
        f.write(events_xml(check_script))

    env = dict(os.environ)
    env["PV_PLUGIN_PATH"] = os.environ.get("PV_PLUGIN_PATH") or PLUGIN_DIR
    command = [xvfb, "-a", "-s", "-screen 0 1280x1024x24", paraview, "--dr",
               "--plugins=DECPlugin", "--test-directory=" + work,
               "--test-script=" + events, "--exit"]
    print("running: " + " ".join(command))
    sys.stdout.flush()
    try:
        proc = subprocess.run(command, env=env, cwd=work, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=TIMEOUT,
                              universal_newlines=True)
    except subprocess.TimeoutExpired as exc:
        output = exc.stdout.decode(errors="replace") if isinstance(exc.stdout, bytes) else exc.stdout
        fail("paraview did not finish within %d s" % TIMEOUT, output)
    log = proc.stdout
    with open(os.path.join(work, "paraview.log"), "w") as f:
        f.write(log)
    if proc.returncode != 0:
        fail("paraview exited with %d (event playback failed: a menu entry missing?)"
             % proc.returncode, log)
    if not os.path.exists(result):
        fail("the GUI check script wrote no %s" % result, log)
    with open(result) as f:
        facts = json.load(f)
    if facts["errors"]:
        fail("the GUI check script raised:\n" + "\n".join(facts["errors"]), log)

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
        if info.get("category") != "DEC" or not info.get("definition"):
            problems.append("%s: menu category %r" % (where, info.get("category")))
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
    if problems:
        fail("\n  ".join(["%d problem(s):" % len(problems)] + problems))
    print("PASS: all six DEC filters created through Filters > DEC in the GUI")
    return 0


if __name__ == "__main__":
    sys.exit(main())
