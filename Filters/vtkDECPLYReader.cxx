// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPLYReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPLY.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECPLYReader);

namespace
{
/// One `tristrips` instance as the PLY library fills it.
struct PlyStrip
{
  int NumberOfIndices;
  int* Indices;
};

/// Read every `tristrips` element; false with `error` on a bad index.
bool ReadStrips(PlyFile* ply, int numberOfElements, char** elementNames, vtkIdType numberOfPoints,
  std::vector<vtkIdType>& triangles, std::string& error)
{
  PlyProperty indices = { "vertex_indices", PLY_INT, PLY_INT,
    static_cast<int>(offsetof(PlyStrip, Indices)), 1, PLY_UCHAR, PLY_INT,
    static_cast<int>(offsetof(PlyStrip, NumberOfIndices)) };
  // The PLY library reads elements in file order: read (and drop) the others.
  // Their list properties must be requested too: for an unrequested list the
  // library's ASCII reader looks up the size of an internal type never set.
  for (int i = 0; i < numberOfElements; ++i)
  {
    int count = 0, properties = 0;
    PlyElement* element =
      vtkPLY::ply_get_element_description(ply, elementNames[i], &count, &properties);
    if (!element)
    {
      continue;
    }
    const bool isStrip = vtkPLY::equal_strings(elementNames[i], "tristrips");
    // Makes the element current (ply_get_element_description does not).
    vtkPLY::ply_get_element_setup(ply, elementNames[i], 0, nullptr);
    std::vector<int> listSlots; // property p's list lands in scratch slot p
    std::vector<PlyStrip> scratch(static_cast<std::size_t>(std::max(properties, 1)));
    if (isStrip)
    {
      vtkPLY::ply_get_property(ply, elementNames[i], &indices);
    }
    else
    {
      for (int p = 0; p < properties; ++p)
      {
        const PlyProperty* fileProperty = element->props[p];
        if (fileProperty->is_list)
        {
          PlyProperty request = { fileProperty->name, fileProperty->external_type, PLY_INT,
            static_cast<int>(p * sizeof(PlyStrip) + offsetof(PlyStrip, Indices)), 1,
            fileProperty->count_external, PLY_INT,
            static_cast<int>(p * sizeof(PlyStrip) + offsetof(PlyStrip, NumberOfIndices)) };
          vtkPLY::ply_get_property(ply, elementNames[i], &request);
          listSlots.push_back(p);
        }
      }
    }
    for (int j = 0; j < count; ++j)
    {
      if (!isStrip)
      {
        vtkPLY::ply_get_element(ply, scratch.data());
        for (int p : listSlots)
        {
          free(scratch[p].Indices);
          scratch[p] = PlyStrip{ 0, nullptr };
        }
        continue;
      }
      PlyStrip strip{ 0, nullptr };
      vtkPLY::ply_get_element(ply, &strip);
      int run = 0; // indices since the last restart
      for (int k = 0; k < strip.NumberOfIndices; ++k)
      {
        const int v = strip.Indices[k];
        if (v < 0)
        {
          run = 0;
          continue;
        }
        if (v >= numberOfPoints)
        {
          error = "tristrips element " + std::to_string(j) + " uses point id " +
            std::to_string(v) + " out of range [0, " + std::to_string(numberOfPoints) + ")";
          free(strip.Indices);
          return false;
        }
        if (++run >= 3)
        {
          const vtkIdType a = strip.Indices[k - 2], b = strip.Indices[k - 1], c = v;
          if (a != b && b != c && a != c)
          {
            const bool odd = (run - 3) % 2 == 1;
            triangles.push_back(odd ? b : a);
            triangles.push_back(odd ? a : b);
            triangles.push_back(c);
          }
        }
      }
      free(strip.Indices);
    }
  }
  return true;
}
}

int vtkDECPLYReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output || (!this->ReadFromInputString && !this->FileName))
  {
    return 1;
  }
  int numberOfElements = 0;
  char** elementNames = nullptr;
  PlyFile* ply = this->ReadFromInputString
    ? vtkPLY::ply_open_for_reading_from_string(this->InputString, &numberOfElements, &elementNames)
    : vtkPLY::ply_open_for_reading(this->FileName, &numberOfElements, &elementNames);
  if (!ply)
  {
    return 1; // the superclass already reported unreadable files
  }
  bool hasStrips = false;
  for (int i = 0; i < numberOfElements; ++i)
  {
    hasStrips = hasStrips || vtkPLY::equal_strings(elementNames[i], "tristrips");
  }
  std::vector<vtkIdType> triangles;
  std::string error;
  const bool ok = !hasStrips ||
    ReadStrips(ply, numberOfElements, elementNames, output->GetNumberOfPoints(), triangles, error);
  for (int i = 0; i < numberOfElements; ++i)
  {
    free(elementNames[i]);
  }
  free(elementNames);
  vtkPLY::ply_close(ply);
  if (!ok)
  {
    vtkErrorMacro(<< (this->FileName ? this->FileName : "PLY input string") << ": " << error);
    output->Initialize();
    return 0;
  }
  if (!hasStrips)
  {
    return 1;
  }
  vtkNew<vtkCellArray> polys;
  if (output->GetPolys())
  {
    polys->DeepCopy(output->GetPolys());
  }
  const vtkIdType before = polys->GetNumberOfCells();
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    polys->InsertNextCell(3, triangles.data() + t);
  }
  output->SetPolys(polys);
  // Cell arrays from the faces get 0 on the strip triangles.
  vtkCellData* cellData = output->GetCellData();
  for (int a = 0; a < cellData->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = cellData->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() == before)
    {
      array->Resize(before + static_cast<vtkIdType>(triangles.size() / 3));
      array->SetNumberOfTuples(before + static_cast<vtkIdType>(triangles.size() / 3));
      if (auto* data = vtkDataArray::SafeDownCast(array))
      {
        for (vtkIdType c = before; c < data->GetNumberOfTuples(); ++c)
        {
          for (int k = 0; k < data->GetNumberOfComponents(); ++k)
          {
            data->SetComponent(c, k, 0.0);
          }
        }
      }
    }
  }
  vtkNew<vtkIdTypeArray> count;
  count->SetName("DECNumberOfStripTriangles");
  count->InsertNextValue(static_cast<vtkIdType>(triangles.size() / 3));
  output->GetFieldData()->AddArray(count);
  output->Modified();
  return 1;
}

void vtkDECPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
