"""numpy/scipy access to the DEC operators and to forms stored on a vtkPolyData.

Everything numeric here is computed by the C++ class ``vtkDECComplex``; this
module only converts its COO triplets to ``scipy.sparse`` matrices and moves
arrays between numpy and the polydata following the storage contract.

The conventions (element order, orientation, the signs of d, the Hodge
stars, the Laplacian's sign, the masses, where each k-form is stored) are
stated once in ``docs/conventions.md``; the matrices returned here follow
them exactly (E x V ``d0``, F x E ``d1``, ``d1 @ d0 == 0``, ``laplacian`` =
``-d0.T @ star1 @ d0``).
"""

from collections import namedtuple

import numpy as np
import scipy.sparse

from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkTypeInt32Array
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkUnstructuredGrid

from .DECCore import vtkDECComplex

__all__ = ["Operators", "VolumeOperators", "operators", "PieceOperators", "piece_operators", "get_form",
           "set_form", "form_info"]

#: The operators of a mesh, each a ``scipy.sparse.csr_matrix``.
Operators = namedtuple(
    "Operators",
    ["d0", "d1", "star0", "star1", "star2", "laplacian", "mass", "mixed_mass"])

#: The operators of a grid of tetrahedra, each a ``scipy.sparse.csr_matrix``.
VolumeOperators = namedtuple(
    "VolumeOperators",
    ["d0", "d1", "d2", "star0", "star1", "star2", "star3", "laplacian", "mass"])

_DUAL_TYPES = {
    "barycentric": vtkDECComplex.Barycentric,
    "circumcentric": vtkDECComplex.Circumcentric,
    "incentric": vtkDECComplex.Incentric,
}

_OPERATOR_CODES = [
    ("d0", vtkDECComplex.D0),
    ("d1", vtkDECComplex.D1),
    ("star0", vtkDECComplex.Star0),
    ("star1", vtkDECComplex.Star1),
    ("star2", vtkDECComplex.Star2),
    ("laplacian", vtkDECComplex.Laplacian),
    ("mass", vtkDECComplex.Mass),
    ("mixed_mass", vtkDECComplex.MixedMass),
]
_VOLUME_OPERATOR_CODES = [
    ("d0", vtkDECComplex.D0),
    ("d1", vtkDECComplex.D1),
    ("d2", vtkDECComplex.D2),
    ("star0", vtkDECComplex.Star0),
    ("star1", vtkDECComplex.Star1),
    ("star2", vtkDECComplex.Star2),
    ("star3", vtkDECComplex.Star3),
    ("laplacian", vtkDECComplex.Laplacian),
    ("mass", vtkDECComplex.Mass),
]
_TOPOLOGICAL = (vtkDECComplex.D0, vtkDECComplex.D1)


def _polydata(obj):
    """The vtkPolyData behind ``obj`` (accepts dataset_adapter wrappers)."""
    obj = getattr(obj, "VTKObject", obj)
    if not isinstance(obj, vtkPolyData):
        raise TypeError("expected a vtkPolyData, got %s" % type(obj).__name__)
    return obj


def _dual_type(dual_type):
    """Map "barycentric"/"circumcentric"/"incentric" or 0/1/2 to the enum value."""
    if isinstance(dual_type, str):
        key = dual_type.strip().lower()
        if key not in _DUAL_TYPES:
            raise ValueError("unknown dual_type %r: use one of %s or 0, 1, 2"
                             % (dual_type, ", ".join(sorted(_DUAL_TYPES))))
        return _DUAL_TYPES[key]
    try:
        value = int(dual_type)
    except (TypeError, ValueError):
        raise ValueError("unknown dual_type %r" % (dual_type,)) from None
    if value not in _DUAL_TYPES.values() or value != dual_type:
        raise ValueError("unknown dual_type %r: use 0 (barycentric), "
                         "1 (circumcentric) or 2 (incentric)" % (dual_type,))
    return value


def _build_complex(polydata):
    """A new vtkDECComplex for ``polydata``; ValueError with the reason if invalid."""
    complex_ = vtkDECComplex()
    if not complex_.Build(polydata):
        raise ValueError("cannot build the DEC complex of this mesh: %s"
                         % complex_.GetErrorMessage())
    return complex_


def _shared_complex(polydata):
    """The pipeline-shared complex (cached in C++); ValueError if invalid."""
    complex_ = vtkDECComplex.GetSharedComplex(polydata)
    if complex_ is None:
        _build_complex(polydata)  # raises with the reason
        raise ValueError("cannot build the DEC complex of this mesh")
    return complex_


