// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECFilterUtilities.h"
#include "vtkDECParallel.h"
#include "vtkDECPartition.h"
#include "vtkDECIntrinsicTriangulation.h"
#include "vtkDECLinearSolver.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDECComplex.h"
#include "vtkDataObject.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGhostCellsGenerator.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <sstream>

namespace vtkDECFilterUtilities
{
const char* ElementName(Element element)
{
  switch (element)
  {
    case Element::Vertex:
      return "vertices (point data)";
    case Element::Edge:
      return "edges (field data in DECEdges order)";
    default:
      return "triangles (cell data)";
  }
}

bool ReadSelectedForm(vtkInformation* arrayInfo, vtkPolyData* input, vtkDECComplex* complex,
  InputForm& form, std::string& error)
{
  const char* name =
    arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()) ? arrayInfo->Get(vtkDataObject::FIELD_NAME()) : nullptr;
  if ((!name || !*name) && arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
  {
    // Selected by attribute type (the default: active point scalars).
    const int type = arrayInfo->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE());
    const int assoc = arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION())
      ? arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION())
      : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataSetAttributes* attributes = assoc == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? static_cast<vtkDataSetAttributes*>(input->GetCellData())
      : static_cast<vtkDataSetAttributes*>(input->GetPointData());
    vtkAbstractArray* active = attributes->GetAbstractAttribute(type);
    name = active ? active->GetName() : nullptr;
  }
  if (!name || !*name)
  {
    error = "no input array selected: pick one as the filter's Input Array (in Python: "
            "SetInputArrayToProcess(0, 0, 0, association, name))";
    return false;
  }
  const int association = arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkAbstractArray* abstract = nullptr;
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_POINTS:
      abstract = input->GetPointData()->GetAbstractArray(name);
      form.Where = Element::Vertex;
      break;
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      abstract = input->GetCellData()->GetAbstractArray(name);
      form.Where = Element::Triangle;
      break;
    case vtkDataObject::FIELD_ASSOCIATION_NONE:
      abstract = input->GetFieldData()->GetAbstractArray(name);
      form.Where = Element::Edge;
      break;
    case vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS:
      abstract = input->GetPointData()->GetAbstractArray(name);
      form.Where = Element::Vertex;
      if (!abstract)
      {
        abstract = input->GetCellData()->GetAbstractArray(name);
        form.Where = Element::Triangle;
      }
      break;
    default:
      error = "input array '" + std::string(name) +
        "': association must be points, cells or none (field data)";
      return false;
  }
  if (!abstract)
  {
    error = "input array '" + std::string(name) + "' not found on " + ElementName(form.Where);
    return false;
  }
  form.Array = vtkDataArray::SafeDownCast(abstract);
  if (!form.Array)
  {
    error = "input array '" + std::string(name) + "' is not numeric";
    return false;
  }
  const int ncomp = form.Array->GetNumberOfComponents();
  vtkIdType expected = 0, first = 0;
  switch (form.Where)
  {
    case Element::Vertex:
      expected = complex->GetNumberOfVertices();
      break;
    case Element::Edge:
      expected = complex->GetNumberOfEdges();
      break;
    case Element::Triangle:
      expected = complex->GetNumberOfTriangles();
      first = complex->GetTriangleCellOffset();
      break;
  }
  // Exactly one tuple per element (cell arrays: per cell, verts and lines
  // first): more tuples than elements is as wrong as fewer.
  const vtkIdType needed = form.Where == Element::Triangle
    ? first + expected + input->GetNumberOfStrips()
    : expected;
  if (form.Array->GetNumberOfTuples() != needed)
  {
    std::ostringstream msg;
    msg << "input array '" << name << "' has " << form.Array->GetNumberOfTuples()
        << " tuples but a form on " << ElementName(form.Where) << " needs exactly " << needed;
    if (form.Where == Element::Triangle && first > 0)
    {
      msg << " (one per cell: " << first << " verts and lines, then " << expected
          << " triangles)";
    }
    error = msg.str();
    return false;
  }
  form.Values.resize(expected, ncomp);
  for (vtkIdType i = 0; i < expected; ++i)
  {
    for (int c = 0; c < ncomp; ++c)
    {
      form.Values(i, c) = form.Array->GetComponent(first + i, c);
    }
  }
  if (!form.Values.allFinite())
  {
    error = "input array '" + std::string(name) + "' contains NaN or Inf values";
    return false;
  }
  return true;
}

