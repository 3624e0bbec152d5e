// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECGradient.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECGradient);

vtkDECSetClampedPropertyMacro(vtkDECGradient, Location, int, TRIANGLES, BOTH);

namespace utils = vtkDECFilterUtilities;
namespace vf = vtkDECVectorFields;

vtkDECGradient::vtkDECGradient()
{
  // Default input: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECGradient::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  const char* operation = "the gradient acts on 0-forms (point scalars)";
  if (!utils::RequireElement(this, form, utils::Element::Vertex, operation) ||
    !vf::RequireComponents(this, form.Array->GetNumberOfComponents(), 1, operation))
  {
    return 0;
  }
  this->UpdateProgress(0.2);
  auto& core = complex->GetPrivate();
  const vf::Field cells = vf::GradientTriangles(core, form.Values.col(0));
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);
  vf::StoreVectorsAt(output, complex, core, cells, this->Location, this->OutputArrayName);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECGradient::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Location: " << this->Location << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
