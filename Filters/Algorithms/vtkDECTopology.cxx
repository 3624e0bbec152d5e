// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECTopology.h"
#include "vtkDECPropertyRange.h"

#include "vtkCellData.h"
#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECParitySets.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkDECTopology);

vtkDECSetClampedPropertyMacro(vtkDECTopology, MaximumRankWork, vtkIdType, 0, VTK_ID_MAX);

namespace
{
namespace utils = vtkDECFilterUtilities;
using Core = vtkDECComplexPrivate;


/**
 * Cotangents (and cotan weights, which are dimensionless) within this of 0
 * count as 0: a right angle (|angle - 90 deg| < 6e-11 deg) or a cocircular pair
 * of triangles, which rounding would otherwise class at random (a rectangle
 * split along its diagonal, the faces of a box).
 */
constexpr double ZeroCotangent = 1e-12;

/// Slot k of edge e in triangle t (TriangleEdges[t][k] == e).
inline int EdgeSlot(const Core& core, vtkIdType t, vtkIdType e)
{
  const auto& te = core.TriangleEdges[t];
  return te[0] == e ? 0 : (te[1] == e ? 1 : 2);
}

/// Sign of edge e in triangle t: +1 where the triangle runs it i -> j.
inline int EdgeSign(const Core& core, vtkIdType t, vtkIdType e)
{
  return core.TriangleEdgeSigns[t][EdgeSlot(core, t, e)];
}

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
 * rank of the equations at non-manifold edges (see the class documentation).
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
        const int s1 = EdgeSign(core, incident[0], e);
        const int s2 = EdgeSign(core, incident[1], e);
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
        row.emplace_back(patchId[t], EdgeSign(core, t, e) * orientation[t]);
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

template <typename ArrayT>
ArrayT* NewArray(const char* name, vtkIdType tuples, int components = 1)
{
  ArrayT* array = ArrayT::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

/// Add `array` to `data` (replacing one of the same name) and drop the reference.
void Add(vtkFieldData* data, vtkAbstractArray* array)
{
  data->RemoveArray(array->GetName());
  data->AddArray(array);
  array->Delete();
}

template <typename ArrayT, typename ValueT>
void AddValue(vtkFieldData* data, const char* name, ValueT value)
{
  ArrayT* array = NewArray<ArrayT>(name, 1);
  array->SetValue(0, value);
  Add(data, array);
}

/// An angle in degrees to three significant digits ("0", "1.5e-05", "60", "180").
std::string FormatAngle(double degrees)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", degrees);
  return text;
}

std::string Plural(vtkIdType n, const char* singular, const char* plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}
}

