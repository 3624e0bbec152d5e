// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECDeRham_h
#define vtkDECDeRham_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECDeRham : public vtkPolyDataAlgorithm
{
public:
  static vtkDECDeRham* New();
  vtkTypeMacro(vtkDECDeRham, vtkPolyDataAlgorithm);

protected:
  vtkDECDeRham() = default;
  ~vtkDECDeRham() override = default;
};
#endif
