// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECTopology.h"
#include "vtkDECPropertyRange.h"

#include "vtkCellData.h"
#include "vtkDECBettiNumbers.h"
#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECParitySets.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkDECTopology);

vtkDECSetClampedPropertyMacro(vtkDECTopology, MaximumRankWork, vtkIdType, 0, VTK_ID_MAX);

namespace
{
namespace utils = vtkDECFilterUtilities;
using Core = vtkDECComplexPrivate;


/**
 * Cotangents (and cotan weights, which are dimensionless) within this of 0
 * count as 0: a right angle (|angle - 90 deg| < 6e-11 deg) or a cocircular pair
 * of triangles, which rounding would otherwise class at random (a rectangle
 * split along its diagonal, the faces of a box).
 */
constexpr double ZeroCotangent = 1e-12;

template <typename ArrayT>
ArrayT* NewArray(const char* name, vtkIdType tuples, int components = 1)
{
  ArrayT* array = ArrayT::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

/// Add `array` to `data` (replacing one of the same name) and drop the reference.
void Add(vtkFieldData* data, vtkAbstractArray* array)
{
  data->RemoveArray(array->GetName());
  data->AddArray(array);
  array->Delete();
}

template <typename ArrayT, typename ValueT>
void AddValue(vtkFieldData* data, const char* name, ValueT value)
{
  ArrayT* array = NewArray<ArrayT>(name, 1);
  array->SetValue(0, value);
  Add(data, array);
}

/// An angle in degrees to three significant digits ("0", "1.5e-05", "60", "180").
std::string FormatAngle(double degrees)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", degrees);
  return text;
}

std::string Plural(vtkIdType n, const char* singular, const char* plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}
/// What the summary and the field data report.
struct TopologyFacts
{
  vtkIdType Vertices = 0, Isolated = 0, Edges = 0, Triangles = 0, Components = 0;
  vtkIdType BoundaryLoops = 0, NonManifoldEdges = 0, NonManifoldVertices = 0;
  vtkIdType BowTies = 0, FirstBowTie = -1, Conflicts = 0, Chi = 0, Genus = -1;
  vtkIdType B0 = 0, B1 = 0, B2 = 0;
  vtkIdType Obtuse = 0, Degenerate = 0, FirstDegenerate = -1, NonDelaunay = 0,
            NonDelaunayInterior = 0;
  double MinAngle = 0.0, MaxAngle = 0.0, MeanValence = 0.0;
  bool Manifold = true, Orientable = true;
};

/// Cell data of the triangles: IsObtuse, IsWellCentered, Minimum/MaximumAngle, Area, ComponentId.
void AddTriangleArrays(Core& core, vtkPolyData* output, TopologyFacts& facts)
{
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType offset = core.CellOffset;
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const std::vector<double>& angles = core.CornerAngles();
  const std::vector<double>& cots = core.CornerCotangents();
  const std::vector<double>& areas = core.TriangleAreas();
  const std::vector<unsigned char>& degenerate = core.TriangleIsDegenerate();
  const vtkIdType ncells = output->GetNumberOfCells();
  auto* obtuseArray = NewArray<vtkUnsignedCharArray>("IsObtuse", ncells);
  auto* centeredArray = NewArray<vtkUnsignedCharArray>("IsWellCentered", ncells);
  auto* minArray = NewArray<vtkDoubleArray>("MinimumAngle", ncells);
  auto* maxArray = NewArray<vtkDoubleArray>("MaximumAngle", ncells);
  auto* areaArray = NewArray<vtkDoubleArray>("Area", ncells);
  auto* cellComponent = NewArray<vtkIntArray>("ComponentId", ncells);
  for (vtkIdType c = 0; c < offset; ++c)
  {
    obtuseArray->SetValue(c, 0);
    centeredArray->SetValue(c, 0);
    minArray->SetValue(c, 0.0);
    maxArray->SetValue(c, 0.0);
    areaArray->SetValue(c, 0.0);
    cellComponent->SetValue(c, -1);
  }
  vtkSMPTools::For(0, nf, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      const double* a = angles.data() + 3 * t;
      const double* c = cots.data() + 3 * t;
      const vtkIdType cell = offset + t;
      const double z = ZeroCotangent;
      obtuseArray->SetValue(cell, c[0] < -z || c[1] < -z || c[2] < -z ? 1 : 0);
      centeredArray->SetValue(cell, !degenerate[t] && c[0] > z && c[1] > z && c[2] > z ? 1 : 0);
      minArray->SetValue(cell, vtkMath::DegreesFromRadians(std::min({ a[0], a[1], a[2] })));
      maxArray->SetValue(cell, vtkMath::DegreesFromRadians(std::max({ a[0], a[1], a[2] })));
      areaArray->SetValue(cell, areas[t]);
      cellComponent->SetValue(cell, static_cast<int>(component[core.Triangles[t][0]]));
    }
  });
  vtkIdType& obtuse = facts.Obtuse;
  vtkIdType& degenerateCount = facts.Degenerate;
  vtkIdType& firstDegenerate = facts.FirstDegenerate;
  double& minAngle = facts.MinAngle;
  double& maxAngle = facts.MaxAngle;
  minAngle = std::numeric_limits<double>::infinity();
  maxAngle = -std::numeric_limits<double>::infinity();
  // The range is over every triangle, the zero-area ones included (their
  // angles are near 0, 0 and 180 degrees).
  for (vtkIdType t = 0; t < nf; ++t)
  {
    obtuse += obtuseArray->GetValue(offset + t);
    if (degenerate[t] && degenerateCount++ == 0)
    {
      firstDegenerate = t;
    }
    minAngle = std::min(minAngle, minArray->GetValue(offset + t));
    maxAngle = std::max(maxAngle, maxArray->GetValue(offset + t));
  }
  if (nf == 0)
  {
    minAngle = maxAngle = 0.0;
  }
  vtkDECComplex::MarkForm(areaArray, 2, false);
  vtkCellData* cd = output->GetCellData();
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(obtuseArray), static_cast<vtkAbstractArray*>(centeredArray),
      static_cast<vtkAbstractArray*>(minArray), static_cast<vtkAbstractArray*>(maxArray),
      static_cast<vtkAbstractArray*>(areaArray), static_cast<vtkAbstractArray*>(cellComponent) })
  {
    Add(cd, array);
  }
}

