# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's OFF reader in pvpython: OpenDataFile picks it for .off files,
the DECOFFReader function reads what the file holds, a COFF file's colours
arrive, and the reader factory refuses a .off file that is not OFF.

Run as::

    pvpython --dr Testing/ParaView/test_pvpython_off_reader.py

Environment:

* ``VTKDEC_PLUGIN``: path of DECPlugin.so (default
  ``../../build/lib/paraview-plugins/DECPlugin/DECPlugin.so`` next to this file);
* ``VTKDEC_SHARED_MESHES``: folder of the shared meshes (default
  ``../../../shared/data/meshes``); eight.off and double-torus-3-holes.off
  from it are read, with the counts of its SOURCES.md (those checks are
  skipped, printing SKIP, when the folder is absent, as the pytest tests do;
  under CI, ``CI=true``, a missing mesh is a FAIL).

Each check prints PASS, SKIP or FAIL; the exit code is 1 when any check failed.
"""

import os
import shutil
import sys
import tempfile
import traceback

from paraview.simple import Delete, LoadPlugin, OpenDataFile
from paraview import servermanager

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, "build", "lib", "paraview-plugins", "DECPlugin",
    "DECPlugin.so"))
MESHES = os.environ.get("VTKDEC_SHARED_MESHES") or os.path.normpath(os.path.join(
    HERE, os.pardir, os.pardir, os.pardir, "shared", "data", "meshes"))

# From SOURCES.md: vertices, faces, {polygon size: count}.
EXPECTED = {
    "eight.off": (315, 634, {3: 634}),
    "double-torus-3-holes.off": (228, 201, {4: 183, 5: 12, 6: 4, 7: 2}),
}

COFF_TEXT = """COFF
# a quad and a triangle with vertex and face colours
5 2 0
0 0 0  255 0 0
1 0 0  0 255 0
1 1 0  0 0 255
0 1 0  1.0 1.0 1.0
0.5 1.5 0  0 0 0
4 0 1 2 3  10 20 30
3 3 2 4
"""


class Skip(Exception):
    """A check that cannot run here (missing shared mesh)."""


def polygon_sizes(pd):
    """{size: count} of the polygons of a fetched vtkPolyData."""
    offsets = pd.GetPolys().GetOffsetsArray()
    sizes = {}
    for c in range(offsets.GetNumberOfTuples() - 1):
        k = int(offsets.GetValue(c + 1) - offsets.GetValue(c))
        sizes[k] = sizes.get(k, 0) + 1
    return sizes


def main():
    if not os.path.isfile(PLUGIN):
        print("FAIL: plugin not found at %s (set VTKDEC_PLUGIN)" % PLUGIN)
        return 1
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    failures = []

    def check(name, func):
        try:
            func()
            print("PASS %s" % name)
        except Skip as exc:
            print("SKIP %s: %s" % (name, exc))
        except Exception as exc:  # noqa: BLE001 - report every failure
            traceback.print_exc()
            print("FAIL %s: %s" % (name, exc))
            failures.append(name)

    def reader_is_registered():
        assert "DECOFFReader" in globals(), "LoadPlugin did not define DECOFFReader"
        proxy = servermanager.ProxyManager().GetPrototypeProxy("sources", "DECOFFReader")
        assert proxy is not None, "no sources/DECOFFReader proxy"
        assert proxy.GetXMLLabel() == "DEC OFF Reader", proxy.GetXMLLabel()
        assert proxy.GetProperty("FileName") is not None

    def shared_file(name):
        path = os.path.join(MESHES, name)
        if not os.path.isfile(path):
            message = "missing %s (set VTKDEC_SHARED_MESHES)" % path
            if os.environ.get("CI") == "true":
                raise AssertionError("CI=true and " + message)  # under CI: a failure
            raise Skip(message)
        return path

    def open_data_file_picks_the_reader():
        for name, (n_points, n_cells, sizes) in sorted(EXPECTED.items()):
            reader = OpenDataFile(shared_file(name))
            assert reader is not None, "OpenDataFile found no reader for %s" % name
            assert reader.GetXMLName() == "DECOFFReader", reader.GetXMLName()
            reader.UpdatePipeline()
            info = reader.GetDataInformation()
            assert info.GetNumberOfPoints() == n_points, info.GetNumberOfPoints()
            assert info.GetNumberOfCells() == n_cells, info.GetNumberOfCells()
            pd = servermanager.Fetch(reader)
            assert polygon_sizes(pd) == sizes, polygon_sizes(pd)
            Delete(reader)

    def function_reads_the_file():
        name = "double-torus-3-holes.off"
        reader = DECOFFReader(FileName=shared_file(name))  # noqa: F821 - from LoadPlugin
        reader.UpdatePipeline()
        n_points, n_cells, sizes = EXPECTED[name]
        pd = servermanager.Fetch(reader)
        assert pd.GetNumberOfPoints() == n_points and pd.GetNumberOfCells() == n_cells
        assert polygon_sizes(pd) == sizes
        header = pd.GetFieldData().GetAbstractArray("OFFHeader")
        assert header is not None and header.GetValue(0) == "OFF"
        Delete(reader)

    tmp = tempfile.mkdtemp(prefix="vtkdec-off-")

    def coff_colours_arrive():
        path = os.path.join(tmp, "colours.off")
        with open(path, "w") as handle:
            handle.write(COFF_TEXT)
        reader = OpenDataFile(path)
        assert reader.GetXMLName() == "DECOFFReader", reader.GetXMLName()
        reader.UpdatePipeline()
        info = reader.GetDataInformation()
        assert info.GetNumberOfPoints() == 5 and info.GetNumberOfCells() == 2
        assert "Colors" in reader.PointData.keys(), reader.PointData.keys()
        assert "Colors" in reader.CellData.keys(), reader.CellData.keys()
        pd = servermanager.Fetch(reader)
        point_colours = pd.GetPointData().GetArray("Colors")
        assert point_colours.GetNumberOfComponents() == 3
        assert [point_colours.GetTuple3(i) for i in range(5)] == [
            (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255), (0, 0, 0)]
        cell_colours = pd.GetCellData().GetArray("Colors")
        assert [cell_colours.GetTuple3(i) for i in range(2)] == [(10, 20, 30), (170, 170, 170)]
        Delete(reader)

    def factory_refuses_a_non_off_file():
        path = os.path.join(tmp, "not-really.off")
        with open(path, "w") as handle:
            handle.write("solid this is an STL file\n")
        eight = shared_file("eight.off")
        factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
        session = servermanager.ActiveConnection.Session
        assert not factory.CanReadFile(path, session), "CanReadFile accepted a non-OFF file"
        assert factory.CanReadFile(eight, session)
        assert factory.GetReaderName() == "DECOFFReader", factory.GetReaderName()

    try:
        check("reader proxy registered", reader_is_registered)
        check("OpenDataFile picks DECOFFReader for .off", open_data_file_picks_the_reader)
        check("DECOFFReader(FileName=...) reads polygons", function_reads_the_file)
        check("COFF vertex and face colours arrive", coff_colours_arrive)
        check("reader factory uses CanReadFile", factory_refuses_a_non_off_file)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print("FAILED: %s" % ", ".join(failures))
        return 1
    print("all OFF reader checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