InputStatus CheckInput(vtkAlgorithm* self, vtkPolyData* input, bool warnIfEmpty)
{
  if (input->GetNumberOfStrips() > 0)
  {
    vtkErrorWithObjectMacro(self, "the mesh has " << input->GetNumberOfStrips()
                                                  << " triangle strips; DEC filters need "
                                                     "triangles: apply DECPrepareMesh or "
                                                     "Triangulate first");
    return InputStatus::Invalid;
  }
  if (input->GetNumberOfPolys() == 0)
  {
    if (warnIfEmpty)
    {
      vtkWarningWithObjectMacro(self, "input has no triangles (verts and lines are ignored); "
                                      "nothing to compute");
    }
    return InputStatus::Empty;
  }
  return InputStatus::Proceed;
}

vtkSmartPointer<vtkDECComplex> AcquireComplex(
  vtkAlgorithm* self, vtkPolyData* input, bool needMetric, std::string& error)
{
  vtkSmartPointer<vtkDECComplex> complex = vtkDECComplex::Acquire(input, error);
  if (!complex)
  {
    return nullptr;
  }
  if (auto* edges = vtkIdTypeArray::SafeDownCast(
        input->GetFieldData()->GetAbstractArray(vtkDECComplex::EdgesArrayName())))
  {
    // A DECEdges table from upstream must be this mesh's, or its 1-forms are meaningless.
    bool same = edges->GetNumberOfComponents() == 2 &&
      edges->GetNumberOfTuples() == complex->GetNumberOfEdges();
    const auto& table = complex->GetPrivate().Edges;
    for (vtkIdType e = 0; same && e < complex->GetNumberOfEdges(); ++e)
    {
      same = edges->GetTypedComponent(e, 0) == table[e][0] &&
        edges->GetTypedComponent(e, 1) == table[e][1];
    }
    if (!same)
    {
      error = "the input's DECEdges field array does not match the mesh's edges (was the "
              "mesh changed after a DEC filter?); remove it or recompute the 1-forms";
      return nullptr;
    }
  }
  const vtkDECComplexPrivate::Defects& defects = complex->GetPrivate().MeshDefects();
  if (defects.IsUnweldedSoup())
  {
    // VTK's OBJ and STL readers give every face corner its own point: each triangle is then
    // a surface of its own, and every curvature, Laplacian or distance is that of one triangle.
    const std::string soup = "the mesh is not welded: " +
      std::to_string(defects.CoincidentPoints) + " of its " +
      std::to_string(defects.ReferencedPoints) +
      " points lie exactly on another point and its " + std::to_string(complex->GetNumberOfTriangles()) +
      " triangles form " + std::to_string(complex->GetPrivate().NumberOfComponents()) +
      " separate pieces (a triangle soup, as VTK's OBJ and STL readers give); weld it with DEC "
      "Prepare Mesh (MergePoints) first";
    if (needMetric)
    {
      error = soup;
      return nullptr;
    }
    if (self)
    {
      vtkWarningWithObjectMacro(self, << soup << "; the results below are those of separate triangles");
    }
  }
  if (needMetric && !complex->IsMetricValid())
  {
    const vtkIdType t = complex->GetFirstDegenerateTriangle();
    error = "triangle " + std::to_string(t) + " (cell " +
      std::to_string(t + complex->GetTriangleCellOffset()) + ") has zero area (" +
      std::to_string(complex->GetNumberOfDegenerateTriangles()) +
      " such triangles): the Hodge star needs a metric; remove them first with "
      "DECPrepareMesh (RemoveDegenerateTriangles)";
    return nullptr;
  }
  const std::string warnings = DescribeMeshWarnings(complex);
  if (self && !warnings.empty())
  {
    vtkWarningWithObjectMacro(self, << warnings);
  }
  return complex;
}

