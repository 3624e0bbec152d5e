// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECEdgeMesh.h"
#include "vtkDECPartition.h"
#include "vtkDECPropertyRange.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECEdgeMesh);


namespace
{
namespace utils = vtkDECFilterUtilities;
using Core = vtkDECComplexPrivate;

/// Input points, then the F dual vertices, then the E edge midpoints.
vtkSmartPointer<vtkPoints> PointsWithDualVertices(const Core& core, const std::vector<double>& centers)
{
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType ne = core.NumberOfEdges();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv + nf + ne);
  double* xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  std::copy(core.Points.begin(), core.Points.end(), xyz);
  std::copy(centers.begin(), centers.begin() + 3 * nf, xyz + 3 * nv);
  vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      const double* p = core.Point(core.Edges[e][0]);
      const double* q = core.Point(core.Edges[e][1]);
      double* m = xyz + 3 * (nv + nf + e);
      for (int i = 0; i < 3; ++i)
      {
        m[i] = 0.5 * (p[i] + q[i]);
      }
    }
  });
  return points;
}

/// Fill tuples V .. V+F+E-1 of `array` (tuples 0 .. V-1 hold the input) with the means.
struct MeanWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const Core& core)
  {
    using ValueT = vtk::GetAPIType<ArrayT>;
    const vtkIdType nv = core.NumberOfVertices;
    const vtkIdType nf = core.NumberOfTriangles();
    const vtkIdType ne = core.NumberOfEdges();
    const int nc = array->GetNumberOfComponents();
    auto values = vtk::DataArrayValueRange(array);
    vtkSMPTools::For(0, nf + ne, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto* ids = i < nf ? core.Triangles[i].data() : core.Edges[i - nf].data();
        const int n = i < nf ? 3 : 2;
        for (int c = 0; c < nc; ++c)
        {
          double sum = 0.0;
          for (int k = 0; k < n; ++k)
          {
            sum += static_cast<double>(values[ids[k] * nc + c]);
          }
          ValueT mean;
          vtkMath::RoundDoubleToIntegralIfNecessary(sum / n, &mean);
          values[(nv + i) * nc + c] = mean;
        }
      }
    });
  }
};

/**
 * Point data for the V input points, the F dual vertices and the E midpoints:
 * the input tuples, then the mean over the triangle's corners or the edge's end
 * points (integers rounded; non-numeric arrays take the first corner's value).
 * The ghost array is not mapped (a ghost flag has no mean).
 */
void MapPointData(vtkPointData* inPD, vtkPointData* outPD, const Core& core)
{
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType total = nv + nf + ne;
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* source = inPD->GetAbstractArray(a);
    if (!source || source->GetNumberOfTuples() != nv ||
      (source->GetName() &&
        std::string(source->GetName()) == vtkDataSetAttributes::GhostArrayName()))
    {
      continue;
    }
    auto array = vtkSmartPointer<vtkAbstractArray>::Take(source->NewInstance());
    array->SetName(source->GetName());
    array->SetNumberOfComponents(source->GetNumberOfComponents());
    array->CopyComponentNames(source);
    array->SetNumberOfTuples(total);
    array->InsertTuples(0, nv, 0, source);
    if (source->HasInformation())
    {
      array->CopyInformation(source->GetInformation(), /*deep=*/1);
    }
    auto* data = vtkDataArray::SafeDownCast(array);
    MeanWorker worker;
    if (!data || !vtkArrayDispatch::Dispatch::Execute(data, worker, core))
    {
      for (vtkIdType i = 0; i < nf + ne; ++i)
      {
        const auto* ids = i < nf ? core.Triangles[i].data() : core.Edges[i - nf].data();
        const int n = i < nf ? 3 : 2;
        if (!data)
        {
          array->SetTuple(nv + i, ids[0], source);
          continue;
        }
        for (int c = 0; c < data->GetNumberOfComponents(); ++c)
        {
          double sum = 0.0;
          for (int k = 0; k < n; ++k)
          {
            sum += data->GetComponent(ids[k], c);
          }
          data->SetComponent(nv + i, c, sum / n);
        }
      }
    }
    const int index = outPD->AddArray(array);
    for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
    {
      if (inPD->GetAbstractAttribute(attribute) == source)
      {
        outPD->SetActiveAttribute(index, attribute);
      }
    }
  }
}
}

//------------------------------------------------------------------------------
int vtkDECEdgeMesh::Execute(vtkDECExecution& execution)
{
  const bool dual = this->IncludeDualEdges;
  const int dualType = this->DualType;
  vtkPolyData* input = execution.Input;
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();

  // ---- primal lines: cell e = edge e, i -> j ------------------------------------
  vtkSmartPointer<vtkCellArray> lines = utils::PrimalEdgeLines(core);
  this->UpdateProgress(0.2);

  std::vector<vtkIdType> extraEdges;
  if (dual)
  {
    // Dual vertex of triangle t at point nv + t, midpoint of edge e at nv + nf + e.
    const std::vector<double>& centers = core.TriangleDualPoints(dualType);
    vtkSmartPointer<vtkCellArray> dualLines =
      utils::DualEdgeLines(this, core, nv, nv + nf, extraEdges);
    if (!dualLines)
    {
      vtkDECFilterUtilities::ReportAbort(this);
      return 1;
    }
    lines->Append(dualLines);
    output->SetPoints(PointsWithDualVertices(core, centers));
    this->UpdateProgress(0.5);

    // Point data: input points as they are, appended points the mean of their corners.
    MapPointData(input->GetPointData(), output->GetPointData(), core);
  }
  else
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
  }
  output->SetLines(lines);
  this->UpdateProgress(0.7);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- cell data: the per-edge field arrays, EdgeKind, EdgeId -----------------------
  const vtkIdType ncells = lines->GetNumberOfCells();
  const int copies = dual ? 2 : 1;
  vtkFieldData* fd = input->GetFieldData();
  vtkCellData* outCD = output->GetCellData();
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fd->GetAbstractArray(a);
    if (array && array->GetName() && array->GetNumberOfTuples() == ne &&
      std::string(array->GetName()) != vtkDECComplex::EdgesArrayName())
    {
      outCD->AddArray(utils::EdgeArrayToCells(array, ncells, copies, &extraEdges));
    }
  }
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("EdgeKind");
  kind->SetNumberOfTuples(ncells);
  vtkNew<vtkIdTypeArray> edgeId;
  edgeId->SetName("EdgeId");
  edgeId->SetNumberOfTuples(ncells);
  for (vtkIdType c = 0; c < ncells; ++c)
  {
    kind->SetValue(c, c < ne ? 0 : 1);
    edgeId->SetValue(c, c < copies * ne ? c % ne : extraEdges[c - copies * ne]);
  }
  outCD->AddArray(kind);
  outCD->AddArray(edgeId);

  output->GetFieldData()->ShallowCopy(fd);
  utils::AddEdgesArray(output, complex);
  // A distributed run: the cells of the edges this rank does not own are ghosts.
  execution.Partition->MarkEdgeCells(
    output, [&edgeId](vtkIdType c) { return edgeId->GetValue(c); }, input);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDECEdgeMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IncludeDualEdges: " << (this->IncludeDualEdges ? "On" : "Off") << "\n";
}
