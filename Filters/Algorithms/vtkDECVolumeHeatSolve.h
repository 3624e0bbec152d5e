// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeHeatSolve
 * @brief   heat flow du/dt = alpha Delta u of a point array on a grid of tetrahedra, with a reused sparse Cholesky factor
 *
 * The volume counterpart of vtkDECHeatSolve. Integrates M du/dt = -alpha K u from u(0) = u0
 * (the point array selected with SetInputArrayToProcess(0, ...), any number of components)
 * to t = Time * V^(2/3) (TimeScale VOLUME, the default: V the grid's total volume, so that a
 * Time means the same on a grid of any size; V^(2/3) is a squared length, as the surfaces'
 * area A) or t = Time (TimeScale ABSOLUTE), in NumberOfSteps equal steps dt = t /
 * NumberOfSteps. K = d0^T *1 d0 is the stiffness with the *1 chosen by Formulation (default
 * COTAN, the circumcentric *1: the P1 finite-element stiffness) and M = *0 the lumped mass
 * chosen by Mass (default MASS_BARYCENTRIC, a quarter of each tetrahedron's volume at each
 * corner), so Delta = -M^-1 K has the analyst's sign and u = cos(pi x) in the unit cube with
 * Neumann decays like exp(-pi^2 alpha t). Mass and Formulation are the properties of
 * vtkDECVolumeLaplaceAlgorithm; SetMass refuses Mixed (3, a surface mass) with a warning.
 *
 * Schemes (the codes of vtkDECHeatSolve):
 * - BACKWARD_EULER (default): (M + alpha dt K) u_(n+1) = M u_n; unconditionally stable,
 *   and with non-negative off-diagonal weights a discrete maximum principle.
 * - CRANK_NICOLSON: (M + alpha dt/2 K) u_(n+1) = (M - alpha dt/2 K) u_n; second order in time.
 * - FORWARD_EULER: u_(n+1) = u_n - alpha dt M^-1 K u_n; stable only for alpha dt
 *   lambda_max(M^-1 K) <= 2. lambda_max is estimated by power iteration and a warning says
 *   when the step exceeds the bound and how many steps would be stable (as on surfaces).
 *
 * Boundary conditions: NEUMANN (default, natural: no flux through the boundary; the heat
 * sum_i M_i u_i is conserved by all three schemes, and each step restores it per connected
 * component from its initial value so that rounding cannot drift it) or DIRICHLET (the
 * boundary vertices, the corners of the triangles of one tetrahedron, keep their u0 values).
 * Points used by no tetrahedron keep their u0 values.
 *
 * The steps are DEC::Core's vtkDECHeatSolver, the one of vtkDECHeatSolve, on the volume K and
 * M (vtkDECLaplaceSystem). The implicit steps solve with one sparse Cholesky factorization
 * (vtkDECLinearSolver: CHOLMOD when built with it, Eigen's SimplicialLDLT otherwise) of
 * M + shift K on the free vertices, reused for every step, from the process-wide
 * vtkDECFactorizationCache: shared with every solver of the same system and held by this
 * filter between executions while the grid (the same complex, unchanged), Mass,
 * Formulation, Scheme, BoundaryCondition and alpha dt are the same: a new u0, or Time
 * together with NumberOfSteps at a fixed step, does not refactor.
 * GetNumberOfFactorizations() counts the factorizations this filter had to do. When alpha dt
 * is so large that the mass sinks below the rounding of alpha dt K (alpha dt max(K_vv / M_v)
 * > 1e10) a Neumann run takes the surfaces' long-time path (a fixed-point iteration on K
 * with one vertex pinned per component, well conditioned at any step); a Dirichlet run
 * solves M + shift K directly at any step. (The surfaces' conjugate gradients,
 * intrinsic Delaunay and animation time steps have no volume counterpart here: every
 * implicit step is a direct solve.)
 *
 * Output: a shallow copy of the input with the point array OutputArrayName (default
 * "Heat", a primal 0-form) and the field data "HeatTime" (the t reached, in the grid's
 * units), "DECSolver" (the backend, or "none (explicit)"), "DECEdges" and "DECTriangles".
 *
 * Errors: an initial condition that is not a point array; a non-positive
 * DiffusionCoefficient or a non-finite Time; a vertex with a non-positive mass (Mass
 * Circumcentric on a poorly shaped grid: use Barycentric); a system that is not positive
 * definite; a long-time iteration that does not converge; a solution that is not finite
 * (forward Euler beyond its bound).
 *
 * @sa vtkDECHeatSolve vtkDECVolumePoissonSolve vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumeHeatSolve_h
#define vtkDECVolumeHeatSolve_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeLaplaceAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeHeatSolve : public vtkDECVolumeLaplaceAlgorithm
{
public:
  static vtkDECVolumeHeatSolve* New();
  vtkTypeMacro(vtkDECVolumeHeatSolve, vtkDECVolumeLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Scheme codes, those of vtkDECHeatSolve.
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
  /// How Time is measured (see TimeScale); 1 is the surfaces' SurfaceArea code.
  enum TimeScales
  {
    TIME_ABSOLUTE = 0,
    TIME_VOLUME = 1
  };

  ///@{
  /// Final time, in the units TimeScale says. Default 0.01. Time 0 returns u0.
  virtual void SetTime(double value); // clamped to [0.0, VTK_DOUBLE_MAX] with a warning
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * TIME_VOLUME (default): the flow runs to t = Time * V^(2/3), V the total volume of the
   * grid (the unsigned volumes of its tetrahedra), so a Time gives the same picture on a grid
   * of any size (the diffusion length sqrt(6 alpha t) is about 0.24 V^(1/3) at the default
   * Time 0.01). TIME_ABSOLUTE: t = Time, in the grid's units (length^2 / alpha). The field
   * data "HeatTime" holds the t reached.
   */
  virtual void SetTimeScale(int value); // clamped to [TIME_ABSOLUTE, TIME_VOLUME] with a warning
  vtkGetMacro(TimeScale, int);
  void SetTimeScaleToAbsolute() { this->SetTimeScale(TIME_ABSOLUTE); }
  void SetTimeScaleToVolume() { this->SetTimeScale(TIME_VOLUME); }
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
  /// Name of the output point array. Default "Heat".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Keep the sparse factorization between updates, so that a new initial condition or
   * number of steps at the same step is solved without refactoring. Default on. Off: this
   * filter lets go of it when the update ends (it is freed unless another solver of the same
   * system still holds it).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

protected:
  vtkDECVolumeHeatSolve();
  ~vtkDECVolumeHeatSolve() override;

  int Execute(vtkDECVolumeExecution& execution) override;

  double Time = 0.01;
  int TimeScale = TIME_VOLUME;
  int NumberOfSteps = 10;
  double DiffusionCoefficient = 1.0;
  int Scheme = BACKWARD_EULER;
  int BoundaryCondition = NEUMANN;
  std::string OutputArrayName = "Heat";
  bool KeepFactorizations = true;
  int NumberOfFactorizations = 0;

private:
  vtkDECVolumeHeatSolve(const vtkDECVolumeHeatSolve&) = delete;
  void operator=(const vtkDECVolumeHeatSolve&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
