// SPDX-License-Identifier: BSD-3-Clause
// vtkDECBettiNumbers outside the pipeline, against the known topology of a sphere (1, 0, 1),
// a torus (1, 2, 1; genus 1), a disk (1, 0, 0; one boundary loop) and their disjoint union.
#include "TestDECMeshes.h"

#include "vtkDECBettiNumbers.h"
#include "vtkDECComplexPrivate.h"

#include <initializer_list>

#include "vtkIdList.h"

using TestDEC::Check;

namespace
{
/// The disjoint union of meshes (points renumbered).
vtkSmartPointer<vtkPolyData> Union(std::initializer_list<vtkPolyData*> meshes)
{
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<vtkIdType, 3>> t;
  for (vtkPolyData* mesh : meshes)
  {
    const vtkIdType offset = static_cast<vtkIdType>(p.size());
    for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
    {
      std::array<double, 3> x;
      mesh->GetPoint(v, x.data());
      p.push_back(x);
    }
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      mesh->GetCellPoints(c, ids);
      t.push_back({ offset + ids->GetId(0), offset + ids->GetId(1), offset + ids->GetId(2) });
    }
  }
  return TestDEC::FromArrays(p, t);
}

void Expect(vtkPolyData* mesh, vtkIdType b0, vtkIdType b1, vtkIdType b2, vtkIdType genus,
  vtkIdType loops, const char* what)
{
  auto complex = TestDEC::Complex(mesh);
  const vtkDECBettiNumbers b = vtkDECBettiNumbers::Compute(complex->GetPrivate(), 1000000);
  const bool ok = b.B0 == b0 && b.B1 == b1 && b.B2 == b2 && b.Genus == genus &&
    b.BoundaryLoops == loops && b.EulerCharacteristic == b0 - b1 + b2;
  if (!ok)
  {
    std::printf("%s: got b = (%lld, %lld, %lld), genus %lld, loops %lld, chi %lld\n", what,
      static_cast<long long>(b.B0), static_cast<long long>(b.B1), static_cast<long long>(b.B2),
      static_cast<long long>(b.Genus), static_cast<long long>(b.BoundaryLoops),
      static_cast<long long>(b.EulerCharacteristic));
  }
  Check(ok, what);
}
}

int main(int, char*[])
{
  auto sphere = TestDEC::Icosphere(1);
  auto torus = TestDEC::Torus(12, 8);
  auto disk = TestDEC::Grid(4);
  Expect(sphere, 1, 0, 1, 0, 0, "sphere: b = (1, 0, 1), genus 0");
  Expect(torus, 1, 2, 1, 1, 0, "torus: b = (1, 2, 1), genus 1");
  Expect(disk, 1, 0, 0, 0, 1, "disk: b = (1, 0, 0), one boundary loop");
  Expect(Union({ sphere, torus, disk }), 3, 2, 2, 1, 1, "disjoint union: the numbers add up");
  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}
