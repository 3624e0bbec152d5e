// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 4).
#ifndef vtkDECPoissonSolve_h
#define vtkDECPoissonSolve_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECPoissonSolve : public vtkPolyDataAlgorithm
{
public:
  static vtkDECPoissonSolve* New();
  vtkTypeMacro(vtkDECPoissonSolve, vtkPolyDataAlgorithm);

protected:
  vtkDECPoissonSolve() = default;
  ~vtkDECPoissonSolve() override = default;
};
#endif
