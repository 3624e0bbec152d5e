// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPrepareMesh.h"
#include "vtkDECPartition.h"
#include "vtkMultiProcessController.h"
#include "vtkMath.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPropertyRange.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDECComplex.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkDECPrepareMesh);

vtkDECSetClampedPropertyMacro(vtkDECPrepareMesh, Tolerance, double, 0.0, 1.0);

namespace
{
/// Normal (b - a) x (c - a) of triangle (a, b, c), not normalised.
inline void TriangleNormal(const double* a, const double* b, const double* c, double* n)
{
  double u[3], w[3];
  vtkMath::Subtract(b, a, u);
  vtkMath::Subtract(c, a, w);
  vtkMath::Cross(u, w, n);
}

/**
 * The faces being prepared, in compressed rows: face f has corners
 * Offsets[f] .. Offsets[f + 1] - 1. Ids holds the current point ids (after
 * merging), Corners the input point ids the corners had in the input (for
 * the corner texture coordinates), Source the input cell id.
 */
struct Faces
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Ids;
  std::vector<vtkIdType> Corners;
  std::vector<vtkIdType> Source;
  std::vector<unsigned char> IsStrip;
  std::vector<unsigned char> Flipped;

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Source.size()); }
  vtkIdType Count(vtkIdType f) const { return this->Offsets[f + 1] - this->Offsets[f]; }
  bool IsTriangle(vtkIdType f) const { return !this->IsStrip[f] && this->Count(f) == 3; }

  void Add(vtkIdType n, const vtkIdType* ids, vtkIdType source, bool strip = false)
  {
    this->Ids.insert(this->Ids.end(), ids, ids + n);
    this->Corners.insert(this->Corners.end(), ids, ids + n);
    this->Offsets.push_back(static_cast<vtkIdType>(this->Ids.size()));
    this->Source.push_back(source);
    this->IsStrip.push_back(strip ? 1 : 0);
    this->Flipped.push_back(0);
  }
  void AddTriangle(vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType source)
  {
    const vtkIdType t[3] = { a, b, c };
    this->Add(3, t, source);
  }

  /// Keep the faces with keep[f] != 0, in order.
  void Compact(const std::vector<unsigned char>& keep)
  {
    vtkIdType nf = 0, nc = 0;
    for (vtkIdType f = 0; f < this->Size(); ++f)
    {
      if (!keep[f])
      {
        continue;
      }
      const vtkIdType begin = this->Offsets[f], end = this->Offsets[f + 1];
      for (vtkIdType k = begin; k < end; ++k, ++nc)
      {
        this->Ids[nc] = this->Ids[k];
        this->Corners[nc] = this->Corners[k];
      }
      this->Source[nf] = this->Source[f];
      this->IsStrip[nf] = this->IsStrip[f];
      this->Flipped[nf] = this->Flipped[f];
      this->Offsets[nf + 1] = nc;
      ++nf;
    }
    this->Offsets.resize(nf + 1);
    this->Ids.resize(nc);
    this->Corners.resize(nc);
    this->Source.resize(nf);
    this->IsStrip.resize(nf);
    this->Flipped.resize(nf);
  }
};

/// Splits quads and polygons into triangles (step 1).
class Triangulator
{
public:
  explicit Triangulator(const std::vector<double>& points)
    : P(points)
  {
  }

  vtkIdType Fallbacks = 0;

  void Quad(const vtkIdType* q, vtkIdType source, Faces& faces) const
  {
    const double *p0 = this->X(q[0]), *p1 = this->X(q[1]), *p2 = this->X(q[2]),
                 *p3 = this->X(q[3]);
    double a1[3], a2[3], b1[3], b2[3];
    TriangleNormal(p0, p1, p2, a1);
    TriangleNormal(p0, p2, p3, a2);
    TriangleNormal(p0, p1, p3, b1);
    TriangleNormal(p1, p2, p3, b2);
    // A split is "folded" when its two triangles face opposite ways: the
    // diagonal lies outside a non-convex quad.
    const bool validA = vtkMath::Dot(a1, a2) > 0.0, validB = vtkMath::Dot(b1, b2) > 0.0;
    bool useA = vtkMath::Distance2BetweenPoints(p0, p2) <= vtkMath::Distance2BetweenPoints(p1, p3);
    if (validA != validB)
    {
      useA = validA;
    }
    if (useA)
    {
      faces.AddTriangle(q[0], q[1], q[2], source);
      faces.AddTriangle(q[0], q[2], q[3], source);
    }
    else
    {
      faces.AddTriangle(q[0], q[1], q[3], source);
      faces.AddTriangle(q[1], q[2], q[3], source);
    }
  }

  /**
   * Ear clipping in the polygon's best-fit plane (the plane normal to its
   * area vector), always clipping the ear of best shape. An ear is a convex
   * corner whose triangle contains no other remaining corner, not even on
   * its edges (so a corner on a straight side is never left in a zero-area
   * triangle). Clipping a corner only changes whether its two neighbours are
   * ears, so the whole polygon costs O(n^2). Falls back to a fan from the
   * first corner when no ear is left (a flat polygon, one folded or
   * self-intersecting so that no corner is an ear, or one that repeats a
   * point).
   * (vtkPolygon::EarCutTriangulation of VTK 9.2 is not used: it fails on
   * some convex, planar pentagons of double-torus-3-holes.off.)
   */
  void Polygon(vtkIdType n, const vtkIdType* ids, vtkIdType source, Faces& faces)
  {
    double normal[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType i = 1; i + 1 < n; ++i)
    {
      double tn[3];
      TriangleNormal(this->X(ids[0]), this->X(ids[i]), this->X(ids[i + 1]), tn);
      normal[0] += tn[0];
      normal[1] += tn[1];
      normal[2] += tn[2];
    }
    const double length = vtkMath::Norm(normal);
    bool ok = length > 0.0;
    if (ok)
    {
      // 2D coordinates in the plane, counter-clockwise seen from the normal.
      double w[3] = { normal[0] / length, normal[1] / length, normal[2] / length };
      double u[3];
      const double helper[3] = { std::abs(w[0]) < 0.9 ? 1.0 : 0.0, std::abs(w[0]) < 0.9 ? 0.0 : 1.0,
        0.0 };
      vtkMath::Cross(helper, w, u);
      const double ul = vtkMath::Norm(u);
      u[0] /= ul;
      u[1] /= ul;
      u[2] /= ul;
      double v[3];
      vtkMath::Cross(w, u, v);
      this->Q.resize(2 * n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        double d[3];
        vtkMath::Subtract(this->X(ids[i]), this->X(ids[0]), d);
        this->Q[2 * i] = vtkMath::Dot(d, u);
        this->Q[2 * i + 1] = vtkMath::Dot(d, v);
      }
      this->Next.resize(n);
      this->Prev.resize(n);
      this->Quality.assign(n, -1.0);
      for (vtkIdType i = 0; i < n; ++i)
      {
        this->Next[i] = (i + 1) % n;
        this->Prev[i] = (i + n - 1) % n;
      }
      this->Out.clear();
      for (vtkIdType i = 0; i < n; ++i)
      {
        this->Quality[i] = this->EarQuality(i);
      }
      vtkIdType remaining = n;
      bool rescanned = false;
      while (remaining > 3)
      {
        vtkIdType best = -1;
        for (vtkIdType i = 0; i < n; ++i)
        {
          if (this->Quality[i] > 0.0 && (best < 0 || this->Quality[i] > this->Quality[best]))
          {
            best = i;
          }
        }
        if (best < 0 && !rescanned)
        {
          // Removing a corner can also unblock ears that are not its
          // neighbours; look at every remaining corner again once.
          rescanned = true;
          for (vtkIdType i = 0; i < n; ++i)
          {
            if (this->Quality[i] != -2.0)
            {
              this->Quality[i] = this->EarQuality(i);
            }
          }
          continue;
        }
        if (best < 0)
        {
          ok = false;
          break;
        }
        rescanned = false;
        const vtkIdType a = this->Prev[best], c = this->Next[best];
        this->Out.push_back({ a, best, c });
        this->Next[a] = c;
        this->Prev[c] = a;
        this->Quality[best] = -2.0; // removed
        --remaining;
        this->Quality[a] = this->EarQuality(a);
        this->Quality[c] = this->EarQuality(c);
      }
      if (ok)
      {
        vtkIdType i = 0;
        while (this->Quality[i] == -2.0)
        {
          ++i;
        }
        this->Out.push_back({ this->Prev[i], i, this->Next[i] });
      }
    }
    if (!ok)
    {
      ++this->Fallbacks;
      for (vtkIdType i = 1; i + 1 < n; ++i)
      {
        faces.AddTriangle(ids[0], ids[i], ids[i + 1], source);
      }
      return;
    }
    for (const auto& t : this->Out)
    {
      faces.AddTriangle(ids[t[0]], ids[t[1]], ids[t[2]], source);
    }
  }

private:
  const double* X(vtkIdType i) const { return this->P.data() + 3 * i; }

