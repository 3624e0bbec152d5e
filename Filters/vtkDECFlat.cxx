// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECFlat.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECFlat);
