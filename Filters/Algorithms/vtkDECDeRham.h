// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDeRham
 * @brief   de Rham map: discretise a continuous 0-, 1- or 2-form on a triangle mesh
 *
 * The de Rham map integrates a smooth form over the primal elements:
 *
 *     Degree 0:  u_v = f(x_v)                          at every vertex v
 *     Degree 1:  w_e = integral over e of F . dr       on every edge e = (i, j), i < j
 *     Degree 2:  q_t = integral over t of F . n dA     on every triangle t = (a, b, c)
 *
 * Edges run i -> j (the DECEdges orientation); the normal of triangle (a, b, c)
 * is its own orientation normal (b - a) x (c - a) / |(b - a) x (c - a)|, so
 * reversing a triangle's vertex order flips the sign of its flux. With these
 * orientations Stokes' theorem holds exactly in the discrete sense: d0 of the
 * 0-form of phi is the 1-form of grad phi, and d1 of the 1-form of F is the
 * 2-form of curl F, up to quadrature error (none at all when the quadrature is
 * exact for the integrands).
 *
 * The field is either an Expression in x, y, z (vtkFunctionParser, the syntax
 * of ParaView's Calculator with the classic parser: iHat, jHat, kHat, "."
 * for the dot product, cross(), mag(), norm(), sin(), exp(), ^, ...; the point
 * is also available as the vector "coords" and the scalars coordsX, coordsY,
 * coordsZ) or, with UseInputArray, the point array selected with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 * name), interpolated linearly along each edge and over each triangle (the
 * integrals of the interpolant are then computed in closed form, exactly).
 * Degree 0 needs a scalar expression (a 1-component array), Degrees 1 and 2 a
 * vector expression (a 3-component array).
 *
 * Quadrature (QuadraturePoints = n, 1 to 6, default 4):
 * - edges: n-point Gauss-Legendre, exact for polynomials of degree <= 2n - 1
 *   along the edge (nodes and weights hard-coded to 21 digits);
 * - triangles: the collapsed (Duffy / Stroud conical product) rule with n x n
 *   points, n-point Gauss-Jacobi (weight 1 - u) times n-point Gauss-Legendre,
 *   exact for polynomials of total degree <= 2n - 1 (n = 1 is the centroid
 *   rule). It is not symmetric: its points crowd towards corner b.
 * Affine maps keep polynomial degree, so "degree" means the degree of F . t
 * (or F . n) as a polynomial in x, y, z. Expressions are evaluated in parallel
 * (vtkSMPTools, one parser per thread).
 *
 * Output (name OutputArrayName, default "DeRham"), following the form-storage
 * contract of vtkDECComplex: Degree 0 a point array (primal 0-form; isolated
 * points get 0), Degree 1 a field-data array with one tuple per edge in
 * DECEdges order (primal 1-form; "DECEdges" is added), Degree 2 a cell array
 * on the triangles (primal 2-form; verts and lines get 0). Errors (return 0,
 * empty output): an expression that does not parse, a scalar expression where
 * a vector is needed or the reverse, an evaluation that fails or gives NaN or
 * infinity (naming the element), a missing or wrongly sized input array. A
 * division by zero is an error wherever it happens, also when a vector is
 * divided (VTK 9.2's parser then skips the division silently, so x*iHat/0
 * would give x*iHat): an expression that divides a vector is also evaluated,
 * at every point, with each a / b written a * (1 / (b)), only to check that
 * no divisor is 0; the values come from the expression as written.
 *
 * @sa vtkDECComplex vtkDECExteriorDerivative vtkArrayCalculator vtkFunctionParser
 */

#ifndef vtkDECDeRham_h
#define vtkDECDeRham_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"

#include <string> // For Expression

class DECFILTERS_EXPORT vtkDECDeRham : public vtkDECAlgorithm
{
public:
  static vtkDECDeRham* New();
  vtkTypeMacro(vtkDECDeRham, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Degree of the form: 0 (point values), 1 (edge integrals), 2 (triangle fluxes). Default 1.
  virtual void SetDegree(int value); // clamped to [0, 2] with a warning
  vtkGetMacro(Degree, int);
  ///@}

  ///@{
  /**
   * The field as a vtkFunctionParser expression in x, y, z (and coords,
   * coordsX, coordsY, coordsZ): scalar for Degree 0, vector for 1 and 2.
   * Default "-y*iHat + x*jHat" (rotation about z, curl = 2 kHat).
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
  /// Gauss points per edge (n) and per triangle direction (n x n points). 1 to 6, default 4.
  virtual void SetQuadraturePoints(int value); // clamped to [1, 6] with a warning
  vtkGetMacro(QuadraturePoints, int);
  ///@}

  ///@{
  /// Name of the output array. Default "DeRham".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECDeRham();
  ~vtkDECDeRham() override = default;

  /// Parses the Expression first: a bad one is reported as such, before the mesh is read.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkDECExecution& execution) override;
  bool NeedsMetric() override { return false; }
  bool ReadsInputForm() override { return this->UseInputArray; }

  int Degree = 1;
  std::string Expression = "-y*iHat + x*jHat";
  bool UseInputArray = false;
  int QuadraturePoints = 4;
  std::string OutputArrayName = "DeRham";

private:
  vtkDECDeRham(const vtkDECDeRham&) = delete;
  void operator=(const vtkDECDeRham&) = delete;
};

#endif
