// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 3).
#ifndef vtkDECTopology_h
#define vtkDECTopology_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECTopology : public vtkPolyDataAlgorithm
{
public:
  static vtkDECTopology* New();
  vtkTypeMacro(vtkDECTopology, vtkPolyDataAlgorithm);

protected:
  vtkDECTopology() = default;
  ~vtkDECTopology() override = default;
};
#endif
