// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeDualMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <cstring>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkDECVolumeDualMesh);

vtkDECVolumeDualMesh::vtkDECVolumeDualMesh()
  : vtkDECVolumeDualAlgorithm(BARYCENTRIC, /*acceptsIncentric=*/true)
{
}

namespace
{
namespace volume = vtkDECVolumeUtilities;
using Core = vtkDECComplexPrivate;

/// A new array like `source` with `tuples` tuples, all zero.
vtkSmartPointer<vtkDataArray> ZeroArrayLike(vtkDataArray* source, vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> array = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
  array->SetName(source->GetName());
  array->SetNumberOfComponents(source->GetNumberOfComponents());
  array->SetNumberOfTuples(tuples);
  for (int c = 0; c < source->GetNumberOfComponents(); ++c)
  {
    array->FillComponent(c, 0.0);
    if (const char* name = source->GetComponentName(c))
    {
      array->SetComponentName(c, name);
    }
  }
  array->CopyInformation(source->GetInformation());
  return array;
}
}

int vtkDECVolumeDualMesh::Execute(vtkDECVolumeExecution& execution)
{
  if (!this->CheckVolumeDualType())
  {
    return 0;
  }
  vtkUnstructuredGrid* input = execution.Input;
  vtkUnstructuredGrid* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const bool circumcentric = this->DualType == CIRCUMCENTRIC;
  const vtkIdType nt = core.NumberOfTetrahedra();
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType nb = core.NumberOfBoundaryTriangles;

  // Points: the tetrahedra's dual vertices, then the boundary triangles' centers.
  const std::vector<double>& duals = core.TetrahedronDualPoints(this->DualType);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nt + nb);
  vtkNew<vtkIdTypeArray> tetrahedronIds;
  tetrahedronIds->SetName("TetrahedronId");
  tetrahedronIds->SetNumberOfTuples(nt + nb);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    points->SetPoint(t, duals.data() + 3 * t);
    tetrahedronIds->SetValue(t, t);
  }
  std::vector<vtkIdType> boundaryPoint(nf, -1);
  vtkIdType next = nt;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (core.TriangleIsBoundary[f])
    {
      double center[3];
      core.TriangleDualPoint(
        f, circumcentric ? vtkDECOptions::Circumcentric : vtkDECOptions::Barycentric, center);
      points->SetPoint(next, center);
      tetrahedronIds->SetValue(next, -1);
      boundaryPoint[f] = next++;
    }
  }
  this->UpdateProgress(0.3);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // Lines: from the side where f has sign -1 to the side where it has sign +1.
  const std::vector<double>& star2 = core.VolumeStar(2, this->DualType);
  const std::vector<double>& areas = core.TriangleAreas();
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(nf + 1);
  connectivity->SetNumberOfTuples(2 * nf);
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName("DualEdgeLength");
  lengths->SetNumberOfTuples(nf);
  vtkDECComplex::MarkForm(lengths, 1, true);
  vtkNew<vtkIdTypeArray> triangleIds;
  triangleIds->SetName("TriangleId");
  triangleIds->SetNumberOfTuples(nf);
  vtkIdType nonManifold = 0, firstNonManifold = -1;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType begin = core.TriangleTetrahedronOffsets[f];
    const vtkIdType t0 = core.TriangleTetrahedra[begin];
    vtkIdType start = t0, end = boundaryPoint[f];
    if (core.TriangleDegree(f) >= 2)
    {
      end = core.TriangleTetrahedra[begin + 1];
      if (core.TriangleDegree(f) > 2 && nonManifold++ == 0)
      {
        firstNonManifold = f;
      }
      if (core.TriangleSign(t0, f) > 0 && core.TriangleSign(end, f) < 0)
      {
        std::swap(start, end);
      }
    }
    else if (core.TriangleSign(t0, f) > 0)
    {
      std::swap(start, end); // the outside is the minus side
    }
    offsets->SetValue(f, 2 * f);
    connectivity->SetValue(2 * f, start);
    connectivity->SetValue(2 * f + 1, end);
    lengths->SetValue(f, star2[f] * areas[f]);
    triangleIds->SetValue(f, f);
  }
  offsets->SetValue(nf, 2 * nf);
  if (nonManifold > 0)
  {
    vtkWarningMacro(<< nonManifold << " triangles belong to more than two tetrahedra, the first "
                    << "is triangle " << firstNonManifold
                    << ": each gets the line of its first two tetrahedra only");
  }
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetCells(VTK_LINE, lines);
  this->UpdateProgress(0.7);

  // The input's forms where the dual graph shows them.
  vtkCellData* cellData = output->GetCellData();
  vtkFieldData* inputField = input->GetFieldData();
  for (int a = 0; a < inputField->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* source = inputField->GetArray(a);
    if (!source || !source->GetName() || source->GetNumberOfTuples() != nf ||
      std::strcmp(source->GetName(), vtkDECComplex::TrianglesArrayName()) == 0 ||
      std::strcmp(source->GetName(), vtkDECComplex::EdgesArrayName()) == 0)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> copy = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
    copy->DeepCopy(source);
    cellData->AddArray(copy);
  }
  cellData->AddArray(triangleIds);
  cellData->AddArray(lengths);
  cellData->SetActiveScalars("DualEdgeLength");
  vtkPointData* pointData = output->GetPointData();
  vtkCellData* inputCells = input->GetCellData();
  for (int a = 0; a < inputCells->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* source = inputCells->GetArray(a);
    if (!source || !source->GetName() ||
      std::strcmp(source->GetName(), vtkDataSetAttributes::GhostArrayName()) == 0)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> copy = ZeroArrayLike(source, nt + nb);
    for (vtkIdType t = 0; t < nt; ++t)
    {
      copy->SetTuple(t, t, source);
    }
    pointData->AddArray(copy);
  }
  pointData->AddArray(tetrahedronIds);
  volume::AddTables(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeDualMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
