// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHodgeDecomposition.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECParitySets.h"
#include "vtkDECLinearSolver.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECHodgeDecomposition);

vtkDECSetClampedPropertyMacro(vtkDECHodgeDecomposition, DualType, int, BARYCENTRIC, INCENTRIC);

namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;
using Triplet = vtkDECComplexPrivate::Triplet;

/// The two factors held between executions (shared through vtkDECFactorizationCache).
struct vtkDECHodgeDecomposition::vtkInternals
{
  std::shared_ptr<const vtkDECLinearSolver> Exact;   // d0^T *1 d0 on the unpinned vertices
  std::shared_ptr<const vtkDECLinearSolver> Coexact; // d1 *1^-1 d1^T on the unpinned triangles
};

vtkDECHodgeDecomposition::vtkDECHodgeDecomposition()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, "");
}

vtkDECHodgeDecomposition::~vtkDECHodgeDecomposition() = default;

namespace
{
/// vtkDECLaplaceSystem::SolveOnUnknowns with a held factor; 0 when there is no unknown.
Eigen::MatrixXd SolveWith(const std::shared_ptr<const vtkDECLinearSolver>& factor,
  const Eigen::MatrixXd& rhs, const std::vector<int>& index, int n)
{
  return n > 0 ? vtkDECLaplaceSystem::SolveOnUnknowns(*factor, rhs, index, n)
               : Eigen::MatrixXd::Zero(rhs.rows(), rhs.cols());
}

/// Sign of edge e in the boundary of triangle t (+1 where it runs i -> j).
double EdgeSign(const vtkDECComplexPrivate& core, vtkIdType t, vtkIdType e)
{
  const auto& te = core.TriangleEdges[t];
  const int k = te[0] == e ? 0 : (te[1] == e ? 1 : 2);
  return core.TriangleEdgeSigns[t][k];
}

void AddNorms(vtkFieldData* fd, const char* name, const Eigen::MatrixXd& form, const Eigen::VectorXd& star)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(form.cols()));
  array->SetNumberOfTuples(1);
  for (Eigen::Index c = 0; c < form.cols(); ++c)
  {
    const double squared = form.col(c).dot(star.cwiseProduct(form.col(c)));
    array->SetTypedComponent(0, static_cast<int>(c), std::sqrt(std::max(0.0, squared)));
  }
  fd->RemoveArray(name);
  fd->AddArray(array);
}
}