Start BeginExecution(vtkAlgorithm* self, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, bool needMetric, bool readForm, Execution& execution,
  bool copyInput, vtkDECSurfaceCache* surfaceCache, int ghostLevels)
{
  execution.InputVector = inputVector;
  execution.OutputVector = outputVector;
  execution.Output = vtkPolyData::GetData(outputVector, 0);
  vtkDECPartition* partition = execution.Partition;
  const bool distributed = partition && partition->IsDistributed();
  if (!execution.Output)
  {
    vtkErrorWithObjectMacro(self, "the output must be vtkPolyData");
    return Start::Failed;
  }
  std::string error;
  vtkDataObject* given = vtkDataObject::GetData(inputVector[0], 0);
  execution.Original = given;
  execution.SelectionVector = self->GetNumberOfInputPorts() > 1 ? inputVector[1] : nullptr;
  vtkSmartPointer<vtkDataObject> source = given;
  if (distributed && given && !vtkPolyData::SafeDownCast(given) && vtkDataSet::SafeDownCast(given))
  {
    // A volume's piece has faces on the cut: ghost cells make them interior to the surface.
    vtkNew<vtkGhostCellsGenerator> ghosts;
    ghosts->SetController(partition->GetController());
    ghosts->BuildIfRequiredOff();
    ghosts->SetNumberOfGhostLayers(1);
    ghosts->SetInputData(given);
    ghosts->Update();
    source = ghosts->GetOutputDataObject(0);
  }
  // The caches decide per rank: a distributed run, whose steps are collective, does not use them.
  execution.Input = SurfaceOf(source, execution.ExtractedSurface, execution.SurfaceNote, error,
    distributed ? nullptr : surfaceCache);
  if (distributed)
  {
    const bool surfaced = partition->AllAgree(execution.Input != nullptr);
    if (surfaced && !partition->PreparePiece(execution.Input, ghostLevels, execution.Piece, error))
    {
      vtkErrorWithObjectMacro(self, << error);
      execution.Output->Initialize();
      return Start::Failed;
    }
    if (!surfaced)
    {
      vtkErrorWithObjectMacro(self, << (execution.Input ? "another rank's input has no surface"
                                                        : error.c_str()));
      execution.Output->Initialize();
      return Start::Failed;
    }
    execution.Input = execution.Piece;
  }
  if (!execution.Input)
  {
    vtkErrorWithObjectMacro(self, << error);
    execution.Output->Initialize();
    return Start::Failed;
  }
  if (copyInput)
  {
    execution.Output->ShallowCopy(execution.Input);
  }
  const InputStatus status = CheckInput(self, execution.Input, !distributed);
  if (status != InputStatus::Proceed)
  {
    if (status != InputStatus::Empty)
    {
      execution.Output->Initialize(); // a failed filter shows nothing, not its input
    }
    return status == InputStatus::Empty ? Start::Finished : Start::Failed;
  }
  execution.Complex = AcquireComplex(self, execution.Input, needMetric, error);
  if (!execution.Complex ||
    (readForm &&
      !ReadSelectedForm(self->GetInputArrayInformation(0), execution.Input, execution.Complex,
        execution.Form, error)))
  {
    vtkErrorWithObjectMacro(self, << error);
    execution.Output->Initialize();
    return Start::Failed;
  }
  if (readForm)
  {
    vtkDataSetAttributes* owner = execution.Form.Where == Element::Vertex
      ? static_cast<vtkDataSetAttributes*>(execution.Input->GetPointData())
      : (execution.Form.Where == Element::Triangle
            ? static_cast<vtkDataSetAttributes*>(execution.Input->GetCellData())
            : nullptr);
    if (IsBookkeeping(execution.Form.Array, owner))
    {
      vtkWarningWithObjectMacro(self, << "the input array '" << execution.Form.Array->GetName()
                                      << "' holds ids or labels, not values, so the result "
                                         "means nothing; pick another Input Array");
    }
  }
  if (partition)
  {
    partition->Attach(execution.Input, &execution.Complex->GetPrivate());
  }
  return Start::Proceed;
}

