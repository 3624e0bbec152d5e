// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDualMesh.h"
#include "vtkDECPartition.h"
#include "vtkUnsignedCharArray.h"
#include "vtkDECPropertyRange.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECDualMesh);


namespace
{
namespace utils = vtkDECFilterUtilities;
using Core = vtkDECComplexPrivate;

/// Vertices between two abort checks (from the main thread).
constexpr vtkIdType VertexBlock = 8192;

/**
 * Output points: F centers, E midpoints, then a copy of each vertex in `copies`.
 */
vtkSmartPointer<vtkPoints> MakePoints(
  const Core& core, const std::vector<double>& centers, const std::vector<vtkIdType>& copies)
{
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nc = static_cast<vtkIdType>(copies.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nf + ne + nc);
  double* xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  std::copy(centers.begin(), centers.begin() + 3 * nf, xyz);
  vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      const double* p = core.Point(core.Edges[e][0]);
      const double* q = core.Point(core.Edges[e][1]);
      double* m = xyz + 3 * (nf + e);
      for (int i = 0; i < 3; ++i)
      {
        m[i] = 0.5 * (p[i] + q[i]);
      }
    }
  });
  for (vtkIdType r = 0; r < nc; ++r)
  {
    std::copy(core.Point(copies[r]), core.Point(copies[r]) + 3, xyz + 3 * (nf + ne + r));
  }
  return points;
}

/**
 * Triangle cell data -> point data of the output: center t gets triangle t,
 * midpoint e the mean of e's triangles, the copy of vertex copies[r] the mean of
 * its triangles (cornerOffsets/corners: the vertex -> corner CSR; may be empty
 * when there are no copies). Returns the number of cell arrays too short to map.
 */
int MapTriangleData(vtkCellData* inCD, vtkPointData* outPD, const Core& core,
  const std::vector<vtkIdType>& copies, const std::vector<vtkIdType>& cornerOffsets,
  const std::vector<vtkIdType>& corners, std::string& skipped)
{
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType offset = core.CellOffset;
  int nskipped = 0;
  int mapped = 0;
  for (int a = 0; a < inCD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = inCD->GetAbstractArray(a);
    if (!array || !array->GetName())
    {
      continue;
    }
    if (array->GetNumberOfTuples() < offset + nf)
    {
      outPD->CopyFieldOff(array->GetName());
      skipped += (nskipped++ ? ", '" : "'") + std::string(array->GetName()) + "'";
    }
    else if (std::string(array->GetName()) != vtkDataSetAttributes::GhostArrayName())
    {
      ++mapped;
    }
  }
  if (mapped == 0)
  {
    return nskipped;
  }
  outPD->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  const vtkIdType total = nf + ne + static_cast<vtkIdType>(copies.size());
  outPD->InterpolateAllocate(inCD, total);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    outPD->CopyData(inCD, offset + t, t);
  }
  vtkNew<vtkIdList> ids;
  std::vector<double> weights;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType first = core.EdgeTriangleOffsets[e];
    const vtkIdType degree = core.EdgeDegree(e);
    if (degree == 1)
    {
      outPD->CopyData(inCD, offset + core.EdgeTriangles[first], nf + e);
      continue;
    }
    ids->SetNumberOfIds(degree);
    weights.assign(degree, 1.0 / static_cast<double>(degree));
    for (vtkIdType h = 0; h < degree; ++h)
    {
      ids->SetId(h, offset + core.EdgeTriangles[first + h]);
    }
    outPD->InterpolatePoint(inCD, nf + e, ids, weights.data());
  }
  for (std::size_t r = 0; r < copies.size(); ++r)
  {
    const vtkIdType v = copies[r];
    const vtkIdType to = nf + ne + static_cast<vtkIdType>(r);
    const vtkIdType begin = cornerOffsets[v], count = cornerOffsets[v + 1] - begin;
    if (count == 0)
    {
      outPD->NullData(to);
      continue;
    }
    ids->SetNumberOfIds(count);
    weights.assign(count, 1.0 / static_cast<double>(count));
    for (vtkIdType h = 0; h < count; ++h)
    {
      ids->SetId(h, offset + corners[begin + h] / 3);
    }
    outPD->InterpolatePoint(inCD, to, ids, weights.data());
  }
  return nskipped;
}

