// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECCurvature.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECCurvature);
