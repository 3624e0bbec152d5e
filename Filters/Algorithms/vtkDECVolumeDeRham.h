// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeDeRham
 * @brief   de Rham map on a grid of tetrahedra: discretise a continuous 0-, 1-, 2- or 3-form
 *
 * The de Rham map integrates a smooth form over the primal elements of the volume complex
 * (docs/conventions.md, "Volumes"):
 *
 *     Degree 0:  u_v = f(x_v)                           at every vertex v
 *     Degree 1:  w_e = integral over e of F . dr        on every edge e = (i, j), i < j
 *     Degree 2:  q_f = integral over f of F . n dA      on every triangle f = (i, j, k), i < j < k
 *     Degree 3:  r_t = integral over t of f dV          on every tetrahedron t = (a, b, c, d)
 *
 * Edges run i -> j (DECEdges); a triangle's normal is (p_j - p_i) x (p_k - p_i) normalised,
 * the orientation i -> j -> k (DECTriangles); a tetrahedron is oriented by its vertex order,
 * so r_t is the integral of f times the sign of its signed volume (an inverted cell gives
 * minus the integral). With these orientations Stokes' theorem holds exactly in the discrete
 * sense up to quadrature error: d0 of the 0-form of phi is the 1-form of grad phi, d1 of the
 * 1-form of F the 2-form of curl F, d2 of the 2-form of F the 3-form of div F (no error at
 * all when the rules integrate the fields exactly).
 *
 * The field is either an Expression in x, y, z (vtkFunctionParser, the syntax of
 * vtkDECDeRham and of ParaView's Calculator with the classic parser: iHat, jHat, kHat, "."
 * for the dot product, cross(), mag(), norm(), sin(), exp(), ^, ...; the point is also the
 * vector "coords" and the scalars coordsX, coordsY, coordsZ) or, with UseInputArray, the
 * point array selected with SetInputArrayToProcess(0, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name) (default: the active point scalars for
 * Degrees 0 and 3, the active point vectors for 1 and 2), interpolated linearly on every
 * element and integrated in closed form (exactly). Degrees 0 and 3 need a scalar
 * expression (a 1-component array), Degrees 1 and 2 a vector one (3 components).
 *
 * Quadrature (QuadraturePoints = n, 1 to 6, default 4); every rule is exact for polynomials
 * of total degree <= 2n - 1 in x, y, z (affine maps keep the degree):
 * - edges: n-point Gauss-Legendre;
 * - triangles: the collapsed (Duffy / Stroud conical product) rule of n x n points,
 *   n-point Gauss-Jacobi (weight 1 - u) times n-point Gauss-Legendre, as vtkDECDeRham;
 * - tetrahedra: the collapsed rule of n x n x n points, Gauss-Jacobi with weight (1 - u)^2,
 *   Gauss-Jacobi with weight (1 - v) and Gauss-Legendre (n = 1 is the centroid rule).
 *   The collapsed rules are not symmetric: their points crowd towards one corner.
 * Expressions are evaluated in parallel (vtkSMPTools, one parser per thread).
 *
 * Output (name OutputArrayName, default "DeRham"), following the storage contract: Degree 0
 * a point array (points used by no tetrahedron get 0), Degree 1 a field data array of E
 * tuples (DECEdges order), Degree 2 a field data array of F tuples (DECTriangles order),
 * Degree 3 a cell array; marked as a primal form of its degree. Output ports 1 and 2 are the
 * edges and triangles with the 1- and 2-forms as cell data (vtkDECVolumeAlgorithm).
 *
 * Errors (return 0, empty output), as vtkDECDeRham: an expression that does not parse, a
 * scalar expression where a vector is needed or the reverse, an evaluation that fails or gives
 * NaN or infinity (naming the element and the point), a division by zero (also of a vector,
 * which VTK 9.2's parser would skip silently), a missing or wrongly shaped input array.
 *
 * @sa vtkDECDeRham vtkDECVolumeExteriorDerivative vtkDECVolumeAlgorithm vtkFunctionParser
 */

#ifndef vtkDECVolumeDeRham_h
#define vtkDECVolumeDeRham_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeAlgorithm.h"

#include <string> // For Expression

class DECFILTERS_EXPORT vtkDECVolumeDeRham : public vtkDECVolumeAlgorithm
{
public:
  static vtkDECVolumeDeRham* New();
  vtkTypeMacro(vtkDECVolumeDeRham, vtkDECVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Degree of the form: 0 (point values), 1 (edge integrals), 2 (triangle fluxes),
   * 3 (tetrahedron integrals). Default 1.
   */
  virtual void SetDegree(int value); // clamped to [0, 3] with a warning
  vtkGetMacro(Degree, int);
  ///@}

  ///@{
  /**
   * The field as a vtkFunctionParser expression in x, y, z (and coords, coordsX, coordsY,
   * coordsZ): scalar for Degrees 0 and 3, vector for 1 and 2.
   * Default "-y*iHat + x*jHat" (rotation about z, curl = 2 kHat, div = 0).
   */
  vtkSetStdStringFromCharMacro(Expression);
  vtkGetCharFromStdStringMacro(Expression);
  ///@}

  ///@{
  /// Use the selected point array instead of the Expression. Default off.
  vtkSetMacro(UseInputArray, bool);
  vtkGetMacro(UseInputArray, bool);
  vtkBooleanMacro(UseInputArray, bool);
  ///@}

  ///@{
  /**
   * Gauss points per direction: n per edge, n x n per triangle, n x n x n per tetrahedron.
   * 1 to 6, default 4.
   */
  virtual void SetQuadraturePoints(int value); // clamped to [1, 6] with a warning
  vtkGetMacro(QuadraturePoints, int);
  ///@}

  ///@{
  /// Name of the output array. Default "DeRham".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECVolumeDeRham();
  ~vtkDECVolumeDeRham() override = default;

  /// Parses the Expression first: a bad one is reported as such, before the grid is read.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkDECVolumeExecution& execution) override;
  bool NeedsMetric() override { return false; }
  /// The point array (with UseInputArray) is read in Execute(): its default depends on Degree.
  bool ReadsInputForm() override { return false; }

  int Degree = 1;
  std::string Expression = "-y*iHat + x*jHat";
  bool UseInputArray = false;
  int QuadraturePoints = 4;
  std::string OutputArrayName = "DeRham";

private:
  vtkDECVolumeDeRham(const vtkDECVolumeDeRham&) = delete;
  void operator=(const vtkDECVolumeDeRham&) = delete;
};

#endif