/// Field data per edge: CotanWeight(Sign), EdgeIsLocallyDelaunay, EdgeIsBoundary,
/// EdgeIsNonManifold, EdgeIsOrientationConflict.
void AddEdgeArrays(Core& core, vtkPolyData* output, TopologyFacts& facts)
{
  const vtkIdType ne = core.NumberOfEdges();
  const std::vector<double>& angles = core.CornerAngles();
  const std::vector<double>& cots = core.CornerCotangents();
  const std::vector<unsigned char>& degenerate = core.TriangleIsDegenerate();
  const auto& edgeConflict = core.EdgeHasOrientationConflict;
  auto* weightArray = NewArray<vtkDoubleArray>("CotanWeight", ne);
  auto* signArray = NewArray<vtkSignedCharArray>("CotanWeightSign", ne);
  auto* delaunayArray = NewArray<vtkUnsignedCharArray>("EdgeIsLocallyDelaunay", ne);
  auto* edgeBoundary = NewArray<vtkUnsignedCharArray>("EdgeIsBoundary", ne);
  auto* edgeNonManifold = NewArray<vtkUnsignedCharArray>("EdgeIsNonManifold", ne);
  auto* edgeConflictArray = NewArray<vtkUnsignedCharArray>("EdgeIsOrientationConflict", ne);
  vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType e = begin; e < end; ++e)
    {
      const vtkIdType h0 = core.EdgeTriangleOffsets[e];
      const vtkIdType degree = core.EdgeDegree(e);
      double sum = 0.0, angleSum = 0.0;
      bool touchesDegenerate = false;
      for (vtkIdType h = h0; h < h0 + degree; ++h)
      {
        const vtkIdType t = core.EdgeTriangles[h];
        const int k = core.EdgeSlot(t, e);
        sum += cots[3 * t + k];
        angleSum += angles[3 * t + k];
        touchesDegenerate = touchesDegenerate || degenerate[t];
      }
      double weight = 0.5 * sum;
      int sign = weight > ZeroCotangent ? 1 : (weight < -ZeroCotangent ? -1 : 0);
      bool delaunay = sign >= 0;
      if (touchesDegenerate)
      {
        weight = 0.0;
        sign = 0;
        delaunay = degree <= 2 && angleSum <= 0.5 * vtkMath::Pi() * static_cast<double>(degree);
      }
      weightArray->SetValue(e, weight);
      signArray->SetValue(e, static_cast<signed char>(sign));
      delaunayArray->SetValue(e, delaunay ? 1 : 0);
      edgeBoundary->SetValue(e, degree == 1 ? 1 : 0);
      edgeNonManifold->SetValue(e, degree > 2 ? 1 : 0);
      edgeConflictArray->SetValue(e, edgeConflict[e]);
    }
  });
  vtkIdType& nonDelaunay = facts.NonDelaunay;
  vtkIdType& nonDelaunayInterior = facts.NonDelaunayInterior;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (!delaunayArray->GetValue(e))
    {
      ++nonDelaunay;
      if (core.EdgeDegree(e) == 2)
      {
        ++nonDelaunayInterior;
      }
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(edgeBoundary),
         static_cast<vtkAbstractArray*>(edgeNonManifold),
         static_cast<vtkAbstractArray*>(edgeConflictArray),
         static_cast<vtkAbstractArray*>(weightArray), static_cast<vtkAbstractArray*>(signArray),
         static_cast<vtkAbstractArray*>(delaunayArray) })
  {
    Add(fd, array);
  }
}