/**
 * Walk the fan of triangles around vertex v and write its dual polygon to
 * `out` (capacity 2 * count + 2). `vertexCorners` are v's corners (3t + k);
 * `open` flags the edges with other than two triangles; `scratch` is reused
 * memory. The fan is found from v's own corners (no global lookup): the next
 * triangle across a two-triangle edge is the other corner of v holding that
 * edge. Returns the number of point ids written; `complete` is false when some
 * of v's triangles were not reached (more than one fan, or a non-manifold edge).
 */
vtkIdType WalkFan(const Core& core, const vtkIdType* vertexCorners, vtkIdType count,
  const unsigned char* open, vtkIdType copyId, std::vector<vtkIdType>& scratch, vtkIdType* out,
  bool& complete)
{
  const vtkIdType nf = core.NumberOfTriangles();
  // Per corner h: edgeA = {v, a} (a follows v, edge opposite corner k + 2) and
  // edgeB = {v, b} (b precedes v, opposite corner k + 1).
  scratch.resize(2 * count);
  vtkIdType* edgeA = scratch.data();
  vtkIdType* edgeB = scratch.data() + count;
  for (vtkIdType h = 0; h < count; ++h)
  {
    const auto& te = core.TriangleEdges[vertexCorners[h] / 3];
    const int k = static_cast<int>(vertexCorners[h] % 3);
    edgeA[h] = te[(k + 2) % 3];
    edgeB[h] = te[(k + 1) % 3];
  }
  vtkIdType start = -1;
  bool forward = true;
  if (copyId >= 0)
  {
    // v is on an open (boundary or non-manifold) edge: start the fan there.
    for (vtkIdType h = 0; h < count && start < 0; ++h)
    {
      if (open[edgeA[h]])
      {
        start = h;
      }
    }
    for (vtkIdType h = 0; h < count && start < 0; ++h)
    {
      if (open[edgeB[h]])
      {
        start = h;
        forward = false; // inconsistent orientation: the fan opens the other way
      }
    }
  }
  const bool isOpen = start >= 0;
  if (!isOpen)
  {
    start = 0;
  }
  vtkIdType h = start;
  vtkIdType in = forward ? edgeA[h] : edgeB[h];
  const vtkIdType first = in;
  vtkIdType n = 0;
  if (isOpen)
  {
    out[n++] = copyId;
  }
  out[n++] = nf + first;
  vtkIdType visited = 0;
  while (true)
  {
    out[n++] = vertexCorners[h] / 3;
    ++visited;
    const vtkIdType exit = edgeA[h] == in ? edgeB[h] : edgeA[h];
    if (!isOpen && exit == first)
    {
      break; // closed cycle
    }
    out[n++] = nf + exit;
    if (open[exit] || visited >= count)
    {
      break;
    }
    vtkIdType next = -1;
    for (vtkIdType g = 0; g < count; ++g)
    {
      if (g != h && (edgeA[g] == exit || edgeB[g] == exit))
      {
        next = g;
        break;
      }
    }
    if (next < 0)
    {
      break; // cannot happen for a two-triangle edge; defensive
    }
    h = next;
    in = exit;
  }
  complete = visited == count;
  return n;
}
}

