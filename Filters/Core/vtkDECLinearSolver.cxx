// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLinearSolver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#ifdef VTKDEC_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

struct vtkDECLinearSolver::Backend
{
#ifdef VTKDEC_HAS_CHOLMOD
  Eigen::CholmodSupernodalLLT<vtkDECComplexPrivate::SparseMatrix, Eigen::Lower> Solver;
#else
  Eigen::SimplicialLDLT<vtkDECComplexPrivate::SparseMatrix, Eigen::Lower> Solver;
#endif
};

vtkDECLinearSolver::vtkDECLinearSolver()
  : Impl(new Backend)
{
}

vtkDECLinearSolver::~vtkDECLinearSolver() = default;

const char* vtkDECLinearSolver::BackendName()
{
#ifdef VTKDEC_HAS_CHOLMOD
  return "CHOLMOD";
#else
  return "Eigen SimplicialLDLT";
#endif
}

namespace
{
/// Why a symmetric matrix the factorization refused is not positive definite,
/// from what can be seen cheaply: its diagonal and its rows.
std::string DiagnoseNotPositiveDefinite(const vtkDECComplexPrivate::SparseMatrix& matrix)
{
  const Eigen::VectorXd diagonal = matrix.diagonal();
  Eigen::Index worst = 0;
  if (diagonal.size() > 0 && diagonal.minCoeff(&worst) <= 0.0)
  {
    std::ostringstream msg;
    msg << "its diagonal entry " << worst << " is " << diagonal[worst]
        << " (a non-positive mass, or a vertex whose cotan weights sum to <= 0)";
    return msg.str();
  }
  // Row sums of a (shift K + M) matrix are the masses: when they are lost in
  // the rounding of the diagonal, the matrix is singular to working precision.
  Eigen::VectorXd rowSums = Eigen::VectorXd::Zero(matrix.rows());
  for (int c = 0; c < matrix.outerSize(); ++c)
  {
    for (vtkDECComplexPrivate::SparseMatrix::InnerIterator it(matrix, c); it; ++it)
    {
      rowSums[it.row()] += it.value();
    }
  }
  double ratio = 0.0;
  for (Eigen::Index i = 0; i < diagonal.size(); ++i)
  {
    ratio = std::max(ratio, diagonal[i] / std::max(std::abs(rowSums[i]), 1e-300));
  }
  std::ostringstream msg;
  if (ratio > 1e13)
  {
    msg << "it is singular to working precision: a row sum is " << ratio
        << " times smaller than its diagonal (the mass is lost in the rounding of a huge time "
           "step times the stiffness)";
  }
  else
  {
    msg << "it is indefinite (negative cotan weights on obtuse triangles can do this; "
           "IntrinsicDelaunay removes them)";
  }
  return msg.str();
}
}

bool vtkDECLinearSolver::Factorize(const vtkDECComplexPrivate::SparseMatrix& matrix,
  std::string& error, const std::function<bool(double)>& progress)
{
  this->Factored = false;
  // A fresh backend: CHOLMOD keeps symbolic state between compute() calls.
  this->Impl.reset(new Backend);
  error.clear();
  this->Impl->Solver.analyzePattern(matrix);
  if (progress && !progress(0.4))
  {
    return false; // aborted: no error
  }
  this->Impl->Solver.factorize(matrix);
  if (this->Impl->Solver.info() != Eigen::Success)
  {
    error = std::string(BackendName()) +
      " could not factor the system matrix, which is not positive definite: " +
      DiagnoseNotPositiveDefinite(matrix);
    return false;
  }
#ifndef VTKDEC_HAS_CHOLMOD
  // LDL^T succeeds on indefinite matrices; positive definiteness is the contract.
  if ((this->Impl->Solver.vectorD().array() <= 0.0).any())
  {
    error = std::string(BackendName()) +
      ": the system matrix is not positive definite: " + DiagnoseNotPositiveDefinite(matrix);
    return false;
  }
#endif
  this->Factored = true;
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

Eigen::MatrixXd vtkDECLinearSolver::Solve(const Eigen::MatrixXd& rhs) const
{
  return this->Impl->Solver.solve(rhs);
}
