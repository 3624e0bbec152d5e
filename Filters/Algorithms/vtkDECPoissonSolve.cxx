// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPoissonSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECLinearSolver.h"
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
#include "vtkStringArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkDECPoissonSolve);

vtkDECSetClampedPropertyMacro(vtkDECPoissonSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);
vtkDECSetClampedPropertyMacro(vtkDECPoissonSolve, Mass, int, MASS_BARYCENTRIC, MASS_MIXED);
vtkDECSetClampedPropertyMacro(vtkDECPoissonSolve, Formulation, int, COTAN, BARYCENTRIC_DEC);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The Laplace system and the factorization kept between executions, with what identifies them.
struct vtkDECPoissonSolve::vtkInternals
{
  // K and M for (complex, MTime, options).
  vtkWeakPointer<vtkDECComplex> SystemComplex;
  vtkMTimeType SystemTime = 0;
  int Formulation = -1, Mass = -1;
  bool IntrinsicDelaunay = false;
  utils::LaplaceSystem System;

  bool SystemMatches(vtkDECComplex* complex, int formulation, int mass, bool intrinsic) const
  {
    return this->SystemComplex == complex && this->SystemTime == complex->GetMTime() &&
      this->Formulation == formulation && this->Mass == mass &&
      this->IntrinsicDelaunay == intrinsic;
  }

  // The factor of K on the unknowns; Status[v]: 0 unknown, 1 held, 2 pinned, 3 unused.
  vtkDECLinearSolver Solver;
  std::vector<unsigned char> FactorStatus;
  bool FactorValid = false;
};

vtkDECPoissonSolve::vtkDECPoissonSolve()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECPoissonSolve::~vtkDECPoissonSolve() = default;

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

