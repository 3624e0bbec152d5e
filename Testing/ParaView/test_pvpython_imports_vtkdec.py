"""pvpython sees the same wrapped module as plain Python: `import vtkdec` works
and a filter gives the right numbers (Laplacian of z on an icosphere ~ -2 z).
Run: pvpython --dr test_pvpython_imports_vtkdec.py (PYTHONPATH=<build>/python)."""
import sys

import numpy as np

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy


def main():
    sphere = meshes.icosphere(4)
    z = vtk_to_numpy(sphere.GetPoints().GetData())[:, 2].copy()
    array = numpy_to_vtk(z, deep=1)
    array.SetName("z")
    sphere.GetPointData().AddArray(array)
    laplacian = vtkdec.vtkDECLaplacian()
    laplacian.SetInputData(sphere)
    laplacian.SetInputArrayToProcess(0, 0, 0, 0, "z")
    laplacian.Update()
    values = vtk_to_numpy(laplacian.GetOutput().GetPointData().GetArray("Laplacian"))
    error = np.abs(values + 2 * z).max()
    # Level 4 icosphere: the mixed (= Voronoi here) mass gives about 0.0076.
    if not error < 0.01:
        print("FAILED: max |Laplacian z + 2 z| = %g" % error)
        return 1
    print("pvpython imports vtkdec from %s; max |L z + 2z| = %.4g" % (vtkdec.__file__, error))
    return 0


if __name__ == "__main__":
    sys.exit(main())