def _view(array):
    """A numpy view of a VTK array's values (empty arrays give an empty numpy array)."""
    if array.GetNumberOfTuples() == 0:
        return np.zeros(0, dtype=numpy_support.get_numpy_array_type(array.GetDataType()))
    return numpy_support.vtk_to_numpy(array)


def _matrices(complex_, codes, dual):
    matrices = {}
    for name, code in codes:
        # 32-bit indices, scipy's own for these sizes: csr_matrix keeps the views as they are.
        offsets, cols, vals = vtkTypeInt32Array(), vtkTypeInt32Array(), vtkDoubleArray()
        if not complex_.GetOperatorCSR(code, dual, offsets, cols, vals):
            raise ValueError("vtkDECComplex.GetOperatorCSR failed for %s" % name)
        shape = (complex_.GetOperatorRows(code), complex_.GetOperatorColumns(code))
        # The VTK arrays' memory, shared (no copy): numpy keeps each array alive.
        matrices[name] = scipy.sparse.csr_matrix(
            (_view(vals), _view(cols), _view(offsets)), shape=shape, copy=False)
    return matrices


def _volume_operators(grid, dual_type):
    if isinstance(dual_type, str) and dual_type.strip().lower() == "incentric" or dual_type == 2:
        raise ValueError("the incentric dual is defined on surfaces only: use "
                         "'barycentric' or 'circumcentric' on a grid of tetrahedra")
    dual = _dual_type(dual_type)
    complex_ = vtkDECComplex.GetSharedComplex(grid)
    if complex_ is None:
        probe = vtkDECComplex()
        if not probe.Build(grid):
            raise ValueError("cannot build the DEC complex of this grid: %s"
                             % probe.GetErrorMessage())
        raise ValueError("cannot build the DEC complex of this grid")
    if not complex_.IsMetricValid():
        t = complex_.GetFirstDegenerateTetrahedron()
        raise ValueError("tetrahedron %d has zero volume (%d such tetrahedra): the Hodge stars "
                         "need a metric" % (t, complex_.GetNumberOfDegenerateTetrahedra()))
    return VolumeOperators(**_matrices(complex_, _VOLUME_OPERATOR_CODES, dual))


def operators(polydata, dual_type="circumcentric"):
    """All DEC operators of a triangle mesh (or a grid of tetrahedra) as ``scipy.sparse.csr_matrix``.

    Given a ``vtkUnstructuredGrid`` of tetrahedra, returns a ``VolumeOperators``
    namedtuple ``(d0, d1, d2, star0, star1, star2, star3, laplacian, mass)``
    with shapes (E, V), (F, E), (T, F), (V, V), (E, E), (F, F), (T, T), (V, V),
    (V, V), the triangles in ``DECTriangles`` order (docs/conventions.md,
    "Volumes"); ``dual_type`` is then "barycentric" or "circumcentric", and the
    circumcentric ``laplacian`` is minus the P1 finite-element stiffness matrix.

    Parameters
    ----------
    polydata : vtkPolyData
        A mesh whose polys are all triangles (verts and lines are ignored).
    dual_type : str or int
        ``"barycentric"`` (0), ``"circumcentric"`` (1, default) or
        ``"incentric"`` (2): the dual used by the stars, the Laplacian and
        ``mass``. ``d0``, ``d1`` and ``mixed_mass`` do not depend on it.

    Returns
    -------
    Operators
        namedtuple ``(d0, d1, star0, star1, star2, laplacian, mass,
        mixed_mass)`` with shapes (E, V), (F, E), (V, V), (E, E), (F, F),
        (V, V), (V, V), (V, V). See the module docstring for the conventions.
        Each matrix holds numpy views of the VTK arrays the complex wrote (int32
        indices, scipy's own width for them): nothing is copied on the way.

    Raises
    ------
    ValueError
        When the complex cannot be built (a poly that is not a triangle,
        strips, an out-of-range point id, NaN/Inf points) or the mesh has a
        zero-area triangle (no metric, so no Hodge star); the message names
        the problem.
    """
    grid = getattr(polydata, "VTKObject", polydata)
    if isinstance(grid, vtkUnstructuredGrid):
        return _volume_operators(grid, dual_type)
    pd = _polydata(polydata)
    dual = _dual_type(dual_type)
    complex_ = _shared_complex(pd)  # the filters' cached complex, not a new one
    if not complex_.IsMetricValid():
        t = complex_.GetFirstDegenerateTriangle()
        raise ValueError(
            "triangle %d (cell %d) has zero area (%d such triangles): the Hodge "
            "stars need a metric" % (t, t + complex_.GetTriangleCellOffset(),
                                     complex_.GetNumberOfDegenerateTriangles()))
    return Operators(**_matrices(complex_, _OPERATOR_CODES, dual))


