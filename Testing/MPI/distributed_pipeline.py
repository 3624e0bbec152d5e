# SPDX-License-Identifier: BSD-3-Clause
"""Run DEC filters in ParaView's distributed engine and save what each rank owns.

Started by Testing/Python/test_distributed_pieces.py as
``mpirun -np N pvbatch distributed_pipeline.py PLUGIN INPUT OUTPUT.npz SET [aggregate]``
(N = 1 is the serial run). SET is "local" (the filters that run on the pieces),
"global" (the solvers and the filters that need the whole mesh) or "all";
"aggregate" gathers the pieces to rank 0 first (Aggregate Dataset), as the
global filters' error tells a user to. INPUT is a .vtp (read on rank 0, then Redistribute DataSet and
Extract Surface spread it over the ranks, as a user would) or a .pvtp (each rank
reads its own pieces, an empty one among them). Every step of STEPS runs on that
input; its outputs are fetched to rank 0 (ghost copies included, then dropped:
only owned points and cells are saved, keyed by their coordinates so that the
test can match them with the serial run whatever the partition).
"""

import json
import sys

import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, source, output = sys.argv[1], sys.argv[2], sys.argv[3]
simple.LoadPlugin(plugin, remote=True, ns=globals())  # pvbatch: the ranks are the server

if source.endswith(".pvtp"):
    base = simple.XMLPartitionedPolydataReader(FileName=[source])
else:
    reader = simple.XMLPolyDataReader(FileName=[source])
    base = simple.ExtractSurface(Input=simple.RedistributeDataSet(Input=reader))
step_set = sys.argv[4] if len(sys.argv) > 4 else "local"
if len(sys.argv) > 5 and sys.argv[5] == "aggregate":
    base = simple.AggregateDataset(Input=base, NumberOfTargetProcesses=1)

# (label, proxy, properties, upstream label or None): the local operators, the
# chains through a 1-form, and the filters with global values.
STEPS = [
    ("angle_defect", "DECAngleDefect", {}, None),
    ("angle_defect_bary", "DECAngleDefect", {"DualType": "Barycentric"}, None),
    ("curvature", "DECCurvature", {}, None),
    ("d0", "DECExteriorDerivative", {"SelectInputArray": ["POINTS", "f"]}, None),
    ("star0", "DECHodgeStar", {"SelectInputArray": ["POINTS", "f"]}, None),
    ("laplacian", "DECLaplacian", {"SelectInputArray": ["POINTS", "f"]}, None),
    ("gradient", "DECGradient", {"SelectInputArray": ["POINTS", "f"]}, None),
    ("derham0", "DECdeRham", {"Degree": 0, "Expression": "x*y+z"}, None),
    ("derham2", "DECdeRham", {"Degree": 2, "Expression": "-y*iHat + x*jHat + z*kHat"}, None),
    ("flat", "DECFlat", {"SelectInputArray": ["POINTS", "V"], "OutputArrayName": "w"}, None),
    ("d1", "DECExteriorDerivative", {"SelectInputArray": ["FIELD", "w"]}, "flat"),
    ("star1", "DECHodgeStar", {"SelectInputArray": ["FIELD", "w"]}, "flat"),
    ("sharp", "DECSharp", {"SelectInputArray": ["FIELD", "w"]}, "flat"),
    ("divergence", "DECDivergence", {"SelectInputArray": ["POINTS", "V"]}, None),
    ("curl", "DECCurl", {"SelectInputArray": ["POINTS", "V"]}, None),
    ("edge_mesh", "DECEdgeMesh", {}, "flat"),
    ("edge_mesh_dual", "DECEdgeMesh", {"IncludeDualEdges": 1, "DualType": "Barycentric"}, "flat"),
    ("dual_mesh", "DECDualMesh", {}, None),
    ("dual_edges", "DECDualMesh", {"OutputDualEdges": 1}, None),
]
# Global solves and whole-mesh filters: heat and Poisson solved on the pieces (PETSc), in
# each scheme and boundary condition; the others gathered or refused on split input.
HEAT = {"SelectInputArray": ["POINTS", "f"]}
POISSON = {"SelectInputArray": ["POINTS", "f"], "DirichletValues": ["POINTS", "None"],
           "FixedPoints": ["POINTS", "None"]}
