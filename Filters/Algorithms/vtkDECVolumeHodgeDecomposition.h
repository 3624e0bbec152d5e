// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeHodgeDecomposition
 * @brief   Hodge-Helmholtz decomposition of a primal 1-form on a grid of tetrahedra:
 *          omega = d alpha + delta beta + h, with absolute or relative boundary conditions
 *
 * The input is a primal 1-form omega, the field data array selected with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, name) (E tuples in
 * DECEdges order, e.g. the output of vtkDECVolumeFlat; any number of components, each
 * decomposed on its own). With the diagonal Hodge stars *1, *2 of DualType and *3 = 1 / volume,
 * the inner product of 1-forms <a, b>_1 = a^T *1 b and the co-differential of a primal 2-form
 * delta beta = *1^-1 d1^T *2 beta, omega is split into three parts that are mutually
 * orthogonal in <., .>_1 (to rounding) and sum to omega exactly:
 *
 * - BoundaryCondition Absolute (default; "tangential"):
 *   - exact part d0 alpha, alpha on every vertex: (d0^T *1 d0) alpha = d0^T *1 omega
 *     (one vertex per connected component pinned, then alpha shifted to mean zero per
 *     component, weighted by the barycentric dual volumes *0);
 *   - co-exact part c = *1^-1 d1^T *2 beta, beta on every triangle:
 *     A beta = *2 d1 omega, A = *2 d1 *1^-1 d1^T *2 + d2^T *3 d2 (*2 times the Hodge
 *     Laplacian of 2-forms; the second term does not change c, it makes A definite except on
 *     the harmonic 2-forms, e.g. of a cavity);
 *   - harmonic part h = omega - d0 alpha - c: closed (d1 h = 0 on every triangle) and
 *     co-closed at every vertex (d0^T *1 h = 0, boundary vertices included: no flux through
 *     the boundary, h tangent to it). The harmonic space has dimension b1, the first Betti
 *     number (0 in a ball, 1 in a box with a tunnel, 0 in a box with a cavity).
 * - BoundaryCondition Relative ("normal"): the potentials vanish on the boundary (the
 *   boundary triangles, their edges and vertices, vtkDECComplex's boundary):
 *   - exact part d0 alpha with alpha = 0 on the boundary vertices:
 *     (d0_I^T *1 d0_I) alpha_I = d0_I^T *1 omega, d0_I the columns of the interior vertices;
 *   - co-exact part on the relative complex (interior edges R, interior triangles):
 *     A_R beta = *2 d1_R omega_R, A_R = *2 d1_R *1_R^-1 d1_R^T *2 + d2^T *3 d2, with d1_R the
 *     interior-edge columns of d1 on the interior triangles (beta is 0 on the boundary
 *     triangles: all their edges are boundary edges, so they would add nothing to c);
 *     c = *1_R^-1 d1_R^T *2 beta on the interior edges and c = omega on the boundary edges.
 *     The tangential trace of omega (its values on the boundary edges) thus belongs to the
 *     co-exact part;
 *   - harmonic part h = omega - d0 alpha - c: zero on the boundary edges, closed on every
 *     triangle and co-closed at the interior vertices (normal to the boundary). The harmonic
 *     space has dimension b2 (0 in a ball, 0 with a tunnel, 1 with a cavity).
 *
 * Solves: sparse Cholesky (CHOLMOD, or Eigen's SimplicialLDLT in a build without it), each
 * matrix factored once and kept between executions (KeepFactorizations). The co-exact matrix is singular on the harmonic
 * 2-forms of its complex (b2 > 0 for Absolute, b1 > 0 for Relative); the right-hand side is
 * orthogonal to that kernel, so A + 1e-10 diag(A) is factored and three steps of iterative
 * refinement on the unregularised A follow. The final |b - A beta| / |b| (largest over the
 * components) is the field value "CoexactResidual".
 *
 * The Hodge star *1 must be positive, *2 too (a positive *2 makes the two terms of A
 * orthogonal ranges). DualType (vtkDECVolumeDualAlgorithm) Barycentric (default) always
 * is. Circumcentric (the signed dual of the P1 stiffness) is one setting away; where its *1
 * or *2 has a non-positive entry (non-Delaunay grids) the filter warns, naming the first
 * edge or triangle, and uses the barycentric stars. Another code (Incentric, a surface dual,
 * included) is refused by SetDualType with a warning. The field string "HodgeStarDualType"
 * names the stars used.
 *
 * Output (the input grid, with):
 * - field data 1-forms "Exact", "Coexact", "Harmonic" (E tuples), the 2-form
 *   "CoexactPotential" (beta, F tuples), point data 0-form "ExactPotential" (alpha);
 * - vectors of each part through the Whitney sharp, of the first component: cell data
 *   "ExactVectors", "CoexactVectors", "HarmonicVectors" (the Whitney field at the centroid of
 *   each tetrahedron) and point data arrays of the same names (those averaged at the vertices,
 *   weighted by tetrahedron volume);
 * - field values "ExactNorm", "CoexactNorm", "HarmonicNorm" (sqrt(x^T *1 x), one component per
 *   input component), "HarmonicDimension" (b1 for Absolute, b2 for Relative, computed exactly by
 *   vtkDECBettiNumbers::ComputeVolume; -1 with a warning when that needs more than 10^8
 *   operations), "CoexactResidual", "HodgeStarDualType", "DECSolver";
 * - output ports 1 and 2: the edges and the triangles with the 1- and 2-forms as cell data.
 *
 * A dual 1-form, or an array that is not a 1-form, is refused with an error.
 *
 * @sa vtkDECHodgeDecomposition vtkDECVolumeFlat vtkDECVolumeSharp vtkDECVolumeAlgorithm
 */

#ifndef vtkDECVolumeHodgeDecomposition_h
#define vtkDECVolumeHodgeDecomposition_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeDualAlgorithm.h"

#include <memory> // For std::unique_ptr

struct vtkDECVolumeHodgeFactors;

class DECFILTERS_EXPORT vtkDECVolumeHodgeDecomposition : public vtkDECVolumeDualAlgorithm
{
public:
  static vtkDECVolumeHodgeDecomposition* New();
  vtkTypeMacro(vtkDECVolumeHodgeDecomposition, vtkDECVolumeDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// BoundaryCondition codes.
  enum BoundaryConditionTypes
  {
    BOUNDARY_ABSOLUTE = 0, ///< tangential: free potentials, harmonic dimension b1
    BOUNDARY_RELATIVE = 1  ///< normal: potentials zero on the boundary, harmonic dimension b2
  };

  ///@{
  /**
   * BOUNDARY_ABSOLUTE (0, default: harmonic fields tangent to the boundary) or BOUNDARY_RELATIVE (1: the
   * potentials vanish on the boundary, harmonic fields normal to it). Another value is
   * refused with a warning.
   */
  virtual void SetBoundaryCondition(int value);
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToAbsolute() { this->SetBoundaryCondition(BOUNDARY_ABSOLUTE); }
  void SetBoundaryConditionToRelative() { this->SetBoundaryCondition(BOUNDARY_RELATIVE); }
  ///@}

  ///@{
  /**
   * Keep the two sparse factorizations between updates while the grid, the dual type used
   * and BoundaryCondition are unchanged, so that a new 1-form is decomposed without
   * refactoring. Default on. The exact system's factor comes from the shared
   * vtkDECFactorizationCache (a Poisson solve of the same system shares it). Off: both are
   * released when the update ends.
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

protected:
  vtkDECVolumeHodgeDecomposition();
  ~vtkDECVolumeHodgeDecomposition() override;

  int Execute(vtkDECVolumeExecution& execution) override;

  int BoundaryCondition = BOUNDARY_ABSOLUTE;
  bool KeepFactorizations = true;
  int NumberOfFactorizations = 0;

private:
  std::unique_ptr<vtkDECVolumeHodgeFactors> Factors; // what KeepFactorizations keeps

  vtkDECVolumeHodgeDecomposition(const vtkDECVolumeHodgeDecomposition&) = delete;
  void operator=(const vtkDECVolumeHodgeDecomposition&) = delete;
};

#endif