#: The operators of one rank's piece of a partitioned mesh, and what identifies its elements.
PieceOperators = namedtuple(
    "PieceOperators",
    ["operators", "vertex_ids", "edge_ids", "triangle_ids", "owned_vertices", "owned_edges",
     "owned_triangles"])


def piece_operators(polydata, dual_type="circumcentric"):
    """The operators of one rank's piece of a mesh split over ParaView's MPI engine.

    ``polydata`` is a piece as the DEC filters give it under pvbatch or pvserver
    (docs/parallel.md): global point ids (the point data's global ids, e.g.
    ``GlobalPointIds``) and the ghost flags ``vtkGhostType`` of points and
    cells. Its points are in the order of their global ids, so each edge runs
    from its smaller global id to its larger, as in the serial complex.

    Returns
    -------
    PieceOperators
        ``operators``: ``operators(polydata, dual_type)`` of the piece (owned
        and ghost elements); ``vertex_ids`` (V,) the global id of each local
        vertex; ``edge_ids`` (E, 2) and ``triangle_ids`` (F, 3) the global ids
        of each local edge's and triangle's vertices (in the triangle's order);
        ``owned_vertices``, ``owned_edges``, ``owned_triangles`` boolean masks
        of the elements this rank owns (a vertex whose point is not a ghost, a
        triangle whose cell is not, an edge whose endpoint of the smaller global
        id is owned). The rows of owned elements are the serial operators' rows:
        ``ops.laplacian[owned_vertices]`` with columns read through
        ``vertex_ids`` is this rank's share of the global Laplacian.

    Raises
    ------
    ValueError
        When the piece has no global point ids, or as ``operators`` does.
    """
    pd = _polydata(polydata)
    ids = pd.GetPointData().GetGlobalIds()
    if ids is None:
        raise ValueError("the piece has no global point ids (point data GlobalIds): a DEC "
                         "filter's output under pvbatch or pvserver has them")
    vertex_ids = numpy_support.vtk_to_numpy(ids).astype(np.int64).ravel()
    if np.any(np.diff(vertex_ids) <= 0):
        raise ValueError("the piece's points are not in the order of their global ids (one "
                         "point per id): a DEC filter's output under pvbatch or pvserver is")
    ops = operators(pd, dual_type)
    complex_ = _shared_complex(pd)
    table = vtkIdTypeArray()
    complex_.GetEdges(table)
    edges = _view(table).reshape(-1, 2).astype(np.int64)
    first, last = _triangle_range(pd)
    cells = pd.GetPolys()
    triangles = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 3) \
        if cells.GetNumberOfCells() else np.zeros((0, 3), np.int64)

    def flags(data, count):
        ghosts = data.GetArray("vtkGhostType")
        return np.zeros(count, np.uint8) if ghosts is None else numpy_support.vtk_to_numpy(ghosts)

    owned_vertices = (flags(pd.GetPointData(), pd.GetNumberOfPoints()) & 1) == 0
    owned_triangles = (flags(pd.GetCellData(), pd.GetNumberOfCells())[first:last] & 1) == 0
    smaller = np.where(vertex_ids[edges[:, 0]] < vertex_ids[edges[:, 1]], edges[:, 0], edges[:, 1])
    return PieceOperators(ops, vertex_ids, vertex_ids[edges], vertex_ids[triangles],
                          owned_vertices, owned_vertices[smaller], owned_triangles)


def form_info(array):
    """``(degree, is_dual)`` of a form array from its information keys.

    ``degree`` is 0, 1 or 2 and ``is_dual`` a bool; either is ``None`` when
    the array does not carry the key (an array no DEC filter marked).
    """
    array = getattr(array, "VTKObject", array)
    if array is None:
        raise ValueError("form_info needs an array, got None")
    info = array.GetInformation()
    degree = None
    is_dual = None
    if info.Has(vtkDECComplex.FORM_DEGREE()):
        degree = info.Get(vtkDECComplex.FORM_DEGREE())
    if info.Has(vtkDECComplex.FORM_IS_DUAL()):
        is_dual = bool(info.Get(vtkDECComplex.FORM_IS_DUAL()))
    return degree, is_dual


def _triangle_range(pd):
    offset = pd.GetNumberOfVerts() + pd.GetNumberOfLines()
    return offset, offset + pd.GetNumberOfPolys()


