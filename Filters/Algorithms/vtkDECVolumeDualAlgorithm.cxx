// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeDualAlgorithm.h"

#include "vtkDECPropertyRange.h"

vtkDECVolumeDualAlgorithm::vtkDECVolumeDualAlgorithm(int defaultDualType, bool acceptsIncentric)
  : DualType(defaultDualType)
  , AcceptsIncentric(acceptsIncentric)
{
}

vtkDECSetEnumPropertyFromListMacro(
  vtkDECVolumeDualAlgorithm, DualType, this->AcceptedDualTypes());

std::vector<int> vtkDECVolumeDualAlgorithm::AcceptedDualTypes() const
{
  if (this->AcceptsIncentric)
  {
    return { BARYCENTRIC, CIRCUMCENTRIC, vtkDECOptions::Incentric };
  }
  return { BARYCENTRIC, CIRCUMCENTRIC };
}

bool vtkDECVolumeDualAlgorithm::CheckVolumeDualType()
{
  if (this->DualType == vtkDECOptions::Incentric)
  {
    vtkErrorMacro("DualType Incentric is defined on surfaces only (the incenter of a "
                  "triangle); on a grid of tetrahedra use Barycentric (0) or Circumcentric (1)");
    return false;
  }
  return true;
}

void vtkDECVolumeDualAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DualType: " << vtkDECOptions::GetGeometryName(this->DualType) << "\n";
}
