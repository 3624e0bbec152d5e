// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHeatSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECHeatSolver.h"
#include "vtkDECLinearSolver.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

vtkStandardNewMacro(vtkDECHeatSolve);

vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, Time, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, TimeScale, int, TIME_ABSOLUTE, TIME_SURFACE_AREA);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, NumberOfSteps, int, 1, VTK_INT_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, DiffusionCoefficient, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, Scheme, int, BACKWARD_EULER, CRANK_NICOLSON);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);
vtkDECSetClampedPropertyMacro(
  vtkDECHeatSolve, LinearSolver, int, LINEAR_SOLVER_AUTOMATIC, LINEAR_SOLVER_ITERATIVE);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The solver (it holds its factors between executions) and the last state of an animated run.
struct vtkDECHeatSolve::vtkInternals
{
  vtkDECHeatSolver Solver;

  // The last state of an animated run (ReportTimeSteps), to continue forward.
  struct StateKey
  {
    vtkDECComplex* Complex = nullptr;
    vtkMTimeType ComplexTime = 0;
    vtkDataArray* Array = nullptr;
    vtkMTimeType ArrayTime = 0;
    double Dt = 0, Alpha = 0;
    int Scheme = -1, BoundaryCondition = -1, Mass = -1, Formulation = -1;
    bool IntrinsicDelaunay = false;
    bool operator==(const StateKey& o) const
    {
      return this->Complex == o.Complex && this->ComplexTime == o.ComplexTime &&
        this->Array == o.Array && this->ArrayTime == o.ArrayTime && this->Dt == o.Dt &&
        this->Alpha == o.Alpha && this->Scheme == o.Scheme &&
        this->BoundaryCondition == o.BoundaryCondition && this->Mass == o.Mass &&
        this->Formulation == o.Formulation &&
        this->IntrinsicDelaunay == o.IntrinsicDelaunay;
    }
  };
  StateKey LastKey;
  vtkWeakPointer<vtkDECComplex> LastComplex; // guards LastKey.Complex against reuse
  vtkWeakPointer<vtkDataArray> LastArray;
  Eigen::MatrixXd LastState;
  int LastSteps = -1;

  /// Continue an animated run from its last state when only the requested time moved on.
  int Resume(const StateKey& key, vtkDataArray* array, int steps, Eigen::MatrixXd& u) const
  {
    if (this->LastComplex == key.Complex && this->LastArray == array && this->LastKey == key &&
      this->LastSteps >= 0 && this->LastSteps <= steps)
    {
      u = this->LastState;
      return this->LastSteps;
    }
    return 0;
  }
};

vtkDECHeatSolve::vtkDECHeatSolve()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECHeatSolve::~vtkDECHeatSolve() = default;

const char* vtkDECHeatSolve::GetSolverName()
{
  return vtkDECLinearSolver::BackendName();
}

namespace
{
/// The filter's properties as the core solver's options (the one place they are converted).
bool SolverOptions(vtkDECHeatSolve* self, vtkDECComplex* complex,
  vtkDECHeatSolver::Options& options, std::string& error)
{
  // Time in units of the surface area (TimeScale SurfaceArea) or absolute.
  double timeScale = 1.0;
  if (self->GetTimeScale() == vtkDECHeatSolve::TIME_SURFACE_AREA)
  {
    const auto& areas = complex->GetPrivate().TriangleAreas();
    timeScale = std::accumulate(areas.begin(), areas.end(), 0.0);
  }
  vtkDECFilterUtilities::LaplaceOptions laplace;
  laplace.Mass = self->GetMass();
  laplace.Formulation = self->GetFormulation();
  laplace.IntrinsicDelaunay = self->GetIntrinsicDelaunay();
  options.Scheme = self->GetScheme() == vtkDECHeatSolve::FORWARD_EULER
    ? vtkDECHeatSolver::SchemeType::ForwardEuler
    : self->GetScheme() == vtkDECHeatSolve::CRANK_NICOLSON
    ? vtkDECHeatSolver::SchemeType::CrankNicolson
    : vtkDECHeatSolver::SchemeType::BackwardEuler;
  options.Boundary = self->GetBoundaryCondition() == vtkDECHeatSolve::DIRICHLET
    ? vtkDECHeatSolver::BoundaryType::Dirichlet
    : vtkDECHeatSolver::BoundaryType::Neumann;
  options.DiffusionCoefficient = self->GetDiffusionCoefficient();
  options.Solver = self->GetLinearSolver() == vtkDECHeatSolve::LINEAR_SOLVER_DIRECT
    ? vtkDECLinearSolver::Method::Direct
    : self->GetLinearSolver() == vtkDECHeatSolve::LINEAR_SOLVER_ITERATIVE
    ? vtkDECLinearSolver::Method::Iterative
    : vtkDECLinearSolver::Method::Automatic;
  options.TimeStep = self->GetTime() * timeScale / self->GetNumberOfSteps();
  return vtkDECFilterUtilities::ToCoreOptions(laplace, options.Laplace, error);
}

/// The solver's warnings about this run (unstable explicit steps, imprecise Dirichlet solves).
void WarnAboutTheRun(vtkDECHeatSolve* self, const vtkDECHeatSolver::Diagnostics& report, double dt)
{
  const double alpha = self->GetDiffusionCoefficient();
  if (report.Unstable)
  {
    vtkWarningWithObjectMacro(self, "ForwardEuler is unstable with this step: alpha dt = "
      << alpha * dt << " exceeds 2 / lambda_max = " << 2.0 / report.LargestEigenvalue
      << " (power-iteration estimate); use at least "
      << static_cast<long long>(std::ceil(
           alpha * dt * self->GetNumberOfSteps() * report.LargestEigenvalue / 2.0))
      << " steps or BackwardEuler");
  }
  if (report.ImpreciseDirichlet)
  {
    vtkWarningWithObjectMacro(self, "alpha dt = " << report.Shift << " is so large that the mass "
      "is below the rounding of alpha dt K (ratio " << report.Ratio << "): on the closed "
      "components of this Dirichlet run the heat's mean is restored from its conservation, but "
      "the rest of the solution there carries rounding errors of about " << report.Ratio * 1.1e-16
      << " relative; use a smaller Time or more NumberOfSteps");
  }
}
}

