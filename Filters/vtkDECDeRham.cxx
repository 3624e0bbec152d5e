// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDeRham.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECDeRham);
