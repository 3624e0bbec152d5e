// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPartition.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECParitySets.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenerateGlobalIds.h"
#include "vtkGhostCellsGenerator.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkCellArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace
{
using Key2 = std::array<long long, 2>;
using Key3 = std::array<long long, 3>;

struct KeyHash
{
  template <std::size_t N>
  std::size_t operator()(const std::array<long long, N>& key) const
  {
    std::size_t h = 1469598103934665603ull;
    for (long long k : key)
    {
      h = (h ^ static_cast<std::size_t>(k)) * 1099511628211ull;
    }
    return h;
  }
};

/// AllGatherV of a vector: every rank's values in rank order, `offsets` (N + 1) into them.
template <typename T>
std::vector<T> GatherAll(vtkMultiProcessController* controller, const std::vector<T>& local,
  std::vector<vtkIdType>& offsets)
{
  const int n = controller->GetNumberOfProcesses();
  vtkIdType length = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> lengths(n);
  controller->AllGather(&length, lengths.data(), 1);
  offsets.assign(n + 1, 0);
  for (int r = 0; r < n; ++r)
  {
    offsets[r + 1] = offsets[r] + lengths[r];
  }
  std::vector<T> all(std::max<vtkIdType>(offsets[n], 1));
  T dummy{};
  controller->AllGatherV(local.empty() ? &dummy : local.data(), all.data(), length, lengths.data(),
    offsets.data());
  all.resize(offsets[n]);
  return all;
}

vtkUnsignedCharArray* GhostArray(vtkDataSetAttributes* data)
{
  return vtkUnsignedCharArray::SafeDownCast(data->GetArray(vtkDataSetAttributes::GhostArrayName()));
}

/// The arrays `output` holds that `input` does not hold as the same object; `labels`: global
/// labels (e.g. ComponentId of a gathered run) too, not only values.
std::vector<vtkDataArray*> NewArrays(
  vtkFieldData* output, vtkFieldData* input, vtkIdType tuples, bool labels = false)
{
  std::vector<vtkDataArray*> arrays;
  for (int i = 0; i < output->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = vtkDataArray::SafeDownCast(output->GetAbstractArray(i));
    // Ids (DECEdges, vtkOriginalPointIds...) are each rank's own: never sent; labels only
    // when asked.
    const std::string name = array && array->GetName() ? array->GetName() : "";
    auto* owner = vtkDataSetAttributes::SafeDownCast(output);
    const bool ids = name == vtkDECComplex::EdgesArrayName() || name.rfind("vtkOriginal", 0) == 0 ||
      name == "DECInputPointId" || name == "DECInputCellId" ||
      (owner && (owner->GetGlobalIds() == array || owner->GetPedigreeIds() == array));
    if (!array || name.empty() || array->GetNumberOfTuples() != tuples ||
      name == vtkDataSetAttributes::GhostArrayName() || ids ||
      (!labels && vtkDECFilterUtilities::IsBookkeeping(array, owner)))
    {
      continue;
    }
    if (input && input->GetAbstractArray(array->GetName()) == array)
    {
      continue;
    }
    arrays.push_back(array);
  }
  std::sort(arrays.begin(), arrays.end(),
    [](vtkDataArray* a, vtkDataArray* b) { return std::string(a->GetName()) < b->GetName(); });
  return arrays;
}

/**
 * The piece's points in the order of their global ids, one point per id. Ordered, every rank
 * orients an edge from its smaller global id to its larger (the serial rule i < j applied to
 * global ids) and lists its edges in the same relative order. Points with the same id are one
 * vertex (a source that made its pieces separately gives each its own copy of a shared point,
 * e.g. a sphere's pole): they are welded, the copy owned when any copy is. Returns `piece`
 * itself when it is already so.
 */
vtkSmartPointer<vtkPolyData> OrderByGlobalId(vtkPolyData* piece)
{
  vtkDataArray* ids = piece ? piece->GetPointData()->GetGlobalIds() : nullptr;
  if (!ids)
  {
    return piece;
  }
  const vtkIdType np = piece->GetNumberOfPoints();
  std::vector<std::pair<long long, vtkIdType>> order(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    order[p] = { static_cast<long long>(ids->GetComponent(p, 0)), p };
  }
  std::sort(order.begin(), order.end());
  std::vector<vtkIdType> target(np);
  std::vector<vtkIdType> kept;
  kept.reserve(np);
  bool identity = true;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (i == 0 || order[i].first != order[i - 1].first)
    {
      kept.push_back(order[i].second);
    }
    target[order[i].second] = static_cast<vtkIdType>(kept.size()) - 1;
    identity = identity && order[i].second == i && target[i] == i;
  }
  const vtkIdType unique = static_cast<vtkIdType>(kept.size());
  if (identity)
  {
    return piece;
  }
  auto welded = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(piece->GetPoints()->GetDataType());
  points->SetNumberOfPoints(unique);
  vtkPointData* in = piece->GetPointData();
  vtkPointData* out = welded->GetPointData();
  out->CopyAllOn(); // global ids and pedigree ids too (off by default in CopyData)
  out->CopyAllocate(in, unique);
  for (vtkIdType q = 0; q < unique; ++q)
  {
    points->SetPoint(q, piece->GetPoint(kept[q]));
    out->CopyData(in, kept[q], q);
  }
  if (auto* ghosts = GhostArray(out))
  {
    // Owned (no DUPLICATEPOINT) when any copy is.
    auto* given = GhostArray(in);
    for (vtkIdType p = 0; p < np; ++p)
    {
      if (!(given->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT))
      {
        ghosts->SetValue(target[p], ghosts->GetValue(target[p]) &
            static_cast<unsigned char>(~vtkDataSetAttributes::DUPLICATEPOINT));
      }
    }
  }
  welded->SetPoints(points);
  auto remap = [&](vtkCellArray* cells) {
    vtkNew<vtkCellArray> result;
    if (!cells)
    {
      return vtkSmartPointer<vtkCellArray>(result.GetPointer());
    }
    result->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
    vtkIdType npts;
    const vtkIdType* pts;
    std::vector<vtkIdType> mapped;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      mapped.assign(pts, pts + npts);
      for (vtkIdType& id : mapped)
      {
        id = target[id];
      }
      result->InsertNextCell(npts, mapped.data());
    }
    return vtkSmartPointer<vtkCellArray>(result.GetPointer());
  };
  welded->SetVerts(remap(piece->GetVerts()));
  welded->SetLines(remap(piece->GetLines()));
  welded->SetPolys(remap(piece->GetPolys()));
  welded->SetStrips(remap(piece->GetStrips()));
  welded->GetCellData()->ShallowCopy(piece->GetCellData());
  welded->GetFieldData()->ShallowCopy(piece->GetFieldData());
  return welded;
}

/// GatherV of a vector to `root`: every rank's values in rank order there, `offsets` (N + 1).
template <typename T>
std::vector<T> GatherTo(vtkMultiProcessController* controller, int root, const std::vector<T>& local,
  std::vector<vtkIdType>& offsets)
{
  const int n = controller->GetNumberOfProcesses();
  vtkIdType length = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> lengths(n, 0);
  controller->Gather(&length, lengths.data(), 1, root);
  offsets.assign(n + 1, 0);
  for (int r = 0; r < n; ++r)
  {
    offsets[r + 1] = offsets[r] + lengths[r];
  }
  const bool here = controller->GetLocalProcessId() == root;
  std::vector<T> all(here ? std::max<vtkIdType>(offsets[n], 1) : 1);
  T dummy{};
  controller->GatherV(local.empty() ? &dummy : local.data(), all.data(), length, lengths.data(),
    offsets.data(), root);
  all.resize(here ? offsets[n] : 0);
  return all;
}

/// Broadcast a vector from `root` (its size first).
template <typename T>
void BroadcastVector(vtkMultiProcessController* controller, int root, std::vector<T>& values)
{
  long long size = static_cast<long long>(values.size());
  controller->Broadcast(&size, 1, root);
  values.resize(size);
  if (size > 0)
  {
    controller->Broadcast(values.data(), size, root);
  }
}

