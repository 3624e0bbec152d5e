#include "vtkDECHodgeStar.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECHodgeStar);
