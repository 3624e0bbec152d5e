// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECBettiNumbers
 * @brief   Betti numbers, Euler characteristic, genus and boundary loops of a complex
 *
 * Private to DEC::Core (not wrapped); the topology of vtkDECTopology, usable outside the
 * pipeline. b0 = the connected components; b2 = dim ker boundary2 over Q (the 2-cycles), by
 * peeling, patches and the exact rank of the equations at non-manifold edges (two primes);
 * b1 = b0 + b2 - chi. Boundary loops and orientability come from the complex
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
  vtkIdType EulerCharacteristic = 0; ///< V (referenced) - E + F
  vtkIdType Genus = -1;              ///< sum over components; -1 unless an oriented manifold
  vtkIdType BoundaryLoops = 0;
  /// Per connected component (VertexComponents() ids).
  std::vector<vtkIdType> ComponentVertices, ComponentEdges, ComponentTriangles,
    ComponentBoundaryLoops;

  /// The numbers of `core`; the exact rank at non-manifold edges may take maximumRankWork steps.
  static vtkDECBettiNumbers Compute(vtkDECComplexPrivate& core, vtkIdType maximumRankWork);
};

#endif
// VTK-HeaderTest-Exclude: vtkDECBettiNumbers.h
