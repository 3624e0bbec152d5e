// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECExteriorDerivative
 * @brief   exterior derivative d of a primal or dual k-form on a triangle mesh
 *
 * The degree of the input form follows from where it is stored (see
 * docs/conventions.md):
 *
 * | Dual | input array          | input form   | output                         |
 * |------|----------------------|--------------|--------------------------------|
 * | off  | point data           | primal 0     | d0 u: primal 1-form, field data (E tuples) |
 * | off  | field data, E tuples | primal 1     | d1 u: primal 2-form, cell data |
 * | on   | cell data            | dual 0       | d1^T u: dual 1-form, field data |
 * | on   | field data, E tuples | dual 1       | -d0^T u: dual 2-form, point data |
 *
 * d0 = boundary1^T and d1 = boundary2^T are integer matrices, so d1 d0 = 0
 * exactly. Dual cells are oriented by the primal orientation (the dual edge of
 * e crosses it from right to left; dual 2-cells turn like the triangles), which
 * gives the dual derivative (-1)^k d_(1-k)^T. With this choice
 * *0^-1 (-d0^T) *1 d0 is the analyst's-sign Laplacian of vtkDECLaplacian. On a
 * mesh with boundary the dual cells of boundary vertices are open; the dual
 * derivative ignores the missing boundary pieces (natural boundary condition).
 *
 * A 2-form (or a dual 2-form) has derivative zero on a surface: the filter
 * reports an error instead of writing zeros. Every component of a
 * multi-component array is differentiated separately. The output array
 * (default name "ExteriorDerivative") carries vtkDECComplex::FORM_DEGREE() and
 * FORM_IS_DUAL(); point and cell outputs become the active attribute.
 *
 * @sa vtkDECComplex vtkDECHodgeStar
 */

#ifndef vtkDECExteriorDerivative_h
#define vtkDECExteriorDerivative_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECExteriorDerivative : public vtkDECAlgorithm
{
public:
  static vtkDECExteriorDerivative* New();
  vtkTypeMacro(vtkDECExteriorDerivative, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Treat the input as a dual form and apply the dual derivative. Default off.
  vtkSetMacro(Dual, bool);
  vtkGetMacro(Dual, bool);
  vtkBooleanMacro(Dual, bool);
  ///@}

  ///@{
  /// Name of the output array. Default "ExteriorDerivative".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECExteriorDerivative();
  ~vtkDECExteriorDerivative() override = default;

  int Execute(vtkDECExecution& execution) override;
  // d is topological: no metric needed, zero-area triangles are fine.
  bool NeedsMetric() override { return false; }

  bool Dual = false;
  std::string OutputArrayName = "ExteriorDerivative";

private:
  vtkDECExteriorDerivative(const vtkDECExteriorDerivative&) = delete;
  void operator=(const vtkDECExteriorDerivative&) = delete;
};

#endif
