// SPDX-License-Identifier: BSD-3-Clause
// vtkDECComplexPrivate for a tetrahedral grid (Dimension 3): the tetrahedra, their triangles,
// d2 and the volume Hodge stars. The triangles and edges then go through the surface code
// (BuildEdges, D0, D1, TriangleAreas, EdgeLengths, Stiffness), so the two complexes share
// everything below dimension 3. Conventions: docs/conventions.md, "Volumes".
#include "vtkDECComplexPrivate.h"
#include "vtkDECOptions.h"
#include "vtkDECParallel.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>

namespace
{
using Core = vtkDECComplexPrivate;
using Index = Core::Index;

/// The corner pairs of the six edges of a tetrahedron, in TetrahedronEdges order.
constexpr auto& EdgePairs = vtkDECTetrahedronEdgePairs;

/// A face of a tetrahedron in the bucket of its smallest vertex: its two larger vertices and
/// the code 4t + k of the face opposite corner k of tetrahedron t.
struct FaceSlot
{
  Index Middle;
  Index Largest;
  Index Code;
};

bool FaceLess(const FaceSlot& x, const FaceSlot& y)
{
  return x.Middle != y.Middle ? x.Middle < y.Middle : x.Largest < y.Largest;
}

/// The three corners other than k, in the tetrahedron's order.
void OtherCorners(int k, int out[3])
{
  int n = 0;
  for (int c = 0; c < 4; ++c)
  {
    if (c != k)
    {
      out[n++] = c;
    }
  }
}

/// Tetrahedra from a cell array (either storage width) and the cell types; "" or the error
/// that names the first cell that is not a valid tetrahedron.
template <typename Offsets, typename Connectivity>
std::string ReadTetrahedra(const Offsets* offsets, const Connectivity* connectivity,
  const unsigned char* types, vtkIdType nt, vtkIdType nv, std::vector<std::array<Index, 4>>& tets)
{
  vtkDECParallel::ReserveLarge(tets, nt);
  tets.resize(nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    if (types && types[t] != VTK_TETRA)
    {
      const char* name = vtkCellTypes::GetClassNameFromTypeId(types[t]);
      return "cell " + std::to_string(t) + " is a " + (name ? name : "cell of unknown type") +
        " (type " + std::to_string(static_cast<int>(types[t])) +
        "); the DEC volume filters need a grid of tetrahedra only: apply Tetrahedralize first";
    }
    const vtkIdType npts = static_cast<vtkIdType>(offsets[t + 1] - offsets[t]);
    if (npts != 4)
    {
      return "cell " + std::to_string(t) + " has " + std::to_string(npts) +
        " points; a tetrahedron has 4";
    }
    const Connectivity* ids = connectivity + offsets[t];
    for (int k = 0; k < 4; ++k)
    {
      if (ids[k] < 0 || static_cast<vtkIdType>(ids[k]) >= nv)
      {
        return "tetrahedron " + std::to_string(t) + " uses point id " + std::to_string(ids[k]) +
          " out of range [0, " + std::to_string(nv) + ")";
      }
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        if (ids[a] == ids[b])
        {
          return "tetrahedron " + std::to_string(t) + " repeats point id " +
            std::to_string(ids[a]) + " (" + std::to_string(ids[0]) + ", " +
            std::to_string(ids[1]) + ", " + std::to_string(ids[2]) + ", " +
            std::to_string(ids[3]) + "): a collapsed tetrahedron has no faces to build on";
        }
      }
    }
    tets[t] = { static_cast<Index>(ids[0]), static_cast<Index>(ids[1]),
      static_cast<Index>(ids[2]), static_cast<Index>(ids[3]) };
  }
  return std::string();
}

double Determinant(const double u[3], const double v[3], const double w[3])
{
  double c[3];
  vtkMath::Cross(v, w, c);
  return vtkMath::Dot(u, c);
}

