"""PLY and STL input (issue 3, section 1): VTK's readers, plus vtkDECPLYReader
for the triangle strips that vtkPLYReader drops. References are written and
computed in the test."""
import struct

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOPLY import vtkPLYReader

import dectest

STRIP_POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0), (2, 0, 0), (3, 0, 0)]
# Two strips in one list: 0 1 2 3 4, restart, 4 3 5 5 6 whose repeated 5 makes
# the two degenerate "turn" triangles (3, 5, 5) and (5, 5, 6), which are dropped.
STRIP = [0, 1, 2, 3, 4, -1, 4, 3, 5, 5, 6]
EXPECTED = [(0, 1, 2), (2, 1, 3), (2, 3, 4), (4, 3, 5)]


def ascii_ply(points, strips, faces=()):
    lines = ["ply", "format ascii 1.0", "element vertex %d" % len(points),
             "property float x", "property float y", "property float z"]
    if faces:
        lines += ["element face %d" % len(faces), "property list uchar int vertex_indices"]
    lines += ["element tristrips %d" % len(strips), "property list int int vertex_indices",
              "end_header"]
    lines += ["%g %g %g" % p for p in points]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    lines += ["%d %s" % (len(s), " ".join(map(str, s))) for s in strips]
    return "\n".join(lines) + "\n"


def binary_ply(points, strips):
    header = "\n".join(["ply", "format binary_little_endian 1.0",
                        "element vertex %d" % len(points),
                        "property float x", "property float y", "property float z",
                        "element tristrips %d" % len(strips),
                        "property list int int vertex_indices", "end_header"]) + "\n"
    body = b"".join(struct.pack("<3f", *p) for p in points)
    body += b"".join(struct.pack("<i%di" % len(s), len(s), *s) for s in strips)
    return header.encode() + body


def read(reader_class, path):
    reader = reader_class()
    reader.SetFileName(str(path))
    return dectest.run_filter(reader)


def triangles_of(pd):
    return [tuple(t) for t in meshes.to_arrays(pd)[1]]


def test_vtk_ply_reader_drops_triangle_strips(tmp_path):
    # The reason vtkDECPLYReader exists; if VTK starts reading strips, this tells us.
    path = tmp_path / "strips.ply"
    path.write_text(ascii_ply(STRIP_POINTS, [STRIP]))
    out, _, _ = read(vtkPLYReader, path)
    assert out.GetNumberOfPoints() == len(STRIP_POINTS) and out.GetNumberOfCells() == 0


@pytest.mark.parametrize("encoding", ["ascii", "binary"])
def test_dec_ply_reader_reads_strips_as_oriented_triangles(tmp_path, encoding):
    path = tmp_path / ("strips_%s.ply" % encoding)
    if encoding == "ascii":
        path.write_text(ascii_ply(STRIP_POINTS, [STRIP]))
    else:
        path.write_bytes(binary_ply(STRIP_POINTS, [STRIP]))
    out, errors, _ = read(vtkdec.vtkDECPLYReader, path)
    assert not errors
    assert triangles_of(out) == EXPECTED
    assert out.GetFieldData().GetArray("DECNumberOfStripTriangles").GetValue(0) == len(EXPECTED)
    # Consistent orientation: every directed edge at most once.
    directed = [(t[k], t[(k + 1) % 3]) for t in EXPECTED for k in range(3)]
    assert len(directed) == len(set(directed))
    np.testing.assert_allclose(vtk_to_numpy(out.GetPoints().GetData()), STRIP_POINTS)


def test_faces_and_strips_together_keep_faces_first(tmp_path):
    path = tmp_path / "mixed.ply"
    path.write_text(ascii_ply(STRIP_POINTS, [[3, 4, 5, 6]], faces=[(0, 1, 3, 2)]))
    out, errors, _ = read(vtkdec.vtkDECPLYReader, path)
    assert not errors
    prepared, errors, _ = dectest.run_filter(_prepare(out))
    assert not errors
    assert prepared.GetNumberOfPolys() == 2 + 2  # the quad split in two, plus the strip
    assert out.GetNumberOfPolys() == 1 + 2


def _prepare(pd):
    f = vtkdec.vtkDECPrepareMesh()
    f.SetInputData(pd)
    return f


def test_strip_index_out_of_range_is_an_error(tmp_path):
    path = tmp_path / "bad.ply"
    path.write_text(ascii_ply(STRIP_POINTS, [[0, 1, 99]]))
    out, errors, _ = read(vtkdec.vtkDECPLYReader, path)
    assert errors and "out of range" in errors[0] and "tristrips element 0" in errors[0]
    assert out.GetNumberOfPoints() == 0


def test_a_stripped_sphere_round_trips_through_the_dec_filters(tmp_path):
    # Every icosphere triangle written as its own 3-index strip: same surface.
    pd = meshes.icosphere(2)
    points, triangles = meshes.to_arrays(pd)
    path = tmp_path / "sphere.ply"
    path.write_bytes(binary_ply([tuple(p) for p in points], [list(t) for t in triangles]))
    out, errors, _ = read(vtkdec.vtkDECPLYReader, path)
    assert not errors
    np.testing.assert_array_equal(np.array(triangles_of(out)), triangles)
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(out)
    result, errors, _ = dectest.run_filter(defect)
    assert not errors
    assert abs(vtk_to_numpy(result.GetPointData().GetArray("AngleDefect")).sum() - 4 * np.pi) < 1e-5


def test_stl_through_vtk_reader_is_welded_and_dec_ready(tmp_path):
    # An octahedron as ASCII STL: every facet repeats its corners.
    p = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5),
             (0, 3, 5)]
    lines = ["solid octahedron"]
    for f in faces:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex %g %g %g" % tuple(p[i]) for i in f]
        lines += ["endloop", "endfacet"]
    lines.append("endsolid octahedron")
    path = tmp_path / "octahedron.stl"
    path.write_text("\n".join(lines) + "\n")
    out, errors, _ = read(vtkSTLReader, path)  # merges coincident points by default
    assert not errors and out.GetNumberOfPoints() == 6 and out.GetNumberOfPolys() == 8
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(out)
    result, errors, _ = dectest.run_filter(defect)
    assert not errors
    assert result.GetFieldData().GetArray("EulerCharacteristic").GetValue(0) == 2
    # Four 60-degree angles at each vertex: defect 2 pi / 3.
    np.testing.assert_allclose(vtk_to_numpy(result.GetPointData().GetArray("AngleDefect")),
                               2 * np.pi / 3, atol=1e-6)
