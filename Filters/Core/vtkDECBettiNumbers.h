// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECBettiNumbers
 * @brief   Betti numbers, Euler characteristic, genus and boundary loops of a complex
 *
 * Private to DEC::Core (not wrapped); the topology of vtkDECTopology, usable outside the
 * pipeline. b0 = the connected components; b2 = dim ker boundary2 over Q (the 2-cycles), by
 * peeling, patches and the exact rank of the equations at non-manifold edges (two primes);
 * b1 = b0 + b2 - chi. Volumes: ComputeVolume. Boundary loops and orientability come from the complex
 * (NumberOfBoundaryLoops(), MeshDefects()). See vtkDECTopology.h for the conventions.
 */

#ifndef vtkDECBettiNumbers_h
#define vtkDECBettiNumbers_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECComplexPrivate.h"

#include <vector>

struct DECCORE_EXPORT vtkDECBettiNumbers
{
  vtkIdType B0 = 0;
  vtkIdType B1 = -1; ///< -1 when the rank computation needed more than its budget
  vtkIdType B2 = -1; ///< -1 when the rank computation needed more than its budget
  vtkIdType B3 = 0;  ///< volumes only; -1 when the rank computation needed more than its budget
  /// Volumes: connected components of the boundary surface (the triangles of one tetrahedron).
  vtkIdType BoundaryComponents = 0;
  vtkIdType EulerCharacteristic = 0; ///< V (referenced) - E + F
  vtkIdType Genus = -1;              ///< sum over components; -1 unless an oriented manifold
  vtkIdType BoundaryLoops = 0;
  /// Per connected component (VertexComponents() ids).
  std::vector<vtkIdType> ComponentVertices, ComponentEdges, ComponentTriangles,
    ComponentBoundaryLoops;

  /// The numbers of `core`; the exact rank at non-manifold edges may take maximumRankWork steps.
  static vtkDECBettiNumbers Compute(vtkDECComplexPrivate& core, vtkIdType maximumRankWork);

  /**
   * The numbers of a volume complex (Dimension 3): b0 the components; b1, b2, b3 exactly over
   * Q, from the complex left after every elementary collapse (a free triangle with its
   * tetrahedron, then a free edge with its triangle, then a free vertex with its edge: each
   * keeps the homology, and a ball collapses to a point), whose boundary ranks are computed
   * modulo two primes within maximumRankWork steps. EulerCharacteristic is V - E + F - T.
   */
  static vtkDECBettiNumbers ComputeVolume(vtkDECComplexPrivate& core, vtkIdType maximumRankWork);
};

#endif
// VTK-HeaderTest-Exclude: vtkDECBettiNumbers.h
