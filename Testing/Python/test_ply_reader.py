"""vtkDECPLYReader, the PLY parser of its own (issue 7): the files VTK's PLY
code crashes on, round trips through every encoding and count/index type,
agreement with vtkPLYReader on what vtkPLYWriter writes, and truncated input.
Every file is generated here; the expected values are the ones written."""
import math
import resource
import struct

import numpy as np
import pytest

import vtkdec
from vtkdec import meshes
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_FLOAT
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersTexture import vtkTextureMapToSphere
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter

import dectest

STRUCT = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
          "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
          "float": "f", "float32": "f", "double": "d", "float64": "d"}


def ply(fmt, elements, comments=(), newline="\n"):
    """PLY bytes. ``elements`` is a list of ``(name, properties, records)``;
    a property is ``(type, name)`` or ``("list", count_type, item_type, name)``;
    a record is a tuple with one value per property (a sequence for lists)."""
    header = ["ply", "format %s 1.0" % fmt] + ["comment " + c for c in comments]
    for name, props, records in elements:
        header.append("element %s %d" % (name, len(records)))
        header += ["property " + " ".join(p) for p in props]
    header.append("end_header")
    out = newline.join(header).encode() + newline.encode()
    order = {"binary_little_endian": "<", "binary_big_endian": ">"}.get(fmt)
    for name, props, records in elements:
        for record in records:
            if order is None:
                words = []
                for p, v in zip(props, record):
                    if p[0] == "list":
                        words.append(str(len(v)))
                        words += [_ascii(p[2], x) for x in v]
                    else:
                        words.append(_ascii(p[0], v))
                out += (" ".join(words) + newline).encode()
            else:
                for p, v in zip(props, record):
                    if p[0] == "list":
                        out += struct.pack(order + STRUCT[p[1]], len(v))
                        out += struct.pack(order + STRUCT[p[2]] * len(v), *v)
                    else:
                        out += struct.pack(order + STRUCT[p[0]], v)
    return out


def _ascii(type_name, value):
    return repr(float(value)) if STRUCT[type_name] in "fd" else str(int(value))


XYZ = [("float", "x"), ("float", "y"), ("float", "z")]
FACES = [("list", "uchar", "int", "vertex_indices")]
SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]


def read_bytes(data):
    reader = vtkdec.vtkDECPLYReader()
    reader.ReadFromInputStringOn()
    reader.SetInputString(data)
    return dectest.run_filter(reader)


def read_file(path, reader_class=vtkdec.vtkDECPLYReader):
    reader = reader_class()
    reader.SetFileName(str(path))
    return dectest.run_filter(reader)


def polys(pd):
    cells = pd.GetPolys()
    if cells is None or cells.GetNumberOfCells() == 0:
        return []
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    conn = vtk_to_numpy(cells.GetConnectivityArray())
    return [tuple(int(i) for i in conn[offsets[c]:offsets[c + 1]]) for c in range(len(offsets) - 1)]


def points(pd):
    return vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)


def array(attributes, name):
    a = attributes.GetArray(name)
    assert a is not None, name
    return vtk_to_numpy(a)


def assert_refused(out, errors, *fragments):
    assert errors, "expected an error"
    for fragment in fragments:
        assert fragment in errors[0], (fragment, errors[0])
    assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0
    assert out.GetPointData().GetNumberOfArrays() == 0
    assert out.GetFieldData().GetNumberOfArrays() == 0


def grid(n):
    """An n x n vertex grid in z = 0.1 (x^2 + y^2), two triangles per square."""
    pts = [(float(i), float(j), 0.1 * (i * i + j * j)) for j in range(n) for i in range(n)]
    tris = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            tris += [(a, a + 1, a + n + 1), (a, a + n + 1, a + n)]
    return pts, tris


# --- the files VTK's PLY code crashes on -------------------------------------

