// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECGeodesicDistance.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECGeodesicDistance);
