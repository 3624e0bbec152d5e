// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHodgeSolver.h"

#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECParitySets.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

namespace
{
/// vtkDECLaplaceSystem::SolveOnUnknowns with a held factor; 0 when there is no unknown.
Eigen::MatrixXd SolveWith(const std::shared_ptr<const vtkDECLinearSolver>& factor,
  const Eigen::MatrixXd& rhs, const std::vector<int>& index, int n)
{
  return n > 0 ? vtkDECLaplaceSystem::SolveOnUnknowns(*factor, rhs, index, n)
               : Eigen::MatrixXd::Zero(rhs.rows(), rhs.cols());
}


}

bool vtkDECHodgeSolver::Decompose(vtkDECComplex* complex, int requestedDualType,
  bool computeBasis, const Eigen::MatrixXd& omega, const std::function<bool(double)>& progress,
  Result& result, std::string& error)
{
  result = Result();
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const Eigen::Index ncomp = omega.cols();

  // ---- a positive *1 ----------------------------------------------------
  int dualType = requestedDualType;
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
        error = "the barycentric Hodge star *1 is not positive on edge " + std::to_string(first);
        return false;
      }
      result.NonPositiveStarEdges = bad;
      result.FirstNonPositiveStarEdge = first;
      dualType = vtkDECComplex::Barycentric;
      star1 = core.Star1(dualType);
    }
  }
  const Eigen::VectorXd inverseStar1 = star1.cwiseInverse();
  progress(0.1);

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
  vtkDECLaplaceOptions options; // the matrices' options: the (positive) *1 of dualType
  options.Formulation = dualType == vtkDECComplex::Circumcentric
    ? vtkDECLaplaceOptions::FormulationType::Cotan
    : vtkDECLaplaceOptions::FormulationType::BarycentricDEC;
  bool factored = false;
  // Acquired while the last factors are still held: an unchanged system is not refactored.
  if (nvertexUnknowns > 0)
  {
    this->Exact = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(complex, vtkDECSystemKey::Kind::Stiffness, options, 1.0, vertexIndex),
      factored, error, vtkDECStageProgress(progress, 0.1, 0.3));
    if (!this->Exact && error.empty())
    {
      result.Aborted = true;
      return true;
    }
    if (!this->Exact)
    {
      error = "exact part: " + error;
      return false;
    }
    result.Factorizations += factored ? 1 : 0;
  }
  progress(0.3);
  if (ntriangleUnknowns > 0)
  {
    this->Coexact = vtkDECFactorizationCache::Acquire(
      vtkDECSystemKey::Make(
        complex, vtkDECSystemKey::Kind::CoexactHodge, options, 1.0, triangleIndex),
      factored, error, vtkDECStageProgress(progress, 0.3, 0.6));
    if (!this->Coexact && error.empty())
    {
      result.Aborted = true;
      return true;
    }
    if (!this->Coexact)
    {
      error = "co-exact part: " + error;
      return false;
    }
    result.Factorizations += factored ? 1 : 0;
  }
  if (!progress(0.6))
  {
    result.Aborted = true;
    return true;
  }

  // ---- exact part ---------------------------------------------------------
  const Eigen::MatrixXd starOmega = star1.asDiagonal() * omega;
  Eigen::MatrixXd alpha =
    SolveWith(this->Exact, d0.transpose() * starOmega, vertexIndex, nvertexUnknowns);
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
  Eigen::MatrixXd gamma = SolveWith(this->Coexact, d1 * omega, triangleIndex, ntriangleUnknowns);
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
    error = "the decomposition is not finite";
    return false;
  }
  progress(0.8);

  // ---- harmonic dimension and basis -----------------------------------------
  // E - rank d0 - rank d1, rank d0 = V - components, rank d1 = F - closed components.
  const vtkIdType harmonicSize =
    ne - (core.NumberOfReferencedVertices - ncomponents) - (nf - nclosed);
  std::vector<Eigen::VectorXd> basis;
  if (computeBasis && harmonicSize > 0)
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
      return a < nf ? core.EdgeSign(a, f)
                    : -core.EdgeSign(core.EdgeTriangles[core.EdgeTriangleOffsets[f]], f);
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
      std::ostringstream text;
      text << "tree-cotree found " << generators.size()
           << " generators but the harmonic space has dimension " << harmonicSize;
      error = text.str();
      return false;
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
      this->Exact, d0.transpose() * (star1.asDiagonal() * cochains), vertexIndex, nvertexUnknowns);
    const Eigen::MatrixXd projected = cochains - d0 * potentials;
    for (vtkIdType g = 0; g < harmonicSize; ++g)
    {
      basis.emplace_back(projected.col(g));
    }
  }

  result.Exact = exact;
  result.Coexact = coexact;
  result.Harmonic = harmonic;
  result.ExactPotential = alpha;
  result.CoexactPotential = beta;
  result.Basis = std::move(basis);
  result.HarmonicSize = harmonicSize;
  result.DualType = dualType;
  result.Star1 = star1;
  return true;
}
