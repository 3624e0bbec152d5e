// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDivergence.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECDivergence);


namespace utils = vtkDECFilterUtilities;
namespace vf = vtkDECVectorFields;

vtkDECDivergence::vtkDECDivergence()
{
  // Default input: the active point vectors.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkDECDivergence::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  this->UpdateProgress(0.2);
  Eigen::VectorXd oneForm;
  if (!vf::FlatOfSelected(
        this, core, execution.Form, /*rotate=*/false, "the divergence acts on vector fields", oneForm))
  {
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.5);
  const int starType =
    this->Formulation == COTAN ? vtkDECComplex::Circumcentric : vtkDECComplex::Barycentric;
  Eigen::VectorXd result = vf::WeakDivergence(core, oneForm, starType);
  if (!this->Weak)
  {
    vtkIdType first = -1;
    this->WarnNonPositiveMass(
      vf::DivideByMass(core, this->Mass, result, first), first, "divergence");
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, result, this->OutputArrayName,
    this->Weak ? 2 : 0, this->Weak);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECDivergence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weak: " << this->Weak << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