/// Circumcenter of the tetrahedron (a, b, c, d) relative to a: a + r.
void TetrahedronCircumcenterOffset(
  const double u[3], const double v[3], const double w[3], double r[3])
{
  // u, v, w = b - a, c - a, d - a:
  // r = (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 det(u, v, w))
  double vw[3], wu[3], uv[3];
  vtkMath::Cross(v, w, vw);
  vtkMath::Cross(w, u, wu);
  vtkMath::Cross(u, v, uv);
  const double det = 2.0 * vtkMath::Dot(u, vw);
  const double uu = vtkMath::Dot(u, u), vv = vtkMath::Dot(v, v), ww = vtkMath::Dot(w, w);
  for (int i = 0; i < 3; ++i)
  {
    r[i] = (uu * vw[i] + vv * wu[i] + ww * uv[i]) / det;
  }
}
}

bool vtkDECComplexPrivate::BuildVolume(vtkUnstructuredGrid* grid, std::string& error)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  this->Reset();
  this->Dimension = 3;
  if (!grid)
  {
    error = "no input grid";
    return false;
  }
  vtkPoints* points = grid->GetPoints();
  const vtkIdType nv = points ? points->GetNumberOfPoints() : 0;
  vtkCellArray* cells = grid->GetCells();
  const vtkIdType nt = cells ? cells->GetNumberOfCells() : 0;
  constexpr vtkIdType limit = std::numeric_limits<Index>::max();
  if (nv > limit || 12 * nt > limit)
  {
    error = "the grid has " + std::to_string(nv) + " points and " + std::to_string(nt) +
      " cells: the complex holds at most " + std::to_string(limit) + " points and " +
      std::to_string(limit / 12) + " tetrahedra; split it (e.g. Clip) first";
    return false;
  }
  this->NumberOfVertices = nv;
  if (!this->ReadPoints(points, error))
  {
    return false;
  }
  if (nt > 0)
  {
    vtkUnsignedCharArray* typeArray = grid->GetCellTypesArray();
    const unsigned char* types =
      typeArray && typeArray->GetNumberOfValues() >= nt ? typeArray->GetPointer(0) : nullptr;
    error = cells->IsStorage64Bit()
      ? ReadTetrahedra(cells->GetOffsetsArray64()->GetPointer(0),
          cells->GetConnectivityArray64()->GetPointer(0), types, nt, nv, this->Tetrahedra)
      : ReadTetrahedra(cells->GetOffsetsArray32()->GetPointer(0),
          cells->GetConnectivityArray32()->GetPointer(0), types, nt, nv, this->Tetrahedra);
    if (!error.empty())
    {
      this->Tetrahedra.clear();
      return false;
    }
  }

  // The faces: 4T slots in the bucket of their smallest vertex (a counting sort), each bucket
  // sorted on (middle, largest); the distinct runs are the triangles, in lexicographic order.
  auto smallest = [this](vtkIdType slot) {
    const auto& tet = this->Tetrahedra[slot / 4];
    const int k = static_cast<int>(slot % 4);
    Index m = std::numeric_limits<Index>::max();
    for (int c = 0; c < 4; ++c)
    {
      if (c != k)
      {
        m = std::min(m, tet[c]);
      }
    }
    return m;
  };
  auto faces = vtkDECParallel::NewLargeBuffer<FaceSlot>(4 * nt);
  vtkDECParallel::LargeVector<vtkIdType> bucket;
  vtkDECParallel::CountingSort(4 * nt, nv, smallest, bucket, [&](vtkIdType slot, vtkIdType place) {
    const auto& tet = this->Tetrahedra[slot / 4];
    int other[3];
    OtherCorners(static_cast<int>(slot % 4), other);
    Index v[3] = { tet[other[0]], tet[other[1]], tet[other[2]] };
    std::sort(v, v + 3);
    faces[place] = { v[1], v[2], static_cast<Index>(slot) };
  });
  std::vector<vtkIdType> firstTriangle(nv + 1, 0);
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      FaceSlot* first = faces.get() + bucket[v];
      FaceSlot* last = faces.get() + bucket[v + 1];
      if (last - first > 1)
      {
        // Stable: the slots of one triangle stay in tetrahedron order.
        std::stable_sort(first, last, FaceLess);
      }
      vtkIdType distinct = 0;
      for (FaceSlot* f = first; f < last; ++f)
      {
        distinct += f == first || FaceLess(*(f - 1), *f) ? 1 : 0;
      }
      firstTriangle[v + 1] = distinct;
    }
  });
  std::partial_sum(firstTriangle.begin(), firstTriangle.end(), firstTriangle.begin());
  const vtkIdType nf = firstTriangle[nv];
  vtkDECParallel::ReserveLarge(this->Triangles, nf);
  this->Triangles.resize(nf);
  vtkDECParallel::ReserveLarge(this->TetrahedronTriangles, nt);
  this->TetrahedronTriangles.resize(nt);
  vtkDECParallel::ReserveLarge(this->TetrahedronTriangleSigns, nt);
  this->TetrahedronTriangleSigns.resize(nt);
  this->TriangleTetrahedronOffsets.clear();
  vtkDECParallel::ReserveLarge(this->TriangleTetrahedronOffsets, nf + 1);
  this->TriangleTetrahedronOffsets.assign(nf + 1, 0);
  vtkDECParallel::ReserveLarge(this->TriangleTetrahedra, 4 * nt);
  this->TriangleTetrahedra.resize(4 * nt);
  vtkDECParallel::For(0, nv, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      vtkIdType f = firstTriangle[v] - 1;
      for (vtkIdType h = bucket[v]; h < bucket[v + 1]; ++h)
      {
        const FaceSlot& slot = faces[h];
        if (h == bucket[v] || FaceLess(faces[h - 1], slot))
        {
          ++f;
          this->Triangles[f] = { static_cast<Index>(v), slot.Middle, slot.Largest };
          this->TriangleTetrahedronOffsets[f] = static_cast<Index>(h);
        }
        const vtkIdType t = slot.Code / 4;
        const int k = static_cast<int>(slot.Code % 4);
        // The face's corners in the tetrahedron's order; its sign in the boundary of t is
        // (-1)^k times the parity of their sort.
        int other[3];
        OtherCorners(k, other);
        const auto& tet = this->Tetrahedra[t];
        const Index a = tet[other[0]], b = tet[other[1]], c = tet[other[2]];
        const int inversions = (a > b) + (a > c) + (b > c);
        this->TetrahedronTriangles[t][k] = static_cast<Index>(f);
        this->TetrahedronTriangleSigns[t][k] = ((k + inversions) % 2 == 0) ? 1 : -1;
        this->TriangleTetrahedra[h] = static_cast<Index>(t);
      }
    }
  });
  this->TriangleTetrahedronOffsets[nf] = static_cast<Index>(4 * nt);

  // The face buffer is done with: the edge sort reuses its pages (F is about 2T, so its 3F
  // half-edges fit in the 4T face slots).
  this->BuildEdges(false, faces.get(), sizeof(FaceSlot) * 4 * nt);
  faces.reset();

  // The six edges of each tetrahedron: the face opposite a corner c other than the pair's two
  // holds the edge, opposite the fourth corner d in that (sorted) triangle.
  vtkDECParallel::ReserveLarge(this->TetrahedronEdgeTable, nt);
  this->TetrahedronEdgeTable.resize(nt);
  vtkDECParallel::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      const auto& tet = this->Tetrahedra[t];
      for (int n = 0; n < 6; ++n)
      {
        const int a = EdgePairs[n][0], b = EdgePairs[n][1];
        int c = 0;
        while (c == a || c == b)
        {
          ++c;
        }
        const int d = 6 - a - b - c;
        const vtkIdType f = this->TetrahedronTriangles[t][c];
        this->TetrahedronEdgeTable[t][n] = this->TriangleEdges[f][this->CornerSlot(f, tet[d])];
      }
    }
  });

  // The boundary: triangles of one tetrahedron, their edges and vertices. Surface notions
  // (boundary and non-manifold edges by triangle count) do not apply to a volume.
  this->NumberOfNonManifoldEdges = 0;
  this->FirstNonManifoldEdge = -1;
  vtkDECParallel::ReserveLarge(this->TriangleIsBoundary, nf);
  this->TriangleIsBoundary.assign(nf, 0);
  this->EdgeIsBoundary.assign(this->NumberOfEdges(), 0);
  this->VertexIsBoundary.assign(nv, 0);
  this->NumberOfBoundaryTriangles = 0;
  this->NumberOfNonManifoldTriangles = 0;
  this->FirstNonManifoldTriangle = -1;
  this->NumberOfOrientationConflictTriangles = 0;
  this->FirstOrientationConflictTriangle = -1;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType degree = this->TriangleDegree(f);
    if (degree == 1)
    {
      ++this->NumberOfBoundaryTriangles;
      this->TriangleIsBoundary[f] = 1;
      for (int k = 0; k < 3; ++k)
      {
        this->VertexIsBoundary[this->Triangles[f][k]] = 1;
        this->EdgeIsBoundary[this->TriangleEdges[f][k]] = 1;
      }
    }
    else if (degree > 2 && this->NumberOfNonManifoldTriangles++ == 0)
    {
      this->FirstNonManifoldTriangle = f;
    }
    else if (degree == 2)
    {
      const vtkIdType t0 = this->TriangleTetrahedra[this->TriangleTetrahedronOffsets[f]];
      const vtkIdType t1 = this->TriangleTetrahedra[this->TriangleTetrahedronOffsets[f] + 1];
      if (this->TriangleSign(t0, f) == this->TriangleSign(t1, f) &&
        this->NumberOfOrientationConflictTriangles++ == 0)
      {
        this->FirstOrientationConflictTriangle = f;
      }
    }
  }
  this->NumberOfBoundaryEdges =
    std::count(this->EdgeIsBoundary.begin(), this->EdgeIsBoundary.end(), 1);
  return true;
}

