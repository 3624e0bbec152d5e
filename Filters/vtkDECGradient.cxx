// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECGradient.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECGradient);