/// Point data: Valence, IsRegular, IsBoundary, IsNonManifold, ComponentId.
void AddPointArrays(
  Core& core, vtkPolyData* output, const std::vector<unsigned char>& onNonManifoldEdge)
{
  const vtkIdType nv = core.NumberOfVertices;
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkDECComplexPrivate::Defects& defects = core.MeshDefects();
  std::vector<vtkIdType> valence(nv, 0);
  for (const auto& edge : core.Edges)
  {
    ++valence[edge[0]];
    ++valence[edge[1]];
  }
  auto* valenceArray = NewArray<vtkIntArray>("Valence", nv);
  auto* regularArray = NewArray<vtkUnsignedCharArray>("IsRegular", nv);
  auto* boundaryArray = NewArray<vtkUnsignedCharArray>("IsBoundary", nv);
  auto* nonManifoldArray = NewArray<vtkUnsignedCharArray>("IsNonManifold", nv);
  auto* pointComponent = NewArray<vtkIntArray>("ComponentId", nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const bool boundary = core.VertexIsBoundary[v] != 0;
    valenceArray->SetValue(v, static_cast<int>(valence[v]));
    regularArray->SetValue(
      v, core.VertexIsReferenced[v] && valence[v] == (boundary ? 4 : 6) ? 1 : 0);
    boundaryArray->SetValue(v, boundary ? 1 : 0);
    nonManifoldArray->SetValue(v, defects.VertexIsNonManifold[v] || onNonManifoldEdge[v] ? 1 : 0);
    pointComponent->SetValue(v, static_cast<int>(component[v]));
  }
  vtkPointData* pd = output->GetPointData();
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(valenceArray), static_cast<vtkAbstractArray*>(regularArray),
      static_cast<vtkAbstractArray*>(boundaryArray),
      static_cast<vtkAbstractArray*>(nonManifoldArray),
      static_cast<vtkAbstractArray*>(pointComponent) })
  {
    Add(pd, array);
  }

}

/// The one-value field arrays of the topology.
void AddFieldArrays(vtkFieldData* fd, const TopologyFacts& facts, vtkIdType boundaryEdges)
{
  AddValue<vtkIdTypeArray>(fd, "NumberOfVertices", facts.Vertices);
  AddValue<vtkIdTypeArray>(fd, "NumberOfIsolatedVertices", facts.Isolated);
  AddValue<vtkIdTypeArray>(fd, "NumberOfEdges", facts.Edges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfTriangles", facts.Triangles);
  AddValue<vtkIdTypeArray>(fd, "EulerCharacteristic", facts.Chi);
  AddValue<vtkIdTypeArray>(fd, "NumberOfComponents", facts.Components);
  AddValue<vtkIdTypeArray>(fd, "BoundaryLoops", facts.BoundaryLoops);
  AddValue<vtkIdTypeArray>(fd, "NumberOfBoundaryEdges", boundaryEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldEdges", facts.NonManifoldEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldVertices", facts.NonManifoldVertices);
  AddValue<vtkIdTypeArray>(fd, "Genus", facts.Genus);
  {
    auto* betti = NewArray<vtkIdTypeArray>("BettiNumbers", 1, 3);
    betti->SetComponentName(0, "b0");
    betti->SetComponentName(1, "b1");
    betti->SetComponentName(2, "b2");
    betti->SetTypedComponent(0, 0, facts.B0);
    betti->SetTypedComponent(0, 1, facts.B1);
    betti->SetTypedComponent(0, 2, facts.B2);
    Add(fd, betti);
  }
  AddValue<vtkIdTypeArray>(fd, "NumberOfOrientationConflicts", facts.Conflicts);
  AddValue<vtkIdTypeArray>(fd, "NumberOfDegenerateTriangles", facts.Degenerate);
  AddValue<vtkIdTypeArray>(fd, "NumberOfObtuseTriangles", facts.Obtuse);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayEdges", facts.NonDelaunay);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayInteriorEdges", facts.NonDelaunayInterior);
  AddValue<vtkIntArray>(fd, "IsManifold", facts.Manifold ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsOrientable", facts.Orientable ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsConsistentlyOriented", facts.Conflicts == 0 ? 1 : 0);
  AddValue<vtkDoubleArray>(fd, "MeanValence", facts.MeanValence);
  {
    auto* range = NewArray<vtkDoubleArray>("AngleRange", 1, 2);
    range->SetComponentName(0, "Minimum");
    range->SetComponentName(1, "Maximum");
    range->SetTypedComponent(0, 0, facts.MinAngle);
    range->SetTypedComponent(0, 1, facts.MaxAngle);
    Add(fd, range);
  }

}

