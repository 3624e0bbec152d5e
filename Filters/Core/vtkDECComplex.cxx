// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkDECCornerAngle.h"
#include "vtkDECOptions.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECParallel.h"
#include "vtkDECParitySets.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkMath.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkSMPTools.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <tuple>
#include <utility>
#include <sstream>

vtkStandardNewMacro(vtkDECComplex);
vtkInformationKeyMacro(vtkDECComplex, FORM_DEGREE, Integer);
vtkInformationKeyMacro(vtkDECComplex, FORM_IS_DUAL, Integer);
vtkInformationKeyMacro(vtkDECComplex, BOOKKEEPING, Integer);

namespace
{
/// The half-edge opposite corner c = 3t + k of triangle t, in the bucket of the smaller end
/// of its edge; `Other` is the larger end. `Code` = 2c + 1 where the edge runs from its
/// smaller to its larger end along t (sign +1), 2c where it runs back (-1): the fill then
/// needs nothing more of the triangle.
/// Index is 32-bit when 6F and V fit (half the memory traffic of the sort), else vtkIdType.
template <typename Index>
struct HalfEdge
{
  Index Other;
  Index Code;
};

/// After resizeNonZeros: the values and indices not yet written go on huge pages.
void AdviseStorage(vtkDECComplexPrivate::SparseMatrix& matrix)
{
  const std::size_t nnz = static_cast<std::size_t>(matrix.data().allocatedSize());
  vtkDECParallel::AdviseHugePages(matrix.valuePtr(), nnz * sizeof(double));
  vtkDECParallel::AdviseHugePages(matrix.innerIndexPtr(), nnz * sizeof(int));
}

/**
 * array->SetNumberOfValues(n), not yet written, with storage from AllocateLarge: 2 MiB-aligned
 * and advised whole, so the hundreds of megabytes of operators written into such arrays at a
 * million triangles fault in huge pages (VTK's own malloc'd buffer could only be advised in its
 * aligned middle: 46 MB of 4 KiB pages for the operators at 1.31M triangles). The array frees
 * it (free(), as VTK_DATA_ARRAY_FREE says). If that allocation fails, VTK's own resize
 * reports it as usual.
 */
template <typename ArrayT>
void SizeForWriting(ArrayT* array, vtkIdType n)
{
  using Value = typename ArrayT::ValueType;
  void* storage = nullptr;
  try
  {
    storage = vtkDECParallel::AllocateLarge(sizeof(Value) * static_cast<std::size_t>(n));
  }
  catch (const std::bad_alloc&)
  {
    storage = nullptr;
  }
  if (!storage)
  {
    array->SetNumberOfValues(n);
    return;
  }
  // Keeps the number of components: n values are n / components tuples.
  array->SetArray(
    static_cast<Value*>(storage), n, /*save=*/0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
}

/// 3V doubles from the points' array, read through its own type when it is float or double.
/// Returns the first point with a non-finite coordinate, or -1.
vtkIdType CopyPoints(vtkPoints* points, vtkIdType nv, vtkDECComplexPrivate::Table<double>& out)
{
  vtkDECParallel::ReserveLarge(out, 3 * nv);
  out.resize(3 * nv);
  vtkDataArray* data = points ? points->GetData() : nullptr;
  auto copy = [&](auto* source) {
    vtkDECParallel::For(0, 3 * nv, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        out[i] = static_cast<double>(source[i]);
      }
    });
  };
  if (nv == 0)
  {
    return -1;
  }
  if (auto* doubles = vtkDoubleArray::SafeDownCast(data))
  {
    copy(doubles->GetPointer(0));
  }
  else if (auto* floats = vtkFloatArray::SafeDownCast(data))
  {
    copy(floats->GetPointer(0));
  }
  else
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      points->GetPoint(v, out.data() + 3 * v);
    }
  }
  for (vtkIdType i = 0; i < 3 * nv; ++i)
  {
    if (!std::isfinite(out[i]))
    {
      return i / 3;
    }
  }
  return -1;
}

/// Triangles from a cell array's offsets and connectivity (either storage width); "" or the
/// error that names the first cell that is not a valid triangle.
template <typename Offsets, typename Connectivity>
std::string ReadTriangles(const Offsets* offsets, const Connectivity* connectivity, vtkIdType nf,
  vtkIdType nv, vtkIdType cellOffset,
  vtkDECComplexPrivate::Table<std::array<vtkDECComplexPrivate::Index, 3>>& triangles)
{
  vtkDECParallel::ReserveLarge(triangles, nf);
  triangles.resize(nf);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    const vtkIdType npts = static_cast<vtkIdType>(offsets[t + 1] - offsets[t]);
    if (npts != 3)
    {
      return "cell " + std::to_string(cellOffset + t) + " (polygon " + std::to_string(t) +
        ") has " + std::to_string(npts) +
        " points; DEC filters need triangles: apply DECPrepareMesh or Triangulate first";
    }
    const Connectivity* ids = connectivity + offsets[t];
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || static_cast<vtkIdType>(ids[k]) >= nv)
      {
        return "triangle " + std::to_string(t) + " uses point id " + std::to_string(ids[k]) +
          " out of range [0, " + std::to_string(nv) + ")";
      }
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      return "triangle " + std::to_string(t) + " (cell " + std::to_string(cellOffset + t) +
        ") repeats a point id (" + std::to_string(ids[0]) + ", " + std::to_string(ids[1]) + ", " +
        std::to_string(ids[2]) + "); remove collapsed triangles with DECPrepareMesh first";
    }
    using Index = vtkDECComplexPrivate::Index; // ids < nv, which Build checked fits
    triangles[t] = { static_cast<Index>(ids[0]), static_cast<Index>(ids[1]),
      static_cast<Index>(ids[2]) };
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
// vtkDECComplexPrivate
//------------------------------------------------------------------------------
bool vtkDECComplexPrivate::Build(vtkPolyData* mesh, std::string& error)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  this->Reset();
  if (!mesh)
  {
    error = "no input mesh";
    return false;
  }
  if (mesh->GetNumberOfStrips() > 0)
  {
    error = "the mesh has " + std::to_string(mesh->GetNumberOfStrips()) +
      " triangle strips; DEC filters need triangles: apply DECPrepareMesh or Triangulate first";
    return false;
  }
  vtkPoints* points = mesh->GetPoints();
  const vtkIdType nv = points ? points->GetNumberOfPoints() : 0;
  const vtkIdType polyCount = mesh->GetPolys() ? mesh->GetPolys()->GetNumberOfCells() : 0;
  constexpr vtkIdType limit = std::numeric_limits<Index>::max();
  if (nv > limit || 3 * polyCount > limit)
  {
    // The tables and the operators (Eigen's int indices) count in 32 bits.
    error = "the mesh has " + std::to_string(nv) + " points and " + std::to_string(polyCount) +
      " triangles: the complex holds at most " + std::to_string(limit) + " points and " +
      std::to_string(limit / 3) + " triangles; split it (e.g. Clip) first";
    return false;
  }
  this->NumberOfVertices = nv;
  this->CellOffset = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();

  if (!this->ReadPoints(points, error))
  {
    return false;
  }

  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType nf = polys ? polys->GetNumberOfCells() : 0;
  if (nf > 0)
  {
    error = polys->IsStorage64Bit()
      ? ReadTriangles(polys->GetOffsetsArray64()->GetPointer(0),
          polys->GetConnectivityArray64()->GetPointer(0), nf, nv, this->CellOffset,
          this->Triangles)
      : ReadTriangles(polys->GetOffsetsArray32()->GetPointer(0),
          polys->GetConnectivityArray32()->GetPointer(0), nf, nv, this->CellOffset,
          this->Triangles);
    if (!error.empty())
    {
      this->Triangles.clear();
      return false;
    }
  }
  this->BuildEdges();
  return true;
}

