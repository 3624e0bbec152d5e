// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECSharp_h
#define vtkDECSharp_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECSharp : public vtkPolyDataAlgorithm
{
public:
  static vtkDECSharp* New();
  vtkTypeMacro(vtkDECSharp, vtkPolyDataAlgorithm);

protected:
  vtkDECSharp() = default;
  ~vtkDECSharp() override = default;
};
#endif
