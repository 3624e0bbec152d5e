// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPrepareMesh.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECPrepareMesh);
