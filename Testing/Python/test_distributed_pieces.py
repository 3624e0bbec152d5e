"""The DEC filters in ParaView's distributed engine give the serial result.

What this exercises is vtkDECPartition (Filters/Algorithms), the piece, ghost,
ownership, reduction, gather and scatter layer every DEC filter goes through on
a split mesh; its collective steps need several ranks, so it is tested here,
through the filters, rather than alone. So are the distributed solves over it:
vtkDECDistributedSolver (PETSc: heat and Poisson), vtkDECDistributedGeodesic (the
heat method) and vtkDECDistributedHodge (the Hodge decomposition), each against the
serial run on split input (test_global_filters_on_split_input,
test_solves_on_a_partitioned_file_with_empty_ranks).

Every mesh runs through Testing/MPI/distributed_pipeline.py under
``mpirun -np N pvbatch`` for N = 1 (the serial run: one piece, no ghosts), 2, 3
and 4; on each rank the input is a piece of the mesh (Redistribute DataSet, or a
partitioned .pvtp with fewer pieces than ranks, so some ranks are empty). Each
filter's output on the points and cells a rank owns (ghost copies dropped) must
equal the serial output on the same points and cells, matched by coordinates:
point data, the triangles' cell data, 1-forms on the Edges port and on DEC Edge
Mesh's lines (oriented as each run orients the edge), and every one-value field
array (EulerCharacteristic, BoundaryLoops, TotalAngleDefect...), which must be
the global value on every rank. Tolerance: 1e-12 of the array's largest value
(of 1 at least for a one-value field array: a sum of terms of order 1 that
cancel, as a torus's TotalAngleDefect, keeps the round-off of its terms).

The meshes: a closed sphere, an open surface with a boundary, a flat one (its
pieces' points span no volume), two spheres (two components) and a real shared
mesh (torus.obj, genus 1). The sphere carries
global point ids equal to its point indices (so every run orients each edge as
the serial run does); the others have none, so the ranks generate them.
"""

import os
import shutil
import subprocess

import numpy as np
import pytest

import dectest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

DRIVER = os.path.join(dectest.SOURCE_DIR, "Testing", "MPI", "distributed_pipeline.py")
MPIRUN = shutil.which("mpirun")
PVBATCH = shutil.which("pvbatch")
TOLERANCE = 1e-12
# A solve's result on another numbering of the same mesh differs by round-off times the
# system's condition number, and an iterative (PETSc) solve of the pieces by its relative
# residual (1e-12) times that number: 1e-9 of its largest value (every other output:
# TOLERANCE). Steps are named after their filter ("heat_cn_dirichlet" is a heat solve).
SOLVED = {"heat", "poisson", "geodesic", "hodge"}
SOLVE_TOLERANCE = 1e-9
# alpha dt max(K_vv / M_v) ~ 1e11: the serial run's long-time path is exact to round-off, CG
# on the pieces to 1e-12 times that condition number, on a result that is the heat's mean.
LOOSER = {"heat_long": 1e-7}
# What a run says about its solver (iterations, residual; flips made on each piece), not values.
RUN_REPORTS = ("DECSolverIterations", "DECSolverResidual", "DECSolverTolerance",
               "IntrinsicDelaunayFlips")

# Results decided by round-off, not by the partition: on an umbilic surface (a sphere)
# k1 = H + sqrt(H^2 - K) takes the square root of a round-off difference, and whether a
# vertex counts as clamped (H^2 < K by round-off) is a coin toss.
UMBILIC = {"curvature/0/pd/PrincipalCurvature1", "curvature/0/pd/PrincipalCurvature2",
           "curvature/0/pd/PrincipalDirection1", "curvature/0/pd/PrincipalDirection2",
           "curvature/0/fd/NumberOfClampedVertices", "curvature/0/fd/MaximumClampedAmount"}
# Ids of each run's own numbering: not values.
NOT_VALUES = ("EdgeId", "GlobalPointIds", "GlobalIds", "GlobalCellIds", "vtkOriginalCellIds",
              "vtkOriginalPointIds", "DECGhostLevels", "DECInputPointId", "DECInputCellId")


def _clean(polydata):
    triangles = vtkTriangleFilter()
    triangles.SetInputData(polydata)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.Update()
    result = vtkPolyData()
    result.ShallowCopy(clean.GetOutput())
    return result


