// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECAlgorithm.h"

#include "vtkDECDistributedSolver.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPartition.h"
#include "vtkCommunicator.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

namespace utils = vtkDECFilterUtilities;

vtkDECAlgorithm::vtkDECAlgorithm()
  : SurfaceCache(new vtkDECSurfaceCache)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkDECAlgorithm::~vtkDECAlgorithm()
{
  this->SetController(nullptr);
}

vtkCxxSetObjectMacro(vtkDECAlgorithm, Controller, vtkMultiProcessController);

int vtkDECAlgorithm::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (outInfo && inInfo && outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) &&
    outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    const int asked =
      outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()) ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()) : 0;
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), std::max(asked, this->GhostLevels()));
  }
  return 1;
}

int vtkDECAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Distributed when the pipeline asks for one piece of several.
  int ranksWithData = 1;
  vtkMultiProcessController* controller = vtkDECPartition::ForRequest(this->Controller,
    outputVector->GetInformationObject(0), vtkDataObject::GetData(inputVector[0], 0), ranksWithData);
  const char* refusal = this->DistributedRefusal();
  if (controller && refusal && ranksWithData > 1)
  {
    // The same answer on every rank: a per-piece result would be silently wrong.
    vtkErrorMacro(<< "the input is split over " << ranksWithData << " processes and " << refusal);
    vtkPolyData::GetData(outputVector, 0)->Initialize();
    return 0;
  }
  vtkDECPartition partition(controller);
  vtkDECGlobalValues globals;
  vtkDECExecution execution;
  execution.Partition = &partition;
  execution.Globals = &globals;
  const utils::Start start = utils::BeginExecution(this, inputVector, outputVector,
    this->NeedsMetric(), this->ReadsInputForm(), execution, this->CopiesInput(),
    this->SurfaceCache.get(), this->GhostLevels());
  // Every rank goes on or stops together: the steps after Execute are collective.
  if (!partition.AllAgree(start != utils::Start::Failed))
  {
    if (start != utils::Start::Failed)
    {
      vtkErrorMacro("another rank failed (see its error): no rank gives a result");
      execution.Output->Initialize();
    }
    return 0;
  }
  if (!partition.IsDistributed() && start == utils::Start::Finished)
  {
    return 1;
  }
  if (partition.IsDistributed())
  {
    partition.ReduceMeshStatistics(); // collective; a serial run computes them when asked
  }
  // A global solve on split input: on the pieces with PETSc where the filter can, else the
  // mesh on one rank.
  const bool solvesGlobally = partition.IsDistributed() && this->SolvesGlobally();
  const bool distributedSolve =
    solvesGlobally && vtkDECDistributedSolver::Available() && this->SolvesDistributed();
  const bool gathered = solvesGlobally && !distributedSolve;
  int executed = 1;
  std::unique_ptr<vtkDECDistributedSolver> solver;
  if (gathered)
  {
    executed = this->ExecuteGathered(execution, start == utils::Start::Proceed);
  }
  else if (distributedSolve)
  {
    // Collective over every rank (empty ones too); then Execute on the ranks with triangles.
    solver = vtkDECDistributedSolver::Create(); // Available(): the backend loaded
    std::string error;
    const bool proceed = start == utils::Start::Proceed;
    if (!this->AcceptsSplitSelection(execution))
    {
      executed = 0;
    }
    else if (!solver->Begin(partition, proceed ? &execution.Complex->GetPrivate() : nullptr, error))
    {
      vtkErrorMacro(<< error);
      executed = 0;
    }
    else if (proceed)
    {
      execution.Solver = solver.get();
      executed = this->Execute(execution);
      this->ExecutionFinished();
      execution.Solver = nullptr;
    }
  }
  else if (start == utils::Start::Proceed)
  {
    executed = this->Execute(execution);
    this->ExecutionFinished();
  }
  if (!partition.AllAgree(executed != 0))
  {
    if (executed != 0)
    {
      vtkErrorMacro("another rank failed (see its error): no rank gives a result");
    }
    execution.Output->Initialize(); // a failed filter shows nothing, not its input
    for (int port = 1; port < this->GetNumberOfOutputPorts(); ++port)
    {
      vtkDataObject::GetData(outputVector, port)->Initialize();
    }
    return 0;
  }
  const bool computed = start == utils::Start::Proceed;
  if (!gathered)
  {
    globals.Resolve(partition, execution.Output);
    // Ghost copies get their owners' values where the output is the piece plus arrays; a
    // filter that builds new geometry marks its own ghosts.
    partition.SynchronizeGhosts(
      computed && this->CopiesInput() ? execution.Output : nullptr, execution.Input);
  }
  if (computed)
  {
    utils::MarkBookkeepingArrays(execution.Output);
    utils::NoteExtractedSurface(execution.Output, execution.SurfaceNote);
    if (this->GetNumberOfOutputPorts() > 1)
    {
      if (vtkPolyData* edges = vtkPolyData::GetData(outputVector, 1)) // not Topology's table
      {
        utils::OneFormsOnEdges(execution.Output, execution.Complex, edges);
        partition.MarkEdgeCells(edges, [](vtkIdType c) { return c; }, execution.Input);
      }
    }
  }
  // Every rank's outputs carry the global values, an empty rank's too.
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    partition.ShareFieldValues(vtkPolyData::GetData(outputVector, port), computed);
  }
  return 1;
}

