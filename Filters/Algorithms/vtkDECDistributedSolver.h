// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECDistributedSolver
 * @brief   the global 0-form systems of a mesh split over ranks, solved with PETSc
 *
 * Private to DEC::Filters. The heat and Poisson filters of a distributed run
 * (docs/parallel.md) solve systems of the form
 *
 *     (shift K + diag(m)) x = b   on the free vertices, x = h on the held ones,
 *
 * where K (the stiffness d0^T *1 d0) and m (a multiple of the lumped mass)
 * are the piece's own: with one ghost layer their rows of owned vertices equal
 * the whole mesh's. Every rank contributes the rows of the vertices it owns
 * (vtkDECPartition's rule), numbered rank after rank, so the PETSc matrix is
 * the serial one; held columns move to the right-hand side, which keeps the
 * matrix symmetric positive definite for conjugate gradients. Ghost vertices
 * get their owners' values by PETSc's neighbour-only ghost update.
 *
 * Begin() is collective over every rank of the run, empty ones included: it
 * splits off the ranks that hold triangles (the only ones that enter the
 * filters' Execute) and numbers the connected components across ranks. Every
 * other method is collective over the ranks with triangles only.
 *
 * The PETSc implementation lives in its own library, DECFiltersPETSc, opened
 * on demand (Available(), Create()): built without PETSc, or when that library
 * does not load, Available() is false and the filters gather their solves to
 * one rank instead, with a warning.
 *
 * The solvers (CG with a preconditioner per system, chosen by measurement in
 * bench/README.md) stop at a relative residual ||b - A x|| / ||b|| of
 * 1e-12 (Report::Tolerance, SetTolerance; the geodesic distance asks for
 * 1e-14): the solution's relative error is at most that times the condition
 * number, which keeps heat, Poisson and the distance within 1e-9 of the serial
 * direct solves on the tested meshes. What ran, the iterations and the residual reach
 * the filters' field data. PETSc options with the prefix `dec_` (e.g.
 * PETSC_OPTIONS="-dec_pc_type hypre") override the choice.
 */
#ifndef vtkDECDistributedSolver_h
#define vtkDECDistributedSolver_h

#include "vtkDECComplexPrivate.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

class vtkDECPartition;
class vtkPolyData;

class vtkDECDistributedSolver
{
public:
  using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

  /// The elements a system's unknowns live on.
  enum class Element
  {
    Vertex,  ///< 0-forms (numbered by Begin)
    Triangle ///< 2-forms (numbered by NumberTriangles)
  };

  /// The preconditioner of conjugate gradients.
  enum class Preconditioner
  {
    Jacobi, ///< diagonal: a heat step whose mass dominates
    AMG     ///< algebraic multigrid (hypre BoomerAMG): Poisson-like systems
  };

  /// What the last Solve() did, for the field data.
  struct Report
  {
    std::string Method;          ///< e.g. "PETSc CG + BoomerAMG (4 ranks)"
    long long Iterations = 0;    ///< summed over every solve of this object
    double Residual = 0.0;       ///< largest relative residual of those solves
    double Tolerance = 1e-12;    ///< the relative residual asked for
  };

  /**
   * True when the PETSc backend (the library DECFiltersPETSc, beside DECFilters) is
   * built and loads. It is opened at the first call, not when DECFilters loads: a
   * process that never solves on pieces never loads PETSc and its libraries.
   */
  static bool Available();
  /// A solver of the backend, or null when it is not Available().
  static std::unique_ptr<vtkDECDistributedSolver> Create();

  virtual ~vtkDECDistributedSolver() = default;

  /**
   * Collective over every rank of `partition` (which is distributed). `core` is
   * the complex of this rank's prepared piece, null on a rank with no
   * triangles. False with `error` on every rank when a rank fails.
   */
  virtual bool Begin(
    vtkDECPartition& partition, vtkDECComplexPrivate* core, std::string& error) = 0;

  /// The whole mesh's number of vertices (or triangles, once numbered): the rows.
  virtual long long GlobalCount(Element element) const = 0;
  /// The PETSc row of piece element `i` (a vertex, or a triangle once numbered).
  virtual long long GlobalRow(Element element, vtkIdType i) const = 0;
  /// The global component of each piece vertex (-1: isolated), and their number.
  const std::vector<vtkIdType>& Components() const { return this->Component; }
  vtkIdType NumberOfComponents() const { return this->ComponentCount; }
  /// The number of ranks that solve (those with triangles).
  virtual int NumberOfRanks() const = 0;
  /// True on the first of them: the one that says a solve's warnings.
  virtual bool IsFirstRank() const = 0;

  ///@{
  /// Collective reductions over the solving ranks.
  virtual double Sum(double value) const = 0;
  virtual double Max(double value) const = 0;
  virtual long long Sum(long long value) const = 0;
  virtual bool AllAgree(bool ok) const = 0;
  /// Element-wise sums of a vector of per-component values (every rank passes the same size).
  virtual void SumInPlace(std::vector<double>& values) const = 0;
  /// Element-wise maxima and minima.
  virtual void MaxInPlace(std::vector<double>& values) const = 0;
  virtual void MinInPlace(std::vector<long long>& values) const = 0;
  ///@}

  /**
   * Collective: the edges of the whole mesh with a negative weight in the stiffness `k`
   * (the rule of vtkDECLaplaceSystem::CountNegativeWeights), each counted by the owner of
   * its endpoint of smaller global id; `edges` gets the whole mesh's number of edges.
   */
  long long CountNegativeWeights(const SparseMatrix& k, const vtkDECPartition& partition,
    const vtkDECComplexPrivate& core, long long& edges) const;

  /**
   * Collective: sum over the owned vertices v with component c of weight[v] x(v, :),
   * one row per global component (NumberOfComponents() x x.cols()).
   */
  virtual Eigen::MatrixXd ComponentSums(
    const Eigen::MatrixXd& x, const Eigen::VectorXd& weight) const = 0;

  /**
   * Collective over the solving ranks: number the triangles for Element::Triangle
   * systems (owned ones rank after rank; ghost copies ask their owners, by the
   * sorted global ids of their corners). Once per object.
   */
  virtual bool NumberTriangles(
    const vtkDECPartition& partition, vtkDECComplexPrivate& core, std::string& error) = 0;

  /**
   * Collective: A = shift K + diag(mass) on the elements not `held` (`mass` may be
   * empty: no diagonal); K (symmetric) and the vectors are indexed by the piece's
   * elements. Rows are the owned elements'; held ones get identity rows. False
   * with `error` on every rank.
   */
  virtual bool SetOperator(Element element, const SparseMatrix& k, double shift,
    const Eigen::VectorXd& mass, const std::vector<unsigned char>& held,
    Preconditioner preconditioner, std::string& error) = 0;
  /// A system on the vertices.
  bool SetOperator(const SparseMatrix& k, double shift, const Eigen::VectorXd& mass,
    const std::vector<unsigned char>& held, Preconditioner preconditioner, std::string& error)
  {
    return this->SetOperator(Element::Vertex, k, shift, mass, held, preconditioner, error);
  }

  /**
   * Collective: x with A x = rhs on the free vertices and x = heldValues on the held
   * ones (heldValues may be empty: 0), one column at a time. `rhs` and
   * `heldValues` are read on the owned rows; `x` (piece rows) is the initial
   * guess on input and on output the solution on every piece vertex, ghosts
   * included. False with `error` on every rank when a solve does not converge.
   */
  virtual bool Solve(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& heldValues,
    Eigen::MatrixXd& x, std::string& error) = 0;

  /// Collective: the ghost rows of `x` (piece elements) get their owners' values.
  virtual void UpdateGhosts(Eigen::MatrixXd& x, Element element = Element::Vertex) const = 0;

  /// The relative residual the next SetOperator() asks for (default 1e-12).
  void SetTolerance(double tolerance) { this->Last.Tolerance = tolerance; }
  const Report& GetReport() const { return this->Last; }
  /// The report as field data: DECSolver, DECSolverIterations, DECSolverResidual,
  /// DECSolverTolerance.
  void WriteReport(vtkPolyData* output) const;

protected:
  vtkDECDistributedSolver() = default;
  std::vector<vtkIdType> Component;
  vtkIdType ComponentCount = 0;
  Report Last;

  vtkDECDistributedSolver(const vtkDECDistributedSolver&) = delete;
  void operator=(const vtkDECDistributedSolver&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECDistributedSolver.h
