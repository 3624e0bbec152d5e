// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECGeodesicSolver.h"
#include "vtkDECOptions.h"

#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECParallel.h"
#include "vtkMath.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <limits>
#include <numeric>
#include <sstream>

using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

namespace
{
/// Heat below this fraction of the largest heat of its solve is not used directly: it is
/// recomputed by the next rescaled solve (see vtkDECGeodesicDistance.h).
constexpr double ReliableHeat = 1e-8;
/// The same when every cotan weight is non-negative (M + t K an M-matrix: the solves
/// are accurate componentwise, see the class documentation).
constexpr double ReliableHeatMMatrix = 1e-150;
/// At most this many rescaled solves per heat computation.
constexpr int MaxSolves = 10000;

/// A factor made on another thread.
struct BackgroundFactor
{
  std::shared_ptr<const vtkDECLinearSolver> Solver;
  bool Factored = false;
  std::string Error;
};

/// Waits for a background factorization on every way out of Compute, telling it to stop
/// (it does, between its symbolic and numeric steps) when nobody took its result.
struct BackgroundJoin
{
  std::atomic<bool>& Stop;
  std::future<BackgroundFactor>& Future;
  ~BackgroundJoin()
  {
    if (this->Future.valid())
    {
      this->Stop = true;
      this->Future.wait();
    }
  }
};

/// Number the vertices with keep[v] != 0: index[v] = 0, 1, ... or -1.
int NumberVertices(const std::vector<unsigned char>& keep, std::vector<int>& index)
{
  index.assign(keep.size(), -1);
  int n = 0;
  for (std::size_t v = 0; v < keep.size(); ++v)
  {
    if (keep[v])
    {
      index[v] = n++;
    }
  }
  return n;
}
}

/// Everything that depends only on the mesh and the parameters, kept between executions.
struct vtkDECGeodesicSolver::Internals
{
  vtkWeakPointer<vtkDECComplex> Complex;
  vtkMTimeType ComplexTime = 0;
  bool IntrinsicDelaunay = false;
  double TimeFactor = -1.0;
  int BoundaryCondition = -1;

  // The core's shared intrinsic Delaunay triangulation, or the mesh itself.
  std::shared_ptr<const vtkDECIntrinsicTriangulation> Triangulation;
  const SparseMatrix* Stiffness = nullptr; // the triangulation's, kept alive by Triangulation
  Eigen::VectorXd Mass;
  std::vector<double> Cotangents; // 3F
  std::vector<double> AngleSums;  // V: the sum of the corner angles at each vertex
  std::vector<double> Layouts;    // 6F: corner k at (x, y) = Layouts[6t + 2k ..]
  std::vector<double> CornerDivergence; // 3F scratch of each run, kept for the next source
  double Time = 0.0;              // t of level 0
  bool HasBoundary = false;
  bool IsMMatrix = false; // no positive off-diagonal entry in K
  vtkIdType NegativeWeights = 0; // edges with a negative cotan weight (plain operator only)
  std::vector<int> NeumannIndex, DirichletIndex, PoissonIndex; // vertex -> unknown, or -1
  int NeumannSize = 0, DirichletSize = 0, PoissonSize = 0;

  std::shared_ptr<const vtkDECLinearSolver> Neumann, Dirichlet, Poisson;
  // Poisson with phi = 0 at every source (several sources in a component), for these sources.
  std::shared_ptr<const vtkDECLinearSolver> SourcePoisson;
  std::vector<unsigned char> PoissonSources;
  std::vector<int> SourcePoissonIndex;
  int SourcePoissonSize = 0;

  bool Matches(vtkDECComplex* complex, bool intrinsic, double m, int bc) const
  {
    return this->Complex == complex && this->ComplexTime == complex->GetMTime() &&
      this->IntrinsicDelaunay == intrinsic && this->TimeFactor == m && this->BoundaryCondition == bc;
  }
};

