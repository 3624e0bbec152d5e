// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeSharp.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECPropertyRange.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDECVolumeSharp);

vtkDECSetClampedPropertyMacro(vtkDECVolumeSharp, Location, int, TETRAHEDRA, BOTH);

namespace volume = vtkDECVolumeUtilities;

vtkDECVolumeSharp::vtkDECVolumeSharp() = default; // one output port: the vectors

int vtkDECVolumeSharp::Execute(vtkDECVolumeExecution& execution)
{
  const volume::Form& form = execution.Form;
  const char* operation = "sharp acts on primal 1-forms (field data, E tuples in DECEdges order)";
  const char* name = form.Array->GetName() ? form.Array->GetName() : "(unnamed)";
  if (form.Where != volume::Element::Edge)
  {
    vtkErrorMacro(<< operation << ": the input array '" << name << "' is on "
                  << volume::ElementName(form.Where)
                  << "; select a field data array with one tuple per edge (e.g. the output of "
                     "DEC Volume Flat or of the exterior derivative of a point array)");
    return 0;
  }
  if (form.Values.cols() != 1)
  {
    vtkErrorMacro(<< operation << ": the input array '" << name << "' has "
                  << form.Values.cols() << " components; a 1-form has one");
    return 0;
  }
  if (!vtkDECVectorFields::RequireFormKind(this, form.Array, 1, false, operation))
  {
    return 0;
  }
  this->UpdateProgress(0.2);
  auto& core = execution.Complex->GetPrivate();
  const Eigen::MatrixXd cells = volume::WhitneySharpOnTetrahedra(core, form.Values.col(0));
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);
  if (this->Location != VERTICES)
  {
    volume::StoreVectors(execution.Output, /*onCells=*/true, cells, this->OutputArrayName);
  }
  if (this->Location != TETRAHEDRA)
  {
    volume::StoreVectors(
      execution.Output, /*onCells=*/false, volume::AverageOnVertices(core, cells), this->OutputArrayName);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeSharp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Location: " << this->Location << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
