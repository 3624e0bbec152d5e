// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECOptions.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDECOptions);

const char* vtkDECOptions::GetGeometryName(int code)
{
  switch (code)
  {
    case Barycentric:
      return "Barycentric";
    case Circumcentric:
      return "Circumcentric";
    case Incentric:
      return "Incentric";
    case Mixed:
      return "Mixed";
    default:
      return "Unknown";
  }
}

bool vtkDECOptions::IsDualType(int code)
{
  return code == Barycentric || code == Circumcentric || code == Incentric;
}

bool vtkDECOptions::IsMass(int code)
{
  return code == Barycentric || code == Circumcentric || code == Mixed;
}

bool vtkDECOptions::IsFormulation(int code)
{
  return code == Barycentric || code == Circumcentric;
}

void vtkDECOptions::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
