// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECGeodesicDistance
 * @brief   geodesic distance from a set of source points by the heat method, without underflow
 *
 * The heat method of Crane, Weischedel and Wardetzky (2013): (1) one backward
 * Euler step of heat flow (M + t K) u = M u0 from u0 = 1 at the sources, 0
 * elsewhere, with t = TimeFactor * hbar^2 (hbar the mean edge length of the
 * input); (2) the unit vector field X = -grad u / |grad u| on each triangle;
 * (3) the Poisson equation K phi = -div X (Neumann). K is the cotan stiffness,
 * M the mixed lumped mass (see vtkDECLaplacian). All sources go into the one
 * initial heat u0, so several sources give the distance to the nearest one
 * (phi needs no per-source normalisation, and nothing is halved). phi is
 * defined up to a constant on each connected component: the output is shifted
 * so that the mean of phi over the component's sources is 0 (so the distance is
 * 0 at a single source, and about 0 at each of several). grad and div are computed
 * from edge lengths (each triangle laid out in its plane), so they work unchanged
 * on the intrinsic Delaunay triangulation.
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
 * accurate componentwise, however small, and the threshold is 1e-30 (each
 * piece reaches about 69 sqrt(t) further; 10 solves on the 1.3 M-triangle
 * icosphere). Otherwise (negative weights: cancellation) it is 1e-8, 8 orders
 * of magnitude above the solve's rounding relative to its maximum (each piece
 * reaches about 18 sqrt(t)). The triangle gradient uses its three vertices
 * on a common scale, so it is computed from numbers near 1.
 *
 * Boundary conditions for the heat step (the Poisson step is always Neumann):
 * NEUMANN, DIRICHLET (u = 0 on the boundary), or AVERAGE (default) of the two
 * heat solutions, which the paper recommends: Neumann alone bends the distance
 * towards the boundary, Dirichlet away from it, their average is close to
 * the exact distance. On a closed mesh the three are the same (one
 * factorization).
 *
 * IntrinsicDelaunay (default off): every operator (K, M, grad, div) is built
 * on the intrinsic Delaunay triangulation of the mesh (vtkDECIntrinsicDelaunay.h),
 * which keeps the heat positive on meshes with obtuse triangles. Off by
 * default for the reasons given in vtkDECLaplacian (same result on a
 * Delaunay mesh; different, usually better, on a bad one); the field data
 * array "IntrinsicDelaunayFlips" then says how many flips were done.
 *
 * Sources: the point ids given with SetSourcePointIds / AddSourcePointId, the
 * points where the point array selected with SetInputArrayToProcess(0, ...) is
 * non-zero (only when an array was selected; the name "None" selects nothing
 * unless the input has a point array of that name), and the points of an optional
 * vtkSelection on input port 1 (SetSelectionConnection; ParaView's Copy Active
 * Selection: id selections of points, or of cells, whose points are used). The
 * union of all three is used; at least one source is needed.
 *
 * Factorizations (CHOLMOD when built with it; field data "DECSolver") of
 * M + t K (Neumann, and Dirichlet when the mesh has a boundary and the
 * condition needs it) and of K (Poisson, one vertex per component pinned; the
 * discrete divergence sums to 0 on every component, so pinning is exact) are
 * kept between executions while the mesh (complex), TimeFactor,
 * BoundaryCondition and IntrinsicDelaunay stay the same: new sources only
 * cost solves. GetNumberOfFactorizations() counts them over the filter's
 * life. The mass is the mixed one (vtkDECLaplacian), computed on the
 * triangulation in use.
 *
 * Output: the point array "GeodesicDistance" (OutputArrayName), a primal
 * 0-form; points used by no triangle, and points of a connected component
 * without a source (with a warning), get NaN. GetNumberOfHeatSolves() says how
 * many rescaled pieces the last execution needed.
 *
 * @sa vtkDECHeatSolve vtkDECLaplacian
 */

#ifndef vtkDECGeodesicDistance_h
#define vtkDECGeodesicDistance_h

#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkIdList;

class DECFILTERS_EXPORT vtkDECGeodesicDistance : public vtkPolyDataAlgorithm
{
public:
  static vtkDECGeodesicDistance* New();
  vtkTypeMacro(vtkDECGeodesicDistance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BoundaryConditionTypes
  {
    NEUMANN = 0,
    DIRICHLET = 1,
    AVERAGE = 2
  };

  ///@{
  /// m in t = m hbar^2 (hbar: mean edge length). Default 1 (the paper's choice).
  vtkSetClampMacro(TimeFactor, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(TimeFactor, double);
  ///@}

  ///@{
  /// Boundary condition of the heat step. Default AVERAGE.
  vtkSetClampMacro(BoundaryCondition, int, NEUMANN, AVERAGE);
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToNeumann() { this->SetBoundaryCondition(NEUMANN); }
  void SetBoundaryConditionToDirichlet() { this->SetBoundaryCondition(DIRICHLET); }
  void SetBoundaryConditionToAverage() { this->SetBoundaryCondition(AVERAGE); }
  ///@}

  ///@{
  /// Build the operators on the intrinsic Delaunay triangulation. Default off.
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

  /// An optional vtkSelection of source points (or cells) on input port 1.
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Name of the output point array. Default "GeodesicDistance".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  /// Sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);
  /// Linear solves of the heat step in the last execution (rescaled pieces, both conditions).
  vtkGetMacro(NumberOfHeatSolves, int);
  /// Intrinsic Delaunay flips of the last execution (0 when IntrinsicDelaunay is off).
  vtkGetMacro(IntrinsicDelaunayFlips, vtkIdType);

protected:
  vtkDECGeodesicDistance();
  ~vtkDECGeodesicDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TimeFactor = 1.0;
  int BoundaryCondition = AVERAGE;
  bool IntrinsicDelaunay = false;
  bool AvoidUnderflow = true;
  std::vector<vtkIdType> SourcePointIds;
  std::string OutputArrayName = "GeodesicDistance";
  int NumberOfFactorizations = 0;
  int NumberOfHeatSolves = 0;
  vtkIdType IntrinsicDelaunayFlips = 0;

private:
  vtkDECGeodesicDistance(const vtkDECGeodesicDistance&) = delete;
  void operator=(const vtkDECGeodesicDistance&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
