"""Analytic triangle-mesh and tetrahedral-grid generators for testing and demonstrating vtkDEC.

Every generator returns a :class:`vtkPolyData` whose only cells are
triangles stored in ``GetPolys()``, with double-precision ``vtkPoints``.
All constructions are vectorised with numpy (no Python loop runs over
triangles), so large meshes such as ``icosphere(8)`` (1,310,720 triangles)
are built in a few seconds.

The volume generators (``tetrahedral_box``, ``tetrahedral_box_with_tunnel``,
``tetrahedral_box_with_cavity``, ``grid_from_arrays``) return a
``vtkUnstructuredGrid`` of ``VTK_TETRA`` cells, every tetrahedron positively
oriented (right-handed vertex order, positive signed volume).

Orientation conventions: closed surfaces are oriented with outward normals
(vertices counter-clockwise when seen from outside), flat meshes in the
``z = 0`` plane have normal ``+z``.

This module depends only on numpy and ``vtkmodules``.  It deliberately does
not import the compiled ``vtkdec`` extension so that it can be used before
the module is built, either as ``vtkdec.meshes`` or loaded directly from its
file path, e.g.::

    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "meshes", "/path/to/Python/vtkdec/meshes.py")
    meshes = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(meshes)
"""

import numpy as np

from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (
    VTK_TETRA, vtkCellArray, vtkPolyData, vtkUnstructuredGrid)

__all__ = [
    "from_arrays",
    "to_arrays",
    "icosphere",
    "torus",
    "disk",
    "hemisphere",
    "obtuse_grid",
    "single_triangle",
    "reversed_copy",
    "grid_from_arrays",
    "grid_to_arrays",
    "tetrahedral_box",
    "tetrahedral_box_with_tunnel",
    "tetrahedral_box_with_cavity",
]

_ID_DTYPE = np.dtype(numpy_support.ID_TYPE_CODE)


# ---------------------------------------------------------------------------
# numpy <-> vtkPolyData conversion
# ---------------------------------------------------------------------------

def from_arrays(points, triangles):
    """Build a triangle-only ``vtkPolyData`` from numpy arrays.

    Parameters
    ----------
    points : array_like, shape (n, 3)
        Vertex coordinates; stored as double precision.
    triangles : array_like of int, shape (m, 3)
        Vertex indices of each triangle (0-based).

    Returns
    -------
    vtkPolyData
        A new poly data with the points and ``m`` triangle polys.  The data
        is deep-copied, so the input arrays may be modified afterwards.

    Raises
    ------
    ValueError
        If the shapes are wrong or an index is out of range.
    """
    pts = np.ascontiguousarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError("points must have shape (n, 3), got %s"
                         % (pts.shape,))
    tris = np.asarray(triangles)
    if tris.size == 0:
        tris = tris.reshape(0, 3)
    if tris.ndim != 2 or tris.shape[1] != 3:
        raise ValueError("triangles must have shape (m, 3), got %s"
                         % (tris.shape,))
    if tris.size and not np.issubdtype(tris.dtype, np.integer):
        raise ValueError("triangles must be an integer array")
    tris = np.ascontiguousarray(tris, dtype=_ID_DTYPE)
    if tris.size and (tris.min() < 0 or tris.max() >= len(pts)):
        raise ValueError("triangle vertex index out of range [0, %d)"
                         % len(pts))

    vpts = vtkPoints()
    vpts.SetDataTypeToDouble()
    vpts.SetData(numpy_support.numpy_to_vtk(pts, deep=True))

    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=_ID_DTYPE)
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(tris.ravel(),
                                                        deep=True))

    poly = vtkPolyData()
    poly.SetPoints(vpts)
    poly.SetPolys(cells)
    return poly


def _cell_array_to_numpy(cells):
    """Return ``(offsets, connectivity)`` of a vtkCellArray as int64 arrays."""
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
    conn = numpy_support.vtk_to_numpy(cells.GetConnectivityArray())
    return offsets.astype(np.int64), conn.astype(np.int64)


