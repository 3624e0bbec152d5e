// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECHodgeDecomposition_h
#define vtkDECHodgeDecomposition_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECHodgeDecomposition : public vtkPolyDataAlgorithm
{
public:
  static vtkDECHodgeDecomposition* New();
  vtkTypeMacro(vtkDECHodgeDecomposition, vtkPolyDataAlgorithm);

protected:
  vtkDECHodgeDecomposition() = default;
  ~vtkDECHodgeDecomposition() override = default;
};
#endif
