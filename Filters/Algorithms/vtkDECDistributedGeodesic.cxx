// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDistributedGeodesic.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECOptions.h"
#include "vtkDECPartition.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <limits>

using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

namespace
{
// The serial solver's rescaled solves (vtkDECGeodesicSolver.cxx) trust heat down to 1e-150
// of a solve's peak when K is an M-matrix, 1e-8 otherwise.
// On the pieces the heat comes from conjugate gradients, accurate to their relative residual
// (1e-12) in norm, not componentwise as a direct solve of an M-matrix is: heat below 1e-8 of
// the peak is recomputed by the next rescaled solve whatever the cotan weights.
constexpr double ReliableHeat = 1e-8;
constexpr int MaxSolves = 10000;
/// The heat step's preconditioner, as vtkDECHeatSolve's: Jacobi only while the mass
/// dominates; t = h^2 gives t max(K_vv / M_v) of about 10, where BoomerAMG is faster.
constexpr double JacobiRatio = 1.0;
}

bool vtkDECDistributedGeodesic::Compute(vtkDECDistributedSolver& solver,
  const vtkDECPartition& partition, vtkDECComplexPrivate& core, double meanEdgeLength,
  const vtkDECGeodesicSolver::Options& options, const std::vector<unsigned char>& isSource,
  vtkDECGeodesicSolver::Result& result, std::string& method, std::string& error)
{
  using Boundary = vtkDECGeodesicSolver::BoundaryType;
  result = vtkDECGeodesicSolver::Result();
  const vtkIdType nv = core.NumberOfVertices;
  const auto triangulation = core.Triangulation(options.IntrinsicDelaunay);
  const vtkDECIntrinsicTriangulation& tri = *triangulation;
  const vtkIdType nf = tri.NumberOfTriangles();
  const SparseMatrix& k = tri.Stiffness();
  const Eigen::VectorXd mass = tri.Mass(vtkDECOptions::Mixed);
  const std::vector<double>& cotangents = tri.CornerCotangents();
  auto owns = [&](vtkIdType v) { return partition.OwnsVertex(v); };
  result.Flips = tri.Flips;
  // X = -grad u / |grad u| turns the heat's relative error far from the sources into an
  // error of direction: 1e-12 leaves 4e-8 of the distance on the test meshes, 1e-14 1e-10.
  solver.SetTolerance(1e-14);

  // ---- what the serial solver knows from the whole mesh ----------------------
  vtkIdType badMass = -1;
  long long boundaryVertices = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (!owns(v))
    {
      continue;
    }
    if (core.VertexIsReferenced[v] && !(mass[v] > 0.0) && badMass < 0)
    {
      badMass = v;
    }
    boundaryVertices += core.VertexIsBoundary[v] ? 1 : 0;
  }
  if (!solver.AllAgree(badMass < 0))
  {
    error = badMass >= 0
      ? "vertex " + std::to_string(partition.GlobalId(badMass)) +
        " (global id) has a non-positive mass (" + std::to_string(mass[badMass]) + ")"
      : "another rank found a vertex with a non-positive mass (see its error)";
    return false;
  }
  if (!options.IntrinsicDelaunay)
  {
    long long edges = 0;
    result.NegativeWeights =
      static_cast<vtkIdType>(solver.CountNegativeWeights(k, partition, core, edges));
  }
  const double time = options.TimeFactor * meanEdgeLength * meanEdgeLength;
  const bool hasBoundary = solver.Sum(boundaryVertices) > 0 && options.Boundary != Boundary::Neumann;
  // Boundary flags as the owners have them (a piece's own edge looks like boundary).
  Eigen::MatrixXd flags(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    flags(v, 0) = core.VertexIsBoundary[v] ? 1.0 : 0.0;
  }
  solver.UpdateGhosts(flags);

  // ---- sources per component ---------------------------------------------------
  const std::vector<vtkIdType>& component = solver.Components();
  const vtkIdType nc = solver.NumberOfComponents();
  std::vector<double> count(nc, 0.0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (isSource[v] && owns(v))
    {
      count[component[v]] += 1.0;
    }
  }
  solver.SumInPlace(count);
  const bool severalSources =
    std::any_of(count.begin(), count.end(), [](double n) { return n > 1.0; });
  auto hasSource = [&](vtkIdType v) { return component[v] >= 0 && count[component[v]] > 0.0; };

  // ---- heat, in rescaled pieces ----------------------------------------------
  std::vector<double> angleSums(nv, 0.0);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      angleSums[tri.Triangles[t][c]] += std::atan2(1.0, cotangents[3 * t + c]);
    }
  }
  Eigen::MatrixXd u0 = Eigen::MatrixXd::Zero(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (isSource[v])
    {
      // The same heat per unit of angle at every source; a ghost source's angle sum is its
      // owner's after the update below.
      u0(v, 0) = angleSums[v] / (2.0 * vtkMath::Pi());
    }
  }
  solver.UpdateGhosts(u0);
  double ratio = 0.0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (owns(v) && core.VertexIsReferenced[v])
    {
      ratio = std::max(ratio, time * k.coeff(static_cast<int>(v), static_cast<int>(v)) / mass[v]);
    }
  }
  const auto heatPreconditioner = solver.Max(ratio) < JacobiRatio
    ? vtkDECDistributedSolver::Preconditioner::Jacobi
    : vtkDECDistributedSolver::Preconditioner::AMG;
  const double minusInfinity = -std::numeric_limits<double>::infinity();
  const double reliable = ReliableHeat;
  auto heat = [&](bool dirichlet, std::vector<double>& mantissa, std::vector<double>& scale) {
    std::vector<unsigned char> fixed(nv, 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      fixed[v] = !core.VertexIsReferenced[v] || (dirichlet && flags(v, 0) != 0.0);
    }
    if (!solver.SetOperator(k, time, mass, fixed, heatPreconditioner, error))
    {
      return false;
    }
    method = solver.GetReport().Method;
    mantissa.assign(nv, 0.0);
    scale.assign(nv, minusInfinity);
    std::vector<unsigned char> assigned(nv, 0);
    Eigen::MatrixXd rhs = u0;
    Eigen::MatrixXd x(nv, 1);
    double logScale = 0.0;
    for (int solve = 0; solve < MaxSolves; ++solve)
    {
      x.setZero();
      if (!solver.Solve(rhs, Eigen::MatrixXd(), x, error))
      {
        return false;
      }
      ++result.HeatSolves;
      double peak = 0.0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (owns(v) && !fixed[v] && !assigned[v] && hasSource(v))
        {
          peak = std::max(peak, x(v, 0));
        }
      }
      peak = solver.Max(peak);
      const bool rest = !(peak > 0.0) || !std::isfinite(peak) || solve + 1 == MaxSolves;
      long long left = 0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (fixed[v] || assigned[v] || !hasSource(v))
        {
          continue;
        }
        if (rest || x(v, 0) >= reliable * peak || !options.AvoidUnderflow ||
          (solve == 0 && isSource[v]))
        {
          assigned[v] = 2; // assigned by this solve
          mantissa[v] = x(v, 0);
          scale[v] = logScale;
        }
        else
        {
          left += owns(v) ? 1 : 0;
        }
      }
      if (solver.Sum(left) == 0)
      {
        break;
      }
      // The exact continuation of vtkDECGeodesicSolver, row by owned row (K is symmetric).
      Eigen::MatrixXd c = Eigen::MatrixXd::Zero(nv, 1);
      double sigma = 0.0;
      for (vtkIdType r = 0; r < nv; ++r)
      {
        if (!owns(r) || fixed[r])
        {
          continue;
        }
        for (SparseMatrix::InnerIterator it(k, static_cast<int>(r)); it; ++it)
        {
          const vtkIdType j = it.row();
          if (j == r || fixed[j] || (assigned[r] != 0) == (assigned[j] != 0))
          {
            continue;
          }
          const double a = time * it.value();
          c(r, 0) += assigned[r] ? a * x(j, 0) : -a * mantissa[j] * std::exp(scale[j] - logScale);
        }
        sigma = std::max(sigma, std::abs(c(r, 0)));
      }
      sigma = solver.Max(sigma);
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
    return true;
  };
  const bool useNeumann = options.Boundary != Boundary::Dirichlet || !hasBoundary;
  long long interior = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    interior += owns(v) && core.VertexIsReferenced[v] && flags(v, 0) == 0.0 ? 1 : 0;
  }
  const bool useDirichlet = hasBoundary && solver.Sum(interior) > 0;
  std::vector<double> mantissa, scale, mantissaD, scaleD;
  if (useNeumann && !heat(false, mantissa, scale))
  {
    return false;
  }
  if (useDirichlet)
  {
    if (!heat(true, mantissaD, scaleD))
    {
      return false;
    }
    if (useNeumann)
    {
      for (vtkIdType v = 0; v < nv; ++v)
      {
        const double top = std::max(scale[v], scaleD[v]);
        if (top != minusInfinity)
        {
          mantissa[v] = 0.5 *
            (mantissa[v] * std::exp(scale[v] - top) + mantissaD[v] * std::exp(scaleD[v] - top));
          scale[v] = top;
        }
      }
    }
    else
    {
      mantissa.swap(mantissaD);
      scale.swap(scaleD);
    }
  }
  else if (!useNeumann)
  {
    mantissa.assign(nv, 0.0); // Dirichlet everywhere: no unknown, no heat
    scale.assign(nv, minusInfinity);
  }

  // ---- X = -grad u / |grad u| and its divergence at the owned vertices -----------
  long long unresolved = 0;
  Eigen::MatrixXd divergence = Eigen::MatrixXd::Zero(nv, 1);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    const auto& f = tri.Triangles[t];
    if (!hasSource(f[0]))
    {
      continue;
    }
    const double top = std::max({ scale[f[0]], scale[f[1]], scale[f[2]] });
    if (top == minusInfinity)
    {
      // Counted once: by the owner of the corner of smallest global id.
      vtkIdType first = f[0];
      for (int i = 1; i < 3; ++i)
      {
        first = partition.GlobalId(f[i]) < partition.GlobalId(first) ? f[i] : first;
      }
      unresolved += owns(first) ? 1 : 0;
      continue;
    }
    double value[3], added[3] = { 0.0, 0.0, 0.0 }, p[6], xy[3][2];
    for (int i = 0; i < 3; ++i)
    {
      value[i] = mantissa[f[i]] * std::exp(scale[f[i]] - top);
    }
    tri.Layout(t, xy);
    std::copy(&xy[0][0], &xy[0][0] + 6, p);
    if (vtkDECGeodesicSolver::AddUnitGradientDivergence(p, cotangents.data() + 3 * t, value, added))
    {
      for (int i = 0; i < 3; ++i)
      {
        divergence(f[i], 0) += added[i];
      }
    }
  }
  result.Unresolved = static_cast<vtkIdType>(solver.Sum(unresolved));

  // ---- Poisson K phi = -div X ------------------------------------------------------
  std::vector<unsigned char> fixed(nv, 0);
  if (severalSources)
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      fixed[v] = !(core.VertexIsReferenced[v] && hasSource(v) && !isSource[v]);
    }
  }
  else
  {
    std::vector<long long> pin(nc, std::numeric_limits<long long>::max());
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsReferenced[v] && component[v] >= 0)
      {
        pin[component[v]] = std::min<long long>(pin[component[v]], partition.GlobalId(v));
      }
    }
    solver.MinInPlace(pin);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      fixed[v] = !core.VertexIsReferenced[v] ||
        (component[v] >= 0 && partition.GlobalId(v) == pin[component[v]]);
    }
  }
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(nv, 1);
  if (!solver.SetOperator(
        k, 1.0, Eigen::VectorXd(), fixed, vtkDECDistributedSolver::Preconditioner::AMG, error) ||
    !solver.Solve(-divergence, Eigen::MatrixXd(), phi, error))
  {
    return false;
  }
  if (!method.empty())
  {
    method = "heat: " + method + "; Poisson: " + solver.GetReport().Method;
  }
  if (!severalSources)
  {
    // phi is defined up to a constant per component: 0 at the source.
    std::vector<double> shift(nc, 0.0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (isSource[v] && owns(v))
      {
        shift[component[v]] = phi(v, 0);
      }
    }
    solver.SumInPlace(shift);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (component[v] >= 0)
      {
        phi(v, 0) -= shift[component[v]];
      }
    }
  }
  long long orphans = 0, clamped = 0;
  Eigen::MatrixXd& distance = result.Distance;
  distance.resize(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool counted = owns(v);
    if (component[v] < 0 || !hasSource(v))
    {
      distance(v, 0) = std::numeric_limits<double>::quiet_NaN();
      orphans += component[v] >= 0 && counted ? 1 : 0;
    }
    else if (isSource[v])
    {
      distance(v, 0) = 0.0;
    }
    else if (phi(v, 0) < 0.0)
    {
      distance(v, 0) = 0.0;
      clamped += counted ? 1 : 0;
    }
    else
    {
      distance(v, 0) = phi(v, 0);
    }
  }
  result.Clamped = static_cast<vtkIdType>(solver.Sum(clamped));
  result.Orphans = static_cast<vtkIdType>(solver.Sum(orphans));
  return true;
}
