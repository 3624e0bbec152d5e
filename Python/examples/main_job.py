#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The main job: every vtkDEC filter on the bundled meshes, written out and rendered.

For each mesh (default Data/sphere_ico3.vtp, Data/torus.vtp and
Data/hemisphere.vtp, the last one for a boundary) one VTK pipeline

    vtkXMLPolyDataReader -> vtkArrayCalculator (point array z = z coordinate) ->
        vtkDECLaplacian                  (Laplacian of z)
        vtkDECHeatSolve                  (heat flow from z to t = 0.25)
        vtkDECHodgeStar                  (*0 z, a dual 2-form) -> vtkDECDualMesh
        vtkDECExteriorDerivative         (d z, a 1-form on the edges)
            -> vtkDECExteriorDerivative  (d d z, a 2-form, zero)
            -> vtkDECDualMesh (OutputDualEdges on: d z as cell data of the dual edges)
        vtkDECAngleDefect                (angle defect, Euler characteristic)
        vtkDECDualMesh                   (the circumcentric dual cells, DualArea)

is run and each output is written as OUTPUT/<mesh>_<filter>.vtp with a PNG
render OUTPUT/<mesh>_<filter>.png (render_png.py next to this file: diverging
colour map, fitted camera, offscreen). Then a summary table is printed: mesh, V, E, F,
Euler characteristic, total angle defect / 2 pi (= chi by Gauss-Bonnet),
max |Laplacian z + 2 z| (sphere only: z is an eigenfunction with eigenvalue
-2 on the unit sphere), heat decay <u, z> / <z, z> against exp(-2 t) (sphere
only), and the sparse solver the heat solve used.