bool RequireElement(vtkAlgorithm* self, const InputForm& form, Element where, const char* operation)
{
  if (form.Where != where)
  {
    // Say where such an array comes from, in the words of the GUI.
    const char* source = where == Element::Vertex
      ? "a point array, e.g. one made by the Calculator or DEC de Rham (Degree 0)"
      : (where == Element::Edge
            ? "a 1-form, e.g. from DEC de Rham (Degree 1), DEC Exterior Derivative or DEC Flat"
            : "a cell array (a 2-form), e.g. from DEC de Rham (Degree 2)");
    vtkErrorWithObjectMacro(self, << operation << ": pick " << source << " as Input Array, an "
                                  << "array on " << ElementName(where) << "; '"
                                  << (form.Array && form.Array->GetName() ? form.Array->GetName() : "")
                                  << "' is on " << ElementName(form.Where));
    return false;
  }
  return true;
}

std::string DescribeMeshWarnings(vtkDECComplex* complex)
{
  auto& core = complex->GetPrivate();
  const vtkDECComplexPrivate::Defects& defects = core.MeshDefects();
  std::ostringstream msg;
  // What DECPrepareMesh would repair of what was found, named by its step.
  std::vector<std::string> repairs;
  if (complex->GetNumberOfIsolatedVertices() > 0)
  {
    msg << complex->GetNumberOfIsolatedVertices()
        << " points are used by no triangle; they are not part of the complex and get 0 (NaN for geodesic distance, u0 in heat flow). ";
    repairs.emplace_back("removes unused points (RemoveUnusedPoints)");
  }
  if (complex->GetNumberOfNonManifoldEdges() > 0 || defects.NonManifoldVertices > 0)
  {
    repairs.emplace_back("splits non-manifold edges and vertices (SplitNonManifold)");
  }
  if (complex->GetNumberOfNonManifoldEdges() > 0)
  {
    const auto& edge = core.Edges[complex->GetFirstNonManifoldEdge()];
    msg << complex->GetNumberOfNonManifoldEdges()
        << " edges have more than two triangles (first: edge " << complex->GetFirstNonManifoldEdge()
        << " = (" << edge[0] << ", " << edge[1]
        << ")); operators there sum over all incident triangles. ";
  }
  if (defects.NonManifoldVertices > 0)
  {
    msg << defects.NonManifoldVertices << " vertices are non-manifold (first: vertex "
        << defects.FirstNonManifoldVertex
        << ", more than one fan of triangles). ";
  }
  if (defects.DuplicateTriangles > 0)
  {
    msg << defects.DuplicateTriangles << " triangles repeat the vertices of another (first: "
        << "triangle " << defects.FirstDuplicateTriangle
        << "); each copy counts, so areas and weights there are doubled. ";
    repairs.emplace_back("removes duplicate triangles (RemoveDuplicateTriangles)");
  }
  if (defects.NonOrientableComponents > 0)
  {
    msg << defects.NonOrientableComponents << " components are not orientable (first triangle: "
        << defects.FirstNonOrientableTriangle
        << "); no orientation of them exists, so 2-forms follow each triangle's own orientation. ";
  }
  else if (defects.OrientationConflicts > 0)
  {
    const auto& edge = core.Edges[defects.FirstOrientationConflict];
    msg << "the triangles are not consistently oriented (" << defects.OrientationConflicts
        << " edges crossed twice the same way, first: edge " << defects.FirstOrientationConflict
        << " = (" << edge[0] << ", " << edge[1] << ")); 2-forms follow each triangle's own "
        << "orientation. ";
    repairs.emplace_back("orients every component consistently (OrientConsistently)");
  }
  if (!repairs.empty())
  {
    msg << "DECPrepareMesh";
    for (std::size_t i = 0; i < repairs.size(); ++i)
    {
      msg << (i == 0 ? " " : (i + 1 == repairs.size() ? " and " : ", ")) << repairs[i];
    }
    msg << ".";
  }
  return msg.str();
}

