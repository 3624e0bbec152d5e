// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECPLYReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

vtkStandardNewMacro(vtkDECPLYReader);

namespace
{
//------------------------------------------------------------------------------
// Types and header

enum class PlyType : unsigned char
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

struct TypeInfo
{
  const char* Name;
  const char* Alias;
  int Size;
  int VTKType;
  bool Integer;
  double Min;
  double Max;
};

const TypeInfo Types[] = {
  { "char", "int8", 1, VTK_SIGNED_CHAR, true, -128.0, 127.0 },
  { "uchar", "uint8", 1, VTK_UNSIGNED_CHAR, true, 0.0, 255.0 },
  { "short", "int16", 2, VTK_SHORT, true, -32768.0, 32767.0 },
  { "ushort", "uint16", 2, VTK_UNSIGNED_SHORT, true, 0.0, 65535.0 },
  { "int", "int32", 4, VTK_INT, true, -2147483648.0, 2147483647.0 },
  { "uint", "uint32", 4, VTK_UNSIGNED_INT, true, 0.0, 4294967295.0 },
  { "float", "float32", 4, VTK_FLOAT, false, 0.0, 0.0 },
  { "double", "float64", 8, VTK_DOUBLE, false, 0.0, 0.0 },
};

const TypeInfo& Info(PlyType type)
{
  return Types[static_cast<int>(type)];
}

bool ParseType(std::string_view word, PlyType& type)
{
  for (int t = 0; t < 8; ++t)
  {
    if (word == Types[t].Name || word == Types[t].Alias)
    {
      type = static_cast<PlyType>(t);
      return true;
    }
  }
  return false;
}

struct Property
{
  std::string Name;
  PlyType Type = PlyType::Float32; // the items' type for a list
  bool IsList = false;
  PlyType CountType = PlyType::UInt8;
};

struct Element
{
  std::string Name;
  uint64_t Count = 0;
  long long Line = 0; // header line of the element keyword
  std::vector<Property> Properties;