bool vtkDECGeodesicSolver::AddUnitGradientDivergence(
  const double* p, const double* cot, const double value[3], double divergence[3])
{
  // grad u in the triangle's layout: sum_i u_i perp(p_(i+2) - p_(i+1)) / (2A).
  double g[2] = { 0.0, 0.0 };
  for (int i = 0; i < 3; ++i)
  {
    const double* a = p + 2 * ((i + 1) % 3);
    const double* b = p + 2 * ((i + 2) % 3);
    g[0] += value[i] * -(b[1] - a[1]);
    g[1] += value[i] * (b[0] - a[0]);
  }
  const double norm = std::hypot(g[0], g[1]);
  if (!(norm > 0.0))
  {
    return false;
  }
  const double x[2] = { -g[0] / norm, -g[1] / norm };
  for (int i = 0; i < 3; ++i)
  {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    // Edge (i, i1) is opposite corner i2, edge (i, i2) opposite corner i1.
    const double e1 = (p[2 * i1] - p[2 * i]) * x[0] + (p[2 * i1 + 1] - p[2 * i + 1]) * x[1];
    const double e2 = (p[2 * i2] - p[2 * i]) * x[0] + (p[2 * i2 + 1] - p[2 * i + 1]) * x[1];
    divergence[i] += 0.5 * (cot[i2] * e1 + cot[i1] * e2);
  }
  return true;
}

vtkDECGeodesicSolver::vtkDECGeodesicSolver()
  : Cache(new Internals)
{
}

vtkDECGeodesicSolver::~vtkDECGeodesicSolver() = default;

