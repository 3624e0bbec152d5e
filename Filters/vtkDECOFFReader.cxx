// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECOFFReader.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkDECOFFReader);