Run (PYTHONPATH = the build's python folder, a virtual display for OpenGL):

    PYTHONPATH=build/python \
      xvfb-run -a /usr/bin/python3 Python/examples/main_job.py --output output/

``--mesh FILE`` (repeatable) replaces the default meshes. The exit status is 1
when a filter reported a VTK error.
"""

import argparse
import math
import os
import sys
import time

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE, vtkCommand
from vtkmodules.vtkFiltersCore import vtkArrayCalculator
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))

try:
    import vtkdec
except ImportError as exc:  # pragma: no cover - a usage error
    sys.exit("cannot import vtkdec (%s): set PYTHONPATH=<build>/python" % exc)
sys.path.insert(0, HERE)
from render_png import render_png  # noqa: E402  (the small renderer next to this file)

DEFAULT_MESHES = ["Data/sphere_ico3.vtp", "Data/torus.vtp", "Data/hemisphere.vtp"]

POINTS, FIELD = 0, 2  # SetInputArrayToProcess associations
HEAT_TIME = 0.25
HEAT_STEPS = 25


class ErrorLog:
    """Records the VTK error messages of the observed filters."""

    def __init__(self):
        self.messages = []

    def watch(self, name, algorithm):
        def on_error(caller, event, data=None):
            self.messages.append("%s: %s" % (name, data))
        on_error.CallDataType = "string0"
        for obj in (algorithm, algorithm.GetExecutive()):
            obj.AddObserver(vtkCommand.ErrorEvent, on_error)
        return algorithm


def build_pipeline(path, errors):
    """The filters of one mesh, connected but not yet updated."""
    stages = {}
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    stages["reader"] = errors.watch("reader", reader)

    z = vtkArrayCalculator()
    z.SetInputConnection(reader.GetOutputPort())
    z.SetAttributeTypeToPointData()
    z.AddCoordinateScalarVariable("coordsZ", 2)
    z.SetFunction("coordsZ")
    z.SetResultArrayName("z")
    z.SetResultArrayType(VTK_DOUBLE)
    stages["z"] = errors.watch("z", z)

    def on_z(name, algorithm, assoc=POINTS, array="z", upstream=z):
        algorithm.SetInputConnection(upstream.GetOutputPort())
        algorithm.SetInputArrayToProcess(0, 0, 0, assoc, array)
        stages[name] = errors.watch(name, algorithm)
        return algorithm

    on_z("Laplacian", vtkdec.vtkDECLaplacian())

    heat = vtkdec.vtkDECHeatSolve()
    heat.SetTimeScaleToAbsolute()  # t = HEAT_TIME on the unit sphere: u = exp(-2t) z
    heat.SetTime(HEAT_TIME)
    heat.SetNumberOfSteps(HEAT_STEPS)
    heat.SetSchemeToCrankNicolson()
    on_z("HeatSolve", heat)

    hodge = on_z("HodgeStar", vtkdec.vtkDECHodgeStar())
    hodge_cells = vtkdec.vtkDECDualMesh()
    hodge_cells.SetDualTypeToCircumcentric()  # the cells of HodgeStar's circumcentric *0
    hodge_cells.SetInputConnection(hodge.GetOutputPort())
    stages["HodgeStar_dual"] = errors.watch("HodgeStar_dual", hodge_cells)

    dz = on_z("ExteriorDerivative", vtkdec.vtkDECExteriorDerivative())
    ddz = vtkdec.vtkDECExteriorDerivative()
    ddz.SetOutputArrayName("ddz")
    on_z("ExteriorDerivative_d", ddz, FIELD, "ExteriorDerivative", upstream=dz)
    dual_edges = vtkdec.vtkDECDualMesh()
    dual_edges.SetDualTypeToCircumcentric()
    dual_edges.SetInputConnection(dz.GetOutputPort())
    dual_edges.OutputDualEdgesOn()
    stages["ExteriorDerivative_dualedges"] = errors.watch("dual edges", dual_edges)

    on_z("AngleDefect", vtkdec.vtkDECAngleDefect())

    dual = vtkdec.vtkDECDualMesh()
    dual.SetDualTypeToCircumcentric()
    dual.SetInputConnection(z.GetOutputPort())
    stages["DualMesh"] = errors.watch("DualMesh", dual)
    return stages


def field_value(pd, name, default=float("nan")):
    array = pd.GetFieldData().GetAbstractArray(name)
    if array is None or array.GetNumberOfTuples() == 0:
        return default
    if hasattr(array, "GetValue") and not hasattr(array, "GetTuple1"):
        return array.GetValue(0)
    return array.GetTuple1(0)


def point_array(pd, name):
    return vtk_to_numpy(pd.GetPointData().GetArray(name)).astype(float)


def run_mesh(path, output_dir, errors):
    mesh = os.path.splitext(os.path.basename(path))[0]
    stages = build_pipeline(path, errors)
    outputs = {}
    for name, algorithm in stages.items():
        algorithm.Update()
        outputs[name] = algorithm.GetOutput()

    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()
    for name, pd in outputs.items():
        if name == "reader":
            continue
        writer.SetInputData(pd)
        writer.SetFileName(os.path.join(output_dir, "%s_%s.vtp" % (mesh, name)))
        writer.Write()

    primal = outputs["z"]
    sphere = mesh.startswith("sphere")
    images = [
        ("z", primal, "z", "points", {}),
        ("Laplacian", outputs["Laplacian"], "Laplacian", "points", {}),
        ("HeatSolve", outputs["HeatSolve"], "Heat", "points", {}),
        ("HodgeStar", outputs["HodgeStar_dual"], "HodgeStar", "cells",
         {"edges": True}),
        ("ExteriorDerivative", outputs["ExteriorDerivative_dualedges"], "ExteriorDerivative",
         "cells", {"underlay": primal}),
        ("ExteriorDerivative_d", outputs["ExteriorDerivative_d"], "ddz", "cells",
         {"edges": True}),
        ("AngleDefect", outputs["AngleDefect"], "AngleDefect", "points", {}),
        ("DualMesh", outputs["DualMesh"], "DualArea", "cells",
         {"edges": True, "overlay": primal, "overlay_color": (1.0, 1.0, 1.0),
          "size": (800, 800)}),
    ]
    titles = {
        "z": "%s: z" % mesh,
        "Laplacian": "%s: Laplacian of z" % mesh,
        "HeatSolve": "%s: heat from z, t = %g" % (mesh, HEAT_TIME),
        "HodgeStar": "%s: *0 z on the dual cells" % mesh,
        "ExteriorDerivative": "%s: d z on the dual edges" % mesh,
        "ExteriorDerivative_d": "%s: d d z (zero)" % mesh,
        "AngleDefect": "%s: angle defect" % mesh,
        "DualMesh": "%s: dual cells (primal in white)" % mesh,
    }
    window = None  # one offscreen window for every image (X resources are limited)
    for name, pd, array, assoc, options in images:
        window = render_png(pd, array, os.path.join(output_dir, "%s_%s.png" % (mesh, name)),
                            association=assoc, title=titles[name], window=window, **options)
    window.Finalize()

    angle = outputs["AngleDefect"]
    complex_ = vtkdec.vtkDECComplex()
    complex_.Build(primal)
    z = point_array(primal, "z")
    row = {
        "mesh": mesh,
        "V": complex_.GetNumberOfVertices(),
        "E": complex_.GetNumberOfEdges(),
        "F": complex_.GetNumberOfTriangles(),
        "chi": int(field_value(angle, "EulerCharacteristic")),
        "defect": field_value(angle, "TotalAngleDefect") / (2.0 * math.pi),
        "laplacian": float("nan"),
        "decay": float("nan"),
        "solver": field_value(outputs["HeatSolve"], "DECSolver", "?"),
        "ddz": float(np.abs(vtk_to_numpy(
            outputs["ExteriorDerivative_d"].GetCellData().GetArray("ddz"))).max()),
    }
    if sphere:
        lap = point_array(outputs["Laplacian"], "Laplacian")
        row["laplacian"] = float(np.abs(lap + 2.0 * z).max())
        heat = point_array(outputs["HeatSolve"], "Heat")
        row["decay"] = float(heat @ z / (z @ z))
    return row


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--output", required=True, help="folder for the .vtp and .png files")
    parser.add_argument("--mesh", action="append",
                        help="a .vtp triangle mesh (repeatable; default: %s)"
                        % ", ".join(DEFAULT_MESHES))
    args = parser.parse_args(argv)
    meshes = args.mesh or [os.path.join(SOURCE_DIR, m) for m in DEFAULT_MESHES]
    os.makedirs(args.output, exist_ok=True)

    errors = ErrorLog()
    start = time.time()
    rows = []
    for path in meshes:
        if not os.path.isfile(path) and os.path.isfile(os.path.join(SOURCE_DIR, path)):
            path = os.path.join(SOURCE_DIR, path)
        rows.append(run_mesh(path, args.output, errors))
    elapsed = time.time() - start

    def fmt(value, spec):
        if isinstance(value, float) and math.isnan(value):
            return "-"
        text = format(value, spec)
        return text[1:] if text.startswith("-") and float(text) == 0.0 else text  # no "-0.000"

    header = ("mesh", "V", "E", "F", "chi", "defect/2pi", "max|Lz+2z|",
              "heat <u,z>/<z,z>", "exp(-2t)", "max|ddz|", "solver")
    widths = (12, 5, 5, 5, 4, 10, 10, 16, 9, 9, 8)
    line = "  ".join(h.rjust(w) if i else h.ljust(w)
                     for i, (h, w) in enumerate(zip(header, widths)))
    print(line)
    print("-" * len(line))
    for r in rows:
        cells = (r["mesh"], r["V"], r["E"], r["F"], r["chi"], fmt(r["defect"], ".6f"),
                 fmt(r["laplacian"], ".3e"), fmt(r["decay"], ".6f"),
                 "%.6f" % math.exp(-2.0 * HEAT_TIME) if not math.isnan(r["decay"]) else "-",
                 fmt(r["ddz"], ".1e"), r["solver"])
        print("  ".join(str(c).rjust(w) if i else str(c).ljust(w)
                        for i, (c, w) in enumerate(zip(cells, widths))))
    print("heat: Crank-Nicolson, t = %g in %d steps; Laplacian: cotan, mixed mass; "
          "dual: circumcentric" % (HEAT_TIME, HEAT_STEPS))
    print("wrote %d files to %s in %.1f s" % (
        len([f for f in os.listdir(args.output) if f.endswith((".vtp", ".png"))]),
        os.path.abspath(args.output), elapsed))
    if errors.messages:
        print("VTK errors:", file=sys.stderr)
        for message in errors.messages:
            print("  " + message, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
