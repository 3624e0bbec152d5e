// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECHeatSolve
 * @brief   heat flow du/dt = alpha Delta u of a point array, with a reused sparse Cholesky factor
 *
 * Integrates M du/dt = -alpha K u from u(0) = u0 (the selected point array,
 * any number of components) to t = Time * A (TimeScale SurfaceArea, the
 * default: A the mesh's total area, so that a Time means the same on a model
 * of any size) or t = Time (TimeScale Absolute) in NumberOfSteps equal steps
 * dt = t / NumberOfSteps. K = d0^T *1 d0 is the stiffness built with the *1
 * chosen by Formulation (default Cotan, the circumcentric *1; BarycentricDEC as
 * in vtkDECLaplacian) and M the lumped mass chosen by Mass (default Mixed,
 * always positive; see vtkDECLaplaceAlgorithm), so Delta = -M^-1 K has the analyst's sign and u = z on the
 * unit sphere decays like exp(-2 alpha t) z.
 *
 * Schemes:
 * - BackwardEuler (default): (M + alpha dt K) u_(n+1) = M u_n; unconditionally stable.
 * - CrankNicolson: (M + alpha dt/2 K) u_(n+1) = (M - alpha dt/2 K) u_n; second order in time.
 * - ForwardEuler: u_(n+1) = u_n - alpha dt M^-1 K u_n; stable only for
 *   alpha dt lambda_max(M^-1 K) <= 2. lambda_max is estimated by power
 *   iteration and a warning says when the step exceeds the bound.
 *
 * Boundary conditions: Neumann (default, natural: no flux through the
 * boundary; sum_i M_ii u_i is conserved by all three schemes) or Dirichlet
 * (boundary vertices keep their u0 values). On a closed mesh Dirichlet has no
 * boundary to hold and acts like Neumann (with a warning).
 *
 * Conservation at any time. On every component that holds no vertex, each
 * step restores sum_i M_ii u_i from its initial value (a no-op in exact
 * arithmetic) so rounding cannot drift it. When alpha dt is so large that the
 * mass sinks below the rounding of alpha dt K in M + alpha dt K (shift times
 * max_i K_ii / M_ii above 1e10, e.g. Time 1e7 on a unit sphere of 2,562
 * vertices), that matrix is singular along the constants to working precision
 * and a direct solve would lose the mean (it used to: 0.13 % at Time 1e10,
 * zeros from 1e16). A Neumann run then takes a long-time path, exact for any
 * alpha dt: u = mean + w, w mass-orthogonal to the constants, and one step is
 * w' = eps y (backward Euler) or w' = 2 eps y - w (Crank-Nicolson), eps = 1 /
 * shift, with (K + eps M) y = M w solved by a fixed-point iteration on the
 * Neumann solve with one vertex pinned per component (its own factorization of
 * K, kept like the other). The long-time limit is the mass-weighted mean on
 * each component, to rounding. A Dirichlet run whose mesh also has closed
 * components warns in that regime with the size of the rounding there; where
 * vertices are held, M + alpha dt K stays well conditioned at any time (its
 * limit is the harmonic extension of the held values).
 *
 * The implicit steps solve with one sparse Cholesky factorization (CHOLMOD when built
 * with it, Eigen's SimplicialLDLT otherwise) reused for every step, or, for short steps,
 * with conjugate gradients and no factorization at all (see LinearSolver); field data
 * string "DECSolver" says which ran, and "DECSolverIterations" the conjugate-gradient
 * iterations summed over the steps (0 for a factorization). The factor is kept between executions and
 * reused as long as the system matrix is the same: same mesh (complex), Mass,
 * Formulation, Scheme, BoundaryCondition and alpha * dt. Changing u0, the output name,
 * or Time together with NumberOfSteps at a fixed step does not refactor. The
 * factor is shared with every other filter solving the same system at the same
 * time (vtkDECFactorizationCache). GetNumberOfFactorizations() counts the
 * factorizations this filter had to do over its life.
 *
 * Animation (ReportTimeSteps on): the filter advertises the times
 * t_k = k dt, k = 0..NumberOfSteps, to the pipeline, so ParaView's animation
 * controls scrub through the flow. A request for time t outputs the state after
 * round(t / dt) steps (clamped to [0, NumberOfSteps]) and marks the output with
 * that time. The step dt, hence the factorization, does not depend on the
 * requested time; moving forward continues from the last computed state instead
 * of starting again from u0. Off by default, so that a static mesh is solved to
 * Time whatever the animation time is.
 *
 * IntrinsicDelaunay (default off): K and M of the intrinsic Delaunay
 * triangulation (see vtkDECLaplacian), so that heat stays non-negative on
 * meshes with obtuse triangles; the field data then holds
 * "IntrinsicDelaunayFlips". It is part of the factorization's key.
 * With the plain cotan operator, a mesh with negative cotan weights gets
 * one warning with their count and the remedy (turn on IntrinsicDelaunay).
 *
 * Output: point array (default "Heat"), a primal 0-form; points used by no
 * triangle keep their u0 value.
 *
 * On a mesh split over ranks (pvbatch, pvserver) in a build with PETSc, the steps run on
 * the pieces: the implicit ones with conjugate gradients (Jacobi below JacobiRatio,
 * BoomerAMG above), relative residual 1e-12; "DECSolver" names the method and ranks, and
 * "DECSolverResidual", "DECSolverTolerance" join "DECSolverIterations". Animation restarts
 * from u0 there, and "IntrinsicDelaunayFlips" is not written (docs/parallel.md).
 *
 * @sa vtkDECLaplacian vtkDECComplex
 */

#ifndef vtkDECHeatSolve_h
#define vtkDECHeatSolve_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECLaplaceAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECHeatSolve : public vtkDECLaplaceAlgorithm
{
public:
  static vtkDECHeatSolve* New();
  vtkTypeMacro(vtkDECHeatSolve, vtkDECLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SchemeTypes
  {
    BACKWARD_EULER = 0,
    FORWARD_EULER = 1,
    CRANK_NICOLSON = 2
  };
  enum BoundaryConditionTypes
  {
    NEUMANN = vtkDECOptions::Neumann,
    DIRICHLET = vtkDECOptions::Dirichlet
  };
  enum LinearSolverTypes
  {
    LINEAR_SOLVER_AUTOMATIC = vtkDECOptions::AutomaticSolver,
    LINEAR_SOLVER_DIRECT = vtkDECOptions::DirectSolver,
    LINEAR_SOLVER_ITERATIVE = vtkDECOptions::IterativeSolver
  };

  /// How Time is measured (see TimeScale).
  enum TimeScales
  {
    TIME_ABSOLUTE = 0,
    TIME_SURFACE_AREA = 1
  };

  ///@{
  /// Final time, in the units TimeScale says. Default 0.01. Time 0 returns u0.
  virtual void SetTime(double value); // clamped to [0.0, VTK_DOUBLE_MAX] with a warning
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * TIME_SURFACE_AREA (default): the flow runs to t = Time * A, A the total
   * area of the mesh, so a Time gives the same picture on a model of any
   * size (the diffusion length sqrt(4 alpha t) is 0.2 sqrt(A) at the default
   * Time 0.01). TIME_ABSOLUTE: t = Time, in the mesh's units (length^2 /
   * alpha). The field data "HeatTime" holds the t reached.
   */
  virtual void SetTimeScale(int value); // clamped to [TIME_ABSOLUTE, TIME_SURFACE_AREA] with a warning
  vtkGetMacro(TimeScale, int);
  void SetTimeScaleToAbsolute() { this->SetTimeScale(TIME_ABSOLUTE); }
  void SetTimeScaleToSurfaceArea() { this->SetTimeScale(TIME_SURFACE_AREA); }
  ///@}

  ///@{
  /// Number of equal time steps. Default 10.
  virtual void SetNumberOfSteps(int value); // clamped to [1, VTK_INT_MAX] with a warning
  vtkGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /// Diffusion coefficient alpha (> 0). Default 1.
  virtual void SetDiffusionCoefficient(double value); // clamped to [0.0, VTK_DOUBLE_MAX] with a warning
  vtkGetMacro(DiffusionCoefficient, double);
  ///@}

  ///@{
  /// Time integration scheme. Default BACKWARD_EULER.
  virtual void SetScheme(int value); // clamped to [BACKWARD_EULER, CRANK_NICOLSON] with a warning
  vtkGetMacro(Scheme, int);
  void SetSchemeToBackwardEuler() { this->SetScheme(BACKWARD_EULER); }
  void SetSchemeToForwardEuler() { this->SetScheme(FORWARD_EULER); }
  void SetSchemeToCrankNicolson() { this->SetScheme(CRANK_NICOLSON); }
  ///@}

  ///@{
  /// Boundary condition. Default NEUMANN.
  virtual void SetBoundaryCondition(int value); // clamped to [NEUMANN, DIRICHLET] with a warning
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToNeumann() { this->SetBoundaryCondition(NEUMANN); }
  void SetBoundaryConditionToDirichlet() { this->SetBoundaryCondition(DIRICHLET); }
  ///@}

  ///@{
  /**
   * How the implicit steps solve M' u' = b. LINEAR_SOLVER_AUTOMATIC (default): conjugate
   * gradients preconditioned by the diagonal when M' is diagonally dominant after Jacobi
   * scaling (a short step: c dt small against the squared edge lengths) and the predicted
   * iterations of all NumberOfSteps steps cost less than one factorization; the sparse
   * Cholesky factorization otherwise. LINEAR_SOLVER_DIRECT: always factor (best for many
   * executions with the same matrix: the factor is kept). LINEAR_SOLVER_ITERATIVE: conjugate
   * gradients whenever M' allows them (diagonally dominant), the factorization otherwise.
   * Conjugate gradients stop at a relative residual of 1e-13 and hand over to the
   * factorization if they ever stall. Field data "DECSolver" names the one that ran.
   */
  virtual void SetLinearSolver(int value); // clamped to [LINEAR_SOLVER_AUTOMATIC, LINEAR_SOLVER_ITERATIVE] with a warning
  vtkGetMacro(LinearSolver, int);
  void SetLinearSolverToAutomatic() { this->SetLinearSolver(LINEAR_SOLVER_AUTOMATIC); }
  void SetLinearSolverToDirect() { this->SetLinearSolver(LINEAR_SOLVER_DIRECT); }
  void SetLinearSolverToIterative() { this->SetLinearSolver(LINEAR_SOLVER_ITERATIVE); }
  ///@}

  ///@{
  /// Cotan weights of the intrinsic Delaunay triangulation (edge flips). Default off.
  vtkSetMacro(IntrinsicDelaunay, bool);
  vtkGetMacro(IntrinsicDelaunay, bool);
  vtkBooleanMacro(IntrinsicDelaunay, bool);
  ///@}

  ///@{
  /// Name of the output point array. Default "Heat".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  ///@{
  /// Advertise the step times to the pipeline and honour time requests. Default off.
  vtkSetMacro(ReportTimeSteps, bool);
  vtkGetMacro(ReportTimeSteps, bool);
  vtkBooleanMacro(ReportTimeSteps, bool);
  ///@}

  ///@{
  /**
   * Keep the sparse factorizations (and the solver's other per-mesh data)
   * between updates, so that a new initial condition or number of steps is solved without refactoring.
   * Default on. Off: they are released when the update ends (the memory
   * goes back at once; the next update factors again).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

  /// The sparse Cholesky backend: "CHOLMOD" or "Eigen SimplicialLDLT". An iterative run
  /// writes "conjugate gradients (Jacobi)" to "DECSolver" instead.
  static const char* GetSolverName();

protected:
  /// A global solve: on a split mesh, solved on the pieces with PETSc (or gathered to one
  /// rank in a build without it; see vtkDECAlgorithm and docs/parallel.md).
  bool SolvesGlobally() override { return true; }
  bool SolvesDistributed() override { return true; }
  /// The flips of the intrinsic Delaunay triangulation reach further than one ring: three
  /// ghost layers keep the owned rows of K the whole mesh's (docs/parallel.md).
  int GhostLevels() override { return this->IntrinsicDelaunay ? 3 : 1; }
  /// The steps on the pieces of a split mesh (vtkDECDistributedSolver).
  int ExecuteDistributed(vtkDECExecution& execution);
  /// A distributed implicit step whose alpha dt max(K_vv / M_v) is below this runs CG with
  /// Jacobi, above it CG with BoomerAMG: at 318k triangles on 2 ranks Jacobi is as fast at a
  /// ratio of about 0.6 and 2-2.5x slower from 6 on (bench/README.md).
  static constexpr double JacobiRatio = 1.0;
  vtkDECHeatSolve();
  ~vtkDECHeatSolve() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkDECExecution& execution) override;
  void ExecutionFinished() override;

  double Time = 0.01;
  int TimeScale = TIME_SURFACE_AREA;
  int NumberOfSteps = 10;
  double DiffusionCoefficient = 1.0;
  int Scheme = BACKWARD_EULER;
  int BoundaryCondition = NEUMANN;
  int LinearSolver = LINEAR_SOLVER_AUTOMATIC;
  bool IntrinsicDelaunay = false;
  std::string OutputArrayName = "Heat";
  bool ReportTimeSteps = false;
  int NumberOfFactorizations = 0;
  bool KeepFactorizations = true;

private:
  vtkDECHeatSolve(const vtkDECHeatSolve&) = delete;
  void operator=(const vtkDECHeatSolve&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
