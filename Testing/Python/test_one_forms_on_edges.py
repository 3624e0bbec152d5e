"""1-forms you can see (issue 9, item 5): a second output port, "Edges".

Every filter whose result is a 1-form (field data, one tuple per edge in
DECEdges order) also gives, on output port 1, the mesh as its primal edges
(line e = edge e) with every 1-form as cell data, so ParaView colours it in one
click. Checked against the field data itself and against the edge endpoints.
"""
import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import dectest


def sphere_with_z_and_a_one_form():
    pd = meshes.icosphere(2)
    points = vtk_to_numpy(pd.GetPoints().GetData())
    z = numpy_to_vtk(points[:, 2].copy(), deep=1)
    z.SetName("z")
    pd.GetPointData().AddArray(z)
    vectors = numpy_to_vtk(np.cross([0.0, 0.0, 1.0], points), deep=1)
    vectors.SetName("v")
    pd.GetPointData().AddArray(vectors)
    return pd


def configure(name, f):
    if name in ("vtkDECExteriorDerivative", "vtkDECHodgeStar"):
        f.SetInputArrayToProcess(0, 0, 0, 0, "z")  # d z or *0 z
    if name == "vtkDECFlat":
        f.SetInputArrayToProcess(0, 0, 0, 0, "v")
    if name == "vtkDECDeRham":
        f.SetDegree(1)


@pytest.mark.parametrize("name", ["vtkDECExteriorDerivative", "vtkDECFlat", "vtkDECDeRham",
                                  "vtkDECHodgeDecomposition"])
def test_the_edges_port_carries_every_one_form_as_cell_data(name):
    pd = sphere_with_z_and_a_one_form()
    if name == "vtkDECHodgeDecomposition":
        d = vtkdec.vtkDECDeRham()
        d.SetDegree(1)
        d.SetInputData(pd)
        d.Update()
        pd = d.GetOutput()
    f = getattr(vtkdec, name)()
    f.SetInputData(pd)
    configure(name, f)
    if name == "vtkDECHodgeDecomposition":
        f.SetInputArrayToProcess(0, 0, 0, 2, "DeRham")
    assert f.GetNumberOfOutputPorts() == 2
    f.Update()
    out, edges = f.GetOutput(0), f.GetOutput(1)
    table = vtk_to_numpy(out.GetFieldData().GetArray("DECEdges")).reshape(-1, 2)
    assert edges.GetNumberOfLines() == len(table)
    # Line e joins the endpoints of edge e.
    conn = vtk_to_numpy(edges.GetLines().GetConnectivityArray()).reshape(-1, 2)
    np.testing.assert_array_equal(conn, table)
    fd = out.GetFieldData()
    one_forms = [fd.GetAbstractArray(i).GetName() for i in range(fd.GetNumberOfArrays())
                 if fd.GetAbstractArray(i).GetNumberOfTuples() == len(table)
                 and fd.GetAbstractArray(i).GetName() != "DECEdges"]
    assert one_forms, "no 1-form in the output"
    for array_name in one_forms:
        np.testing.assert_array_equal(
            vtk_to_numpy(edges.GetCellData().GetArray(array_name)),
            vtk_to_numpy(out.GetFieldData().GetArray(array_name)))


def test_the_exterior_derivative_on_the_edges_is_the_difference_of_endpoint_values():
    pd = sphere_with_z_and_a_one_form()
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(pd)
    d.SetInputArrayToProcess(0, 0, 0, 0, "z")
    d.Update()
    edges = d.GetOutput(1)
    z = vtk_to_numpy(edges.GetPointData().GetArray("z"))
    conn = vtk_to_numpy(edges.GetLines().GetConnectivityArray()).reshape(-1, 2)
    dz = vtk_to_numpy(edges.GetCellData().GetArray("ExteriorDerivative"))
    np.testing.assert_allclose(dz, z[conn[:, 1]] - z[conn[:, 0]], atol=1e-15)


def test_a_failed_filter_leaves_both_ports_empty():
    d = vtkdec.vtkDECExteriorDerivative()
    d.SetInputData(meshes.icosphere(1))
    d.SetInputArrayToProcess(0, 0, 0, 0, "no such array")
    _, errors, _ = dectest.run_filter(d)
    assert errors
    assert d.GetOutput(0).GetNumberOfPoints() == 0 and d.GetOutput(1).GetNumberOfPoints() == 0


PVPYTHON_SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Sphere, Calculator, OutputPort, Show, ColorBy, Render
from paraview import servermanager
LoadPlugin(sys.argv[1], remote=False, ns=globals())
mesh = DECPrepareMesh(Input=Sphere())
z = Calculator(Input=mesh, ResultArrayName="z", Function="coordsZ")
d = DECExteriorDerivative(Input=z, SelectInputArray=["POINTS", "z"])
print("PORTS", d.SMProxy.GetNumberOfOutputPorts(), d.SMProxy.GetOutputPortName(1))
edges = servermanager.Fetch(d, idx=1)
print("EDGES", edges.GetNumberOfLines(), edges.GetCellData().GetArray("ExteriorDerivative") is not None)
display = Show(OutputPort(d, 1))
ColorBy(display, ("CELLS", "ExteriorDerivative"))
Render()
print("COLORED", display.ColorArrayName[1])
"""


def test_plugin_offers_the_edges_port_for_colouring(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, "edges_port_pv.py")
    out = result.stdout
    assert result.returncode == 0, out + result.stderr
    assert "PORTS 2 Edges" in out, out + result.stderr
    line = [l for l in out.splitlines() if l.startswith("EDGES ")][0].split()
    assert int(line[1]) > 0 and line[2] == "True", out
    assert "COLORED ExteriorDerivative" in out, out
