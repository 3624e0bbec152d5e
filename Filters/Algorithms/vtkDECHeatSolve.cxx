// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHeatSolve.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECPartition.h"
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
  if (execution.Solver)
  {
    return this->ExecuteDistributed(execution);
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

namespace
{
/// Largest eigenvalue of M^-1 K over the free vertices of a split mesh: the serial power
/// iteration (vtkDECHeatSolver), its products on the owned rows and its dot products summed.
double EstimateLargestEigenvalue(const vtkDECDistributedSolver& solver,
  const vtkDECPartition& partition, const SparseMatrix& k, const Eigen::VectorXd& mass,
  const std::vector<unsigned char>& free)
{
  const Eigen::Index n = mass.size();
  Eigen::MatrixXd x(n, 1);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    // A deterministic start rich in high frequencies, by global id: the same on every rank.
    const auto id = static_cast<unsigned long long>(partition.GlobalId(i));
    x(i, 0) = free[i] ? ((id * 2654435761ull) % 1000) / 1000.0 - 0.5 : 0.0;
  }
  auto dot = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool weighted) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      sum += partition.OwnsVertex(i) ? a(i, 0) * b(i, 0) * (weighted ? mass[i] : 1.0) : 0.0;
    }
    return solver.Sum(sum);
  };
  double lambda = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    Eigen::MatrixXd y = k * x;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      y(i, 0) = free[i] ? y(i, 0) / mass[i] : 0.0;
    }
    solver.UpdateGhosts(y);
    const double norm = std::sqrt(dot(y, y, true));
    if (!(norm > 0.0))
    {
      break;
    }
    x = y / norm;
    const Eigen::MatrixXd kx = k * x;
    lambda = dot(x, kx, false) / dot(x, x, true);
  }
  return lambda;
}
}

