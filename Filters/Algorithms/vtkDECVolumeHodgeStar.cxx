// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeHodgeStar.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkDECVolumeHodgeStar);

namespace volume = vtkDECVolumeUtilities;

vtkDECVolumeHodgeStar::vtkDECVolumeHodgeStar()
  : vtkDECVolumeDualAlgorithm(CIRCUMCENTRIC, /*acceptsIncentric=*/true)
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECVolumeHodgeStar::Execute(vtkDECVolumeExecution& execution)
{
  if (!this->CheckVolumeDualType())
  {
    return 0;
  }
  auto& core = execution.Complex->GetPrivate();
  const volume::Form& form = execution.Form;
  vtkInformation* info = form.Array->GetInformation();
  if (info->Has(vtkDECComplex::FORM_IS_DUAL()) &&
    (info->Get(vtkDECComplex::FORM_IS_DUAL()) != 0) != this->Inverse)
  {
    vtkWarningMacro("array '" << form.Array->GetName() << "' is marked as a "
                              << (this->Inverse ? "primal" : "dual") << " form but Inverse is "
                              << (this->Inverse ? "on" : "off"));
  }
  this->UpdateProgress(0.3);

  // The primal degree is where the form lives; the dual one is its complement in 3.
  const int primalDegree = volume::Degree(form.Where);
  const std::vector<double>& star = core.VolumeStar(primalDegree, this->DualType);
  Eigen::MatrixXd result = form.Values;
  vtkIdType singular = 0, firstSingular = -1;
  for (Eigen::Index i = 0; i < result.rows(); ++i)
  {
    if (!this->Inverse)
    {
      result.row(i) *= star[i];
    }
    else if (star[i] != 0.0)
    {
      result.row(i) /= star[i];
    }
    else
    {
      // Isolated points have *0 = 0 and no form to recover: not worth a warning.
      if (!(form.Where == volume::Element::Vertex && !core.VertexIsReferenced[i]) &&
        singular++ == 0)
      {
        firstSingular = i;
      }
      result.row(i).setZero();
    }
  }
  if (singular > 0)
  {
    vtkWarningMacro(<< singular << " " << volume::ElementName(form.Where) << " (first: "
                    << firstSingular << ") have a zero "
                    << vtkDECOptions::GetGeometryName(this->DualType)
                    << " Hodge star; the inverse is undefined there and set to 0");
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  const int degree = this->Inverse ? primalDegree : 3 - primalDegree;
  volume::StoreForm(execution.Output, form.Where, result, this->OutputArrayName, degree,
    !this->Inverse);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeHodgeStar::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Inverse: " << this->Inverse << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
