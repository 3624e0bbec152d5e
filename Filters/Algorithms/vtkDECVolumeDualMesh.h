// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeDualMesh
 * @brief   the dual graph of a grid of tetrahedra: one point per tetrahedron, one line per triangle
 *
 * vtkDECVolumeDualMesh turns the dual edges that the volume Hodge star *2 measures
 * (docs/conventions.md, "Volumes") into geometry, so that a dual 0-form (cell data) can be
 * seen at the dual vertices and a dual 1-form (a field array of F tuples) on the dual edges.
 *
 * Output (a vtkUnstructuredGrid on new points; the input is not copied), T tetrahedra, F
 * triangles, B of them on the boundary:
 * - points 0 .. T-1: the dual vertex of tetrahedron t (its centroid, or its circumcenter for
 *   Circumcentric), point id t = tetrahedron t; then points T .. T+B-1: the center (centroid
 *   or circumcenter) of each boundary triangle, in increasing triangle order;
 * - cells: VTK_LINE f, one per triangle f in DECTriangles order: the dual edge of f, between
 *   the dual vertices of its two tetrahedra, or from its tetrahedron's to its own center for
 *   a boundary triangle. It runs from the tetrahedron whose boundary contains f with sign -1
 *   to the one with sign +1 (the row signs of d2; the outside of a boundary triangle takes
 *   the missing sign), so that on a consistently oriented grid the dual derivative
 *   (d2^T u)_f of a dual 0-form u is u(end) - u(start);
 * - cell data: "DualEdgeLength" (double, *2 times the triangle's area, marked as a dual
 *   1-form, the active scalars) and "TriangleId" (vtkIdType, f); every field array of the
 *   input with F tuples (a primal 2-form or a dual 1-form; DECTriangles excepted) as cell
 *   data of the lines;
 * - point data: "TetrahedronId" (vtkIdType, -1 for the boundary centers); every numeric cell
 *   array of the input (dual 0-forms, primal 3-forms) as point data of the dual vertices,
 *   0 at the boundary centers (vtkGhostType excepted);
 * - field data: DECEdges and DECTriangles.
 *
 * Circumcentric: the circumcenters of the two tetrahedra at a triangle and the triangle's own
 * circumcenter lie on the line through it normal to the triangle, so each line is exactly the
 * dual edge, and |DualEdgeLength| is its length; the sign is negative where the dual edge
 * turns back (a circumcenter on the far side of the triangle from its tetrahedron).
 * Barycentric: the dual edge of an interior triangle bends at the triangle's centroid
 * (centroid(t1) -> centroid(f) -> centroid(t2)); DualEdgeLength is that bent length, at least
 * the length of the straight line drawn, equal to it on boundary triangles.
 *
 * A triangle of more than two tetrahedra (non-manifold) gets the line of its first two (by
 * tetrahedron id) and a warning names the count and the first; its DualEdgeLength is still
 * *2 times its area, summed over all its tetrahedra. The grid needs a metric (a zero-volume
 * tetrahedron has no circumcenter): it is an error (vtkDECVolumeAlgorithm).
 *
 * DualType (vtkDECVolumeDualAlgorithm), where the dual vertices sit: BARYCENTRIC (default:
 * centroids, every dual vertex inside its tetrahedron, every length positive, as for
 * vtkDECDualMesh) or CIRCUMCENTRIC (circumcenters). INCENTRIC is accepted for symmetry with
 * vtkDECDualMesh but is defined on surfaces only: running with it is an error.
 *
 * @sa vtkDECDualMesh vtkDECVolumeHodgeStar vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumeDualMesh_h
#define vtkDECVolumeDualMesh_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeDualAlgorithm.h"

class DECFILTERS_EXPORT vtkDECVolumeDualMesh : public vtkDECVolumeDualAlgorithm
{
public:
  static vtkDECVolumeDualMesh* New();
  vtkTypeMacro(vtkDECVolumeDualMesh, vtkDECVolumeDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The surface code of vtkDECDualMesh's DualType that SetDualType accepts (see DualType).
  enum SurfaceDualTypes
  {
    INCENTRIC = vtkDECOptions::Incentric
  };

protected:
  vtkDECVolumeDualMesh();
  ~vtkDECVolumeDualMesh() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;
  bool ReadsInputForm() override { return false; }
  bool CopiesInput() override { return false; }


private:
  vtkDECVolumeDualMesh(const vtkDECVolumeDualMesh&) = delete;
  void operator=(const vtkDECVolumeDualMesh&) = delete;
};

#endif
