# SPDX-License-Identifier: BSD-3-Clause
"""Points selected in the real ParaView GUI become geodesic sources and Poisson's
Dirichlet set, and Source Point Ids is edited in its list widget.

Run with pvpython or /usr/bin/python3::

    xvfb-run -a pvpython --dr Testing/ParaView/test_gui_selection.py

The playback (Testing/ParaView/guitest.py starts the paraview client) does what a
user does, with mouse and keyboard events only:

1. opens View > Python Shell; Sources > Sphere, Apply; Filters > Triangulate, Apply;
2. Filters > DEC > Poisson Solve while nothing is selected (a script records that
   the new filter's Dirichlet Selection is empty); Select Points On and a drag on
   the render view (rectangle A, on Triangulate1, which becomes the current
   object); DECPoissonSolve1 in the Pipeline Browser again; Copy Active Selection
   in its Properties panel; Apply;
3. Select Points On and a drag (rectangle B, now on the visible DECPoissonSolve1);
   Filters > DEC > Geodesic Distance, Apply: no Change Input dialog, and the
   active selection is copied into the filter when it is created (a script
   records the state);
4. in Source Point Ids (a list with + and - buttons): +, type 1 (the south pole,
   hidden from the camera, so never selected), Return, Apply; a script records
   the final state.

The driver then asserts: the Dirichlet Selection and Selection inputs are ID
selection sources of points holding exactly the ids selected in the view (the
geodesic's equal to the source's active selection); the Poisson solution is
finite and 0 on the selected points (held at 0); GeodesicDistance is 0 exactly
at the selected points (plus point 1 after the widget edit), > 0 everywhere
else, never negative, and finite.

Environment: as guitest.py (VTKDEC_PLUGIN, PV_PLUGIN_PATH, VTKDEC_BUILD_DIR).
"""

import os
import sys

import guitest
from guitest import (PANEL, accept, menu, open_python_shell, run_script, select_in_pipeline,
                     select_points_on)

# Runs inside the GUI's Python shell (several times): appends one record, named by
# the first argument written into the script, to the JSON list.
SNAPSHOT_SCRIPT = r'''
import json, math, os, traceback
from paraview.simple import FindSource
from paraview import servermanager
STAGE = %(stage)r
RESULT = %(result)r

def point_ids(selection_proxy):
    """(xml names, field types, ids) of an AppendSelections proxy's inputs, or None."""
    if selection_proxy is None:
        return None
    inputs = selection_proxy.Input if selection_proxy.GetProperty("Input") else [selection_proxy]
    ids = []
    for source in inputs:
        pairs = list(source.IDs) if source.GetProperty("IDs") else []
        ids += pairs[1::2]  # (process, index) pairs
    return {"xml": selection_proxy.GetXMLName(),
            "inputs": [source.GetXMLName() for source in inputs],
            "fields": [str(source.FieldType).strip("'\"") for source in inputs
                       if source.GetProperty("FieldType")],
            "ids": sorted(ids)}

def proxy_property(proxy, name):
    value = servermanager.vtkSMPropertyHelper(proxy.SMProxy, name).GetAsProxy()
    return servermanager._getPyProxy(value) if value else None

def values(data, name):
    array = data.GetPointData().GetArray(name)
    if array is None:
        return None
    return [[array.GetComponent(i, c) for c in range(array.GetNumberOfComponents())]
            for i in range(array.GetNumberOfTuples())]

record = {"stage": STAGE, "errors": []}
try:
    tri = FindSource("Triangulate1")
    record["points"] = servermanager.Fetch(tri).GetNumberOfPoints() if tri else None
    for name in ("DECPoissonSolve1", "DECGeodesicDistance1"):
        proxy = FindSource(name)
        if proxy is None:
            continue
        info = record[name] = {}
        info["input"] = proxy.Input.GetXMLName() if proxy.Input else None
        info["selection"] = point_ids(proxy_property(proxy, "Selection"))
        info["input_active_selection"] = point_ids(
            servermanager._getPyProxy(proxy.Input.SMProxy.GetSelectionInput(0))
            if proxy.Input and proxy.Input.SMProxy.GetSelectionInput(0) else None)
        if name == "DECGeodesicDistance1":
            info["source_point_ids"] = [int(i) for i in proxy.SourcePointIds]
        if STAGE != "poisson created":
            data = servermanager.Fetch(proxy)
            array = "Solution" if name == "DECPoissonSolve1" else "GeodesicDistance"
            info["values"] = values(data, array)
            fixed = data.GetFieldData().GetArray("NumberOfFixedPoints")
            info["fixed"] = int(fixed.GetValue(0)) if fixed else None
except Exception:
    record["errors"].append(traceback.format_exc())
records = json.load(open(RESULT)) if os.path.exists(RESULT) else []
records.append(record)
with open(RESULT, "w") as f:
    json.dump(records, f)
'''