def range_map(n=20):
    """A MeshLab/VCG range map: a camera element first, flags and quality."""
    camera_props = ([("float", name) for name in (
        "view_px", "view_py", "view_pz", "x_axisx", "x_axisy", "x_axisz", "y_axisx", "y_axisy",
        "y_axisz", "z_axisx", "z_axisy", "z_axisz", "focal", "scalex", "scaley", "centerx",
        "centery")] + [("int", "viewportx"), ("int", "viewporty")]
        + [("float", k) for k in ("k1", "k2", "k3", "k4")])
    camera = tuple(float(k) for k in range(17)) + (640, 480) + (0.0, 0.0, 0.0, 0.0)
    pts, tris = grid(n)
    vertices = [p + (k % 7, 0.5 * k) for k, p in enumerate(pts)]
    faces = [(t, k % 3, 0.25 * k) for k, t in enumerate(tris)]
    data = ply("binary_little_endian", [
        ("camera", camera_props, [camera]),
        ("vertex", XYZ + [("int", "flags"), ("float", "quality")], vertices),
        ("face", FACES + [("int", "flags"), ("float", "quality")], faces)],
        comments=["VCGLIB generated"])
    return data, pts, tris


def test_meshlab_range_map_with_camera_element_reads_correctly(tmp_path):
    data, pts, tris = range_map(20)
    path = tmp_path / "rangemap.ply"
    path.write_bytes(data)
    out, errors, warnings = read_file(path)
    assert not errors and not warnings
    assert out.GetNumberOfPoints() == 400 and out.GetNumberOfPolys() == len(tris) == 722
    np.testing.assert_array_equal(points(out), np.array(pts, np.float32))
    assert polys(out) == tris
    pd, cd = out.GetPointData(), out.GetCellData()
    np.testing.assert_array_equal(array(pd, "flags"), np.arange(400) % 7)
    np.testing.assert_array_equal(array(pd, "quality"), 0.5 * np.arange(400))
    np.testing.assert_array_equal(array(cd, "flags"), np.arange(722) % 3)
    np.testing.assert_array_equal(array(cd, "quality"), 0.25 * np.arange(722))
    assert pd.GetArray("flags").GetDataType() == 6  # VTK_INT: the declared type
    assert "DECNumberOfStripTriangles" not in [out.GetFieldData().GetArrayName(i)
                                               for i in range(out.GetFieldData().GetNumberOfArrays())]


@pytest.mark.parametrize("where", ["last face", "first face"])
def test_list_count_255_holding_3_indices_is_an_error(where):
    good = ply("binary_little_endian", [("vertex", XYZ, SQUARE),
                                        ("face", FACES, [((0, 1, 2),), ((0, 2, 3),)])])
    body_start = good.index(b"end_header\n") + len(b"end_header\n")
    face0 = body_start + 4 * 12
    face = face0 + 13 if where == "last face" else face0
    assert good[face] == 3
    bad = good[:face] + b"\xff" + good[face + 1:]
    out, errors, _ = read_bytes(bad)
    assert_refused(out, errors, "face element %d" % (1 if where == "last face" else 0),
                   "vertex_indices")


def test_ascii_file_without_its_face_section_is_an_error():
    data = ply("ascii", [("vertex", XYZ, SQUARE), ("face", FACES, [])])
    data = data.replace(b"element face 0", b"element face 2")
    out, errors, _ = read_bytes(data)
    assert_refused(out, errors, "face element 0", "line 14", "ends")


STRIPS = [("list", "int", "int", "vertex_indices")]


def strip_file(fmt, strips):
    return ply(fmt, [("vertex", XYZ, SQUARE), ("tristrips", STRIPS, [(s,) for s in strips])])