int vtkDECHeatSolve::ExecuteDistributed(vtkDECExecution& execution)
{
  // vtkDECHeatSolver's steps on the owned rows: the piece's K and M are the whole mesh's
  // there, products K u are taken on the piece and the ghosts updated after each step, the
  // implicit steps are PETSc solves, and the conserved heat is summed over the ranks.
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  vtkDECDistributedSolver& solver = *execution.Solver;
  const vtkDECPartition& partition = *execution.Partition;
  const utils::InputForm& form = execution.Form;
  const bool first = solver.IsFirstRank(); // warnings once, not once per rank
  bool ok = true;
  if (!(this->DiffusionCoefficient > 0.0) || !std::isfinite(this->Time))
  {
    vtkErrorMacro("DiffusionCoefficient must be positive and Time finite (got "
      << this->DiffusionCoefficient << ", " << this->Time << ")");
    ok = false;
  }
  ok = ok && utils::RequireElement(this, form, utils::Element::Vertex, "heat flow acts on 0-forms");
  std::string error;
  vtkDECHeatSolver::Options options;
  vtkDECLaplaceSystem system;
  auto& core = complex->GetPrivate();
  if (ok &&
    !(SolverOptions(this, complex, options, error) &&
      system.Build(core, options.Laplace, error)))
  {
    vtkErrorMacro(<< error);
    ok = false;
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
    if (first)
    {
      utils::WarnNegativeWeights(this, static_cast<vtkIdType>(negative),
        static_cast<vtkIdType>(edges), utils::LaplaceOptions().NegativeWeightsRemedy);
    }
  }
  if (this->TimeScale == TIME_SURFACE_AREA)
  {
    // Time in units of the whole mesh's area (reduced once per execution), not the piece's.
    options.TimeStep = this->Time * execution.Partition->SurfaceArea() / this->NumberOfSteps;
  }
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::VectorXd& mass = system.Mass;
  bool dirichlet = options.Boundary == vtkDECHeatSolver::BoundaryType::Dirichlet;
  long long boundary = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    boundary += partition.OwnsVertex(v) && core.VertexIsBoundary[v] ? 1 : 0;
  }
  if (dirichlet && solver.Sum(boundary) == 0)
  {
    if (first)
    {
      vtkWarningMacro("Dirichlet boundary condition on a closed mesh: there is no boundary to "
                      "hold, the solve is the Neumann one");
    }
    dirichlet = false;
  }
  // Free vertices as their owners see them (a ghost on the piece's edge looks like boundary).
  Eigen::MatrixXd flags(nv, 1);
  vtkIdType badMass = -1;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool free = core.VertexIsReferenced[v] && !(dirichlet && core.VertexIsBoundary[v]);
    flags(v, 0) = free ? 1.0 : 0.0;
    if (free && partition.OwnsVertex(v) && !(mass[v] > 0.0) && badMass < 0)
    {
      badMass = v;
    }
  }
  if (badMass >= 0)
  {
    vtkErrorMacro("vertex " << partition.GlobalId(badMass) << " (global id) has a non-positive "
                  "mass (" << mass[badMass] << "); heat flow needs a positive mass: use Mass "
                  "Mixed or Barycentric");
  }
  if (!solver.AllAgree(badMass < 0))
  {
    return 0;
  }
  solver.UpdateGhosts(flags);
  std::vector<unsigned char> free(nv, 0), fixed(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    free[v] = flags(v, 0) != 0.0 && core.VertexIsReferenced[v];
    fixed[v] = !free[v];
  }
  // Conserved components: those that hold no vertex; their heat M u is put back each step.
  const std::vector<vtkIdType>& component = solver.Components();
  const vtkIdType ncomponents = solver.NumberOfComponents();
  std::vector<double> componentHeld(ncomponents, 0.0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (component[v] >= 0 && !free[v] && partition.OwnsVertex(v))
    {
      componentHeld[component[v]] = 1.0;
    }
  }
  solver.SumInPlace(componentHeld);
  Eigen::VectorXd conservedWeight = Eigen::VectorXd::Zero(nv);
  bool allConserved = true;
  for (vtkIdType c = 0; c < ncomponents; ++c)
  {
    allConserved = allConserved && componentHeld[c] == 0.0;
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (component[v] >= 0 && componentHeld[component[v]] == 0.0)
    {
      conservedWeight[v] = mass[v];
    }
  }
  const Eigen::MatrixXd componentMass =
    solver.ComponentSums(Eigen::MatrixXd::Ones(nv, 1), conservedWeight);
  Eigen::MatrixXd u = form.Values;
  const Eigen::MatrixXd total = solver.ComponentSums(u, conservedWeight);
  auto restore = [&](Eigen::MatrixXd& x) {
    const Eigen::MatrixXd current = solver.ComponentSums(x, conservedWeight);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType c = component[v];
      if (c >= 0 && conservedWeight[v] > 0.0 && componentMass(c, 0) > 0.0)
      {
        x.row(v) += (total.row(c) - current.row(c)) / componentMass(c, 0);
      }
    }
  };

  const double dt = options.TimeStep;
  const double alphaDt = this->DiffusionCoefficient * dt;
  const int steps = this->Time > 0.0 ? this->NumberOfSteps : 0;
  const SparseMatrix& k = system.Stiffness;
  long long anyFree = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    anyFree += free[v] && partition.OwnsVertex(v) ? 1 : 0;
  }
  const bool solve = steps > 0 && solver.Sum(anyFree) > 0;
  std::string method = "none (explicit)";
  auto progress = [this, &solver](double fraction) {
    this->UpdateProgress(fraction);
    return solver.AllAgree(!this->CheckAbort()); // every rank stops, or none
  };
  bool aborted = false;
  if (solve && this->Scheme == FORWARD_EULER)
  {
    const double lambda = EstimateLargestEigenvalue(solver, partition, k, mass, free);
    vtkDECHeatSolver::Diagnostics report;
    report.LargestEigenvalue = lambda;
    report.Unstable = alphaDt * lambda > 2.0;
    if (first)
    {
      WarnAboutTheRun(this, report, dt);
    }
    for (int step = 0; step < steps && !aborted; ++step)
    {
      const Eigen::MatrixXd flux = k * u;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (free[v])
        {
          u.row(v) -= (alphaDt / mass[v]) * flux.row(v);
        }
      }
      solver.UpdateGhosts(u);
      restore(u);
      aborted = !progress(static_cast<double>(step + 1) / steps);
    }
  }
  else if (solve)
  {
    const double shift = this->Scheme == CRANK_NICOLSON ? 0.5 * alphaDt : alphaDt;
    double ratio = 0.0;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (free[v] && partition.OwnsVertex(v))
      {
        ratio = std::max(ratio,
          shift * std::abs(k.coeff(static_cast<int>(v), static_cast<int>(v))) / mass[v]);
      }
    }
    ratio = solver.Max(ratio);
    vtkDECHeatSolver::Diagnostics report;
    report.Shift = shift;
    report.Ratio = ratio;
    report.ImpreciseDirichlet = ratio > vtkDECHeatSolver::LongTimeRatio && !allConserved &&
      std::any_of(componentHeld.begin(), componentHeld.end(), [](double h) { return h == 0.0; });
    if (first)
    {
      WarnAboutTheRun(this, report, dt);
    }
    // Jacobi where the mass dominates (a short step: a few iterations), multigrid beyond.
    const auto preconditioner = ratio < JacobiRatio
      ? vtkDECDistributedSolver::Preconditioner::Jacobi
      : vtkDECDistributedSolver::Preconditioner::AMG;
    ok = solver.SetOperator(k, shift, mass, fixed, preconditioner, error);
    for (int step = 0; ok && step < steps && !aborted; ++step)
    {
      Eigen::MatrixXd rhs = mass.asDiagonal() * u;
      if (this->Scheme == CRANK_NICOLSON)
      {
        rhs -= shift * (k * u);
      }
      ok = solver.Solve(rhs, u, u, error); // held vertices keep their values
      if (ok)
      {
        restore(u);
        aborted = !progress(static_cast<double>(step + 1) / steps);
      }
    }
    if (!solver.AllAgree(ok))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  if (aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  if (!solver.AllAgree(u.allFinite()))
  {
    vtkErrorMacro("the solution is not finite (ForwardEuler beyond its stability bound?)");
    return 0;
  }
  utils::StoreForm(output, complex, utils::Element::Vertex, u, this->OutputArrayName, 0, false);
  utils::SetFieldValue<vtkDoubleArray>(output, "HeatTime", steps * dt);
  if (solve && this->Scheme != FORWARD_EULER)
  {
    solver.WriteReport(output);
  }
  else
  {
    utils::SetFieldValue<vtkStringArray>(output, "DECSolver", method.c_str());
    utils::SetFieldValue<vtkIdTypeArray>(output, "DECSolverIterations", 0);
  }
  utils::AddEdgesArray(output, complex);
  // Each piece flips its own edges, ghost layers included: no count equals the serial one.
  utils::ReportIntrinsicFlips(output, false, 0);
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
