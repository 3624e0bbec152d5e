// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeTopology
 * @brief   counts, Euler characteristic, components, boundary and Betti numbers of a grid of tetrahedra
 *
 * vtkDECVolumeTopology tells what a grid of tetrahedra is before a DEC volume operator is
 * trusted on it. Everything is computed on the volume complex of vtkDECComplex (the same
 * vertices, edges, triangles and tetrahedra as every DEC volume filter, docs/conventions.md,
 * "Volumes"); no metric is needed, so zero-volume tetrahedra are counted like any other.
 *
 * Definitions (V = referenced vertices, used by a tetrahedron; isolated points belong to no
 * component):
 * - Euler characteristic chi = V - E + F - T.
 * - Components: vertices connected through edges (union-find).
 * - Boundary: the triangles of exactly one tetrahedron, their edges and vertices;
 *   boundary components are the connected pieces of that surface, joined through its edges.
 * - Betti numbers over the rationals, b_k = dim H_k(grid; Q), from
 *   vtkDECBettiNumbers::ComputeVolume: the grid is first reduced by elementary collapses (a
 *   free triangle with its tetrahedron, a free edge with its triangle, a free vertex with its
 *   edge; each keeps the homology), then the boundary ranks of what is left are computed
 *   exactly, modulo two primes. b0 - b1 + b2 - b3 = chi. A ball gives (1, 0, 0, 0), a cube with
 *   a tunnel (1, 1, 0, 0), a cube with a closed cavity (1, 0, 1, 0). The elimination is
 *   abandoned after MaximumRankWork elementary operations: the Betti numbers it could not
 *   finish are then -1 and a warning says so.
 *
 * Output: a shallow copy of the input with the DECEdges and DECTriangles tables and
 * - field data, one tuple each (vtkIdType): "EulerCharacteristic", "BettiNumbers" (4
 *   components b0, b1, b2, b3), "NumberOfComponents", "BoundaryComponents",
 *   "NumberOfVertices" (referenced), "NumberOfIsolatedVertices", "NumberOfEdges",
 *   "NumberOfTriangles", "NumberOfTetrahedra", "NumberOfBoundaryTriangles";
 * - point data: "IsBoundaryVertex" (unsigned char 0/1: a corner of a boundary triangle) and
 *   "ComponentId" (int, -1 for points no tetrahedron uses).
 * Arrays of these names already on the input are replaced.
 *
 * Bad input: a cell that is not a tetrahedron, an out-of-range or repeated point id or a NaN
 * point is an error (vtkDECVolumeAlgorithm); inconsistent orientations, non-manifold triangles
 * and isolated points are analysed, with the warnings of the other volume filters.
 *
 * @sa vtkDECTopology vtkDECVolumeAlgorithm vtkDECComplex
 */

#ifndef vtkDECVolumeTopology_h
#define vtkDECVolumeTopology_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeAlgorithm.h"

class DECFILTERS_EXPORT vtkDECVolumeTopology : public vtkDECVolumeAlgorithm
{
public:
  static vtkDECVolumeTopology* New();
  vtkTypeMacro(vtkDECVolumeTopology, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Budget of elementary operations for the exact rank computation of the Betti numbers on
   * what is left after the collapses. When it is exceeded, the Betti numbers that need the
   * unfinished rank are reported as -1 with a warning. Default 100000000 (about a second).
   */
  virtual void SetMaximumRankWork(vtkIdType value); // clamped to [0, VTK_ID_MAX] with a warning
  vtkGetMacro(MaximumRankWork, vtkIdType);
  ///@}

protected:
  vtkDECVolumeTopology() = default;
  ~vtkDECVolumeTopology() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;
  // Topology needs no metric and reads no form: zero-volume tetrahedra are counted.
  bool NeedsMetric() override { return false; }
  bool ReadsInputForm() override { return false; }

  vtkIdType MaximumRankWork = 100000000;

private:
  vtkDECVolumeTopology(const vtkDECVolumeTopology&) = delete;
  void operator=(const vtkDECVolumeTopology&) = delete;
};

#endif
