#ifndef vtkDECDualMesh_h
#define vtkDECDualMesh_h
#include "DECFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECDualMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkDECDualMesh* New();
  vtkTypeMacro(vtkDECDualMesh, vtkPolyDataAlgorithm);
protected:
  vtkDECDualMesh() = default;
};
#endif