void vtkDECComplexPrivate::ResetVolume()
{
  this->Dimension = 2;
  this->Tetrahedra.clear();
  this->TetrahedronTriangles.clear();
  this->TetrahedronTriangleSigns.clear();
  this->TriangleTetrahedronOffsets.assign(1, 0);
  this->TriangleTetrahedra.clear();
  this->TetrahedronEdgeTable.clear();
  this->TriangleIsBoundary.clear();
  this->EdgeIsBoundary.clear();
  this->NumberOfBoundaryTriangles = 0;
  this->NumberOfNonManifoldTriangles = 0;
  this->FirstNonManifoldTriangle = -1;
  this->NumberOfOrientationConflictTriangles = 0;
  this->FirstOrientationConflictTriangle = -1;
  this->D2Cache.reset();
  this->VolumesCache.clear();
  for (auto& byDegree : this->VolumeStarCache)
  {
    for (auto& star : byDegree)
    {
      star.clear();
    }
  }
  for (auto& dual : this->TetrahedronDualPointsCache)
  {
    dual.clear();
  }
  this->DegenerateTetrahedra = this->FirstDegenerateTet = -1;
  this->InvertedTetrahedra = this->FirstInvertedTet = -1;
}

double vtkDECComplexPrivate::TetrahedronUnitGradients(vtkIdType t, double g[4][3]) const
{
  const auto& tet = this->Tetrahedra[t];
  double x[3][3];
  for (int k = 0; k < 3; ++k)
  {
    this->UnitDifference(this->Point(tet[0]), this->Point(tet[k + 1]), x[k]);
  }
  const double det = Determinant(x[0], x[1], x[2]);
  vtkMath::Cross(x[1], x[2], g[1]);
  vtkMath::Cross(x[2], x[0], g[2]);
  vtkMath::Cross(x[0], x[1], g[3]);
  for (int i = 0; i < 3; ++i)
  {
    g[1][i] /= det;
    g[2][i] /= det;
    g[3][i] /= det;
    g[0][i] = -(g[1][i] + g[2][i] + g[3][i]);
  }
  return det;
}

