// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeHodgeDecomposition.h"

#include "vtkDECBettiNumbers.h"
#include "vtkDECComplex.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <memory>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkDECVolumeHodgeDecomposition);

namespace volume = vtkDECVolumeUtilities;
namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;
using Triplet = vtkDECComplexPrivate::Triplet;

namespace
{
/// Relative regularisation of the (possibly singular) co-exact matrix: A + eps diag(A).
constexpr double CoexactRegularisation = 1e-10;
/// Steps of iterative refinement on the unregularised co-exact matrix.
constexpr int RefinementSteps = 3;
/// Work budget of the exact Betti numbers (as vtkDECVolumeTopology's default).
constexpr vtkIdType BettiWork = 100000000;

/// The first entry of `star` that is not positive (relative to its largest), -1 if none.
vtkIdType FirstNonPositive(const std::vector<double>& star, vtkIdType& count)
{
  double largest = 0.0;
  for (const double s : star)
  {
    largest = std::max(largest, std::abs(s));
  }
  vtkIdType first = -1;
  count = 0;
  for (std::size_t i = 0; i < star.size(); ++i)
  {
    if (!(star[i] > 1e-12 * largest) && count++ == 0)
    {
      first = static_cast<vtkIdType>(i);
    }
  }
  return first;
}

Eigen::VectorXd ToVector(const std::vector<double>& values)
{
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

/// The rows with rowIndex >= 0 and columns with columnIndex >= 0 of `m`, renumbered.
SparseMatrix Submatrix(const SparseMatrix& m, const std::vector<int>& rowIndex, int rows,
  const std::vector<int>& columnIndex, int columns)
{
  std::vector<Triplet> triplets;
  triplets.reserve(m.nonZeros());
  for (int c = 0; c < m.outerSize(); ++c)
  {
    for (SparseMatrix::InnerIterator it(m, c); it; ++it)
    {
      const int i = rowIndex.empty() ? it.row() : rowIndex[it.row()];
      const int j = columnIndex.empty() ? it.col() : columnIndex[it.col()];
      if (i >= 0 && j >= 0)
      {
        triplets.emplace_back(i, j, it.value());
      }
    }
  }
  SparseMatrix sub(rows, columns);
  sub.setFromTriplets(triplets.begin(), triplets.end());
  return sub;
}

/**
 * Solve the symmetric positive semi-definite A x = b whose right-hand side is orthogonal to
 * the kernel of A with `solver`, the factor of A + eps diag(A) (definite; made here when
 * `solver` holds none, `factored` then true), refined on A itself. `residual` gets the largest
 * |b - A x| / |b| over the columns (0 for a zero column).
 */
bool SolveSemiDefinite(const SparseMatrix& a, const Eigen::MatrixXd& b, vtkDECLinearSolver& solver,
  bool& factored, Eigen::MatrixXd& x, double& residual, std::string& error)
{
  factored = false;
  if (!solver.IsFactored())
  {
    SparseMatrix regularised = a;
    regularised.diagonal() *= 1.0 + CoexactRegularisation;
    if (!solver.Factorize(regularised, error, nullptr, 3))
    {
      return false;
    }
    factored = true;
  }
  x = solver.Solve(b);
  for (int step = 0; step < RefinementSteps; ++step)
  {
    x += solver.Solve(b - a * x);
  }
  residual = 0.0;
  const Eigen::MatrixXd r = b - a * x;
  for (Eigen::Index c = 0; c < b.cols(); ++c)
  {
    const double scale = b.col(c).norm();
    residual = std::max(residual, scale > 0.0 ? r.col(c).norm() / scale : r.col(c).norm());
  }
  return true;
}

/// Field array `name`: sqrt(x^T *1 x) of each column of `form`.
void AddNorms(vtkFieldData* fd, const char* name, const Eigen::MatrixXd& form,
  const Eigen::VectorXd& star1)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(form.cols()));
  array->SetNumberOfTuples(1);
  for (Eigen::Index c = 0; c < form.cols(); ++c)
  {
    const double squared = form.col(c).dot(star1.asDiagonal() * form.col(c));
    array->SetTypedComponent(0, static_cast<int>(c), std::sqrt(std::max(0.0, squared)));
  }
  fd->RemoveArray(name);
  fd->AddArray(array);
}
}

