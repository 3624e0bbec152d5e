// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

namespace vtkDECVolumeUtilities
{
int Degree(Element where)
{
  switch (where)
  {
    case Element::Vertex:
      return 0;
    case Element::Edge:
      return 1;
    case Element::Triangle:
      return 2;
    default:
      return 3;
  }
}

const char* ElementName(Element where)
{
  switch (where)
  {
    case Element::Vertex:
      return "vertices (point data)";
    case Element::Edge:
      return "edges (field data, E tuples in DECEdges order)";
    case Element::Triangle:
      return "triangles (field data, F tuples in DECTriangles order)";
    default:
      return "tetrahedra (cell data)";
  }
}

vtkIdType Count(vtkDECComplex* complex, Element where)
{
  switch (where)
  {
    case Element::Vertex:
      return complex->GetNumberOfVertices();
    case Element::Edge:
      return complex->GetNumberOfEdges();
    case Element::Triangle:
      return complex->GetNumberOfTriangles();
    default:
      return complex->GetNumberOfTetrahedra();
  }
}

bool ReadForm(vtkDataArray* array, int association, vtkDECComplex* complex, Form& form,
  std::string& error)
{
  if (!array)
  {
    error = "no input array";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  const std::string name = array->GetName() ? array->GetName() : "(unnamed)";
  if (association == vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    form.Where = Element::Vertex;
  }
  else if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    form.Where = Element::Tetrahedron;
  }
  else
  {
    const vtkIdType ne = complex->GetNumberOfEdges(), nf = complex->GetNumberOfTriangles();
    vtkInformation* info = array->GetInformation();
    const bool keyed = info && info->Has(vtkDECComplex::FORM_DEGREE());
    if (n == ne && n == nf)
    {
      if (!keyed)
      {
        error = "field array '" + name + "' has " + std::to_string(n) +
          " tuples, as many as the grid has edges and triangles, and no form degree: "
          "mark it with vtkDECComplex::MarkForm (degree 1 or 2)";
        return false;
      }
      // The element a form lives on: its degree, or 3 - degree for a dual form.
      const bool dual = info->Has(vtkDECComplex::FORM_IS_DUAL()) &&
        info->Get(vtkDECComplex::FORM_IS_DUAL()) != 0;
      const int degree = info->Get(vtkDECComplex::FORM_DEGREE());
      form.Where = (dual ? 3 - degree : degree) == 2 ? Element::Triangle : Element::Edge;
    }
    else if (n == ne)
    {
      form.Where = Element::Edge;
    }
    else if (n == nf)
    {
      form.Where = Element::Triangle;
    }
    else
    {
      error = "field array '" + name + "' has " + std::to_string(n) +
        " tuples; a 1-form has one per edge (" + std::to_string(ne) +
        ", DECEdges order) and a 2-form one per triangle (" + std::to_string(nf) +
        ", DECTriangles order)";
      return false;
    }
  }
  const vtkIdType expected = Count(complex, form.Where);
  if (n != expected)
  {
    error = "array '" + name + "' has " + std::to_string(n) + " tuples but the grid has " +
      std::to_string(expected) + " " + ElementName(form.Where);
    return false;
  }
  const int nc = array->GetNumberOfComponents();
  form.Array = array;
  form.Values.resize(n, nc);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < nc; ++c)
    {
      const double value = array->GetComponent(i, c);
      if (!std::isfinite(value))
      {
        error = "array '" + name + "' has a non-finite value at tuple " + std::to_string(i) +
          ", component " + std::to_string(c);
        return false;
      }
      form.Values(i, c) = value;
    }
  }
  return true;
}

