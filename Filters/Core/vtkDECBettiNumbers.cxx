// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECBettiNumbers.h"

#include "vtkDECParitySets.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace
{
using Core = vtkDECComplexPrivate;

using SparseRow = std::vector<std::pair<vtkIdType, std::uint64_t>>;

std::uint64_t PowerMod(std::uint64_t base, std::uint64_t exponent, std::uint64_t p)
{
  std::uint64_t result = 1;
  base %= p;
  while (exponent > 0)
  {
    if (exponent & 1)
    {
      result = result * base % p;
    }
    base = base * base % p;
    exponent >>= 1;
  }
  return result;
}

/**
 * Rank over GF(p) (p < 2^31) of the integer rows (sorted by column, no
 * duplicates), by sparse row reduction to echelon form. Returns -1 once more
 * than `budget` entry operations were needed.
 */
vtkIdType ModularRank(const std::vector<std::vector<std::pair<vtkIdType, std::int64_t>>>& rows,
  vtkIdType ncols, std::uint64_t p, vtkIdType budget)
{
  std::vector<SparseRow> pivots(ncols); // row with leading column c (leading value 1)
  vtkIdType rank = 0;
  vtkIdType work = 0;
  SparseRow row, merged;
  for (const auto& integerRow : rows)
  {
    row.clear();
    for (const auto& entry : integerRow)
    {
      const std::int64_t m = entry.second % static_cast<std::int64_t>(p);
      if (m != 0)
      {
        row.emplace_back(entry.first, static_cast<std::uint64_t>(m < 0 ? m + p : m));
      }
    }
    while (!row.empty())
    {
      const vtkIdType lead = row[0].first;
      const SparseRow& pivot = pivots[lead];
      if (pivot.empty())
      {
        const std::uint64_t inverse = PowerMod(row[0].second, p - 2, p);
        for (auto& entry : row)
        {
          entry.second = entry.second * inverse % p;
        }
        pivots[lead] = row;
        ++rank;
        break;
      }
      // row -= factor * pivot; the leading entries cancel.
      const std::uint64_t factor = row[0].second;
      work += static_cast<vtkIdType>(row.size() + pivot.size());
      if (work > budget)
      {
        return -1;
      }
      merged.clear();
      std::size_t a = 1, b = 1;
      while (a < row.size() || b < pivot.size())
      {
        if (b == pivot.size() || (a < row.size() && row[a].first < pivot[b].first))
        {
          merged.push_back(row[a++]);
        }
        else
        {
          const std::uint64_t subtract = factor * pivot[b].second % p;
          std::uint64_t value = (p - subtract) % p;
          const vtkIdType column = pivot[b].first;
          if (a < row.size() && row[a].first == column)
          {
            value = (row[a].second + value) % p;
            ++a;
          }
          ++b;
          if (value != 0)
          {
            merged.emplace_back(column, value);
          }
        }
      }
      row.swap(merged);
    }
  }
  return rank;
}

/**
 * dim ker boundary2 over Q (the 2-cycles), by peeling, patches and the exact
 * rank of the equations at non-manifold edges (see vtkDECTopology.h).
 * Returns -1 when the rank computation exceeds `budget`.
 */
vtkIdType CycleDimension(const Core& core, vtkIdType budget)
{
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType ne = core.NumberOfEdges();
  std::vector<unsigned char> alive(nf, 1);
  std::vector<vtkIdType> degree(ne);
  std::vector<vtkIdType> stack;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    degree[e] = core.EdgeDegree(e);
    if (degree[e] == 1)
    {
      stack.push_back(e);
    }
  }
  auto kill = [&](vtkIdType t) {
    alive[t] = 0;
    for (vtkIdType edge : core.TriangleEdges[t])
    {
      if (--degree[edge] == 1)
      {
        stack.push_back(edge);
      }
    }
  };
  // The alive triangles of e (degree[e] of them) in `out`.
  auto aliveTriangles = [&](vtkIdType e, std::vector<vtkIdType>& out) {
    out.clear();
    for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
    {
      if (alive[core.EdgeTriangles[h]])
      {
        out.push_back(core.EdgeTriangles[h]);
      }
    }
  };
  std::vector<vtkIdType> incident;
  vtkDECParitySets patches(0);
  while (true)
  {
    // (1) A triangle alone on an edge has weight 0 in every cycle.
    while (!stack.empty())
    {
      const vtkIdType e = stack.back();
      stack.pop_back();
      if (degree[e] == 1)
      {
        aliveTriangles(e, incident);
        kill(incident[0]);
      }
    }
    // (2) Across an edge with two triangles the weights are equal up to sign:
    // s1 c1 + s2 c2 = 0, i.e. c2 = -s1 s2 c1 (parity 1 where s1 == s2).
    patches = vtkDECParitySets(nf);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      if (degree[e] == 2)
      {
        aliveTriangles(e, incident);
        const int s1 = core.EdgeSign(incident[0], e);
        const int s2 = core.EdgeSign(incident[1], e);
        patches.Union(incident[0], incident[1], s1 == s2 ? 1 : 0);
      }
    }
    // A patch whose signs contradict has c = -c: weight 0.
    bool removed = false;
    for (vtkIdType t = 0; t < nf; ++t)
    {
      if (alive[t] && patches.IsOdd(t))
      {
        kill(t);
        removed = true;
      }
    }
    if (!removed)
    {
      break;
    }
  }
  // (3) One equation per edge with three or more triangles, in the patch values.
  std::vector<vtkIdType> patchId(nf, -1);
  std::vector<signed char> orientation(nf, 0);
  vtkIdType npatches = 0;
  for (vtkIdType t = 0; t < nf; ++t)
  {
    if (alive[t])
    {
      int parity;
      const vtkIdType root = patches.Find(t, parity);
      if (patchId[root] < 0)
      {
        patchId[root] = npatches++;
      }
      patchId[t] = patchId[root];
      orientation[t] = parity ? -1 : 1;
    }
  }
  std::vector<std::vector<std::pair<vtkIdType, std::int64_t>>> rows;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (degree[e] >= 3)
    {
      aliveTriangles(e, incident);
      std::vector<std::pair<vtkIdType, std::int64_t>> row;
      for (vtkIdType t : incident)
      {
        row.emplace_back(patchId[t], core.EdgeSign(t, e) * orientation[t]);
      }
      std::sort(row.begin(), row.end());
      std::vector<std::pair<vtkIdType, std::int64_t>> combined;
      for (const auto& entry : row)
      {
        if (!combined.empty() && combined.back().first == entry.first)
        {
          combined.back().second += entry.second;
        }
        else
        {
          combined.push_back(entry);
        }
      }
      combined.erase(std::remove_if(combined.begin(), combined.end(),
                       [](const std::pair<vtkIdType, std::int64_t>& x) { return x.second == 0; }),
        combined.end());
      if (!combined.empty())
      {
        rows.push_back(std::move(combined));
      }
    }
  }
  if (rows.empty())
  {
    return npatches;
  }
  // rank mod p <= rank over Q; the larger of two primes' ranks is exact unless
  // both primes divide every nonzero maximal minor.
  vtkIdType rank = -1;
  for (std::uint64_t prime : { 2147483647ULL, 2147483629ULL })
  {
    const vtkIdType r = ModularRank(rows, npatches, prime, budget);
    if (r < 0)
    {
      return -1;
    }
    rank = std::max(rank, r);
  }
  return npatches - rank;
}

}