def _with_fields(polydata, global_ids=False):
    """Point arrays f (a 0-form) and V (a vector field) the steps read; optional global ids.

    The mesh's own arrays (normals, texture coordinates) are dropped: the .pvtp pieces do not
    carry them."""
    for data in (polydata.GetPointData(), polydata.GetCellData()):
        while data.GetNumberOfArrays():
            data.RemoveArray(0)
    points = vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64)
    f = numpy_to_vtk(points[:, 0] * points[:, 1] + points[:, 2], deep=True)
    f.SetName("f")
    polydata.GetPointData().AddArray(f)
    v = numpy_to_vtk(np.ascontiguousarray(
        np.c_[-points[:, 1] + 0.2 * points[:, 2], points[:, 0], 0.3 * points[:, 2]]), deep=True)
    v.SetName("V")
    polydata.GetPointData().AddArray(v)
    source = np.zeros(len(points))
    source[np.argmax(points[:, 0] + 1e-3 * points[:, 1])] = 1.0  # one geodesic source
    src = numpy_to_vtk(source, deep=True)
    src.SetName("src")
    polydata.GetPointData().AddArray(src)
    source[np.argmax(points[:, 2] - 1e-3 * points[:, 0])] = 1.0  # and a second one
    src2 = numpy_to_vtk(source, deep=True)
    src2.SetName("src2")
    polydata.GetPointData().AddArray(src2)
    if global_ids:
        ids = vtkIdTypeArray()
        ids.SetName("GlobalIds")
        ids.SetNumberOfTuples(polydata.GetNumberOfPoints())
        for i in range(polydata.GetNumberOfPoints()):
            ids.SetValue(i, i)
        polydata.GetPointData().SetGlobalIds(ids)
    return polydata


def _write(polydata, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(polydata)
    writer.SetFileName(path)
    assert writer.Write() == 1
    return path


def _sphere(center=(0.0, 0.0, 0.0), resolution=24):
    source = vtkSphereSource()
    source.SetThetaResolution(resolution)
    source.SetPhiResolution(resolution)
    source.SetCenter(*center)
    source.Update()
    return _clean(source.GetOutput())


def _open_surface():
    plane = vtkPlaneSource()
    plane.SetResolution(30, 24)
    plane.Update()
    mesh = _clean(plane.GetOutput())
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    rng = np.random.default_rng(5)
    points[:, :2] += rng.uniform(-0.004, 0.004, (len(points), 2))
    points[:, 2] = 0.3 * np.sin(3 * points[:, 0]) * np.cos(2 * points[:, 1])
    mesh.GetPoints().Modified()
    return mesh


def _flat():
    """A flat jittered grid: every point in z = 0 (a piece's points span no volume)."""
    mesh = _open_surface()
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    points[:, 2] = 0.0
    mesh.GetPoints().Modified()
    return mesh


def _two_spheres():
    append = vtkAppendPolyData()
    for center in ((0.0, 0.0, 0.0), (2.0, 0.5, 0.0)):
        append.AddInputData(_sphere(center, 18))
    append.Update()
    return _clean(append.GetOutput())


def _partitioned(mesh, folder, pieces=2):
    """A .pvtp of `pieces` files split by x, each with its own copy of the shared points."""
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    x = points[triangles].mean(axis=1)[:, 0]
    edges = np.quantile(x, np.linspace(0, 1, pieces + 1))
    names = []
    for p in range(pieces):
        chosen = triangles[(x >= edges[p]) & ((x < edges[p + 1]) | (p == pieces - 1))]
        used, local = np.unique(chosen, return_inverse=True)
        piece = vtkPolyData()
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray
        pts = vtkPoints()
        pts.SetData(numpy_to_vtk(np.ascontiguousarray(points[used]), deep=True))
        piece.SetPoints(pts)
        cells = vtkCellArray()
        cells.SetData(numpy_to_vtk(np.arange(0, 3 * len(chosen) + 1, 3, dtype=np.int64), deep=True),
                      numpy_to_vtk(local.astype(np.int64).ravel(), deep=True))
        piece.SetPolys(cells)
        for name in ("f", "V", "src", "src2"):
            array = numpy_to_vtk(np.ascontiguousarray(
                vtk_to_numpy(mesh.GetPointData().GetArray(name))[used]), deep=True)
            array.SetName(name)
            piece.GetPointData().AddArray(array)
        names.append(os.path.basename(_write(piece, os.path.join(folder, "piece%d.vtp" % p))))
    path = os.path.join(folder, "pieces.pvtp")
    with open(path, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1" '
                  'byte_order="LittleEndian" header_type="UInt32">\n'
                  '  <PPolyData GhostLevel="0">\n    <PPointData>\n'
                  '      <PDataArray type="Float64" Name="f"/>\n'
                  '      <PDataArray type="Float64" Name="V" NumberOfComponents="3"/>\n'
                  '      <PDataArray type="Float64" Name="src"/>\n'
                  '      <PDataArray type="Float64" Name="src2"/>\n'
                  '    </PPointData>\n    <PPoints>\n'
                  '      <PDataArray type="%s" NumberOfComponents="3"/>\n    </PPoints>\n'
                  % ("Float64" if mesh.GetPoints().GetDataType() == 11 else "Float32"))
        for name in names:
            out.write('    <Piece Source="%s"/>\n' % name)
        out.write('  </PPolyData>\n</VTKFile>\n')
    return path


def _launch(ranks, source, output, steps="local", aggregate=False):
    command = [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), PVBATCH,
               DRIVER, dectest.PLUGIN, source, output, steps] + (["aggregate"] if aggregate else [])
    # The driver loads the plugin itself; ParaView's autoload path would load it twice.
    env = {k: v for k, v in os.environ.items() if k != "PV_PLUGIN_PATH"}
    return subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)