bool ReadSelectedForm(vtkInformation* arrayInfo, vtkUnstructuredGrid* input,
  vtkDECComplex* complex, Form& form, std::string& error)
{
  if (!arrayInfo || !arrayInfo->Has(vtkDataObject::FIELD_NAME()))
  {
    // Like VTK's filters: the active scalars of the point data when nothing is named.
    vtkDataArray* scalars = input->GetPointData()->GetScalars();
    if (!scalars)
    {
      error = "no input array selected (SetInputArrayToProcess) and no active point scalars";
      return false;
    }
    return ReadForm(scalars, vtkDataObject::FIELD_ASSOCIATION_POINTS, complex, form, error);
  }
  const char* name = arrayInfo->Get(vtkDataObject::FIELD_NAME());
  int association = arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkAbstractArray* found = nullptr;
  auto lookIn = [&](vtkFieldData* data, int where) {
    if (!found && data && data->GetAbstractArray(name))
    {
      found = data->GetAbstractArray(name);
      association = where;
    }
  };
  // The association asked for first, then the others (ParaView's menus list all three).
  if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    lookIn(input->GetCellData(), vtkDataObject::FIELD_ASSOCIATION_CELLS);
  }
  else if (association == vtkDataObject::FIELD_ASSOCIATION_NONE)
  {
    lookIn(input->GetFieldData(), vtkDataObject::FIELD_ASSOCIATION_NONE);
  }
  lookIn(input->GetPointData(), vtkDataObject::FIELD_ASSOCIATION_POINTS);
  lookIn(input->GetFieldData(), vtkDataObject::FIELD_ASSOCIATION_NONE);
  lookIn(input->GetCellData(), vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkDataArray* array = vtkDataArray::SafeDownCast(found);
  if (!array)
  {
    error = std::string("input array '") + (name ? name : "") +
      (found ? "' is not numeric" : "' not found in point, cell or field data");
    return false;
  }
  return ReadForm(array, association, complex, form, error);
}

vtkDoubleArray* StoreForm(vtkUnstructuredGrid* output, Element where, const Eigen::MatrixXd& values,
  const std::string& name, int degree, bool dual)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index i = 0; i < values.rows(); ++i)
  {
    for (Eigen::Index c = 0; c < values.cols(); ++c)
    {
      array->SetTypedComponent(i, static_cast<int>(c), values(i, c));
    }
  }
  vtkDECComplex::MarkForm(array, degree, dual);
  vtkDataSetAttributes* attributes = nullptr;
  if (where == Element::Vertex)
  {
    attributes = output->GetPointData();
  }
  else if (where == Element::Tetrahedron)
  {
    attributes = output->GetCellData();
  }
  if (attributes)
  {
    attributes->RemoveArray(name.c_str());
    attributes->AddArray(array);
    if (values.cols() == 3)
    {
      attributes->SetActiveVectors(name.c_str());
    }
    else
    {
      attributes->SetActiveScalars(name.c_str());
    }
  }
  else
  {
    output->GetFieldData()->RemoveArray(name.c_str());
    output->GetFieldData()->AddArray(array);
  }
  return array;
}

vtkDoubleArray* StoreVectors(vtkUnstructuredGrid* output, bool onCells, const Eigen::MatrixXd& vectors,
  const std::string& name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(vectors.rows());
  for (Eigen::Index i = 0; i < vectors.rows(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      array->SetTypedComponent(i, c, vectors(i, c));
    }
  }
  vtkDataSetAttributes* attributes = onCells
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  attributes->RemoveArray(name.c_str());
  attributes->AddArray(array);
  attributes->SetActiveVectors(name.c_str());
  return array;
}

void AddTables(vtkUnstructuredGrid* output, vtkDECComplex* complex)
{
  output->GetFieldData()->RemoveArray(vtkDECComplex::EdgesArrayName());
  output->GetFieldData()->AddArray(complex->NewEdgesArray());
  output->GetFieldData()->RemoveArray(vtkDECComplex::TrianglesArrayName());
  output->GetFieldData()->AddArray(complex->NewTrianglesArray());
}

