// SPDX-License-Identifier: BSD-3-Clause
// An installed vtkDEC used from C++: the angle defect of a triangulated sphere
// (vtkSphereSource, vtkTriangleFilter) sums to 4 pi and its Euler characteristic is 2
// (Gauss-Bonnet), each checked against the same numbers computed here from the mesh
// itself: V - E + F from its own edge set, 2 pi minus the corner angles at each point.
// vtkDECComplex (DEC::Core) counts the same edges. Exit status 0 only when all agree.
#include "vtkCellArray.h"
#include "vtkDECAngleDefect.h"
#include "vtkDECComplex.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>
#include <vector>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkDECAngleDefect> defect;
  defect->SetInputConnection(triangulate->GetOutputPort());
  defect->Update();
  vtkPolyData* mesh = triangulate->GetOutput();
  vtkPolyData* out = defect->GetOutput();

  // The mesh's own numbers.
  const vtkIdType nPoints = mesh->GetNumberOfPoints();
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  std::vector<double> angleSum(nPoints, 0.0);
  vtkIdType nTriangles = 0;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, cell);
    const vtkIdType n = cell->GetNumberOfIds();
    const vtkIdType* ids = cell->GetPointer(0);
    if (n != 3)
    {
      std::printf("FAILED: a cell with %lld points\n", static_cast<long long>(n));
      return 1;
    }
    ++nTriangles;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % 3], c = ids[(k + 2) % 3];
      edges.insert({ std::min(a, b), std::max(a, b) });
      double pa[3], pb[3], pc[3], u[3], v[3];
      mesh->GetPoint(a, pa);
      mesh->GetPoint(b, pb);
      mesh->GetPoint(c, pc);
      vtkMath::Subtract(pb, pa, u);
      vtkMath::Subtract(pc, pa, v);
      angleSum[a] += vtkMath::AngleBetweenVectors(u, v);
    }
  }
  const long long chi = static_cast<long long>(nPoints) - static_cast<long long>(edges.size()) +
    static_cast<long long>(nTriangles);
  double total = 0.0;
  for (double s : angleSum)
  {
    total += 2.0 * vtkMath::Pi() - s;
  }

  // vtkDEC's.
  vtkDataArray* defects = out->GetPointData()->GetArray("AngleDefect");
  vtkDataArray* euler = out->GetFieldData()->GetArray("EulerCharacteristic");
  if (!defects || !euler || defects->GetNumberOfTuples() != nPoints)
  {
    std::printf("FAILED: no AngleDefect point array or EulerCharacteristic field\n");
    return 1;
  }
  double decTotal = 0.0, worst = 0.0;
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    decTotal += defects->GetTuple1(i);
    worst = std::max(worst, std::abs(defects->GetTuple1(i) - (2.0 * vtkMath::Pi() - angleSum[i])));
  }
  vtkNew<vtkDECComplex> complex;
  const bool built = complex->Build(mesh);

  std::printf("points %lld edges %zu triangles %lld\n", static_cast<long long>(nPoints),
    edges.size(), static_cast<long long>(nTriangles));
  std::printf("EulerCharacteristic %g (mesh: %lld)\n", euler->GetTuple1(0), chi);
  std::printf("TotalAngleDefect/pi %.15f (mesh: %.15f)\n", decTotal / vtkMath::Pi(),
    total / vtkMath::Pi());
  int failures = 0;
  if (chi != 2 || euler->GetTuple1(0) != 2.0)
  {
    std::printf("FAILED: Euler characteristic is not 2\n");
    ++failures;
  }
  if (std::abs(decTotal - 4.0 * vtkMath::Pi()) > 1e-9 || std::abs(total - 4.0 * vtkMath::Pi()) > 1e-9)
  {
    std::printf("FAILED: total angle defect is not 4 pi\n");
    ++failures;
  }
  if (worst > 1e-12)
  {
    std::printf("FAILED: a point's angle defect differs by %g from the mesh's\n", worst);
    ++failures;
  }
  if (!built || complex->GetNumberOfEdges() != static_cast<vtkIdType>(edges.size()))
  {
    std::printf("FAILED: vtkDECComplex has %lld edges\n",
      static_cast<long long>(built ? complex->GetNumberOfEdges() : -1));
    ++failures;
  }
  std::printf(failures ? "consumer: %d failure(s)\n" : "consumer: OK\n", failures);
  return failures ? 1 : 0;
}