//------------------------------------------------------------------------------
namespace
{
/// OutputDualEdges: one polyline per edge, triangle data on the dual vertices,
/// 1-forms and DualLength as cell data.
int WriteDualEdges(vtkAlgorithm* self, vtkDECExecution& execution, int dualType,
  const std::vector<double>& centers)
{
  vtkPolyData* input = execution.Input;
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  // ---- one polyline per edge ---------------------------------------------
  const std::vector<vtkIdType> noCopies, noOffsets, noCorners;
  output->SetPoints(MakePoints(core, centers, noCopies));
  // Line e = dual edge of e, then one segment per further triangle of a
  // non-manifold edge (the convention shared with vtkDECEdgeMesh).
  std::vector<vtkIdType> extraEdges;
  vtkSmartPointer<vtkCellArray> lines =
    utils::DualEdgeLines(self, core, /*centerOffset=*/0, /*midpointOffset=*/nf, extraEdges);
  if (!lines)
  {
    vtkDECFilterUtilities::ReportAbort(self);
    return 1;
  }
  const vtkIdType nlines = lines->GetNumberOfCells();
  output->SetLines(lines);
  self->UpdateProgress(0.75);

  // Point data from the triangles.
  std::string skipped;
  if (MapTriangleData(
        input->GetCellData(), output->GetPointData(), core, noCopies, noOffsets, noCorners,
        skipped) > 0)
  {
    vtkWarningWithObjectMacro(self, "cell arrays " << skipped
                                   << " have fewer tuples than cells and were not mapped");
  }
  self->UpdateProgress(0.9);

  // 1-forms (E tuples in field data) become cell data of the lines.
  vtkFieldData* fd = input->GetFieldData();
  vtkCellData* outCD = output->GetCellData();
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fd->GetAbstractArray(a);
    if (array && array->GetName() && array->GetNumberOfTuples() == ne &&
      std::string(array->GetName()) != vtkDECComplex::EdgesArrayName())
    {
      outCD->AddArray(utils::EdgeArrayToCells(array, nlines, 1, nullptr));
    }
  }
  const std::vector<double>* lengths = &core.EdgeDualLengths(dualType);
  vtkNew<vtkDoubleArray> dualLength;
  dualLength->SetName("DualLength");
  dualLength->SetNumberOfTuples(nlines);
  dualLength->Fill(0.0);
  std::copy(lengths->begin(), lengths->end(), dualLength->GetPointer(0));
  vtkDECComplex::MarkForm(dualLength, 1, true);
  outCD->AddArray(dualLength);
  outCD->SetActiveScalars("DualLength");
  utils::AddEdgesArray(output, complex);
  self->UpdateProgress(1.0);
  return 1;
}

/// The corners of each vertex (counting sort, in triangle order) and the
/// vertices that are a corner of their own dual cell (on an edge with other
/// than two triangles, or isolated), which get a copy of themselves as a point.
struct DualCellLayout
{
  std::vector<vtkIdType> CornerOffsets, Corners, Copies, CopyId, Capacity;
  std::vector<unsigned char> OpenEdge;
};

DualCellLayout LayOutDualCells(const Core& core)
{
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  DualCellLayout layout;
  std::vector<vtkIdType>& cornerOffsets = layout.CornerOffsets;
  std::vector<vtkIdType>& corners = layout.Corners;
  std::vector<vtkIdType>& copies = layout.Copies;
  std::vector<vtkIdType>& copyId = layout.CopyId;
  std::vector<vtkIdType>& capacity = layout.Capacity;
  std::vector<unsigned char>& openEdge = layout.OpenEdge;
  cornerOffsets.assign(nv + 1, 0);
  for (const auto& tri : core.Triangles)
  {
    ++cornerOffsets[tri[0] + 1];
    ++cornerOffsets[tri[1] + 1];
    ++cornerOffsets[tri[2] + 1];
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    cornerOffsets[v + 1] += cornerOffsets[v];
  }
  corners.resize(3 * nf);
  {
    std::vector<vtkIdType> cursor(cornerOffsets.begin(), cornerOffsets.end() - 1);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        corners[cursor[core.Triangles[t][k]]++] = 3 * t + k;
      }
    }
  }
  // Vertices that are a corner of their own dual cell: on an edge with other
  // than two triangles (boundary or non-manifold), or isolated.
  std::vector<unsigned char> needsCopy(nv, 0);
  openEdge.assign(ne, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (core.EdgeDegree(e) != 2)
    {
      openEdge[e] = 1;
      needsCopy[core.Edges[e][0]] = needsCopy[core.Edges[e][1]] = 1;
    }
  }
  copyId.assign(nv, -1);
  capacity.assign(nv + 1, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType count = cornerOffsets[v + 1] - cornerOffsets[v];
    if (count == 0)
    {
      needsCopy[v] = 1;
    }
    if (needsCopy[v])
    {
      copyId[v] = nf + ne + static_cast<vtkIdType>(copies.size());
      copies.push_back(v);
    }
    capacity[v + 1] = capacity[v] + (count == 0 ? 1 : 2 * count + (needsCopy[v] ? 2 : 0));
  }
  return layout;
}

