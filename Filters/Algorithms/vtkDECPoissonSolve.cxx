// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPoissonSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECPartition.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPoissonSolver.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECSelectedPoints.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstring>
#include <sstream>
#include <unordered_set>

vtkStandardNewMacro(vtkDECPoissonSolve);

vtkDECSetClampedPropertyMacro(vtkDECPoissonSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The solver; it holds its factor between executions.
struct vtkDECPoissonSolve::vtkInternals
{
  vtkDECPoissonSolver Solver;
};

vtkDECPoissonSolve::vtkDECPoissonSolve()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECPoissonSolve::~vtkDECPoissonSolve() = default;

int vtkDECPoissonSolve::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

vtkMTimeType vtkDECPoissonSolve::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->DirichletPointIds)
  {
    mtime = std::max(mtime, this->DirichletPointIds->GetMTime());
  }
  return mtime;
}

namespace
{
/// The name selected for optional input array `index`, or nullptr when none
/// (no name, an empty name, or "None" as ParaView's none_string sends it).
const char* OptionalArrayName(vtkAlgorithm* self, int index)
{
  vtkInformation* info = self->GetInputArrayInformation(index);
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()))
  {
    return nullptr;
  }
  const char* name = info->Get(vtkDataObject::FIELD_NAME());
  if (!name || !*name || std::strcmp(name, "None") == 0)
  {
    return nullptr;
  }
  return name;
}

vtkDataArray* OptionalPointArray(
  vtkAlgorithm* self, int index, vtkPolyData* input, const char* role, std::string& error)
{
  const char* name = OptionalArrayName(self, index);
  if (!name)
  {
    return nullptr;
  }
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (!array)
  {
    error = std::string(role) + ": point array '" + name + "' not found (numeric point data)";
  }
  else if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    error = std::string(role) + ": point array '" + name + "' has " +
      std::to_string(array->GetNumberOfTuples()) + " tuples for " +
      std::to_string(input->GetNumberOfPoints()) + " points";
    return nullptr;
  }
  return array;
}
}

namespace
{
/**
 * The held vertices (referenced ones only) and their values (V x ncomp, empty when none
 * are given), from the BoundaryCondition, the optional mask and values arrays,
 * DirichletPointIds and the points of the selection on port 1 (`dirichletSelection`, may
 * be nullptr; its ids are those of the filter's input `original`, of which `input` is the
 * surface: vtkDECSelectedPoints::Mark). Warnings go out through `self`; false with `error`.
 */
bool ReadHeldVertices(vtkDECPoissonSolve* self, vtkDataObject* original, vtkPolyData* input,
  vtkSelection* dirichletSelection, vtkDECComplexPrivate& core, const vtkDECPartition& partition,
  vtkIdType numberOfIds, Eigen::Index ncomp, std::vector<unsigned char>& held,
  Eigen::MatrixXd& heldValues, std::string& error)
{
  const vtkIdType nv = core.NumberOfVertices;
  held.assign(nv, 0);
  vtkDataArray* values = OptionalPointArray(self, 1, input, "Dirichlet values", error);
  vtkDataArray* mask = error.empty()
    ? OptionalPointArray(self, 2, input, "Dirichlet point mask", error)
    : nullptr;
  if (!error.empty())
  {
    return false;
  }
  vtkIdList* ids = self->GetDirichletPointIds();
  const bool selection = mask || ids || dirichletSelection;
  if (self->GetBoundaryCondition() == vtkDECPoissonSolve::NEUMANN)
  {
    if (selection || values)
    {
      vtkWarningWithObjectMacro(self, "BoundaryCondition is Neumann: the Dirichlet point "
                                      "selection and values are ignored");
    }
    values = nullptr;
  }
  else if (selection)
  {
    for (vtkIdType v = 0; mask && v < nv; ++v)
    {
      for (int c = 0; c < mask->GetNumberOfComponents(); ++c)
      {
        held[v] = held[v] || mask->GetComponent(v, c) != 0.0;
      }
    }
    // On a piece of a split mesh the ids are global point ids.
    std::unordered_set<vtkIdType> wanted;
    for (vtkIdType k = 0; ids && k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType v = ids->GetId(k);
      if (v < 0 || v >= numberOfIds)
      {
        error = "DirichletPointIds: point id " + std::to_string(v) + " is out of range [0, " +
          std::to_string(numberOfIds) + ")";
        return false;
      }
      if (partition.IsDistributed())
      {
        wanted.insert(v);
      }
      else
      {
        held[v] = 1;
      }
    }
    for (vtkIdType v = 0; !wanted.empty() && v < nv; ++v)
    {
      held[v] = held[v] || wanted.count(partition.GlobalId(v)) > 0;
    }
    if (!vtkDECSelectedPoints::Mark(dirichletSelection, original, input, held, error))
    {
      error = "Dirichlet selection: " + error;
      return false;
    }
  }
  else
  {
    std::copy(core.VertexIsBoundary.begin(), core.VertexIsBoundary.end(), held.begin());
  }
  vtkIdType numberOfHeld = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    held[v] = held[v] && core.VertexIsReferenced[v];
    numberOfHeld += held[v] ? 1 : 0;
  }
  if (values && values->GetNumberOfComponents() != ncomp)
  {
    error = std::string("Dirichlet values array '") + values->GetName() + "' has " +
      std::to_string(values->GetNumberOfComponents()) + " components, the source has " +
      std::to_string(ncomp);
    return false;
  }
  if (self->GetBoundaryCondition() == vtkDECPoissonSolve::DIRICHLET && selection &&
    numberOfHeld == 0)
  {
    vtkWarningWithObjectMacro(self, "the Dirichlet point selection holds no point of the mesh: "
                                    "the problem is solved as a Neumann one (compatibility "
                                    "correction and mean-zero gauge)");
  }
  heldValues.resize(values ? nv : 0, ncomp);
  for (vtkIdType v = 0; values && v < nv; ++v)
  {
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      heldValues(v, c) = held[v] ? values->GetComponent(v, c) : 0.0;
    }
  }
  if (!heldValues.allFinite())
  {
    error = "the Dirichlet values contain NaN or Inf on held points";
    return false;
  }
  return true;
}
}

