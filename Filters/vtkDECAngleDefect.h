#ifndef vtkDECAngleDefect_h
#define vtkDECAngleDefect_h
#include "DECFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECAngleDefect : public vtkPolyDataAlgorithm
{
public:
  static vtkDECAngleDefect* New();
  vtkTypeMacro(vtkDECAngleDefect, vtkPolyDataAlgorithm);
protected:
  vtkDECAngleDefect() = default;
};
#endif