bool vtkDECGeodesicSolver::Compute(vtkDECComplex* complex, const Options& options,
  const std::vector<unsigned char>& isSource, const std::function<bool(double)>& progress,
  Result& result, std::string& error)
{
  result = Result();
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType nf = core.NumberOfTriangles();
  // The factors' key: the triangulation's cotan operator with the mixed mass.
  vtkDECLaplaceOptions laplace;
  laplace.IntrinsicDelaunay = options.IntrinsicDelaunay;

  // ---- mesh-dependent cache ---------------------------------------------
  Internals& cache = *this->Cache;
  const bool rebuild =
    !cache.Matches(complex, options.IntrinsicDelaunay, options.TimeFactor, static_cast<int>(options.Boundary));
  if (rebuild)
  {
    cache.PoissonSources.clear();
    cache.Complex = nullptr;
    cache.Triangulation = core.Triangulation(options.IntrinsicDelaunay);
    const auto& tri = *cache.Triangulation;
    cache.Stiffness = &tri.Stiffness();
    cache.Mass = tri.Mass(vtkDECOptions::Mixed);
    cache.Cotangents = tri.CornerCotangents();
    cache.AngleSums.assign(nv, 0.0);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        cache.AngleSums[tri.Triangles[t][k]] += std::atan2(1.0, cache.Cotangents[3 * t + k]);
      }
    }
    cache.IsMMatrix = true;
    for (int col = 0; col < cache.Stiffness->outerSize() && cache.IsMMatrix; ++col)
    {
      for (SparseMatrix::InnerIterator it(*cache.Stiffness, col); it; ++it)
      {
        if (it.row() != col && it.value() > 0.0)
        {
          cache.IsMMatrix = false;
          break;
        }
      }
    }
    cache.NegativeWeights =
      options.IntrinsicDelaunay ? 0 : vtkDECLaplaceSystem::CountNegativeWeights(*cache.Stiffness);
    cache.Layouts.assign(6 * nf, 0.0);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      double xy[3][2];
      tri.Layout(t, xy);
      std::copy(&xy[0][0], &xy[0][0] + 6, cache.Layouts.data() + 6 * t);
    }
    const auto& lengths = core.EdgeLengths();
    double sum = 0.0;
    for (double l : lengths)
    {
      sum += l;
    }
    const double hbar = lengths.empty() ? 0.0 : sum / static_cast<double>(lengths.size());
    cache.Time = options.TimeFactor * hbar * hbar;
    cache.HasBoundary = core.NumberOfBoundaryEdges > 0 && options.Boundary != BoundaryType::Neumann;

    std::vector<unsigned char> keep(nv, 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      keep[v] = core.VertexIsReferenced[v];
      if (keep[v] && !(cache.Mass[v] > 0.0))
      {
        std::ostringstream text;
        text << "vertex " << v << " has a non-positive mass (" << cache.Mass[v] << ")";
        error = text.str();
        return false;
      }
    }
    cache.NeumannSize = NumberVertices(keep, cache.NeumannIndex);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      keep[v] = core.VertexIsReferenced[v] && !core.VertexIsBoundary[v];
    }
    cache.DirichletSize = NumberVertices(keep, cache.DirichletIndex);
    // Poisson: pin the first vertex of each component (phi is shifted afterwards).
    const auto& components = core.VertexComponents();
    std::vector<unsigned char> pinned(core.NumberOfComponents(), 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      keep[v] = core.VertexIsReferenced[v];
      if (keep[v] && components[v] >= 0 && !pinned[components[v]])
      {
        pinned[components[v]] = 1;
        keep[v] = 0;
      }
    }
    cache.PoissonSize = NumberVertices(keep, cache.PoissonIndex);
    cache.Complex = complex;
    cache.ComplexTime = complex->GetMTime();
    cache.IntrinsicDelaunay = options.IntrinsicDelaunay;
    cache.TimeFactor = options.TimeFactor;
    cache.BoundaryCondition = static_cast<int>(options.Boundary);
  }
  result.Flips = cache.Triangulation->Flips;
  result.NegativeWeights = cache.NegativeWeights;
  const auto& tri = *cache.Triangulation;
  if (!progress(0.1))
  {
    result.Aborted = true;
    return true;
  }

  // ---- the Poisson system: known from the sources, factored beside the heat system ----
  // Sources per component: one source is held by the pinned (Neumann) system and a shift;
  // several are all held at phi = 0 (Dirichlet), which needs its own factorization.
  const auto& components = core.VertexComponents();
  const vtkIdType nc = core.NumberOfComponents();
  std::vector<vtkIdType> count(nc, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (isSource[v])
    {
      ++count[components[v]];
    }
  }
  const bool severalSources = std::any_of(count.begin(), count.end(), [](vtkIdType n) { return n > 1; });
  if (severalSources && cache.PoissonSources != isSource)
  {
    // The unknowns: the points of components with a source, except the sources (phi = 0).
    std::vector<unsigned char> keep(nv, 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      keep[v] = core.VertexIsReferenced[v] && components[v] >= 0 && count[components[v]] > 0 &&
        !isSource[v];
    }
    cache.SourcePoissonSize = NumberVertices(keep, cache.SourcePoissonIndex);
    cache.PoissonSources = isSource;
  }
  const std::vector<int>& poissonIndex = severalSources ? cache.SourcePoissonIndex : cache.PoissonIndex;
  const int poissonSize = severalSources ? cache.SourcePoissonSize : cache.PoissonSize;
  // Its factorization does not wait for the heat: on a second thread it overlaps the heat
  // system's (the two take about as long; CHOLMOD's numeric step hardly uses two cores).
  std::atomic<bool> stopPoisson(false);
  std::future<BackgroundFactor> poissonFactor;
  vtkDECParallel::SingleThreadedBlas blasOnEachThread; // outlives the join below
  BackgroundJoin joinPoisson{ stopPoisson, poissonFactor };
  if (poissonSize > 0)
  {
    tri.Stiffness(); // assembled once, here, rather than by both threads
    const vtkDECSystemKey key = vtkDECSystemKey::Make(
      complex, vtkDECSystemKey::Kind::TriangulationStiffness, laplace, 1.0, poissonIndex);
    poissonFactor = std::async(std::launch::async, [key, &stopPoisson]() {
      BackgroundFactor made;
      try
      {
        made.Solver = vtkDECFactorizationCache::Acquire(key, made.Factored, made.Error,
          [&stopPoisson](double) { return !stopPoisson.load(); });
      }
      catch (const std::exception& e)
      {
        made.Solver.reset();
        made.Error = std::string("the Poisson factorization failed: ") + e.what();
      }
      return made;
    });
  }

  const bool useNeumann = options.Boundary != BoundaryType::Dirichlet || !cache.HasBoundary;
  const bool useDirichlet = cache.HasBoundary;
  // A factor, its progress on [begin, end]; false when it failed (`error`) or was aborted
  // (result.Aborted; the caller returns true then).
  auto factor = [&](std::shared_ptr<const vtkDECLinearSolver>& solver, vtkDECSystemKey::Kind kind,
                  double shift, const std::vector<int>& index, double begin, double end) {
    bool factored = false;
    solver = vtkDECFactorizationCache::Acquire(vtkDECSystemKey::Make(complex, kind, laplace, shift,
                                                 index),
      factored, error, vtkDECStageProgress(progress, begin, end));
    result.Factorizations += factored ? 1 : 0;
    result.Aborted = !solver && error.empty();
    return solver != nullptr;
  };
  // Acquired on every call: the system key decides whether a held factor still applies.
  if (useNeumann &&
    !factor(cache.Neumann, vtkDECSystemKey::Kind::TriangulationShiftedLaplace, cache.Time,
      cache.NeumannIndex, 0.1, useDirichlet ? 0.25 : 0.4))
  {
    return result.Aborted;
  }
  if (useDirichlet && cache.DirichletSize > 0)
  {
    if (!factor(cache.Dirichlet, vtkDECSystemKey::Kind::TriangulationShiftedLaplace, cache.Time,
          cache.DirichletIndex, useNeumann ? 0.25 : 0.1, 0.4))
    {
      return result.Aborted;
    }
  }
  else
  {
    cache.Dirichlet.reset();
  }

  // ---- heat, in rescaled pieces ------------------------------------------
  std::vector<unsigned char> componentHasSource(core.NumberOfComponents(), 0);
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (isSource[v])
    {
      // The same heat per unit of angle at every source (see vtkDECGeodesicDistance.h).
      u0[v] = cache.AngleSums[v] / (2.0 * vtkMath::Pi());
      componentHasSource[components[v]] = 1;
    }
  }
  const double minusInfinity = -std::numeric_limits<double>::infinity();
  int solves = 0;
  const double reliable = cache.IsMMatrix ? ReliableHeatMMatrix : ReliableHeat;
  vtkIdType unresolved = 0;
  // The heat u_v = mantissa_v exp(scale_v) of (M + t K) u = M u0 on the unknowns of `index`.
  auto heat = [&](const vtkDECLinearSolver& solver, const std::vector<int>& index, int n,
                std::vector<double>& mantissa, std::vector<double>& scale) {
    mantissa.assign(nv, 0.0);
    scale.assign(nv, minusInfinity);
    std::vector<unsigned char> assigned(nv, 0);
    Eigen::VectorXd rhs = u0;
    double logScale = 0.0;
    for (int solve = 0; solve < MaxSolves; ++solve)
    {
      const Eigen::VectorXd x = vtkDECLaplaceSystem::SolveOnUnknowns(solver, rhs, index, n).col(0);
      ++solves;
      double peak = 0.0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (index[v] >= 0 && !assigned[v] && componentHasSource[components[v]])
        {
          peak = std::max(peak, x[v]);
        }
      }
      // No positive heat left (negative cotan weights can make it negative): the rest
      // keeps this solve's values, as in the plain method.
      const bool rest = !(peak > 0.0) || !std::isfinite(peak) || solve + 1 == MaxSolves;
      vtkIdType left = 0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (index[v] < 0 || assigned[v] || !componentHasSource[components[v]])
        {
          continue;
        }
        if (rest || x[v] >= reliable * peak || !options.AvoidUnderflow ||
          (solve == 0 && isSource[v]))
        {
          assigned[v] = 2; // assigned by this solve
          mantissa[v] = x[v];
          scale[v] = logScale;
        }
        else
        {
          ++left;
        }
      }
      if (left == 0)
      {
        break;
      }
      // Exact continuation: with I the assigned and O the other unknowns, w = (0 on I, u on O)
      // solves (M + t K) w = c, c = (A_IO u_O on I, -A_OI u_I on O), which needs u only on the
      // two rings along the cut, where it is reliable (u_O from this solve, u_I assigned).
      Eigen::VectorXd c = Eigen::VectorXd::Zero(nv);
      const SparseMatrix& k = *cache.Stiffness;
      for (int col = 0; col < k.outerSize(); ++col)
      {
        if (index[col] < 0)
        {
          continue;
        }
        for (SparseMatrix::InnerIterator it(k, col); it; ++it)
        {
          const int row = static_cast<int>(it.row());
          if (row == col || index[row] < 0 || (assigned[row] != 0) == (assigned[col] != 0))
          {
            continue;
          }
          const double a = cache.Time * it.value(); // A_(row, col), off the diagonal
          if (assigned[row])
          {
            c[row] += a * x[col]; // row in I, col in O
          }
          else
          {
            c[row] -= a * mantissa[col] * std::exp(scale[col] - logScale); // row in O, col in I
          }
        }
      }
      const double sigma = c.cwiseAbs().maxCoeff();
      if (!(sigma > 0.0) || !std::isfinite(sigma))
      {
        break;
      }
      rhs = c / sigma;
      logScale += std::log(sigma);
      for (vtkIdType v = 0; v < nv; ++v)
      {
        assigned[v] = assigned[v] ? 1 : 0;
      }
    }
  };
  std::vector<double> mantissa, scale, mantissaD, scaleD;
  if (useNeumann)
  {
    heat(*cache.Neumann, cache.NeumannIndex, cache.NeumannSize, mantissa, scale);
    if (!progress(0.5))
    {
      result.Aborted = true;
      return true;
    }
  }
  if (useDirichlet && cache.Dirichlet)
  {
    heat(*cache.Dirichlet, cache.DirichletIndex, cache.DirichletSize, mantissaD, scaleD);
    if (useNeumann)
    {
      // Average: (mN e^sN + mD e^sD) / 2 on the larger scale.
      for (vtkIdType v = 0; v < nv; ++v)
      {
        const double top = std::max(scale[v], scaleD[v]);
        if (top == minusInfinity)
        {
          continue;
        }
        mantissa[v] = 0.5 *
          (mantissa[v] * std::exp(scale[v] - top) + mantissaD[v] * std::exp(scaleD[v] - top));
        scale[v] = top;
      }
    }
    else
    {
      mantissa.swap(mantissaD);
      scale.swap(scaleD);
    }
  }
  if (!progress(0.6))
  {
    result.Aborted = true;
    return true;
  }

  // ---- unit directions X = -grad u / |grad u| and their divergence -------
  // Each triangle's three contributions in parallel, then their sum per vertex in triangle
  // order (the same numbers as one serial pass: a skipped triangle adds zeros).
  auto& contribution = cache.CornerDivergence;
  contribution.resize(3 * static_cast<std::size_t>(nf));
  const int parts = vtkDECParallel::NumberOfThreads();
  std::vector<vtkIdType> unresolvedIn(parts, 0);
  vtkDECParallel::ForParts(nf, parts, [&](int part, vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      double* added = contribution.data() + 3 * t;
      added[0] = added[1] = added[2] = 0.0;
      const auto& f = tri.Triangles[t];
      if (!componentHasSource[components[f[0]]])
      {
        continue;
      }
      const double top = std::max({ scale[f[0]], scale[f[1]], scale[f[2]] });
      if (top == minusInfinity)
      {
        ++unresolvedIn[part];
        continue;
      }
      double value[3];
      for (int i = 0; i < 3; ++i)
      {
        value[i] = mantissa[f[i]] * std::exp(scale[f[i]] - top);
      }
      // A flat triangle (no gradient) leaves its zeros.
      AddUnitGradientDivergence(
        cache.Layouts.data() + 6 * t, cache.Cotangents.data() + 3 * t, value, added);
    }
  });
  unresolved += std::accumulate(unresolvedIn.begin(), unresolvedIn.end(), vtkIdType(0));
  Eigen::VectorXd divergence = Eigen::VectorXd::Zero(nv);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      divergence[tri.Triangles[t][i]] += contribution[3 * t + i];
    }
  }
  result.HeatSolves = solves;
  // The Poisson factor from the other thread.
  std::shared_ptr<const vtkDECLinearSolver> poisson;
  if (poissonSize > 0)
  {
    progress(0.65);
    BackgroundFactor made = poissonFactor.get();
    if (!made.Solver)
    {
      error = made.Error.empty() ? "the Poisson factorization was stopped" : made.Error;
      cache.PoissonSources.clear();
      return false;
    }
    result.Factorizations += made.Factored ? 1 : 0;
    poisson = made.Solver;
    progress(0.9);
  }
  (severalSources ? cache.SourcePoisson : cache.Poisson) = poisson;
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(nv);
  if (poisson)
  {
    phi = vtkDECLaplaceSystem::SolveOnUnknowns(*poisson, -divergence, poissonIndex, poissonSize).col(0);
  }
  if (!severalSources)
  {
    // phi is defined up to a constant per component: make it 0 at the source.
    std::vector<double> shift(nc, 0.0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (isSource[v])
      {
        shift[components[v]] = phi[v];
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (components[v] >= 0)
      {
        phi[v] -= shift[components[v]];
      }
    }
  }
  progress(0.95);

  // A distance: >= 0, and exactly 0 at every source.
  vtkIdType orphans = 0, clamped = 0;
  Eigen::MatrixXd& distance = result.Distance;
  distance.resize(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType c = components[v];
    if (c < 0 || count[c] == 0)
    {
      distance(v, 0) = std::numeric_limits<double>::quiet_NaN();
      orphans += c >= 0 ? 1 : 0;
    }
    else if (isSource[v])
    {
      distance(v, 0) = 0.0;
    }
    else if (phi[v] < 0.0)
    {
      distance(v, 0) = 0.0;
      ++clamped;
    }
    else
    {
      distance(v, 0) = phi[v];
    }
  }
  result.Clamped = clamped;
  result.Orphans = orphans;
  result.Unresolved = unresolved;
  return true;
}
