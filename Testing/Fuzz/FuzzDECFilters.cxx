// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary points (NaN, Inf, huge, tiny, coincident),
// arbitrary cells (out-of-range ids, repeated ids, quads, lines) and arbitrary
// arrays (wrong lengths, NaN) through the core and every DEC filter. A filter
// may refuse the input; it must never crash, hang or read out of bounds.
#include "FuzzDECBytes.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDECAngleDefect.h"
#include "vtkDECCurl.h"
#include "vtkDECCurvature.h"
#include "vtkDECDeRham.h"
#include "vtkDECDivergence.h"
#include "vtkDECEdgeMesh.h"
#include "vtkDECFlat.h"
#include "vtkDECGeodesicDistance.h"
#include "vtkDECGradient.h"
#include "vtkDECHodgeDecomposition.h"
#include "vtkDECPoissonSolve.h"
#include "vtkDECPrepareMesh.h"
#include "vtkDECSharp.h"
#include "vtkDECTopology.h"
#include "vtkDECComplex.h"
#include "vtkDECDualMesh.h"
#include "vtkDECExteriorDerivative.h"
#include "vtkDECHeatSolve.h"
#include "vtkDECHodgeStar.h"
#include "vtkDECLaplacian.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace
{
using Bytes = FuzzDECBytes;

vtkSmartPointer<vtkPolyData> MakeMesh(Bytes& bytes)
{
  const int numberOfPoints = 3 + bytes.Next() % 29;
  const int numberOfCells = bytes.Next() % 48;
  const double scale = std::pow(10.0, static_cast<int>(bytes.Next() % 21) - 10);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < numberOfPoints; ++i)
  {
    const double x = FuzzDECCoordinate(bytes, scale), y = FuzzDECCoordinate(bytes, scale),
                 z = FuzzDECCoordinate(bytes, scale);
    points->InsertNextPoint(x, y, z);
  }
  vtkNew<vtkCellArray> polys, lines;
  for (int c = 0; c < numberOfCells; ++c)
  {
    const std::uint8_t kind = bytes.Next();
    const int size = kind < 230 ? 3 : (kind < 245 ? 4 : 2);
    vtkIdType ids[4];
    for (int k = 0; k < size; ++k)
    {
      // -1 .. numberOfPoints: ids out of range on both sides are part of the game.
      ids[k] = static_cast<vtkIdType>(bytes.Next() % (numberOfPoints + 2)) - 1;
    }
    (size == 2 ? lines : polys)->InsertNextCell(size, ids);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (lines->GetNumberOfCells() > 0)
  {
    mesh->SetLines(lines);
  }
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  const int numberOfValues = bytes.Next() % 4 == 0 ? numberOfPoints - 1 : numberOfPoints;
  u->SetNumberOfComponents(1 + bytes.Next() % 3);
  u->SetNumberOfTuples(numberOfValues);
  for (vtkIdType i = 0; i < u->GetNumberOfValues(); ++i)
  {
    u->SetValue(i, FuzzDECCoordinate(bytes, 0.01));
  }
  mesh->GetPointData()->AddArray(u);
  vtkNew<vtkDoubleArray> w;
  w->SetName("w");
  w->SetNumberOfTuples(bytes.Next() % 80);
  w->Fill(0.5);
  mesh->GetFieldData()->AddArray(w);
  vtkNew<vtkDoubleArray> c;
  c->SetName("c");
  c->SetNumberOfTuples(mesh->GetNumberOfCells());
  c->Fill(1.0);
  mesh->GetCellData()->AddArray(c);
  return mesh;
}

void Run(vtkPolyDataAlgorithm* filter, vtkPolyData* mesh, int association, const char* name)
{
  filter->SetInputData(mesh);
  if (name)
  {
    filter->SetInputArrayToProcess(0, 0, 0, association, name);
  }
  filter->Update();
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  Bytes bytes{ data, size };
  vtkSmartPointer<vtkPolyData> mesh = MakeMesh(bytes);
  const std::uint8_t options = bytes.Next();

  vtkNew<vtkDECComplex> complex;
  if (complex->Build(mesh))
  {
    vtkNew<vtkIdTypeArray> rows, cols;
    vtkNew<vtkDoubleArray> values;
    for (int op = vtkDECComplex::D0; op <= vtkDECComplex::MixedMass; ++op)
    {
      complex->GetOperator(op, options % 3, rows, cols, values);
    }
    complex->GetNumberOfBoundaryLoops();
  }

  vtkNew<vtkDECDualMesh> dual;
  dual->SetDualType(options % 3);
  dual->SetOutputDualEdges((options & 8) != 0);
  Run(dual, mesh, 0, nullptr);

  const int association = (options >> 4) % 3; // points, cells or field data
  const char* names[3] = { "u", "c", "w" };
  vtkNew<vtkDECExteriorDerivative> derivative;
  derivative->SetDual((options & 64) != 0);
  Run(derivative, mesh, association, names[association]);

  vtkNew<vtkDECHodgeStar> star;
  star->SetDualType(options % 3);
  star->SetInverse((options & 128) != 0);
  Run(star, mesh, association, names[association]);

  vtkNew<vtkDECLaplacian> laplacian;
  laplacian->SetMass(static_cast<int>(options % 4)); // 2 is refused with a warning
  laplacian->SetWeak((options & 4) != 0);
  laplacian->SetFormulation((options >> 3) & 1);
  Run(laplacian, mesh, 0, "u");

  vtkNew<vtkDECHeatSolve> heat;
  heat->SetScheme(options % 3);
  heat->SetBoundaryCondition((options >> 2) & 1);
  heat->SetMass(static_cast<int>((options >> 4) % 4));
  heat->SetNumberOfSteps(1 + options % 4);
  heat->SetTime(((options >> 5) & 1) ? 1e3 : 1e-3);
  Run(heat, mesh, 0, "u");

  vtkNew<vtkDECAngleDefect> defect;
  defect->SetDualType(options % 3);
  Run(defect, mesh, 0, nullptr);

  // Issue 3 and 4 filters: defaults plus a few options from the same byte.
  vtkNew<vtkDECPrepareMesh> prepare;
  Run(prepare, mesh, 0, nullptr);
  vtkNew<vtkDECTopology> topology;
  Run(topology, mesh, 0, nullptr);
  vtkNew<vtkDECEdgeMesh> edges;
  edges->SetIncludeDualEdges((options & 2) != 0);
  Run(edges, mesh, 0, nullptr);
  vtkNew<vtkDECCurvature> curvature;
  Run(curvature, mesh, 0, nullptr);
  vtkNew<vtkDECDeRham> deRham;
  deRham->SetDegree(options % 3);
  deRham->SetExpression(options % 3 == 0 ? "x*y + z" : "y*iHat - x*jHat + z*kHat");
  Run(deRham, mesh, 0, nullptr);
  vtkNew<vtkDECGradient> gradient;
  Run(gradient, mesh, 0, "u");
  vtkNew<vtkDECFlat> flat;
  Run(flat, mesh, 0, "u");
  vtkNew<vtkDECSharp> sharp;
  Run(sharp, mesh, 2, "w");
  vtkNew<vtkDECDivergence> divergence;
  Run(divergence, mesh, 0, "u");
  vtkNew<vtkDECCurl> curl;
  Run(curl, mesh, 0, "u");
  vtkNew<vtkDECPoissonSolve> poisson;
  poisson->SetBoundaryCondition((options >> 1) & 1);
  poisson->SetIntrinsicDelaunay((options & 32) != 0);
  Run(poisson, mesh, 0, "u");
  vtkNew<vtkDECHodgeDecomposition> hodge;
  hodge->SetComputeHarmonicBasis((options & 16) != 0);
  Run(hodge, mesh, 2, "w");
  vtkNew<vtkDECGeodesicDistance> geodesic;
  geodesic->SetIntrinsicDelaunay((options & 64) != 0);
  geodesic->AddSourcePointId(options % 5);
  Run(geodesic, mesh, 0, nullptr);
  vtkDECComplex::ClearCache();
  return 0;
}
