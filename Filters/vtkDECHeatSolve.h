#ifndef vtkDECHeatSolve_h
#define vtkDECHeatSolve_h
#include "DECFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECHeatSolve : public vtkPolyDataAlgorithm
{
public:
  static vtkDECHeatSolve* New();
  vtkTypeMacro(vtkDECHeatSolve, vtkPolyDataAlgorithm);
protected:
  vtkDECHeatSolve() = default;
};
#endif
