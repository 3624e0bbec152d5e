// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECCurvature_h
#define vtkDECCurvature_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECCurvature : public vtkPolyDataAlgorithm
{
public:
  static vtkDECCurvature* New();
  vtkTypeMacro(vtkDECCurvature, vtkPolyDataAlgorithm);

protected:
  vtkDECCurvature() = default;
  ~vtkDECCurvature() override = default;
};
#endif
