// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECGradient_h
#define vtkDECGradient_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECGradient : public vtkPolyDataAlgorithm
{
public:
  static vtkDECGradient* New();
  vtkTypeMacro(vtkDECGradient, vtkPolyDataAlgorithm);

protected:
  vtkDECGradient() = default;
  ~vtkDECGradient() override = default;
};
#endif
