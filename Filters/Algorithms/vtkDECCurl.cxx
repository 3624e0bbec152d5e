// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECCurl.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECCurl);

vtkDECSetClampedPropertyMacro(vtkDECCurl, Location, int, TRIANGLES, VERTICES);

namespace utils = vtkDECFilterUtilities;
namespace vf = vtkDECVectorFields;

vtkDECCurl::vtkDECCurl()
{
  // Default input: the active point vectors.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkDECCurl::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const bool atVertices = this->Location == VERTICES;
  this->UpdateProgress(0.2);
  Eigen::VectorXd oneForm;
  if (!vf::FlatOfSelected(
        this, core, execution.Form, /*rotate=*/atVertices, "the curl acts on vector fields", oneForm))
  {
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.5);
  if (atVertices)
  {
    const int starType =
      this->Formulation == COTAN ? vtkDECComplex::Circumcentric : vtkDECComplex::Barycentric;
    // curl X = -div(J X).
    Eigen::VectorXd result = -vf::WeakDivergence(core, oneForm, starType);
    if (!this->Weak)
    {
      vtkIdType first = -1;
      this->WarnNonPositiveMass(vf::DivideByMass(core, this->Mass, result, first), first, "curl");
    }
    utils::StoreForm(output, complex, utils::Element::Vertex, result, this->OutputArrayName,
      this->Weak ? 2 : 0, this->Weak);
  }
  else
  {
    const vtkIdType nt = core.NumberOfTriangles();
    const std::vector<double>& areas = core.TriangleAreas();
    Eigen::VectorXd result(nt);
    for (vtkIdType t = 0; t < nt; ++t)
    {
      // d1: boundary [a,b] + [b,c] + [c,a]; sign +1 where the edge's i -> j agrees.
      double circulation = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        circulation += core.TriangleEdgeSigns[t][k] * oneForm[core.TriangleEdges[t][k]];
      }
      result[t] = this->Weak ? circulation : circulation / areas[t];
    }
    // Pointwise: *2 d1 flat X, a dual 0-form; weak: d1 flat X, a primal 2-form.
    utils::StoreForm(output, complex, utils::Element::Triangle, result, this->OutputArrayName,
      this->Weak ? 2 : 0, !this->Weak);
  }
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECCurl::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Location: " << this->Location << "\n";
  os << indent << "Weak: " << this->Weak << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
