// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECLinearSolver
 * @brief   a symmetric positive definite system, prepared once and solved many times: sparse
 *          Cholesky, or Jacobi-preconditioned conjugate gradients when that is cheaper
 *
 * Private to DEC::Core. Two methods:
 * - Direct: SuiteSparse CHOLMOD (supernodal LL^T with the AMD ordering, through Eigen's
 *   CholmodSupport) when the module was built with it, Eigen's SimplicialLDLT otherwise.
 * - Iterative: conjugate gradients preconditioned by the diagonal, to a relative residual
 *   of IterativeTolerance, started from a guess when the caller has one. Chosen only for
 *   systems whose Jacobi-scaled matrix is strictly diagonally dominant (M + t K with a
 *   small t: a heat step), where Gershgorin's discs bound the condition number and so the
 *   iterations. Should an iteration stall anyway, the solver factors the matrix and
 *   solves directly: an iterative solve never returns an unconverged answer.
 * ChooseMethod() predicts which is faster for a number of solves; MethodName() says which
 * one runs ("DECSolver" in the filters' field data).
 */

#ifndef vtkDECLinearSolver_h
#define vtkDECLinearSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECComplexPrivate.h"

#include <functional>
#include <memory>
#include <mutex>
#include <string>

class DECCORE_EXPORT vtkDECLinearSolver
{
public:
  enum class Method
  {
    Automatic, ///< ChooseMethod() decides
    Direct,
    Iterative
  };
  /// Relative residual |b - A x| / |b| at which conjugate gradients stop.
  static constexpr double IterativeTolerance = 1e-13;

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
    const std::function<bool(double)>& progress = nullptr, int dimension = 2);
  /**
   * The fill-reducing ordering is chosen by `dimension`, the dimension of the complex the
   * system lives on, as measured (CHOLMOD): AMD alone on surfaces (2), CHOLMOD's own choice
   * between AMD and METIS on volumes (3), where a nested dissection halves the fill.
   */

  /**
   * Keep `matrix` (full symmetric storage) for conjugate gradients; false with `error` when
   * a diagonal entry is not positive.
   */
  bool PrepareIterative(const vtkDECComplexPrivate::SparseMatrix& matrix, std::string& error);

  /// Solve A X = B for every column of B (from X = 0 for conjugate gradients).
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const;
  /// The same, conjugate gradients starting from `guess` (ignored by the direct method).
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& guess) const;

  bool IsFactored() const { return this->Ready; }
  Method GetMethod() const { return this->Chosen; }
  /// Conjugate-gradient iterations of the last Solve() (0 for the direct method).
  int GetLastIterations() const { return this->LastIterations; }

  /**
   * The faster method for `solves` solves with `matrix` (Direct or Iterative): iterative
   * when the Jacobi-scaled matrix is strictly diagonally dominant and the predicted
   * iterations of all the solves cost less than one factorization and those solves (see
   * IterativeIsCheaper). `iterations` gets the prediction per solve (0 when not
   * diagonally dominant).
   */
  static Method ChooseMethod(
    const vtkDECComplexPrivate::SparseMatrix& matrix, long long solves, int& iterations);

  /**
   * Conjugate-gradient iterations that reach IterativeTolerance from any start, bounded
   * through Gershgorin's discs of the Jacobi-scaled matrix; 0 when it is not strictly
   * diagonally dominant (no bound: use the direct method).
   */
  static int PredictIterations(const vtkDECComplexPrivate::SparseMatrix& matrix);

  /// The cost model of ChooseMethod for an n x n system (see the .cxx for its constants).
  static bool IterativeIsCheaper(long long n, int iterationsPerSolve, long long solves);

  /// Rows of the prepared system.
  long long GetSize() const { return this->Size; }
  /// PredictIterations() of an iterative solver's matrix (0 for the direct method).
  int GetPredictedIterations() const { return this->PredictedIterations; }

  /// "CHOLMOD" or "Eigen SimplicialLDLT": the direct backend.
  static const char* BackendName();
  /// The method that runs: BackendName(), or "conjugate gradients (Jacobi)".
  const char* MethodName() const;

private:
  Eigen::VectorXd SolveIterative(const Eigen::VectorXd& b, const Eigen::VectorXd& x0) const;

  struct Backend;
  std::unique_ptr<Backend> Impl;
  Method Chosen = Method::Direct;
  bool Ready = false;
  long long Size = 0;
  int PredictedIterations = 0;
  // Conjugate gradients.
  vtkDECComplexPrivate::SparseMatrix Matrix;
  Eigen::VectorXd InverseDiagonal;
  mutable int LastIterations = 0;
  // The direct fallback of a stalled iteration (made at most once, under the lock).
  mutable std::mutex FallbackMutex;
  mutable std::unique_ptr<vtkDECLinearSolver> Fallback;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECLinearSolver.h
