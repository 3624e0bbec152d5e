// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECGeodesicDistance
 * @brief   geodesic distance from a set of source points by the heat method, without underflow
 *
 * The heat method of Crane, Weischedel and Wardetzky (2013): (1) one backward
 * Euler step of heat flow (M + t K) u = u0 from the sources, with t =
 * TimeFactor * hbar^2 (hbar the mean edge length of the input); (2) the unit
 * vector field X = -grad u / |grad u| on each triangle; (3) the Poisson
 * equation K phi = -div X. K is the cotan stiffness, M the mixed lumped mass
 * (see vtkDECLaplacian). grad and div are computed from edge lengths (each
 * triangle laid out in its plane), so they work unchanged on the intrinsic
 * Delaunay triangulation.
 *
 * Several sources. All sources go into the one initial heat, so several
 * sources give the distance to the nearest one (nothing is halved). Each
 * source s gets the same heat per unit of angle: u0_s = Theta_s / (2 pi),
 * Theta_s the sum of its corner angles (1 at a flat interior vertex, 1/2 on a
 * straight boundary, 1/4 at a square corner), 0 elsewhere. The heat of a unit
 * point source is then the same function of the distance at every source, so
 * no source takes ground from another: with the area-weighted heat M 1_S the
 * boundary between two sources moves by about sqrt(t) log(M_a / M_b) (spot,
 * 3 sources: 12 % mean error, against 2.9 % with this weighting). The
 * distance is 0 at every source and >= 0: on a connected component with one
 * source, phi (defined up to a constant) is shifted to 0 at the source; on a
 * component with several, the Poisson equation is solved with phi = 0 held at
 * all of them (Dirichlet), which makes every source exactly 0 (a shift can
 * make only one of them 0: the Neumann phi is not level over the sources)
 * and is about as accurate as the Neumann phi with the best shift, often
 * more (icosphere(5), 2-3 sources: 0.49-0.88 % mean error against the
 * nearest great-circle distance; 0.77 % for one source). Points
 * where phi is still negative (next to a source, on bad meshes) get 0; the
 * field data "GeodesicClampedPoints" counts them.
 *
 * No underflow (AvoidUnderflow, default on). The heat of one backward Euler
 * step decays exponentially with the distance from the sources, like
 * exp(-d / sqrt(t)) (by a factor of about t / h^2 per ring of triangles): on
 * the unit icosphere with 1.3 M triangles it is about 1e-290 at the antipode
 * of a source, at the bottom of the double range (denormals start at 2e-308),
 * and one level finer (5 M triangles) or with a smaller TimeFactor it
 * underflows to 0 and the plain method's distance is wrong far from the
 * sources (potpourri3d reports 1.79 instead of pi at 1.3 M triangles; here,
 * with AvoidUnderflow off, icosphere(4) and TimeFactor 1e-10 give 2.09 at the
 * antipode, on: 3.019, the value the method converges to as t -> 0).
 * The heat is therefore computed in exactly rescaled pieces, with the same
 * factorization of A = M + t K: solve A x = M u0; every unknown whose x is at
 * least 1e-8 of the largest x not yet taken is taken (u = x exp(s), s the
 * piece's log scale). With I the unknowns taken and O the others, w = (0 on I,
 * u on O) solves A w = c with c = (A_IO u_O on I, -A_OI u_I on O): c needs u
 * only on the two rings of vertices along the cut, where it is reliable. c is
 * scaled to max |c| = 1 (s += log max |c|) and A x = c solved again, which
 * continues the heat past the cut at a representable scale; and so on until
 * every vertex of a component with a source is taken. This is exact linear
 * algebra (not an approximation, nor a special case of any mesh or source):
 * the result is the one the plain method would give in unbounded floating
 * point, at any size. Each piece costs one solve and no factorization.
 * The threshold: when every cotan weight is non-negative (a Delaunay mesh, or
 * IntrinsicDelaunay on), A is an M-matrix, its Cholesky factor has
 * non-positive off-diagonal entries and the triangular solves of a
 * non-negative right-hand side add only non-negative terms: the heat is
 * accurate componentwise, however small, and the threshold is 1e-150 (each
 * piece reaches about 345 sqrt(t) further: one solve on the 327k-triangle
 * icosphere, two on the 1.3 M-triangle one, where 1e-30 took 5 and 10; the
 * distances agree to 2e-14 relative, with TimeFactor 1, 1e-4 and 1e-10). The
 * 158 orders of magnitude left above the bottom of the double range are for
 * the ring just past the cut, whose heat c needs: it is about TimeFactor times
 * smaller. Otherwise (negative weights: cancellation) it is 1e-8, 8 orders
 * of magnitude above the solve's rounding relative to its maximum (each piece
 * reaches about 18 sqrt(t)). The triangle gradient uses its three vertices
 * on a common scale, so it is computed from numbers near 1.
 *
 * Boundary conditions for the heat step (the Poisson step has the natural,
 * Neumann, condition on the boundary): NEUMANN, DIRICHLET (u = 0 on the
 * boundary), or AVERAGE (default) of the two heat solutions, which the paper
 * recommends: Neumann alone bends the distance
 * towards the boundary, Dirichlet away from it, their average is close to
 * the exact distance. On a closed mesh the three are the same (one
 * factorization).
 *
 * IntrinsicDelaunay (default on, unlike the other filters): every operator
 * (K, M, grad, div) is built on the intrinsic Delaunay triangulation of the
 * mesh (vtkDECIntrinsicTriangulation.h): the same surface with the same metric,
 * whose cotan weights are all non-negative, so the heat is positive and its
 * gradient meaningful on meshes with obtuse triangles. The distance is a
 * property of the surface, not of its triangulation: on the koala of the
 * shared meshes (slivers down to 0.01 degrees) the mean relative error against
 * exact (MMP) geodesics is 14.5 % with the plain cotan operator and 0.67 %
 * with this one; on a Delaunay mesh both are the same (no flip). Off, a mesh
 * with negative cotan weights gets a warning with their count. The field data
 * array "IntrinsicDelaunayFlips" says how many flips were done.
 *
 * TimeFactor. Stored as given; a value that is not positive and finite is
 * refused. Below 0.01 the filter warns: one backward Euler step reduces the
 * heat by a factor of about TimeFactor per ring of triangles, so for small
 * TimeFactor the heat at a vertex is dominated by the paths with the fewest
 * edges, its gradient follows the mesh's edge paths rather than the surface,
 * and the distance tends to a mesh-dependent limit (measured, mean relative
 * error at TimeFactor 1 / 0.01 / 0.001: icosphere(5) 0.7 / 3.4 / 3.8 %, the
 * koala 0.8 / 13 / 18 %). Values up to about 1 are best on real meshes; larger
 * ones smooth the distance.
 *
 * Sources: the point ids given with SetSourcePointIds / AddSourcePointId, the
 * points where the point array selected with SetInputArrayToProcess(0, ...) is
 * non-zero (only when an array was selected; the name "None" selects nothing
 * unless the input has a point array of that name), and the points that an optional
 * vtkSelection on input port 1 selects (SetSelectionConnection; in ParaView the
 * active selection, copied when the filter is created or with Copy Active
 * Selection). The selection is evaluated as Extract Selection does: any kind
 * ParaView makes (ids from Select Points On or Select Cells On, the frustum of
 * Select Points Through, values, thresholds), its expression (the add, subtract
 * and toggle modifiers) and its inverse flag; a selection of cells gives the
 * points of those cells. The union of all three is used; at least one source is
 * needed. A selection that mixes points and cells, or selects other elements, is
 * an error. Point ids and selections refer to the input's points: for an input
 * that is not a vtkPolyData (its surface is extracted, see vtkDECAlgorithm) they
 * are mapped to the surface through vtkOriginalPointIds.
 *
 * Factorizations (CHOLMOD when built with it; field data "DECSolver") of
 * M + t K (Neumann, and Dirichlet when the mesh has a boundary and the
 * condition needs it) and of K (Poisson, one vertex per component pinned; the
 * discrete divergence sums to 0 on every component, so pinning is exact) are
 * kept between executions while their systems stay the same (the mesh and
 * IntrinsicDelaunay; TimeFactor and BoundaryCondition for the heat), and are
 * shared with other filters solving the same system (vtkDECFactorizationCache):
 * new single sources only cost solves. Several sources in a component need one more
 * factorization, of K with all the sources held, kept while the set of
 * sources stays the same. GetNumberOfFactorizations() counts them over the filter's
 * life. The Poisson system does not depend on the heat, only on the sources, so
 * it is factored on a second thread while the heat system is factored and
 * solved (OpenBLAS runs single-threaded meanwhile, so that the two really
 * overlap): on the 327k-triangle sphere, 2 cores, one source takes 1.8 s
 * instead of 3.1 s one after the other. The mass is the mixed one (vtkDECLaplacian), computed on the
 * triangulation in use.
 *
 * Output: the point array "GeodesicDistance" (OutputArrayName), a primal
 * 0-form, >= 0 and exactly 0 at the sources; points used by no triangle, and
 * points of a connected component without a source (with a warning), get NaN. GetNumberOfHeatSolves() says how
 * many rescaled pieces the last execution needed.
 *
 * On a mesh split over ranks (pvbatch, pvserver) in a build with PETSc, every step runs on
 * the pieces (vtkDECDistributedGeodesic): conjugate gradients to a relative residual of
 * 1e-14, reported in "DECSolverIterations", "DECSolverResidual" and "DECSolverTolerance";
 * SourcePointIds are global point ids there, and "IntrinsicDelaunayFlips" is not written
 * (docs/parallel.md).
 *
 * @sa vtkDECHeatSolve vtkDECLaplacian
 */