  /// Twice the signed area of the 2D triangle (a, b, c).
  double Orient(vtkIdType a, vtkIdType b, vtkIdType c) const
  {
    const double* q = this->Q.data();
    return (q[2 * b] - q[2 * a]) * (q[2 * c + 1] - q[2 * a + 1]) -
      (q[2 * b + 1] - q[2 * a + 1]) * (q[2 * c] - q[2 * a]);
  }

  /**
   * Shape of the ear at corner i, 4 sqrt(3) A / (sum of squared edges), in
   * (0, 1] (1: equilateral), or 0 when i is not an ear.
   */
  double EarQuality(vtkIdType i) const
  {
    const vtkIdType a = this->Prev[i], c = this->Next[i];
    const double* q = this->Q.data();
    auto d2 = [q](vtkIdType x, vtkIdType y) {
      const double dx = q[2 * x] - q[2 * y], dy = q[2 * x + 1] - q[2 * y + 1];
      return dx * dx + dy * dy;
    };
    const double twiceArea = this->Orient(a, i, c);
    const double sum = d2(a, i) + d2(i, c) + d2(c, a);
    const double longest2 = std::max({ d2(a, i), d2(i, c), d2(c, a) });
    if (!(twiceArea > 1e-12 * longest2))
    {
      return 0.0; // reflex or flat corner
    }
    for (vtkIdType j = this->Next[c]; j != a; j = this->Next[j])
    {
      if (this->Orient(a, i, j) >= 0.0 && this->Orient(i, c, j) >= 0.0 &&
        this->Orient(c, a, j) >= 0.0)
      {
        return 0.0; // another corner inside or on the ear
      }
    }
    return 2.0 * std::sqrt(3.0) * twiceArea / sum;
  }

  const std::vector<double>& P;
  std::vector<double> Q;
  std::vector<vtkIdType> Next, Prev;
  std::vector<double> Quality;
  std::vector<std::array<vtkIdType, 3>> Out;
};

/// rep[i]: the input point i is merged into (rep[i] <= i), exact positions.
/// Not vtkStaticCleanPolyData: it does the same merge but is slower on the
/// unwelded soups OBJ files give (1.3M triangles, 3.9M points: 4.3 s against
/// 3.1 s here, both on a loaded 2-core machine; 1.2 s here unloaded), and it
/// would not give the per-corner input ids the id maps need.
void MergeExact(const std::vector<double>& P, vtkIdType n, std::vector<vtkIdType>& rep)
{
  std::vector<vtkIdType> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&P](vtkIdType a, vtkIdType b) {
    const double *x = P.data() + 3 * a, *y = P.data() + 3 * b;
    if (x[0] != y[0])
      return x[0] < y[0];
    if (x[1] != y[1])
      return x[1] < y[1];
    if (x[2] != y[2])
      return x[2] < y[2];
    return a < b;
  });
  for (vtkIdType k = 0; k < n;)
  {
    const double* x = P.data() + 3 * order[k];
    vtkIdType m = k + 1;
    while (m < n)
    {
      const double* y = P.data() + 3 * order[m];
      if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
      {
        break;
      }
      ++m;
    }
    for (vtkIdType j = k; j < m; ++j)
    {
      rep[order[j]] = order[k]; // the smallest id of the group
    }
    k = m;
  }
}