void BroadcastString(vtkMultiProcessController* controller, int root, std::string& text)
{
  std::vector<char> chars(text.begin(), text.end());
  BroadcastVector(controller, root, chars);
  text.assign(chars.begin(), chars.end());
}

/// Numeric arrays of `data` with `tuples` tuples, except ghosts, ids, DECEdges, by name.
std::vector<vtkDataArray*> ValueArrays(vtkFieldData* data, vtkIdType tuples)
{
  std::vector<vtkDataArray*> arrays;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetAbstractArray(i));
    if (!array || !array->GetName() || array->GetNumberOfTuples() != tuples ||
      std::string(array->GetName()) == vtkDataSetAttributes::GhostArrayName() ||
      std::string(array->GetName()) == vtkDECComplex::EdgesArrayName() ||
      vtkDECFilterUtilities::IsBookkeeping(array, vtkDataSetAttributes::SafeDownCast(data)))
    {
      continue;
    }
    arrays.push_back(array);
  }
  std::sort(arrays.begin(), arrays.end(),
    [](vtkDataArray* a, vtkDataArray* b) { return std::string(a->GetName()) < b->GetName(); });
  return arrays;
}

/// "kind components degree dual type name" lines of the arrays (kind 0 point, 1 edge, 2 triangle
/// data; degree -1 when the array is not marked as a form).
std::string Layout(const std::vector<vtkDataArray*> (&kinds)[3])
{
  std::string layout;
  for (int k = 0; k < 3; ++k)
  {
    for (vtkDataArray* a : kinds[k])
    {
      vtkInformation* info = a->GetInformation();
      const int degree =
        info->Has(vtkDECComplex::FORM_DEGREE()) ? info->Get(vtkDECComplex::FORM_DEGREE()) : -1;
      const int dual =
        info->Has(vtkDECComplex::FORM_IS_DUAL()) ? info->Get(vtkDECComplex::FORM_IS_DUAL()) : 0;
      layout += std::to_string(k) + " " + std::to_string(a->GetNumberOfComponents()) + " " +
        std::to_string(degree) + " " + std::to_string(dual) + " " +
        std::to_string(a->GetDataType()) + " " + a->GetName() + "\n";
    }
  }
  return layout;
}

struct LayoutColumn
{
  int Kind;
  int Components;
  int Degree;
  int Dual;
  int Type;
  std::string Name;
};

/// This rank's array of a layout column, or null.
vtkDataArray* FindArray(const std::vector<vtkDataArray*> (&kinds)[3], const LayoutColumn& column)
{
  for (vtkDataArray* a : kinds[column.Kind])
  {
    if (column.Name == a->GetName() && a->GetNumberOfComponents() == column.Components)
    {
      return a;
    }
  }
  return nullptr;
}

void MarkColumn(vtkDataArray* array, const LayoutColumn& column)
{
  if (column.Degree >= 0)
  {
    vtkDECComplex::MarkForm(array, column.Degree, column.Dual != 0);
  }
}

std::vector<LayoutColumn> ParseLayout(const std::string& layout)
{
  std::vector<LayoutColumn> columns;
  std::istringstream lines(layout);
  std::string line;
  while (std::getline(lines, line))
  {
    std::istringstream head(line);
    LayoutColumn column;
    head >> column.Kind >> column.Components >> column.Degree >> column.Dual >> column.Type;
    head.get();
    std::getline(head, column.Name);
    columns.push_back(column);
  }
  return columns;
}

/// One kind of element (vertices, edges or triangles) on the way to its ghost copies.
template <std::size_t N>
struct GhostTraffic
{
  std::vector<long long> Keys;  // N per sent element
  std::vector<double> Values;   // per array, its components, per sent element
  std::vector<vtkIdType> Local; // local element of each sent element
};
}

vtkMultiProcessController* vtkDECPartition::DistributedController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

vtkMultiProcessController* vtkDECPartition::ForRequest(vtkMultiProcessController* controller,
  vtkInformation* outInfo, vtkDataObject* input, int& ranksWithData)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  ranksWithData = 1;
  const bool pieces = outInfo && outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) &&
    outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) > 1;
  if (!pieces || !controller || controller->GetNumberOfProcesses() < 2)
  {
    return nullptr;
  }
  auto* dataSet = vtkDataSet::SafeDownCast(input);
  const int has = dataSet && dataSet->GetNumberOfCells() > 0 ? 1 : 0;
  controller->AllReduce(&has, &ranksWithData, 1, vtkCommunicator::SUM_OP);
  return controller;
}

vtkDECPartition::vtkDECPartition(vtkMultiProcessController* controller)
  : Controller(controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr)
{
}

int vtkDECPartition::Rank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

int vtkDECPartition::NumberOfRanks() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

bool vtkDECPartition::AllAgree(bool ok) const
{
  if (!this->Controller)
  {
    return ok;
  }
  int local = ok ? 1 : 0, global = 0;
  this->Controller->AllReduce(&local, &global, 1, vtkCommunicator::MIN_OP);
  return global == 1;
}

double vtkDECPartition::Sum(double value) const
{
  double global = value;
  if (this->Controller)
  {
    this->Controller->AllReduce(&value, &global, 1, vtkCommunicator::SUM_OP);
  }
  return global;
}

long long vtkDECPartition::Sum(long long value) const
{
  long long global = value;
  if (this->Controller)
  {
    this->Controller->AllReduce(&value, &global, 1, vtkCommunicator::SUM_OP);
  }
  return global;
}

double vtkDECPartition::Max(double value) const
{
  double global = value;
  if (this->Controller)
  {
    this->Controller->AllReduce(&value, &global, 1, vtkCommunicator::MAX_OP);
  }
  return global;
}

double vtkDECPartition::Min(double value) const
{
  double global = value;
  if (this->Controller)
  {
    this->Controller->AllReduce(&value, &global, 1, vtkCommunicator::MIN_OP);
  }
  return global;
}

int vtkDECPartition::FirstRankWith(bool has) const
{
  if (!this->Controller)
  {
    return has ? 0 : -1;
  }
  int local = has ? this->Rank() : std::numeric_limits<int>::max(), global = 0;
  this->Controller->AllReduce(&local, &global, 1, vtkCommunicator::MIN_OP);
  return global == std::numeric_limits<int>::max() ? -1 : global;
}