vtkDoubleArray* StoreForm(vtkPolyData* output, vtkDECComplex* complex, Element where,
  const Eigen::Ref<const Eigen::MatrixXd>& values, const std::string& name, int degree,
  bool dual)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name.c_str());
  const int ncomp = static_cast<int>(values.cols());
  array->SetNumberOfComponents(ncomp);
  vtkIdType first = 0;
  vtkIdType total = values.rows();
  if (where == Element::Triangle)
  {
    first = complex->GetTriangleCellOffset();
    total = output->GetNumberOfCells();
  }
  array->SetNumberOfTuples(total);
  double* out = array->GetPointer(0);
  vtkDECParallel::AdviseHugePages(out, sizeof(double) * total * ncomp);
  // 0 on the cells before and after the triangles (verts and lines; none for other elements).
  std::fill(out, out + first * ncomp, 0.0);
  std::fill(out + (first + values.rows()) * ncomp, out + total * ncomp, 0.0);
  for (vtkIdType i = 0; i < values.rows(); ++i)
  {
    for (int c = 0; c < ncomp; ++c)
    {
      out[(first + i) * ncomp + c] = values(i, c);
    }
  }
  vtkDECComplex::MarkForm(array, degree, dual);
  switch (where)
  {
    case Element::Vertex:
      output->GetPointData()->AddArray(array);
      if (ncomp == 3)
      {
        output->GetPointData()->SetActiveVectors(name.c_str());
      }
      else
      {
        output->GetPointData()->SetActiveScalars(name.c_str());
      }
      break;
    case Element::Triangle:
      output->GetCellData()->AddArray(array);
      if (ncomp == 3)
      {
        output->GetCellData()->SetActiveVectors(name.c_str());
      }
      else
      {
        output->GetCellData()->SetActiveScalars(name.c_str());
      }
      break;
    case Element::Edge:
      output->GetFieldData()->AddArray(array);
      break;
  }
  return array;
}

void ReportIntrinsicFlips(vtkPolyData* output, bool used, vtkIdType flips)
{
  if (used)
  {
    SetFieldValue<vtkIdTypeArray>(output, "IntrinsicDelaunayFlips", flips);
  }
  else
  {
    output->GetFieldData()->RemoveArray("IntrinsicDelaunayFlips");
  }
}

void ReportAbort(vtkAlgorithm* self)
{
  vtkWarningWithObjectMacro(self, "execution aborted before the output was complete: the "
                                  "output is empty and has none of this filter's arrays; "
                                  "update the filter again to compute them");
}

std::string NonPositiveMassAdvice(int mass)
{
  if (mass == vtkDECOptions::Circumcentric)
  {
    return "have a non-positive circumcentric dual area (obtuse triangles); use the Mixed mass "
           "(the default), which is positive on every triangle of non-zero area";
  }
  return std::string("have a non-positive ") + (mass == vtkDECOptions::Barycentric ? "barycentric" : "mixed") +
    " mass, which happens only next to zero-area triangles; remove them with DECPrepareMesh";
}

