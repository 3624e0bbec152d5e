// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDualAlgorithm.h"
#include "vtkDECPropertyRange.h"

vtkDECSetEnumPropertyMacro(vtkDECDualAlgorithm, DualType, BARYCENTRIC, CIRCUMCENTRIC, INCENTRIC);

void vtkDECDualAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DualType: " << vtkDECOptions::GetGeometryName(this->DualType) << " ("
     << this->DualType << ")\n";
}