/// The dual polygons (one per vertex, walking its fan); false when aborted.
bool WriteDualPolygons(vtkAlgorithm* self, const Core& core, const DualCellLayout& layout,
  vtkPolyData* output, vtkIdType& nonManifold, vtkIdType& firstNonManifold)
{
  const vtkIdType nv = core.NumberOfVertices;
  const std::vector<vtkIdType>& cornerOffsets = layout.CornerOffsets;
  const std::vector<vtkIdType>& corners = layout.Corners;
  const std::vector<vtkIdType>& copyId = layout.CopyId;
  const std::vector<vtkIdType>& capacity = layout.Capacity;
  const std::vector<unsigned char>& openEdge = layout.OpenEdge;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(nv + 1);
  connectivity->SetNumberOfTuples(capacity[nv]);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  std::vector<vtkIdType> sizes(nv, 0);
  std::vector<unsigned char> incomplete(nv, 0);
  for (vtkIdType block = 0; block < nv; block += VertexBlock)
  {
    if (block > 0)
    {
      self->UpdateProgress(0.2 + 0.5 * block / nv);
      if (self->CheckAbort())
      {
        vtkDECFilterUtilities::ReportAbort(self);
        return false;
      }
    }
    vtkSMPTools::For(block, std::min(nv, block + VertexBlock), [&](vtkIdType begin, vtkIdType end) {
      std::vector<vtkIdType> scratch;
      for (vtkIdType v = begin; v < end; ++v)
      {
        vtkIdType* out = conn + capacity[v];
        const vtkIdType count = cornerOffsets[v + 1] - cornerOffsets[v];
        if (count == 0)
        {
          out[0] = copyId[v];
          sizes[v] = 1;
          continue;
        }
        bool complete = true;
        sizes[v] = WalkFan(core, corners.data() + cornerOffsets[v], count, openEdge.data(),
          copyId[v], scratch, out, complete);
        incomplete[v] = complete ? 0 : 1;
      }
    });
  }
  // Compact the polygons (each moves left or stays).
  vtkIdType pos = 0;
  nonManifold = 0;
  firstNonManifold = -1;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    off[v] = pos;
    std::copy(conn + capacity[v], conn + capacity[v] + sizes[v], conn + pos);
    pos += sizes[v];
    if (incomplete[v] && nonManifold++ == 0)
    {
      firstNonManifold = v;
    }
  }
  off[nv] = pos;
  connectivity->SetNumberOfTuples(pos);
  connectivity->Squeeze();
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  self->UpdateProgress(0.75);
  if (self->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(self);
    return false;
  }

  return true;
}

/// Point data (0-forms) become cell data (dual 2-forms), triangle data the
/// point data of the dual vertices, and DualArea is added.
void MapDualCellData(vtkAlgorithm* self, vtkPolyData* input, vtkPolyData* output, Core& core,
  const DualCellLayout& layout, int dualType)
{
  const vtkIdType nv = core.NumberOfVertices;
  const std::vector<vtkIdType>& copies = layout.Copies;
  const std::vector<vtkIdType>& cornerOffsets = layout.CornerOffsets;
  const std::vector<vtkIdType>& corners = layout.Corners;
  // Point data (a 0-form) -> cell data (the dual 2-form): ids match one to one.
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  outCD->ShallowCopy(inPD);
  outCD->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  for (int a = outCD->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    vtkAbstractArray* array = outCD->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() != nv)
    {
      vtkWarningWithObjectMacro(self, "point array '" << (array->GetName() ? array->GetName() : "")
                                      << "' has " << array->GetNumberOfTuples()
                                      << " tuples for " << nv << " points; not mapped");
      outCD->RemoveArray(a);
    }
  }
  // Triangle data -> point data of the dual vertices.
  std::string skipped;
  if (MapTriangleData(
        input->GetCellData(), output->GetPointData(), core, copies, cornerOffsets, corners,
        skipped) > 0)
  {
    vtkWarningWithObjectMacro(self, "cell arrays " << skipped
                                   << " have fewer tuples than cells and were not mapped");
  }

  const std::vector<double>* areas = &core.VertexDualAreas(dualType);
  vtkNew<vtkDoubleArray> dualArea;
  dualArea->SetName("DualArea");
  dualArea->SetNumberOfTuples(nv);
  std::copy(areas->begin(), areas->end(), dualArea->GetPointer(0));
  vtkDECComplex::MarkForm(dualArea, 2, true);
  outCD->AddArray(dualArea);
  if (!outCD->GetScalars())
  {
    outCD->SetActiveScalars("DualArea");
  }
}
}