bool vtkDECComplexPrivate::ReadPoints(vtkPoints* points, std::string& error)
{
  const vtkIdType nv = this->NumberOfVertices;
  const vtkIdType bad = CopyPoints(points, nv, this->Points);
  if (bad >= 0)
  {
    const double* p = this->Point(bad);
    std::ostringstream msg;
    msg << "point " << bad << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
        << p[2]
        << (this->Dimension == 3
               ? "); if no tetrahedron uses it, Clean to Grid removes it"
               : "); if no triangle uses it, DECPrepareMesh (RemoveUnusedPoints) removes it");
    error = msg.str();
    return false;
  }

  double extent = 0.0;
  if (nv > 0)
  {
    double low[3] = { this->Points[0], this->Points[1], this->Points[2] };
    double high[3] = { low[0], low[1], low[2] };
    for (vtkIdType v = 1; v < nv; ++v)
    {
      for (int i = 0; i < 3; ++i)
      {
        low[i] = std::min(low[i], this->Points[3 * v + i]);
        high[i] = std::max(high[i], this->Points[3 * v + i]);
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      // Halved first: the difference of two representable numbers may overflow.
      extent = std::max(extent, 0.5 * high[i] - 0.5 * low[i]);
    }
  }
  if (extent > 0.0 && std::isfinite(extent))
  {
    int exponent = 0;
    std::frexp(extent, &exponent); // extent = f 2^exponent, f in [0.5, 1)
    this->LengthScale = std::ldexp(1.0, exponent);
    this->InverseLengthScale = std::ldexp(1.0, -exponent);
  }

  return true;
}

namespace
{
template <typename Index>
void BuildEdgeTables(vtkDECComplexPrivate& core, void* scratch, std::size_t scratchBytes)
{
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType nf = core.NumberOfTriangles();
  core.NumberOfBoundaryEdges = 0;
  core.NumberOfNonManifoldEdges = 0;
  core.FirstNonManifoldEdge = -1;
  // Edges are the runs of half-edges with the same (smaller end, larger end). A counting sort
  // on the smaller end, stable in corner order, then a sort of each bucket on the larger end
  // gives them in lexicographic order in O(F) (buckets hold a vertex's valence, ~6).
  // Half-edge 3t + k is the edge opposite corner k of triangle t.
  auto smallerEnd = [&core](vtkIdType h) {
    const auto& tri = core.Triangles[h / 3];
    const int k = static_cast<int>(h % 3);
    return std::min(tri[(k + 1) % 3], tri[(k + 2) % 3]);
  };
  // Every slot is written by the sort: no zero fill first.
  vtkDECParallel::LargeBuffer<HalfEdge<Index>> owned;
  HalfEdge<Index>* halfEdgeSlots = static_cast<HalfEdge<Index>*>(scratch);
  if (!scratch || scratchBytes < sizeof(HalfEdge<Index>) * 3 * nf)
  {
    owned = vtkDECParallel::NewLargeBuffer<HalfEdge<Index>>(3 * nf);
    halfEdgeSlots = owned.get();
  }
  HalfEdge<Index>* const halfEdges = halfEdgeSlots;
  vtkDECParallel::LargeVector<vtkIdType> bucket;
  vtkDECParallel::CountingSort(3 * nf, nv, smallerEnd, bucket, [&](vtkIdType h, vtkIdType slot) {
    const auto& tri = core.Triangles[h / 3];
    const int k = static_cast<int>(h % 3);
    const vtkIdType a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
    halfEdges[slot] = { static_cast<Index>(std::max(a, b)),
      static_cast<Index>(2 * h + (a < b ? 1 : 0)) };
  });
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      // Stable: half-edges of one edge stay in corner (hence triangle) order. Insertion sort
      // for the usual few entries, a merge sort for a high-valence vertex (no O(n^2)).
      HalfEdge<Index>* first = halfEdges + bucket[v];
      HalfEdge<Index>* last = halfEdges + bucket[v + 1];
      if (last - first < 2)
      {
        continue; // also keeps pointer arithmetic off an empty (null) table
      }
      if (last - first > 32)
      {
        std::stable_sort(first, last,
          [](const HalfEdge<Index>& x, const HalfEdge<Index>& y) { return x.Other < y.Other; });
        continue;
      }
      for (HalfEdge<Index>* i = first + 1; i < last; ++i)
      {
        const HalfEdge<Index> moving = *i;
        HalfEdge<Index>* j = i;
        for (; j > first && (j - 1)->Other > moving.Other; --j)
        {
          *j = *(j - 1);
        }
        *j = moving;
      }
    }
  });

  // Edges are numbered in (smaller end, larger end) order: count each bucket's distinct ends,
  // then every bucket writes its own edges and half-edge slots (each slot is written once).
  vtkDECParallel::LargeVector<vtkIdType> firstEdge(nv + 1, 0);
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      vtkIdType distinct = 0;
      for (vtkIdType h = bucket[v]; h < bucket[v + 1]; ++h)
      {
        distinct += h == bucket[v] || halfEdges[h].Other != halfEdges[h - 1].Other ? 1 : 0;
      }
      firstEdge[v + 1] = distinct;
    }
  });
  std::partial_sum(firstEdge.begin(), firstEdge.end(), firstEdge.begin());
  const vtkIdType ne = firstEdge[nv];
  vtkDECParallel::ReserveLarge(core.TriangleEdges, nf);
  core.TriangleEdges.resize(nf);
  vtkDECParallel::ReserveLarge(core.TriangleEdgeSigns, nf);
  core.TriangleEdgeSigns.resize(nf);
  vtkDECParallel::ReserveLarge(core.EdgeTriangles, 3 * nf);
  core.EdgeTriangles.resize(3 * nf);
  core.EdgeTriangleOffsets.clear();
  vtkDECParallel::ReserveLarge(core.EdgeTriangleOffsets, ne + 1);
  core.EdgeTriangleOffsets.resize(ne + 1);
  core.Edges.clear();
  vtkDECParallel::ReserveLarge(core.Edges, ne);
  core.Edges.resize(ne);
  vtkDECParallel::ReserveLarge(core.EdgeHasOrientationConflict, ne);
  core.EdgeHasOrientationConflict.assign(ne, 0);
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      vtkIdType e = firstEdge[v] - 1;
      int forward = 0, backward = 0; // half-edges of edge e along and against (i, j)
      for (vtkIdType h = bucket[v]; h < bucket[v + 1]; ++h)
      {
        if (h == bucket[v] || halfEdges[h].Other != halfEdges[h - 1].Other)
        {
          if (e >= firstEdge[v])
          {
            core.EdgeHasOrientationConflict[e] = forward > 1 || backward > 1 ? 1 : 0;
          }
          ++e;
          forward = backward = 0;
          core.EdgeTriangleOffsets[e] = h;
          core.Edges[e] = { static_cast<vtkDECComplexPrivate::Index>(v),
            static_cast<vtkDECComplexPrivate::Index>(halfEdges[h].Other) };
        }
        const vtkIdType corner = halfEdges[h].Code / 2;
        const bool along = halfEdges[h].Code % 2 == 1;
        const vtkIdType t = corner / 3;
        const int k = static_cast<int>(corner % 3);
        core.TriangleEdges[t][k] = e;
        core.TriangleEdgeSigns[t][k] = along ? 1 : -1;
        core.EdgeTriangles[h] = t;
        (along ? forward : backward)++;
      }
      if (e >= firstEdge[v])
      {
        core.EdgeHasOrientationConflict[e] = forward > 1 || backward > 1 ? 1 : 0;
      }
    }
  });
  core.EdgeTriangleOffsets[ne] = 3 * nf;

  core.VertexIsReferenced.assign(nv, 0);
  core.VertexIsBoundary.assign(nv, 0);
  for (const auto& tri : core.Triangles)
  {
    core.VertexIsReferenced[tri[0]] = core.VertexIsReferenced[tri[1]] =
      core.VertexIsReferenced[tri[2]] = 1;
  }
  core.NumberOfReferencedVertices =
    std::count(core.VertexIsReferenced.begin(), core.VertexIsReferenced.end(), 1);
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    const vtkIdType degree = core.EdgeDegree(e);
    if (degree == 1)
    {
      ++core.NumberOfBoundaryEdges;
      core.VertexIsBoundary[core.Edges[e][0]] = core.VertexIsBoundary[core.Edges[e][1]] = 1;
    }
    else if (degree > 2)
    {
      if (core.NumberOfNonManifoldEdges++ == 0)
      {
        core.FirstNonManifoldEdge = e;
      }
    }
  }
}
}

void vtkDECComplexPrivate::BuildEdges(bool wideIndices, void* scratch, std::size_t scratchBytes)
{
  constexpr vtkIdType narrow = std::numeric_limits<std::int32_t>::max();
  if (!wideIndices && 6 * this->NumberOfTriangles() + 1 < narrow && this->NumberOfVertices < narrow)
  {
    BuildEdgeTables<std::int32_t>(*this, scratch, scratchBytes);
  }
  else
  {
    BuildEdgeTables<vtkIdType>(*this, scratch, scratchBytes);
  }
}

void vtkDECComplexPrivate::Reset()
{
  this->ResetVolume();
  this->NumberOfVertices = 0;
  this->CellOffset = 0;
  this->LengthScale = 1.0;
  this->InverseLengthScale = 1.0;
  this->Triangles.clear();
  this->Edges.clear();
  this->TriangleEdges.clear();
  this->TriangleEdgeSigns.clear();
  this->EdgeTriangleOffsets.assign(1, 0);
  this->EdgeTriangles.clear();
  this->EdgeHasOrientationConflict.clear();
  this->Points.clear();
  this->VertexIsReferenced.clear();
  this->VertexIsBoundary.clear();
  this->NumberOfReferencedVertices = 0;
  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->FirstNonManifoldEdge = -1;
  this->EdgeLengthsCache.clear();
  this->TriangleAreasCache.clear();
  this->CornerAnglesCache.clear();
  this->CornerCotangentsCache.clear();
  this->MixedAreasCache.clear();
  for (int i = 0; i < 3; ++i)
  {
    this->DualPointsCache[i].clear();
    this->DualLengthsCache[i].clear();
    this->DualAreasCache[i].clear();
  }
  this->D0Cache.reset();
  this->D1Cache.reset();
  this->DegenerateCount = -1;
  this->FirstDegenerate = -1;
  this->BoundaryLoops = -1;
  this->ComponentsCache.clear();
  this->ComponentCount = -1;
  this->DegenerateFlagsCache.clear();
  this->DefectsCache.reset();
  this->AngleDefectsCache.clear();
  this->IntrinsicCache.reset();
  this->PlainCache.reset();
}

vtkIdType vtkDECComplexPrivate::NumberOfBoundaryLoops()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->BoundaryLoops < 0 && this->NumberOfBoundaryEdges == 0)
  {
    this->BoundaryLoops = 0; // a closed surface: no table to build
  }
  if (this->BoundaryLoops < 0)
  {
    // Components of the graph of boundary edges (a loop through a bow-tie
    // vertex counts once, as in SOURCES.md of the shared test meshes).
    vtkDECParitySets sets(this->NumberOfVertices);
    vtkIdType loops = 0;
    std::vector<unsigned char> onBoundary(this->NumberOfVertices, 0);
    for (vtkIdType e = 0; e < this->NumberOfEdges(); ++e)
    {
      if (this->EdgeDegree(e) == 1)
      {
        for (vtkIdType v : this->Edges[e])
        {
          if (!onBoundary[v])
          {
            onBoundary[v] = 1;
            ++loops;
          }
        }
        if (sets.Union(this->Edges[e][0], this->Edges[e][1], 0) == 1)
        {
          --loops;
        }
      }
    }
    this->BoundaryLoops = loops;
  }
  return this->BoundaryLoops;
}

const std::vector<vtkIdType>& vtkDECComplexPrivate::VertexComponents()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->ComponentCount < 0)
  {
    vtkDECParitySets sets(this->NumberOfVertices);
    for (const auto& edge : this->Edges)
    {
      sets.Union(edge[0], edge[1], 0);
    }
    // Number components in the order of their smallest vertex.
    auto& component = this->ComponentsCache;
    vtkDECParallel::ReserveLarge(component, this->NumberOfVertices);
    component.assign(this->NumberOfVertices, -1);
    vtkDECParallel::LargeVector<vtkIdType> label(this->NumberOfVertices, -1);
    vtkIdType count = 0;
    for (vtkIdType v = 0; v < this->NumberOfVertices; ++v)
    {
      if (this->VertexIsReferenced[v])
      {
        vtkIdType& rootLabel = label[sets.Find(v)];
        if (rootLabel < 0)
        {
          rootLabel = count++;
        }
        component[v] = rootLabel;
      }
    }
    this->ComponentCount = count;
  }
  return this->ComponentsCache;
}

vtkIdType vtkDECComplexPrivate::NumberOfComponents()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  this->VertexComponents();
  return this->ComponentCount;
}

