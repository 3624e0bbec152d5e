// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECLinearSolver
 * @brief   sparse Cholesky factorization, factored once and solved many times
 *
 * Private to DEC::Filters. Uses SuiteSparse CHOLMOD (supernodal LL^T, through
 * Eigen's CholmodSupport) when the module was built with it, Eigen's
 * SimplicialLDLT otherwise. BackendName() says which one runs.
 */

#ifndef vtkDECLinearSolver_h
#define vtkDECLinearSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECComplexPrivate.h"

#include <functional>
#include <memory>
#include <string>

class DECCORE_EXPORT vtkDECLinearSolver
{
public:
  vtkDECLinearSolver();
  ~vtkDECLinearSolver();

  /**
   * Factor a symmetric positive definite matrix; false with `error` otherwise.
   * In two steps, the fill-reducing ordering with the symbolic analysis, then
   * the numeric factorization: `progress` (optional) hears 0.4 between them and
   * 1 at the end; when it returns false (the user aborted) the numeric step is
   * skipped and Factorize returns false with an empty `error`. Neither step can
   * be interrupted inside the library.
   */
  bool Factorize(const vtkDECComplexPrivate::SparseMatrix& matrix, std::string& error,
    const std::function<bool(double)>& progress = nullptr);

  /// Solve A X = B for every column of B with the last factorization.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const;

  bool IsFactored() const { return this->Factored; }

  /// "CHOLMOD" or "Eigen SimplicialLDLT".
  static const char* BackendName();

private:
  struct Backend;
  std::unique_ptr<Backend> Impl;
  bool Factored = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECLinearSolver.h
