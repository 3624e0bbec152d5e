// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the volume calculus: arbitrary points (NaN, Inf, huge, tiny,
// coincident, coplanar), arbitrary cells (tetrahedra with out-of-range or repeated ids,
// inverted and zero-volume ones, other cell types mixed in) and arbitrary arrays (wrong
// lengths, NaN) through the volume complex and every DEC volume filter. A filter may refuse
// the input; it must never crash, hang or read out of bounds.
#include "FuzzDECBytes.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDECComplex.h"
#include "vtkDECVolumeDeRham.h"
#include "vtkDECVolumeDualMesh.h"
#include "vtkDECVolumeExteriorDerivative.h"
#include "vtkDECVolumeFlat.h"
#include "vtkDECVolumeHeatSolve.h"
#include "vtkDECVolumeHodgeDecomposition.h"
#include "vtkDECVolumeHodgeStar.h"
#include "vtkDECVolumeLaplacian.h"
#include "vtkDECVolumePoissonSolve.h"
#include "vtkDECVolumeSharp.h"
#include "vtkDECVolumeTopology.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace
{
using Bytes = FuzzDECBytes;

vtkSmartPointer<vtkUnstructuredGrid> MakeGrid(Bytes& bytes)
{
  const int numberOfPoints = 4 + bytes.Next() % 29;
  const int numberOfCells = bytes.Next() % 40;
  const double scale = std::pow(10.0, static_cast<int>(bytes.Next() % 21) - 10);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < numberOfPoints; ++i)
  {
    const double x = FuzzDECCoordinate(bytes, scale), y = FuzzDECCoordinate(bytes, scale),
                 z = FuzzDECCoordinate(bytes, scale);
    points->InsertNextPoint(x, y, z);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(numberOfCells);
  for (int c = 0; c < numberOfCells; ++c)
  {
    const std::uint8_t kind = bytes.Next();
    // Mostly tetrahedra; now and then a triangle, a hexahedron or a vertex.
    const int type = kind < 235 ? VTK_TETRA
      : kind < 243              ? VTK_TRIANGLE
      : kind < 250              ? VTK_HEXAHEDRON
                                : VTK_VERTEX;
    const int size = type == VTK_TETRA ? 4 : type == VTK_TRIANGLE ? 3 : type == VTK_HEXAHEDRON ? 8 : 1;
    vtkIdType ids[8];
    for (int k = 0; k < size; ++k)
    {
      // -1 .. numberOfPoints: ids out of range on both sides are part of the game.
      ids[k] = static_cast<vtkIdType>(bytes.Next() % (numberOfPoints + 2)) - 1;
    }
    grid->InsertNextCell(type, size, ids);
  }
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  const int numberOfValues = bytes.Next() % 4 == 0 ? numberOfPoints - 1 : numberOfPoints;
  u->SetNumberOfComponents(bytes.Next() % 2 == 0 ? 3 : 1);
  u->SetNumberOfTuples(numberOfValues);
  for (vtkIdType i = 0; i < u->GetNumberOfValues(); ++i)
  {
    u->SetValue(i, FuzzDECCoordinate(bytes, 0.01));
  }
  grid->GetPointData()->AddArray(u);
  vtkNew<vtkDoubleArray> w;
  w->SetName("w");
  w->SetNumberOfTuples(bytes.Next() % 120);
  w->Fill(0.5);
  grid->GetFieldData()->AddArray(w);
  vtkNew<vtkDoubleArray> c;
  c->SetName("c");
  c->SetNumberOfTuples(grid->GetNumberOfCells());
  c->Fill(1.0);
  grid->GetCellData()->AddArray(c);
  return grid;
}

void Run(vtkUnstructuredGridAlgorithm* filter, vtkUnstructuredGrid* grid, int association,
  const char* name)
{
  filter->SetInputData(grid);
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
  vtkSmartPointer<vtkUnstructuredGrid> grid = MakeGrid(bytes);
  const std::uint8_t options = bytes.Next();

  vtkNew<vtkDECComplex> complex;
  if (complex->Build(grid))
  {
    vtkNew<vtkIdTypeArray> rows, cols;
    vtkNew<vtkDoubleArray> values;
    for (int op = vtkDECComplex::D0; op <= vtkDECComplex::Star3; ++op)
    {
      complex->GetOperator(op, options % 3, rows, cols, values);
    }
  }

  const int association = (options >> 4) % 3; // points, cells or field data
  const char* names[3] = { "u", "c", "w" };
  vtkNew<vtkDECVolumeTopology> topology;
  Run(topology, grid, 0, nullptr);
  vtkNew<vtkDECVolumeDualMesh> dual;
  dual->SetDualType(options % 2);
  Run(dual, grid, 0, nullptr);
  vtkNew<vtkDECVolumeExteriorDerivative> derivative;
  derivative->SetDual((options & 64) != 0);
  Run(derivative, grid, association, names[association]);
  vtkNew<vtkDECVolumeHodgeStar> star;
  star->SetDualType(options % 2);
  star->SetInverse((options & 128) != 0);
  Run(star, grid, association, names[association]);
  vtkNew<vtkDECVolumeLaplacian> laplacian;
  laplacian->SetMass(static_cast<int>(options % 4)); // 2 (Mixed) and 3 are refused
  laplacian->SetWeak((options & 4) != 0);
  Run(laplacian, grid, 0, "u");
  vtkNew<vtkDECVolumeHeatSolve> heat;
  heat->SetScheme(options % 3);
  heat->SetBoundaryCondition((options >> 2) & 1);
  heat->SetNumberOfSteps(1 + options % 3);
  heat->SetTime(((options >> 5) & 1) ? 1e3 : 1e-3);
  Run(heat, grid, 0, "u");
  vtkNew<vtkDECVolumePoissonSolve> poisson;
  poisson->SetBoundaryCondition((options >> 1) & 1);
  Run(poisson, grid, 0, "u");
  vtkNew<vtkDECVolumeDeRham> deRham;
  deRham->SetDegree(options % 4);
  deRham->SetExpression(options % 2 == 0 ? "x*y + z" : "y*iHat - x*jHat + z*kHat");
  Run(deRham, grid, 0, nullptr);
  vtkNew<vtkDECVolumeFlat> flat;
  Run(flat, grid, 0, "u");
  vtkNew<vtkDECVolumeSharp> sharp;
  Run(sharp, grid, 2, "w");
  vtkNew<vtkDECVolumeHodgeDecomposition> hodge;
  hodge->SetBoundaryCondition((options >> 3) & 1);
  Run(hodge, grid, 2, "w");
  vtkDECComplex::ClearCache();
  return 0;
}
