#include "vtkDECHeatSolve.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECHeatSolve);