/// The factors kept between updates (KeepFactorizations) and what they were made for.
struct vtkDECVolumeHodgeFactors
{
  /// The exact system's factor, held from the shared vtkDECFactorizationCache.
  std::shared_ptr<const vtkDECLinearSolver> Exact;
  /// The co-exact system (regularised; not a system the shared cache knows) and its factor.
  vtkWeakPointer<vtkDECComplex> Complex;
  vtkMTimeType ComplexTime = 0;
  int DualType = -1;
  int BoundaryCondition = -1;
  SparseMatrix CoexactMatrix;
  std::unique_ptr<vtkDECLinearSolver> Coexact;
  /// b1 (Absolute) or b2 (Relative) of that grid, -1 until computed.
  vtkIdType HarmonicDimension = -1;

  bool CoexactFor(vtkDECComplex* complex, int dualType, int boundaryCondition) const
  {
    return this->Coexact && this->Coexact->IsFactored() && this->Complex == complex &&
      this->ComplexTime == complex->GetMTime() && this->DualType == dualType &&
      this->BoundaryCondition == boundaryCondition;
  }
};

vtkDECVolumeHodgeDecomposition::vtkDECVolumeHodgeDecomposition()
  : vtkDECVolumeDualAlgorithm(BARYCENTRIC, /*acceptsIncentric=*/false)
  , Factors(new vtkDECVolumeHodgeFactors)
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, "");
}

vtkDECVolumeHodgeDecomposition::~vtkDECVolumeHodgeDecomposition() = default;

void vtkDECVolumeHodgeDecomposition::SetBoundaryCondition(int value)
{
  if (value != BOUNDARY_ABSOLUTE && value != BOUNDARY_RELATIVE)
  {
    vtkWarningMacro(<< "BoundaryCondition " << value << " is not one of its codes "
                    << BOUNDARY_ABSOLUTE << " (Absolute), " << BOUNDARY_RELATIVE
                    << " (Relative); it stays " << this->BoundaryCondition);
    return;
  }
  if (this->BoundaryCondition != value)
  {
    this->BoundaryCondition = value;
    this->Modified();
  }
}

