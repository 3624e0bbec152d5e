// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECFlat_h
#define vtkDECFlat_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECFlat : public vtkPolyDataAlgorithm
{
public:
  static vtkDECFlat* New();
  vtkTypeMacro(vtkDECFlat, vtkPolyDataAlgorithm);

protected:
  vtkDECFlat() = default;
  ~vtkDECFlat() override = default;
};
#endif
