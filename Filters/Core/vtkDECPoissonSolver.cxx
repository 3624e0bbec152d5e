// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPoissonSolver.h"

#include "vtkDECComplex.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECLinearSolver.h"

#include <cmath>
#include <functional>
#include <sstream>

bool vtkDECPoissonSolver::SetSystem(
  vtkDECComplex* complex, const vtkDECLaplaceOptions& options, std::string& error)
{
  auto& core = complex->GetPrivate();
  const bool same = this->HasSystem && this->SystemComplex == complex &&
    this->SystemTime == complex->GetMTime() && this->Options == options;
  this->Complex = complex;
  this->Options = options;
  if (!same)
  {
    this->HasSystem = false;
    if (!this->System.Build(core, options, error))
    {
      return false;
    }
    this->SystemComplex = complex;
    this->SystemTime = complex->GetMTime();
    this->HasSystem = true;
  }
  const Eigen::VectorXd& mass = this->System.Mass;
  for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
  {
    if (core.VertexIsReferenced[v] && !(mass[v] > 0.0))
    {
      std::ostringstream text;
      text << "vertex " << v << " has a non-positive mass (" << mass[v]
           << "); the Poisson solve needs a positive mass: use Mass "
           << (core.Dimension == 3 ? "Barycentric" : "Mixed or Barycentric");
      error = text.str();
      return false;
    }
  }
  return true;
}

bool vtkDECPoissonSolver::Solve(const std::vector<unsigned char>& held, const Eigen::MatrixXd& f0,
  const Eigen::MatrixXd& heldValues, Result& result, std::string& error,
  const std::function<bool(double)>& progress)
{
  auto& core = this->Complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const Eigen::Index ncomp = f0.cols();
  const Eigen::VectorXd& mass = this->System.Mass;
  const auto& stiffness = this->System.Stiffness;
  result = Result();

  // ---- status: unknown, held, pinned (one per floating component), unused --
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
    status[v] = !core.VertexIsReferenced[v] ? Unused : held[v] ? Held : Unknown;
    result.NumberOfHeld += status[v] == Held;
  }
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
  auto floating = [&](vtkIdType v) { return status[v] == Unused ? -1 : floatingIndex[component[v]]; };

  // ---- compatibility: f minus its mean on the floating components ---------
  Eigen::MatrixXd f = f0;
  Eigen::MatrixXd weightedSum = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::MatrixXd largest = Eigen::MatrixXd::Zero(nfloating, ncomp);
  Eigen::VectorXd totalMass = Eigen::VectorXd::Zero(nfloating);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      weightedSum.row(k) += mass[v] * f.row(v);
      largest.row(k) = largest.row(k).cwiseMax(f.row(v).cwiseAbs());
      totalMass[k] += mass[v];
    }
  }
  result.Correction.resize(nfloating, ncomp);
  for (vtkIdType k = 0; k < nfloating; ++k)
  {
    result.Correction.row(k) = weightedSum.row(k) / totalMass[k];
    for (Eigen::Index c = 0; c < ncomp; ++c)
    {
      if (std::abs(result.Correction(k, c)) > 1e-8 * largest(k, c))
      {
        result.NonZeroMeans.emplace_back(result.Correction(k, c), c);
        break;
      }
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType k = floating(v);
    if (k >= 0)
    {
      f.row(v) -= result.Correction.row(k);
    }
  }

  // ---- factor K on the unknowns (shared, cached) ---------------------------
  std::vector<int> unknownIndex(nv, -1);
  int nunknown = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (status[v] == Unknown)
    {
      unknownIndex[v] = nunknown++;
    }
  }
  result.NumberOfUnknowns = nunknown;
  Eigen::MatrixXd& u = result.Solution;
  u = Eigen::MatrixXd::Zero(nv, ncomp);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (status[v] == Held && heldValues.size() > 0)
    {
      u.row(v) = heldValues.row(v);
    }
  }
  if (nunknown > 0)
  {
    std::string why;
    this->Factor = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(this->Complex, vtkDECSystemKey::Kind::Stiffness, this->Options, 1.0,
        std::move(unknownIndex)),
      result.Factored, why, vtkDECStageProgress(progress, 0.0, 0.9));
    if (!this->Factor && why.empty())
    {
      result.Aborted = true;
      return true;
    }
    if (!this->Factor)
    {
      error = why;
      return false;
    }
    // Recomputed: the key took the vector.
    unknownIndex.assign(nv, -1);
    nunknown = 0;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (status[v] == Unknown)
      {
        unknownIndex[v] = nunknown++;
      }
    }
    // ---- right-hand side -M f - K_(free, held) u_held, solve ---------------
    const Eigen::MatrixXd heldFlux = stiffness * u; // u is zero off the held points here
    Eigen::MatrixXd rhs(nunknown, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknownIndex[v] >= 0)
      {
        rhs.row(unknownIndex[v]) = -mass[v] * f.row(v) - heldFlux.row(v);
      }
    }
    const Eigen::MatrixXd solution = this->Factor->Solve(rhs);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (unknownIndex[v] >= 0)
      {
        u.row(v) = solution.row(unknownIndex[v]);
      }
    }
  }
  // ---- gauge: M-weighted mean zero on the floating components -------------
  if (nfloating > 0)
  {
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(nfloating, ncomp);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const vtkIdType k = floating(v);
      if (k >= 0)
      {
        // Weights m_v / total <= 1: m_v u_v itself can overflow (it scales as length^4).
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
  return true;
}
