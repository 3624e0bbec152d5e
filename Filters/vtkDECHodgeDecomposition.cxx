// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHodgeDecomposition.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECHodgeDecomposition);
