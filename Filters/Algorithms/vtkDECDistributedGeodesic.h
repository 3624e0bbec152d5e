// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDistributedGeodesic
 * @brief   the heat method (vtkDECGeodesicSolver) on the pieces of a split mesh
 *
 * Private to DEC::Filters. The same steps as vtkDECGeodesicSolver, on the rows
 * of the vertices this rank owns, with the linear solves distributed
 * (vtkDECDistributedSolver) and every decision that is global in the serial
 * solver (the peak heat of each rescaled solve, how many vertices are left,
 * the scale of the next one, the sources per component, the shift to 0 at a
 * source) reduced over the ranks, so that each rank takes it as the serial
 * run does:
 *
 * - heat (M + t K) u = u0 (Neumann, Dirichlet or both averaged), in rescaled
 *   solves that cannot underflow; t = TimeFactor h^2 with h the whole mesh's
 *   mean edge length;
 * - X = -grad u / |grad u| on every triangle of the piece's triangulation
 *   (intrinsic Delaunay by default), its divergence at the owned vertices;
 * - Poisson K phi = -div X with the vertex of smallest global id pinned per
 *   component and phi shifted to 0 at its source, or phi = 0 held at every
 *   source when a component has several.
 *
 * The piece's triangulation is the whole mesh's around the owned vertices when
 * the ghost layers reach past its flips (vtkDECGeodesicDistance asks for 3).
 */
#ifndef vtkDECDistributedGeodesic_h
#define vtkDECDistributedGeodesic_h

#include "vtkDECGeodesicSolver.h"

#include <string>
#include <vector>

class vtkDECDistributedSolver;
class vtkDECPartition;
struct vtkDECComplexPrivate;

namespace vtkDECDistributedGeodesic
{
/**
 * Collective over the ranks that solve. `isSource` marks the sources among the
 * piece's vertices (ghost copies of a source too). Fills `result` as
 * vtkDECGeodesicSolver::Compute does (Distance on every piece vertex, counts
 * over the whole mesh; Factorizations 0, Flips of this piece); false with
 * `error` on every rank.
 */
bool Compute(vtkDECDistributedSolver& solver, const vtkDECPartition& partition,
  vtkDECComplexPrivate& core, double meanEdgeLength, const vtkDECGeodesicSolver::Options& options,
  const std::vector<unsigned char>& isSource, vtkDECGeodesicSolver::Result& result,
  std::string& method, std::string& error);
}

#endif
// VTK-HeaderTest-Exclude: vtkDECDistributedGeodesic.h