int vtkDECHodgeDecomposition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  utils::Execution execution;
  const utils::Start start = utils::BeginExecution(
    this, inputVector, outputVector, /*needMetric=*/true, /*readForm=*/true, execution);
  if (start != utils::Start::Proceed)
  {
    return start == utils::Start::Finished ? 1 : 0;
  }
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!utils::RequireElement(this, form, utils::Element::Edge,
        "the Hodge decomposition acts on primal 1-forms (field data with E tuples)"))
  {
    return 0;
  }
  vtkInformation* formInfo = form.Array->HasInformation() ? form.Array->GetInformation() : nullptr;
  if (formInfo && formInfo->Has(vtkDECComplex::FORM_IS_DUAL()) &&
    formInfo->Get(vtkDECComplex::FORM_IS_DUAL()) != 0)
  {
    vtkErrorMacro("input array '" << form.Array->GetName()
                                  << "' is a dual 1-form; the Hodge decomposition needs a primal "
                                     "1-form (apply DEC Hodge Star with Inverse first)");
    return 0;
  }
  auto& core = complex->GetPrivate();
  const auto& defects = core.MeshDefects();
  if (defects.OrientationConflicts > 0 || defects.NonOrientableComponents > 0 ||
    core.NumberOfNonManifoldEdges > 0)
  {
    vtkErrorMacro("the Hodge decomposition needs a consistently oriented manifold mesh ("
      << defects.OrientationConflicts << " orientation conflicts, "
      << defects.NonOrientableComponents << " non-orientable components, "
      << core.NumberOfNonManifoldEdges << " non-manifold edges); "
      << (defects.NonOrientableComponents > 0
             ? "a non-orientable surface (a Moebius strip) cannot be oriented, not even by DEC "
               "Prepare Mesh"
             : "DEC Prepare Mesh cuts non-manifold edges open (SplitNonManifold) and orients the "
               "mesh (OrientConsistently), both on by default"));
    return 0;
  }
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const Eigen::MatrixXd& omega = form.Values;
  const Eigen::Index ncomp = omega.cols();

  // ---- a positive *1 ----------------------------------------------------
  int dualType = this->DualType;
  Eigen::VectorXd star1 = core.Star1(dualType);
  {
    const double largest = star1.cwiseAbs().maxCoeff();
    vtkIdType bad = 0, first = -1;
    for (vtkIdType e = 0; e < ne; ++e)
    {
      if (!(star1[e] > 1e-12 * largest))
      {
        if (bad++ == 0)
        {
          first = e;
        }
      }
    }
    if (bad > 0)
    {
      if (dualType == vtkDECComplex::Barycentric)
      {
        vtkErrorMacro("the barycentric Hodge star *1 is not positive on edge " << first);
        return 0;
      }
      vtkWarningMacro(<< bad << " edges (first: " << first << ") have a non-positive "
                      << vtkDECComplex::GetDualTypeName(dualType)
                      << " Hodge star *1 (non-Delaunay edges); the decomposition uses the "
                         "Barycentric *1, which is always positive");
      dualType = vtkDECComplex::Barycentric;
      star1 = core.Star1(dualType);
    }
  }
  const Eigen::VectorXd inverseStar1 = star1.cwiseInverse();
  this->UpdateProgress(0.1);

  // ---- components, pins -------------------------------------------------
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomponents = core.NumberOfComponents();
  std::vector<unsigned char> componentHasBoundary(ncomponents, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (core.EdgeDegree(e) == 1)
    {
      componentHasBoundary[component[core.Edges[e][0]]] = 1;
    }
  }
  vtkIdType nclosed = 0;
  for (vtkIdType c = 0; c < ncomponents; ++c)
  {
    nclosed += !componentHasBoundary[c];
  }
  // Exact system: all referenced vertices but the first of each component.
  std::vector<int> vertexIndex(nv, -1);
  int nvertexUnknowns = 0;
  {
    std::vector<unsigned char> pinned(ncomponents, 0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (!core.VertexIsReferenced[v])
      {
        continue;
      }
      if (!pinned[component[v]])
      {
        pinned[component[v]] = 1;
        continue;
      }
      vertexIndex[v] = nvertexUnknowns++;
    }
  }
  // Co-exact system: all triangles but the first of each closed component.
  std::vector<int> triangleIndex(nf, -1);
  int ntriangleUnknowns = 0;
  {
    std::vector<unsigned char> pinned(ncomponents, 0);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const vtkIdType c = component[core.Triangles[t][0]];
      if (!componentHasBoundary[c] && !pinned[c])
      {
        pinned[c] = 1;
        continue;
      }
      triangleIndex[t] = ntriangleUnknowns++;
    }
  }

  // ---- factorizations (cached) --------------------------------------------
  const SparseMatrix& d0 = core.D0();
  const SparseMatrix& d1 = core.D1();
  vtkInternals& cache = *this->Internals;
  std::string error;
  vtkDECLaplaceOptions options; // the matrices' options: the (positive) *1 of dualType
  options.Formulation = dualType == vtkDECComplex::Circumcentric
    ? vtkDECLaplaceOptions::FormulationType::Cotan
    : vtkDECLaplaceOptions::FormulationType::BarycentricDEC;
  bool factored = false;
  // Acquired while the last factors are still held: an unchanged system is not refactored.
  if (nvertexUnknowns > 0)
  {
    cache.Exact = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(complex, vtkDECSystemKey::Kind::Stiffness, options, 1.0, vertexIndex),
      factored, error);
    if (!cache.Exact)
    {
      vtkErrorMacro("exact part: " << error);
      return 0;
    }
    this->NumberOfFactorizations += factored ? 1 : 0;
  }
  this->UpdateProgress(0.3);
  if (ntriangleUnknowns > 0)
  {
    cache.Coexact = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(
        complex, vtkDECSystemKey::Kind::CoexactHodge, options, 1.0, triangleIndex),
      factored, error);
    if (!cache.Coexact)
    {
      vtkErrorMacro("co-exact part: " << error);
      return 0;
    }
    this->NumberOfFactorizations += factored ? 1 : 0;
  }
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.6);

  // ---- exact part ---------------------------------------------------------
  const Eigen::MatrixXd starOmega = star1.asDiagonal() * omega;
  Eigen::MatrixXd alpha =
    SolveWith(cache.Exact, d0.transpose() * starOmega, vertexIndex, nvertexUnknowns);
  {
    // Gauge: barycentric-area-weighted mean zero per component.
    const std::vector<double>& area = core.VertexDualAreas(vtkDECComplex::Barycentric);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(ncomponents, ncomp);
    Eigen::VectorXd total = Eigen::VectorXd::Zero(ncomponents);
    // Weights area / total <= 1: area * alpha itself scales as length^4 and can overflow.
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsReferenced[v])
      {
        total[component[v]] += area[v];
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsReferenced[v])
      {
        sum.row(component[v]) += (area[v] / total[component[v]]) * alpha.row(v);
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsReferenced[v])
      {
        alpha.row(v) -= sum.row(component[v]);
      }
    }
  }
  const Eigen::MatrixXd exact = d0 * alpha;

  // ---- co-exact part --------------------------------------------------------
  Eigen::MatrixXd gamma = SolveWith(cache.Coexact, d1 * omega, triangleIndex, ntriangleUnknowns);
  const std::vector<double>& triangleArea = core.TriangleAreas();
  {
    // Gauge: sum_t gamma_t area_t = 0 per closed component.
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(ncomponents, ncomp);
    Eigen::VectorXd total = Eigen::VectorXd::Zero(ncomponents);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      total[component[core.Triangles[t][0]]] += triangleArea[t];
    }
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const vtkIdType c = component[core.Triangles[t][0]];
      sum.row(c) += (triangleArea[t] / total[c]) * gamma.row(t);
    }
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const vtkIdType c = component[core.Triangles[t][0]];
      if (!componentHasBoundary[c])
      {
        gamma.row(t) -= sum.row(c);
      }
    }
  }
  const Eigen::MatrixXd coexact = inverseStar1.asDiagonal() * (d1.transpose() * gamma);
  Eigen::MatrixXd beta = gamma;
  for (vtkIdType t = 0; t < nf; ++t)
  {
    beta.row(t) *= triangleArea[t]; // beta = *2^-1 gamma
  }
  const Eigen::MatrixXd harmonic = omega - exact - coexact;
  if (!(alpha.allFinite() && gamma.allFinite() && harmonic.allFinite()))
  {
    vtkErrorMacro("the decomposition is not finite");
    return 0;
  }
  this->UpdateProgress(0.8);

  // ---- harmonic dimension and basis -----------------------------------------
  // E - rank d0 - rank d1, rank d0 = V - components, rank d1 = F - closed components.
  const vtkIdType harmonicSize =
    ne - (core.NumberOfReferencedVertices - ncomponents) - (nf - nclosed);
  std::vector<Eigen::VectorXd> basis;
  if (this->ComputeHarmonicBasis && harmonicSize > 0)
  {
    // Spanning forest T of the primal graph (all edges).
    vtkDECParitySets primal(nv);
    std::vector<unsigned char> inTree(ne, 0);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      inTree[e] = primal.Union(core.Edges[e][0], core.Edges[e][1], 0) == 1;
    }
    // The dual graph: triangles, plus one exterior node nf + c for the boundary
    // of each component c with boundary; an interior edge joins its two
    // triangles, a boundary edge its triangle and the exterior node. Spanning
    // forest C of it on the edges not in T; every remaining edge closes one
    // dual loop (a relative cycle: it may run from boundary to boundary).
    const vtkIdType ndual = nf + ncomponents;
    auto ends = [&](vtkIdType e) {
      const vtkIdType h0 = core.EdgeTriangleOffsets[e];
      const vtkIdType t1 = core.EdgeTriangles[h0];
      const vtkIdType n2 = core.EdgeDegree(e) == 2 ? core.EdgeTriangles[h0 + 1]
                                                    : nf + component[core.Edges[e][0]];
      return std::make_pair(t1, n2);
    };
    // Crossing edge f from dual node a to the other end adds this to gamma(f):
    // sign(a, f) out of a triangle, minus the sign in the triangle entered from outside.
    auto crossing = [&](vtkIdType a, vtkIdType f) {
      return a < nf ? EdgeSign(core, a, f)
                    : -EdgeSign(core, core.EdgeTriangles[core.EdgeTriangleOffsets[f]], f);
    };
    vtkDECParitySets dual(ndual);
    std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> adjacency(ndual);
    std::vector<vtkIdType> generators;
    for (vtkIdType e = 0; e < ne; ++e)
    {
      if (inTree[e])
      {
        continue;
      }
      const auto n = ends(e);
      if (dual.Union(n.first, n.second, 0) == 1)
      {
        adjacency[n.first].emplace_back(n.second, e);
        adjacency[n.second].emplace_back(n.first, e);
      }
      else
      {
        generators.push_back(e);
      }
    }
    if (static_cast<vtkIdType>(generators.size()) != harmonicSize)
    {
      vtkErrorMacro("tree-cotree found " << generators.size()
                                         << " generators but the harmonic space has dimension "
                                         << harmonicSize);
      return 0;
    }
    // Root the cotree forest (BFS): parent, edge to the parent, depth.
    std::vector<vtkIdType> parent(ndual, -1), parentEdge(ndual, -1), depth(ndual, -1);
    std::vector<vtkIdType> queue;
    queue.reserve(ndual);
    for (vtkIdType root = 0; root < ndual; ++root)
    {
      if (depth[root] >= 0)
      {
        continue;
      }
      depth[root] = 0;
      queue.clear();
      queue.push_back(root);
      for (std::size_t q = 0; q < queue.size(); ++q)
      {
        const vtkIdType t = queue[q];
        for (const auto& next : adjacency[t])
        {
          if (depth[next.first] < 0)
          {
            depth[next.first] = depth[t] + 1;
            parent[next.first] = t;
            parentEdge[next.first] = next.second;
            queue.push_back(next.first);
          }
        }
      }
    }
    // gamma_e: the dual loop n1 -(e)-> n2 -(cotree)-> n1, closed: d1 gamma_e = 0
    // (every triangle on it is left once and entered once).
    Eigen::MatrixXd cochains = Eigen::MatrixXd::Zero(ne, harmonicSize);
    for (vtkIdType g = 0; g < harmonicSize; ++g)
    {
      const vtkIdType e = generators[g];
      const auto n = ends(e);
      auto column = cochains.col(g);
      column[e] += crossing(n.first, e);
      vtkIdType a = n.second, b = n.first; // a climbs from n2, b from n1 (walked backwards)
      while (a != b)
      {
        if (depth[a] >= depth[b])
        {
          column[parentEdge[a]] += crossing(a, parentEdge[a]); // a -> parent(a)
          a = parent[a];
        }
        else
        {
          column[parentEdge[b]] -= crossing(b, parentEdge[b]); // parent(b) -> b
          b = parent[b];
        }
      }
    }
    // Remove the exact parts.
    const Eigen::MatrixXd potentials = SolveWith(
      cache.Exact, d0.transpose() * (star1.asDiagonal() * cochains), vertexIndex, nvertexUnknowns);
    const Eigen::MatrixXd projected = cochains - d0 * potentials;
    for (vtkIdType g = 0; g < harmonicSize; ++g)
    {
      basis.emplace_back(projected.col(g));
    }
  }

  // ---- output ---------------------------------------------------------------
  utils::StoreForm(output, complex, utils::Element::Edge, exact, "Exact", 1, false);
  utils::StoreForm(output, complex, utils::Element::Edge, coexact, "Coexact", 1, false);
  utils::StoreForm(output, complex, utils::Element::Edge, harmonic, "Harmonic", 1, false);
  utils::StoreForm(output, complex, utils::Element::Vertex, alpha, "ExactPotential", 0, false);
  utils::StoreForm(output, complex, utils::Element::Triangle, beta, "CoexactPotential", 2, false);
  vtkFieldData* fd = output->GetFieldData();
  for (int g = 0;; ++g)
  {
    // Basis arrays of an earlier execution passed through with the input.
    const std::string name = "HarmonicBasis" + std::to_string(g);
    if (!fd->GetAbstractArray(name.c_str()))
    {
      break;
    }
    fd->RemoveArray(name.c_str());
  }
  for (std::size_t g = 0; g < basis.size(); ++g)
  {
    utils::StoreForm(
      output, complex, utils::Element::Edge, basis[g], "HarmonicBasis" + std::to_string(g), 1, false);
  }
  AddNorms(fd, "ExactNorm", exact, star1);
  AddNorms(fd, "CoexactNorm", coexact, star1);
  AddNorms(fd, "HarmonicNorm", harmonic, star1);
  utils::SetFieldValue<vtkIntArray>(output, "HarmonicBasisSize", static_cast<int>(harmonicSize));
  utils::SetFieldValue<vtkStringArray>(
    output, "HodgeStarDualType", vtkDECComplex::GetDualTypeName(dualType));
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver", vtkDECLinearSolver::BackendName());
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECHodgeDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DualType: " << this->DualType << "\n";
  os << indent << "ComputeHarmonicBasis: " << this->ComputeHarmonicBasis << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
