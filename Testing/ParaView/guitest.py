# SPDX-License-Identifier: BSD-3-Clause
"""Shared driver of the GUI playback tests (Testing/ParaView/test_gui_*.py).

Not a test itself (CTest registers only ``test_*.py``). A test builds a Qt event
playback file from the helpers below (menu clicks, Apply, mouse drags in the
render view, widget edits, running a Python script in the GUI's Python shell),
then ``run_paraview`` starts the real ``paraview`` client under its own Xvfb::

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" paraview --dr --plugins=DECPlugin \\
        --test-directory=<work> --test-script=<events.xml> --exit

with PV_PLUGIN_PATH set to the plugin folder. The playback fails (non-zero exit)
when an event's object or menu entry is missing. The scripts run in the GUI's
Python shell record facts in JSON files; the test judges them.

Environment: VTKDEC_PLUGIN (DECPlugin.so; default
../../build/lib/paraview-plugins/DECPlugin/DECPlugin.so next to this file),
PV_PLUGIN_PATH (default: the plugin's folder), VTKDEC_BUILD_DIR (where the
tests' work folders go, under Testing/; default: four folders above the plugin).
"""

import json
import os
import shutil
import subprocess
import sys
from xml.sax.saxutils import quoteattr

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, "build", "lib", "paraview-plugins", "DECPlugin",
    "DECPlugin.so"))
PLUGIN_DIR = os.path.dirname(PLUGIN)
BUILD_DIR = os.environ.get("VTKDEC_BUILD_DIR") or os.path.normpath(
    os.path.join(PLUGIN_DIR, os.pardir, os.pardir, os.pardir))
TIMEOUT = 300  # seconds; a test that runs in seconds can ask for less (run_paraview)

MAIN = "pqClientMainWindow"
# The first render view's frame (its toolbar actions) and its viewport (mouse events).
VIEW = (MAIN + "/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/"
        "MultiViewWidget1/Container/Frame.0")
VIEWPORT = VIEW + "/CentralWidgetFrame/Viewport"
# The Properties panel's widgets, by property name. Only the first panel with a property
# of that name is found: the panels of earlier filters stay (hidden) in the same frame.
PANEL = (MAIN + "/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/"
         "scrollAreaWidgetContents/PropertiesFrame/ProxyPanel")

KEY_DOWN = 16777237
KEY_RETURN = 16777220


def event(obj, command, arguments=""):
    return "  <pqevent object=%s command=%s arguments=%s />\n" % (
        quoteattr(obj), quoteattr(command), quoteattr(str(arguments)))


def accept():
    """The Properties panel's Apply button."""
    return event(MAIN + "/propertiesDock/propertiesPanel/Accept", "activate")


def menu(menu_name, submenu, action):
    """Click <menu_name> > <submenu> > <action> (an action's object name: the proxy name)."""
    return (event(MAIN + "/menubar", "activate", menu_name) +
            event(MAIN + "/menubar/%s/%s" % (menu_name, submenu), "activate", action))


def menu_by_position(menu_name, submenu, position):
    """Open <menu_name> > <submenu> with the keyboard and trigger its entry number `position`
    (0 = the first): Down `position` times, then Return. Disabled entries are skipped."""
    path = MAIN + "/menubar/%s/%s" % (menu_name, submenu)
    xml = [event(MAIN + "/menubar", "activate", menu_name),
           # Activating the submenu's entry opens it with its first entry highlighted.
           event(MAIN + "/menubar/" + menu_name, "activate", submenu)]
    for key in [KEY_DOWN] * position + [KEY_RETURN]:
        xml.append(event(path, "keyEvent", "6:%d:0::0:1" % key))  # press
        xml.append(event(path, "keyEvent", "7:%d:0::0:1" % key))  # release
    return "".join(xml)


def select_in_pipeline(index_path):
    """Make a pipeline object current: `index_path` is its row path in the Pipeline Browser,
    "/0/0/0" = server / Sphere1 / Triangulate1, children in creation order."""
    return event(MAIN + "/pipelineBrowserDock/pipelineBrowser", "currentChanged",
                 index_path + "|0")


def select_points_on(x0, y0, x1, y1):
    """Select Points On (the render view's toolbar button, key d), then drag a rectangle
    from (x0, y0) to (x1, y1), in fractions of the viewport's width and height."""
    return (event(VIEW + "/actionSelectSurfacePoints", "set_boolean", "true") +
            event(VIEWPORT, "mousePress", "(%g,%g,1,1,0)" % (x0, y0)) +
            event(VIEWPORT, "mouseMove", "(%g,%g,1,0,0)" % (x1, y1)) +
            event(VIEWPORT, "mouseRelease", "(%g,%g,1,0,0)" % (x1, y1)))


