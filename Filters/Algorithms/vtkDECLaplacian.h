// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECLaplacian
 * @brief   Laplace-Beltrami operator of a 0-form (point data) on a triangle mesh
 *
 * Computes, for the selected point array u (any number of components, each
 * treated alone),
 *
 *     Delta u = -M^-1 d0^T *1 d0 u      (pointwise, default)
 *     L u     = -d0^T *1 d0 u           (Weak: integrated over dual cells)
 *
 * with the analyst's sign (docs/conventions.md): for u = z on the unit sphere, Delta u tends to -2 z.
 * The stiffness d0^T *1 d0 uses the circumcentric *1 (the cotan Laplacian,
 * weights (cot a + cot b)/2) for Formulation Cotan, or the *1 built from
 * barycentric dual edge lengths (the original library's operator) for
 * BarycentricDEC. Negative cotan weights on obtuse triangles are kept as they are
 * unless IntrinsicDelaunay is on.
 *
 * IntrinsicDelaunay (default off) builds the cotan stiffness and the mass on
 * the intrinsic Delaunay triangulation of the mesh (edge flips on the edge
 * lengths, Fisher et al. 2007; see vtkDECIntrinsicTriangulation.h): the same surface
 * and metric, but every cotan weight is non-negative, so the operator satisfies
 * the maximum principle even on meshes with obtuse triangles. Off by default
 * because it changes the result wherever the mesh is not Delaunay (the plain
 * cotan operator is the one of the DEC identities, -d0^T *1 d0, and the one
 * other libraries compute); turn it on for meshes with many obtuse triangles.
 * On a mesh that is Delaunay already (no flip) the result is identical. When on,
 * the output's field data holds "IntrinsicDelaunayFlips" (number of flips), so
 * a changed result can be traced to the mesh. Cotan formulation only. With
 * the plain cotan operator, a mesh with negative cotan weights gets one
 * warning with their count and the remedy (turn on IntrinsicDelaunay).
 *
 * Mass (the lumped M, dual cell areas) is Barycentric (one third of each
 * triangle), Circumcentric (signed Voronoi areas) or Mixed (Voronoi, clamped on
 * obtuse triangles as in Meyer et al. 2003 and libigl). Default Mixed: it is
 * the Voronoi area wherever no triangle is obtuse, which gives first-order
 * pointwise convergence (the barycentric mass stalls at irregular vertices),
 * and unlike the signed Voronoi area it is always positive, so the division is
 * always defined.
 *
 * The output point array (default name "Laplacian") is a primal 0-form, or with
 * Weak a dual 2-form (an integrated quantity), marked with
 * vtkDECComplex::FORM_DEGREE() and FORM_IS_DUAL(); it becomes the active
 * scalars (vectors for 3 components). Points used by no triangle get 0.
 *
 * @sa vtkDECComplex vtkDECHeatSolve
 */

#ifndef vtkDECLaplacian_h
#define vtkDECLaplacian_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECLaplaceAlgorithm.h"

class DECFILTERS_EXPORT vtkDECLaplacian : public vtkDECLaplaceAlgorithm
{
public:
  static vtkDECLaplacian* New();
  vtkTypeMacro(vtkDECLaplacian, vtkDECLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;


  ///@{
  /// Output the integrated (weak) Laplacian, without dividing by the mass. Default off.
  vtkSetMacro(Weak, bool);
  vtkGetMacro(Weak, bool);
  vtkBooleanMacro(Weak, bool);
  ///@}

  ///@{
  /// Cotan weights of the intrinsic Delaunay triangulation (edge flips). Default off.
  vtkSetMacro(IntrinsicDelaunay, bool);
  vtkGetMacro(IntrinsicDelaunay, bool);
  vtkBooleanMacro(IntrinsicDelaunay, bool);
  ///@}

  ///@{
  /// Name of the output point array. Default "Laplacian".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECLaplacian();
  ~vtkDECLaplacian() override = default;

  int Execute(vtkDECExecution& execution) override;

  bool Weak = false;
  bool IntrinsicDelaunay = false;
  std::string OutputArrayName = "Laplacian";

private:
  vtkDECLaplacian(const vtkDECLaplacian&) = delete;
  void operator=(const vtkDECLaplacian&) = delete;
};

#endif