const std::vector<double>& vtkDECComplexPrivate::TetrahedronVolumes()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  auto& volumes = this->VolumesCache;
  if (volumes.size() != this->Tetrahedra.size())
  {
    const double cube = this->LengthScale * this->LengthScale * this->LengthScale;
    vtkDECParallel::ReserveLarge(volumes, this->Tetrahedra.size());
    volumes.resize(this->Tetrahedra.size());
    vtkDECParallel::For(0, this->NumberOfTetrahedra(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const auto& tet = this->Tetrahedra[t];
        double u[3], v[3], w[3];
        this->UnitDifference(this->Point(tet[0]), this->Point(tet[1]), u);
        this->UnitDifference(this->Point(tet[0]), this->Point(tet[2]), v);
        this->UnitDifference(this->Point(tet[0]), this->Point(tet[3]), w);
        volumes[t] = Determinant(u, v, w) / 6.0 * cube;
      }
    });
  }
  return volumes;
}

vtkIdType vtkDECComplexPrivate::NumberOfDegenerateTetrahedra()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->DegenerateTetrahedra < 0)
  {
    const auto& volumes = this->TetrahedronVolumes();
    const auto& lengths = this->EdgeLengths();
    vtkIdType count = 0, first = -1;
    for (vtkIdType t = 0; t < this->NumberOfTetrahedra(); ++t)
    {
      Index edges[6];
      this->TetrahedronEdges(t, edges);
      double longest = 0.0;
      for (Index e : edges)
      {
        longest = std::max(longest, lengths[e]);
      }
      // Zero volume relative to the longest edge (the triangles' test, one dimension up).
      if (!(6.0 * std::abs(volumes[t]) > 1e-12 * longest * longest * longest))
      {
        if (count++ == 0)
        {
          first = t;
        }
      }
    }
    this->DegenerateTetrahedra = count;
    this->FirstDegenerateTet = first;
  }
  return this->DegenerateTetrahedra;
}

