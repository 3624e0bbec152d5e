// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPoissonSolve
 * @brief   solve the Poisson equation Delta u = f on a triangle mesh, with a cached sparse Cholesky factor
 *
 * The source f is the point array selected with SetInputArrayToProcess(0, ...)
 * (any number of components, each solved on its own). With the analyst's sign
 * Delta = -M^-1 K (K = d0^T *1 d0 the cotan stiffness, M the lumped mass chosen
 * by Mass; see vtkDECLaplacian), the filter solves the weak form
 *
 *   K u = -M f  on the free vertices,
 *
 * so u = z on the unit sphere is the solution for f = -2 z, and u = 1 - r^2 / 4 on
 * the unit disk with u = 3/4 on the boundary the one for f = -1.
 *
 * Boundary conditions (BoundaryCondition):
 * - DIRICHLET (default): the values of u are held on a set of fixed points and
 *   the equation holds at the others. The fixed set is, by default, the
 *   boundary vertices. A point selection replaces it: the union of the point
 *   ids given with SetDirichletPointIds(), of the points where the point
 *   array selected with SetInputArrayToProcess(2, ...) is non-zero (a mask;
 *   Extract Selection with Preserve Topology on gives such a mask, the point
 *   array "vtkInsidedness") and of the points that the vtkSelection on input
 *   port 1 selects (SetSelectionConnection; in ParaView the active selection,
 *   copied when the filter is created or with Copy Active Selection; any kind
 *   ParaView makes, evaluated as Extract Selection does, with its expression
 *   and inverse flag; a selection of cells holds the points of those cells; its
 *   ids are the input's, mapped through vtkOriginalPointIds when the input's
 *   surface was extracted).
 *   Boundary vertices outside a given selection get the natural (zero-flux
 *   Neumann) condition. The held values
 *   are those of the point array selected with SetInputArrayToProcess(1, ...)
 *   (same number of components as f; its values at the other points are not
 *   used), or 0 when no such array is selected (an empty name or "None").
 * - NEUMANN: no point is held; zero normal flux du/dn = 0 on the boundary (the
 *   natural condition of the weak form). A selection is ignored (with a warning).
 *
 * Compatibility and gauge. On every connected component without a fixed point
 * (a closed surface, or Neumann) K is singular (its kernel: the constants) and
 * K u = -M f has a solution only when the M-weighted mean of f is zero
 * (integral of f = 0, the discrete divergence theorem). The filter projects f
 * on that condition, f <- f - c with c = (sum_i M_i f_i) / (sum_i M_i) per
 * component, reports c in the field array "CompatibilityCorrection" (one tuple
 * per such component, in the order of their smallest vertex id; 0 tuples when
 * every component holds a fixed point) and warns when |c| exceeds 1e-8 max |f|.
 * The solution is then defined up to a constant per such component, fixed by
 * the gauge "M-weighted mean of u is zero" (sum_i M_i u_i = 0). The solve is
 * exact, with no regularization: one vertex per such component is pinned to 0
 * (the reduced matrix is positive definite, and the pinned equation holds
 * too because the corrected right-hand side sums to zero), then the M-weighted
 * mean is subtracted.
 *
 * Factorization. One sparse Cholesky factorization (CHOLMOD when built with
 * it, Eigen's SimplicialLDLT otherwise; field data string "DECSolver" says
 * which) of K restricted to the free vertices. It is kept between executions
 * and reused while the mesh (complex and its MTime), Formulation,
 * IntrinsicDelaunay and the set of unknowns (from BoundaryCondition and the
 * fixed set) are unchanged: new sources f, new held values or a new Mass (M
 * enters the right-hand side only) cost two triangular solves. The factor is
 * shared with every other filter solving the same system at the same time
 * (vtkDECFactorizationCache). GetNumberOfFactorizations() counts the
 * factorizations this filter had to do over its life.
 *
 * IntrinsicDelaunay (default off): build K from the cotan weights of the
 * intrinsic Delaunay triangulation of the mesh (Bobenko and Springborn 2007;
 * Fisher et al. 2007), whose weights are non-negative, so the discrete maximum
 * principle holds on meshes with obtuse triangles. The number of intrinsic
 * edge flips is reported in the field array "IntrinsicDelaunayFlips".
 * With the plain cotan operator, a mesh with negative cotan weights gets
 * one warning with their count and the remedy (turn on IntrinsicDelaunay).
 *
 * Output: the point array OutputArrayName (default "Solution"), a primal
 * 0-form; points used by no triangle get 0. Field data: "DECSolver",
 * "CompatibilityCorrection", "NumberOfFixedPoints" and, with IntrinsicDelaunay,
 * "IntrinsicDelaunayFlips".
 *
 * On a mesh split over ranks (pvbatch, pvserver) in a build with PETSc, the solve runs on
 * the pieces: conjugate gradients with algebraic multigrid (hypre BoomerAMG), relative residual
 * 1e-12, reported in "DECSolverIterations", "DECSolverResidual" and "DECSolverTolerance";
 * DirichletPointIds are global point ids there, and "IntrinsicDelaunayFlips" is not
 * written (docs/parallel.md).
 *
 * Errors: a source that is not a point array, a vertex with a non-positive
 * mass (use Mass Mixed or Barycentric), held values with the wrong number of
 * components, a fixed point id out of range, a selection that mixes points and
 * cells or selects other elements, a stiffness that is not positive
 * definite on the free vertices (negative cotan weights: try IntrinsicDelaunay).
 *
 * @sa vtkDECLaplacian vtkDECHeatSolve vtkDECComplex
 */