bool vtkDECPartition::PreparePiece(
  vtkPolyData* surface, int ghostLevels, vtkSmartPointer<vtkPolyData>& piece, std::string& error)
{
  piece = vtkSmartPointer<vtkPolyData>::New();
  if (surface)
  {
    piece->ShallowCopy(surface);
  }
  if (!this->Controller)
  {
    return true;
  }
  const bool empty = piece->GetNumberOfCells() == 0;
  // A piece a DEC filter prepared keeps its layout (its 1-forms are in its edge order), unless
  // a filter since changed its points or cells (then the mark's counts no longer match).
  auto* levels = vtkIdTypeArray::SafeDownCast(
    piece->GetFieldData()->GetAbstractArray(GhostLevelsArrayName()));
  const bool prepared = levels && levels->GetNumberOfTuples() == 1 &&
    levels->GetNumberOfComponents() == 3 && levels->GetTypedComponent(0, 0) >= ghostLevels &&
    levels->GetTypedComponent(0, 1) == piece->GetNumberOfPoints() &&
    levels->GetTypedComponent(0, 2) == piece->GetNumberOfCells() &&
    piece->GetPointData()->GetGlobalIds() && GhostArray(piece->GetPointData());
  this->GhostLevels = prepared ? static_cast<int>(levels->GetTypedComponent(0, 0)) : ghostLevels;
  if (this->AllAgree(empty || prepared))
  {
    return true;
  }
  this->GhostLevels = ghostLevels;
  const bool hasIds = piece->GetPointData()->GetGlobalIds() != nullptr;
  const bool idsEverywhere = this->AllAgree(empty || hasIds);
  vtkSmartPointer<vtkPolyData> withIds = piece;
  if (!idsEverywhere)
  {
    withIds = this->GenerateGlobalIds(piece);
    // A rank that holds the same points as another holds a copy, not a piece.
    const int copyRank = this->FirstCopy(withIds);
    if (copyRank >= 0)
    {
      std::ostringstream msg;
      msg << "the input is not partitioned: rank " << copyRank
          << " holds the same points as another rank (the same mesh on several ranks); "
             "partition it first (Redistribute DataSet) or run on one process";
      error = msg.str();
      return false;
    }
  }
  withIds = OrderByGlobalId(withIds); // the generator wants one point per id
  vtkNew<vtkGhostCellsGenerator> ghosts;
  ghosts->SetController(this->Controller);
  ghosts->BuildIfRequiredOff();
  ghosts->SetNumberOfGhostLayers(ghostLevels);
  ghosts->SetInputData(withIds);
  ghosts->Update();
  auto* result = vtkPolyData::SafeDownCast(ghosts->GetOutputDataObject(0));
  const bool ok = result && (empty || result->GetPointData()->GetGlobalIds());
  if (!this->AllAgree(ok))
  {
    error = "the ghost cells of the pieces could not be generated (vtkGhostCellsGenerator)";
    return false;
  }
  piece = vtkSmartPointer<vtkPolyData>::New();
  piece->ShallowCopy(OrderByGlobalId(result));
  vtkNew<vtkIdTypeArray> mark; // ghost levels, points, cells of the prepared piece
  mark->SetName(GhostLevelsArrayName());
  mark->SetNumberOfComponents(3);
  const vtkIdType marked[3] = { ghostLevels, piece->GetNumberOfPoints(), piece->GetNumberOfCells() };
  mark->InsertNextTypedTuple(marked);
  piece->GetFieldData()->RemoveArray(GhostLevelsArrayName());
  piece->GetFieldData()->AddArray(mark);
  return true;
}

void vtkDECPartition::Attach(vtkPolyData* piece, vtkDECComplexPrivate* core)
{
  this->Core = core;
  if (!this->Controller || !piece || !core)
  {
    return;
  }
  const vtkIdType nv = core->NumberOfVertices, nf = core->NumberOfTriangles();
  this->VertexOwned.assign(nv, 1);
  this->TriangleOwned.assign(nf, 1);
  this->Shared.assign(nv, 0);
  this->GlobalIds.resize(nv);
  vtkDataArray* ids = piece->GetPointData()->GetGlobalIds();
  for (vtkIdType v = 0; v < nv; ++v)
  {
    this->GlobalIds[v] = ids ? static_cast<vtkIdType>(ids->GetComponent(v, 0)) : v;
  }
  if (auto* ghosts = GhostArray(piece->GetPointData()))
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      this->VertexOwned[v] = (ghosts->GetValue(v) & vtkDataSetAttributes::DUPLICATEPOINT) ? 0 : 1;
    }
  }
  if (auto* ghosts = GhostArray(piece->GetCellData()))
  {
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const bool ghost = ghosts->GetValue(core->CellOffset + t) & vtkDataSetAttributes::DUPLICATECELL;
      this->TriangleOwned[t] = ghost ? 0 : 1;
      if (ghost)
      {
        for (vtkIdType v : core->Triangles[t])
        {
          this->Shared[v] = 1;
        }
      }
    }
  }
  // A rank's ghost layer k is the other ranks' cells that touch layer k - 1 (layer 0: its own
  // cells). Seen from the owner: its cells touching a shared vertex, then those touching them...
  std::vector<unsigned char> reached(this->Shared);
  this->HaloTriangle.assign(nf, 0);
  for (int layer = 0; layer < this->GhostLevels; ++layer)
  {
    std::vector<unsigned char> next(reached);
    for (vtkIdType t = 0; t < nf; ++t)
    {
      const auto& tri = core->Triangles[t];
      if (this->TriangleOwned[t] && (reached[tri[0]] || reached[tri[1]] || reached[tri[2]]))
      {
        this->HaloTriangle[t] = 1;
        next[tri[0]] = next[tri[1]] = next[tri[2]] = 1;
      }
    }
    reached.swap(next);
  }
  this->HaloVertex.swap(reached);
  const vtkIdType ne = core->NumberOfEdges();
  this->EdgeOwned.assign(ne, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType a = core->Edges[e][0], b = core->Edges[e][1];
    this->EdgeOwned[e] = this->VertexOwned[this->GlobalIds[a] < this->GlobalIds[b] ? a : b];
  }
}

long long vtkDECPartition::MergeClasses(const std::vector<vtkIdType>& label, vtkIdType localCount,
  std::vector<vtkIdType>* globalLabel) const
{
  const vtkIdType nv = static_cast<vtkIdType>(label.size());
  // Each local class's smallest global vertex id orders the global classes.
  std::vector<long long> smallest(localCount, std::numeric_limits<long long>::max());
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (label[v] >= 0)
    {
      smallest[label[v]] = std::min<long long>(smallest[label[v]], this->GlobalId(v));
    }
  }
  // (global id, local class) of every vertex another rank holds too: the ghosts and the halo.
  std::vector<long long> shared;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool elsewhere = !this->OwnsVertex(v) || (!this->HaloVertex.empty() && this->HaloVertex[v]);
    if (label[v] >= 0 && elsewhere)
    {
      shared.push_back(this->GlobalId(v));
      shared.push_back(label[v]);
    }
  }
  std::vector<vtkIdType> classOffsets, sharedOffsets;
  const std::vector<long long> allSmallest =
    this->Controller ? GatherAll(this->Controller, smallest, classOffsets) : smallest;
  const std::vector<long long> allShared =
    this->Controller ? GatherAll(this->Controller, shared, sharedOffsets) : shared;
  if (!this->Controller)
  {
    classOffsets = { 0, localCount };
    sharedOffsets = { 0, static_cast<vtkIdType>(shared.size()) };
  }
  const int ranks = this->NumberOfRanks();
  const vtkIdType total = classOffsets[ranks];
  vtkDECParitySets sets(total);
  std::unordered_map<long long, vtkIdType> firstClassOf;
  for (int r = 0; r < ranks; ++r)
  {
    for (vtkIdType i = sharedOffsets[r]; i < sharedOffsets[r + 1]; i += 2)
    {
      const vtkIdType node = classOffsets[r] + allShared[i + 1];
      auto inserted = firstClassOf.emplace(allShared[i], node);
      if (!inserted.second)
      {
        sets.Union(inserted.first->second, node, 0);
      }
    }
  }
  std::vector<long long> rootSmallest(total, std::numeric_limits<long long>::max());
  for (vtkIdType node = 0; node < total; ++node)
  {
    long long& s = rootSmallest[sets.Find(node)];
    s = std::min(s, allSmallest[node]);
  }
  std::vector<std::pair<long long, vtkIdType>> roots;
  for (vtkIdType node = 0; node < total; ++node)
  {
    if (sets.Find(node) == node)
    {
      roots.emplace_back(rootSmallest[node], node);
    }
  }
  std::sort(roots.begin(), roots.end());
  if (globalLabel)
  {
    std::unordered_map<vtkIdType, vtkIdType> number;
    for (std::size_t i = 0; i < roots.size(); ++i)
    {
      number[roots[i].second] = static_cast<vtkIdType>(i);
    }
    const vtkIdType first = classOffsets[this->Rank()];
    globalLabel->resize(localCount);
    for (vtkIdType c = 0; c < localCount; ++c)
    {
      (*globalLabel)[c] = number[sets.Find(first + c)];
    }
  }
  return static_cast<long long>(roots.size());
}

