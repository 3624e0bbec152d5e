// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeHeatSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDECVolumeHeatSolve);

vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, Time, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, TimeScale, int, TIME_ABSOLUTE, TIME_VOLUME);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, NumberOfSteps, int, 1, VTK_INT_MAX);
vtkDECSetClampedPropertyMacro(
  vtkDECVolumeHeatSolve, DiffusionCoefficient, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, Scheme, int, BACKWARD_EULER, CRANK_NICOLSON);
vtkDECSetClampedPropertyMacro(vtkDECVolumeHeatSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);
vtkDECSetEnumPropertyMacro(vtkDECVolumeHeatSolve, Mass, MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC);
vtkDECSetEnumPropertyMacro(vtkDECVolumeHeatSolve, Formulation, BARYCENTRIC_DEC, COTAN);

namespace volume = vtkDECVolumeUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The factor of M + shift K on the free vertices, and what it was made from.
struct vtkDECVolumeHeatSolve::vtkInternals
{
  vtkWeakPointer<vtkDECComplex> Complex;
  vtkMTimeType ComplexTime = 0;
  int Mass = -1;
  int Formulation = -1;
  double Shift = 0.0;
  std::vector<int> Unknowns;
  std::shared_ptr<const vtkDECLinearSolver> Factor;
};

vtkDECVolumeHeatSolve::vtkDECVolumeHeatSolve()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDECVolumeHeatSolve::~vtkDECVolumeHeatSolve() = default;