int vtkDECPoissonSolve::Execute(vtkDECExecution& execution)
{
  if (execution.Solver)
  {
    return this->ExecuteDistributed(execution);
  }
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!utils::RequireElement(
        this, form, utils::Element::Vertex, "the Poisson source f is a 0-form (a point array)"))
  {
    return 0;
  }
  auto& core = complex->GetPrivate();
  const Eigen::Index ncomp = form.Values.cols();
  std::string error;

  // ---- K and M, the held vertices and their values -----------------------
  utils::LaplaceOptions options;
  options.Formulation = this->Formulation;
  options.Mass = this->Mass;
  options.IntrinsicDelaunay = this->IntrinsicDelaunay;
  vtkDECLaplaceOptions coreOptions;
  vtkDECPoissonSolver& solver = this->Internals->Solver;
  if (!utils::ToCoreOptions(options, coreOptions, error) ||
    !solver.SetSystem(complex, coreOptions, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  utils::WarnNegativeWeights(this, solver.GetSystem().NegativeWeights, core.NumberOfEdges(),
    options.NegativeWeightsRemedy);
  this->UpdateProgress(0.1);
  std::vector<unsigned char> held;
  Eigen::MatrixXd heldValues;
  if (!ReadHeldVertices(this, execution.Original, execution.Input,
        execution.SelectionVector ? vtkSelection::GetData(execution.SelectionVector, 0) : nullptr,
        core, *execution.Partition, core.NumberOfVertices, ncomp, held, heldValues, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // ---- solve --------------------------------------------------------------
  vtkDECPoissonSolver::Result result;
  auto progress = [this](double fraction) {
    this->UpdateProgress(0.1 + 0.85 * fraction);
    return !this->CheckAbort();
  };
  if (!solver.Solve(held, form.Values, heldValues, result, error, progress))
  {
    vtkErrorMacro(<< error << ". The stiffness K = d0^T *1 d0 must be positive definite on "
                              "the free vertices: negative cotan weights (obtuse triangles) "
                              "can break this; try IntrinsicDelaunay or the Barycentric DEC "
                              "formulation");
    return 0;
  }
  this->NumberOfFactorizations += result.Factored ? 1 : 0;
  if (result.Aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  for (const auto& mean : result.NonZeroMeans)
  {
    vtkWarningMacro("the source has a non-zero mean "
      << mean.first << " (component " << mean.second << ") on a connected part with no held "
      << "point (a closed surface, or Neumann): Delta u = f has no solution unless the "
         "integral of f is 0; solved with f minus its mean (field array "
         "CompatibilityCorrection)");
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  if (!result.Solution.allFinite())
  {
    vtkErrorMacro("the solution is not finite");
    return 0;
  }

  // ---- output ---------------------------------------------------------
  utils::StoreForm(
    output, complex, utils::Element::Vertex, result.Solution, this->OutputArrayName, 0, false);
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver",
    result.NumberOfUnknowns > 0 ? vtkDECLinearSolver::BackendName() : "none");
  auto corrections = vtkSmartPointer<vtkDoubleArray>::New();
  corrections->SetName("CompatibilityCorrection");
  corrections->SetNumberOfComponents(static_cast<int>(ncomp));
  corrections->SetNumberOfTuples(result.Correction.rows());
  for (vtkIdType k = 0; k < result.Correction.rows(); ++k)
  {
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      corrections->SetTypedComponent(k, static_cast<int>(c), result.Correction(k, c));
    }
  }
  output->GetFieldData()->RemoveArray("CompatibilityCorrection");
  output->GetFieldData()->AddArray(corrections);
  utils::SetFieldValue<vtkIdTypeArray>(output, "NumberOfFixedPoints", result.NumberOfHeld);
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay, solver.GetSystem().Flips);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkDECPoissonSolve::ExecuteDistributed(vtkDECExecution& execution)
{
  // The serial algorithm (vtkDECPoissonSolver) on the owned rows: the piece's K and M are
  // the whole mesh's there; components, held flags and means are global.
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  vtkDECDistributedSolver& solver = *execution.Solver;
  const vtkDECPartition& partition = *execution.Partition;
  const utils::InputForm& form = execution.Form;
  // Every check that can fail on one rank is agreed on before the next collective step.
  bool ok = utils::RequireElement(
    this, form, utils::Element::Vertex, "the Poisson source f is a 0-form (a point array)");
  if (!solver.AllAgree(ok))
  {
    return 0;
  }
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::Index ncomp = form.Values.cols();
  std::string error;
  utils::LaplaceOptions options;
  options.Formulation = this->Formulation;
  options.Mass = this->Mass;
  options.IntrinsicDelaunay = this->IntrinsicDelaunay;
  vtkDECLaplaceOptions coreOptions;
  vtkDECLaplaceSystem system;
  const vtkIdType numberOfVertices =
    solver.GlobalCount(vtkDECDistributedSolver::Element::Vertex);
  std::vector<unsigned char> held;
  Eigen::MatrixXd heldValues;
  ok = utils::ToCoreOptions(options, coreOptions, error) && system.Build(core, coreOptions, error) &&
    ReadHeldVertices(this, execution.Original, execution.Input, nullptr, core, partition,
      numberOfVertices, ncomp, held, heldValues, error);
  if (!ok)
  {
    vtkErrorMacro(<< error);
  }
  if (!solver.AllAgree(ok))
  {
    return 0;
  }
  if (!solver.AllAgree(system.NegativeWeights == 0)) // collective: every rank asks
  {
    // The piece's count is not the mesh's: counted again, each edge by one rank, said once.
    long long edges = 0;
    const long long negative = solver.CountNegativeWeights(system.Stiffness, partition, core, edges);
    if (solver.IsFirstRank())
    {
      utils::WarnNegativeWeights(this, static_cast<vtkIdType>(negative),
        static_cast<vtkIdType>(edges), options.NegativeWeightsRemedy);
    }
  }
  this->UpdateProgress(0.1);
  const Eigen::VectorXd& mass = system.Mass;

  // Held flags as the owners have them: a ghost vertex on the piece's own edge looks like a
  // boundary vertex here.
  Eigen::MatrixXd flags(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    flags(v, 0) = held[v] ? 1.0 : 0.0;
  }
  solver.UpdateGhosts(flags);
  const std::vector<vtkIdType>& component = solver.Components();
  const vtkIdType ncomponents = solver.NumberOfComponents();
  std::vector<double> componentHeld(ncomponents, 0.0);
  long long numberOfHeld = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    held[v] = flags(v, 0) != 0.0 && core.VertexIsReferenced[v];
    if (held[v] && partition.OwnsVertex(v))
    {
      componentHeld[component[v]] += 1.0;
      ++numberOfHeld;
    }
  }
  solver.SumInPlace(componentHeld);
  numberOfHeld = solver.Sum(numberOfHeld);
  if (this->BoundaryCondition == DIRICHLET && numberOfHeld == 0 &&
    (OptionalArrayName(this, 2) || this->DirichletPointIds) && solver.NumberOfRanks() > 0 &&
    solver.IsFirstRank())
  {
    vtkWarningMacro("the Dirichlet point selection holds no point of the mesh: the problem is "
                    "solved as a Neumann one (compatibility correction and mean-zero gauge)");
  }

  // Floating components (no held vertex): f loses its mean there, the vertex of smallest
  // global id is pinned, u gets mean zero.
  std::vector<vtkIdType> floatingIndex(ncomponents, -1);
  vtkIdType nfloating = 0;
  for (vtkIdType c = 0; c < ncomponents; ++c)
  {
    floatingIndex[c] = componentHeld[c] > 0.0 ? -1 : nfloating++;
  }
  std::vector<long long> pin(nfloating, std::numeric_limits<long long>::max());
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = component[v] >= 0 ? floatingIndex[component[v]] : -1;
    if (k >= 0 && core.VertexIsReferenced[v])
    {
      pin[k] = std::min<long long>(pin[k], partition.GlobalId(v));
    }
  }
  solver.MinInPlace(pin);
  auto floating = [&](vtkIdType v) {
    return core.VertexIsReferenced[v] && component[v] >= 0 ? floatingIndex[component[v]] : -1;
  };
  Eigen::MatrixXd f = form.Values;
  std::vector<double> sums(nfloating * (ncomp + 1), 0.0); // M-weighted sums of f, mass
  std::vector<double> largest(nfloating * ncomp, 0.0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0 && partition.OwnsVertex(v))
    {
      for (Eigen::Index c = 0; c < ncomp; ++c)
      {
        sums[k * (ncomp + 1) + c] += mass[v] * f(v, c);
        largest[k * ncomp + c] = std::max(largest[k * ncomp + c], std::abs(f(v, c)));
      }
      sums[k * (ncomp + 1) + ncomp] += mass[v];
    }
  }
  solver.SumInPlace(sums);
  solver.MaxInPlace(largest);
  Eigen::MatrixXd correction(nfloating, ncomp);
  Eigen::VectorXd totalMass(nfloating);
  std::vector<std::pair<double, Eigen::Index>> nonZeroMeans;
  for (vtkIdType k = 0; k < nfloating; ++k)
  {
    totalMass[k] = sums[k * (ncomp + 1) + ncomp];
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      correction(k, c) = sums[k * (ncomp + 1) + c] / totalMass[k];
    }
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      if (std::abs(correction(k, c)) > 1e-8 * largest[k * ncomp + c])
      {
        nonZeroMeans.emplace_back(correction(k, c), c);
        break;
      }
    }
  }
  // Not an unknown: held, pinned or unreferenced; their values are the held ones (0 pinned).
  std::vector<unsigned char> fixed(nv, 0);
  Eigen::MatrixXd fixedValues = Eigen::MatrixXd::Zero(nv, ncomp);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv, ncomp);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      f.row(v) -= correction.row(k);
    }
    fixed[v] = !core.VertexIsReferenced[v] || held[v] ||
      (k >= 0 && partition.GlobalId(v) == pin[k]);
    if (held[v] && heldValues.size() > 0)
    {
      fixedValues.row(v) = heldValues.row(v);
    }
    rhs.row(v) = -mass[v] * f.row(v);
  }
  ok = solver.SetOperator(system.Stiffness, 1.0, Eigen::VectorXd(), fixed,
         vtkDECDistributedSolver::Preconditioner::AMG, error);
  this->UpdateProgress(0.3);
  Eigen::MatrixXd u = fixedValues;
  ok = ok && solver.Solve(rhs, fixedValues, u, error);
  if (!solver.AllAgree(ok))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (nfloating > 0)
  {
    // Gauge: M-weighted mean zero on the floating components.
    std::vector<double> mean(nfloating * ncomp, 0.0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = floating(v);
      if (k >= 0 && partition.OwnsVertex(v))
      {
        for (Eigen::Index c = 0; c < ncomp; ++c)
        {
          mean[k * ncomp + c] += (mass[v] / totalMass[k]) * u(v, c);
        }
      }
    }
    solver.SumInPlace(mean);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = floating(v);
      for (Eigen::Index c = 0; k >= 0 && c < ncomp; ++c)
      {
        u(v, c) -= mean[k * ncomp + c];
      }
    }
  }
  if (solver.IsFirstRank())
  {
    for (const auto& m : nonZeroMeans)
    {
      vtkWarningMacro("the source has a non-zero mean "
        << m.first << " (component " << m.second << ") on a connected part with no held "
        << "point (a closed surface, or Neumann): Delta u = f has no solution unless the "
           "integral of f is 0; solved with f minus its mean (field array "
           "CompatibilityCorrection)");
    }
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, u, this->OutputArrayName, 0, false);
  solver.WriteReport(output);
  auto corrections = vtkSmartPointer<vtkDoubleArray>::New();
  corrections->SetName("CompatibilityCorrection");
  corrections->SetNumberOfComponents(static_cast<int>(ncomp));
  corrections->SetNumberOfTuples(nfloating);
  for (vtkIdType k = 0; k < nfloating; ++k)
  {
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      corrections->SetTypedComponent(k, static_cast<int>(c), correction(k, c));
    }
  }
  output->GetFieldData()->RemoveArray("CompatibilityCorrection");
  output->GetFieldData()->AddArray(corrections);
  utils::SetFieldValue<vtkIdTypeArray>(
    output, "NumberOfFixedPoints", static_cast<vtkIdType>(numberOfHeld));
  // Each piece flips its own edges, ghost layers included: no count equals the serial one.
  utils::ReportIntrinsicFlips(output, false, 0);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECPoissonSolve::ExecutionFinished()
{
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // factors and caches go back now
  }
}

void vtkDECPoissonSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "DirichletPointIds: "
     << (this->DirichletPointIds ? this->DirichletPointIds->GetNumberOfIds() : 0) << " ids\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
