// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECAngleDefect
 * @brief   angle defect (integrated Gaussian curvature), Euler characteristic and boundary loops
 *
 * Point arrays:
 * - "AngleDefect": the integrated Gaussian curvature of the dual cell,
 *   2 pi - sum of angles at an interior vertex and pi - sum of angles at a
 *   boundary vertex. In general the filter uses
 *   2 pi - sum(theta) - (pi/2) sum over incident edges of (2 - triangles at the edge),
 *   which is exactly those two values on manifold meshes and keeps
 *   sum(AngleDefect) = 2 pi chi exact on every triangle mesh (bow-tie vertices and
 *   edges with three triangles included). A dual 2-form (point data).
 * - "GaussianCurvature": AngleDefect / A_v, A_v the area of the vertex's
 *   dual cell for DualType (its *0), a pointwise value in 1/length^2. This is
 *   the definition vtkDECCurvature uses with A_v its Mass: the same code
 *   (Barycentric 0, Circumcentric 1) gives the same number in both filters;
 *   the defaults differ (Barycentric here, Mixed there), and so do the
 *   arrays then (docs/conventions.md). Where the dual area is not positive
 *   (Circumcentric on obtuse triangles) it is set to 0 with a warning.
 * - "IsBoundary": 1 on vertices of boundary edges (one triangle), else 0.
 *
 * Field data (one tuple each): "EulerCharacteristic" (V - E + F over the
 * cells: V counts the points used by a triangle), "BoundaryLoops" (connected
 * pieces of the boundary-edge graph) and "TotalAngleDefect".
 *
 * Points that no triangle uses are not part of the complex: they get 0 in
 * every array and a warning. Zero-area triangles are allowed (their angles are
 * 0, 0 and pi, computed with atan2). Default DualType Barycentric, because its
 * dual areas are always positive; Circumcentric gives the Voronoi-area
 * curvature on non-obtuse meshes.
 *
 * @sa vtkDECComplex
 */

#ifndef vtkDECAngleDefect_h
#define vtkDECAngleDefect_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECComplex.h"    // For DualTypes
#include "vtkDECDualAlgorithm.h"

class DECFILTERS_EXPORT vtkDECAngleDefect : public vtkDECDualAlgorithm
{
public:
  static vtkDECAngleDefect* New();
  vtkTypeMacro(vtkDECAngleDefect, vtkDECDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkDECAngleDefect()
    : vtkDECDualAlgorithm(BARYCENTRIC)
  {
  }
  ~vtkDECAngleDefect() override = default;

  int Execute(vtkDECExecution& execution) override;
  // Angles exist for zero-area triangles too (0, 0, pi): no metric needed.
  bool NeedsMetric() override { return false; }
  bool ReadsInputForm() override { return false; }


private:
  vtkDECAngleDefect(const vtkDECAngleDefect&) = delete;
  void operator=(const vtkDECAngleDefect&) = delete;
};

#endif
