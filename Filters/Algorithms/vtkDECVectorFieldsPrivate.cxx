// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDECLaplaceSystem.h"

#include "vtkAlgorithm.h"
#include "vtkDECComplex.h"
#include "vtkDECOptions.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkSetGet.h"

namespace vtkDECVectorFields
{
namespace
{
Eigen::Map<const Eigen::Vector3d> P(const vtkDECComplexPrivate& core, vtkIdType v)
{
  return Eigen::Map<const Eigen::Vector3d>(core.Point(v));
}

/// (Point(b) - Point(a)) / LengthScale: the mesh at unit scale (exact).
Eigen::Vector3d UnitEdge(const vtkDECComplexPrivate& core, vtkIdType a, vtkIdType b)
{
  Eigen::Vector3d r;
  core.UnitDifference(core.Point(a), core.Point(b), r.data());
  return r;
}
}

Eigen::Vector3d TriangleNormal(const vtkDECComplexPrivate& core, vtkIdType t)
{
  const auto& tri = core.Triangles[t];
  return UnitEdge(core, tri[0], tri[1]).cross(UnitEdge(core, tri[0], tri[2]));
}

void BarycentricGradients(const vtkDECComplexPrivate& core, vtkIdType t, double grad[9])
{
  // At unit scale (n2 is a fourth power of the lengths), then divided by the scale.
  const auto& tri = core.Triangles[t];
  const Eigen::Vector3d n = TriangleNormal(core, t);
  const double n2 = n.squaredNorm();
  for (int k = 0; k < 3; ++k)
  {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    if (n2 > 0.0)
    {
      g = n.cross(UnitEdge(core, tri[(k + 1) % 3], tri[(k + 2) % 3])) / n2 *
        core.InverseLengthScale;
    }
    grad[3 * k] = g[0];
    grad[3 * k + 1] = g[1];
    grad[3 * k + 2] = g[2];
  }
}

Field TriangleUnitNormals(const vtkDECComplexPrivate& core)
{
  const vtkIdType nt = core.NumberOfTriangles();
  Field normals(nt, 3);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d n = TriangleNormal(core, t);
    const double length = n.norm();
    normals.row(t) = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  return normals;
}

Field VertexNormals(const vtkDECComplexPrivate& core)
{
  Field normals = Field::Zero(core.NumberOfVertices, 3);
  const vtkIdType nt = core.NumberOfTriangles();
  for (vtkIdType t = 0; t < nt; ++t)
  {
    // |n_t| = 2 area: the sum is area weighted.
    const Eigen::RowVector3d n = TriangleNormal(core, t).transpose();
    for (vtkIdType v : core.Triangles[t])
    {
      normals.row(v) += n;
    }
  }
  for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
  {
    const double length = normals.row(v).norm();
    if (length > 0.0)
    {
      normals.row(v) /= length;
    }
  }
  return normals;
}

Field SharpTriangles(const vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm)
{
  const vtkIdType nt = core.NumberOfTriangles();
  Field result(nt, 3);
  double g[9];
  for (vtkIdType t = 0; t < nt; ++t)
  {
    BarycentricGradients(core, t, g);
    const auto& tri = core.Triangles[t];
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      // Edge k joins corners k + 1 and k + 2; (ci, cj) its canonical i < j order.
      int ci = (k + 1) % 3, cj = (k + 2) % 3;
      if (tri[ci] > tri[cj])
      {
        std::swap(ci, cj);
      }
      const double w = oneForm[core.TriangleEdges[t][k]];
      for (int c = 0; c < 3; ++c)
      {
        x[c] += w * (g[3 * cj + c] - g[3 * ci + c]);
      }
    }
    result.row(t) = x.transpose() / 3.0;
  }
  return result;
}

Field GradientTriangles(const vtkDECComplexPrivate& core, const Eigen::VectorXd& u)
{
  const vtkIdType nt = core.NumberOfTriangles();
  Field result(nt, 3);
  double g[9];
  for (vtkIdType t = 0; t < nt; ++t)
  {
    BarycentricGradients(core, t, g);
    const auto& tri = core.Triangles[t];
    for (int c = 0; c < 3; ++c)
    {
      result(t, c) = u[tri[0]] * g[c] + u[tri[1]] * g[3 + c] + u[tri[2]] * g[6 + c];
    }
  }
  return result;
}