const char* vtkDECAlgorithm::GatherReason()
{
  return vtkDECDistributedSolver::Available()
    ? "this filter's global solve is not distributed yet"
    : "this build has no distributed solver (PETSc) for the global solve";
}

bool vtkDECAlgorithm::AcceptsSplitSelection(vtkDECExecution& execution)
{
  // A selection names points of each rank's own input: not supported on pieces (yet).
  vtkSelection* selection = execution.SelectionVector
    ? vtkSelection::GetData(execution.SelectionVector, 0)
    : nullptr;
  if (!execution.Partition->AllAgree(!selection || selection->GetNumberOfNodes() == 0))
  {
    vtkErrorMacro("a Selection on a mesh split over processes is not supported yet: give the "
                  "points as a point array (non-zero where selected, e.g. from a Calculator) or "
                  "as point ids (global point ids)");
    return false;
  }
  return true;
}

int vtkDECAlgorithm::ExecuteGathered(vtkDECExecution& execution, bool hasPiece)
{
  vtkDECPartition& partition = *execution.Partition;
  if (!this->AcceptsSplitSelection(execution))
  {
    return 0;
  }
  int leader = -1;
  vtkSmartPointer<vtkPolyData> whole = partition.GatherMesh(hasPiece ? execution.Input : nullptr, leader);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  int ok = 1;
  if (whole)
  {
    vtkWarningMacro("the mesh is split over " << partition.NumberOfRanks() << " processes and "
                    << this->GatherReason() << ": the whole mesh ("
                    << whole->GetNumberOfPoints() << " points, " << whole->GetNumberOfPolys()
                    << " triangles) is gathered to rank " << leader
                    << " and the result sent back to the pieces");
    vtkDECPartition serial;
    vtkDECGlobalValues serialGlobals;
    vtkDECExecution one;
    one.Input = whole;
    one.Output = result;
    one.Original = whole; // ids (SourcePointIds...) are global point ids
    one.InputVector = execution.InputVector;
    one.OutputVector = execution.OutputVector;
    one.Partition = &serial;
    one.Globals = &serialGlobals;
    result->ShallowCopy(whole);
    std::string error;
    one.Complex = utils::AcquireComplex(this, whole, this->NeedsMetric(), error);
    if (!one.Complex ||
      (this->ReadsInputForm() &&
        !utils::ReadSelectedForm(
          this->GetInputArrayInformation(0), whole, one.Complex, one.Form, error)))
    {
      vtkErrorMacro(<< error);
      ok = 0;
    }
    else
    {
      serial.Attach(whole, &one.Complex->GetPrivate());
      ok = this->Execute(one);
      this->ExecutionFinished();
      serialGlobals.Resolve(serial, result);
    }
  }
  if (!partition.AllAgree(ok != 0))
  {
    return 0;
  }
  partition.ScatterResults(result, whole, leader, hasPiece ? execution.Output : nullptr);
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
  os << indent << "Controller: " << this->Controller << "\n";
}