struct BinKey
{
  std::int64_t I, J, K;
  bool operator==(const BinKey& o) const { return I == o.I && J == o.J && K == o.K; }
  bool operator<(const BinKey& o) const
  {
    return I != o.I ? I < o.I : (J != o.J ? J < o.J : K < o.K);
  }
};
struct BinKeyHash
{
  std::size_t operator()(const BinKey& k) const
  {
    std::uint64_t h = static_cast<std::uint64_t>(k.I) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(k.J) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.K) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

/**
 * rep[i] with a distance tolerance: points in id order; each point not yet
 * merged becomes the representative of every unmerged point within `tol` of
 * it. Points are binned on a grid of cells no smaller than the tolerance and
 * about the mean point spacing of a surface (so a bin holds a few points);
 * a neighbouring bin is searched only when the point is within the tolerance
 * of the face they share.
 */
void MergeWithTolerance(const std::vector<double>& P, vtkIdType n, const double bounds[6],
  double tol, double diagonal, std::vector<vtkIdType>& rep)
{
  // The bin size also keeps bin indices far from int64 overflow.
  const double h = std::max({ tol, diagonal * std::ldexp(1.0, -50),
    diagonal / std::sqrt(static_cast<double>(n)) });
  // Rounding of the bin coordinates is far below this slack.
  const double reach = tol + 1e-9 * h + 1e-12 * diagonal;
  std::vector<BinKey> keys(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* x = P.data() + 3 * i;
    keys[i] = { static_cast<std::int64_t>(std::floor((x[0] - bounds[0]) / h)),
      static_cast<std::int64_t>(std::floor((x[1] - bounds[2]) / h)),
      static_cast<std::int64_t>(std::floor((x[2] - bounds[4]) / h)) };
  }
  std::vector<vtkIdType> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&keys](vtkIdType a, vtkIdType b) {
    return keys[a] == keys[b] ? a < b : keys[a] < keys[b];
  });
  std::unordered_map<BinKey, std::pair<vtkIdType, vtkIdType>, BinKeyHash> bins;
  bins.reserve(static_cast<std::size_t>(n));
  for (vtkIdType k = 0; k < n;)
  {
    vtkIdType m = k + 1;
    while (m < n && keys[order[m]] == keys[order[k]])
    {
      ++m;
    }
    bins.emplace(keys[order[k]], std::make_pair(k, m));
    k = m;
  }
  const double tol2 = tol * tol;
  std::fill(rep.begin(), rep.end(), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (rep[i] >= 0)
    {
      continue;
    }
    rep[i] = i;
    const double* x = P.data() + 3 * i;
    const BinKey& key = keys[i];
    const std::int64_t k3[3] = { key.I, key.J, key.K };
    int lo[3], hi[3];
    for (int c = 0; c < 3; ++c)
    {
      const double offset = (x[c] - bounds[2 * c]) - static_cast<double>(k3[c]) * h;
      lo[c] = offset <= reach ? -1 : 0;
      hi[c] = h - offset <= reach ? 1 : 0;
    }
    for (int di = lo[0]; di <= hi[0]; ++di)
    {
      for (int dj = lo[1]; dj <= hi[1]; ++dj)
      {
        for (int dk = lo[2]; dk <= hi[2]; ++dk)
        {
          auto found = bins.find({ key.I + di, key.J + dj, key.K + dk });
          if (found == bins.end())
          {
            continue;
          }
          for (vtkIdType k = found->second.first; k < found->second.second; ++k)
          {
            const vtkIdType j = order[k];
            if (rep[j] < 0 && vtkMath::Distance2BetweenPoints(x, P.data() + 3 * j) <= tol2)
            {
              rep[j] = i;
            }
          }
        }
      }
    }
  }
}

/**
 * Step 3: remove triangles that repeat a point or have zero area relative to
 * their longest edge (2 A <= 1e-12 l_max^2, the test of
 * vtkDECComplexPrivate::NumberOfDegenerateTriangles, same arithmetic), and
 * polygons of fewer than three corners. Returns the number removed.
 */
vtkIdType RemoveDegenerate(Faces& faces, const std::vector<double>& P)
{
  vtkIdType removed = 0;
  std::vector<unsigned char> keep(faces.Size(), 1);
  for (vtkIdType f = 0; f < faces.Size(); ++f)
  {
    if (faces.IsStrip[f])
    {
      continue;
    }
    const vtkIdType n = faces.Count(f);
    if (n > 3)
    {
      continue; // polygons kept with TriangulatePolygons off are not tested
    }
    bool bad = n < 3;
    if (!bad)
    {
      const vtkIdType* t = faces.Ids.data() + faces.Offsets[f];
      bad = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
      if (!bad)
      {
        const double *a = P.data() + 3 * t[0], *b = P.data() + 3 * t[1],
                     *c = P.data() + 3 * t[2];
        double normal[3];
        TriangleNormal(a, b, c, normal);
        const double longest =
          std::sqrt(std::max({ vtkMath::Distance2BetweenPoints(a, b), vtkMath::Distance2BetweenPoints(b, c), vtkMath::Distance2BetweenPoints(c, a) }));
        bad = !(vtkMath::Norm(normal) > 1e-12 * longest * longest);
      }
    }
    if (bad)
    {
      keep[f] = 0;
      ++removed;
    }
  }
  if (removed > 0)
  {
    faces.Compact(keep);
  }
  return removed;
}

/**
 * Step 4: remove triangles on the same point set as an earlier triangle. The
 * triangles are bucketed by their smallest point id (a counting sort), then
 * sorted within each bucket. Returns the number removed.
 */
// Not vtkRemoveDuplicatePolys: its std::map of sorted vertex sets takes
// 10.4 s on a clean 1.3M-triangle mesh against 0.29 s for this sort, and it
// keeps no map from output faces back to input cells.
vtkIdType RemoveDuplicates(Faces& faces, vtkIdType numPoints)
{
  vtkIdType removed = 0;
  struct Key
  {
    vtkIdType B, C, F;
  };
  std::vector<vtkIdType> bucket(numPoints + 1, 0);
  for (vtkIdType f = 0; f < faces.Size(); ++f)
  {
    if (faces.IsTriangle(f))
    {
      const vtkIdType* t = faces.Ids.data() + faces.Offsets[f];
      ++bucket[std::min({ t[0], t[1], t[2] }) + 1];
    }
  }
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<Key> keys(bucket[numPoints]);
  {
    std::vector<vtkIdType> fill(bucket.begin(), bucket.end() - 1);
    for (vtkIdType f = 0; f < faces.Size(); ++f)
    {
      if (faces.IsTriangle(f))
      {
        const vtkIdType* t = faces.Ids.data() + faces.Offsets[f];
        std::array<vtkIdType, 3> v{ { t[0], t[1], t[2] } };
        std::sort(v.begin(), v.end());
        keys[fill[v[0]]++] = { v[1], v[2], f };
      }
    }
  }
  std::vector<unsigned char> keep(faces.Size(), 1);
  for (vtkIdType a = 0; a < numPoints; ++a)
  {
    auto begin = keys.begin() + bucket[a], end = keys.begin() + bucket[a + 1];
    if (end - begin < 2)
    {
      continue;
    }
    std::sort(begin, end, [](const Key& x, const Key& y) {
      return x.B != y.B ? x.B < y.B : (x.C != y.C ? x.C < y.C : x.F < y.F);
    });
    for (auto k = begin + 1; k < end; ++k)
    {
      if (k->B == (k - 1)->B && k->C == (k - 1)->C)
      {
        keep[k->F] = 0;
        ++removed;
      }
    }
  }
  if (removed > 0)
  {
    faces.Compact(keep);
  }
  return removed;
}

/**
 * Step 5: make the faces a manifold by giving every point one copy per fan.
 * A corner is a (face, point) incidence; the corners of a point are joined
 * across every manifold edge at it (an edge of exactly two faces, whatever
 * their winding), never across a boundary edge or a non-manifold edge (three
 * or more faces). Each class of joined corners is a fan. The fan of a point
 * that comes first in face order keeps the point's id; every further fan gets
 * a new point, numbered from numPoints on in the order the fans are met, whose
 * source is appended to copySource. Since a face has two edges at each of its
 * corners, a fan is a path or a cycle of faces, and only a face at the end of
 * a path can lie on a non-manifold edge: so after the split every edge has at
 * most two faces and every point one fan. A manifold mesh is left unchanged.
 * Half-edges are bucketed by their smaller point id (a counting sort) and
 * sorted within each bucket; the fans are found by union-find on the corners.
 */
