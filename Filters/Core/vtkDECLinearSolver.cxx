// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECLinearSolver.h"

#include "vtkDECParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
  std::string& error, const std::function<bool(double)>& progress, int dimension)
{
  this->Ready = false;
  this->Chosen = Method::Direct;
  this->Matrix.resize(0, 0);
  this->InverseDiagonal.resize(0);
  this->Size = matrix.rows();
  this->PredictedIterations = 0;
  // A fresh backend: CHOLMOD keeps symbolic state between compute() calls.
  this->Impl.reset(new Backend);
  error.clear();
  (void)dimension; // Eigen's LDL^T orders by AMD in any dimension
#ifdef VTKDEC_HAS_CHOLMOD
  {
    // One ordering, AMD. CHOLMOD's default also tries METIS on these meshes and keeps the
    // better: that costs more than it gains. Measured, a whole vtkDECHeatSolve step (direct)
    // on the icosphere (2 cores, OpenBLAS), 327k / 1.31M triangles: default
    // 2.4 / 9.3 s, AMD 1.0 / 5.9 s, METIS 1.7 / 7.5 s, nested dissection 1.6 / 8.0 s.
    // On a volume it is the other way round: AMD fills twice as much as a nested dissection.
    // Measured on the interior block of the P1 stiffness of a jittered 55^3 box (998,250
    // tetrahedra, 157,464 unknowns; scikit-sparse, the same CHOLMOD): AMD 9.75 s (153.6M
    // entries in L), METIS 6.37 s, nested dissection 6.01 s (83.9M), CHOLMOD's default
    // (AMD, then METIS when the fill is high) 6.08 s. The default is kept there: it needs no
    // partitioning library to be right.
    cholmod_common& common = this->Impl->Solver.cholmod();
    if (dimension == 3)
    {
      common.nmethods = 0;
    }
    else
    {
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_AMD;
    }
    common.postorder = 1;
  }
#endif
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
  this->Ready = true;
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

bool vtkDECLinearSolver::PrepareIterative(
  const vtkDECComplexPrivate::SparseMatrix& matrix, std::string& error)
{
  this->Ready = false;
  this->Chosen = Method::Iterative;
  this->Impl.reset(new Backend);
  error.clear();
  const Eigen::VectorXd diagonal = matrix.diagonal();
  Eigen::Index worst = 0;
  if (diagonal.size() > 0 && !(diagonal.minCoeff(&worst) > 0.0))
  {
    error = "the system matrix is not positive definite: " + DiagnoseNotPositiveDefinite(matrix);
    return false;
  }
  this->Matrix = matrix;
  this->InverseDiagonal = diagonal.cwiseInverse();
  this->Size = matrix.rows();
  this->PredictedIterations = PredictIterations(matrix);
  this->Ready = true;
  return true;
}

const char* vtkDECLinearSolver::MethodName() const
{
  return this->Chosen == Method::Iterative ? "conjugate gradients (Jacobi)" : BackendName();
}

Eigen::MatrixXd vtkDECLinearSolver::Solve(const Eigen::MatrixXd& rhs) const
{
  if (this->Chosen != Method::Iterative)
  {
    this->LastIterations = 0;
    return this->Impl->Solver.solve(rhs);
  }
  return this->Solve(rhs, Eigen::MatrixXd::Zero(rhs.rows(), rhs.cols()));
}

Eigen::MatrixXd vtkDECLinearSolver::Solve(
  const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& guess) const
{
  if (this->Chosen != Method::Iterative)
  {
    this->LastIterations = 0;
    return this->Impl->Solver.solve(rhs);
  }
  Eigen::MatrixXd x(rhs.rows(), rhs.cols());
  int iterations = 0;
  for (Eigen::Index c = 0; c < rhs.cols(); ++c)
  {
    x.col(c) = this->SolveIterative(rhs.col(c), guess.col(c));
    iterations += this->LastIterations;
  }
  this->LastIterations = iterations;
  return x;
}

namespace
{
/// y = A x for a symmetric matrix in column storage (column c read as row c), in parallel
/// over the rows: each y_c is summed in a fixed order, so the result is thread-count free.
void MultiplySymmetric(
  const vtkDECComplexPrivate::SparseMatrix& a, const Eigen::VectorXd& x, Eigen::VectorXd& y)
{
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  const double* in = x.data();
  double* out = y.data();
  vtkDECParallel::For(0, a.outerSize(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      double sum = 0.0;
      for (int k = outer[c]; k < outer[c + 1]; ++k)
      {
        sum += value[k] * in[inner[k]];
      }
      out[c] = sum;
    }
  });
}
}

