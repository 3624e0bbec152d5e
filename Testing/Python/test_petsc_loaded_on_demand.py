"""PETSc is loaded only by a distributed solve, not by every process that uses vtkDEC.

The distributed solver's PETSc backend is its own library, DECFiltersPETSc, opened by
DECFilters at the first solve on pieces (Filters/Algorithms/vtkDECDistributedSolver.h).
A serial process that imports vtkdec and runs a global solve must not map PETSc or the
backend; the MPI tests (test_distributed_pieces.py) show the backend loading where it is
needed (every distributed solve there reports PETSc's residual).
"""

import os
import subprocess
import sys

import dectest

SERIAL = """
import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
sphere = meshes.icosphere(3)
z = numpy_to_vtk(vtk_to_numpy(sphere.GetPoints().GetData())[:, 2].copy(), deep=1)
z.SetName("z")
sphere.GetPointData().AddArray(z)
solve = vtkdec.vtkDECPoissonSolve()
solve.SetInputData(sphere)
solve.SetInputArrayToProcess(0, 0, 0, 0, "z")
solve.Update()
assert solve.GetOutput().GetPointData().GetArray("Solution") is not None
print("SOLVER", solve.GetOutput().GetFieldData().GetAbstractArray("DECSolver").GetValue(0))
with open("/proc/self/maps") as maps:
    mapped = {line.split()[-1] for line in maps if "/" in line}
print("MAPPED", " ".join(sorted(os.path.basename(m) for m in mapped)))
"""


def test_a_serial_solve_maps_neither_petsc_nor_the_backend():
    backend = os.path.join(dectest.BUILD_DIR, "lib", "libDECFiltersPETSc.so")
    # Not vacuous: this build has the backend, and the backend links PETSc.
    dectest.require(os.path.exists(backend), "this build has no PETSc backend")
    linked = subprocess.run(["ldd", backend], capture_output=True, text=True).stdout
    assert "libpetsc" in linked, linked
    done = subprocess.run([sys.executable, "-c", "import os\n" + SERIAL], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    solver = [l for l in done.stdout.splitlines() if l.startswith("SOLVER")][0]
    assert "PETSc" not in solver  # the serial solve is CHOLMOD's (or Eigen's)
    mapped = [l for l in done.stdout.splitlines() if l.startswith("MAPPED")][0].split()[1:]
    assert any(name.startswith("libDECFilters") for name in mapped), mapped  # vtkdec loaded
    assert not [name for name in mapped if "petsc" in name.lower()], mapped
