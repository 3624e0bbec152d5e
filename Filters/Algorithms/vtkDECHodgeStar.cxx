// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHodgeStar.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDECHodgeStar);


namespace utils = vtkDECFilterUtilities;

vtkDECHodgeStar::vtkDECHodgeStar()
{
  this->SetNumberOfOutputPorts(2); // port 1: the 1-forms on the edges
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkDECHodgeStar::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  vtkInformation* info = form.Array->GetInformation();
  if (info->Has(vtkDECComplex::FORM_IS_DUAL()) &&
    (info->Get(vtkDECComplex::FORM_IS_DUAL()) != 0) != this->Inverse)
  {
    vtkWarningMacro("array '" << form.Array->GetName() << "' is marked as a "
                              << (this->Inverse ? "primal" : "dual") << " form but Inverse is "
                              << (this->Inverse ? "on" : "off"));
  }
  this->UpdateProgress(0.3);

  auto& core = complex->GetPrivate();
  Eigen::VectorXd star;
  int primalDegree = 0;
  switch (form.Where)
  {
    case utils::Element::Vertex:
      star = core.Star0(this->DualType);
      primalDegree = 0;
      break;
    case utils::Element::Edge:
      star = core.Star1(this->DualType);
      primalDegree = 1;
      break;
    case utils::Element::Triangle:
      star = core.Star2();
      primalDegree = 2;
      break;
  }
  Eigen::MatrixXd result = form.Values;
  vtkIdType singular = 0, firstSingular = -1;
  for (Eigen::Index i = 0; i < result.rows(); ++i)
  {
    if (!this->Inverse)
    {
      result.row(i) *= star[i];
    }
    else if (star[i] != 0.0)
    {
      result.row(i) /= star[i];
    }
    else
    {
      // Isolated points have *0 = 0 and no form to recover: not worth a warning.
      if (!(form.Where == utils::Element::Vertex && !core.VertexIsReferenced[i]) &&
        singular++ == 0)
      {
        firstSingular = i;
      }
      result.row(i).setZero();
    }
  }
  if (singular > 0)
  {
    vtkWarningMacro(<< singular << " " << utils::ElementName(form.Where) << " (first: "
                    << firstSingular << ") have a zero " << vtkDECComplex::GetDualTypeName(this->DualType)
                    << " Hodge star; the inverse is undefined there and set to 0");
  }
  const int degree = this->Inverse ? primalDegree : 2 - primalDegree;
  utils::StoreForm(
    output, complex, form.Where, result, this->OutputArrayName, degree, !this->Inverse);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECHodgeStar::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Inverse: " << this->Inverse << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
