// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECSharp.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECSharp);
