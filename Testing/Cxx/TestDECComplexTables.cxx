// SPDX-License-Identifier: BSD-3-Clause
// The complex's edge tables against references computed here from the triangles with
// std::map (edges in (i, j) order, their triangles, signs, boundary and non-manifold edges,
// orientation conflicts), on closed, open, non-manifold and badly oriented meshes; and the
// same tables from the sort's 32-bit and 64-bit entries.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"

#include <algorithm>
#include <set>

using TestDEC::Check;

namespace
{
using Triangles = std::vector<std::array<vtkIdType, 3>>;

Triangles TrianglesOf(vtkPolyData* mesh)
{
  Triangles t;
  vtkIdType npts;
  const vtkIdType* ids;
  auto polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    t.push_back({ ids[0], ids[1], ids[2] });
  }
  return t;
}

/// Edge (i < j) -> its triangles in ascending order with +1 where the triangle runs i -> j.
std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::pair<vtkIdType, int>>> Reference(
  const Triangles& t)
{
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::pair<vtkIdType, int>>> edges;
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(t.size()); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[f][(k + 1) % 3], b = t[f][(k + 2) % 3];
      edges[{ std::min(a, b), std::max(a, b) }].push_back({ f, a < b ? 1 : -1 });
    }
  }
  return edges;
}

void Compare(vtkDECComplexPrivate& core, const Triangles& t, const char* what)
{
  const auto reference = Reference(t);
  bool same = core.NumberOfEdges() == static_cast<vtkIdType>(reference.size());
  vtkIdType e = 0, boundary = 0, nonManifold = 0;
  std::set<vtkIdType> boundaryVertices;
  for (const auto& item : reference)
  {
    if (!same || e >= core.NumberOfEdges())
    {
      same = false;
      break;
    }
    const auto& triangles = item.second;
    same = same && core.Edges[e][0] == item.first.first && core.Edges[e][1] == item.first.second;
    same = same && core.EdgeDegree(e) == static_cast<vtkIdType>(triangles.size());
    int forward = 0, backward = 0;
    for (std::size_t n = 0; same && n < triangles.size(); ++n)
    {
      const vtkIdType f = core.EdgeTriangles[core.EdgeTriangleOffsets[e] + n];
      same = f == triangles[n].first && core.EdgeSign(f, e) == triangles[n].second;
      same = same && core.TriangleEdges[f][core.EdgeSlot(f, e)] == e;
      (triangles[n].second > 0 ? forward : backward)++;
    }
    same = same && core.EdgeHasOrientationConflict[e] == (forward > 1 || backward > 1 ? 1 : 0);
    if (triangles.size() == 1)
    {
      ++boundary;
      boundaryVertices.insert(item.first.first);
      boundaryVertices.insert(item.first.second);
    }
    nonManifold += triangles.size() > 2 ? 1 : 0;
    ++e;
  }
  same = same && core.NumberOfBoundaryEdges == boundary &&
    core.NumberOfNonManifoldEdges == nonManifold;
  for (vtkIdType v = 0; same && v < core.NumberOfVertices; ++v)
  {
    same = (core.VertexIsBoundary[v] != 0) == (boundaryVertices.count(v) > 0);
  }
  Check(same, what);
}
}

int main(int, char*[])
{
  auto sphere = TestDEC::Icosphere(3);
  auto disk = TestDEC::Grid(6);
  auto torus = TestDEC::Torus(10, 6);
  // A disk with a fin (an edge of three triangles), a bow tie and two flipped triangles.
  Triangles odd = TrianglesOf(disk);
  const vtkIdType n = disk->GetNumberOfPoints();
  std::vector<std::array<double, 3>> points(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    disk->GetPoint(v, points[v].data());
  }
  points.push_back({ 0.3, 0.3, 1.0 });
  points.push_back({ 2.0, 2.0, 0.5 });
  points.push_back({ 2.5, 2.0, 0.5 });
  for (const auto& item : Reference(odd))
  {
    if (item.second.size() == 2)
    {
      odd.push_back({ item.first.first, item.first.second, n }); // a third triangle on it
      break;
    }
  }
  odd.push_back({ odd[0][0], n + 1, n + 2 }); // touches the disk at one corner only
  std::swap(odd[3][0], odd[3][1]);            // flipped: two conflicts or more
  std::swap(odd[20][1], odd[20][2]);
  auto oddMesh = TestDEC::FromArrays(points, odd);

  for (vtkPolyData* mesh : { sphere.Get(), disk.Get(), torus.Get(), oddMesh.Get() })
  {
    auto complex = TestDEC::Complex(mesh);
    auto& core = complex->GetPrivate();
    const Triangles t = TrianglesOf(mesh);
    Compare(core, t, "edge tables from 32-bit sort entries match the reference");
    core.BuildEdges(/*wideIndices=*/true);
    Compare(core, t, "edge tables from 64-bit sort entries match the reference");
  }
  auto complex = TestDEC::Complex(oddMesh);
  Check(complex->GetPrivate().NumberOfNonManifoldEdges == 1, "the fin is one non-manifold edge");
  Check(std::count(complex->GetPrivate().EdgeHasOrientationConflict.begin(),
          complex->GetPrivate().EdgeHasOrientationConflict.end(), 1) >= 2,
    "the flipped triangles give orientation conflicts");
  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}
