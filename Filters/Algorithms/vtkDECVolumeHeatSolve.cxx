// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeHeatSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECHeatSolver.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

vtkStandardNewMacro(vtkDECVolumeHeatSolve);

vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, Time, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, TimeScale, int, TIME_ABSOLUTE, TIME_VOLUME);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, NumberOfSteps, int, 1, VTK_INT_MAX);
vtkDECSetClampedPropertyMacro(
  vtkDECVolumeHeatSolve, DiffusionCoefficient, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, Scheme, int, BACKWARD_EULER, CRANK_NICOLSON);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);

namespace volume = vtkDECVolumeUtilities;

/// The solver; it holds its factors (from vtkDECFactorizationCache) between executions.
struct vtkDECVolumeHeatSolve::vtkInternals
{
  vtkDECHeatSolver Solver;
};

vtkDECVolumeHeatSolve::vtkDECVolumeHeatSolve()
  : vtkDECVolumeLaplaceAlgorithm(/*acceptsMixedMass=*/false)
  , Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECVolumeHeatSolve::~vtkDECVolumeHeatSolve() = default;

int vtkDECVolumeHeatSolve::Execute(vtkDECVolumeExecution& execution)
{
  const volume::Form& form = execution.Form;
  if (form.Where != volume::Element::Vertex)
  {
    vtkErrorMacro(<< "heat flow acts on 0-forms: the initial condition must be a point array; "
                     "the selected array is on "
                  << volume::ElementName(form.Where));
    return 0;
  }
  if (!(this->DiffusionCoefficient > 0.0) || !std::isfinite(this->Time))
  {
    vtkErrorMacro("DiffusionCoefficient must be positive and Time finite (got "
      << this->DiffusionCoefficient << ", " << this->Time << ")");
    return 0;
  }
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();

  // ---- the step and the solver's options ------------------------------------------------
  double timeScale = 1.0;
  if (this->TimeScale == TIME_VOLUME)
  {
    // V^(2/3): a squared length, as the surfaces' total area (a Time means the same at any size).
    double total = 0.0;
    for (const double volume : core.TetrahedronVolumes())
    {
      total += std::abs(volume);
    }
    timeScale = std::cbrt(total) * std::cbrt(total);
  }
  const int steps = this->Time > 0.0 ? this->NumberOfSteps : 0;
  const double dt = this->Time * timeScale / this->NumberOfSteps;
  vtkDECHeatSolver::Options options;
  options.Scheme = this->Scheme == FORWARD_EULER ? vtkDECHeatSolver::SchemeType::ForwardEuler
    : this->Scheme == CRANK_NICOLSON             ? vtkDECHeatSolver::SchemeType::CrankNicolson
                                                 : vtkDECHeatSolver::SchemeType::BackwardEuler;
  options.Boundary = this->BoundaryCondition == DIRICHLET
    ? vtkDECHeatSolver::BoundaryType::Dirichlet
    : vtkDECHeatSolver::BoundaryType::Neumann;
  options.DiffusionCoefficient = this->DiffusionCoefficient;
  options.TimeStep = dt;
  options.Solver = vtkDECLinearSolver::Method::Direct; // every implicit step a direct solve
  std::string error;
  vtkDECHeatSolver& solver = this->Internals->Solver;
  if (!this->GetCoreLaplaceOptions(options.Laplace, error) ||
    !solver.Setup(complex, options, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->UpdateProgress(0.05);

  // ---- the steps (vtkDECHeatSolver: schemes, conserved heat, the shared factor) -----------
  Eigen::MatrixXd u = form.Values;
  bool aborted = false;
  const bool ok = solver.Advance(u, form.Values, 0, steps,
    [this](double fraction) {
      this->UpdateProgress(0.05 + 0.95 * fraction);
      return !this->CheckAbort();
    },
    aborted, error);
  const vtkDECHeatSolver::Diagnostics report = solver.GetDiagnostics();
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // the factor's memory goes back now
  }
  this->NumberOfFactorizations += report.Factorizations;
  if (report.Unstable)
  {
    const double alphaDt = this->DiffusionCoefficient * dt;
    vtkWarningMacro("ForwardEuler is unstable with this step: alpha dt = "
      << alphaDt << " exceeds 2 / lambda_max = " << 2.0 / report.LargestEigenvalue
      << " (power-iteration estimate); use at least "
      << static_cast<long long>(
           std::ceil(alphaDt * this->NumberOfSteps * report.LargestEigenvalue / 2.0))
      << " steps or BackwardEuler");
  }
  if (report.ImpreciseDirichlet)
  {
    vtkWarningMacro("alpha dt = " << report.Shift << " is so large that the mass is below the "
      "rounding of alpha dt K (ratio " << report.Ratio << "): on the components of this "
      "Dirichlet run that hold no boundary vertex the heat's mean is restored from its "
      "conservation, but the rest of the solution there carries rounding errors of about "
      << report.Ratio * 1.1e-16 << " relative; use a smaller Time or more NumberOfSteps");
  }
  if (!ok && report.Ratio <= vtkDECHeatSolver::LongTimeRatio)
  {
    vtkErrorMacro(<< error << ": M + alpha dt K is not positive definite on the free vertices "
                              "(negative circumcentric weights on poorly shaped tetrahedra); "
                              "try the Barycentric DEC formulation");
    return 0;
  }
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

  // ---- output --------------------------------------------------------------------------------
  vtkUnstructuredGrid* output = execution.Output;
  volume::StoreForm(output, volume::Element::Vertex, u, this->OutputArrayName, 0, false);
  vtkFieldData* fieldData = output->GetFieldData();
  vtkDECFilterUtilities::SetFieldValue<vtkDoubleArray>(fieldData, "HeatTime", steps * dt);
  vtkDECFilterUtilities::SetFieldValue<vtkStringArray>(fieldData, "DECSolver",
    report.Implicit ? report.SolverName.c_str() : "none (explicit)");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeHeatSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "TimeScale: " << (this->TimeScale == TIME_ABSOLUTE ? "Absolute" : "Volume")
     << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "DiffusionCoefficient: " << this->DiffusionCoefficient << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
