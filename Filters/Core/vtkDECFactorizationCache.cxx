// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECFactorizationCache.h"
#include "vtkDECOptions.h"

#include "vtkDECComplex.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECLinearSolver.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <mutex>

namespace
{
struct Entry
{
  vtkDECSystemKey Key;
  vtkWeakPointer<vtkDECComplex> Complex;
  std::weak_ptr<const vtkDECLinearSolver> Solver;
};

std::mutex CacheMutex;
long long Factorizations = 0;

std::vector<Entry>& Entries()
{
  static std::vector<Entry> entries; // most recently used last
  return entries;
}

/// S = d1 *1^-1 d1^T on the unknown triangles, assembled edge by edge.
vtkDECLaplaceSystem::SparseMatrix AssembleCoexact(const vtkDECSystemKey& key)
{
  auto& core = key.Complex->GetPrivate();
  const int starType =
    key.Laplace.Formulation == vtkDECLaplaceOptions::FormulationType::Cotan
    ? vtkDECComplex::Circumcentric
    : vtkDECComplex::Barycentric;
  const Eigen::VectorXd inverseStar1 = core.Star1(starType).cwiseInverse();
  const std::vector<int>& index = key.Unknowns;
  std::vector<vtkDECComplexPrivate::Triplet> triplets;
  triplets.reserve(4 * core.NumberOfEdges());
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    const vtkIdType h0 = core.EdgeTriangleOffsets[e];
    const vtkIdType degree = core.EdgeDegree(e);
    for (vtkIdType a = h0; a < h0 + degree; ++a)
    {
      const vtkIdType ta = core.EdgeTriangles[a];
      const double sa = static_cast<double>(core.EdgeSign(ta, e));
      for (vtkIdType b = h0; b < h0 + degree; ++b)
      {
        const vtkIdType tb = core.EdgeTriangles[b];
        const int i = index[ta], j = index[tb];
        if (i >= 0 && j >= 0)
        {
          triplets.emplace_back(
            i, j, sa * static_cast<double>(core.EdgeSign(tb, e)) * inverseStar1[e]);
        }
      }
    }
  }
  vtkDECLaplaceSystem::SparseMatrix s(key.NumberOfUnknowns, key.NumberOfUnknowns);
  s.setFromTriplets(triplets.begin(), triplets.end());
  return s;
}

void Combine(std::size_t& hash, std::size_t value)
{
  hash ^= value + 0x9e3779b97f4a7c15ull + (hash << 6) + (hash >> 2);
}
}

vtkDECSystemKey vtkDECSystemKey::Make(vtkDECComplex* complex, Kind kind,
  const vtkDECLaplaceOptions& laplace, double shift, std::vector<int> unknowns)
{
  vtkDECSystemKey key;
  key.Complex = complex;
  key.ComplexTime = complex ? complex->GetMTime() : 0;
  key.MatrixKind = kind;
  key.Laplace = laplace;
  key.Shift = shift;
  if (kind == Kind::TriangulationShiftedLaplace || kind == Kind::TriangulationStiffness)
  {
    // The triangulation's operator: cotan weights, mixed mass.
    key.Laplace.Formulation = vtkDECLaplaceOptions::FormulationType::Cotan;
    key.Laplace.Mass = vtkDECLaplaceOptions::MassType::Mixed;
  }
  if (kind != Kind::ShiftedLaplace && kind != Kind::TriangulationShiftedLaplace)
  {
    // Neither the mass nor a shift enters these matrices.
    key.Laplace.Mass = vtkDECLaplaceOptions::MassType::Mixed;
    key.Shift = 1.0;
  }
  key.NumberOfUnknowns = 0;
  for (int index : unknowns)
  {
    key.NumberOfUnknowns = std::max(key.NumberOfUnknowns, index + 1);
  }
  key.Unknowns = std::move(unknowns);

  std::size_t hash = std::hash<const void*>()(complex);
  Combine(hash, std::hash<vtkMTimeType>()(key.ComplexTime));
  Combine(hash, static_cast<std::size_t>(key.MatrixKind));
  Combine(hash, static_cast<std::size_t>(key.Laplace.Formulation));
  Combine(hash, static_cast<std::size_t>(key.Laplace.Mass));
  Combine(hash, key.Laplace.IntrinsicDelaunay ? 1 : 0);
  Combine(hash, std::hash<double>()(key.Shift));
  for (int index : key.Unknowns)
  {
    Combine(hash, std::hash<int>()(index));
  }
  key.Hash = hash;
  return key;
}

bool vtkDECSystemKey::operator==(const vtkDECSystemKey& o) const
{
  return this->Hash == o.Hash && this->Complex == o.Complex &&
    this->ComplexTime == o.ComplexTime && this->MatrixKind == o.MatrixKind &&
    this->Laplace == o.Laplace && this->Shift == o.Shift &&
    this->NumberOfUnknowns == o.NumberOfUnknowns && this->Unknowns == o.Unknowns;
}

