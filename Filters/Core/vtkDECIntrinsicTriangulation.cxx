// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECIntrinsicTriangulation.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace
{
/// One side of an interior edge: the triangle and the corner opposite the edge.
struct Side
{
  vtkIdType Face = -1;
  int Corner = -1;
};

/// Cotangent of the angle opposite side c in a triangle of sides a, b, c and area `area`.
inline double Cotangent(double a, double b, double c, double area)
{
  return (a * a + b * b - c * c) / (4.0 * area);
}
}

double vtkDECIntrinsicTriangulation::HeronArea(double a, double b, double c)
{
  // Kahan: sort a >= b >= c, keep the parentheses.
  if (a < b)
  {
    std::swap(a, b);
  }
  if (b < c)
  {
    std::swap(b, c);
  }
  if (a < b)
  {
    std::swap(a, b);
  }
  if (!(a > 0.0) || !std::isfinite(a))
  {
    return 0.0;
  }
  if (a >= 0x1p-64 && a <= 0x1p64)
  {
    // p (a fourth power of the lengths) cannot overflow here, nor underflow unless the
    // triangle is degenerate far below rounding: no rescaling needed (frexp and ldexp
    // cost more than the formula).
    const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
  }
  // At unit scale (a power of two, exact): p is a fourth power of the lengths.
  int exponent = 0;
  std::frexp(a, &exponent);
  a = std::ldexp(a, -exponent);
  b = std::ldexp(b, -exponent);
  c = std::ldexp(c, -exponent);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0.0 ? std::ldexp(0.25 * std::sqrt(p), 2 * exponent) : 0.0;
}

void vtkDECIntrinsicTriangulation::Build(vtkDECComplexPrivate& core, bool flip)
{
  this->Connect(core, flip);
  // Every operator on the triangulation reads these: computed once.
  this->Areas.resize(this->Triangles.size());
  this->Cotangents.assign(3 * this->Triangles.size(), 0.0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    const auto& te = this->TriangleEdges[t];
    const double l[3] = { this->EdgeLengths[te[0]], this->EdgeLengths[te[1]],
      this->EdgeLengths[te[2]] };
    const double a = HeronArea(l[0], l[1], l[2]);
    this->Areas[t] = a;
    if (!(a > 0.0))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Cotangents[3 * t + k] = Cotangent(l[(k + 1) % 3], l[(k + 2) % 3], l[k], a);
    }
  }
}

