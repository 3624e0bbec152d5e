// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLinearSolver.h"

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

bool vtkDECLinearSolver::Factorize(
  const vtkDECComplexPrivate::SparseMatrix& matrix, std::string& error)
{
  this->Factored = false;
  // A fresh backend: CHOLMOD keeps symbolic state between compute() calls.
  this->Impl.reset(new Backend);
  this->Impl->Solver.compute(matrix);
  if (this->Impl->Solver.info() != Eigen::Success)
  {
    error = std::string(BackendName()) +
      " could not factor the system matrix: it is not positive definite (a mass with "
      "non-positive entries, e.g. signed circumcentric areas on obtuse triangles?)";
    return false;
  }
#ifndef VTKDEC_HAS_CHOLMOD
  // LDL^T succeeds on indefinite matrices; positive definiteness is the contract.
  if ((this->Impl->Solver.vectorD().array() <= 0.0).any())
  {
    error = std::string(BackendName()) +
      ": the system matrix is not positive definite (a mass with non-positive entries?)";
    return false;
  }
#endif
  this->Factored = true;
  return true;
}

Eigen::MatrixXd vtkDECLinearSolver::Solve(const Eigen::MatrixXd& rhs) const
{
  return this->Impl->Solver.solve(rhs);
}
