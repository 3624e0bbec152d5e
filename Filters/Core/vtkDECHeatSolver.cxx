// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHeatSolver.h"

#include "vtkDECComplex.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECLinearSolver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

namespace
{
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
}

/**
 * Mass bookkeeping of the components that hold no vertex (Neumann): the heat
 * M u summed over each is conserved by every scheme, exactly in exact
 * arithmetic. Restore() puts back what rounding lost, which matters when
 * alpha dt is large: then M + alpha dt K is nearly singular along the
 * constants and the solve's error lies mostly there.
 */
struct vtkDECHeatSolver::ConservedMass
{
  std::vector<vtkIdType> Component; // per vertex: conserved component, or -1
  Eigen::VectorXd Mass;             // per component
  bool AllConserved = true;         // no component holds a vertex

  ConservedMass(vtkDECComplexPrivate& core, const std::vector<unsigned char>& free,
    const Eigen::VectorXd& mass)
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
  }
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
  void Restore(Eigen::MatrixXd& u, const Eigen::VectorXd& mass, const Eigen::MatrixXd& total) const
  {
    this->Shift(u, this->Totals(u, mass), total);
  }
  /// Subtract each conserved component's mass-weighted mean.
  void RemoveMean(Eigen::MatrixXd& u, const Eigen::VectorXd& mass) const
  {
    this->Shift(u, this->Totals(u, mass), Eigen::MatrixXd::Zero(this->Mass.size(), u.cols()));
  }
};

bool vtkDECHeatSolver::Setup(vtkDECComplex* complex, const Options& options, std::string& error)
{
  this->Complex = complex;
  this->Settings = options;
  const int factorizations = this->Report.Factorizations;
  this->Report = Diagnostics();
  this->Report.Factorizations = factorizations;
  auto& core = complex->GetPrivate();
  if (!this->System.Build(core, options.Laplace, error))
  {
    return false;
  }
  const Eigen::VectorXd& mass = this->System.Mass;
  // Free vertices are the unknowns: referenced, and not held by Dirichlet.
  bool dirichlet = options.Boundary == BoundaryType::Dirichlet;
  if (dirichlet && core.NumberOfBoundaryEdges == 0)
  {
    this->Report.DirichletOnClosedMesh = true;
    dirichlet = false;
  }
  const vtkIdType nv = core.NumberOfVertices;
  this->Free.assign(nv, 0);
  this->FreeIndex.assign(nv, -1);
  this->NumberOfFree = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && !(dirichlet && core.VertexIsBoundary[v]))
    {
      if (!(mass[v] > 0.0))
      {
        std::ostringstream text;
        text << "vertex " << v << " has a non-positive mass (" << mass[v]
             << "); heat flow needs a positive mass: use Mass "
             << (core.Dimension == 3 ? "Barycentric" : "Mixed or Barycentric");
        error = text.str();
        return false;
      }
      this->Free[v] = 1;
      this->FreeIndex[v] = this->NumberOfFree++;
    }
  }
  this->Conserved = std::make_shared<ConservedMass>(core, this->Free, mass);
  return true;
}

bool vtkDECHeatSolver::Advance(Eigen::MatrixXd& u, const Eigen::MatrixXd& u0, int firstStep,
  int steps, const std::function<bool(double)>& progress, bool& aborted, std::string& error)
{
  aborted = false;
  this->Report.Factorizations = 0;
  this->Report.Implicit = false;
  this->Report.SolverName.clear();
  this->Report.Iterations = 0;
  if (!(steps > firstStep && this->NumberOfFree > 0))
  {
    return true;
  }
  this->Total = this->Conserved->Totals(u0, this->System.Mass);
  if (this->Settings.Scheme == SchemeType::ForwardEuler)
  {
    return this->AdvanceExplicit(u, firstStep, steps, progress, aborted);
  }
  const double alphaDt = this->Settings.DiffusionCoefficient * this->Settings.TimeStep;
  const double shift = this->Settings.Scheme == SchemeType::CrankNicolson ? 0.5 * alphaDt : alphaDt;
  // How far the mass sinks below the rounding of shift K in M + shift K:
  // beyond about 1e10 the matrix is singular along the constants to within
  // 1e-6, a direct solve loses the heat's mean, and past 1e16 the mass is
  // gone altogether (the factorization fails or returns zeros).
  double ratio = 0.0;
  const SparseMatrix& stiffness = this->System.Stiffness;
  for (std::size_t v = 0; v < this->Free.size(); ++v)
  {
    if (this->Free[v])
    {
      ratio = std::max(ratio,
        shift * std::abs(stiffness.coeff(static_cast<int>(v), static_cast<int>(v))) /
          this->System.Mass[v]);
    }
  }
  this->Report.Shift = shift;
  this->Report.Ratio = ratio;
  if (ratio > LongTimeRatio && this->Conserved->AllConserved)
  {
    return this->AdvanceLongTime(u, firstStep, steps, progress, aborted, error);
  }
  return this->AdvanceImplicit(u, firstStep, steps, progress, aborted, error);
}

