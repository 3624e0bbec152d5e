// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPrepareMesh
 * @brief   make a surface mesh from elsewhere DEC-ready: triangulate, weld, clean, split, orient
 *
 * Meshes from modelling tools, scanners and file readers are rarely a clean
 * triangle complex: they hold quads and n-gons, coincident points that split
 * the surface along seams (vtkOBJReader gives every face corner its own point
 * when the file has texture coordinates), points no face uses, zero-area and
 * repeated triangles, non-manifold edges and vertices, and inconsistently
 * oriented faces. This filter repairs
 * each of these in turn. Every step can be switched off (all are on by
 * default) and every step counts what it did; the counts are written to the
 * output's field data and one warning summarises them (no warning when the
 * mesh was already clean). The steps, in order:
 *
 * 1. TriangulatePolygons. Triangle strips are decomposed into triangles.
 *    Quads are split along their shorter diagonal (a tie takes the diagonal
 *    from the first corner), unless only the other split keeps both triangles
 *    on the same side (a non-convex quad), in which case that split is used.
 *    Polygons with more than four corners are ear-clipped in the plane
 *    normal to their area vector, best-shaped ear first, never leaving a
 *    corner that lies on a straight side in a zero-area triangle; every
 *    triangle keeps the polygon's orientation. When no ear is left (a flat
 *    polygon, or one so folded or self-intersecting that no corner is an
 *    ear) the polygon is fanned from its first corner and counted as a fan
 *    fallback; a self-intersecting polygon that still has ears is clipped
 *    without notice, and its triangles overlap. Polygons of fewer than
 *    three corners produce no triangle (they are counted by step 3). With
 *    this step off, polygons and strips are passed on as they are: steps 3
 *    and 4 then look at triangles only, steps 5 and 6 split and orient
 *    polygons of any size and leave strips alone, and the output is not a
 *    triangle mesh.
 * 2. MergePoints. Points closer than Tolerance times the diagonal of the
 *    input's bounding box are merged. Tolerance 0 (the default) merges only
 *    points with exactly equal coordinates, which welds a mesh on the vertex
 *    records it was written from (for example an OBJ file read by
 *    vtkOBJReader: no two distinct `v` records of an OBJ normally share a
 *    position). Points are taken in id order; a point not yet merged becomes
 *    the representative of every unmerged point within the tolerance of it,
 *    and keeps its position and point data (the merge is not transitive:
 *    a chain of points each within the tolerance of the next is not
 *    collapsed into one). Exact merging sorts the points (O(N log N)) and
 *    compares coordinates as stored (in single precision for float points,
 *    which vtkOBJReader gives for files with texture coordinates); tolerant
 *    merging bins them on a grid no finer than the tolerance and about the
 *    mean point spacing of a surface, searching a neighbouring bin only for
 *    points within the tolerance of it (O(N log N) plus the work in crowded
 *    bins).
 * 3. RemoveDegenerateTriangles. Triangles that use a point twice (after
 *    merging) or have zero area relative to their longest edge,
 *    2 A <= 1e-12 l_max^2 (the test vtkDECComplex uses to refuse a metric),
 *    are removed, as are polygons with fewer than three corners.
 * 4. RemoveDuplicateTriangles. A triangle on the same three points as an
 *    earlier one, in any order (so also a copy of opposite winding), is
 *    removed; the first one is kept.
 * 5. SplitNonManifold. The mesh is made a manifold by giving every point one
 *    copy per fan. A corner (a face at a point) is joined to the corners of
 *    the same point in its neighbours across every manifold edge (an edge of
 *    exactly two faces, whatever their winding: step 6 orients them), never
 *    across a boundary edge or a non-manifold edge (three or more faces); the
 *    classes of joined corners are the fans. So a bow-tie point (faces
 *    touching only at the point) gets one copy per fan, and the mesh is cut
 *    open along its non-manifold edges: two cubes sharing an edge come out as
 *    two closed cubes, a sheet with a fin along a line as three sheets with
 *    boundaries, a "book" of k triangles on one edge as k triangles. Faces are
 *    never glued across a non-manifold edge, so no choice among its faces is
 *    made. Since a face has two edges at each corner, a fan is a path or a
 *    cycle of faces and only its end faces can lie on a non-manifold edge:
 *    afterwards every edge has at most two faces and every point one fan
 *    (vtkDECTopology reports 0 non-manifold edges and vertices). The fan that
 *    comes first in face order keeps the point; each further fan gets a new
 *    point with the same coordinates and point data, numbered after all the
 *    input's points in the order the fans are met. A manifold mesh (every
 *    edge of at most two faces, every point one fan) is left unchanged, so
 *    the step is on by default: it is what the DEC filters' warnings about
 *    non-manifold edges and vertices point to. Strips (with
 *    TriangulatePolygons off) are not split.
 * 6. OrientConsistently. The faces are visited component by component (faces
 *    joined through manifold edges, i.e. edges of exactly two faces), breadth
 *    first from the lowest face id of each component, which keeps its
 *    orientation; faces are flipped (reversing their corners after the first)
 *    so that the two faces of each manifold edge traverse it in opposite
 *    directions. The global orientation of each component is therefore that
 *    of its first face, not an outward normal. After step 5 every edge is
 *    manifold or boundary, so every orientable component comes out
 *    consistently oriented; with step 5 off, no orientation is propagated
 *    across a non-manifold edge (three or more faces), so the pieces meeting
 *    there are oriented independently. A component where this is impossible
 *    (a Moebius strip) is non-orientable: it is counted and left as it was.
 *    Flipped faces negate the cell data that depends on orientation: the
 *    active cell normals and primal 2-forms (arrays marked with
 *    vtkDECComplex::FORM_DEGREE() 2 and FORM_IS_DUAL() 0).
 * 7. RemoveUnusedPoints. Points used by no output face are removed and the
 *    rest renumbered in their input order (the copies made by step 5 after
 *    them). (Points merged into another are removed by step 2 whether or not
 *    this step is on.) This is also how points with a NaN or infinite
 *    coordinate that no polygon or strip uses are dropped (they are not
 *    merged by step 2).
 *
 * Vertices and lines (vtkPolyData verts and lines) are always dropped from
 * the output and counted: DEC filters ignore them.
 *
 * Data carried through and the maps back to the input:
 * - Point data are copied from each output point's input point (for merged
 *   points, the representative; for the copies of a split point, that point).
 *   The point array "DECInputPointId" (vtkIdTypeArray) gives, for every output
 *   point, that input point id, which is the smallest id of the points merged
 *   into it; all copies of a split point give the same input id.
 * - The field array "DECOutputPointIds" (vtkIdTypeArray, one tuple per INPUT
 *   point) gives the output point each input point went to, or -1 when it was
 *   removed, so that data can be carried both ways. A split point maps to its
 *   first copy (the fan of its first face); its other copies are the output
 *   points whose DECInputPointId is that point, after it in id order.
 * - Cell data are copied from the input cell each output face came from; the
 *   cell array "DECInputCellId" (vtkIdTypeArray) gives that input cell id (in
 *   vtkPolyData cell order: verts, lines, polys, strips).
 * - When the input has active point texture coordinates, they stay on the
 *   output points (the representative's, as all point data), and the cell
 *   array "CornerTextureCoordinates" (6 components: u0 v0 u1 v1 u2 v2) keeps
 *   the texture coordinates of each triangle corner as the input gave them, so
 *   that both sides of a texture seam welded by step 2 keep their own
 *   coordinates. Its tuples follow the output corner order (also after a
 *   flip); they are NaN on output faces that are not triangles.
 * - Field data are passed, except the edge table "DECEdges" and arrays marked
 *   as forms (1-forms on edges), which do not survive a change of the mesh.
 *
 * Field data written (one tuple each, vtkIdTypeArray):
 * "NumberOfTriangulatedPolygons" (polygons of more than three corners and
 * strips that were split), "NumberOfFanTriangulationFallbacks",
 * "NumberOfMergedPoints" (input points merged into another point),
 * "NumberOfRemovedUnusedPoints", "NumberOfRemovedNonFinitePoints" (those of
 * the removed unused points that had a NaN or infinite coordinate),
 * "NumberOfRemovedDegenerateTriangles", "NumberOfRemovedDuplicateTriangles",
 * "NumberOfSplitEdges" (non-manifold edges cut open by step 5),
 * "NumberOfSplitVertices" (points given more than one copy by step 5),
 * "NumberOfAddedPoints" (the copies step 5 added),
 * "NumberOfFlippedTriangles" (faces flipped by step 6),
 * "NumberOfNonOrientableComponents", "NumberOfRemovedVertsAndLines".
 *
 * An input with no polygons and no strips gives a warning and an empty
 * output. A point with a NaN or infinite coordinate is an error, naming the
 * point and a cell using it, when a polygon or strip uses it; when none does,
 * it is removed by step 7 and counted, or, with RemoveUnusedPoints off, it is
 * an error.
 *
 * Complexity: O(N log N + F) time and O(N + F) memory for N points and F
 * faces: one sort of the points, counting sorts of the triangles and
 * half-edges by their smallest point id, a union-find on the corners, a
 * breadth-first search; no pairwise search. A polygon of k > 4 corners costs O(k^2). On a 1.3 million triangle
 * sphere (vtkdec.meshes.icosphere(8)) the whole filter takes well under two
 * seconds on one core.
 *
 * @sa vtkDECComplex vtkCleanPolyData vtkTriangleFilter
 */

#ifndef vtkDECPrepareMesh_h
#define vtkDECPrepareMesh_h

#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DECFILTERS_EXPORT vtkDECPrepareMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkDECPrepareMesh* New();
  vtkTypeMacro(vtkDECPrepareMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Split strips, quads and polygons into triangles (step 1). Default on.
  vtkSetMacro(TriangulatePolygons, bool);
  vtkGetMacro(TriangulatePolygons, bool);
  vtkBooleanMacro(TriangulatePolygons, bool);
  ///@}

  ///@{
  /// Merge coincident points (step 2). Default on.
  vtkSetMacro(MergePoints, bool);
  vtkGetMacro(MergePoints, bool);
  vtkBooleanMacro(MergePoints, bool);
  ///@}

  ///@{
  /**
   * Merge distance for step 2, relative to the diagonal of the input's bounding
   * box. Default 0: only points with exactly equal coordinates are merged.
   */
  virtual void SetTolerance(double value); // clamped to [0.0, 1.0] with a warning
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Remove triangles that repeat a point or have zero area (step 3). Default on.
  vtkSetMacro(RemoveDegenerateTriangles, bool);
  vtkGetMacro(RemoveDegenerateTriangles, bool);
  vtkBooleanMacro(RemoveDegenerateTriangles, bool);
  ///@}

  ///@{
  /// Remove triangles on the same points as an earlier one, either winding (step 4). Default on.
  vtkSetMacro(RemoveDuplicateTriangles, bool);
  vtkGetMacro(RemoveDuplicateTriangles, bool);
  vtkBooleanMacro(RemoveDuplicateTriangles, bool);
  ///@}

  ///@{
  /**
   * Cut the mesh open along non-manifold edges and give each fan of faces at
   * a point its own copy of the point (step 5), so that the output is a
   * manifold. Leaves a manifold mesh unchanged. Default on.
   */
  vtkSetMacro(SplitNonManifold, bool);
  vtkGetMacro(SplitNonManifold, bool);
  vtkBooleanMacro(SplitNonManifold, bool);
  ///@}

  ///@{
  /// Orient each connected component consistently (step 6). Default on.
  vtkSetMacro(OrientConsistently, bool);
  vtkGetMacro(OrientConsistently, bool);
  vtkBooleanMacro(OrientConsistently, bool);
  ///@}

  ///@{
  /// Remove points that no output face uses (step 7). Default on.
  vtkSetMacro(RemoveUnusedPoints, bool);
  vtkGetMacro(RemoveUnusedPoints, bool);
  vtkBooleanMacro(RemoveUnusedPoints, bool);
  ///@}

protected:
  vtkDECPrepareMesh() = default;
  ~vtkDECPrepareMesh() override = default;

  /// Port 0 takes any vtkDataSet: a vtkPolyData as it is, any other its surface.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool TriangulatePolygons = true;
  bool MergePoints = true;
  double Tolerance = 0.0;
  bool RemoveDegenerateTriangles = true;
  bool RemoveDuplicateTriangles = true;
  bool SplitNonManifold = true;
  bool OrientConsistently = true;
  bool RemoveUnusedPoints = true;

private:
  vtkDECPrepareMesh(const vtkDECPrepareMesh&) = delete;
  void operator=(const vtkDECPrepareMesh&) = delete;
};

#endif