int vtkDECHeatSolve::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->ReportTimeSteps)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const int n = this->Time > 0.0 ? this->NumberOfSteps : 0;
    std::vector<double> times(n + 1);
    for (int k = 0; k <= n; ++k)
    {
      times[k] = n > 0 ? this->Time * k / n : 0.0;
    }
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
      static_cast<int>(times.size()));
    double range[2] = { 0.0, this->Time };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkDECHeatSolve::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!(this->DiffusionCoefficient > 0.0) || !std::isfinite(this->Time))
  {
    vtkErrorMacro("DiffusionCoefficient must be positive and Time finite (got "
      << this->DiffusionCoefficient << ", " << this->Time << ")");
    return 0;
  }
  if (!utils::RequireElement(this, form, utils::Element::Vertex, "heat flow acts on 0-forms"))
  {
    return 0;
  }
  std::string error;
  vtkDECHeatSolver::Options options;
  vtkDECHeatSolver& solver = this->Internals->Solver;
  if (!SolverOptions(this, complex, options, error) || !solver.Setup(complex, options, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  utils::WarnNegativeWeights(this, solver.GetSystem().NegativeWeights,
    complex->GetPrivate().NumberOfEdges(), utils::LaplaceOptions().NegativeWeightsRemedy);
  if (solver.GetDiagnostics().DirichletOnClosedMesh)
  {
    vtkWarningMacro("Dirichlet boundary condition on a closed mesh: there is no boundary to "
                    "hold, the solve is the Neumann one");
  }

  // The steps to take: all of them, or up to the requested time of an animated run.
  Eigen::MatrixXd u = form.Values;
  const double dt = options.TimeStep;
  // The animation's times are in the units of Time (k Time / NumberOfSteps).
  const double reportedStep = this->Time / this->NumberOfSteps;
  int steps = this->Time > 0.0 ? this->NumberOfSteps : 0;
  vtkInformation* outInfo = execution.OutputVector->GetInformationObject(0);
  const bool animated =
    this->ReportTimeSteps && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  int firstStep = 0;
  const vtkInternals::StateKey key{ complex, complex->GetMTime(), form.Array,
    form.Array->GetMTime(), dt, this->DiffusionCoefficient, this->Scheme,
    this->BoundaryCondition, this->Mass, this->Formulation, this->IntrinsicDelaunay };
  if (animated)
  {
    const double requested = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    steps = steps > 0 ? static_cast<int>(std::min<double>(
                          steps, std::max(0.0, std::round(requested / reportedStep))))
                      : 0;
    firstStep = this->Internals->Resume(key, form.Array, steps, u);
  }

  bool aborted = false;
  const bool ok = solver.Advance(u, form.Values, firstStep, steps,
    [this](double fraction) {
      this->UpdateProgress(fraction);
      return !this->CheckAbort();
    },
    aborted, error);
  const vtkDECHeatSolver::Diagnostics& report = solver.GetDiagnostics();
  this->NumberOfFactorizations += report.Factorizations;
  WarnAboutTheRun(this, report, dt);
  if (!ok)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  if (!u.allFinite())
  {
    vtkErrorMacro("the solution is not finite (ForwardEuler beyond its stability bound?)");
    return 0;
  }
  if (animated)
  {
    vtkInternals& last = *this->Internals;
    last.LastKey = key;
    last.LastComplex = complex;
    last.LastArray = form.Array;
    last.LastState = u;
    last.LastSteps = steps;
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), steps * reportedStep);
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, u, this->OutputArrayName, 0, false);
  utils::SetFieldValue<vtkDoubleArray>(output, "HeatTime", steps * dt);
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver",
    report.Implicit ? report.SolverName.c_str() : "none (explicit)");
  utils::SetFieldValue<vtkIdTypeArray>(
    output, "DECSolverIterations", static_cast<vtkIdType>(report.Iterations));
  utils::AddEdgesArray(output, complex);
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay, solver.GetSystem().Flips);
  return 1;
}

void vtkDECHeatSolve::ExecutionFinished()
{
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // factors and caches go back now
  }
}

void vtkDECHeatSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "TimeScale: " << (this->TimeScale == TIME_ABSOLUTE ? "Absolute" : "SurfaceArea")
     << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "DiffusionCoefficient: " << this->DiffusionCoefficient << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "LinearSolver: " << this->LinearSolver << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "ReportTimeSteps: " << this->ReportTimeSteps << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