bool vtkDECHeatSolver::AdvanceExplicit(Eigen::MatrixXd& u, int firstStep, int steps,
  const std::function<bool(double)>& progress, bool& aborted)
{
  const SparseMatrix& stiffness = this->System.Stiffness;
  const Eigen::VectorXd& mass = this->System.Mass;
  const double alphaDt = this->Settings.DiffusionCoefficient * this->Settings.TimeStep;
  const double lambda = EstimateLargestEigenvalue(stiffness, mass, this->Free);
  this->Report.LargestEigenvalue = lambda;
  this->Report.Unstable = alphaDt * lambda > 2.0;
  for (int step = firstStep; step < steps; ++step)
  {
    const Eigen::MatrixXd flux = stiffness * u;
    for (std::size_t v = 0; v < this->Free.size(); ++v)
    {
      if (this->Free[v])
      {
        u.row(v) -= (alphaDt / mass[v]) * flux.row(v);
      }
    }
    this->Conserved->Restore(u, mass, this->Total);
    if (!progress(static_cast<double>(step + 1) / steps))
    {
      aborted = true;
      return true;
    }
  }
  return true;
}

bool vtkDECHeatSolver::AdvanceLongTime(Eigen::MatrixXd& u, int firstStep, int steps,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error)
{
  // Long-time path, well conditioned for any alpha dt (every component is
  // Neumann). With u = mean + w (mean: the conserved mass-weighted mean,
  // w: mass-orthogonal to constants) and eps = 1 / shift, a step is
  //   backward Euler: w' = eps y,   Crank-Nicolson: w' = 2 eps y - w,
  // where (K + eps M) y = M w. y is found by the fixed-point iteration
  // y <- K^+ (M w - eps M y), K^+ the Neumann solve with one vertex pinned
  // per component; it contracts by eps / lambda_1 < 1e-10 lambda_max /
  // lambda_1 per iteration, so a few iterations reach rounding.
  auto& core = this->Complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::VectorXd& mass = this->System.Mass;
  const ConservedMass& conserved = *this->Conserved;
  const double shift = this->Report.Shift;
  std::vector<int> pinnedIndex(nv, -1);
  int numberOfUnpinned = 0;
  {
    std::vector<unsigned char> pinned(core.NumberOfComponents(), 0);
    const std::vector<vtkIdType>& component = core.VertexComponents();
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (this->Free[v])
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
  if (numberOfUnpinned > 0)
  {
    bool factored = false;
    std::string why;
    this->PinnedFactor = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(this->Complex, vtkDECSystemKey::Kind::Stiffness,
        this->Settings.Laplace, 1.0, pinnedIndex),
      factored, why, vtkDECStageProgress(progress, 0.0, 0.2));
    if (!this->PinnedFactor && why.empty())
    {
      aborted = true;
      return true;
    }
    if (!this->PinnedFactor)
    {
      error = "the Neumann stiffness matrix (one vertex pinned per component) could not be "
              "factored: " + why;
      return false;
    }
    this->Report.Factorizations += factored ? 1 : 0;
  }
  this->Report.Implicit = true;
  this->Report.SolverName = vtkDECLinearSolver::BackendName();
  auto pseudoInverse = [&](const Eigen::MatrixXd& b) {
    Eigen::MatrixXd y = numberOfUnpinned > 0
      ? vtkDECLaplaceSystem::SolveOnUnknowns(*this->PinnedFactor, b, pinnedIndex, numberOfUnpinned)
      : Eigen::MatrixXd::Zero(b.rows(), b.cols());
    conserved.RemoveMean(y, mass);
    return y;
  };
  const bool crankNicolson = this->Settings.Scheme == SchemeType::CrankNicolson;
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
      std::ostringstream text;
      text << "alpha dt = " << shift << " is so large that the mass is below the "
           << "rounding of alpha dt K (ratio " << this->Report.Ratio << "), and the long-time "
           << "iteration does not converge on this mesh: use a smaller Time or more "
              "NumberOfSteps";
      error = text.str();
      return false;
    }
    Eigen::MatrixXd next =
      crankNicolson ? Eigen::MatrixXd(2.0 * eps * y - w) : Eigen::MatrixXd(eps * y);
    conserved.Shift(next, Eigen::MatrixXd::Zero(conserved.Mass.size(), u.cols()), this->Total);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (this->Free[v])
      {
        u.row(v) = next.row(v);
      }
    }
    if (!progress(0.2 + 0.8 * (step + 1) / steps))
    {
      aborted = true;
      return true;
    }
  }
  return true;
}

