// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECHeatSolver
 * @brief   heat flow du/dt = alpha Delta u on the vertices, factored once and stepped many times
 *
 * Private to DEC::Core (not wrapped, Eigen); the solver of vtkDECHeatSolve and
 * vtkDECVolumeHeatSolve (a volume complex: the volume K and M of vtkDECLaplaceSystem),
 * usable outside the pipeline. Setup() builds K and M (vtkDECLaplaceSystem) and the unknowns (referenced
 * vertices, minus the boundary for Dirichlet); Advance() takes steps of dt:
 * - backward Euler (M + alpha dt K) u' = M u, Crank-Nicolson (M + alpha dt/2 K) u' =
 *   (M - alpha dt/2 K) u, forward Euler u' = u - alpha dt M^-1 K u; held (Dirichlet)
 *   vertices keep their values;
 * - the heat sum M u over each component that holds no vertex is conserved: rounding lost
 *   is put back after each step;
 * - when alpha dt max(K_vv / M_v) > LongTimeRatio and every component is Neumann, the
 *   long-time path (a fixed-point iteration on the pinned K, see vtkDECHeatSolve.h).
 * The factors come from vtkDECFactorizationCache (shared with every solver of the same
 * system) and are held by this object between calls.
 *
 * Nothing here warns: Diagnostics says what a filter may tell its user.
 */

#ifndef vtkDECHeatSolver_h
#define vtkDECHeatSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDECComplex;

class DECCORE_EXPORT vtkDECHeatSolver
{
public:
  enum class SchemeType
  {
    BackwardEuler,
    ForwardEuler,
    CrankNicolson
  };
  enum class BoundaryType
  {
    Neumann,
    Dirichlet ///< the boundary vertices keep their values
  };
  struct Options
  {
    vtkDECLaplaceOptions Laplace;
    SchemeType Scheme = SchemeType::BackwardEuler;
    BoundaryType Boundary = BoundaryType::Neumann;
    double DiffusionCoefficient = 1.0; ///< alpha
    double TimeStep = 0.001;           ///< dt
    /// How the implicit steps solve (Automatic: conjugate gradients when they are cheaper
    /// than a factorization for this many steps, see vtkDECLinearSolver::ChooseMethod)
    vtkDECLinearSolver::Method Solver = vtkDECLinearSolver::Method::Automatic;
  };
  /// shift max(K_vv / M_v) above which the long-time path is taken.
  static constexpr double LongTimeRatio = 1e10;

  /// What Setup() and Advance() found that a user may want to hear about.
  struct Diagnostics
  {
    bool DirichletOnClosedMesh = false; ///< solved as Neumann
    double LargestEigenvalue = 0.0; ///< forward Euler: estimate of lambda_max(M^-1 K)
    bool Unstable = false;          ///< forward Euler: alpha dt lambda_max > 2
    double Shift = 0.0;             ///< alpha dt (alpha dt / 2 for Crank-Nicolson)
    double Ratio = 0.0;             ///< Shift max(K_vv / M_v) over the free vertices
    bool ImpreciseDirichlet = false; ///< Ratio > LongTimeRatio with held and conserved parts
    int Factorizations = 0;          ///< factorizations this call had to do
    bool Implicit = false;           ///< a factor was used (solver name applies)
    std::string SolverName;          ///< the linear solver of the implicit steps
    long long Iterations = 0;        ///< conjugate-gradient iterations, summed over the steps
  };

  /**
   * K, M and the unknowns for `complex`; false with `error` (a non-positive mass on a free
   * vertex, or options the Laplace system refuses).
   */
  bool Setup(vtkDECComplex* complex, const Options& options, std::string& error);

  /**
   * Advance `u` (V rows) from step `firstStep` to step `steps`; `u0` is the state at step 0
   * (its heat sums are the conserved ones). `progress` gets the fraction done and returns
   * false to stop (then Advance returns true with `aborted`). False with `error`.
   */
  bool Advance(Eigen::MatrixXd& u, const Eigen::MatrixXd& u0, int firstStep, int steps,
    const std::function<bool(double)>& progress, bool& aborted, std::string& error);

  const vtkDECLaplaceSystem& GetSystem() const { return this->System; }
  const Diagnostics& GetDiagnostics() const { return this->Report; }
  int GetNumberOfUnknowns() const { return this->NumberOfFree; }

private:
  bool AdvanceExplicit(Eigen::MatrixXd& u, int firstStep, int steps,
    const std::function<bool(double)>& progress, bool& aborted);
  bool AdvanceLongTime(Eigen::MatrixXd& u, int firstStep, int steps,
    const std::function<bool(double)>& progress, bool& aborted, std::string& error);
  bool AdvanceImplicit(Eigen::MatrixXd& u, int firstStep, int steps,
    const std::function<bool(double)>& progress, bool& aborted, std::string& error);

  struct ConservedMass;
  vtkDECComplex* Complex = nullptr;
  Options Settings;
  vtkDECLaplaceSystem System;
  std::vector<unsigned char> Free;
  std::vector<int> FreeIndex;
  int NumberOfFree = 0;
  std::shared_ptr<const ConservedMass> Conserved;
  Eigen::MatrixXd Total; // per conserved component and column: sum M u0
  std::shared_ptr<const vtkDECLinearSolver> StepFactor;   // M + shift K on the free vertices
  std::shared_ptr<const vtkDECLinearSolver> PinnedFactor; // K, one vertex pinned per component
  Diagnostics Report;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECHeatSolver.h
