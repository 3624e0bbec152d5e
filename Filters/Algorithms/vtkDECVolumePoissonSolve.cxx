// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumePoissonSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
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
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkDECVolumePoissonSolve);

vtkDECSetClampedPropertyMacro(vtkDECVolumePoissonSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);
vtkDECSetEnumPropertyMacro(vtkDECVolumePoissonSolve, Mass, MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC);
vtkDECSetEnumPropertyMacro(vtkDECVolumePoissonSolve, Formulation, BARYCENTRIC_DEC, COTAN);

namespace volume = vtkDECVolumeUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The factor of K on the unknowns, and what it was made from (kept between executions).
struct vtkDECVolumePoissonSolve::vtkInternals
{
  vtkWeakPointer<vtkDECComplex> Complex;
  vtkMTimeType ComplexTime = 0;
  int Formulation = -1;
  std::vector<int> Unknowns;
  std::shared_ptr<const vtkDECLinearSolver> Factor;
};

vtkDECVolumePoissonSolve::vtkDECVolumePoissonSolve()
  : Internals(new vtkInternals)
{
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
  std::vector<unsigned char> held(nv, 0);
  const bool selection = mask || this->DirichletPointIds;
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
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(nv, ncomp);
  for (vtkIdType v = 0; values && v < nv; ++v)
  {
    for (Eigen::Index c = 0; held[v] && c < ncomp; ++c)
    {
      u(v, c) = values->GetComponent(v, static_cast<int>(c));
    }
  }
  if (!u.allFinite())
  {
    vtkErrorMacro("the Dirichlet values contain NaN or Inf on held points");
    return 0;
  }

  // ---- K and M -----------------------------------------------------------------------------
  const std::vector<double>& star1 = core.VolumeStar(1, this->Formulation);
  const SparseMatrix stiffness = core.Stiffness(
    Eigen::Map<const Eigen::VectorXd>(star1.data(), static_cast<Eigen::Index>(star1.size())));
  const std::vector<double>& mass = core.VolumeStar(0, this->Mass);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && !(mass[v] > 0.0))
    {
      vtkErrorMacro(<< "vertex " << v << " has a non-positive mass (" << mass[v]
                    << ", Mass " << vtkDECOptions::GetGeometryName(this->Mass)
                    << "); the Poisson solve needs a positive mass: use Mass Barycentric");
      return 0;
    }
  }
  this->UpdateProgress(0.1);

  // ---- unknowns, pinned vertices, compatibility --------------------------------------------
  // Every component with no held vertex floats: its smallest vertex is pinned to 0, f loses
  // its M-weighted mean there, and u gets M-weighted mean zero (vtkDECPoissonSolver's rules).
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomponents = core.NumberOfComponents();
  std::vector<unsigned char> componentHeld(ncomponents, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (held[v])
    {
      componentHeld[component[v]] = 1;
    }
  }
  std::vector<vtkIdType> floatingIndex(ncomponents, -1);
  vtkIdType nfloating = 0;
  std::vector<int> unknown(nv, -1);
  int nunknown = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (!core.VertexIsReferenced[v] || held[v])
    {
      continue;
    }
    const vtkIdType c = component[v];
    if (!componentHeld[c] && floatingIndex[c] < 0)
    {
      floatingIndex[c] = nfloating++; // pinned, not an unknown
      continue;
    }
    unknown[v] = nunknown++;
  }
  auto floating = [&](vtkIdType v) {
    return core.VertexIsReferenced[v] ? floatingIndex[component[v]] : -1;
  };
  Eigen::MatrixXd f = form.Values;
  Eigen::MatrixXd correction = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::MatrixXd largest = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::VectorXd totalMass = Eigen::VectorXd::Zero(nfloating);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      totalMass[k] += mass[v];
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      correction.row(k) += (mass[v] / totalMass[k]) * f.row(v);
      largest.row(k) = largest.row(k).cwiseMax(f.row(v).cwiseAbs());
    }
  }
  for (vtkIdType k = 0; k < nfloating; ++k)
  {
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      if (std::abs(correction(k, c)) > 1e-8 * largest(k, c))
      {
        vtkWarningMacro("the source has a non-zero mean "
          << correction(k, c) << " (component " << c << ") on a connected part with no held "
          << "point (Neumann): Delta u = f has no solution unless the integral of f is 0; "
             "solved with f minus its mean (field array CompatibilityCorrection)");
        break;
      }
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      f.row(v) -= correction.row(k);
    }
  }

  // ---- factor K on the unknowns, or reuse the kept factor -----------------------------------
  vtkInternals& kept = *this->Internals;
  if (nunknown > 0 &&
    !(kept.Factor && kept.Complex == complex && kept.ComplexTime == complex->GetMTime() &&
      kept.Formulation == this->Formulation && kept.Unknowns == unknown))
  {
    kept.Factor.reset();
    auto factor = std::make_shared<vtkDECLinearSolver>();
    const SparseMatrix reduced =
      vtkDECLaplaceSystem::Restrict(stiffness, 1.0, Eigen::VectorXd(), unknown, nunknown);
    const bool factored = factor->Factorize(reduced, error, [this](double fraction) {
      this->UpdateProgress(0.1 + 0.8 * fraction);
      return !this->CheckAbort();
    });
    if (!factored && error.empty())
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return 1;
    }
    if (!factored)
    {
      vtkErrorMacro(<< error << ". The stiffness K = d0^T *1 d0 must be positive definite on "
                                "the free vertices: negative circumcentric weights (poorly "
                                "shaped tetrahedra) can break this; try the Barycentric DEC "
                                "formulation");
      return 0;
    }
    ++this->NumberOfFactorizations;
    kept.Factor = factor;
    kept.Complex = complex;
    kept.ComplexTime = complex->GetMTime();
    kept.Formulation = this->Formulation;
    kept.Unknowns = unknown;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- right-hand side -M f - K_(free, held) u_held, solve, gauge -------------------------
  if (nunknown > 0)
  {
    const Eigen::MatrixXd heldFlux = stiffness * u; // u is zero off the held points here
    Eigen::MatrixXd rhs(nunknown, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknown[v] >= 0)
      {
        rhs.row(unknown[v]) = -mass[v] * f.row(v) - heldFlux.row(v);
      }
    }
    const Eigen::MatrixXd solution = kept.Factor->Solve(rhs);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknown[v] >= 0)
      {
        u.row(v) = solution.row(unknown[v]);
      }
    }
  }
  if (nfloating > 0)
  {
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(nfloating, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = floating(v);
      if (k >= 0)
      {
        mean.row(k) += (mass[v] / totalMass[k]) * u.row(v);
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = floating(v);
      if (k >= 0)
      {
        u.row(v) -= mean.row(k);
      }
    }
  }
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // the factor's memory goes back now
  }
  if (!u.allFinite())
  {
    vtkErrorMacro("the solution is not finite");
    return 0;
  }

  // ---- output --------------------------------------------------------------------------------
  vtkUnstructuredGrid* output = execution.Output;
  volume::StoreForm(output, volume::Element::Vertex, u, this->OutputArrayName, 0, false);
  vtkFieldData* fieldData = output->GetFieldData();
  vtkDECFilterUtilities::SetFieldValue<vtkStringArray>(
    fieldData, "DECSolver", nunknown > 0 ? vtkDECLinearSolver::BackendName() : "none");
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
  os << indent << "Mass: " << vtkDECOptions::GetGeometryName(this->Mass) << "\n";
  os << indent << "Formulation: " << vtkDECOptions::GetGeometryName(this->Formulation) << "\n";
  os << indent << "DirichletPointIds: "
     << (this->DirichletPointIds ? this->DirichletPointIds->GetNumberOfIds() : 0) << " ids\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