namespace
{
using Defects = vtkDECComplexPrivate::Defects;

/// Count the edges whose triangles cross them the same way (two forward or two backward),
/// which the complex flagged when it made its edges.
void FindOrientationConflicts(const vtkDECComplexPrivate& core, Defects& defects)
{
  const auto& conflict = core.EdgeHasOrientationConflict;
  const auto first = std::find(conflict.begin(), conflict.end(), 1);
  if (first != conflict.end())
  {
    defects.FirstOrientationConflict = static_cast<vtkIdType>(first - conflict.begin());
    defects.OrientationConflicts = std::count(first, conflict.end(), 1);
  }
}

/**
 * Fans around each vertex: the triangles at v, joined where they share an edge at v (i.e. the
 * other end w of that edge), are one fan; a vertex with two or more fans is a bow tie. Corners
 * are grouped by vertex with a counting sort that carries each corner's two other vertices,
 * so each vertex then reads its own few corners in one run (no random read per corner) and
 * joins them locally (by shared w): O(F).
 */
void FindBowTies(const vtkDECComplexPrivate& core, std::vector<unsigned char>& bowTie)
{
  using Index = vtkDECComplexPrivate::Index;
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType nf = core.NumberOfTriangles();
  // Slot s of vertex v's run: the other two vertices of one corner at v (every slot is written).
  auto others = vtkDECParallel::NewLargeBuffer<std::array<Index, 2>>(3 * nf);
  vtkDECParallel::LargeVector<vtkIdType> start;
  vtkDECParallel::CountingSort(
    3 * nf, nv, [&core](vtkIdType corner) { return core.Triangles[corner / 3][corner % 3]; },
    start,
    [&](vtkIdType corner, vtkIdType slot) {
      const auto& tri = core.Triangles[corner / 3];
      const int k = static_cast<int>(corner % 3);
      others[slot] = { tri[(k + 1) % 3], tri[(k + 2) % 3] };
    });
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    std::vector<std::array<vtkIdType, 2>> ends; // (other end w, corner index), large fans
    std::vector<int> parent;
    for (vtkIdType v = begin; v < end; ++v)
    {
      const vtkIdType c = start[v + 1] - start[v];
      if (c < 2)
      {
        continue;
      }
      parent.resize(c);
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&parent](int x) {
        while (parent[x] != x)
        {
          x = parent[x] = parent[parent[x]];
        }
        return x;
      };
      int fans = static_cast<int>(c);
      auto join = [&](int i, int j) {
        const int ri = find(i), rj = find(j);
        if (ri != rj)
        {
          parent[std::max(ri, rj)] = std::min(ri, rj);
          --fans;
        }
      };
      if (c <= 16)
      {
        // The usual few corners: compare every pair of ends (corner i has ends 2i, 2i + 1).
        Index w[32];
        for (vtkIdType i = 0; i < c; ++i)
        {
          w[2 * i] = others[start[v] + i][0];
          w[2 * i + 1] = others[start[v] + i][1];
        }
        for (int i = 0; i < 2 * c; ++i)
        {
          for (int j = i + 1; j < 2 * c; ++j)
          {
            if (w[i] == w[j])
            {
              join(i / 2, j / 2);
            }
          }
        }
      }
      else
      {
        ends.resize(2 * c);
        for (vtkIdType i = 0; i < c; ++i)
        {
          const auto& pair = others[start[v] + i];
          ends[2 * i] = { pair[0], i };
          ends[2 * i + 1] = { pair[1], i };
        }
        std::sort(ends.begin(), ends.end());
        for (vtkIdType i = 1; i < 2 * c; ++i)
        {
          if (ends[i][0] == ends[i - 1][0])
          {
            join(static_cast<int>(ends[i][1]), static_cast<int>(ends[i - 1][1]));
          }
        }
      }
      bowTie[v] = fans > 1 ? 1 : 0;
    }
  });
}

/// Triangles with the vertex set of a lower-numbered one.
void FindDuplicateTriangles(const vtkDECComplexPrivate& core, Defects& defects)
{
  // Such triangles have the same three edges, so they meet on their smallest edge with the
  // same opposite corner: triangle t is a duplicate when a lower-numbered triangle of its
  // smallest edge has t's corner opposite it (edges list their triangles in ascending order).
  // O(F), no sort; the other triangles of an ordinary edge are one, half of them lower.
  std::mutex merge;
  vtkDECParallel::For(0, core.NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
    vtkIdType count = 0, first = -1;
    for (vtkIdType t = begin; t < end; ++t)
    {
      const auto& te = core.TriangleEdges[t];
      const int k = te[0] < te[1] ? (te[0] < te[2] ? 0 : 2) : (te[1] < te[2] ? 1 : 2);
      const vtkIdType e = te[k];
      const vtkIdType opposite = core.Triangles[t][k];
      for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
      {
        const vtkIdType u = core.EdgeTriangles[h];
        if (u >= t)
        {
          break;
        }
        if (core.Triangles[u][core.EdgeSlot(u, e)] == opposite)
        {
          first = first < 0 ? t : first; // ranges ascend: the first found is the lowest
          ++count;
          break;
        }
      }
    }
    if (count > 0)
    {
      std::lock_guard<std::mutex> lock(merge); // a sum and a minimum: any order gives the same
      defects.DuplicateTriangles += count;
      defects.FirstDuplicateTriangle = defects.FirstDuplicateTriangle < 0
        ? first
        : std::min(defects.FirstDuplicateTriangle, first);
    }
  });
}
}

const vtkDECComplexPrivate::Defects& vtkDECComplexPrivate::MeshDefects()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->DefectsCache)
  {
    return *this->DefectsCache;
  }
  auto defects = std::unique_ptr<Defects>(new Defects);
  const vtkIdType nv = this->NumberOfVertices;
  const vtkIdType nf = this->NumberOfTriangles();
  FindOrientationConflicts(*this, *defects);

  defects->VertexIsNonManifold.assign(nv, 0);
  FindBowTies(*this, defects->VertexIsNonManifold);
  const auto firstBowTie =
    std::find(defects->VertexIsNonManifold.begin(), defects->VertexIsNonManifold.end(), 1);
  if (firstBowTie != defects->VertexIsNonManifold.end())
  {
    defects->FirstNonManifoldVertex =
      static_cast<vtkIdType>(firstBowTie - defects->VertexIsNonManifold.begin());
    defects->NonManifoldVertices = std::count(firstBowTie, defects->VertexIsNonManifold.end(), 1);
  }

  const std::vector<vtkIdType>& component = this->VertexComponents();
  defects->ComponentIsOrientable.assign(this->NumberOfComponents(), 1);
  if (defects->OrientationConflicts > 0)
  {
    // Flips: parity(t1) xor parity(t2) = (s1 == s2) across an edge with two triangles; a
    // contradiction makes the component non-orientable. Without a conflict every relation
    // says "same parity", which nothing can contradict.
    vtkDECParitySets flips(nf);
    for (vtkIdType e = 0; e < this->NumberOfEdges(); ++e)
    {
      if (this->EdgeDegree(e) == 2)
      {
        const vtkIdType h0 = this->EdgeTriangleOffsets[e];
        const vtkIdType s = this->EdgeTriangles[h0], t = this->EdgeTriangles[h0 + 1];
        flips.Union(s, t, this->EdgeSign(s, e) == this->EdgeSign(t, e) ? 1 : 0);
      }
    }
    for (vtkIdType t = 0; t < nf; ++t)
    {
      unsigned char& orientable = defects->ComponentIsOrientable[component[this->Triangles[t][0]]];
      if (orientable && flips.IsOdd(t))
      {
        orientable = 0;
        if (defects->NonOrientableComponents++ == 0)
        {
          defects->FirstNonOrientableTriangle = t;
        }
      }
    }
  }
  defects->ReferencedPoints = this->NumberOfReferencedVertices;
  if (nf >= 16 && 2 * this->NumberOfComponents() >= nf)
  {
    // Pieces of one or two triangles (a soup of triangles, or of quads split in two): count
    // the points that share a position. Tiny meshes are left alone: a few separate triangles
    // with shared corners are made on purpose (DEC Prepare Mesh's non-manifold split).
    std::vector<vtkIdType> order;
    order.reserve(static_cast<std::size_t>(defects->ReferencedPoints));
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (this->VertexIsReferenced[v])
      {
        order.push_back(v);
      }
    }
    auto position = [this](vtkIdType v) {
      const double* p = this->Point(v);
      return std::array<double, 3>{ p[0], p[1], p[2] };
    };
    vtkSMPTools::Sort(order.begin(), order.end(),
      [&position](vtkIdType a, vtkIdType b) { return position(a) < position(b); });
    for (std::size_t k = 0; k < order.size();)
    {
      std::size_t end = k + 1;
      while (end < order.size() && position(order[end]) == position(order[k]))
      {
        ++end;
      }
      defects->CoincidentPoints += end - k > 1 ? static_cast<vtkIdType>(end - k) : 0;
      k = end;
    }
  }
  FindDuplicateTriangles(*this, *defects);
  this->DefectsCache = std::move(defects);
  return *this->DefectsCache;
}

const std::vector<double>& vtkDECComplexPrivate::EdgeLengths()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& lengths = this->EdgeLengthsCache;
  if (lengths.size() != this->Edges.size())
  {
    vtkDECParallel::ReserveLarge(lengths, this->Edges.size());
    lengths.resize(this->Edges.size());
    vtkDECParallel::For(0, this->NumberOfEdges(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType e = begin; e < end; ++e)
      {
        if (e + vtkDECParallel::PrefetchDistance < end)
        {
          this->PrefetchPoint(this->Edges[e + vtkDECParallel::PrefetchDistance][1]);
        }
        lengths[e] = this->Distance(this->Point(this->Edges[e][0]), this->Point(this->Edges[e][1]));
      }
    });
  }
  return lengths;
}

const std::vector<double>& vtkDECComplexPrivate::TriangleAreas()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& areas = this->TriangleAreasCache;
  if (areas.size() != this->Triangles.size())
  {
    vtkDECParallel::ReserveLarge(areas, this->Triangles.size());
    areas.resize(this->Triangles.size());
    vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        this->PrefetchTrianglePoints(t + vtkDECParallel::PrefetchDistance, end);
        const auto& tri = this->Triangles[t];
        areas[t] =
          this->TriangleArea(this->Point(tri[0]), this->Point(tri[1]), this->Point(tri[2]));
      }
    });
  }
  return areas;
}

double vtkDECComplexPrivate::Distance(const double* a, const double* b) const
{
  double d[3];
  this->UnitDifference(a, b, d);
  return vtkMath::Norm(d) * this->LengthScale;
}

double vtkDECComplexPrivate::TriangleArea(const double* a, const double* b, const double* c) const
{
  double u[3], w[3], n[3];
  this->UnitDifference(a, b, u);
  this->UnitDifference(a, c, w);
  vtkMath::Cross(u, w, n);
  return 0.5 * vtkMath::Norm(n) * this->LengthScale * this->LengthScale;
}

