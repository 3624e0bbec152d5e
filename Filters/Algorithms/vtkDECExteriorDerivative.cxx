// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECExteriorDerivative.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECExteriorDerivative);

namespace utils = vtkDECFilterUtilities;

vtkDECExteriorDerivative::vtkDECExteriorDerivative()
{
  this->SetNumberOfOutputPorts(2); // port 1: the 1-forms on the edges
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECExteriorDerivative::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  this->UpdateProgress(0.3);
  auto& core = complex->GetPrivate();
  if (this->Dual && core.MeshDefects().OrientationConflicts > 0)
  {
    // Dual cells take their orientation from the triangles around them.
    const vtkIdType e = core.MeshDefects().FirstOrientationConflict;
    vtkErrorMacro("the dual derivative needs consistently oriented triangles; edge "
      << e << " = (" << core.Edges[e][0] << ", " << core.Edges[e][1]
      << ") is crossed twice the same way. Orient the mesh with DECPrepareMesh "
         "(OrientConsistently) first");
    return 0;
  }
  Eigen::MatrixXd result;
  utils::Element where;
  int degree;
  if (!this->Dual && form.Where == utils::Element::Vertex)
  {
    result = core.D0() * form.Values;
    where = utils::Element::Edge;
    degree = 1;
  }
  else if (!this->Dual && form.Where == utils::Element::Edge)
  {
    result = core.D1() * form.Values;
    where = utils::Element::Triangle;
    degree = 2;
  }
  else if (this->Dual && form.Where == utils::Element::Triangle)
  {
    result = core.D1().transpose() * form.Values;
    where = utils::Element::Edge;
    degree = 1;
  }
  else if (this->Dual && form.Where == utils::Element::Edge)
  {
    result = -(core.D0().transpose() * form.Values);
    where = utils::Element::Vertex;
    degree = 2;
  }
  else
  {
    vtkErrorMacro("the input is a " << (this->Dual ? "dual" : "primal")
                                    << " 2-form (array on " << utils::ElementName(form.Where)
                                    << "); its exterior derivative on a surface is zero. Select "
                                    << (this->Dual ? "a cell or field array"
                                                   : "a point or field array")
                                    << (this->Dual ? "" : ", or turn Dual on for a dual form"));
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  utils::StoreForm(output, complex, where, result, this->OutputArrayName, degree, this->Dual);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECExteriorDerivative::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dual: " << this->Dual << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