void vtkDECIntrinsicTriangulation::Connect(vtkDECComplexPrivate& core, bool flip)
{
  this->NumberOfVertices = core.NumberOfVertices;
  this->Triangles = core.Triangles;
  this->TriangleEdges = core.TriangleEdges;
  this->Edges = core.Edges;
  this->EdgeLengths = core.EdgeLengths();
  this->Flips = 0;
  this->SkippedFlips = 0;
  if (!flip)
  {
    return;
  }
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = this->NumberOfTriangles();
  auto& tris = this->Triangles;
  auto& tedges = this->TriangleEdges;
  auto& lengths = this->EdgeLengths;

  // Both sides of every edge of degree 2; faces on non-manifold edges are frozen.
  std::vector<std::array<Side, 2>> sides(ne);
  std::vector<unsigned char> hasSides(ne, 0), frozen(nf, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType degree = core.EdgeDegree(e);
    if (degree > 2)
    {
      for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
      {
        frozen[core.EdgeTriangles[h]] = 1;
      }
    }
    if (degree != 2)
    {
      continue;
    }
    hasSides[e] = 1;
    for (int s = 0; s < 2; ++s)
    {
      const vtkIdType t = core.EdgeTriangles[core.EdgeTriangleOffsets[e] + s];
      sides[e][s].Face = t;
      sides[e][s].Corner = tedges[t][0] == e ? 0 : (tedges[t][1] == e ? 1 : 2);
    }
  }

  auto length = [&](vtkIdType t, int corner) { return lengths[tedges[t][corner % 3]]; };
  auto area = [&](vtkIdType t) { return HeronArea(length(t, 0), length(t, 1), length(t, 2)); };
  // cot a + cot b of edge e (a, b opposite e), or +1 when e cannot be flipped.
  auto flippable = [&](vtkIdType e) {
    if (!hasSides[e])
    {
      return false;
    }
    const Side& s0 = sides[e][0];
    const Side& s1 = sides[e][1];
    if (s0.Face == s1.Face || frozen[s0.Face] || frozen[s1.Face])
    {
      return false;
    }
    const auto& f0 = tris[s0.Face];
    const auto& f1 = tris[s1.Face];
    const vtkIdType k = f0[s0.Corner], i = f0[(s0.Corner + 1) % 3], j = f0[(s0.Corner + 2) % 3];
    const vtkIdType l = f1[s1.Corner], p = f1[(s1.Corner + 1) % 3], q = f1[(s1.Corner + 2) % 3];
    return k != l && p == j && q == i;
  };
  auto cotangentSum = [&](vtkIdType e) {
    double sum = 0.0;
    for (int s = 0; s < 2; ++s)
    {
      const vtkIdType t = sides[e][s].Face;
      const int c = sides[e][s].Corner;
      const double a = area(t);
      if (!(a > 0.0))
      {
        return 0.0; // a flat triangle: leave it (and its edges) alone
      }
      sum += Cotangent(length(t, c + 1), length(t, c + 2), length(t, c), a);
    }
    return sum;
  };
  const double tolerance = 1e-12;

  std::vector<vtkIdType> stack;
  std::vector<unsigned char> queued(ne, 0);
  stack.reserve(ne);
  for (vtkIdType e = ne - 1; e >= 0; --e)
  {
    if (hasSides[e])
    {
      stack.push_back(e);
      queued[e] = 1;
    }
  }
  const vtkIdType maxFlips = 100 * ne + 1000;
  auto replace = [&](vtkIdType x, Side from, Side to) {
    if (!hasSides[x])
    {
      return;
    }
    for (int s = 0; s < 2; ++s)
    {
      if (sides[x][s].Face == from.Face && sides[x][s].Corner == from.Corner)
      {
        sides[x][s] = to;
        return;
      }
    }
  };
  while (!stack.empty() && this->Flips < maxFlips)
  {
    const vtkIdType e = stack.back();
    stack.pop_back();
    queued[e] = 0;
    if (!flippable(e) || !(cotangentSum(e) < -tolerance))
    {
      continue;
    }
    const vtkIdType t0 = sides[e][0].Face, t1 = sides[e][1].Face;
    const int c0 = sides[e][0].Corner, c1 = sides[e][1].Corner;
    const auto f0 = tris[t0];
    const auto f1 = tris[t1];
    const auto g0 = tedges[t0];
    const auto g1 = tedges[t1];
    const vtkIdType k = f0[c0], i = f0[(c0 + 1) % 3], j = f0[(c0 + 2) % 3];
    const vtkIdType l = f1[c1];
    const vtkIdType ejk = g0[(c0 + 1) % 3], eki = g0[(c0 + 2) % 3];
    const vtkIdType eil = g1[(c1 + 1) % 3], elj = g1[(c1 + 2) % 3];

    // Lay the quad out flat: i at the origin, j on +x, k above, l below.
    const double lij = lengths[e];
    const double lki = lengths[eki], ljk = lengths[ejk], lil = lengths[eil], llj = lengths[elj];
    const double xk = (lki * lki + lij * lij - ljk * ljk) / (2.0 * lij);
    const double yk = 2.0 * HeronArea(lij, ljk, lki) / lij;
    const double xl = (lil * lil + lij * lij - llj * llj) / (2.0 * lij);
    const double yl = -2.0 * HeronArea(lij, llj, lil) / lij;
    const double newLength = std::hypot(xk - xl, yk - yl);
    if (!(newLength > 0.0) || !std::isfinite(newLength))
    {
      continue;
    }

    auto id = [](vtkIdType x) { return static_cast<Index>(x); };
    tris[t0] = { id(k), id(i), id(l) };
    tedges[t0] = { id(eil), id(e), id(eki) };
    tris[t1] = { id(l), id(j), id(k) };
    tedges[t1] = { id(ejk), id(e), id(elj) };
    this->Edges[e] = { id(k), id(l) };
    lengths[e] = newLength;
    replace(ejk, Side{ t0, (c0 + 1) % 3 }, Side{ t1, 0 });
    replace(eki, Side{ t0, (c0 + 2) % 3 }, Side{ t0, 2 });
    replace(eil, Side{ t1, (c1 + 1) % 3 }, Side{ t0, 0 });
    replace(elj, Side{ t1, (c1 + 2) % 3 }, Side{ t1, 2 });
    sides[e][0] = Side{ t0, 1 };
    sides[e][1] = Side{ t1, 1 };
    ++this->Flips;
    for (vtkIdType x : { ejk, eki, eil, elj })
    {
      if (hasSides[x] && !queued[x])
      {
        queued[x] = 1;
        stack.push_back(x);
      }
    }
  }
  // Interior edges that are still not Delaunay (flip undefined here, or the cap).
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (hasSides[e] && sides[e][0].Face != sides[e][1].Face && cotangentSum(e) < -tolerance)
    {
      ++this->SkippedFlips;
    }
  }
}