namespace
{
/**
 * Fill values[3t .. 3t + 2] with f(cosines, sine, largest, values + 3t) for every triangle t:
 * cosines[k] = u . w and sine = |u x w|, where u and w are the two edges leaving corner k (at
 * unit scale: angles and cotangents do not depend on the scale), and largest is the corner
 * opposite the longest edge, whose angle is the largest. |u x w| is twice the area, the same
 * at every corner: it is computed once, from the two shorter edges (at the largest corner),
 * whose cross product has the least cancellation, so needles' small angles keep their
 * relative accuracy.
 */
template <typename Function>
void FillCornerValues(const vtkDECComplexPrivate& core, std::vector<double>& values, Function f)
{
  vtkDECParallel::ReserveLarge(values, 3 * core.Triangles.size());
  values.resize(3 * core.Triangles.size());
  vtkDECParallel::For(0, core.NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      core.PrefetchTrianglePoints(t + vtkDECParallel::PrefetchDistance, end);
      const auto& tri = core.Triangles[t];
      double edge[3][3]; // edge k: from corner k + 1 to corner k + 2 (opposite corner k)
      double squared[3];
      for (int k = 0; k < 3; ++k)
      {
        core.UnitDifference(core.Point(tri[(k + 1) % 3]), core.Point(tri[(k + 2) % 3]), edge[k]);
        squared[k] = vtkMath::Dot(edge[k], edge[k]);
      }
      const int largest = squared[0] >= squared[1] ? (squared[0] >= squared[2] ? 0 : 2)
                                                   : (squared[1] >= squared[2] ? 1 : 2);
      double n[3];
      vtkMath::Cross(edge[(largest + 1) % 3], edge[(largest + 2) % 3], n);
      const double sine = vtkMath::Norm(n);
      double cosines[3];
      for (int k = 0; k < 3; ++k)
      {
        // The edges leaving corner k are edge k + 2 and -(edge k + 1).
        cosines[k] = -vtkMath::Dot(edge[(k + 1) % 3], edge[(k + 2) % 3]);
      }
      f(cosines, sine, largest, values.data() + 3 * t);
    }
  });
}
}

const std::vector<double>& vtkDECComplexPrivate::CornerAngles()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->CornerAnglesCache.size() != 3 * this->Triangles.size())
  {
    // atan2 (vtkDECCornerAngle) is accurate for needles and for angles near pi. The largest
    // angle (at least pi/3, so its absolute error is a relative one) is pi minus the other
    // two: one arctangent fewer per triangle, and the three sum to pi.
    const double pi = 3.14159265358979323846;
    FillCornerValues(*this, this->CornerAnglesCache,
      [pi](const double* cosines, double sine, int largest, double* angles) {
        const int k1 = (largest + 1) % 3, k2 = (largest + 2) % 3;
        angles[k1] = vtkDECCornerAngle(sine, cosines[k1]);
        angles[k2] = vtkDECCornerAngle(sine, cosines[k2]);
        angles[largest] = pi - angles[k1] - angles[k2];
      });
    // Coincident corners (distinct ids, one point) have no angle: give the
    // triangle the limit of a needle, pi/2 at each of the two coincident
    // corners and 0 at the third (pi/3 each when all three coincide), so every
    // triangle's angles sum to pi and Gauss-Bonnet stays exact. Such a corner's
    // sine and cosine are both 0, which atan2 turns into 0: only triangles with a 0 are
    // checked.
    auto& angles = this->CornerAnglesCache;
    vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (angles[3 * t] != 0.0 && angles[3 * t + 1] != 0.0 && angles[3 * t + 2] != 0.0)
        {
          continue;
        }
        const auto& tri = this->Triangles[t];
        bool coincident[3]; // edge k, opposite corner k, has zero length
        int count = 0;
        for (int k = 0; k < 3; ++k)
        {
          const double* p = this->Point(tri[(k + 1) % 3]);
          const double* q = this->Point(tri[(k + 2) % 3]);
          coincident[k] = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
          count += coincident[k] ? 1 : 0;
        }
        if (count == 0)
        {
          continue;
        }
        for (int k = 0; k < 3; ++k)
        {
          angles[3 * t + k] = count == 3 ? pi / 3.0 : (coincident[k] ? 0.0 : 0.5 * pi);
        }
      }
    });
  }
  return this->CornerAnglesCache;
}

const std::vector<double>& vtkDECComplexPrivate::CornerCotangents()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->CornerCotangentsCache.size() != 3 * this->Triangles.size())
  {
    FillCornerValues(*this, this->CornerCotangentsCache,
      [](const double* cosines, double sine, int, double* cotangents) {
        for (int k = 0; k < 3; ++k)
        {
          cotangents[k] = cosines[k] / sine;
        }
      });
  }
  return this->CornerCotangentsCache;
}

const std::vector<double>& vtkDECComplexPrivate::VertexAngleDefects()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& defect = this->AngleDefectsCache;
  if (defect.size() == static_cast<std::size_t>(this->NumberOfVertices))
  {
    return defect;
  }
  const auto& angles = this->CornerAngles();
  const double pi = 3.14159265358979323846;
  defect.assign(this->NumberOfVertices, 0.0);
  for (vtkIdType v = 0; v < this->NumberOfVertices; ++v)
  {
    defect[v] = this->VertexIsReferenced[v] ? 2.0 * pi : 0.0;
  }
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    this->PrefetchCornerScatter(t + vtkDECParallel::PrefetchDistance, nullptr, defect.data());
    for (int k = 0; k < 3; ++k)
    {
      defect[this->Triangles[t][k]] -= angles[3 * t + k];
    }
  }
  // (pi/2)(2 - m_e) per incident edge with m_e triangles: pi at ordinary
  // boundary vertices, 0 inside, and Gauss-Bonnet exact everywhere (nothing to add when every
  // edge has two triangles).
  const bool everyEdgeInterior =
    this->NumberOfBoundaryEdges == 0 && this->NumberOfNonManifoldEdges == 0;
  for (vtkIdType e = 0; !everyEdgeInterior && e < this->NumberOfEdges(); ++e)
  {
    const double correction = 0.5 * pi * (2.0 - static_cast<double>(this->EdgeDegree(e)));
    if (correction != 0.0)
    {
      defect[this->Edges[e][0]] -= correction;
      defect[this->Edges[e][1]] -= correction;
    }
  }
  return defect;
}

std::shared_ptr<const vtkDECIntrinsicTriangulation>
vtkDECComplexPrivate::IntrinsicDelaunayTriangulation()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (!this->IntrinsicCache)
  {
    auto triangulation = std::make_shared<vtkDECIntrinsicTriangulation>();
    triangulation->Build(*this, /*flip=*/true);
    this->IntrinsicCache = std::move(triangulation);
  }
  return this->IntrinsicCache;
}

std::shared_ptr<const vtkDECIntrinsicTriangulation> vtkDECComplexPrivate::PlainTriangulation()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (!this->PlainCache)
  {
    auto triangulation = std::make_shared<vtkDECIntrinsicTriangulation>();
    triangulation->Build(*this, /*flip=*/false);
    this->PlainCache = std::move(triangulation);
  }
  return this->PlainCache;
}

vtkIdType vtkDECComplexPrivate::NumberOfDegenerateTriangles()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->DegenerateCount < 0)
  {
    const auto& flags = this->TriangleIsDegenerate();
    const auto first = std::find(flags.begin(), flags.end(), 1);
    this->FirstDegenerate = first == flags.end() ? -1 : static_cast<vtkIdType>(first - flags.begin());
    this->DegenerateCount = std::count(first, flags.end(), 1);
  }
  return this->DegenerateCount;
}

vtkIdType vtkDECComplexPrivate::FirstDegenerateTriangle()
{
  this->NumberOfDegenerateTriangles();
  return this->FirstDegenerate;
}

const std::vector<unsigned char>& vtkDECComplexPrivate::TriangleIsDegenerate()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& flags = this->DegenerateFlagsCache;
  if (flags.size() != this->Triangles.size())
  {
    const auto& areas = this->TriangleAreas();
    const double scale2 = this->LengthScale * this->LengthScale;
    vtkDECParallel::ReserveLarge(flags, this->Triangles.size());
    flags.resize(this->Triangles.size());
    vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        this->PrefetchTrianglePoints(t + vtkDECParallel::PrefetchDistance, end);
        // Zero area relative to the triangle's own size (its longest side squared, from its
        // points at unit scale: no edge table needed), so the test is scale free.
        const auto& tri = this->Triangles[t];
        double longest2 = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          double d[3];
          this->UnitDifference(this->Point(tri[(k + 1) % 3]), this->Point(tri[(k + 2) % 3]), d);
          longest2 = std::max(longest2, vtkMath::Dot(d, d));
        }
        flags[t] = !(2.0 * areas[t] > 1e-12 * (longest2 * scale2)) ? 1 : 0;
      }
    });
  }
  return flags;
}

const std::vector<double>& vtkDECComplexPrivate::TriangleDualPoints(int dualType)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  dualType = std::min(std::max(dualType, 0), 2);
  auto& centers = this->DualPointsCache[dualType];
  if (centers.size() == 3 * this->Triangles.size())
  {
    return centers;
  }
  vtkDECParallel::ReserveLarge(centers, 3 * this->Triangles.size());
  centers.resize(3 * this->Triangles.size());
  vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      this->TriangleDualPoint(t, dualType, centers.data() + 3 * t);
    }
  });
  return centers;
}

void vtkDECComplexPrivate::TriangleDualPoint(vtkIdType t, int dualType, double center[3]) const
{
  const auto& tri = this->Triangles[t];
  const double* a = this->Point(tri[0]);
  const double* b = this->Point(tri[1]);
  const double* c = this->Point(tri[2]);
  if (dualType == vtkDECComplex::Circumcentric)
  {
    // At unit scale: n2 is a fourth power of the lengths.
    double ab[3], ac[3], n[3], t1[3], t2[3];
    this->UnitDifference(a, b, ab);
    this->UnitDifference(a, c, ac);
    vtkMath::Cross(ab, ac, n);
    const double n2 = vtkMath::Dot(n, n);
    vtkMath::Cross(n, ab, t1); // points into the triangle from ab
    vtkMath::Cross(ac, n, t2);
    const double sab = vtkMath::Dot(ab, ab), sac = vtkMath::Dot(ac, ac);
    for (int i = 0; i < 3; ++i)
    {
      center[i] = a[i] + (sac * t1[i] + sab * t2[i]) / (2.0 * n2) * this->LengthScale;
    }
  }
  else if (dualType == vtkDECComplex::Incentric)
  {
    // The side lengths opposite each corner (EdgeLengths' values: the distance is symmetric).
    const double w0 = this->Distance(b, c), w1 = this->Distance(a, c), w2 = this->Distance(a, b);
    const double sum = w0 + w1 + w2;
    for (int i = 0; i < 3; ++i)
    {
      // Three coincident points: the incenter is that point (the barycenter).
      center[i] = sum > 0.0 ? (w0 / sum) * a[i] + (w1 / sum) * b[i] + (w2 / sum) * c[i]
                            : (a[i] + b[i] + c[i]) / 3.0;
    }
  }
  else
  {
    for (int i = 0; i < 3; ++i)
    {
      center[i] = (a[i] + b[i] + c[i]) / 3.0;
    }
  }
}