SOUTH_POLE = 1  # vtkSphereSource: point 0 is the north pole (facing the camera), 1 the south


def scripts(work, result):
    paths = {}
    for stage in ("poisson created", "geodesic applied", "final"):
        path = os.path.join(work, "snapshot_%s.py" % stage.replace(" ", "_"))
        with open(path, "w") as f:
            f.write(SNAPSHOT_SCRIPT % {"stage": stage, "result": result})
        paths[stage] = path
    return paths


def events(paths):
    xml = [open_python_shell(),
           menu("menuSources", "Alphabetical", "SphereSource"), accept(),
           menu("menuFilters", "Alphabetical", "Triangulate"), accept(),
           # Poisson first, with nothing selected; then select and copy the selection.
           menu("menuFilters", "DEC", "DECPoissonSolve"),
           run_script(paths["poisson created"]),
           select_points_on(0.30, 0.30, 0.52, 0.52),
           # The selection made Triangulate1 current: back to DECPoissonSolve1's panel.
           select_in_pipeline("/0/0/0/0"),
           guitest.event(PANEL + "/Selection/Selection/pushButtonCopySelection", "activate"),
           accept(),
           # Select, then create: the selection is copied with the filter.
           select_points_on(0.45, 0.40, 0.75, 0.70),
           menu("menuFilters", "DEC", "DECGeodesicDistance"), accept(),
           run_script(paths["geodesic applied"]),
           # One more source typed into the Source Point Ids list.
           guitest.event(PANEL + "/SourcePointIds/ScalarValueList/Add", "activate"),
           guitest.event(PANEL + "/SourcePointIds/ScalarValueList/Table/qt_scrollarea_viewport/"
                         "1QExpandingLineEdit0", "set_string", str(SOUTH_POLE)),
           guitest.event(PANEL + "/SourcePointIds/ScalarValueList/Table/qt_scrollarea_viewport/"
                         "1QExpandingLineEdit0", "key", str(guitest.KEY_RETURN)),
           accept(),
           run_script(paths["final"])]
    return xml


def check_selection(problems, what, selection, n_points):
    """The ids of an ID selection of points, or None (with a problem) when it is not one."""
    if not selection:
        problems.append("%s: no selection" % what)
        return None
    if (selection["xml"] != "AppendSelections" or selection["inputs"] != ["IDSelectionSource"]
            or selection["fields"] != ["POINT"]):
        problems.append("%s: not an ID selection of points: %s" % (what, selection))
        return None
    ids = selection["ids"]
    if not 1 <= len(ids) < n_points // 2:
        problems.append("%s: %d of %d points selected" % (what, len(ids), n_points))
    return ids


def check_distance(problems, what, values, sources):
    if values is None:
        problems.append("%s: no GeodesicDistance" % what)
        return
    d = [v[0] for v in values]
    if not all(v == v and abs(v) != float("inf") for v in d):
        problems.append("%s: GeodesicDistance is not finite everywhere" % what)
        return
    zeros = sorted(i for i, v in enumerate(d) if v == 0.0)
    if zeros != sorted(sources):
        problems.append("%s: GeodesicDistance is 0 at %s, the sources are %s"
                        % (what, zeros, sorted(sources)))
    if min(d) < 0.0:
        problems.append("%s: GeodesicDistance has negative values (min %r)" % (what, min(d)))
    others = [v for i, v in enumerate(d) if i not in set(sources)]
    if not others or min(others) <= 0.0:
        problems.append("%s: GeodesicDistance is not > 0 away from the sources" % what)