/**
 * The table of output port 1: one row per one-tuple numeric field array (a row
 * per component for BettiNumbers and AngleRange), columns Quantity and Value,
 * so that the spreadsheet shows the topology at a glance.
 */
void SummaryTable(vtkFieldData* fd, vtkTable* table)
{
  if (!table)
  {
    return;
  }
  table->Initialize();
  vtkNew<vtkStringArray> quantity;
  quantity->SetName("Quantity");
  vtkNew<vtkDoubleArray> value;
  value->SetName("Value");
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = fd->GetArray(a);
    if (!array || !array->GetName() || array->GetNumberOfTuples() != 1)
    {
      continue;
    }
    const int ncomp = array->GetNumberOfComponents();
    for (int c = 0; c < ncomp; ++c)
    {
      std::string name = array->GetName();
      if (ncomp > 1)
      {
        const char* component = array->GetComponentName(c);
        name += std::string(" ") + (component ? component : std::to_string(c));
      }
      quantity->InsertNextValue(name);
      value->InsertNextValue(array->GetComponent(0, c));
    }
  }
  table->AddColumn(quantity);
  table->AddColumn(value);
}

/// The summary string (three or four lines).
std::string Summary(const TopologyFacts& facts)
{
  std::ostringstream text;
  text << std::fixed;
  text << "V " << facts.Vertices;
  if (facts.Isolated > 0)
  {
    text << " (+" << facts.Isolated << " isolated)";
  }
  text << ", E " << facts.Edges << ", F " << facts.Triangles << ", chi " << facts.Chi << ", "
       << Plural(facts.Components, "component", "components") << ", genus ";
  if (facts.Genus >= 0)
  {
    text << facts.Genus;
  }
  else
  {
    text << "n/a (" << (!facts.Manifold ? "non-manifold" : "non-orientable") << ")";
  }
  text << ", " << Plural(facts.BoundaryLoops, "boundary loop", "boundary loops") << "\n";
  if (facts.Manifold)
  {
    text << "manifold";
  }
  else
  {
    text << "non-manifold (" << Plural(facts.NonManifoldEdges, "edge", "edges")
         << " with more than 2 triangles, " << Plural(facts.BowTies, "vertex", "vertices")
         << " with more than one fan";
    if (facts.BowTies > 0)
    {
      text << ", first " << facts.FirstBowTie;
    }
    text << ")";
  }
  text << ", " << (facts.Orientable ? "orientable" : "non-orientable");
  if (facts.Conflicts == 0)
  {
    text << ", consistently oriented";
  }
  else
  {
    text << ", not consistently oriented (" << Plural(facts.Conflicts, "conflict", "conflicts") << ")";
  }
  text << "; Betti numbers " << facts.B0 << ", " << facts.B1 << ", " << facts.B2;
  text << "; mean valence " << std::setprecision(2) << facts.MeanValence << "\n";
  text << Plural(facts.Obtuse, "obtuse triangle", "obtuse triangles") << " (" << std::setprecision(1)
       << (facts.Triangles > 0 ? 100.0 * facts.Obtuse / facts.Triangles : 0.0) << "%), angles " << FormatAngle(facts.MinAngle)
       << " to " << FormatAngle(facts.MaxAngle) << " deg, " << facts.NonDelaunayInterior
       << " non-Delaunay interior edges (" << facts.NonDelaunay - facts.NonDelaunayInterior << " other)";
  if (facts.Degenerate > 0)
  {
    text << "\n" << Plural(facts.Degenerate, "zero-area triangle", "zero-area triangles")
         << " (first: " << facts.FirstDegenerate << "), angles near 0, 0 and 180 deg";
  }
  return text.str();
}
}