void vtkDECPartition::SynchronizeGhosts(vtkPolyData* output, vtkPolyData* input) const
{
  if (!this->Controller)
  {
    return;
  }
  vtkDECComplexPrivate* core = this->Core;
  const bool have = core && output && output->GetNumberOfCells() > 0;
  const vtkIdType nv = have ? core->NumberOfVertices : 0;
  const vtkIdType ne = have ? core->NumberOfEdges() : 0;
  const vtkIdType nf = have ? core->NumberOfTriangles() : 0;
  // The arrays to send, the same names in the same order on every rank that has them.
  std::vector<vtkDataArray*> kinds[3];
  if (have)
  {
    kinds[0] = NewArrays(output->GetPointData(), input ? input->GetPointData() : nullptr, nv);
    kinds[1] = NewArrays(output->GetFieldData(), input ? input->GetFieldData() : nullptr, ne);
    kinds[2] = NewArrays(
      output->GetCellData(), input ? input->GetCellData() : nullptr, output->GetNumberOfCells());
  }
  // The leader's layout (the first rank with arrays), resolved here: an array this rank does
  // not have is sent as zeros.
  std::string layout = Layout(kinds);
  const int leader = this->FirstRankWith(!layout.empty());
  if (leader < 0)
  {
    return;
  }
  BroadcastString(this->Controller, leader, layout);
  struct Column
  {
    int Kind;
    int Components;
    vtkDataArray* Array;
  };
  std::vector<Column> columns;
  for (const LayoutColumn& c : ParseLayout(layout))
  {
    columns.push_back(Column{ c.Kind, c.Components, FindArray(kinds, c) });
  }
  // What this rank owns and others may hold as ghosts: the halo of the cut.
  auto haloVertex = [&](vtkIdType v) { return !this->HaloVertex.empty() && this->HaloVertex[v]; };
  auto haloEdge = [&](vtkIdType e) {
    return haloVertex(core->Edges[e][0]) && haloVertex(core->Edges[e][1]);
  };
  auto haloTriangle = [&](vtkIdType t) { return this->HaloTriangle[t] != 0; };
  auto edgeKey = [&](vtkIdType e) {
    long long a = this->GlobalId(core->Edges[e][0]), b = this->GlobalId(core->Edges[e][1]);
    return Key2{ std::min(a, b), std::max(a, b) };
  };
  auto triangleKey = [&](vtkIdType t) {
    const auto& tri = core->Triangles[t];
    Key3 key{ this->GlobalId(tri[0]), this->GlobalId(tri[1]), this->GlobalId(tri[2]) };
    std::sort(key.begin(), key.end());
    return key;
  };
  for (int kind = 0; kind < 3; ++kind)
  {
    int width = 0;
    for (const Column& c : columns)
    {
      width += c.Kind == kind ? c.Components : 0;
    }
    if (width == 0)
    {
      continue;
    }
    const vtkIdType count = kind == 0 ? nv : (kind == 1 ? ne : nf);
    const int keyWidth = kind == 0 ? 1 : (kind == 1 ? 2 : 3);
    std::vector<long long> keys;
    std::vector<double> values;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const bool owned = kind == 0 ? this->OwnsVertex(i)
                                   : (kind == 1 ? this->OwnsEdge(i) : this->OwnsTriangle(i));
      const bool send = owned &&
        (kind == 0 ? haloVertex(i) : (kind == 1 ? haloEdge(i) : haloTriangle(i)));
      if (!send)
      {
        continue;
      }
      if (kind == 0)
      {
        keys.push_back(this->GlobalId(i));
      }
      else if (kind == 1)
      {
        const Key2 k = edgeKey(i);
        keys.insert(keys.end(), k.begin(), k.end());
      }
      else
      {
        const Key3 k = triangleKey(i);
        keys.insert(keys.end(), k.begin(), k.end());
      }
      const vtkIdType tuple = kind == 2 ? core->CellOffset + i : i;
      for (const Column& c : columns)
      {
        if (c.Kind != kind)
        {
          continue;
        }
        for (int j = 0; j < c.Components; ++j)
        {
          values.push_back(c.Array ? c.Array->GetComponent(tuple, j) : 0.0);
        }
      }
    }
    std::vector<vtkIdType> keyOffsets, valueOffsets;
    const std::vector<long long> allKeys = GatherAll(this->Controller, keys, keyOffsets);
    const std::vector<double> allValues = GatherAll(this->Controller, values, valueOffsets);
    // This rank's ghost copies, found by key.
    std::unordered_map<long long, vtkIdType> vertexOf;
    std::unordered_map<Key2, vtkIdType, KeyHash> edgeOf;
    std::unordered_map<Key3, vtkIdType, KeyHash> triangleOf;
    for (vtkIdType i = 0; i < count; ++i)
    {
      if (kind == 0 && !this->OwnsVertex(i))
      {
        vertexOf.emplace(this->GlobalId(i), i);
      }
      else if (kind == 1 && !this->OwnsEdge(i))
      {
        edgeOf.emplace(edgeKey(i), i);
      }
      else if (kind == 2 && !this->OwnsTriangle(i))
      {
        triangleOf.emplace(triangleKey(i), i);
      }
    }
    if (vertexOf.empty() && edgeOf.empty() && triangleOf.empty())
    {
      continue;
    }
    for (int r = 0; r < this->NumberOfRanks(); ++r)
    {
      if (r == this->Rank())
      {
        continue;
      }
      const vtkIdType sent = (keyOffsets[r + 1] - keyOffsets[r]) / keyWidth;
      for (vtkIdType s = 0; s < sent; ++s)
      {
        const long long* key = allKeys.data() + keyOffsets[r] + keyWidth * s;
        vtkIdType local = -1;
        if (kind == 0)
        {
          auto it = vertexOf.find(key[0]);
          local = it == vertexOf.end() ? -1 : it->second;
        }
        else if (kind == 1)
        {
          auto it = edgeOf.find(Key2{ key[0], key[1] });
          local = it == edgeOf.end() ? -1 : it->second;
        }
        else
        {
          auto it = triangleOf.find(Key3{ key[0], key[1], key[2] });
          local = it == triangleOf.end() ? -1 : it->second;
        }
        if (local < 0)
        {
          continue;
        }
        const double* value = allValues.data() + valueOffsets[r] + width * s;
        const vtkIdType tuple = kind == 2 ? core->CellOffset + local : local;
        for (const Column& c : columns)
        {
          if (c.Kind != kind)
          {
            continue;
          }
          for (int j = 0; j < c.Components; ++j)
          {
            if (c.Array)
            {
              c.Array->SetComponent(tuple, j, value[j]);
            }
          }
          value += c.Components;
        }
      }
    }
  }
}

void vtkDECGlobalValues::Add(const std::string& name, double local, Reduction reduction, bool integer)
{
  this->Scalars.push_back(Scalar{ name, local, reduction, integer });
}

void vtkDECGlobalValues::AddClasses(const std::string& name, std::vector<vtkIdType> label,
  vtkIdType count, std::function<void(const std::vector<vtkIdType>&)> apply)
{
  this->ClassSets.push_back(Classes{ name, std::move(label), count, std::move(apply) });
}