void SplitIntoFans(Faces& faces, vtkIdType numPoints, std::vector<vtkIdType>& copySource,
  vtkIdType& splitEdges, vtkIdType& splitVertices)
{
  const vtkIdType nf = faces.Size();
  auto isSurface = [&faces](vtkIdType f) { return !faces.IsStrip[f] && faces.Count(f) >= 3; };
  struct HalfEdge
  {
    vtkIdType Hi;       // the larger point id
    vtkIdType CornerLo; // corner (index into faces.Ids) at the smaller point id
    vtkIdType CornerHi; // corner at the larger one
  };
  std::vector<vtkIdType> bucket(numPoints + 1, 0);
  auto forEachHalfEdge = [&](auto&& visit) {
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (!isSurface(f))
      {
        continue;
      }
      const vtkIdType begin = faces.Offsets[f], n = faces.Count(f);
      for (vtkIdType k = 0; k < n; ++k)
      {
        const vtkIdType c0 = begin + k, c1 = begin + (k + 1) % n;
        const vtkIdType u = faces.Ids[c0], v = faces.Ids[c1];
        if (u != v)
        {
          visit(u < v ? c0 : c1, u < v ? c1 : c0);
        }
      }
    }
  };
  forEachHalfEdge([&](vtkIdType lo, vtkIdType) { ++bucket[faces.Ids[lo] + 1]; });
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<HalfEdge> halfEdges(bucket[numPoints]);
  {
    std::vector<vtkIdType> fill(bucket.begin(), bucket.end() - 1);
    forEachHalfEdge([&](vtkIdType lo, vtkIdType hi) {
      halfEdges[fill[faces.Ids[lo]]++] = { faces.Ids[hi], lo, hi };
    });
  }

  // Union-find on the corners, joined across manifold edges.
  std::vector<vtkIdType> parent(faces.Ids.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](vtkIdType c) {
    while (parent[c] != c)
    {
      parent[c] = parent[parent[c]];
      c = parent[c];
    }
    return c;
  };
  auto unite = [&](vtkIdType a, vtkIdType b) {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent[std::max(a, b)] = std::min(a, b);
    }
  };
  for (vtkIdType lo = 0; lo < numPoints; ++lo)
  {
    const auto first = halfEdges.begin() + bucket[lo], last = halfEdges.begin() + bucket[lo + 1];
    std::sort(first, last, [](const HalfEdge& a, const HalfEdge& b) {
      return a.Hi != b.Hi ? a.Hi < b.Hi : a.CornerLo < b.CornerLo;
    });
    for (auto k = first; k < last;)
    {
      auto m = k + 1;
      while (m < last && m->Hi == k->Hi)
      {
        ++m;
      }
      if (m - k == 2)
      {
        unite(k->CornerLo, (k + 1)->CornerLo);
        unite(k->CornerHi, (k + 1)->CornerHi);
      }
      else if (m - k > 2)
      {
        ++splitEdges;
      }
      k = m;
    }
  }
  halfEdges.clear();
  halfEdges.shrink_to_fit();

  // One point per fan: the first fan of a point keeps its id.
  std::vector<vtkIdType> pointOfFan(faces.Ids.size(), -1);
  std::vector<unsigned char> state(numPoints, 0); // 1: has a fan, 2: split
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (!isSurface(f))
    {
      continue;
    }
    for (vtkIdType c = faces.Offsets[f]; c < faces.Offsets[f + 1]; ++c)
    {
      const vtkIdType root = find(c);
      if (pointOfFan[root] < 0)
      {
        const vtkIdType v = faces.Ids[c];
        if (state[v] == 0)
        {
          state[v] = 1;
          pointOfFan[root] = v;
        }
        else
        {
          if (state[v] == 1)
          {
            state[v] = 2;
            ++splitVertices;
          }
          pointOfFan[root] = numPoints + static_cast<vtkIdType>(copySource.size());
          copySource.push_back(v);
        }
      }
      faces.Ids[c] = pointOfFan[root];
    }
  }
}

/**
 * Step 6: flip faces so that the two faces of every manifold edge traverse it
 * in opposite directions, breadth first from the lowest face of each
 * component; components with a conflict are left as they were.
 */
void Orient(Faces& faces, vtkIdType numPoints, vtkIdType& flipped, vtkIdType& nonOrientable)
{
  const vtkIdType nf = faces.Size();
  // Half-edges bucketed by their smaller point id (a counting sort), then
  // sorted within each bucket by the larger id and the face.
  struct HalfEdge
  {
    vtkIdType Hi, F;
    bool Forward; // traversed from the smaller id to the larger
  };
  auto isOrientable = [&faces](vtkIdType f) {
    return !faces.IsStrip[f] && faces.Count(f) >= 3;
  };
  // Every side (u, v), u != v, of every orientable face, in face order.
  auto forEachSide = [&](auto&& visit) {
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (!isOrientable(f))
      {
        continue;
      }
      const vtkIdType n = faces.Count(f);
      const vtkIdType* ids = faces.Ids.data() + faces.Offsets[f];
      for (vtkIdType k = 0; k < n; ++k)
      {
        const vtkIdType u = ids[k], v = ids[(k + 1) % n];
        if (u != v)
        {
          visit(u, v, f);
        }
      }
    }
  };
  // Counting sort of the sides by their smaller end.
  std::vector<vtkIdType> bucket(numPoints + 1, 0);
  forEachSide([&](vtkIdType u, vtkIdType v, vtkIdType) { ++bucket[std::min(u, v) + 1]; });
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<HalfEdge> halfEdges(bucket[numPoints]);
  {
    std::vector<vtkIdType> fill(bucket.begin(), bucket.end() - 1);
    forEachSide([&](vtkIdType u, vtkIdType v, vtkIdType f) {
      halfEdges[fill[std::min(u, v)]++] = { std::max(u, v), f, u < v };
    });
  }
  // Face adjacency through manifold edges (exactly two faces), in compressed
  // rows; Same is true when both faces traverse the edge the same way.
  std::vector<vtkIdType> degree(nf + 1, 0);
  std::vector<std::size_t> manifold;
  for (vtkIdType lo = 0; lo < numPoints; ++lo)
  {
    const std::size_t first = bucket[lo], last = bucket[lo + 1];
    std::sort(halfEdges.begin() + first, halfEdges.begin() + last,
      [](const HalfEdge& a, const HalfEdge& b) { return a.Hi != b.Hi ? a.Hi < b.Hi : a.F < b.F; });
    for (std::size_t k = first; k < last;)
    {
      std::size_t m = k + 1;
      while (m < last && halfEdges[m].Hi == halfEdges[k].Hi)
      {
        ++m;
      }
      if (m - k == 2 && halfEdges[k].F != halfEdges[k + 1].F)
      {
        manifold.push_back(k);
        ++degree[halfEdges[k].F + 1];
        ++degree[halfEdges[k + 1].F + 1];
      }
      k = m;
    }
  }
  std::partial_sum(degree.begin(), degree.end(), degree.begin());
  std::vector<vtkIdType> neighbors(degree[nf]);
  std::vector<unsigned char> same(degree[nf]);
  {
    std::vector<vtkIdType> fill(degree.begin(), degree.end() - 1);
    for (std::size_t k : manifold)
    {
      const HalfEdge &a = halfEdges[k], &b = halfEdges[k + 1];
      const unsigned char s = a.Forward == b.Forward ? 1 : 0;
      neighbors[fill[a.F]] = b.F;
      same[fill[a.F]++] = s;
      neighbors[fill[b.F]] = a.F;
      same[fill[b.F]++] = s;
    }
  }
  halfEdges.clear();
  halfEdges.shrink_to_fit();

  // Breadth first from the lowest face of each component.
  std::vector<signed char> flip(nf, -1);
  std::vector<vtkIdType> queue;
  queue.reserve(nf);
  for (vtkIdType seed = 0; seed < nf; ++seed)
  {
    if (flip[seed] >= 0 || !isOrientable(seed))
    {
      continue;
    }
    const std::size_t first = queue.size();
    queue.push_back(seed);
    flip[seed] = 0;
    bool conflict = false;
    for (std::size_t q = first; q < queue.size(); ++q)
    {
      const vtkIdType f = queue[q];
      for (vtkIdType k = degree[f]; k < degree[f + 1]; ++k)
      {
        const vtkIdType g = neighbors[k];
        const signed char want = static_cast<signed char>(flip[f] ^ same[k]);
        if (flip[g] < 0)
        {
          flip[g] = want;
          queue.push_back(g);
        }
        else if (flip[g] != want)
        {
          conflict = true;
        }
      }
    }
    if (conflict)
    {
      ++nonOrientable;
      for (std::size_t q = first; q < queue.size(); ++q)
      {
        flip[queue[q]] = 0; // left as it was
      }
    }
  }
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (flip[f] > 0)
    {
      ++flipped;
      faces.Flipped[f] = 1;
      const vtkIdType begin = faces.Offsets[f] + 1, end = faces.Offsets[f + 1];
      std::reverse(faces.Ids.begin() + begin, faces.Ids.begin() + end);
      std::reverse(faces.Corners.begin() + begin, faces.Corners.begin() + end);
    }
  }
}

