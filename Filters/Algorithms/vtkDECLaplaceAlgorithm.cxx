// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLaplaceAlgorithm.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"

vtkDECSetEnumPropertyMacro(
  vtkDECLaplaceAlgorithm, Mass, MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC, MASS_MIXED);
vtkDECSetEnumPropertyMacro(vtkDECLaplaceAlgorithm, Formulation, BARYCENTRIC_DEC, COTAN);

void vtkDECLaplaceAlgorithm::WarnNonPositiveMass(
  vtkIdType count, vtkIdType first, const char* quantity)
{
  if (count > 0)
  {
    vtkWarningMacro(<< count << " vertices (first: " << first << ") "
                    << vtkDECFilterUtilities::NonPositiveMassAdvice(this->Mass) << "; their "
                    << quantity << " is set to 0");
  }
}

void vtkDECLaplaceAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mass: " << this->Mass << "\n";
  os << indent << "Formulation: " << this->Formulation << "\n";
}
