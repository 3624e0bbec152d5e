// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECHodgeSolver
 * @brief   Hodge decomposition of primal 1-forms, omega = d alpha + *^-1 d^T * beta + h,
 *          factored once and solved for many forms
 *
 * Private to DEC::Core (not wrapped, Eigen); the solver of vtkDECHodgeDecomposition, usable
 * outside the pipeline. Exact part from d0^T *1 d0 alpha = d0^T *1 omega (one vertex pinned
 * per component, area-weighted mean-zero gauge), co-exact part from d1 *1^-1 d1^T gamma =
 * d1 omega (one triangle pinned per closed component), harmonic part the rest; with
 * ComputeBasis a tree-cotree basis of the harmonic space, its exact parts removed. A
 * non-positive circumcentric *1 falls back to the barycentric one (reported in Result). The
 * factors come from vtkDECFactorizationCache (kinds Stiffness and CoexactHodge) and are held
 * by this object. The mesh must be a consistently oriented manifold (the caller checks).
 * See vtkDECHodgeDecomposition.h for the conventions.
 */

#ifndef vtkDECHodgeSolver_h
#define vtkDECHodgeSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkType.h"

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDECComplex;
class vtkDECLinearSolver;

class DECCORE_EXPORT vtkDECHodgeSolver
{
public:
  struct Result
  {
    Eigen::MatrixXd Exact, Coexact, Harmonic; ///< E x components
    Eigen::MatrixXd ExactPotential;           ///< alpha, V x components
    Eigen::MatrixXd CoexactPotential;         ///< beta = *2^-1 gamma, F x components
    std::vector<Eigen::VectorXd> Basis;       ///< harmonic basis (with ComputeBasis)
    vtkIdType HarmonicSize = 0;               ///< dimension of the harmonic space
    int DualType = 0;                         ///< the *1 used (vtkDECComplex::DualTypes)
    Eigen::VectorXd Star1;                    ///< that *1
    vtkIdType NonPositiveStarEdges = 0; ///< of the requested circumcentric *1 (fell back)
    vtkIdType FirstNonPositiveStarEdge = -1;
    int Factorizations = 0; ///< factorizations this call had to do
    bool Aborted = false;   ///< `progress` asked to stop
  };

  /**
   * Decompose `omega` (E x components) with the *1 of `dualType`. `progress` gets the
   * fraction done and returns false to stop. False with `error`.
   */
  bool Decompose(vtkDECComplex* complex, int dualType, bool computeBasis,
    const Eigen::MatrixXd& omega, const std::function<bool(double)>& progress, Result& result,
    std::string& error);

private:
  std::shared_ptr<const vtkDECLinearSolver> Exact;   // d0^T *1 d0 on the unpinned vertices
  std::shared_ptr<const vtkDECLinearSolver> Coexact; // d1 *1^-1 d1^T on the unpinned triangles
};

#endif
// VTK-HeaderTest-Exclude: vtkDECHodgeSolver.h
