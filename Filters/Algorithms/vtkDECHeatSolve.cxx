// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHeatSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECLinearSolver.h"
#include "vtkDataSetAttributes.h"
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

vtkStandardNewMacro(vtkDECHeatSolve);

vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, Time, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, NumberOfSteps, int, 1, VTK_INT_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, DiffusionCoefficient, double, 0.0, VTK_DOUBLE_MAX);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, Scheme, int, BACKWARD_EULER, CRANK_NICOLSON);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, BoundaryCondition, int, NEUMANN, DIRICHLET);
vtkDECSetClampedPropertyMacro(vtkDECHeatSolve, Mass, int, MASS_BARYCENTRIC, MASS_MIXED);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

/// The factorization kept between executions, with what identifies its matrix.
struct vtkDECHeatSolve::vtkInternals
{
  vtkDECLinearSolver Solver;
  vtkWeakPointer<vtkDECComplex> Complex;
  vtkMTimeType ComplexTime = 0;
  double Shift = -1.0; // alpha * dt (or alpha * dt / 2 for Crank-Nicolson)
  int Scheme = -1;
  int BoundaryCondition = -1;
  int Mass = -1;
  bool IntrinsicDelaunay = false;

  bool Matches(
    vtkDECComplex* complex, double shift, int scheme, int bc, int mass, bool intrinsic) const
  {
    return this->Solver.IsFactored() && this->Complex == complex &&
      this->ComplexTime == complex->GetMTime() && this->Shift == shift &&
      this->Scheme == scheme && this->BoundaryCondition == bc && this->Mass == mass &&
      this->IntrinsicDelaunay == intrinsic;
  }

  // The last state of an animated run (ReportTimeSteps), to continue forward.
  struct StateKey
  {
    vtkDECComplex* Complex = nullptr;
    vtkMTimeType ComplexTime = 0;
    vtkDataArray* Array = nullptr;
    vtkMTimeType ArrayTime = 0;
    double Dt = 0, Alpha = 0;
    int Scheme = -1, BoundaryCondition = -1, Mass = -1;
    bool IntrinsicDelaunay = false;
    bool operator==(const StateKey& o) const
    {
      return this->Complex == o.Complex && this->ComplexTime == o.ComplexTime &&
        this->Array == o.Array && this->ArrayTime == o.ArrayTime && this->Dt == o.Dt &&
        this->Alpha == o.Alpha && this->Scheme == o.Scheme &&
        this->BoundaryCondition == o.BoundaryCondition && this->Mass == o.Mass &&
        this->IntrinsicDelaunay == o.IntrinsicDelaunay;
    }
  };
  // The factorization of K with one vertex pinned per component, for the
  // long-time path (see RequestData), with what identifies it.
  vtkDECLinearSolver PinnedSolver;
  vtkWeakPointer<vtkDECComplex> PinnedComplex;
  vtkMTimeType PinnedComplexTime = 0;
  bool PinnedIntrinsicDelaunay = false;

  StateKey LastKey;
  vtkWeakPointer<vtkDECComplex> LastComplex; // guards LastKey.Complex against reuse
  vtkWeakPointer<vtkDataArray> LastArray;
  Eigen::MatrixXd LastState;
  int LastSteps = -1;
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
/// shift max(K_vv / M_v) above which the long-time path is taken (see RequestData).
constexpr double LongTimeRatio = 1e10;

/// Largest eigenvalue of M^-1 K over the free vertices, by power iteration in
/// the M inner product (a lower bound that converges from below).
double EstimateLargestEigenvalue(
  const SparseMatrix& k, const Eigen::VectorXd& mass, const std::vector<unsigned char>& free)
{
  const Eigen::Index n = mass.size();
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    // A deterministic start rich in high frequencies.
    x[i] = free[i] ? ((i * 2654435761u) % 1000) / 1000.0 - 0.5 : 0.0;
  }
  double lambda = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    Eigen::VectorXd y = k * x;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      y[i] = free[i] ? y[i] / mass[i] : 0.0;
    }
    const double norm = std::sqrt(y.dot(mass.cwiseProduct(y)));
    if (!(norm > 0.0))
    {
      break;
    }
    x = y / norm;
    lambda = x.dot(k * x) / x.dot(mass.cwiseProduct(x));
  }
  return lambda;
}