void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkDECFilterUtilities::SetFieldValue<vtkIdTypeArray>(fd, name, value);
}

/// Cell arrays whose sign follows the face orientation.
bool DependsOnOrientation(vtkDataArray* array, vtkCellData* cd)
{
  if (!array)
  {
    return false;
  }
  if (array == cd->GetNormals())
  {
    return true;
  }
  vtkInformation* info = array->HasInformation() ? array->GetInformation() : nullptr;
  return info && info->Has(vtkDECComplex::FORM_DEGREE()) &&
    info->Get(vtkDECComplex::FORM_DEGREE()) == 2 &&
    !(info->Has(vtkDECComplex::FORM_IS_DUAL()) && info->Get(vtkDECComplex::FORM_IS_DUAL()));
}
/// What each step did, for the field data and the summary warning.
struct PreparationCounts
{
  vtkIdType Triangulated = 0, Fallbacks = 0, Merged = 0, Unused = 0, NonFinite = 0,
            Degenerate = 0, Duplicates = 0, SplitEdges = 0, SplitVertices = 0, AddedPoints = 0,
            Flipped = 0, NonOrientable = 0, VertsAndLines = 0, NonTriangles = 0;

  void Write(vtkFieldData* outFD) const
  {
    AddCount(outFD, "NumberOfTriangulatedPolygons", this->Triangulated);
    AddCount(outFD, "NumberOfFanTriangulationFallbacks", this->Fallbacks);
    AddCount(outFD, "NumberOfMergedPoints", this->Merged);
    AddCount(outFD, "NumberOfRemovedUnusedPoints", this->Unused);
    AddCount(outFD, "NumberOfRemovedNonFinitePoints", this->NonFinite);
    AddCount(outFD, "NumberOfRemovedDegenerateTriangles", this->Degenerate);
    AddCount(outFD, "NumberOfRemovedDuplicateTriangles", this->Duplicates);
    AddCount(outFD, "NumberOfSplitEdges", this->SplitEdges);
    AddCount(outFD, "NumberOfSplitVertices", this->SplitVertices);
    AddCount(outFD, "NumberOfAddedPoints", this->AddedPoints);
    AddCount(outFD, "NumberOfFlippedTriangles", this->Flipped);
    AddCount(outFD, "NumberOfNonOrientableComponents", this->NonOrientable);
    AddCount(outFD, "NumberOfRemovedVertsAndLines", this->VertsAndLines);
  }

  /// "what: count; ..." for every non-zero count ("" when nothing was done).
  std::string Summary() const
  {
    std::ostringstream msg;
    const char* sep = "";
    auto item = [&](vtkIdType count, const char* text) {
      if (count > 0)
      {
        msg << sep << text << " " << count;
        sep = "; ";
      }
    };
    item(this->Triangulated, "triangulated polygons and strips:");
    item(this->Fallbacks, "polygons fanned after ear clipping failed:");
    item(this->Merged, "merged points:");
    item(this->Degenerate, "removed degenerate triangles:");
    item(this->Duplicates, "removed duplicate triangles:");
    item(this->SplitEdges, "non-manifold edges cut open:");
    item(this->SplitVertices, "points split into one per fan:");
    item(this->AddedPoints, "points added by the split:");
    item(this->Flipped, "flipped triangles:");
    item(this->Unused, "removed unused points:");
    item(this->NonFinite, "of them with NaN or infinite coordinates:");
    item(this->VertsAndLines, "dropped verts and lines:");
    item(this->NonOrientable, "non-orientable components (left as they were):");
    item(this->NonTriangles, "faces that are not triangles (TriangulatePolygons is off):");
    return msg.str();
  }
};

/// The input points as doubles, with a flag per point for NaN / Inf.
struct InputPoints
{
  std::vector<double> P;
  std::vector<unsigned char> Finite;
  vtkIdType NumberOfNonFinite = 0, FirstNonFinite = -1;

  explicit InputPoints(vtkPoints* points)
  {
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    this->P.resize(3 * static_cast<std::size_t>(n));
    this->Finite.assign(n, 1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double* x = this->P.data() + 3 * i;
      points->GetPoint(i, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        this->Finite[i] = 0;
        if (this->NumberOfNonFinite++ == 0)
        {
          this->FirstNonFinite = i;
        }
      }
    }
  }
  vtkIdType Size() const { return static_cast<vtkIdType>(this->Finite.size()); }
  std::string Describe(vtkIdType i) const
  {
    std::ostringstream text;
    const double* x = this->P.data() + 3 * i;
    text << "point " << i << " (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
    return text.str();
  }
};

enum class StepResult
{
  Done,
  Failed,  // error in `error`
  Aborted, // the algorithm's abort flag was seen
};

/**
 * Step 1: the polys and strips as faces, triangulated when `triangulate`
 * (quads on the shorter diagonal, larger polygons by ear clipping, strips
 * unrolled). Fails on an id out of range or a face on a NaN / Inf point.
 */
