// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECBettiNumbers.h"

#include "vtkDECParitySets.h"

#include <algorithm>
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