namespace
{
// The DEC filters' own id and label arrays (docs/conventions.md, "Bookkeeping arrays"). Masks
// (IsBoundary...) are not among them: a mask is a sensible heat source or set of fixed points.
const char* const BookkeepingNames[] = { "DECInputPointId", "DECInputCellId", "DECOutputPointIds",
  "EdgeId", "EdgeKind", "ComponentId" };
// Arrays VTK and ParaView filters add that are ids, not fields.
const char* const ForeignIdNames[] = { "vtkOriginalPointIds", "vtkOriginalCellIds",
  "vtkOriginalIndices", "vtkGhostType", "vtkCompositeIndex", "vtkBlockColors", "vtkProcessId" };

bool NameIn(const char* name, const char* const* begin, const char* const* end)
{
  return name && std::any_of(begin, end, [name](const char* n) { return std::strcmp(n, name) == 0; });
}
}

bool IsBookkeeping(vtkAbstractArray* array, vtkDataSetAttributes* owner)
{
  if (!array)
  {
    return false;
  }
  if (array->GetInformation()->Has(vtkDECComplex::BOOKKEEPING()))
  {
    return true;
  }
  const char* name = array->GetName();
  if (NameIn(name, std::begin(BookkeepingNames), std::end(BookkeepingNames)) ||
    NameIn(name, std::begin(ForeignIdNames), std::end(ForeignIdNames)))
  {
    return true;
  }
  return owner &&
    (owner->GetGlobalIds() == array || owner->GetPedigreeIds() == array);
}

void MarkBookkeepingArrays(vtkPolyData* output)
{
  for (vtkDataSetAttributes* data :
    { static_cast<vtkDataSetAttributes*>(output->GetPointData()),
      static_cast<vtkDataSetAttributes*>(output->GetCellData()) })
  {
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = data->GetAbstractArray(i);
      if (array &&
        NameIn(array->GetName(), std::begin(BookkeepingNames), std::end(BookkeepingNames)))
      {
        array->GetInformation()->Set(vtkDECComplex::BOOKKEEPING(), 1);
      }
    }
  }
}

vtkSmartPointer<vtkCellArray> PrimalEdgeLines(const vtkDECComplexPrivate& core)
{
  const vtkIdType ne = core.NumberOfEdges();
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(ne + 1);
  connectivity->SetNumberOfTuples(2 * ne);
  vtkDECParallel::AdviseHugePages(connectivity->GetPointer(0), sizeof(vtkIdType) * 2 * ne);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      off[e] = 2 * e;
      conn[2 * e] = core.Edges[e][0];
      conn[2 * e + 1] = core.Edges[e][1];
    }
  });
  off[ne] = 2 * ne;
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);
  return lines;
}

void OneFormsOnEdges(vtkPolyData* output, vtkDECComplex* complex, vtkPolyData* edges)
{
  edges->Initialize();
  if (!complex || output->GetNumberOfPoints() == 0)
  {
    return;
  }
  const auto& core = complex->GetPrivate();
  const vtkIdType ne = core.NumberOfEdges();
  edges->SetPoints(output->GetPoints());
  edges->GetPointData()->PassData(output->GetPointData());
  edges->SetLines(PrimalEdgeLines(core));
  vtkFieldData* fd = output->GetFieldData();
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fd->GetAbstractArray(a);
    if (array && array->GetName() && array->GetNumberOfTuples() == ne &&
      std::string(array->GetName()) != vtkDECComplex::EdgesArrayName())
    {
      edges->GetCellData()->AddArray(EdgeArrayToCells(array, ne, 1, nullptr));
    }
  }
  edges->GetFieldData()->ShallowCopy(fd);
}

