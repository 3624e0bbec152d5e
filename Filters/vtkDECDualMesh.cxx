#include "vtkDECDualMesh.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECDualMesh);
