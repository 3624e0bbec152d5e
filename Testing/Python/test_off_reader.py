"""vtkDECOFFReader: every OFF header variant, polygons exactly as stored, the
optional arrays with exact values, the shared OFF meshes against the counts in
SOURCES.md and an independent parse, and malformed input (each refused with an
error naming the line, an empty output and a failed update, quickly)."""
import math
import os
import random
import time

import numpy as np
import pytest

import vtkdec
from vtkmodules.util.numpy_support import vtk_to_numpy

import dectest


# --- helpers -----------------------------------------------------------------

def read(text=None, path=None):
    """Run the reader on ``text`` (str or bytes, via InputString) or on the file
    ``path``. Returns (ok, output, errors, warnings)."""
    reader = vtkdec.vtkDECOFFReader()
    if path is not None:
        reader.SetFileName(str(path))
    else:
        reader.ReadFromInputStringOn()
        reader.SetInputString(text.encode() if isinstance(text, str) else text)
    with dectest.capture_vtk_messages(reader) as messages:
        ok = reader.GetExecutive().Update()
    return ok, reader.GetOutput(), messages.errors, messages.warnings


def read_ok(text=None, path=None):
    ok, out, errors, warnings = read(text, path)
    assert ok == 1 and not errors, errors
    return out, warnings


def points(out):
    return vtk_to_numpy(out.GetPoints().GetData())


def polygons(out):
    """The polygons as a list of tuples of point ids."""
    offsets = vtk_to_numpy(out.GetPolys().GetOffsetsArray())
    ids = vtk_to_numpy(out.GetPolys().GetConnectivityArray())
    return [tuple(int(i) for i in ids[offsets[c]:offsets[c + 1]])
            for c in range(len(offsets) - 1)]


def point_array(out, name):
    array = out.GetPointData().GetArray(name)
    assert array is not None, "no point array %r" % name
    return vtk_to_numpy(array)


def cell_array(out, name):
    array = out.GetCellData().GetArray(name)
    assert array is not None, "no cell array %r" % name
    return vtk_to_numpy(array)


def header_keyword(out):
    return out.GetFieldData().GetAbstractArray("OFFHeader").GetValue(0)


SQUARE_POINTS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 1.5, 0.25)]
SQUARE_FACES = [(0, 1, 2, 3), (3, 2, 4)]


def square(keyword="OFF", per_vertex=None, per_face=None, counts_line=None):
    """A quad and a triangle; ``per_vertex[i]`` / ``per_face[i]`` are appended
    to vertex / face line i."""
    lines = [keyword]
    lines.append(counts_line or "5 2 6")
    for i, p in enumerate(SQUARE_POINTS):
        extra = (" " + per_vertex[i]) if per_vertex else ""
        lines.append("%r %r %r%s" % (p[0], p[1], p[2], extra))
    for i, f in enumerate(SQUARE_FACES):
        extra = (" " + per_face[i]) if per_face else ""
        lines.append("%d %s%s" % (len(f), " ".join(map(str, f)), extra))
    return "\n".join(lines) + "\n"


def check_square_geometry(out):
    np.testing.assert_array_equal(points(out), np.array(SQUARE_POINTS, dtype=float))
    assert polygons(out) == SQUARE_FACES
    assert out.GetPoints().GetDataType() == 11  # VTK_DOUBLE
    assert out.GetNumberOfVerts() == 0 and out.GetNumberOfLines() == 0


# --- header variants ---------------------------------------------------------

def test_plain_off_keeps_points_and_polygons_exactly():
    out, warnings = read_ok(square())
    check_square_geometry(out)
    assert not warnings
    assert header_keyword(out) == "OFF"
    assert out.GetPointData().GetNumberOfArrays() == 0
    assert out.GetCellData().GetNumberOfArrays() == 0


def test_counts_may_follow_the_keyword_on_its_line():
    text = square().replace("OFF\n5 2 6\n", "OFF 5 2 6\n")
    out, _ = read_ok(text)
    check_square_geometry(out)


def test_nedges_is_optional_and_not_checked():
    check_square_geometry(read_ok(square(counts_line="5 2"))[0])
    check_square_geometry(read_ok(square(counts_line="5 2 12345"))[0])


def test_keyword_is_optional_as_in_geomview():
    text = square().replace("OFF\n", "", 1)
    out, _ = read_ok(text)
    check_square_geometry(out)
    assert header_keyword(out) == ""


