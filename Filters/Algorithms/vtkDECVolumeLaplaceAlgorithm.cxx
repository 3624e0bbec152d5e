// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeLaplaceAlgorithm.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECPropertyRange.h"

vtkDECSetEnumPropertyMacro(vtkDECVolumeLaplaceAlgorithm, Formulation, BARYCENTRIC_DEC, COTAN);

vtkDECVolumeLaplaceAlgorithm::vtkDECVolumeLaplaceAlgorithm(bool acceptsMixedMass)
  : AcceptsMixedMass(acceptsMixedMass)
{
}

vtkDECSetEnumPropertyFromListMacro(
  vtkDECVolumeLaplaceAlgorithm, Mass, this->AcceptedMasses());

std::vector<int> vtkDECVolumeLaplaceAlgorithm::AcceptedMasses() const
{
  if (this->AcceptsMixedMass)
  {
    return { MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC, vtkDECOptions::Mixed };
  }
  return { MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC };
}

bool vtkDECVolumeLaplaceAlgorithm::CheckVolumeMass()
{
  if (this->Mass == vtkDECOptions::Mixed)
  {
    vtkErrorMacro("Mass Mixed (Voronoi areas clamped on obtuse triangles) is defined on "
                  "surfaces only; on a grid of tetrahedra use Barycentric (0) or Circumcentric (1)");
    return false;
  }
  return true;
}

bool vtkDECVolumeLaplaceAlgorithm::GetCoreLaplaceOptions(
  vtkDECLaplaceOptions& options, std::string& error) const
{
  vtkDECFilterUtilities::LaplaceOptions codes;
  codes.Formulation = this->Formulation;
  codes.Mass = this->Mass;
  return vtkDECFilterUtilities::ToCoreOptions(codes, options, error);
}

void vtkDECVolumeLaplaceAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mass: " << vtkDECOptions::GetGeometryName(this->Mass) << "\n";
  os << indent << "Formulation: " << vtkDECOptions::GetGeometryName(this->Formulation) << "\n";
}