//------------------------------------------------------------------------------
int vtkDECTopology::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  utils::Execution execution;
  // Topology needs no metric; zero-area triangles are reported, not refused.
  const utils::Start start = utils::BeginExecution(
    this, inputVector, outputVector, /*needMetric=*/false, /*readForm=*/false, execution);
  if (start != utils::Start::Proceed)
  {
    return start == utils::Start::Finished ? 1 : 0;
  }
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType nref = core.NumberOfReferencedVertices;
  const vtkIdType offset = core.CellOffset;

  // ---- components, per-component counts, boundary loops --------------------
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomp = core.NumberOfComponents();
  std::vector<vtkIdType> compV(ncomp, 0), compE(ncomp, 0), compF(ncomp, 0), compLoops(ncomp, 0);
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
  const vtkIdType boundaryLoops = std::accumulate(compLoops.begin(), compLoops.end(), vtkIdType(0));
  this->UpdateProgress(0.1);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- valence and fans ------------------------------------------------------
  std::vector<vtkIdType> valence(nv, 0);
  for (const auto& edge : core.Edges)
  {
    ++valence[edge[0]];
    ++valence[edge[1]];
  }
  const vtkDECComplexPrivate::Defects& defects = core.MeshDefects();
  std::vector<unsigned char> onNonManifoldEdge(nv, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (core.EdgeDegree(e) > 2)
    {
      onNonManifoldEdge[core.Edges[e][0]] = onNonManifoldEdge[core.Edges[e][1]] = 1;
    }
  }
  const vtkIdType bowTies = defects.NonManifoldVertices;
  const vtkIdType firstBowTie = defects.FirstNonManifoldVertex;
  vtkIdType nonManifoldVertices = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (defects.VertexIsNonManifold[v] || onNonManifoldEdge[v])
    {
      ++nonManifoldVertices;
    }
  }
  this->UpdateProgress(0.25);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- orientation (from the core's defect pass) -------------------------------
  const std::vector<unsigned char>& compOrientable = defects.ComponentIsOrientable;
  const std::vector<unsigned char>& edgeConflict = defects.EdgeHasOrientationConflict;
  vtkIdType conflicts = 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    // Counted per extra same-direction crossing, as SOURCES.md counts directed duplicates.
    if (edgeConflict[e])
    {
      int forward = 0, backward = 0;
      for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
      {
        (EdgeSign(core, core.EdgeTriangles[h], e) > 0 ? forward : backward)++;
      }
      conflicts += (forward > 1 ? 1 : 0) + (backward > 1 ? 1 : 0);
    }
  }
  const bool orientable =
    std::find(compOrientable.begin(), compOrientable.end(), 0) == compOrientable.end();
  const vtkIdType nonManifoldEdges = core.NumberOfNonManifoldEdges;
  const bool manifold = nonManifoldEdges == 0 && bowTies == 0;
  const vtkIdType chi = nref - ne + nf;
  vtkIdType genus = -1;
  if (manifold && orientable)
  {
    genus = 0;
    for (vtkIdType c = 0; c < ncomp; ++c)
    {
      genus += (2 - (compV[c] - compE[c] + compF[c]) - compLoops[c]) / 2;
    }
  }
  this->UpdateProgress(0.35);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- Betti numbers --------------------------------------------------------------
  const vtkIdType b0 = ncomp;
  const vtkIdType b2 = CycleDimension(core, this->MaximumRankWork);
  const vtkIdType b1 = b2 < 0 ? -1 : b0 + b2 - chi;
  if (b2 < 0)
  {
    vtkWarningMacro("the exact rank computation for the Betti numbers at the non-manifold edges "
                    "needs more than MaximumRankWork = "
      << this->MaximumRankWork << " operations; b1 and b2 are reported as -1");
  }
  this->UpdateProgress(0.5);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- triangle quality ---------------------------------------------------------
  const std::vector<double>& angles = core.CornerAngles();
  const std::vector<double>& cots = core.CornerCotangents();
  const std::vector<double>& areas = core.TriangleAreas();
  const std::vector<unsigned char>& degenerate = core.TriangleIsDegenerate();
  const vtkIdType ncells = output->GetNumberOfCells();
  auto* obtuseArray = NewArray<vtkUnsignedCharArray>("IsObtuse", ncells);
  auto* centeredArray = NewArray<vtkUnsignedCharArray>("IsWellCentered", ncells);
  auto* minArray = NewArray<vtkDoubleArray>("MinimumAngle", ncells);
  auto* maxArray = NewArray<vtkDoubleArray>("MaximumAngle", ncells);
  auto* areaArray = NewArray<vtkDoubleArray>("Area", ncells);
  auto* cellComponent = NewArray<vtkIntArray>("ComponentId", ncells);
  for (vtkIdType c = 0; c < offset; ++c)
  {
    obtuseArray->SetValue(c, 0);
    centeredArray->SetValue(c, 0);
    minArray->SetValue(c, 0.0);
    maxArray->SetValue(c, 0.0);
    areaArray->SetValue(c, 0.0);
    cellComponent->SetValue(c, -1);
  }
  vtkSMPTools::For(0, nf, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      const double* a = angles.data() + 3 * t;
      const double* c = cots.data() + 3 * t;
      const vtkIdType cell = offset + t;
      const double z = ZeroCotangent;
      obtuseArray->SetValue(cell, c[0] < -z || c[1] < -z || c[2] < -z ? 1 : 0);
      centeredArray->SetValue(cell, !degenerate[t] && c[0] > z && c[1] > z && c[2] > z ? 1 : 0);
      minArray->SetValue(cell, vtkMath::DegreesFromRadians(std::min({ a[0], a[1], a[2] })));
      maxArray->SetValue(cell, vtkMath::DegreesFromRadians(std::max({ a[0], a[1], a[2] })));
      areaArray->SetValue(cell, areas[t]);
      cellComponent->SetValue(cell, static_cast<int>(component[core.Triangles[t][0]]));
    }
  });
  vtkIdType obtuse = 0, degenerateCount = 0, firstDegenerate = -1;
  double minAngle = std::numeric_limits<double>::infinity();
  double maxAngle = -std::numeric_limits<double>::infinity();
  // The range is over every triangle, the zero-area ones included (their
  // angles are near 0, 0 and 180 degrees).
  for (vtkIdType t = 0; t < nf; ++t)
  {
    obtuse += obtuseArray->GetValue(offset + t);
    if (degenerate[t] && degenerateCount++ == 0)
    {
      firstDegenerate = t;
    }
    minAngle = std::min(minAngle, minArray->GetValue(offset + t));
    maxAngle = std::max(maxAngle, maxArray->GetValue(offset + t));
  }
  if (nf == 0)
  {
    minAngle = maxAngle = 0.0;
  }
  vtkDECComplex::MarkForm(areaArray, 2, false);
  vtkCellData* cd = output->GetCellData();
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(obtuseArray), static_cast<vtkAbstractArray*>(centeredArray),
      static_cast<vtkAbstractArray*>(minArray), static_cast<vtkAbstractArray*>(maxArray),
      static_cast<vtkAbstractArray*>(areaArray), static_cast<vtkAbstractArray*>(cellComponent) })
  {
    Add(cd, array);
  }
  this->UpdateProgress(0.7);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- edge quality ---------------------------------------------------------------
  auto* weightArray = NewArray<vtkDoubleArray>("CotanWeight", ne);
  auto* signArray = NewArray<vtkSignedCharArray>("CotanWeightSign", ne);
  auto* delaunayArray = NewArray<vtkUnsignedCharArray>("EdgeIsLocallyDelaunay", ne);
  auto* edgeBoundary = NewArray<vtkUnsignedCharArray>("EdgeIsBoundary", ne);
  auto* edgeNonManifold = NewArray<vtkUnsignedCharArray>("EdgeIsNonManifold", ne);
  auto* edgeConflictArray = NewArray<vtkUnsignedCharArray>("EdgeIsOrientationConflict", ne);
  vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      const vtkIdType h0 = core.EdgeTriangleOffsets[e];
      const vtkIdType degree = core.EdgeDegree(e);
      double sum = 0.0, angleSum = 0.0;
      bool touchesDegenerate = false;
      for (vtkIdType h = h0; h < h0 + degree; ++h)
      {
        const vtkIdType t = core.EdgeTriangles[h];
        const int k = EdgeSlot(core, t, e);
        sum += cots[3 * t + k];
        angleSum += angles[3 * t + k];
        touchesDegenerate = touchesDegenerate || degenerate[t];
      }
      double weight = 0.5 * sum;
      int sign = weight > ZeroCotangent ? 1 : (weight < -ZeroCotangent ? -1 : 0);
      bool delaunay = sign >= 0;
      if (touchesDegenerate)
      {
        weight = 0.0;
        sign = 0;
        delaunay = degree <= 2 && angleSum <= 0.5 * vtkMath::Pi() * static_cast<double>(degree);
      }
      weightArray->SetValue(e, weight);
      signArray->SetValue(e, static_cast<signed char>(sign));
      delaunayArray->SetValue(e, delaunay ? 1 : 0);
      edgeBoundary->SetValue(e, degree == 1 ? 1 : 0);
      edgeNonManifold->SetValue(e, degree > 2 ? 1 : 0);
      edgeConflictArray->SetValue(e, edgeConflict[e]);
    }
  });
  vtkIdType nonDelaunay = 0, nonDelaunayInterior = 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (!delaunayArray->GetValue(e))
    {
      ++nonDelaunay;
      if (core.EdgeDegree(e) == 2)
      {
        ++nonDelaunayInterior;
      }
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(edgeBoundary),
         static_cast<vtkAbstractArray*>(edgeNonManifold),
         static_cast<vtkAbstractArray*>(edgeConflictArray),
         static_cast<vtkAbstractArray*>(weightArray), static_cast<vtkAbstractArray*>(signArray),
         static_cast<vtkAbstractArray*>(delaunayArray) })
  {
    Add(fd, array);
  }
  if (degenerateCount > 0)
  {
    vtkWarningMacro(<< degenerateCount << " triangles have zero area (first: triangle "
                    << firstDegenerate << ", cell " << offset + firstDegenerate
                    << "): they have no cotangents, so CotanWeight and CotanWeightSign are 0 on "
                       "their edges; their angles are 0 or 180 degrees");
  }
  this->UpdateProgress(0.85);

  // ---- point data -----------------------------------------------------------------
  auto* valenceArray = NewArray<vtkIntArray>("Valence", nv);
  auto* regularArray = NewArray<vtkUnsignedCharArray>("IsRegular", nv);
  auto* boundaryArray = NewArray<vtkUnsignedCharArray>("IsBoundary", nv);
  auto* nonManifoldArray = NewArray<vtkUnsignedCharArray>("IsNonManifold", nv);
  auto* pointComponent = NewArray<vtkIntArray>("ComponentId", nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool boundary = core.VertexIsBoundary[v] != 0;
    valenceArray->SetValue(v, static_cast<int>(valence[v]));
    regularArray->SetValue(
      v, core.VertexIsReferenced[v] && valence[v] == (boundary ? 4 : 6) ? 1 : 0);
    boundaryArray->SetValue(v, boundary ? 1 : 0);
    nonManifoldArray->SetValue(v, defects.VertexIsNonManifold[v] || onNonManifoldEdge[v] ? 1 : 0);
    pointComponent->SetValue(v, static_cast<int>(component[v]));
  }
  vtkPointData* pd = output->GetPointData();
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(valenceArray), static_cast<vtkAbstractArray*>(regularArray),
      static_cast<vtkAbstractArray*>(boundaryArray),
      static_cast<vtkAbstractArray*>(nonManifoldArray),
      static_cast<vtkAbstractArray*>(pointComponent) })
  {
    Add(pd, array);
  }

  // ---- field data ------------------------------------------------------------------
  const double meanValence = nref > 0 ? 2.0 * static_cast<double>(ne) / nref : 0.0;
  AddValue<vtkIdTypeArray>(fd, "NumberOfVertices", nref);
  AddValue<vtkIdTypeArray>(fd, "NumberOfIsolatedVertices", nv - nref);
  AddValue<vtkIdTypeArray>(fd, "NumberOfEdges", ne);
  AddValue<vtkIdTypeArray>(fd, "NumberOfTriangles", nf);
  AddValue<vtkIdTypeArray>(fd, "EulerCharacteristic", chi);
  AddValue<vtkIdTypeArray>(fd, "NumberOfComponents", ncomp);
  AddValue<vtkIdTypeArray>(fd, "BoundaryLoops", boundaryLoops);
  AddValue<vtkIdTypeArray>(fd, "NumberOfBoundaryEdges", core.NumberOfBoundaryEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldEdges", nonManifoldEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldVertices", nonManifoldVertices);
  AddValue<vtkIdTypeArray>(fd, "Genus", genus);
  {
    auto* betti = NewArray<vtkIdTypeArray>("BettiNumbers", 1, 3);
    betti->SetComponentName(0, "b0");
    betti->SetComponentName(1, "b1");
    betti->SetComponentName(2, "b2");
    betti->SetTypedComponent(0, 0, b0);
    betti->SetTypedComponent(0, 1, b1);
    betti->SetTypedComponent(0, 2, b2);
    Add(fd, betti);
  }
  AddValue<vtkIdTypeArray>(fd, "NumberOfOrientationConflicts", conflicts);
  AddValue<vtkIdTypeArray>(fd, "NumberOfDegenerateTriangles", degenerateCount);
  AddValue<vtkIdTypeArray>(fd, "NumberOfObtuseTriangles", obtuse);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayEdges", nonDelaunay);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayInteriorEdges", nonDelaunayInterior);
  AddValue<vtkIntArray>(fd, "IsManifold", manifold ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsOrientable", orientable ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsConsistentlyOriented", conflicts == 0 ? 1 : 0);
  AddValue<vtkDoubleArray>(fd, "MeanValence", meanValence);
  {
    auto* range = NewArray<vtkDoubleArray>("AngleRange", 1, 2);
    range->SetComponentName(0, "Minimum");
    range->SetComponentName(1, "Maximum");
    range->SetTypedComponent(0, 0, minAngle);
    range->SetTypedComponent(0, 1, maxAngle);
    Add(fd, range);
  }

  // ---- summary -----------------------------------------------------------------------
  std::ostringstream text;
  text << std::fixed;
  text << "V " << nref;
  if (nv > nref)
  {
    text << " (+" << nv - nref << " isolated)";
  }
  text << ", E " << ne << ", F " << nf << ", chi " << chi << ", "
       << Plural(ncomp, "component", "components") << ", genus ";
  if (genus >= 0)
  {
    text << genus;
  }
  else
  {
    text << "n/a (" << (!manifold ? "non-manifold" : "non-orientable") << ")";
  }
  text << ", " << Plural(boundaryLoops, "boundary loop", "boundary loops") << "\n";
  if (manifold)
  {
    text << "manifold";
  }
  else
  {
    text << "non-manifold (" << Plural(nonManifoldEdges, "edge", "edges")
         << " with more than 2 triangles, " << Plural(bowTies, "vertex", "vertices")
         << " with more than one fan";
    if (bowTies > 0)
    {
      text << ", first " << firstBowTie;
    }
    text << ")";
  }
  text << ", " << (orientable ? "orientable" : "non-orientable");
  if (conflicts == 0)
  {
    text << ", consistently oriented";
  }
  else
  {
    text << ", not consistently oriented (" << Plural(conflicts, "conflict", "conflicts") << ")";
  }
  text << "; Betti numbers " << b0 << ", " << b1 << ", " << b2;
  text << "; mean valence " << std::setprecision(2) << meanValence << "\n";
  text << Plural(obtuse, "obtuse triangle", "obtuse triangles") << " (" << std::setprecision(1)
       << (nf > 0 ? 100.0 * obtuse / nf : 0.0) << "%), angles " << FormatAngle(minAngle)
       << " to " << FormatAngle(maxAngle) << " deg, " << nonDelaunayInterior
       << " non-Delaunay interior edges (" << nonDelaunay - nonDelaunayInterior << " other)";
  if (degenerateCount > 0)
  {
    text << "\n" << Plural(degenerateCount, "zero-area triangle", "zero-area triangles")
         << " (first: " << firstDegenerate << "), angles near 0, 0 and 180 deg";
  }
  auto* summary = NewArray<vtkStringArray>("Summary", 1);
  summary->SetValue(0, text.str());
  Add(fd, summary);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDECTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumRankWork: " << this->MaximumRankWork << "\n";
}