vtkPolyData* SurfaceOf(vtkDataObject* input, vtkSmartPointer<vtkPolyData>& holder,
  std::string& note, std::string& error, vtkDECSurfaceCache* cache)
{
  note.clear();
  if (cache && cache->Surface && input && cache->Source == input &&
    cache->Time == input->GetMTime())
  {
    holder = cache->Surface;
    note = cache->Note;
    return holder;
  }
  if (auto* polydata = vtkPolyData::SafeDownCast(input))
  {
    return polydata;
  }
  auto* dataset = vtkDataSet::SafeDownCast(input);
  if (!dataset)
  {
    error = std::string("the input is a ") + (input ? input->GetClassName() : "null object") +
      ", not a data set with a surface; for a multiblock data set, apply Merge Blocks first";
    return nullptr;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(dataset);
  surface->PassThroughPointIdsOn();
  surface->PassThroughCellIdsOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  holder = vtkSmartPointer<vtkPolyData>::New();
  holder->ShallowCopy(triangles->GetOutput());
  note = std::string("the surface of the input ") + dataset->GetClassName() + " (" +
    std::to_string(dataset->GetNumberOfCells()) + " cells): " +
    std::to_string(holder->GetNumberOfPolys()) +
    " triangles, extracted and triangulated; vtkOriginalPointIds and vtkOriginalCellIds map "
    "them back to the input";
  if (cache)
  {
    *cache = vtkDECSurfaceCache{ dataset, dataset->GetMTime(), holder, note };
  }
  return holder;
}

void NoteExtractedSurface(vtkPolyData* output, const std::string& note)
{
  if (!note.empty())
  {
    SetFieldValue<vtkStringArray>(output, "DECExtractedSurface", note);
  }
}

void AcceptAnyDataSet(vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
}

void AddEdgesArray(vtkPolyData* output, vtkDECComplex* complex)
{
  // An input table passed through was checked by AcquireComplex; share it.
  if (!output->GetFieldData()->GetAbstractArray(vtkDECComplex::EdgesArrayName()))
  {
    output->GetFieldData()->AddArray(complex->NewEdgesArray());
  }
}

void WarnNegativeWeights(vtkAlgorithm* self, vtkIdType count, vtkIdType edges, const char* remedy)
{
  if (count > 0 && self)
  {
    vtkWarningWithObjectMacro(self, << count << " of " << edges
                                    << " edges have a negative cotan weight (non-Delaunay edges: "
                                       "obtuse opposite angles), so the cotan operator has no "
                                       "maximum principle; "
                                    << remedy);
  }
}

bool ToCoreOptions(const LaplaceOptions& options, vtkDECLaplaceOptions& core, std::string& error)
{
  if (!vtkDECOptions::IsFormulation(options.Formulation) || !vtkDECOptions::IsMass(options.Mass))
  {
    error = "unknown Laplacian formulation or mass";
    return false;
  }
  // The one place where the filters' vtkDECOptions codes become the core's options.
  core.Formulation = options.Formulation == vtkDECOptions::Circumcentric
    ? vtkDECLaplaceOptions::FormulationType::Cotan
    : vtkDECLaplaceOptions::FormulationType::BarycentricDEC;
  core.Mass = options.Mass == vtkDECOptions::Barycentric ? vtkDECLaplaceOptions::MassType::Barycentric
    : options.Mass == vtkDECOptions::Circumcentric       ? vtkDECLaplaceOptions::MassType::Circumcentric
                                                         : vtkDECLaplaceOptions::MassType::Mixed;
  core.IntrinsicDelaunay = options.IntrinsicDelaunay;
  return true;
}

bool BuildLaplaceSystem(vtkAlgorithm* self, vtkDECComplexPrivate& core,
  const LaplaceOptions& options, LaplaceSystem& system, std::string& error)
{
  vtkDECLaplaceOptions coreOptions;
  if (!ToCoreOptions(options, coreOptions, error) || !system.Build(core, coreOptions, error))
  {
    return false;
  }
  WarnNegativeWeights(self, system.NegativeWeights, core.NumberOfEdges(), options.NegativeWeightsRemedy);
  return true;
}

vtkSmartPointer<vtkCellArray> DualEdgeLines(vtkAlgorithm* self, const vtkDECComplexPrivate& core,
  vtkIdType centerOffset, vtkIdType midpointOffset, std::vector<vtkIdType>& extraEdges)
{
  const vtkIdType ne = core.NumberOfEdges();
  vtkIdType extra = 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    extra += std::max<vtkIdType>(0, core.EdgeDegree(e) - 2);
  }
  const vtkIdType nlines = ne + extra;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(nlines + 1);
  connectivity->SetNumberOfTuples(3 * ne - core.NumberOfBoundaryEdges + 2 * extra);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType pos = 0;
  extraEdges.clear();
  extraEdges.reserve(extra);
  std::vector<vtkIdType> extraConn;
  extraConn.reserve(2 * extra);
  // Sign of e in triangle t: +1 where it runs i -> j.
  auto sign = [&core](vtkIdType e, vtkIdType t) { return core.EdgeSign(t, e); };
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (self && e % 131072 == 0 && e > 0 && self->CheckAbort())
    {
      return nullptr;
    }
    const vtkIdType h0 = core.EdgeTriangleOffsets[e];
    const vtkIdType degree = core.EdgeDegree(e);
    const vtkIdType mid = midpointOffset + e;
    off[e] = pos;
    if (degree == 1)
    {
      const vtkIdType t = core.EdgeTriangles[h0];
      const bool forward = sign(e, t) > 0;
      conn[pos++] = forward ? mid : centerOffset + t;
      conn[pos++] = forward ? centerOffset + t : mid;
      continue;
    }
    vtkIdType minus = -1, plus = -1;
    for (vtkIdType h = h0; h < h0 + degree; ++h)
    {
      const vtkIdType t = core.EdgeTriangles[h];
      if (sign(e, t) < 0 && minus < 0)
      {
        minus = h;
      }
      else if (sign(e, t) > 0 && plus < 0)
      {
        plus = h;
      }
    }
    if (minus < 0 || plus < 0)
    {
      minus = h0;
      plus = h0 + 1;
    }
    conn[pos++] = centerOffset + core.EdgeTriangles[minus];
    conn[pos++] = mid;
    conn[pos++] = centerOffset + core.EdgeTriangles[plus];
    for (vtkIdType h = h0; h < h0 + degree; ++h)
    {
      if (h == minus || h == plus)
      {
        continue;
      }
      const vtkIdType t = core.EdgeTriangles[h];
      const bool forward = sign(e, t) > 0;
      extraEdges.push_back(e);
      extraConn.push_back(forward ? mid : centerOffset + t);
      extraConn.push_back(forward ? centerOffset + t : mid);
    }
  }
  for (vtkIdType x = 0; x < extra; ++x)
  {
    off[ne + x] = pos + 2 * x;
  }
  std::copy(extraConn.begin(), extraConn.end(), conn + pos);
  off[nlines] = pos + static_cast<vtkIdType>(extraConn.size());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);
  return lines;
}

vtkSmartPointer<vtkAbstractArray> EdgeArrayToCells(vtkAbstractArray* source, vtkIdType ncells,
  int repeat, const std::vector<vtkIdType>* extraEdges)
{
  const vtkIdType ne = source->GetNumberOfTuples();
  auto array = vtkSmartPointer<vtkAbstractArray>::Take(source->NewInstance());
  array->SetName(source->GetName());
  array->SetNumberOfComponents(source->GetNumberOfComponents());
  array->CopyComponentNames(source);
  array->SetNumberOfTuples(ncells);
  if (auto* data = vtkDataArray::SafeDownCast(array))
  {
    data->Fill(0.0); // for the cells no tuple is copied to
  }
  vtkIdType cell = 0;
  for (int r = 0; r < repeat && cell + ne <= ncells; ++r, cell += ne)
  {
    array->InsertTuples(cell, ne, 0, source);
  }
  if (extraEdges)
  {
    for (std::size_t x = 0; x < extraEdges->size() && cell < ncells; ++x, ++cell)
    {
      array->SetTuple(cell, (*extraEdges)[x], source);
    }
  }
  if (source->HasInformation())
  {
    array->CopyInformation(source->GetInformation(), /*deep=*/1);
  }
  return array;
}
}
