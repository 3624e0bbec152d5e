// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECGeodesicDistance.h"
#include "vtkDECPropertyRange.h"

#include "vtkCellArray.h"
#include "vtkDECComplex.h"
#include "vtkDECDistributedGeodesic.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECPartition.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECGeodesicSolver.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECSelectedPoints.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

vtkStandardNewMacro(vtkDECGeodesicDistance);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

namespace
{
/// Below this TimeFactor the heat step is near its t -> 0 limit (see the class documentation).
constexpr double SmallTimeFactor = 0.01;
}

/// The solver; it keeps the mesh-dependent pieces and holds its factors between executions.
struct vtkDECGeodesicDistance::vtkInternals
{
  vtkDECGeodesicSolver Solver;
};

vtkDECGeodesicDistance::vtkDECGeodesicDistance()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

vtkDECGeodesicDistance::~vtkDECGeodesicDistance() = default;

int vtkDECGeodesicDistance::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

vtkDECSetClampedPropertyMacro(vtkDECGeodesicDistance, BoundaryCondition, int, NEUMANN, AVERAGE);

void vtkDECGeodesicDistance::SetSourcePointIds(vtkIdList* ids)
{
  this->SourcePointIds.clear();
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfIds(); ++i)
  {
    this->SourcePointIds.push_back(ids->GetId(i));
  }
  this->Modified();
}

void vtkDECGeodesicDistance::AddSourcePointId(vtkIdType id)
{
  this->SourcePointIds.push_back(id);
  this->Modified();
}

void vtkDECGeodesicDistance::ClearSourcePointIds()
{
  if (!this->SourcePointIds.empty())
  {
    this->SourcePointIds.clear();
    this->Modified();
  }
}

