#!/usr/bin/env python3
"""Generate the small test meshes stored in ``Data/``.

Writes binary, zlib-compressed ``.vtp`` files next to this script:

* ``sphere_ico3.vtp``  -- icosphere, 3 subdivision levels (642 V, 1280 F)
* ``torus.vtp``        -- default torus (1152 V, 2304 F)
* ``hemisphere.vtp``   -- default hemisphere (180 V, 326 F)
* ``disk.vtp``         -- default disk (217 V, 384 F)
* ``obtuse_grid.vtp``  -- default obtuse grid (169 V, 288 F)

The generators come from ``Python/vtkdec/meshes.py``, which is loaded
directly from its file path so that this script runs without building
(or importing) the compiled vtkdec module::

    /usr/bin/python3 Data/generate_data.py [output_dir]
"""

import importlib.util
import os
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES_PY = os.path.join(HERE, os.pardir, "Python", "vtkdec", "meshes.py")


def load_meshes():
    """Import ``meshes.py`` by path, bypassing ``vtkdec/__init__.py``."""
    spec = importlib.util.spec_from_file_location("vtkdec_meshes",
                                                  MESHES_PY)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def datasets(meshes):
    """Return the ``{file name: vtkPolyData}`` mapping to write."""
    return {
        "sphere_ico3.vtp": meshes.icosphere(3),
        "torus.vtp": meshes.torus(),
        "hemisphere.vtp": meshes.hemisphere(),
        "disk.vtp": meshes.disk(),
        "obtuse_grid.vtp": meshes.obtuse_grid(),
    }


def write_vtp(polydata, path):
    """Write ``polydata`` as a binary, zlib-compressed XML PolyData file."""
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    if writer.Write() != 1:
        raise RuntimeError("failed to write %s" % path)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    out_dir = argv[0] if argv else HERE
    os.makedirs(out_dir, exist_ok=True)
    meshes = load_meshes()
    for name, polydata in datasets(meshes).items():
        path = os.path.join(out_dir, name)
        write_vtp(polydata, path)
        print("%-16s %7d points %7d triangles %8d bytes"
              % (name, polydata.GetNumberOfPoints(),
                 polydata.GetNumberOfCells(), os.path.getsize(path)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
