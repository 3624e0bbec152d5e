// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECAngleDefect.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECPartition.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkDECAngleDefect);


namespace utils = vtkDECFilterUtilities;

int vtkDECAngleDefect::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  this->UpdateProgress(0.3);

  const std::vector<double>& defects = core.VertexAngleDefects();
  const Eigen::Map<const Eigen::VectorXd> defect(defects.data(), nv); // no copy
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);

  const bool metric = complex->IsMetricValid();
  Eigen::VectorXd curvature = Eigen::VectorXd::Zero(nv);
  vtkIdType nonPositive = 0, firstNonPositive = -1;
  if (metric)
  {
    const auto& area = core.VertexDualAreas(this->DualType);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (area[v] > 0.0)
      {
        curvature[v] = defect[v] / area[v];
      }
      else if (core.VertexIsReferenced[v] && nonPositive++ == 0)
      {
        firstNonPositive = v;
      }
    }
  }
  else
  {
    vtkWarningMacro("triangle " << complex->GetFirstDegenerateTriangle()
                                << " has zero area: GaussianCurvature is set to 0 everywhere; "
                                   "AngleDefect is still exact");
  }
  if (nonPositive > 0)
  {
    vtkWarningMacro(<< nonPositive << " vertices (first: " << firstNonPositive
                    << ") have a non-positive " << vtkDECComplex::GetDualTypeName(this->DualType)
                    << " dual area; their GaussianCurvature is set to 0");
  }

  // The defect is integrated over the dual cell (dual 2-form); K is pointwise (0-form).
  utils::StoreForm(
    output, complex, utils::Element::Vertex, curvature, "GaussianCurvature", 0, false);
  utils::StoreForm(output, complex, utils::Element::Vertex, defect, "AngleDefect", 2, true);

  auto boundary = vtkSmartPointer<vtkUnsignedCharArray>::New();
  boundary->SetName("IsBoundary");
  boundary->SetNumberOfValues(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    boundary->SetValue(v, core.VertexIsBoundary[v]);
  }
  output->GetPointData()->AddArray(boundary);

  // Over the elements this rank owns, reduced over the ranks (serial: everything).
  const vtkDECPartition& partition = *execution.Partition;
  partition.AddEulerCharacteristic(*execution.Globals, "EulerCharacteristic");
  partition.AddBoundaryLoops(*execution.Globals, "BoundaryLoops");
  double total = 0.0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    total += partition.OwnsVertex(v) ? defect[v] : 0.0;
  }
  execution.Globals->Add(
    "TotalAngleDefect", total, vtkDECGlobalValues::Reduction::Sum, false);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECAngleDefect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