def open_python_shell():
    """View > Python Shell (a toggle: open it once)."""
    return (event(MAIN + "/menubar", "activate", "menu_View") +
            event(MAIN + "/menubar/menu_View", "activate", "Python Shell"))


def run_script(path):
    """Run a Python file in the (open) Python shell of the GUI."""
    shell = MAIN + "/pythonShellDock/pythonShell"
    return (event(shell + "/runScriptButton", "activate") +
            event(shell + "/PythonShellRunScriptDialog", "filesSelected", path))


def load_plugin_from_dialog():
    """Tools > Manage Plugins > Load New, the plugin file, Close: what a user does once."""
    dialog = MAIN + "/PluginManagerDialog"
    return (event(MAIN + "/menubar", "activate", "menuTools") +
            event(MAIN + "/menubar/menuTools", "activate", "actionManage_Plugins") +
            event(dialog + "/splitter/localGroup/loadLocal", "activate") +
            event(dialog + "/pqFileDialog", "filesSelected", PLUGIN) +
            event(dialog + "/buttonBox/1QPushButton0", "activate"))


def playback(events):
    return '<?xml version="1.0" ?>\n<pqevents>\n' + "".join(events) + "</pqevents>\n"


def fail(message, log=None):
    print("FAIL: " + message)
    if log:
        print("---- paraview output (last 60 lines) ----")
        print("\n".join(log.splitlines()[-60:]))
    sys.exit(1)


def work_folder(name):
    """<build>/Testing/<name>, emptied."""
    work = os.path.join(BUILD_DIR, "Testing", name)
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    return work


def run_paraview(work, events, timeout=TIMEOUT, blocked_hint="", load_plugin=True,
                 name="events"):
    """Play `events` (a list of playback lines) in the paraview GUI, with the plugin loaded
    by --plugins=DECPlugin unless not `load_plugin`; return its output. Fails the test when
    paraview is missing, exits non-zero or does not finish within `timeout` seconds (a modal
    dialog the playback does not expect blocks it: `blocked_hint` names the likely one)."""
    if not os.path.exists(PLUGIN):
        fail("plugin not found at %s (set VTKDEC_PLUGIN)" % PLUGIN)
    paraview = shutil.which("paraview")
    xvfb = shutil.which("xvfb-run")
    if not paraview or not xvfb:
        fail("needs paraview and xvfb-run on PATH (found %s, %s)" % (paraview, xvfb))
    events_file = os.path.join(work, name + ".xml")
    with open(events_file, "w") as f:
        f.write(playback(events))
    env = dict(os.environ)
    env["PV_PLUGIN_PATH"] = os.environ.get("PV_PLUGIN_PATH") or PLUGIN_DIR
    if not load_plugin:
        del env["PV_PLUGIN_PATH"]  # nothing found by name: the playback loads the file
    # -noreset: see Testing/CMakeLists.txt (a connection during a server reset fails).
    command = [xvfb, "-a", "-s", "-screen 0 1280x1024x24 -noreset", paraview, "--dr"]
    command += ["--plugins=DECPlugin"] if load_plugin else []
    command += ["--test-directory=" + work, "--test-script=" + events_file, "--exit"]
    print("running: " + " ".join(command))
    sys.stdout.flush()
    try:
        proc = subprocess.run(command, env=env, cwd=work, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=timeout,
                              universal_newlines=True)
    except subprocess.TimeoutExpired as exc:
        output = exc.stdout.decode(errors="replace") if isinstance(exc.stdout, bytes) else exc.stdout
        fail("paraview did not finish within %d s%s" % (timeout, blocked_hint), output)
    log = proc.stdout
    with open(os.path.join(work, name + ".log"), "w") as f:
        f.write(log)
    if proc.returncode != 0:
        fail("paraview exited with %d (event playback failed: a menu entry or widget missing?)"
             % proc.returncode, log)
    return log


def read_facts(path, log):
    """The JSON a GUI script wrote; fails the test when it is missing or records errors."""
    if not os.path.exists(path):
        fail("the GUI script wrote no %s" % path, log)
    with open(path) as f:
        facts = json.load(f)
    errors = facts.get("errors") if isinstance(facts, dict) else None
    if errors:
        fail("the GUI script raised:\n" + "\n".join(errors), log)
    return facts


def screenshot_stats(path):
    """(width, height, fraction of non-background pixels, distinct colours) of a PNG."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util import numpy_support
    import numpy as np
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    foreground = np.any(pixels != pixels[0], axis=1)  # pixels[0]: a corner, the background
    colours = len({tuple(p) for p in pixels[foreground][::7]})
    return width, height, float(foreground.mean()), colours
