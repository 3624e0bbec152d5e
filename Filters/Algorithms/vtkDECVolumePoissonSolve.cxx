// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumePoissonSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECPoissonSolver.h"
#include "vtkDECSelectedPoints.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSelection.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkDECVolumePoissonSolve);

vtkDECSetClampedPropertyMacro(vtkDECVolumePoissonSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);

namespace volume = vtkDECVolumeUtilities;

/// The solver; it holds its factor (from vtkDECFactorizationCache) between executions.
struct vtkDECVolumePoissonSolve::vtkInternals
{
  vtkDECPoissonSolver Solver;
};

vtkDECVolumePoissonSolve::vtkDECVolumePoissonSolve()
  : vtkDECVolumeLaplaceAlgorithm(/*acceptsMixedMass=*/false)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2); // port 1: the optional Dirichlet selection
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECVolumePoissonSolve::~vtkDECVolumePoissonSolve() = default;

vtkMTimeType vtkDECVolumePoissonSolve::GetMTime()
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
/// The point array selected for optional input `index`, nullptr when none is selected (no
/// name, an empty name or "None"); `error` when the named array is not a usable point array.
vtkDataArray* OptionalPointArray(vtkAlgorithm* self, int index, vtkUnstructuredGrid* input,
  const char* role, std::string& error)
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
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (!array)
  {
    error = std::string(role) + ": point array '" + name + "' not found (numeric point data)";
    return nullptr;
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    error = std::string(role) + ": point array '" + name + "' has " +
      std::to_string(array->GetNumberOfTuples()) + " tuples for " +
      std::to_string(input->GetNumberOfPoints()) + " points";
    return nullptr;
  }
  return array;
}
}

int vtkDECVolumePoissonSolve::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkDECVolumePoissonSolve::Execute(vtkDECVolumeExecution& execution)
{
  const volume::Form& form = execution.Form;
  if (form.Where != volume::Element::Vertex)
  {
    vtkErrorMacro(<< "the Poisson source f is a 0-form (a point array); the selected array is on "
                  << volume::ElementName(form.Where));
    return 0;
  }
  vtkUnstructuredGrid* input = execution.Input;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::Index ncomp = form.Values.cols();
  std::string error;

  // ---- the fixed set and its values ------------------------------------------------------
  vtkDataArray* values = OptionalPointArray(this, 1, input, "Dirichlet values", error);
  vtkDataArray* mask =
    error.empty() ? OptionalPointArray(this, 2, input, "Dirichlet point mask", error) : nullptr;
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkSelection* dirichletSelection = this->GetNumberOfInputConnections(1) > 0
    ? vtkSelection::GetData(execution.InputVector[1], 0)
    : nullptr;
  std::vector<unsigned char> held(nv, 0);
  const bool selection = mask || this->DirichletPointIds || dirichletSelection;
  if (this->BoundaryCondition == NEUMANN)
  {
    if (selection || values)
    {
      vtkWarningMacro("BoundaryCondition is Neumann: the Dirichlet point selection and values "
                      "are ignored");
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
    vtkIdList* ids = this->DirichletPointIds;
    for (vtkIdType k = 0; ids && k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType v = ids->GetId(k);
      if (v < 0 || v >= nv)
      {
        vtkErrorMacro(<< "DirichletPointIds: point id " << v << " is out of range [0, " << nv
                      << ")");
        return 0;
      }
      held[v] = 1;
    }
    // The complex's vertices are the grid's points: the grid is both input and "surface".
    if (!vtkDECSelectedPoints::Mark(dirichletSelection, input, input, held, error))
    {
      vtkErrorMacro(<< "Dirichlet selection: " << error);
      return 0;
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
    numberOfHeld += held[v];
  }
  if (values && values->GetNumberOfComponents() != ncomp)
  {
    vtkErrorMacro(<< "Dirichlet values array '" << values->GetName() << "' has "
                  << values->GetNumberOfComponents() << " components, the source has " << ncomp);
    return 0;
  }
  if (this->BoundaryCondition == DIRICHLET && numberOfHeld == 0)
  {
    vtkWarningMacro("the Dirichlet point selection holds no point of the grid: the problem is "
                    "solved as a Neumann one (compatibility correction and mean-zero gauge)");
  }
  Eigen::MatrixXd heldValues = Eigen::MatrixXd::Zero(nv, ncomp);
  for (vtkIdType v = 0; values && v < nv; ++v)
  {
    for (Eigen::Index c = 0; held[v] && c < ncomp; ++c)
    {
      heldValues(v, c) = values->GetComponent(v, static_cast<int>(c));
    }
  }
  if (!heldValues.allFinite())
  {
    vtkErrorMacro("the Dirichlet values contain NaN or Inf on held points");
    return 0;
  }

  // ---- solve (vtkDECPoissonSolver: compatibility, gauge, the shared factor of K) ----------
  vtkDECLaplaceOptions coreOptions;
  vtkDECPoissonSolver& solver = this->Internals->Solver;
  if (!this->GetCoreLaplaceOptions(coreOptions, error) ||
    !solver.SetSystem(complex, coreOptions, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->UpdateProgress(0.1);
  vtkDECPoissonSolver::Result result;
  auto progress = [this](double fraction) {
    this->UpdateProgress(0.1 + 0.85 * fraction);
    return !this->CheckAbort();
  };
  const bool solved = solver.Solve(held, form.Values, heldValues, result, error, progress);
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // the factor's memory goes back now
  }
  if (!solved)
  {
    vtkErrorMacro(<< error << ". The stiffness K = d0^T *1 d0 must be positive definite on "
                              "the free vertices: negative circumcentric weights (poorly "
                              "shaped tetrahedra) can break this; try the Barycentric DEC "
                              "formulation");
    return 0;
  }
  this->NumberOfFactorizations += result.Factored ? 1 : 0;
  if (result.Aborted || this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  for (const auto& mean : result.NonZeroMeans)
  {
    vtkWarningMacro("the source has a non-zero mean "
      << mean.first << " (component " << mean.second << ") on a connected part with no held "
      << "point (Neumann): Delta u = f has no solution unless the integral of f is 0; "
         "solved with f minus its mean (field array CompatibilityCorrection)");
  }
  if (!result.Solution.allFinite())
  {
    vtkErrorMacro("the solution is not finite");
    return 0;
  }

  // ---- output --------------------------------------------------------------------------------
  vtkUnstructuredGrid* output = execution.Output;
  volume::StoreForm(
    output, volume::Element::Vertex, result.Solution, this->OutputArrayName, 0, false);
  vtkFieldData* fieldData = output->GetFieldData();
  vtkDECFilterUtilities::SetFieldValue<vtkStringArray>(
    fieldData, "DECSolver", result.NumberOfUnknowns > 0 ? vtkDECLinearSolver::BackendName() : "none");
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
  fieldData->RemoveArray("CompatibilityCorrection");
  fieldData->AddArray(corrections);
  vtkDECFilterUtilities::SetFieldValue<vtkIdTypeArray>(fieldData, "NumberOfFixedPoints", numberOfHeld);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumePoissonSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "DirichletPointIds: "
     << (this->DirichletPointIds ? this->DirichletPointIds->GetNumberOfIds() : 0) << " ids\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