/**
 * Mass bookkeeping of the components that hold no vertex (Neumann): the heat
 * M u summed over each is conserved by every scheme, exactly in exact
 * arithmetic. Restore() puts back what rounding lost, which matters when
 * alpha dt is large: then M + alpha dt K is nearly singular along the
 * constants and the solve's error lies mostly there.
 */
struct ConservedMass
{
  std::vector<vtkIdType> Component; // per vertex: conserved component, or -1
  Eigen::VectorXd Mass;              // per component
  Eigen::MatrixXd Total;             // per component and column: sum M u of the initial state

  ConservedMass(vtkDECComplexPrivate& core, const std::vector<unsigned char>& free,
    const Eigen::VectorXd& mass, const Eigen::MatrixXd& u0)
  {
    const std::vector<vtkIdType>& component = core.VertexComponents();
    const vtkIdType nc = core.NumberOfComponents();
    std::vector<unsigned char> held(nc, 0);
    for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
    {
      if (component[v] >= 0 && !free[v])
      {
        held[component[v]] = 1;
      }
    }
    this->AllConserved = std::none_of(held.begin(), held.end(), [](unsigned char h) { return h; });
    this->Component.assign(core.NumberOfVertices, -1);
    this->Mass = Eigen::VectorXd::Zero(nc);
    for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
    {
      if (component[v] >= 0 && !held[component[v]])
      {
        this->Component[v] = component[v];
        this->Mass[component[v]] += mass[v];
      }
    }
    this->Total = this->Totals(u0, mass);
  }
  bool AllConserved = true; // no component holds a vertex
  Eigen::MatrixXd Totals(const Eigen::MatrixXd& u, const Eigen::VectorXd& mass) const
  {
    Eigen::MatrixXd totals = Eigen::MatrixXd::Zero(this->Mass.size(), u.cols());
    for (std::size_t v = 0; v < this->Component.size(); ++v)
    {
      if (this->Component[v] >= 0)
      {
        totals.row(this->Component[v]) += mass[v] * u.row(v);
      }
    }
    return totals;
  }
  /// Add to each conserved component the constant that gives it `target` (per component).
  void Shift(Eigen::MatrixXd& u, const Eigen::MatrixXd& current, const Eigen::MatrixXd& target) const
  {
    for (std::size_t v = 0; v < this->Component.size(); ++v)
    {
      const vtkIdType c = this->Component[v];
      if (c >= 0 && this->Mass[c] > 0.0)
      {
        u.row(v) += (target.row(c) - current.row(c)) / this->Mass[c];
      }
    }
  }
  void Restore(Eigen::MatrixXd& u, const Eigen::VectorXd& mass) const
  {
    this->Shift(u, this->Totals(u, mass), this->Total);
  }
  /// Subtract each conserved component's mass-weighted mean.
  void RemoveMean(Eigen::MatrixXd& u, const Eigen::VectorXd& mass) const
  {
    this->Shift(u, this->Totals(u, mass), Eigen::MatrixXd::Zero(this->Mass.size(), u.cols()));
  }
};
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

