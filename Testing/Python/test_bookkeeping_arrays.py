"""Id and label arrays are never taken for a field (issue 9, item 2).

DEC Prepare Mesh, Edge Mesh and Topology write ids and labels (DECInputPointId,
DECInputCellId, DECOutputPointIds, EdgeId, EdgeKind, ComponentId). They carry
the information key vtkDECComplex.BOOKKEEPING(); the plugin's array menus
reject that key, so no DEC filter defaults to one in ParaView, and a filter
given one anyway warns. Masks (IsBoundary...) are values and stay selectable.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk

import dectest

KEY = vtkdec.vtkDECComplex.BOOKKEEPING()


def prepared_sphere():
    prepare = vtkdec.vtkDECPrepareMesh()
    prepare.SetInputData(meshes.icosphere(2))
    prepare.Update()
    return prepare.GetOutput()


def test_prepare_mesh_marks_its_id_arrays():
    out = prepared_sphere()
    for data, name in ((out.GetPointData(), "DECInputPointId"),
                       (out.GetCellData(), "DECInputCellId")):
        array = data.GetArray(name)
        assert array is not None and array.GetInformation().Get(KEY) == 1, name


def test_edge_mesh_and_topology_mark_ids_and_labels_but_not_masks():
    edge_mesh = vtkdec.vtkDECEdgeMesh()
    edge_mesh.SetInputData(meshes.hemisphere(2))
    edge_mesh.Update()
    cells = edge_mesh.GetOutput().GetCellData()
    for name in ("EdgeId", "EdgeKind"):
        assert cells.GetArray(name).GetInformation().Get(KEY) == 1, name
    topology = vtkdec.vtkDECTopology()
    topology.SetInputData(meshes.hemisphere(2))
    topology.Update()
    points = topology.GetOutput().GetPointData()
    assert points.GetArray("ComponentId").GetInformation().Get(KEY) == 1
    boundary = points.GetArray("IsBoundary")
    assert boundary is not None and not boundary.GetInformation().Has(KEY)


@pytest.mark.parametrize("name", ["DECInputPointId", "vtkOriginalPointIds"])
def test_a_filter_given_an_id_array_warns(name):
    pd = prepared_sphere()
    if name != "DECInputPointId":
        ids = numpy_to_vtk(np.arange(pd.GetNumberOfPoints(), dtype=float), deep=1)
        ids.SetName(name)
        pd.GetPointData().AddArray(ids)
    lap = vtkdec.vtkDECLaplacian()
    lap.SetInputData(pd)
    lap.SetInputArrayToProcess(0, 0, 0, 0, name)
    _, errors, warnings = dectest.run_filter(lap)
    assert not errors, errors
    assert any(name in w and "ids" in w for w in warnings), warnings


def test_a_mask_is_a_field_without_a_warning():
    topology = vtkdec.vtkDECTopology()
    topology.SetInputData(meshes.hemisphere(2))
    heat = vtkdec.vtkDECHeatSolve()
    heat.SetInputConnection(topology.GetOutputPort())
    heat.SetInputArrayToProcess(0, 0, 0, 0, "IsBoundary")
    _, errors, warnings = dectest.run_filter(heat)
    assert not errors and not any("ids" in w for w in warnings), errors + warnings


PVPYTHON_SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Sphere, Calculator
LoadPlugin(sys.argv[1], remote=False, ns=globals())
prepared = DECPrepareMesh(Input=Sphere())
prepared.UpdatePipeline()  # the array menus list what the data has
for name in ("DECLaplacian", "DECHeatSolve", "DECGeodesicDistance", "DECGradient",
             "DECHodgeStar", "DECPoissonSolve"):
    proxy = globals()[name](Input=prepared)
    prop = proxy.GetProperty("SelectInputArray").SMProperty
    domain = prop.FindDomain("vtkSMArrayListDomain")
    listed = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
    print("LISTED", name, ",".join(listed))
    print("DEFAULT", name, list(proxy.SelectInputArray)[-1])
with_field = Calculator(Input=prepared, ResultArrayName="height", Function="coordsZ")
with_field.UpdatePipeline()
lap = DECLaplacian(Input=with_field)
print("DEFAULT_WITH_FIELD", lap.SelectInputArray[1])
# A source mask is never defaulted to the active scalars: every non-zero point would be a source.
geo = DECGeodesicDistance(Input=with_field)
print("GEODESIC_WITH_FIELD", list(geo.SelectInputArray)[-1])
poisson = DECPoissonSolve(Input=with_field)
print("POISSON_MASKS_WITH_FIELD", list(poisson.DirichletValues)[-1], list(poisson.FixedPoints)[-1])
"""


def test_plugin_array_menus_leave_out_ids(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, "bookkeeping_pv.py")
    out = result.stdout
    assert result.returncode == 0, out + result.stderr
    listed = [line.split(" ", 2) for line in out.splitlines() if line.startswith("LISTED ")]
    defaults = [line.split(" ", 2) for line in out.splitlines() if line.startswith("DEFAULT ")]
    assert len(listed) == 6 and len(defaults) == 6, out + result.stderr
    for _, name, arrays in listed:
        assert "DECInputPointId" not in arrays.split(","), (name, arrays)
    for _, name, default in defaults:
        assert default != "DECInputPointId", (name, default)
    geodesic = dict((n, d) for _, n, d in defaults)["DECGeodesicDistance"]
    assert geodesic == "None"
    # A real field is picked when there is one.
    assert "DEFAULT_WITH_FIELD height" in out, out
    assert "GEODESIC_WITH_FIELD None" in out, out
    assert "POISSON_MASKS_WITH_FIELD None None" in out, out
