// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECExpressionPrivate.h
 * @brief  private: a vtkFunctionParser expression in x, y, z evaluated at points, with every
 *         failure (syntax, division by zero, non-finite value) reported in words
 *
 * Not wrapped. Shared by vtkDECDeRham (surfaces) and vtkDECVolumeDeRham (tetrahedra), so
 * that both accept the same expressions and refuse the same ones with the same messages.
 *
 * The variables are x, y, z, coordsX, coordsY, coordsZ and the vector coords. Two things
 * vtkFunctionParser does not do on its own are done here: a syntax error is told apart from an
 * evaluation error (its Parse() is reached through a subclass), and a vector divided by a zero
 * scalar is an error (VTK 9.2 returns the undivided vector without a word): when the
 * expression divides a vector, a second parser evaluates it with every a / b written
 * a * (1 / (b)), which divides only scalars and so reports a zero divisor.
 */

#ifndef vtkDECExpressionPrivate_h
#define vtkDECExpressionPrivate_h

#include <memory>
#include <string>

/// One parser of one expression, for one thread (a parser is not thread-safe).
class vtkDECExpressionEvaluator
{
public:
  vtkDECExpressionEvaluator();
  ~vtkDECExpressionEvaluator();
  vtkDECExpressionEvaluator(const vtkDECExpressionEvaluator&) = delete;
  void operator=(const vtkDECExpressionEvaluator&) = delete;

  /// Parse; false with `error` when the expression is not valid (or empty).
  bool Initialize(const std::string& expression, std::string& error);

  /**
   * F(p) into out (1 value for scalar results, 3 for vectors); false on
   * failure (Reason() tells why). The result type must have been checked with
   * ResultType(): a result of the other type is an evaluation error here.
   */
  bool Evaluate(const double p[3], bool vector, double out[3]);

  /// The type of F(p): 1 scalar, 3 vector, 0 when the evaluation fails there.
  int ResultType(const double p[3]);

  /// Why the last Evaluate() failed (call right after it).
  std::string Reason(bool vector, const double out[3]) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