vtkIdType vtkDECComplexPrivate::FirstDegenerateTetrahedron()
{
  this->NumberOfDegenerateTetrahedra();
  return this->FirstDegenerateTet;
}

vtkIdType vtkDECComplexPrivate::NumberOfInvertedTetrahedra()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (this->InvertedTetrahedra < 0)
  {
    const auto& volumes = this->TetrahedronVolumes();
    vtkIdType count = 0, first = -1;
    for (vtkIdType t = 0; t < this->NumberOfTetrahedra(); ++t)
    {
      if (volumes[t] < 0.0 && count++ == 0)
      {
        first = t;
      }
    }
    this->InvertedTetrahedra = count;
    this->FirstInvertedTet = first;
  }
  return this->InvertedTetrahedra;
}

vtkIdType vtkDECComplexPrivate::FirstInvertedTetrahedron()
{
  this->NumberOfInvertedTetrahedra();
  return this->FirstInvertedTet;
}

const std::vector<double>& vtkDECComplexPrivate::TetrahedronDualPoints(int dualType)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  const int which = dualType == vtkDECOptions::Circumcentric ? 1 : 0;
  auto& points = this->TetrahedronDualPointsCache[which];
  if (points.size() != 3 * this->Tetrahedra.size())
  {
    vtkDECParallel::ReserveLarge(points, 3 * this->Tetrahedra.size());
    points.resize(3 * this->Tetrahedra.size());
    vtkDECParallel::For(0, this->NumberOfTetrahedra(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const auto& tet = this->Tetrahedra[t];
        const double* a = this->Point(tet[0]);
        double* out = points.data() + 3 * t;
        if (which == 0)
        {
          for (int i = 0; i < 3; ++i)
          {
            out[i] = 0.25 *
              (a[i] + this->Point(tet[1])[i] + this->Point(tet[2])[i] + this->Point(tet[3])[i]);
          }
          continue;
        }
        double u[3], v[3], w[3], r[3];
        this->UnitDifference(a, this->Point(tet[1]), u);
        this->UnitDifference(a, this->Point(tet[2]), v);
        this->UnitDifference(a, this->Point(tet[3]), w);
        TetrahedronCircumcenterOffset(u, v, w, r);
        for (int i = 0; i < 3; ++i)
        {
          out[i] = a[i] + r[i] * this->LengthScale;
        }
      }
    });
  }
  return points;
}