namespace
{
/// Largest eigenvalue of M^-1 K on the free vertices by power iteration in the M inner
/// product (the surfaces' estimate, vtkDECHeatSolver).
double EstimateLargestEigenvalue(
  const SparseMatrix& k, const std::vector<double>& mass, const std::vector<int>& free)
{
  const Eigen::Index n = static_cast<Eigen::Index>(mass.size());
  const Eigen::Map<const Eigen::VectorXd> m(mass.data(), n);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    // A deterministic start rich in high frequencies.
    x[i] = free[i] >= 0 ? ((i * 2654435761u) % 1000) / 1000.0 - 0.5 : 0.0;
  }
  double lambda = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    Eigen::VectorXd y = k * x;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      y[i] = free[i] >= 0 ? y[i] / mass[i] : 0.0;
    }
    const double norm = std::sqrt(y.dot(m.cwiseProduct(y)));
    if (!(norm > 0.0))
    {
      break;
    }
    x = y / norm;
    lambda = x.dot(k * x) / x.dot(m.cwiseProduct(x));
  }
  return lambda;
}
}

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
  const vtkIdType nv = core.NumberOfVertices;

  // ---- K, M, the step ----------------------------------------------------------------------
  const std::vector<double>& star1 = core.VolumeStar(1, this->Formulation);
  const SparseMatrix stiffness = core.Stiffness(
    Eigen::Map<const Eigen::VectorXd>(star1.data(), static_cast<Eigen::Index>(star1.size())));
  const std::vector<double>& mass = core.VolumeStar(0, this->Mass);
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
  const double alphaDt = this->DiffusionCoefficient * dt;

  // Free vertices: referenced, minus the boundary for Dirichlet.
  std::vector<int> unknown(nv, -1);
  int nunknown = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool held = this->BoundaryCondition == DIRICHLET && core.VertexIsBoundary[v];
    if (core.VertexIsReferenced[v] && !held)
    {
      unknown[v] = nunknown++;
      if (!(mass[v] > 0.0))
      {
        vtkErrorMacro(<< "vertex " << v << " has a non-positive mass (" << mass[v] << ", Mass "
                      << vtkDECOptions::GetGeometryName(this->Mass)
                      << "); heat flow divides by it: use Mass Barycentric");
        return 0;
      }
    }
  }
  // Conserved heat per component with no held vertex (all of them under Neumann).
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomponents = core.NumberOfComponents();
  std::vector<unsigned char> componentHeld(ncomponents, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && unknown[v] < 0)
    {
      componentHeld[component[v]] = 1;
    }
  }
  const Eigen::Index ncomp = form.Values.cols();
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(ncomponents, ncomp);
  Eigen::VectorXd componentMass = Eigen::VectorXd::Zero(ncomponents);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0 && !componentHeld[component[v]])
    {
      total.row(component[v]) += mass[v] * form.Values.row(v);
      componentMass[component[v]] += mass[v];
    }
  }
  // Put back the heat rounding lost: a no-op in exact arithmetic.
  auto restore = [&](Eigen::MatrixXd& u) {
    Eigen::MatrixXd now = Eigen::MatrixXd::Zero(ncomponents, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknown[v] >= 0 && !componentHeld[component[v]])
      {
        now.row(component[v]) += mass[v] * u.row(v);
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType c = component[v];
      if (unknown[v] >= 0 && !componentHeld[c])
      {
        u.row(v) += (total.row(c) - now.row(c)) / componentMass[c];
      }
    }
  };
  this->UpdateProgress(0.05);

  // ---- the implicit system's factor (kept while the matrix is the same) ---------------------
  const bool implicit = this->Scheme != FORWARD_EULER;
  const double shift = this->Scheme == CRANK_NICOLSON ? alphaDt / 2.0 : alphaDt;
  vtkInternals& kept = *this->Internals;
  if (implicit && steps > 0 && nunknown > 0 &&
    !(kept.Factor && kept.Complex == complex && kept.ComplexTime == complex->GetMTime() &&
      kept.Mass == this->Mass && kept.Formulation == this->Formulation && kept.Shift == shift &&
      kept.Unknowns == unknown))
  {
    kept.Factor.reset();
    const SparseMatrix system = vtkDECLaplaceSystem::Restrict(stiffness, shift,
      Eigen::Map<const Eigen::VectorXd>(mass.data(), static_cast<Eigen::Index>(mass.size())),
      unknown, nunknown);
    auto factor = std::make_shared<vtkDECLinearSolver>();
    std::string error;
    const bool factored = factor->Factorize(system, error, [this](double fraction) {
      this->UpdateProgress(0.05 + 0.25 * fraction);
      return !this->CheckAbort();
    });
    if (!factored && error.empty())
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return 1;
    }
    if (!factored)
    {
      vtkErrorMacro(<< error << ": M + alpha dt K is not positive definite on the free vertices "
                                "(negative circumcentric weights on poorly shaped tetrahedra); "
                                "try the Barycentric DEC formulation");
      return 0;
    }
    ++this->NumberOfFactorizations;
    kept.Factor = factor;
    kept.Complex = complex;
    kept.ComplexTime = complex->GetMTime();
    kept.Mass = this->Mass;
    kept.Formulation = this->Formulation;
    kept.Shift = shift;
    kept.Unknowns = unknown;
  }
  if (!implicit && steps > 0 && nunknown > 0)
  {
    const double lambda = EstimateLargestEigenvalue(stiffness, mass, unknown);
    if (alphaDt * lambda > 2.0)
    {
      vtkWarningMacro("ForwardEuler is unstable with this step: alpha dt = "
        << alphaDt << " exceeds 2 / lambda_max = " << 2.0 / lambda
        << " (power-iteration estimate); use at least "
        << static_cast<long long>(std::ceil(alphaDt * this->NumberOfSteps * lambda / 2.0))
        << " steps or BackwardEuler");
    }
  }

  // ---- the steps -----------------------------------------------------------------------------
  Eigen::MatrixXd u = form.Values;
  Eigen::MatrixXd rhs(nunknown, ncomp);
  for (int step = 0; step < steps && nunknown > 0; ++step)
  {
    if (implicit)
    {
      // (M + s K)_ff u'_f = M_f u_f - s K_fh u_h (backward Euler), and for Crank-Nicolson
      // (M - s K)_ff u_f - 2 s K_fh u_h: the held values enter both the old and the new state.
      Eigen::MatrixXd freeOnly = u, heldOnly = u;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        (unknown[v] >= 0 ? heldOnly : freeOnly).row(v).setZero();
      }
      const Eigen::MatrixXd heldFlux = stiffness * heldOnly;
      const bool crankNicolson = this->Scheme == CRANK_NICOLSON;
      const Eigen::MatrixXd freeFlux =
        crankNicolson ? Eigen::MatrixXd(stiffness * freeOnly) : Eigen::MatrixXd();
      for (vtkIdType v = 0; v < nv; ++v)
      {
        const int i = unknown[v];
        if (i >= 0)
        {
          rhs.row(i) = mass[v] * u.row(v) - shift * heldFlux.row(v);
          if (crankNicolson)
          {
            rhs.row(i) -= shift * (freeFlux.row(v) + heldFlux.row(v));
          }
        }
      }
      const Eigen::MatrixXd next = kept.Factor->Solve(rhs);
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (unknown[v] >= 0)
        {
          u.row(v) = next.row(unknown[v]);
        }
      }
    }
    else
    {
      const Eigen::MatrixXd flux = stiffness * u; // K u, the held values included
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (unknown[v] >= 0)
        {
          u.row(v) -= (alphaDt / mass[v]) * flux.row(v);
        }
      }
    }
    restore(u);
    this->UpdateProgress(0.3 + 0.7 * (step + 1) / steps);
    if (this->CheckAbort())
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return 1;
    }
  }
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // the factor's memory goes back now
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
    implicit && steps > 0 && nunknown > 0 ? vtkDECLinearSolver::BackendName()
                                          : "none (explicit)");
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
  os << indent << "Mass: " << vtkDECOptions::GetGeometryName(this->Mass) << "\n";
  os << indent << "Formulation: " << vtkDECOptions::GetGeometryName(this->Formulation) << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
