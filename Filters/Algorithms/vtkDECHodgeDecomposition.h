// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECHodgeDecomposition
 * @brief   Hodge-Helmholtz decomposition of a primal 1-form: omega = d alpha + delta beta + h
 *
 * The input is a primal 1-form omega, the field data array selected with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, name)
 * (E tuples in DECEdges order, any number of components, each decomposed on
 * its own). With the diagonal Hodge star *1 of DualType and the adjoints of d
 * in the Hodge inner products (<a, b>_1 = a^T *1 b on 1-forms, <a, b>_2 = a^T *2 b
 * on 2-forms, *2 = 1 / area), delta beta = *1^-1 d1^T *2 beta, the filter
 * computes (Desbrun et al. 2005, Fisher et al. 2007):
 *
 * - the exact part d0 alpha:  (d0^T *1 d0) alpha = d0^T *1 omega;
 * - the co-exact part *1^-1 d1^T gamma, gamma = *2 beta:  (d1 *1^-1 d1^T) gamma = d1 omega;
 * - the harmonic part h = omega - d0 alpha - *1^-1 d1^T gamma.
 *
 * The three parts are mutually orthogonal in <., .>_1 (up to rounding), the
 * exact part is closed (d1 d0 = 0), the co-exact part co-closed
 * (d0^T d1^T = 0), and h is closed (d1 h = 0) and co-closed (d0^T *1 h = 0).
 * No boundary condition is imposed on the potentials (the natural ones), so on
 * a surface with boundary h is also tangential there (zero flux through the
 * boundary: d0^T *1 h = 0 at boundary vertices too) and the harmonic space has
 * dimension b1, the first Betti number: 2g on a closed orientable genus-g
 * surface, 2g + b - 1 on a connected one with b > 0 boundary loops (0 on a
 * disk, 1 on an annulus), summed over connected components. This dimension,
 * E - rank d0 - rank d1, is the field value "HarmonicBasisSize".
 *
 * Gauges: both systems are singular on closed parts; the exact system is
 * singular (constants) on every connected component, the co-exact one on every
 * closed one. The solves are exact: one vertex (triangle) per such component
 * is pinned, then alpha gets area-weighted (barycentric lumped areas) mean zero
 * per component and beta the gauge sum_t gamma_t area_t = 0 per closed
 * component. The decomposition does not depend on the gauge.
 *
 * The Hodge star *1 must be positive. DualType Barycentric (default) always
 * is, on every mesh, so the decomposition runs as asked on real meshes.
 * Circumcentric (the cotan weights (cot a + cot b) / 2, the *1 of the DEC
 * identities and of vtkDECLaplacian) is one setting away; it has non-positive
 * entries on non-Delaunay edges, and then the filter warns and uses the
 * Barycentric *1.
 * The field string "HodgeStarDualType" names the *1 used. The mesh must be a
 * consistently oriented manifold (orient it with DEC Prepare Mesh).
 *
 * With ComputeHarmonicBasis (default off) a basis of the harmonic space is
 * output as field arrays "HarmonicBasis0", "HarmonicBasis1", ...
 * (HarmonicBasisSize of them, E tuples, primal 1-forms). They come from a
 * tree-cotree decomposition (Eppstein 2003; Erickson and Whittlesey 2005):
 * a spanning forest T of the primal graph, a spanning forest C of the dual
 * graph (the triangles, plus one exterior node per component with boundary,
 * joined to its triangles by the boundary edges) on the edges not in T, and
 * one closed cochain gamma_e per remaining edge e: the Poincare dual of the
 * dual loop e* + (path in C), +-1 on the edges it crosses (on a surface with
 * boundary the loops through the exterior node are dual paths from boundary
 * to boundary, the relative cycles dual to H^1).
 * Each is projected on the harmonic space by removing its exact part,
 * h_e = gamma_e - d0 a_e with (d0^T *1 d0) a_e = d0^T *1 gamma_e (closed forms are
 * orthogonal to the co-exact ones, so the remainder is harmonic). The basis is
 * not orthonormalized: h_e has the same periods (integrals over cycles) as
 * gamma_e, integers that identify its cohomology class.
 *
 * Output (the input mesh, with): field data 1-forms "Exact", "Coexact",
 * "Harmonic"; point data 0-form "ExactPotential" (alpha); cell data primal
 * 2-form "CoexactPotential" (beta, with delta beta the co-exact part); field
 * values "ExactNorm", "CoexactNorm", "HarmonicNorm" (sqrt(x^T *1 x), one
 * component per input component), "HarmonicBasisSize", "HodgeStarDualType",
 * "DECSolver". The two factorizations are kept between executions while the
 * mesh and DualType are unchanged; GetNumberOfFactorizations() counts them.
 *
 * On a mesh split over ranks (pvbatch, pvserver) in a build with PETSc, both systems are
 * solved on the pieces (vtkDECDistributedHodge: CG with BoomerAMG, relative residual 1e-12,
 * reported in "DECSolverIterations", "DECSolverResidual", "DECSolverTolerance"); the norms
 * and HarmonicBasisSize are the whole mesh's. ComputeHarmonicBasis gathers the mesh to one
 * rank, with a warning (docs/parallel.md).
 *
 * @sa vtkDECExteriorDerivative vtkDECHodgeStar vtkDECComplex
 */

#ifndef vtkDECHodgeDecomposition_h
#define vtkDECHodgeDecomposition_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECDualAlgorithm.h"

#include <memory> // For std::unique_ptr

class DECFILTERS_EXPORT vtkDECHodgeDecomposition : public vtkDECDualAlgorithm
{
public:
  static vtkDECHodgeDecomposition* New();
  vtkTypeMacro(vtkDECHodgeDecomposition, vtkDECDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output a basis of the harmonic 1-forms ("HarmonicBasis0", ...). Default off.
  vtkSetMacro(ComputeHarmonicBasis, bool);
  vtkGetMacro(ComputeHarmonicBasis, bool);
  vtkBooleanMacro(ComputeHarmonicBasis, bool);
  ///@}

  ///@{
  /**
   * Keep the sparse factorizations (and the solver's other per-mesh data)
   * between updates, so that a new 1-form is solved without refactoring.
   * Default on. Off: they are released when the update ends (the memory
   * goes back at once; the next update factors again).
   */
  vtkSetMacro(KeepFactorizations, bool);
  vtkGetMacro(KeepFactorizations, bool);
  vtkBooleanMacro(KeepFactorizations, bool);
  ///@}

  /// Number of sparse factorizations done by this filter so far.
  vtkGetMacro(NumberOfFactorizations, int);

protected:
  /// A global solve: on a split mesh, solved on the pieces with PETSc; gathered to one rank
  /// for the harmonic basis (a spanning tree and cotree of the whole mesh) or in a build
  /// without PETSc (see vtkDECAlgorithm and docs/parallel.md).
  bool SolvesGlobally() override { return true; }
  bool SolvesDistributed() override { return !this->ComputeHarmonicBasis; }
  const char* GatherReason() override;
  vtkDECHodgeDecomposition();
  ~vtkDECHodgeDecomposition() override;

  int Execute(vtkDECExecution& execution) override;
  void ExecutionFinished() override;

  bool ComputeHarmonicBasis = false;
  int NumberOfFactorizations = 0;
  bool KeepFactorizations = true;

private:
  vtkDECHodgeDecomposition(const vtkDECHodgeDecomposition&) = delete;
  void operator=(const vtkDECHodgeDecomposition&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