double vtkDECGlobalValues::Get(const std::string& name) const
{
  for (const Scalar& s : this->Resolved)
  {
    if (s.Name == name)
    {
      return s.Value;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void vtkDECGlobalValues::Set(const std::string& name, double value, bool integer)
{
  for (Scalar& s : this->Resolved)
  {
    if (s.Name == name)
    {
      s.Value = value;
      s.Integer = integer;
      return;
    }
  }
  this->Resolved.push_back(Scalar{ name, value, Reduction::Sum, integer });
}

void vtkDECGlobalValues::Resolve(const vtkDECPartition& partition, vtkPolyData* output)
{
  vtkMultiProcessController* controller = partition.GetController();
  // The leader's list of names: ranks that computed nothing learn it from there.
  std::string layout;
  for (const Scalar& s : this->Scalars)
  {
    layout += "S" + std::to_string(static_cast<int>(s.Op)) + (s.Integer ? "i" : "d") + s.Name + "\n";
  }
  for (const Classes& c : this->ClassSets)
  {
    layout += "C00" + c.Name + "\n";
  }
  if (controller)
  {
    const int leader = partition.FirstRankWith(!layout.empty());
    if (leader < 0)
    {
      return;
    }
    BroadcastString(controller, leader, layout);
  }
  std::istringstream lines(layout);
  std::string line;
  this->Resolved.clear();
  while (std::getline(lines, line))
  {
    const std::string name = line.substr(3);
    if (line[0] == 'S')
    {
      const auto op = static_cast<Reduction>(line[1] - '0');
      double value = op == Reduction::Sum ? 0.0
        : (op == Reduction::Max ? -std::numeric_limits<double>::infinity()
                                : std::numeric_limits<double>::infinity());
      for (const Scalar& s : this->Scalars)
      {
        if (s.Name == name)
        {
          value = s.Value;
        }
      }
      value = op == Reduction::Sum ? partition.Sum(value)
                                   : (op == Reduction::Max ? partition.Max(value) : partition.Min(value));
      this->Resolved.push_back(Scalar{ name, value, op, line[2] == 'i' });
    }
    else
    {
      const Classes* mine = nullptr;
      for (const Classes& c : this->ClassSets)
      {
        mine = c.Name == name ? &c : mine;
      }
      std::vector<vtkIdType> global;
      const long long count = partition.MergeClasses(mine ? mine->Label : std::vector<vtkIdType>(),
        mine ? mine->Count : 0, mine && mine->Apply ? &global : nullptr);
      if (mine && mine->Apply)
      {
        mine->Apply(global);
      }
      this->Resolved.push_back(Scalar{ name, static_cast<double>(count), Reduction::Sum, true });
    }
  }
  for (auto& next : this->Next)
  {
    next(*this);
  }
  if (!output)
  {
    return;
  }
  for (const Scalar& s : this->Resolved)
  {
    vtkSmartPointer<vtkDataArray> array;
    if (s.Integer)
    {
      auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
      ids->InsertNextValue(static_cast<vtkIdType>(s.Value));
      array = ids;
    }
    else
    {
      auto doubles = vtkSmartPointer<vtkDoubleArray>::New();
      doubles->InsertNextValue(s.Value);
      array = doubles;
    }
    array->SetName(s.Name.c_str());
    output->GetFieldData()->RemoveArray(s.Name.c_str());
    output->GetFieldData()->AddArray(array);
  }
}

void vtkDECPartition::AddEulerCharacteristic(vtkDECGlobalValues& globals, const std::string& name) const
{
  const vtkDECComplexPrivate& core = *this->Core;
  if (!this->Controller)
  {
    const double chi = static_cast<double>(
      core.NumberOfReferencedVertices - core.NumberOfEdges() + core.NumberOfTriangles());
    globals.Add(name, chi, vtkDECGlobalValues::Reduction::Sum, true);
    return;
  }
  long long chi = 0;
  for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
  {
    chi += core.VertexIsReferenced[v] && this->OwnsVertex(v) ? 1 : 0;
  }
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    chi -= this->OwnsEdge(e) ? 1 : 0;
  }
  for (vtkIdType t = 0; t < core.NumberOfTriangles(); ++t)
  {
    chi += this->OwnsTriangle(t) ? 1 : 0;
  }
  globals.Add(name, static_cast<double>(chi), vtkDECGlobalValues::Reduction::Sum, true);
}

void vtkDECPartition::AddBoundaryLoops(vtkDECGlobalValues& globals, const std::string& name) const
{
  vtkDECComplexPrivate& core = *this->Core;
  if (!this->Controller)
  {
    // Serial: the complex's own count, cached (the same union of boundary edges).
    globals.Add(name, static_cast<double>(core.NumberOfBoundaryLoops()),
      vtkDECGlobalValues::Reduction::Sum, true);
    return;
  }
  const vtkIdType nv = core.NumberOfVertices;
  vtkDECParitySets sets(nv);
  std::vector<unsigned char> onBoundary(nv, 0);
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    // Only an owned edge is sure to see all its triangles.
    if (this->OwnsEdge(e) && core.EdgeDegree(e) == 1)
    {
      onBoundary[core.Edges[e][0]] = onBoundary[core.Edges[e][1]] = 1;
      sets.Union(core.Edges[e][0], core.Edges[e][1], 0);
    }
  }
  std::vector<vtkIdType> label(nv, -1), rootLabel(nv, -1);
  vtkIdType count = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (onBoundary[v])
    {
      vtkIdType& root = rootLabel[sets.Find(v)];
      root = root < 0 ? count++ : root;
      label[v] = root;
    }
  }
  globals.AddClasses(name, std::move(label), count);
}

void vtkDECPartition::AddComponents(vtkDECGlobalValues& globals, const std::string& name,
  std::function<void(const std::vector<vtkIdType>&)> apply) const
{
  vtkDECComplexPrivate& core = *this->Core;
  const std::vector<vtkIdType>& component = core.VertexComponents();
  std::vector<vtkIdType> label(component.begin(), component.end());
  std::function<void(const std::vector<vtkIdType>&)> perVertex;
  if (apply)
  {
    perVertex = [label, apply](const std::vector<vtkIdType>& global) {
      std::vector<vtkIdType> vertexGlobal(label.size(), -1);
      for (std::size_t v = 0; v < label.size(); ++v)
      {
        vertexGlobal[v] = label[v] >= 0 ? global[label[v]] : -1;
      }
      apply(vertexGlobal);
    };
  }
  globals.AddClasses(name, std::move(label), core.NumberOfComponents(), perVertex);
}

