#ifndef vtkDECHodgeStar_h
#define vtkDECHodgeStar_h
#include "DECFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECHodgeStar : public vtkPolyDataAlgorithm
{
public:
  static vtkDECHodgeStar* New();
  vtkTypeMacro(vtkDECHodgeStar, vtkPolyDataAlgorithm);
protected:
  vtkDECHodgeStar() = default;
};
#endif