vtkDECBettiNumbers vtkDECBettiNumbers::Compute(vtkDECComplexPrivate& core, vtkIdType maximumRankWork)
{
  vtkDECBettiNumbers result;
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();

  // ---- components, per-component counts, boundary loops --------------------
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomp = core.NumberOfComponents();
  auto& compV = result.ComponentVertices;
  auto& compE = result.ComponentEdges;
  auto& compF = result.ComponentTriangles;
  auto& compLoops = result.ComponentBoundaryLoops;
  compV.assign(ncomp, 0);
  compE.assign(ncomp, 0);
  compF.assign(ncomp, 0);
  compLoops.assign(ncomp, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (component[v] >= 0)
    {
      ++compV[component[v]];
      if (core.VertexIsBoundary[v])
      {
        ++compLoops[component[v]];
      }
    }
  }
  {
    // Loops per component: boundary vertices minus the boundary edges of a spanning forest.
    vtkDECParitySets loops(nv);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      const vtkIdType c = component[core.Edges[e][0]];
      ++compE[c];
      if (core.EdgeDegree(e) == 1 && loops.Union(core.Edges[e][0], core.Edges[e][1], 0) == 1)
      {
        --compLoops[c];
      }
    }
  }
  for (vtkIdType t = 0; t < nf; ++t)
  {
    ++compF[component[core.Triangles[t][0]]];
  }
  result.BoundaryLoops = core.NumberOfBoundaryLoops();

  // ---- Euler characteristic, genus, Betti numbers --------------------------------
  const auto& defects = core.MeshDefects();
  const bool orientable = std::find(defects.ComponentIsOrientable.begin(),
                            defects.ComponentIsOrientable.end(), 0) ==
    defects.ComponentIsOrientable.end();
  const bool manifold = core.NumberOfNonManifoldEdges == 0 && defects.NonManifoldVertices == 0;
  result.EulerCharacteristic = core.NumberOfReferencedVertices - ne + nf;
  if (manifold && orientable)
  {
    result.Genus = 0;
    for (vtkIdType c = 0; c < ncomp; ++c)
    {
      result.Genus += (2 - (compV[c] - compE[c] + compF[c]) - compLoops[c]) / 2;
    }
  }
  result.B0 = ncomp;
  result.B2 = CycleDimension(core, maximumRankWork);
  result.B1 = result.B2 < 0 ? -1 : result.B0 + result.B2 - result.EulerCharacteristic;
  return result;
}