GLOBAL_STEPS = [
    ("heat", "DECHeatSolve", HEAT, None),
    ("heat_cn_dirichlet", "DECHeatSolve", dict(HEAT, Scheme=2, BoundaryCondition=1), None),
    ("heat_explicit", "DECHeatSolve", dict(HEAT, Scheme=1, TimeScale=0, Time=2e-5), None),
    # alpha dt far beyond the mesh's scale: the serial run takes its long-time path.
    ("heat_long", "DECHeatSolve", dict(HEAT, Time=1e9, NumberOfSteps=2), None),
    ("heat_intrinsic", "DECHeatSolve", dict(HEAT, IntrinsicDelaunay=1), None),
    ("poisson", "DECPoissonSolve", POISSON, None),
    ("poisson_neumann", "DECPoissonSolve", dict(POISSON, BoundaryCondition=0), None),
    ("poisson_values", "DECPoissonSolve", dict(POISSON, DirichletValues=["POINTS", "f"]), None),
    ("geodesic", "DECGeodesicDistance", {"SelectInputArray": ["POINTS", "src"]}, None),
    ("geodesic_plain", "DECGeodesicDistance", {"SelectInputArray": ["POINTS", "src"],
                                               "IntrinsicDelaunay": 0, "BoundaryCondition": 0},
     None),
    ("geodesic_dirichlet", "DECGeodesicDistance", {"SelectInputArray": ["POINTS", "src"],
                                                   "BoundaryCondition": 1}, None),
    # Two sources: on one component (held at 0 both) or one on each.
    ("geodesic_two", "DECGeodesicDistance", {"SelectInputArray": ["POINTS", "src2"]}, None),
    ("flat_h", "DECFlat", {"SelectInputArray": ["POINTS", "V"], "OutputArrayName": "w"}, None),
    ("hodge", "DECHodgeDecomposition", {"SelectInputArray": ["FIELD", "w"]}, "flat_h"),
    ("hodge_circumcentric", "DECHodgeDecomposition", {"SelectInputArray": ["FIELD", "w"],
                                                      "DualType": 1}, "flat_h"),
    # The harmonic basis needs the whole mesh: gathered.
    ("hodge_basis", "DECHodgeDecomposition", {"SelectInputArray": ["FIELD", "w"],
                                              "ComputeHarmonicBasis": 1}, "flat_h"),
    ("topology", "DECTopology", {}, None),
    ("prepare", "DECPrepareMesh", {}, None),
]
STEPS = {"local": STEPS, "global": GLOBAL_STEPS, "all": STEPS + GLOBAL_STEPS}[step_set]
only = None


def owned(data):
    """Owned points (coordinates, arrays) and owned cells (keys, arrays) of a fetched output."""
    result = {}
    if data is None or data.GetNumberOfPoints() == 0:
        return result
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    pd, cd = data.GetPointData(), data.GetCellData()
    ghost_points = pd.GetArray("vtkGhostType")
    keep = np.ones(len(points), bool) if ghost_points is None else \
        (vtk_to_numpy(ghost_points) & 1) == 0
    result["points"] = points[keep]
    for i in range(pd.GetNumberOfArrays()):
        array = pd.GetArray(i)
        if array is not None and array.GetName() not in ("vtkGhostType",):
            result["pd/" + array.GetName()] = vtk_to_numpy(array)[keep]
    # Cells by the sorted coordinates of their points (padded to 3 points).
    ncells = data.GetNumberOfCells()
    keys = np.full((ncells, 9), np.nan)
    first = np.zeros((ncells, 3))  # a line's first point: the direction of its edge
    types = np.array([data.GetCellType(c) for c in range(ncells)], np.int32)
    for c in range(ncells):
        ids = data.GetCell(c).GetPointIds()
        # The three smallest corners: the same whichever corner a polygon starts at.
        corners = sorted(tuple(points[ids.GetId(k)]) for k in range(ids.GetNumberOfIds()))[:3]
        keys[c, :3 * len(corners)] = np.ravel(corners)
        first[c] = points[ids.GetId(0)] if ids.GetNumberOfIds() else 0.0
    ghost_cells = cd.GetArray("vtkGhostType")
    keep = np.ones(ncells, bool) if ghost_cells is None else (vtk_to_numpy(ghost_cells) & 1) == 0
    result["cells"] = keys[keep]
    result["first"] = first[keep]
    result["types"] = types[keep]
    for i in range(cd.GetNumberOfArrays()):
        array = cd.GetArray(i)
        if array is not None and array.GetName() not in ("vtkGhostType",):
            result["cd/" + array.GetName()] = vtk_to_numpy(array)[keep]
    return result


def field_values(data):
    """One-value field arrays of rank 0's own output (fetching would pass them as text)."""
    result = {}
    fd = data.GetFieldData() if data is not None else None
    for i in range(fd.GetNumberOfArrays() if fd is not None else 0):
        array = fd.GetArray(i)
        if array is not None and array.GetNumberOfTuples() == 1:
            result["fd/" + array.GetName()] = vtk_to_numpy(array).ravel()
    return result


saved = {}
proxies = {}
for label, name, properties, upstream in STEPS:
    if only and label not in only:
        continue
    proxy = globals()[name](Input=proxies[upstream] if upstream else base, **properties)
    proxies[label] = proxy
    proxy.UpdatePipeline()
    for port in range(proxy.GetNumberOfOutputPorts()):
        fetched = sm.Fetch(proxy, idx=port)
        if fetched is None or not fetched.IsA("vtkPolyData"):
            continue
        for key, value in owned(fetched).items():
            saved["%s/%d/%s" % (label, port, key)] = value
        local = proxy.GetClientSideObject().GetOutputDataObject(port)
        for key, value in field_values(local).items():
            saved["%s/%d/%s" % (label, port, key)] = value
np.savez(output, **saved)
