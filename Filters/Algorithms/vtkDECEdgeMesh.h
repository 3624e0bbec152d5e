// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECEdgeMesh
 * @brief   the edges of a triangle mesh as line cells carrying the 1-forms as cell data
 *
 * Primal 1-forms, dual 1-forms and every other per-edge quantity live in field
 * data (E tuples in DECEdges order, see docs/conventions.md), which a render view
 * cannot show. vtkDECEdgeMesh turns the edges into geometry so that they can be
 * colored by those arrays.
 *
 * Output:
 * - points: the input points (the same vtkPoints object, shallow) and their
 *   point data;
 * - lines: cell e is edge e of DECEdges, the 2-point line (i, j) with i < j, in
 *   the direction of the edge's orientation, for e = 0 .. E-1;
 * - cell data: every field array of the input with exactly E tuples (except
 *   DECEdges itself), copied with its name, type, component names and form
 *   marks (cell e gets tuple e); "EdgeKind" (unsigned char, 0 primal edge, 1
 *   dual edge); "EdgeId" (vtkIdType, the edge each cell belongs to);
 * - field data: the input's, with DECEdges added when missing (cell e is edge
 *   e of that table). Triangle cell data is not carried (the output has no
 *   triangles).
 *
 * With IncludeDualEdges the dual edges are appended, after the E primal lines,
 * in the convention of vtkDECDualMesh's OutputDualEdges (the dual vertices of
 * DualType): cell E + e is the dual edge of edge e, the polyline center(t1) ->
 * midpoint(e) -> center(t2) (one half at a boundary edge), turned by +90
 * degrees from e about the normal on a consistently oriented mesh; an edge with
 * more than two triangles adds one 2-point line per further triangle after the
 * 2E cells (EdgeId says which edge). The points are then new: the V input
 * points, then the F dual vertices (point V + t for triangle t), then the E
 * edge midpoints (point V + F + e); point data of the appended points is the
 * mean of the triangle's corners or of the edge's two end points. The per-edge
 * cell arrays are repeated on the dual copy, so a dual 1-form can be shown on
 * the dual edges it belongs to (and a primal one on the primal edges; select
 * by EdgeKind, e.g. with Threshold).
 *
 * Bad input: as the other DEC filters (strips, non-triangle polys, bad ids and
 * NaN points are errors; no polys: empty output and a warning); zero-area
 * triangles are an error only with IncludeDualEdges and the circumcentric
 * dual (no circumcenter).
 *
 * DualType (vtkDECDualAlgorithm): where the dual edges' vertices are
 * (barycenters, circumcenters or incenters). Default CIRCUMCENTRIC.
 *
 * @sa vtkDECTopology vtkDECDualMesh vtkDECComplex
 */

#ifndef vtkDECEdgeMesh_h
#define vtkDECEdgeMesh_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECComplex.h"    // For DualTypes
#include "vtkDECDualAlgorithm.h"

class DECFILTERS_EXPORT vtkDECEdgeMesh : public vtkDECDualAlgorithm
{
public:
  static vtkDECEdgeMesh* New();
  vtkTypeMacro(vtkDECEdgeMesh, vtkDECDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Append the dual edges after the primal ones. Default off.
  vtkSetMacro(IncludeDualEdges, bool);
  vtkGetMacro(IncludeDualEdges, bool);
  vtkBooleanMacro(IncludeDualEdges, bool);
  ///@}

protected:
  vtkDECEdgeMesh() = default;
  ~vtkDECEdgeMesh() override = default;

  int Execute(vtkDECExecution& execution) override;
  // Only circumcenters need a metric; the primal edges are pure topology.
  bool NeedsMetric() override
  {
    return this->IncludeDualEdges && this->DualType == CIRCUMCENTRIC;
  }
  bool ReadsInputForm() override { return false; }
  bool CopiesInput() override { return false; }

  bool IncludeDualEdges = false;

private:
  vtkDECEdgeMesh(const vtkDECEdgeMesh&) = delete;
  void operator=(const vtkDECEdgeMesh&) = delete;
};

#endif
