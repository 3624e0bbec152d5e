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
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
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

/// Slot k of edge e in triangle t (TriangleEdges[t][k] == e).
inline int EdgeSlot(const Core& core, vtkIdType t, vtkIdType e)
{
  const auto& te = core.TriangleEdges[t];
  return te[0] == e ? 0 : (te[1] == e ? 1 : 2);
}

/// Sign of edge e in triangle t: +1 where the triangle runs it i -> j.
inline int EdgeSign(const Core& core, vtkIdType t, vtkIdType e)
{
  return core.TriangleEdgeSigns[t][EdgeSlot(core, t, e)];
}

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
}

//------------------------------------------------------------------------------
int vtkDECTopology::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  Core& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  const vtkIdType ne = core.NumberOfEdges();
  const vtkIdType nf = core.NumberOfTriangles();
  const vtkIdType nref = core.NumberOfReferencedVertices;
  const vtkIdType offset = core.CellOffset;

  // ---- components, boundary loops, Euler characteristic, genus, Betti numbers ----
  const std::vector<vtkIdType>& component = core.VertexComponents();
  const vtkIdType ncomp = core.NumberOfComponents();
  const vtkDECBettiNumbers topology = vtkDECBettiNumbers::Compute(core, this->MaximumRankWork);
  const vtkIdType boundaryLoops = topology.BoundaryLoops;
  this->UpdateProgress(0.1);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- valence and fans ------------------------------------------------------
  std::vector<vtkIdType> valence(nv, 0);
  for (const auto& edge : core.Edges)
  {
    ++valence[edge[0]];
    ++valence[edge[1]];
  }
  const vtkDECComplexPrivate::Defects& defects = core.MeshDefects();
  std::vector<unsigned char> onNonManifoldEdge(nv, 0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (core.EdgeDegree(e) > 2)
    {
      onNonManifoldEdge[core.Edges[e][0]] = onNonManifoldEdge[core.Edges[e][1]] = 1;
    }
  }
  const vtkIdType bowTies = defects.NonManifoldVertices;
  const vtkIdType firstBowTie = defects.FirstNonManifoldVertex;
  vtkIdType nonManifoldVertices = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (defects.VertexIsNonManifold[v] || onNonManifoldEdge[v])
    {
      ++nonManifoldVertices;
    }
  }
  this->UpdateProgress(0.25);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- orientation (from the core's defect pass) -------------------------------
  const std::vector<unsigned char>& compOrientable = defects.ComponentIsOrientable;
  const std::vector<unsigned char>& edgeConflict = defects.EdgeHasOrientationConflict;
  vtkIdType conflicts = 0;
  for (vtkIdType e = 0; e < ne; ++e)
  {
    // Counted per extra same-direction crossing, as SOURCES.md counts directed duplicates.
    if (edgeConflict[e])
    {
      int forward = 0, backward = 0;
      for (vtkIdType h = core.EdgeTriangleOffsets[e]; h < core.EdgeTriangleOffsets[e + 1]; ++h)
      {
        (EdgeSign(core, core.EdgeTriangles[h], e) > 0 ? forward : backward)++;
      }
      conflicts += (forward > 1 ? 1 : 0) + (backward > 1 ? 1 : 0);
    }
  }
  const bool orientable =
    std::find(compOrientable.begin(), compOrientable.end(), 0) == compOrientable.end();
  const vtkIdType nonManifoldEdges = core.NumberOfNonManifoldEdges;
  const bool manifold = nonManifoldEdges == 0 && bowTies == 0;
  const vtkIdType chi = topology.EulerCharacteristic;
  const vtkIdType genus = topology.Genus;
  this->UpdateProgress(0.35);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- Betti numbers --------------------------------------------------------------
  const vtkIdType b0 = topology.B0, b1 = topology.B1, b2 = topology.B2;
  if (b2 < 0)
  {
    vtkWarningMacro("the exact rank computation for the Betti numbers at the non-manifold edges "
                    "needs more than MaximumRankWork = "
      << this->MaximumRankWork << " operations; b1 and b2 are reported as -1");
  }
  this->UpdateProgress(0.5);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- triangle quality ---------------------------------------------------------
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
  vtkIdType obtuse = 0, degenerateCount = 0, firstDegenerate = -1;
  double minAngle = std::numeric_limits<double>::infinity();
  double maxAngle = -std::numeric_limits<double>::infinity();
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
  this->UpdateProgress(0.7);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // ---- edge quality ---------------------------------------------------------------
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
        const int k = EdgeSlot(core, t, e);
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
  vtkIdType nonDelaunay = 0, nonDelaunayInterior = 0;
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
  if (degenerateCount > 0)
  {
    vtkWarningMacro(<< degenerateCount << " triangles have zero area (first: triangle "
                    << firstDegenerate << ", cell " << offset + firstDegenerate
                    << "): they have no cotangents, so CotanWeight and CotanWeightSign are 0 on "
                       "their edges; their angles are 0 or 180 degrees");
  }
  this->UpdateProgress(0.85);

  // ---- point data -----------------------------------------------------------------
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

  // ---- field data ------------------------------------------------------------------
  const double meanValence = nref > 0 ? 2.0 * static_cast<double>(ne) / nref : 0.0;
  AddValue<vtkIdTypeArray>(fd, "NumberOfVertices", nref);
  AddValue<vtkIdTypeArray>(fd, "NumberOfIsolatedVertices", nv - nref);
  AddValue<vtkIdTypeArray>(fd, "NumberOfEdges", ne);
  AddValue<vtkIdTypeArray>(fd, "NumberOfTriangles", nf);
  AddValue<vtkIdTypeArray>(fd, "EulerCharacteristic", chi);
  AddValue<vtkIdTypeArray>(fd, "NumberOfComponents", ncomp);
  AddValue<vtkIdTypeArray>(fd, "BoundaryLoops", boundaryLoops);
  AddValue<vtkIdTypeArray>(fd, "NumberOfBoundaryEdges", core.NumberOfBoundaryEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldEdges", nonManifoldEdges);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonManifoldVertices", nonManifoldVertices);
  AddValue<vtkIdTypeArray>(fd, "Genus", genus);
  {
    auto* betti = NewArray<vtkIdTypeArray>("BettiNumbers", 1, 3);
    betti->SetComponentName(0, "b0");
    betti->SetComponentName(1, "b1");
    betti->SetComponentName(2, "b2");
    betti->SetTypedComponent(0, 0, b0);
    betti->SetTypedComponent(0, 1, b1);
    betti->SetTypedComponent(0, 2, b2);
    Add(fd, betti);
  }
  AddValue<vtkIdTypeArray>(fd, "NumberOfOrientationConflicts", conflicts);
  AddValue<vtkIdTypeArray>(fd, "NumberOfDegenerateTriangles", degenerateCount);
  AddValue<vtkIdTypeArray>(fd, "NumberOfObtuseTriangles", obtuse);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayEdges", nonDelaunay);
  AddValue<vtkIdTypeArray>(fd, "NumberOfNonDelaunayInteriorEdges", nonDelaunayInterior);
  AddValue<vtkIntArray>(fd, "IsManifold", manifold ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsOrientable", orientable ? 1 : 0);
  AddValue<vtkIntArray>(fd, "IsConsistentlyOriented", conflicts == 0 ? 1 : 0);
  AddValue<vtkDoubleArray>(fd, "MeanValence", meanValence);
  {
    auto* range = NewArray<vtkDoubleArray>("AngleRange", 1, 2);
    range->SetComponentName(0, "Minimum");
    range->SetComponentName(1, "Maximum");
    range->SetTypedComponent(0, 0, minAngle);
    range->SetTypedComponent(0, 1, maxAngle);
    Add(fd, range);
  }

  // ---- summary -----------------------------------------------------------------------
  std::ostringstream text;
  text << std::fixed;
  text << "V " << nref;
  if (nv > nref)
  {
    text << " (+" << nv - nref << " isolated)";
  }
  text << ", E " << ne << ", F " << nf << ", chi " << chi << ", "
       << Plural(ncomp, "component", "components") << ", genus ";
  if (genus >= 0)
  {
    text << genus;
  }
  else
  {
    text << "n/a (" << (!manifold ? "non-manifold" : "non-orientable") << ")";
  }
  text << ", " << Plural(boundaryLoops, "boundary loop", "boundary loops") << "\n";
  if (manifold)
  {
    text << "manifold";
  }
  else
  {
    text << "non-manifold (" << Plural(nonManifoldEdges, "edge", "edges")
         << " with more than 2 triangles, " << Plural(bowTies, "vertex", "vertices")
         << " with more than one fan";
    if (bowTies > 0)
    {
      text << ", first " << firstBowTie;
    }
    text << ")";
  }
  text << ", " << (orientable ? "orientable" : "non-orientable");
  if (conflicts == 0)
  {
    text << ", consistently oriented";
  }
  else
  {
    text << ", not consistently oriented (" << Plural(conflicts, "conflict", "conflicts") << ")";
  }
  text << "; Betti numbers " << b0 << ", " << b1 << ", " << b2;
  text << "; mean valence " << std::setprecision(2) << meanValence << "\n";
  text << Plural(obtuse, "obtuse triangle", "obtuse triangles") << " (" << std::setprecision(1)
       << (nf > 0 ? 100.0 * obtuse / nf : 0.0) << "%), angles " << FormatAngle(minAngle)
       << " to " << FormatAngle(maxAngle) << " deg, " << nonDelaunayInterior
       << " non-Delaunay interior edges (" << nonDelaunay - nonDelaunayInterior << " other)";
  if (degenerateCount > 0)
  {
    text << "\n" << Plural(degenerateCount, "zero-area triangle", "zero-area triangles")
         << " (first: " << firstDegenerate << "), angles near 0, 0 and 180 deg";
  }
  auto* summary = NewArray<vtkStringArray>("Summary", 1);
  summary->SetValue(0, text.str());
  Add(fd, summary);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDECTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumRankWork: " << this->MaximumRankWork << "\n";
}