StepResult ReadFaces(vtkAlgorithm* self, vtkPolyData* input, const InputPoints& points,
  bool triangulate, Faces& faces, Triangulator& triangulator, PreparationCounts& counts,
  std::string& error)
{
  const vtkIdType numInPoints = points.Size();
  const vtkIdType numPolys = input->GetNumberOfPolys();
  const vtkIdType numStrips = input->GetNumberOfStrips();
  const std::vector<unsigned char>& finite = points.Finite;
  vtkIdType& triangulated = counts.Triangulated;
  faces.Ids.reserve(3 * static_cast<std::size_t>(numPolys));
  faces.Corners.reserve(3 * static_cast<std::size_t>(numPolys));
  faces.Source.reserve(2 * static_cast<std::size_t>(numPolys + numStrips));
  faces.Offsets.reserve(2 * static_cast<std::size_t>(numPolys + numStrips) + 1);
  {
    vtkIdType source = input->GetNumberOfVerts() + input->GetNumberOfLines();
    vtkIdType outOfRange = -1, nonFiniteCell = -1, nonFinitePoint = -1;
    auto checkIds = [&](vtkIdType n, const vtkIdType* ids) {
      for (vtkIdType k = 0; k < n; ++k)
      {
        if (ids[k] < 0 || ids[k] >= numInPoints)
        {
          outOfRange = source;
          return false;
        }
        if (!finite[ids[k]])
        {
          nonFiniteCell = source;
          nonFinitePoint = ids[k];
          return false;
        }
      }
      return true;
    };
    auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell(), ++source)
    {
      vtkIdType n;
      const vtkIdType* ids;
      polys->GetCurrentCell(n, ids);
      if (!checkIds(n, ids))
      {
        break;
      }
      if (!triangulate || n <= 3)
      {
        faces.Add(n, ids, source);
      }
      else
      {
        ++triangulated;
        if (n == 4)
        {
          triangulator.Quad(ids, source, faces);
        }
        else
        {
          triangulator.Polygon(n, ids, source, faces);
        }
      }
      if ((source & 0xffff) == 0 && self->CheckAbort())
      {
        return StepResult::Aborted;
      }
    }
    auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
    for (strips->GoToFirstCell();
         outOfRange < 0 && nonFiniteCell < 0 && !strips->IsDoneWithTraversal();
         strips->GoToNextCell(), ++source)
    {
      vtkIdType n;
      const vtkIdType* ids;
      strips->GetCurrentCell(n, ids);
      if (!checkIds(n, ids))
      {
        break;
      }
      if (!triangulate)
      {
        faces.Add(n, ids, source, /*strip=*/true);
      }
      else if (n < 3)
      {
        faces.Add(n, ids, source); // removed as degenerate by step 3
      }
      else
      {
        ++triangulated;
        for (vtkIdType i = 0; i + 2 < n; ++i)
        {
          if (i % 2 == 0)
          {
            faces.AddTriangle(ids[i], ids[i + 1], ids[i + 2], source);
          }
          else
          {
            faces.AddTriangle(ids[i + 1], ids[i], ids[i + 2], source);
          }
        }
      }
    }
    if (outOfRange >= 0)
    {
      error = "cell " + std::to_string(outOfRange) + " uses a point id out of range (the mesh has " +
        std::to_string(numInPoints) + " points)";
      return StepResult::Failed;
    }
    if (nonFiniteCell >= 0)
    {
      error = points.Describe(nonFinitePoint) + ", used by cell " + std::to_string(nonFiniteCell) +
        ", has a NaN or infinite coordinate (" + std::to_string(points.NumberOfNonFinite) +
        " such points in all): fix or remove it first";
      return StepResult::Failed;
    }
  }
  return StepResult::Done;
}

/**
 * Step 2: rep[i], the point that input point i is merged into (rep[i] <= i;
 * itself when not merged). Points with NaN or Inf coordinates (used by no
 * face) are not merged. Returns the number of merged points.
 */
vtkIdType MergePointIds(const InputPoints& points, bool merge, double tolerance,
  std::vector<vtkIdType>& rep)
{
  const vtkIdType numInPoints = points.Size();
  const vtkIdType numNonFinite = points.NumberOfNonFinite;
  const std::vector<double>& P = points.P;
  const std::vector<unsigned char>& finite = points.Finite;
  vtkIdType merged = 0;
  rep.resize(numInPoints);
  std::iota(rep.begin(), rep.end(), 0);
  if (merge && numInPoints - numNonFinite > 1)
  {
    // Points with NaN or Inf coordinates (used by no face) are not merged:
    // the others are merged on their own, keeping their id order.
    std::vector<vtkIdType> finiteIds;
    std::vector<double> finiteP;
    if (numNonFinite > 0)
    {
      for (vtkIdType i = 0; i < numInPoints; ++i)
      {
        if (finite[i])
        {
          finiteIds.push_back(i);
          finiteP.insert(finiteP.end(), P.begin() + 3 * i, P.begin() + 3 * i + 3);
        }
      }
    }
    const std::vector<double>& mergeP = numNonFinite > 0 ? finiteP : P;
    const vtkIdType mergeN = numInPoints - numNonFinite;
    double bounds[6] = { std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity() };
    for (vtkIdType i = 0; i < mergeN; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        bounds[2 * c] = std::min(bounds[2 * c], mergeP[3 * i + c]);
        bounds[2 * c + 1] = std::max(bounds[2 * c + 1], mergeP[3 * i + c]);
      }
    }
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    const double tol = tolerance * diagonal;
    std::vector<vtkIdType> mergeRep(mergeN);
    if (tol > 0.0)
    {
      MergeWithTolerance(mergeP, mergeN, bounds, tol, diagonal, mergeRep);
    }
    else
    {
      MergeExact(mergeP, mergeN, mergeRep);
    }
    for (vtkIdType k = 0; k < mergeN; ++k)
    {
      if (numNonFinite > 0)
      {
        rep[finiteIds[k]] = finiteIds[mergeRep[k]];
      }
      else
      {
        rep[k] = mergeRep[k];
      }
    }
    for (vtkIdType i = 0; i < numInPoints; ++i)
    {
      merged += rep[i] != i ? 1 : 0;
    }
  }
  return merged;
}

/**
 * The output: the kept points (and the split copies) with their point data and
 * DECInputPointId, the faces (polys, then strips) with their cell data (flipped
 * 2-forms negated), DECInputCellId and CornerTextureCoordinates, the input's
 * field data less the edge table and 1-forms, DECOutputPointIds. Returns the
 * number of output polygons.
 */
