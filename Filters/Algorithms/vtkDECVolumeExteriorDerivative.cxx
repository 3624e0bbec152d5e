// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeExteriorDerivative.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDECVolumeExteriorDerivative);

namespace volume = vtkDECVolumeUtilities;

vtkDECVolumeExteriorDerivative::vtkDECVolumeExteriorDerivative()
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECVolumeExteriorDerivative::Execute(vtkDECVolumeExecution& execution)
{
  auto& core = execution.Complex->GetPrivate();
  const volume::Form& form = execution.Form;
  this->UpdateProgress(0.3);
  Eigen::MatrixXd result;
  volume::Element where = volume::Element::Vertex;
  int degree = 0;
  const bool dual = this->Dual;
  if (!dual && form.Where == volume::Element::Vertex)
  {
    result = core.D0() * form.Values;
    where = volume::Element::Edge;
    degree = 1;
  }
  else if (!dual && form.Where == volume::Element::Edge)
  {
    result = core.D1() * form.Values;
    where = volume::Element::Triangle;
    degree = 2;
  }
  else if (!dual && form.Where == volume::Element::Triangle)
  {
    result = core.D2() * form.Values;
    where = volume::Element::Tetrahedron;
    degree = 3;
  }
  else if (dual && form.Where == volume::Element::Tetrahedron)
  {
    result = core.D2().transpose() * form.Values;
    where = volume::Element::Triangle;
    degree = 1;
  }
  else if (dual && form.Where == volume::Element::Triangle)
  {
    result = -(core.D1().transpose() * form.Values);
    where = volume::Element::Edge;
    degree = 2;
  }
  else if (dual && form.Where == volume::Element::Edge)
  {
    result = core.D0().transpose() * form.Values;
    where = volume::Element::Vertex;
    degree = 3;
  }
  else
  {
    vtkErrorMacro("the input is a " << (dual ? "dual" : "primal") << " 3-form (array on "
                                    << volume::ElementName(form.Where)
                                    << "); its exterior derivative in a volume is zero. Select "
                                    << (dual ? "a cell or field array" : "a point or field array")
                                    << (dual ? "" : ", or turn Dual on for a dual form"));
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  volume::StoreForm(execution.Output, where, result, this->OutputArrayName, degree, dual);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeExteriorDerivative::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dual: " << this->Dual << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
