// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 3).
#ifndef vtkDECEdgeMesh_h
#define vtkDECEdgeMesh_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECEdgeMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkDECEdgeMesh* New();
  vtkTypeMacro(vtkDECEdgeMesh, vtkPolyDataAlgorithm);

protected:
  vtkDECEdgeMesh() = default;
  ~vtkDECEdgeMesh() override = default;
};
#endif
