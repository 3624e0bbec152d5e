// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECEdgeMesh.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECEdgeMesh);