//------------------------------------------------------------------------------
int vtkDECTopology::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  TopologyFacts facts;
  facts.Vertices = core.NumberOfReferencedVertices;
  facts.Isolated = nv - facts.Vertices;
  facts.Edges = ne;
  facts.Triangles = core.NumberOfTriangles();
  facts.MeanValence = facts.Vertices > 0 ? 2.0 * static_cast<double>(ne) / facts.Vertices : 0.0;

  // Components, boundary loops, Euler characteristic, genus, Betti numbers.
  facts.Components = core.NumberOfComponents();
  const vtkDECBettiNumbers topology = vtkDECBettiNumbers::Compute(core, this->MaximumRankWork);
  facts.BoundaryLoops = topology.BoundaryLoops;
  facts.Chi = topology.EulerCharacteristic;
  facts.Genus = topology.Genus;
  facts.B0 = topology.B0;
  facts.B1 = topology.B1;
  facts.B2 = topology.B2;
  if (facts.B2 < 0)
  {
    vtkWarningMacro("the exact rank computation for the Betti numbers at the non-manifold edges "
                    "needs more than MaximumRankWork = "
      << this->MaximumRankWork << " operations; b1 and b2 are reported as -1");
  }
  this->UpdateProgress(0.25);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // Manifoldness and orientation, from the core's defect pass.
  const vtkDECComplexPrivate::Defects& defects = core.MeshDefects();
  std::vector<unsigned char> onNonManifoldEdge(nv, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (core.EdgeDegree(e) > 2)
    {
      onNonManifoldEdge[core.Edges[e][0]] = onNonManifoldEdge[core.Edges[e][1]] = 1;
    }
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    facts.NonManifoldVertices += defects.VertexIsNonManifold[v] || onNonManifoldEdge[v] ? 1 : 0;
  }
  facts.BowTies = defects.NonManifoldVertices;
  facts.FirstBowTie = defects.FirstNonManifoldVertex;
  facts.NonManifoldEdges = core.NumberOfNonManifoldEdges;
  facts.Manifold = facts.NonManifoldEdges == 0 && facts.BowTies == 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    // Counted per extra same-direction crossing, as SOURCES.md counts directed duplicates.
    if (core.EdgeHasOrientationConflict[e])
    {
      int forward = 0, backward = 0;
      for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
      {
        (core.EdgeSign(core.EdgeTriangles[h], e) > 0 ? forward : backward)++;
      }
      facts.Conflicts += (forward > 1 ? 1 : 0) + (backward > 1 ? 1 : 0);
    }
  }
  const auto& orientable = defects.ComponentIsOrientable;
  facts.Orientable = std::find(orientable.begin(), orientable.end(), 0) == orientable.end();
  this->UpdateProgress(0.5);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  AddTriangleArrays(core, output, facts);
  this->UpdateProgress(0.7);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  AddEdgeArrays(core, output, facts);
  if (facts.Degenerate > 0)
  {
    vtkWarningMacro(<< facts.Degenerate << " triangles have zero area (first: triangle "
                    << facts.FirstDegenerate << ", cell " << core.CellOffset + facts.FirstDegenerate
                    << "): they have no cotangents, so CotanWeight and CotanWeightSign are 0 on "
                       "their edges; their angles are 0 or 180 degrees");
  }
  this->UpdateProgress(0.85);
  AddPointArrays(core, output, onNonManifoldEdge);
  vtkFieldData* fd = output->GetFieldData();
  AddFieldArrays(fd, facts, core.NumberOfBoundaryEdges);
  auto* summary = NewArray<vtkStringArray>("Summary", 1);
  summary->SetValue(0, Summary(facts));
  Add(fd, summary);
  SummaryTable(fd, vtkTable::GetData(execution.OutputVector, 1));
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}


//------------------------------------------------------------------------------
vtkDECTopology::vtkDECTopology()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkDECTopology::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
void vtkDECTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumRankWork: " << this->MaximumRankWork << "\n";
}
