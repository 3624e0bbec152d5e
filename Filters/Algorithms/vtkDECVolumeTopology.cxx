// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeTopology.h"

#include "vtkDECBettiNumbers.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPropertyRange.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECVolumeTopology);

vtkDECSetClampedPropertyMacro(vtkDECVolumeTopology, MaximumRankWork, vtkIdType, 0, VTK_ID_MAX);

namespace
{
/// A one-tuple vtkIdType field array `name` holding `value` (replacing one of the same name).
void AddCount(vtkFieldData* data, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  data->RemoveArray(name);
  data->AddArray(array);
}
}

int vtkDECVolumeTopology::Execute(vtkDECVolumeExecution& execution)
{
  vtkDECComplexPrivate& core = execution.Complex->GetPrivate();
  vtkUnstructuredGrid* output = execution.Output;
  const vtkIdType nv = core.NumberOfVertices;

  const vtkDECBettiNumbers topology =
    vtkDECBettiNumbers::ComputeVolume(core, this->MaximumRankWork);
  if (topology.B1 < 0 || topology.B2 < 0 || topology.B3 < 0)
  {
    vtkWarningMacro("the exact rank computation for the Betti numbers needs more than "
                    "MaximumRankWork = "
      << this->MaximumRankWork << " operations; the Betti numbers it could not finish are -1");
  }
  this->UpdateProgress(0.6);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "EulerCharacteristic", topology.EulerCharacteristic);
  {
    vtkNew<vtkIdTypeArray> betti;
    betti->SetName("BettiNumbers");
    betti->SetNumberOfComponents(4);
    betti->SetNumberOfTuples(1);
    const vtkIdType values[4] = { topology.B0, topology.B1, topology.B2, topology.B3 };
    for (int k = 0; k < 4; ++k)
    {
      betti->SetComponentName(k, ("b" + std::to_string(k)).c_str());
      betti->SetTypedComponent(0, k, values[k]);
    }
    fd->RemoveArray("BettiNumbers");
    fd->AddArray(betti);
  }
  AddCount(fd, "NumberOfComponents", core.NumberOfComponents());
  AddCount(fd, "BoundaryComponents", topology.BoundaryComponents);
  AddCount(fd, "NumberOfVertices", core.NumberOfReferencedVertices);
  AddCount(fd, "NumberOfIsolatedVertices", nv - core.NumberOfReferencedVertices);
  AddCount(fd, "NumberOfEdges", core.NumberOfEdges());
  AddCount(fd, "NumberOfTriangles", core.NumberOfTriangles());
  AddCount(fd, "NumberOfTetrahedra", core.NumberOfTetrahedra());
  AddCount(fd, "NumberOfBoundaryTriangles", core.NumberOfBoundaryTriangles);

  const std::vector<vtkIdType>& component = core.VertexComponents();
  vtkNew<vtkUnsignedCharArray> boundary;
  boundary->SetName("IsBoundaryVertex");
  boundary->SetNumberOfTuples(nv);
  vtkNew<vtkIntArray> componentId;
  componentId->SetName("ComponentId");
  componentId->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    boundary->SetValue(v, core.VertexIsBoundary[v]);
    componentId->SetValue(v, static_cast<int>(component[v]));
  }
  vtkPointData* pd = output->GetPointData();
  pd->RemoveArray("IsBoundaryVertex");
  pd->AddArray(boundary);
  pd->RemoveArray("ComponentId");
  pd->AddArray(componentId);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumRankWork: " << this->MaximumRankWork << "\n";
}