namespace
{
/**
 * The sources (isSource[v] != 0) among the points of the surface `input` (the filter's
 * input `original` itself, or the surface extracted from it): the points standing for the
 * input point ids SourcePointIds, the points where the selected point array is non-zero,
 * and the points (or the points of the cells) of `original` that the selection on port 1
 * selects (vtkDECSelectedPoints), points used by no triangle left out. False with `error`
 * ("" when the error was reported through `self` already).
 */
bool ReadSources(vtkDECGeodesicDistance* self, vtkInformationVector* selectionInput,
  vtkDataObject* original, vtkPolyData* input, vtkDECComplex* complex,
  const vtkDECDistributedSolver* solver, const vtkDECPartition& partition,
  std::vector<unsigned char>& isSource, std::string& error)
{
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  isSource.assign(nv, 0);
  if (solver && self->GetNumberOfSourcePointIds() > 0)
  {
    // A piece of a split mesh: the ids are global point ids, reached on some rank.
    const long long ni = solver->GlobalCount(vtkDECDistributedSolver::Element::Vertex);
    std::unordered_map<vtkIdType, std::size_t> wanted;
    for (vtkIdType k = 0; k < self->GetNumberOfSourcePointIds(); ++k)
    {
      const vtkIdType id = self->GetSourcePointId(k);
      if (id < 0 || id >= ni)
      {
        error = "source point id " + std::to_string(id) + " is not a global point id of the "
          "mesh (it has " + std::to_string(ni) + " points)";
        return false;
      }
      wanted.emplace(id, wanted.size());
    }
    std::vector<double> reached(wanted.size(), 0.0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const auto found = wanted.find(partition.GlobalId(v));
      if (found != wanted.end() && core.VertexIsReferenced[v])
      {
        isSource[v] = 1;
        reached[found->second] += partition.OwnsVertex(v) ? 1.0 : 0.0;
      }
    }
    solver->SumInPlace(reached);
    for (const auto& id : wanted)
    {
      if (reached[id.second] == 0.0)
      {
        error = "source point id " + std::to_string(id.first) + " is not a point of a triangle";
        return false;
      }
    }
  }
  else if (self->GetNumberOfSourcePointIds() > 0)
  {
    std::vector<vtkIdType> inputIds;
    if (!vtkDECSelectedPoints::InputPointIds(original, input, inputIds, error))
    {
      return false;
    }
    vtkDataSet* dataSet = vtkDataSet::SafeDownCast(original);
    const vtkIdType ni = dataSet ? dataSet->GetNumberOfPoints() : nv;
    std::vector<unsigned char> wanted(ni, 0);
    std::vector<unsigned char> reached(ni, 0);
    for (vtkIdType k = 0; k < self->GetNumberOfSourcePointIds(); ++k)
    {
      const vtkIdType id = self->GetSourcePointId(k);
      if (id < 0 || id >= ni)
      {
        error = "source point id " + std::to_string(id) + " is not a point of the input (it has " +
          std::to_string(ni) + " points)";
        return false;
      }
      wanted[id] = 1;
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType id = inputIds[v];
      if (id >= 0 && id < ni && wanted[id] && core.VertexIsReferenced[v])
      {
        isSource[v] = 1;
        reached[id] = 1;
      }
    }
    for (vtkIdType k = 0; k < self->GetNumberOfSourcePointIds(); ++k)
    {
      const vtkIdType id = self->GetSourcePointId(k);
      if (!reached[id])
      {
        error = "source point id " + std::to_string(id) + " is not a point of a triangle" +
          (original == input ? "" : " of the input's surface");
        return false;
      }
    }
  }
  // An array counts only when one was selected; ParaView's "None" (no array of that
  // name on the input) selects nothing.
  vtkInformation* arrayInfo = self->GetInputArrayInformation(0);
  const char* arrayName = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const bool noneSelected = arrayName &&
    (!*arrayName ||
      (std::string(arrayName) == "None" && !input->GetPointData()->GetAbstractArray("None")));
  const bool arraySelected = arrayInfo && !noneSelected &&
    (arrayName || arrayInfo->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()));
  if (arraySelected)
  {
    utils::InputForm form;
    if (!utils::ReadSelectedForm(arrayInfo, input, complex, form, error))
    {
      return false;
    }
    if (!utils::RequireElement(self, form, utils::Element::Vertex, "sources are points"))
    {
      return false; // reported
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsReferenced[v] && (form.Values.row(v).array() != 0.0).any())
      {
        isSource[v] = 1;
      }
    }
  }
  if (!vtkDECSelectedPoints::Mark(
        selectionInput ? vtkSelection::GetData(selectionInput, 0) : nullptr, original, input,
        isSource, error))
  {
    error = "Selection: " + error;
    return false;
  }
  vtkSelection* selection = selectionInput ? vtkSelection::GetData(selectionInput, 0) : nullptr;
  long long numberOfSources = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    isSource[v] = isSource[v] && core.VertexIsReferenced[v];
    numberOfSources += isSource[v] && partition.OwnsVertex(v);
  }
  numberOfSources = solver ? solver->Sum(numberOfSources) : numberOfSources;
  if (numberOfSources == 0)
  {
    error = std::string("no source point") +
      (selection ? " (the selection selects none)" : "") +
      ": select points on the mesh (in ParaView: Select Points On, then create the filter "
      "or press Copy Active Selection, and Apply), or give Source Point Ids "
      "(SourcePointIds), or a point array that is non-zero at the sources";
    return false;
  }
  return true;
}
}

