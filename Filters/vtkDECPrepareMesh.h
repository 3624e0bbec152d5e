// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 3).
#ifndef vtkDECPrepareMesh_h
#define vtkDECPrepareMesh_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECPrepareMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkDECPrepareMesh* New();
  vtkTypeMacro(vtkDECPrepareMesh, vtkPolyDataAlgorithm);

protected:
  vtkDECPrepareMesh() = default;
  ~vtkDECPrepareMesh() override = default;
};
#endif
