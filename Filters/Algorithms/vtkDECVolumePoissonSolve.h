// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumePoissonSolve
 * @brief   solve the Poisson equation Delta u = f on a grid of tetrahedra, with a kept sparse Cholesky factor
 *
 * The volume counterpart of vtkDECPoissonSolve. The source f is the point array selected
 * with SetInputArrayToProcess(0, ...) (a primal 0-form, any number of components, each
 * solved on its own). With the analyst's sign Delta = -M^-1 K, K = d0^T *1 d0 the stiffness
 * (V x V) and M the lumped mass *0 (V values), the filter solves the weak form
 *
 *   K u = -M f  on the free vertices,
 *
 * so u = x^2 + y^2 + z^2 with its Dirichlet values is the solution for f = 6. With the
 * default Formulation COTAN (the circumcentric *1) K is exactly the P1 finite-element
 * stiffness matrix, and with the default Mass MASS_BARYCENTRIC M is the lumped P1 mass
 * (a quarter of each tetrahedron's volume at each of its corners): the solution is then the
 * P1 finite-element solution with a lumped right-hand side, second order in L2 on smooth
 * problems. Mass and Formulation are the properties of vtkDECVolumeLaplaceAlgorithm; SetMass
 * refuses Mixed (3, a surface mass) with a warning.
 *
 * Boundary conditions (BoundaryCondition, the codes of vtkDECOptions as on surfaces):
 * - DIRICHLET (default): u is held on a set of fixed points and the equation holds at the
 *   others. The fixed set is, by default, the boundary vertices (the corners of the
 *   triangles that belong to one tetrahedron). The union of the point ids given with
 *   SetDirichletPointIds(), of the points where the point array selected with
 *   SetInputArrayToProcess(2, ...) is non-zero (a mask: Extract Selection with Preserve
 *   Topology on gives one, "vtkInsidedness") and of the points of the grid that the
 *   vtkSelection on input port 1 selects (SetSelectionConnection; in ParaView the active
 *   selection, copied when the filter is created or with Copy Active Selection; any kind
 *   ParaView makes, evaluated on the grid as Extract Selection does, with its expression and
 *   inverse flag; a selection of cells holds the points of those tetrahedra; its ids are the
 *   grid's) replaces it; boundary vertices outside it then get the natural (zero-flux)
 *   condition. A given fixed set that holds no point of the grid
 *   is warned about and the problem solved as a Neumann one. The held values are those of the
 *   point array selected with SetInputArrayToProcess(1, ...) (as many components as f; its
 *   values elsewhere are not used), or 0 when no such array is selected (no name, an empty
 *   name or "None").
 * - NEUMANN: no point is held; zero normal flux du/dn = 0 on the boundary (the natural
 *   condition of the weak form). A fixed set or held values are ignored with a warning.
 *
 * Compatibility and gauge. On every connected component without a fixed point K is singular
 * (its kernel: the constants), and K u = -M f has a solution only when the M-weighted mean
 * of f is zero there (the discrete divergence theorem). The filter projects f on that
 * condition per component, f <- f - c, c = (sum_i M_i f_i) / (sum_i M_i), reports c in the
 * field array "CompatibilityCorrection" (one tuple per such component, in the order of
 * their smallest vertex id; 0 tuples when every component holds a fixed point) and warns
 * when |c| exceeds 1e-8 max |f|. The solution is then the one of M-weighted mean zero on
 * that component (exact: one vertex per such component is pinned to 0, then the mean is
 * subtracted).
 *
 * The solve is DEC::Core's vtkDECPoissonSolver, the one of vtkDECPoissonSolve, on the volume
 * K and M (vtkDECLaplaceSystem). Factorization: one sparse Cholesky factorization
 * (vtkDECLinearSolver: CHOLMOD when built with it, Eigen's SimplicialLDLT otherwise; field
 * data string "DECSolver") of K restricted to the unknowns, from the process-wide
 * vtkDECFactorizationCache: shared with every solver of the same system (the same complex,
 * unchanged, Formulation and set of unknowns) and held by this filter between executions.
 * A new f, new held values or a new Mass (M enters the right-hand side only) cost two
 * triangular solves. GetNumberOfFactorizations() counts the factorizations this filter had
 * to do.
 *
 * Output: a shallow copy of the input with the point array OutputArrayName (default
 * "Solution", a primal 0-form; points used by no tetrahedron get 0) and the field arrays
 * "DECSolver", "CompatibilityCorrection", "NumberOfFixedPoints", "DECEdges" and
 * "DECTriangles".
 *
 * Errors: a source that is not a point array; a Dirichlet values or mask array that is not
 * found or has the wrong number of tuples or components; non-finite held values; a fixed
 * point id out of range; a Dirichlet selection of elements other than points and cells, or
 * mixing the two; a vertex with a non-positive mass (Mass Circumcentric on a grid
 * whose circumcentric dual cells are negative: use Barycentric); a stiffness that is not
 * positive definite on the free vertices (negative circumcentric weights on a poorly shaped
 * grid: use the Barycentric DEC formulation).
 *
 * @sa vtkDECPoissonSolve vtkDECVolumeHeatSolve vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumePoissonSolve_h
#define vtkDECVolumePoissonSolve_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h"    // For the option codes
#include "vtkDECVolumeLaplaceAlgorithm.h"
#include "vtkIdList.h"       // For vtkSetSmartPointerMacro
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumePoissonSolve : public vtkDECVolumeLaplaceAlgorithm
{
public:
  static vtkDECVolumePoissonSolve* New();
  vtkTypeMacro(vtkDECVolumePoissonSolve, vtkDECVolumeLaplaceAlgorithm);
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
  /**
   * Point ids held by the Dirichlet condition (added to the points of the mask array 2).
   * Default nullptr: no id list. An id list, even empty, replaces the default fixed set (the
   * boundary vertices). Call Modified() on the list after editing it in place.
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
   * Keep the sparse factorization between updates, so that a new right-hand side is solved
   * without refactoring. Default on. Off: this filter lets go of it when the update ends
   * (it is freed unless another solver of the same system still holds it).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

  vtkMTimeType GetMTime() override;

protected:
  vtkDECVolumePoissonSolve();
  ~vtkDECVolumePoissonSolve() override;

  /// Port 1 takes the optional vtkSelection of held points.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int Execute(vtkDECVolumeExecution& execution) override;

  int BoundaryCondition = DIRICHLET;
  vtkSmartPointer<vtkIdList> DirichletPointIds;
  std::string OutputArrayName = "Solution";
  bool KeepFactorizations = true;
  int NumberOfFactorizations = 0;

private:
  vtkDECVolumePoissonSolve(const vtkDECVolumePoissonSolve&) = delete;
  void operator=(const vtkDECVolumePoissonSolve&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