def _run(ranks, source, output, steps="local", aggregate=False):
    """The driver under mpirun; its saved outputs."""
    done = _launch(ranks, source, output, steps, aggregate)
    assert done.returncode == 0 and os.path.exists(output), (
        "mpirun -np %d pvbatch failed (%d):\n%s\n%s" % (ranks, done.returncode,
                                                       done.stdout[-3000:], done.stderr[-6000:]))
    assert "ERR|" not in done.stderr, done.stderr[-6000:]
    return dict(np.load(output))


def _match(reference_keys, keys):
    lookup = {tuple(np.nan_to_num(k, nan=1e300)): i for i, k in enumerate(reference_keys)}
    index = np.array([lookup.get(tuple(np.nan_to_num(k, nan=1e300)), -1) for k in keys], int)
    return index


# On a flat mesh the curvatures are 0 up to round-off: compared on the scale of 1 (1/length
# with lengths of 1/30), not of their round-off.
FLAT_FLOORS = {"curvature/0/pd/": 1.0}


def _compare(reference, result, skip=(), floors=None):
    """Mismatches of `result` (a distributed run) against `reference` (the serial run)."""
    problems = []
    outputs = sorted({"/".join(k.split("/")[:2]) for k in reference})
    assert outputs, "the serial run saved nothing"
    for out in outputs:
        ref_points, points = reference[out + "/points"], result.get(out + "/points")
        if points is None:
            problems.append(out + ": no output")
            continue
        point_index = _match(ref_points, points)
        if len(points) != len(ref_points) or (point_index < 0).any() or \
                len(set(point_index)) != len(point_index):
            problems.append("%s: %d owned points for %d serial points (%d unknown)" % (
                out, len(points), len(ref_points), (point_index < 0).sum()))
            continue
        ref_cells, cells = reference[out + "/cells"], result[out + "/cells"]
        cell_index = _match(ref_cells, cells)
        if len(cells) != len(ref_cells) or (cell_index < 0).any() or \
                len(set(cell_index)) != len(cell_index):
            problems.append("%s: %d owned cells for %d serial cells (%d unknown)" % (
                out, len(cells), len(ref_cells), (cell_index < 0).sum()))
            continue
        # A line or polyline runs along its edge's orientation (a dual edge turned from it):
        # a 1-form's sign follows it.
        is_line = np.isin(reference[out + "/types"][cell_index], (3, 4))  # VTK_LINE, VTK_POLY_LINE
        same_way = np.all(result[out + "/first"] == reference[out + "/first"][cell_index], axis=1)
        sign = np.where(is_line & ~same_way, -1.0, 1.0)
        for key, expected in reference.items():
            if not key.startswith(out + "/") or key.rsplit("/", 1)[-1] in ("points", "cells", "first",
                                                                            "types"):
                continue
            if key in skip or any(key.endswith("/" + name) for name in NOT_VALUES + RUN_REPORTS):
                continue
            if key not in result:
                problems.append("%s: missing" % key)
                continue
            got = result[key].astype(np.float64)
            expected = expected.astype(np.float64)
            if "/pd/" in key:
                expected = expected[point_index]
            elif "/cd/" in key:
                expected = expected[cell_index]
            # A global sum (TotalAngleDefect of a torus: 0) is compared on the scale of its terms.
            floor = 1.0 if "/fd/" in key else 1e-300
            for prefix, value in (floors or {}).items():
                floor = max(floor, value) if key.startswith(prefix) else floor
            if key.split("/")[0].startswith("heat") and "/pd/" in key:
                # On the scale of the initial data f: a long time takes heat to f's mean,
                # which is 0 to round-off on the sphere (8e-18 against 4e-18).
                initial = key.rsplit("/", 1)[0] + "/f"
                floor = max(floor, np.abs(reference[initial]).max() if initial in reference
                            else 0.0)
            if key.rsplit("/", 1)[-1] in ("Exact", "Coexact", "Harmonic"):
                # The parts of w: on w's scale (a disk's harmonic part is round-off).
                floor = np.abs(reference[key.rsplit("/", 1)[0] + "/w"]).max()
            if key.endswith("/ComponentId"):
                # Components are numbered by their smallest vertex id, and each run numbers
                # the vertices its own way: the same partition into components is asked.
                pairs = set(zip(expected.ravel().tolist(), got.ravel().tolist()))
                if len(pairs) != len(set(expected.ravel().tolist())) or \
                        len(pairs) != len(set(got.ravel().tolist())):
                    problems.append("%s: other components" % key)
                continue
            if not np.array_equal(np.isnan(got), np.isnan(expected)):
                problems.append("%s: NaN at other places" % key)
                continue
            finite = ~np.isnan(expected)  # NaN: e.g. the distance to a component with no source
            flip = np.ones(expected.shape)
            if "/cd/" in key:
                flip = np.broadcast_to(sign if expected.ndim == 1 else sign[:, None],
                                       expected.shape)
            got, expected, flip = got[finite], expected[finite], flip[finite]
            scale = max(np.abs(expected).max() if expected.size else 0.0, floor)
            error = np.abs(got - expected).max() / scale if expected.size else 0.0
            if "/cd/" in key and expected.size:
                # A 1-form on edge cells changes sign with its edge's orientation, a length or
                # a weight does not: each array must match one way or the other, everywhere.
                error = min(error, np.abs(got - flip * expected).max() / scale)
            label = key.split("/")[0]
            tolerance = LOOSER.get(label, SOLVE_TOLERANCE if label.split("_")[0] in SOLVED
                                   else TOLERANCE)
            if not error <= tolerance:
                problems.append("%s: relative difference %.1e" % (key, error))
    return problems