int vtkDECVolumeHodgeDecomposition::Execute(vtkDECVolumeExecution& execution)
{
  const volume::Form& form = execution.Form;
  if (form.Where != volume::Element::Edge)
  {
    vtkErrorMacro("the Hodge decomposition acts on primal 1-forms (field data with E tuples, "
                  "e.g. from DEC Volume Flat); input array '"
      << (form.Array && form.Array->GetName() ? form.Array->GetName() : "")
      << "' is on " << volume::ElementName(form.Where));
    return 0;
  }
  vtkInformation* formInfo =
    form.Array && form.Array->HasInformation() ? form.Array->GetInformation() : nullptr;
  if (formInfo && formInfo->Has(vtkDECComplex::FORM_IS_DUAL()) &&
    formInfo->Get(vtkDECComplex::FORM_IS_DUAL()) != 0)
  {
    vtkErrorMacro("input array '" << form.Array->GetName()
                                  << "' is a dual 2-form on the edges; the Hodge decomposition "
                                     "needs a primal 1-form (apply DEC Volume Hodge Star with "
                                     "Inverse first)");
    return 0;
  }
  auto& core = execution.Complex->GetPrivate();
  const Eigen::MatrixXd& omega = form.Values;
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const bool relative = this->BoundaryCondition == BOUNDARY_RELATIVE;

  // ---- positive stars *1 and *2 --------------------------------------------------------
  int dualType = this->DualType;
  {
    vtkIdType badEdges = 0, badTriangles = 0;
    const vtkIdType firstEdge = FirstNonPositive(core.VolumeStar(1, dualType), badEdges);
    const vtkIdType firstTriangle = FirstNonPositive(core.VolumeStar(2, dualType), badTriangles);
    if (badEdges + badTriangles > 0 && dualType == BARYCENTRIC)
    {
      vtkErrorMacro(<< "the barycentric Hodge star is not positive ("
                    << (badEdges > 0 ? "*1 on edge " : "*2 on triangle ")
                    << (badEdges > 0 ? firstEdge : firstTriangle) << ")");
      return 0;
    }
    if (badEdges + badTriangles > 0)
    {
      vtkWarningMacro(<< badEdges << " edges (first: " << firstEdge << ") have a non-positive "
                      << "circumcentric *1 and " << badTriangles << " triangles (first: "
                      << firstTriangle << ") a non-positive *2 (non-Delaunay grid); the "
                      << "decomposition uses the Barycentric stars, which are always positive");
      dualType = BARYCENTRIC;
    }
  }
  const Eigen::VectorXd star1 = ToVector(core.VolumeStar(1, dualType));
  const Eigen::VectorXd star2 = ToVector(core.VolumeStar(2, dualType));
  const Eigen::VectorXd star3 = ToVector(core.VolumeStar(3, dualType));
  const SparseMatrix& d0 = core.D0();
  const SparseMatrix& d1 = core.D1();
  const SparseMatrix& d2 = core.D2();
  this->UpdateProgress(0.1);

  // ---- exact part: d0 alpha -----------------------------------------------------------
  // Unknowns: every vertex of a tetrahedron but one per component (Absolute: alpha is
  // defined up to a constant per component) or the interior vertices (Relative: alpha = 0 on
  // the boundary).
  std::vector<unsigned char> inComplex(nv, 0);
  for (const auto& edge : core.Edges)
  {
    inComplex[edge[0]] = inComplex[edge[1]] = 1;
  }
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomponents = core.NumberOfComponents();
  std::vector<int> vertexIndex(nv, -1);
  int nvertexUnknowns = 0;
  {
    std::vector<unsigned char> pinned(ncomponents, 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (!inComplex[v] || (relative && core.VertexIsBoundary[v]))
      {
        continue;
      }
      if (!relative && !pinned[component[v]])
      {
        pinned[component[v]] = 1;
        continue;
      }
      vertexIndex[v] = nvertexUnknowns++;
    }
  }
  Eigen::MatrixXd alpha = Eigen::MatrixXd::Zero(nv, omega.cols());
  std::string error;
  vtkDECVolumeHodgeFactors& factors = *this->Factors;
  if (nvertexUnknowns > 0)
  {
    // K = d0^T *1 d0 on the unknowns: the Stiffness system of the formulation whose *1 this is.
    vtkDECLaplaceOptions options;
    options.Formulation = dualType == CIRCUMCENTRIC ? vtkDECLaplaceOptions::FormulationType::Cotan
                                                    : vtkDECLaplaceOptions::FormulationType::BarycentricDEC;
    options.Mass = vtkDECLaplaceOptions::MassType::Barycentric;
    bool factored = false;
    factors.Exact = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(execution.Complex, vtkDECSystemKey::Kind::Stiffness, options, 1.0,
        vertexIndex),
      factored, error);
    if (!factors.Exact)
    {
      vtkErrorMacro(<< "exact part: " << error);
      return 0;
    }
    this->NumberOfFactorizations += factored ? 1 : 0;
    alpha = vtkDECLaplaceSystem::SolveOnUnknowns(*factors.Exact,
      d0.transpose() * (star1.asDiagonal() * omega), vertexIndex, nvertexUnknowns);
  }
  if (!relative)
  {
    // Gauge: mean zero per component, weighted by the barycentric dual volumes.
    const Eigen::VectorXd star0 = ToVector(core.VolumeStar(0, BARYCENTRIC));
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(ncomponents, omega.cols());
    Eigen::VectorXd total = Eigen::VectorXd::Zero(ncomponents);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (inComplex[v])
      {
        total[component[v]] += star0[v];
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (inComplex[v])
      {
        sum.row(component[v]) += (star0[v] / total[component[v]]) * alpha.row(v);
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (inComplex[v])
      {
        alpha.row(v) -= sum.row(component[v]);
      }
    }
  }
  const Eigen::MatrixXd exact = d0 * alpha;
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.4);

  // ---- co-exact part: *1^-1 d1^T *2 beta ------------------------------------------------
  // Absolute: every edge and triangle. Relative: the relative complex, interior edges and
  // interior triangles (a boundary triangle has boundary edges only).
  std::vector<int> edgeIndex, triangleIndex;
  int nedgeUnknowns = static_cast<int>(ne), ntriangleUnknowns = static_cast<int>(nf);
  if (relative)
  {
    edgeIndex.assign(ne, -1);
    triangleIndex.assign(nf, -1);
    nedgeUnknowns = ntriangleUnknowns = 0;
    for (vtkIdType e = 0; e < ne; ++e)
    {
      edgeIndex[e] = core.EdgeIsBoundary[e] ? -1 : nedgeUnknowns++;
    }
    for (vtkIdType f = 0; f < nf; ++f)
    {
      triangleIndex[f] = core.TriangleIsBoundary[f] ? -1 : ntriangleUnknowns++;
    }
  }
  auto gather = [](const Eigen::VectorXd& values, const std::vector<int>& index, int n) {
    if (index.empty())
    {
      return values;
    }
    Eigen::VectorXd out(n);
    for (std::size_t i = 0; i < index.size(); ++i)
    {
      if (index[i] >= 0)
      {
        out[index[i]] = values[static_cast<Eigen::Index>(i)];
      }
    }
    return out;
  };
  const Eigen::VectorXd star1R = gather(star1, edgeIndex, nedgeUnknowns);
  const Eigen::VectorXd star2R = gather(star2, triangleIndex, ntriangleUnknowns);
  const SparseMatrix d1R = Submatrix(d1, triangleIndex, ntriangleUnknowns, edgeIndex, nedgeUnknowns);
  const SparseMatrix d2R = Submatrix(d2, {}, static_cast<int>(d2.rows()), triangleIndex, ntriangleUnknowns);
  if (!factors.CoexactFor(execution.Complex, dualType, this->BoundaryCondition))
  {
    // A = G^T G + H^T H with G = *1^-1/2 d1^T *2 and H = *3^1/2 d2 (*2 times the 2-form
    // Laplacian), factored below on first use.
    const SparseMatrix g = star1R.cwiseSqrt().cwiseInverse().asDiagonal() *
      SparseMatrix(d1R.transpose()) * star2R.asDiagonal();
    const SparseMatrix h = star3.cwiseSqrt().asDiagonal() * d2R;
    factors.CoexactMatrix =
      SparseMatrix(SparseMatrix(g.transpose()) * g) + SparseMatrix(SparseMatrix(h.transpose()) * h);
    factors.Coexact.reset(new vtkDECLinearSolver);
    factors.Complex = execution.Complex;
    factors.ComplexTime = execution.Complex->GetMTime();
    factors.DualType = dualType;
    factors.BoundaryCondition = this->BoundaryCondition;
    factors.HarmonicDimension = -1;
  }
  const SparseMatrix& coexactMatrix = factors.CoexactMatrix;
  Eigen::MatrixXd omegaR(nedgeUnknowns, omega.cols());
  for (Eigen::Index c = 0; c < omega.cols(); ++c)
  {
    omegaR.col(c) = gather(omega.col(c), edgeIndex, nedgeUnknowns);
  }
  const Eigen::MatrixXd rhs = star2R.asDiagonal() * (d1R * omegaR);
  Eigen::MatrixXd betaR = Eigen::MatrixXd::Zero(ntriangleUnknowns, omega.cols());
  double residual = 0.0;
  bool coexactFactored = false;
  if (ntriangleUnknowns > 0 &&
    !SolveSemiDefinite(coexactMatrix, rhs, *factors.Coexact, coexactFactored, betaR, residual, error))
  {
    vtkErrorMacro(<< "co-exact part: " << error);
    return 0;
  }
  this->NumberOfFactorizations += coexactFactored ? 1 : 0;
  const Eigen::MatrixXd coexactR =
    star1R.cwiseInverse().asDiagonal() * (SparseMatrix(d1R.transpose()) * (star2R.asDiagonal() * betaR));
  Eigen::MatrixXd coexact = omega; // Relative: omega itself on the boundary edges
  Eigen::MatrixXd beta = Eigen::MatrixXd::Zero(nf, omega.cols());
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const int r = edgeIndex.empty() ? static_cast<int>(e) : edgeIndex[e];
    if (r >= 0)
    {
      coexact.row(e) = coexactR.row(r);
    }
  }
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const int r = triangleIndex.empty() ? static_cast<int>(f) : triangleIndex[f];
    if (r >= 0)
    {
      beta.row(f) = betaR.row(r);
    }
  }
  const Eigen::MatrixXd harmonic = omega - exact - coexact;
  if (!(alpha.allFinite() && beta.allFinite() && harmonic.allFinite()))
  {
    vtkErrorMacro("the decomposition is not finite (is the input 1-form finite?)");
    return 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.8);

  // ---- harmonic dimension -----------------------------------------------------------------
  // A property of the grid: computed once for the factors' grid and condition.
  if (factors.HarmonicDimension < 0)
  {
    const vtkDECBettiNumbers betti = vtkDECBettiNumbers::ComputeVolume(core, BettiWork);
    factors.HarmonicDimension = relative ? betti.B2 : betti.B1;
  }
  const vtkIdType harmonicDimension = factors.HarmonicDimension;
  if (harmonicDimension < 0)
  {
    vtkWarningMacro(<< "the Betti number b" << (relative ? 2 : 1) << " needs more than "
                    << BettiWork << " operations; HarmonicDimension is reported as -1");
  }

  // ---- output ---------------------------------------------------------------------------
  vtkUnstructuredGrid* output = execution.Output;
  volume::StoreForm(output, volume::Element::Edge, exact, "Exact", 1, false);
  volume::StoreForm(output, volume::Element::Edge, coexact, "Coexact", 1, false);
  volume::StoreForm(output, volume::Element::Edge, harmonic, "Harmonic", 1, false);
  volume::StoreForm(output, volume::Element::Vertex, alpha, "ExactPotential", 0, false);
  volume::StoreForm(output, volume::Element::Triangle, beta, "CoexactPotential", 2, false);
  const std::pair<const char*, const Eigen::MatrixXd*> parts[] = { { "ExactVectors", &exact },
    { "CoexactVectors", &coexact }, { "HarmonicVectors", &harmonic } };
  for (const auto& part : parts)
  {
    const Eigen::MatrixXd onCells = volume::WhitneySharpOnTetrahedra(core, part.second->col(0));
    volume::StoreVectors(output, true, onCells, part.first);
    volume::StoreVectors(output, false, volume::AverageOnVertices(core, onCells), part.first);
  }
  vtkFieldData* fd = output->GetFieldData();
  AddNorms(fd, "ExactNorm", exact, star1);
  AddNorms(fd, "CoexactNorm", coexact, star1);
  AddNorms(fd, "HarmonicNorm", harmonic, star1);
  utils::SetFieldValue<vtkIntArray>(fd, "HarmonicDimension", static_cast<int>(harmonicDimension));
  utils::SetFieldValue<vtkDoubleArray>(fd, "CoexactResidual", residual);
  utils::SetFieldValue<vtkStringArray>(
    fd, "HodgeStarDualType", vtkDECOptions::GetGeometryName(dualType));
  utils::SetFieldValue<vtkStringArray>(fd, "DECSolver", vtkDECLinearSolver::BackendName());
  if (!this->KeepFactorizations)
  {
    this->Factors.reset(new vtkDECVolumeHodgeFactors);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeHodgeDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoundaryCondition: "
     << (this->BoundaryCondition == BOUNDARY_RELATIVE ? "Relative" : "Absolute") << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