void vtkDECPartition::MarkEdgeCells(vtkPolyData* output,
  const std::function<vtkIdType(vtkIdType)>& edgeOfCell, vtkPolyData* piece) const
{
  if (!this->Controller || !this->Core || !output)
  {
    return;
  }
  const vtkDECComplexPrivate& core = *this->Core;
  const vtkIdType nv = core.NumberOfVertices, nf = core.NumberOfTriangles();
  vtkNew<vtkUnsignedCharArray> cells;
  cells->SetName(vtkDataSetAttributes::GhostArrayName());
  cells->SetNumberOfTuples(output->GetNumberOfCells());
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    const vtkIdType e = edgeOfCell(c);
    cells->SetValue(c, e >= 0 && !this->OwnsEdge(e) ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  output->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  output->GetCellData()->AddArray(cells);
  vtkNew<vtkUnsignedCharArray> points;
  points->SetName(vtkDataSetAttributes::GhostArrayName());
  points->SetNumberOfTuples(output->GetNumberOfPoints());
  auto* given = piece ? GhostArray(piece->GetPointData()) : nullptr;
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    bool ghost = false;
    if (p < nv)
    {
      ghost = given && (given->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT);
    }
    else if (p < nv + nf)
    {
      ghost = !this->OwnsTriangle(p - nv);
    }
    else if (p - nv - nf < core.NumberOfEdges())
    {
      ghost = !this->OwnsEdge(p - nv - nf);
    }
    points->SetValue(p, ghost ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  }
  output->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  output->GetPointData()->AddArray(points);
}

double vtkDECPartition::MeanEdgeLength()
{
  if (!this->HasStatistics && !this->Controller)
  {
    this->ReduceMeshStatistics();
  }
  return this->MeanLength;
}

double vtkDECPartition::SurfaceArea()
{
  if (!this->HasStatistics && !this->Controller)
  {
    this->ReduceMeshStatistics();
  }
  return this->Area;
}

void vtkDECPartition::ReduceMeshStatistics()
{
  this->HasStatistics = true;
  double local[3] = { 0.0, 0.0, 0.0 }; // length sum, edges, area
  if (this->Core && this->Core->NumberOfTriangles() > 0)
  {
    const std::vector<double>& lengths = this->Core->EdgeLengths();
    for (std::size_t e = 0; e < lengths.size(); ++e)
    {
      if (this->OwnsEdge(static_cast<vtkIdType>(e)))
      {
        local[0] += lengths[e];
        local[1] += 1.0;
      }
    }
    const std::vector<double>& areas = this->Core->TriangleAreas();
    for (std::size_t t = 0; t < areas.size(); ++t)
    {
      local[2] += this->OwnsTriangle(static_cast<vtkIdType>(t)) ? areas[t] : 0.0;
    }
  }
  double global[3] = { local[0], local[1], local[2] };
  if (this->Controller)
  {
    this->Controller->AllReduce(local, global, 3, vtkCommunicator::SUM_OP);
  }
  this->MeanLength = global[1] > 0.0 ? global[0] / global[1] : 0.0;
  this->Area = global[2];
}

void vtkDECPartition::ShareFieldValues(vtkPolyData* output, bool computed) const
{
  if (!this->Controller)
  {
    return;
  }
  const int leader = this->FirstRankWith(computed);
  if (leader < 0)
  {
    return;
  }
  // Raw values, not a marshalled data object (that path writes them as text, to 6 digits).
  std::string layout; // per array: "type components name\n", strings after a tab
  std::vector<double> values;
  if (this->Rank() == leader && output)
  {
    vtkFieldData* fd = output->GetFieldData();
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = fd->GetAbstractArray(i);
      if (!array || !array->GetName() || array->GetNumberOfTuples() != 1)
      {
        continue;
      }
      if (auto* data = vtkDataArray::SafeDownCast(array))
      {
        layout += std::to_string(data->GetDataType()) + " " +
          std::to_string(data->GetNumberOfComponents()) + " " + data->GetName() + "\n";
        for (int c = 0; c < data->GetNumberOfComponents(); ++c)
        {
          values.push_back(data->GetComponent(0, c));
        }
      }
      else if (auto* strings = vtkStringArray::SafeDownCast(array))
      {
        std::string value = strings->GetValue(0);
        std::replace(value.begin(), value.end(), '\n', ' ');
        layout += std::to_string(VTK_STRING) + " 1 " + std::string(strings->GetName()) + "\t" +
          value + "\n";
      }
    }
  }
  long long sizes[2] = { static_cast<long long>(layout.size()),
    static_cast<long long>(values.size()) };
  this->Controller->Broadcast(sizes, 2, leader);
  layout.resize(sizes[0]);
  values.resize(sizes[1]);
  if (sizes[0] > 0)
  {
    this->Controller->Broadcast(&layout[0], sizes[0], leader);
  }
  if (sizes[1] > 0)
  {
    this->Controller->Broadcast(values.data(), sizes[1], leader);
  }
  if (computed || !output)
  {
    return;
  }
  std::istringstream lines(layout);
  std::string line;
  std::size_t next = 0;
  while (std::getline(lines, line))
  {
    std::istringstream head(line);
    int type = 0, components = 0;
    head >> type >> components;
    head.get();
    std::string rest;
    std::getline(head, rest);
    if (type == VTK_STRING)
    {
      const auto tab = rest.find('\t');
      vtkNew<vtkStringArray> array;
      array->SetName(rest.substr(0, tab).c_str());
      array->InsertNextValue(tab == std::string::npos ? "" : rest.substr(tab + 1));
      output->GetFieldData()->AddArray(array);
      continue;
    }
    auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    array->SetName(rest.c_str());
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(1);
    for (int c = 0; c < components; ++c)
    {
      array->SetComponent(0, c, values[next++]);
    }
    output->GetFieldData()->AddArray(array);
  }
}

vtkSmartPointer<vtkPolyData> vtkDECPartition::GatherMesh(vtkPolyData* piece, int& leader) const
{
  vtkDECComplexPrivate* core = this->Core;
  const bool have = core && piece && core->NumberOfTriangles() > 0;
  leader = this->FirstRankWith(have);
  if (leader < 0 || !this->Controller)
  {
    return nullptr;
  }
  std::vector<vtkDataArray*> kinds[3];
  if (have)
  {
    kinds[0] = ValueArrays(piece->GetPointData(), core->NumberOfVertices);
    kinds[1] = ValueArrays(piece->GetFieldData(), core->NumberOfEdges());
    kinds[2] = ValueArrays(piece->GetCellData(), piece->GetNumberOfCells());
  }
  std::string layout = Layout(kinds);
  BroadcastString(this->Controller, leader, layout);
  const std::vector<LayoutColumn> columns = ParseLayout(layout);
  // This rank's owned elements: keys (global ids) and values, column by column.
  std::vector<long long> keys[3];
  std::vector<double> values[3];
  const vtkIdType counts[3] = { have ? core->NumberOfVertices : 0, have ? core->NumberOfEdges() : 0,
    have ? core->NumberOfTriangles() : 0 };
  for (int kind = 0; kind < 3; ++kind)
  {
    for (vtkIdType i = 0; i < counts[kind]; ++i)
    {
      const bool owned = kind == 0 ? this->OwnsVertex(i)
                                   : (kind == 1 ? this->OwnsEdge(i) : this->OwnsTriangle(i));
      if (!owned || (kind == 0 && !core->VertexIsReferenced[i]))
      {
        continue;
      }
      if (kind == 0)
      {
        keys[0].push_back(this->GlobalId(i));
        const double* p = core->Point(i);
        values[0].insert(values[0].end(), { p[0], p[1], p[2] });
      }
      else if (kind == 1)
      {
        keys[1].push_back(this->GlobalId(core->Edges[i][0]));
        keys[1].push_back(this->GlobalId(core->Edges[i][1]));
      }
      else
      {
        for (vtkIdType v : core->Triangles[i])
        {
          keys[2].push_back(this->GlobalId(v)); // in the triangle's order: its orientation
        }
      }
      const vtkIdType tuple = kind == 2 ? core->CellOffset + i : i;
      for (const LayoutColumn& c : columns)
      {
        if (c.Kind != kind)
        {
          continue;
        }
        vtkDataArray* a = FindArray(kinds, c);
        for (int j = 0; j < c.Components; ++j)
        {
          values[kind].push_back(a ? a->GetComponent(tuple, j) : 0.0);
        }
      }
    }
  }
  std::vector<vtkIdType> keyOffsets[3], valueOffsets[3];
  std::vector<long long> allKeys[3];
  std::vector<double> allValues[3];
  for (int kind = 0; kind < 3; ++kind)
  {
    allKeys[kind] = GatherTo(this->Controller, leader, keys[kind], keyOffsets[kind]);
    allValues[kind] = GatherTo(this->Controller, leader, values[kind], valueOffsets[kind]);
  }
  if (this->Rank() != leader)
  {
    return nullptr;
  }
  int widths[3] = { 0, 0, 0 };
  for (const LayoutColumn& c : columns)
  {
    widths[c.Kind] += c.Components;
  }
  // Points in the order of their global ids.
  const vtkIdType nv = static_cast<vtkIdType>(allKeys[0].size());
  std::vector<std::pair<long long, vtkIdType>> order(nv);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    order[i] = { allKeys[0][i], i };
  }
  std::sort(order.begin(), order.end());
  std::unordered_map<long long, vtkIdType> indexOf;
  indexOf.reserve(nv);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  ids->SetNumberOfTuples(nv);
  std::vector<vtkSmartPointer<vtkDataArray>> arrays;
  for (const LayoutColumn& c : columns)
  {
    auto a = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(c.Type));
    a->SetName(c.Name.c_str());
    a->SetNumberOfComponents(c.Components);
    a->SetNumberOfTuples(c.Kind == 0 ? nv : 0);
    MarkColumn(a, c);
    arrays.push_back(a);
  }
  for (vtkIdType q = 0; q < nv; ++q)
  {
    const vtkIdType i = order[q].second;
    indexOf[order[q].first] = q;
    points->SetPoint(q, allValues[0].data() + (3 + widths[0]) * i);
    ids->SetValue(q, static_cast<vtkIdType>(order[q].first));
    const double* value = allValues[0].data() + (3 + widths[0]) * i + 3;
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      if (columns[c].Kind == 0)
      {
        for (int j = 0; j < columns[c].Components; ++j)
        {
          arrays[c]->SetComponent(q, j, *value++);
        }
      }
    }
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->SetGlobalIds(ids);
  const vtkIdType nf = static_cast<vtkIdType>(allKeys[2].size() / 3);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(nf, 3 * nf);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    vtkIdType tri[3];
    for (int k = 0; k < 3; ++k)
    {
      tri[k] = indexOf[allKeys[2][3 * t + k]];
    }
    polys->InsertNextCell(3, tri);
    const double* value = allValues[2].data() + widths[2] * t;
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      if (columns[c].Kind == 2)
      {
        arrays[c]->InsertNextTuple(value);
        value += columns[c].Components;
      }
    }
  }
  mesh->SetPolys(polys);
  // The 1-forms, in the order of the merged mesh's edges (i < j in global ids, as on the pieces).
  vtkSmartPointer<vtkDECComplex> complex;
  if (widths[1] > 0)
  {
    std::string error;
    complex = vtkDECComplex::Acquire(mesh, error);
    std::unordered_map<Key2, vtkIdType, KeyHash> sent;
    const vtkIdType ne = static_cast<vtkIdType>(allKeys[1].size() / 2);
    for (vtkIdType e = 0; e < ne; ++e)
    {
      sent.emplace(Key2{ allKeys[1][2 * e], allKeys[1][2 * e + 1] }, e);
    }
    const vtkIdType edges = complex ? complex->GetNumberOfEdges() : 0;
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      if (columns[c].Kind == 1)
      {
        arrays[c]->SetNumberOfTuples(edges);
        arrays[c]->Fill(0.0);
      }
    }
    for (vtkIdType e = 0; e < edges; ++e)
    {
      const auto& edge = complex->GetPrivate().Edges[e];
      auto it = sent.find(Key2{ ids->GetValue(edge[0]), ids->GetValue(edge[1]) });
      if (it == sent.end())
      {
        continue;
      }
      const double* value = allValues[1].data() + widths[1] * it->second;
      for (std::size_t c = 0; c < columns.size(); ++c)
      {
        if (columns[c].Kind == 1)
        {
          for (int j = 0; j < columns[c].Components; ++j)
          {
            arrays[c]->SetComponent(e, j, *value++);
          }
        }
      }
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
  {
    vtkFieldData* target = columns[c].Kind == 0
      ? static_cast<vtkFieldData*>(mesh->GetPointData())
      : (columns[c].Kind == 1 ? mesh->GetFieldData() : mesh->GetCellData());
    target->AddArray(arrays[c]);
  }
  return mesh;
}