#ifndef vtkDECGeodesicDistance_h
#define vtkDECGeodesicDistance_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h" // For the option codes
#include "vtkDECAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkIdList;

class DECFILTERS_EXPORT vtkDECGeodesicDistance : public vtkDECAlgorithm
{
public:
  static vtkDECGeodesicDistance* New();
  vtkTypeMacro(vtkDECGeodesicDistance, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BoundaryConditionTypes
  {
    NEUMANN = vtkDECOptions::Neumann,
    DIRICHLET = vtkDECOptions::Dirichlet,
    AVERAGE = vtkDECOptions::Average
  };

  ///@{
  /**
   * m in t = m hbar^2 (hbar: mean edge length of the input). Default 1 (the paper's choice).
   * Stored as given (not clamped): RequestData refuses a value that is not positive and
   * finite, and warns below 0.01 (see the class documentation).
   */
  vtkSetMacro(TimeFactor, double);
  vtkGetMacro(TimeFactor, double);
  ///@}

  ///@{
  /**
   * Boundary condition of the heat step. Default AVERAGE. A value outside NEUMANN ..
   * AVERAGE is clamped into that range with a warning.
   */
  virtual void SetBoundaryCondition(int value); // clamped to [NEUMANN, AVERAGE] with a warning
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToNeumann() { this->SetBoundaryCondition(NEUMANN); }
  void SetBoundaryConditionToDirichlet() { this->SetBoundaryCondition(DIRICHLET); }
  void SetBoundaryConditionToAverage() { this->SetBoundaryCondition(AVERAGE); }
  ///@}

  ///@{
  /// Build the operators on the intrinsic Delaunay triangulation. Default on.
  vtkSetMacro(IntrinsicDelaunay, bool);
  vtkGetMacro(IntrinsicDelaunay, bool);
  vtkBooleanMacro(IntrinsicDelaunay, bool);
  ///@}

  ///@{
  /// Compute the heat in rescaled pieces so that nothing underflows. Default on.
  vtkSetMacro(AvoidUnderflow, bool);
  vtkGetMacro(AvoidUnderflow, bool);
  vtkBooleanMacro(AvoidUnderflow, bool);
  ///@}

  ///@{
  /// Source point ids (in addition to the selected array and the selection).
  void SetSourcePointIds(vtkIdList* ids);
  void AddSourcePointId(vtkIdType id);
  void ClearSourcePointIds();
  vtkIdType GetNumberOfSourcePointIds() const
  {
    return static_cast<vtkIdType>(this->SourcePointIds.size());
  }
  vtkIdType GetSourcePointId(vtkIdType i) const { return this->SourcePointIds[i]; }
  ///@}

  /// An optional vtkSelection of source points (or of cells, whose points are used), input port 1.
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Name of the output point array. Default "GeodesicDistance".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Keep the sparse factorizations (and the solver's other per-mesh data)
   * between updates, so that a new source is solved without refactoring.
   * Default on. Off: they are released when the update ends (the memory
   * goes back at once; the next update factors again).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);
  /// Linear solves of the heat step in the last execution (rescaled pieces, both conditions).
  vtkGetMacro(NumberOfHeatSolves, int);
  /// Intrinsic Delaunay flips of the last execution (0 when IntrinsicDelaunay is off).
  vtkGetMacro(IntrinsicDelaunayFlips, vtkIdType);
  /// Points of the last execution whose phi was negative and set to 0 (field "GeodesicClampedPoints").
  vtkGetMacro(NumberOfClampedPoints, vtkIdType);

protected:
  /// A global solve: on a split mesh, solved on the pieces with PETSc (or gathered to one
  /// rank in a build without it; see vtkDECAlgorithm and docs/parallel.md).
  bool SolvesGlobally() override { return true; }
  bool SolvesDistributed() override { return true; }
  /// The flips of the intrinsic Delaunay triangulation reach further than one ring: three
  /// ghost layers keep the piece's triangulation the whole mesh's around its owned vertices.
  int GhostLevels() override { return this->IntrinsicDelaunay ? 3 : 1; }
  vtkDECGeodesicDistance();
  ~vtkDECGeodesicDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int Execute(vtkDECExecution& execution) override;
  void ExecutionFinished() override;
  bool ReadsInputForm() override { return false; }

  double TimeFactor = 1.0;
  int BoundaryCondition = AVERAGE;
  bool IntrinsicDelaunay = true;
  bool AvoidUnderflow = true;
  std::vector<vtkIdType> SourcePointIds;
  std::string OutputArrayName = "GeodesicDistance";
  int NumberOfFactorizations = 0;
  bool KeepFactorizations = true;
  int NumberOfHeatSolves = 0;
  vtkIdType IntrinsicDelaunayFlips = 0;
  vtkIdType NumberOfClampedPoints = 0;

private:
  vtkDECGeodesicDistance(const vtkDECGeodesicDistance&) = delete;
  void operator=(const vtkDECGeodesicDistance&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