namespace
{
/**
 * A distributed run: cell i (the dual of vertex i, or of edge i with dual edges) is a ghost
 * where its primal element is not owned; point t (a dual vertex) where triangle t is not,
 * point F + e (an edge midpoint) where edge e is not, a vertex copy where its vertex is not.
 */
void MarkGhosts(
  vtkDECExecution& execution, bool cellsAreEdges, const std::vector<vtkIdType>& copies)
{
  const vtkDECPartition& partition = *execution.Partition;
  vtkPolyData* output = execution.Output;
  if (!partition.IsDistributed() || !output)
  {
    return;
  }
  const Core& core = execution.Complex->GetPrivate();
  const vtkIdType nf = core.NumberOfTriangles(), ne = core.NumberOfEdges();
  vtkNew<vtkUnsignedCharArray> cells;
  cells->SetName(vtkDataSetAttributes::GhostArrayName());
  cells->SetNumberOfTuples(output->GetNumberOfCells());
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    const bool owned = cellsAreEdges ? (c < ne && partition.OwnsEdge(c))
                                     : (c < core.NumberOfVertices && partition.OwnsVertex(c));
    cells->SetValue(c, owned ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  output->GetCellData()->AddArray(cells);
  vtkNew<vtkUnsignedCharArray> points;
  points->SetName(vtkDataSetAttributes::GhostArrayName());
  points->SetNumberOfTuples(output->GetNumberOfPoints());
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    bool owned = true;
    if (p < nf)
    {
      owned = partition.OwnsTriangle(p);
    }
    else if (p < nf + ne)
    {
      owned = partition.OwnsEdge(p - nf);
    }
    else if (p - nf - ne < static_cast<vtkIdType>(copies.size()))
    {
      owned = partition.OwnsVertex(copies[p - nf - ne]);
    }
    points->SetValue(p, owned ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  output->GetPointData()->AddArray(points);
}
}

int vtkDECDualMesh::Execute(vtkDECExecution& execution)
{
  const int dualType = this->DualType;
  vtkPolyData* input = execution.Input;
  vtkPolyData* output = execution.Output;
  Core& core = execution.Complex->GetPrivate();
  const std::vector<double>& centers = core.TriangleDualPoints(dualType);
  this->UpdateProgress(0.1);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  if (this->OutputDualEdges)
  {
    const int written = WriteDualEdges(this, execution, dualType, centers);
    MarkGhosts(execution, /*cellsAreEdges=*/true, {});
    return written;
  }

  // One polygon per vertex.
  const DualCellLayout layout = LayOutDualCells(core);
  output->SetPoints(MakePoints(core, centers, layout.Copies));
  this->UpdateProgress(0.2);
  vtkIdType nonManifold = 0, firstNonManifold = -1;
  if (!WriteDualPolygons(this, core, layout, output, nonManifold, firstNonManifold))
  {
    return 1; // aborted, reported
  }
  if (nonManifold > 0)
  {
    vtkWarningMacro(<< nonManifold << " vertices (first: " << firstNonManifold
                    << ") are non-manifold (more than one fan of triangles, or on an edge of "
                       "more than two triangles); their dual polygon covers one fan only. "
                       "DECPrepareMesh (SplitNonManifold, on by default) gives each fan its own "
                       "point");
  }

  MapDualCellData(this, input, output, core, layout, dualType);
  MarkGhosts(execution, /*cellsAreEdges=*/false, layout.Copies);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDECDualMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDualEdges: " << (this->OutputDualEdges ? "On" : "Off") << "\n";
}