const std::vector<double>& vtkDECComplexPrivate::EdgeDualLengths(int dualType)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  dualType = std::min(std::max(dualType, 0), 2);
  auto& dual = this->DualLengthsCache[dualType];
  if (dual.size() == this->Edges.size())
  {
    return dual;
  }
  const auto& lengths = this->EdgeLengths();
  const std::vector<double>* cots =
    dualType == vtkDECComplex::Circumcentric ? &this->CornerCotangents() : nullptr;
  const std::vector<double>* centers =
    dualType == vtkDECComplex::Circumcentric ? nullptr : &this->TriangleDualPoints(dualType);
  vtkDECParallel::ReserveLarge(dual, this->Edges.size());
  dual.resize(this->Edges.size());
  // Gather per edge over its incident triangles (CSR), so the loop is parallel.
  vtkDECParallel::For(0, this->NumberOfEdges(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      const vtkIdType ahead = e + vtkDECParallel::PrefetchDistance;
      if (ahead < end)
      {
        // The edge's triangles' slots and values (edges run in vertex order, triangles not).
        for (vtkIdType h = this->EdgeTriangleOffsets[ahead];
             h < this->EdgeTriangleOffsets[ahead + 1]; ++h)
        {
          const vtkIdType t = this->EdgeTriangles[h];
          vtkDECParallel::Prefetch(&this->TriangleEdges[t]);
          vtkDECParallel::Prefetch(cots ? &(*cots)[3 * t] : centers->data() + 3 * t);
        }
        this->PrefetchPoint(this->Edges[ahead][1]);
      }
      double sum = 0.0;
      double mid[3];
      const double* p = this->Point(this->Edges[e][0]);
      const double* q = this->Point(this->Edges[e][1]);
      for (int i = 0; i < 3; ++i)
      {
        mid[i] = 0.5 * (p[i] + q[i]);
      }
      for (vtkIdType h = this->EdgeTriangleOffsets[e]; h < this->EdgeTriangleOffsets[e + 1]; ++h)
      {
        const vtkIdType t = this->EdgeTriangles[h];
        if (cots)
        {
          sum += 0.5 * lengths[e] * (*cots)[3 * t + this->EdgeSlot(t, e)];
        }
        else
        {
          sum += this->Distance(centers->data() + 3 * t, mid);
        }
      }
      dual[e] = sum;
    }
  });
  return dual;
}

const std::vector<double>& vtkDECComplexPrivate::VertexDualAreas(int dualType)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  dualType = std::min(std::max(dualType, 0), 2);
  auto& areas = this->DualAreasCache[dualType];
  if (areas.size() == static_cast<std::size_t>(this->NumberOfVertices))
  {
    return areas;
  }
  const auto& triangleAreas = this->TriangleAreas();
  if (dualType == vtkDECComplex::Barycentric)
  {
    // A third of each triangle to each corner, in triangle order.
    vtkDECParallel::ReserveLarge(areas, this->NumberOfVertices);
    areas.assign(this->NumberOfVertices, 0.0);
    for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
    {
      this->PrefetchCornerScatter(t + vtkDECParallel::PrefetchDistance, nullptr, areas.data());
      const double third = triangleAreas[t] / 3.0;
      for (vtkIdType v : this->Triangles[t])
      {
        areas[v] += third;
      }
    }
    return areas;
  }
  if (dualType == vtkDECComplex::Circumcentric)
  {
    // Voronoi areas, a few products per corner: computed in the scatter itself, in triangle
    // order (a per-corner table first would cost more memory traffic than it saves).
    const auto& cots = this->CornerCotangents();
    const auto& lengths = this->EdgeLengths();
    vtkDECParallel::ReserveLarge(areas, this->NumberOfVertices);
    areas.assign(this->NumberOfVertices, 0.0);
    for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
    {
      this->PrefetchCornerScatter(
        t + vtkDECParallel::PrefetchDistance, lengths.data(), areas.data());
      const auto& tri = this->Triangles[t];
      const auto& te = this->TriangleEdges[t];
      for (int k = 0; k < 3; ++k)
      {
        // Edges (k,k1) and (k,k2) are opposite corners k2 and k1.
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        const double l2 = lengths[te[k2]], l1 = lengths[te[k1]];
        areas[tri[k]] += (l2 * l2 * cots[3 * t + k2] + l1 * l1 * cots[3 * t + k1]) / 8.0;
      }
    }
    return areas;
  }
  // Incentric: two triangles per corner, in parallel, then a serial scatter (no atomics).
  const auto& centers = this->TriangleDualPoints(dualType);
  std::vector<double> corner;
  vtkDECParallel::ReserveLarge(corner, 3 * this->Triangles.size());
  corner.resize(3 * this->Triangles.size());
  vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      const auto& tri = this->Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        const double* v = this->Point(tri[k]);
        const double* c = centers.data() + 3 * t;
        double m1[3], m2[3];
        for (int i = 0; i < 3; ++i)
        {
          m1[i] = 0.5 * (v[i] + this->Point(tri[k1])[i]);
          m2[i] = 0.5 * (v[i] + this->Point(tri[k2])[i]);
        }
        corner[3 * t + k] = this->TriangleArea(v, m1, c) + this->TriangleArea(v, c, m2);
      }
    }
  });
  vtkDECParallel::ReserveLarge(areas, this->NumberOfVertices);
  areas.assign(this->NumberOfVertices, 0.0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      areas[this->Triangles[t][k]] += corner[3 * t + k];
    }
  }
  return areas;
}

const std::vector<double>& vtkDECComplexPrivate::VertexMixedAreas()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& areas = this->MixedAreasCache;
  if (areas.size() == static_cast<std::size_t>(this->NumberOfVertices))
  {
    return areas;
  }
  const auto& triangleAreas = this->TriangleAreas();
  const auto& lengths = this->EdgeLengths();
  const auto& cots = this->CornerCotangents();
  vtkDECParallel::ReserveLarge(areas, this->NumberOfVertices);
  areas.assign(this->NumberOfVertices, 0.0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    this->PrefetchCornerScatter(
      t + vtkDECParallel::PrefetchDistance, lengths.data(), areas.data());
    const auto& tri = this->Triangles[t];
    const auto& te = this->TriangleEdges[t];
    const bool obtuse = cots[3 * t] < 0 || cots[3 * t + 1] < 0 || cots[3 * t + 2] < 0;
    for (int k = 0; k < 3; ++k)
    {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      double value;
      if (!obtuse)
      {
        const double l2 = lengths[te[k2]], l1 = lengths[te[k1]];
        value = (l2 * l2 * cots[3 * t + k2] + l1 * l1 * cots[3 * t + k1]) / 8.0;
      }
      else
      {
        value = triangleAreas[t] * (cots[3 * t + k] < 0 ? 0.5 : 0.25);
      }
      areas[tri[k]] += value;
    }
  }
  return areas;
}

vtkDECComplexPrivate::Vector vtkDECComplexPrivate::Star0(int dualType)
{
  const auto& areas = this->VertexDualAreas(dualType);
  return Eigen::Map<const Vector>(areas.data(), static_cast<Eigen::Index>(areas.size()));
}

vtkDECComplexPrivate::Vector vtkDECComplexPrivate::Star1(int dualType)
{
  const auto& dual = this->EdgeDualLengths(dualType);
  const auto& primal = this->EdgeLengths();
  Vector star(static_cast<Eigen::Index>(dual.size()));
  vtkDECParallel::AdviseHugePages(star.data(), sizeof(double) * dual.size());
  vtkDECParallel::For(0, this->NumberOfEdges(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      star[e] = dual[e] / primal[e];
    }
  });
  return star;
}

vtkDECComplexPrivate::Vector vtkDECComplexPrivate::Star2()
{
  const auto& areas = this->TriangleAreas();
  Vector star(static_cast<Eigen::Index>(areas.size()));
  vtkDECParallel::AdviseHugePages(star.data(), sizeof(double) * areas.size());
  vtkDECParallel::For(0, this->NumberOfTriangles(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      star[t] = 1.0 / areas[t];
    }
  });
  return star;
}

const vtkDECComplexPrivate::SparseMatrix& vtkDECComplexPrivate::D0()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (!this->D0Cache)
  {
    // Column v holds the edges at v, ascending (edge ids are in (i, j) order): -1 where v is
    // the edge's tail i, +1 where it is its head j. Written in place, in O(E).
    const vtkIdType ne = this->NumberOfEdges();
    this->D0Cache.reset(new SparseMatrix(ne, this->NumberOfVertices));
    SparseMatrix& d0 = *this->D0Cache;
    d0.resizeNonZeros(2 * ne);
    AdviseStorage(d0);
    int* outer = d0.outerIndexPtr();
    std::fill(outer, outer + this->NumberOfVertices + 1, 0);
    for (const auto& edge : this->Edges)
    {
      ++outer[edge[0] + 1];
      ++outer[edge[1] + 1];
    }
    std::partial_sum(outer, outer + this->NumberOfVertices + 1, outer);
    std::vector<int> cursor(outer, outer + this->NumberOfVertices);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      for (int end = 0; end < 2; ++end)
      {
        const int slot = cursor[this->Edges[e][end]]++;
        d0.innerIndexPtr()[slot] = static_cast<int>(e);
        d0.valuePtr()[slot] = end == 0 ? -1.0 : 1.0;
      }
    }
  }
  return *this->D0Cache;
}

const vtkDECComplexPrivate::SparseMatrix& vtkDECComplexPrivate::D1()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (!this->D1Cache)
  {
    // Column e holds the triangles at e: the edge-triangle table itself (ascending).
    const vtkIdType ne = this->NumberOfEdges();
    this->D1Cache.reset(new SparseMatrix(this->NumberOfTriangles(), ne));
    SparseMatrix& d1 = *this->D1Cache;
    d1.resizeNonZeros(static_cast<Eigen::Index>(this->EdgeTriangles.size()));
    AdviseStorage(d1);
    vtkDECParallel::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType e = begin; e < end; ++e)
      {
        d1.outerIndexPtr()[e] = static_cast<int>(this->EdgeTriangleOffsets[e]);
        for (vtkIdType h = this->EdgeTriangleOffsets[e]; h < this->EdgeTriangleOffsets[e + 1]; ++h)
        {
          const vtkIdType t = this->EdgeTriangles[h];
          d1.innerIndexPtr()[h] = static_cast<int>(t);
          d1.valuePtr()[h] = static_cast<double>(this->EdgeSign(t, e));
        }
      }
    });
    d1.outerIndexPtr()[ne] = static_cast<int>(this->EdgeTriangles.size());
  }
  return *this->D1Cache;
}

