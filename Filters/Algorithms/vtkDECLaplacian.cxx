// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLaplacian.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECLaplacian);


namespace utils = vtkDECFilterUtilities;

vtkDECLaplacian::vtkDECLaplacian()
{
  // Default input: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECLaplacian::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!utils::RequireElement(this, form, utils::Element::Vertex, "the Laplacian acts on 0-forms"))
  {
    return 0;
  }
  this->UpdateProgress(0.2);

  auto& core = complex->GetPrivate();
  utils::LaplaceOptions options;
  options.Formulation = this->Formulation;
  options.Mass = this->Mass;
  options.IntrinsicDelaunay = this->IntrinsicDelaunay;
  utils::LaplaceSystem system;
  std::string error;
  if (!utils::BuildLaplaceSystem(this, core, options, system, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);
  Eigen::MatrixXd result = -(system.Stiffness * form.Values);

  if (!this->Weak)
  {
    vtkIdType first = -1;
    this->WarnNonPositiveMass(
      vtkDECLaplaceSystem::DivideByMass(core, system.Mass, result, first), first, "Laplacian");
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, result, this->OutputArrayName,
    this->Weak ? 2 : 0, this->Weak);
  utils::AddEdgesArray(output, complex);
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay, system.Flips);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECLaplacian::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weak: " << this->Weak << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