vtkIdType WriteOutput(vtkPolyData* input, vtkPolyData* output, const Faces& faces,
  const std::vector<vtkIdType>& rep, const std::vector<vtkIdType>& newId,
  const std::vector<vtkIdType>& copySource, vtkIdType numOutPoints, PreparationCounts& counts)
{
  vtkPoints* inPoints = input->GetPoints();
  const vtkIdType numInPoints = input->GetNumberOfPoints();
  const vtkIdType numWorkPoints = static_cast<vtkIdType>(newId.size());
  vtkFieldData* outFD = output->GetFieldData();
  vtkIdType& nonTriangles = counts.NonTriangles;
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(inPoints ? inPoints->GetDataType() : VTK_FLOAT);
  outPoints->SetNumberOfPoints(numOutPoints);
  vtkNew<vtkIdList> srcPoints, dstPoints;
  srcPoints->SetNumberOfIds(numOutPoints);
  dstPoints->SetNumberOfIds(numOutPoints);
  vtkNew<vtkIdTypeArray> inputPointIds;
  inputPointIds->SetName("DECInputPointId");
  inputPointIds->SetNumberOfTuples(numOutPoints);
  for (vtkIdType w = 0; w < numWorkPoints; ++w)
  {
    const vtkIdType j = newId[w];
    if (j >= 0)
    {
      const vtkIdType i = w < numInPoints ? w : copySource[w - numInPoints];
      outPoints->GetData()->SetTuple(j, i, inPoints->GetData());
      srcPoints->SetId(j, i);
      dstPoints->SetId(j, j);
      inputPointIds->SetValue(j, i);
    }
  }
  output->SetPoints(outPoints);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, numOutPoints);
  outPD->CopyData(inPD, srcPoints, dstPoints);
  outPD->AddArray(inputPointIds);
  // Cells: polys first, then strips (only with TriangulatePolygons off).
  const vtkIdType nf = faces.Size();
  std::vector<vtkIdType> cellOrder;
  cellOrder.reserve(nf);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (faces.IsStrip[f] == pass)
      {
        cellOrder.push_back(f);
      }
    }
  }
  vtkIdType numOutPolys = 0;
  vtkNew<vtkIdTypeArray> polyOffsets, polyConn, stripOffsets, stripConn;
  polyOffsets->InsertNextValue(0);
  stripOffsets->InsertNextValue(0);
  polyConn->Allocate(static_cast<vtkIdType>(faces.Ids.size()));
  for (vtkIdType f : cellOrder)
  {
    vtkIdTypeArray* conn = faces.IsStrip[f] ? stripConn : polyConn;
    vtkIdTypeArray* offsets = faces.IsStrip[f] ? stripOffsets : polyOffsets;
    for (vtkIdType k = faces.Offsets[f]; k < faces.Offsets[f + 1]; ++k)
    {
      conn->InsertNextValue(newId[faces.Ids[k]]);
    }
    offsets->InsertNextValue(conn->GetNumberOfValues());
    numOutPolys += faces.IsStrip[f] ? 0 : 1;
    nonTriangles += faces.IsTriangle(f) ? 0 : 1;
  }
  vtkNew<vtkCellArray> outPolys, outStrips;
  outPolys->SetData(polyOffsets, polyConn);
  output->SetPolys(outPolys);
  if (stripOffsets->GetNumberOfValues() > 1)
  {
    outStrips->SetData(stripOffsets, stripConn);
    output->SetStrips(outStrips);
  }

  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  vtkNew<vtkIdList> srcCells, dstCells;
  srcCells->SetNumberOfIds(nf);
  dstCells->SetNumberOfIds(nf);
  vtkNew<vtkIdTypeArray> inputCellIds;
  inputCellIds->SetName("DECInputCellId");
  inputCellIds->SetNumberOfTuples(nf);
  for (vtkIdType c = 0; c < nf; ++c)
  {
    srcCells->SetId(c, faces.Source[cellOrder[c]]);
    dstCells->SetId(c, c);
    inputCellIds->SetValue(c, faces.Source[cellOrder[c]]);
  }
  outCD->CopyAllocate(inCD, nf);
  outCD->CopyData(inCD, srcCells, dstCells);
  for (int a = 0; a < outCD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = outCD->GetArray(a);
    if (!DependsOnOrientation(array, outCD))
    {
      continue;
    }
    for (vtkIdType c = 0; c < nf; ++c)
    {
      if (faces.Flipped[cellOrder[c]])
      {
        for (int comp = 0; comp < array->GetNumberOfComponents(); ++comp)
        {
          array->SetComponent(c, comp, -array->GetComponent(c, comp));
        }
      }
    }
  }
  outCD->AddArray(inputCellIds);
  if (vtkDataArray* tcoords = inPD->GetTCoords())
  {
    vtkNew<vtkDoubleArray> corners;
    corners->SetName("CornerTextureCoordinates");
    corners->SetNumberOfComponents(6);
    corners->SetNumberOfTuples(nf);
    const int nc = std::min(tcoords->GetNumberOfComponents(), 2);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (vtkIdType c = 0; c < nf; ++c)
    {
      const vtkIdType f = cellOrder[c];
      const bool triangle = faces.IsTriangle(f);
      for (int k = 0; k < 3; ++k)
      {
        for (int comp = 0; comp < 2; ++comp)
        {
          corners->SetComponent(c, 2 * k + comp,
            triangle && comp < nc ? tcoords->GetComponent(faces.Corners[faces.Offsets[f] + k], comp)
                                  : (triangle ? 0.0 : nan));
        }
      }
    }
    outCD->AddArray(corners);
  }
  // Field data: the input's, less the edge table and 1-forms, plus the counts.
  vtkFieldData* inFD = input->GetFieldData();
  for (int a = 0; a < inFD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = inFD->GetAbstractArray(a);
    const char* name = array->GetName();
    if (name && std::string(name) == vtkDECComplex::EdgesArrayName())
    {
      continue;
    }
    if (array->HasInformation() && array->GetInformation()->Has(vtkDECComplex::FORM_DEGREE()))
    {
      continue;
    }
    outFD->AddArray(array);
  }
  vtkNew<vtkIdTypeArray> outputPointIds;
  outputPointIds->SetName("DECOutputPointIds");
  outputPointIds->SetNumberOfTuples(numInPoints);
  for (vtkIdType i = 0; i < numInPoints; ++i)
  {
    outputPointIds->SetValue(i, newId[rep[i]]);
  }
  outFD->AddArray(outputPointIds);
  return numOutPolys;
}
/// Which of steps 3 to 7 run.
struct RepairSteps
{
  bool RemoveDegenerate, RemoveDuplicates, SplitNonManifold, Orient, RemoveUnused;
};

/**
 * Steps 3 to 6 on the faces (degenerate and duplicate triangles, non-manifold
 * splits, orientation) and step 7: newId, the output id of every input point
 * and split copy (-1 where merged away or unused); copySource, the point each
 * copy (ids numInPoints and up) copies. False when aborted (reported).
 */
