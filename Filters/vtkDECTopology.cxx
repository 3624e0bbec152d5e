// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECTopology.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECTopology);
