#include "vtkDECAngleDefect.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECAngleDefect);
