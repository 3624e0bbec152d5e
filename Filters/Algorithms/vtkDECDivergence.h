// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDivergence
 * @brief   divergence of a tangent vector field as a 0-form (point data)
 *
 * For the selected vector field X (point or cell vectors, 3 components; the
 * default is the active point vectors), computes
 *
 *     div X = -M^-1 d0^T *1 flat(X)     (pointwise, default)
 *     div X = -d0^T *1 flat(X)          (Weak: the flux of X out of each dual cell)
 *
 * with flat as in vtkDECFlat (point vectors: linear along the edges; cell
 * vectors: mean over the triangles of each edge), *1 the circumcentric
 * (cotan, (cot a + cot b) / 2) Hodge star for Formulation COTAN or the
 * barycentric one for BARYCENTRIC_DEC, and M the lumped mass chosen by Mass
 * (as in vtkDECLaplacian; default Mixed). The sign is the usual one: X = (x, y, 0)
 * on a flat mesh has divergence +2.
 *
 * Consistency: with cell vectors X = vtkDECGradient(u), flat(X) = d0 u, so
 * div X = vtkDECLaplacian(u) (same Mass and Formulation) to round-off, on any
 * mesh. Exactness on flat meshes, circumcentric mass (also mixed where no
 * triangle around the vertex is obtuse), COTAN: at interior vertices, point
 * vectors X(p) = a p + b J p + c (a, b scalars, c a constant vector, J p the
 * in-plane rotation by +90 degrees) get exactly 2 a: for these fields the line
 * integrals are exact and sum_e *1_e |e|^2 = 4 * (Voronoi area). A general
 * linear field A p + c gets trace(A) only up to O(h) (the anisotropic part of A
 * is not seen exactly by the lumped dual cells). At boundary
 * vertices only the flux through the interior dual edges is counted (the weak
 * form with natural boundary conditions). On a closed surface the weak
 * divergence sums to 0 (divergence theorem). Normal components of X count only
 * through the edges' deviation from the tangent plane.
 *
 * The output point array (default "Divergence") is a primal 0-form, or with
 * Weak a dual 2-form, marked with the form keys; the active scalars. Points
 * used by no triangle, and with a non-positive circumcentric mass, get 0
 * (with a warning for the latter).
 *
 * @sa vtkDECFlat vtkDECGradient vtkDECCurl vtkDECLaplacian
 */

#ifndef vtkDECDivergence_h
#define vtkDECDivergence_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECLaplaceAlgorithm.h"

class DECFILTERS_EXPORT vtkDECDivergence : public vtkDECLaplaceAlgorithm
{
public:
  static vtkDECDivergence* New();
  vtkTypeMacro(vtkDECDivergence, vtkDECLaplaceAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;


  ///@{
  /// Output the integrated (weak) divergence, a dual 2-form. Default off.
  vtkSetMacro(Weak, bool);
  vtkGetMacro(Weak, bool);
  vtkBooleanMacro(Weak, bool);
  ///@}

  ///@{
  /// Name of the output point array. Default "Divergence".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECDivergence();
  ~vtkDECDivergence() override = default;

  int Execute(vtkDECExecution& execution) override;

  bool Weak = false;
  std::string OutputArrayName = "Divergence";

private:
  vtkDECDivergence(const vtkDECDivergence&) = delete;
  void operator=(const vtkDECDivergence&) = delete;
};

#endif