int vtkDECPoissonSolve::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  utils::Execution execution;
  const utils::Start start = utils::BeginExecution(
    this, inputVector, outputVector, /*needMetric=*/true, /*readForm=*/true, execution);
  if (start != utils::Start::Proceed)
  {
    return start == utils::Start::Finished ? 1 : 0;
  }
  vtkPolyData* input = execution.Input;
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!utils::RequireElement(
        this, form, utils::Element::Vertex, "the Poisson source f is a 0-form (a point array)"))
  {
    return 0;
  }
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::Index ncomp = form.Values.cols();
  std::string error;

  // ---- K and M (cached) ------------------------------------------------
  vtkInternals& cache = *this->Internals;
  if (!cache.SystemMatches(complex, this->Formulation, this->Mass, this->IntrinsicDelaunay))
  {
    cache.SystemComplex = nullptr;
    cache.FactorValid = false;
    utils::LaplaceOptions options;
    options.Formulation = this->Formulation;
    options.Mass = this->Mass;
    options.IntrinsicDelaunay = this->IntrinsicDelaunay;
    if (!utils::BuildLaplaceSystem(nullptr, core, options, cache.System, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    cache.SystemComplex = complex;
    cache.SystemTime = complex->GetMTime();
    cache.Formulation = this->Formulation;
    cache.Mass = this->Mass;
    cache.IntrinsicDelaunay = this->IntrinsicDelaunay;
  }
  // Warned on every execution, also when the operator comes from the cache.
  utils::WarnNegativeWeights(this, cache.System.NegativeWeights, core.NumberOfEdges(),
    utils::LaplaceOptions().NegativeWeightsRemedy);
  const SparseMatrix& stiffness = cache.System.Stiffness;
  const Eigen::VectorXd& mass = cache.System.Mass;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && !(mass[v] > 0.0))
    {
      vtkErrorMacro("vertex " << v << " has a non-positive mass (" << mass[v]
                              << "); the Poisson solve needs a positive mass: use Mass Mixed "
                                 "or Barycentric");
      return 0;
    }
  }
  this->UpdateProgress(0.1);

  // ---- the fixed set and the held values ---------------------------------
  enum Status : unsigned char
  {
    Unknown = 0,
    Held = 1,
    Pinned = 2,
    Unused = 3
  };
  std::vector<unsigned char> status(nv, Unknown);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (!core.VertexIsReferenced[v])
    {
      status[v] = Unused;
    }
  }
  vtkDataArray* values = OptionalPointArray(this, 1, input, "Dirichlet values", error);
  vtkDataArray* mask = error.empty()
    ? OptionalPointArray(this, 2, input, "Dirichlet point mask", error)
    : nullptr;
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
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
    if (mask)
    {
      for (vtkIdType v = 0; v < nv; ++v)
      {
        bool fixed = false;
        for (int c = 0; c < mask->GetNumberOfComponents(); ++c)
        {
          fixed = fixed || mask->GetComponent(v, c) != 0.0;
        }
        if (fixed && status[v] == Unknown)
        {
          status[v] = Held;
        }
      }
    }
    if (this->DirichletPointIds)
    {
      for (vtkIdType k = 0; k < this->DirichletPointIds->GetNumberOfIds(); ++k)
      {
        const vtkIdType v = this->DirichletPointIds->GetId(k);
        if (v < 0 || v >= nv)
        {
          vtkErrorMacro("DirichletPointIds: point id " << v << " is out of range [0, " << nv
                                                       << ")");
          return 0;
        }
        if (status[v] == Unknown)
        {
          status[v] = Held;
        }
      }
    }
  }
  else
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (status[v] == Unknown && core.VertexIsBoundary[v])
      {
        status[v] = Held;
      }
    }
  }
  if (values && values->GetNumberOfComponents() != ncomp)
  {
    vtkErrorMacro("Dirichlet values array '" << values->GetName() << "' has "
                                             << values->GetNumberOfComponents()
                                             << " components, the source has " << ncomp);
    return 0;
  }
  vtkIdType numberOfHeld = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    numberOfHeld += status[v] == Held;
  }
  if (this->BoundaryCondition == DIRICHLET && selection && numberOfHeld == 0)
  {
    vtkWarningMacro("the Dirichlet point selection holds no point of the mesh: the problem is "
                    "solved as a Neumann one (compatibility correction and mean-zero gauge)");
  }

  // ---- compatibility and gauge on the components without held points ----
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomponents = core.NumberOfComponents();
  std::vector<unsigned char> componentHeld(ncomponents, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (status[v] == Held)
    {
      componentHeld[component[v]] = 1;
    }
  }
  std::vector<vtkIdType> floatingIndex(ncomponents, -1);
  vtkIdType nfloating = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    // The first (smallest id) vertex of each floating component is pinned.
    if (status[v] == Unknown && !componentHeld[component[v]] && floatingIndex[component[v]] < 0)
    {
      floatingIndex[component[v]] = nfloating++;
      status[v] = Pinned;
    }
  }
  Eigen::MatrixXd f = form.Values;
  Eigen::MatrixXd weightedSum = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::MatrixXd largest = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::VectorXd totalMass = Eigen::VectorXd::Zero(nfloating);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = status[v] == Unused ? -1 : floatingIndex[component[v]];
    if (k >= 0)
    {
      weightedSum.row(k) += mass[v] * f.row(v);
      largest.row(k) = largest.row(k).cwiseMax(f.row(v).cwiseAbs());
      totalMass[k] += mass[v];
    }
  }
  Eigen::MatrixXd correction(nfloating, ncomp);
  for (vtkIdType k = 0; k < nfloating; ++k)
  {
    correction.row(k) = weightedSum.row(k) / totalMass[k];
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      if (std::abs(correction(k, c)) > 1e-8 * largest(k, c))
      {
        vtkWarningMacro("the source has a non-zero mean "
          << correction(k, c) << " (component " << c << ") on a connected part with no held "
          << "point (a closed surface, or Neumann): Delta u = f has no solution unless the "
             "integral of f is 0; solved with f minus its mean (field array "
             "CompatibilityCorrection)");
        break;
      }
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = status[v] == Unused ? -1 : floatingIndex[component[v]];
    if (k >= 0)
    {
      f.row(v) -= correction.row(k);
    }
  }

  // ---- factor K on the unknowns (cached) ----------------------------------
  std::vector<int> unknownIndex(nv, -1);
  int nunknown = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (status[v] == Unknown)
    {
      unknownIndex[v] = nunknown++;
    }
  }
  if (!(cache.FactorValid && cache.FactorStatus == status) && nunknown > 0)
  {
    cache.FactorValid = false;
    const SparseMatrix reduced =
      vtkDECLaplaceSystem::Restrict(stiffness, 1.0, Eigen::VectorXd(), unknownIndex, nunknown);
    this->UpdateProgress(0.2);
    if (!cache.Solver.Factorize(reduced, error))
    {
      vtkErrorMacro(<< error << ". The stiffness K = d0^T *1 d0 must be positive definite on "
                                "the free vertices: negative cotan weights (obtuse triangles) "
                                "can break this; try IntrinsicDelaunay or the Barycentric DEC "
                                "formulation");
      return 0;
    }
    ++this->NumberOfFactorizations;
    cache.FactorStatus = status;
    cache.FactorValid = true;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.7);

  // ---- right-hand side -M f - K_(free, held) u_held, solve ----------------
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(nv, ncomp);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (status[v] == Held && values)
    {
      for (Eigen::Index c = 0; c < ncomp; ++c)
      {
        u(v, c) = values->GetComponent(v, c);
      }
    }
  }
  if (!u.allFinite())
  {
    vtkErrorMacro("the Dirichlet values contain NaN or Inf on held points");
    return 0;
  }
  if (nunknown > 0)
  {
    const Eigen::MatrixXd heldFlux = stiffness * u; // u is zero off the held points here
    Eigen::MatrixXd rhs(nunknown, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknownIndex[v] >= 0)
      {
        rhs.row(unknownIndex[v]) = -mass[v] * f.row(v) - heldFlux.row(v);
      }
    }
    const Eigen::MatrixXd solution = cache.Solver.Solve(rhs);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknownIndex[v] >= 0)
      {
        u.row(v) = solution.row(unknownIndex[v]);
      }
    }
  }
  // Gauge: M-weighted mean zero on the floating components.
  if (nfloating > 0)
  {
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(nfloating, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = status[v] == Unused ? -1 : floatingIndex[component[v]];
      if (k >= 0)
      {
        // Weights m_v / total <= 1: m_v u_v itself can overflow (it scales as length^4).
        mean.row(k) += (mass[v] / totalMass[k]) * u.row(v);
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = status[v] == Unused ? -1 : floatingIndex[component[v]];
      if (k >= 0)
      {
        u.row(v) -= mean.row(k);
      }
    }
  }
  if (!u.allFinite())
  {
    vtkErrorMacro("the solution is not finite");
    return 0;
  }

  // ---- output ---------------------------------------------------------
  utils::StoreForm(output, complex, utils::Element::Vertex, u, this->OutputArrayName, 0, false);
  vtkFieldData* fd = output->GetFieldData();
  utils::SetFieldValue<vtkStringArray>(
    output, "DECSolver", nunknown > 0 ? vtkDECLinearSolver::BackendName() : "none");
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
  fd->RemoveArray("CompatibilityCorrection");
  fd->AddArray(corrections);
  utils::SetFieldValue<vtkIdTypeArray>(output, "NumberOfFixedPoints", numberOfHeld);
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay, cache.System.Flips);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECPoissonSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "Mass: " << this->Mass << "\n";
  os << indent << "Formulation: " << this->Formulation << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "DirichletPointIds: "
     << (this->DirichletPointIds ? this->DirichletPointIds->GetNumberOfIds() : 0) << " ids\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
