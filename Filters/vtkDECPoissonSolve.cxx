// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPoissonSolve.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECPoissonSolve);
