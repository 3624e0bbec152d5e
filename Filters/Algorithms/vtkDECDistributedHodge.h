// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDistributedHodge
 * @brief   the Hodge decomposition (vtkDECHodgeSolver) on the pieces of a split mesh
 *
 * Private to DEC::Filters. The steps of vtkDECHodgeSolver::Decompose without the
 * harmonic basis, on the rows of the elements this rank owns, the two systems solved
 * with vtkDECDistributedSolver (CG with BoomerAMG):
 *
 * - *1 positive on every owned edge (relative to the whole mesh's largest), else the
 *   barycentric *1 on every rank;
 * - exact part: d0^T *1 d0 alpha = d0^T *1 omega, the vertex of smallest global id
 *   pinned per component, alpha with barycentric-area-weighted mean zero;
 * - co-exact part: d1 *1^-1 d1^T gamma = d1 omega on the triangles, the triangle of
 *   smallest PETSc row pinned per closed component, gamma with area-weighted mean
 *   zero there; coexact = *1^-1 d1^T gamma, beta = *2^-1 gamma;
 * - harmonic = omega - exact - coexact; its dimension E - (V - components) -
 *   (F - closed components) from counts over the owned elements.
 *
 * With one ghost layer every owned edge sees both its triangles, so the owned rows
 * of both systems and the parts on owned edges are the whole mesh's.
 */
#ifndef vtkDECDistributedHodge_h
#define vtkDECDistributedHodge_h

#include "vtkDECHodgeSolver.h"

#include <string>

class vtkDECDistributedSolver;
class vtkDECPartition;
struct vtkDECComplexPrivate;

namespace vtkDECDistributedHodge
{
/**
 * Collective over the ranks that solve. `omega` is E x components in the piece's edge
 * order (ghost edges carrying their owners' values). Fills `result` as
 * vtkDECHodgeSolver::Decompose does without a basis (parts on every piece edge, valid on
 * the owned ones; counts over the whole mesh; FirstNonPositiveStarEdge -1); false with
 * `error` on every rank.
 */
bool Decompose(vtkDECDistributedSolver& solver, const vtkDECPartition& partition,
  vtkDECComplexPrivate& core, int dualType, const Eigen::MatrixXd& omega,
  vtkDECHodgeSolver::Result& result, std::string& error);
}

#endif
// VTK-HeaderTest-Exclude: vtkDECDistributedHodge.h