Field TrianglesToVertices(vtkDECComplexPrivate& core, const Field& cellVectors)
{
  const std::vector<double>& areas = core.TriangleAreas();
  Field sum = Field::Zero(core.NumberOfVertices, 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(core.NumberOfVertices);
  const vtkIdType nt = core.NumberOfTriangles();
  for (vtkIdType t = 0; t < nt; ++t)
  {
    for (vtkIdType v : core.Triangles[t])
    {
      sum.row(v) += areas[t] * cellVectors.row(t);
      weight[v] += areas[t];
    }
  }
  for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
  {
    if (weight[v] > 0.0)
    {
      sum.row(v) /= weight[v];
    }
  }
  return sum;
}

Eigen::VectorXd FlatFromVertices(const vtkDECComplexPrivate& core, const Field& pointVectors)
{
  const vtkIdType ne = core.NumberOfEdges();
  Eigen::VectorXd result(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType i = core.Edges[e][0], j = core.Edges[e][1];
    const Eigen::Vector3d edge = P(core, j) - P(core, i);
    result[e] = 0.5 * (pointVectors.row(i) + pointVectors.row(j)).dot(edge.transpose());
  }
  return result;
}

Eigen::VectorXd FlatFromTriangles(const vtkDECComplexPrivate& core, const Field& cellVectors)
{
  const vtkIdType ne = core.NumberOfEdges();
  Eigen::VectorXd result(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const vtkIdType i = core.Edges[e][0], j = core.Edges[e][1];
    const Eigen::RowVector3d edge = (P(core, j) - P(core, i)).transpose();
    double sum = 0.0;
    const vtkIdType begin = core.EdgeTriangleOffsets[e], end = core.EdgeTriangleOffsets[e + 1];
    for (vtkIdType h = begin; h < end; ++h)
    {
      sum += cellVectors.row(core.EdgeTriangles[h]).dot(edge);
    }
    result[e] = end > begin ? sum / static_cast<double>(end - begin) : 0.0;
  }
  return result;
}

Field Rotate(const Field& normals, const Field& vectors)
{
  Field result(vectors.rows(), 3);
  for (Eigen::Index r = 0; r < vectors.rows(); ++r)
  {
    Eigen::Vector3d n = normals.row(r).transpose();
    const double length = n.norm();
    if (length > 0.0)
    {
      n /= length;
    }
    result.row(r) = n.cross(Eigen::Vector3d(vectors.row(r).transpose())).transpose();
  }
  return result;
}

Eigen::VectorXd WeakDivergence(vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm, int starType)
{
  const Eigen::VectorXd star1 = core.Star1(starType);
  Eigen::VectorXd result = Eigen::VectorXd::Zero(core.NumberOfVertices);
  const vtkIdType ne = core.NumberOfEdges();
  for (vtkIdType e = 0; e < ne; ++e)
  {
    // -(d0^T y): row e of d0 is -1 at i, +1 at j.
    const double y = star1[e] * oneForm[e];
    result[core.Edges[e][0]] += y;
    result[core.Edges[e][1]] -= y;
  }
  return result;
}

vtkIdType DivideByMass(vtkDECComplexPrivate& core, int mass, Eigen::VectorXd& values, vtkIdType& first)
{
  const std::vector<double>& m =
    mass == vtkDECOptions::Mixed ? core.VertexMixedAreas() : core.VertexDualAreas(mass);
  const Eigen::Map<const Eigen::VectorXd> masses(m.data(), static_cast<Eigen::Index>(m.size()));
  return vtkDECLaplaceSystem::DivideByMass(core, masses, values, first);
}

bool RequireComponents(vtkAlgorithm* self, int have, int components, const char* operation)
{
  if (have != components)
  {
    vtkErrorWithObjectMacro(self, << operation << ": the input array must have " << components
                                  << (components == 1 ? " component" : " components") << ", not "
                                  << have);
    return false;
  }
  return true;
}

void StoreVectors(vtkPolyData* output, vtkDECComplex* complex, vtkDECFilterUtilities::Element where,
  const Field& values, const std::string& name)
{
  vtkDoubleArray* array = vtkDECFilterUtilities::StoreForm(output, complex, where, values, name, 0, false);
  array->GetInformation()->Remove(vtkDECComplex::FORM_DEGREE());
  array->GetInformation()->Remove(vtkDECComplex::FORM_IS_DUAL());
}

bool RequireFormKind(vtkAlgorithm* self, vtkDataArray* array, int degree, bool dual, const char* operation)
{
  if (!array || !array->HasInformation())
  {
    return true;
  }
  vtkInformation* info = array->GetInformation();
  const bool hasDegree = info->Has(vtkDECComplex::FORM_DEGREE()) != 0;
  const bool isDual = info->Has(vtkDECComplex::FORM_IS_DUAL()) && info->Get(vtkDECComplex::FORM_IS_DUAL());
  if ((hasDegree && info->Get(vtkDECComplex::FORM_DEGREE()) != degree) || isDual != dual)
  {
    vtkErrorWithObjectMacro(self, << operation << ": the input array '"
                                  << (array->GetName() ? array->GetName() : "")
                                  << "' is marked as a " << (isDual ? "dual " : "primal ")
                                  << (hasDegree ? info->Get(vtkDECComplex::FORM_DEGREE()) : degree)
                                  << "-form; a " << (dual ? "dual " : "primal ") << degree
                                  << "-form is needed");
    return false;
  }
  return true;
}

bool FlatOfSelected(vtkAlgorithm* self, vtkDECComplexPrivate& core,
  const vtkDECFilterUtilities::InputForm& form, bool rotate, const char* operation,
  Eigen::VectorXd& oneForm)
{
  using vtkDECFilterUtilities::Element;
  if (form.Where == Element::Edge)
  {
    vtkErrorWithObjectMacro(self, << operation
                                  << ": select point or cell vectors, not a field data array");
    return false;
  }
  if (!RequireComponents(self, form.Array->GetNumberOfComponents(), 3, operation))
  {
    return false;
  }
  Field x = form.Values;
  if (form.Where == Element::Vertex)
  {
    if (rotate)
    {
      x = Rotate(VertexNormals(core), x);
    }
    oneForm = FlatFromVertices(core, x);
  }
  else
  {
    if (rotate)
    {
      x = Rotate(TriangleUnitNormals(core), x);
    }
    oneForm = FlatFromTriangles(core, x);
  }
  return true;
}

void StoreVectorsAt(vtkPolyData* output, vtkDECComplex* complex, vtkDECComplexPrivate& core,
  const Field& cells, int location, const std::string& name)
{
  if (location != vtkDECOptions::Vertices)
  {
    StoreVectors(output, complex, vtkDECFilterUtilities::Element::Triangle, cells, name);
  }
  if (location != vtkDECOptions::Triangles)
  {
    StoreVectors(output, complex, vtkDECFilterUtilities::Element::Vertex,
      TrianglesToVertices(core, cells), name);
  }
}
}