# The steps of the driver's "global" set: the solvers and the whole-mesh filters.
DISTRIBUTED = {"heat": "DECHeatSolve", "heat_cn_dirichlet": "DECHeatSolve",
               "heat_explicit": "DECHeatSolve", "heat_long": "DECHeatSolve",
               "heat_intrinsic": "DECHeatSolve", "poisson": "DECPoissonSolve",
               "poisson_neumann": "DECPoissonSolve", "poisson_values": "DECPoissonSolve",
               "geodesic": "DECGeodesicDistance", "geodesic_plain": "DECGeodesicDistance",
               "geodesic_dirichlet": "DECGeodesicDistance",
               "geodesic_two": "DECGeodesicDistance", "hodge": "DECHodgeDecomposition",
               "hodge_circumcentric": "DECHodgeDecomposition"}
GLOBAL_LABELS = set(DISTRIBUTED) | {"flat_h", "hodge_basis", "topology", "prepare"}

MESHES = {
    "sphere": (lambda: _with_fields(_sphere(), global_ids=True), UMBILIC),
    "open_surface": (lambda: _with_fields(_open_surface()), ()),
    "two_spheres": (lambda: _with_fields(_two_spheres()), UMBILIC),
    "flat": (lambda: _with_fields(_flat()), ()),
    "torus": (lambda: _with_fields(_clean(dectest.read_mesh(dectest.shared_mesh_path("torus.obj")))),
              ()),
}


