// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDivergence.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECDivergence);