bool vtkDECHeatSolver::AdvanceImplicit(Eigen::MatrixXd& u, int firstStep, int steps,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error)
{
  const SparseMatrix& stiffness = this->System.Stiffness;
  const Eigen::VectorXd& mass = this->System.Mass;
  const ConservedMass& conserved = *this->Conserved;
  const double shift = this->Report.Shift;
  const double ratio = this->Report.Ratio;
  const std::size_t nv = this->Free.size();
  bool factored = false;
  std::string why;
  if (!progress(0.1))
  {
    aborted = true;
    return true;
  }
  this->StepFactor = vtkDECFactorizationCache::Acquire(
    vtkDECSystemKey::Make(this->Complex, vtkDECSystemKey::Kind::ShiftedLaplace,
      this->Settings.Laplace, shift, this->FreeIndex),
    factored, why, vtkDECStageProgress(progress, 0.1, 0.2), this->Settings.Solver,
    static_cast<long long>(steps - firstStep) * u.cols());
  if (!this->StepFactor && why.empty())
  {
    aborted = true;
    return true;
  }
  if (!this->StepFactor)
  {
    std::ostringstream text;
    if (ratio > LongTimeRatio)
    {
      text << "M + alpha dt K could not be factored: alpha dt = " << shift
           << " is so large that the mass is below the rounding of alpha dt K (ratio " << ratio
           << "; the mesh's lengths scale it as length^-2). Use a smaller Time or more "
              "NumberOfSteps (" << why << ")";
    }
    else
    {
      text << why;
    }
    error = text.str();
    return false;
  }
  this->Report.Factorizations += factored ? 1 : 0;
  this->Report.Implicit = true;
  this->Report.SolverName = this->StepFactor->MethodName();
  this->Report.ImpreciseDirichlet = ratio > LongTimeRatio && conserved.Mass.size() > 0 &&
    (conserved.Mass.array() > 0.0).any();

  // Boundary values enter the free rows through K u; they never change.
  Eigen::MatrixXd held = u;
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (this->Free[v])
    {
      held.row(v).setZero();
    }
  }
  const Eigen::MatrixXd heldFlux = stiffness * held;
  const bool crankNicolson = this->Settings.Scheme == SchemeType::CrankNicolson;
  Eigen::MatrixXd rhs(this->NumberOfFree, u.cols());
  Eigen::MatrixXd guess(this->NumberOfFree, u.cols()); // u_n: close to u_(n+1) for small steps
  for (int step = firstStep; step < steps; ++step)
  {
    // rhs = M u_n - (K u_n for Crank-Nicolson) - (held boundary flux), free rows only.
    Eigen::MatrixXd flux;
    if (crankNicolson)
    {
      flux = stiffness * u;
    }
    for (std::size_t v = 0; v < nv; ++v)
    {
      if (this->Free[v])
      {
        auto row = rhs.row(this->FreeIndex[v]);
        row = mass[v] * u.row(v) - shift * heldFlux.row(v);
        guess.row(this->FreeIndex[v]) = u.row(v);
        if (crankNicolson)
        {
          row -= shift * flux.row(v);
        }
      }
    }
    const Eigen::MatrixXd next = this->StepFactor->Solve(rhs, guess);
    this->Report.Iterations += this->StepFactor->GetLastIterations();
    for (std::size_t v = 0; v < nv; ++v)
    {
      if (this->Free[v])
      {
        u.row(v) = next.row(this->FreeIndex[v]);
      }
    }
    conserved.Restore(u, mass, this->Total);
    if (!progress(0.2 + 0.8 * (step + 1) / steps))
    {
      aborted = true;
      return true;
    }
  }
  return true;
}