void vtkDECPartition::ScatterResults(
  vtkPolyData* result, vtkPolyData* gathered, int leader, vtkPolyData* output) const
{
  if (!this->Controller || leader < 0)
  {
    return;
  }
  const bool isLeader = this->Rank() == leader && result && gathered;
  // What the leader computed: the arrays of its result its gathered input does not hold.
  std::vector<vtkDataArray*> kinds[3];
  std::vector<long long> pointIds, edgeKeys, triangleKeys;
  vtkSmartPointer<vtkDECComplex> complex;
  if (isLeader)
  {
    std::string error;
    complex = vtkDECComplex::Acquire(gathered, error);
    const vtkIdType nv = gathered->GetNumberOfPoints();
    const vtkIdType ne = complex ? complex->GetNumberOfEdges() : 0;
    kinds[0] = NewArrays(result->GetPointData(), gathered->GetPointData(), nv, true);
    kinds[1] = NewArrays(result->GetFieldData(), gathered->GetFieldData(), ne, true);
    kinds[2] =
      NewArrays(result->GetCellData(), gathered->GetCellData(), result->GetNumberOfCells(), true);
    vtkDataArray* ids = gathered->GetPointData()->GetGlobalIds();
    for (vtkIdType v = 0; v < nv; ++v)
    {
      pointIds.push_back(static_cast<long long>(ids->GetComponent(v, 0)));
    }
    if (complex)
    {
      for (const auto& edge : complex->GetPrivate().Edges)
      {
        edgeKeys.push_back(pointIds[edge[0]]);
        edgeKeys.push_back(pointIds[edge[1]]);
      }
      for (const auto& tri : complex->GetPrivate().Triangles)
      {
        Key3 key{ pointIds[tri[0]], pointIds[tri[1]], pointIds[tri[2]] };
        std::sort(key.begin(), key.end());
        triangleKeys.insert(triangleKeys.end(), key.begin(), key.end());
      }
    }
  }
  std::string layout = isLeader ? Layout(kinds) : std::string();
  BroadcastString(this->Controller, leader, layout);
  const std::vector<LayoutColumn> columns = ParseLayout(layout);
  BroadcastVector(this->Controller, leader, pointIds);
  BroadcastVector(this->Controller, leader, edgeKeys);
  BroadcastVector(this->Controller, leader, triangleKeys);
  std::vector<std::vector<double>> values(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c)
  {
    if (isLeader)
    {
      vtkDataArray* a = FindArray(kinds, columns[c]);
      const vtkIdType n = a->GetNumberOfTuples();
      const vtkIdType first = columns[c].Kind == 2 ? complex->GetPrivate().CellOffset : 0;
      for (vtkIdType i = first; i < n; ++i)
      {
        for (int j = 0; j < columns[c].Components; ++j)
        {
          values[c].push_back(a->GetComponent(i, j));
        }
      }
    }
    BroadcastVector(this->Controller, leader, values[c]);
  }
  if (isLeader && output)
  {
    // The one-value field arrays of the result (HeatTime, DECSolver, norms...) on every rank.
    vtkFieldData* fd = result->GetFieldData();
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = fd->GetAbstractArray(i);
      if (array && array->GetName() && array->GetNumberOfTuples() == 1)
      {
        output->GetFieldData()->RemoveArray(array->GetName());
        output->GetFieldData()->AddArray(array);
      }
    }
  }
  this->ShareFieldValues(output, this->Rank() == leader);
  vtkDECComplexPrivate* core = this->Core;
  if (!output || !core || output->GetNumberOfCells() == 0)
  {
    return;
  }
  // Where each merged element is on this piece.
  std::unordered_map<long long, vtkIdType> vertexOf;
  for (vtkIdType v = 0; v < core->NumberOfVertices; ++v)
  {
    vertexOf.emplace(this->GlobalId(v), v);
  }
  std::unordered_map<Key2, vtkIdType, KeyHash> edgeOf;
  for (vtkIdType e = 0; e < core->NumberOfEdges(); ++e)
  {
    edgeOf.emplace(Key2{ this->GlobalId(core->Edges[e][0]), this->GlobalId(core->Edges[e][1]) }, e);
  }
  std::unordered_map<Key3, vtkIdType, KeyHash> triangleOf;
  for (vtkIdType t = 0; t < core->NumberOfTriangles(); ++t)
  {
    const auto& tri = core->Triangles[t];
    Key3 key{ this->GlobalId(tri[0]), this->GlobalId(tri[1]), this->GlobalId(tri[2]) };
    std::sort(key.begin(), key.end());
    triangleOf.emplace(key, t);
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
  {
    const LayoutColumn& column = columns[c];
    auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(column.Type));
    array->SetName(column.Name.c_str());
    array->SetNumberOfComponents(column.Components);
    const vtkIdType tuples = column.Kind == 0
      ? core->NumberOfVertices
      : (column.Kind == 1 ? core->NumberOfEdges() : output->GetNumberOfCells());
    array->SetNumberOfTuples(tuples);
    array->Fill(0.0);
    const vtkIdType merged = static_cast<vtkIdType>(values[c].size()) / column.Components;
    for (vtkIdType m = 0; m < merged; ++m)
    {
      vtkIdType local = -1;
      if (column.Kind == 0)
      {
        auto it = vertexOf.find(pointIds[m]);
        local = it == vertexOf.end() ? -1 : it->second;
      }
      else if (column.Kind == 1)
      {
        auto it = edgeOf.find(Key2{ edgeKeys[2 * m], edgeKeys[2 * m + 1] });
        local = it == edgeOf.end() ? -1 : it->second;
      }
      else
      {
        auto it = triangleOf.find(
          Key3{ triangleKeys[3 * m], triangleKeys[3 * m + 1], triangleKeys[3 * m + 2] });
        local = it == triangleOf.end() ? -1 : core->CellOffset + it->second;
      }
      if (local >= 0)
      {
        array->SetTuple(local, values[c].data() + column.Components * m);
      }
    }
    vtkFieldData* target = column.Kind == 0
      ? static_cast<vtkFieldData*>(output->GetPointData())
      : (column.Kind == 1 ? output->GetFieldData() : output->GetCellData());
    MarkColumn(array, column); // the leader's form marks (degree, dual)
    target->RemoveArray(column.Name.c_str());
    target->AddArray(array);
  }
}