  /// Index of the scalar property `name`, or -1.
  int FindScalar(const char* name) const
  {
    for (size_t p = 0; p < this->Properties.size(); ++p)
    {
      if (!this->Properties[p].IsList && this->Properties[p].Name == name)
      {
        return static_cast<int>(p);
      }
    }
    return -1;
  }
};

enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct Header
{
  Format DataFormat = Format::Ascii;
  std::vector<Element> Elements;
  std::vector<std::string> Comments;
  size_t BodyOffset = 0;  // first byte after the end_header line
  long long BodyLine = 0; // line number of that byte
};

std::vector<std::string_view> SplitWords(std::string_view text)
{
  std::vector<std::string_view> words;
  size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (i < text.size())
  {
    while (i < text.size() && blank(text[i]))
    {
      ++i;
    }
    const size_t begin = i;
    while (i < text.size() && !blank(text[i]))
    {
      ++i;
    }
    if (i > begin)
    {
      words.push_back(text.substr(begin, i - begin));
    }
  }
  return words;
}

/// The text after the first word of `text`, without leading blanks.
std::string RestOfLine(std::string_view text, std::string_view keyword)
{
  std::string_view rest = text.substr(text.find(keyword) + keyword.size());
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t'))
  {
    rest.remove_prefix(1);
  }
  while (!rest.empty() && rest.back() == '\r')
  {
    rest.remove_suffix(1);
  }
  return std::string(rest);
}

/// Parse the header of `data`; false with `error` (which names the line).
bool ParseHeader(std::string_view data, Header& header, std::string& error)
{
  size_t pos = 0;
  long long line = 0;
  bool sawFormat = false;
  while (true)
  {
    if (pos >= data.size())
    {
      error = line == 0 ? "the input is empty"
                        : "the header has no end_header line (the input ends at line " +
          std::to_string(line) + ")";
      return false;
    }
    const size_t eol = data.find('\n', pos);
    const size_t lineEnd = eol == std::string_view::npos ? data.size() : eol;
    std::string_view text = data.substr(pos, lineEnd - pos);
    pos = eol == std::string_view::npos ? data.size() : eol + 1;
    ++line;
    const std::vector<std::string_view> words = SplitWords(text);
    const std::string at = "header line " + std::to_string(line) + ": ";
    if (line == 1)
    {
      if (words.size() != 1 || words[0] != "ply")
      {
        error = "the input does not start with the line 'ply' (not a PLY file)";
        return false;
      }
      continue;
    }
    if (words.empty())
    {
      continue;
    }
    const std::string_view keyword = words[0];
    if (keyword == "comment")
    {
      header.Comments.push_back(RestOfLine(text, keyword));
    }
    else if (keyword == "obj_info")
    {
      header.Comments.push_back("obj_info " + RestOfLine(text, keyword));
    }
    else if (keyword == "format")
    {
      if (words.size() != 3)
      {
        error = at + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'";
        return false;
      }
      if (words[1] == "ascii")
      {
        header.DataFormat = Format::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        header.DataFormat = Format::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        header.DataFormat = Format::BinaryBigEndian;
      }
      else
      {
        error = at + "unsupported format '" + std::string(words[1]) +
          "' (expected ascii, binary_little_endian or binary_big_endian)";
        return false;
      }
      double version = 0.0;
      const auto parsed =
        std::from_chars(words[2].data(), words[2].data() + words[2].size(), version);
      if (parsed.ec != std::errc() || parsed.ptr != words[2].data() + words[2].size() ||
        version != 1.0)
      {
        error = at + "unsupported PLY version '" + std::string(words[2]) + "' (expected 1.0)";
        return false;
      }
      sawFormat = true;
    }
    else if (keyword == "element")
    {
      if (words.size() != 3)
      {
        error = at + "expected 'element NAME COUNT'";
        return false;
      }
      Element element;
      element.Name = std::string(words[1]);
      element.Line = line;
      const std::string_view count = words[2];
      const auto parsed = std::from_chars(count.data(), count.data() + count.size(), element.Count);
      if (!count.empty() && count[0] == '-')
      {
        error = at + "element '" + element.Name + "' has a negative count " + std::string(count);
        return false;
      }
      if (parsed.ec != std::errc() || parsed.ptr != count.data() + count.size())
      {
        error = at + "the count '" + std::string(count) + "' of element '" + element.Name +
          "' is not a non-negative integer";
        return false;
      }
      header.Elements.push_back(std::move(element));
    }
    else if (keyword == "property")
    {
      if (header.Elements.empty())
      {
        error = at + "a property before any element";
        return false;
      }
      Property property;
      if (words.size() == 5 && words[1] == "list")
      {
        property.IsList = true;
        if (!ParseType(words[2], property.CountType) || !ParseType(words[3], property.Type))
        {
          error = at + "unknown type in 'property list " + std::string(words[2]) + " " +
            std::string(words[3]) + "'";
          return false;
        }
        if (!Info(property.CountType).Integer)
        {
          error = at + "the count type of list '" + std::string(words[4]) + "' is " +
            std::string(words[2]) + ", not an integer type";
          return false;
        }
        property.Name = std::string(words[4]);
      }
      else if (words.size() == 3 && words[1] != "list")
      {
        if (!ParseType(words[1], property.Type))
        {
          error = at + "unknown property type '" + std::string(words[1]) + "'";
          return false;
        }
        property.Name = std::string(words[2]);
      }
      else
      {
        error = at + "expected 'property TYPE NAME' or 'property list COUNTTYPE ITEMTYPE NAME'";
        return false;
      }
      header.Elements.back().Properties.push_back(std::move(property));
    }
    else if (keyword == "end_header")
    {
      if (!sawFormat)
      {
        error = at + "end_header before any format line";
        return false;
      }
      header.BodyOffset = pos;
      header.BodyLine = line + 1;
      return true;
    }
    else
    {
      error = at + "unknown header keyword '" + std::string(keyword) + "'";
      return false;
    }
  }
}

//------------------------------------------------------------------------------
// Body readers. Both read one value of a declared type as a double (exact for
// every PLY integer type), refuse to read past the end, and say where the last
// value they read (or failed to read) starts.

bool HostIsLittleEndian()
{
  const uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

class BinaryReader
{
public:
  BinaryReader(const char* data, size_t begin, size_t end, bool bigEndian)
    : Data(data)
    , Pos(begin)
    , End(end)
    , Swap(bigEndian == HostIsLittleEndian())
  {
  }

  bool Read(PlyType type, double& value)
  {
    const size_t size = static_cast<size_t>(Info(type).Size);
    this->Last = this->Pos;
    if (this->End - this->Pos < size)
    {
      this->Problem = std::string("the input ends inside a value of type ") + Info(type).Name +
        " (" + std::to_string(size) + " bytes needed, " + std::to_string(this->End - this->Pos) +
        " left)";
      return false;
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Data + this->Pos, size);
    this->Pos += size;
    if (this->Swap)
    {
      std::reverse(bytes, bytes + size);
    }
    switch (type)
    {
      case PlyType::Int8:
        value = Load<int8_t>(bytes);
        break;
      case PlyType::UInt8:
        value = Load<uint8_t>(bytes);
        break;
      case PlyType::Int16:
        value = Load<int16_t>(bytes);
        break;
      case PlyType::UInt16:
        value = Load<uint16_t>(bytes);
        break;
      case PlyType::Int32:
        value = Load<int32_t>(bytes);
        break;
      case PlyType::UInt32:
        value = Load<uint32_t>(bytes);
        break;
      case PlyType::Float32:
        value = Load<float>(bytes);
        break;
      case PlyType::Float64:
        value = Load<double>(bytes);
        break;
    }
    return true;
  }

  /// Whether the rest of the input can hold `count` items of `type`.
  bool CanHold(uint64_t count, PlyType type)
  {
    const uint64_t size = static_cast<uint64_t>(Info(type).Size);
    if (count <= (this->End - this->Pos) / size)
    {
      return true;
    }
    this->Problem = "the list count " + std::to_string(count) + " needs " +
      std::to_string(count * size) + " bytes, only " + std::to_string(this->End - this->Pos) +
      " are left";
    return false;
  }

  bool Skip(uint64_t count, PlyType type)
  {
    if (!this->CanHold(count, type))
    {
      return false;
    }
    this->Pos += static_cast<size_t>(count) * static_cast<size_t>(Info(type).Size);
    return true;
  }

  std::string Where() const { return "byte " + std::to_string(this->Last); }
  double Fraction() const { return this->End ? static_cast<double>(this->Pos) / this->End : 1.0; }

  std::string Problem;

private:
  template <typename T>
  static double Load(const unsigned char* bytes)
  {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }

  const char* Data;
  size_t Pos;
  size_t End;
  size_t Last = 0;
  bool Swap;
};

class AsciiReader
{
public:
  AsciiReader(const char* data, size_t begin, size_t end, long long line)
    : Data(data)
    , Pos(begin)
    , End(end)
    , Line(line)
    , LastLine(line)
  {
  }

  bool Read(PlyType type, double& value)
  {
    std::string_view token;
    if (!this->NextToken(token))
    {
      this->Problem =
        std::string("the input ends where a value of type ") + Info(type).Name + " is expected";
      return false;
    }
    const char* begin = token.data();
    const char* end = begin + token.size();
    if (*begin == '+')
    {
      ++begin; // from_chars does not take a '+'
    }
    const TypeInfo& info = Info(type);
    bool ok = false;
    if (info.Integer)
    {
      long long integer = 0;
      const auto parsed = std::from_chars(begin, end, integer);
      if (parsed.ec == std::errc() && parsed.ptr == end)
      {
        value = static_cast<double>(integer);
        ok = true;
      }
      else
      {
        // "3.0" or "1e3" are integers too; "nan" and "2.5" are not.
        ok = ParseDouble(begin, end, value) && std::isfinite(value) && value == std::floor(value);
      }
      if (ok && (value < info.Min || value > info.Max))
      {
        this->Problem = "'" + std::string(token) + "' is out of the range of type " + info.Name;
        return false;
      }
    }
    else
    {
      ok = ParseDouble(begin, end, value);
    }
    if (!ok)
    {
      this->Problem = "'" + std::string(token) + "' is not a valid " + info.Name + " value";
      return false;
    }
    return true;
  }

  /// Whether the rest of the input can hold `count` more values: each takes a
  /// separator and at least one character.
  bool CanHold(uint64_t count, PlyType)
  {
    if (count <= (this->End - this->Pos) / 2)
    {
      return true;
    }
    this->Problem = "the list count " + std::to_string(count) +
      " is more than the rest of the input can hold (" + std::to_string(this->End - this->Pos) +
      " characters)";
    return false;
  }

  bool Skip(uint64_t count, PlyType type)
  {
    if (!this->CanHold(count, type))
    {
      return false;
    }
    double value;
    for (uint64_t k = 0; k < count; ++k)
    {
      if (!this->Read(type, value))
      {
        return false;
      }
    }
    return true;
  }

  std::string Where() const { return "line " + std::to_string(this->LastLine); }
  double Fraction() const { return this->End ? static_cast<double>(this->Pos) / this->End : 1.0; }

  std::string Problem;

private:
  static bool IsSpace(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  bool NextToken(std::string_view& token)
  {
    while (this->Pos < this->End && IsSpace(this->Data[this->Pos]))
    {
      if (this->Data[this->Pos] == '\n')
      {
        ++this->Line;
      }
      ++this->Pos;
    }
    this->LastLine = this->Line;
    if (this->Pos >= this->End)
    {
      return false;
    }
    const size_t begin = this->Pos;
    while (this->Pos < this->End && !IsSpace(this->Data[this->Pos]))
    {
      ++this->Pos;
    }
    token = std::string_view(this->Data + begin, this->Pos - begin);
    return true;
  }

  /// The whole of [begin, end) as a double; "nan", "inf" included. Values
  /// beyond the double range are read as infinite or zero, as strtod does.
  static bool ParseDouble(const char* begin, const char* end, double& value)
  {
    if (begin == end)
    {
      return false;
    }
    const auto parsed = std::from_chars(begin, end, value);
    if (parsed.ptr != end)
    {
      return false;
    }
    if (parsed.ec == std::errc::result_out_of_range)
    {
      const std::string_view text(begin, static_cast<size_t>(end - begin));
      const size_t e = text.find_first_of("eE");
      const bool tiny = e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-';
      const bool negative = text[0] == '-';
      value = tiny ? 0.0 : std::numeric_limits<double>::infinity();
      value = negative ? -value : value;
      return true;
    }
    return parsed.ec == std::errc();
  }

  const char* Data;
  size_t Pos;
  size_t End;
  long long Line;
  long long LastLine;
};

//------------------------------------------------------------------------------
// What the elements become

/// What one property of an element is read into.
struct Slot
{
  enum Kind
  {
    Skip,
    Store,        // component Component of Array (tuple = record index)
    FaceIndices,  // one polygon
    StripIndices  // triangle strips, -1 restarting
  };
  Kind What = Skip;
  vtkDataArray* Array = nullptr;
  int Component = 0;
  bool Color = false;     // converted to 0..255
  bool FromFloat = false; // a colour given as 0..1
};

struct Mesh
{
  vtkIdType NumberOfPoints = 0;
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkDataArray> Normals;
  vtkSmartPointer<vtkDataArray> PointColors;
  vtkSmartPointer<vtkDataArray> TCoords;
  std::vector<vtkSmartPointer<vtkDataArray>> PointArrays;

  bool HasFaces = false;
  vtkIdType NumberOfFaces = 0;
  vtkSmartPointer<vtkDataArray> CellColors;
  std::vector<vtkSmartPointer<vtkDataArray>> CellArrays;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
  std::vector<vtkIdType> DroppedFaces; // face numbers with fewer than 3 indices

  bool HasStrips = false;
  std::vector<vtkIdType> StripTriangles; // 3 ids each
};

vtkSmartPointer<vtkDataArray> NewArray(int vtkType, const char* name, int components, uint64_t tuples)
{
  auto array = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(vtkType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(tuples))
  {
    throw std::bad_alloc(); // caught in RequestData
  }
  return array;
}

/// Float when every property in `indices` is float, else double.
int GroupType(const Element& element, std::initializer_list<int> indices)
{
  for (int p : indices)
  {
    if (element.Properties[p].Type != PlyType::Float32)
    {
      return VTK_DOUBLE;
    }
  }
  return VTK_FLOAT;
}

/// Attach `array` to the properties `indices` (one component each).
void Bind(std::vector<Slot>& slots, const Element& element, std::initializer_list<int> indices,
  vtkDataArray* array, bool color = false)
{
  int component = 0;
  for (int p : indices)
  {
    Slot& slot = slots[p];
    slot.What = Slot::Store;
    slot.Array = array;
    slot.Component = component++;
    slot.Color = color;
    slot.FromFloat = color && !Info(element.Properties[p].Type).Integer;
  }
}

/// Colours red green blue [alpha] into "RGB" / "RGBA"; nullptr without them.
vtkSmartPointer<vtkDataArray> BindColors(std::vector<Slot>& slots, const Element& element)
{
  const int r = element.FindScalar("red"), g = element.FindScalar("green"),
            b = element.FindScalar("blue"), a = element.FindScalar("alpha");
  if (r < 0 || g < 0 || b < 0)
  {
    return nullptr;
  }
  auto colors = NewArray(VTK_UNSIGNED_CHAR, a < 0 ? "RGB" : "RGBA", a < 0 ? 3 : 4, element.Count);
  if (a < 0)
  {
    Bind(slots, element, { r, g, b }, colors, true);
  }
  else
  {
    Bind(slots, element, { r, g, b, a }, colors, true);
  }
  return colors;
}

/// Every scalar property not yet bound becomes an array named after it.
void BindOthers(std::vector<Slot>& slots, const Element& element,
  std::vector<vtkSmartPointer<vtkDataArray>>& arrays)
{
  for (size_t p = 0; p < element.Properties.size(); ++p)
  {
    const Property& property = element.Properties[p];
    if (!property.IsList && slots[p].What == Slot::Skip)
    {
      arrays.push_back(
        NewArray(Info(property.Type).VTKType, property.Name.c_str(), 1, element.Count));
      Bind(slots, element, { static_cast<int>(p) }, arrays.back());
    }
  }
}

/// Index of the list `vertex_indices` (or `vertex_index`), or -1.
int FindIndexList(const Element& element)
{
  for (const char* name : { "vertex_indices", "vertex_index" })
  {
    for (size_t p = 0; p < element.Properties.size(); ++p)
    {
      if (element.Properties[p].IsList && element.Properties[p].Name == name)
      {
        return static_cast<int>(p);
      }
    }
  }
  return -1;
}

std::string ElementAt(const Element& element)
{
  return "element '" + element.Name + "' (header line " + std::to_string(element.Line) + ")";
}

/// Decide what each property of `element` is read into and allocate the
/// arrays (CheckCounts and CheckElements have accepted the header).
void SetUp(const Element& element, Mesh& mesh, std::vector<Slot>& slots)
{
  slots.assign(element.Properties.size(), Slot());
  if (element.Name == "vertex")
  {
    const int x = element.FindScalar("x"), y = element.FindScalar("y"), z = element.FindScalar("z");
    mesh.Points = NewArray(GroupType(element, { x, y, z }), "Points", 3, element.Count);
    Bind(slots, element, { x, y, z }, mesh.Points);
    const int nx = element.FindScalar("nx"), ny = element.FindScalar("ny"),
              nz = element.FindScalar("nz");
    if (nx >= 0 && ny >= 0 && nz >= 0)
    {
      mesh.Normals = NewArray(GroupType(element, { nx, ny, nz }), "Normals", 3, element.Count);
      Bind(slots, element, { nx, ny, nz }, mesh.Normals);
    }
    mesh.PointColors = BindColors(slots, element);
    const char* pairs[][2] = { { "u", "v" }, { "s", "t" }, { "texture_u", "texture_v" },
      { "texture_s", "texture_t" } };
    for (const auto& pair : pairs)
    {
      const int u = element.FindScalar(pair[0]), v = element.FindScalar(pair[1]);
      if (u >= 0 && v >= 0)
      {
        mesh.TCoords = NewArray(GroupType(element, { u, v }), "TCoords", 2, element.Count);
        Bind(slots, element, { u, v }, mesh.TCoords);
        break;
      }
    }
    BindOthers(slots, element, mesh.PointArrays);
  }
  else if (element.Name == "face")
  {
    slots[FindIndexList(element)].What = Slot::FaceIndices;
    mesh.Offsets.reserve(static_cast<size_t>(element.Count) + 1);
    mesh.CellColors = BindColors(slots, element);
    BindOthers(slots, element, mesh.CellArrays);
  }
  else if (element.Name == "tristrips")
  {
    slots[FindIndexList(element)].What = Slot::StripIndices;
  }
}

/// Check that the input after the header can hold every element: each record
/// needs at least its scalars and list counts (binary: their bytes; ASCII: a
/// value each, every value taking at least two characters but the last).
bool CheckCounts(const Header& header, size_t bodySize, std::string& error)
{
  const bool ascii = header.DataFormat == Format::Ascii;
  const uint64_t capacity = ascii ? (static_cast<uint64_t>(bodySize) + 1) / 2 : bodySize;
  uint64_t used = 0;
  for (const Element& element : header.Elements)
  {
    uint64_t minimum = 0;
    for (const Property& property : element.Properties)
    {
      minimum += ascii ? 1 : Info(property.IsList ? property.CountType : property.Type).Size;
    }
    if (minimum == 0)
    {
      continue; // no properties: the records take no room
    }
    if (element.Count > (capacity - used) / minimum)
    {
      const std::string needed = element.Count > std::numeric_limits<uint64_t>::max() / minimum
        ? "more than 2^64"
        : std::to_string(element.Count * minimum);
      error = ElementAt(element) + ": " + std::to_string(element.Count) +
        " records need at least " + needed + (ascii ? " values" : " bytes") +
        ", the input after the header holds only " +
        std::to_string(ascii ? capacity - used : bodySize - used) +
        (used ? " after the elements before it" : "");
      return false;
    }
    used += element.Count * minimum;
  }
  return true;
}

/// Strip triangles, as documented in the header; -1 restarts.
void AppendStrip(const std::vector<vtkIdType>& ids, std::vector<vtkIdType>& triangles)
{
  size_t run = 0; // indices since the last restart
  for (size_t k = 0; k < ids.size(); ++k)
  {
    const vtkIdType c = ids[k];
    if (c < 0)
    {
      run = 0;
      continue;
    }
    if (++run >= 3)
    {
      const vtkIdType a = ids[k - 2], b = ids[k - 1];
      if (a != b && b != c && a != c)
      {
        const bool odd = (run - 3) % 2 == 1;
        triangles.push_back(odd ? b : a);
        triangles.push_back(odd ? a : b);
        triangles.push_back(c);
      }
    }
  }
}

unsigned char ToColor(double value, bool fromFloat)
{
  if (fromFloat)
  {
    value = std::round(value * 255.0);
  }
  if (!(value > 0.0)) // NaN too
  {
    return 0;
  }
  return value >= 255.0 ? 255 : static_cast<unsigned char>(value);
}

/// Read every record of `element`; false with `error` naming the record.
template <class Reader>
bool ReadElement(Reader& in, const Element& element, const std::vector<Slot>& slots, Mesh& mesh,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error)
{
  if (element.Properties.empty())
  {
    return true;
  }
  std::vector<vtkIdType> ids;
  for (uint64_t r = 0; r < element.Count; ++r)
  {
    const vtkIdType record = static_cast<vtkIdType>(r);
    for (size_t p = 0; p < element.Properties.size(); ++p)
    {
      const Property& property = element.Properties[p];
      const Slot& slot = slots[p];
      auto fail = [&](const std::string& problem) {
        error = element.Name + " element " + std::to_string(r) + " (" + in.Where() +
          "), property '" + property.Name + "': " + problem;
        return false;
      };
      double value = 0.0;
      if (!property.IsList)
      {
        if (!in.Read(property.Type, value))
        {
          return fail(in.Problem);
        }
        if (slot.What == Slot::Store)
        {
          slot.Array->SetComponent(
            record, slot.Component, slot.Color ? ToColor(value, slot.FromFloat) : value);
        }
        continue;
      }
      if (!in.Read(property.CountType, value))
      {
        return fail(in.Problem);
      }
      if (value < 0)
      {
        return fail("negative list count " + std::to_string(static_cast<long long>(value)));
      }
      const uint64_t count = static_cast<uint64_t>(value);
      if (slot.What == Slot::Skip)
      {
        if (!in.Skip(count, property.Type))
        {
          return fail(in.Problem);
        }
        continue;
      }
      if (!in.CanHold(count, property.Type))
      {
        return fail(in.Problem);
      }
      ids.clear();
      for (uint64_t k = 0; k < count; ++k)
      {
        if (!in.Read(property.Type, value))
        {
          return fail(in.Problem);
        }
        if (value == -1.0 && slot.What == Slot::StripIndices)
        {
          ids.push_back(-1);
          continue;
        }
        if (value < 0 || value >= static_cast<double>(mesh.NumberOfPoints))
        {
          return fail("vertex index " + std::to_string(static_cast<long long>(value)) +
            " is out of range [0, " + std::to_string(mesh.NumberOfPoints) + ")");
        }
        ids.push_back(static_cast<vtkIdType>(value));
      }
      if (slot.What == Slot::StripIndices)
      {
        AppendStrip(ids, mesh.StripTriangles);
      }
      else if (ids.size() >= 3)
      {
        mesh.Connectivity.insert(mesh.Connectivity.end(), ids.begin(), ids.end());
        mesh.Offsets.push_back(static_cast<vtkIdType>(mesh.Connectivity.size()));
      }
      else
      {
        mesh.DroppedFaces.push_back(record);
      }
    }
    if ((r & 0x3fff) == 0x3fff && !progress(in.Fraction()))
    {
      aborted = true;
      return false;
    }
  }
  return true;
}

/// Read the body of `data` (after the header) into `mesh`.
template <class Reader>
bool ReadBody(Reader& in, const Header& header, Mesh& mesh,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error)
{
  std::vector<Slot> slots;
  for (const Element& element : header.Elements)
  {
    SetUp(element, mesh, slots);
    if (!ReadElement(in, element, slots, mesh, progress, aborted, error))
    {
      return false;
    }
  }
  return true;
}

/// The arrays of the faces, with the dropped faces removed and `extra` tuples
/// of 0 (the strip triangles) appended.
vtkSmartPointer<vtkDataArray> FinishCellArray(
  vtkDataArray* faces, const std::vector<vtkIdType>& dropped, vtkIdType extra)
{
  if (dropped.empty() && extra == 0)
  {
    return faces;
  }
  auto out = vtk::TakeSmartPointer(faces->NewInstance());
  out->SetName(faces->GetName());
  out->SetNumberOfComponents(faces->GetNumberOfComponents());
  const vtkIdType n = faces->GetNumberOfTuples();
  const vtkIdType kept = n - static_cast<vtkIdType>(dropped.size());
  out->SetNumberOfTuples(kept + extra);
  for (int c = 0; c < out->GetNumberOfComponents(); ++c)
  {
    out->FillComponent(c, 0.0);
  }
  size_t d = 0;
  vtkIdType j = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (d < dropped.size() && dropped[d] == i)
    {
      ++d;
      continue;
    }
    out->SetTuple(j++, i, faces);
  }
  return out;
}

vtkSmartPointer<vtkIdTypeArray> ToIdArray(const std::vector<vtkIdType>& values)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

void Assemble(Mesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetData(mesh.Points);
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  for (auto& array : mesh.PointArrays)
  {
    pd->AddArray(array);
  }
  if (mesh.Normals)
  {
    pd->SetNormals(mesh.Normals);
  }
  if (mesh.PointColors)
  {
    pd->SetScalars(mesh.PointColors);
  }
  if (mesh.TCoords)
  {
    pd->SetTCoords(mesh.TCoords);
  }

  const vtkIdType stripTriangles = static_cast<vtkIdType>(mesh.StripTriangles.size() / 3);
  if (mesh.HasFaces || stripTriangles > 0)
  {
    for (size_t k = 0; k < mesh.StripTriangles.size(); k += 3)
    {
      mesh.Connectivity.insert(mesh.Connectivity.end(), mesh.StripTriangles.begin() + k,
        mesh.StripTriangles.begin() + k + 3);
      mesh.Offsets.push_back(static_cast<vtkIdType>(mesh.Connectivity.size()));
    }
    vtkNew<vtkCellArray> polys;
    polys->SetData(ToIdArray(mesh.Offsets), ToIdArray(mesh.Connectivity));
    output->SetPolys(polys);
  }
  vtkCellData* cd = output->GetCellData();
  for (auto& array : mesh.CellArrays)
  {
    cd->AddArray(FinishCellArray(array, mesh.DroppedFaces, stripTriangles));
  }
  if (mesh.CellColors)
  {
    cd->SetScalars(FinishCellArray(mesh.CellColors, mesh.DroppedFaces, stripTriangles));
  }
  if (mesh.HasStrips)
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName("DECNumberOfStripTriangles");
    count->InsertNextValue(stripTriangles);
    output->GetFieldData()->AddArray(count);
  }
}

/// Check what the header declares before reading anything.
bool CheckElements(const Header& header, Mesh& mesh, std::string& error)
{
  const Element* vertex = nullptr;
  for (const Element& element : header.Elements)
  {
    for (const char* name : { "vertex", "face", "tristrips" })
    {
      if (element.Name != name)
      {
        continue;
      }
      for (const Element& other : header.Elements)
      {
        if (&other == &element)
        {
          break;
        }
        if (other.Name == name)
        {
          error = ElementAt(element) + ": a second '" + element.Name + "' element";
          return false;
        }
      }
    }
    if (element.Name == "vertex")
    {
      vertex = &element;
      for (const char* axis : { "x", "y", "z" })
      {
        if (element.FindScalar(axis) < 0)
        {
          error = ElementAt(element) + " has no scalar property " + axis;
          return false;
        }
      }
    }
    if (element.Name == "face" || element.Name == "tristrips")
    {
      const int list = FindIndexList(element);
      if (list < 0)
      {
        error = ElementAt(element) + " has no list property vertex_indices";
        return false;
      }
      if (!Info(element.Properties[list].Type).Integer)
      {
        error = ElementAt(element) + ": the items of list " + element.Properties[list].Name +
          " are " + Info(element.Properties[list].Type).Name + ", not an integer type";
        return false;
      }
    }
    mesh.HasFaces = mesh.HasFaces || element.Name == "face";
    mesh.HasStrips = mesh.HasStrips || element.Name == "tristrips";
  }
  if (!vertex)
  {
    error = "the header declares no 'vertex' element";
    return false;
  }
  mesh.NumberOfPoints = static_cast<vtkIdType>(vertex->Count);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkDECPLYReader::vtkDECPLYReader()
{
  this->Comments = vtkStringArray::New();
  this->Comments->SetName("Comments");
}

//------------------------------------------------------------------------------
vtkDECPLYReader::~vtkDECPLYReader()
{
  this->Comments->Delete();
}

//------------------------------------------------------------------------------
int vtkDECPLYReader::CanReadFile(const char* filename)
{
  const std::string head = ReadFileHead(filename, 64);
  const std::string_view text(head);
  const std::vector<std::string_view> words = SplitWords(text.substr(0, text.find('\n')));
  return words.size() == 1 && words[0] == "ply" ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkDECPLYReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Comments->Initialize();
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
vtkDECMeshReader::ReadStatus vtkDECPLYReader::ReadMesh(
  const std::string& bytes, const std::string& source, vtkPolyData* output)
{
  std::string error;
  Header header;
  Mesh mesh;
  const std::string_view data(bytes);
  if (!ParseHeader(data, header, error) ||
    !CheckCounts(header, data.size() - header.BodyOffset, error) ||
    !CheckElements(header, mesh, error))
  {
    vtkErrorMacro(<< source << ": " << error);
    return ReadStatus::Failed;
  }
  auto progress = [this](double fraction) { return this->ParseProgress(fraction); };
  bool aborted = false;
  bool ok;
  if (header.DataFormat == Format::Ascii)
  {
    AsciiReader in(data.data(), header.BodyOffset, data.size(), header.BodyLine);
    ok = ReadBody(in, header, mesh, progress, aborted, error);
  }
  else
  {
    BinaryReader in(data.data(), header.BodyOffset, data.size(),
      header.DataFormat == Format::BinaryBigEndian);
    ok = ReadBody(in, header, mesh, progress, aborted, error);
  }
  if (!ok)
  {
    if (aborted)
    {
      return ReadStatus::Aborted;
    }
    vtkErrorMacro(<< source << ": " << error);
    return ReadStatus::Failed;
  }
  this->ReleaseBytes();
  Assemble(mesh, output);
  for (const std::string& comment : header.Comments)
  {
    this->Comments->InsertNextValue(comment);
  }
  if (!mesh.DroppedFaces.empty())
  {
    vtkWarningMacro(<< source << ": dropped " << mesh.DroppedFaces.size()
                    << " faces with fewer than 3 vertex indices (the first is face "
                    << mesh.DroppedFaces[0] << "); cell ids differ from face numbers after it");
  }
  return ReadStatus::Done;
}

//------------------------------------------------------------------------------
void vtkDECPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Comments: " << this->Comments->GetNumberOfValues() << "\n";
}