def main():
    work = guitest.work_folder("gui_selection")
    result = os.path.join(work, "snapshots.json")
    # About 10 s; a Change Input dialog (a Selection input without the SelectionInput hint)
    # would block the playback.
    log = guitest.run_paraview(work, events(scripts(work, result)), timeout=120, blocked_hint=(
        ": a dialog blocked the playback, probably Change Input (Filters > DEC > Geodesic "
        "Distance or Poisson Solve asking for the selection input)"))
    records = guitest.read_facts(result, log)
    if isinstance(records, list):
        for record in records:
            if record["errors"]:
                guitest.fail("the GUI script raised at %r:\n%s"
                             % (record["stage"], "\n".join(record["errors"])), log)
    stages = {record["stage"]: record for record in records}
    if sorted(stages) != ["final", "geodesic applied", "poisson created"]:
        guitest.fail("the GUI scripts ran at %s" % sorted(stages), log)
    n_points = stages["final"]["points"]
    problems = []

    # Poisson: created with nothing selected, then Copy Active Selection, Apply.
    created = stages["poisson created"].get("DECPoissonSolve1")
    if not created:
        guitest.fail("Filters > DEC > Poisson Solve created no DECPoissonSolve1", log)
    if created["selection"] is not None:
        problems.append("Poisson: a Dirichlet Selection before anything was selected: %s"
                        % created["selection"])
    poisson = stages["final"]["DECPoissonSolve1"]
    held = check_selection(problems, "Poisson Dirichlet Selection (Copy Active Selection)",
                           poisson["selection"], n_points)
    if held is not None:
        u = poisson.get("values")
        if u is None or not all(c == c and abs(c) != float("inf") for row in u for c in row):
            problems.append("Poisson: the solution is missing or not finite")
        else:
            if any(c != 0.0 for i in held for c in u[i]):
                problems.append("Poisson: the solution is not 0 on the held points %s" % held)
            if all(c == 0.0 for row in u for c in row):
                problems.append("Poisson: the solution is 0 everywhere")
        if poisson.get("fixed") != len(held):
            problems.append("Poisson: NumberOfFixedPoints %r for %d selected points"
                            % (poisson.get("fixed"), len(held)))

    # Geodesic Distance: selected, then created, Apply.
    applied = stages["geodesic applied"].get("DECGeodesicDistance1")
    if not applied:
        guitest.fail("Filters > DEC > Geodesic Distance created no DECGeodesicDistance1", log)
    if applied["input"] != "DECPoissonSolve":
        problems.append("Geodesic: input is %r, not DECPoissonSolve1 (the selected object)"
                        % applied["input"])
    sources = check_selection(problems, "Geodesic Selection (copied when created)",
                              applied["selection"], n_points)
    active = applied["input_active_selection"]
    if sources is not None:
        if not active or sources != active["ids"]:
            problems.append("Geodesic: Selection ids %s, the active selection %s"
                            % (sources, active and active["ids"]))
        if held is not None and sources == held:
            problems.append("Geodesic: the selection is the earlier one (%s), not the new one"
                            % held)
        if SOUTH_POLE in sources:
            problems.append("Geodesic: the south pole was selected (camera changed?)")
        if applied["source_point_ids"]:
            problems.append("Geodesic: Source Point Ids %s before the widget was used"
                            % applied["source_point_ids"])
        check_distance(problems, "Geodesic after Apply", applied.get("values"), sources)

        final = stages["final"]["DECGeodesicDistance1"]
        if final["source_point_ids"] != [SOUTH_POLE]:
            problems.append("Geodesic: Source Point Ids %s after typing %d in its list"
                            % (final["source_point_ids"], SOUTH_POLE))
        if final["selection"] != applied["selection"]:
            problems.append("Geodesic: the selection changed with Source Point Ids")
        check_distance(problems, "Geodesic with Source Point Ids", final.get("values"),
                       sources + [SOUTH_POLE])

    print("points %s; Poisson held %s; geodesic sources %s + Source Point Ids %s" % (
        n_points, held, sources, stages["final"]["DECGeodesicDistance1"]["source_point_ids"]))
    if problems:
        guitest.fail("\n  ".join(["%d problem(s):" % len(problems)] + problems))
    print("PASS: points selected in the GUI are Poisson's Dirichlet set and geodesic sources")
    return 0


if __name__ == "__main__":
    sys.exit(main())
