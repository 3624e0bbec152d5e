// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECCurl_h
#define vtkDECCurl_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECCurl : public vtkPolyDataAlgorithm
{
public:
  static vtkDECCurl* New();
  vtkTypeMacro(vtkDECCurl, vtkPolyDataAlgorithm);

protected:
  vtkDECCurl() = default;
  ~vtkDECCurl() override = default;
};
#endif