int vtkDECGeodesicDistance::Execute(vtkDECExecution& execution)
{
  vtkPolyData* input = execution.Input;
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  std::string error;

  // ---- sources ---------------------------------------------------------
  std::vector<unsigned char> isSource;
  vtkDECDistributedSolver* solver = execution.Solver;
  const bool read = ReadSources(this, execution.SelectionVector, execution.Original, input,
    complex, solver, *execution.Partition, isSource, error);
  if (!read && !error.empty())
  {
    vtkErrorMacro(<< error);
  }
  if (solver ? !solver->AllAgree(read) : !read)
  {
    return 0;
  }
  if (!(this->TimeFactor > 0.0) || !std::isfinite(this->TimeFactor))
  {
    vtkErrorMacro("TimeFactor must be positive and finite (got " << this->TimeFactor << ")");
    return 0;
  }
  if (this->TimeFactor < SmallTimeFactor)
  {
    vtkWarningMacro("TimeFactor " << this->TimeFactor << " is below " << SmallTimeFactor
                                  << ": the heat falls by a factor of about TimeFactor per ring of "
                                     "triangles, so its gradient follows the mesh's edge paths "
                                     "rather than the surface and the distance is several times "
                                     "less accurate than with TimeFactor 1 (the default)");
  }

  // ---- the heat method ----------------------------------------------------
  vtkDECGeodesicSolver::Options options;
  options.TimeFactor = this->TimeFactor;
  options.Boundary = this->BoundaryCondition == NEUMANN ? vtkDECGeodesicSolver::BoundaryType::Neumann
    : this->BoundaryCondition == DIRICHLET            ? vtkDECGeodesicSolver::BoundaryType::Dirichlet
                                                      : vtkDECGeodesicSolver::BoundaryType::Average;
  options.IntrinsicDelaunay = this->IntrinsicDelaunay;
  options.AvoidUnderflow = this->AvoidUnderflow;
  vtkDECGeodesicSolver::Result result;
  std::string method = vtkDECLinearSolver::BackendName();
  const bool first = !solver || solver->IsFirstRank(); // warnings once, not once per rank
  const bool ok = solver
    ? vtkDECDistributedGeodesic::Compute(*solver, *execution.Partition, core,
        execution.Partition->MeanEdgeLength(), options, isSource, result, method, error)
    : this->Internals->Solver.Compute(complex, options, isSource,
        [this](double fraction) {
          this->UpdateProgress(fraction);
          return !this->CheckAbort();
        },
        result, error);
  this->NumberOfFactorizations += result.Factorizations;
  this->IntrinsicDelaunayFlips = result.Flips;
  long long edges = core.NumberOfEdges();
  if (solver)
  {
    long long owned = 0; // the whole mesh's edges, each counted by its owner
    for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
    {
      owned += execution.Partition->OwnsEdge(e) ? 1 : 0;
    }
    edges = solver->Sum(owned);
  }
  if (first)
  {
    utils::WarnNegativeWeights(this, result.NegativeWeights, static_cast<vtkIdType>(edges),
      "the heat can go negative and the distance is wrong near such edges; turn on "
      "IntrinsicDelaunay (the default)");
  }
  if (!ok)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (result.Aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->NumberOfHeatSolves = result.HeatSolves;
  this->NumberOfClampedPoints = result.Clamped;
  if (result.Orphans > 0 && first)
  {
    vtkWarningMacro(<< result.Orphans
                    << " points are in connected components without a source; their distance is "
                       "NaN");
  }
  if (result.Unresolved > 0 && first)
  {
    vtkWarningMacro(<< result.Unresolved
                    << " triangles of components with a source got no heat; their distance is "
                       "unreliable");
  }

  utils::StoreForm(output, complex, utils::Element::Vertex, result.Distance, this->OutputArrayName, 0, false);
  // Points used by no triangle: NaN rather than StoreForm's 0.
  if (auto* array = vtkDoubleArray::SafeDownCast(
        output->GetPointData()->GetArray(this->OutputArrayName.c_str())))
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (!core.VertexIsReferenced[v])
      {
        array->SetValue(v, std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  if (solver)
  {
    solver->WriteReport(output); // iterations, residual and tolerance of every solve
  }
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver", method.c_str());
  utils::SetFieldValue<vtkIdTypeArray>(output, "GeodesicClampedPoints", result.Clamped);
  // Each piece flips its own edges, ghost layers included: no count equals the serial one.
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay && !solver, result.Flips);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECGeodesicDistance::ExecutionFinished()
{
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // factors and caches go back now
  }
}

void vtkDECGeodesicDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeFactor: " << this->TimeFactor << "\n";
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "AvoidUnderflow: " << this->AvoidUnderflow << "\n";
  os << indent << "SourcePointIds: " << this->SourcePointIds.size() << " ids\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfHeatSolves: " << this->NumberOfHeatSolves << "\n";
  os << indent << "IntrinsicDelaunayFlips: " << this->IntrinsicDelaunayFlips << "\n";
  os << indent << "NumberOfClampedPoints: " << this->NumberOfClampedPoints << "\n";
}