def test_noff_reads_normals():
    normals = [(0, 0, 1), (0, 0.6, 0.8), (1, 0, 0), (-1, 0, 0), (0.125, -0.5, 3)]
    out, _ = read_ok(square("NOFF", per_vertex=["%r %r %r" % n for n in normals]))
    check_square_geometry(out)
    np.testing.assert_array_equal(point_array(out, "Normals"), np.array(normals, dtype=float))
    assert out.GetPointData().GetNormals().GetName() == "Normals"
    assert header_keyword(out) == "NOFF"


def test_coff_reads_integer_rgba_vertex_colours():
    colours = [(255, 0, 0, 255), (0, 255, 0, 128), (0, 0, 255, 0), (1, 2, 3, 4), (10, 20, 30, 40)]
    out, _ = read_ok(square("COFF", per_vertex=["%d %d %d %d" % c for c in colours]))
    check_square_geometry(out)
    rgba = point_array(out, "Colors")
    assert rgba.dtype == np.uint8 and rgba.shape == (5, 4)
    np.testing.assert_array_equal(rgba, np.array(colours))
    assert out.GetPointData().GetScalars().GetName() == "Colors"


def test_coff_reads_float_rgb_vertex_colours_scaled_by_255():
    colours = [(1.0, 0.0, 0.0), (0.5, 0.25, 0.75), (0.0, 0.0, 1.0), (0.2, 0.4, 0.6), (1e-9, 1, 0.999)]
    out, _ = read_ok(square("COFF", per_vertex=["%r %r %r" % c for c in colours]))
    rgb = point_array(out, "Colors")
    assert rgb.shape == (5, 3)
    expected = [[int(math.floor(255 * v + 0.5)) for v in c] for c in colours]
    np.testing.assert_array_equal(rgb, np.array(expected))


def test_colour_values_are_clamped():
    colours = ["300 -5 0", "2.0 -0.5 0.5", "0 0 0", "nan 0 1.5", "255 255 255"]
    out, _ = read_ok(square("COFF", per_vertex=colours))
    np.testing.assert_array_equal(point_array(out, "Colors"),
                                  [[255, 0, 0], [255, 0, 128], [0, 0, 0], [0, 0, 255],
                                   [255, 255, 255]])


def test_mixed_rgb_and_rgba_vertices_give_rgba_with_opaque_default():
    colours = ["1 2 3", "4 5 6 7", "8 9 10", "11 12 13", "14 15 16"]
    out, _ = read_ok(square("COFF", per_vertex=colours))
    np.testing.assert_array_equal(point_array(out, "Colors"),
                                  [[1, 2, 3, 255], [4, 5, 6, 7], [8, 9, 10, 255],
                                   [11, 12, 13, 255], [14, 15, 16, 255]])


def test_stoff_reads_texture_coordinates():
    st = [(0, 0), (1, 0), (1, 1), (0, 1), (0.5, 1.25)]
    out, _ = read_ok(square("STOFF", per_vertex=["%r %r" % t for t in st]))
    check_square_geometry(out)
    np.testing.assert_array_equal(point_array(out, "TextureCoordinates"),
                                  np.array(st, dtype=float))
    assert out.GetPointData().GetTCoords().GetName() == "TextureCoordinates"


@pytest.mark.parametrize("keyword", ["STCNOFF", "CNSTOFF", "NCOFF", "CNOFF", "STNOFF", "STCOFF",
                                     "STCNnOFF", "nOFF", "CnOFF"])
def test_every_prefix_combination_in_geomview_order_normals_colour_tcoords(keyword):
    has_n = "N" in keyword
    has_c = "C" in keyword
    has_st = "ST" in keyword
    extras = []
    for i in range(5):
        fields = []
        if has_n:
            fields.append("%d 0.5 -%d" % (i, i))
        if has_c:
            fields.append("%d %d %d" % (10 * i, 10 * i + 1, 10 * i + 2))
        if has_st:
            fields.append("0.%d %d" % (i, -i))
        extras.append(" ".join(fields))
    text = square(keyword, per_vertex=extras)
    if "n" in keyword:
        text = text.replace(keyword + "\n", keyword + "\n3\n", 1)  # the dimension
    out, warnings = read_ok(text)
    check_square_geometry(out)
    assert not warnings
    assert header_keyword(out) == keyword
    pd = out.GetPointData()
    assert (pd.GetArray("Normals") is not None) == has_n
    assert (pd.GetArray("Colors") is not None) == has_c
    assert (pd.GetArray("TextureCoordinates") is not None) == has_st
    if has_n:
        np.testing.assert_array_equal(point_array(out, "Normals"),
                                      [[i, 0.5, -i] for i in range(5)])
    if has_c:
        np.testing.assert_array_equal(point_array(out, "Colors"),
                                      [[10 * i, 10 * i + 1, 10 * i + 2] for i in range(5)])
    if has_st:
        np.testing.assert_array_equal(point_array(out, "TextureCoordinates"),
                                      [[i / 10.0, -i] for i in range(5)])


