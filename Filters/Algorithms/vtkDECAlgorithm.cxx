// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECAlgorithm.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkPolyData.h"

namespace utils = vtkDECFilterUtilities;

vtkDECAlgorithm::vtkDECAlgorithm()
  : SurfaceCache(new vtkDECSurfaceCache)
{
}

vtkDECAlgorithm::~vtkDECAlgorithm() = default;

int vtkDECAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDECExecution execution;
  const utils::Start start = utils::BeginExecution(this, inputVector, outputVector,
    this->NeedsMetric(), this->ReadsInputForm(), execution, this->CopiesInput(),
    this->SurfaceCache.get());
  if (start != utils::Start::Proceed)
  {
    return start == utils::Start::Finished ? 1 : 0;
  }
  const int executed = this->Execute(execution);
  this->ExecutionFinished();
  if (executed == 0)
  {
    execution.Output->Initialize(); // a failed filter shows nothing, not its input
    for (int port = 1; port < this->GetNumberOfOutputPorts(); ++port)
    {
      vtkDataObject::GetData(outputVector, port)->Initialize();
    }
    return 0;
  }
  utils::MarkBookkeepingArrays(execution.Output);
  utils::NoteExtractedSurface(execution.Output, execution.SurfaceNote);
  if (this->GetNumberOfOutputPorts() > 1)
  {
    if (vtkPolyData* edges = vtkPolyData::GetData(outputVector, 1)) // not Topology's table
    {
      utils::OneFormsOnEdges(execution.Output, execution.Complex, edges);
    }
  }
  return 1;
}

int vtkDECAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    utils::AcceptAnyDataSet(info);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkDECAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
