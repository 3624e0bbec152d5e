// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDistributedHodge.h"

#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECPartition.h"

#include <algorithm>
#include <cmath>
#include <limits>

using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;
using Element = vtkDECDistributedSolver::Element;

bool vtkDECDistributedHodge::Decompose(vtkDECDistributedSolver& solver,
  const vtkDECPartition& partition, vtkDECComplexPrivate& core, int requestedDualType,
  const Eigen::MatrixXd& omega, vtkDECHodgeSolver::Result& result, std::string& error)
{
  result = vtkDECHodgeSolver::Result();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const Eigen::Index ncomp = omega.cols();

  // ---- a positive *1, decided on the owned edges --------------------------------
  int dualType = requestedDualType;
  Eigen::VectorXd star1 = core.Star1(dualType);
  auto countNonPositive = [&](const Eigen::VectorXd& star) {
    double largest = 0.0;
    for (vtkIdType e = 0; e < ne; ++e)
    {
      largest = partition.OwnsEdge(e) ? std::max(largest, std::abs(star[e])) : largest;
    }
    largest = solver.Max(largest);
    long long bad = 0;
    for (vtkIdType e = 0; e < ne; ++e)
    {
      bad += partition.OwnsEdge(e) && !(star[e] > 1e-12 * largest) ? 1 : 0;
    }
    return solver.Sum(bad);
  };
  const long long bad = countNonPositive(star1);
  if (bad > 0)
  {
    if (dualType == vtkDECComplex::Barycentric)
    {
      error = "the barycentric Hodge star *1 is not positive on " + std::to_string(bad) + " edges";
      return false;
    }
    result.NonPositiveStarEdges = static_cast<vtkIdType>(bad);
    dualType = vtkDECComplex::Barycentric;
    star1 = core.Star1(dualType);
  }
  result.DualType = dualType;
  result.Star1 = star1;
  // The piece's own outer edges miss a triangle: their *1 is not the mesh's and no owned
  // row uses it.
  Eigen::VectorXd inverseStar1(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    inverseStar1[e] = star1[e] > 0.0 ? 1.0 / star1[e] : 0.0;
  }

  // ---- components, closed ones ---------------------------------------------------
  const std::vector<vtkIdType>& component = solver.Components();
  const vtkIdType ncomponents = solver.NumberOfComponents();
  std::vector<double> hasBoundary(ncomponents, 0.0);
  long long ownedEdges = 0, ownedVertices = 0, ownedTriangles = 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (partition.OwnsEdge(e))
    {
      ++ownedEdges;
      if (core.EdgeDegree(e) == 1)
      {
        hasBoundary[component[core.Edges[e][0]]] = 1.0;
      }
    }
  }
  solver.SumInPlace(hasBoundary);
  vtkIdType nclosed = 0;
  for (vtkIdType c = 0; c < ncomponents; ++c)
  {
    nclosed += hasBoundary[c] == 0.0 ? 1 : 0;
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    ownedVertices += partition.OwnsVertex(v) && core.VertexIsReferenced[v] ? 1 : 0;
  }
  for (vtkIdType t = 0; t < nf; ++t)
  {
    ownedTriangles += partition.OwnsTriangle(t) ? 1 : 0;
  }

  // ---- exact part ------------------------------------------------------------------
  const SparseMatrix& d0 = core.D0();
  const SparseMatrix& d1 = core.D1();
  const SparseMatrix k = SparseMatrix(d0.transpose() * star1.asDiagonal() * d0);
  std::vector<long long> pin(ncomponents, std::numeric_limits<long long>::max());
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (core.VertexIsReferenced[v] && component[v] >= 0)
    {
      pin[component[v]] = std::min<long long>(pin[component[v]], partition.GlobalId(v));
    }
  }
  solver.MinInPlace(pin);
  std::vector<unsigned char> fixedVertex(nv, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    fixedVertex[v] = !core.VertexIsReferenced[v] || component[v] < 0 ||
      partition.GlobalId(v) == pin[component[v]];
  }
  Eigen::MatrixXd alpha = Eigen::MatrixXd::Zero(nv, ncomp);
  if (!solver.SetOperator(k, 1.0, Eigen::VectorXd(), fixedVertex,
        vtkDECDistributedSolver::Preconditioner::AMG, error) ||
    !solver.Solve(d0.transpose() * (star1.asDiagonal() * omega), Eigen::MatrixXd(), alpha, error))
  {
    error = "exact part: " + error;
    return false;
  }
  {
    // Gauge: barycentric-area-weighted mean zero per component (weights area / total).
    const std::vector<double>& area = core.VertexDualAreas(vtkDECComplex::Barycentric);
    std::vector<double> total(ncomponents, 0.0), sum(ncomponents * ncomp, 0.0);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (partition.OwnsVertex(v) && core.VertexIsReferenced[v])
      {
        total[component[v]] += area[v];
      }
    }
    solver.SumInPlace(total);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      for (Eigen::Index c = 0; partition.OwnsVertex(v) && core.VertexIsReferenced[v] && c < ncomp;
           ++c)
      {
        sum[component[v] * ncomp + c] += (area[v] / total[component[v]]) * alpha(v, c);
      }
    }
    solver.SumInPlace(sum);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      for (Eigen::Index c = 0; core.VertexIsReferenced[v] && component[v] >= 0 && c < ncomp; ++c)
      {
        alpha(v, c) -= sum[component[v] * ncomp + c];
      }
    }
  }
  result.ExactPotential = alpha;
  result.Exact = d0 * alpha;

  // ---- co-exact part ------------------------------------------------------------------
  if (!solver.NumberTriangles(partition, core, error))
  {
    return false;
  }
  const SparseMatrix a = SparseMatrix(d1 * inverseStar1.asDiagonal() * d1.transpose());
  auto triangleComponent = [&](vtkIdType t) { return component[core.Triangles[t][0]]; };
  std::vector<long long> pinTriangle(ncomponents, std::numeric_limits<long long>::max());
  for (vtkIdType t = 0; t < nf; ++t)
  {
    const vtkIdType c = triangleComponent(t);
    if (hasBoundary[c] == 0.0)
    {
      pinTriangle[c] = std::min(pinTriangle[c], solver.GlobalRow(Element::Triangle, t));
    }
  }
  solver.MinInPlace(pinTriangle);
  std::vector<unsigned char> fixedTriangle(nf, 0);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    fixedTriangle[t] = solver.GlobalRow(Element::Triangle, t) == pinTriangle[triangleComponent(t)];
  }
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(nf, ncomp);
  if (!solver.SetOperator(Element::Triangle, a, 1.0, Eigen::VectorXd(), fixedTriangle,
        vtkDECDistributedSolver::Preconditioner::AMG, error) ||
    !solver.Solve(d1 * omega, Eigen::MatrixXd(), gamma, error))
  {
    error = "co-exact part: " + error;
    return false;
  }
  const std::vector<double>& triangleArea = core.TriangleAreas();
  {
    // Gauge: sum_t gamma_t area_t = 0 per closed component.
    std::vector<double> total(ncomponents, 0.0), sum(ncomponents * ncomp, 0.0);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      total[triangleComponent(t)] += partition.OwnsTriangle(t) ? triangleArea[t] : 0.0;
    }
    solver.SumInPlace(total);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const vtkIdType c = triangleComponent(t);
      for (Eigen::Index j = 0; partition.OwnsTriangle(t) && j < ncomp; ++j)
      {
        sum[c * ncomp + j] += (triangleArea[t] / total[c]) * gamma(t, j);
      }
    }
    solver.SumInPlace(sum);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const vtkIdType c = triangleComponent(t);
      for (Eigen::Index j = 0; hasBoundary[c] == 0.0 && j < ncomp; ++j)
      {
        gamma(t, j) -= sum[c * ncomp + j];
      }
    }
  }
  result.Coexact = inverseStar1.asDiagonal() * (d1.transpose() * gamma);
  result.CoexactPotential = gamma;
  for (vtkIdType t = 0; t < nf; ++t)
  {
    result.CoexactPotential.row(t) *= triangleArea[t]; // beta = *2^-1 gamma
  }
  result.Harmonic = omega - result.Exact - result.Coexact;
  bool finite = true;
  for (vtkIdType e = 0; e < ne && finite; ++e)
  {
    finite = !partition.OwnsEdge(e) || result.Harmonic.row(e).allFinite();
  }
  if (!solver.AllAgree(finite && alpha.allFinite() && gamma.allFinite()))
  {
    error = "the decomposition is not finite";
    return false;
  }
  // E - rank d0 - rank d1, rank d0 = V - components, rank d1 = F - closed components.
  result.HarmonicSize = static_cast<vtkIdType>(solver.Sum(ownedEdges) -
    (solver.Sum(ownedVertices) - ncomponents) - (solver.Sum(ownedTriangles) - nclosed));
  return true;
}