bool RepairFaces(vtkAlgorithm* self, const RepairSteps& steps, const InputPoints& points,
  const std::vector<vtkIdType>& rep, Faces& faces, std::vector<vtkIdType>& copySource,
  std::vector<vtkIdType>& newId, vtkIdType& numOutPoints, PreparationCounts& counts)
{
  const vtkIdType numInPoints = points.Size();
  auto aborted = [self](double progress) {
    self->UpdateProgress(progress);
    if (self->CheckAbort())
    {
      vtkDECFilterUtilities::ReportAbort(self);
      return true;
    }
    return false;
  };
  // Steps 3 to 6: degenerate and duplicate triangles, non-manifold splits, orientation.
  if (steps.RemoveDegenerate)
  {
    counts.Degenerate = RemoveDegenerate(faces, points.P);
  }
  if (aborted(0.5))
  {
    return false;
  }
  if (steps.RemoveDuplicates)
  {
    counts.Duplicates = RemoveDuplicates(faces, numInPoints);
  }
  if (aborted(0.6))
  {
    return false;
  }
  // Points numInPoints and up are the copies made by step 5; copySource holds
  // the point each one copies.
  if (steps.SplitNonManifold)
  {
    SplitIntoFans(faces, numInPoints, copySource, counts.SplitEdges, counts.SplitVertices);
    counts.AddedPoints = static_cast<vtkIdType>(copySource.size());
  }
  const vtkIdType numWorkPoints = numInPoints + counts.AddedPoints;
  if (aborted(0.65))
  {
    return false;
  }
  if (steps.Orient)
  {
    Orient(faces, numWorkPoints, counts.Flipped, counts.NonOrientable);
  }
  if (aborted(0.75))
  {
    return false;
  }

  // Step 7: unused points; the point maps.
  std::vector<unsigned char> used(numWorkPoints, 0);
  for (vtkIdType id : faces.Ids)
  {
    used[id] = 1;
  }
  newId.assign(numWorkPoints, -1);
  numOutPoints = 0;
  for (vtkIdType i = 0; i < numWorkPoints; ++i)
  {
    if (i < numInPoints && rep[i] != i)
    {
      continue;
    }
    if (steps.RemoveUnused && !used[i])
    {
      ++counts.Unused;
      counts.NonFinite += i < numInPoints && !points.Finite[i] ? 1 : 0;
      continue;
    }
    newId[i] = numOutPoints++;
  }

  return true;
}

} // namespace

int vtkDECPrepareMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("the output must be vtkPolyData");
    return 0;
  }
  output->Initialize();
  int ranksWithData = 1;
  const bool distributed = vtkDECPartition::ForRequest(
    vtkMultiProcessController::GetGlobalController(), outputVector->GetInformationObject(0),
    vtkDataObject::GetData(inputVector[0], 0), ranksWithData) != nullptr;
  const bool othersEmpty = distributed && ranksWithData <= 1;
  if (distributed && ranksWithData > 1)
  {
    vtkErrorMacro("the input is split over several processes and welding, splitting and "
                  "orienting need the whole mesh: gather it to one process first (Aggregate "
                  "Dataset, Number Of Target Processes 1)");
    return 0;
  }
  vtkSmartPointer<vtkPolyData> surface;
  std::string surfaceNote, surfaceError;
  vtkPolyData* input = vtkDECFilterUtilities::SurfaceOf(
    vtkDataObject::GetData(inputVector[0], 0), surface, surfaceNote, surfaceError);
  if (!input)
  {
    vtkErrorMacro(<< surfaceError);
    return 0;
  }
  const vtkIdType numInPoints = input->GetNumberOfPoints();
  const vtkIdType numFacesIn = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  PreparationCounts counts;
  counts.VertsAndLines = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (numFacesIn == 0)
  {
    if (!othersEmpty) // another rank holds the mesh: an empty piece is expected
    {
      vtkWarningMacro("input has no polygons or triangle strips ("
        << numInPoints << " points, " << counts.VertsAndLines
        << " verts and lines); the output is empty");
    }
    counts.Write(output->GetFieldData());
    return 1;
  }
  // Each step checks the abort flag after it (and reports it).
  auto aborted = [this](double progress) {
    this->UpdateProgress(progress);
    if (this->CheckAbort())
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return true;
    }
    return false;
  };

  // Step 1: faces, triangulated or not. NaN / Inf points are refused where a face uses them.
  const InputPoints points(input->GetPoints());
  Faces faces;
  Triangulator triangulator(points.P);
  std::string error;
  const StepResult read = ReadFaces(
    this, input, points, this->TriangulatePolygons, faces, triangulator, counts, error);
  if (read != StepResult::Done)
  {
    if (read == StepResult::Aborted)
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return 1;
    }
    vtkErrorMacro(<< error);
    return 0;
  }
  if (points.NumberOfNonFinite > 0 && !this->RemoveUnusedPoints)
  {
    vtkErrorMacro(<< points.Describe(points.FirstNonFinite)
                  << " has a NaN or infinite coordinate (" << points.NumberOfNonFinite
                  << " such points in all, used by no polygon or strip): turn "
                     "RemoveUnusedPoints on to drop them");
    return 0;
  }
  counts.Fallbacks = triangulator.Fallbacks;
  if (aborted(0.25))
  {
    return 1;
  }

  // Step 2: merge points.
  std::vector<vtkIdType> rep;
  counts.Merged = MergePointIds(points, this->MergePoints, this->Tolerance, rep);
  if (counts.Merged > 0)
  {
    for (auto& id : faces.Ids)
    {
      id = rep[id];
    }
  }
  if (aborted(0.4))
  {
    return 1;
  }

  // Steps 3 to 7: repairs on the faces, then the point maps.
  std::vector<vtkIdType> copySource, newId;
  vtkIdType numOutPoints = 0;
  const RepairSteps steps{ this->RemoveDegenerateTriangles, this->RemoveDuplicateTriangles,
    this->SplitNonManifold, this->OrientConsistently, this->RemoveUnusedPoints };
  if (!RepairFaces(this, steps, points, rep, faces, copySource, newId, numOutPoints, counts))
  {
    return 1; // aborted, reported
  }
  const vtkIdType numOutPolys =
    WriteOutput(input, output, faces, rep, newId, copySource, numOutPoints, counts);
  counts.Write(output->GetFieldData());
  vtkDECFilterUtilities::MarkBookkeepingArrays(output);
  vtkDECFilterUtilities::NoteExtractedSurface(output, surfaceNote);
  const std::string summary = counts.Summary();
  if (!summary.empty())
  {
    vtkWarningMacro("prepared the mesh (" << numInPoints << " points, " << numFacesIn
                                          << " polygons and strips in; " << numOutPoints
                                          << " points, " << numOutPolys << " faces out): "
                                          << summary);
  }
  this->UpdateProgress(1.0);
  return 1;
}

int vtkDECPrepareMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    vtkDECFilterUtilities::AcceptAnyDataSet(info);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkDECPrepareMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TriangulatePolygons: " << this->TriangulatePolygons << "\n";
  os << indent << "MergePoints: " << this->MergePoints << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "RemoveDegenerateTriangles: " << this->RemoveDegenerateTriangles << "\n";
  os << indent << "RemoveDuplicateTriangles: " << this->RemoveDuplicateTriangles << "\n";
  os << indent << "SplitNonManifold: " << this->SplitNonManifold << "\n";
  os << indent << "OrientConsistently: " << this->OrientConsistently << "\n";
  os << indent << "RemoveUnusedPoints: " << this->RemoveUnusedPoints << "\n";
}
