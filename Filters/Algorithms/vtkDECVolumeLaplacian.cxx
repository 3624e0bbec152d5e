// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeLaplacian.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkDECVolumeLaplacian);


namespace volume = vtkDECVolumeUtilities;

vtkDECVolumeLaplacian::vtkDECVolumeLaplacian()
  : vtkDECVolumeLaplaceAlgorithm(/*acceptsMixedMass=*/true)
{
  // Default input: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECVolumeLaplacian::Execute(vtkDECVolumeExecution& execution)
{
  if (!this->CheckVolumeMass())
  {
    return 0;
  }
  const volume::Form& form = execution.Form;
  if (form.Where != volume::Element::Vertex)
  {
    vtkErrorMacro("the Laplacian acts on 0-forms (point data); array '"
      << form.Array->GetName() << "' lives on " << volume::ElementName(form.Where)
      << ": select a point array");
    return 0;
  }
  auto& core = execution.Complex->GetPrivate();
  this->UpdateProgress(0.2);
  const std::vector<double>& star1 = core.VolumeStar(1, this->Formulation);
  const Eigen::VectorXd weights =
    Eigen::Map<const Eigen::VectorXd>(star1.data(), static_cast<Eigen::Index>(star1.size()));
  const vtkDECComplexPrivate::SparseMatrix stiffness = core.Stiffness(weights);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);
  Eigen::MatrixXd result = -(stiffness * form.Values);
  if (!this->Weak)
  {
    const std::vector<double>& star0 = core.VolumeStar(0, this->Mass);
    vtkIdType first = -1;
    const vtkIdType nonPositive = vtkDECLaplaceSystem::DivideByMass(core,
      Eigen::Map<const Eigen::VectorXd>(star0.data(), static_cast<Eigen::Index>(star0.size())),
      result, first);
    if (nonPositive > 0)
    {
      vtkWarningMacro(<< nonPositive << " vertices (first: " << first
                      << ") have a non-positive circumcentric dual volume (their Voronoi cells "
                         "turn inside out next to badly shaped tetrahedra); their Laplacian is "
                         "set to 0. Use the Barycentric mass (the default), which is positive");
    }
  }
  volume::StoreForm(execution.Output, volume::Element::Vertex, result, this->OutputArrayName,
    this->Weak ? 3 : 0, this->Weak);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeLaplacian::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weak: " << this->Weak << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
