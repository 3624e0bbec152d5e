// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECCurl.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECCurl);