#ifndef vtkDECPoissonSolve_h
#define vtkDECPoissonSolve_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECLaplaceAlgorithm.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkIdList;

class DECFILTERS_EXPORT vtkDECPoissonSolve : public vtkDECLaplaceAlgorithm
{
public:
  static vtkDECPoissonSolve* New();
  vtkTypeMacro(vtkDECPoissonSolve, vtkDECLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BoundaryConditionTypes
  {
    NEUMANN = vtkDECOptions::Neumann,
    DIRICHLET = vtkDECOptions::Dirichlet
  };

  ///@{
  /// Boundary condition. Default DIRICHLET (held values on the fixed set).
  virtual void SetBoundaryCondition(int value); // clamped to [NEUMANN, DIRICHLET] with a warning
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToNeumann() { this->SetBoundaryCondition(NEUMANN); }
  void SetBoundaryConditionToDirichlet() { this->SetBoundaryCondition(DIRICHLET); }
  ///@}

  ///@{
  /// Use the intrinsic Delaunay cotan Laplacian. Default off.
  vtkSetMacro(IntrinsicDelaunay, bool);
  vtkGetMacro(IntrinsicDelaunay, bool);
  vtkBooleanMacro(IntrinsicDelaunay, bool);
  ///@}

  ///@{
  /**
   * Point ids held by the Dirichlet condition (added to the points of the mask
   * array 2). Default nullptr: no id list. An id list, even empty, together
   * with no mask replaces the default fixed set (the boundary vertices). Call
   * Modified() on the list after editing it in place (InsertNextId does not).
   */
  vtkSetSmartPointerMacro(DirichletPointIds, vtkIdList);
  vtkGetSmartPointerMacro(DirichletPointIds, vtkIdList);
  ///@}

  /// An optional vtkSelection of held points (or of cells, whose points are held) on input port 1.
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Name of the output point array. Default "Solution".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Keep the sparse factorizations (and the solver's other per-mesh data)
   * between updates, so that a new right-hand side is solved without refactoring.
   * Default on. Off: they are released when the update ends (the memory
   * goes back at once; the next update factors again).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

  vtkMTimeType GetMTime() override;

protected:
  /// A global solve: on a split mesh, solved on the pieces with PETSc (or gathered to one
  /// rank in a build without it; see vtkDECAlgorithm and docs/parallel.md).
  bool SolvesGlobally() override { return true; }
  bool SolvesDistributed() override { return true; }
  /// The flips of the intrinsic Delaunay triangulation reach further than one ring: three
  /// ghost layers keep the owned rows of K the whole mesh's (docs/parallel.md).
  int GhostLevels() override { return this->IntrinsicDelaunay ? 3 : 1; }
  /// The solve on the pieces of a split mesh (vtkDECDistributedSolver).
  int ExecuteDistributed(vtkDECExecution& execution);
  vtkDECPoissonSolve();
  ~vtkDECPoissonSolve() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int Execute(vtkDECExecution& execution) override;
  void ExecutionFinished() override;

  int BoundaryCondition = DIRICHLET;
  bool IntrinsicDelaunay = false;
  vtkSmartPointer<vtkIdList> DirichletPointIds;
  std::string OutputArrayName = "Solution";
  int NumberOfFactorizations = 0;
  bool KeepFactorizations = true;

private:
  vtkDECPoissonSolve(const vtkDECPoissonSolve&) = delete;
  void operator=(const vtkDECPoissonSolve&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