const std::vector<double>& vtkDECComplexPrivate::VolumeStar(int degree, int dualType)
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  degree = std::min(std::max(degree, 0), 3);
  const int which = dualType == vtkDECOptions::Circumcentric ? 1 : 0;
  const bool circumcentric = which == 1;
  auto& cache = this->VolumeStarCache[which];
  const vtkIdType nt = this->NumberOfTetrahedra();
  const vtkIdType sizes[4] = { this->NumberOfVertices, this->NumberOfEdges(),
    this->NumberOfTriangles(), nt };
  auto ready = [&](int k) { return static_cast<vtkIdType>(cache[k].size()) == sizes[k]; };
  if (ready(degree))
  {
    return cache[degree];
  }
  const double L = this->LengthScale;
  const auto& volumes = this->TetrahedronVolumes();
  if (degree == 3)
  {
    // *3 = 1 / |volume|: a 3-form's value is its integral over the tetrahedron.
    auto& star = cache[3];
    vtkDECParallel::ReserveLarge(star, nt);
    star.resize(nt);
    vtkDECParallel::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        star[t] = 1.0 / std::abs(volumes[t]);
      }
    });
    return star;
  }
  if (degree == 2)
  {
    // Dual edge of triangle f: from the center of f to the center of each tetrahedron at f.
    // Circumcentric: signed, positive where the tetrahedron's circumcenter lies on its own
    // side of f; since circumcenter(t) - circumcenter(f) is normal to f, that is the distance
    // of circumcenter(t) from the plane of f (no circumcenter of f needed). Barycentric:
    // |centroid(t) - centroid(f)|. Each tetrahedron's center and four pieces in blocks (a
    // reused buffer, in parallel), added to their triangles; then *2 = length / area(f).
    constexpr vtkIdType block = 1 << 16;
    std::vector<double> part(4 * std::min(nt, block));
    auto& star = cache[2];
    vtkDECParallel::ReserveLarge(star, sizes[2]);
    star.assign(sizes[2], 0.0);
    for (vtkIdType first = 0; first < nt; first += block)
    {
      const vtkIdType last = std::min(nt, first + block);
      vtkDECParallel::For(first, last, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType t = begin; t < end; ++t)
        {
          const auto& tet = this->Tetrahedra[t];
          const double* origin = this->Point(tet[0]);
          double x[4][3], center[3];
          x[0][0] = x[0][1] = x[0][2] = 0.0;
          for (int k = 1; k < 4; ++k)
          {
            this->UnitDifference(origin, this->Point(tet[k]), x[k]);
          }
          if (circumcentric)
          {
            TetrahedronCircumcenterOffset(x[1], x[2], x[3], center);
          }
          else
          {
            for (int i = 0; i < 3; ++i)
            {
              center[i] = 0.25 * (x[1][i] + x[2][i] + x[3][i]);
            }
          }
          for (int k = 0; k < 4; ++k)
          {
            int other[3];
            OtherCorners(k, other);
            const double* a = x[other[0]];
            double u[3], v[3], toCenter[3];
            for (int i = 0; i < 3; ++i)
            {
              u[i] = x[other[1]][i] - a[i];
              v[i] = x[other[2]][i] - a[i];
              toCenter[i] = center[i] - a[i];
            }
            double value;
            if (circumcentric)
            {
              double normal[3], toCorner[3];
              vtkMath::Cross(u, v, normal);
              vtkMath::Normalize(normal);
              for (int i = 0; i < 3; ++i)
              {
                toCorner[i] = x[k][i] - a[i];
              }
              const double side = vtkMath::Dot(normal, toCorner) >= 0.0 ? 1.0 : -1.0;
              value = side * vtkMath::Dot(normal, toCenter);
            }
            else
            {
              for (int i = 0; i < 3; ++i)
              {
                toCenter[i] -= (u[i] + v[i]) / 3.0;
              }
              value = vtkMath::Norm(toCenter);
            }
            part[4 * (t - first) + k] = value;
          }
        }
      });
      for (vtkIdType t = first; t < last; ++t)
      {
        for (int k = 0; k < 4; ++k)
        {
          star[this->TetrahedronTriangles[t][k]] += part[4 * (t - first) + k];
        }
      }
    }
    vtkDECParallel::For(0, sizes[2], [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const auto& tri = this->Triangles[f];
        double u[3], v[3], normal[3];
        this->UnitDifference(this->Point(tri[0]), this->Point(tri[1]), u);
        this->UnitDifference(this->Point(tri[0]), this->Point(tri[2]), v);
        vtkMath::Cross(u, v, normal);
        // length * L / (|u x v| / 2 * L^2), all at unit scale
        star[f] = 2.0 * star[f] / vtkMath::Norm(normal) * this->InverseLengthScale;
      }
    });
    return star;
  }
  if (!circumcentric && degree == 0)
  {
    auto& star = cache[0];
    vtkDECParallel::ReserveLarge(star, this->NumberOfVertices);
    star.assign(this->NumberOfVertices, 0.0);
    for (vtkIdType t = 0; t < nt; ++t)
    {
      for (Index v : this->Tetrahedra[t])
      {
        star[v] += 0.25 * std::abs(volumes[t]);
      }
    }
    return star;
  }
  // Per tetrahedron (in parallel) the values of its six edges; then one pass adds them up.
  // Circumcentric: the P1 stiffness K_ab = |V| grad(l_a) . grad(l_b); *1 of edge ab is
  // -sum K_ab (the cotan weight (1/6) sum l_cd cot(theta_cd)), and the Voronoi volume of a
  // vertex the pyramids over its edges' dual faces, sum l_ab^2 *1_ab / 6: both at once.
  // Barycentric *1: the dual face of edge ab in t is the triangles (midpoint of ab, centroid
  // of a face of t at ab, centroid of t); *1 = their area / |ab|.
  // In blocks of tetrahedra, so that the six values per tetrahedron stay in a small buffer
  // (reused, in cache) instead of 6T fresh doubles.
  constexpr vtkIdType block = 1 << 16;
  std::vector<double> part(6 * std::min(nt, block));
  const auto& lengths = this->EdgeLengths();
  auto& star1 = cache[1];
  vtkDECParallel::ReserveLarge(star1, sizes[1]);
  star1.assign(sizes[1], 0.0);
  std::vector<double> voronoi;
  if (circumcentric)
  {
    vtkDECParallel::ReserveLarge(voronoi, this->NumberOfVertices);
    voronoi.assign(this->NumberOfVertices, 0.0);
  }
  for (vtkIdType first = 0; first < nt; first += block)
  {
    const vtkIdType last = std::min(nt, first + block);
    vtkDECParallel::For(first, last, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        double* values = part.data() + 6 * (t - first);
        if (circumcentric)
        {
          double g[4][3];
          const double volume = std::abs(this->TetrahedronUnitGradients(t, g)) / 6.0;
          for (int m = 0; m < 6; ++m)
          {
            values[m] = -volume * vtkMath::Dot(g[EdgePairs[m][0]], g[EdgePairs[m][1]]) * L;
          }
          continue;
        }
        const auto& tet = this->Tetrahedra[t];
        double x[4][3];
        x[0][0] = x[0][1] = x[0][2] = 0.0;
        for (int k = 1; k < 4; ++k)
        {
          this->UnitDifference(this->Point(tet[0]), this->Point(tet[k]), x[k]);
        }
        double center[3];
        for (int i = 0; i < 3; ++i)
        {
          center[i] = 0.25 * (x[1][i] + x[2][i] + x[3][i]);
        }
        for (int m = 0; m < 6; ++m)
        {
          const int a = EdgePairs[m][0], b = EdgePairs[m][1];
          double area = 0.0;
          for (int c = 0; c < 4; ++c)
          {
            if (c == a || c == b)
            {
              continue;
            }
            double mid[3], toFace[3], toCenter[3], n[3];
            for (int i = 0; i < 3; ++i)
            {
              mid[i] = 0.5 * (x[a][i] + x[b][i]);
              toFace[i] = (x[a][i] + x[b][i] + x[c][i]) / 3.0 - mid[i];
              toCenter[i] = center[i] - mid[i];
            }
            vtkMath::Cross(toFace, toCenter, n);
            area += 0.5 * vtkMath::Norm(n);
          }
          values[m] = area * L * L;
        }
      }
    });
    for (vtkIdType t = first; t < last; ++t)
    {
      const auto& edges = this->TetrahedronEdgeTable[t];
      for (int m = 0; m < 6; ++m)
      {
        const double w = part[6 * (t - first) + m];
        star1[edges[m]] += w;
        if (circumcentric)
        {
          const double l = lengths[edges[m]];
          const double pyramid = l * l * w / 6.0;
          voronoi[this->Tetrahedra[t][EdgePairs[m][0]]] += pyramid;
          voronoi[this->Tetrahedra[t][EdgePairs[m][1]]] += pyramid;
        }
      }
    }
  }
  if (!circumcentric)
  {
    vtkDECParallel::For(0, sizes[1], [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType e = begin; e < end; ++e)
      {
        star1[e] /= lengths[e];
      }
    });
  }
  else
  {
    cache[0].swap(voronoi);
  }
  return cache[degree];
}