@pytest.fixture(scope="module")
def prerequisites():
    dectest.require(MPIRUN is not None, "mpirun is not installed")
    dectest.require(PVBATCH is not None, "pvbatch is not installed")
    dectest.require_plugin()


@pytest.fixture(scope="module")
def serial_runs(tmp_path_factory, prerequisites):
    """The serial run (mpirun -np 1) of every mesh, and the mesh files."""
    folder = tmp_path_factory.mktemp("distributed")
    runs = {}
    for name, (make, _) in MESHES.items():
        if name == "torus":
            dectest.require_shared_meshes()
        mesh = make()
        source = _write(mesh, str(folder / (name + ".vtp")))
        runs[name] = (mesh, source, _run(1, source, str(folder / (name + "_1.npz")), "all"))
    return folder, runs


@pytest.mark.parametrize("ranks", [2, 3, 4])
@pytest.mark.parametrize("mesh", sorted(MESHES))
def test_pieces_give_the_serial_result(serial_runs, mesh, ranks):
    folder, runs = serial_runs
    _, source, reference = runs[mesh]
    result = _run(ranks, source, str(folder / ("%s_%d.npz" % (mesh, ranks))))
    problems = _compare(_only(reference, GLOBAL_LABELS, keep=False), result, MESHES[mesh][1],
                        FLAT_FLOORS if mesh == "flat" else None)
    assert not problems, "mpirun -np %d, %s:\n  %s" % (ranks, mesh, "\n  ".join(problems))


@pytest.mark.parametrize("ranks", [2, 3, 4])
def test_partitioned_file_with_empty_ranks(serial_runs, ranks):
    """Two pieces on 2, 3, 4 ranks (one or two ranks empty): no global ids given, none shared."""
    folder, runs = serial_runs
    mesh, _, reference = runs["open_surface"]
    source = _partitioned(mesh, str(folder))
    result = _run(ranks, source, str(folder / ("pieces_%d.npz" % ranks)))
    problems = _compare(_only(reference, GLOBAL_LABELS, keep=False), result)
    assert not problems, "mpirun -np %d, .pvtp:\n  %s" % (ranks, "\n  ".join(problems))


def test_a_global_value_is_not_a_piece_value(serial_runs):
    """The symptom of a per-piece answer: the sphere's chi, loops and total defect per rank."""
    folder, runs = serial_runs
    _, source, reference = runs["sphere"]
    result = _run(2, source, str(folder / "sphere_check_2.npz"))
    # Computed here from the mesh, not from the filter: V - E + F of a closed sphere.
    assert reference["angle_defect/0/fd/EulerCharacteristic"][0] == 2
    assert result["angle_defect/0/fd/EulerCharacteristic"][0] == 2
    assert result["angle_defect/0/fd/BoundaryLoops"][0] == 0
    assert abs(result["angle_defect/0/fd/TotalAngleDefect"][0] - 4 * np.pi) < 1e-9


def _only(reference, labels, keep=True):
    return {k: v for k, v in reference.items() if (k.split("/")[0] in labels) == keep}


# Not distributed yet: they refuse split input on every rank.
REFUSED = {"prepare": "DECPrepareMesh"}
# Global solves not distributed yet, and the Betti numbers: gathered.
GATHERED = {"hodge_basis": "DECHodgeDecomposition", "topology": "DECTopology"}


@pytest.mark.parametrize("mesh_name, ranks", [("open_surface", 2), ("two_spheres", 3),
                                              ("sphere", 4), ("torus", 2)])
