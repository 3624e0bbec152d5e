// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPoissonSolver
 * @brief   Delta u = f on the vertices with held values, factored once and solved many times
 *
 * Private to DEC::Core (not wrapped, Eigen); the solver of vtkDECPoissonSolve and
 * vtkDECVolumePoissonSolve (a volume complex: the volume K and M of vtkDECLaplaceSystem),
 * usable outside the pipeline. With Delta = -M^-1 K, Solve() finds u with K u = -M f on the unknowns and
 * u = the given values on the held vertices. Every connected component with no held vertex
 * (a closed surface, or Neumann) is "floating": f loses its mass-weighted mean there (the
 * compatibility correction, since the integral of K u is 0), its smallest vertex is pinned,
 * and u gets mass-weighted mean zero (the gauge; weights m_v / total, so the mean is right
 * at any scale). The factor of K on the unknowns comes from vtkDECFactorizationCache and is
 * held by this object, so new f or new held values reuse it.
 */

#ifndef vtkDECPoissonSolver_h
#define vtkDECPoissonSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECLaplaceSystem.h"
#include "vtkWeakPointer.h" // For SystemComplex

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkDECComplex;
class vtkDECLinearSolver;

class DECCORE_EXPORT vtkDECPoissonSolver
{
public:
  /// What Solve() found.
  struct Result
  {
    Eigen::MatrixXd Solution;   ///< V x components
    Eigen::MatrixXd Correction; ///< per floating component: the mean removed from f
    /// (value, column) of each floating component whose f had a mean beyond rounding
    std::vector<std::pair<double, Eigen::Index>> NonZeroMeans;
    vtkIdType NumberOfHeld = 0;
    int NumberOfUnknowns = 0;
    bool Factored = false; ///< this call had to factor
    bool Aborted = false;  ///< `progress` returned false: no solution
  };

  /// K and M for `complex`; false with `error` (refused options, a non-positive mass).
  bool SetSystem(vtkDECComplex* complex, const vtkDECLaplaceOptions& options, std::string& error);

  /**
   * Solve for `f` (V x components) with the vertices where `held` is non-zero (V values)
   * held at the rows of `heldValues` (V x components; may be empty: held at 0). False
   * with `error` when K cannot be factored on the unknowns. `progress` (optional) hears the
   * factorization's stages; when it returns false, Solve returns true with
   * result.Aborted and no solution.
   */
  bool Solve(const std::vector<unsigned char>& held, const Eigen::MatrixXd& f,
    const Eigen::MatrixXd& heldValues, Result& result, std::string& error,
    const std::function<bool(double)>& progress = nullptr);

  const vtkDECLaplaceSystem& GetSystem() const { return this->System; }

private:
  vtkDECComplex* Complex = nullptr;
  vtkDECLaplaceOptions Options;
  vtkDECLaplaceSystem System;
  // K and M are kept while the complex (same object, unchanged) and the options are.
  vtkWeakPointer<vtkDECComplex> SystemComplex;
  vtkMTimeType SystemTime = 0;
  bool HasSystem = false;
  std::shared_ptr<const vtkDECLinearSolver> Factor;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECPoissonSolver.h
