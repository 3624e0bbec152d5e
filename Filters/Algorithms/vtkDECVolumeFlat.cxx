// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeFlat.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkDECVolumeFlat);

namespace volume = vtkDECVolumeUtilities;

namespace
{
/// w_e = the |volume|-weighted mean over the tetrahedra of e of X_t . (p_j - p_i).
Eigen::VectorXd FlatOfCellVectors(vtkDECComplexPrivate& core, const Eigen::MatrixXd& cellVectors)
{
  const vtkIdType ne = core.NumberOfEdges();
  const auto& volumes = core.TetrahedronVolumes();
  Eigen::VectorXd weighted = Eigen::VectorXd::Zero(ne), weights = Eigen::VectorXd::Zero(ne);
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(ne), counts = Eigen::VectorXd::Zero(ne);
  for (vtkIdType t = 0; t < core.NumberOfTetrahedra(); ++t)
  {
    vtkDECComplexPrivate::Index edges[6];
    core.TetrahedronEdges(t, edges);
    const double w = std::abs(volumes[t]);
    for (auto e : edges)
    {
      const auto i = core.Edges[e][0], j = core.Edges[e][1];
      double along = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        along += cellVectors(t, c) * (core.Point(j)[c] - core.Point(i)[c]);
      }
      weighted[e] += w * along;
      weights[e] += w;
      plain[e] += along;
      counts[e] += 1.0;
    }
  }
  Eigen::VectorXd form(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    // Every edge of the complex belongs to a tetrahedron, so counts[e] > 0.
    form[e] = weights[e] > 0.0 ? weighted[e] / weights[e] : plain[e] / counts[e];
  }
  return form;
}
}

vtkDECVolumeFlat::vtkDECVolumeFlat()
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

int vtkDECVolumeFlat::Execute(vtkDECVolumeExecution& execution)
{
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const char* operation = "flat acts on vector fields (point or cell data, 3 components)";
  // Like vtkDECFlat: an array chosen by name, else the active point vectors.
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  volume::Form form;
  std::string error;
  bool read = false;
  if (arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()) &&
    arrayInfo->Get(vtkDataObject::FIELD_NAME()) && *arrayInfo->Get(vtkDataObject::FIELD_NAME()))
  {
    read = volume::ReadSelectedForm(arrayInfo, execution.Input, complex, form, error);
  }
  else if (vtkDataArray* vectors = execution.Input->GetPointData()->GetVectors())
  {
    read = volume::ReadForm(
      vectors, vtkDataObject::FIELD_ASSOCIATION_POINTS, complex, form, error);
  }
  else
  {
    error = "no input array selected and no active point vectors: pick the vector field as "
            "the filter's Input Array (in Python: SetInputArrayToProcess(0, 0, 0, "
            "association, name))";
  }
  if (!read)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::string name = form.Array->GetName() ? form.Array->GetName() : "(unnamed)";
  if (form.Where == volume::Element::Edge || form.Where == volume::Element::Triangle)
  {
    vtkErrorMacro(<< operation << ": the input array '" << name << "' is a field data array (on "
                  << volume::ElementName(form.Where)
                  << "); select point vectors or cell vectors");
    return 0;
  }
  if (form.Values.cols() != 3)
  {
    vtkErrorMacro(<< operation << ": the input array '" << name << "' has "
                  << form.Values.cols() << " components");
    return 0;
  }
  this->UpdateProgress(0.2);
  const Eigen::VectorXd oneForm = form.Where == volume::Element::Vertex
    ? volume::FlatOfPointVectors(core, form.Values)
    : FlatOfCellVectors(core, form.Values);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.8);
  volume::StoreForm(execution.Output, volume::Element::Edge, oneForm, this->OutputArrayName, 1, false);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeFlat::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