def test_strip_count_of_2_to_the_30_in_a_short_file_is_an_error_without_allocating():
    data = strip_file("binary_little_endian", [[0, 1, 2]])
    count = data.rindex(struct.pack("<i", 3))
    data = data[:count] + struct.pack("<i", 2 ** 30) + data[count + 4:]
    out, errors, _ = read_bytes(data)
    assert_refused(out, errors, "tristrips element 0", "list count 1073741824", "byte %d" % count)
    # Nothing near the 4 GB the count asks for was allocated.
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss < 2 * 1024 * 1024


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
def test_negative_strip_count_is_an_error(fmt):
    data = strip_file(fmt, [[0, 1, 2]])
    if fmt == "ascii":
        data = data.replace(b"\n3 0 1 2\n", b"\n-3 0 1 2\n")
    else:
        order = "<" if fmt.endswith("little_endian") else ">"
        at = data.rindex(struct.pack(order + "i", 3))
        data = data[:at] + struct.pack(order + "i", -3) + data[at + 4:]
    out, errors, _ = read_bytes(data)
    assert_refused(out, errors, "tristrips element 0", "negative list count -3")


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test_missing_strip_data_is_an_error(fmt):
    data = strip_file(fmt, [[0, 1, 2, 3]])
    data = data.replace(b"element tristrips 1", b"element tristrips 2")
    out, errors, _ = read_bytes(data)
    assert_refused(out, errors, "tristrips element 1")


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
@pytest.mark.parametrize("bad", [4, 99, -1])
def test_face_vertex_index_out_of_range_is_an_error(fmt, bad):
    data = ply(fmt, [("vertex", XYZ, SQUARE), ("face", FACES, [((0, 1, 2),), ((0, 2, bad),)])])
    out, errors, _ = read_bytes(data)
    where = "line 15" if fmt == "ascii" else "byte %d" % (data.index(b"end_header\n") + 11 + 48 + 13 + 9)
    assert_refused(out, errors, "face element 1", where, "vertex index %d is out of range [0, 4)" % bad)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test_strip_vertex_index_out_of_range_is_an_error(fmt):
    out, errors, _ = read_bytes(strip_file(fmt, [[0, 1, 2], [0, 2, -2]]))
    assert_refused(out, errors, "tristrips element 1", "vertex index -2 is out of range")


# --- the header and the ASCII tokens -----------------------------------------

VALID = ply("ascii", [("vertex", XYZ, SQUARE), ("face", FACES, [((0, 1, 2),)])]).decode()