def get_form(polydata, name, association=None):
    """The values of the form array ``name`` as a numpy array (a copy).

    The array is looked up in point data, then field data, then cell data, or
    only in ``association`` (``"point"``, ``"field"`` or ``"cell"``) when
    given. For cell data only the triangle rows are returned (cells
    ``offset .. offset + F`` where ``offset`` = verts + lines), so row t is
    triangle t, matching the rows of ``d1`` and ``star2``. One-component
    arrays come back 1-D, others with shape (n, components). Use
    :func:`form_info` on the VTK array for its degree and duality.

    Raises ``KeyError`` when no such array exists, ``ValueError`` when it is
    not numeric.
    """
    pd = _polydata(polydata)
    places = {
        "point": pd.GetPointData(),
        "field": pd.GetFieldData(),
        "cell": pd.GetCellData(),
    }
    if association is None:
        order = ["point", "field", "cell"]
    elif association in places:
        order = [association]
    else:
        raise ValueError("association must be 'point', 'field' or 'cell', got %r"
                         % (association,))
    for where in order:
        abstract = places[where].GetAbstractArray(name)
        if abstract is None:
            continue
        if not abstract.IsNumeric():
            raise ValueError("array %r in %s data is not numeric" % (name, where))
        values = numpy_support.vtk_to_numpy(abstract)
        if where == "cell":
            first, last = _triangle_range(pd)
            values = values[first:last]
        return np.array(values, copy=True)
    raise KeyError("no array %r in %s data" % (name, "/".join(order)))


def set_form(polydata, name, values, degree, dual=False):
    """Store ``values`` as the k-form ``name`` on ``polydata`` and return the array.

    Placement follows the contract: primal 0-form -> point data (V rows),
    primal 1-form -> field data (E rows, DECEdges order), primal 2-form ->
    cell data (F rows, one per triangle); a dual k-form goes where the primal
    (2 - k)-form goes (dual 0 -> cell, dual 1 -> field, dual 2 -> point). Cell
    arrays get 0 on the verts and lines before the triangles. The array is a
    ``vtkDoubleArray`` marked with ``vtkDECComplex.MarkForm`` (FORM_DEGREE,
    FORM_IS_DUAL); an existing array of the same name there is replaced. For
    1-forms the ``"DECEdges"`` table is added to the field data if missing.
    Point and cell forms become the active scalars (vectors for 3 components).

    ``values`` has shape (n,) or (n, components).

    Raises ``ValueError`` for a degree outside 0..2, a wrong number of rows or
    non-finite values, or a mesh whose complex cannot be built.
    """
    pd = _polydata(polydata)
    if degree not in (0, 1, 2):
        raise ValueError("degree must be 0, 1 or 2, got %r" % (degree,))
    dual = bool(dual)
    element = (2 - degree) if dual else degree  # 0 vertex, 1 edge, 2 triangle
    complex_ = _shared_complex(pd)
    data = np.asarray(values, dtype=np.float64)
    if data.ndim not in (1, 2):
        raise ValueError("values must be 1-D or 2-D, got shape %s" % (data.shape,))
    if not np.all(np.isfinite(data)):
        raise ValueError("values of %r contain NaN or Inf" % name)
    expected = [complex_.GetNumberOfVertices(), complex_.GetNumberOfEdges(),
                complex_.GetNumberOfTriangles()][element]
    what = ["vertices (point data)", "edges (field data, DECEdges order)",
            "triangles (cell data)"][element]
    if data.shape[0] != expected:
        raise ValueError("a %s %d-form lives on %s and needs %d rows, got %d"
                         % ("dual" if dual else "primal", degree, what,
                            expected, data.shape[0]))
    if element == 2:
        first, _ = _triangle_range(pd)
        full = np.zeros((pd.GetNumberOfCells(),) + data.shape[1:])
        full[first:first + expected] = data
        data = full
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(data), deep=1,
                                       array_type=numpy_support.get_vtk_array_type(np.float64))
    array.SetName(name)
    vtkDECComplex.MarkForm(array, degree, dual)
    ncomp = array.GetNumberOfComponents()
    if element == 1:
        fd = pd.GetFieldData()
        fd.RemoveArray(name)
        fd.AddArray(array)
        if fd.GetAbstractArray(vtkDECComplex.EdgesArrayName()) is None:
            fd.AddArray(complex_.NewEdgesArray())
    else:
        attributes = pd.GetPointData() if element == 0 else pd.GetCellData()
        attributes.RemoveArray(name)
        attributes.AddArray(array)
        if ncomp == 3:
            attributes.SetActiveVectors(name)
        else:
            attributes.SetActiveScalars(name)
    return array
