// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECGeodesicDistance_h
#define vtkDECGeodesicDistance_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECGeodesicDistance : public vtkPolyDataAlgorithm
{
public:
  static vtkDECGeodesicDistance* New();
  vtkTypeMacro(vtkDECGeodesicDistance, vtkPolyDataAlgorithm);

protected:
  vtkDECGeodesicDistance() = default;
  ~vtkDECGeodesicDistance() override = default;
};
#endif