namespace
{
/**
 * sign * K(w), K the stiffness matrix of edge weights w, in compressed columns (its CSR form
 * too: it is symmetric). Column c: its neighbours below c, the diagonal, its neighbours above
 * c, each run ascending (edges come in (i, j) order). Written in place in O(E); the diagonal
 * sums w over the edges at c in edge order. `outer` has V + 1 slots; allocate(nnz) returns
 * the (indices, values) storage, not yet written. sign = -1 gives the Laplacian, the same
 * numbers as -K bit for bit (negation is exact).
 */
template <typename Index, typename Allocate>
void AssembleStiffness(
  const vtkDECComplexPrivate& core, const double* w, double sign, Index* outer, Allocate&& allocate)
{
  const vtkIdType nv = core.NumberOfVertices;
  std::vector<Index> below(nv, 0), degree(nv, 0);
  for (const auto& edge : core.Edges)
  {
    ++below[edge[1]];
    ++degree[edge[0]];
    ++degree[edge[1]];
  }
  outer[0] = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    outer[v + 1] = outer[v] + degree[v] + (degree[v] > 0 ? 1 : 0); // no entry at isolated points
  }
  Index* inner;
  double* value;
  std::tie(inner, value) = allocate(static_cast<vtkIdType>(outer[nv]));
  std::vector<Index> lowCursor(outer, outer + nv), highCursor(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (degree[v] > 0)
    {
      const Index diagonal = outer[v] + below[v];
      inner[diagonal] = static_cast<Index>(v);
      value[diagonal] = 0.0;
      highCursor[v] = diagonal + 1;
    }
  }
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    const vtkIdType i = core.Edges[e][0], j = core.Edges[e][1];
    const Index lower = lowCursor[j]++;  // row i < j of column j
    const Index upper = highCursor[i]++; // row j > i of column i
    const double weight = sign * w[e];
    inner[lower] = static_cast<Index>(i);
    inner[upper] = static_cast<Index>(j);
    value[lower] = value[upper] = -weight;
    value[outer[i] + below[i]] += weight;
    value[outer[j] + below[j]] += weight;
  }
}
}

vtkDECComplexPrivate::SparseMatrix vtkDECComplexPrivate::Stiffness(const Vector& w) const
{
  SparseMatrix k(this->NumberOfVertices, this->NumberOfVertices);
  AssembleStiffness(*this, w.data(), 1.0, k.outerIndexPtr(), [&k](vtkIdType nnz) {
    k.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    AdviseStorage(k);
    return std::make_pair(k.innerIndexPtr(), k.valuePtr());
  });
  return k;
}

//------------------------------------------------------------------------------
// Shared cache of complexes, keyed on the identity and modification time of
// the mesh's points and polys and on a fingerprint of their contents.
//------------------------------------------------------------------------------
namespace
{
/// Mixes 64-bit words into four independent lanes (the xxHash64 round), so a
/// fingerprint of a large array runs at memory speed.
class Fingerprinter
{
public:
  void Add(std::uint64_t word)
  {
    std::uint64_t& lane = this->Lanes[this->Next];
    lane = Rotate(lane + word * Prime2, 31) * Prime1;
    this->Next = (this->Next + 1) & 3;
    ++this->Count;
  }
  void AddBytes(const unsigned char* bytes, std::size_t size)
  {
    std::size_t i = 0;
    if (this->Next == 0)
    {
      // Four words per step, one per lane: the lanes' rounds run in parallel.
      for (; i + 32 <= size; i += 32)
      {
        std::uint64_t words[4];
        std::memcpy(words, bytes + i, 32);
        for (int k = 0; k < 4; ++k)
        {
          this->Lanes[k] = Rotate(this->Lanes[k] + words[k] * Prime2, 31) * Prime1;
        }
        this->Count += 4;
      }
    }
    for (; i + 8 <= size; i += 8)
    {
      std::uint64_t word;
      std::memcpy(&word, bytes + i, 8);
      this->Add(word);
    }
    std::uint64_t tail = 0;
    if (size > i)
    {
      std::memcpy(&tail, bytes + i, size - i);
    }
    this->Add(tail ^ (static_cast<std::uint64_t>(size) << 56));
  }
  /// Values of any array: its bytes when contiguous, its tuples otherwise.
  void AddArray(vtkDataArray* array)
  {
    if (!array)
    {
      this->Add(0);
      return;
    }
    const vtkIdType values = array->GetNumberOfValues();
    this->Add(static_cast<std::uint64_t>(array->GetDataType()));
    this->Add(static_cast<std::uint64_t>(values));
    if (array->HasStandardMemoryLayout())
    {
      this->AddBytes(static_cast<const unsigned char*>(array->GetVoidPointer(0)),
        static_cast<std::size_t>(values) * static_cast<std::size_t>(array->GetDataTypeSize()));
      return;
    }
    std::vector<double> tuple(static_cast<std::size_t>(std::max(array->GetNumberOfComponents(), 1)));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      array->GetTuple(i, tuple.data());
      this->AddBytes(reinterpret_cast<const unsigned char*>(tuple.data()), 8 * tuple.size());
    }
  }
  std::uint64_t Value() const
  {
    std::uint64_t h = this->Count * Prime1;
    for (int k = 0; k < 4; ++k)
    {
      h = Rotate(h ^ (Rotate(this->Lanes[k] * Prime2, 31) * Prime1), 27) * Prime1 + Prime2;
    }
    return h ^ (h >> 33);
  }

private:
  static constexpr std::uint64_t Prime1 = 0x9E3779B185EBCA87ULL;
  static constexpr std::uint64_t Prime2 = 0xC2B2AE3D27D4EB4FULL;
  static std::uint64_t Rotate(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
  std::uint64_t Lanes[4] = { Prime1 + Prime2, Prime2, 0, 0 - Prime1 };
  int Next = 0;
  std::uint64_t Count = 0;
};

/// What the complex of `mesh` is built from: coordinates and cells. Catches
/// in-place edits that a user announced only with the data set's Modified()
/// (vtkPoints::SetPoint and writes into the arrays do not touch the MTimes of
/// the points or the cells).
std::uint64_t MeshFingerprint(vtkPolyData* mesh)
{
  Fingerprinter fingerprint;
  vtkPoints* points = mesh->GetPoints();
  fingerprint.AddArray(points ? points->GetData() : nullptr);
  vtkCellArray* polys = mesh->GetPolys();
  fingerprint.AddArray(polys ? polys->GetOffsetsArray() : nullptr);
  fingerprint.AddArray(polys ? polys->GetConnectivityArray() : nullptr);
  fingerprint.Add(static_cast<std::uint64_t>(mesh->GetNumberOfVerts()));
  fingerprint.Add(static_cast<std::uint64_t>(mesh->GetNumberOfLines()));
  return fingerprint.Value();
}

/// The same for a grid: coordinates, cells and cell types.
std::uint64_t GridFingerprint(vtkUnstructuredGrid* grid)
{
  Fingerprinter fingerprint;
  vtkPoints* points = grid->GetPoints();
  fingerprint.AddArray(points ? points->GetData() : nullptr);
  vtkCellArray* cells = grid->GetCells();
  fingerprint.AddArray(cells ? cells->GetOffsetsArray() : nullptr);
  fingerprint.AddArray(cells ? cells->GetConnectivityArray() : nullptr);
  fingerprint.AddArray(grid->GetCellTypesArray());
  return fingerprint.Value();
}

struct CacheEntry
{
  vtkWeakPointer<vtkPoints> Points;
  vtkWeakPointer<vtkCellArray> Polys;
  vtkMTimeType PointsTime = 0;
  vtkMTimeType PolysTime = 0;
  vtkIdType CellOffset = 0;
  std::uint64_t Fingerprint = 0;
  vtkSmartPointer<vtkDECComplex> Complex;
  // Data sets (at their MTime) whose contents matched the fingerprint: asking
  // again for the same, unmodified data set needs no new fingerprint.
  std::vector<std::pair<vtkWeakPointer<vtkDataSet>, vtkMTimeType>> Verified;
};
constexpr std::size_t MaximumVerifiedMeshes = 16;
constexpr std::size_t MaximumCachedComplexes = 4;
std::mutex CacheMutex;
std::vector<CacheEntry>& Cache()
{
  static std::vector<CacheEntry> cache;
  return cache;
}
}

namespace
{
/**
 * The cached complex of `mesh` (points, cells, the cell offset that tells polys of a polydata
 * from a grid's cells), or a new one made by `build` and cached. `fingerprint` hashes what the
 * complex is built from.
 */
template <typename Fingerprint, typename BuildComplex>
vtkSmartPointer<vtkDECComplex> AcquireShared(vtkDataSet* mesh, vtkPoints* points,
  vtkCellArray* polys, vtkIdType offset, bool cacheable, Fingerprint&& computeFingerprint,
  BuildComplex&& build, std::string& error)
{
  const vtkMTimeType pointsTime = points ? points->GetMTime() : 0;
  const vtkMTimeType polysTime = polys ? polys->GetMTime() : 0;
  const vtkMTimeType meshTime = mesh->GetMTime();
  auto sameObjects = [&](const CacheEntry& entry) {
    return entry.Points == points && entry.Polys == polys && entry.PointsTime == pointsTime &&
      entry.PolysTime == polysTime && entry.CellOffset == offset;
  };
  {
    // The same data set, unmodified since its contents were checked: no fingerprint.
    std::lock_guard<std::mutex> lock(CacheMutex);
    for (const CacheEntry& entry : Cache())
    {
      if (points && polys && sameObjects(entry))
      {
        for (const auto& seen : entry.Verified)
        {
          if (seen.first == mesh && seen.second == meshTime)
          {
            return entry.Complex;
          }
        }
      }
    }
  }
  const std::uint64_t fingerprint = computeFingerprint();
  std::lock_guard<std::mutex> lock(CacheMutex);
  auto& cache = Cache();
  cache.erase(std::remove_if(cache.begin(), cache.end(),
                [](const CacheEntry& entry) { return !entry.Points || !entry.Polys; }),
    cache.end());
  if (points && polys && cacheable)
  {
    for (std::size_t i = 0; i < cache.size(); ++i)
    {
      const CacheEntry& entry = cache[i];
      if (entry.Points == points && entry.Polys == polys)
      {
        if (sameObjects(entry) && entry.Fingerprint == fingerprint)
        {
          CacheEntry hit = entry;
          cache.erase(cache.begin() + i);
          hit.Verified.erase(std::remove_if(hit.Verified.begin(), hit.Verified.end(),
                               [](const auto& seen) { return !seen.first; }),
            hit.Verified.end());
          if (hit.Verified.size() >= MaximumVerifiedMeshes)
          {
            hit.Verified.erase(hit.Verified.begin());
          }
          hit.Verified.emplace_back(mesh, meshTime);
          cache.push_back(hit); // most recently used last
          return hit.Complex;
        }
        cache.erase(cache.begin() + i); // the same objects, edited: stale
        break;
      }
    }
  }
  auto complex = vtkSmartPointer<vtkDECComplex>::New();
  if (!build(complex.GetPointer()))
  {
    error = complex->GetErrorMessage();
    return nullptr;
  }
  if (points && polys)
  {
    if (cache.size() >= MaximumCachedComplexes)
    {
      cache.erase(cache.begin());
    }
    cache.push_back({ points, polys, pointsTime, polysTime, offset, fingerprint, complex,
      { { vtkWeakPointer<vtkDataSet>(mesh), meshTime } } });
  }
  return complex;
}
}

