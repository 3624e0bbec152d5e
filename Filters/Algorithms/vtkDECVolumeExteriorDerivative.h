// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeExteriorDerivative
 * @brief   exterior derivative d of a primal or dual k-form on a grid of tetrahedra
 *
 * The degree of the input form follows from where it is stored (docs/conventions.md,
 * "Volumes"):
 *
 * | Dual | input array          | input form | output                                   |
 * |------|----------------------|------------|------------------------------------------|
 * | off  | point data           | primal 0   | d0 u: primal 1-form, field data (E tuples) |
 * | off  | field data, E tuples | primal 1   | d1 u: primal 2-form, field data (F tuples) |
 * | off  | field data, F tuples | primal 2   | d2 u: primal 3-form, cell data           |
 * | on   | cell data            | dual 0     | d2^T u: dual 1-form, field data (F tuples) |
 * | on   | field data, F tuples | dual 1     | -d1^T u: dual 2-form, field data (E tuples) |
 * | on   | field data, E tuples | dual 2     | d0^T u: dual 3-form, point data          |
 *
 * d_k = boundary_(k+1)^T are integer matrices, so d1 d0 = 0 and d2 d1 = 0 exactly. The dual
 * derivative of a dual k-form is (-1)^k d_(2-k)^T, the surfaces' rule one dimension up. A
 * 3-form (primal or dual) has derivative zero: the filter reports an error instead of writing
 * zeros. Every component is differentiated separately. The output array (default
 * "ExteriorDerivative") carries FORM_DEGREE() and FORM_IS_DUAL(). Output ports 1 and 2 are the
 * edges and the triangles with the 1- and 2-forms as cell data (vtkDECVolumeAlgorithm).
 *
 * @sa vtkDECVolumeAlgorithm vtkDECExteriorDerivative
 */

#ifndef vtkDECVolumeExteriorDerivative_h
#define vtkDECVolumeExteriorDerivative_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECVolumeAlgorithm.h"

#include <string> // For std::string

class DECFILTERS_EXPORT vtkDECVolumeExteriorDerivative : public vtkDECVolumeAlgorithm
{
public:
  static vtkDECVolumeExteriorDerivative* New();
  vtkTypeMacro(vtkDECVolumeExteriorDerivative, vtkDECVolumeAlgorithm);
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
  vtkDECVolumeExteriorDerivative();
  ~vtkDECVolumeExteriorDerivative() override = default;

  int Execute(vtkDECVolumeExecution& execution) override;
  bool NeedsMetric() override { return false; }

  bool Dual = false;
  std::string OutputArrayName = "ExteriorDerivative";

private:
  vtkDECVolumeExteriorDerivative(const vtkDECVolumeExteriorDerivative&) = delete;
  void operator=(const vtkDECVolumeExteriorDerivative&) = delete;
};

#endif
