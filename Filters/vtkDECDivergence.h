// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECDivergence_h
#define vtkDECDivergence_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECDivergence : public vtkPolyDataAlgorithm
{
public:
  static vtkDECDivergence* New();
  vtkTypeMacro(vtkDECDivergence, vtkPolyDataAlgorithm);

protected:
  vtkDECDivergence() = default;
  ~vtkDECDivergence() override = default;
};
#endif