vtkSmartPointer<vtkPolyData> vtkDECPartition::GenerateGlobalIds(vtkPolyData* piece) const
{
  // Only a point on a piece's boundary (or used by no triangle) can coincide with a point of
  // another piece, or with another copy in the piece: those alone are matched by position,
  // with vtkGenerateGlobalIds; the others are numbered after them, rank by rank.
  vtkDECComplexPrivate raw;
  std::string ignored;
  const vtkIdType np = piece->GetNumberOfPoints();
  const bool built = np == 0 || raw.Build(piece, ignored);
  const bool everywhere = this->AllAgree(built);
  std::vector<vtkIdType> boundary, interior;
  for (vtkIdType p = 0; p < np; ++p)
  {
    const bool matched = !everywhere || !built || !raw.VertexIsReferenced[p] ||
      raw.VertexIsBoundary[p];
    (matched ? boundary : interior).push_back(p);
  }
  // vtkGenerateGlobalIds fails when the points it matches span no volume (the boundary of a
  // piece cut by a plane, a flat mesh): each rank adds two points of its own outside the
  // mesh's box, which match nothing and whose ids are then taken out of the numbering.
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  if (np > 0)
  {
    piece->GetBounds(bounds);
  }
  double low[3] = { bounds[0], bounds[2], bounds[4] }, high[3] = { bounds[1], bounds[3], bounds[5] };
  if (np == 0)
  {
    for (int i = 0; i < 3; ++i)
    {
      low[i] = std::numeric_limits<double>::infinity();
      high[i] = -std::numeric_limits<double>::infinity();
    }
  }
  double globalLow[3], globalHigh[3];
  this->Controller->AllReduce(low, globalLow, 3, vtkCommunicator::MIN_OP);
  this->Controller->AllReduce(high, globalHigh, 3, vtkCommunicator::MAX_OP);
  double size = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    size = std::max(size, std::isfinite(globalHigh[i] - globalLow[i]) ? globalHigh[i] - globalLow[i] : 0.0);
  }
  size = size > 0.0 ? size : 1.0;
  const vtkIdType nb = static_cast<vtkIdType>(boundary.size());
  vtkNew<vtkPolyData> candidates;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nb + 2);
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(nb + 2, nb + 2);
  for (vtkIdType i = 0; i < nb + 2; ++i)
  {
    if (i < nb)
    {
      points->SetPoint(i, piece->GetPoint(boundary[i]));
    }
    else
    {
      const double away = (i == nb ? -1.0 : 1.0) * size * (1.0 + this->Rank());
      double x[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = (i == nb ? (std::isfinite(globalLow[k]) ? globalLow[k] : 0.0)
                        : (std::isfinite(globalHigh[k]) ? globalHigh[k] : 0.0)) + away;
      }
      points->SetPoint(i, x);
    }
    verts->InsertNextCell(1, &i);
  }
  candidates->SetPoints(points);
  candidates->SetVerts(verts);
  vtkNew<vtkGenerateGlobalIds> generator;
  generator->SetController(this->Controller);
  generator->SetInputData(candidates);
  generator->Update();
  auto* matched = vtkPointSet::SafeDownCast(generator->GetOutputDataObject(0));
  vtkDataArray* matchedIds = matched && matched->GetNumberOfPoints() == nb + 2
    ? matched->GetPointData()->GetGlobalIds()
    : nullptr;
  auto* matchedGhosts = matchedIds ? GhostArray(matched->GetPointData()) : nullptr;
  long long localMax = -1;
  std::vector<long long> extra;
  for (vtkIdType i = 0; matchedIds && i < nb + 2; ++i)
  {
    const long long id = static_cast<long long>(matchedIds->GetComponent(i, 0));
    localMax = std::max(localMax, id);
    if (i >= nb)
    {
      extra.push_back(id);
    }
  }
  long long globalMax = localMax;
  this->Controller->AllReduce(&localMax, &globalMax, 1, vtkCommunicator::MAX_OP);
  std::vector<vtkIdType> extraOffsets;
  std::vector<long long> taken = GatherAll(this->Controller, extra, extraOffsets);
  std::sort(taken.begin(), taken.end());
  // An id without the added points' ids below it: real points are numbered 0, 1, 2...
  auto compact = [&taken](long long id) {
    return id - static_cast<long long>(std::lower_bound(taken.begin(), taken.end(), id) -
                                        taken.begin());
  };
  std::vector<vtkIdType> offsets;
  const std::vector<long long> counts =
    GatherAll(this->Controller, std::vector<long long>{ static_cast<long long>(interior.size()) },
      offsets);
  long long next = globalMax + 1;
  for (int r = 0; r < this->Rank(); ++r)
  {
    next += counts[r];
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  ids->SetNumberOfTuples(np);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(np);
  ghosts->Fill(0);
  for (std::size_t i = 0; i < boundary.size(); ++i)
  {
    ids->SetValue(boundary[i],
      matchedIds ? static_cast<vtkIdType>(compact(static_cast<long long>(matchedIds->GetComponent(i, 0)))) : -1);
    ghosts->SetValue(boundary[i], matchedGhosts ? matchedGhosts->GetValue(i) : 0);
  }
  for (vtkIdType p : interior)
  {
    ids->SetValue(p, static_cast<vtkIdType>(compact(next++)));
  }
  auto withIds = vtkSmartPointer<vtkPolyData>::New();
  withIds->ShallowCopy(piece);
  withIds->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  withIds->GetPointData()->AddArray(ghosts);
  withIds->GetPointData()->SetGlobalIds(ids);
  return withIds;
}

int vtkDECPartition::FirstCopy(vtkPolyData* piece) const
{
  // Each rank's counts and coordinate sums: two ranks with the same hold the same mesh.
  double signature[5] = { 0.0, 0.0, 0.0, 0.0, 0.0 };
  if (piece && piece->GetNumberOfCells() > 0)
  {
    signature[0] = static_cast<double>(piece->GetNumberOfPoints());
    signature[1] = static_cast<double>(piece->GetNumberOfCells());
    for (vtkIdType p = 0; p < piece->GetNumberOfPoints(); ++p)
    {
      const double* x = piece->GetPoint(p);
      signature[2] += x[0];
      signature[3] += x[1];
      signature[4] += x[2];
    }
  }
  const int n = this->NumberOfRanks();
  std::vector<double> all(5 * n);
  this->Controller->AllGather(signature, all.data(), 5);
  for (int r = 1; r < n; ++r)
  {
    for (int q = 0; q < r; ++q)
    {
      if (all[5 * r + 1] > 0 && std::equal(all.begin() + 5 * r, all.begin() + 5 * r + 5, all.begin() + 5 * q))
      {
        return r;
      }
    }
  }
  return -1;
}
