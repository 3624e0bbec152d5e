// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeDeRham.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECDeRhamMapPrivate.h"
#include "vtkDECExpressionPrivate.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <string>

vtkStandardNewMacro(vtkDECVolumeDeRham);

vtkDECSetClampedPropertyMacro(vtkDECVolumeDeRham, Degree, int, 0, 3);
vtkDECSetClampedPropertyMacro(vtkDECVolumeDeRham, QuadraturePoints, int, 1, 6);

// The map itself (the expression, the quadrature, the interpolant) is shared with vtkDECDeRham
// in vtkDECDeRhamMapPrivate; this filter reads the grid and stores the form.
namespace
{
namespace map = vtkDECDeRhamMap;
namespace volume = vtkDECVolumeUtilities;
using Core = vtkDECComplexPrivate;
using map::IsVectorDegree;

/// The point array the map integrates with UseInputArray; false with `error`.
bool ReadPointArray(vtkInformation* arrayInfo, vtkUnstructuredGrid* input, vtkDECComplex* complex,
  int degree, volume::Form& form, std::string& error)
{
  const bool named = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()) &&
    arrayInfo->Get(vtkDataObject::FIELD_NAME()) && *arrayInfo->Get(vtkDataObject::FIELD_NAME());
  if (named)
  {
    return volume::ReadSelectedForm(arrayInfo, input, complex, form, error);
  }
  // The default: the active point vectors (Degrees 1, 2) or scalars (0, 3).
  vtkDataArray* active = IsVectorDegree(degree) ? input->GetPointData()->GetVectors()
                                                : input->GetPointData()->GetScalars();
  if (!active)
  {
    error = std::string("UseInputArray is on, no input array is selected and the grid has no "
                        "active point ") +
      (IsVectorDegree(degree) ? "vectors" : "scalars") +
      ": pick the point array as the filter's Input Array (in Python: "
      "SetInputArrayToProcess(0, 0, 0, 0, name))";
    return false;
  }
  return volume::ReadForm(active, vtkDataObject::FIELD_ASSOCIATION_POINTS, complex, form, error);
}

/// The de Rham map of the point array (its linear interpolant); false on an error, reported.
bool IntegrateInputArray(vtkDECVolumeDeRham* self, vtkDECVolumeExecution& execution,
  Eigen::VectorXd& values)
{
  const int degree = self->GetDegree();
  vtkDECComplex* complex = execution.Complex;
  const Core& core = complex->GetPrivate();
  volume::Form form;
  std::string error;
  if (!ReadPointArray(self->GetInputArrayInformation(0), execution.Input, complex, degree, form,
        error))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  const std::string name = form.Array->GetName() ? form.Array->GetName() : "(unnamed)";
  if (form.Where != volume::Element::Vertex)
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map interpolates a point array; '" << name
                                  << "' is on " << volume::ElementName(form.Where));
    return false;
  }
  const int needed = IsVectorDegree(degree) ? 3 : 1;
  if (form.Values.cols() != needed)
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of degree " << degree << " needs a "
                                  << needed << "-component point array; '" << name << "' has "
                                  << form.Values.cols());
    return false;
  }
  vtkIdType bad = -1;
  if (!map::IntegrateInterpolant(core, degree, form.Values, values, bad))
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of '" << name << "' is not finite on "
                                  << map::DescribeElement(core, degree, bad));
    return false;
  }
  return true;
}
}

vtkDECVolumeDeRham::vtkDECVolumeDeRham()
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
}

int vtkDECVolumeDeRham::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Parse before touching the grid: a bad expression is reported as such.
  vtkDECExpressionEvaluator evaluator;
  if (!this->UseInputArray && !map::ParseExpression(this, this->Expression, evaluator))
  {
    for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
    {
      if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
      {
        output->Initialize();
      }
    }
    return 0;
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkDECVolumeDeRham::Execute(vtkDECVolumeExecution& execution)
{
  const int degree = this->Degree;
  const Core& core = execution.Complex->GetPrivate();
  Eigen::VectorXd values;
  const map::Outcome outcome = this->UseInputArray
    ? (IntegrateInputArray(this, execution, values) ? map::Outcome::Done : map::Outcome::Failed)
    : map::IntegrateExpression(
        this, core, degree, this->Expression, this->QuadraturePoints, values);
  if (outcome == map::Outcome::Aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  if (outcome == map::Outcome::Failed)
  {
    return 0;
  }
  const volume::Element where[4] = { volume::Element::Vertex, volume::Element::Edge,
    volume::Element::Triangle, volume::Element::Tetrahedron };
  volume::StoreForm(execution.Output, where[degree], values, this->OutputArrayName, degree, false);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeDeRham::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Degree: " << this->Degree << "\n";
  os << indent << "Expression: " << this->Expression << "\n";
  os << indent << "UseInputArray: " << this->UseInputArray << "\n";
  os << indent << "QuadraturePoints: " << this->QuadraturePoints << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
