// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeAlgorithm.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPartition.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkUnstructuredGrid.h"

#include <exception>
#include <sstream>

namespace volume = vtkDECVolumeUtilities;

vtkDECVolumeAlgorithm::vtkDECVolumeAlgorithm()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkDECVolumeAlgorithm::~vtkDECVolumeAlgorithm()
{
  this->SetController(nullptr);
}

vtkCxxSetObjectMacro(vtkDECVolumeAlgorithm, Controller, vtkMultiProcessController);

int vtkDECVolumeAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkDECVolumeAlgorithm::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
  (void)port;
  return 1;
}

int vtkDECVolumeAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("the input must be a vtkUnstructuredGrid of tetrahedra");
    return 0;
  }
  int ranksWithData = 1;
  if (vtkDECPartition::ForRequest(
        this->Controller, outputVector->GetInformationObject(0), input, ranksWithData) &&
    ranksWithData > 1)
  {
    vtkErrorMacro(<< "the grid is split over " << ranksWithData
                  << " processes and the DEC volume filters run on a whole grid: apply Merge "
                     "Blocks or Aggregate Dataset (one target process) first");
    output->Initialize();
    return 0;
  }
  if (this->CopiesInput())
  {
    output->ShallowCopy(input);
  }
  if (input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("the input grid has no cells: nothing to compute");
    return 1;
  }
  vtkDECVolumeExecution execution;
  execution.Input = input;
  execution.Output = output;
  execution.InputVector = inputVector;
  execution.OutputVector = outputVector;
  std::string error;
  execution.Complex = vtkDECComplex::Acquire(input, error);
  if (!execution.Complex)
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  vtkDECComplex* complex = execution.Complex;
  if (this->NeedsMetric() && !complex->IsMetricValid())
  {
    vtkErrorMacro(<< "tetrahedron " << complex->GetFirstDegenerateTetrahedron()
                  << " (cell " << complex->GetFirstDegenerateTetrahedron() << ") has zero volume ("
                  << complex->GetNumberOfDegenerateTetrahedra()
                  << " such tetrahedra): the Hodge stars need a metric; remove them (e.g. "
                     "Threshold on Cell Quality) first");
    output->Initialize();
    return 0;
  }
  // Warnings a user should see, each naming the first element (docs/conventions.md).
  auto& core = complex->GetPrivate();
  if (complex->GetNumberOfInvertedTetrahedra() > 0)
  {
    vtkWarningMacro(<< complex->GetNumberOfInvertedTetrahedra()
                    << " tetrahedra are inverted (negative signed volume, left-handed vertex "
                       "order), the first is cell "
                    << complex->GetFirstInvertedTetrahedron()
                    << "; the metric uses their unsigned volume, d and 3-forms their vertex order");
  }
  if (core.NumberOfOrientationConflictTriangles > 0)
  {
    const vtkIdType f = core.FirstOrientationConflictTriangle;
    vtkWarningMacro(<< core.NumberOfOrientationConflictTriangles
                    << " interior triangles are oriented the same way by their two tetrahedra "
                       "(inconsistent orientation), the first is triangle "
                    << f << " = (" << core.Triangles[f][0] << ", " << core.Triangles[f][1] << ", "
                    << core.Triangles[f][2] << ")");
  }
  if (core.NumberOfNonManifoldTriangles > 0)
  {
    const vtkIdType f = core.FirstNonManifoldTriangle;
    vtkWarningMacro(<< core.NumberOfNonManifoldTriangles
                    << " triangles belong to more than two tetrahedra (non-manifold), the first "
                       "is triangle "
                    << f << " = (" << core.Triangles[f][0] << ", " << core.Triangles[f][1] << ", "
                    << core.Triangles[f][2] << "); every local operator sums over them");
  }
  if (complex->GetNumberOfIsolatedVertices() > 0)
  {
    vtkWarningMacro(<< complex->GetNumberOfIsolatedVertices()
                    << " points belong to no tetrahedron: they are not part of the complex");
  }
  if (this->ReadsInputForm() &&
    !volume::ReadSelectedForm(this->GetInputArrayInformation(0), input, complex, execution.Form, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  int ok = 0;
  try
  {
    ok = this->Execute(execution);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "internal error: " << e.what());
    ok = 0;
  }
  if (!ok)
  {
    output->Initialize();
    for (int port = 1; port < this->GetNumberOfOutputPorts(); ++port)
    {
      vtkDataObject::GetData(outputVector, port)->Initialize();
    }
    return 0;
  }
  if (this->CopiesInput())
  {
    volume::AddTables(output, complex);
  }
  for (int port = 1; port < std::min(3, this->GetNumberOfOutputPorts()); ++port)
  {
    if (vtkUnstructuredGrid* elements = vtkUnstructuredGrid::GetData(outputVector, port))
    {
      volume::FormsOnElements(output, complex, port, elements);
    }
  }
  return 1;
}

void vtkDECVolumeAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
}
