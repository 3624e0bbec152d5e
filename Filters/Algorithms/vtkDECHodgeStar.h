// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECHodgeStar
 * @brief   diagonal Hodge star: primal k-form to dual (2-k)-form, or back with Inverse
 *
 * The stars are diagonal, built from the dual complex of the chosen DualType
 * (see docs/conventions.md):
 *
 *     *0 = |dual cell of v|        (point data  -> point data, dual 2-form)
 *     *1 = |dual edge| / |edge|    (field data  -> field data, dual 1-form)
 *     *2 = 1 / |triangle|          (cell data   -> cell data,  dual 0-form)
 *
 * A dual form is stored on the primal element it is dual to
 * (docs/conventions.md), so the output lives where the input lives. With Inverse the input is read as a dual form
 * and divided by the same diagonal, giving the primal form back
 * (*^-1 * = identity). For Circumcentric the stars are signed: *1 is
 * (cot a + cot b)/2, negative on non-Delaunay edges, and zero on an edge whose
 * opposite angles sum to pi; the inverse is not defined there, the filter
 * writes 0 and warns with the count and the first such element.
 *
 * The mesh needs a metric: a zero-area triangle is an error. The output array
 * (default "HodgeStar") carries vtkDECComplex::FORM_DEGREE() (2 - k, or k with
 * Inverse) and FORM_IS_DUAL(). When the input carries FORM_IS_DUAL and it
 * contradicts Inverse, a warning says so.
 *
 * DualType (vtkDECDualAlgorithm): dual vertices at barycenters, circumcenters
 * or incenters. Default CIRCUMCENTRIC.
 *
 * @sa vtkDECComplex vtkDECExteriorDerivative vtkDECDualMesh
 */

#ifndef vtkDECHodgeStar_h
#define vtkDECHodgeStar_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECComplex.h"    // For DualTypes
#include "vtkDECDualAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECHodgeStar : public vtkDECDualAlgorithm
{
public:
  static vtkDECHodgeStar* New();
  vtkTypeMacro(vtkDECHodgeStar, vtkDECDualAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Map a dual form back to the primal one (*^-1). Default off.
  vtkSetMacro(Inverse, bool);
  vtkGetMacro(Inverse, bool);
  vtkBooleanMacro(Inverse, bool);
  ///@}

  ///@{
  /// Name of the output array. Default "HodgeStar".
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDECHodgeStar();
  ~vtkDECHodgeStar() override = default;

  int Execute(vtkDECExecution& execution) override;

  bool Inverse = false;
  std::string OutputArrayName = "HodgeStar";

private:
  vtkDECHodgeStar(const vtkDECHodgeStar&) = delete;
  void operator=(const vtkDECHodgeStar&) = delete;
};

#endif
