// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDeRham.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECDeRhamMapPrivate.h"
#include "vtkDECExpressionPrivate.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <string>

vtkStandardNewMacro(vtkDECDeRham);

vtkDECSetClampedPropertyMacro(vtkDECDeRham, Degree, int, 0, 2);
vtkDECSetClampedPropertyMacro(vtkDECDeRham, QuadraturePoints, int, 1, 6);

// The map itself (the expression, the quadrature, the interpolant) is shared with
// vtkDECVolumeDeRham in vtkDECDeRhamMapPrivate; this filter reads the surface and stores the form.
namespace
{
namespace map = vtkDECDeRhamMap;
namespace utils = vtkDECFilterUtilities;
using Core = vtkDECComplexPrivate;

/// The de Rham map of the selected point array (its linear interpolant); false on an error,
/// reported.
bool IntegrateInputArray(
  vtkDECDeRham* self, const Core& core, const utils::InputForm& form, Eigen::VectorXd& values)
{
  const int degree = self->GetDegree();
  if (!utils::RequireElement(
        self, form, utils::Element::Vertex, "the de Rham map interpolates a point array"))
  {
    return false;
  }
  const int needed = degree > 0 ? 3 : 1;
  if (form.Values.cols() != needed)
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of degree " << degree << " needs a "
                                  << needed << "-component point array; '"
                                  << form.Array->GetName() << "' has " << form.Values.cols());
    return false;
  }
  vtkIdType bad = -1;
  if (!map::IntegrateInterpolant(core, degree, form.Values, values, bad))
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of '" << form.Array->GetName()
                                  << "' is not finite on "
                                  << map::DescribeElement(core, degree, bad));
    return false;
  }
  return true;
}
}

vtkDECDeRham::vtkDECDeRham()
{
  this->SetNumberOfOutputPorts(2); // port 1: the 1-forms on the edges
  // Default input array (used with UseInputArray): the active point vectors.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkDECDeRham::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Parse before touching the mesh: a bad expression is reported as such (on every rank alike).
  vtkDECExpressionEvaluator evaluator;
  if (!this->UseInputArray && !map::ParseExpression(this, this->Expression, evaluator))
  {
    if (vtkPolyData* output = vtkPolyData::GetData(outputVector, 0))
    {
      output->Initialize();
    }
    return 0;
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkDECDeRham::Execute(vtkDECExecution& execution)
{
  const int degree = this->Degree;
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const Core& core = complex->GetPrivate();
  Eigen::VectorXd values;
  const map::Outcome outcome = this->UseInputArray
    ? (IntegrateInputArray(this, core, execution.Form, values) ? map::Outcome::Done
                                                               : map::Outcome::Failed)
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
  const utils::Element element = degree == 0
    ? utils::Element::Vertex
    : (degree == 1 ? utils::Element::Edge : utils::Element::Triangle);
  utils::StoreForm(output, complex, element, values, this->OutputArrayName, degree, false);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECDeRham::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Degree: " << this->Degree << "\n";
  os << indent << "Expression: " << this->Expression << "\n";
  os << indent << "UseInputArray: " << this->UseInputArray << "\n";
  os << indent << "QuadraturePoints: " << this->QuadraturePoints << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