const vtkDECIntrinsicTriangulation::SparseMatrix& vtkDECIntrinsicTriangulation::Stiffness() const
{
  std::lock_guard<std::mutex> lock(this->StiffnessMutex);
  if (this->StiffnessAssembled)
  {
    return this->StiffnessMatrix;
  }
  const auto& cots = this->CornerCotangents();
  std::vector<double> weights(this->Edges.size(), 0.0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      weights[this->TriangleEdges[t][k]] += 0.5 * cots[3 * t + k];
    }
  }
  std::vector<vtkDECComplexPrivate::Triplet> triplets;
  triplets.reserve(4 * this->Edges.size());
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    const int i = static_cast<int>(this->Edges[e][0]), j = static_cast<int>(this->Edges[e][1]);
    const double w = weights[e];
    triplets.emplace_back(i, i, w);
    triplets.emplace_back(j, j, w);
    triplets.emplace_back(i, j, -w);
    triplets.emplace_back(j, i, -w);
  }
  const int n = static_cast<int>(this->NumberOfVertices);
  this->StiffnessMatrix.resize(n, n);
  this->StiffnessMatrix.setFromTriplets(triplets.begin(), triplets.end());
  this->StiffnessAssembled = true;
  return this->StiffnessMatrix;
}

Eigen::VectorXd vtkDECIntrinsicTriangulation::Mass(int massType) const
{
  const auto& areas = this->TriangleAreas();
  const auto& cots = this->CornerCotangents();
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(this->NumberOfVertices);
  for (vtkIdType t = 0; t < this->NumberOfTriangles(); ++t)
  {
    const auto& tri = this->Triangles[t];
    const auto& te = this->TriangleEdges[t];
    const bool obtuse = cots[3 * t] < 0 || cots[3 * t + 1] < 0 || cots[3 * t + 2] < 0;
    for (int k = 0; k < 3; ++k)
    {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double l2 = this->EdgeLengths[te[k2]], l1 = this->EdgeLengths[te[k1]];
      const double voronoi = (l2 * l2 * cots[3 * t + k2] + l1 * l1 * cots[3 * t + k1]) / 8.0;
      double value;
      if (massType == vtkDECOptions::Barycentric)
      {
        value = areas[t] / 3.0;
      }
      else if (massType == vtkDECOptions::Circumcentric || !obtuse)
      {
        value = voronoi;
      }
      else
      {
        value = areas[t] * (cots[3 * t + k] < 0 ? 0.5 : 0.25);
      }
      mass[tri[k]] += value;
    }
  }
  return mass;
}

void vtkDECIntrinsicTriangulation::Layout(vtkIdType t, double xy[3][2]) const
{
  const auto& te = this->TriangleEdges[t];
  const double l0 = this->EdgeLengths[te[0]], l1 = this->EdgeLengths[te[1]],
               l2 = this->EdgeLengths[te[2]];
  xy[0][0] = 0.0;
  xy[0][1] = 0.0;
  xy[1][0] = l2;
  xy[1][1] = 0.0;
  xy[2][0] = (l1 * l1 + l2 * l2 - l0 * l0) / (2.0 * l2);
  xy[2][1] = 2.0 * HeronArea(l0, l1, l2) / l2;
}