vtkDECBettiNumbers vtkDECBettiNumbers::ComputeVolume(
  vtkDECComplexPrivate& core, vtkIdType maximumRankWork)
{
  using Index = vtkDECComplexPrivate::Index;
  vtkDECBettiNumbers result;
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType nt = core.NumberOfTetrahedra();
  result.EulerCharacteristic = core.NumberOfReferencedVertices - ne + nf - nt;
  result.B0 = core.NumberOfComponents();
  {
    // Components of the boundary surface, joined through its edges.
    vtkDECParitySets sets(nv);
    vtkIdType count = 0;
    std::vector<unsigned char> seen(nv, 0);
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (!core.TriangleIsBoundary[f])
      {
        continue;
      }
      const auto& tri = core.Triangles[f];
      for (Index v : tri)
      {
        if (!seen[v])
        {
          seen[v] = 1;
          ++count;
        }
      }
      count -= sets.Union(tri[0], tri[1], 0) == 1 ? 1 : 0;
      count -= sets.Union(tri[1], tri[2], 0) == 1 ? 1 : 0;
    }
    result.BoundaryComponents = count;
    result.BoundaryLoops = count;
  }

  // ---- elementary collapses: cofaces alive per cell -------------------------------------
  std::vector<unsigned char> tetAlive(nt, 1), triAlive(nf, 1), edgeAlive(ne, 1), vertAlive(nv, 0);
  std::vector<Index> triCofaces(nf), edgeCofaces(ne, 0), vertCofaces(nv, 0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    triCofaces[f] = static_cast<Index>(core.TriangleDegree(f));
    for (Index e : core.TriangleEdges[f])
    {
      ++edgeCofaces[e];
    }
  }
  for (vtkIdType e = 0; e < ne; ++e)
  {
    ++vertCofaces[core.Edges[e][0]];
    ++vertCofaces[core.Edges[e][1]];
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    vertAlive[v] = core.VertexIsReferenced[v];
  }
  std::vector<Index> queue;
  // A free triangle (one live tetrahedron) goes with that tetrahedron.
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (triCofaces[f] == 1)
    {
      queue.push_back(static_cast<Index>(f));
    }
  }
  while (!queue.empty())
  {
    const Index f = queue.back();
    queue.pop_back();
    if (!triAlive[f] || triCofaces[f] != 1)
    {
      continue;
    }
    Index tet = -1;
    for (Index h = core.TriangleTetrahedronOffsets[f]; h < core.TriangleTetrahedronOffsets[f + 1]; ++h)
    {
      if (tetAlive[core.TriangleTetrahedra[h]])
      {
        tet = core.TriangleTetrahedra[h];
      }
    }
    tetAlive[tet] = 0;
    triAlive[f] = 0;
    for (Index g : core.TetrahedronTriangles[tet])
    {
      if (--triCofaces[g] == 1 && triAlive[g])
      {
        queue.push_back(g);
      }
    }
    for (Index e : core.TriangleEdges[f])
    {
      --edgeCofaces[e];
    }
  }
  // A free edge (one live triangle, which then has no live tetrahedron) goes with it.
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (edgeCofaces[e] == 1)
    {
      queue.push_back(static_cast<Index>(e));
    }
  }
  while (!queue.empty())
  {
    const Index e = queue.back();
    queue.pop_back();
    if (!edgeAlive[e] || edgeCofaces[e] != 1)
    {
      continue;
    }
    Index f = -1;
    for (Index h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
    {
      if (triAlive[core.EdgeTriangles[h]])
      {
        f = core.EdgeTriangles[h];
      }
    }
    if (f < 0 || triCofaces[f] != 0)
    {
      continue; // not free after all (cannot happen: a live tetrahedron gives e two triangles)
    }
    triAlive[f] = 0;
    edgeAlive[e] = 0;
    for (Index g : core.TriangleEdges[f])
    {
      if (--edgeCofaces[g] == 1 && edgeAlive[g])
      {
        queue.push_back(g);
      }
    }
    --vertCofaces[core.Edges[e][0]];
    --vertCofaces[core.Edges[e][1]];
  }
  // A free vertex (one live edge) goes with it. The CSR of the edges at each vertex:
  std::vector<Index> vertexEdgeOffsets(nv + 1, 0), vertexEdges(2 * ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    ++vertexEdgeOffsets[core.Edges[e][0] + 1];
    ++vertexEdgeOffsets[core.Edges[e][1] + 1];
  }
  std::partial_sum(vertexEdgeOffsets.begin(), vertexEdgeOffsets.end(), vertexEdgeOffsets.begin());
  {
    std::vector<Index> cursor(vertexEdgeOffsets.begin(), vertexEdgeOffsets.end() - 1);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      vertexEdges[cursor[core.Edges[e][0]]++] = static_cast<Index>(e);
      vertexEdges[cursor[core.Edges[e][1]]++] = static_cast<Index>(e);
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (vertAlive[v] && vertCofaces[v] == 1)
    {
      queue.push_back(static_cast<Index>(v));
    }
  }
  while (!queue.empty())
  {
    const Index v = queue.back();
    queue.pop_back();
    if (!vertAlive[v] || vertCofaces[v] != 1)
    {
      continue;
    }
    Index e = -1;
    for (Index h = vertexEdgeOffsets[v]; h < vertexEdgeOffsets[v + 1]; ++h)
    {
      if (edgeAlive[vertexEdges[h]])
      {
        e = vertexEdges[h];
      }
    }
    if (e < 0 || edgeCofaces[e] != 0)
    {
      continue;
    }
    edgeAlive[e] = 0;
    vertAlive[v] = 0;
    const Index other = core.Edges[e][0] == v ? core.Edges[e][1] : core.Edges[e][0];
    if (--vertCofaces[other] == 1 && vertAlive[other])
    {
      queue.push_back(other);
    }
  }

  // ---- the homology of what is left --------------------------------------------------
  // Renumber the live cells, then b_k = c_k - rank d_k - rank d_(k+1) (rank d_0 = 0, rank of
  // the graph's d from its components), each rank the larger of two modular ranks.
  auto renumber = [](const std::vector<unsigned char>& alive, std::vector<vtkIdType>& id) {
    id.assign(alive.size(), -1);
    vtkIdType n = 0;
    for (std::size_t i = 0; i < alive.size(); ++i)
    {
      if (alive[i])
      {
        id[i] = n++;
      }
    }
    return n;
  };
  std::vector<vtkIdType> edgeId, triId;
  const vtkIdType c1 = renumber(edgeAlive, edgeId);
  const vtkIdType c2 = renumber(triAlive, triId);
  vtkIdType c0 = 0, c3 = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    c0 += vertAlive[v] ? 1 : 0;
  }
  for (vtkIdType t = 0; t < nt; ++t)
  {
    c3 += tetAlive[t] ? 1 : 0;
  }
  vtkIdType rank1 = 0;
  {
    vtkDECParitySets sets(nv);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      if (edgeAlive[e] && sets.Union(core.Edges[e][0], core.Edges[e][1], 0) == 1)
      {
        ++rank1; // joins two trees of the forest
      }
    }
  }
  using Rows = std::vector<std::vector<std::pair<vtkIdType, std::int64_t>>>;
  Rows rows2, rows3;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (triAlive[f])
    {
      std::vector<std::pair<vtkIdType, std::int64_t>> row;
      for (int k = 0; k < 3; ++k)
      {
        row.emplace_back(edgeId[core.TriangleEdges[f][k]], core.TriangleEdgeSigns[f][k]);
      }
      std::sort(row.begin(), row.end());
      rows2.push_back(row);
    }
  }
  for (vtkIdType t = 0; t < nt; ++t)
  {
    if (tetAlive[t])
    {
      std::vector<std::pair<vtkIdType, std::int64_t>> row;
      for (int k = 0; k < 4; ++k)
      {
        row.emplace_back(triId[core.TetrahedronTriangles[t][k]], core.TetrahedronTriangleSigns[t][k]);
      }
      std::sort(row.begin(), row.end());
      rows3.push_back(row);
    }
  }
  auto rank = [maximumRankWork](const Rows& rows, vtkIdType ncols) -> vtkIdType {
    if (rows.empty())
    {
      return 0;
    }
    const vtkIdType a = ModularRank(rows, ncols, 2147483647ULL, maximumRankWork);
    const vtkIdType b = ModularRank(rows, ncols, 2147483629ULL, maximumRankWork);
    return a < 0 || b < 0 ? -1 : std::max(a, b);
  };
  const vtkIdType rank2 = rank(rows2, c1);
  const vtkIdType rank3 = rank(rows3, c2);
  result.B1 = rank2 < 0 ? -1 : c1 - rank1 - rank2;
  result.B2 = rank2 < 0 || rank3 < 0 ? -1 : c2 - rank2 - rank3;
  result.B3 = rank3 < 0 ? -1 : c3 - rank3;
  (void)c0;
  return result;
}