void FormsOnElements(vtkUnstructuredGrid* source, vtkDECComplex* complex, int degree,
  vtkUnstructuredGrid* out)
{
  out->Initialize();
  auto& core = complex->GetPrivate();
  out->SetPoints(source->GetPoints());
  const vtkIdType n = degree == 1 ? core.NumberOfEdges() : core.NumberOfTriangles();
  const int width = degree == 1 ? 2 : 3;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(n + 1);
  connectivity->SetNumberOfTuples(width * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, width * i);
    for (int k = 0; k < width; ++k)
    {
      connectivity->SetValue(width * i + k,
        degree == 1 ? core.Edges[i][k] : core.Triangles[i][k]);
    }
  }
  offsets->SetValue(n, width * n);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  out->SetCells(degree == 1 ? VTK_LINE : VTK_TRIANGLE, cells);
  const vtkIdType other = degree == 1 ? core.NumberOfTriangles() : core.NumberOfEdges();
  vtkFieldData* fields = source->GetFieldData();
  for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = fields->GetArray(i);
    if (!array || array->GetNumberOfTuples() != n || !array->GetName())
    {
      continue;
    }
    const std::string name = array->GetName();
    if (name == vtkDECComplex::EdgesArrayName() || name == vtkDECComplex::TrianglesArrayName())
    {
      continue;
    }
    vtkInformation* info = array->GetInformation();
    if (n == other && info && info->Has(vtkDECComplex::FORM_DEGREE()))
    {
      // E = F: the degree key tells them apart (a dual form lives on 3 - degree).
      const bool dual = info->Has(vtkDECComplex::FORM_IS_DUAL()) &&
        info->Get(vtkDECComplex::FORM_IS_DUAL()) != 0;
      const int formDegree = info->Get(vtkDECComplex::FORM_DEGREE());
      if ((dual ? 3 - formDegree : formDegree) != degree)
      {
        continue;
      }
    }
    out->GetCellData()->AddArray(array);
  }
}

Eigen::MatrixXd WhitneySharpOnTetrahedra(vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm)
{
  const vtkIdType nt = core.NumberOfTetrahedra();
  Eigen::MatrixXd vectors(nt, 3);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    // Whitney form of edge ab: l_a grad l_b - l_b grad l_a; at the centroid (l = 1/4) the
    // field is sum over edges of w_ab (grad l_b - grad l_a) / 4.
    double g[4][3];
    core.TetrahedronUnitGradients(t, g);
    vtkDECComplexPrivate::Index edges[6];
    core.TetrahedronEdges(t, edges);
    const auto& tet = core.Tetrahedra[t];
    double v[3] = { 0.0, 0.0, 0.0 };
    for (int m = 0; m < 6; ++m)
    {
      const int a = vtkDECTetrahedronEdgePairs[m][0], b = vtkDECTetrahedronEdgePairs[m][1];
      // The stored value runs along (smaller id -> larger id).
      const double w = (tet[a] < tet[b] ? 1.0 : -1.0) * oneForm[edges[m]];
      for (int i = 0; i < 3; ++i)
      {
        v[i] += 0.25 * w * (g[b][i] - g[a][i]) * core.InverseLengthScale; // real gradients
      }
    }
    vectors.row(t) << v[0], v[1], v[2];
  }
  return vectors;
}

Eigen::MatrixXd AverageOnVertices(vtkDECComplexPrivate& core, const Eigen::MatrixXd& cellVectors)
{
  const auto& volumes = core.TetrahedronVolumes();
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(core.NumberOfVertices, cellVectors.cols());
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(core.NumberOfVertices);
  for (vtkIdType t = 0; t < core.NumberOfTetrahedra(); ++t)
  {
    const double w = std::abs(volumes[t]);
    for (auto v : core.Tetrahedra[t])
    {
      sum.row(v) += w * cellVectors.row(t);
      weight[v] += w;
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

Eigen::VectorXd FlatOfPointVectors(vtkDECComplexPrivate& core, const Eigen::MatrixXd& pointVectors)
{
  const vtkIdType ne = core.NumberOfEdges();
  Eigen::VectorXd form(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const auto i = core.Edges[e][0], j = core.Edges[e][1];
    double value = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      value += 0.5 * (pointVectors(i, c) + pointVectors(j, c)) * (core.Point(j)[c] - core.Point(i)[c]);
    }
    form[e] = value;
  }
  return form;
}
} // namespace vtkDECVolumeUtilities