vtkSmartPointer<vtkDECComplex> vtkDECComplex::Acquire(vtkPolyData* mesh, std::string& error)
{
  if (!mesh)
  {
    error = "no input mesh";
    return nullptr;
  }
  return AcquireShared(mesh, mesh->GetPoints(), mesh->GetPolys(),
    mesh->GetNumberOfVerts() + mesh->GetNumberOfLines(), mesh->GetNumberOfStrips() == 0,
    [mesh]() { return MeshFingerprint(mesh); },
    [mesh](vtkDECComplex* complex) { return complex->Build(mesh); }, error);
}

vtkSmartPointer<vtkDECComplex> vtkDECComplex::Acquire(vtkUnstructuredGrid* grid, std::string& error)
{
  if (!grid)
  {
    error = "no input grid";
    return nullptr;
  }
  // Offset -1: a grid's cells, never a polydata's polys.
  return AcquireShared(grid, grid->GetPoints(), grid->GetCells(), -1, true,
    [grid]() { return GridFingerprint(grid); },
    [grid](vtkDECComplex* complex) { return complex->Build(grid); }, error);
}

vtkDECComplex* vtkDECComplex::GetSharedComplex(vtkUnstructuredGrid* grid)
{
  if (!grid || !grid->GetPoints() || !grid->GetCells())
  {
    return nullptr;
  }
  std::string error;
  vtkSmartPointer<vtkDECComplex> complex = vtkDECComplex::Acquire(grid, error);
  return complex;
}

vtkDECComplex* vtkDECComplex::GetSharedComplex(vtkPolyData* mesh)
{
  if (!mesh || !mesh->GetPoints() || !mesh->GetPolys())
  {
    return nullptr; // not cacheable: nothing would keep the complex alive
  }
  std::string error;
  vtkSmartPointer<vtkDECComplex> complex = vtkDECComplex::Acquire(mesh, error);
  // The cache keeps a reference, so the raw pointer stays valid while cached.
  return complex;
}

void vtkDECComplex::ClearCache()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  Cache().clear();
}

//------------------------------------------------------------------------------
// vtkDECComplex
//------------------------------------------------------------------------------
vtkDECComplex::vtkDECComplex()
  : Private(new vtkDECComplexPrivate)
{
}

vtkDECComplex::~vtkDECComplex() = default;

bool vtkDECComplex::Build(vtkPolyData* mesh)
{
  this->ErrorMessage.clear();
  const bool ok = this->Private->Build(mesh, this->ErrorMessage);
  this->Modified();
  return ok;
}

bool vtkDECComplex::Build(vtkUnstructuredGrid* grid)
{
  this->ErrorMessage.clear();
  const bool ok = this->Private->BuildVolume(grid, this->ErrorMessage);
  this->Modified();
  return ok;
}

bool vtkDECComplex::IsMetricValid()
{
  return this->Private->Dimension == 3 ? this->Private->NumberOfDegenerateTetrahedra() == 0
                                       : this->GetNumberOfDegenerateTriangles() == 0;
}
int vtkDECComplex::GetDimension()
{
  return this->Private->Dimension;
}
vtkIdType vtkDECComplex::GetNumberOfTetrahedra()
{
  return this->Private->NumberOfTetrahedra();
}
vtkIdType vtkDECComplex::GetNumberOfBoundaryTriangles()
{
  return this->Private->NumberOfBoundaryTriangles;
}
vtkIdType vtkDECComplex::GetNumberOfNonManifoldTriangles()
{
  return this->Private->NumberOfNonManifoldTriangles;
}
vtkIdType vtkDECComplex::GetFirstNonManifoldTriangle()
{
  return this->Private->FirstNonManifoldTriangle;
}
vtkIdType vtkDECComplex::GetNumberOfOrientationConflictTriangles()
{
  return this->Private->NumberOfOrientationConflictTriangles;
}
vtkIdType vtkDECComplex::GetFirstOrientationConflictTriangle()
{
  return this->Private->FirstOrientationConflictTriangle;
}
vtkIdType vtkDECComplex::GetNumberOfDegenerateTetrahedra()
{
  return this->Private->NumberOfDegenerateTetrahedra();
}
vtkIdType vtkDECComplex::GetFirstDegenerateTetrahedron()
{
  return this->Private->FirstDegenerateTetrahedron();
}
vtkIdType vtkDECComplex::GetNumberOfInvertedTetrahedra()
{
  return this->Private->NumberOfInvertedTetrahedra();
}
vtkIdType vtkDECComplex::GetFirstInvertedTetrahedron()
{
  return this->Private->FirstInvertedTetrahedron();
}

void vtkDECComplex::GetTriangles(vtkIdTypeArray* triangles)
{
  if (!triangles)
  {
    return;
  }
  triangles->SetNumberOfComponents(3);
  SizeForWriting(triangles, 3 * this->Private->NumberOfTriangles());
  vtkIdType* out = triangles->GetPointer(0);
  for (const auto& t : this->Private->Triangles)
  {
    *out++ = t[0];
    *out++ = t[1];
    *out++ = t[2];
  }
}

vtkSmartPointer<vtkIdTypeArray> vtkDECComplex::NewTrianglesArray()
{
  auto triangles = vtkSmartPointer<vtkIdTypeArray>::New();
  triangles->SetName(vtkDECComplex::TrianglesArrayName());
  this->GetTriangles(triangles);
  return triangles;
}

vtkIdType vtkDECComplex::GetNumberOfVertices()
{
  return this->Private->NumberOfVertices;
}
vtkIdType vtkDECComplex::GetNumberOfEdges()
{
  return this->Private->NumberOfEdges();
}
vtkIdType vtkDECComplex::GetNumberOfTriangles()
{
  return this->Private->NumberOfTriangles();
}
vtkIdType vtkDECComplex::GetNumberOfReferencedVertices()
{
  return this->Private->NumberOfReferencedVertices;
}
vtkIdType vtkDECComplex::GetNumberOfIsolatedVertices()
{
  return this->Private->NumberOfVertices - this->Private->NumberOfReferencedVertices;
}
vtkIdType vtkDECComplex::GetNumberOfBoundaryEdges()
{
  return this->Private->NumberOfBoundaryEdges;
}
vtkIdType vtkDECComplex::GetNumberOfNonManifoldEdges()
{
  return this->Private->NumberOfNonManifoldEdges;
}
vtkIdType vtkDECComplex::GetNumberOfDegenerateTriangles()
{
  return this->Private->NumberOfDegenerateTriangles();
}
vtkIdType vtkDECComplex::GetFirstDegenerateTriangle()
{
  return this->Private->FirstDegenerateTriangle();
}
vtkIdType vtkDECComplex::GetFirstNonManifoldEdge()
{
  return this->Private->FirstNonManifoldEdge;
}
vtkIdType vtkDECComplex::GetTriangleCellOffset()
{
  return this->Private->CellOffset;
}
vtkIdType vtkDECComplex::GetEulerCharacteristic()
{
  return this->Private->NumberOfReferencedVertices - this->Private->NumberOfEdges() +
    this->Private->NumberOfTriangles() - this->Private->NumberOfTetrahedra();
}
vtkIdType vtkDECComplex::GetNumberOfBoundaryLoops()
{
  return this->Private->NumberOfBoundaryLoops();
}
bool vtkDECComplex::IsBoundaryVertex(vtkIdType v)
{
  return v >= 0 && v < this->Private->NumberOfVertices && this->Private->VertexIsBoundary[v];
}

void vtkDECComplex::GetEdges(vtkIdTypeArray* edges)
{
  if (!edges)
  {
    return;
  }
  edges->SetNumberOfComponents(2);
  SizeForWriting(edges, 2 * this->Private->NumberOfEdges());
  vtkIdType* out = edges->GetPointer(0);
  const auto& table = this->Private->Edges;
  vtkDECParallel::For(0, this->Private->NumberOfEdges(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      out[2 * e] = table[e][0];
      out[2 * e + 1] = table[e][1];
    }
  });
}

vtkSmartPointer<vtkIdTypeArray> vtkDECComplex::NewEdgesArray()
{
  auto edges = vtkSmartPointer<vtkIdTypeArray>::New();
  edges->SetName(vtkDECComplex::EdgesArrayName());
  this->GetEdges(edges);
  return edges;
}

vtkIdType vtkDECComplex::GetOperatorRows(int op)
{
  switch (op)
  {
    case D0:
    case Star1:
      return this->GetNumberOfEdges();
    case D1:
    case Star2:
      return this->GetNumberOfTriangles();
    case D2:
    case Star3:
      return this->GetNumberOfTetrahedra();
    default:
      return this->GetNumberOfVertices();
  }
}

vtkIdType vtkDECComplex::GetOperatorColumns(int op)
{
  switch (op)
  {
    case D0:
      return this->GetNumberOfVertices();
    case D1:
    case Star1:
      return this->GetNumberOfEdges();
    case Star2:
    case D2:
      return this->GetNumberOfTriangles();
    case Star3:
      return this->GetNumberOfTetrahedra();
    default:
      return this->GetNumberOfVertices();
  }
}

namespace
{
/// A diagonal matrix with d on its diagonal (every entry stored, zeros too).
vtkDECComplexPrivate::SparseMatrix DiagonalMatrix(const double* d, Eigen::Index n)
{
  vtkDECComplexPrivate::SparseMatrix m(n, n);
  m.resizeNonZeros(n);
  AdviseStorage(m);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    m.outerIndexPtr()[i] = static_cast<int>(i);
    m.innerIndexPtr()[i] = static_cast<int>(i);
    m.valuePtr()[i] = d[i];
  }
  m.outerIndexPtr()[n] = static_cast<int>(n);
  return m;
}

/// Error through `self` (naming `caller`) unless operator `op` of `dualType` can be given.
bool CheckOperatorRequest(
  vtkDECComplex* self, int op, int dualType, bool haveArrays, const char* caller)
{
  if (!haveArrays || op < vtkDECComplex::D0 || op > vtkDECComplex::Star3)
  {
    vtkErrorWithObjectMacro(self, << caller << ": unknown operator " << op << " or null output arrays");
    return false;
  }
  if (dualType < vtkDECComplex::Barycentric || dualType > vtkDECComplex::Incentric)
  {
    vtkErrorWithObjectMacro(self, << caller << ": unknown dual type " << dualType);
    return false;
  }
  const bool volume = self->GetDimension() == 3;
  if (!volume && (op == vtkDECComplex::D2 || op == vtkDECComplex::Star3))
  {
    vtkErrorWithObjectMacro(self, << caller << ": D2 and Star3 are operators of a volume (a grid "
                                                 "of tetrahedra); this complex is a surface");
    return false;
  }
  const bool topological =
    op == vtkDECComplex::D0 || op == vtkDECComplex::D1 || op == vtkDECComplex::D2;
  if (volume && !topological &&
    (op == vtkDECComplex::MixedMass || dualType == vtkDECComplex::Incentric))
  {
    vtkErrorWithObjectMacro(self, << caller << ": "
                                  << (op == vtkDECComplex::MixedMass ? "MixedMass" : "the Incentric dual")
                                  << " is defined on surfaces only; a volume's stars and mass are "
                                     "Barycentric or Circumcentric");
    return false;
  }
  if (!topological && !self->IsMetricValid())
  {
    if (volume)
    {
      vtkErrorWithObjectMacro(self, << caller << ": tetrahedron "
                                    << self->GetFirstDegenerateTetrahedron()
                                    << " has zero volume; the grid has no metric");
    }
    else
    {
      vtkErrorWithObjectMacro(self, << caller << ": triangle " << self->GetFirstDegenerateTriangle()
                                    << " has zero area; the mesh has no metric");
    }
    return false;
  }
  return true;
}

