// SPDX-License-Identifier: BSD-3-Clause
// A C++ user of DEC::Core and DEC::Filters: builds the complex of an octahedron and checks
// exact identities (d1 d0 = 0, Gauss-Bonnet, partition of area) and one filter.
#include "vtkCellArray.h"
#include "vtkDECAngleDefect.h"
#include "vtkDECComplex.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace
{
int failures = 0;
void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

using Sparse = std::map<std::pair<vtkIdType, vtkIdType>, double>;
Sparse Operator(vtkDECComplex* complex, int op)
{
  vtkNew<vtkIdTypeArray> rows, cols;
  vtkNew<vtkDoubleArray> values;
  complex->GetOperator(op, vtkDECComplex::Circumcentric, rows, cols, values);
  Sparse m;
  for (vtkIdType n = 0; n < values->GetNumberOfValues(); ++n)
  {
    m[{ rows->GetValue(n), cols->GetValue(n) }] += values->GetValue(n);
  }
  return m;
}
}

int main()
{
  // Octahedron with outward orientation: V = 6, E = 12, F = 8, chi = 2.
  const double p[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  const vtkIdType t[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
    { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  vtkNew<vtkPoints> points;
  for (const auto& q : p)
  {
    points->InsertNextPoint(q);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& tri : t)
  {
    polys->InsertNextCell(3, tri);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);

  vtkNew<vtkDECComplex> complex;
  Check(complex->Build(mesh), "Build succeeds");
  Check(complex->GetNumberOfEdges() == 12, "12 edges");
  Check(complex->GetEulerCharacteristic() == 2, "chi = 2");

  // d1 d0 = 0 exactly.
  const Sparse d0 = Operator(complex, vtkDECComplex::D0);
  const Sparse d1 = Operator(complex, vtkDECComplex::D1);
  for (vtkIdType f = 0; f < 8; ++f)
  {
    for (vtkIdType v = 0; v < 6; ++v)
    {
      double sum = 0;
      for (vtkIdType e = 0; e < 12; ++e)
      {
        auto a = d1.find({ f, e });
        auto b = d0.find({ e, v });
        if (a != d1.end() && b != d0.end())
        {
          sum += a->second * b->second;
        }
      }
      Check(sum == 0.0, "d1 d0 = 0");
    }
  }

  // Each face has area sqrt(3)/2; the dual areas (all types) partition 8 of them.
  for (int type = 0; type < 3; ++type)
  {
    vtkNew<vtkIdTypeArray> rows, cols;
    vtkNew<vtkDoubleArray> values;
    complex->GetOperator(vtkDECComplex::Star0, type, rows, cols, values);
    double total = 0;
    for (vtkIdType n = 0; n < values->GetNumberOfValues(); ++n)
    {
      total += values->GetValue(n);
    }
    Check(std::abs(total - 8 * std::sqrt(3.0) / 2) < 1e-12, "sum of *0 is the area");
  }

  // Each vertex has four 60-degree angles: defect 2 pi - 4 pi / 3 = 2 pi / 3.
  vtkNew<vtkDECAngleDefect> defect;
  defect->SetInputData(mesh);
  defect->Update();
  vtkDataArray* values = defect->GetOutput()->GetPointData()->GetArray("AngleDefect");
  Check(values != nullptr, "AngleDefect array");
  double total = 0;
  for (vtkIdType v = 0; values && v < 6; ++v)
  {
    Check(std::abs(values->GetTuple1(v) - 2 * vtkMath::Pi() / 3) < 1e-14, "defect 2 pi / 3");
    total += values->GetTuple1(v);
  }
  Check(std::abs(total - 4 * vtkMath::Pi()) < 1e-13, "Gauss-Bonnet");
  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
