// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECSelectedPoints.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkExtractSelection.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSmartPointer.h"

#include <algorithm>

namespace vtkDECSelectedPoints
{
bool InputPointIds(
  vtkDataObject* input, vtkDataSet* surface, std::vector<vtkIdType>& ids, std::string& error)
{
  const vtkIdType n = surface->GetNumberOfPoints();
  ids.resize(n);
  if (input == surface)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      ids[v] = v;
    }
    return true;
  }
  vtkDataArray* original = surface->GetPointData()->GetArray("vtkOriginalPointIds");
  if (!original || original->GetNumberOfTuples() != n)
  {
    error = "the surface extracted from the input has no vtkOriginalPointIds to map the "
            "input's point ids";
    return false;
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    ids[v] = static_cast<vtkIdType>(original->GetTuple1(v));
  }
  return true;
}

bool Mark(vtkSelection* selection, vtkDataObject* input, vtkDataSet* surface,
  std::vector<unsigned char>& marked, std::string& error)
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
  vtkDataSet* dataSet = vtkDataSet::SafeDownCast(input);
  std::vector<vtkIdType> inputIds;
  if (!dataSet || !InputPointIds(input, surface, inputIds, error))
  {
    error = dataSet ? error : "the input is not a vtkDataSet";
    return false;
  }

  // Evaluate on (a shallow copy of) the input: the selection's ids are the input's.
  auto copy = vtkSmartPointer<vtkDataSet>::Take(dataSet->NewInstance());
  copy->ShallowCopy(dataSet);
  vtkNew<vtkExtractSelection> extract;
  extract->PreserveTopologyOn();
  extract->SetInputData(0, copy);
  extract->SetInputData(1, selection);
  vtkDataSet* evaluated = extract->GetExecutive()->Update()
    ? vtkDataSet::SafeDownCast(extract->GetOutputDataObject(0))
    : nullptr;
  if (!evaluated)
  {
    error = "the selection could not be evaluated on the input (see the vtkExtractSelection "
            "message)";
    return false;
  }
  // No insidedness array: nothing selected (vtkExtractSelection adds none then).
  vtkDataArray* points = evaluated->GetPointData()->GetArray("vtkInsidedness");
  vtkDataArray* cells = evaluated->GetCellData()->GetArray("vtkInsidedness");
  const vtkIdType ni = dataSet->GetNumberOfPoints();
  std::vector<unsigned char> selected(ni, 0);
  for (vtkIdType p = 0; points && p < points->GetNumberOfTuples() && p < ni; ++p)
  {
    selected[p] = points->GetComponent(p, 0) != 0.0;
  }
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; cells && c < cells->GetNumberOfTuples(); ++c)
  {
    if (cells->GetComponent(c, 0) != 0.0)
    {
      dataSet->GetCellPoints(c, cellPoints);
      for (vtkIdType k = 0; k < cellPoints->GetNumberOfIds(); ++k)
      {
        const vtkIdType p = cellPoints->GetId(k);
        if (p >= 0 && p < ni)
        {
          selected[p] = 1;
        }
      }
    }
  }

  const vtkIdType nv = std::min(static_cast<vtkIdType>(marked.size()),
    static_cast<vtkIdType>(inputIds.size()));
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType p = inputIds[v];
    if (p >= 0 && p < ni && selected[p])
    {
      marked[v] = 1;
    }
  }
  return true;
}
}
