// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECDeRhamMapPrivate.h
 * @brief  private: the de Rham map on the elements of a complex, of a surface or of a volume
 *
 * Not wrapped. The computation behind vtkDECDeRham (surfaces, Degree 0 to 2) and
 * vtkDECVolumeDeRham (tetrahedra, Degree 0 to 3), which differ only in how they read their
 * input and store their output: one implementation keeps the two maps equal on the elements
 * they share (a surface's vertices, edges and triangles are integrated exactly as a volume's).
 *
 * Degree 0: values at the vertices; 1: line integrals of F . dr along the edges (i -> j);
 * 2: fluxes of F through the triangles (i -> j -> k, normal (p_j - p_i) x (p_k - p_i));
 * 3: signed integrals over the tetrahedra (positive for a positively oriented cell). Of an
 * expression, by the rules of vtkDECQuadraturePrivate.h (exact to degree 2n - 1 with n points
 * per direction); of a point array, of its linear interpolant in closed form.
 */

#ifndef vtkDECDeRhamMapPrivate_h
#define vtkDECDeRhamMapPrivate_h

#include "vtkDECComplexPrivate.h"

#include <Eigen/Dense>

#include <string>

class vtkAlgorithm;
class vtkDECExpressionEvaluator;

namespace vtkDECDeRhamMap
{
/// Whether a form of this degree is the integral of a vector field (1, 2) or of a scalar (0, 3).
inline bool IsVectorDegree(int degree)
{
  return degree == 1 || degree == 2;
}

/// "vertex 9", "edge 12 = (3, 7)", "triangle 5 = (1, 2, 4)", "tetrahedron 8 (cell 8) = (...)".
std::string DescribeElement(const vtkDECComplexPrivate& core, int degree, vtkIdType k);

/**
 * The closed-form integrals of the linear interpolant of the point values F (1 column for
 * Degrees 0 and 3, 3 for 1 and 2); vertices outside the complex get 0. False, with the first
 * element whose integral is not finite in `firstBad`, otherwise.
 */
bool IntegrateInterpolant(const vtkDECComplexPrivate& core, int degree, const Eigen::MatrixXd& F,
  Eigen::VectorXd& values, vtkIdType& firstBad);

/**
 * Parse `expression` into `evaluator`; false, with an error on `self` quoting the expression
 * and the parser's complaint, when it is not valid.
 */
bool ParseExpression(
  vtkAlgorithm* self, const std::string& expression, vtkDECExpressionEvaluator& evaluator);

enum class Outcome
{
  Failed,
  Done,
  Aborted
};

/**
 * The de Rham map of `expression` with `points` quadrature points per direction (1 to 6),
 * in parallel (one parser per thread) in blocks between CheckAbort() calls on `self`, with
 * its progress. Failed (reported on `self`): the expression does not parse, gives a scalar
 * where the degree needs a vector (or the reverse), or cannot be evaluated at some
 * quadrature point (the first such element and point are named, with the reason).
 */
Outcome IntegrateExpression(vtkAlgorithm* self, const vtkDECComplexPrivate& core, int degree,
  const std::string& expression, int points, Eigen::VectorXd& values);
}

#endif