@pytest.mark.parametrize("text, fragment", [
    ("", "empty"),
    ("PLY\n" + VALID[4:], "does not start with the line 'ply'"),
    ("solid cube\n", "does not start with the line 'ply'"),
    (VALID.replace("format ascii 1.0", "format binary_middle_endian 1.0"), "unsupported format"),
    (VALID.replace("format ascii 1.0", "format ascii 2.0"), "unsupported PLY version '2.0'"),
    (VALID.replace("format ascii 1.0\n", ""), "end_header before any format line"),
    ("ply\nformat ascii 1.0\nelement vertex 0\n", "no end_header"),
    (VALID.replace("element vertex 4", "element vertex -4"), "negative count -4"),
    (VALID.replace("element vertex 4", "element vertex four"), "not a non-negative integer"),
    (VALID.replace("element vertex 4", "element vertex 400"), "element 'vertex' (header line 3)"),
    (VALID.replace("property float z", "property quad z"), "header line 6: unknown property type"),
    (VALID.replace("property float z", "property float"), "header line 6"),
    (VALID.replace("list uchar int", "list float int"), "count type of list 'vertex_indices' is float"),
    (VALID.replace("list uchar int", "list uchar float"), "items of list vertex_indices are float"),
    (VALID.replace("property float z", "property float w"), "no scalar property z"),
    (VALID.replace("vertex_indices", "corners"), "no list property vertex_indices"),
    (VALID.replace("element vertex 4", "element points 4"), "no 'vertex' element"),
    (VALID.replace("end_header", "element vertex 0\nend_header"), "a second 'vertex' element"),
    (VALID.replace("end_header", "bogus line\nend_header"), "unknown header keyword 'bogus'"),
    ("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "a property before any element"),
    (VALID.replace("\n1.0 1.0 0.0\n", "\n1.0 one 0.0\n"), "vertex element 2 (line 12), property 'y': 'one' is not a valid float value"),
    (VALID.replace("\n3 0 1 2\n", "\n3 0 1 2.5\n"), "'2.5' is not a valid int value"),
    (VALID.replace("\n3 0 1 2\n", "\n300 0 1 2\n"), "'300' is out of the range of type uchar"),
])
def test_malformed_header_or_token_is_an_error_naming_the_place(text, fragment):
    out, errors, _ = read_bytes(text.encode())
    assert_refused(out, errors, fragment)


def test_no_file_name_and_missing_file_are_errors(tmp_path):
    reader = vtkdec.vtkDECPLYReader()
    out, errors, _ = dectest.run_filter(reader)
    assert_refused(out, errors, "no FileName")
    out, errors, _ = read_file(tmp_path / "absent.ply")
    assert_refused(out, errors, "does not exist")


def test_can_read_file_checks_the_ply_line(tmp_path):
    good, bad = tmp_path / "a.ply", tmp_path / "b.ply"
    good.write_bytes(VALID.replace("\n", "\r\n").encode())
    bad.write_bytes(b"plyx\n")
    assert vtkdec.vtkDECPLYReader.CanReadFile(str(good)) == 1
    assert vtkdec.vtkDECPLYReader.CanReadFile(str(bad)) == 0
    bad.write_bytes(b"solid ply\n")
    assert vtkdec.vtkDECPLYReader.CanReadFile(str(bad)) == 0
    good.write_bytes(b"ply \t\nformat ascii 1.0\n")  # the reader accepts blanks after ply too
    assert vtkdec.vtkDECPLYReader.CanReadFile(str(good)) == 1
    assert vtkdec.vtkDECPLYReader.CanReadFile(str(tmp_path / "absent.ply")) == 0


def test_crlf_line_ends_and_comments_are_accepted():
    data = ply("ascii", [("vertex", XYZ, SQUARE), ("face", FACES, [((0, 1, 2, 3),)])],
               comments=["made by hand", "second"], newline="\r\n")
    reader = vtkdec.vtkDECPLYReader()
    reader.ReadFromInputStringOn()
    reader.SetInputString(data)
    out, errors, _ = dectest.run_filter(reader)
    assert not errors and polys(out) == [(0, 1, 2, 3)]
    comments = reader.GetComments()
    assert [comments.GetValue(i) for i in range(comments.GetNumberOfValues())] == [
        "made by hand", "second"]


def test_nan_and_inf_coordinates_are_passed_through():
    data = VALID.replace("\n1.0 1.0 0.0\n", "\nnan inf -inf\n").encode()
    out, errors, _ = read_bytes(data)
    assert not errors
    p = points(out)[2]
    assert math.isnan(p[0]) and p[1] == math.inf and p[2] == -math.inf


def test_faces_with_fewer_than_3_indices_are_dropped_with_a_count():
    faces = [((0, 1, 2), 10), ((0, 1), 11), ((2,), 12), ((0, 2, 3), 13)]
    data = ply("binary_little_endian",
               [("vertex", XYZ, SQUARE), ("face", FACES + [("int", "label")], faces)])
    out, errors, warnings = read_bytes(data)
    assert not errors and polys(out) == [(0, 1, 2), (0, 2, 3)]
    assert warnings and "dropped 2 faces" in warnings[0] and "face 1" in warnings[0]
    np.testing.assert_array_equal(array(out.GetCellData(), "label"), [10, 13])


# --- what is read, in every encoding -----------------------------------------

FULL_VERTEX = XYZ + [("float", "nx"), ("float", "ny"), ("float", "nz"), ("uchar", "red"),
                     ("uchar", "green"), ("uchar", "blue"), ("uchar", "alpha"),
                     ("float", "u"), ("float", "v"), ("double", "confidence"),
                     ("list", "uchar", "float", "ignored_list"), ("short", "label")]
FULL_FACE = [("uchar", "red"), ("uchar", "green"), ("uchar", "blue")] + FACES + [
    ("list", "uchar", "float", "texcoord"), ("uchar", "intensity")]


def full_mesh(fmt):
    pts, tris = grid(4)
    vertices = [p + (0.0, 0.6, 0.8, k, 2 * k, 3 * k, 255 - k, k / 16, 1 - k / 16, k * 1.5e-3,
                     [k, k + 0.5], -k) for k, p in enumerate(pts)]
    faces = [(10 * k, 5 * k, 255 - k, t, [0.0] * 6, k) for k, t in enumerate(tris)]
    junk = ("junk", [("list", "ushort", "double", "values"), ("int", "n")],
            [([1.0, 2.0], 3), ([], 4)])
    return ply(fmt, [junk, ("vertex", FULL_VERTEX, vertices), ("face", FULL_FACE, faces)]), pts, tris


def as_dict(pd):
    result = {"points": points(pd), "polys": polys(pd)}
    for kind, attributes in (("point", pd.GetPointData()), ("cell", pd.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetArray(i)
            result[kind + ":" + a.GetName()] = (a.GetDataType(), vtk_to_numpy(a).copy())
    return result


def test_ascii_and_both_binary_encodings_read_identically_with_every_attribute():
    results = {}
    for fmt in ("ascii", "binary_little_endian", "binary_big_endian"):
        data, pts, tris = full_mesh(fmt)
        out, errors, warnings = read_bytes(data)
        assert not errors and not warnings, fmt
        results[fmt] = as_dict(out)
        pd, cd = out.GetPointData(), out.GetCellData()
        assert pd.GetNormals().GetName() == "Normals" and pd.GetScalars().GetName() == "RGBA"
        assert pd.GetTCoords().GetName() == "TCoords" and cd.GetScalars().GetName() == "RGB"
        assert out.GetPoints().GetDataType() == VTK_FLOAT
    reference = results["ascii"]
    k = np.arange(16)
    np.testing.assert_array_equal(reference["points"], np.array(pts, np.float32))
    assert reference["polys"] == tris
    np.testing.assert_allclose(reference["point:Normals"][1], np.tile([0, 0.6, 0.8], (16, 1)), rtol=1e-7)
    np.testing.assert_array_equal(reference["point:RGBA"][1], np.stack([k, 2 * k, 3 * k, 255 - k], 1))
    np.testing.assert_allclose(reference["point:TCoords"][1], np.stack([k / 16, 1 - k / 16], 1), rtol=1e-7)
    assert reference["point:confidence"][0] == VTK_DOUBLE
    np.testing.assert_array_equal(reference["point:confidence"][1], k * 1.5e-3)
    np.testing.assert_array_equal(reference["point:label"][1], -k)
    f = np.arange(len(tris))
    np.testing.assert_array_equal(reference["cell:RGB"][1], np.stack([10 * f, 5 * f, 255 - f], 1))
    np.testing.assert_array_equal(reference["cell:intensity"][1], f)
    assert set(reference) == {"points", "polys", "point:Normals", "point:RGBA", "point:TCoords",
                              "point:confidence", "point:label", "cell:RGB", "cell:intensity"}
    for fmt, result in results.items():
        assert set(result) == set(reference), fmt
        for key in reference:
            if key == "polys":
                assert result[key] == reference[key], fmt
            elif key == "points":
                np.testing.assert_array_equal(result[key], reference[key])
            else:
                assert result[key][0] == reference[key][0], (fmt, key)
                np.testing.assert_array_equal(result[key][1], reference[key][1])


@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian", "ascii"])
@pytest.mark.parametrize("count_type", ["uchar", "ushort", "uint", "int", "char", "uint8"])
@pytest.mark.parametrize("index_type", ["int", "uint", "short", "ushort", "int32", "uint16"])
def test_every_count_and_index_type_combination_reads_the_same_polygons(fmt, count_type, index_type):
    faces = [((0, 1, 2),), ((0, 2, 3, 1),), ((3, 2, 1),)]
    data = ply(fmt, [("vertex", XYZ, SQUARE),
                     ("face", [("list", count_type, index_type, "vertex_indices")], faces)])
    out, errors, _ = read_bytes(data)
    assert not errors
    assert polys(out) == [(0, 1, 2), (0, 2, 3, 1), (3, 2, 1)]


@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian", "ascii"])
def test_coordinates_of_every_numeric_type_are_read_exactly(fmt):
    props = [("uchar", "x"), ("short", "y"), ("double", "z"), ("char", "c"), ("ushort", "us"),
             ("uint", "ui"), ("int8", "i8")]
    records = [(255, -32768, 1.0 / 3.0, -128, 65535, 4294967295, 127), (0, 32767, -1e300, 0, 0, 0, -1)]
    out, errors, _ = read_bytes(ply(fmt, [("vertex", props, records)]))
    assert not errors and out.GetNumberOfPolys() == 0
    assert out.GetPoints().GetDataType() == VTK_DOUBLE  # not all of x y z are float
    np.testing.assert_array_equal(points(out), [[255, -32768, 1.0 / 3.0], [0, 32767, -1e300]])
    pd = out.GetPointData()
    for name, column in (("c", 3), ("us", 4), ("ui", 5), ("i8", 6)):
        np.testing.assert_array_equal(array(pd, name), [records[0][column], records[1][column]])


def test_float_colours_are_scaled_from_0_1_and_integer_colours_clamped():
    props = XYZ + [("float", "red"), ("float", "green"), ("double", "blue")]
    records = [(0, 0, 0, 0.0, 0.5, 1.0), (1, 0, 0, -0.2, 2.0, float("nan"))]
    out, errors, _ = read_bytes(ply("ascii", [("vertex", props, records)]))
    assert not errors
    np.testing.assert_array_equal(array(out.GetPointData(), "RGB"), [[0, 128, 255], [0, 255, 0]])
    props = XYZ + [("short", "red"), ("short", "green"), ("short", "blue")]
    out, errors, _ = read_bytes(ply("binary_big_endian", [("vertex", props, [(0, 0, 0, -5, 300, 7)])]))
    assert not errors
    np.testing.assert_array_equal(array(out.GetPointData(), "RGB"), [[0, 255, 7]])


@pytest.mark.parametrize("pair", [("u", "v"), ("s", "t"), ("texture_u", "texture_v"),
                                  ("texture_s", "texture_t")])
def test_every_texture_coordinate_spelling_gives_tcoords(pair):
    props = XYZ + [("double", pair[0]), ("double", pair[1])]
    out, errors, _ = read_bytes(ply("ascii", [("vertex", props, [(0, 0, 0, 0.25, 0.75)])]))
    assert not errors
    tcoords = out.GetPointData().GetTCoords()
    assert tcoords.GetName() == "TCoords" and tcoords.GetDataType() == VTK_DOUBLE
    np.testing.assert_array_equal(vtk_to_numpy(tcoords), [[0.25, 0.75]])


def test_strips_follow_the_faces_and_get_zero_cell_data():
    points6 = SQUARE + [(2, 0, 0), (2, 1, 0)]
    data = ply("binary_big_endian", [
        ("tristrips", [("list", "uint", "int", "vertex_indices"), ("float", "ignored")],
         [([1, 4, 2, 5, -1, 0, 1, 3, 3, 2], 0.5)]),
        ("vertex", XYZ, points6),
        ("face", FACES + [("uchar", "red"), ("uchar", "green"), ("uchar", "blue"),
                          ("float", "quality")], [((0, 1, 2), 9, 8, 7, 2.5)])])
    out, errors, _ = read_bytes(data)
    assert not errors
    # strip 1 4 2 5: (1,4,2), (2,4,5); strip 0 1 3 3 2: (0,1,3), then the two turns are dropped.
    assert polys(out) == [(0, 1, 2), (1, 4, 2), (2, 4, 5), (0, 1, 3)]
    np.testing.assert_array_equal(array(out.GetCellData(), "RGB"), [[9, 8, 7], [0, 0, 0], [0, 0, 0], [0, 0, 0]])
    np.testing.assert_array_equal(array(out.GetCellData(), "quality"), [2.5, 0, 0, 0])
    assert out.GetFieldData().GetArray("DECNumberOfStripTriangles").GetValue(0) == 3


# --- agreement with vtkPLYReader on vtkPLYWriter output ----------------------

def written_by_vtk(path, binary):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(12)
    sphere.SetPhiResolution(9)
    texture = vtkTextureMapToSphere()
    texture.SetInputConnection(sphere.GetOutputPort())
    texture.Update()
    pd = texture.GetOutput()
    n = pd.GetNumberOfPoints()
    colors = numpy_to_vtk(np.stack([np.arange(n) % 256, (3 * np.arange(n)) % 256,
                                    np.full(n, 200)], 1).astype(np.uint8), deep=1)
    colors.SetName("RGB")
    pd.GetPointData().AddArray(colors)
    writer = vtkPLYWriter()
    writer.SetInputData(pd)
    writer.SetFileName(str(path))
    writer.SetArrayName("RGB")
    if binary:
        writer.SetFileTypeToBinary()
        writer.SetDataByteOrderToBigEndian()
    else:
        writer.SetFileTypeToASCII()
    assert writer.Write() == 1


@pytest.mark.parametrize("binary", [False, True])
def test_files_written_by_vtk_read_like_vtk_reads_them(tmp_path, binary):
    path = tmp_path / "vtk.ply"
    written_by_vtk(path, binary)
    ours, errors, _ = read_file(path)
    assert not errors
    theirs, _, _ = read_file(path, vtkPLYReader)
    assert ours.GetNumberOfPoints() == theirs.GetNumberOfPoints() > 0
    np.testing.assert_array_equal(points(ours), points(theirs))
    assert polys(ours) == polys(theirs) and len(polys(ours)) > 0
    for getter in ("GetNormals", "GetScalars", "GetTCoords"):
        a, b = getattr(ours.GetPointData(), getter)(), getattr(theirs.GetPointData(), getter)()
        assert a is not None and b is not None, getter
        assert a.GetName() == b.GetName() and a.GetDataType() == b.GetDataType(), getter
        np.testing.assert_array_equal(vtk_to_numpy(a), vtk_to_numpy(b))


def test_a_dec_filter_runs_on_what_the_reader_gives(tmp_path):
    pd = meshes.icosphere(2)
    pts, tris = meshes.to_arrays(pd)
    data = ply("binary_little_endian", [("vertex", [("double", "x"), ("double", "y"), ("double", "z")],
                                         [tuple(p) for p in pts]),
                                        ("face", FACES, [(tuple(t),) for t in tris])])
    out, errors, _ = read_bytes(data)
    assert not errors
    defect = vtkdec.vtkDECAngleDefect()
    defect.SetInputData(out)
    result, errors, _ = dectest.run_filter(defect)
    assert not errors
    assert abs(vtk_to_numpy(result.GetPointData().GetArray("AngleDefect")).sum() - 4 * np.pi) < 1e-9


# --- truncated input ---------------------------------------------------------

@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian"])
def test_a_binary_file_cut_anywhere_is_an_error(fmt):
    data, _, _ = full_mesh(fmt)
    data_strips = strip_file(fmt, [[0, 1, 2, 3, -1, 3, 2, 1]])
    for whole in (data, data_strips):
        for k in range(len(whole)):
            out, errors, _ = read_bytes(whole[:k])
            assert errors, k
            assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0, k
        out, errors, _ = read_bytes(whole)
        assert not errors


def test_an_ascii_file_cut_at_any_line_is_an_error():
    data, _, _ = full_mesh("ascii")
    cuts = [i + 1 for i, c in enumerate(data) if c == ord("\n")][:-1]
    for k in cuts:
        out, errors, _ = read_bytes(data[:k])
        assert errors, k
        assert out.GetNumberOfPoints() == 0, k


def test_a_range_map_cut_in_the_body_is_an_error_in_a_file_too(tmp_path):
    data, _, _ = range_map(5)
    body = data.index(b"end_header\n") + 11
    path = tmp_path / "cut.ply"
    for k in range(body, len(data), 7):
        path.write_bytes(data[:k])
        out, errors, _ = read_file(path)
        assert errors and "byte" in errors[0], k
        assert out.GetNumberOfPoints() == 0, k