def to_arrays(polydata):
    """Extract ``(points, triangles)`` numpy arrays from a ``vtkPolyData``.

    Parameters
    ----------
    polydata : vtkPolyData
        A mesh whose cells are all triangles stored as polys.

    Returns
    -------
    points : ndarray of float64, shape (n, 3)
    triangles : ndarray of int64, shape (m, 3)
        Copies, independent of the VTK object.

    Raises
    ------
    ValueError
        If a poly is not a triangle, or the data set contains vertex, line
        or triangle-strip cells (which would otherwise be silently dropped).
    """
    for name, cells in (("verts", polydata.GetVerts()),
                        ("lines", polydata.GetLines()),
                        ("strips", polydata.GetStrips())):
        if cells is not None and cells.GetNumberOfCells() > 0:
            raise ValueError("polydata contains %d %s; only triangle polys "
                             "are supported" % (cells.GetNumberOfCells(),
                                                name))
    vpts = polydata.GetPoints()
    if vpts is None or vpts.GetNumberOfPoints() == 0:
        points = np.zeros((0, 3), dtype=np.float64)
    else:
        points = numpy_support.vtk_to_numpy(vpts.GetData())
        points = np.array(points, dtype=np.float64).reshape(-1, 3)

    polys = polydata.GetPolys()
    if polys is None or polys.GetNumberOfCells() == 0:
        return points, np.zeros((0, 3), dtype=np.int64)
    offsets, conn = _cell_array_to_numpy(polys)
    sizes = np.diff(offsets)
    bad = np.flatnonzero(sizes != 3)
    if bad.size:
        raise ValueError("poly %d has %d vertices; only triangles are "
                         "supported (%d non-triangle polys)"
                         % (bad[0], sizes[bad[0]], bad.size))
    return points, conn.reshape(-1, 3).copy()


# ---------------------------------------------------------------------------
# Closed surfaces
# ---------------------------------------------------------------------------

_GOLDEN = (1.0 + np.sqrt(5.0)) / 2.0

_ICOSAHEDRON_POINTS = np.array([
    [-1.0, _GOLDEN, 0.0], [1.0, _GOLDEN, 0.0],
    [-1.0, -_GOLDEN, 0.0], [1.0, -_GOLDEN, 0.0],
    [0.0, -1.0, _GOLDEN], [0.0, 1.0, _GOLDEN],
    [0.0, -1.0, -_GOLDEN], [0.0, 1.0, -_GOLDEN],
    [_GOLDEN, 0.0, -1.0], [_GOLDEN, 0.0, 1.0],
    [-_GOLDEN, 0.0, -1.0], [-_GOLDEN, 0.0, 1.0],
])

