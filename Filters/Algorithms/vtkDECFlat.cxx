// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECFlat.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECFlat);

namespace utils = vtkDECFilterUtilities;
namespace vf = vtkDECVectorFields;

vtkDECFlat::vtkDECFlat()
{
  this->SetNumberOfOutputPorts(2); // port 1: the 1-forms on the edges
  // Default input: the active point vectors.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkDECFlat::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  this->UpdateProgress(0.2);
  Eigen::VectorXd oneForm;
  if (!vf::FlatOfSelected(this, complex->GetPrivate(), execution.Form, /*rotate=*/false,
        "flat acts on vector fields", oneForm))
  {
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.8);
  utils::StoreForm(output, complex, utils::Element::Edge, oneForm, this->OutputArrayName, 1, false);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECFlat::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
