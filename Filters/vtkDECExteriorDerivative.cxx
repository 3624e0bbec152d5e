#include "vtkDECExteriorDerivative.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECExteriorDerivative);