def test_global_filters_on_split_input(serial_runs, mesh_name, ranks):
    """Never a per-piece answer: heat, Poisson, the geodesic distance and the Hodge
    decomposition solve on the pieces (PETSc), the harmonic basis and the Betti numbers are
    gathered (and say so), mesh preparation refuses; on a surface with boundary, two
    components, a closed surface and the shared torus (genus 1)."""
    folder, runs = serial_runs
    _, source, reference = runs[mesh_name]
    output = str(folder / ("split_global_%s_%d.npz" % (mesh_name, ranks)))
    done = _launch(ranks, source, output, "global")
    assert done.returncode == 0, done.stderr[-4000:]
    result = dict(np.load(output))
    for label, name in REFUSED.items():
        assert not any(k.startswith(label + "/") and k.endswith("/points") and len(result[k])
                       for k in result), label + " gave an output on split input"
        refusals = [line for line in done.stderr.splitlines() if "ERR| vtk" + name + " (" in line]
        assert refusals and all("Aggregate Dataset" in line for line in refusals), (
            name, refusals)
        # One refusal per rank, not a message from one rank and a hang on the other.
        assert len({line.split("[pvbatch.")[1].split()[0] for line in refusals
                    if "[pvbatch." in line}) == ranks, refusals
    for label, name in GATHERED.items():
        notes = [line for line in done.stderr.splitlines()
                 if "WARN| vtk" + name + " (" in line and "gathered to rank" in line]
        assert len(notes) == 1, (name, notes)  # said once, by the rank that solves
    for label, name in DISTRIBUTED.items():
        if name not in GATHERED.values():  # (Hodge: only the basis is gathered, said above)
            assert not [line for line in done.stderr.splitlines()
                        if "WARN| vtk" + name + " (" in line and "gathered" in line], name
        if label != "heat_explicit":  # no linear solve
            # Only the solve on the pieces reports a residual; it met its tolerance.
            residual = result[label + "/0/fd/DECSolverResidual"][0]
            assert 0.0 <= residual <= result[label + "/0/fd/DECSolverTolerance"][0], label
    # The solves' warnings carry the whole mesh's counts: E counted here from the triangles.
    mesh = runs[mesh_name][0]
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    pairs = np.sort(np.r_[triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]], axis=1)
    edges = len(np.unique(pairs, axis=0))
    for name in ("DECHeatSolve", "DECPoissonSolve", "DECGeodesicDistance"):
        counts = [line.split("): ")[1].split(" edges have")[0] for line in done.stderr.splitlines()
                  if "WARN| vtk" + name + " (" in line and "negative cotan weight" in line]
        assert all(c.endswith(" of %d" % edges) for c in counts), (name, counts, edges)
    # A harmonic basis follows a spanning tree of the numbering: the gathered mesh's (global
    # ids) spans the serial one's space with other vectors (the torus's two).
    basis = {k for k in reference if "/HarmonicBasis" in k and not k.endswith("BasisSize")}
    problems = _compare(_only(reference, set(GATHERED) | set(DISTRIBUTED) | {"flat_h"}), result,
                        set(MESHES[mesh_name][1]) | basis)
    assert not problems, "mpirun -np %d, %s, split:\n  %s" % (ranks, mesh_name, "\n  ".join(problems))


def test_solves_on_a_partitioned_file_with_empty_ranks(serial_runs):
    """Two pieces on 4 ranks: the two empty ranks take part in the collective steps of heat
    and Poisson but not in their PETSc solves, and get the global values."""
    folder, runs = serial_runs
    mesh, _, reference = runs["open_surface"]
    source = _partitioned(mesh, str(folder))
    output = str(folder / "pieces_global_4.npz")
    done = _launch(4, source, output, "global")
    assert done.returncode == 0, done.stderr[-4000:]
    result = dict(np.load(output))
    problems = _compare(_only(reference, set(DISTRIBUTED)), result)
    assert not problems, "mpirun -np 4, .pvtp, solves:\n  %s" % "\n  ".join(problems)


@pytest.mark.parametrize("ranks", [2, 3])
def test_global_filters_after_aggregate_dataset_give_the_serial_result(serial_runs, ranks):
    """The remedy the refusal names: the mesh gathered to rank 0, the serial result there."""
    folder, runs = serial_runs
    for mesh in ("open_surface", "two_spheres"):
        _, source, reference = runs[mesh]
        result = _run(ranks, source, str(folder / ("aggregate_%s_%d.npz" % (mesh, ranks))),
                      "global", aggregate=True)
        reference = _only(reference, GLOBAL_LABELS)
        # Aggregate Dataset appends the pieces, each with its copy of the points they share:
        # DEC Prepare Mesh counts the copies it welds (the serial mesh has none).
        problems = _compare(reference, result,
                            set(MESHES[mesh][1]) | {"prepare/0/fd/NumberOfMergedPoints"})
        assert not problems, "mpirun -np %d, %s, aggregated:\n  %s" % (
            ranks, mesh, "\n  ".join(problems))
