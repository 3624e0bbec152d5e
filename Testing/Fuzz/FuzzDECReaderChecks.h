// SPDX-License-Identifier: BSD-3-Clause
/*
 * The checks the reader fuzz targets share: read the input from memory
 * (ReadFromInputString, no file written) with a vtkDECMeshReader and trap
 * when the reader breaks its contract:
 *
 * - an update that fails must leave an empty output;
 * - an update that succeeds must give polygons of 3 or more valid point ids,
 *   arrays with one tuple per point (point data) or polygon (cell data), and
 *   (PLY strips) a DECNumberOfStripTriangles no larger than the number of polygons.
 *
 * Then the triangles among the polygons are given to vtkDECComplex::Build,
 * which must either succeed with consistent counts or fail with a message.
 */
#ifndef FuzzDECReaderChecks_h
#define FuzzDECReaderChecks_h

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDECComplex.h"
#include "vtkDECMeshReader.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

void CheckAttributes(vtkDataSetAttributes* attributes, vtkIdType tuples)
{
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = attributes->GetArray(i);
    Require(array != nullptr && array->GetNumberOfTuples() == tuples);
  }
}

/// Read `data` with `reader` and check the result (see the top of this file).
inline int FuzzDECReader(vtkDECMeshReader* reader, const uint8_t* data, size_t size)
{
  static const bool quiet = []() {
    vtkObject::GlobalWarningDisplayOff(); // errors are expected, printing them is slow
    return true;
  }();
  (void)quiet;
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(reinterpret_cast<const char*>(data), size));
  const int ok = reader->GetExecutive()->Update();
  vtkPolyData* output = reader->GetOutput();
  const vtkIdType numberOfPoints = output->GetNumberOfPoints();
  if (!ok)
  {
    Require(numberOfPoints == 0 && output->GetNumberOfCells() == 0);
    return 0;
  }
  Require(output->GetNumberOfVerts() == 0 && output->GetNumberOfLines() == 0 &&
    output->GetNumberOfStrips() == 0);
  CheckAttributes(output->GetPointData(), numberOfPoints);
  CheckAttributes(output->GetCellData(), output->GetNumberOfPolys());
  if (auto* strips = vtkIdTypeArray::SafeDownCast(
        output->GetFieldData()->GetAbstractArray("DECNumberOfStripTriangles")))
  {
    Require(strips->GetNumberOfValues() == 1);
    Require(strips->GetValue(0) >= 0 && strips->GetValue(0) <= output->GetNumberOfPolys());
  }

  vtkNew<vtkCellArray> triangles;
  auto polys = vtk::TakeSmartPointer(output->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCurrentCell(n, ids);
    Require(n >= 3);
    for (vtkIdType j = 0; j < n; ++j)
    {
      Require(ids[j] >= 0 && ids[j] < numberOfPoints);
    }
    if (n == 3)
    {
      triangles->InsertNextCell(3, ids);
    }
  }
  if (triangles->GetNumberOfCells() == 0)
  {
    return 0;
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(output->GetPoints());
  mesh->SetPolys(triangles);
  vtkNew<vtkDECComplex> complex;
  if (complex->Build(mesh))
  {
    Require(complex->GetNumberOfTriangles() == triangles->GetNumberOfCells());
    Require(complex->GetNumberOfVertices() == numberOfPoints);
    const vtkIdType edges = complex->GetNumberOfEdges();
    Require(edges >= 3 && edges <= 3 * triangles->GetNumberOfCells());
    (void)complex->GetEulerCharacteristic();
    (void)complex->GetNumberOfBoundaryLoops();
  }
  else
  {
    Require(complex->GetErrorMessage()[0] != '\0');
  }
  return 0;
}
} // namespace

#endif
