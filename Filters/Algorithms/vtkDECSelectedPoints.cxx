// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECSelectedPoints.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkExtractSelection.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"

namespace vtkDECSelectedPoints
{
bool Mark(vtkSelection* selection, vtkPolyData* mesh, std::vector<unsigned char>& marked,
  std::string& error)
{
  if (!selection || selection->GetNumberOfNodes() == 0)
  {
    return true;
  }
  int field = -1;
  for (unsigned int n = 0; n < selection->GetNumberOfNodes(); ++n)
  {
    const int nodeField = selection->GetNode(n)->GetFieldType();
    if (nodeField != vtkSelectionNode::POINT && nodeField != vtkSelectionNode::CELL)
    {
      error = "selection node '" + selection->GetNodeNameAtIndex(n) + "' selects " +
        vtkSelectionNode::GetFieldTypeAsString(nodeField) +
        " elements; only a selection of points or of cells can be used";
      return false;
    }
    if (field >= 0 && nodeField != field)
    {
      error = "the selection mixes points and cells; select one kind";
      return false;
    }
    field = nodeField;
  }

  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  vtkNew<vtkExtractSelection> extract;
  extract->PreserveTopologyOn();
  extract->SetInputData(0, copy);
  extract->SetInputData(1, selection);
  vtkPolyData* evaluated = extract->GetExecutive()->Update()
    ? vtkPolyData::SafeDownCast(extract->GetOutputDataObject(0))
    : nullptr;
  if (!evaluated)
  {
    error = "the selection could not be evaluated on the mesh (see the vtkExtractSelection "
            "message)";
    return false;
  }
  // No insidedness array: nothing selected (vtkExtractSelection adds none then).
  vtkDataArray* points = evaluated->GetPointData()->GetArray("vtkInsidedness");
  vtkDataArray* cells = evaluated->GetCellData()->GetArray("vtkInsidedness");

  const vtkIdType nv = static_cast<vtkIdType>(marked.size());
  auto mark = [&](vtkIdType v) {
    if (v >= 0 && v < nv)
    {
      marked[v] = 1;
    }
  };
  for (vtkIdType v = 0; points && v < points->GetNumberOfTuples(); ++v)
  {
    if (points->GetComponent(v, 0) != 0.0)
    {
      mark(v);
    }
  }
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; cells && c < cells->GetNumberOfTuples(); ++c)
  {
    if (cells->GetComponent(c, 0) != 0.0)
    {
      mesh->GetCellPoints(c, cellPoints);
      for (vtkIdType k = 0; k < cellPoints->GetNumberOfIds(); ++k)
      {
        mark(cellPoints->GetId(k));
      }
    }
  }
  return true;
}
}
