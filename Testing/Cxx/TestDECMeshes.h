// SPDX-License-Identifier: BSD-3-Clause
// Meshes and checks shared by the C++ tests of the solver classes.
#ifndef TestDECMeshes_h
#define TestDECMeshes_h

#include "vtkCellArray.h"
#include "vtkDECComplex.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace TestDEC
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what);
    ++Failures();
  }
}

inline vtkSmartPointer<vtkPolyData> FromArrays(
  const std::vector<std::array<double, 3>>& points, const std::vector<std::array<vtkIdType, 3>>& triangles)
{
  vtkNew<vtkPoints> pts;
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles)
  {
    polys->InsertNextCell(3, t.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(pts);
  mesh->SetPolys(polys);
  return mesh;
}

/// The unit icosphere: an icosahedron split `level` times, points projected onto the sphere.
inline vtkSmartPointer<vtkPolyData> Icosphere(int level)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 },
    { 1, -g, 0 }, { 0, -1, g }, { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 },
    { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  std::vector<std::array<vtkIdType, 3>> t = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 },
    { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 },
    { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 },
    { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalize = [](std::array<double, 3> a) {
    const double r = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return std::array<double, 3>{ a[0] / r, a[1] / r, a[2] / r };
  };
  for (auto& q : p)
  {
    q = normalize(q);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> midpoints;
    auto midpoint = [&](vtkIdType a, vtkIdType b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoints.find(key);
      if (it != midpoints.end())
      {
        return it->second;
      }
      p.push_back(normalize(
        { p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2] }));
      const vtkIdType id = static_cast<vtkIdType>(p.size()) - 1;
      midpoints[key] = id;
      return id;
    };
    std::vector<std::array<vtkIdType, 3>> next;
    for (const auto& tri : t)
    {
      const vtkIdType ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]),
                      ca = midpoint(tri[2], tri[0]);
      next.push_back({ tri[0], ab, ca });
      next.push_back({ tri[1], bc, ab });
      next.push_back({ tri[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    t = next;
  }
  return FromArrays(p, t);
}

/// The square [0, 1]^2 as an n x n grid of right triangles, slightly sheared in y (not Delaunay
/// everywhere when `shear` is large).
inline vtkSmartPointer<vtkPolyData> Grid(int n, double shear = 0.0)
{
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<vtkIdType, 3>> t;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      p.push_back({ static_cast<double>(i) / n + shear * j / n, static_cast<double>(j) / n, 0.0 });
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.push_back({ a, b, d });
      t.push_back({ a, d, c });
    }
  }
  return FromArrays(p, t);
}

/// A torus of n x m quads split into triangles (major radius 2, minor 0.5).
inline vtkSmartPointer<vtkPolyData> Torus(int n, int m)
{
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<vtkIdType, 3>> t;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      p.push_back({ (2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u),
        0.5 * std::sin(v) });
    }
  }
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      t.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      t.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return FromArrays(p, t);
}

inline vtkSmartPointer<vtkDECComplex> Complex(vtkPolyData* mesh)
{
  auto complex = vtkSmartPointer<vtkDECComplex>::New();
  Check(complex->Build(mesh), "the complex builds");
  return complex;
}
}

#endif
