"""Any vtkDataSet in (issue 9, item 6): its triangle surface is used.

The output of Clip or Threshold is a vtkUnstructuredGrid; a tetrahedral volume
is one too. Every DEC filter takes such input, extracts the outer surface
(triangulated), says so in the field data string DECExtractedSurface and
keeps vtkOriginalPointIds to map back. A multiblock data set is computed block
by block (VTK's composite pipeline).
"""
import math

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkDelaunay3D

import dectest


def as_unstructured_grid(pd):
    append = vtkAppendFilter()
    append.SetInputData(pd)
    append.Update()
    grid = vtkUnstructuredGrid()
    grid.ShallowCopy(append.GetOutput())
    return grid


def with_z(data):
    z = numpy_to_vtk(vtk_to_numpy(data.GetPoints().GetData())[:, 2].copy(), deep=1)
    z.SetName("z")
    data.GetPointData().AddArray(z)
    data.GetPointData().SetActiveScalars("z")
    return data


def test_a_triangle_grid_gives_the_same_laplacian_as_the_polydata():
    pd = with_z(meshes.icosphere(3))
    grid = as_unstructured_grid(pd)
    results = []
    for data in (pd, grid):
        lap = vtkdec.vtkDECLaplacian()
        lap.SetInputData(data)
        out, errors, _ = dectest.run_filter(lap)
        assert not errors, errors
        results.append((out, vtk_to_numpy(out.GetPointData().GetArray("Laplacian"))))
    (pd_out, pd_lap), (grid_out, grid_lap) = results
    assert pd_out.GetFieldData().GetAbstractArray("DECExtractedSurface") is None
    note = grid_out.GetFieldData().GetAbstractArray("DECExtractedSurface").GetValue(0)
    assert "vtkUnstructuredGrid" in note and "1280 triangles" in note
    # Same vertices, possibly renumbered: map through vtkOriginalPointIds.
    ids = vtk_to_numpy(grid_out.GetPointData().GetArray("vtkOriginalPointIds"))
    np.testing.assert_allclose(grid_lap, pd_lap[ids], rtol=1e-12, atol=1e-12)


def test_a_tetrahedral_volume_gives_its_boundary_surface():
    """The boundary of a tetrahedralised ball is a sphere: chi = 2, total defect 4 pi."""
    points = vtk_to_numpy(meshes.icosphere(2).GetPoints().GetData())
    cloud = meshes.from_arrays(np.vstack([points, 0.5 * points, [[0.0, 0.0, 0.0]]]),
                               np.zeros((0, 3), int))
    delaunay = vtkDelaunay3D()
    delaunay.SetInputData(cloud)
    delaunay.Update()
    volume = delaunay.GetOutput()
    assert volume.GetNumberOfCells() > 0
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(volume)
    out, errors, _ = dectest.run_filter(defect)
    assert not errors, errors
    assert out.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 2
    total = out.GetFieldData().GetArray("TotalAngleDefect").GetValue(0)
    assert total == pytest.approx(4 * math.pi, abs=1e-9)
    assert out.GetNumberOfPolys() == 320  # the icosphere's own triangles


@pytest.mark.parametrize("name", ["vtkDECPrepareMesh", "vtkDECCurvature", "vtkDECDeRham",
                                  "vtkDECTopology"])
def test_filters_with_their_own_start_take_a_grid_too(name):
    grid = as_unstructured_grid(with_z(meshes.icosphere(2)))
    f = getattr(vtkdec, name)()
    f.SetInputData(grid)
    out, errors, _ = dectest.run_filter(f)
    assert not errors, errors
    assert out.GetNumberOfPoints() > 0
    assert out.GetFieldData().GetAbstractArray("DECExtractedSurface") is not None


def test_a_multiblock_input_is_computed_block_by_block():
    """VTK's composite pipeline runs the filter on each block: each block is its own mesh
    (blocks are not glued; Merge Blocks first to treat them as one)."""
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, with_z(meshes.icosphere(2)))
    blocks.SetBlock(1, as_unstructured_grid(with_z(meshes.icosphere(1, radius=2.0))))
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(blocks)
    out, errors, _ = dectest.run_filter(defect)
    assert not errors, errors
    assert out.GetNumberOfBlocks() == 2
    for k in range(2):
        block = out.GetBlock(k)
        assert block.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 2


PVPYTHON_SCRIPT = """
import sys
from paraview.simple import LoadPlugin, Sphere, Clip
from paraview import servermanager
LoadPlugin(sys.argv[1], remote=False, ns=globals())
# ParaView's Sphere has zero-area triangles at its poles: prepare it, then clip it.
clip = Clip(Input=DECPrepareMesh(Input=Sphere(ThetaResolution=32, PhiResolution=32)),
            Crinkleclip=1)  # whole cells: a cut through triangles makes slivers
clip.UpdatePipeline()
print("CLIP", clip.GetDataInformation().GetDataSetTypeAsString())
for name in ("DECPrepareMesh", "DECCurvature", "DECLaplacian", "DECTopology", "DECdeRham"):
    proxy = globals()[name](Input=clip)
    if name == "DECLaplacian":
        proxy.SelectInputArray = ["POINTS", "Normals"]
    domain = proxy.GetProperty("Input").SMProperty.FindDomain("vtkSMDataTypeDomain")
    accepted = bool(domain.IsInDomain(clip.SMProxy, 0))
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
    note = data.GetFieldData().GetAbstractArray("DECExtractedSurface")
    print("FILTER", name, accepted, data.GetNumberOfPoints() > 0, note is not None)
"""


def test_plugin_filters_are_offered_for_a_clip_output(run_pvpython):
    result = run_pvpython(PVPYTHON_SCRIPT, "any_data_set_pv.py")
    out = result.stdout
    assert result.returncode == 0, out + result.stderr
    assert "CLIP vtkUnstructuredGrid" in out, out
    rows = [line.split() for line in out.splitlines() if line.startswith("FILTER ")]
    assert len(rows) == 5, out + result.stderr
    for _, name, accepted, computed, noted in rows:
        assert (accepted, computed, noted) == ("True", "True", "True"), (name, out)


def test_the_surface_of_an_unchanged_grid_is_extracted_once_and_its_factors_reused():
    """Updating a filter again on the same grid (only a property changed) reuses the extracted
    surface, hence its complex and the factorization keyed by that complex; a changed grid
    gives a new surface."""
    grid = as_unstructured_grid(with_z(meshes.icosphere(3)))
    heat = vtkdec.vtkDECHeatSolve()
    heat.SetInputData(grid)
    heat.SetInputArrayToProcess(0, 0, 0, 0, "z")
    heat.Update()
    assert heat.GetNumberOfFactorizations() == 1
    heat.SetOutputArrayName("other")  # not part of the system
    heat.Update()
    assert heat.GetNumberOfFactorizations() == 1
    assert heat.GetOutput().GetPointData().GetArray("other") is not None
    grid.GetPoints().Modified()  # the mesh may have moved: extract and factor again
    heat.Update()
    assert heat.GetNumberOfFactorizations() == 2