# Counter-clockwise when seen from outside.
_ICOSAHEDRON_TRIANGLES = np.array([
    [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
    [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
    [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
])


def _subdivide(points, triangles):
    """One step of midpoint (1-to-4) subdivision.

    Each edge receives exactly one midpoint, shared by its two triangles.
    Midpoints are deduplicated by sorting integer edge keys with
    :func:`numpy.unique`.  Triangle ``(a, b, c)`` with edge midpoints
    ``ab, bc, ca`` becomes ``(a, ab, ca), (b, bc, ab), (c, ca, bc),
    (ab, bc, ca)``, which preserves orientation.

    Returns the new ``(points, triangles)``; new points are appended after
    the old ones (unprojected).
    """
    n = len(points)
    # Directed edges a->b, b->c, c->a; shape (m, 3, 2).
    edges = np.stack([triangles, np.roll(triangles, -1, axis=1)], axis=2)
    lo = edges.min(axis=2).astype(np.int64)
    hi = edges.max(axis=2).astype(np.int64)
    keys = lo * n + hi
    unique_keys, inverse = np.unique(keys.ravel(), return_inverse=True)
    mid = (n + inverse).reshape(-1, 3).astype(triangles.dtype)
    ua, ub = np.divmod(unique_keys, n)
    new_points = np.concatenate(
        [points, 0.5 * (points[ua] + points[ub])], axis=0)

    a, b, c = triangles.T
    ab, bc, ca = mid.T
    new_tris = np.concatenate([
        np.stack([a, ab, ca], axis=1),
        np.stack([b, bc, ab], axis=1),
        np.stack([c, ca, bc], axis=1),
        np.stack([ab, bc, ca], axis=1),
    ], axis=0)
    return new_points, new_tris


def icosphere(level=3, radius=1.0):
    """Geodesic sphere obtained by subdividing an icosahedron.

    The icosahedron is refined ``level`` times by 1-to-4 midpoint
    subdivision; after each step all points are projected radially onto
    the sphere.

    Not ``vtkPlatonicSolidSource`` + ``vtkLinearSubdivisionFilter``: that
    pair gives the same points (to rounding) but stores them in single
    precision after the first subdivision (so the sphere's points are off by
    1e-8 and every accuracy test would measure float rounding), orients the
    icosahedron inwards (mean curvature -1), and at level 7 takes 0.68 s
    against 0.26 s for this vectorised version.  The result has ``20 * 4**level`` triangles,
    ``30 * 4**level`` edges and ``10 * 4**level + 2`` vertices (Euler
    characteristic 2), all on the sphere of the given ``radius`` centred at
    the origin, with outward orientation.

    Parameters
    ----------
    level : int, optional
        Number of subdivision steps (>= 0). Default 3 (1280 triangles).
    radius : float, optional
        Sphere radius. Default 1.0.

    Returns
    -------
    vtkPolyData
    """
    level = int(level)
    if level < 0:
        raise ValueError("level must be >= 0")
    points = _ICOSAHEDRON_POINTS / np.linalg.norm(_ICOSAHEDRON_POINTS[0])
    triangles = _ICOSAHEDRON_TRIANGLES.astype(np.int64)
    for _ in range(level):
        points, triangles = _subdivide(points, triangles)
        points /= np.linalg.norm(points, axis=1)[:, None]
    return from_arrays(radius * points, triangles)


def _grid_triangles(rows, cols, wrap_rows=False, wrap_cols=False,
                    diagonal=None):
    """Triangulate a structured ``rows x cols`` grid of vertices.

    Vertex ``(i, j)`` has index ``i * cols + j``.  Each quad
    ``(i, j), (i, j+1), (i+1, j+1), (i+1, j)`` is split into two
    triangles, oriented counter-clockwise when ``j`` runs along the first
    and ``i`` along the second tangent direction.

    Parameters
    ----------
    rows, cols : int
        Number of vertex rows and columns.
    wrap_rows, wrap_cols : bool
        Periodic in ``i`` resp. ``j`` (closes the grid).
    diagonal : ndarray of bool, shape (n_quad_rows,), optional
        Per quad row, ``False`` splits along ``(i, j)-(i+1, j+1)``,
        ``True`` along ``(i, j+1)-(i+1, j)``.  Default: all ``False``.
    """
    qi = rows if wrap_rows else rows - 1
    qj = cols if wrap_cols else cols - 1
    i, j = np.meshgrid(np.arange(qi), np.arange(qj), indexing="ij")
    i1 = (i + 1) % rows
    j1 = (j + 1) % cols
    v00 = i * cols + j
    v01 = i * cols + j1
    v10 = i1 * cols + j
    v11 = i1 * cols + j1
    if diagonal is None:
        diagonal = np.zeros(qi, dtype=bool)
    flip = np.broadcast_to(np.asarray(diagonal, dtype=bool)[:, None],
                           v00.shape)
    first = np.where(flip[..., None],
                     np.stack([v00, v01, v10], axis=-1),
                     np.stack([v00, v01, v11], axis=-1))
    second = np.where(flip[..., None],
                      np.stack([v01, v11, v10], axis=-1),
                      np.stack([v00, v11, v10], axis=-1))
    # Interleave so the two halves of each quad are adjacent in the list.
    return np.stack([first, second], axis=2).reshape(-1, 3)


def torus(R=1.0, r=0.4, n_major=48, n_minor=24):
    """Closed torus of revolution around the z axis (genus 1).

    Points are ``((R + r cos v) cos u, (R + r cos v) sin u, r sin v)`` on a
    periodic ``n_major x n_minor`` grid in ``(u, v)``; each grid quad is
    split into two triangles.  The result has ``n_major * n_minor``
    vertices, ``2 * n_major * n_minor`` triangles, no boundary, Euler
    characteristic 0 and outward orientation.

    Parameters
    ----------
    R : float, optional
        Distance from the axis to the centre of the tube (> r).
    r : float, optional
        Tube radius.
    n_major : int, optional
        Number of subdivisions around the z axis (>= 3).
    n_minor : int, optional
        Number of subdivisions around the tube (>= 3).

    Returns
    -------
    vtkPolyData
    """
    if n_major < 3 or n_minor < 3:
        raise ValueError("n_major and n_minor must be >= 3")
    if not 0.0 < r < R:
        raise ValueError("need 0 < r < R")
    u = 2.0 * np.pi * np.arange(n_major) / n_major
    v = 2.0 * np.pi * np.arange(n_minor) / n_minor
    uu, vv = np.meshgrid(u, v, indexing="ij")
    rho = R + r * np.cos(vv)
    points = np.stack([rho * np.cos(uu), rho * np.sin(uu),
                       r * np.sin(vv)], axis=-1).reshape(-1, 3)
    # Grid rows i follow u, columns j follow v.  _grid_triangles orients
    # counter-clockwise in the (j, i) = (v, u) parameter plane, i.e. along
    # dP/dv x dP/du, which points inward; reverse to get outward normals
    # dP/du x dP/dv.
    tris = _grid_triangles(n_major, n_minor, wrap_rows=True, wrap_cols=True)
    return from_arrays(points, tris[:, ::-1])


# ---------------------------------------------------------------------------
# Surfaces with boundary
# ---------------------------------------------------------------------------

def _ring_triangles(counts, offsets):
    """Triangulate concentric rings around a centre vertex.

    Vertex 0 is the centre; ring ``k`` (``k = 1 .. len(counts)``) holds
    ``counts[k-1]`` vertices at angles
    ``2 pi (j + offsets[k-1]) / counts[k-1]``.  The centre is joined to
    ring 1 by a fan, consecutive rings are "zipped" together: walking
    counter-clockwise, the ring whose next vertex has the smaller angle is
    advanced, each advance emitting one triangle.  Triangles are
    counter-clockwise in the (radius, angle) polar plane.

    Returns ``(angles, ring_index, triangles)`` where ``angles`` and
    ``ring_index`` are per vertex (centre: angle 0, ring 0).
    """
    counts = np.asarray(counts, dtype=np.int64)
    offsets = np.asarray(offsets, dtype=np.float64)
    starts = np.concatenate([[1], 1 + np.cumsum(counts)[:-1]])
    ring_index = np.concatenate(
        [[0], np.repeat(np.arange(1, len(counts) + 1), counts)])
    local = np.arange(len(ring_index)) - np.concatenate(
        [[0], np.repeat(starts, counts)])
    angles = np.zeros(len(ring_index))
    angles[1:] = (2.0 * np.pi * (local[1:] + np.repeat(offsets, counts))
                  / np.repeat(counts, counts))

    # Fan around the centre.
    n1 = counts[0]
    j = np.arange(n1)
    tri_blocks = [np.stack([np.zeros(n1, dtype=np.int64), 1 + j,
                            1 + (j + 1) % n1], axis=1)]

    # Zipper between ring k (inner) and ring k+1 (outer).  A Python loop
    # over rings only; each ring pair is handled with vectorised numpy.
    for k in range(len(counts) - 1):
        ni, no = counts[k], counts[k + 1]
        si, so = starts[k], starts[k + 1]
        # Angle of the "next" vertex for each possible advance.
        next_i = 2.0 * np.pi * (np.arange(1, ni + 1) + offsets[k]) / ni
        next_o = 2.0 * np.pi * (np.arange(1, no + 1) + offsets[k + 1]) / no
        event_angle = np.concatenate([next_i, next_o])
        is_outer = np.concatenate([np.zeros(ni, bool), np.ones(no, bool)])
        order = np.lexsort((is_outer, event_angle))
        is_outer = is_outer[order]
        # Current inner/outer positions before each event.
        ci = np.cumsum(~is_outer) - (~is_outer)
        co = np.cumsum(is_outer) - is_outer
        inner = si + ci % ni
        outer = so + co % no
        third = np.where(is_outer, so + (co + 1) % no, si + (ci + 1) % ni)
        tri_blocks.append(np.stack([inner, outer, third], axis=1))
    return angles, ring_index, np.concatenate(tri_blocks, axis=0)


def disk(n_rings=8, n_sectors=6, radius=1.0):
    """Flat triangulated disk in the plane ``z = 0`` with normal ``+z``.

    The disk consists of a centre vertex and ``n_rings`` concentric rings;
    ring ``k`` has radius ``radius * k / n_rings`` and ``n_sectors * k``
    equally spaced vertices (odd rings rotated by half a spacing).  With
    the default ``n_sectors = 6`` the triangles are close to equilateral.
    The result has ``1 + n_sectors * n_rings * (n_rings + 1) / 2``
    vertices, ``n_sectors * n_rings**2`` triangles, one boundary loop of
    ``n_sectors * n_rings`` edges and Euler characteristic 1.

    Parameters
    ----------
    n_rings : int, optional
        Number of rings around the centre (>= 1).
    n_sectors : int, optional
        Vertices on the innermost ring (>= 3); ring ``k`` has
        ``n_sectors * k``.
    radius : float, optional
        Disk radius.

    Returns
    -------
    vtkPolyData
    """
    if n_rings < 1 or n_sectors < 3:
        raise ValueError("need n_rings >= 1 and n_sectors >= 3")
    k = np.arange(1, n_rings + 1)
    angles, ring, tris = _ring_triangles(n_sectors * k, 0.5 * (k % 2))
    rho = radius * ring / n_rings
    points = np.stack([rho * np.cos(angles), rho * np.sin(angles),
                       np.zeros_like(rho)], axis=1)
    return from_arrays(points, tris)


def hemisphere(level=3, radius=1.0):
    """Upper hemisphere ``z >= 0`` of a sphere, with one boundary loop.

    Built from ``n = 2**level`` latitude rings around the north pole: ring
    ``k`` lies at polar angle ``theta_k = (pi / 2) k / n`` (ring ``n`` is
    the equator, which forms the boundary) and carries
    ``round(4 n sin(theta_k))`` vertices, so that the spacing along each
    ring matches the spacing between rings and triangles stay well shaped
    (about ``6 k`` vertices on ring ``k`` near the pole, ``4 n`` on the
    equator).  Consecutive rings are zipped together as in :func:`disk`.
    All points lie on the sphere; orientation is outward and the Euler
    characteristic is 1.

    Parameters
    ----------
    level : int, optional
        Resolution; ``2**level`` rings from pole to equator (>= 0).
        ``level = 3`` gives 8 rings, 180 vertices, 326 triangles and 32
        boundary edges.
    radius : float, optional
        Sphere radius.

    Returns
    -------
    vtkPolyData
    """
    level = int(level)
    if level < 0:
        raise ValueError("level must be >= 0")
    n = 2 ** level
    k = np.arange(1, n + 1)
    theta_rings = 0.5 * np.pi * k / n
    counts = np.maximum(3, np.rint(4 * n * np.sin(theta_rings))).astype(int)
    angles, ring, tris = _ring_triangles(counts, 0.5 * (k % 2))
    theta = 0.5 * np.pi * ring / n
    sin_t = np.sin(theta)
    points = radius * np.stack([sin_t * np.cos(angles),
                                sin_t * np.sin(angles), np.cos(theta)],
                               axis=1)
    # Make the equator exactly planar.
    points[ring == n, 2] = 0.0
    return from_arrays(points, tris)


def obtuse_grid(n=12, shear=1.5):
    """Flat unit-square grid triangulation dominated by obtuse triangles.

    Start from an ``(n+1) x (n+1)`` vertex grid on ``[0, 1]^2`` (spacing
    ``h = 1/n``) and displace vertex ``(x_i, y_j)`` horizontally by
    ``(-1)**j * (shear * h / 2) * sin(pi x_i)``.  Adjacent rows are
    therefore sheared against each other by up to ``shear`` (relative),
    while all boundary vertices stay on the sides of the square.  Each
    quad row is split along the diagonal that makes both triangles obtuse,
    with the obtuse angle ``90 deg + atan(local shear)`` (146 deg for
    ``shear = 1.5`` in the middle of the square) opposite the diagonal, so
    the cotan weights of most diagonal edges are negative (non-Delaunay
    mesh).  The mesh lies in ``z = 0`` with normal ``+z``, has
    ``(n+1)**2`` vertices, ``2 n**2`` triangles, one boundary loop of
    ``4 n`` edges and Euler characteristic 1.

    Parameters
    ----------
    n : int, optional
        Number of grid cells per side (>= 2).
    shear : float, optional
        Maximal relative shear between adjacent rows (``dx / dy`` of the
        slanted grid lines).  ``0`` gives right triangles.  It must be
        small enough that grid rows do not fold over (always the case for
        ``shear < 2 n / pi``), otherwise ValueError is raised.  Default
        1.5 (about 92% obtuse triangles for ``n = 12``, angles between
        roughly 12 and 146 degrees).

    Returns
    -------
    vtkPolyData
    """
    if n < 2:
        raise ValueError("n must be >= 2")
    amplitude = 0.5 * shear / n
    t = np.linspace(0.0, 1.0, n + 1)
    y, x = np.meshgrid(t, t, indexing="ij")        # row j = y, column i = x
    sign = np.where(np.arange(n + 1) % 2 == 0, 1.0, -1.0)[:, None]
    x = x + sign * amplitude * np.sin(np.pi * x)
    if not np.all(np.diff(x, axis=1) > 0.0):
        raise ValueError("shear too large: grid rows would fold over")
    points = np.stack([x, y, np.zeros_like(x)], axis=-1).reshape(-1, 3)
    # Quad row j: rows j (bottom) and j+1 (top).  For even j the top row is
    # shifted left relative to the bottom, so split along (i+1, j)-(i, j+1);
    # for odd j it is shifted right, so split along (i, j)-(i+1, j+1).
    diagonal = np.arange(n) % 2 == 0
    tris = _grid_triangles(n + 1, n + 1, diagonal=diagonal)
    return from_arrays(points, tris)


def single_triangle():
    """The single right triangle ``(0,0,0), (1,0,0), (0,1,0)``.

    Returns
    -------
    vtkPolyData
        Three points and the one triangle ``(0, 1, 2)`` (normal ``+z``).
    """
    return from_arrays([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                       [[0, 1, 2]])


def reversed_copy(polydata):
    """Deep copy of ``polydata`` with the vertex order of every poly reversed.

    Points, point data and cell data are copied unchanged (cell ids are
    preserved); only the orientation of each polygon is flipped, e.g.
    triangle ``(a, b, c)`` becomes ``(c, b, a)``.

    Parameters
    ----------
    polydata : vtkPolyData

    Returns
    -------
    vtkPolyData
    """
    out = vtkPolyData()
    out.DeepCopy(polydata)
    polys = out.GetPolys()
    if polys is None or polys.GetNumberOfCells() == 0:
        return out
    offsets, conn = _cell_array_to_numpy(polys)
    # Position p inside cell c = [o_c, o_{c+1}) maps to o_c + o_{c+1} - 1 - p.
    sizes = np.diff(offsets)
    cell_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(conn))
    src = offsets[cell_of] + offsets[cell_of + 1] - 1 - pos
    new_conn = conn[src].astype(_ID_DTYPE)
    cells = vtkCellArray()
    cells.SetData(
        numpy_support.numpy_to_vtkIdTypeArray(offsets.astype(_ID_DTYPE),
                                              deep=True),
        numpy_support.numpy_to_vtkIdTypeArray(new_conn, deep=True))
    out.SetPolys(cells)
    return out


# ---------------------------------------------------------------------------
# Tetrahedral grids
# ---------------------------------------------------------------------------

def grid_from_arrays(points, tetrahedra):
    """Build a ``vtkUnstructuredGrid`` of ``VTK_TETRA`` cells from numpy arrays.

    ``points`` (n, 3) and ``tetrahedra`` (m, 4) vertex indices; both deep-copied.
    The vertex order is kept as given (it is the tetrahedron's orientation).
    """
    pts = np.ascontiguousarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError("points must have shape (n, 3), got %s" % (pts.shape,))
    tets = np.asarray(tetrahedra)
    if tets.size == 0:
        tets = tets.reshape(0, 4)
    if tets.ndim != 2 or tets.shape[1] != 4:
        raise ValueError("tetrahedra must have shape (m, 4), got %s" % (tets.shape,))
    tets = np.ascontiguousarray(tets, dtype=_ID_DTYPE)
    if tets.size and (tets.min() < 0 or tets.max() >= len(pts)):
        raise ValueError("tetrahedron vertex index out of range [0, %d)" % len(pts))
    vpts = vtkPoints()
    vpts.SetDataTypeToDouble()
    vpts.SetData(numpy_support.numpy_to_vtk(pts, deep=True))
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=_ID_DTYPE)
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(tets.ravel(), deep=True))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(vpts)
    grid.SetCells(VTK_TETRA, cells)
    return grid


def grid_to_arrays(grid):
    """``(points (n, 3), tetrahedra (m, 4))`` of a grid of tetrahedra, as numpy arrays."""
    pts = numpy_support.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    offsets, conn = _cell_array_to_numpy(grid.GetCells())
    if len(offsets) > 1 and not np.all(np.diff(offsets) == 4):
        raise ValueError("the grid has cells that are not tetrahedra")
    return pts, conn.reshape(-1, 4)


# The six tetrahedra of the Kuhn (Freudenthal) split of a unit cube around its diagonal from
# corner 0 to corner 7, corners numbered 4 x + 2 y + z: conforming across neighbouring cubes.
_KUHN = np.array([[0, 4, 6, 7], [0, 4, 5, 7], [0, 1, 5, 7],
                  [0, 1, 3, 7], [0, 2, 3, 7], [0, 2, 6, 7]])


def _box_arrays(n, jitter, seed):
    n = int(n)
    if n < 1:
        raise ValueError("n must be at least 1")
    g = np.linspace(0.0, 1.0, n + 1)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    points = np.c_[x.ravel(), y.ravel(), z.ravel()]
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    base = ((i * (n + 1) + j) * (n + 1) + k).ravel()
    corner = np.array([(a * (n + 1) + b) * (n + 1) + c
                       for a in (0, 1) for b in (0, 1) for c in (0, 1)])
    cubes = base[:, None] + corner[None, :]                  # (n^3, 8)
    # Oriented on the regular grid (half of the Kuhn tetrahedra are left-handed as listed).
    tets = _positively_oriented(points, cubes[:, _KUHN].reshape(-1, 4))
    cube_of = np.repeat(np.c_[i.ravel(), j.ravel(), k.ravel()], 6, axis=0)
    if jitter:
        rng = np.random.default_rng(seed)
        inner = np.all((points > 0) & (points < 1), axis=1)
        points[inner] += rng.uniform(-jitter, jitter, (int(inner.sum()), 3)) / n
        p = points[tets]
        det = np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                        np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))
        if np.any(det <= 0):
            raise ValueError("jitter %g inverts %d tetrahedra of the %d-box (seed %d): use a "
                             "smaller jitter" % (jitter, int(np.sum(det <= 0)), n, seed))
    return points, tets, cube_of


