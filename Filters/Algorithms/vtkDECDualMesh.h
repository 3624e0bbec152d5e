// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDualMesh
 * @brief   the dual complex of a triangle mesh as polydata: one polygon per primal vertex
 *
 * vtkDECDualMesh turns the dual complex that the DEC operators use (see
 * docs/conventions.md) into geometry, so that a primal 0-form can be shown as the
 * dual 2-form it is, on the cells it is integrated over.
 *
 * Output points (V vertices, E edges, F triangles of the input):
 * - ids 0 .. F-1: the dual vertex of triangle t (its barycenter, circumcenter
 *   or incenter, DualType), point id t = triangle t;
 * - ids F .. F+E-1: the midpoint of edge e (DECEdges order), point id F + e;
 * - then, in increasing vertex order, a copy of every primal vertex whose dual
 *   cell has it as a corner: vertices on a boundary edge, vertices on a
 *   non-manifold edge (more than two triangles), and isolated points (used by
 *   no triangle). Not present with OutputDualEdges.
 *
 * Output cells (default): polygon i is the dual cell of primal vertex i, for
 * every input point i, so cell ids are primal vertex ids. For an interior
 * vertex the polygon is the closed cycle midpoint, center, midpoint, center,
 * ... around the vertex; for a boundary vertex it is v, midpoint of the first
 * boundary edge, center, midpoint, ..., midpoint of the last boundary edge
 * (and back to v). The fan of triangles is walked across shared edges without
 * using their orientation, so inconsistently oriented meshes work; on a
 * consistently oriented mesh the polygon has the orientation of the triangles
 * (counter-clockwise about their normal). Its area, signed for Circumcentric
 * (the polygon folds over where a triangle is obtuse), is the cell array
 * "DualArea", the diagonal of *0 for that DualType.
 *
 * Data:
 * - primal point data becomes cell data (cell i gets point i's tuple), so a
 *   0-form is shown as a dual 2-form; the input's active point attributes are
 *   the active cell attributes;
 * - triangle cell data (a primal 2-form or a dual 0-form) becomes point data:
 *   the dual vertex of t gets triangle t's tuple (triangle t is cell
 *   GetTriangleCellOffset() + t of the input), an edge midpoint the average of
 *   the edge's triangles, a vertex copy the average of the vertex's triangles
 *   (0 for an isolated point);
 * - field data is passed (DECEdges and the 1-forms included);
 * - cell array "DualArea" (double) = *0 diagonal, marked as a dual 2-form
 *   (vtkDECComplex::FORM_DEGREE() 2, FORM_IS_DUAL() 1); it is the active cell
 *   scalars when the input has no active point scalars.
 * The point array vtkGhostType and the cell array of that name are not mapped
 * (point and cell ghost flags mean different things).
 *
 * With OutputDualEdges the cells are instead the dual edges, as polylines:
 * line e (DECEdges order) is center(t1) -> midpoint(e) -> center(t2) for an
 * interior edge and one half for a boundary edge. On a consistently oriented
 * mesh it goes from the triangle in which e = (i, j) runs j -> i to the one in
 * which it runs i -> j, i.e. e turned by +90 degrees about the normal (the
 * orientation for which the dual d0 is d1 transposed). A non-manifold edge gets
 * the polyline through its first two triangles and, appended after the E
 * polylines, one 2-point line from the midpoint to each further triangle's
 * center, so line e is still edge e. Every field array with exactly E tuples
 * (1-forms and dual 1-forms; DECEdges excepted) becomes cell data of the lines
 * (extra lines get 0), the cell array "DualLength" (double, signed for
 * Circumcentric) holds the dual edge lengths, marked as a dual 1-form, and is
 * the active cell scalars; point data is as above, DECEdges is added to the
 * field data if missing, and primal point data is not carried (there is no
 * cell per vertex).
 *
 * Bad meshes: non-triangle polys or strips, out-of-range ids and NaN points
 * are errors (the filter fails and the output is empty), as are zero-area
 * triangles for Circumcentric (no circumcenter); Barycentric and Incentric
 * accept them. A vertex whose triangles form more than one fan (bow tie) or
 * that lies on a non-manifold edge gets the polygon of one fan only; a warning
 * gives the count and the first such vertex. An isolated point gets a
 * 1-point polygon at its own position (DualArea 0), with a warning. An input
 * without polys gives an empty output and a warning.
 *
 * The work is linear in the mesh size (no search), parallel with vtkSMPTools.
 *
 * DualType (vtkDECDualAlgorithm): dual vertices at barycenters, circumcenters
 * or incenters. Default BARYCENTRIC: its cells always lie inside their
 * triangles, so every dual area is positive and no cell folds over, on any
 * mesh. CIRCUMCENTRIC is the Voronoi dual of the DEC identities (orthogonal
 * to the primal edges), the one of vtkDECHodgeStar's default *1; on obtuse
 * triangles its circumcenters lie outside and its areas are signed (a real
 * mesh such as fertility.off gives areas from -9.4 to 82 and folded cells).
 *
 * @sa vtkDECComplex vtkDECHodgeStar
 */

#ifndef vtkDECDualMesh_h
#define vtkDECDualMesh_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECComplex.h"    // For DualTypes
#include "vtkDECDualAlgorithm.h"

class DECFILTERS_EXPORT vtkDECDualMesh : public vtkDECDualAlgorithm
{
public:
  static vtkDECDualMesh* New();
  vtkTypeMacro(vtkDECDualMesh, vtkDECDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output the dual edges (one polyline per primal edge) instead of the dual cells. Default off.
  vtkSetMacro(OutputDualEdges, bool);
  vtkGetMacro(OutputDualEdges, bool);
  vtkBooleanMacro(OutputDualEdges, bool);
  ///@}

protected:
  vtkDECDualMesh()
    : vtkDECDualAlgorithm(BARYCENTRIC)
  {
  }
  ~vtkDECDualMesh() override = default;

  int Execute(vtkDECExecution& execution) override;
  // Circumcenters need a metric; barycenters and incenters exist on any triangle.
  bool NeedsMetric() override { return this->DualType == CIRCUMCENTRIC; }
  bool ReadsInputForm() override { return false; }
  bool CopiesInput() override { return false; }

  bool OutputDualEdges = false;

private:
  vtkDECDualMesh(const vtkDECDualMesh&) = delete;
  void operator=(const vtkDECDualMesh&) = delete;
};

#endif