def test_noff_dimension_may_stand_on_the_header_line():
    text = square("nOFF 3")
    check_square_geometry(read_ok(text)[0])
    text = square("nOFF 3 5 2 0", counts_line="# counts above")
    check_square_geometry(read_ok(text)[0])


# --- faces and face colours --------------------------------------------------

def test_polygons_of_every_size_keep_their_ids_and_order():
    rng = np.random.default_rng(7)
    n_points = 40
    pts = rng.random((n_points, 3))
    faces = [tuple(int(i) for i in rng.choice(n_points, size=k, replace=False))
             for k in [3, 4, 5, 6, 7, 12, 3, 4, 30, 3]]
    lines = ["OFF", "%d %d 0" % (n_points, len(faces))]
    lines += ["%.17g %.17g %.17g" % tuple(p) for p in pts]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    out, _ = read_ok("\n".join(lines))  # no final newline
    np.testing.assert_array_equal(points(out), pts)
    assert polygons(out) == faces
    assert out.GetNumberOfPolys() == len(faces)


def test_repeated_ids_in_a_face_are_kept_as_stored():
    out, _ = read_ok("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 1 2\n")
    assert polygons(out) == [(0, 1, 1, 2)]


def test_face_colours_integer_float_alpha_and_default_grey():
    text = ("OFF\n4 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "3 0 1 2 255 128 0\n"
            "3 0 2 3 0.5 1.0 0.0 0.25\n"
            "3 1 2 3\n"
            "4 0 1 2 3 0 0 0 0\n")
    out, _ = read_ok(text)
    np.testing.assert_array_equal(cell_array(out, "Colors"),
                                  [[255, 128, 0, 255], [128, 255, 0, 64], [170, 170, 170, 170],
                                   [0, 0, 0, 0]])
    assert out.GetCellData().GetScalars().GetName() == "Colors"
    assert out.GetCellData().GetArray("ColorMapIndex") is None


def test_face_rgb_colours_without_alpha_are_three_components():
    out, _ = read_ok(square(per_face=["1 2 3", "4.0 0 0"]))
    np.testing.assert_array_equal(cell_array(out, "Colors"), [[1, 2, 3], [255, 0, 0]])