Eigen::VectorXd vtkDECLinearSolver::SolveIterative(
  const Eigen::VectorXd& b, const Eigen::VectorXd& x0) const
{
  const Eigen::Index n = b.size();
  this->LastIterations = 0;
  const double target = IterativeTolerance * b.norm();
  if (!(target > 0.0))
  {
    return Eigen::VectorXd::Zero(n);
  }
  // The bound is a worst case; a stall beyond it (rounding) hands over to the direct method.
  const int limit = 2 * std::max(this->PredictedIterations, 50);
  Eigen::VectorXd x = x0, r(n), z(n), p(n), q(n);
  MultiplySymmetric(this->Matrix, x, q);
  r = b - q;
  z = this->InverseDiagonal.cwiseProduct(r);
  p = z;
  double rz = r.dot(z);
  int iteration = 0;
  for (; iteration < limit; ++iteration)
  {
    if (r.norm() <= target)
    {
      // The recurrence drifts from the true residual: stop on the true one only.
      MultiplySymmetric(this->Matrix, x, q);
      r = b - q;
      if (r.norm() <= target)
      {
        this->LastIterations = iteration;
        return x;
      }
      z = this->InverseDiagonal.cwiseProduct(r);
      p = z;
      rz = r.dot(z);
    }
    MultiplySymmetric(this->Matrix, p, q);
    const double curvature = p.dot(q);
    if (!(curvature > 0.0) || !std::isfinite(curvature))
    {
      break; // not positive definite along p, or overflow: the direct method decides
    }
    const double alpha = rz / curvature;
    x += alpha * p;
    r -= alpha * q;
    z = this->InverseDiagonal.cwiseProduct(r);
    const double next = r.dot(z);
    p = z + (next / rz) * p;
    rz = next;
  }
  std::lock_guard<std::mutex> lock(this->FallbackMutex);
  if (!this->Fallback)
  {
    auto direct = std::unique_ptr<vtkDECLinearSolver>(new vtkDECLinearSolver);
    std::string error;
    if (!direct->Factorize(this->Matrix, error))
    {
      this->LastIterations = iteration;
      return Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
    }
    this->Fallback = std::move(direct);
  }
  this->LastIterations = iteration;
  return this->Fallback->Solve(b);
}

vtkDECLinearSolver::Method vtkDECLinearSolver::ChooseMethod(
  const vtkDECComplexPrivate::SparseMatrix& matrix, long long solves, int& iterations)
{
  iterations = PredictIterations(matrix);
  return iterations > 0 && IterativeIsCheaper(matrix.rows(), iterations, solves)
    ? Method::Iterative
    : Method::Direct;
}

int vtkDECLinearSolver::PredictIterations(const vtkDECComplexPrivate::SparseMatrix& matrix)
{
  const Eigen::Index n = matrix.outerSize();
  if (n == 0)
  {
    return 0;
  }
  // D^-1 A (D its diagonal) has the eigenvalues of the Jacobi-scaled D^-1/2 A D^-1/2, and
  // Gershgorin's discs of its rows are centred at 1 with radius r_i = sum_(j != i)
  // |a_ij| / a_ii: when every r_i < 1, kappa <= max(1 + r_i) / min(1 - r_i).
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < n; ++c)
  {
    double diagonal = 0.0, radius = 0.0;
    for (int k = outer[c]; k < outer[c + 1]; ++k)
    {
      if (inner[k] == c)
      {
        diagonal += value[k];
      }
      else
      {
        radius += std::abs(value[k]);
      }
    }
    if (!(diagonal > 0.0))
    {
      return 0;
    }
    largest = std::max(largest, 1.0 + radius / diagonal);
    smallest = std::min(smallest, 1.0 - radius / diagonal);
  }
  if (!(smallest > 0.0))
  {
    return 0;
  }
  const double kappa = largest / smallest;
  // The classic bound on the error in the A norm: 2 ((sqrt k - 1) / (sqrt k + 1))^m.
  const double predicted = 0.5 * std::sqrt(kappa) * std::log(2.0 / IterativeTolerance);
  return static_cast<int>(std::min(std::ceil(predicted), 1e9));
}

bool vtkDECLinearSolver::IterativeIsCheaper(long long n, int iterationsPerSolve, long long solves)
{
  // Costs in units of one iteration (a product with A and five vector operations). A
  // factorization of a surface Laplacian (nested-dissection fill: O(n^1.5) work against an
  // iteration's O(n)) costs ~FactorCost sqrt(n) iterations, a direct solve ~SolveCost.
  // Measured with vtkDECHeatSolve on the icosphere (2 cores, OpenBLAS): at 164k vertices
  // a factorization took as long as 750 iterations (1.85 sqrt(n)) and a solve 27; at 655k
  // 680 iterations (0.84 sqrt(n)). Near the threshold the two differ little either way.
  constexpr double FactorCost = 1.2;
  constexpr double SolveCost = 25.0;
  const double direct = FactorCost * std::sqrt(static_cast<double>(n)) +
    SolveCost * static_cast<double>(solves);
  const double iterative = static_cast<double>(iterationsPerSolve) * static_cast<double>(solves);
  return iterationsPerSolve > 0 && iterative < direct;
}
