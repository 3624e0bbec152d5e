// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLaplaceSystem.h"
#include "vtkDECOptions.h"

#include "vtkDECComplex.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECLinearSolver.h"

#include <cmath>

bool vtkDECLaplaceSystem::Build(
  vtkDECComplexPrivate& core, const vtkDECLaplaceOptions& options, std::string& error)
{
  using Formulation = vtkDECLaplaceOptions::FormulationType;
  using MassType = vtkDECLaplaceOptions::MassType;
  const int massCode = options.Mass == MassType::Barycentric ? vtkDECOptions::Barycentric
    : options.Mass == MassType::Circumcentric                ? vtkDECOptions::Circumcentric
                                                             : vtkDECOptions::Mixed;
  this->Flips = 0;
  this->NegativeWeights = 0;
  if (core.Dimension == 3)
  {
    // A grid of tetrahedra: K from the volume *1 (the cotan formulation's is the P1
    // stiffness), M the volume *0. Intrinsic Delaunay and the Mixed mass are surface notions.
    if (options.IntrinsicDelaunay || options.Mass == MassType::Mixed)
    {
      error = options.IntrinsicDelaunay
        ? "IntrinsicDelaunay is defined on surfaces only"
        : "the Mixed mass is defined on surfaces only: use Barycentric or Circumcentric";
      return false;
    }
    const int starType = options.Formulation == Formulation::Cotan
      ? vtkDECOptions::Circumcentric
      : vtkDECOptions::Barycentric;
    const auto& star1 = core.VolumeStar(1, starType);
    this->Stiffness = core.Stiffness(
      Eigen::Map<const Eigen::VectorXd>(star1.data(), static_cast<Eigen::Index>(star1.size())));
    const auto& mass = core.VolumeStar(0, massCode);
    this->Mass =
      Eigen::Map<const Eigen::VectorXd>(mass.data(), static_cast<Eigen::Index>(mass.size()));
    if (options.Formulation == Formulation::Cotan)
    {
      this->NegativeWeights = CountNegativeWeights(this->Stiffness);
    }
    return true;
  }
  if (options.IntrinsicDelaunay)
  {
    // Cotan weights of the intrinsic Delaunay triangulation (vtkDECIntrinsicTriangulation.h).
    if (options.Formulation != Formulation::Cotan)
    {
      error = "IntrinsicDelaunay applies to the cotan formulation only (Formulation Cotan)";
      return false;
    }
    const auto intrinsic = core.IntrinsicDelaunayTriangulation(); // flipped once per mesh
    this->Flips = intrinsic->Flips;
    if (intrinsic->Flips > 0)
    {
      this->Stiffness = intrinsic->Stiffness();
      this->Mass = intrinsic->Mass(massCode);
      return true;
    }
    // No flip: the mesh is intrinsic Delaunay already, the operator is the plain one below.
  }
  const int starType = options.Formulation == Formulation::Cotan ? vtkDECComplex::Circumcentric
                                                                 : vtkDECComplex::Barycentric;
  this->Stiffness = core.Stiffness(core.Star1(starType));
  const std::vector<double>& mass = options.Mass == MassType::Mixed
    ? core.VertexMixedAreas()
    : core.VertexDualAreas(options.Mass == MassType::Barycentric ? vtkDECComplex::Barycentric
                                                                 : vtkDECComplex::Circumcentric);
  this->Mass =
    Eigen::Map<const Eigen::VectorXd>(mass.data(), static_cast<Eigen::Index>(mass.size()));
  if (options.Formulation == Formulation::Cotan && !options.IntrinsicDelaunay)
  {
    this->NegativeWeights = CountNegativeWeights(this->Stiffness);
  }
  return true;
}

vtkIdType vtkDECLaplaceSystem::DivideByMass(const vtkDECComplexPrivate& core,
  const Eigen::Ref<const Eigen::VectorXd>& mass, Eigen::Ref<Eigen::MatrixXd> x, vtkIdType& first)
{
  vtkIdType nonPositive = 0;
  first = -1;
  for (Eigen::Index v = 0; v < x.rows(); ++v)
  {
    if (mass[v] > 0.0)
    {
      x.row(v) /= mass[v];
      continue;
    }
    if (core.VertexIsReferenced[v] && nonPositive++ == 0)
    {
      first = v;
    }
    x.row(v).setZero();
  }
  return nonPositive;
}

vtkDECLaplaceSystem::SparseMatrix vtkDECLaplaceSystem::Restrict(const SparseMatrix& k,
  double shift, const Eigen::VectorXd& mass, const std::vector<int>& index, int n)
{
  std::vector<vtkDECComplexPrivate::Triplet> triplets;
  triplets.reserve(k.nonZeros() + n);
  for (int c = 0; c < k.outerSize(); ++c)
  {
    for (SparseMatrix::InnerIterator it(k, c); it; ++it)
    {
      const int i = index[it.row()], j = index[it.col()];
      if (i >= 0 && j >= 0)
      {
        triplets.emplace_back(i, j, shift * it.value());
      }
    }
  }
  if (mass.size() > 0)
  {
    for (std::size_t v = 0; v < index.size(); ++v)
    {
      if (index[v] >= 0)
      {
        triplets.emplace_back(index[v], index[v], mass[v]);
      }
    }
  }
  SparseMatrix system(n, n);
  system.setFromTriplets(triplets.begin(), triplets.end());
  return system;
}

Eigen::MatrixXd vtkDECLaplaceSystem::SolveOnUnknowns(const vtkDECLinearSolver& solver,
  const Eigen::MatrixXd& rhs, const std::vector<int>& index, int n)
{
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(rhs.rows(), rhs.cols());
  if (n == 0)
  {
    return x;
  }
  Eigen::MatrixXd reduced(n, rhs.cols());
  for (Eigen::Index i = 0; i < rhs.rows(); ++i)
  {
    if (index[i] >= 0)
    {
      reduced.row(index[i]) = rhs.row(i);
    }
  }
  const Eigen::MatrixXd solution = solver.Solve(reduced);
  for (Eigen::Index i = 0; i < rhs.rows(); ++i)
  {
    if (index[i] >= 0)
    {
      x.row(i) = solution.row(index[i]);
    }
  }
  return x;
}

vtkIdType vtkDECLaplaceSystem::CountNegativeWeights(const SparseMatrix& k)
{
  const Eigen::VectorXd diagonal = k.diagonal();
  vtkIdType count = 0;
  for (int col = 0; col < k.outerSize(); ++col)
  {
    for (SparseMatrix::InnerIterator it(k, col); it; ++it)
    {
      if (it.row() < col &&
        it.value() > 1e-12 * std::sqrt(std::abs(diagonal[it.row()] * diagonal[col])))
      {
        ++count;
      }
    }
  }
  return count;
}