const vtkDECComplexPrivate::SparseMatrix& vtkDECComplexPrivate::D2()
{
  std::lock_guard<std::recursive_mutex> lock(this->Mutex);
  if (!this->D2Cache)
  {
    // Column f holds the tetrahedra at f (ascending): the triangle-tetrahedron table itself.
    const vtkIdType nf = this->NumberOfTriangles();
    this->D2Cache.reset(new SparseMatrix(this->NumberOfTetrahedra(), nf));
    SparseMatrix& d2 = *this->D2Cache;
    d2.resizeNonZeros(static_cast<Eigen::Index>(this->TriangleTetrahedra.size()));
    vtkDECParallel::For(0, nf, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType f = begin; f < end; ++f)
      {
        d2.outerIndexPtr()[f] = static_cast<int>(this->TriangleTetrahedronOffsets[f]);
        for (vtkIdType h = this->TriangleTetrahedronOffsets[f];
             h < this->TriangleTetrahedronOffsets[f + 1]; ++h)
        {
          const vtkIdType t = this->TriangleTetrahedra[h];
          d2.innerIndexPtr()[h] = static_cast<int>(t);
          d2.valuePtr()[h] = this->TriangleSign(t, f);
        }
      }
    });
    d2.outerIndexPtr()[nf] = static_cast<int>(this->TriangleTetrahedra.size());
  }
  return *this->D2Cache;
}
