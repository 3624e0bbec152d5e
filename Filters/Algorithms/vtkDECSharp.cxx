// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECSharp.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECSharp);

vtkDECSetClampedPropertyMacro(vtkDECSharp, Location, int, TRIANGLES, BOTH);

namespace utils = vtkDECFilterUtilities;
namespace vf = vtkDECVectorFields;

vtkDECSharp::vtkDECSharp() = default;

int vtkDECSharp::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  const char* operation = "sharp acts on primal 1-forms (field data, E tuples in DECEdges order)";
  if (!utils::RequireElement(this, form, utils::Element::Edge, operation) ||
    !vf::RequireComponents(this, form.Array->GetNumberOfComponents(), 1, operation) ||
    !vf::RequireFormKind(this, form.Array, 1, false, operation))
  {
    return 0;
  }
  this->UpdateProgress(0.2);
  auto& core = complex->GetPrivate();
  const vf::Field cells = vf::SharpTriangles(core, form.Values.col(0));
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

void vtkDECSharp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Location: " << this->Location << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