def test_a_single_number_after_the_ids_is_a_colormap_index():
    text = ("OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "3 0 1 2 7\n3 0 2 3\n4 0 1 2 3 12 # index, then a comment\n")
    out, _ = read_ok(text)
    index = cell_array(out, "ColorMapIndex")
    assert index.dtype == np.int32
    np.testing.assert_array_equal(index, [7, -1, 12])
    assert out.GetCellData().GetArray("Colors") is None


def test_faces_with_fewer_than_three_vertices_are_skipped_with_one_warning():
    text = ("OFF\n4 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "2 0 1\n3 0 1 2 9 9 9\n1 3\n0\n4 0 1 2 3\n")
    out, warnings = read_ok(text)
    assert polygons(out) == [(0, 1, 2), (0, 1, 2, 3)]
    np.testing.assert_array_equal(cell_array(out, "Colors"), [[9, 9, 9], [170, 170, 170]])
    assert len(warnings) == 1 and "skipped 3 faces" in warnings[0] and "line 7" in warnings[0]


# --- layout ------------------------------------------------------------------

def test_comments_blank_lines_tabs_crlf_and_byte_order_mark():
    text = ("\ufeff# a comment before the header\n\n   \n"
            "OFF # keyword\r\n"
            "\t# counts next\r\n"
            "5\t2   0 # counts\r\n"
            "\r\n"
            "0 0 0\n"
            "# between vertices\n"
            "1 0 0 #trailing\n"
            "1\t1\t0\n\n\n"
            "0 1 0\n"
            "0.5 1.5 0.25\n"
            "#\n"
            "4 0 1 2 3 # a quad\n"
            "\n"
            "3 3 2 4#no space before the comment\n"
            "# the end\n")
    out, warnings = read_ok(text)
    check_square_geometry(out)
    assert not warnings


def test_old_mac_line_ends_and_a_missing_final_newline():
    text = square().replace("\n", "\r").rstrip("\r")
    check_square_geometry(read_ok(text)[0])


def test_trailing_data_after_the_last_face_is_ignored():
    check_square_geometry(read_ok(square() + "3 0 1 2\nanything at all \x00\x01\n")[0])


def test_extra_values_on_plain_vertex_lines_are_ignored_with_a_warning():
    out, warnings = read_ok(square(per_vertex=["1 2 3", "", "7", "", ""]))
    check_square_geometry(out)
    assert out.GetPointData().GetNumberOfArrays() == 0
    assert len(warnings) == 1 and "2 vertex lines" in warnings[0] and "line 3" in warnings[0]


def test_numbers_in_every_notation_and_non_finite_coordinates():
    text = ("OFF\n5 1 0\n"
            "+1.5 -2.5e3 .25\n"
            "1E-3 1e+2 -0\n"
            "nan inf -inf\n"
            "1e999 -1e999 1e-999\n"
            "0x10 0 0\n"  # not a number: refused below
            "3 0 1 2\n")
    ok, _, errors, _ = read(text)
    assert ok == 0 and "line 7" in errors[0] and "'0x10'" in errors[0]
    out, _ = read_ok(text.replace("0x10", "16"))
    p = points(out)
    np.testing.assert_array_equal(p[[0, 1, 4]], [[1.5, -2500, 0.25], [1e-3, 100, 0], [16, 0, 0]])
    assert math.isnan(p[2, 0]) and p[2, 1] == math.inf and p[2, 2] == -math.inf
    assert p[3, 0] == math.inf and p[3, 1] == -math.inf and p[3, 2] == 0.0
    assert math.copysign(1.0, p[1, 2]) == -1.0  # -0 stays negative zero


def test_counts_of_zero_give_an_empty_mesh_without_error():
    out, _ = read_ok("OFF\n0 0 0\n")
    assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0
    out, _ = read_ok("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
    assert out.GetNumberOfPoints() == 3 and out.GetNumberOfCells() == 0


# --- files, strings, CanReadFile ---------------------------------------------

def test_file_and_input_string_give_the_same_mesh(tmp_path):
    text = square("COFF", per_vertex=["1 2 3"] * 5, per_face=["4 5 6", "7"])
    path = tmp_path / "mesh.off"
    path.write_text(text)
    a, _ = read_ok(path=path)
    b, _ = read_ok(text)
    np.testing.assert_array_equal(points(a), points(b))
    assert polygons(a) == polygons(b)
    np.testing.assert_array_equal(point_array(a, "Colors"), point_array(b, "Colors"))
    np.testing.assert_array_equal(cell_array(a, "Colors"), cell_array(b, "Colors"))
    np.testing.assert_array_equal(cell_array(a, "ColorMapIndex"), [-1, 7])


def test_changing_the_input_string_re_executes():
    reader = vtkdec.vtkDECOFFReader()
    reader.ReadFromInputStringOn()
    reader.SetInputString("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    reader.Update()
    assert reader.GetOutput().GetNumberOfCells() == 1
    reader.SetInputString(square())
    reader.Update()
    assert reader.GetOutput().GetNumberOfCells() == 2
    assert reader.GetInputString() == square()


def test_can_read_file(tmp_path):
    def write(name, data):
        path = tmp_path / name
        path.write_bytes(data.encode() if isinstance(data, str) else data)
        return str(path)

    yes = [square(), square("STCNOFF"), "\n\n# comment\n  COFF 0 0 0\n", "4OFF\n", "OFF BINARY\n",
           "nOFF\n3\n0 0\n"]
    no = ["", "# only a comment\n", "5 2 0\n", "PLY\n", "off\n", "OFFS\n", "XOFF\n", "CCOFF\n",
          b"\x00\xff\xfe garbage"]
    for i, data in enumerate(yes):
        assert vtkdec.vtkDECOFFReader.CanReadFile(write("yes%d.off" % i, data)) == 1, data
    for i, data in enumerate(no):
        assert vtkdec.vtkDECOFFReader.CanReadFile(write("no%d.off" % i, data)) == 0, data
    assert vtkdec.vtkDECOFFReader.CanReadFile(str(tmp_path / "missing.off")) == 0
    assert vtkdec.vtkDECOFFReader.CanReadFile(str(tmp_path)) == 0
    assert vtkdec.vtkDECOFFReader().CanReadFile(write("inst.off", square())) == 1


def test_missing_file_directory_and_no_file_name(tmp_path):
    for path in [tmp_path / "missing.off", tmp_path]:
        ok, out, errors, _ = read(path=path)
        assert ok == 0 and errors and str(path) in errors[0]
        assert out.GetNumberOfPoints() == 0
    reader = vtkdec.vtkDECOFFReader()
    with dectest.capture_vtk_messages(reader) as messages:
        assert reader.GetExecutive().Update() == 0
    assert "FileName" in messages.errors[0]


# --- shared meshes -------------------------------------------------------------

# From /work/shared/data/meshes/SOURCES.md (the table "vertices", "faces").
SHARED_OFF = {
    "double-torus-3-holes.off": (228, {4: 183, 5: 12, 6: 4, 7: 2}),
    "tref.off": (1280, {4: 320}),
    "nefertiti-face.off": (299, {3: 562}),
    "eight.off": (315, {3: 634}),
    "fertility.off": (4494, {3: 9000}),
    "polygon_mesh.off": (16344, {3: 32245}),
}


def independent_parse(path):
    """Points and faces of a plain OFF file, parsed here with str.split."""
    with open(path) as handle:
        rows = [line.split("#", 1)[0].split() for line in handle]
    rows = [r for r in rows if r]
    assert rows[0] == ["OFF"]
    nv, nf = int(rows[1][0]), int(rows[1][1])
    pts = np.array([[float(t) for t in r[:3]] for r in rows[2:2 + nv]])
    faces = [tuple(int(t) for t in r[1:1 + int(r[0])]) for r in rows[2 + nv:2 + nv + nf]]
    return pts, faces


@pytest.mark.parametrize("name", sorted(SHARED_OFF))
def test_shared_off_meshes_match_sources_md_and_an_independent_parse(name, shared_meshes_dir):
    path = dectest.shared_mesh_path(name)
    assert vtkdec.vtkDECOFFReader.CanReadFile(path) == 1
    out, warnings = read_ok(path=path)
    assert not warnings
    n_vertices, sizes = SHARED_OFF[name]
    assert out.GetNumberOfPoints() == n_vertices
    offsets = vtk_to_numpy(out.GetPolys().GetOffsetsArray())
    got = dict(zip(*[a.tolist() for a in np.unique(np.diff(offsets), return_counts=True)]))
    assert got == sizes
    pts, faces = independent_parse(path)
    np.testing.assert_array_equal(points(out), pts)
    assert polygons(out) == faces


def test_output_feeds_the_dec_filters_after_triangulation(shared_meshes_dir):
    """The reader's polygons, fan-triangulated here, give the complex of SOURCES.md."""
    path = dectest.shared_mesh_path("double-torus-3-holes.off")
    out, _ = read_ok(path=path)
    triangles = [(f[0], f[i], f[i + 1]) for f in polygons(out) for i in range(1, len(f) - 1)]
    from vtkdec import meshes
    pd = meshes.from_arrays(points(out), np.array(triangles))
    complex_ = vtkdec.vtkDECComplex()
    assert complex_.Build(pd)
    assert complex_.GetNumberOfTriangles() == 428
    assert complex_.GetEulerCharacteristic() == -5
    assert complex_.GetNumberOfBoundaryLoops() == 3


# --- malformed input ---------------------------------------------------------

VALID = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n"

# (input, text every error must contain)
MALFORMED = {
    "empty": ("", "empty file"),
    "only comments": ("# nothing\n\n   # here\n", "empty file (or only comments"),
    "not OFF": ("PLY\n4 2 0\n", "line 1: expected an OFF header keyword"),
    "lower-case keyword": ("off\n0 0 0\n", "line 1: expected an OFF header keyword"),
    "repeated prefix": ("CCOFF\n0 0 0\n", "line 1: expected an OFF header keyword"),
    "binary": ("OFF BINARY\n\x00\x00\x00\x04", "binary OFF is not supported"),
    "4OFF": ("4OFF\n1 0 0\n0 0 0 1\n", "4D homogeneous"),
    "4nOFF": ("4nOFF\n3\n1 0 0\n0 0 0 1\n", "4D homogeneous"),
    "nOFF dimension 2": ("nOFF\n2\n1 0 0\n0 0\n", "line 2: nOFF dimension 2 is not supported"),
    "nOFF dimension not a number": ("nOFF\nthree\n", "line 2: expected the vertex dimension"),
    "no counts": ("OFF\n", "expected the counts 'NVertices NFaces [NEdges]', found the end of "
                  "the file (after line 1)"),
    "only one count": ("OFF\n4\n", "found the end of the file (after line 2) before NFaces"),
    "counts not numbers": ("OFF\nfour two zero\n", "line 2: expected NVertices"),
    "float count": ("OFF\n4.0 2 0\n", "line 2: expected NVertices"),
    "negative vertex count": ("OFF\n-4 2 0\n", "line 2: expected NVertices (a non-negative"),
    "negative face count": ("OFF\n4 -2 0\n", "line 2: expected NFaces (a non-negative"),
    "NEdges not a number": ("OFF\n4 2 x\n", "line 2: expected NEdges"),
    "junk after the counts": ("OFF\n4 2 0 0 0 0\n", "line 2: expected the end of the line"),
    "huge vertex count": ("OFF\n1000000000000000 1 0\n0 0 0\n", "too few to hold them"),
    "huge face count": ("OFF\n3 1000000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                        "too few to hold them"),
    "count beyond int64": ("OFF\n99999999999999999999999 1 0\n", "line 2: expected NVertices"),
    "counts larger than the data": (VALID.replace("4 2 0", "40 2 0"), "too few to hold them"),
    "truncated in the vertices": ("OFF\n4 2 0\n0.0000000 0.0000000 0.0000000\n"
                                  "1.0000000 0.0000000 0.0000000\n",
                                  "expected vertex 2 of 4 ('x y z'), found the end of the file "
                                  "(after line 4)"),
    "truncated in the faces": (VALID[:VALID.index("4 0 1 2 3")],
                               "expected face 1 of 2 ('k i1 ... ik [colour]'), found the end of "
                               "the file (after line 7)"),
    "truncated inside a face": (VALID[:-4], "line 8: face 1: expected 4 vertex indices"),
    "vertex line too short": (VALID.replace("1 0 0\n", "1 0\n"),
                              "line 4: vertex 1: expected 3 values 'x y z', found 2"),
    "vertex not a number": (VALID.replace("1 1 0", "1 one 0"), "line 5: vertex 2: expected a number, got 'one'"),
    "vertex number with junk": (VALID.replace("1 1 0", "1 1.0abc 0"), "got '1.0abc'"),
    "double sign": (VALID.replace("1 1 0", "1 +-1 0"), "got '+-1'"),
    "index out of range": (VALID.replace("3 0 1 2", "3 0 1 4"),
                           "line 7: face 0: vertex index 4 is out of range [0, 4)"),
    "negative index": (VALID.replace("3 0 1 2", "3 0 -1 2"),
                       "line 7: face 0: vertex index -1 is out of range"),
    "index not an integer": (VALID.replace("3 0 1 2", "3 0 1.0 2"),
                             "line 7: face 0: expected a vertex index, got '1.0'"),
    "face size not a number": (VALID.replace("3 0 1 2", "x 0 1 2"),
                               "line 7: face 0: expected its number of vertices"),
    "negative face size": (VALID.replace("3 0 1 2", "-3 0 1 2"),
                           "line 7: face 0: expected its number of vertices"),
    "face size larger than the line": (VALID.replace("3 0 1 2", "3000000000 0 1 2"),
                                       "line 7: face 0: expected 3000000000 vertex indices"),
    "two colour values": (VALID.replace("3 0 1 2", "3 0 1 2 5 5"),
                          "line 7: face 0: expected 0, 1, 3 or 4 colour values"),
    "five colour values": (VALID.replace("3 0 1 2", "3 0 1 2 1 1 1 1 1"),
                           "expected 0, 1, 3 or 4 colour values"),
    "colour not a number": (VALID.replace("3 0 1 2", "3 0 1 2 red 0 0"),
                            "line 7: face 0: expected colour values, got 'red'"),
    "float colormap index": (VALID.replace("3 0 1 2", "3 0 1 2 0.5"),
                             "line 7: face 0: expected a colormap index"),
    "COFF vertex without colour": ("COFF\n1 0 0\n0.0 0.0 0.0\n",
                                   "line 3: vertex 0: expected 6 values 'x y z r g b [a]', found 3"),
    "COFF vertex with 5 colour values": ("COFF\n1 0 0\n0 0 0 1 1 1 1 1\n",
                                         "line 3: vertex 0: expected 3 or 4 colour values"),
    "NOFF vertex without normal": ("NOFF\n1 0 0\n0.00 0.00 0.00 1.00\n",
                                   "line 3: vertex 0: expected 6 values 'x y z nx ny nz'"),
    "STOFF bad tcoord": ("STOFF\n1 0 0\n0 0 0 s t\n",
                         "line 3: vertex 0: expected a texture coordinate, got 's'"),
    "NUL byte in a number": (VALID.replace("1 1 0", "1 1\x000 0"), "got '1\\x000'"),
}


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_input_is_refused_naming_the_line(case):
    text, expected = MALFORMED[case]
    start = time.perf_counter()
    ok, out, errors, _ = read(text)
    assert time.perf_counter() - start < 1.0
    assert ok == 0, "accepted: %r" % text
    assert len(errors) >= 1
    assert expected in errors[0], errors[0]
    assert "OFF input string" in errors[0]
    assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0


def test_error_from_a_file_names_the_file(tmp_path):
    path = tmp_path / "bad.off"
    path.write_text(VALID.replace("3 0 1 2", "3 0 1 9"))
    ok, _, errors, _ = read(path=path)
    assert ok == 0 and str(path) in errors[0] and "line 7" in errors[0]


def test_every_truncation_of_a_valid_file_is_read_or_refused(tmp_path):
    text = square("STCNOFF", per_vertex=["0 0 1 1 2 3 0.5 0.5"] * 5, per_face=["7", "1 2 3 4"])
    full, _ = read_ok(text)
    for end in range(len(text)):
        ok, out, errors, _ = read(text[:end])
        if ok:
            assert not errors
            assert out.GetNumberOfPoints() == 5
        else:
            assert errors and out.GetNumberOfPoints() == 0


def test_random_garbage_and_mutations_never_crash():
    rng = random.Random(1234)
    base = square("COFF", per_vertex=["1 2 3"] * 5, per_face=["0.5 0.5 0.5", "9"]).encode()
    alphabet = b"0123456789 \n\t#.-+eEOFFCNST\x00\xff"
    start = time.perf_counter()
    for trial in range(400):
        if trial < 100:
            data = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 300)))
        else:
            data = bytearray(base)
            for _ in range(rng.randrange(1, 6)):
                data[rng.randrange(len(data))] = rng.choice(alphabet)
            data = bytes(data)
        ok, out, errors, _ = read(data)
        if ok:
            assert not errors
        else:
            assert errors and out.GetNumberOfPoints() == 0
    assert time.perf_counter() - start < 30


def test_a_million_triangles_read_quickly(tmp_path):
    """Not a timing assertion: prints the time for about 1M triangles."""
    n = 708
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    pts = np.c_[x.ravel(), y.ravel(), 0.1 * np.sin(3 * x.ravel())]
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1))
    a = (j * n + i).ravel()
    tris = np.r_[np.c_[a, a + 1, a + n + 1], np.c_[a, a + n + 1, a + n]]
    path = tmp_path / "big.off"
    with open(path, "w") as handle:
        handle.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        np.savetxt(handle, pts, fmt="%.17g")
        np.savetxt(handle, np.c_[np.full(len(tris), 3), tris], fmt="%d")
    start = time.perf_counter()
    out, _ = read_ok(path=path)
    elapsed = time.perf_counter() - start
    print("\nvtkDECOFFReader: %d triangles, %d points, %.1f MB in %.3f s"
          % (len(tris), len(pts), os.path.getsize(path) / 1e6, elapsed))
    assert out.GetNumberOfPolys() == len(tris)
    np.testing.assert_array_equal(points(out), pts)
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPolys().GetConnectivityArray()),
                                  tris.ravel())