int vtkDECHeatSolve::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  utils::Execution execution;
  const utils::Start start = utils::BeginExecution(
    this, inputVector, outputVector, /*needMetric=*/true, /*readForm=*/true, execution);
  if (start != utils::Start::Proceed)
  {
    return start == utils::Start::Finished ? 1 : 0;
  }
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

  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  utils::LaplaceOptions options;
  options.Mass = this->Mass;
  options.IntrinsicDelaunay = this->IntrinsicDelaunay;
  utils::LaplaceSystem system;
  if (!utils::BuildLaplaceSystem(this, core, options, system, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const Eigen::VectorXd& mass = system.Mass;

  // Free vertices are the unknowns: referenced, and not held by Dirichlet.
  bool dirichlet = this->BoundaryCondition == DIRICHLET;
  if (dirichlet && core.NumberOfBoundaryEdges == 0)
  {
    vtkWarningMacro("Dirichlet boundary condition on a closed mesh: there is no boundary to "
                    "hold, the solve is the Neumann one");
    dirichlet = false;
  }
  std::vector<unsigned char> free(nv, 0);
  std::vector<int> freeIndex(nv, -1);
  int numberOfFree = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && !(dirichlet && core.VertexIsBoundary[v]))
    {
      if (!(mass[v] > 0.0))
      {
        vtkErrorMacro("vertex " << v << " has a non-positive mass (" << mass[v]
                                << "); heat flow needs a positive mass: use Mass Mixed or "
                                   "Barycentric");
        return 0;
      }
      free[v] = 1;
      freeIndex[v] = numberOfFree++;
    }
  }

  Eigen::MatrixXd u = form.Values;
  const double dt = this->Time / this->NumberOfSteps;
  const double alphaDt = this->DiffusionCoefficient * dt;
  int steps = this->Time > 0.0 ? this->NumberOfSteps : 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool animated =
    this->ReportTimeSteps && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  int firstStep = 0;
  vtkInternals::StateKey key{ complex, complex->GetMTime(), form.Array, form.Array->GetMTime(),
    dt, this->DiffusionCoefficient, this->Scheme, this->BoundaryCondition, this->Mass,
    this->IntrinsicDelaunay };
  if (animated)
  {
    const double requested = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    steps = steps > 0 ? static_cast<int>(std::min<double>(
                          steps, std::max(0.0, std::round(requested / dt))))
                      : 0;
    vtkInternals& last = *this->Internals;
    if (last.LastComplex == complex && last.LastArray == form.Array &&
      last.LastKey == key && last.LastSteps >= 0 && last.LastSteps <= steps)
    {
      u = last.LastState;
      firstStep = last.LastSteps;
    }
  }
  const ConservedMass conserved(core, free, mass, form.Values);
  std::string solverName = "none (explicit)";
  if (steps > firstStep && numberOfFree > 0)
  {
    const SparseMatrix& stiffness = system.Stiffness;
    // Boundary values enter the free rows through K u; they never change.
    Eigen::MatrixXd held = u;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (free[v])
      {
        held.row(v).setZero();
      }
    }
    const Eigen::MatrixXd heldFlux = stiffness * held;

    if (this->Scheme == FORWARD_EULER)
    {
      const double lambda = EstimateLargestEigenvalue(stiffness, mass, free);
      if (alphaDt * lambda > 2.0)
      {
        vtkWarningMacro("ForwardEuler is unstable with this step: alpha dt = "
          << alphaDt << " exceeds 2 / lambda_max = " << 2.0 / lambda
          << " (power-iteration estimate); use at least "
          << static_cast<long long>(std::ceil(this->DiffusionCoefficient * this->Time * lambda / 2.0))
          << " steps or BackwardEuler");
      }
      for (int step = firstStep; step < steps; ++step)
      {
        const Eigen::MatrixXd flux = stiffness * u;
        for (vtkIdType v = 0; v < nv; ++v)
        {
          if (free[v])
          {
            u.row(v) -= (alphaDt / mass[v]) * flux.row(v);
          }
        }
        conserved.Restore(u, mass);
        this->UpdateProgress(static_cast<double>(step + 1) / steps);
        if (this->CheckAbort())
        {
          vtkDECFilterUtilities::ReportAbort(this);
          return 1;
        }
      }
    }
    else
    {
      const double shift = this->Scheme == CRANK_NICOLSON ? 0.5 * alphaDt : alphaDt;
      // How far the mass sinks below the rounding of shift K in M + shift K:
      // beyond about 1e10 the matrix is singular along the constants to within
      // 1e-6, a direct solve loses the heat's mean, and past 1e16 the mass is
      // gone altogether (the factorization fails or returns zeros).
      double ratio = 0.0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (free[v])
        {
          ratio = std::max(ratio, shift * std::abs(stiffness.coeff(v, v)) / mass[v]);
        }
      }
      vtkInternals& cache = *this->Internals;
      if (ratio > LongTimeRatio && conserved.AllConserved)
      {
        // Long-time path, well conditioned for any alpha dt (every component is
        // Neumann). With u = mean + w (mean: the conserved mass-weighted mean,
        // w: mass-orthogonal to constants) and eps = 1 / shift, a step is
        //   backward Euler: w' = eps y,   Crank-Nicolson: w' = 2 eps y - w,
        // where (K + eps M) y = M w. y is found by the fixed-point iteration
        // y <- K^+ (M w - eps M y), K^+ the Neumann solve with one vertex pinned
        // per component; it contracts by eps / lambda_1 < 1e-10 lambda_max /
        // lambda_1 per iteration, so a few iterations reach rounding.
        std::vector<int> pinnedIndex(nv, -1);
        int numberOfUnpinned = 0;
        {
          std::vector<unsigned char> pinned(core.NumberOfComponents(), 0);
          const std::vector<vtkIdType>& component = core.VertexComponents();
          for (vtkIdType v = 0; v < nv; ++v)
          {
            if (free[v])
            {
              if (!pinned[component[v]])
              {
                pinned[component[v]] = 1;
                continue;
              }
              pinnedIndex[v] = numberOfUnpinned++;
            }
          }
        }
        if (!(cache.PinnedSolver.IsFactored() && cache.PinnedComplex == complex &&
              cache.PinnedComplexTime == complex->GetMTime() &&
              cache.PinnedIntrinsicDelaunay == this->IntrinsicDelaunay))
        {
          cache.PinnedComplex = nullptr;
          if (numberOfUnpinned > 0 &&
            !cache.PinnedSolver.Factorize(vtkDECLaplaceSystem::Restrict(stiffness, 1.0, Eigen::VectorXd(),
                                            pinnedIndex, numberOfUnpinned),
              error))
          {
            vtkErrorMacro("the Neumann stiffness matrix (one vertex pinned per component) could "
                          "not be factored: " << error);
            return 0;
          }
          ++this->NumberOfFactorizations;
          cache.PinnedComplex = complex;
          cache.PinnedComplexTime = complex->GetMTime();
          cache.PinnedIntrinsicDelaunay = this->IntrinsicDelaunay;
        }
        solverName = vtkDECLinearSolver::BackendName();
        auto pseudoInverse = [&](const Eigen::MatrixXd& b) {
          Eigen::MatrixXd y = numberOfUnpinned > 0
            ? vtkDECLaplaceSystem::SolveOnUnknowns(cache.PinnedSolver, b, pinnedIndex, numberOfUnpinned)
            : Eigen::MatrixXd::Zero(b.rows(), b.cols());
          conserved.RemoveMean(y, mass);
          return y;
        };
        const double eps = 1.0 / shift;
        for (int step = firstStep; step < steps; ++step)
        {
          Eigen::MatrixXd w = u;
          conserved.RemoveMean(w, mass);
          const Eigen::MatrixXd b = mass.asDiagonal() * w;
          Eigen::MatrixXd y = pseudoInverse(b);
          bool converged = false;
          for (int iteration = 0; iteration < 100 && !converged; ++iteration)
          {
            const Eigen::MatrixXd next = pseudoInverse(b - eps * (mass.asDiagonal() * y));
            converged = (next - y).norm() <= 1e-15 * next.norm();
            y = next;
          }
          if (!converged)
          {
            vtkErrorMacro("alpha dt = " << shift << " is so large that the mass is below the "
                          "rounding of alpha dt K (ratio " << ratio << "), and the long-time "
                          "iteration does not converge on this mesh: use a smaller Time or more "
                          "NumberOfSteps");
            return 0;
          }
          Eigen::MatrixXd next = this->Scheme == CRANK_NICOLSON ? Eigen::MatrixXd(2.0 * eps * y - w)
                                                                 : Eigen::MatrixXd(eps * y);
          conserved.Shift(next, Eigen::MatrixXd::Zero(conserved.Mass.size(), u.cols()),
            conserved.Total);
          for (vtkIdType v = 0; v < nv; ++v)
          {
            if (free[v])
            {
              u.row(v) = next.row(v);
            }
          }
          this->UpdateProgress(0.2 + 0.8 * (step + 1) / steps);
          if (this->CheckAbort())
          {
            vtkDECFilterUtilities::ReportAbort(this);
            return 1;
          }
        }
      }
      else
      {
        if (!cache.Matches(complex, shift, this->Scheme, this->BoundaryCondition, this->Mass,
              this->IntrinsicDelaunay))
        {
          const SparseMatrix system =
            vtkDECLaplaceSystem::Restrict(stiffness, shift, mass, freeIndex, numberOfFree);
          this->UpdateProgress(0.1);
          if (!cache.Solver.Factorize(system, error))
          {
            cache.Complex = nullptr;
            if (ratio > LongTimeRatio)
            {
              vtkErrorMacro("M + alpha dt K could not be factored: alpha dt = "
                << shift << " is so large that the mass is below the rounding of alpha dt K "
                   "(ratio " << ratio << "; the mesh's lengths scale it as length^-2). Use a "
                   "smaller Time or more NumberOfSteps (" << error << ")");
            }
            else
            {
              vtkErrorMacro(<< error);
            }
            return 0;
          }
          ++this->NumberOfFactorizations;
          cache.Complex = complex;
          cache.ComplexTime = complex->GetMTime();
          cache.Shift = shift;
          cache.Scheme = this->Scheme;
          cache.BoundaryCondition = this->BoundaryCondition;
          cache.Mass = this->Mass;
          cache.IntrinsicDelaunay = this->IntrinsicDelaunay;
        }
        if (ratio > LongTimeRatio && conserved.Mass.size() > 0 &&
          (conserved.Mass.array() > 0.0).any())
        {
          vtkWarningMacro("alpha dt = " << shift << " is so large that the mass is below the "
            "rounding of alpha dt K (ratio " << ratio << "): on the closed components of this "
            "Dirichlet run the heat's mean is restored from its conservation, but the rest of "
            "the solution there carries rounding errors of about " << ratio * 1.1e-16
            << " relative; use a smaller Time or more NumberOfSteps");
        }
        solverName = vtkDECLinearSolver::BackendName();
        Eigen::MatrixXd rhs(numberOfFree, u.cols());
        for (int step = firstStep; step < steps; ++step)
        {
          // rhs = M u_n - (K u_n for Crank-Nicolson) - (held boundary flux), free rows only.
          Eigen::MatrixXd flux;
          if (this->Scheme == CRANK_NICOLSON)
          {
            flux = stiffness * u;
          }
          for (vtkIdType v = 0; v < nv; ++v)
          {
            if (free[v])
            {
              auto row = rhs.row(freeIndex[v]);
              row = mass[v] * u.row(v) - shift * heldFlux.row(v);
              if (this->Scheme == CRANK_NICOLSON)
              {
                row -= shift * flux.row(v);
              }
            }
          }
          const Eigen::MatrixXd next = cache.Solver.Solve(rhs);
          for (vtkIdType v = 0; v < nv; ++v)
          {
            if (free[v])
            {
              u.row(v) = next.row(freeIndex[v]);
            }
          }
          conserved.Restore(u, mass);
          this->UpdateProgress(0.2 + 0.8 * (step + 1) / steps);
          if (this->CheckAbort())
          {
            vtkDECFilterUtilities::ReportAbort(this);
            return 1;
          }
        }
      }
    }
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
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), steps * dt);
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, u, this->OutputArrayName, 0, false);
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver", solverName);
  utils::AddEdgesArray(output, complex);
  utils::ReportIntrinsicFlips(output, this->IntrinsicDelaunay, system.Flips);
  return 1;
}

void vtkDECHeatSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "DiffusionCoefficient: " << this->DiffusionCoefficient << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "BoundaryCondition: " << this->BoundaryCondition << "\n";
  os << indent << "Mass: " << this->Mass << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "ReportTimeSteps: " << this->ReportTimeSteps << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
