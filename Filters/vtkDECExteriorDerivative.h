#ifndef vtkDECExteriorDerivative_h
#define vtkDECExteriorDerivative_h
#include "DECFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECExteriorDerivative : public vtkPolyDataAlgorithm
{
public:
  static vtkDECExteriorDerivative* New();
  vtkTypeMacro(vtkDECExteriorDerivative, vtkPolyDataAlgorithm);
protected:
  vtkDECExteriorDerivative() = default;
};
#endif