vtkDECLaplaceSystem::SparseMatrix vtkDECFactorizationCache::Assemble(
  const vtkDECSystemKey& key, std::string& error)
{
  if (!key.Complex)
  {
    error = "no complex";
    return vtkDECLaplaceSystem::SparseMatrix();
  }
  if (key.Complex->GetPrivate().Dimension == 3 &&
    key.MatrixKind != vtkDECSystemKey::Kind::ShiftedLaplace &&
    key.MatrixKind != vtkDECSystemKey::Kind::Stiffness)
  {
    error = "the coexact Hodge and triangulation systems are defined on surfaces only";
    return vtkDECLaplaceSystem::SparseMatrix();
  }
  if (key.MatrixKind == vtkDECSystemKey::Kind::CoexactHodge)
  {
    return AssembleCoexact(key);
  }
  if (key.MatrixKind == vtkDECSystemKey::Kind::TriangulationShiftedLaplace ||
    key.MatrixKind == vtkDECSystemKey::Kind::TriangulationStiffness)
  {
    auto& core = key.Complex->GetPrivate();
    const auto triangulation = core.Triangulation(key.Laplace.IntrinsicDelaunay);
    const bool withMass = key.MatrixKind == vtkDECSystemKey::Kind::TriangulationShiftedLaplace;
    return vtkDECLaplaceSystem::Restrict(triangulation->Stiffness(), key.Shift,
      withMass ? triangulation->Mass(vtkDECOptions::Mixed) : Eigen::VectorXd(), key.Unknowns,
      key.NumberOfUnknowns);
  }
  auto& core = key.Complex->GetPrivate();
  const bool withMass = key.MatrixKind == vtkDECSystemKey::Kind::ShiftedLaplace;
  vtkDECLaplaceOptions laplace = key.Laplace;
  if (!withMass && core.Dimension == 3)
  {
    // Make() normalizes an unused mass to Mixed, which a volume refuses: any volume mass
    // builds the same K.
    laplace.Mass = vtkDECLaplaceOptions::MassType::Barycentric;
  }
  vtkDECLaplaceSystem system;
  if (!system.Build(core, laplace, error))
  {
    return vtkDECLaplaceSystem::SparseMatrix();
  }
  return vtkDECLaplaceSystem::Restrict(system.Stiffness, key.Shift,
    withMass ? system.Mass : Eigen::VectorXd(), key.Unknowns, key.NumberOfUnknowns);
}

std::shared_ptr<const vtkDECLinearSolver> vtkDECFactorizationCache::Acquire(
  const vtkDECSystemKey& key, bool& factored, std::string& error, const vtkDECProgress& progress,
  vtkDECLinearSolver::Method method, long long solves)
{
  using Method = vtkDECLinearSolver::Method;
  factored = false;
  error.clear();
  // A factor serves every request; an iterative solver serves the requests that allow it,
  // and an automatic one only while iterating stays cheaper for its solves.
  auto held = [&]() -> std::shared_ptr<const vtkDECLinearSolver> {
    auto& entries = Entries();
    entries.erase(std::remove_if(entries.begin(), entries.end(),
                    [](const Entry& entry) { return !entry.Complex || entry.Solver.expired(); }),
      entries.end());
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
      if (entries[i].Complex == key.Complex && entries[i].Key == key)
      {
        auto solver = entries[i].Solver.lock();
        if (solver &&
          (solver->GetMethod() == Method::Direct || method == Method::Iterative ||
            (method == Method::Automatic &&
              vtkDECLinearSolver::IterativeIsCheaper(
                solver->GetSize(), solver->GetPredictedIterations(), solves))))
        {
          Entry hit = entries[i];
          entries.erase(entries.begin() + i);
          entries.push_back(std::move(hit)); // most recently used last
          return solver;
        }
      }
    }
    return nullptr;
  };
  std::unique_lock<std::mutex> lock(CacheMutex);
  if (auto solver = held())
  {
    lock.unlock();
    if (progress)
    {
      progress(1.0);
    }
    return solver;
  }
  // Assembled and factored without the lock, so that two systems can be factored at once
  // (the geodesic solver factors its Poisson system beside its heat system).
  lock.unlock();
  std::string why;
  const vtkDECLaplaceSystem::SparseMatrix matrix = Assemble(key, why);
  if (!why.empty())
  {
    error = why;
    return nullptr;
  }
  if (progress && !progress(0.2))
  {
    return nullptr; // aborted
  }
  auto solver = std::make_shared<vtkDECLinearSolver>();
  int iterations = 0;
  if (method == Method::Automatic)
  {
    method = vtkDECLinearSolver::ChooseMethod(matrix, solves, iterations);
  }
  else if (method == Method::Iterative && vtkDECLinearSolver::PredictIterations(matrix) == 0)
  {
    method = Method::Direct; // no bound on the iterations: factor
  }
  if (method == Method::Iterative)
  {
    if (!solver->PrepareIterative(matrix, error))
    {
      return nullptr;
    }
    if (progress)
    {
      progress(1.0);
    }
  }
  else
  {
    if (!solver->Factorize(matrix, error, vtkDECStageProgress(progress, 0.2, 1.0),
          key.Complex ? key.Complex->GetDimension() : 2))
    {
      return nullptr;
    }
    factored = true;
  }
  lock.lock();
  Factorizations += factored ? 1 : 0;
  auto& entries = Entries();
  // An entry for the key that this one supersedes (an iterative solver, now factored, or
  // the same system made meanwhile by another thread).
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                  [&key](const Entry& entry) { return entry.Complex == key.Complex && entry.Key == key; }),
    entries.end());
  if (entries.size() >= MaximumEntries)
  {
    entries.erase(entries.begin());
  }
  entries.push_back({ key, key.Complex, solver });
  return solver;
}

long long vtkDECFactorizationCache::GetNumberOfFactorizations()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  return Factorizations;
}

std::size_t vtkDECFactorizationCache::GetNumberOfEntries()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  auto& entries = Entries();
  return static_cast<std::size_t>(std::count_if(entries.begin(), entries.end(),
    [](const Entry& entry) { return entry.Complex && !entry.Solver.expired(); }));
}

void vtkDECFactorizationCache::Clear()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  Entries().clear();
}