def _positively_oriented(points, tets):
    p = points[tets]
    det = np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                    np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))
    tets = tets.copy()
    flip = det < 0
    tets[flip, 2], tets[flip, 3] = tets[flip, 3].copy(), tets[flip, 2].copy()
    return tets


def _compact(points, tets):
    used = np.unique(tets)
    remap = -np.ones(len(points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    return points[used], remap[tets]


def tetrahedral_box(n=4, jitter=0.0, seed=0):
    """The unit cube [0, 1]^3 as n^3 small cubes split into 6 tetrahedra each.

    ``jitter`` moves every interior vertex by up to ``jitter / n`` in each
    coordinate (uniform, ``seed``); a jitter that would invert a tetrahedron
    raises ValueError (0.2 never does: every tetrahedron keeps a positive volume).
    (n + 1)^3 points and 6 n^3 tetrahedra; Betti numbers (1, 0, 0, 0).
    """
    points, tets, _ = _box_arrays(n, jitter, seed)
    return grid_from_arrays(points, tets)


def tetrahedral_box_with_tunnel(n=6, jitter=0.0, seed=0):
    """The unit cube with a square tunnel along z through its middle third.

    The small cubes of the middle third in x and y are removed (``n`` a
    multiple of 3, at least 3). Betti numbers (1, 1, 0, 0).
    """
    if n < 3 or n % 3:
        raise ValueError("n must be a multiple of 3")
    points, tets, cube = _box_arrays(n, jitter, seed)
    third = n // 3
    hole = ((cube[:, 0] >= third) & (cube[:, 0] < 2 * third) &
            (cube[:, 1] >= third) & (cube[:, 1] < 2 * third))
    return grid_from_arrays(*_compact(points, tets[~hole]))


def tetrahedral_box_with_cavity(n=6, jitter=0.0, seed=0):
    """The unit cube with a closed cubic cavity, its middle third, removed.

    ``n`` a multiple of 3, at least 3. Betti numbers (1, 0, 1, 0).
    """
    if n < 3 or n % 3:
        raise ValueError("n must be a multiple of 3")
    points, tets, cube = _box_arrays(n, jitter, seed)
    third = n // 3
    hole = np.all((cube >= third) & (cube < 2 * third), axis=1)
    return grid_from_arrays(*_compact(points, tets[~hole]))