/// The diagonal of a star or mass operator, or null for the others.
const double* OperatorDiagonal(
  vtkDECComplexPrivate& p, int op, int dualType, vtkDECComplexPrivate::Vector& owned, vtkIdType& n)
{
  if (p.Dimension == 3)
  {
    const int degree = op == vtkDECComplex::Star0 || op == vtkDECComplex::Mass ? 0
      : op == vtkDECComplex::Star1                                             ? 1
      : op == vtkDECComplex::Star2                                             ? 2
      : op == vtkDECComplex::Star3                                             ? 3
                                                                               : -1;
    if (degree < 0)
    {
      return nullptr;
    }
    const auto& star = p.VolumeStar(degree, dualType);
    n = static_cast<vtkIdType>(star.size());
    return star.data();
  }
  if (op == vtkDECComplex::Star0 || op == vtkDECComplex::Mass || op == vtkDECComplex::MixedMass)
  {
    const auto& areas =
      op == vtkDECComplex::MixedMass ? p.VertexMixedAreas() : p.VertexDualAreas(dualType);
    n = static_cast<vtkIdType>(areas.size());
    return areas.data();
  }
  if (op == vtkDECComplex::Star1 || op == vtkDECComplex::Star2)
  {
    owned = op == vtkDECComplex::Star1 ? p.Star1(dualType) : p.Star2();
    n = owned.size();
    return owned.data();
  }
  return nullptr;
}

/// The *1 of the Laplacian -d0^T *1 d0 for `dualType`.
vtkDECComplexPrivate::Vector LaplacianStar(vtkDECComplexPrivate& p, int dualType)
{
  if (p.Dimension == 3)
  {
    const auto& star = p.VolumeStar(1, dualType);
    return Eigen::Map<const vtkDECComplexPrivate::Vector>(
      star.data(), static_cast<Eigen::Index>(star.size()));
  }
  return p.Star1(dualType);
}

/// Operator `op` (a vtkDECComplex::Operators code) as stored: column-major.
vtkDECComplexPrivate::SparseMatrix OperatorMatrix(vtkDECComplexPrivate& p, int op, int dualType)
{
  switch (op)
  {
    case vtkDECComplex::D0:
      return p.D0();
    case vtkDECComplex::D1:
      return p.D1();
    case vtkDECComplex::D2:
      return p.D2();
    case vtkDECComplex::Laplacian:
    {
      // L = -K, negated in place (Eigen's -K would build a second matrix entry by entry).
      vtkDECComplexPrivate::SparseMatrix laplacian = p.Stiffness(LaplacianStar(p, dualType));
      double* value = laplacian.valuePtr();
      std::transform(value, value + laplacian.nonZeros(), value, [](double x) { return -x; });
      return laplacian;
    }
    default:
    {
      vtkDECComplexPrivate::Vector owned;
      vtkIdType n = 0;
      const double* diagonal = OperatorDiagonal(p, op, dualType, owned, n);
      return DiagonalMatrix(diagonal, static_cast<Eigen::Index>(n));
    }
  }
}
}

bool vtkDECComplex::GetOperator(
  int op, int dualType, vtkIdTypeArray* rows, vtkIdTypeArray* cols, vtkDoubleArray* values)
{
  if (!CheckOperatorRequest(this, op, dualType, rows && cols && values, "GetOperator"))
  {
    return false;
  }
  const vtkDECComplexPrivate::SparseMatrix matrix = OperatorMatrix(*this->Private, op, dualType);
  const vtkIdType nnz = matrix.nonZeros();
  SizeForWriting(rows, nnz);
  SizeForWriting(cols, nnz);
  SizeForWriting(values, nnz);
  vtkIdType* r = rows->GetPointer(0);
  vtkIdType* c = cols->GetPointer(0);
  double* v = values->GetPointer(0);
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
  vtkDECParallel::For(0, matrix.outerSize(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType column = begin; column < end; ++column)
    {
      for (int n = outer[column]; n < outer[column + 1]; ++n)
      {
        r[n] = inner[n];
        c[n] = column;
        v[n] = value[n];
      }
    }
  });
  return true;
}

namespace
{
/// GetOperatorCSR for either index width (Index: vtkIdType or vtkTypeInt32).
template <typename IndexArray>
bool WriteOperatorCSR(vtkDECComplexPrivate& p, int op, int dualType, IndexArray* rowOffsets,
  IndexArray* columns, vtkDoubleArray* values)
{
  using Index = typename IndexArray::ValueType;
  if (op == vtkDECComplex::D0 || op == vtkDECComplex::D1)
  {
    // Row e of d0 is (i: -1, j: +1) with i < j; row t of d1 its three edges, ascending, with
    // their signs: written straight from the tables.
    const vtkIdType n = op == vtkDECComplex::D0 ? p.NumberOfEdges() : p.NumberOfTriangles();
    const int width = op == vtkDECComplex::D0 ? 2 : 3;
    SizeForWriting(rowOffsets, n + 1);
    SizeForWriting(columns, width * n);
    SizeForWriting(values, width * n);
    Index* offset = rowOffsets->GetPointer(0);
    Index* column = columns->GetPointer(0);
    double* value = values->GetPointer(0);
    vtkDECParallel::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType r = begin; r < end; ++r)
      {
        offset[r] = static_cast<Index>(width * r);
        if (op == vtkDECComplex::D0)
        {
          column[2 * r] = static_cast<Index>(p.Edges[r][0]);
          column[2 * r + 1] = static_cast<Index>(p.Edges[r][1]);
          value[2 * r] = -1.0;
          value[2 * r + 1] = 1.0;
          continue;
        }
        const auto& te = p.TriangleEdges[r];
        int order[3] = { 0, 1, 2 };
        std::sort(order, order + 3, [&te](int a, int b) { return te[a] < te[b]; });
        for (int k = 0; k < 3; ++k)
        {
          column[3 * r + k] = static_cast<Index>(te[order[k]]);
          value[3 * r + k] = static_cast<double>(p.TriangleEdgeSigns[r][order[k]]);
        }
      }
    });
    offset[n] = static_cast<Index>(width * n);
    return true;
  }
  if (op == vtkDECComplex::D2)
  {
    // Row t of d2: its four triangles, ascending, with their signs.
    const vtkIdType n = p.NumberOfTetrahedra();
    SizeForWriting(rowOffsets, n + 1);
    SizeForWriting(columns, 4 * n);
    SizeForWriting(values, 4 * n);
    Index* offset = rowOffsets->GetPointer(0);
    Index* column = columns->GetPointer(0);
    double* value = values->GetPointer(0);
    vtkDECParallel::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType r = begin; r < end; ++r)
      {
        offset[r] = static_cast<Index>(4 * r);
        const auto& tf = p.TetrahedronTriangles[r];
        int order[4] = { 0, 1, 2, 3 };
        std::sort(order, order + 4, [&tf](int a, int b) { return tf[a] < tf[b]; });
        for (int k = 0; k < 4; ++k)
        {
          column[4 * r + k] = static_cast<Index>(tf[order[k]]);
          value[4 * r + k] = static_cast<double>(p.TetrahedronTriangleSigns[r][order[k]]);
        }
      }
    });
    offset[n] = static_cast<Index>(4 * n);
    return true;
  }
  if (op != vtkDECComplex::Laplacian)
  {
    // The stars and masses are diagonal: entry r of row r, straight from their vectors.
    vtkDECComplexPrivate::Vector owned;
    vtkIdType n = 0;
    const double* diagonal = OperatorDiagonal(p, op, dualType, owned, n);
    SizeForWriting(rowOffsets, n + 1);
    SizeForWriting(columns, n);
    SizeForWriting(values, n);
    Index* offset = rowOffsets->GetPointer(0);
    Index* column = columns->GetPointer(0);
    std::iota(offset, offset + n + 1, Index(0));
    std::iota(column, column + n, Index(0));
    std::copy(diagonal, diagonal + n, values->GetPointer(0));
    return true;
  }
  // The Laplacian -K(*1), symmetric: its compressed columns are its rows, written straight
  // into the arrays (no matrix in between).
  const vtkDECComplexPrivate::Vector star = LaplacianStar(p, dualType);
  const vtkIdType nv = p.NumberOfVertices;
  SizeForWriting(rowOffsets, nv + 1);
  AssembleStiffness(p, star.data(), -1.0, rowOffsets->GetPointer(0), [&](vtkIdType nnz) {
    SizeForWriting(columns, nnz);
    SizeForWriting(values, nnz);
    return std::make_pair(columns->GetPointer(0), values->GetPointer(0));
  });
  return true;
}
}

bool vtkDECComplex::GetOperatorCSR(int op, int dualType, vtkIdTypeArray* rowOffsets,
  vtkIdTypeArray* columns, vtkDoubleArray* values)
{
  return CheckOperatorRequest(
           this, op, dualType, rowOffsets && columns && values, "GetOperatorCSR") &&
    WriteOperatorCSR(*this->Private, op, dualType, rowOffsets, columns, values);
}

bool vtkDECComplex::GetOperatorCSR(int op, int dualType, vtkTypeInt32Array* rowOffsets,
  vtkTypeInt32Array* columns, vtkDoubleArray* values)
{
  // The operators' own index width (Eigen's int): no index exceeds 2^31 - 1.
  return CheckOperatorRequest(
           this, op, dualType, rowOffsets && columns && values, "GetOperatorCSR") &&
    WriteOperatorCSR(*this->Private, op, dualType, rowOffsets, columns, values);
}

void vtkDECComplex::MarkForm(vtkDataArray* array, int degree, bool dual)
{
  if (array)
  {
    array->GetInformation()->Set(vtkDECComplex::FORM_DEGREE(), degree);
    array->GetInformation()->Set(vtkDECComplex::FORM_IS_DUAL(), dual ? 1 : 0);
  }
}

const char* vtkDECComplex::GetDualTypeName(int dualType)
{
  return vtkDECOptions::IsDualType(dualType) ? vtkDECOptions::GetGeometryName(dualType) : "Unknown";
}

void vtkDECComplex::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfVertices: " << this->GetNumberOfVertices() << "\n";
  os << indent << "NumberOfEdges: " << this->GetNumberOfEdges() << "\n";
  os << indent << "NumberOfTriangles: " << this->GetNumberOfTriangles() << "\n";
  os << indent << "NumberOfBoundaryEdges: " << this->GetNumberOfBoundaryEdges() << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
